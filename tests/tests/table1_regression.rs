//! The calibrated parameter set reproduces the Table 1 stated in results/ (full duration, the
//! release binaries): every row of results/table1.json, and the agreement line of the report.

use std::process::Command;

use integration_tests::{fmu_path, run_command, scratch_dir, seatsim};

#[test]
fn full_table1_reproduces_the_committed_results() {
    fmu_path("SeatPlant");
    let out = scratch_dir("table1_full");
    let printed = run_command(
        Command::new(seatsim())
            .arg("table1")
            .arg("--fmu-dir")
            .arg(xtask::default_out_dir())
            .arg("--out")
            .arg(&out),
    );
    let load = |p: std::path::PathBuf| -> Vec<serde_json::Value> {
        serde_json::from_str::<serde_json::Value>(&std::fs::read_to_string(&p).unwrap())
            .unwrap()
            .as_array()
            .unwrap()
            .clone()
    };
    let now = load(out.join("table1.json"));
    let committed = load(xtask::workspace_root().join("results").join("table1.json"));
    assert_eq!(now.len(), committed.len());
    for (a, b) in now.iter().zip(&committed) {
        for key in ["suspension", "input", "body_mass_kg"] {
            assert_eq!(a[key], b[key]);
        }
        for key in ["tfe", "s_tz_mm"] {
            let (x, y) = (a[key].as_f64().unwrap(), b[key].as_f64().unwrap());
            assert!(
                (x - y).abs() <= 1e-6 * y.abs(),
                "{} {} {}: {key} {x} vs committed {y}",
                a["suspension"],
                a["input"],
                a["body_mass_kg"]
            );
        }
    }
    let report =
        std::fs::read_to_string(xtask::workspace_root().join("results").join("report.md")).unwrap();
    let line = printed
        .lines()
        .find(|l| l.starts_with("TFE_z within 10 %"))
        .expect("agreement line");
    assert!(
        report.contains(line),
        "the report states another agreement than the run gives: {line}"
    );
}
