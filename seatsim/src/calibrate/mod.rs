//! Calibration: the paper does not publish its seat coefficients, so a few physically
//! meaningful parameters per seat kind are identified from the paper's *simulated* Table 1
//! values (the measured columns stay out: they are the check), with a bounded Nelder-Mead
//! search. The result is a versioned parameter file, `calibration/<kind>.json`, which
//! `cargo xtask fmu` writes into the parameter bindings of `<kind>.ssp`. Each file records the
//! `seatsim calibrate` command that made it and its first evaluations, so that a rerun can be
//! checked against it.
//!
//! - [`catalogue`]: the free parameters of each kind;
//! - [`objective`]: what a search minimizes;
//! - [`search`]: Nelder-Mead with a budget, random starts;
//! - [`sensitivity`]: how the rows answer each parameter.

use std::path::{Path, PathBuf};

use xtask::calibration::ReadError;

use crate::experiments::Settings;
use crate::{Error, Kind, Result};

pub mod catalogue;
pub mod objective;
pub mod search;
pub mod sensitivity;

pub use catalogue::{assignments, free_parameters, FreeParameter};
pub use objective::{
    evaluate, parse_aside, row_weight, Fig8Term, Objective, Outcome, PeakTerm, Terms, ASIDE_WEIGHT,
};
pub use search::{nelder_mead, random_starts};
pub use sensitivity::{best_linear_count, rows_within_targets_linear, sensitivity, sig};
// The file's types are shared with packaging, which writes the values into the systems.
pub use xtask::calibration::{CalibratedParameter, CalibrationFile, Evaluation};

/// Random starts: `count` searches of the budget each, from the start values times a
/// log-uniform factor in [1 / spread, spread] per parameter (seeded), the best kept.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Starts {
    pub count: usize,
    pub seed: u64,
    pub spread: f64,
}

/// Which evaluated point the file keeps.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Keep {
    /// The lowest cost.
    Best,
    /// The fewest rows outside the targets among the points whose Fig. 8 statements hold
    /// (those the terms speak for: the peak term's peaks within its floor and ceiling, or all
    /// eight with the Fig. 8 term), then the lowest cost; the lowest cost if no point qualifies. The cost is a
    /// smooth stand-in for these counts, and can trade a statement for rows.
    Targets,
}

/// One search, as `seatsim calibrate` runs it.
#[derive(Debug, Clone)]
pub struct Plan {
    pub kind: Kind,
    /// What the search moves, in catalogue order, and where it starts.
    pub free: Vec<FreeParameter>,
    pub start: Vec<f64>,
    /// Catalogue parameters held at a value (set in every run, recorded in the file).
    pub fixed: Vec<(FreeParameter, f64)>,
    pub terms: Terms,
    /// Largest number of cost evaluations per start.
    pub evaluations: usize,
    /// The initial simplex's step (in z, where u = (1 + sin z) / 2).
    pub simplex: f64,
    pub starts: Option<Starts>,
    pub keep: Keep,
    /// The command line that runs this plan, recorded in the file.
    pub command: String,
}

/// `dir/<kind>.json`.
pub fn file_path(kind: Kind, dir: &Path) -> PathBuf {
    dir.join(format!("{kind}.json"))
}

/// `dir/<kind>-sensitivity.md`, written by `seatsim sensitivity`.
pub fn sensitivity_path(kind: Kind, dir: &Path) -> PathBuf {
    dir.join(format!("{kind}-sensitivity.md"))
}

/// The calibration file of `kind` in `dir`, or `None` if there is none.
pub fn read_file(kind: Kind, dir: &Path) -> Result<Option<CalibrationFile>> {
    let path = file_path(kind, dir);
    CalibrationFile::read(&path).map_err(|e| match e {
        ReadError::Io(e) => Error::io(path, e),
        ReadError::Json(e) => Error::json(path, e),
    })
}

/// The values of `free` in an earlier `dir/<kind>.json`, by name; a parameter it lacks takes
/// its default.
pub fn earlier_values(kind: Kind, free: &[FreeParameter], dir: &Path) -> Result<Vec<f64>> {
    let file = read_file(kind, dir)?.ok_or_else(|| Error::NoCalibration {
        path: file_path(kind, dir),
    })?;
    Ok(free
        .iter()
        .map(|p| {
            file.parameters
                .iter()
                .find(|q| q.name == p.name)
                .map_or(p.start, |q| q.value.clamp(p.lower, p.upper))
        })
        .collect())
}

/// The index of the point `rule` keeps among `log` (not empty); the first of equals.
pub fn keep(log: &[Evaluation], rule: Keep) -> usize {
    let lowest = |ok: &dyn Fn(&Evaluation) -> bool| {
        log.iter()
            .enumerate()
            .filter(|(_, e)| ok(e))
            .min_by(|(_, a), (_, b)| match rule {
                Keep::Best => a.cost.total_cmp(&b.cost),
                Keep::Targets => a
                    .rows_outside
                    .cmp(&b.rows_outside)
                    .then(a.cost.total_cmp(&b.cost)),
            })
            .map(|(i, _)| i)
    };
    match rule {
        Keep::Best => lowest(&|_| true),
        Keep::Targets => lowest(&|o| o.fig8_holds).or_else(|| lowest(&|_| true)),
    }
    .expect("at least one evaluation")
}

/// Runs `plan` and writes its file into `dir`: `<kind>.json` (`<kind>-<mass>kg.json` for one
/// operator), `<kind>.new.json` instead if that exists and `overwrite` is not set. Returns
/// the file and where it went.
pub fn calibrate(
    plan: &Plan,
    s: &Settings,
    threads: usize,
    dir: &Path,
    overwrite: bool,
) -> Result<(CalibrationFile, PathBuf)> {
    let kind = plan.kind;
    let free = &plan.free;
    let mut base = s.clone();
    let held: Vec<FreeParameter> = plan.fixed.iter().map(|(p, _)| *p).collect();
    let held_values: Vec<f64> = plan.fixed.iter().map(|(_, x)| *x).collect();
    base.overrides.extend(assignments(&held, &held_values));
    let starts = match plan.starts {
        Some(k) => {
            let bounds: Vec<(f64, f64)> = free.iter().map(|p| (p.lower, p.upper)).collect();
            random_starts(&plan.start, &bounds, k.count, k.seed, k.spread)
        }
        None => vec![plan.start.clone()],
    };
    let mut log: Vec<Evaluation> = Vec::new();
    for (i, start) in starts.iter().enumerate() {
        if starts.len() > 1 {
            eprintln!("  {kind}: start {} of {}", i + 1, starts.len());
        }
        let x0: Vec<f64> = free
            .iter()
            .zip(start)
            .map(|(p, v)| ((v - p.lower) / (p.upper - p.lower)).clamp(0.0, 1.0))
            .collect();
        // Relative to the start, so that the start is evaluated at its value to the bit.
        let (start_of, x0_of) = (start.clone(), x0.clone());
        let to_value = |i: usize, u: f64| {
            let p = &free[i];
            (start_of[i] + (u - x0_of[i]) * (p.upper - p.lower)).clamp(p.lower, p.upper)
        };
        let mut f = |u: &[f64]| {
            let values: Vec<f64> = u.iter().enumerate().map(|(i, &x)| to_value(i, x)).collect();
            let mut settings = base.clone();
            settings.overrides.extend(assignments(free, &values));
            let o = evaluate(kind, &settings, threads, &plan.terms)?;
            eprintln!(
                "  {kind}: {} -> cost {:.5}, {} rows outside{}",
                free.iter()
                    .zip(&values)
                    .map(|(p, v)| format!("{} {v:.4e}", p.name))
                    .collect::<Vec<_>>()
                    .join(", "),
                o.cost,
                o.rows_outside,
                if o.fig8_holds { "" } else { ", Fig. 8 short" }
            );
            log.push(Evaluation {
                cost: o.cost,
                values,
                rows_outside: o.rows_outside,
                fig8_holds: o.fig8_holds,
            });
            Ok(o.cost)
        };
        nelder_mead(&mut f, &x0, plan.simplex, plan.evaluations)?;
    }
    let kept = keep(&log, plan.keep);
    let best = &log[kept];
    let value_of = |p: &FreeParameter| -> Option<(f64, bool)> {
        if let Some(i) = free.iter().position(|q| q.name == p.name) {
            return Some((best.values[i], true));
        }
        plan.fixed
            .iter()
            .find(|(q, _)| q.name == p.name)
            .map(|(_, x)| (*x, false))
    };
    let parameters = free_parameters(kind)
        .iter()
        .filter_map(|p| {
            let (value, searched) = value_of(p)?;
            Some(CalibratedParameter {
                name: p.name.to_owned(),
                value,
                unit: p.unit.to_owned(),
                lower: p.lower,
                upper: p.upper,
                default: p.start,
                meaning: p.meaning.to_owned(),
                sets: p.targets.iter().map(|(t, k)| (t.to_string(), *k)).collect(),
                free: searched,
            })
        })
        .collect();
    let file = CalibrationFile {
        format: 1,
        kind: kind.to_string(),
        objective: plan.terms.text(),
        simulated_seconds: s.duration - s.settle,
        seed: s.seed,
        evaluations: log.len(),
        cost: best.cost,
        rows_outside: Some(best.rows_outside),
        fig8_holds: Some(best.fig8_holds),
        parameters,
        command: Some(plan.command.clone()),
        first_evaluations: log.iter().take(free.len() + 1).cloned().collect(),
    };
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let stem = match plan.terms.mass {
        Some(m) => format!("{kind}-{m}kg"),
        None => kind.to_string(),
    };
    // A committed set is replaced only when asked: a short or differently weighted search
    // would otherwise overwrite it with something worse.
    let path = match dir.join(format!("{stem}.json")) {
        p if p.exists() && !overwrite => dir.join(format!("{stem}.new.json")),
        p => p,
    };
    let json = serde_json::to_string_pretty(&file).map_err(|e| Error::json(&path, e))?;
    std::fs::write(&path, json + "\n").map_err(|e| Error::io(&path, e))?;
    Ok((file, path))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn at(cost: f64, rows_outside: usize, fig8_holds: bool) -> Evaluation {
        Evaluation {
            cost,
            values: vec![cost],
            rows_outside,
            fig8_holds,
        }
    }

    #[test]
    fn the_kept_point_is_the_lowest_cost_or_the_fewest_rows_outside_where_fig8_holds() {
        let log = [
            at(5.0, 1, true),
            at(2.0, 2, true),
            at(1.0, 0, false),
            at(4.0, 1, true),
        ];
        assert_eq!(keep(&log, Keep::Best), 2);
        // Among those whose statements hold: one row outside, then the lower cost.
        assert_eq!(keep(&log, Keep::Targets), 3);
        // None holds: the fewest rows outside.
        let none = [at(3.0, 2, false), at(4.0, 1, false)];
        assert_eq!(keep(&none, Keep::Targets), 1);
        // Equals: the first.
        assert_eq!(
            keep(&[at(1.0, 0, true), at(1.0, 0, true)], Keep::Targets),
            0
        );
    }
}
