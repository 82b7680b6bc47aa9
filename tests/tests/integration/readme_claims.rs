//! README claims beyond the headline, on fresh full-length runs: Table 1 in the three couplings
//! and at an eighth of the step (docs/masters.md's table), the Fig. 8 statements over seeds 1-5
//! and in the plain couplings, and the calibrated seats' substeps. Thresholds:
//! `integration_tests::claims`.

use fmi_master::Value;
use integration_tests::claims::{self, prose};
use integration_tests::{full_run, get, json, open_ssp};

/// The largest difference of `a` against `b` over the rows: TFE_z [%], s_tz [mm].
fn largest(a: &[serde_json::Value], b: &[serde_json::Value]) -> (f64, f64) {
    assert_eq!(a.len(), 18);
    a.iter().zip(b).fold((0.0, 0.0), |(t, s), (x, y)| {
        (
            t.max(100.0 * (get(x, "tfe") / get(y, "tfe") - 1.0).abs()),
            s.max((get(x, "s_tz_mm") - get(y, "s_tz_mm")).abs()),
        )
    })
}

/// All 18 rows in the plain couplings within the README's bounds of the default, the default at
/// 0.125 ms too, and docs/masters.md's table and summary are these runs'.
#[test]
fn table1_in_every_coupling_and_at_an_eighth_of_the_step_keeps_the_readme_s_bounds() {
    let run =
        |name: &str, extra: &[&str]| json(full_run("table1", name, extra).dir.join("table1.json"));
    let default = run("couplings_default", &[]);
    let plain = run("couplings_plain", &["--master", "plain"]);
    let step_first = run("couplings_step_first", &["--master", "plain-step-first"]);
    let eighth = run("couplings_eighth", &["--step", "0.000125"]);
    let (p, sf, e, pe) = (
        largest(&plain, &default),
        largest(&step_first, &default),
        largest(&eighth, &default),
        largest(&plain, &eighth),
    );
    println!(
        "largest differences: plain {:.4} % / {:.3} mm, plain-step-first {:.4} % / {:.3} mm, \
         0.125 ms {:.4} % / {:.3} mm, plain vs 0.125 ms {:.4} % / {:.3} mm",
        p.0, p.1, sf.0, sf.1, e.0, e.1, pe.0, pe.1
    );
    for (what, (t, s)) in [("plain", p), ("plain-step-first", sf)] {
        assert!(
            t <= claims::COUPLING_TFE_PCT && s <= claims::COUPLING_S_TZ_MM,
            "{what} vs default: {t:.4} % TFE_z, {s:.3} mm s_tz"
        );
    }
    assert!(e.0 <= claims::EIGHTH_STEP_TFE_PCT, "0.125 ms: {e:?}");
    assert!(
        pe.0 <= claims::PLAIN_VS_EIGHTH_TFE_PCT,
        "plain vs 0.125 ms: {pe:?}"
    );

    let docs =
        std::fs::read_to_string(xtask::workspace_root().join("docs").join("masters.md")).unwrap();
    let header = "| suspension | input | kg | TFE_z default | plain | plain-step-first | 0.125 ms | s_tz default | plain | 0.125 ms |";
    let rows = integration_tests::markdown_table(&docs, header);
    assert_eq!(rows.len(), 18);
    let change = |x: &serde_json::Value, y: &serde_json::Value| {
        format!(
            "{:.4} ({:+.2} %)",
            get(x, "tfe"),
            100.0 * (get(x, "tfe") / get(y, "tfe") - 1.0)
        )
    };
    for (i, row) in rows.iter().enumerate() {
        let (d, pl, sf, e) = (&default[i], &plain[i], &step_first[i], &eighth[i]);
        let expected = [
            d["suspension"].as_str().unwrap().to_owned(),
            d["input"].as_str().unwrap().to_owned(),
            format!("{}", get(d, "body_mass_kg")),
            format!("{:.4}", get(d, "tfe")),
            change(pl, d),
            format!("{:.4}", get(sf, "tfe")),
            change(e, d),
            format!("{:.1}", get(d, "s_tz_mm")),
            format!("{:.1}", get(pl, "s_tz_mm")),
            format!("{:.1}", get(e, "s_tz_mm")),
        ];
        assert_eq!(row.as_slice(), expected, "docs/masters.md, row {i}");
    }
    let masters = prose("docs/masters.md");
    for (what, (t, s)) in [
        ("plain vs default", p),
        ("plain-step-first vs default", sf),
        ("0.125 ms vs default", e),
        ("plain vs 0.125 ms", pe),
    ] {
        let line = format!("largest difference, {what}: TFE {t:.3} %, s_tz {s:.2} mm");
        assert!(masters.contains(&line), "docs/masters.md lacks: {line}");
    }
}

/// The passive peak |H| a fig8.json's first statement of `mass` measured ("peak 1.36 at ...").
fn passive_peak(statements: &[serde_json::Value], mass: f64) -> f64 {
    let s = statements
        .iter()
        .find(|s| get(s, "mass_kg") == mass)
        .expect("a statement of the mass");
    let measured = s["measured"].as_str().unwrap();
    measured["peak ".len()..measured.find(" at ").unwrap()]
        .parse()
        .unwrap_or_else(|_| panic!("{measured}"))
}

/// README: all 8 Fig. 8 statements hold over seeds 1-5 and in the `plain` and
/// `plain-step-first` couplings; docs/fmus.md: the passive peaks there.
#[test]
fn fig8_holds_over_seeds_1_to_5_and_in_the_plain_couplings() {
    let judged = |name: &str, extra: &[&str]| {
        let statements = json(
            full_run("transmissibility", name, extra)
                .dir
                .join("fig8.json"),
        );
        assert_eq!(statements.len(), 8, "{name}");
        for s in &statements {
            println!(
                "{name}: {} kg, {}: margin {:.4}",
                s["mass_kg"],
                s["what"],
                get(s, "margin")
            );
            assert_eq!(s["holds"], true, "{name}: {s}");
        }
        [55.0, 98.0].map(|m| passive_peak(&statements, m))
    };
    let mut seeds = Vec::new();
    for seed in 1..=5 {
        let seed = seed.to_string();
        seeds.extend(judged(&format!("fig8_seed{seed}"), &["--seed", &seed]));
    }
    let couplings =
        ["plain", "plain-step-first"].map(|m| judged(&format!("fig8_{m}"), &["--master", m]));
    let lo = seeds.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = seeds.iter().copied().fold(0.0, f64::max);
    assert_eq!(couplings[0], couplings[1], "{couplings:?}");
    let sentence = format!(
        "the passive peaks are {lo:.2}-{hi:.2} over those seeds and {:.2} / {:.2} in those couplings",
        couplings[0][0], couplings[0][1]
    );
    assert!(
        prose("docs/fmus.md").contains(&sentence),
        "docs/fmus.md lacks: {sentence}"
    );
}

/// docs/fmus.md: with `internalStep = 0` the calibrated seats take one RK4 substep in nearly
/// every 1 ms step, from the plant's own `substeps` output over every Table 1 row (362 s).
#[test]
fn the_calibrated_seats_take_one_substep_per_step() {
    let cases: Vec<(&str, i32, f64)> = ["passive", "semi-active", "active"]
        .into_iter()
        .flat_map(|k| {
            [3, 5, 6]
                .into_iter()
                .flat_map(move |c| [55.0, 98.0].map(|m| (k, c, m)))
        })
        .collect();
    let count = |&(kind, class, mass): &(&str, i32, f64)| {
        let mut ssp = open_ssp(kind);
        ssp.system
            .parameter("floor", "spectralClass", Value::Integer(class))
            .unwrap();
        ssp.system
            .parameter("seat", "bodyMass", Value::Real(mass))
            .unwrap();
        let rec = ssp
            .system
            .run(0.0, 362.0, 1e-3, &["seat.substeps"])
            .unwrap_or_else(|e| panic!("{kind} EM{class} {mass} kg: {e}"));
        // The first row is the start (0 substeps); then one per step.
        let n = &rec.column("seat.substeps").unwrap()[1..];
        assert_eq!(n.len(), 362_000);
        let mut by_count = vec![0usize; claims::MOST_SUBSTEPS + 2];
        for &k in n {
            by_count[(k as usize).min(claims::MOST_SUBSTEPS + 1)] += 1;
        }
        by_count
    };
    // Two threads: about 25 s for the 18 rows.
    let counts: Vec<Vec<usize>> = std::thread::scope(|s| {
        let halves: Vec<_> = cases
            .chunks(9)
            .map(|half| s.spawn(move || half.iter().map(count).collect::<Vec<_>>()))
            .collect();
        halves.into_iter().flat_map(|h| h.join().unwrap()).collect()
    });
    for ((kind, class, mass), c) in cases.iter().zip(&counts) {
        let one = 100.0 * c[1] as f64 / 362_000.0;
        println!("{kind} EM{class} {mass} kg: substeps per step {c:?} (0, 1, 2, more): one in {one:.2} %");
        assert_eq!(
            c[0], 0,
            "{kind} EM{class} {mass} kg: a step without substeps"
        );
        assert_eq!(
            c[claims::MOST_SUBSTEPS + 1],
            0,
            "{kind} EM{class} {mass} kg: steps with more than {} substeps",
            claims::MOST_SUBSTEPS
        );
        assert!(
            one >= claims::ONE_SUBSTEP_PCT,
            "{kind} EM{class} {mass} kg: one substep in {one:.2} % of the steps"
        );
    }
    // The docs' shares of two substeps, the largest of each kind's rows.
    let two = |kind: &str| {
        cases
            .iter()
            .zip(&counts)
            .filter(|((k, ..), _)| *k == kind)
            .map(|(_, c)| 100.0 * c[2] as f64 / 362_000.0)
            .fold(0.0, f64::max)
    };
    let sentence = format!(
        "two around stick-slip transitions: up to {:.1} % of the passive seat's steps, {:.1} % of \
         the semi-active's, {:.2} % of the active's",
        two("passive"),
        two("semi-active"),
        two("active")
    );
    assert!(
        prose("docs/fmus.md").contains(&sentence),
        "docs/fmus.md lacks: {sentence}"
    );
}

/// The README's "In any FMI master" table (EM5, seed 1, 120 s at 1 ms, from 2 s): the Rust
/// master's rows and the fmpy `simulate_ssp` and libcosim rows, which are plain-step-first's
/// to the last bit (closed_loop.rs shows it at 20 s), from fresh runs.
#[test]
fn the_readme_s_master_table_is_a_fresh_run_s() {
    let readme = std::fs::read_to_string(xtask::workspace_root().join("README.md")).unwrap();
    let row = |start: &str| -> Vec<String> {
        let line = readme
            .lines()
            .find(|l| l.starts_with(start))
            .unwrap_or_else(|| panic!("the README has no row {start:?}"));
        line.trim_matches('|')
            .split('|')
            .skip(1)
            .map(|c| c.trim().to_owned())
            .collect()
    };
    let cases = [
        ("passive", 55.0),
        ("passive", 98.0),
        ("semi-active", 55.0),
        ("semi-active", 98.0),
        ("active", 55.0),
        ("active", 98.0),
    ];
    let cells = |coupling: fmi_master::Coupling| -> Vec<String> {
        std::thread::scope(|s| {
            let runs: Vec<_> = cases
                .iter()
                .map(|&(kind, mass)| {
                    s.spawn(move || {
                        let (tfe, s_tz) =
                            integration_tests::run_ssp(kind, 5, mass, 120.0, 1e-3, coupling);
                        format!("{tfe:.4} / {:.1}", 1e3 * s_tz)
                    })
                })
                .collect();
            runs.into_iter().map(|r| r.join().unwrap()).collect()
        })
    };
    use fmi_master::Coupling::{Extrapolating, Plain, PlainStepFirst, Propagating};
    let default = cells(Propagating);
    println!("default: {default:?}");
    assert_eq!(row("| Rust master, default |"), default);
    assert_eq!(row("| fmpy, `examples/fmpy_seat.py`"), default);
    let plain = cells(Plain);
    assert_eq!(row("| Rust master, `--master plain` |"), plain);
    // OMSimulator's rows were measured outside CI, where they equalled these two sample by
    // sample; here they are held to our fresh numbers.
    assert_eq!(row("| OMSimulator 2.1.3, held inputs"), plain);
    let extrapolating = cells(Extrapolating);
    assert_eq!(
        row("| Rust master, `--master extrapolating`"),
        extrapolating
    );
    assert_eq!(
        row("| OMSimulator 2.1.3, `--inputExtrapolation=true`"),
        extrapolating
    );
    let step_first = cells(PlainStepFirst);
    assert_eq!(row("| fmpy 0.3.32 `simulate_ssp`"), step_first);
    assert_eq!(row("| libcosim (libcosimpy 0.0.6"), step_first);
}
