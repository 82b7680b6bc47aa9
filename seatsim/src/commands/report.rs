//! `seatsim report`: results/report.md.

use super::prelude::*;
use super::{table1, transmissibility};

/// Table 1, its spread over `seeds` seeds, the convergence runs, the transmissibility and
/// the calibration files, as results/report.md.
pub fn write_report(
    sim: &Sim,
    out: &std::path::Path,
    seeds: usize,
    calibration_dir: &std::path::Path,
) -> Result<()> {
    // One line per phase on stderr, piped or not: which phase, time so far, a rough ETA.
    let phases = 2 + seeds.max(1) - 1 + 3;
    let started = std::time::Instant::now();
    let phase = |k: usize, name: &str| {
        let spent = started.elapsed().as_secs_f64();
        let eta = if k > 1 {
            format!(
                ", about {:.0} s left",
                spent / (k - 1) as f64 * (phases + 1 - k) as f64
            )
        } else {
            String::new()
        };
        eprintln!("report: phase {k} of {phases}: {name} ({spent:.0} s so far{eta})");
    };
    phase(1, "Table 1");
    let rows = table1(sim, out)?;
    let settings = sim.settings()?;
    let cases = experiments::table1_cases();
    let mut variants: Vec<(String, Settings)> = Vec::new();
    for k in 1..seeds.max(1) {
        let mut s = settings.clone();
        s.seed = settings.seed.wrapping_add(k as i32);
        variants.push((format!("seed {}", s.seed), s));
    }
    let mut half = settings.clone();
    half.step *= 0.5;
    variants.push(("half step".into(), half));
    let mut double = settings.clone();
    double.duration = settings.settle + 2.0 * (settings.duration - settings.settle);
    variants.push(("double period".into(), double));
    let mut fine = settings.clone();
    fine.overrides.push((
        "seat".into(),
        "internalStep".into(),
        Value::Real(report::FINE_STEP),
    ));
    variants.push((format!("internalStep {:e}", report::FINE_STEP), fine));
    let mut results = Vec::new();
    for (k, (name, s)) in variants.iter().enumerate() {
        phase(k + 2, &format!("Table 1 at {name}"));
        let bar = progress_bar(cases.len());
        bar.set_prefix(name.clone());
        results.push(experiments::run_parallel(
            &cases,
            s,
            sim.threads(),
            &|_: &Case| bar.inc(1),
        )?);
        bar.finish_and_clear();
    }
    let fine_step = results.pop().expect("fine internal step run");
    let double_duration = results.pop().expect("double period run");
    let half_step = results.pop().expect("half step run");
    let other_seeds = variants.iter().map(|(_, s)| s.seed).zip(results).collect();
    phase(phases, "Fig. 8");
    let figure = transmissibility(sim, out, 5, &[55.0, 98.0])?;
    let mut calibrations = Vec::new();
    for kind in Kind::ALL {
        calibrations.extend(calibrate::read_file(kind, calibration_dir)?);
    }
    let study = report::Study {
        settings,
        rows,
        other_seeds,
        half_step,
        double_duration,
        fine_step,
        curves: figure.summaries,
        fig8: figure.checks,
        calibrations,
        calibration_notes: std::fs::read_to_string(calibration_dir.join("README.md")).ok(),
        sensitivities: Kind::ALL
            .into_iter()
            .filter_map(|k| {
                let path = calibrate::sensitivity_path(k, calibration_dir);
                std::fs::read_to_string(path).ok().map(|t| (k, t))
            })
            .collect(),
    };
    println!("{}", study.convergence());
    println!("{}", study.internal_step());
    println!("{}", study.fig8_agreement());
    let path = out.join("report.md");
    std::fs::write(&path, study.markdown()).map_err(|e| Error::io(&path, e))?;
    eprintln!("wrote {}", path.display());
    Ok(())
}

/// `seatsim report`, quick or in full.
pub fn report(
    mut sim: Sim,
    out: Option<PathBuf>,
    seeds: Option<usize>,
    quick: bool,
    calibration_dir: &std::path::Path,
) -> Result<()> {
    let (out, seeds) = if quick {
        // The default duration is the paper's; a quick report shortens only that.
        if sim.duration == 362.0 {
            sim.duration = 62.0;
        }
        (
            out.unwrap_or_else(|| PathBuf::from("target/report-quick")),
            seeds.unwrap_or(2),
        )
    } else {
        (
            out.unwrap_or_else(|| PathBuf::from("results")),
            seeds.unwrap_or(5),
        )
    };
    std::fs::create_dir_all(&out).map_err(|e| Error::io(&out, e))?;
    write_report(&sim, &out, seeds, calibration_dir)
}
