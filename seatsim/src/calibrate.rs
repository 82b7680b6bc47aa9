//! Calibration: the paper does not publish its seat coefficients, so a few physically
//! meaningful parameters per seat kind are identified from the paper's *simulated* Table 1
//! values (the measured columns stay out: they are the check), with a bounded Nelder-Mead
//! search. The result is a versioned parameter file, `calibration/<kind>.json`, which
//! `cargo xtask fmu` writes into the parameter bindings of `<kind>.ssp`.

use std::path::{Path, PathBuf};

use fmi_master::Value;
use xtask::calibration::ReadError;

use crate::experiments::{
    kind_cases, paper, run_case, run_parallel, s_tz_tolerance_mm, Case, Settings, TFE_TOLERANCE,
};
use crate::{fig8, Error, Kind, Result};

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

/// Linkage friction, free in every seat kind.
const FRICTION: FreeParameter = FreeParameter {
    name: "F_c",
    unit: "N",
    lower: 0.0,
    upper: 200.0,
    start: 40.0,
    meaning: "linkage friction",
    targets: &[("seat.F_c", 1.0)],
};

/// The linkage friction's Stribeck term, free in every seat kind.
const STRIBECK_EXCESS: FreeParameter = FreeParameter {
    name: "F_st",
    unit: "N",
    lower: 0.0,
    upper: 200.0,
    start: 0.0,
    meaning:
        "Stribeck excess of the linkage friction: breakaway F_c + F_st at rest, F_c in sliding",
    targets: &[("seat.F_st", 1.0)],
};

const STRIBECK_VELOCITY: FreeParameter = FreeParameter {
    name: "v_st",
    unit: "m/s",
    lower: 0.002,
    upper: 0.1,
    start: 0.02,
    meaning: "Stribeck velocity: where the friction falls from breakaway to F_c",
    targets: &[("seat.v_st", 1.0)],
};

/// Air spring length, free in the passive and the semi-active seat.
const SPRING_LENGTH: FreeParameter = FreeParameter {
    name: "l_s0",
    unit: "m",
    lower: 0.06,
    upper: 0.3,
    start: 0.115,
    meaning: "air spring length at ride height (its stiffness: the natural frequency)",
    targets: &[("seat.l_s0", 1.0)],
};

/// The hydraulic damper's coefficient (docs/model.md's 1400 N s/m to start), free in the passive
/// seat (compression; rebound beside it) and the active seat (both ways).
const DAMPER: FreeParameter = FreeParameter {
    name: "c_d",
    unit: "N.s/m",
    lower: 300.0,
    upper: 5000.0,
    start: 1400.0,
    meaning: "hydraulic damper coefficient at the element, compression",
    targets: &[("seat.c_d", 1.0)],
};

/// The hydraulic damper's load law, free in the passive and the active seat.
const DAMPER_LOAD_LAW: FreeParameter = FreeParameter {
    name: "n_cd",
    unit: "1",
    lower: 0.0,
    upper: 1.0,
    start: 0.0,
    meaning: "load exponent of the damper: c_d, c_d_rebound scale with (m_carried / 75 kg)^n_cd",
    targets: &[("seat.n_cd", 1.0)],
};

/// The free parameters of each seat kind.
pub fn free_parameters(kind: Kind) -> Vec<FreeParameter> {
    match kind {
        Kind::Passive => vec![
            DAMPER,
            FreeParameter {
                name: "c_d_rebound",
                meaning: "hydraulic damper coefficient at the element, rebound",
                targets: &[("seat.c_d_rebound", 1.0)],
                ..DAMPER
            },
            FRICTION,
            FreeParameter {
                name: "v_eps",
                unit: "m/s",
                lower: 0.001,
                upper: 0.05,
                start: 0.005,
                meaning: "friction regularization: tanh(r' / v_eps), the slope F_c / v_eps below it",
                targets: &[("seat.v_eps", 1.0)],
            },
            SPRING_LENGTH,
            FreeParameter {
                name: "r_free",
                unit: "m",
                lower: 0.015,
                upper: 0.05,
                start: 0.04,
                meaning: "free travel to the end-stop buffers, each way",
                targets: &[("seat.r_free", 1.0)],
            },
            DAMPER_LOAD_LAW,
            STRIBECK_EXCESS,
            STRIBECK_VELOCITY,
        ],
        Kind::SemiActive => vec![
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
                name: "b0_mr",
                unit: "N",
                lower: 0.0,
                upper: 60.0,
                start: 10.0,
                meaning: "MR yield force at zero current (plant and controller model)",
                targets: &[("seat.b0_mr", 1.0), ("control.b0_mr", 1.0)],
            },
            FRICTION,
            STRIBECK_EXCESS,
            STRIBECK_VELOCITY,
            SPRING_LENGTH,
            FreeParameter {
                name: "v_eps_control",
                unit: "m/s",
                lower: 1e-6,
                upper: 0.005,
                start: 0.005,
                meaning: "the controller's tanh(l_d' / v_eps) in its MR inverse model (1e-6: the paper's sgn, eq. 12-13)",
                targets: &[("control.v_eps", 1.0)],
            },
        ],
        Kind::Active => vec![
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
            FRICTION,
            STRIBECK_EXCESS,
            STRIBECK_VELOCITY,
            FreeParameter {
                meaning: "the active seat's own hydraulic damper at the element, both directions",
                targets: &[("seat.c_d", 1.0), ("seat.c_d_rebound", 1.0)],
                ..DAMPER
            },
            DAMPER_LOAD_LAW,
        ],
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

// The file's types are shared with packaging, which writes the values into the systems.
pub use xtask::calibration::{CalibratedParameter, CalibrationFile};

/// What the search minimizes, over the kind's six rows against the paper's simulated values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Objective {
    /// Relative least squares, s_tz at a quarter weight.
    LeastSquares,
    /// The targets as a smooth function: each error in units of its tolerance (TFE_z 10 %,
    /// s_tz 15 % or 5 mm), squared, s_tz at half weight, plus a penalty that dominates once an
    /// error passes 0.9 of its tolerance, so that the search trades a good row for a failing one.
    Targets,
}

impl Objective {
    /// The formula, as recorded in the calibration file.
    pub fn text(self) -> &'static str {
        match self {
            Objective::LeastSquares => "sum over EM3, EM5, EM6 x 55, 98 kg of (TFE_z/TFE_z,paper,sim - 1)^2 + 0.25 (s_tz/s_tz,paper,sim - 1)^2",
            Objective::Targets => "sum over EM3, EM5, EM6 x 55, 98 kg of e_T^2 + 0.5 e_s^2 + 200 (max(0, |e_T| - 0.9)^2 + max(0, |e_s| - 0.9)^2), e_T = (TFE_z/TFE_z,paper,sim - 1)/0.10, e_s = (s_tz - s_tz,paper,sim)/max(0.15 s_tz,paper,sim, 5 mm)",
        }
    }

    /// One row's share of the cost, from its TFE_z and s_tz [mm] and the paper's values.
    pub fn row_cost(self, tfe: f64, s_tz_mm: f64, paper_tfe: f64, paper_s_tz_mm: f64) -> f64 {
        match self {
            Objective::LeastSquares => {
                (tfe / paper_tfe - 1.0).powi(2) + 0.25 * (s_tz_mm / paper_s_tz_mm - 1.0).powi(2)
            }
            Objective::Targets => {
                let e_t = (tfe / paper_tfe - 1.0) / TFE_TOLERANCE;
                let e_s = (s_tz_mm - paper_s_tz_mm) / s_tz_tolerance_mm(paper_s_tz_mm);
                let hinge = |e: f64| (e.abs() - 0.9).max(0.0).powi(2);
                e_t * e_t + 0.5 * e_s * e_s + 200.0 * (hinge(e_t) + hinge(e_s))
            }
        }
    }
}

/// The Fig. 8 part of the objective: its weight, and the EM5 curves of every seat kind as
/// they are now (the kind being calibrated replaces its own by each candidate's).
#[derive(Debug, Clone, Default)]
pub struct Fig8Term {
    pub weight: f64,
    pub reference: Vec<fig8::Curve>,
}

impl Fig8Term {
    /// The EM5 curves, 55 and 98 kg, of the three seats as `s` runs them.
    pub fn new(weight: f64, s: &Settings, threads: usize) -> Result<Fig8Term> {
        if weight <= 0.0 {
            return Ok(Fig8Term::default());
        }
        let cases: Vec<Case> = Kind::ALL
            .iter()
            .flat_map(|&kind| {
                [55.0, 98.0].map(|body_mass| Case {
                    kind,
                    class: 5,
                    body_mass,
                })
            })
            .collect();
        let reference = crate::experiments::parallel_map(
            &cases,
            threads,
            &|c: &Case| {
                let (_, rec) = run_case(c, s)?;
                Ok(fig8::curve(c.kind, c.body_mass, &rec, s.settle, s.step))
            },
            &|_: &Case| {},
        )?;
        Ok(Fig8Term { weight, reference })
    }

    /// Weight times the penalty of the statements with `own` in place of the kind's curves.
    pub fn cost(&self, own: &[fig8::Curve]) -> f64 {
        if self.weight <= 0.0 {
            return 0.0;
        }
        let checks: Vec<Vec<fig8::Statement>> = [55.0, 98.0]
            .iter()
            .map(|&mass| {
                let get = |k: Kind| {
                    own.iter()
                        .chain(&self.reference)
                        .find(|c| c.kind == k && c.mass == mass)
                        .expect("a curve of every kind and mass")
                };
                fig8::check(get(Kind::Passive), get(Kind::SemiActive), get(Kind::Active))
            })
            .collect();
        self.weight * fig8::penalty(&checks)
    }
}

/// The weight of a row set aside (`--aside`): small, so that a row no set reaches together with
/// the rest does not spread its miss over the others, but not 0, so that it does not run off.
pub const ASIDE_WEIGHT: f64 = 0.02;

/// Table 1 rows `(class, mass)` from `EM5:98,EM3:55`; each must be a row of `kind`.
pub fn parse_aside(text: &str, kind: Kind) -> Result<Vec<(i32, f64)>> {
    text.split(',')
        .filter(|t| !t.is_empty())
        .map(|item| {
            let bad = || {
                Error::argument(
                    format!("--aside {item}"),
                    format!("not a Table 1 row of the {kind} seat (EM3:55 .. EM6:98)"),
                )
            };
            let (em, mass) = item.split_once(':').ok_or_else(bad)?;
            let class: i32 = em
                .strip_prefix("EM")
                .and_then(|c| c.parse().ok())
                .ok_or_else(bad)?;
            let mass: f64 = mass.parse().map_err(|_| bad())?;
            paper(kind, class, mass).ok_or_else(bad)?;
            Ok((class, mass))
        })
        .collect()
}

/// The weight of one row in the cost: [`ASIDE_WEIGHT`] for the rows in `aside`, else 1.
pub fn row_weight(c: &Case, aside: &[(i32, f64)]) -> f64 {
    if aside.iter().any(|&(k, m)| k == c.class && m == c.body_mass) {
        ASIDE_WEIGHT
    } else {
        1.0
    }
}

pub fn cost(
    kind: Kind,
    s: &Settings,
    threads: usize,
    objective: Objective,
    aside: &[(i32, f64)],
    fig8: &Fig8Term,
) -> Result<f64> {
    let cases = kind_cases(kind);
    let results = crate::experiments::parallel_map(
        &cases,
        threads,
        &|c: &Case| {
            let (criteria, rec) = run_case(c, s)?;
            let curve = (fig8.weight > 0.0 && c.class == 5)
                .then(|| fig8::curve(c.kind, c.body_mass, &rec, s.settle, s.step));
            Ok((criteria, curve))
        },
        &|_: &Case| {},
    )?;
    let rows: f64 = cases
        .iter()
        .zip(&results)
        .map(|(c, (r, _))| {
            let (tfe, s_tz, _, _) = paper(c.kind, c.class, c.body_mass).expect("Table 1 row");
            row_weight(c, aside) * objective.row_cost(r.tfe, r.s_tz_mm, tfe, s_tz)
        })
        .sum();
    let own: Vec<fig8::Curve> = results.into_iter().filter_map(|(_, c)| c).collect();
    Ok(rows + fig8.cost(&own))
}

/// Nelder-Mead on the unit cube, from `x0`; returns (x, f, evaluations): the best point
/// evaluated, after at most `max_evaluations` evaluations, the initial simplex included (a
/// budget below its n + 1 points evaluates the first ones only). The cube is reached through
/// u = (1 + sin z) / 2 with z free, so that the simplex never collapses on a face.
pub fn nelder_mead(
    f: &mut dyn FnMut(&[f64]) -> Result<f64>,
    x0: &[f64],
    step: f64,
    max_evaluations: usize,
) -> Result<(Vec<f64>, f64, usize)> {
    if max_evaluations == 0 {
        return Err(Error::argument(
            "--evaluations 0",
            "the search needs at least one evaluation",
        ));
    }
    let n = x0.len();
    let to_unit = |z: &[f64]| z.iter().map(|v| 0.5 * (1.0 + v.sin())).collect::<Vec<_>>();
    let mut evals = 0;
    let mut best: Option<(Vec<f64>, f64)> = None;
    // None once the budget is spent; every evaluation may become the answer.
    let mut eval = |z: &[f64], evals: &mut usize| -> Result<Option<f64>> {
        if *evals >= max_evaluations {
            return Ok(None);
        }
        *evals += 1;
        let fz = f(&to_unit(z))?;
        if best.as_ref().is_none_or(|b| fz < b.1) {
            best = Some((z.to_vec(), fz));
        }
        Ok(Some(fz))
    };
    let z0: Vec<f64> = x0
        .iter()
        .map(|u| (2.0 * u.clamp(0.0, 1.0) - 1.0).asin())
        .collect();
    let mut simplex: Vec<(Vec<f64>, f64)> = Vec::with_capacity(n + 1);
    'search: {
        let Some(f0) = eval(&z0, &mut evals)? else {
            break 'search;
        };
        simplex.push((z0.clone(), f0));
        for i in 0..n {
            let mut z = z0.clone();
            z[i] += if z[i] > 0.0 { -step } else { step };
            let Some(fz) = eval(&z, &mut evals)? else {
                break 'search;
            };
            simplex.push((z, fz));
        }
        loop {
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
            let Some(fr) = eval(&zr, &mut evals)? else {
                break;
            };
            if fr < simplex[0].1 {
                let ze = along(-2.0);
                let Some(fe) = eval(&ze, &mut evals)? else {
                    break;
                };
                simplex[n] = if fe < fr { (ze, fe) } else { (zr, fr) };
            } else if fr < simplex[n - 1].1 {
                simplex[n] = (zr, fr);
            } else {
                let zc = if fr < simplex[n].1 {
                    along(-0.5)
                } else {
                    along(0.5)
                };
                let Some(fc) = eval(&zc, &mut evals)? else {
                    break;
                };
                if fc < simplex[n].1.min(fr) {
                    simplex[n] = (zc, fc);
                } else {
                    let top = simplex[0].0.clone();
                    for p in simplex.iter_mut().skip(1) {
                        let z: Vec<f64> =
                            (0..n).map(|j| top[j] + 0.5 * (p.0[j] - top[j])).collect();
                        let Some(fz) = eval(&z, &mut evals)? else {
                            break 'search;
                        };
                        *p = (z, fz);
                    }
                }
            }
        }
    }
    let (z, fz) = best.expect("at least one evaluation");
    Ok((to_unit(&z), fz, evals))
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

/// Calibrates `kind` and writes `dir/<kind>.json` (`dir/<kind>.new.json` if that exists and
/// `overwrite` is not set); returns the file and where it went. `restart` starts the search
/// from the values already in `dir/<kind>.json`, with a smaller simplex, instead of from the
/// defaults.
#[allow(clippy::too_many_arguments)]
pub fn calibrate(
    kind: Kind,
    s: &Settings,
    threads: usize,
    max_evaluations: usize,
    dir: &Path,
    restart: bool,
    objective: Objective,
    aside: &[(i32, f64)],
    fig8: &Fig8Term,
    overwrite: bool,
) -> Result<(CalibrationFile, PathBuf)> {
    let free = free_parameters(kind);
    let to_value = |p: &FreeParameter, u: f64| p.lower + u * (p.upper - p.lower);
    let start: Vec<f64> = if restart {
        earlier_values(kind, &free, dir)?
    } else {
        free.iter().map(|p| p.start).collect()
    };
    let x0: Vec<f64> = free
        .iter()
        .zip(&start)
        .map(|(p, v)| (v - p.lower) / (p.upper - p.lower))
        .collect();
    let mut f = |u: &[f64]| {
        let values: Vec<f64> = free.iter().zip(u).map(|(p, &x)| to_value(p, x)).collect();
        let mut settings = s.clone();
        settings.overrides.extend(assignments(&free, &values));
        let c = cost(kind, &settings, threads, objective, aside, fig8)?;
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
    let simplex = if restart { 0.15 } else { 0.4 };
    let (u, best, evaluations) = nelder_mead(&mut f, &x0, simplex, max_evaluations)?;
    let rows = if aside.is_empty() {
        objective.text().to_owned()
    } else {
        format!(
            "{}, the rows {} at {ASIDE_WEIGHT} of their weight",
            objective.text(),
            aside
                .iter()
                .map(|(k, m)| format!("EM{k} {m} kg"))
                .collect::<Vec<_>>()
                .join(", ")
        )
    };
    let file = CalibrationFile {
        format: 1,
        kind: kind.to_string(),
        objective: if fig8.weight > 0.0 {
            format!(
                "{} + {} x the Fig. 8 penalty (sum over the four statements and both masses of \
                 (max(0, {} - margin) / {})^2)",
                rows,
                fig8.weight,
                fig8::MARGIN,
                fig8::MARGIN
            )
        } else {
            rows
        },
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
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    // A committed set is replaced only when asked: a short or differently weighted search
    // would otherwise overwrite it with something worse.
    let path = match file_path(kind, dir) {
        p if p.exists() && !overwrite => dir.join(format!("{kind}.new.json")),
        p => p,
    };
    let json = serde_json::to_string_pretty(&file).map_err(|e| Error::json(&path, e))?;
    std::fs::write(&path, json + "\n").map_err(|e| Error::io(&path, e))?;
    Ok((file, path))
}

/// A number with four significant digits and no trailing zeros, for parameter tables.
pub fn sig(x: f64) -> String {
    fn trim(s: String) -> String {
        if s.contains('.') {
            s.trim_end_matches('0').trim_end_matches('.').to_owned()
        } else {
            s
        }
    }
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    if x.abs() < 0.01 || x.abs() >= 1e5 {
        let text = format!("{x:.3e}");
        let (mantissa, exponent) = text.split_once('e').expect("exponent form");
        return format!("{}e{exponent}", trim(mantissa.to_owned()));
    }
    let decimals = (3 - x.abs().log10().floor() as i32).max(0) as usize;
    trim(format!("{x:.decimals$}"))
}

/// The linearized rows: `base` deviations (TFE_z [%], s_tz [mm]) plus, per parameter, the
/// change from its low to its high value; `t` in [0, 1] places each parameter between them
/// (`t0` is the calibrated point). Returns how many rows meet both targets.
pub fn rows_within_targets_linear(
    base: &[(f64, f64)],
    tolerance_mm: &[f64],
    jacobian: &[Vec<(f64, f64)>],
    t0: &[f64],
    t: &[f64],
) -> usize {
    (0..base.len())
        .filter(|&r| {
            let (mut dt, mut ds) = base[r];
            for (k, col) in jacobian.iter().enumerate() {
                dt += col[r].0 * (t[k] - t0[k]);
                ds += col[r].1 * (t[k] - t0[k]);
            }
            dt.abs() <= 100.0 * TFE_TOLERANCE && ds.abs() <= tolerance_mm[r]
        })
        .count()
}

/// The largest number of rows the linear model lets meet both targets, over a grid of
/// `levels` points per parameter in [0, 1], and the first grid point that reaches it.
pub fn best_linear_count(
    base: &[(f64, f64)],
    tolerance_mm: &[f64],
    jacobian: &[Vec<(f64, f64)>],
    t0: &[f64],
    levels: usize,
) -> (usize, Vec<f64>) {
    let n = jacobian.len();
    let total = levels.pow(n as u32);
    let mut best = (0, t0.to_vec());
    let mut t = vec![0.0; n];
    for index in 0..total {
        let mut k = index;
        for x in t.iter_mut() {
            *x = (k % levels) as f64 / (levels - 1) as f64;
            k /= levels;
        }
        let c = rows_within_targets_linear(base, tolerance_mm, jacobian, t0, &t);
        if c > best.0 {
            best = (c, t.clone());
        }
    }
    best
}

/// How each row of `kind` answers each free parameter around the values in `dir/<kind>.json`:
/// every parameter is moved down and up by `delta` of its value (at least 1 % of its range,
/// within its bounds), and the change of each row's TFE_z deviation [percentage points] and
/// s_tz [mm] is tabulated, as Markdown, with what a linear model of the table can reach. This
/// is the evidence for what one parameter set can and cannot reach.
pub fn sensitivity(
    kind: Kind,
    s: &Settings,
    threads: usize,
    dir: &Path,
    delta: f64,
) -> Result<String> {
    let free = free_parameters(kind);
    let values = earlier_values(kind, &free, dir)?;
    let cases = kind_cases(kind);
    let run = |values: &[f64]| {
        let mut settings = s.clone();
        settings.overrides.extend(assignments(&free, values));
        run_parallel(&cases, &settings, threads, &|_: &Case| {})
    };
    let dev = |c: &Case, r: &crate::experiments::Criteria| {
        let (tfe, s_tz, _, _) = paper(c.kind, c.class, c.body_mass).expect("Table 1 row");
        (100.0 * (r.tfe / tfe - 1.0), r.s_tz_mm - s_tz)
    };
    let tolerance_mm: Vec<f64> = cases
        .iter()
        .map(|c| {
            let (_, s_tz, _, _) = paper(c.kind, c.class, c.body_mass).expect("Table 1 row");
            s_tz_tolerance_mm(s_tz)
        })
        .collect();
    let base: Vec<(f64, f64)> = cases
        .iter()
        .zip(&run(&values)?)
        .map(|(c, r)| dev(c, r))
        .collect();
    let mut md = format!(
        "Sensitivity of the {kind} seat around `calibration/{kind}.json` ({} s records, seed {}): each free \
         parameter moved from {:.0} % below its value to as much above (at least 1 % of its range, within \
         its bounds); entries are the change, from the low to the high value, of TFE_z's deviation from the \
         paper's simulated value [percentage points] / of s_tz [mm]. Made by `seatsim sensitivity --kind \
         {kind}`.\n\n| |",
        s.duration - s.settle,
        s.seed,
        100.0 * delta
    );
    for c in &cases {
        md.push_str(&format!(" EM{} {} kg |", c.class, c.body_mass));
    }
    md.push_str("\n|---|");
    md.push_str(&"---|".repeat(cases.len()));
    md.push_str("\n| deviation at the calibrated values |");
    for (t, s) in &base {
        md.push_str(&format!(" {t:+.1} % / {s:+.1} mm |"));
    }
    let mut jacobian = Vec::new();
    let mut t0 = Vec::new();
    let mut ranges = Vec::new();
    for (i, p) in free.iter().enumerate() {
        let step = (delta * values[i].abs()).max(0.01 * (p.upper - p.lower));
        let lo = (values[i] - step).max(p.lower);
        let hi = (values[i] + step).min(p.upper);
        let with = |x: f64| {
            let mut v = values.clone();
            v[i] = x;
            run(&v)
        };
        let (a, b) = (with(lo)?, with(hi)?);
        md.push_str(&format!(
            "\n| {} {} .. {} {} |",
            p.name,
            sig(lo),
            sig(hi),
            p.unit
        ));
        let mut col = Vec::new();
        for ((c, ra), rb) in cases.iter().zip(&a).zip(&b) {
            let ((ta, sa), (tb, sb)) = (dev(c, ra), dev(c, rb));
            md.push_str(&format!(" {:+.1} / {:+.1} |", tb - ta, sb - sa));
            col.push((tb - ta, sb - sa));
        }
        jacobian.push(col);
        t0.push((values[i] - lo) / (hi - lo));
        ranges.push((lo, hi));
        eprintln!("  {kind}: {} done", p.name);
    }
    let now = rows_within_targets_linear(&base, &tolerance_mm, &jacobian, &t0, &t0);
    // A full grid: as many levels (3-21) as keep it within about 20 million points.
    let levels = (3..=21usize)
        .rev()
        .find(|l| (*l as f64).powi(free.len() as i32) <= 2.0e7)
        .unwrap_or(3);
    let (best, t) = best_linear_count(&base, &tolerance_mm, &jacobian, &t0, levels);
    let at: Vec<String> = free
        .iter()
        .zip(&t)
        .zip(&ranges)
        .map(|((p, t), (lo, hi))| format!("{} {}", p.name, sig(lo + t * (hi - lo))))
        .collect();
    md.push_str(&format!(
        "\n\nRows meeting both targets: {now} of {} at the calibrated values; the linear model of this table, \
         every parameter anywhere between its low and high value ({levels} levels each), reaches at most \
         {best} (first at {}).\n",
        cases.len(),
        at.join(", ")
    ));
    Ok(md)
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
    fn nelder_mead_never_evaluates_more_than_its_budget() {
        for budget in [1, 3, 9, 10, 25] {
            let mut calls = 0;
            let mut f = |x: &[f64]| {
                calls += 1;
                Ok(x.iter().map(|v| (v - 0.3).powi(2)).sum::<f64>())
            };
            let (x, fx, n) = nelder_mead(&mut f, &[0.5; 8], 0.4, budget).unwrap();
            assert_eq!((calls, n), (budget, budget));
            // The answer is the best point evaluated, never worse than the start.
            assert!(fx <= 8.0 * 0.2f64.powi(2) + 1e-12, "{fx}");
            assert!((x.iter().map(|v| (v - 0.3).powi(2)).sum::<f64>() - fx).abs() < 1e-12);
        }
        assert!(nelder_mead(&mut |_| Ok(0.0), &[0.5], 0.4, 0).is_err());
    }

    #[test]
    fn objectives_vanish_at_the_paper_and_the_targets_one_penalizes_a_failing_row() {
        for o in [Objective::LeastSquares, Objective::Targets] {
            assert_eq!(o.row_cost(0.5, 40.0, 0.5, 40.0), 0.0);
        }
        let ls = Objective::LeastSquares;
        assert!((ls.row_cost(0.55, 40.0, 0.5, 40.0) - 0.01).abs() < 1e-12);
        assert!((ls.row_cost(0.5, 50.0, 0.5, 40.0) - 0.25 * 0.0625).abs() < 1e-12);
        let t = Objective::Targets;
        // TFE_z 10 % off: one tolerance, 0.1 past the knee.
        assert!((t.row_cost(0.55, 40.0, 0.5, 40.0) - (1.0 + 200.0 * 0.01)).abs() < 1e-9);
        // s_tz 8 mm off where the tolerance is 5 mm (15 % of 12 mm is less).
        let e: f64 = 8.0 / 5.0;
        let want = 0.5 * e * e + 200.0 * (e - 0.9).powi(2);
        assert!((t.row_cost(0.5, 20.0, 0.5, 12.0) - want).abs() < 1e-9);
        // Inside 0.9 of both tolerances, only the squares count.
        assert!((t.row_cost(0.54, 40.0, 0.5, 40.0) - 0.64).abs() < 1e-9);
    }

    #[test]
    fn rows_set_aside_are_table_1_rows_and_weigh_little() {
        let aside = parse_aside("EM5:98,EM3:55", Kind::Active).unwrap();
        assert_eq!(aside, vec![(5, 98.0), (3, 55.0)]);
        assert!(parse_aside("", Kind::Active).unwrap().is_empty());
        for bad in ["EM4:55", "EM5:70", "5:98", "EM5", "EM5:x"] {
            let e = parse_aside(bad, Kind::Active).unwrap_err().to_string();
            assert!(e.contains(bad) && e.contains("not a Table 1 row"), "{e}");
        }
        let case = |class, body_mass| Case {
            kind: Kind::Active,
            class,
            body_mass,
        };
        assert_eq!(row_weight(&case(5, 98.0), &aside), ASIDE_WEIGHT);
        assert_eq!(row_weight(&case(5, 55.0), &aside), 1.0);
        assert_eq!(row_weight(&case(5, 98.0), &[]), 1.0);
    }

    #[test]
    fn sig_keeps_four_significant_digits() {
        assert_eq!(sig(2547.5185), "2548");
        assert_eq!(sig(-14925.02), "-14925");
        assert_eq!(sig(0.12353774), "0.1235");
        assert_eq!(sig(0.06), "0.06");
        assert_eq!(sig(2.6764232688e-5), "2.676e-5");
        assert_eq!(sig(2e-6), "2e-6");
        assert_eq!(sig(1400.0), "1400");
        assert_eq!(sig(0.0), "0");
    }

    #[test]
    fn linear_search_counts_rows_within_targets() {
        // Two rows; one parameter lowers row 0's TFE_z deviation and raises row 1's.
        let base = [(12.0, 0.0), (4.0, 0.0)];
        let tol = [5.0, 5.0];
        let j = vec![vec![(-8.0, 0.0), (8.0, 0.0)]];
        assert_eq!(
            rows_within_targets_linear(&base, &tol, &j, &[0.0], &[0.0]),
            1
        );
        // t = 0.5: 8 % and 8 %, both inside.
        assert_eq!(
            rows_within_targets_linear(&base, &tol, &j, &[0.0], &[0.5]),
            2
        );
        let (best, t) = best_linear_count(&base, &tol, &j, &[0.0], 11);
        assert_eq!(best, 2);
        assert!((0.25..=0.75).contains(&t[0]), "{t:?}");
        // A conflict no setting resolves: both rows need opposite moves past their room.
        let base = [(15.0, 0.0), (-15.0, 0.0)];
        let j = vec![vec![(-1.0, 0.0), (-1.0, 0.0)]];
        assert_eq!(best_linear_count(&base, &tol, &j, &[0.5], 21).0, 0);
        // s_tz uses the row's tolerance in mm.
        let j = vec![vec![(0.0, -10.0), (0.0, 0.0)]];
        let base = [(0.0, 8.0), (0.0, 0.0)];
        assert_eq!(
            rows_within_targets_linear(&base, &[5.0, 5.0], &j, &[0.0], &[0.5]),
            2
        );
    }

    #[test]
    fn every_free_parameter_starts_inside_its_bounds() {
        for kind in Kind::ALL {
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
