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
    for name in [
        "passive",
        "semi-active",
        "active",
        "cabin-passive",
        "cabin-semi-active",
        "cabin-active",
    ] {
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
