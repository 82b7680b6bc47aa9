//! The three seat systems, read from their SSP files and run in the Rust master under each of
//! its couplings, and in fmpy's own SSP master: the same answer everywhere; the controllable
//! seats isolate better than the passive one, the active best, within the stroke.

use fmi_master::{Coupling, SspSystem};
use integration_tests::{
    fmu_dir, fmu_path, open_ssp, python, python_script, run_command, run_ssp, scratch_dir,
    settled_criteria, write_zip, KINDS,
};

/// The same run in two masters: TFE_z and s_tz equal to the last bits the CSV carries
/// (repr, 17 digits).
fn assert_same(what: &str, theirs: (f64, f64), ours: (f64, f64)) {
    assert!(
        (theirs.0 / ours.0 - 1.0).abs() < 1e-12 && (theirs.1 - ours.1).abs() < 1e-12,
        "{what}: TFE_z, s_tz {theirs:?} against {ours:?}"
    );
}

/// Another coupling or master against our default: TFE_z within 0.3 %, s_tz within 0.3 mm
/// (measured at most 0.22 % and 0.17 mm over the couplings, 40 s; 0.12 % and 0.04 mm for
/// fmpy and libcosim, 20 s).
fn assert_agrees(what: &str, theirs: (f64, f64), ours: (f64, f64)) {
    assert!(
        (theirs.0 / ours.0 - 1.0).abs() < 0.003 && (theirs.1 - ours.1).abs() < 3e-4,
        "{what}: TFE_z, s_tz {theirs:?} against ours {ours:?}"
    );
}

#[test]
fn the_system_files_name_their_systems_as_every_tool_accepts() {
    for kind in KINDS {
        let ssp = open_ssp(kind);
        assert_eq!(ssp.name, format!("{}_seat", kind.replace('-', "_")));
        assert_eq!(ssp.experiment.stop_time, Some(180.0));
    }
}

#[test]
fn controllable_seats_isolate_better_em5_both_masses() {
    for mass in [55.0, 98.0] {
        let results: Vec<(f64, f64)> = KINDS
            .iter()
            .map(|k| run_ssp(k, 5, mass, 120.0, 1e-3, Coupling::Propagating))
            .collect();
        for (k, (tfe, s)) in KINDS.iter().zip(&results) {
            println!(
                "EM5, {mass} kg, {k}: TFE_z {tfe:.3}, s_tz {:.1} mm",
                1e3 * s
            );
            assert!(
                *s < 0.1,
                "{k}, {mass} kg: s_tz {s} m exceeds the 100 mm stroke"
            );
        }
        let (p, sa, a) = (results[0].0, results[1].0, results[2].0);
        assert!(
            sa < p,
            "{mass} kg: semi-active {sa} is not below passive {p}"
        );
        assert!(
            a < sa,
            "{mass} kg: active {a} is not below semi-active {sa}"
        );
    }
}

#[test]
fn every_coupling_gives_the_same_answer() {
    // Held inputs and no propagation (most masters), stepping everything before copying all
    // outputs at once (fmpy's simulate_ssp), and OMSimulator's input extrapolation (a trial
    // step for every input's derivative), against our default (assert_agrees), on the most
    // sensitive inputs of each seat.
    for kind in KINDS {
        for (class, mass) in [(5, 55.0), (6, 98.0)] {
            let ours = run_ssp(kind, class, mass, 40.0, 1e-3, Coupling::Propagating);
            for coupling in [
                Coupling::Plain,
                Coupling::PlainStepFirst,
                Coupling::Extrapolating,
            ] {
                let other = run_ssp(kind, class, mass, 40.0, 1e-3, coupling);
                println!(
                    "{kind}, EM{class}, {mass} kg: TFE_z {:.5} default, {:.5} {}; s_tz {:.2} / {:.2} mm",
                    ours.0,
                    other.0,
                    coupling.name(),
                    1e3 * ours.1,
                    1e3 * other.1
                );
                let what = format!("{kind}, EM{class}, {mass} kg, {}", coupling.name());
                assert_agrees(&what, other, ours);
            }
        }
    }
}

#[test]
fn held_inputs_converge_in_the_step() {
    // Plain coupling (no derivatives): the plant reconstructs the floor from the held inputs.
    for (kind, class) in [("passive", 5), ("semi-active", 6), ("active", 5)] {
        let tfe: Vec<f64> = [1e-3, 5e-4, 2.5e-4]
            .iter()
            .map(|&h| run_ssp(kind, class, 98.0, 30.0, h, Coupling::Plain).0)
            .collect();
        println!(
            "{kind}, EM{class}, 98 kg, plain: TFE_z {:.5} (1 ms), {:.5} (0.5 ms), {:.5} (0.25 ms)",
            tfe[0], tfe[1], tfe[2]
        );
        let (d1, d2) = ((tfe[0] / tfe[2] - 1.0).abs(), (tfe[1] / tfe[2] - 1.0).abs());
        // Measured d1 at most 0.41 % (semi-active), d2 at most 0.03 % (passive). Held inputs
        // without reconstruction were 4-12 % off at 1 ms.
        assert!(d1 < 0.005 && d2 < 0.001, "{kind}: {tfe:?}");
        // Halving the step at least halves the error (measured d2 / d1 0.22 passive, 0.03
        // semi-active, 0.05 active).
        assert!(d2 < 0.5 * d1, "{kind}: no convergence {tfe:?}");
    }
}

/// Runs `ssp` through another master's own SSP loader (a script of tests/python), 20 s at
/// 1 ms, EM5, `mass`; returns its criteria after checking that the plant ran as `kind`.
fn other_master(script: &str, kind: &str, mass: f64) -> (f64, f64) {
    let ssp = xtask::default_out_dir().join(format!("{kind}.ssp"));
    fmu_path("SeatPlant");
    let out = scratch_dir("other_masters").join(format!("{script}_{kind}_{mass}.csv"));
    run_command(
        std::process::Command::new(python())
            .arg(python_script(script))
            .arg(&ssp)
            .arg(&out)
            .args(["20", "0.001", &format!("seat.bodyMass={mass}")]),
    );
    let mut reader = csv::Reader::from_path(&out).unwrap();
    let rows: Vec<Vec<f64>> = reader
        .records()
        .map(|r| r.unwrap().iter().map(|x| x.parse().unwrap()).collect())
        .collect();
    assert_eq!(rows.len(), 20_000, "{script}, {kind}");
    let col = |i: usize| rows.iter().map(|r| r[i]).collect::<Vec<f64>>();
    let code = (KINDS.iter().position(|k| *k == kind).unwrap() + 1) as f64;
    assert!(
        col(4).iter().all(|&k| k == code),
        "{script}: {kind} ran another seat kind"
    );
    settled_criteria(&col(0), &col(1), &col(2), &col(3))
}

#[test]
fn simulate_ssp_without_the_parameter_set_runs_the_fmu_defaults_and_says_so() {
    // A user who forgets parameter_set= gets the FMUs' defaults: for the passive system that
    // is the calibrated passive seat, the same numbers as with the set; for a controllable
    // system a passive plant under the controller, which warns naming suspension, and the
    // recorded seat.seatKind shows it.
    fmu_path("SeatPlant");
    let dir = scratch_dir("other_masters");
    let run = |kind: &str, set: bool| {
        let out = dir.join(format!("no_set_{kind}_{set}.csv"));
        let mut cmd = std::process::Command::new(python());
        cmd.arg(python_script("fmpy_ssp.py"))
            .arg(xtask::default_out_dir().join(format!("{kind}.ssp")))
            .arg(&out)
            .args(["5", "0.001"]);
        if !set {
            cmd.arg("--no-parameter-set");
        }
        let printed = run_command(&mut cmd);
        let mut reader = csv::Reader::from_path(&out).unwrap();
        let rows: Vec<Vec<f64>> = reader
            .records()
            .map(|r| r.unwrap().iter().map(|x| x.parse().unwrap()).collect())
            .collect();
        assert_eq!(rows.len(), 5000, "{kind}");
        (printed, rows)
    };
    let (quiet, with_set) = run("passive", true);
    let (_, without) = run("passive", false);
    assert!(
        without == with_set,
        "passive.ssp without its set is another seat"
    );
    assert!(!quiet.contains("WARNING"), "{quiet}");
    for (kind, code) in [("semi-active", 2), ("active", 3)] {
        let (printed, rows) = run(kind, false);
        assert!(rows.iter().all(|r| r[4] == 1.0), "{kind}: seatKind");
        assert!(
            printed.contains(&format!(
                "seatKind = 1: the plant runs as passive, but this controller drives a {kind} seat"
            )) && printed.contains(&format!("set the plant's suspension = {code}")),
            "{kind}: {printed}"
        );
        let (_, rows) = run(kind, true);
        assert!(
            rows.iter().all(|r| r[4] == code as f64),
            "{kind}: seatKind with the set"
        );
    }
}

#[test]
fn fmpy_simulate_ssp_runs_every_system_like_the_rust_master() {
    for kind in KINDS {
        for mass in [55.0, 98.0] {
            let fmpy = other_master("fmpy_ssp.py", kind, mass);
            let ours = run_ssp(kind, 5, mass, 20.0, 1e-3, Coupling::Propagating);
            let same_way = run_ssp(kind, 5, mass, 20.0, 1e-3, Coupling::PlainStepFirst);
            println!(
                "{kind}, EM5, {mass} kg, 20 s: TFE_z fmpy simulate_ssp {:.5}, ours {:.5} (plain-step-first {:.5}); s_tz {:.2} / {:.2} mm",
                fmpy.0,
                ours.0,
                same_way.0,
                1e3 * fmpy.1,
                1e3 * ours.1
            );
            // The same loop as fmpy's: the same numbers, TFE_z and s_tz.
            assert_same(&format!("fmpy, {kind}, {mass} kg"), fmpy, same_way);
            assert_agrees(&format!("fmpy, {kind}, {mass} kg"), fmpy, ours);
        }
    }
}

#[test]
fn libcosim_runs_every_system_like_the_rust_master() {
    // A production C++ master (libcosim, through libcosimpy) with its own SSP loader, which
    // reads the components' bindings and holds the inputs over each step.
    for kind in KINDS {
        for mass in [55.0, 98.0] {
            let cosim = other_master("libcosim_ssp.py", kind, mass);
            let ours = run_ssp(kind, 5, mass, 20.0, 1e-3, Coupling::Propagating);
            let same_way = run_ssp(kind, 5, mass, 20.0, 1e-3, Coupling::PlainStepFirst);
            println!(
                "{kind}, EM5, {mass} kg, 20 s: TFE_z libcosim {:.5}, ours {:.5} (plain-step-first {:.5}); s_tz {:.2} / {:.2} mm",
                cosim.0,
                ours.0,
                same_way.0,
                1e3 * cosim.1,
                1e3 * ours.1
            );
            // libcosim holds the inputs and transfers after the steps, as plain-step-first.
            assert_same(&format!("libcosim, {kind}, {mass} kg"), cosim, same_way);
            assert_agrees(&format!("libcosim, {kind}, {mass} kg"), cosim, ours);
        }
    }
}

#[test]
fn an_ssp_file_that_asks_for_unsupported_features_is_refused() {
    fmu_path("SeatPlant");
    let dir = scratch_dir("ssp");
    let ssd =
        std::fs::read_to_string(xtask::workspace_root().join("ssp").join("passive.ssd")).unwrap();
    let write = |name: &str, ssd: &str, ssv: bool| {
        let path = dir.join(name);
        let mut entries = vec![("SystemStructure.ssd".to_owned(), ssd.as_bytes().to_vec())];
        if ssv {
            let set = xtask::calibrated_parameters("passive").unwrap();
            entries.push((
                xtask::PARAMETER_SET.to_owned(),
                set.to_document().into_bytes(),
            ));
        }
        for fmu in ["SeatExcitation", "SeatPlant"] {
            entries.push((
                format!("resources/{fmu}.fmu"),
                std::fs::read(fmu_path(fmu)).unwrap(),
            ));
        }
        write_zip(&path, entries);
        SspSystem::open(&path).err().map(|e| e.to_string())
    };
    assert_eq!(write("plain.ssp", &ssd, true), None);
    let mapped = ssd.replace(
        "source=\"resources/parameters.ssv\"/>",
        "source=\"resources/parameters.ssv\"><ssd:ParameterMapping source=\"m.ssm\"/></ssd:ParameterBinding>",
    );
    let e = write("mapped.ssp", &mapped, true).expect("refused");
    assert!(e.contains("parameter mappings"), "{e}");
    let e = write("missing.ssp", &ssd, false).expect("refused");
    assert!(
        e.contains("the parameter file \"resources/parameters.ssv\" is not in the archive"),
        "{e}"
    );
}

#[test]
fn fmpy_runs_the_semi_active_closed_loop_like_the_rust_master() {
    let out = scratch_dir("ssp").join("fmpy_semi_active.csv");
    run_command(
        integration_tests::fmpy_seat_example()
            .args([
                "--kind",
                "semi-active",
                "--mass",
                "98",
                "--stop",
                "30",
                "--out",
            ])
            .arg(&out)
            .arg("--ssp")
            .arg(xtask::default_out_dir().join("semi-active.ssp")),
    );
    let mut reader = csv::Reader::from_path(&out).unwrap();
    let rows: Vec<Vec<f64>> = reader
        .records()
        .map(|r| r.unwrap().iter().map(|x| x.parse().unwrap()).collect())
        .collect();
    let col = |i: usize| rows.iter().map(|r| r[i]).collect::<Vec<f64>>();
    let fmpy = settled_criteria(&col(0), &col(1), &col(2), &col(3));
    let ours = run_ssp("semi-active", 5, 98.0, 30.0, 1e-3, Coupling::Propagating);
    println!(
        "semi-active, EM5, 98 kg, 30 s: TFE_z fmpy loop {:.5}, Rust master {:.5}",
        fmpy.0, ours.0
    );
    assert!(
        (fmpy.0 / ours.0 - 1.0).abs() < 1e-9,
        "fmpy {fmpy:?} vs master {ours:?}"
    );
}

#[test]
fn gauss_seidel_stepping_converges_to_the_jacobi_result() {
    fmu_path("SeatPlant");
    // Under Gauss-Seidel the plant holds the floor at t + h over [t, t + h] and the
    // controller samples the plant at t + h; both converge together.
    // The specification's seat (seat_system): this is about the stepping, not the calibration.
    let run = |stepping: fmi_master::Stepping, h: f64| {
        let mut sys = integration_tests::seat_system("semi-active", 75.0, 5, 1);
        sys.stepping = stepping;
        integration_tests::criteria(
            &sys.run(0.0, 20.0, h, &["floor.a_s", "seat.a_1", "seat.r"])
                .unwrap(),
        )
        .0
    };
    use fmi_master::Stepping::{GaussSeidel, Jacobi};
    let gap = |h: f64| (run(GaussSeidel, h) / run(Jacobi, h) - 1.0).abs();
    let (coarse, fine) = (gap(1e-3), gap(2.5e-4));
    println!(
        "semi-active, EM5, 75 kg: Gauss-Seidel vs Jacobi TFE_z {:.2} % at 1 ms, {:.2} % at 0.25 ms",
        100.0 * coarse,
        100.0 * fine
    );
    assert!(fine < coarse && coarse < 0.005, "{coarse} then {fine}");
}

#[test]
fn halving_the_communication_step_changes_tfe_by_under_half_a_percent() {
    // The SSP files fix the controllers' sample period at 1 ms, so a finer communication step
    // refines only the coupling; the semi-active seat on EM6 was the most sensitive row.
    let coarse = run_ssp("semi-active", 6, 98.0, 40.0, 1e-3, Coupling::Propagating).0;
    let fine = run_ssp("semi-active", 6, 98.0, 40.0, 5e-4, Coupling::Propagating).0;
    println!("semi-active, EM6, 98 kg, 40 s: TFE_z {coarse:.5} at 1 ms, {fine:.5} at 0.5 ms");
    assert!((fine / coarse - 1.0).abs() < 0.005, "{coarse} vs {fine}");
}

#[test]
fn the_fmpy_example_runs_the_calibrated_seat_by_default_and_says_so() {
    // No --ssp: the kind's calibrated system, evaluated from the settle time as seatsim does,
    // so that it prints the README's row; --fmu-defaults says it runs the FMUs' defaults.
    let readme = std::fs::read_to_string(xtask::workspace_root().join("README.md")).unwrap();
    let row = readme
        .lines()
        .find(|l| l.starts_with("| fmpy, `examples/fmpy_seat.py`"))
        .expect("the README's fmpy example row");
    for (kind, col) in [("passive", 0), ("active", 5)] {
        let mass = if col % 2 == 0 { "55" } else { "98" };
        let printed = run_command(
            integration_tests::fmpy_seat_example()
                .args(["--kind", kind, "--mass", mass, "--stop", "120"]),
        );
        assert!(
            printed.contains(&format!(
                "parameters: {}",
                xtask::default_out_dir()
                    .join(format!("{kind}.ssp"))
                    .display()
            )),
            "{printed}"
        );
        let ours = run_ssp(
            kind,
            5,
            mass.parse().unwrap(),
            120.0,
            1e-3,
            Coupling::Propagating,
        );
        let figure = format!("{:.4} / {:.1}", ours.0, 1e3 * ours.1);
        assert!(
            printed.contains(&format!(
                "TFE_z {:.4}  s_tz {:.1} mm  (from t = 2 s)",
                ours.0,
                1e3 * ours.1
            )),
            "{kind}: fmpy {printed} vs the Rust master {figure}"
        );
        let cell = row.split('|').nth(2 + col).unwrap().trim();
        assert_eq!(cell, figure, "{kind}, {mass} kg: the README's row");
    }
    let printed =
        run_command(integration_tests::fmpy_seat_example().args(["--fmu-defaults", "--stop", "3"]));
    assert!(
        printed.contains(
            "parameters: the FMUs' defaults (the calibrated passive plant, the specification's controllers)"
        ),
        "{printed}"
    );
}

/// Every shipped system carries OMSimulator's result settings on its DefaultExperiment, where
/// OMSimulator's importer looks for them (`ssd:Annotations/ssc:Annotation[@type =
/// "org.openmodelica"]/oms:Annotations/oms:SimulationInformation`; without them it warns
/// "Wrong/deprecated content detected"), and the other readers skip it as SSP requires: fmpy's
/// `read_ssd` (which reads no DefaultExperiment) reads the system, libcosim instantiates it at
/// its start time, and our master reads the experiment, 0 to 180 s.
#[test]
fn the_omsimulator_annotation_on_the_default_experiment_is_there_and_ignored_elsewhere() {
    let script = r#"
import sys, zipfile
import xml.etree.ElementTree as ET
from fmpy.ssp.ssd import read_ssd
from libcosimpy.CosimExecution import CosimExecution
from libcosimpy.CosimLogging import CosimLogLevel, log_output_level
log_output_level(CosimLogLevel.WARNING)
NS = {"ssd": "http://ssp-standard.org/SSP1/SystemStructureDescription",
      "ssc": "http://ssp-standard.org/SSP1/SystemStructureCommon",
      "oms": "https://raw.githubusercontent.com/OpenModelica/OMSimulator/master/schema/oms.xsd"}
for path in sys.argv[1:]:
    root = ET.fromstring(zipfile.ZipFile(path).read("SystemStructure.ssd"))
    exp = root.find("ssd:DefaultExperiment", NS)
    info = exp.find("ssd:Annotations/ssc:Annotation[@type='org.openmodelica']/"
                    "oms:Annotations/oms:SimulationInformation", NS)
    ssd = read_ssd(path)
    ex = CosimExecution.from_ssp_file(ssp_path=path, step_size=1_000_000)
    print(path.split("/")[-1], info.get("resultFile"), info.get("bufferSize"),
          len(ssd.system.elements), len(ssd.system.connections),
          ex.status().current_time if ex is not None else "libcosim failed")
"#;
    let names = xtask::SYSTEMS;
    let paths: Vec<String> = names
        .iter()
        .map(|n| fmu_dir().join(format!("{n}.ssp")).display().to_string())
        .collect();
    let printed = run_command(
        std::process::Command::new(python())
            .arg("-c")
            .arg(script)
            .args(&paths),
    );
    for (name, path) in names.iter().zip(&paths) {
        let line = printed
            .lines()
            .find(|l| l.starts_with(&format!("{name}.ssp ")))
            .unwrap_or_else(|| panic!("{printed}"));
        let system = name.replace('-', "_");
        let ours = fmi_master::SspArchive::open(path)
            .unwrap()
            .instantiate()
            .unwrap();
        let components = ours.system.component_names().len().to_string();
        let resultfile = format!("{system}_seat_res.mat");
        let fields: Vec<&str> = line.split(' ').collect();
        assert_eq!(
            [fields[1], fields[2], fields[3], fields[5]],
            [resultfile.as_str(), "10", components.as_str(), "0"],
            "{printed}"
        );
        assert!(fields[4].parse::<usize>().unwrap() > 0, "{printed}");
        assert_eq!(
            (ours.experiment.start_time, ours.experiment.stop_time),
            (0.0, Some(180.0)),
            "{name}"
        );
    }
}
