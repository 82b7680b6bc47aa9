//! The floor motion over one communication step, from what a master gives the plant.
//!
//! A master that passes input derivatives (fmi2SetRealInputDerivatives) describes each input
//! as a Taylor polynomial over the step; that is used as given. Most masters pass none and
//! hold the inputs. A held velocity makes the seat's friction and damper see a saw-tooth in the
//! relative velocity, and TFE_z becomes first order in the step (4-8 % low at 1 ms). So where
//! no derivative is set the floor is reconstructed:
//! - velocity: the line through the velocities at this and the previous communication point,
//!   extrapolated over the step (held at the first step);
//! - displacement: the given displacement at the communication point plus the integral of that
//!   velocity, so that q_s' = v_s within the step.
//!
//! Measured (semi-active seat, EM5, 75 kg, 120 s, TFE_z at 1 ms against 0.125 ms): held
//! -11.6 %, linear +0.32 %, the quadratic through three points +0.98 % (it amplifies the
//! excitation's kinks), a cubic Hermite from displacement and velocity +0.28 %. The line is
//! kept: it needs the velocity alone, so a master that connects only v_s (or gives an
//! inconsistent q_s) still gets a smooth floor velocity, where the Hermite would not.

use serde::{Deserialize, Serialize};

use crate::plant::Floor;

/// `q(tau) = q[0] + q[1] tau + q[2] tau^2 + q[3] tau^3`, `v(tau) = v[0] + v[1] tau + v[2] tau^2`,
/// `tau` from the communication point.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct FloorPath {
    q: [f64; 4],
    v: [f64; 3],
}

impl FloorPath {
    /// The velocity polynomial `v`, and the displacement its integral from `q`.
    pub fn new(q: f64, v: [f64; 3]) -> FloorPath {
        FloorPath {
            q: [q, v[0], 0.5 * v[1], v[2] / 3.0],
            v,
        }
    }

    /// Replaces the displacement's polynomial by the master's Taylor polynomial from the first
    /// and second time derivatives it set.
    pub fn with_displacement_taylor(mut self, dq: [f64; 2]) -> FloorPath {
        self.q = [self.q[0], dq[0], 0.5 * dq[1], 0.0];
        self
    }

    /// The first and second time derivatives of the displacement and of the velocity at `tau`:
    /// what a master passes for a step that starts there (the same polynomials, re-expanded).
    pub fn derivatives_at(&self, tau: f64) -> ([f64; 2], [f64; 2]) {
        let (q, v) = (&self.q, &self.v);
        (
            [
                q[1] + tau * (2.0 * q[2] + tau * 3.0 * q[3]),
                2.0 * q[2] + tau * 6.0 * q[3],
            ],
            [v[1] + tau * 2.0 * v[2], 2.0 * v[2]],
        )
    }

    pub fn at(&self, tau: f64) -> Floor {
        let q = &self.q;
        let v = &self.v;
        Floor {
            q_s: q[0] + tau * (q[1] + tau * (q[2] + tau * q[3])),
            v_s: v[0] + tau * (v[1] + tau * v[2]),
        }
    }
}

/// The velocity polynomial of an input `v` with the first and second time derivatives a master
/// set.
pub fn taylor(v: f64, dv: [f64; 2]) -> [f64; 3] {
    [v, dv[0], 0.5 * dv[1]]
}

/// The floor velocity at the last communication point, for the extrapolation of a held
/// input. Part of the plant's FMU state.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct FloorHistory {
    previous: Option<(f64, f64)>,
}

impl FloorHistory {
    /// The velocity over the step from `t`, where the master gives `v`, as the polynomial
    /// `v + a tau` extrapolated from the previous point (coefficients of 1, tau, tau^2).
    pub fn velocity(&self, t: f64, v: f64) -> [f64; 3] {
        match self.previous {
            Some((t1, v1)) if t > t1 => [v, (v - v1) / (t - t1), 0.0],
            _ => [v, 0.0, 0.0],
        }
    }

    /// Records the velocity the master gave at `t` (the start of the step just taken).
    pub fn push(&mut self, t: f64, v: f64) {
        self.previous = Some((t, v));
    }

    pub fn clear(&mut self) {
        self.previous = None;
    }

    pub fn is_finite(&self) -> bool {
        self.previous
            .is_none_or(|(t, v)| t.is_finite() && v.is_finite())
    }
}

/// Watches that the floor displacement follows the velocity input: over each second, the
/// change of q_s must match the integral of v_s (trapezoidal, at the communication points). A
/// master that connects only one of the two gives the plant a floor it cannot follow; this
/// says which input is likely missing, once. Part of the plant's FMU state.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct InputConsistency {
    /// (t, q_s, v_s) at the start of the window, and at the last communication point.
    start: Option<(f64, f64)>,
    last: Option<(f64, f64)>,
    integral: f64,
    warned: bool,
}

/// Length of a comparison window [s], and the smallest motion worth a verdict [m].
const WINDOW: f64 = 1.0;
const MOTION: f64 = 1e-3;

impl InputConsistency {
    /// The inputs at the communication point `t`; a warning the first time they disagree.
    pub fn observe(&mut self, t: f64, q_s: f64, v_s: f64) -> Option<String> {
        if let Some((tl, vl)) = self.last {
            self.integral += 0.5 * (vl + v_s) * (t - tl);
        }
        self.last = Some((t, v_s));
        let Some((t0, q0)) = self.start else {
            self.start = Some((t, q_s));
            return None;
        };
        if t - t0 < WINDOW {
            return None;
        }
        let (dq, int_v) = (q_s - q0, self.integral);
        self.start = Some((t, q_s));
        self.integral = 0.0;
        let scale = dq.abs().max(int_v.abs());
        if self.warned || scale < MOTION || (dq - int_v).abs() <= 0.5 * scale {
            return None;
        }
        self.warned = true;
        let likely = if dq.abs() < 0.1 * int_v.abs() {
            "q_s is probably not connected (or held)"
        } else if int_v.abs() < 0.1 * dq.abs() {
            "v_s is probably not connected (or held)"
        } else {
            "q_s and v_s do not describe the same motion"
        };
        Some(format!(
            "the floor input q_s moved {dq:.4} m over {:.2} s while v_s integrates to {int_v:.4} \
             m: {likely}; connect both to the floor's displacement and velocity",
            t - t0
        ))
    }

    pub fn is_finite(&self) -> bool {
        let ok = |p: Option<(f64, f64)>| p.is_none_or(|(a, b)| a.is_finite() && b.is_finite());
        ok(self.start) && ok(self.last) && self.integral.is_finite()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_linear_velocity_is_extrapolated_exactly() {
        let v = |t: f64| 0.3 - 2.0 * t;
        let q = |t: f64| 1.0 + 0.3 * t - t * t;
        let mut h = FloorHistory::default();
        // Uneven steps, as a variable-step master takes them.
        for &t in &[0.0, 0.01, 0.025] {
            h.push(t, v(t));
        }
        let t = 0.031;
        let path = FloorPath::new(q(t), h.velocity(t, v(t)));
        for tau in [0.0, 0.002, 0.007] {
            let f = path.at(tau);
            assert!((f.v_s - v(t + tau)).abs() < 1e-12, "v at {tau}");
            assert!((f.q_s - q(t + tau)).abs() < 1e-12, "q at {tau}");
        }
    }

    #[test]
    fn the_displacement_follows_the_velocity_within_the_step() {
        let mut h = FloorHistory::default();
        h.push(0.0, 1.0);
        let path = FloorPath::new(0.5, h.velocity(0.001, 1.2));
        let tau = 0.001;
        let f = path.at(tau);
        // v = 1.2 + 200 tau, so q = 0.5 + 1.2 tau + 100 tau^2.
        assert!((f.v_s - 1.4).abs() < 1e-12);
        assert!((f.q_s - (0.5 + 1.2 * tau + 100.0 * tau * tau)).abs() < 1e-15);
        // Without history the velocity is held and integrated.
        let held = FloorPath::new(0.5, FloorHistory::default().velocity(0.0, 1.2)).at(tau);
        assert_eq!(held.v_s, 1.2);
        assert!((held.q_s - (0.5 + 1.2 * tau)).abs() < 1e-15);
    }

    #[test]
    fn a_floor_whose_inputs_disagree_is_named_once() {
        let w = 2.0 * std::f64::consts::PI;
        let run = |q_of: &dyn Fn(f64) -> f64, v_of: &dyn Fn(f64) -> f64| {
            let mut c = InputConsistency::default();
            (0..5000)
                .filter_map(|k| {
                    let t = k as f64 * 1e-3;
                    c.observe(t, q_of(t), v_of(t))
                })
                .collect::<Vec<_>>()
        };
        let q = |t: f64| 0.01 * (w * t).sin();
        let v = |t: f64| 0.01 * w * (w * t).cos();
        let q2 = |t: f64| 0.01 * t;
        let v2 = |_: f64| 0.01;
        assert!(run(&q, &v).is_empty(), "consistent inputs");
        assert!(run(&q2, &v2).is_empty(), "a steady drift");
        let only_v = run(&|_| 0.0, &v2);
        assert_eq!(only_v.len(), 1, "{only_v:?}");
        assert!(
            only_v[0].contains("q_s is probably not connected"),
            "{only_v:?}"
        );
        let only_q = run(&q2, &|_| 0.0);
        assert!(
            only_q[0].contains("v_s is probably not connected"),
            "{only_q:?}"
        );
    }

    #[test]
    fn taylor_paths_are_used_as_given() {
        let p = FloorPath::new(1.0, taylor(3.0, [6.0, 8.0])).with_displacement_taylor([2.0, 4.0]);
        let f = p.at(0.5);
        assert_eq!(f.q_s, 1.0 + 1.0 + 0.5);
        assert_eq!(f.v_s, 3.0 + 3.0 + 1.0);
    }

    #[test]
    fn a_path_re_expanded_at_tau_is_the_same_path() {
        let p = FloorPath::new(0.3, [2.0, -1.5, 0.75]);
        let tau = 0.4;
        let (dq, dv) = p.derivatives_at(tau);
        let here = p.at(tau);
        let again = FloorPath::new(here.q_s, taylor(here.v_s, dv)).with_displacement_taylor(dq);
        for s in [0.0, 0.1, 0.25] {
            let (a, b) = (p.at(tau + s), again.at(s));
            // The re-expanded displacement drops the cubic term: 2 v[2] / 6 s^3 at most.
            assert!(
                (a.q_s - b.q_s).abs() <= 0.25 * s.powi(3) + 1e-15,
                "{s}: {a:?} {b:?}"
            );
            assert!((a.v_s - b.v_s).abs() <= 1e-15, "{s}: {a:?} {b:?}");
        }
        // Without the quadratic velocity term (the extrapolated line) it is exact.
        let line = FloorPath::new(0.3, [2.0, -1.5, 0.0]);
        let (dq, dv) = line.derivatives_at(tau);
        assert_eq!(dq, [2.0 - 1.5 * tau, -1.5]);
        assert_eq!(dv, [-1.5, 0.0]);
    }
}
