//! The Rust master itself: refusing broken archives, writing CSV.

use fmi_master::{Error, Experiment, Fmu};
use integration_tests::{fmu_path, instance, open, scratch_dir, write_zip, SineFloor};

/// An archive with SeatPlant's model description but a binary that is not an FMU.
fn fake_fmu(binary: &[u8], name: &str) -> std::path::PathBuf {
    let xml = std::fs::read_to_string(xtask::committed_description("SeatPlant")).unwrap();
    let path = scratch_dir("master").join(name);
    write_zip(
        &path,
        [
            ("modelDescription.xml", xml.into_bytes()),
            ("binaries/linux64/SeatPlant.so", binary.to_vec()),
        ],
    );
    path
}

#[test]
fn a_binary_without_the_fmi_functions_is_refused_with_their_names() {
    // Any shared library that is not an FMU: the C math library.
    let libm = [
        "/lib/x86_64-linux-gnu/libm.so.6",
        "/lib/aarch64-linux-gnu/libm.so.6",
        "/usr/lib64/libm.so.6",
    ]
    .iter()
    .find_map(|p| std::fs::read(p).ok())
    .expect("a libm to stand in for a broken FMU binary");
    match Fmu::open(fake_fmu(&libm, "no-functions.fmu")) {
        Err(Error::MissingFunctions(names)) => {
            assert_eq!(names.len(), 34, "{names:?}");
            assert!(names.contains(&"fmi2DoStep".to_owned()));
            assert!(names.contains(&"fmi2DeSerializeFMUstate".to_owned()));
        }
        Err(e) => panic!("wrong error: {e}"),
        Ok(_) => panic!("a library without FMI functions was accepted"),
    }
    let e = Fmu::open(fake_fmu(b"not an ELF file", "garbage.fmu"))
        .err()
        .expect("garbage refused");
    assert!(e.to_string().contains("cannot load the FMU binary"), "{e}");
    let e = Fmu::open(scratch_dir("master").join("missing.fmu"))
        .err()
        .unwrap();
    assert!(e.to_string().contains("missing.fmu"), "{e}");
}

#[test]
fn recordings_are_written_as_csv_with_full_precision() {
    let fmu = open("SeatPlant");
    let mut inst = instance(&fmu, "csv");
    let floor = SineFloor { amp: 0.01, f: 2.0 };
    let rec = Experiment::new(0.5, 1e-3)
        .inputs(&["q_s", "v_s"])
        .outputs(&["a_1", "r"])
        .run(&mut inst, floor.input())
        .unwrap();
    let path = scratch_dir("master").join("plant.csv");
    rec.write_csv(&path).unwrap();
    let mut reader = csv::Reader::from_path(&path).unwrap();
    assert_eq!(reader.headers().unwrap(), vec!["time", "a_1", "r"]);
    let rows: Vec<csv::StringRecord> = reader.records().map(|r| r.unwrap()).collect();
    assert_eq!(rows.len(), 501);
    for (k, row) in rows.iter().enumerate() {
        assert_eq!(row[0].parse::<f64>().unwrap(), rec.time[k]);
        assert_eq!(
            row[1].parse::<f64>().unwrap(),
            rec.column("a_1").unwrap()[k]
        );
    }
    // Unknown names are errors that say which model lacks what.
    let e = Experiment::new(0.1, 1e-3)
        .outputs(&["nope"])
        .run(&mut instance(&fmu, "x"), |_, _, _| {});
    assert!(e
        .unwrap_err()
        .to_string()
        .contains("SeatPlant has no variable named nope"));
    assert!(fmu_path("SeatPlant").exists());
}
