//! Defaults that give the right answer (issue 26): a system's step comes from the system, a
//! step longer than a controller's sampling is warned about, and a failed run keeps its rows.

use std::process::Command;

use integration_tests::{fmu_dir, scratch_dir, seatsim};

fn simulate(args: &[&str]) -> std::process::Output {
    Command::new(seatsim())
        .arg("simulate")
        .args(args)
        .current_dir(scratch_dir("defaults"))
        .output()
        .unwrap()
}

#[test]
fn every_shipped_system_runs_at_its_own_step_without_step() {
    for name in xtask::SYSTEMS {
        let ssp = fmu_dir().join(format!("{name}.ssp"));
        let ssp = ssp.to_str().unwrap();
        let own = format!("{name}-own.csv");
        let given = format!("{name}-given.csv");
        let out = simulate(&[ssp, "--stop", "3", "--output", &own]);
        let printed = String::from_utf8_lossy(&out.stdout);
        assert!(
            out.status.success(),
            "{name}: {printed}{}",
            String::from_utf8_lossy(&out.stderr)
        );
        assert!(
            printed.contains("step 0.001 (from the SSD's oms:FixedStepMaster annotation)"),
            "{name}: {printed}"
        );
        assert!(!printed.contains("warning"), "{name}: {printed}");
        let out = simulate(&[ssp, "--stop", "3", "--step", "0.001", "--output", &given]);
        assert!(out.status.success());
        let read = |f: &str| std::fs::read_to_string(scratch_dir("defaults").join(f)).unwrap();
        assert_eq!(
            read(&own),
            read(&given),
            "{name}: the system's step is not 1 ms"
        );
        assert_eq!(read(&own).lines().count(), 3002, "{name}");
    }
}

#[test]
fn a_step_longer_than_a_controller_s_sampling_is_warned_about() {
    for (name, warned) in [("semi-active", true), ("active", true), ("passive", false)] {
        let ssp = fmu_dir().join(format!("{name}.ssp"));
        let out = simulate(&[
            ssp.to_str().unwrap(),
            "--stop",
            "1",
            "--step",
            "0.002",
            "--output",
            "long.csv",
        ]);
        let printed = String::from_utf8_lossy(&out.stdout);
        assert!(out.status.success(), "{name}: {printed}");
        assert_eq!(
            printed.contains(
                "warning: the step 0.002 s is longer than control.sampleTime = 0.001 s: control samples once per step instead"
            ),
            warned,
            "{name}: {printed}"
        );
    }
}

#[test]
fn a_failed_run_writes_the_rows_it_has() {
    // A floor 100 times too strong leaves its own velocity range within half a second.
    let ssp = fmu_dir().join("passive.ssp");
    let out = simulate(&[
        ssp.to_str().unwrap(),
        "--stop",
        "5",
        "--set",
        "floor.gain=100",
        "--output",
        "failed.csv",
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(1), "{err}");
    let rows = std::fs::read_to_string(scratch_dir("defaults").join("failed.csv"))
        .unwrap()
        .lines()
        .count()
        - 1;
    assert!(rows > 10 && rows < 5001, "{rows} rows: {err}");
    assert!(
        err.contains(&format!("(the {rows} rows up to t = ")),
        "{err}"
    );
    assert!(err.contains("are in failed.csv)"), "{err}");
}

/// What a compliance checker, a catalogue or a tool vendor does first: each FMU alone, every
/// input at its start value, the DefaultExperiment's start, stop and step. Every FMU runs to
/// the end without an error; the ActiveController, whose p_as input then never is an air spring
/// pressure, says once that p_as is probably not connected.
#[test]
fn every_fmu_runs_alone_on_its_start_values() {
    for id in integration_tests::models() {
        let fmu = fmu_dir().join(format!("{id}.fmu"));
        let out = format!("{id}-alone.csv");
        let run = simulate(&[fmu.to_str().unwrap(), "--out", &out]);
        let err = String::from_utf8_lossy(&run.stderr).into_owned()
            + &String::from_utf8_lossy(&run.stdout);
        assert!(run.status.success(), "{id}: {err}");
        assert!(!err.to_lowercase().contains("error"), "{id}: {err}");
        let rows = std::fs::read_to_string(scratch_dir("defaults").join(&out)).unwrap();
        assert!(
            rows.lines().count() > 100,
            "{id}: {} rows",
            rows.lines().count()
        );
        let p_as_warnings = err.matches("p_as is probably not connected").count();
        assert_eq!(
            p_as_warnings,
            usize::from(id == "ActiveController"),
            "{id}: {err}"
        );
    }
}

/// OMSimulator's input extrapolation passes a first derivative for every Real input, discrete
/// ones (the controllers' seatKind) too. Every FMU takes them: a discrete input's derivative is
/// ignored with one warning naming it, a continuous input's is used as before.
#[test]
fn every_fmu_takes_derivatives_of_every_real_input() {
    use fmi_master::{Causality, VarType, Variability};
    for id in integration_tests::models() {
        let fmu = integration_tests::open(id);
        let inputs: Vec<_> = fmu
            .description
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input && v.ty == VarType::Real)
            .collect();
        let discrete: Vec<&str> = inputs
            .iter()
            .filter(|v| v.variability == Variability::Discrete)
            .map(|v| v.name.as_str())
            .collect();
        let vrs: Vec<u32> = inputs.iter().map(|v| v.value_reference).collect();
        let mut inst = integration_tests::instance(&fmu, "extrapolated");
        inst.setup_experiment(0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.exit_initialization_mode().unwrap();
        for k in 0..20 {
            inst.set_real_input_derivatives(&vrs, &vec![1; vrs.len()], &vec![0.0; vrs.len()])
                .unwrap_or_else(|e| panic!("{id}, step {k}: {e}"));
            inst.do_step(k as f64 * 1e-3, 1e-3)
                .unwrap_or_else(|e| panic!("{id}, step {k}: {e}"));
        }
        let said: Vec<String> = integration_tests::warnings(&inst)
            .into_iter()
            .filter(|w| w.contains("is a discrete input"))
            .collect();
        if discrete.is_empty() {
            assert!(said.is_empty(), "{id}: {said:?}");
        } else {
            assert_eq!(said.len(), 1, "{id}: once, {said:?}");
            assert!(said[0].contains(discrete[0]), "{id}: {said:?}");
        }
        println!("{id}: Real inputs {}, discrete {discrete:?}", vrs.len());
    }
    // The controllers have a discrete input: the test covers the case.
    let semi = integration_tests::open("SemiActiveController");
    assert!(semi
        .description
        .variables
        .iter()
        .any(|v| v.name == "seatKind" && v.variability == Variability::Discrete));
}
