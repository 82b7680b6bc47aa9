//! Calibration: the paper does not publish its seat coefficients, so a few physically
//! meaningful parameters per seat kind are identified from the paper's *simulated* Table 1
//! values (the measured columns stay out: they are the check), with a bounded Nelder-Mead
//! search. The result is a versioned parameter file, `calibration/<kind>.json`, which
//! `cargo xtask fmu` writes into the parameter bindings of `<kind>.ssp`.

use std::path::Path;

use fmi_master::Value;
use serde::{Deserialize, Serialize};

use crate::experiments::{paper, run_parallel, Case, Settings};

/// One free parameter: its bounds, and the FMU variables it sets (with a factor, so that one
/// physical quantity can set the plant's and the controller's copy, or a valve's gain with its
/// area).
#[derive(Debug, Clone, Copy)]
pub struct FreeParameter {
    pub name: &'static str,
    pub unit: &'static str,
    pub lower: f64,
    pub upper: f64,
    pub start: f64,
    pub meaning: &'static str,
    pub targets: &'static [(&'static str, f64)],
}

/// The free parameters of each seat kind.
pub fn free_parameters(kind: &str) -> Vec<FreeParameter> {
    match kind {
        "passive" => vec![
            FreeParameter {
                name: "c_d",
                unit: "N.s/m",
                lower: 300.0,
                upper: 5000.0,
                start: 1400.0,
                meaning: "hydraulic damper coefficient at the element (compression = rebound)",
                targets: &[("seat.c_d", 1.0), ("seat.c_d_rebound", 1.0)],
            },
            FreeParameter {
                name: "F_c",
                unit: "N",
                lower: 0.0,
                upper: 200.0,
                start: 40.0,
                meaning: "linkage friction",
                targets: &[("seat.F_c", 1.0)],
            },
            FreeParameter {
                name: "l_s0",
                unit: "m",
                lower: 0.06,
                upper: 0.3,
                start: 0.115,
                meaning: "air spring length at ride height (its stiffness: the natural frequency)",
                targets: &[("seat.l_s0", 1.0)],
            },
        ],
        "semi-active" => vec![
            FreeParameter {
                name: "K_a1",
                unit: "N/m",
                lower: -5000.0,
                upper: 0.0,
                start: 0.0,
                meaning: "controller gain on the relative displacement",
                targets: &[("control.K_a1", 1.0)],
            },
            FreeParameter {
                name: "K_a2",
                unit: "N.s/m",
                lower: -4000.0,
                upper: 0.0,
                start: -600.0,
                meaning: "controller skyhook gain",
                targets: &[("control.K_a2", 1.0)],
            },
            FreeParameter {
                name: "a0_mr",
                unit: "N.s/m",
                lower: 50.0,
                upper: 1500.0,
                start: 200.0,
                meaning: "MR damping at zero current (plant and controller model)",
                targets: &[("seat.a0_mr", 1.0), ("control.a0_mr", 1.0)],
            },
            FreeParameter {
                name: "F_c",
                unit: "N",
                lower: 0.0,
                upper: 200.0,
                start: 40.0,
                meaning: "linkage friction",
                targets: &[("seat.F_c", 1.0)],
            },
            FreeParameter {
                name: "l_s0",
                unit: "m",
                lower: 0.06,
                upper: 0.3,
                start: 0.115,
                meaning: "air spring length at ride height (its stiffness: the natural frequency)",
                targets: &[("seat.l_s0", 1.0)],
            },
        ],
        "active" => vec![
            FreeParameter {
                name: "K_a1",
                unit: "N/m",
                lower: -20000.0,
                upper: -2000.0,
                start: -10000.0,
                meaning: "controller gain on the relative displacement (at least 2000 N/m: the active spring must hold the ride height)",
                targets: &[("control.K_a1", 1.0)],
            },
            FreeParameter {
                name: "K_a2",
                unit: "N.s/m",
                lower: -20000.0,
                upper: 0.0,
                start: -8000.0,
                meaning: "controller skyhook gain",
                targets: &[("control.K_a2", 1.0)],
            },
            FreeParameter {
                name: "A_max",
                unit: "m2",
                lower: 2e-6,
                upper: 40e-6,
                start: 20e-6,
                meaning:
                    "valve size (largest effective area; gains k_I = k_E = A_max / u_max follow)",
                targets: &[
                    ("seat.A_max", 1.0),
                    ("control.A_max", 1.0),
                    ("seat.k_I", 0.1),
                    ("seat.k_E", 0.1),
                    ("control.k_I", 0.1),
                    ("control.k_E", 0.1),
                ],
            },
            FreeParameter {
                name: "t_v",
                unit: "s",
                lower: 0.002,
                upper: 0.08,
                start: 0.01,
                meaning: "valve time constant t_I = t_E (plant and controller model)",
                targets: &[
                    ("seat.t_I", 1.0),
                    ("seat.t_E", 1.0),
                    ("control.t_I", 1.0),
                    ("control.t_E", 1.0),
                ],
            },
        ],
        _ => Vec::new(),
    }
}

/// The FMU variables `(component, name, value)` that parameter values set.
pub fn assignments(free: &[FreeParameter], values: &[f64]) -> Vec<(String, String, Value)> {
    let mut out = Vec::new();
    for (p, &x) in free.iter().zip(values) {
        for (path, factor) in p.targets {
            let (c, n) = path.split_once('.').expect("component.name");
            out.push((c.to_owned(), n.to_owned(), Value::Real(x * factor)));
        }
    }
    out
}

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CalibratedParameter {
    pub name: String,
    pub value: f64,
    pub unit: String,
    pub lower: f64,
    pub upper: f64,
    pub default: f64,
    pub meaning: String,
    /// `component.variable` and factor of every FMU variable it sets.
    pub sets: Vec<(String, f64)>,
}

/// `calibration/<kind>.json`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CalibrationFile {
    pub format: u32,
    pub kind: String,
    pub objective: String,
    pub simulated_seconds: f64,
    pub seed: i32,
    pub evaluations: usize,
    pub cost: f64,
    pub parameters: Vec<CalibratedParameter>,
}

/// Cost: over the kind's six rows, (TFE / TFE_paper - 1)^2 + 0.25 (s_tz / s_tz_paper - 1)^2,
/// against the paper's simulated values.
pub const OBJECTIVE: &str = "sum over EM3, EM5, EM6 x 55, 98 kg of (TFE_z/TFE_z,paper,sim - 1)^2 + 0.25 (s_tz/s_tz,paper,sim - 1)^2";

pub fn cost(kind: &'static str, s: &Settings, threads: usize) -> Result<f64, String> {
    let cases: Vec<Case> = [3, 5, 6]
        .iter()
        .flat_map(|&class| {
            [55.0, 98.0].map(|body_mass| Case {
                kind,
                class,
                body_mass,
            })
        })
        .collect();
    let results = run_parallel(&cases, s, threads, &|_: &Case| {})?;
    Ok(cases
        .iter()
        .zip(&results)
        .map(|(c, r)| {
            let (tfe, s_tz, _, _) = paper(c.kind, c.class, c.body_mass).expect("Table 1 row");
            (r.tfe / tfe - 1.0).powi(2) + 0.25 * (r.s_tz_mm / s_tz - 1.0).powi(2)
        })
        .sum())
}

/// Nelder-Mead on the unit cube, from `x0`; returns (x, f, evaluations). The cube is reached
/// through u = (1 + sin z) / 2 with z free, so that the simplex never collapses on a face.
pub fn nelder_mead(
    f: &mut dyn FnMut(&[f64]) -> Result<f64, String>,
    x0: &[f64],
    step: f64,
    max_evaluations: usize,
) -> Result<(Vec<f64>, f64, usize), String> {
    let n = x0.len();
    let to_unit = |z: &[f64]| z.iter().map(|v| 0.5 * (1.0 + v.sin())).collect::<Vec<_>>();
    let mut evals = 0;
    let mut eval = |z: &[f64], evals: &mut usize| {
        *evals += 1;
        f(&to_unit(z))
    };
    let z0: Vec<f64> = x0
        .iter()
        .map(|u| (2.0 * u.clamp(0.0, 1.0) - 1.0).asin())
        .collect();
    let mut simplex: Vec<(Vec<f64>, f64)> = Vec::with_capacity(n + 1);
    let f0 = eval(&z0, &mut evals)?;
    simplex.push((z0.clone(), f0));
    for i in 0..n {
        let mut z = z0.clone();
        z[i] += if z[i] > 0.0 { -step } else { step };
        let fz = eval(&z, &mut evals)?;
        simplex.push((z, fz));
    }
    while evals < max_evaluations {
        simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
        let spread = simplex[n].1 - simplex[0].1;
        let size = (0..n)
            .map(|j| (simplex[n].0[j] - simplex[0].0[j]).abs())
            .fold(0.0, f64::max);
        if spread.abs() <= 1e-10 * simplex[0].1.abs().max(1e-300) || size < 1e-9 {
            break;
        }
        let centroid: Vec<f64> = (0..n)
            .map(|j| simplex[..n].iter().map(|p| p.0[j]).sum::<f64>() / n as f64)
            .collect();
        let along = |t: f64| {
            (0..n)
                .map(|j| centroid[j] + t * (simplex[n].0[j] - centroid[j]))
                .collect::<Vec<f64>>()
        };
        let zr = along(-1.0);
        let fr = eval(&zr, &mut evals)?;
        if fr < simplex[0].1 {
            let ze = along(-2.0);
            let fe = eval(&ze, &mut evals)?;
            simplex[n] = if fe < fr { (ze, fe) } else { (zr, fr) };
        } else if fr < simplex[n - 1].1 {
            simplex[n] = (zr, fr);
        } else {
            let zc = if fr < simplex[n].1 {
                along(-0.5)
            } else {
                along(0.5)
            };
            let fc = eval(&zc, &mut evals)?;
            if fc < simplex[n].1.min(fr) {
                simplex[n] = (zc, fc);
            } else {
                let best = simplex[0].0.clone();
                for p in simplex.iter_mut().skip(1) {
                    let z: Vec<f64> = (0..n).map(|j| best[j] + 0.5 * (p.0[j] - best[j])).collect();
                    let fz = eval(&z, &mut evals)?;
                    *p = (z, fz);
                }
            }
        }
    }
    simplex.sort_by(|a, b| a.1.total_cmp(&b.1));
    let (z, fz) = simplex.swap_remove(0);
    Ok((to_unit(&z), fz, evals))
}

/// Calibrates `kind` and writes `dir/<kind>.json`.
pub fn calibrate(
    kind: &'static str,
    s: &Settings,
    threads: usize,
    max_evaluations: usize,
    dir: &Path,
) -> Result<CalibrationFile, String> {
    let free = free_parameters(kind);
    if free.is_empty() {
        return Err(format!("no free parameters for {kind}"));
    }
    let to_value = |p: &FreeParameter, u: f64| p.lower + u * (p.upper - p.lower);
    let x0: Vec<f64> = free
        .iter()
        .map(|p| (p.start - p.lower) / (p.upper - p.lower))
        .collect();
    let mut f = |u: &[f64]| {
        let values: Vec<f64> = free.iter().zip(u).map(|(p, &x)| to_value(p, x)).collect();
        let mut settings = s.clone();
        settings.overrides.extend(assignments(&free, &values));
        let c = cost(kind, &settings, threads)?;
        eprintln!(
            "  {kind}: {} -> cost {c:.5}",
            free.iter()
                .zip(&values)
                .map(|(p, v)| format!("{} {v:.4e}", p.name))
                .collect::<Vec<_>>()
                .join(", ")
        );
        Ok(c)
    };
    let (u, best, evaluations) = nelder_mead(&mut f, &x0, 0.4, max_evaluations)?;
    let file = CalibrationFile {
        format: 1,
        kind: kind.to_owned(),
        objective: OBJECTIVE.to_owned(),
        simulated_seconds: s.duration - s.settle,
        seed: s.seed,
        evaluations,
        cost: best,
        parameters: free
            .iter()
            .zip(&u)
            .map(|(p, &x)| CalibratedParameter {
                name: p.name.to_owned(),
                value: to_value(p, x),
                unit: p.unit.to_owned(),
                lower: p.lower,
                upper: p.upper,
                default: p.start,
                meaning: p.meaning.to_owned(),
                sets: p.targets.iter().map(|(t, k)| (t.to_string(), *k)).collect(),
            })
            .collect(),
    };
    std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
    let path = dir.join(format!("{kind}.json"));
    let json = serde_json::to_string_pretty(&file).map_err(|e| e.to_string())?;
    std::fs::write(&path, json + "\n").map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(file)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nelder_mead_finds_a_bounded_minimum() {
        // Rosenbrock in the unit cube, minimum at (0.6, 0.36).
        let mut f = |x: &[f64]| Ok((0.6 - x[0]).powi(2) + 100.0 * (x[1] - x[0] * x[0]).powi(2));
        let (x, fx, n) = nelder_mead(&mut f, &[0.1, 0.9], 0.4, 3000).unwrap();
        assert!(
            fx < 1e-8 && (x[0] - 0.6).abs() < 1e-3 && (x[1] - 0.36).abs() < 2e-3,
            "{x:?} {fx} after {n}"
        );
        // A minimum outside the cube ends on its face.
        let mut g = |x: &[f64]| Ok((x[0] - 1.5).powi(2) + (x[1] - 0.3).powi(2));
        let (x, _, _) = nelder_mead(&mut g, &[0.5, 0.5], 0.4, 1000).unwrap();
        assert!(
            (x[0] - 1.0).abs() < 1e-6 && (x[1] - 0.3).abs() < 1e-3,
            "{x:?}"
        );
    }

    #[test]
    fn every_free_parameter_starts_inside_its_bounds() {
        for kind in crate::experiments::KINDS {
            for p in free_parameters(kind) {
                assert!(
                    p.lower < p.upper && (p.lower..=p.upper).contains(&p.start),
                    "{kind} {}",
                    p.name
                );
            }
        }
    }
}
