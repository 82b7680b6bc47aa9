//! Magnetorheological damper (eq. 9-11) with its current lag, and its inverse model (eq. 12-13).

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct MrDamper {
    /// d_mr = a1 i + a0 [N s/(m A)], [N s/m]
    pub a1: f64,
    pub a0: f64,
    /// f_mr = b2 i^2 + b1 i + b0 [N/A2], [N/A], [N]
    pub b2: f64,
    pub b1: f64,
    pub b0: f64,
    /// Current limit [A]
    pub i_max: f64,
    /// Static gain [A/V] and time constant [s] of the current driver: t i' + i = k u
    pub k_mr: f64,
    pub t_mr: f64,
    /// Control voltage limit [V]
    pub u_max: f64,
    /// sgn(v) is regularized as tanh(v / v_eps) [m/s]
    pub v_eps: f64,
}

impl MrDamper {
    pub const DEFAULT: MrDamper = MrDamper {
        a1: 1_600.0,
        a0: 200.0,
        b2: -150.0,
        b1: 700.0,
        b0: 10.0,
        i_max: 1.5,
        k_mr: 0.5,
        t_mr: 0.015,
        u_max: 5.0,
        v_eps: 0.005,
    };

    /// The damper from parameters under their FMU names (`a1_mr` ... `b0_mr`, `i_max`, `k_mr`,
    /// `t_mr`, `u_mr_max`, `v_eps`), as the plant and the controller both declare them.
    pub fn from_parameters(p: impl Fn(&str) -> f64) -> MrDamper {
        MrDamper {
            a1: p("a1_mr"),
            a0: p("a0_mr"),
            b2: p("b2_mr"),
            b1: p("b1_mr"),
            b0: p("b0_mr"),
            i_max: p("i_max"),
            k_mr: p("k_mr"),
            t_mr: p("t_mr"),
            u_max: p("u_mr_max"),
            v_eps: p("v_eps"),
        }
    }

    /// Element force, eq. 9 with sgn as tanh: F_d = -(d_mr l_d' + f_mr tanh(l_d'/v_eps)).
    pub fn force(&self, i: f64, l_dot: f64) -> f64 {
        -self.resistance(i, l_dot)
    }

    /// The force resisting the motion, d_mr l' + f_mr tanh(l'/v_eps): of the sign of l'.
    pub fn resistance(&self, i: f64, l_dot: f64) -> f64 {
        let d = self.a1 * i + self.a0;
        let f = (self.b2 * i + self.b1) * i + self.b0;
        d * l_dot + f * crate::math::tanh(l_dot / self.v_eps)
    }

    /// The current the driver settles to for voltage `u`, within the limits.
    pub fn current_target(&self, u: f64) -> f64 {
        (self.k_mr * u.clamp(0.0, self.u_max)).clamp(0.0, self.i_max)
    }

    /// Inverse model (eq. 12-13): the current for which the damper resists the motion `l_dot`
    /// with `wanted` (of the sign of `l_dot`), clamped to [0, i_max]. Where the force cannot be
    /// made (wrong sign, or below the zero-current force) the current is 0.
    pub fn inverse(&self, wanted: f64, l_dot: f64) -> f64 {
        let s = crate::math::tanh(l_dot / self.v_eps);
        if s == 0.0 || wanted * l_dot <= 0.0 {
            return 0.0;
        }
        let (f0, fmax) = (
            self.resistance(0.0, l_dot),
            self.resistance(self.i_max, l_dot),
        );
        if wanted.abs() <= f0.abs() {
            return 0.0;
        }
        if wanted.abs() >= fmax.abs() {
            return self.i_max;
        }
        // b2 s i^2 + (b1 s + a1 l') i + (b0 s + a0 l' - F*) = 0, the root of eq. 12.
        let a = self.b2 * s;
        let b = self.b1 * s + self.a1 * l_dot;
        let c = self.b0 * s + self.a0 * l_dot - wanted;
        let i = if a.abs() < 1e-12 * b.abs() {
            -c / b
        } else {
            let disc = (b * b - 4.0 * a * c).max(0.0);
            // The numerically stable form of (-b + sgn(b) sqrt(disc)) / (2a) and its partner;
            // the force rises monotonically on [0, i_max], so one root lies there.
            let q = -0.5 * (b + b.signum() * disc.sqrt());
            let (r1, r2) = (q / a, c / q);
            if (0.0..=self.i_max).contains(&r2) {
                r2
            } else {
                r1
            }
        };
        i.clamp(0.0, self.i_max)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn inverse_reproduces_every_reachable_force() {
        let m = MrDamper::DEFAULT;
        let mut reachable = 0;
        for iv in -40..=40 {
            let l_dot = iv as f64 * 0.01; // -0.4 .. 0.4 m/s at the element
            for jf in -50..=50 {
                let wanted = jf as f64 * 30.0; // -1500 .. 1500 N
                let i = m.inverse(wanted, l_dot);
                assert!((0.0..=m.i_max).contains(&i));
                let (f0, fmax) = (m.resistance(0.0, l_dot), m.resistance(m.i_max, l_dot));
                let (lo, hi) = (f0.min(fmax), f0.max(fmax));
                if wanted * l_dot > 0.0 && wanted > lo && wanted < hi {
                    let got = m.resistance(i, l_dot);
                    assert!(
                        (got - wanted).abs() < 1e-6 * wanted.abs(),
                        "l' {l_dot}, F* {wanted}: i {i} gives {got}"
                    );
                    reachable += 1;
                } else if wanted * l_dot <= 0.0 || wanted.abs() <= f0.abs() {
                    assert_eq!(i, 0.0, "unreachable low force at l' {l_dot}, F* {wanted}");
                } else {
                    assert_eq!(
                        i, m.i_max,
                        "unreachable high force at l' {l_dot}, F* {wanted}"
                    );
                }
            }
        }
        assert!(reachable > 1000, "{reachable}");
    }

    #[test]
    fn the_damper_only_resists() {
        let m = MrDamper::DEFAULT;
        for i in [0.0, 0.5, 1.5] {
            for l in [-0.3, -0.001, 0.001, 0.3] {
                assert!(m.force(i, l) * l < 0.0);
            }
        }
    }
}
