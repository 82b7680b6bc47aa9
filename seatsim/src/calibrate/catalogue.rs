//! The catalogue: each seat kind's free parameters, their bounds, defaults and the FMU
//! variables each sets.

use fmi_master::Value;

use crate::{Error, Kind, Result};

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

/// The parameter of `kind`'s catalogue called `name`, or why there is none.
pub fn find(kind: Kind, name: &str) -> std::result::Result<FreeParameter, String> {
    let all = free_parameters(kind);
    all.iter().find(|p| p.name == name).copied().ok_or_else(|| {
        let names: Vec<&str> = all.iter().map(|p| p.name).collect();
        format!(
            "{name} is not a free parameter of the {kind} seat ({})",
            names.join(", ")
        )
    })
}

/// `NAME=VALUE,...` of `kind`'s parameters, each within its bounds (`option` names the flag).
pub fn parse_values(text: &str, kind: Kind, option: &str) -> Result<Vec<(FreeParameter, f64)>> {
    text.split(',')
        .filter(|t| !t.is_empty())
        .map(|item| {
            let bad = |why: String| Error::argument(format!("{option} {item}"), why);
            let (name, value) = item
                .split_once('=')
                .ok_or_else(|| bad("give NAME=VALUE".into()))?;
            let p = find(kind, name).map_err(bad)?;
            let x: f64 = value
                .parse()
                .ok()
                .filter(|x: &f64| x.is_finite())
                .ok_or_else(|| bad(format!("{value:?} is not a number")))?;
            if !(p.lower..=p.upper).contains(&x) {
                return Err(bad(format!(
                    "outside {}'s bounds {} .. {} {}",
                    p.name, p.lower, p.upper, p.unit
                )));
            }
            Ok((p, x))
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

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
