//! The control laws of section 4 of the paper: the desired force (eq. 8), the semi-active
//! MR inverse (eq. 12-13), the active air-spring inverse (eq. 17-21), the PD predictors
//! (eq. 14, 22-23).

use serde::{Deserialize, Serialize};

use crate::mr::MrDamper;
use crate::pneumatics::{Orifice, Pneumatics, SpringGeometry};

/// Regulator settings of eq. 8; restoring gains are negative (forces positive upward).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Gains {
    /// On the relative displacement q_1 - q_s [N/m]
    pub k_a1: f64,
    /// On the absolute seat velocity q_1' [N s/m] (a skyhook damper)
    pub k_a2: f64,
}

impl Gains {
    /// F_az = K_a1 (q_1 - q_s) + K_a2 q_1' (eq. 8)
    pub fn force(&self, r: f64, v_1: f64) -> f64 {
        self.k_a1 * r + self.k_a2 * v_1
    }

    /// F_az' = K_a1 (q_1' - q_s') + K_a2 q_1'' (eq. 8)
    pub fn force_rate(&self, r_dot: f64, a_1: f64) -> f64 {
        self.k_a1 * r_dot + self.k_a2 * a_1
    }
}

/// A PD predictor u = (t x' + x) / k that cancels a first-order lag t y' + y = k u, with x'
/// from successive controller samples.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct PdPredictor {
    previous: Option<(f64, f64)>,
}

impl PdPredictor {
    /// The signal at time `t` for the wanted actuator value `x` (not yet committed).
    pub fn signal(&self, t: f64, x: f64, time_constant: f64, gain: f64) -> f64 {
        let rate = match self.previous {
            Some((tp, xp)) if t > tp => (x - xp) / (t - tp),
            _ => 0.0,
        };
        (time_constant * rate + x) / gain
    }

    pub fn is_finite(&self) -> bool {
        self.previous
            .is_none_or(|(t, x)| t.is_finite() && x.is_finite())
    }

    /// Makes (t, x) the previous sample.
    pub fn commit(&mut self, t: f64, x: f64) {
        self.previous = Some((t, x));
    }
}

/// A digital controller's timing. It samples its inputs at a communication point when a
/// sample is due (every `period` seconds, or at every communication point for `period` 0)
/// and publishes what it computed from them one sample later (for `period` 0: at the end of
/// that step), holding its outputs in between. So no output depends on an input at the same
/// instant: the loop is the same whichever way a master orders its transfers, and it is the
/// one-sample computation latency of a real digital controller.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Clock<T> {
    period: f64,
    next: f64,
    pending: Option<(f64, T)>,
}

impl<T: Copy> Clock<T> {
    pub fn new(period: f64) -> Self {
        Clock {
            period,
            next: f64::NEG_INFINITY,
            pending: None,
        }
    }

    fn tolerance(&self, t: f64) -> f64 {
        1e-9 * t.abs().max(self.period).max(1.0)
    }

    /// A clock read from outside (a deserialized FMU state) has this `period` and finite times
    /// and results.
    pub fn is_valid(&self, period: f64, finite: impl Fn(&T) -> bool) -> bool {
        self.period == period
            && (self.next.is_finite() || self.next == f64::NEG_INFINITY)
            && self
                .pending
                .as_ref()
                .is_none_or(|(at, r)| at.is_finite() && finite(r))
    }

    /// Is a sample due at `t`?
    pub fn due(&self, t: f64) -> bool {
        t >= self.next - self.tolerance(t)
    }

    /// The result of the sample taken at `t`, at the start of a step of `h`: published one
    /// sample period later.
    pub fn sampled(&mut self, t: f64, h: f64, result: T) {
        let latency = if self.period > 0.0 { self.period } else { h };
        self.pending = Some((t + latency, result));
        self.next = t + self.period;
    }

    /// At the end of a step, at `t`: the result due for publication by now, if any.
    pub fn publish(&mut self, t: f64) -> Option<T> {
        match self.pending {
            Some((at, result)) if t >= at - self.tolerance(t) => {
                self.pending = None;
                Some(result)
            }
            _ => None,
        }
    }
}

/// Watches the `seatKind` a plant reports and warns once when it is not the controller's own
/// kind. Part of a controller's FMU state.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct KindWatch {
    warned: bool,
}

impl KindWatch {
    /// The warning for this sample, the first time the kind is wrong.
    pub fn check(&mut self, value: f64, expected: crate::Kind) -> Option<String> {
        let w = check_seat_kind(value, expected).err()?;
        (!std::mem::replace(&mut self.warned, true)).then_some(w)
    }
}

/// A controller's check of the `seatKind` a plant reports: 0 (not connected, or not yet
/// transferred) passes; any other value must be the kind the controller drives (otherwise the
/// controller warns, once).
pub fn check_seat_kind(value: f64, expected: crate::Kind) -> Result<(), String> {
    if value == 0.0 || value == expected as i32 as f64 {
        return Ok(());
    }
    let found = crate::Kind::from_code(value as i32)
        .filter(|k| *k as i32 as f64 == value)
        .map_or("an unknown kind", |k| k.name());
    Err(format!(
        "seatKind = {value}: the plant runs as {found}, but this controller drives a {} seat, so \
         its outputs have no effect; set the plant's suspension = {} (the system file binds it: a \
         tool that skipped that binding runs the FMU default, 1 = passive)",
        expected.name(),
        expected as i32
    ))
}

/// Semi-active law: the MR current that makes the damper give F_az where it can (eq. 12-13).
/// Returns (F_az, i_ref).
pub fn semi_active(
    mr: &MrDamper,
    delta_d: f64,
    gains: &Gains,
    r: f64,
    r_dot: f64,
    v_1: f64,
) -> (f64, f64) {
    let f_az = gains.force(r, v_1);
    // The damper puts delta_d F_d on the seat and resists l_d' = delta_d r': it must resist
    // with F* = -F_az / delta_d, which has to have the sign of l_d'.
    let wanted = -f_az / delta_d;
    (f_az, mr.inverse(wanted, delta_d * r_dot))
}

/// Active law: the valve areas that make the air spring give F_az / delta_s (eq. 17-21), with
/// an optional pressure feedback `k_p` [1/s] on p* - p_as against drift. Returns (F_az, A_I, A_E).
#[allow(clippy::too_many_arguments)]
pub fn active(
    pn: &Pneumatics,
    orifice: &Orifice,
    geom: &SpringGeometry,
    gains: &Gains,
    p_as0: f64,
    k_p: f64,
    r: f64,
    r_dot: f64,
    v_1: f64,
    a_1: f64,
    p_as: f64,
) -> (f64, f64, f64) {
    let f_az = gains.force(r, v_1);
    let f_az_dot = gains.force_rate(r_dot, a_1);
    let p_star = geom.desired_pressure(f_az, p_as0);
    let v = geom.a_ef * (geom.l_s0 + geom.delta_s * r) + geom.v_res;
    let m_net = geom.required_flow(pn, f_az, f_az_dot, r, r_dot, p_as0)
        + k_p * (p_star - p_as) * v / (pn.r_gas * pn.t0);
    let (a_i, a_e) = pn.inverse_areas_with(orifice, m_net, p_star);
    (f_az, a_i, a_e)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_semi_active_law_never_asks_for_force_along_the_motion() {
        let mr = MrDamper::DEFAULT;
        let g = Gains {
            k_a1: -500.0,
            k_a2: -1500.0,
        };
        for i in -20..=20 {
            for j in -20..=20 {
                let (r, r_dot, v_1) = (i as f64 * 0.002, j as f64 * 0.02, (i - j) as f64 * 0.01);
                let (f_az, i_ref) = semi_active(&mr, 0.5, &g, r, r_dot, v_1);
                // A current only ever adds resistance: where F_az would push along the
                // relative motion (F_az r' > 0), the current is zero.
                if f_az * r_dot > 0.0 {
                    assert_eq!(i_ref, 0.0, "r' {r_dot}, F_az {f_az}");
                }
                assert!((0.0..=mr.i_max).contains(&i_ref));
            }
        }
    }

    #[test]
    fn pd_predictor_cancels_a_first_order_lag() {
        // Drive t y' + y = k u with the predictor's u for a ramp x = 2 t: y follows x.
        let (tc, k, dt) = (0.015, 0.5, 1e-4);
        let mut pd = PdPredictor::default();
        let mut y = 0.0;
        for n in 0..2000 {
            let t = n as f64 * dt;
            let x = 2.0 * t;
            let u = pd.signal(t, x, tc, k);
            pd.commit(t, x);
            y += dt * (k * u - y) / tc;
        }
        assert!((y - 2.0 * 0.2).abs() < 2.0 * 2.0 * dt, "y {y}");
    }

    #[test]
    fn with_ideal_valves_the_air_spring_force_follows_the_wanted_force() {
        // A sine deflection of the seat on a still floor; the controller samples every 1 ms,
        // the pressure follows eq. 15 with the areas it asks for (no valve lag).
        let pn = Pneumatics::DEFAULT;
        let geom = SpringGeometry {
            a_ef: 0.0065,
            delta_s: 0.5,
            l_s0: 0.115,
            v_res: 0.0,
        };
        let g = Gains {
            k_a1: -25_000.0,
            k_a2: -2_000.0,
        };
        let p_as0 = 2.8e5;
        let (amp, f) = (0.02, 0.5);
        let w = 2.0 * std::f64::consts::PI * f;
        let motion = |t: f64| {
            (
                amp * (w * t).sin(),
                amp * w * (w * t).cos(),
                -amp * w * w * (w * t).sin(),
            )
        };
        let (h, sub) = (1e-3, 20);
        let dt = h / sub as f64;
        let (r0, rd0, _) = motion(0.0);
        let mut p = geom.desired_pressure(g.force(r0, rd0), p_as0);
        let (mut worst, mut amplitude) = (0.0f64, 0.0f64);
        let (mut sub_in, mut sub_out, mut choked_in, mut choked_out) = (0, 0, 0, 0);
        let b = pn.critical_ratio();
        for n in 0..(4.0 / f / h) as usize {
            let t = n as f64 * h;
            let (r, r_dot, a) = motion(t);
            let orifice = pn.orifice();
            let (f_az, a_i, a_e) =
                active(&pn, &orifice, &geom, &g, p_as0, 0.0, r, r_dot, r_dot, a, p);
            let p_star = geom.desired_pressure(f_az, p_as0);
            if a_i > 0.0 {
                if p_star / pn.p_s > b {
                    sub_in += 1
                } else {
                    choked_in += 1
                }
            }
            if a_e > 0.0 {
                if pn.p_0 / p_star > b {
                    sub_out += 1
                } else {
                    choked_out += 1
                }
            }
            assert!(
                a_i < pn.a_max && a_e < pn.a_max,
                "valve saturated at t = {t}"
            );
            for k in 0..sub {
                let tk = t + k as f64 * dt;
                let dp = |p: f64, tau: f64| {
                    let (r, r_dot, _) = motion(tau);
                    let v = geom.a_ef * (geom.l_s0 + geom.delta_s * r);
                    let (mi, me) = pn.flows(a_i, a_e, p);
                    (pn.r_gas * pn.t0 * (mi - me) - p * geom.a_ef * geom.delta_s * r_dot) / v
                };
                let k1 = dp(p, tk);
                let k2 = dp(p + 0.5 * dt * k1, tk + 0.5 * dt);
                let k3 = dp(p + 0.5 * dt * k2, tk + 0.5 * dt);
                let k4 = dp(p + dt * k3, tk + dt);
                p += dt / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
            }
            let (r, r_dot, _) = motion(t + h);
            let wanted = g.force(r, r_dot) / geom.delta_s;
            let f_s = geom.a_ef * (p - p_as0);
            amplitude = amplitude.max(wanted.abs());
            worst = worst.max((f_s - wanted).abs());
        }
        assert!(worst < 0.01 * amplitude, "worst {worst} N of {amplitude} N");
        for (name, n) in [
            ("subcritical inlet", sub_in),
            ("choked inlet", choked_in),
            ("subcritical exhaust", sub_out),
            ("choked exhaust", choked_out),
        ] {
            assert!(n > 50, "{name} exercised {n} times");
        }
    }

    #[test]
    fn the_clock_publishes_each_sample_one_period_later() {
        // 1 ms samples under 0.25 ms steps: sampled at 0, 1, 2 ms, each result out 1 ms later.
        let mut c = Clock::new(1e-3);
        let mut out = Vec::new();
        for k in 0..12 {
            let t = k as f64 * 0.25e-3;
            if c.due(t) {
                c.sampled(t, 0.25e-3, k);
            }
            if let Some(x) = c.publish(t + 0.25e-3) {
                out.push((k + 1, x));
            }
        }
        assert_eq!(out, vec![(4, 0), (8, 4), (12, 8)]);
        // Period 0: a sample at every communication point, out at the end of that step.
        let mut c = Clock::new(0.0);
        assert!(c.due(0.0));
        c.sampled(0.0, 0.003, 7);
        assert_eq!(c.publish(0.002), None);
        assert_eq!(c.publish(0.003), Some(7));
        assert!(c.due(0.003));
    }

    #[test]
    fn a_plant_of_another_kind_is_refused_by_name() {
        use crate::Kind;
        assert!(check_seat_kind(0.0, Kind::SemiActive).is_ok());
        assert!(check_seat_kind(2.0, Kind::SemiActive).is_ok());
        let e = check_seat_kind(1.0, Kind::SemiActive).unwrap_err();
        assert!(
            e.contains("runs as passive") && e.contains("suspension = 2"),
            "{e}"
        );
        let e = check_seat_kind(2.5, Kind::Active).unwrap_err();
        assert!(e.contains("unknown kind"), "{e}");
    }
}
