//! The FMI 3.0 FMUs (issue 31): the same binaries as the FMI 2.0 ones with the FMI 3.0
//! description, valid in fmpy, and computing what the FMI 2.0 FMUs compute, to the bit, alone
//! (`simulate_fmu`) and in the closed loops through fmpy's FMI 3.0 API (Table 1's cases,
//! shortened). These tests need fmpy; they fail, never skip, without it.

use std::io::Read;
use std::process::Command;

use integration_tests::{
    fmpy_seat_example, fmu3_path, fmu_dir, fmu_path, models, python, python_script, run_command,
    scratch_dir,
};

fn entry(path: &std::path::Path, name: &str) -> Vec<u8> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let mut data = Vec::new();
    zip.by_name(name)
        .unwrap_or_else(|e| panic!("{}: {name}: {e}", path.display()))
        .read_to_end(&mut data)
        .unwrap();
    data
}

#[test]
fn each_fmi3_fmu_carries_the_fmi2_binary_and_the_committed_fmi3_description() {
    for f in xtask::FMUS {
        let id = f.model_identifier;
        let (three, two) = (fmu3_path(id), fmu_path(id));
        let (generated, documentation) = xtask::generated_texts_of(
            &xtask::library_path(&xtask::default_build_dir(), f),
            xtask::Fmi::V3,
        )
        .unwrap();
        let committed = std::fs::read_to_string(xtask::committed_description3(id))
            .expect("modelDescription/fmi3/<id>.xml is committed");
        assert!(
            committed == generated,
            "modelDescription/fmi3/{id}.xml is stale: run `cargo xtask model-descriptions` and commit it"
        );
        assert_eq!(
            String::from_utf8(entry(&three, "modelDescription.xml")).unwrap(),
            generated
        );
        assert_eq!(
            String::from_utf8(entry(&three, "documentation/index.html")).unwrap(),
            documentation
        );
        assert!(documentation.contains("FMI 3.0 Co-Simulation"));
        // One binary serves both versions.
        assert_eq!(
            entry(&three, &format!("binaries/x86_64-linux/{id}.so")),
            entry(&two, &format!("binaries/linux64/{id}.so")),
            "{id}"
        );
        // The same token as the FMI 2.0 GUID, the same variables under FMI 3.0's types.
        let md2 = fmi_master::ModelDescription::parse(
            &String::from_utf8(entry(&two, "modelDescription.xml")).unwrap(),
        )
        .unwrap();
        assert!(generated.contains(&format!("instantiationToken=\"{}\"", md2.guid)));
        for v in &md2.variables {
            assert!(
                generated.contains(&format!(
                    "name=\"{}\" valueReference=\"{}\"",
                    v.name, v.value_reference
                )),
                "{id}: {}",
                v.name
            );
        }
    }
}

#[test]
fn every_fmi3_fmu_is_valid_in_fmpy_and_simulates_as_its_fmi2_twin_to_the_bit() {
    let two = fmu_dir();
    let three = xtask::fmi3_dir(&two);
    let out = run_command(
        Command::new(python())
            .arg(python_script("fmpy_fmi3.py"))
            .arg(&two)
            .arg(&three)
            .arg("2")
            .args(models()),
    );
    for id in models() {
        assert!(
            out.contains(&format!("{id}: valid, ")) && out.contains("samples equal to FMI 2.0's"),
            "{out}"
        );
    }
}

/// `examples/fmpy_seat.py` on one case with `extra` options: its CSV.
fn fmpy_loop(kind: &str, class: &str, mass: &str, extra: &[&str], out: &std::path::Path) -> String {
    run_command(
        fmpy_seat_example()
            .args([
                "--kind", kind, "--class", class, "--mass", mass, "--stop", "6",
            ])
            .args(extra)
            .arg("--out")
            .arg(out),
    );
    std::fs::read_to_string(out).unwrap()
}

#[test]
fn table_1_through_fmpy_s_fmi3_api_equals_the_fmi2_fmus_to_the_bit() {
    // Table 1's 18 cases, 6 s each: the FMI 3.0 FMUs through fmpy's FMI 3.0 API against the
    // FMI 2.0 FMUs with the inputs held as FMI 3.0 holds them.
    let _ = fmu_path("SeatPlant");
    let _ = fmu3_path("SeatPlant");
    let dir = scratch_dir("fmi3_loops");
    for kind in ["passive", "semi-active", "active"] {
        for class in ["3", "5", "6"] {
            for mass in ["55", "98"] {
                let name = format!("{kind}_{class}_{mass}");
                let three = fmpy_loop(
                    kind,
                    class,
                    mass,
                    &["--fmi", "3"],
                    &dir.join(format!("{name}_3.csv")),
                );
                let two = fmpy_loop(
                    kind,
                    class,
                    mass,
                    &["--held"],
                    &dir.join(format!("{name}_2.csv")),
                );
                assert_eq!(three.lines().count(), 6002, "{name}");
                assert!(
                    three == two,
                    "{name}: the FMI 3.0 loop differs from the FMI 2.0 one"
                );
            }
        }
    }
}
