//! The command-line tool end to end, on shortened runs (the same code path as the full ones).

use std::process::Command;

use integration_tests::{fmu_dir, run_command, scratch_dir, seatsim};

fn sim_args(duration: &str) -> Vec<String> {
    let dir = fmu_dir().display().to_string();
    ["--fmu-dir", &dir, "--duration", duration, "--settle", "2"]
        .iter()
        .map(|s| s.to_string())
        .collect()
}

/// `seatsim ARGS` (on a short run) fails and its message contains `needle`.
fn refused(args: &[&str], needle: &str) {
    let out = Command::new(seatsim())
        .args(args)
        .args(sim_args("5"))
        .output()
        .unwrap();
    assert!(!out.status.success(), "{args:?} succeeded");
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains(needle), "{args:?}: {err}");
}

#[test]
fn table1_writes_csv_json_and_markdown_for_all_18_rows() {
    let out = scratch_dir("table1");
    let printed = run_command(
        Command::new(seatsim())
            .arg("table1")
            .args(sim_args("12"))
            .arg("--out")
            .arg(&out),
    );
    assert!(printed.contains("| passive | EM3 | 55 |"), "{printed}");
    let json: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(out.join("table1.json")).unwrap()).unwrap();
    let rows = json.as_array().unwrap();
    assert_eq!(rows.len(), 18);
    let keys = [
        "suspension",
        "input",
        "body_mass_kg",
        "tfe",
        "s_tz_mm",
        "paper_sim_tfe",
        "paper_sim_s_tz_mm",
        "paper_meas_tfe",
        "paper_meas_s_tz_mm",
    ];
    for r in rows {
        for k in keys {
            assert!(r.get(k).is_some(), "row lacks {k}: {r}");
        }
        // Each row is its system run directly through the master (the same loop, the same
        // criteria from 2 s): the same numbers.
        let kind = r["suspension"].as_str().unwrap();
        let class: i32 = r["input"].as_str().unwrap()[2..].parse().unwrap();
        let mass = r["body_mass_kg"].as_f64().unwrap();
        let (tfe, s_tz) = integration_tests::run_ssp(
            kind,
            class,
            mass,
            12.0,
            1e-3,
            fmi_master::Coupling::Propagating,
        );
        let (t, s) = (r["tfe"].as_f64().unwrap(), r["s_tz_mm"].as_f64().unwrap());
        assert!(
            (t / tfe - 1.0).abs() < 1e-12 && (s - 1e3 * s_tz).abs() < 1e-9,
            "{r}: the master gives TFE_z {tfe}, s_tz {} mm",
            1e3 * s_tz
        );
    }
    let row = |s: &str, i: &str, m: f64| {
        rows.iter()
            .find(|r| {
                r["suspension"] == s && r["input"] == i && r["body_mass_kg"].as_f64() == Some(m)
            })
            .unwrap_or_else(|| panic!("no row {s} {i} {m}"))
    };
    assert_eq!(
        row("semi-active", "EM5", 98.0)["paper_sim_tfe"].as_f64(),
        Some(0.406)
    );
    assert_eq!(
        row("active", "EM6", 55.0)["paper_meas_s_tz_mm"].as_f64(),
        Some(14.0)
    );
    let csv = std::fs::read_to_string(out.join("table1.csv")).unwrap();
    assert_eq!(csv.lines().count(), 19);
    let md = std::fs::read_to_string(out.join("table1.md")).unwrap();
    assert_eq!(md.lines().count(), 20);
}

#[test]
fn iso7096_run_and_transmissibility_commands() {
    let out = scratch_dir("cli");
    let printed = run_command(
        Command::new(seatsim())
            .args([
                "iso7096",
                "--kind",
                "semi-active",
                "--class",
                "6",
                "--mass",
                "98",
            ])
            .args(sim_args("10")),
    );
    for needle in ["TFE_z", "s_tz", "SEAT", "VDV"] {
        assert!(printed.contains(needle), "{printed}");
    }
    let csv = out.join("run.csv");
    run_command(
        Command::new(seatsim())
            .args(["run", "--set", "control.K_a2=-3000", "--system"])
            .arg(xtask::default_out_dir().join("active.ssp"))
            .arg("--out")
            .arg(&csv)
            .args(sim_args("5")),
    );
    let text = std::fs::read_to_string(&csv).unwrap();
    assert!(text.starts_with("time,floor.a_s,seat.a_1,seat.r"));
    assert_eq!(text.lines().count(), 5002);
    let printed = run_command(
        Command::new(seatsim())
            .arg("transmissibility")
            .arg("--out")
            .arg(&out)
            .args(sim_args("40")),
    );
    // The four Fig. 8 statements for each mass, each judged.
    let judged = printed
        .lines()
        .filter(|l| {
            l.contains(" kg, ") && (l.contains(": holds (") || l.contains(": does not hold ("))
        })
        .count();
    assert_eq!(judged, 8, "{printed}");
    assert!(printed.contains("random error <= 0.1 in"), "{printed}");
    let tr = std::fs::read_to_string(out.join("transmissibility.csv")).unwrap();
    let header = tr.lines().next().unwrap();
    assert!(header.contains("semi-active 98 kg") && header.contains("active 55 kg coherence"));
    assert!(header.contains("active 98 kg error"));
    // Six curves, their coherences (a share, in [0, 1]) and the random errors that follow from
    // them and the averages: 38 s in 5 s segments below 4 Hz (0.2 Hz bins), in 1 s ones above.
    let columns = header.split(',').count();
    assert_eq!(columns, 19);
    let mut f_prev = 0.0;
    for line in tr.lines().skip(1) {
        let v: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        assert_eq!(v.len(), columns);
        assert!(
            v[0] > f_prev && (v[0] < 4.0 || v[0].fract() == 0.0),
            "{line}"
        );
        f_prev = v[0];
        for (g, e) in v[7..13].iter().zip(&v[13..]) {
            assert!((0.0..=1.0 + 1e-9).contains(g), "{line}");
            let n = if v[0] < 4.0 { 7.0 } else { 38.0 };
            // Both printed to three decimals: the error of the coherence's rounding interval.
            let (lo, hi) = (
                seat_criteria::h1_error(g + 5e-4, n) - 5e-4,
                seat_criteria::h1_error((g - 5e-4).max(0.0), n) + 5e-4,
            );
            assert!((lo..=hi).contains(e) || hi.is_infinite(), "{line}");
        }
    }
    // 0.6-3.8 Hz in 0.2 Hz bins, 4-20 Hz in 1 Hz ones, and the header.
    assert_eq!(tr.lines().count(), 1 + 17 + 17);
    // The resonance curve: the same columns, 0.5-2.5 Hz in 0.05 Hz bins; 38 s is less than two
    // of its 20 s segments, so no bin has a random error to go by.
    let fine = std::fs::read_to_string(out.join("transmissibility_fine.csv")).unwrap();
    assert_eq!(fine.lines().next().unwrap(), header);
    let rows: Vec<Vec<&str>> = fine
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), 41);
    for (i, r) in rows.iter().enumerate() {
        assert!((r[0].parse::<f64>().unwrap() - (0.5 + 0.05 * i as f64)).abs() < 1e-9);
        assert!(r[13..].iter().all(|e| *e == "inf"), "{r:?}");
    }
    for mass in ["55", "98"] {
        let png = std::fs::read(out.join(format!("transmissibility_{mass}kg.png"))).unwrap();
        assert_eq!(&png[1..4], b"PNG");
    }
    // Errors say what to do.
    refused(
        &["iso7096", "--kind", "rocket"],
        "[possible values: passive, semi-active, active]",
    );
    let missing = Command::new(seatsim())
        .args(["iso7096", "--fmu-dir", "/nonexistent"])
        .output()
        .unwrap();
    assert!(String::from_utf8_lossy(&missing.stderr).contains("cargo xtask fmu"));
}

/// The whitespace-separated words of the printed line that starts with `label`.
fn words<'a>(printed: &'a str, label: &str) -> Vec<&'a str> {
    printed
        .lines()
        .find(|l| l.trim_start().starts_with(label))
        .unwrap_or_else(|| panic!("no {label} line in\n{printed}"))
        .split_whitespace()
        .collect()
}

fn number(printed: &str, label: &str, i: usize) -> f64 {
    let w = words(printed, label);
    w[i].parse()
        .unwrap_or_else(|_| panic!("{label}: word {i} of {w:?} is no number"))
}

#[test]
fn iso7096_prints_the_iso_2631_figures_and_run_writes_a_psd() {
    let iso = |extra: &[&str]| {
        run_command(
            Command::new(seatsim())
                .args(["iso7096", "--kind", "passive", "--class", "5"])
                .args(extra)
                .args(sim_args("4")),
        )
    };
    let printed = iso(&[]);
    for label in ["SEAT W_b", "a_w W_k", "a_w W_b", "MTVV", "crest", "A(8)"] {
        words(&printed, label);
    }
    assert!(printed.contains("VDV(8)"), "{printed}");
    // W_d is the horizontal weighting: not printed for the vertical seat signal.
    assert!(!printed.contains("W_d"), "{printed}");
    let a_w = number(&printed, "a_w W_k", 3);
    let (mtvv, ratio) = (number(&printed, "MTVV", 1), number(&printed, "MTVV", 4));
    let crest = number(&printed, "crest", 1);
    let (a8, vdv8) = (number(&printed, "A(8)", 1), number(&printed, "A(8)", 4));
    let vdv = number(&printed, "VDV seat", 2);
    assert!(
        a_w > 0.05 && number(&printed, "a_w W_b", 3) > 0.05,
        "{printed}"
    );
    assert!(crest > 1.0 && crest < 10.0, "{printed}");
    assert!(mtvv >= a_w && ratio >= 1.0, "{printed}");
    // 8 h is A(8)'s reference time: A(8) = a_w, the same figure to the digit.
    assert_eq!(a8, a_w, "{printed}");
    // VDV(8) = VDV (8 h / 2 s)^(1/4), both printed to 0.5e-3 (x 11 for the measured VDV).
    let scale = (8.0f64 * 3600.0 / 2.0).powf(0.25);
    assert!(
        (vdv8 - vdv * scale).abs() < 0.5e-3 * (1.0 + scale),
        "{printed}"
    );
    // A quarter of the time: half A(8), VDV by 4^(-1/4).
    let two = iso(&["--exposure", "2"]);
    let (a2, vdv2) = (number(&two, "A(8)", 1), number(&two, "A(8)", 4));
    assert!(two.contains("VDV(2)") && two.contains("2 h a day"), "{two}");
    assert!((a2 - a8 / 2.0).abs() <= 1.0e-3, "{two}");
    assert!((vdv2 - vdv8 / 2f64.sqrt()).abs() <= 1.0e-3, "{two}");
    refused(&["iso7096", "--exposure", "0"], "--exposure 0");

    // The PSD of each signal integrates to its variance over the observation period (the
    // default 360 s, in 5 s segments).
    let out = scratch_dir("cli-psd");
    let (csv, psd) = (out.join("run.csv"), out.join("psd.csv"));
    run_command(
        Command::new(seatsim())
            .args(["run", "--kind", "passive", "--out"])
            .arg(&csv)
            .arg("--psd")
            .arg(&psd)
            .args(sim_args("362")),
    );
    let parse = |text: &str| -> Vec<Vec<f64>> {
        text.lines()
            .skip(1)
            .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
            .collect()
    };
    let (series, spectra) = (
        std::fs::read_to_string(&csv).unwrap(),
        std::fs::read_to_string(&psd).unwrap(),
    );
    assert!(
        spectra.starts_with("frequency,floor.a_s,seat.a_1,seat.r"),
        "{}",
        &spectra[..100]
    );
    let (series, spectra) = (parse(&series), parse(&spectra));
    // 5 s segments at 1 ms: 0, 0.2, .. 500 Hz.
    assert_eq!(spectra.len(), 2501);
    assert!((spectra[1][0] - 0.2).abs() < 1e-12 && spectra[2500][0] == 500.0);
    let observed: Vec<&Vec<f64>> = series.iter().filter(|r| r[0] >= 2.0 - 1e-9).collect();
    let (n, hop) = (5000, 2500);
    let hann: Vec<f64> = (0..n)
        .map(|i| 0.5 - 0.5 * (2.0 * std::f64::consts::PI * i as f64 / n as f64).cos())
        .collect();
    let w2: f64 = hann.iter().map(|w| w * w).sum();
    for (col, name) in [(1, "floor.a_s"), (2, "seat.a_1")] {
        let x: Vec<f64> = observed.iter().map(|r| r[col]).collect();
        let integral: f64 = spectra.iter().map(|r| r[col] * 0.2).sum();
        // Parseval: the integral is the Hann-weighted variance of the segments, each less its
        // mean (measured to 1e-15).
        let (mut windowed, mut segments) = (0.0, 0);
        for seg in (0..=x.len() - n).step_by(hop).map(|s| &x[s..s + n]) {
            let m = seg.iter().sum::<f64>() / n as f64;
            windowed += seg
                .iter()
                .zip(&hann)
                .map(|(v, w)| (w * (v - m)).powi(2))
                .sum::<f64>();
            segments += 1;
        }
        let windowed = windowed / (w2 * segments as f64);
        assert!(
            (integral / windowed - 1.0).abs() < 1e-9,
            "{name}: PSD integral {integral}, windowed variance {windowed}"
        );
        // The plain variance: the Hann weights vary over each hop against the seat's
        // narrow-band power, a random error of about 0.24 / sqrt(1 Hz x 360 s) = 1.3 %
        // (measured +0.24 % floor, -0.45 % seat).
        let mean = x.iter().sum::<f64>() / x.len() as f64;
        let var = x.iter().map(|v| (v - mean).powi(2)).sum::<f64>() / x.len() as f64;
        assert!(
            (integral / var - 1.0).abs() < 0.02,
            "{name}: PSD integral {integral}, variance {var}"
        );
    }
}

#[test]
fn report_has_table_spread_convergence_calibration_and_reading() {
    let out = scratch_dir("report");
    let printed = run_command(
        Command::new(seatsim())
            .args(["report", "--seeds", "2", "--calibration-dir"])
            .arg(xtask::workspace_root().join("calibration"))
            .arg("--out")
            .arg(&out)
            .args(sim_args("12")),
    );
    let report = std::fs::read_to_string(out.join("report.md")).unwrap();
    // The summary lines it printed are the report's.
    for start in [
        "TFE_z within 10 %",
        "Halving the communication step",
        "The automatic internal step",
    ] {
        let line = printed
            .lines()
            .find(|l| l.starts_with(start))
            .unwrap_or_else(|| panic!("no line starting {start:?} in {printed}"));
        assert!(report.contains(line), "{report}");
    }
    let fig8 = printed
        .lines()
        .find(|l| l.contains("Fig. 8 statements hold"))
        .expect("Fig. 8 agreement line");
    assert!(report.contains(fig8), "{report}");
    for needle in [
        "## Table 1",
        "### Rows outside the targets",
        "## Spread over floor seeds",
        "Table 1 again with seeds 1, 2",
        "## Convergence",
        "## Calibration",
        "**passive** (`calibration/passive.json`)",
        "**semi-active** (`calibration/semi-active.json`)",
        "**active** (`calibration/active.json`)",
        "### Provenance and limits",
        "## Fig. 8",
        "### Fig. 8 targets",
        "## Reading",
        "- 98 kg: the passive seat peaks at",
    ] {
        assert!(
            report.contains(needle),
            "report lacks {needle:?}:\n{report}"
        );
    }
    // One line per row in the spread and convergence tables.
    assert_eq!(report.matches("| semi-active EM5 98 kg |").count(), 2);
    for png in ["transmissibility_55kg.png", "transmissibility_98kg.png"] {
        assert!(out.join(png).exists());
    }
}

/// `seatsim bound`: the frictionless seat's best point per operator, its linear rows, and the
/// same seat through the FMUs without and with friction; the linear TFE_z and the FMUs' agree,
/// and no frictionless seat carries EM6 (the friction must).
#[test]
fn bound_prints_the_linear_best_point_and_checks_it_through_the_fmus() {
    let printed = run_command(Command::new(seatsim()).arg("bound").args(sim_args("122")));
    let tfe = |line: &str| -> f64 {
        let rest = &line[line.find("TFE_z ").expect("a TFE_z") + 6..];
        rest.split_whitespace().next().unwrap().parse().unwrap()
    };
    for mass in ["55", "98"] {
        let block: Vec<&str> = printed
            .split(&format!("\n{mass} kg: f_n "))
            .nth(1)
            .unwrap_or_else(|| panic!("no {mass} kg point: {printed}"))
            .lines()
            .take(10)
            .collect();
        assert!(block[0].contains("peak"), "{printed}");
        for class in ["EM3", "EM5", "EM6"] {
            let find = |label: &str| {
                *block
                    .iter()
                    .find(|l| l.contains(&format!("{label} {class}:")))
                    .unwrap_or_else(|| panic!("{mass} kg {label} {class}: {printed}"))
            };
            let (linear, fmu) = (find("linear"), find("FMUs, no friction"));
            find("with the kept friction");
            let (a, b) = (tfe(linear), tfe(fmu));
            // 120 s records of target spectra vs the generator's: measured at most 1.0 %
            // (EM5 55 kg), the printed figures rounded to 3 digits.
            assert!((a / b - 1.0).abs() < 0.025, "{mass} kg {class}: {a} vs {b}");
            if class == "EM6" {
                assert!(linear.contains("outside"), "{linear}");
            } else {
                assert!(!linear.contains("outside"), "{linear}");
            }
        }
    }
}

/// `seatsim bound --forms`: no linear seat of the scanned forms carries EM6 with EM3 and EM5
/// within (with or without the peak), and the larger inerter transmits more of EM6.
#[test]
fn bound_forms_finds_no_linear_seat_that_carries_em6() {
    let printed = run_command(Command::new(seatsim()).args(["bound", "--forms", "--threads", "2"]));
    let em6 = |block: &str, label: &str, which: &str| -> f64 {
        let line = block
            .lines()
            .find(|l| l.trim_start().starts_with(&format!("{label}:")))
            .unwrap_or_else(|| panic!("no {label}: {block}"));
        let part = &line[line.find(which).unwrap_or_else(|| panic!("{line}")) + which.len()..];
        let rest = &part[part.find("EM6 ").unwrap_or_else(|| panic!("{line}")) + 4..];
        rest.split_whitespace().next().unwrap().parse().unwrap()
    };
    for mass in ["55", "98"] {
        let block = printed
            .split(&format!("\n{mass} kg\n"))
            .nth(1)
            .unwrap_or_else(|| panic!("no {mass} kg block: {printed}"));
        let block = &block[..block.find(&format!("\n{mass} kg: ")).expect("a summary")];
        assert_eq!(block.lines().count(), 26, "{block}");
        assert!(
            printed.contains(&format!(
                "{mass} kg: EM3, EM5 and EM6 within with the peak: none of 26 forms"
            )),
            "{printed}"
        );
        // Without friction the plain seat transmits half of what EM6 needs, peak or not.
        for which in ["peak >= 1.35: ", "any peak: "] {
            let d = em6(block, "spring and damper", which);
            assert!(d < -40.0, "{mass} kg {which}{d}");
        }
        let (small, large) = (
            em6(block, "inerter of 5 kg", "any peak: "),
            em6(block, "inerter of 20 kg", "any peak: "),
        );
        assert!(large > small + 10.0, "{mass} kg: {small} {large}");
    }
}

/// Each committed calibration file records the `seatsim calibrate` command that made it and
/// its first evaluations: the command rerun with a budget of 3 (on the full 360 s records)
/// evaluates the same 3 points to the same costs, to the bit (the runs are deterministic and
/// the file's floats read back exactly).
#[test]
fn every_calibration_file_s_command_reproduces_its_first_evaluations() {
    const BUDGET: usize = 3;
    for kind in integration_tests::KINDS {
        let path = xtask::workspace_root()
            .join("calibration")
            .join(format!("{kind}.json"));
        let committed = xtask::calibration::CalibrationFile::read(&path)
            .unwrap()
            .unwrap();
        let command = committed
            .command
            .as_deref()
            .expect("the file records its command");
        let args: Vec<&str> = command.split_whitespace().collect();
        assert_eq!(
            args[..4],
            ["seatsim", "calibrate", "--kind", kind],
            "{command}"
        );
        assert!(committed.first_evaluations.len() >= BUDGET, "{kind}");
        let out = scratch_dir(&format!("calibrate_rerun_{kind}"));
        run_command(
            Command::new(seatsim())
                .args(&args[1..])
                .args(["--evaluations", &BUDGET.to_string(), "--out"])
                .arg(&out)
                .arg("--fmu-dir")
                .arg(fmu_dir()),
        );
        let rerun = xtask::calibration::CalibrationFile::read(&out.join(format!("{kind}.json")))
            .unwrap()
            .unwrap();
        assert_eq!(
            rerun.first_evaluations[..],
            committed.first_evaluations[..BUDGET],
            "{kind}: `{command}` does not evaluate what made the committed file"
        );
        assert_eq!(rerun.objective, committed.objective, "{kind}");
        assert_eq!(
            rerun
                .command
                .unwrap()
                .replace(&format!("--evaluations {BUDGET}"), ""),
            command.replace(&format!("--evaluations {}", committed.evaluations), ""),
            "{kind}: the file's budget is its evaluations"
        );
        // The kept point is never worse than the start by the file's rule: the lowest cost,
        // or (--keep targets) the fewest rows outside among the points whose Fig. 8
        // statements hold, then the lowest cost.
        let start = &committed.first_evaluations[0];
        let kept = (
            committed.rows_outside.expect("a tool-made file"),
            committed.fig8_holds.expect("a tool-made file"),
            committed.cost,
        );
        if command.contains("--keep targets") {
            assert!(kept.1 || !start.fig8_holds, "{kind}: {kept:?}");
            if kept.1 == start.fig8_holds {
                assert!(
                    (kept.0, kept.2) <= (start.rows_outside, start.cost),
                    "{kind}: kept {kept:?}, start {start:?}"
                );
            }
        } else {
            assert!(
                kept.2 <= start.cost,
                "{kind}: kept {kept:?}, start {start:?}"
            );
        }
    }
}

/// What a search moves and holds, and what it refuses, on one evaluation of 4 s records.
#[test]
fn calibrate_frees_fixes_starts_and_checks_its_options() {
    let out = scratch_dir("calibrate_options");
    let printed = run_command(
        Command::new(seatsim())
            .args(["calibrate", "--kind", "passive", "--evaluations", "1"])
            .args([
                "--free",
                "c_d,F_c",
                "--start",
                "c_d=2000",
                "--fix",
                "v_eps=0.006",
            ])
            .args(["--peak-weight", "10", "--mass", "55"])
            .args(sim_args("4"))
            .arg("--out")
            .arg(&out),
    );
    assert!(printed.contains("wrote"), "{printed}");
    let file = xtask::calibration::CalibrationFile::read(&out.join("passive-55kg.json"))
        .unwrap()
        .unwrap();
    let names: Vec<(&str, bool)> = file
        .parameters
        .iter()
        .map(|p| (p.name.as_str(), p.free))
        .collect();
    assert_eq!(names, [("c_d", true), ("F_c", true), ("v_eps", false)]);
    assert_eq!(file.first_evaluations.len(), 1);
    let start = &file.first_evaluations[0].values;
    // The start passes through the search's unit cube: equal to rounding.
    assert!(
        (start[0] - 2000.0).abs() < 1e-9 && (start[1] - 40.0).abs() < 1e-9,
        "{start:?}"
    );
    assert!(
        file.objective.contains("55 kg") && file.objective.contains("peak"),
        "{}",
        file.objective
    );
    let command = file.command.unwrap();
    assert!(
        command.contains("--free c_d,F_c --start c_d=2000,F_c=40 --fix v_eps=0.006 --mass 55")
            && command.contains("--duration 4"),
        "{command}"
    );
    for (args, needle) in [
        (
            &["--free", "c_x"][..],
            "c_x is not a free parameter of the passive seat",
        ),
        (
            &["--start", "c_d=1"][..],
            "--start c_d=1: outside c_d's bounds",
        ),
        (
            &["--free", "c_d", "--start", "F_c=3"][..],
            "--start F_c: not a free parameter of this search",
        ),
        (
            &["--free", "c_d,F_c", "--fix", "c_d=1000"][..],
            "--fix: c_d is given in --free too",
        ),
        (&["--mass", "70"][..], "--mass 70: Table 1 has 55 and 98 kg"),
        (
            &["--peak-floor", "1.7"][..],
            "give --peak-floor < --peak-ceiling",
        ),
        (&["--starts", "0"][..], "give at least 1 start"),
    ] {
        let mut all = vec!["calibrate", "--kind", "passive"];
        all.extend_from_slice(args);
        refused(&all, needle);
    }
}

#[test]
fn a_set_with_a_kind_changes_that_kind_only() {
    let curves = |name: &str, sets: &[&str]| {
        let out = scratch_dir(name);
        let mut cmd = Command::new(seatsim());
        cmd.arg("transmissibility").arg("--out").arg(&out);
        for s in sets {
            cmd.args(["--set", s]);
        }
        run_command(cmd.args(sim_args("20")));
        let text = std::fs::read_to_string(out.join("transmissibility.csv")).unwrap();
        let mut lines = text.lines();
        let header: Vec<String> = lines
            .next()
            .unwrap()
            .split(',')
            .map(str::to_owned)
            .collect();
        let rows: Vec<Vec<String>> = lines
            .map(|l| l.split(',').map(str::to_owned).collect())
            .collect();
        (header, rows)
    };
    let (header, plain) = curves("kind-set-plain", &[]);
    let (_, changed) = curves(
        "kind-set-active",
        &["active:seat.F_c=0", "active:seat.F_st=0"],
    );
    let column = |rows: &[Vec<String>], name: &str| -> Vec<String> {
        let j = header.iter().position(|h| h == name).unwrap();
        rows.iter().map(|r| r[j].clone()).collect()
    };
    for curve in ["passive 55 kg", "semi-active 98 kg"] {
        assert_eq!(column(&plain, curve), column(&changed, curve), "{curve}");
    }
    // The active seat without linkage friction transmits less above 4 Hz.
    let high = |rows: &[Vec<String>]| -> f64 {
        let f = column(rows, "f_hz");
        let h = column(rows, "active 98 kg");
        f.iter()
            .zip(&h)
            .filter(|(f, _)| f.parse::<f64>().unwrap() >= 4.0)
            .map(|(_, h)| h.parse::<f64>().unwrap())
            .sum()
    };
    assert!(
        high(&changed) < 0.95 * high(&plain),
        "{} {}",
        high(&changed),
        high(&plain)
    );
    // An unknown kind is refused, naming it.
    refused(
        &["transmissibility", "--set", "hydraulic:seat.F_c=0"],
        "hydraulic is not a seat kind",
    );
}

#[test]
fn calibrate_sets_rows_aside_and_frees_the_active_seat_s_own_damper() {
    // One evaluation (the start point), on 4 s records: both searches evaluate the same point,
    // and a row set aside can only lower its cost.
    let run = |name: &str, extra: &[&str]| -> serde_json::Value {
        let out = scratch_dir(name);
        run_command(
            Command::new(seatsim())
                .args(["calibrate", "--kind", "active", "--evaluations", "1"])
                .args(["--objective", "targets"])
                .args(sim_args("4"))
                .arg("--out")
                .arg(&out)
                .args(extra),
        );
        serde_json::from_str(&std::fs::read_to_string(out.join("active.json")).unwrap()).unwrap()
    };
    let all = run("calibrate_all", &[]);
    let aside = run("calibrate_aside", &["--aside", "EM5:98"]);
    let cost = |f: &serde_json::Value| f["cost"].as_f64().unwrap();
    assert!(cost(&aside) < cost(&all), "{} {}", cost(&aside), cost(&all));
    let objective = |f: &serde_json::Value| f["objective"].as_str().unwrap().to_owned();
    assert!(objective(&aside).ends_with("the rows EM5 98 kg at 0.02 of their weight"));
    assert!(!objective(&all).contains("at 0.02"));
    let damper = aside["parameters"]
        .as_array()
        .unwrap()
        .iter()
        .find(|p| p["name"] == "c_d")
        .expect("the active seat's own damper is a free parameter");
    let sets: Vec<&str> = damper["sets"]
        .as_array()
        .unwrap()
        .iter()
        .map(|t| t[0].as_str().unwrap())
        .collect();
    assert_eq!(sets, ["seat.c_d", "seat.c_d_rebound"]);
    refused(
        &["calibrate", "--kind", "active", "--aside", "EM4:55"],
        "--aside EM4:55: not a Table 1 row of the active seat",
    );
}

#[test]
fn calibrate_keeps_the_committed_set_honours_its_budget_and_reproduces_its_objective() {
    // The documented polish line for the active seat (docs/fmus.md), on a copy of
    // calibration/: one evaluation, the committed point itself.
    let out = scratch_dir("calibrate_polish");
    let committed = xtask::workspace_root()
        .join("calibration")
        .join("active.json");
    std::fs::copy(&committed, out.join("active.json")).unwrap();
    let polish = || {
        let mut cmd = Command::new(seatsim());
        cmd.args([
            "calibrate",
            "--kind",
            "active",
            "--restart",
            "--objective",
            "targets",
        ])
        .args([
            "--fig8-weight",
            "100",
            "--aside",
            "EM5:98",
            "--evaluations",
            "1",
        ]);
        cmd
    };
    let printed = run_command(
        polish()
            .arg("--fmu-dir")
            .arg(integration_tests::fmu_dir())
            .arg("--out")
            .arg(&out),
    );
    let read = |p: &std::path::Path| std::fs::read_to_string(p).unwrap();
    assert_eq!(
        read(&out.join("active.json")),
        read(&committed),
        "the committed set was overwritten"
    );
    let new = out.join("active.new.json");
    assert!(
        printed.contains(&format!("wrote {}", new.display())),
        "{printed}"
    );
    let json =
        |p: &std::path::Path| -> serde_json::Value { serde_json::from_str(&read(p)).unwrap() };
    let (mine, theirs) = (json(&new), json(&committed));
    assert_eq!(mine["evaluations"], 1, "the budget is the simplex's too");
    assert_eq!(mine["objective"], theirs["objective"]);
    let (a, b) = (
        mine["cost"].as_f64().unwrap(),
        theirs["cost"].as_f64().unwrap(),
    );
    println!("committed cost {b}, recomputed {a}");
    assert!(
        (a - b).abs() <= 1e-9 * b,
        "the committed objective is not reproduced: {a} vs {b}"
    );
    // With --overwrite the file is replaced.
    run_command(
        polish()
            .arg("--overwrite")
            .args(sim_args("4"))
            .arg("--out")
            .arg(&out),
    );
    assert_eq!(json(&out.join("active.json"))["simulated_seconds"], 2.0);
}

#[test]
fn the_cli_takes_classes_as_printed_and_refuses_what_does_not_apply() {
    let iso = |extra: &[&str]| {
        run_command(
            Command::new(seatsim())
                .arg("iso7096")
                .args(sim_args("4"))
                .args(extra),
        )
    };
    let em5 = iso(&["--class", "EM5", "--mass", "55"]);
    assert!(em5.starts_with("passive seat, EM5, 55 kg, 2 s:"), "{em5}");
    assert_eq!(em5, iso(&["--class", "5", "--mass", "55"]));
    refused(
        &["iso7096", "--class", "EM10"],
        "\"EM10\" is not EM1..EM9 (give EM5 or 5)",
    );
    for mass in ["-5", "0", "250"] {
        refused(
            &["iso7096", "--mass", mass],
            "give an operator body mass of 30 to 200 kg",
        );
    }
    refused(
        &["iso7096", "--mass", "55", "--set", "seat.bodyMass=98"],
        "--set seat.bodyMass=98: give --mass instead",
    );
    refused(
        &["iso7096", "--set", "floor.spectralClass=3"],
        "give --class instead",
    );
    refused(
        &["iso7096", "--set", "active:seat.F_c=10"],
        "--set active:seat.F_c applies to the active seat; this run is the passive seat",
    );
    refused(
        &["iso7096", "--threads", "2"],
        "--threads does not apply to a single run",
    );
    refused(&["calibrate", "--kind", "typo"], "invalid value 'typo'");
    // --set values are parsed as the variable's declared type.
    refused(
        &["iso7096", "--kind", "active", "--set", "control.K_a2=abc"],
        "--set control.K_a2=abc: \"abc\" is not a Real",
    );
    let active = fmu_dir().join("active.ssp").display().to_string();
    refused(
        &["run", "--system", &active, "--kind", "active"],
        "--kind does not apply with --system",
    );
    // With --system the run is of the system's own seat kind.
    refused(
        &["run", "--system", &active, "--set", "passive:seat.F_c=1"],
        "this run is the active seat",
    );
}

#[test]
fn seatsim_and_the_fmus_link_only_the_c_runtime() {
    // A machine without fontconfig or freetype builds and runs them: they link nothing else.
    let mut files = vec![seatsim()];
    files.extend(
        [
            "SeatPlant",
            "SeatExcitation",
            "SemiActiveController",
            "ActiveController",
            "Cabin",
        ]
        .iter()
        .map(|id| {
            let f = xtask::FMUS
                .iter()
                .find(|f| f.model_identifier == *id)
                .unwrap();
            xtask::library_path(&xtask::default_build_dir(), f)
        }),
    );
    integration_tests::fmu_dir();
    for f in files {
        let out = run_command(Command::new("ldd").arg(&f));
        for line in out.lines() {
            let lib = line.split_whitespace().next().unwrap_or("");
            assert!(
                ["linux-vdso.so.1", "libgcc_s.so.1", "libm.so.6", "libc.so.6"].contains(&lib)
                    || lib.contains("ld-linux"),
                "{}: links {lib}",
                f.display()
            );
        }
    }
}

#[test]
fn report_quick_writes_elsewhere_and_shows_its_phases_when_piped() {
    let dir = scratch_dir("report_quick");
    let out = Command::new(seatsim())
        .args(["report", "--quick", "--seeds", "1", "--calibration-dir"])
        .arg(xtask::workspace_root().join("calibration"))
        .args(sim_args("6"))
        .current_dir(&dir)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{err}");
    // Piped (this test reads it), one line per phase.
    for (k, name) in [(1, "Table 1"), (2, "Table 1 at half step"), (5, "Fig. 8")] {
        assert!(
            err.contains(&format!("report: phase {k} of 5: {name} (")),
            "{err}"
        );
    }
    assert!(err.contains("s left)"), "{err}");
    // --quick keeps the committed report: its own goes to target/report-quick.
    let report = std::fs::read_to_string(dir.join("target/report-quick/report.md")).unwrap();
    assert!(
        report.contains("6 s simulated of which the first 2 s settle"),
        "{}",
        &report[..400.min(report.len())]
    );
}

#[test]
fn transmissibility_takes_a_class_and_masses() {
    let out = scratch_dir("transmissibility_em3");
    let printed = run_command(
        Command::new(seatsim())
            .args([
                "transmissibility",
                "--class",
                "EM3",
                "--mass",
                "75",
                "--out",
            ])
            .arg(&out)
            .args(sim_args("22")),
    );
    let csv = std::fs::read_to_string(out.join("transmissibility.csv")).unwrap();
    let header = csv.lines().next().unwrap();
    assert!(
        header.starts_with("f_hz,passive 75 kg,semi-active 75 kg,active 75 kg,"),
        "{header}"
    );
    let png = std::fs::read(out.join("transmissibility_75kg.png")).unwrap();
    assert_eq!(&png[1..4], b"PNG");
    // The Fig. 8 statements are the paper's EM5 ones: not claimed for EM3.
    assert!(!printed.contains("holds"), "{printed}");
    assert!(printed.contains("passive 75 kg: peak"), "{printed}");
}
