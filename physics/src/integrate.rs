//! Time integration of the plant over one communication step (docs/model.md 7): the classical
//! Runge-Kutta method with an embedded third-order estimate, and substeps chosen from what the
//! parameters and the state need.
//!
//! **The rule.** Each communication step h is split into n equal RK4 substeps, where
//! - n is at least `ceil(h / (SAFETY * h_stable))`, h_stable being the longest step for which RK4
//!   is stable on every mode of the plant linearized at its stiffest: the friction slope
//!   F_c / v_eps (and, for the semi-active seat, the MR damper's slope at its largest current)
//!   added to the seat's damping at zero velocity, the end-stop buffer engaged, the body links,
//!   the actuator lags and the valve flow into the spring ([`StepRule`]); and
//! - within that, n doubles (the step is repeated from its start) while the embedded estimate
//!   `dt / 6 (k4 - k5)` of the local error of any substep exceeds [`Tolerance`], and halves
//!   again once the error has fallen well below it. `k5 = f(x_new)` is the first stage of the
//!   next substep (first same as last), so the estimate costs nothing: the last one is the
//!   derivative the plant reports as its outputs anyway.
//!
//! The estimate covers what the linearization does not: the friction's stick-slip transitions,
//! the air spring's growing stiffness in deep compression, the valves' unchoked flow near the
//! supply pressure. A step that would need more than [`MAX_SUBSTEPS`] substeps fails, naming
//! what made it stiff, rather than keeping the master waiting or returning a wrong number.

use nalgebra::{Complex, SMatrix};
use serde::{Deserialize, Serialize};

use crate::floor::FloorPath;
use crate::plant::{
    BodyCoefficients, Controls, Forces, Kind, Plant, State, A_E, A_I, I_MR, LINKS, N_MASS, N_STATE,
    P_AS,
};

/// The most substeps one communication step may take (about 4 ms of work): a step that needs
/// more fails with a message rather than keeping the master waiting.
pub const MAX_SUBSTEPS: usize = 20_000;

/// A bound on the QR iterations of the mode analysis (a 10 x 10 matrix takes a few dozen).
const SCHUR_ITERATIONS: usize = 10_000;

/// Fraction of the stability limit the automatic substep may use.
pub const SAFETY: f64 = 0.9;

/// RK4's stability function R(z) = 1 + z + z^2/2 + z^3/6 + z^4/24.
fn rk4_amplification(z: Complex<f64>) -> f64 {
    (Complex::new(1.0, 0.0) + z * (1.0 + z * (0.5 + z * (1.0 / 6.0 + z / 24.0)))).norm()
}

/// The largest |z| on the ray from 0 in the direction of `lambda` (taken in the closed left
/// half-plane) for which RK4 stays stable, |R(z)| <= 1.
fn stable_radius(lambda: Complex<f64>) -> f64 {
    let d = Complex::new(lambda.re.min(0.0), lambda.im.abs());
    let d = d / d.norm();
    // Scan outward (the region is star-shaped along these rays), then bisect the crossing.
    let (mut lo, mut hi) = (0.0, f64::NAN);
    let mut rho = 0.01;
    while rho <= 4.0 {
        if rk4_amplification(d * rho) > 1.0 + 1e-12 {
            hi = rho;
            break;
        }
        lo = rho;
        rho += 0.01;
    }
    if hi.is_nan() {
        return lo;
    }
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if rk4_amplification(d * mid) > 1.0 + 1e-12 {
            hi = mid;
        } else {
            lo = mid;
        }
    }
    lo
}

/// The stability limit of RK4 for a plant, and what sets it.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct StepRule {
    /// The longest stable RK4 step [s].
    pub stable_step: f64,
    /// |lambda| of the mode that sets it [1/s].
    pub fastest_rate: f64,
    /// The stiffest term, with the parameters it comes from, for messages.
    pub cause: String,
}

impl StepRule {
    pub fn of(plant: &Plant) -> StepRule {
        let s = &plant.susp;
        let m = plant.masses();
        let inv = |m: f64| if m > 0.0 { 1.0 / m } else { 0.0 };
        let mr = &plant.mr;
        // The seat's damping at zero relative velocity, where friction and MR are stiffest.
        let friction = s.breakaway_friction() / s.v_eps;
        let damper = match plant.kind {
            Kind::SemiActive => {
                // d(i) + f(i) / v_eps, a quadratic in i: its largest value on [0, i_max].
                let g = |i: f64| mr.a1 * i + mr.a0 + ((mr.b2 * i + mr.b1) * i + mr.b0) / mr.v_eps;
                let vertex = if mr.b2 != 0.0 {
                    (-(mr.a1 + mr.b1 / mr.v_eps) / (2.0 * mr.b2 / mr.v_eps)).clamp(0.0, mr.i_max)
                } else {
                    0.0
                };
                s.delta_d.powi(2) * g(0.0).max(g(mr.i_max)).max(g(vertex)).max(0.0)
            }
            _ => s.delta_d.powi(2) * s.c_d.max(s.c_d_rebound),
        };
        let spring = s.linear_stiffness(plant.p_as0);

        // Mechanical modes: M q'' + D' q' + C' q = 0 with the seat terms added at DOF 1.
        let mut c = BodyCoefficients::link_matrix(plant.body.c);
        let mut d = BodyCoefficients::link_matrix(plant.body.d);
        c[(0, 0)] += spring + s.k_es;
        d[(0, 0)] += friction + damper + s.d_es;
        let mut a = SMatrix::<f64, { 2 * N_MASS }, { 2 * N_MASS }>::zeros();
        for i in 0..N_MASS {
            a[(i, N_MASS + i)] = 1.0;
            for j in 0..N_MASS {
                a[(N_MASS + i, j)] = -c[(i, j)] * inv(m[i]);
                a[(N_MASS + i, N_MASS + j)] = -d[(i, j)] * inv(m[i]);
            }
        }
        // A parameter so extreme that a coefficient is not finite (a subnormal mass's inverse
        // overflows), or an iteration that does not converge, leaves no finite mode: too stiff.
        // Never iterate on such a matrix: the QR iteration would not end.
        let schur = if a.iter().all(|x| x.is_finite()) {
            nalgebra::linalg::Schur::try_new(a, f64::EPSILON, SCHUR_ITERATIONS)
        } else {
            None
        };
        let mut modes: Vec<Complex<f64>> = match schur {
            Some(schur) => schur.complex_eigenvalues().iter().copied().collect(),
            None => vec![Complex::new(f64::NAN, 0.0)],
        };
        // First-order modes: the actuator lags and the valve flow into the spring.
        let lag = |t: f64| if t > 0.0 { -1.0 / t } else { 0.0 };
        match plant.kind {
            Kind::Passive => {}
            Kind::SemiActive => modes.push(Complex::new(lag(mr.t_mr), 0.0)),
            Kind::Active => {
                modes.push(Complex::new(lag(plant.pn.t_i), 0.0));
                modes.push(Complex::new(lag(plant.pn.t_e), 0.0));
                modes.push(Complex::new(-pneumatic_rate(plant), 0.0));
            }
        }
        let mut rule = StepRule {
            stable_step: f64::INFINITY,
            fastest_rate: 0.0,
            cause: String::new(),
        };
        for l in modes {
            let rate = l.norm();
            if rate.is_nan() || rate.is_infinite() {
                // Parameters that make no finite mode: nothing can integrate them.
                rule.stable_step = 0.0;
                rule.fastest_rate = f64::INFINITY;
                break;
            }
            if rate == 0.0 {
                continue;
            }
            let h = stable_radius(l) / rate;
            if h < rule.stable_step {
                rule.stable_step = h;
                rule.fastest_rate = rate;
            }
        }
        // Name the largest of the individual rates (each term alone on its mass).
        let m1 = inv(m[0]);
        let mut terms: Vec<(f64, String)> = vec![
            (
                friction * m1,
                format!(
                    "the friction slope (F_c + F_st) / v_eps = ({} + {}) N / {} m/s on m_1 = {} kg",
                    s.f_c, s.f_st, s.v_eps, m[0]
                ),
            ),
            (
                (s.k_es * m1).sqrt(),
                format!("the end-stop stiffness k_es = {} N/m on m_1", s.k_es),
            ),
            (
                s.d_es * m1,
                format!("the end-stop damping d_es = {} N.s/m on m_1", s.d_es),
            ),
        ];
        terms.push(match plant.kind {
            Kind::SemiActive => (
                damper * m1,
                format!(
                    "the MR damper's slope at its largest current (a1_mr, a0_mr, b2_mr, b1_mr, \
                     b0_mr, i_max over v_eps = {} m/s, through delta_d = {}) on m_1",
                    mr.v_eps, s.delta_d
                ),
            ),
            _ => (
                damper * m1,
                format!(
                    "the damper c_d = {} / c_d_rebound = {} N.s/m (at this load) through delta_d = {} on m_1",
                    s.c_d, s.c_d_rebound, s.delta_d
                ),
            ),
        });
        let names = ["m_1", "m_2", "m_3", "m_4", "m_5"];
        for (k, (i, j)) in LINKS.into_iter().enumerate() {
            let w = inv(m[i]) + inv(m[j]);
            let (ck, dk) = (STIFFNESS[k], DAMPING[k]);
            terms.push((
                (plant.body.c[k] * w).sqrt(),
                format!(
                    "the body stiffness {ck} between {} and {}",
                    names[i], names[j]
                ),
            ));
            terms.push((
                plant.body.d[k] * w,
                format!(
                    "the body damping {dk} between {} and {}",
                    names[i], names[j]
                ),
            ));
        }
        match plant.kind {
            Kind::Passive => {}
            Kind::SemiActive => terms.push((-lag(mr.t_mr), format!("t_mr = {} s", mr.t_mr))),
            Kind::Active => {
                terms.push((-lag(plant.pn.t_i), format!("t_I = {} s", plant.pn.t_i)));
                terms.push((-lag(plant.pn.t_e), format!("t_E = {} s", plant.pn.t_e)));
                terms.push((
                    pneumatic_rate(plant),
                    format!(
                        "the valve flow (A_max = {} m2) into the spring volume (A_ef, l_s0, \
                         V_res)",
                        plant.pn.a_max
                    ),
                ));
            }
        }
        let worst = terms
            .into_iter()
            .filter(|(r, _)| !r.is_nan())
            .max_by(|a, b| a.0.total_cmp(&b.0));
        rule.cause = worst.map(|(_, c)| c).unwrap_or_default();
        rule
    }

    /// The longest substep the automatic rule uses.
    pub fn max_substep(&self) -> f64 {
        SAFETY * self.stable_step
    }

    /// The substeps the rule needs for a communication step `h`.
    pub fn substeps(&self, h: f64) -> f64 {
        (h / self.max_substep() - 1e-9).ceil().max(1.0)
    }
}

/// Rate of the pressure mode with a fully open exhaust valve in choked flow, at the chamber's
/// smallest volume before the buffers: n R T0 A_max Psi* / V [1/s].
fn pneumatic_rate(plant: &Plant) -> f64 {
    let s = &plant.susp;
    let v = s.volume(-s.r_free);
    let v = if v > 0.0 { v } else { s.v0() };
    let pn = &plant.pn;
    s.n_poly * pn.r_gas * pn.t0 * pn.a_max * pn.orifice().psi_choked() / v
}

/// The parameter names of the body links' coefficients, in the order of `plant::LINKS`.
const STIFFNESS: [&str; 4] = ["c_12", "c_23", "c_24", "c_45"];
const DAMPING: [&str; 4] = ["d_12", "d_23", "d_24", "d_45"];

/// The local error allowed per substep, per state (absolute: the states are deviations from
/// equilibrium or bounded physical quantities).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Tolerance {
    /// Displacements [m], velocities [m/s], pressure [Pa], MR current [A], valve areas [m2].
    pub q: f64,
    pub v: f64,
    pub p: f64,
    pub i: f64,
    pub a: f64,
}

impl Tolerance {
    pub const DEFAULT: Tolerance = Tolerance {
        q: 1e-7,
        v: 1e-5,
        p: 1.0,
        i: 1e-5,
        a: 1e-10,
    };

    fn inverse(&self) -> State {
        let mut w = [0.0; N_STATE];
        for i in 0..N_MASS {
            w[i] = 1.0 / self.q;
            w[N_MASS + i] = 1.0 / self.v;
        }
        w[P_AS] = 1.0 / self.p;
        w[I_MR] = 1.0 / self.i;
        w[A_I] = 1.0 / self.a;
        w[A_E] = 1.0 / self.a;
        w
    }
}

/// How the substeps are chosen.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub enum Mode {
    /// Equal substeps no longer than this [s] (an explicit `internalStep`).
    Fixed(f64),
    /// The rule and the error estimate.
    Automatic,
}

/// Why a communication step could not be taken.
#[derive(Debug, Clone, PartialEq)]
pub enum StepError {
    /// The step needs more substeps than one call may take.
    TooStiff { substeps: f64, substep: f64 },
    /// The error estimate stayed above the tolerance (or the state non-finite) at the most
    /// substeps allowed; `state` is the index of the worst state.
    NotConverged { state: usize, error: f64 },
    /// Fixed steps of `substep` gave a non-finite state.
    NonFinite { substep: f64 },
}

/// The integrator of one plant instance: its rule, tolerance and the substep count in use.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Stepper {
    pub mode: Mode,
    pub rule: StepRule,
    weights: State,
    /// Substeps the next communication step starts with, and those the last one took.
    substeps: usize,
    last: usize,
    /// Count of substeps taken and of communication steps repeated, for benchmarks and tests.
    pub taken: u64,
    pub repeated: u64,
}

/// One attempt at the whole communication step with `n` substeps.
struct Attempt {
    x: State,
    k_end: State,
    forces_end: Forces,
    /// Largest weighted error of any substep, and the state it was in.
    error: f64,
    worst: usize,
}

impl Stepper {
    pub fn new(plant: &Plant, mode: Mode, tolerance: Tolerance) -> Stepper {
        Stepper {
            mode,
            rule: StepRule::of(plant),
            weights: tolerance.inverse(),
            substeps: 1,
            last: 0,
            taken: 0,
            repeated: 0,
        }
    }

    /// Substeps the last communication step took (its accepted attempt).
    pub fn substeps_taken(&self) -> usize {
        self.last
    }

    /// Whether this stepper is what `plant`, `mode` and `tolerance` make (for validating a
    /// restored FMU state): the same rule and weights, a substep count in range.
    pub fn fits(&self, plant: &Plant, mode: Mode, tolerance: Tolerance) -> bool {
        self.mode == mode
            && self.weights == tolerance.inverse()
            && self.rule == StepRule::of(plant)
            && (1..=MAX_SUBSTEPS).contains(&self.substeps)
            && self.last <= MAX_SUBSTEPS
    }

    /// Advances `x` over the communication step `h` on the floor `floor` with the controls `u`;
    /// returns dx/dt and the forces at its end (floor and controls at `h`), for the outputs.
    pub fn advance(
        &mut self,
        plant: &Plant,
        x: &mut State,
        h: f64,
        floor: &FloorPath,
        u: Controls,
    ) -> Result<(State, Forces), StepError> {
        let k1 = plant.derivative(x, floor.at(0.0), u);
        match self.mode {
            Mode::Fixed(dt_max) => {
                let n = (h / dt_max - 1e-9).ceil().max(1.0);
                if n > MAX_SUBSTEPS as f64 {
                    return Err(StepError::TooStiff {
                        substeps: n,
                        substep: dt_max,
                    });
                }
                let a = self.attempt(plant, x, &k1, h, n as usize, floor, u, false);
                self.substeps = n as usize;
                self.last = n as usize;
                self.taken += n as u64;
                if !a.x.iter().all(|v| v.is_finite()) {
                    return Err(StepError::NonFinite { substep: h / n });
                }
                *x = a.x;
                Ok((a.k_end, a.forces_end))
            }
            Mode::Automatic => {
                let n_min = self.rule.substeps(h);
                if n_min > MAX_SUBSTEPS as f64 {
                    return Err(StepError::TooStiff {
                        substeps: n_min,
                        substep: self.rule.max_substep(),
                    });
                }
                let n_min = n_min as usize;
                let mut n = self.substeps.max(n_min);
                loop {
                    let a = self.attempt(plant, x, &k1, h, n, floor, u, true);
                    self.taken += n as u64;
                    if a.error <= 1.0 {
                        *x = a.x;
                        self.last = n;
                        // Halving the substep divides a third-order estimate by 16: come back
                        // down once that leaves a margin of two.
                        self.substeps = if a.error < 1.0 / 32.0 {
                            (n / 2).max(n_min)
                        } else {
                            n
                        };
                        return Ok((a.k_end, a.forces_end));
                    }
                    self.repeated += 1;
                    if n >= MAX_SUBSTEPS {
                        return Err(StepError::NotConverged {
                            state: a.worst,
                            error: a.error,
                        });
                    }
                    n = (2 * n).min(MAX_SUBSTEPS);
                }
            }
        }
    }

    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn attempt(
        &self,
        plant: &Plant,
        x0: &State,
        k1: &State,
        h: f64,
        n: usize,
        floor: &FloorPath,
        u: Controls,
        estimate: bool,
    ) -> Attempt {
        let dt = h / n as f64;
        let mut x = *x0;
        let mut k = *k1;
        let mut forces = Forces::default();
        let (mut error, mut worst) = (0.0f64, 0usize);
        for j in 0..n {
            let tau = j as f64 * dt;
            let (mid, end) = (tau + 0.5 * dt, if j + 1 == n { h } else { tau + dt });
            let (f_mid, f_end) = (floor.at(mid), floor.at(end));
            let k2 = plant.derivative(&axpy(&x, &k, 0.5 * dt), f_mid, u);
            let k3 = plant.derivative(&axpy(&x, &k2, 0.5 * dt), f_mid, u);
            let k4 = plant.derivative(&axpy(&x, &k3, dt), f_end, u);
            let mut next = x;
            for i in 0..N_STATE {
                next[i] += dt / 6.0 * (k[i] + 2.0 * (k2[i] + k3[i]) + k4[i]);
            }
            let (k5, f5) = plant.rhs(&next, f_end, u);
            if estimate {
                for i in 0..N_STATE {
                    let e = (dt / 6.0 * (k4[i] - k5[i])).abs() * self.weights[i];
                    // A NaN error counts as infinite.
                    let e = if e.is_nan() { f64::INFINITY } else { e };
                    if e > error {
                        error = e;
                        worst = i;
                    }
                }
            }
            x = next;
            k = k5;
            forces = f5;
        }
        Attempt {
            x,
            k_end: k,
            forces_end: forces,
            error,
            worst,
        }
    }
}

#[inline]
fn axpy(x: &State, k: &State, h: f64) -> State {
    let mut y = *x;
    for i in 0..N_STATE {
        y[i] += h * k[i];
    }
    y
}

/// A name for state index `i`, for messages.
pub fn state_name(i: usize) -> &'static str {
    const NAMES: [&str; N_STATE] = [
        "the seat displacement q_1",
        "the pelvis displacement q_2",
        "the viscera displacement q_3",
        "the torso displacement q_4",
        "the head displacement q_5",
        "the seat velocity v_1",
        "the pelvis velocity v_2",
        "the viscera velocity v_3",
        "the torso velocity v_4",
        "the head velocity v_5",
        "the air spring pressure p_as",
        "the MR current i_mr",
        "the inlet valve area",
        "the exhaust valve area",
    ];
    NAMES.get(i).copied().unwrap_or("a state")
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::plant::{BodyCoefficients, Floor, Suspension};
    use crate::{MrDamper, Pneumatics};

    #[test]
    fn a_mass_whose_inverse_overflows_is_too_stiff_at_once() {
        // 1 / m is infinite (or c / m overflows): the mode analysis must not iterate on it.
        for m in [5e-324, 1e-310, f64::MIN_POSITIVE, 1e-300] {
            let mut body = BodyCoefficients::DEFAULT;
            body.m[0] = m;
            let rule = StepRule::of(&Plant::new(Suspension::SPECIFICATION, body, 20.0, 9.81));
            assert!(rule.max_substep() < 1e-7, "m_2 = {m}: {rule:?}");
            assert!(rule.cause.contains("m_2"), "m_2 = {m}: {}", rule.cause);
        }
    }

    #[test]
    fn stability_radius_matches_rk4_on_the_axes() {
        // Negative real axis: 2.785; imaginary axis: 2 sqrt(2).
        let re = stable_radius(Complex::new(-1.0, 0.0));
        let im = stable_radius(Complex::new(0.0, 1.0));
        assert!((re - 2.7853).abs() < 1e-3, "{re}");
        assert!((im - 2.0 * 2f64.sqrt()).abs() < 1e-3, "{im}");
    }

    /// A seat without a body (body mass 0 freezes the body's degrees of freedom): one mass on
    /// the spring, buffer, damper and friction slope, whose modes are the roots of
    /// m s^2 + c s + k = 0.
    #[test]
    fn the_rule_is_the_rk4_limit_of_the_seat_mode() {
        let susp = Suspension {
            f_c: 120.0,
            v_eps: 2e-3,
            ..Suspension::SPECIFICATION
        };
        let body = BodyCoefficients::DEFAULT.scaled(0.0);
        let plant = Plant::new(susp, body, 20.0, 9.81);
        let rule = StepRule::of(&plant);
        let m = 20.0;
        let c = susp.f_c / susp.v_eps + susp.delta_d.powi(2) * susp.c_d + susp.d_es;
        let k = susp.linear_stiffness(plant.p_as0) + susp.k_es;
        let disc = c * c - 4.0 * m * k;
        let roots = if disc >= 0.0 {
            let q = disc.sqrt();
            [(-c - q) / (2.0 * m), (-c + q) / (2.0 * m)].map(|r| Complex::new(r, 0.0))
        } else {
            let q = (-disc).sqrt() / (2.0 * m);
            [
                Complex::new(-c / (2.0 * m), q),
                Complex::new(-c / (2.0 * m), -q),
            ]
        };
        let expected = roots
            .iter()
            .map(|l| stable_radius(*l) / l.norm())
            .fold(f64::INFINITY, f64::min);
        assert!(
            (rule.stable_step / expected - 1.0).abs() < 1e-9,
            "{} vs {expected}",
            rule.stable_step
        );
        assert!(
            rule.cause.contains("F_c") && rule.cause.contains("v_eps"),
            "{}",
            rule.cause
        );
    }

    #[test]
    fn the_mr_damper_and_the_valves_enter_the_rule() {
        let body = BodyCoefficients::DEFAULT;
        let passive = Plant::new(Suspension::SPECIFICATION, body, 20.0, 9.81);
        let semi =
            passive
                .clone()
                .with_kind(Kind::SemiActive, MrDamper::DEFAULT, Pneumatics::DEFAULT);
        let (p, s) = (StepRule::of(&passive), StepRule::of(&semi));
        // The MR damper's friction at full current over v_eps dominates the semi-active seat.
        assert!(
            s.stable_step < 0.3 * p.stable_step,
            "{} vs {}",
            s.stable_step,
            p.stable_step
        );
        assert!(s.cause.contains("MR"), "{}", s.cause);
        let fast_valves = Pneumatics {
            t_i: 1e-5,
            ..Pneumatics::DEFAULT
        };
        let active = passive.with_kind(Kind::Active, MrDamper::DEFAULT, fast_valves);
        let a = StepRule::of(&active);
        assert!(
            (a.stable_step - 2.7853e-5).abs() < 1e-8,
            "{}",
            a.stable_step
        );
        assert!(a.cause.contains("t_I"), "{}", a.cause);
    }

    /// The error control refines where the friction sticks and slips, and so follows a very
    /// fine fixed step closely on a seat stiffer than its defaults.
    #[test]
    fn the_error_control_follows_a_fine_fixed_step_through_stick_slip() {
        let susp = Suspension {
            f_c: 150.0,
            v_eps: 5e-4,
            ..Suspension::SPECIFICATION
        };
        let plant = Plant::new(susp, BodyCoefficients::DEFAULT, 20.0, 9.81);
        let run = |mode: Mode, tolerance: Tolerance| {
            let mut st = Stepper::new(&plant, mode, tolerance);
            let mut x = plant.equilibrium(Floor::default(), 0.0);
            let mut worst_v = Vec::new();
            let h = 1e-3;
            for k in 0..3000 {
                let t = k as f64 * h;
                // 1.5 Hz, 25 mm: the seat sticks and slips twice a cycle.
                let w = 2.0 * std::f64::consts::PI * 1.5;
                let path = FloorPath::new(
                    0.025 * (w * t).sin(),
                    [
                        0.025 * w * (w * t).cos(),
                        -0.025 * w * w * (w * t).sin(),
                        0.0,
                    ],
                );
                st.advance(&plant, &mut x, h, &path, Controls::default())
                    .unwrap();
                worst_v.push(x[N_MASS]);
            }
            (worst_v, st.repeated, st.taken)
        };
        let (fine, _, _) = run(Mode::Fixed(1e-6), Tolerance::DEFAULT);
        let scale = fine.iter().map(|v| v.abs()).fold(0.0, f64::max);
        let off = |v: &[f64]| {
            v.iter()
                .zip(&fine)
                .map(|(a, b)| (a - b).abs())
                .fold(0.0, f64::max)
        };
        let (auto, _, taken) = run(Mode::Automatic, Tolerance::DEFAULT);
        assert!(
            taken < 30_000,
            "{taken} substeps: the rule, not the error, sets the usual step"
        );
        assert!(
            off(&auto) < 1e-3 * scale,
            "seat velocity off by {} (scale {scale})",
            off(&auto)
        );
        // A hundred times tighter: the estimate must now refine, around the transitions only,
        // and the result come closer still.
        let tight = Tolerance {
            q: 1e-9,
            v: 1e-7,
            p: 1e-2,
            i: 1e-7,
            a: 1e-12,
        };
        let (closer, repeated, more) = run(Mode::Automatic, tight);
        assert!(repeated > 0, "a tight tolerance never refined the step");
        assert!(
            more > taken && more < 20 * taken,
            "{more} substeps against {taken}"
        );
        assert!(
            off(&closer) < off(&auto),
            "{} vs {}",
            off(&closer),
            off(&auto)
        );
    }
}
