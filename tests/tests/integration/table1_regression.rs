//! The headline claims on fresh full-length runs (the release binaries on the packaged
//! systems): Table 1's counts against the paper's Table 1 as docs/model.md writes it, the Fig. 8
//! statements with their margins, every committed figure of results/ against a fresh run, and
//! the README's and docs' tables against results/. The thresholds are `integration_tests::claims`.

use std::path::PathBuf;
use std::sync::OnceLock;

use integration_tests::claims::{self, prose};
use integration_tests::{fmu_path, full_run, get, json, markdown_table, read, Run};

/// Relative tolerance of a fresh figure against the committed one. Run to run the figures are
/// bit-identical (measured: two runs and the committed results/table1.json, equal to the bit);
/// a last-bit change of the floor (`--set floor.gain=1.0000000000000002`) moves every field of
/// Table 1 by at most 8.4e-15 relative (s_tz; TFE_z 8.3e-16). 1e-13 is 12 times that.
const REL_TOL: f64 = 1e-13;

fn results(name: &str) -> PathBuf {
    xtask::workspace_root().join("results").join(name)
}

fn name(r: &serde_json::Value) -> String {
    format!(
        "{} {} {} kg",
        r["suspension"].as_str().unwrap(),
        r["input"].as_str().unwrap(),
        get(r, "body_mass_kg")
    )
}

/// One fresh Table 1 (18 x 362 s) for every test of this file.
fn fresh_table1() -> &'static Run {
    static RUN: OnceLock<Run> = OnceLock::new();
    RUN.get_or_init(|| full_run("table1", "table1_full", &[]))
}

/// One fresh Fig. 8 (EM5, 6 x 362 s).
fn fresh_fig8() -> &'static Run {
    static RUN: OnceLock<Run> = OnceLock::new();
    RUN.get_or_init(|| full_run("transmissibility", "fig8_full", &[]))
}

/// The paper's Table 1 from docs/model.md section 6, in seatsim's row order: the row's name
/// and [simulated TFE_z, simulated s_tz, measured TFE_z, measured s_tz].
fn paper_table() -> Vec<(String, [f64; 4])> {
    let doc = read(xtask::workspace_root().join("docs").join("model.md"));
    let section = &doc[doc.find("\n## 6. ").unwrap()..doc.find("\n## 7. ").unwrap()];
    let pair = |cell: &str| -> [f64; 2] {
        let (a, b) = cell.split_once(" / ").unwrap_or_else(|| panic!("{cell}"));
        [a.parse().unwrap(), b.parse().unwrap()]
    };
    let mut rows = Vec::new();
    for line in section.lines() {
        let c: Vec<&str> = line.trim_matches('|').split('|').map(str::trim).collect();
        if c.len() != 6 || !["passive", "semi-active", "active"].contains(&c[0]) {
            continue;
        }
        for (mass, sim, meas) in [(55, c[2], c[3]), (98, c[4], c[5])] {
            let ([t, s], [tm, sm]) = (pair(sim), pair(meas));
            rows.push((format!("{} {} {mass} kg", c[0], c[1]), [t, s, tm, sm]));
        }
    }
    assert_eq!(rows.len(), 18, "docs/model.md section 6: {rows:?}");
    rows
}

/// Every paper cell of a table1.json is the paper's (docs/model.md), row by row in order.
fn assert_paper_columns(what: &str, rows: &[serde_json::Value]) {
    let paper = paper_table();
    assert_eq!(rows.len(), paper.len(), "{what}");
    for (r, (row, cells)) in rows.iter().zip(&paper) {
        assert_eq!(
            &name(r),
            row,
            "{what}: the rows are not the paper's, in order"
        );
        let keys = [
            "paper_sim_tfe",
            "paper_sim_s_tz_mm",
            "paper_meas_tfe",
            "paper_meas_s_tz_mm",
        ];
        for (key, cell) in keys.iter().zip(cells) {
            assert_eq!(get(r, key), *cell, "{what}, {row}: {key}");
        }
    }
}

#[test]
fn the_paper_columns_are_the_paper_s_table1() {
    // 18 rows x 4 cells, in the committed file and in what a fresh run writes.
    assert_paper_columns("results/table1.json", &json(results("table1.json")));
    let fresh = json(fresh_table1().dir.join("table1.json"));
    assert_paper_columns("a fresh table1.json", &fresh);
}

/// The README's counts on a fresh Table 1, judged here against docs/model.md's cells, and the
/// same counts in the agreement line seatsim prints (`experiments::agreement`, `ordering`).
#[test]
fn a_fresh_table1_meets_the_readme_s_counts() {
    let run = fresh_table1();
    let rows = json(run.dir.join("table1.json"));
    let paper = paper_table();
    let (mut tfe_in, mut s_in, mut measured_in) = (0, 0, 0);
    for (r, (row, [tfe_p, s_p, tfe_m, _])) in rows.iter().zip(&paper) {
        assert_eq!(&name(r), row);
        let (tfe, s) = (get(r, "tfe"), get(r, "s_tz_mm"));
        let dt = tfe / tfe_p - 1.0;
        let ds = s - s_p;
        let s_tol = (claims::S_TZ_WITHIN.0 * s_p).max(claims::S_TZ_WITHIN.1);
        let (t_ok, s_ok) = (dt.abs() <= claims::TFE_WITHIN, ds.abs() <= s_tol);
        let m_ok = (tfe / tfe_m - 1.0).abs() <= claims::MEASURED_TFE_WITHIN;
        tfe_in += t_ok as usize;
        s_in += s_ok as usize;
        measured_in += m_ok as usize;
        println!(
            "{row}: TFE_z {tfe:.4} ({:+.1} %{}), s_tz {s:.1} mm ({ds:+.1} mm of {s_tol:.1}{})",
            100.0 * dt,
            if t_ok { "" } else { ", outside" },
            if s_ok { "" } else { ", outside" }
        );
    }
    let mut ordered = 0;
    for input in ["EM3", "EM5", "EM6"] {
        for mass in [55.0, 98.0] {
            let tfe = |kind: &str| {
                get(
                    rows.iter()
                        .find(|r| {
                            r["suspension"] == kind
                                && r["input"] == input
                                && get(r, "body_mass_kg") == mass
                        })
                        .unwrap_or_else(|| panic!("no {kind} {input} {mass} kg")),
                    "tfe",
                )
            };
            let (p, s, a) = (tfe("passive"), tfe("semi-active"), tfe("active"));
            let ok = a < s && s < p;
            println!(
                "{input} {mass} kg: active {a:.4} < semi-active {s:.4} < passive {p:.4}: {ok}"
            );
            ordered += ok as usize;
        }
    }
    println!(
        "TFE_z within: {tfe_in} of 18, s_tz within: {s_in} of 18, ordered: {ordered} of 6, \
         TFE_z within 15 % of the measured: {measured_in} of 18"
    );
    // Every count that falls short, at once.
    let short: Vec<String> = [
        ("TFE_z within 10 %", tfe_in, claims::TFE_ROWS, 18),
        ("s_tz within 15 % or 5 mm", s_in, claims::S_TZ_ROWS, 18),
        (
            "active < semi-active < passive",
            ordered,
            claims::ORDERED_PAIRS,
            6,
        ),
        (
            "TFE_z within 15 % of the measured",
            measured_in,
            claims::MEASURED_TFE_ROWS,
            18,
        ),
    ]
    .iter()
    .filter(|(_, n, least, _)| n < least)
    .map(|(what, n, least, of)| format!("{what}: {n} of {of}, the README says {least}"))
    .collect();
    assert!(short.is_empty(), "{}", short.join("; "));
    // seatsim judges the same rows the same way.
    let line = format!(
        "TFE_z within 10 % of the paper's simulation: {tfe_in} of 18; s_tz within 15 % or 5 mm: \
         {s_in} of 18; active < semi-active < passive: {ordered} of 6 input/mass pairs"
    );
    assert!(
        run.printed.lines().any(|l| l == line),
        "seatsim says otherwise than {line:?}:\n{}",
        run.printed
    );
}

/// All 8 Fig. 8 statements hold on fresh runs, each with at least the margin the README states.
#[test]
fn every_fig8_statement_holds_on_fresh_runs_with_the_readme_s_margin() {
    let run = fresh_fig8();
    let statements = json(run.dir.join("fig8.json"));
    assert_eq!(statements.len(), 8, "{statements:?}");
    let mut failed = Vec::new();
    for (i, s) in statements.iter().enumerate() {
        let mass = get(s, "mass_kg");
        let least = claims::FIG8_MARGINS_PCT[i % 4];
        let (expected_mass, least) = if i < 4 {
            (55.0, least.0)
        } else {
            (98.0, least.1)
        };
        assert_eq!(mass, expected_mass, "{s}");
        // No margin: no bin of the statement could be judged.
        let margin = 100.0 * s["margin"].as_f64().unwrap_or(f64::NEG_INFINITY);
        println!(
            "{mass} kg, {}: margin {margin:.2} % (README: {least} %)",
            s["what"]
        );
        if s["holds"] != true || margin < least {
            failed.push(format!(
                "{mass} kg, {}: holds {}, margin {margin:.2} % (README: at least {least} %; \
                 measured {})",
                s["what"], s["holds"], s["measured"]
            ));
        }
    }
    assert!(failed.is_empty(), "{}", failed.join("\n"));
    // The printed verdicts are those of the file.
    let holds = run.printed.matches(": holds (").count();
    assert_eq!(holds, 8, "{}", run.printed);
}

/// The committed report states the Fig. 8 checks and peaks a fresh full-length run gives.
#[test]
fn the_committed_fig8_checks_are_those_of_a_fresh_run() {
    let printed = &fresh_fig8().printed;
    let report = read(results("report.md"));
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

/// A fresh JSON value equals the committed one: numbers within [`REL_TOL`], the rest exactly.
fn assert_same(what: &str, fresh: &serde_json::Value, committed: &serde_json::Value) {
    match (fresh.as_f64(), committed.as_f64()) {
        (Some(x), Some(y)) => assert!(
            (x - y).abs() <= REL_TOL * y.abs(),
            "{what}: {x} vs committed {y} ({:.1e} relative)",
            (x / y - 1.0).abs()
        ),
        _ => assert_eq!(fresh, committed, "{what}"),
    }
}

/// Two JSON arrays of objects with the same keys, value by value.
fn assert_same_rows(file: &str, fresh: &[serde_json::Value], committed: &[serde_json::Value]) {
    assert_eq!(fresh.len(), committed.len(), "{file}");
    for (i, (a, b)) in fresh.iter().zip(committed).enumerate() {
        let (a, b) = (a.as_object().unwrap(), b.as_object().unwrap());
        let keys: Vec<&String> = a.keys().collect();
        assert_eq!(keys, b.keys().collect::<Vec<_>>(), "{file}, row {i}");
        for key in keys {
            assert_same(&format!("{file}, row {i}, {key}"), &a[key], &b[key]);
        }
    }
}

/// Two CSV files with the same header, cell by cell (numbers within [`REL_TOL`]).
fn assert_same_csv(file: &str, fresh: &std::path::Path, committed: &std::path::Path) {
    let rows = |p: &std::path::Path| -> Vec<Vec<String>> {
        let mut reader = csv::ReaderBuilder::new()
            .has_headers(false)
            .from_path(p)
            .unwrap();
        reader
            .records()
            .map(|r| r.unwrap().iter().map(str::to_owned).collect())
            .collect()
    };
    let (a, b) = (rows(fresh), rows(committed));
    assert_eq!(a.len(), b.len(), "{file}: rows");
    assert_eq!(a[0], b[0], "{file}: header");
    for (i, (x, y)) in a.iter().zip(&b).enumerate().skip(1) {
        assert_eq!(x.len(), y.len(), "{file}, row {i}");
        for (j, (u, v)) in x.iter().zip(y).enumerate() {
            let cell = |s: &str| {
                s.parse::<f64>()
                    .map_or(serde_json::Value::from(s), serde_json::Value::from)
            };
            assert_same(&format!("{file}, row {i}, {}", a[0][j]), &cell(u), &cell(v));
        }
    }
}

/// Every field of results/table1.{json,csv,md} (SEAT and VDV too) is a fresh run's, and the
/// report holds the fresh table and agreement line.
#[test]
fn every_committed_table1_field_is_a_fresh_run_s() {
    let run = fresh_table1();
    let (fresh, committed) = (
        json(run.dir.join("table1.json")),
        json(results("table1.json")),
    );
    assert_same_rows("table1.json", &fresh, &committed);
    assert_same_csv(
        "table1.csv",
        &run.dir.join("table1.csv"),
        &results("table1.csv"),
    );
    // Three decimals of bit-identical runs: the same text.
    let md = read(run.dir.join("table1.md"));
    assert_eq!(md, read(results("table1.md")), "table1.md");
    let report = read(results("report.md"));
    assert!(
        report.contains(&md),
        "report.md's Table 1 is not a fresh run's"
    );
    let line = run
        .printed
        .lines()
        .find(|l| l.starts_with("TFE_z within 10 %"))
        .expect("agreement line");
    assert!(
        report.contains(line),
        "the report states another agreement than the run gives: {line}"
    );
}

/// results/transmissibility.csv and fig8.json are a fresh run's.
#[test]
fn the_committed_fig8_files_are_a_fresh_run_s() {
    let run = fresh_fig8();
    assert_same_csv(
        "transmissibility.csv",
        &run.dir.join("transmissibility.csv"),
        &results("transmissibility.csv"),
    );
    assert_same_csv(
        "transmissibility_fine.csv",
        &run.dir.join("transmissibility_fine.csv"),
        &results("transmissibility_fine.csv"),
    );
    assert_same_rows(
        "fig8.json",
        &json(run.dir.join("fig8.json")),
        &json(results("fig8.json")),
    );
}

/// results/cabin.{csv,md} are a fresh `seatsim cabin` (24 runs x 362 s).
#[test]
fn the_committed_cabin_study_is_a_fresh_one() {
    fmu_path("Cabin");
    let run = full_run("cabin", "cabin_full", &[]);
    assert_same_csv(
        "cabin.csv",
        &run.dir.join("cabin.csv"),
        &results("cabin.csv"),
    );
    assert_eq!(
        read(run.dir.join("cabin.md")),
        read(results("cabin.md")),
        "cabin.md"
    );
}

/// The automatic internal step: every committed row within 0.05 % TFE_z and 0.05 mm s_tz of
/// the same row with the plant's internalStep fixed at 1e-5 s (measured at most 0.019 % and
/// 0.005 mm; the step rule's target is 0.1 % and 0.2 mm).
#[test]
fn every_committed_row_is_within_the_accuracy_target_of_a_fine_internal_step() {
    let run = full_run(
        "table1",
        "table1_fine",
        &["--set", "seat.internalStep=1e-5"],
    );
    let fine = json(run.dir.join("table1.json"));
    let committed = json(results("table1.json"));
    assert_eq!(fine.len(), committed.len());
    for (f, c) in fine.iter().zip(&committed) {
        let dt = get(c, "tfe") / get(f, "tfe") - 1.0;
        let ds = get(c, "s_tz_mm") - get(f, "s_tz_mm");
        assert!(
            dt.abs() <= 5e-4 && ds.abs() <= 0.05,
            "{}: TFE_z {:+.4} %, s_tz {:+.3} mm against internalStep = 1e-5 s",
            name(c),
            100.0 * dt,
            ds
        );
    }
}

/// "a" when both are the same, else "a-b" (as the README writes ranges).
fn range(values: &[f64], digits: usize) -> String {
    let lo = values.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = values.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let (a, b) = (format!("{lo:.digits$}"), format!("{hi:.digits$}"));
    if a == b {
        a
    } else {
        format!("{a}-{b}")
    }
}

/// A resonance curve's peak: |H1|, where, and its normalized random error.
struct Peak {
    h: f64,
    hz: f64,
    error: f64,
}

/// The peak of each curve of results/transmissibility_fine.csv over 0.5-2.5 Hz among the bins
/// whose random error is at most 0.1 (`fig8::ERROR_MAX`), as the report finds it.
fn fine_peaks() -> Vec<(String, Peak)> {
    let mut reader = csv::Reader::from_path(results("transmissibility_fine.csv")).unwrap();
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    let rows: Vec<Vec<f64>> = reader
        .records()
        .map(|r| r.unwrap().iter().map(|x| x.parse().unwrap()).collect())
        .collect();
    (1..=6)
        .map(|j| {
            let mut best = Peak {
                h: 0.0,
                hz: 0.0,
                error: 0.0,
            };
            for r in &rows {
                let (f, h, error) = (r[0], r[j], r[j + 12]);
                if (0.5..2.5).contains(&f) && error <= 0.1 && h > best.h {
                    best = Peak { h, hz: f, error };
                }
            }
            (header[j].clone(), best)
        })
        .collect()
}

/// One Fig. 8 curve as the report reduces it (`report::CurveSummary`), from the committed CSV.
struct Summary {
    peak: f64,
    peak_hz: f64,
    isolates_from_hz: f64,
    mean_low: f64,
    mean_high: f64,
}

fn summaries() -> Vec<(String, Summary)> {
    let mut reader = csv::Reader::from_path(results("transmissibility.csv")).unwrap();
    let header: Vec<String> = reader.headers().unwrap().iter().map(String::from).collect();
    let rows: Vec<Vec<f64>> = reader
        .records()
        .map(|r| r.unwrap().iter().map(|x| x.parse().unwrap()).collect())
        .collect();
    let f: Vec<f64> = rows.iter().map(|r| r[0]).collect();
    (1..=6)
        .map(|j| {
            let h: Vec<f64> = rows.iter().map(|r| r[j]).collect();
            let (mut peak_hz, mut peak) = (0.0, 0.0);
            for (&fi, &hi) in f.iter().zip(&h) {
                if hi > peak {
                    (peak_hz, peak) = (fi, hi);
                }
            }
            let isolates_from_hz = f
                .iter()
                .zip(&h)
                .find(|(fi, hi)| **fi > peak_hz && **hi < 1.0)
                .map(|(fi, _)| *fi)
                .expect("isolates");
            let mean = |a: f64, b: f64| {
                let v: Vec<f64> = f
                    .iter()
                    .zip(&h)
                    .filter(|(fi, _)| (a..b).contains(*fi))
                    .map(|(_, hi)| *hi)
                    .collect();
                v.iter().sum::<f64>() / v.len() as f64
            };
            let s = Summary {
                peak,
                peak_hz,
                isolates_from_hz,
                mean_low: mean(0.5, 4.0),
                mean_high: mean(4.0, 20.0),
            };
            (header[j].clone(), s)
        })
        .collect()
}

/// The README's Table 1 is results/table1.md's, its Fig. 8 figures are results/'s curves, its
/// cab figures results/cabin.csv's; docs/fmus.md's cab table is results/cabin.md's.
#[test]
fn the_readme_and_docs_quote_the_committed_results() {
    let readme = read(xtask::workspace_root().join("README.md"));
    let header = "| suspension | input | mass [kg] | TFE_z | paper sim | dev | paper meas | s_tz [mm] | paper sim | dev | paper meas | SEAT | VDV seat |";
    let committed = read(results("table1.md"));
    let ours = markdown_table(&format!("\n{committed}"), header);
    let theirs = markdown_table(&readme, header);
    assert_eq!((ours.len(), theirs.len()), (18, 18));
    for (a, b) in theirs.iter().zip(&ours) {
        assert_eq!(a, b, "README's Table 1 vs results/table1.md");
    }

    // Fig. 8: the report's curve table and the README's sentence, from the committed curves.
    let curves = summaries();
    let report = read(results("report.md"));
    let fine = fine_peaks();
    let rows = markdown_table(
        &report,
        "| curve | peak | at | peak, 0.05 Hz bins | isolates from | mean 0.5-4 Hz | mean 4-20 Hz |",
    );
    assert_eq!(rows.len(), 6);
    for (row, ((name, c), (fine_name, p))) in rows.iter().zip(curves.iter().zip(&fine)) {
        assert_eq!(name, fine_name);
        let expected = [
            name.clone(),
            format!("{:.2}", c.peak),
            format!("{:.1} Hz", c.peak_hz),
            format!("{:.1} Hz", c.isolates_from_hz),
            format!("{:.2}", c.mean_low),
            format!("{:.2}", c.mean_high),
        ];
        let mut kept = row.clone();
        let resonance = kept.remove(3);
        assert_eq!(kept.as_slice(), expected, "report.md's curve table");
        let said = format!(
            "{:.2} at {:.2} Hz (random error {:.3}; ",
            p.h, p.hz, p.error
        );
        assert!(
            resonance.starts_with(&said),
            "{name}: {resonance} vs {said}"
        );
    }
    let curve = |name: &str| &curves.iter().find(|(n, _)| n == name).unwrap().1;
    let both = |kind: &str, f: &dyn Fn(&Summary) -> f64| {
        [55, 98].map(|m| f(curve(&format!("{kind} {m} kg"))))
    };
    let peaks = both("passive", &|c| c.peak);
    let reduction = [55, 98].map(|m| {
        100.0
            * (1.0
                - curve(&format!("semi-active {m} kg")).peak
                    / curve(&format!("passive {m} kg")).peak)
    });
    let fine_of = |name: &str| &fine.iter().find(|(n, _)| n == name).unwrap().1;
    let fine_passive = [55, 98].map(|m| fine_of(&format!("passive {m} kg")));
    let sentence = format!(
        "the passive seat resonates at {} Hz, with a peak |H| of {:.2} (55 kg) and {:.2} (98 kg) \
         in 0.05 Hz bins (random error {}; {:.2} and {:.2} at {} Hz in the 0.2 Hz bins the \
         checks use; the paper: about 50 % near the natural frequency), and isolates from {} Hz; \
         the semi-active seat lowers the peak by {} %; the active seat has the lowest mean \
         transmissibility below 4 Hz ({} against {} semi-active and {} passive)",
        range(&fine_passive.map(|p| p.hz), 2),
        fine_passive[0].h,
        fine_passive[1].h,
        range(&fine_passive.map(|p| p.error), 3),
        peaks[0],
        peaks[1],
        range(&both("passive", &|c| c.peak_hz), 1),
        range(&both("passive", &|c| c.isolates_from_hz), 1),
        range(&reduction, 0),
        range(&both("active", &|c| c.mean_low), 2),
        range(&both("semi-active", &|c| c.mean_low), 2),
        range(&both("passive", &|c| c.mean_low), 2),
    );
    let readme_prose = prose("README.md");
    assert!(readme_prose.contains(&sentence), "README lacks: {sentence}");

    // The cab: the largest two-way effect on TFE_z (frame or floor) per cab.
    let mut reader = csv::Reader::from_path(results("cabin.csv")).unwrap();
    let cab: Vec<Vec<String>> = reader
        .records()
        .map(|r| r.unwrap().iter().map(String::from).collect())
        .collect();
    let x = |r: &Vec<String>, i: usize| r[i].parse::<f64>().unwrap();
    let largest = |m_c: f64, columns: &[(usize, usize)]| {
        cab.iter()
            .filter(|r| x(r, 1) == m_c)
            .flat_map(|r| {
                columns
                    .iter()
                    .map(|&(a, b)| 100.0 * (x(r, a) / x(r, b) - 1.0).abs())
            })
            .fold(0.0, f64::max)
    };
    let both_columns = [(3, 4), (5, 6)];
    let sentence = format!(
        "feeding the seat's force back to the cab changes TFE_z by at most {:.1} % on a 300 kg cab \
         and {:.1} % on a 1500 kg one",
        largest(300.0, &both_columns),
        largest(1500.0, &both_columns)
    );
    assert!(readme_prose.contains(&sentence), "README lacks: {sentence}");

    // docs/fmus.md's cab table: results/cabin.md's rows, 55 / 98 kg in one cell.
    let cab_md = read(results("cabin.md"));
    let ours = markdown_table(&format!("\n{cab_md}"), cab_md.lines().next().unwrap());
    let docs = read(xtask::workspace_root().join("docs").join("fmus.md"));
    let theirs = markdown_table(
        &docs,
        "| seat | cab [kg] | TFE_z frame, two-way | one-way | effect | TFE_z floor, two-way | one-way | effect | s_tz two-way [mm] | one-way |",
    );
    assert_eq!(theirs.len(), 6);
    for (row, pair) in theirs.iter().zip(ours.chunks(2)) {
        let mut expected = vec![pair[0][0].clone(), pair[0][1].clone()];
        expected.extend((3..11).map(|j| format!("{} / {}", pair[0][j], pair[1][j])));
        assert_eq!(
            row, &expected,
            "docs/fmus.md's cab table vs results/cabin.md"
        );
    }
    let frame = |m_c: f64| {
        let v: Vec<f64> = cab
            .iter()
            .filter(|r| x(r, 1) == m_c)
            .map(|r| 100.0 * (x(r, 3) / x(r, 4) - 1.0).abs())
            .collect();
        range(&v, 1)
    };
    let sentence = format!(
        "The seat's force changes its TFE_z from the frame by {} % (300 kg cab) and {} % (1 500 kg), \
         from the floor by at most {:.1} %",
        frame(300.0),
        frame(1500.0),
        largest(300.0, &[(5, 6)]).max(largest(1500.0, &[(5, 6)]))
    );
    assert!(
        prose("docs/fmus.md").contains(&sentence),
        "docs/fmus.md lacks: {sentence}"
    );
}

/// The figures the tests assert are those the README and docs state.
#[test]
fn the_readme_states_the_figures_the_tests_assert() {
    use claims::*;
    let readme = prose("README.md");
    let pct = |x: f64| format!("{:.0}", 100.0 * x);
    let sentences = [
        format!(
            "reproduces {TFE_ROWS} of the paper's 18 simulated TFE_z within {} % and {S_TZ_ROWS} of \
             18 s_tz within {} % or {} mm, with active < semi-active < passive everywhere, and all 8 \
             Fig. 8 statements",
            pct(TFE_WITHIN),
            pct(S_TZ_WITHIN.0),
            S_TZ_WITHIN.1
        ),
        format!(
            "TFE_z within {} % of the paper's simulation: {TFE_ROWS} of 18; s_tz within {} % or {} \
             mm: {S_TZ_ROWS} of 18; active < semi-active < passive: {ORDERED_PAIRS} of 6 input/mass \
             pairs",
            pct(TFE_WITHIN),
            pct(S_TZ_WITHIN.0),
            S_TZ_WITHIN.1
        ),
        format!(
            "Against the measured columns (never used: the check) {MEASURED_TFE_ROWS} of 18 TFE_z \
             are within {} %",
            pct(MEASURED_TFE_WITHIN)
        ),
        format!(
            "All 8 checks hold ([report](results/report.md#fig-8-targets)), with margins (how far \
             each is from failing, in its relative units, `results/fig8.json`; 55 / 98 kg) of at \
             least {} / {} % (the passive peak), {} / {} % (semi-active), {} / {} % (active the \
             lowest) and {} / {} % (active's reduction), and over seeds 1-5 and in the `plain` and \
             `plain-step-first` couplings",
            FIG8_MARGINS_PCT[0].0,
            FIG8_MARGINS_PCT[0].1,
            FIG8_MARGINS_PCT[1].0,
            FIG8_MARGINS_PCT[1].1,
            FIG8_MARGINS_PCT[2].0,
            FIG8_MARGINS_PCT[2].1,
            FIG8_MARGINS_PCT[3].0,
            FIG8_MARGINS_PCT[3].1
        ),
        format!(
            "Over the 18 Table 1 rows both are within {COUPLING_TFE_PCT} % TFE_z and \
             {COUPLING_S_TZ_MM} mm s_tz of the default; at 0.125 ms the default moves by at most \
             {EIGHTH_STEP_TFE_PCT} % and plain is within {PLAIN_VS_EIGHTH_TFE_PCT} % of it"
        ),
    ];
    for s in sentences {
        assert!(readme.contains(&s), "README lacks: {s}");
    }
    let fmus = prose("docs/fmus.md");
    let s = format!(
        "For the calibrated seats at 1 ms this is one substep in at least {ONE_SUBSTEP_PCT} % of \
         the steps of every Table 1 row and never more than {MOST_SUBSTEPS_WORD}"
    );
    assert!(fmus.contains(&s), "docs/fmus.md lacks: {s}");
}
