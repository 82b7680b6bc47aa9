//! fmpy, the reference Python master, validates and simulates the packaged FMUs. These tests
//! need fmpy (`pip install fmpy`); CI installs it. They fail, never skip, without it.

use std::process::Command;

use fmi_master::ssv::ParameterSet;
use fmi_master::{Experiment, Value};
use integration_tests::{
    fmu_path, open, python, python_script, run_command, scratch_dir, SineFloor,
};

#[test]
fn fmpy_validate_finds_no_problems() {
    for id in integration_tests::models() {
        // `fmpy validate X.fmu`, through the interpreter so that no PATH shim is needed.
        let out = run_command(
            Command::new(python())
                .args(["-m", "fmpy.cli", "validate"])
                .arg(fmu_path(id)),
        );
        assert!(
            out.contains("No problems found"),
            "fmpy validate {id} said:\n{out}"
        );
    }
}

fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let names: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(|s| s.trim().to_owned())
        .collect();
    let mut cols = vec![Vec::new(); names.len()];
    for line in lines {
        for (c, v) in cols.iter_mut().zip(line.split(',')) {
            c.push(v.trim().parse::<f64>().unwrap());
        }
    }
    (names, cols)
}

#[test]
fn fmpy_simulation_matches_the_rust_master() {
    let fmu = open("SeatPlant");
    let floor = SineFloor { amp: 0.01, f: 1.5 };
    let (stop, step) = (3.0, 1e-3);
    let exp = Experiment::new(stop, step).real("bodyMass", 98.0);
    let n = exp.steps();
    let dir = scratch_dir("fmpy_plant");
    // The same input samples for both masters, written with round-trip precision.
    let input = dir.join("input.csv");
    let mut csv = String::from("time,q_s,v_s\n");
    for k in 0..=n {
        let t = exp.time(k);
        csv.push_str(&format!("{t:e},{:e},{:e}\n", floor.q(t), floor.v(t)));
    }
    std::fs::write(&input, csv).unwrap();
    let output = dir.join("fmpy.csv");
    run_command(
        Command::new(python())
            .arg(python_script("fmpy_simulate.py"))
            .arg(fmu_path("SeatPlant"))
            .arg(&input)
            .arg(&output)
            .arg(stop.to_string())
            .arg(step.to_string())
            .arg("a_1,r,p_as")
            .arg("bodyMass=98.0"),
    );
    let (names, cols) = read_csv(&output);
    let col = |name: &str| &cols[names.iter().position(|n| n == name).unwrap()];

    let mut inst = integration_tests::instance(&fmu, "master");
    let ours = exp
        .inputs(&["q_s", "v_s"])
        .outputs(&["a_1", "r", "p_as"])
        .run(&mut inst, floor.input())
        .unwrap();
    assert_eq!(col("time").len(), ours.time.len(), "number of samples");
    for (a, b) in col("time").iter().zip(&ours.time) {
        assert!((a - b).abs() < 1e-9, "time {a} vs {b}");
    }
    for name in ["a_1", "r", "p_as"] {
        let theirs = col(name);
        let mine = ours.column(name).unwrap();
        let scale = mine.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let worst = theirs
            .iter()
            .zip(mine)
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        println!("{name}: largest difference fmpy - master {worst:e} (scale {scale:e})");
        assert!(
            worst <= 1e-9 * scale,
            "{name} differs by {worst} (scale {scale})"
        );
    }
    assert!(
        ours.column("a_1").unwrap().iter().any(|a| a.abs() > 0.1),
        "the seat moved"
    );
}

#[test]
fn fmpy_simulate_fmu_of_the_passive_seat_on_an_excitation_csv_matches_the_system() {
    // What a user of fmpy without SSP does: the floor from `seatsim excitation` as a CSV input,
    // SeatPlant with the passive system's parameter set as start values, held inputs.
    let dir = scratch_dir("fmpy_csv_floor");
    let floor = integration_tests::em5_floor(&dir);
    let parameters = xtask::calibrated_parameters("passive").unwrap();
    let mut start_values: Vec<String> = with_prefix(parameters, "seat.")
        .into_iter()
        .filter(|(name, _)| name != "bodyMass")
        .map(|(name, value)| format!("{name}={}", value.as_f64()))
        .collect();
    assert!(
        start_values.iter().any(|s| s.starts_with("c_d=")),
        "{start_values:?}"
    );
    start_values.push("bodyMass=98.0".into());
    let output = dir.join("fmpy.csv");
    run_command(
        Command::new(python())
            .arg(python_script("fmpy_simulate.py"))
            .arg(fmu_path("SeatPlant"))
            .arg(&floor)
            .arg(&output)
            .args(["20.0", "0.001", "a_1,r"])
            .args(&start_values),
    );
    let (names, cols) = read_csv(&output);
    let col = |name: &str| &cols[names.iter().position(|n| n == name).unwrap()];
    let (fnames, fcols) = read_csv(&floor);
    let a_s = &fcols[fnames.iter().position(|n| n == "a_s").unwrap()];
    assert_eq!(a_s.len(), col("time").len());
    let i0 = 2000; // from 2 s on
    let fmpy_tfe = seat_criteria::tfe(&col("a_1")[i0..], &a_s[i0..]);
    let fmpy_s_tz = seat_criteria::s_tz(&col("r")[i0..]);

    let mut ssp =
        fmi_master::SspSystem::open(xtask::default_out_dir().join("passive.ssp")).unwrap();
    ssp.system
        .parameter("seat", "bodyMass", fmi_master::Value::Real(98.0))
        .unwrap();
    let rec = ssp
        .system
        .run(0.0, 20.0, 1e-3, &["floor.a_s", "seat.a_1", "seat.r"])
        .unwrap();
    let c = |n: &str| &rec.column(n).unwrap()[i0..];
    let (tfe, s_tz) = (
        seat_criteria::tfe(c("seat.a_1"), c("floor.a_s")),
        seat_criteria::s_tz(c("seat.r")),
    );
    println!(
        "passive, EM5, 98 kg, 20 s: TFE_z fmpy simulate_fmu {fmpy_tfe:.5}, system {tfe:.5}; s_tz {:.2} / {:.2} mm",
        1e3 * fmpy_s_tz,
        1e3 * s_tz
    );
    assert!((fmpy_tfe / tfe - 1.0).abs() < 0.005, "{fmpy_tfe} vs {tfe}");
    assert!((fmpy_s_tz - s_tz).abs() < 1e-3, "{fmpy_s_tz} vs {s_tz}");
}

/// The parameters of an .ssv text whose names start with `prefix`, named without it.
fn ssv_parameters(text: &str, prefix: &str) -> Vec<(String, Value)> {
    with_prefix(ParameterSet::parse(text).unwrap(), prefix)
}

/// The parameters of `set` whose names start with `prefix`, named without it.
fn with_prefix(set: ParameterSet, prefix: &str) -> Vec<(String, Value)> {
    set.parameters
        .into_iter()
        .filter_map(|(name, value)| Some((name.strip_prefix(prefix)?.to_owned(), value)))
        .collect()
}

#[test]
fn seat_plant_ships_the_calibrated_seat_of_every_kind() {
    let read = |archive: &std::path::Path, entry: &str| -> String {
        let mut z = zip::ZipArchive::new(std::fs::File::open(archive).unwrap()).unwrap();
        let mut text = String::new();
        std::io::Read::read_to_string(&mut z.by_name(entry).unwrap(), &mut text).unwrap();
        text
    };
    let plant = fmu_path("SeatPlant");
    for kind in ["passive", "semi-active", "active"] {
        let shipped = ssv_parameters(&read(&plant, &format!("resources/{kind}.ssv")), "");
        let ssp = xtask::default_out_dir().join(format!("{kind}.ssp"));
        let system = ssv_parameters(&read(&ssp, "resources/parameters.ssv"), "seat.");
        assert_eq!(
            shipped, system,
            "{kind}: the FMU's set is not the system's seat"
        );
        assert!(shipped.len() >= 5, "{kind}: {shipped:?}");
    }
    // SeatPlant alone in simulate_fmu, driven by the CSV of `seatsim excitation`, with
    // resources/passive.ssv and with no start values at all (its defaults are the calibrated
    // passive seat), is the passive system as a plain master runs it (inputs held, set once
    // before each step).
    let dir = scratch_dir("fmpy_plant_ssv");
    let floor = integration_tests::em5_floor(&dir);
    let (_, floor_cols) = read_csv(&floor);
    let a_s = &floor_cols[3];
    let mut ssp = integration_tests::open_ssp("passive");
    ssp.system.coupling = fmi_master::Coupling::Plain;
    let rec = ssp
        .system
        .run(0.0, 20.0, 1e-3, &["floor.a_s", "seat.a_1", "seat.r"])
        .unwrap();
    let ours = integration_tests::settled_record_criteria(&rec);
    let mut records = Vec::new();
    for (set, says) in [
        ("passive", "start values from resources/passive.ssv"),
        ("defaults", "the FMU's defaults"),
    ] {
        let out = dir.join(format!("plant-{set}.csv"));
        let printed = run_command(
            Command::new(python())
                .arg(python_script("fmpy_plant_ssv.py"))
                .arg(&plant)
                .arg(set)
                .arg(&floor)
                .arg("20")
                .arg(&out),
        );
        assert!(printed.contains(says), "{printed}");
        let (names, cols) = read_csv(&out);
        let col = |n: &str| cols[names.iter().position(|x| x == n).unwrap()].clone();
        assert_eq!(col("time").len(), 20_001, "{set}: a whole run");
        let theirs = integration_tests::settled_criteria(
            &col("time"),
            &a_s[..col("time").len()],
            &col("a_1"),
            &col("r"),
        );
        println!(
            "passive, EM5, 75 kg, 20 s: TFE_z simulate_fmu ({set}) {:.6}, system (plain) {:.6} (relative difference {:.1e}); s_tz {:.3} / {:.3} mm",
            theirs.0, ours.0, theirs.0 / ours.0 - 1.0, 1e3 * theirs.1, 1e3 * ours.1
        );
        // Measured: the same bits (the CSV carries every digit, and both hold the inputs).
        assert!(
            (theirs.0 / ours.0 - 1.0).abs() < 1e-12,
            "{set}: {theirs:?} vs {ours:?}"
        );
        assert!(
            (theirs.1 - ours.1).abs() < 1e-12,
            "{set}: {theirs:?} vs {ours:?}"
        );
        records.push((col("a_1"), col("r")));
    }
    assert!(
        records[0] == records[1],
        "the defaults are not resources/passive.ssv"
    );
}

/// `cargo xtask cross-check`'s tree (the FMI Cross-Check layout of the eight FMUs) passes
/// fmpy's own validator with 0 problems, and fmpy `simulate_fmu` reproduces every `_ref.csv`
/// from its `_in.csv` and `_ref.opt`: within the rules' band, and measured to the bit (the
/// reference is the Rust master's run of the FMU alone, driven as fmpy drives it).
#[test]
fn the_cross_check_tree_validates_and_fmpy_reproduces_every_reference() {
    let tree = integration_tests::scratch_dir("cross_check");
    let dirs = xtask::cross_check::write_tree(&integration_tests::fmu_dir(), &tree).unwrap();
    assert_eq!(dirs.len(), xtask::FMUS.len());
    for (case, dir) in xtask::cross_check::CASES.iter().zip(&dirs) {
        for suffix in [".fmu", "_ref.csv", "_ref.opt"] {
            assert!(dir.join(format!("{}{suffix}", case.model)).is_file());
        }
        assert_eq!(
            dir.join(format!("{}_in.csv", case.model)).is_file(),
            !case.inputs.is_empty()
        );
        assert!(dir.join("ReadMe.md").is_file() && dir.join("LICENSE.txt").is_file());
    }
    let printed = fmpy_cross_check(&tree);
    assert!(
        printed.contains(&format!(
            "validated {} FMUs and 0 results, 0 problems",
            xtask::FMUS.len()
        )),
        "{printed}"
    );
    for case in xtask::cross_check::CASES {
        let line = format!("{}: ok, largest deviation 0 of the range", case.model);
        assert!(printed.contains(&line), "{printed}");
    }
}

/// The import direction of the FMI Cross-Check rules: the Rust master's result for an FMU of
/// another tool (HarnessProbe, the C test FMU) in `results/2.0/cs/linux64/<tool>/<version>/
/// <exporter>/<version>/<Model>/`, against the exporter's reference (here analytic: y' = u
/// held over each step, u = t, so y(t_k) = h^2 k (k - 1) / 2), validated by fmpy's validator.
#[test]
fn the_rust_master_s_result_for_the_probe_validates_in_the_cross_check_layout() {
    let tree = integration_tests::scratch_dir("cross_check_import");
    let (exporter, version, model) = ("HarnessProbe-C", "1.0", "HarnessProbe");
    let fmus = tree
        .join("fmus/2.0/cs/linux64")
        .join(exporter)
        .join(version)
        .join(model);
    let results = tree
        .join("results/2.0/cs/linux64")
        .join(xtask::cross_check::TOOL)
        .join(xtask::cross_check::VERSION)
        .join(exporter)
        .join(version)
        .join(model);
    for d in [&fmus, &results] {
        std::fs::create_dir_all(d).unwrap();
    }
    let write = |p: std::path::PathBuf, text: &str| std::fs::write(p, text).unwrap();
    let fmu = fmus.join(format!("{model}.fmu"));
    std::fs::copy(integration_tests::probe_fmu(), &fmu).unwrap();
    let (h, n) = (0.01, 200usize);
    let t = |k: usize| k as f64 * h;
    let rows = |f: &dyn Fn(usize) -> f64, name: &str| {
        let mut s = format!("time,{name}\n");
        for k in 0..=n {
            s += &format!("{},{}\n", t(k), f(k));
        }
        s
    };
    let input = rows(&t, "u");
    write(fmus.join(format!("{model}_in.csv")), &input);
    let exact = |k: usize| h * h * (k * k.saturating_sub(1)) as f64 / 2.0;
    write(fmus.join(format!("{model}_ref.csv")), &rows(&exact, "y"));
    let opt = format!(
        "StartTime,0\nStopTime,{}\nStepSize,{h}\nRelTol,1e-4\n",
        t(n)
    );
    write(fmus.join(format!("{model}_ref.opt")), &opt);
    write(
        fmus.join("ReadMe.md"),
        "HarnessProbe, the C test FMU of tests/fmus/probe.\n",
    );
    write(fmus.join("LICENSE.txt"), "MIT OR Apache-2.0\n");

    // The Rust master, as `seatsim simulate --input` drives an FMU.
    let fmu_file = fmi_master::Fmu::open(&fmu).unwrap();
    let mut inst = fmi_master::Instance::new(&fmu_file, "probe", false).unwrap();
    let mut exp = Experiment::new(t(n), h);
    exp.outputs = vec!["y".into()];
    let table = fmi_master::InputTable::from_csv(&input, &fmu_file.description).unwrap();
    let (rec, result) = exp.run_table_keep(&mut inst, &table);
    result.unwrap();
    let rec = rec.unwrap();
    let y = rec.column("y").unwrap();
    assert_eq!(rec.time.len(), n + 1);
    for (k, y) in y.iter().enumerate() {
        assert!(
            (y - exact(k)).abs() < 1e-12,
            "t = {}: {y} vs {}",
            t(k),
            exact(k)
        );
    }
    let mut out = "time,y\n".to_owned();
    for (t, y) in rec.time.iter().zip(y) {
        out += &format!("{t},{y}\n");
    }
    write(results.join(format!("{model}_out.csv")), &out);
    write(results.join("passed"), "");
    write(
        results.join("ReadMe.md"),
        "Run by the Rust master (fmi-master).\n",
    );

    let printed = fmpy_cross_check(&tree);
    assert!(
        printed.contains("validated 1 FMUs and 1 results, 0 problems"),
        "{printed}"
    );
    assert!(printed.contains("HarnessProbe: ok"), "{printed}");
}

/// tests/python/cross_check.py on the tree at `tree`: fmpy's validator, then each reference
/// reproduced with fmpy.
fn fmpy_cross_check(tree: &std::path::Path) -> String {
    integration_tests::run_command(
        std::process::Command::new(integration_tests::python())
            .arg(integration_tests::python_script("cross_check.py"))
            .arg(tree),
    )
}
