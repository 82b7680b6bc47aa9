//! The calibrated parameter set reproduces the Table 1 stated in results/ (full duration, the
//! release binaries): every row of results/table1.json, and the agreement line of the report.

use std::process::Command;

use integration_tests::{fmu_path, run_command, scratch_dir, seatsim};

/// The rows of a table1.json.
fn load(p: std::path::PathBuf) -> Vec<serde_json::Value> {
    serde_json::from_str::<serde_json::Value>(&std::fs::read_to_string(&p).unwrap())
        .unwrap()
        .as_array()
        .unwrap()
        .clone()
}

/// Runs `seatsim <command>` on the packaged systems at full length, writing into a scratch
/// directory `name`; returns what it printed and that directory.
fn full_run(command: &str, name: &str, extra: &[&str]) -> (String, std::path::PathBuf) {
    fmu_path("SeatPlant");
    let out = scratch_dir(name);
    let printed = run_command(
        Command::new(seatsim())
            .arg(command)
            .arg("--fmu-dir")
            .arg(xtask::default_out_dir())
            .arg("--out")
            .arg(&out)
            .args(extra),
    );
    (printed, out)
}

#[test]
fn full_table1_reproduces_the_committed_results() {
    let (printed, out) = full_run("table1", "table1_full", &[]);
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

/// The accuracy target of the automatic internal step: every committed row within 0.1 % TFE_z
/// and 0.2 mm s_tz of the same row with the plant's internalStep fixed at 1e-5 s.
#[test]
fn every_committed_row_is_within_the_accuracy_target_of_a_fine_internal_step() {
    let (_, out) = full_run(
        "table1",
        "table1_fine",
        &["--set", "seat.internalStep=1e-5"],
    );
    let fine = load(out.join("table1.json"));
    let committed = load(xtask::workspace_root().join("results").join("table1.json"));
    assert_eq!(fine.len(), committed.len());
    for (f, c) in fine.iter().zip(&committed) {
        let get = |r: &serde_json::Value, k: &str| r[k].as_f64().unwrap();
        let dt = get(c, "tfe") / get(f, "tfe") - 1.0;
        let ds = get(c, "s_tz_mm") - get(f, "s_tz_mm");
        assert!(
            dt.abs() <= 1e-3 && ds.abs() <= 0.2,
            "{} {} {}: TFE_z {:+.4} %, s_tz {:+.3} mm against internalStep = 1e-5 s",
            c["suspension"],
            c["input"],
            c["body_mass_kg"],
            100.0 * dt,
            ds
        );
    }
}

/// The committed report states the Fig. 8 checks and peaks a fresh full-length run gives.
#[test]
fn the_committed_fig8_checks_are_those_of_a_fresh_run() {
    let (printed, _) = full_run("transmissibility", "fig8_full", &[]);
    let report =
        std::fs::read_to_string(xtask::workspace_root().join("results").join("report.md")).unwrap();
    let judged: Vec<&str> = printed
        .lines()
        .filter(|l| l.contains(": holds (") || l.contains(": does not hold ("))
        .collect();
    assert_eq!(judged.len(), 8, "{printed}");
    for line in judged {
        // "55 kg, <statement>: holds (<measured>)" is a row "| 55 kg | <statement> | <measured> | yes |".
        let (cut, verdict) = match line.find(": holds (") {
            Some(i) => (i, ": holds ("),
            None => (line.find(": does not hold (").unwrap(), ": does not hold ("),
        };
        let (head, measured) = (&line[..cut], &line[cut + verdict.len()..]);
        let (mass, what) = head.split_once(", ").unwrap();
        let holds = verdict == ": holds (";
        let measured = measured.strip_suffix(')').unwrap();
        let cell = |s: &str| s.replace('|', "\\|");
        let row = format!(
            "| {mass} | {} | {} | {} |",
            cell(what),
            cell(measured),
            if holds { "yes" } else { "no" }
        );
        assert!(report.contains(&row), "the report lacks {row}");
    }
    // And the peaks of every curve, in the 0.2 Hz and the 0.05 Hz bins: "<curve>: peak <h> at
    // <f> Hz, in 0.05 Hz bins <text>; ..." is a row "| <curve> | <h> | <f> Hz | <text> |".
    let mut peaks = 0;
    for line in printed.lines().filter(|l| l.contains(" Hz bins ")) {
        let (curve, rest) = line.trim_start().split_once(": peak ").unwrap();
        let (coarse, rest) = rest.split_once(", in 0.05 Hz bins ").unwrap();
        let (h, f) = coarse.split_once(" at ").unwrap();
        let fine = rest.split_once("; mean").unwrap().0;
        let row = format!("| {curve} | {h} | {f} | {fine} |");
        assert!(report.contains(&row), "the report lacks {row}");
        peaks += 1;
    }
    assert_eq!(peaks, 6, "{printed}");
}
