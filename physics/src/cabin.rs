//! The cab on its elastomer mounts over the machine frame (issue 13): one vertical degree of
//! freedom, the seat's force on the floor as a load.
//!
//! m_c y'' = k_m (q_f - y) + d_m (v_f - y') + F_seat + g m_seat
//!
//! y is the floor displacement from where the cab rests on a frame at q_f = 0 when it carries its
//! own weight and the seat's nominal load m_seat g (the mount then compressed by
//! delta_0 = g (m_c + m_seat) / k_m). F_seat is the total vertical force the seat puts on the
//! floor (positive up; at rest -g times the seat's moving mass), so with F_seat = -g m_seat the
//! cab rests at y = q_f; another load settles at y = q_f + (F_seat + g m_seat) / k_m.

use serde::{Deserialize, Serialize};

use crate::plant::Floor;

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Cab {
    /// Cab mass on the mounts (shell, floor, seat base, the operator's legs).
    pub m_c: f64,
    /// Vertical stiffness and damping of all mounts together.
    pub k_m: f64,
    pub d_m: f64,
    /// The mass the seat suspension carries (seat frame and supported body) that the rest
    /// position refers to.
    pub m_seat: f64,
    pub g: f64,
}

/// Floor displacement y and velocity y'.
pub type CabState = [f64; 2];

impl Cab {
    /// 600 kg on mounts that give 10 Hz and a damping ratio of 0.15 with SeatPlant's default
    /// load on them (seat frame 20 kg and 55 kg of the body: 75 kg; the Cabin FMU's
    /// documentation gives the sources).
    pub const DEFAULT: Cab = Cab {
        m_c: 600.0,
        k_m: 2.6648e6,
        d_m: 12_723.0,
        m_seat: 75.0,
        g: 9.81,
    };

    /// A cab of mass `m_c` whose mounts give natural frequency `f_n` [Hz] and damping ratio
    /// `zeta` with `m_seat` on it.
    pub fn tuned(m_c: f64, m_seat: f64, f_n: f64, zeta: f64) -> Cab {
        let m = m_c + m_seat;
        let k_m = m * (2.0 * std::f64::consts::PI * f_n).powi(2);
        Cab {
            m_c,
            k_m,
            d_m: 2.0 * zeta * (k_m * m).sqrt(),
            m_seat,
            g: 9.81,
        }
    }

    /// The force of the mounts on the cab, positive up: at rest on the frame under the
    /// nominal load, the weight of cab and seat, g (m_c + m_seat).
    pub fn mount_force(&self, x: &CabState, frame: Floor) -> f64 {
        self.k_m * (frame.q_s - x[0])
            + self.d_m * (frame.v_s - x[1])
            + self.g * (self.m_c + self.m_seat)
    }

    /// y''' from the frame's acceleration `a_f`, the seat force's rate `df_seat` and y'' = `a`.
    pub fn jerk(&self, x: &CabState, frame: Floor, a: f64, a_f: f64, df_seat: f64) -> f64 {
        (self.k_m * (frame.v_s - x[1]) + self.d_m * (a_f - a) + df_seat) / self.m_c
    }

    /// y'' at state `x`, frame `frame` and seat force `f_seat` (m_c y'' = mount force + F_seat
    /// - m_c g, with the weights cancelled).
    #[inline]
    pub fn acceleration(&self, x: &CabState, frame: Floor, f_seat: f64) -> f64 {
        (self.k_m * (frame.q_s - x[0])
            + self.d_m * (frame.v_s - x[1])
            + f_seat
            + self.g * self.m_seat)
            / self.m_c
    }

    /// At rest on the frame under the seat force `f_seat`.
    pub fn equilibrium(&self, frame: Floor, f_seat: f64) -> CabState {
        [
            frame.q_s + (f_seat + self.g * self.m_seat) / self.k_m,
            frame.v_s,
        ]
    }

    /// Static compression of the mounts at `x` on `frame` (positive: compressed).
    pub fn mount_compression(&self, x: &CabState, frame: Floor) -> f64 {
        self.g * (self.m_c + self.m_seat) / self.k_m + frame.q_s - x[0]
    }

    /// Undamped natural frequency [Hz] of the cab with `load` [kg] rigidly on it.
    pub fn natural_frequency(&self, load: f64) -> f64 {
        (self.k_m / (self.m_c + load)).sqrt() / (2.0 * std::f64::consts::PI)
    }

    /// Damping ratio with `load` rigidly on it.
    pub fn damping_ratio(&self, load: f64) -> f64 {
        self.d_m / (2.0 * (self.k_m * (self.m_c + load)).sqrt())
    }

    /// Kinetic energy and the mounts' potential about the rest position (the constant part of
    /// the load, the weights and g m_seat, is in the rest position): with the frame at rest and
    /// F_seat = -g m_seat + f, its rate is -d_m y'^2 + f y'.
    pub fn energy(&self, x: &CabState, frame: Floor) -> f64 {
        0.5 * self.m_c * x[1] * x[1] + 0.5 * self.k_m * (x[0] - frame.q_s).powi(2)
    }

    /// The fastest rate of the cab alone (for the substeps of [`Cab::advance`]).
    pub fn fastest_rate(&self) -> f64 {
        (self.k_m / self.m_c).sqrt() + self.d_m / self.m_c
    }

    /// Substeps that keep each RK4 substep within 0.05 / fastest rate: a local error of about
    /// 1e-9 of the motion, far inside the coupling's.
    pub fn substeps(&self, h: f64) -> usize {
        ((h * self.fastest_rate() / 0.05).ceil() as usize).max(1)
    }

    /// Advances `x` over `h` with the frame on `frame(tau)` and the seat force `f(tau)`
    /// (`tau` from the communication point), classical RK4 in `n` equal substeps.
    pub fn advance(
        &self,
        x: &mut CabState,
        h: f64,
        n: usize,
        frame: impl Fn(f64) -> Floor,
        f: impl Fn(f64) -> f64,
    ) {
        let dt = h / n as f64;
        let rhs = |tau: f64, x: &CabState| -> CabState {
            [x[1], self.acceleration(x, frame(tau), f(tau))]
        };
        for i in 0..n {
            let tau = i as f64 * dt;
            let k1 = rhs(tau, x);
            let k2 = rhs(
                tau + 0.5 * dt,
                &[x[0] + 0.5 * dt * k1[0], x[1] + 0.5 * dt * k1[1]],
            );
            let k3 = rhs(
                tau + 0.5 * dt,
                &[x[0] + 0.5 * dt * k2[0], x[1] + 0.5 * dt * k2[1]],
            );
            let k4 = rhs(tau + dt, &[x[0] + dt * k3[0], x[1] + dt * k3[1]]);
            for j in 0..2 {
                x[j] += dt / 6.0 * (k1[j] + 2.0 * k2[j] + 2.0 * k3[j] + k4[j]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const REST: Floor = Floor { q_s: 0.0, v_s: 0.0 };

    #[test]
    fn the_default_mounts_give_10_hz_and_0_15_with_the_nominal_load() {
        let c = Cab::DEFAULT;
        assert!((c.natural_frequency(c.m_seat) - 10.0).abs() < 1e-3);
        assert!((c.damping_ratio(c.m_seat) - 0.15).abs() < 1e-3);
        let t = Cab::tuned(300.0, 80.0, 12.0, 0.2);
        assert!((t.natural_frequency(80.0) - 12.0).abs() < 1e-9);
        assert!((t.damping_ratio(80.0) - 0.2).abs() < 1e-9);
    }

    #[test]
    fn it_rests_where_the_weights_say() {
        let c = Cab::DEFAULT;
        // The nominal load: at the frame, the mounts compressed by the whole weight.
        let x = c.equilibrium(REST, -c.g * c.m_seat);
        assert_eq!(x, [0.0, 0.0]);
        assert!((c.mount_compression(&x, REST) - c.g * 675.0 / c.k_m).abs() < 1e-15);
        assert!((c.mount_force(&x, REST) - c.g * 675.0).abs() < 1e-9);
        // 20 kg more on the seat: 20 g / k lower, and the integration stays there.
        let f = -c.g * (c.m_seat + 20.0);
        let mut x = c.equilibrium(REST, f);
        assert!((x[0] + 20.0 * c.g / c.k_m).abs() < 1e-15);
        assert!(c.acceleration(&x, REST, f).abs() < 1e-9);
        c.advance(&mut x, 1.0, 1000, |_| REST, |_| f);
        assert!((x[0] + 20.0 * c.g / c.k_m).abs() < 1e-12);
        // From off equilibrium it decays there (energy only falls).
        let mut x = [0.002, 0.0];
        let mut e = c.energy(&x, REST);
        for _ in 0..2000 {
            c.advance(
                &mut x,
                1e-3,
                c.substeps(1e-3),
                |_| REST,
                |_| -c.g * c.m_seat,
            );
            let e1 = c.energy(&x, REST);
            assert!(e1 <= e * (1.0 + 1e-12));
            e = e1;
        }
        assert!(x[0].abs() < 1e-9, "{x:?}");
    }

    #[test]
    fn free_decay_matches_the_analytic_oscillator() {
        // The cab alone (no seat): y = y0 e^(-zeta w t) (cos wd t + zeta w / wd sin wd t).
        let c = Cab {
            m_seat: 0.0,
            ..Cab::DEFAULT
        };
        let w = (c.k_m / c.m_c).sqrt();
        let z = c.d_m / (2.0 * (c.k_m * c.m_c).sqrt());
        let wd = w * (1.0 - z * z).sqrt();
        let mut x = [1e-3, 0.0];
        let h = 1e-3;
        for k in 1..=300 {
            c.advance(&mut x, h, c.substeps(h), |_| REST, |_| 0.0);
            let t = k as f64 * h;
            let y = 1e-3 * (-z * w * t).exp() * ((wd * t).cos() + z * w / wd * (wd * t).sin());
            assert!((x[0] - y).abs() < 1e-10, "t = {t}: {} vs {y}", x[0]);
        }
    }
}
