//! Physics of the packaged SeatPlant FMU, driven through the Rust master.

use fmi_master::Experiment;
use integration_tests::{open, rms, run_plant_sine, SineFloor};

const STILL: SineFloor = SineFloor { amp: 0.0, f: 1.0 };

#[test]
fn zero_floor_motion_keeps_the_seat_at_rest_at_ride_height() {
    let fmu = open("SeatPlant");
    for body_mass in [55.0, 75.0, 98.0] {
        let exp = Experiment::new(5.0, 1e-3)
            .real("bodyMass", body_mass)
            .outputs(&["r", "a_1", "a_5", "p_as", "p_as0", "F_sz"]);
        let rec = run_plant_sine(&fmu, exp, STILL);
        let p_as0 = rec.column("p_as0").unwrap()[0];
        // A_ef (p_as0 - p_0) delta_s = g (m_1 + supported mass)
        let supported = 55.0 * body_mass / 75.0;
        let expected = 101_325.0 + 9.81 * (20.0 + supported) / (0.0065 * 0.5);
        assert!(
            (p_as0 / expected - 1.0).abs() < 1e-12,
            "p_as0 {p_as0} vs {expected}"
        );
        for name in ["r", "a_1", "a_5", "F_sz"] {
            let max = rec
                .column(name)
                .unwrap()
                .iter()
                .fold(0.0f64, |m, x| m.max(x.abs()));
            assert!(max < 1e-12, "{name} moved at rest: {max}");
        }
        for &p in rec.column("p_as").unwrap() {
            assert_eq!(p, p_as0, "the pressure left its static value");
        }
    }
}

/// Period of an oscillation from its upward zero crossings, linearly interpolated.
fn frequency(t: &[f64], x: &[f64]) -> f64 {
    let mut crossings = Vec::new();
    for i in 1..x.len() {
        if x[i - 1] < 0.0 && x[i] >= 0.0 {
            let s = x[i - 1] / (x[i - 1] - x[i]);
            crossings.push(t[i - 1] + s * (t[i] - t[i - 1]));
        }
    }
    assert!(crossings.len() >= 3, "too few oscillations");
    let n = crossings.len() - 1;
    n as f64 / (crossings[n] - crossings[0])
}

#[test]
fn rigid_load_natural_frequency_matches_the_linearized_analytic_value() {
    let fmu = open("SeatPlant");
    // The 75 kg operator's supported 55 kg as a rigid load on the 20 kg seat; no damping.
    let load = 20.0 + 55.0;
    let exp = Experiment::new(10.0, 1e-3)
        .real("bodyMass", 0.0)
        .real("m_1", load)
        .real("c_d", 0.0)
        .real("c_d_rebound", 0.0)
        .real("F_c", 0.0)
        .real("r_0", 0.002)
        .outputs(&["r", "f_n"]);
    let rec = run_plant_sine(&fmu, exp, STILL);
    let f_sim = frequency(&rec.time, rec.column("r").unwrap());
    // k = delta_s^2 A_ef^2 p_as0 / V0 (isothermal), p_as0 from the static balance.
    let (a, d, l, g) = (0.0065, 0.5, 0.115, 9.81);
    let p_as0 = 101_325.0 + g * load / (a * d);
    let k = d * d * a * a * p_as0 / (a * l);
    let f_analytic = (k / load).sqrt() / (2.0 * std::f64::consts::PI);
    let err = (f_sim / f_analytic - 1.0).abs();
    // Measured 3.1e-6 (RK4 and the zero-crossing interpolation).
    assert!(
        err < 1e-5,
        "simulated {f_sim} Hz vs analytic {f_analytic} Hz ({err})"
    );
    let f_n = rec.column("f_n").unwrap()[0];
    assert!((f_n / f_analytic - 1.0).abs() < 1e-12, "f_n {f_n}");
    println!(
        "natural frequency: simulated {f_sim:.6} Hz, analytic {f_analytic:.6} Hz, error {err:.1e}"
    );
}

/// E_mech of a free decay: never rises, and less than 5 % of it is left at the end.
fn assert_energy_never_rises_and_mostly_dissipates(rec: &fmi_master::Recording) {
    let e = rec.column("E_mech").unwrap();
    assert!(e[0] > 1.0, "initial energy {}", e[0]);
    for k in 1..e.len() {
        assert!(
            e[k] <= e[k - 1] + 1e-9 * e[0],
            "energy rose at t = {}: {} -> {}",
            rec.time[k],
            e[k - 1],
            e[k]
        );
    }
    assert!(
        e[e.len() - 1] < 0.05 * e[0],
        "little was dissipated: {} of {}",
        e[e.len() - 1],
        e[0]
    );
}

#[test]
fn free_decay_loses_energy_monotonically() {
    let fmu = open("SeatPlant");
    // 30 mm stays within the free travel; 48 mm starts on the end-stop buffer.
    for r_0 in [0.03, -0.03, 0.048] {
        let exp = Experiment::new(5.0, 1e-3)
            .real("r_0", r_0)
            .outputs(&["E_mech", "r"]);
        let rec = run_plant_sine(&fmu, exp, STILL);
        assert_energy_never_rises_and_mostly_dissipates(&rec);
    }
}

fn steady_rms(rec: &fmi_master::Recording, name: &str, from: f64) -> f64 {
    let i0 = rec.time.iter().position(|&t| t >= from).unwrap();
    rms(&rec.column(name).unwrap()[i0..])
}

#[test]
fn halving_the_communication_step_changes_rms_seat_acceleration_by_under_half_a_percent() {
    let fmu = open("SeatPlant");
    let floor = SineFloor { amp: 0.005, f: 2.0 };
    let run = |h: f64, derivatives: bool| {
        let mut exp = Experiment::new(10.0, h).outputs(&["a_1"]);
        exp.input_derivatives = derivatives;
        steady_rms(&run_plant_sine(&fmu, exp, floor), "a_1", 5.0)
    };
    // With the floor's derivatives (canInterpolateInputs), as our master drives the plant.
    let (a1, a05) = (run(1e-3, true), run(5e-4, true));
    let change = (a1 / a05 - 1.0).abs();
    println!(
        "rms a_1 with input derivatives: {a1} (1 ms), {a05} (0.5 ms), change {:.5} %",
        100.0 * change
    );
    // Measured 0.0043 %.
    assert!(change < 1e-4, "rms changed by {change}");
    // Held inputs (fmpy's default): the plant extrapolates the floor velocity from the last
    // two communication points (seat_physics::floor). Held as given, it made a saw-tooth in
    // the friction force: first order, 0.83 % then 0.43 %. Now at least second order.
    let held: Vec<f64> = [1e-3, 5e-4, 2.5e-4]
        .iter()
        .map(|&h| run(h, false))
        .collect();
    let c1 = (held[0] / held[1] - 1.0).abs();
    let c2 = (held[1] / held[2] - 1.0).abs();
    println!(
        "rms a_1 with held inputs: {held:?}, changes {:.3} % then {:.3} %",
        100.0 * c1,
        100.0 * c2
    );
    // Measured 0.004 %, then 0.001 %.
    assert!(c1 < 1e-4, "held inputs: halving 1 ms changed rms by {c1}");
    assert!(
        c1 / c2 > 3.5,
        "held inputs should converge at second order or better: {c1} then {c2}"
    );
    // And they agree with the derivative-driven result (measured 0.0065 % at 1 ms).
    assert!((held[0] / a05 - 1.0).abs() < 2e-4, "{held:?} vs {a05}");
}

#[test]
fn internal_integrator_converges_at_fourth_order() {
    let fmu = open("SeatPlant");
    let floor = SineFloor { amp: 0.005, f: 2.0 };
    let run = |dt: f64| {
        let exp = Experiment::new(2.0, 1e-3)
            .real("internalStep", dt)
            .real("r_0", 0.01)
            .outputs(&["a_1", "q_1"]);
        run_plant_sine(&fmu, exp, floor)
    };
    let reference = run(1.25e-4);
    let error = |dt: f64| {
        let rec = run(dt);
        let (a, b) = (rec.column("q_1").unwrap(), reference.column("q_1").unwrap());
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).abs())
            .fold(0.0, f64::max)
    };
    let (e1, e2) = (error(1e-3), error(5e-4));
    let order = (e1 / e2).log2();
    println!("internal step 1 ms: {e1:.3e} m, 0.5 ms: {e2:.3e} m, observed order {order:.2}");
    assert!(
        e1 > 0.0 && order > 3.5,
        "observed order {order} (errors {e1}, {e2})"
    );
}

#[test]
fn input_derivatives_make_the_floor_follow_within_long_steps() {
    let fmu = open("SeatPlant");
    let floor = SineFloor { amp: 0.005, f: 2.0 };
    let rms_with = |h: f64, derivatives: bool| {
        let mut exp = Experiment::new(6.0, h).outputs(&["a_1"]);
        exp.input_derivatives = derivatives;
        steady_rms(&run_plant_sine(&fmu, exp, floor), "a_1", 3.0)
    };
    let reference = rms_with(2.5e-4, true);
    let held = (rms_with(0.02, false) / reference - 1.0).abs();
    let interpolated = (rms_with(0.02, true) / reference - 1.0).abs();
    println!("20 ms steps: held inputs {held:.4e}, with derivatives {interpolated:.4e}");
    assert!(
        interpolated < held / 5.0,
        "derivatives did not help: {interpolated} vs {held}"
    );
}

#[test]
fn semi_active_free_decay_dissipates_and_current_follows_its_lag() {
    let fmu = open("SeatPlant");
    let mut inst = integration_tests::instance(&fmu, "semi");
    // A constant 2 V: the current settles to k_mr u = 1 A with time constant t_mr = 15 ms.
    let rec = Experiment::new(3.0, 1e-3)
        .parameter("suspension", fmi_master::Value::Integer(2))
        .real("r_0", 0.03)
        .inputs(&["q_s", "v_s", "u_mr"])
        .outputs(&["E_mech", "i_mr", "r"])
        .run(&mut inst, |_, u, _| {
            u[0] = 0.0;
            u[1] = 0.0;
            u[2] = 2.0;
        })
        .unwrap();
    let i = rec.column("i_mr").unwrap();
    let expected = 1.0 - (-0.015f64 / 0.015).exp();
    assert!(
        (i[15] - expected).abs() < 1e-3,
        "i(15 ms) = {} vs {expected}",
        i[15]
    );
    assert!((i[i.len() - 1] - 1.0).abs() < 1e-9);
    let e = rec.column("E_mech").unwrap();
    for k in 1..e.len() {
        assert!(e[k] <= e[k - 1] + 1e-9 * e[0], "energy rose at step {k}");
    }
    // 1 A makes more friction than the spring can overcome: the seat sticks, having
    // dissipated part of its energy.
    assert!(
        e[e.len() - 1] < 0.9 * e[0],
        "{} of {}",
        e[e.len() - 1],
        e[0]
    );
}

#[test]
fn active_seat_with_closed_valves_is_the_closed_air_spring_and_inflating_raises_it() {
    let fmu = open("SeatPlant");
    let run = |kind: i32, u_i: f64| {
        let mut inst = integration_tests::instance(&fmu, "active");
        Experiment::new(2.0, 1e-3)
            .parameter("suspension", fmi_master::Value::Integer(kind))
            .real("r_0", 0.02)
            .inputs(&["q_s", "v_s", "u_I"])
            .outputs(&["r", "p_as", "mdot_I", "A_Iv"])
            .run(&mut inst, move |t, u, _| {
                u[0] = 0.0;
                u[1] = 0.0;
                u[2] = if t >= 1.0 { u_i } else { 0.0 };
            })
            .unwrap()
    };
    // With no flow, p' = -p V'/V keeps p V constant: the passive seat's trajectory.
    let (passive, closed) = (run(1, 0.0), run(3, 0.0));
    let (a, b) = (passive.column("r").unwrap(), closed.column("r").unwrap());
    let worst = a
        .iter()
        .zip(b)
        .map(|(x, y)| (x - y).abs())
        .fold(0.0, f64::max);
    assert!(
        worst < 1e-7,
        "closed active seat departs from the passive one by {worst} m"
    );
    // Opening the inlet fully from t = 1 s: the flow is Saint-Venant - Wantzel's at every
    // instant, choked while p_as / p_s <= b, subcritical above, zero once p_as >= p_s.
    let open_rec = run(3, 10.0);
    let (m, a, p) = (
        open_rec.column("mdot_I").unwrap(),
        open_rec.column("A_Iv").unwrap(),
        open_rec.column("p_as").unwrap(),
    );
    let (k, rt, p_s) = (1.4f64, 287.0 * 293.15, 0.8e6);
    let b = (2.0 / (k + 1.0)).powf(k / (k - 1.0));
    let psi = |x: f64| {
        let x = x.max(b);
        (2.0 * k / (rt * (k - 1.0))).sqrt()
            * (x.powf(2.0 / k) - x.powf((k + 1.0) / k)).max(0.0).sqrt()
    };
    let (mut choked, mut subcritical, mut stopped) = (0, 0, 0);
    for i in 0..m.len() {
        let expected = if p[i] >= p_s {
            0.0
        } else {
            a[i] * p_s * psi(p[i] / p_s)
        };
        assert!(
            (m[i] - expected).abs() <= 1e-9 * expected.max(1e-12),
            "t = {}: {} vs {expected}",
            open_rec.time[i],
            m[i]
        );
        if a[i] > 0.0 {
            match p[i] / p_s {
                x if x >= 1.0 => stopped += 1,
                x if x > b => subcritical += 1,
                _ => choked += 1,
            }
        }
    }
    assert!(
        choked > 5 && subcritical > 5 && stopped > 5,
        "{choked} choked, {subcritical} subcritical, {stopped} stopped"
    );
    assert_eq!(m[900], 0.0);
    let r = open_rec.column("r").unwrap();
    assert!(
        r[2000] > r[1000] + 0.005,
        "the seat did not rise: {} -> {}",
        r[1000],
        r[2000]
    );
}

#[test]
fn stribeck_friction_and_a_load_scaled_damper_only_dissipate() {
    let fmu = open("SeatPlant");
    for (body_mass, r_0) in [(55.0, 0.03), (98.0, -0.03), (98.0, 0.048)] {
        let exp = Experiment::new(5.0, 1e-3)
            .real("bodyMass", body_mass)
            .real("F_c", 10.0)
            .real("F_st", 50.0)
            .real("v_st", 0.018)
            .real("n_cd", 0.6)
            .real("r_0", r_0)
            .outputs(&["E_mech", "r"]);
        let rec = run_plant_sine(&fmu, exp, STILL);
        assert_energy_never_rises_and_mostly_dissipates(&rec);
    }
}

/// The damper's load law against the analytic decay of a rigid load on the linearized spring:
/// c = delta_d^2 c_d (m / m_cd_ref)^n_cd at the seat, zeta = c / (2 sqrt(k m)), within 1 %.
#[test]
fn the_load_scaled_damper_decays_as_its_analytic_damping_ratio() {
    let fmu = open("SeatPlant");
    for load in [60.0, 92.0] {
        let (c_d, n_cd) = (1200.0, 0.5);
        let exp = Experiment::new(8.0, 1e-3)
            .real("bodyMass", 0.0)
            .real("m_1", load)
            .real("c_d", c_d)
            .real("c_d_rebound", c_d)
            .real("n_cd", n_cd)
            .real("F_c", 0.0)
            .real("r_0", 0.002)
            .outputs(&["r"]);
        let rec = run_plant_sine(&fmu, exp, STILL);
        let r = rec.column("r").unwrap();
        // Successive positive peaks: their log ratio is the decrement 2 pi zeta / sqrt(1 - zeta^2).
        let peaks: Vec<f64> = (1..r.len() - 1)
            .filter(|&i| r[i] > r[i - 1] && r[i] >= r[i + 1] && r[i] > 0.0)
            .map(|i| r[i])
            .collect();
        assert!(peaks.len() >= 3, "too few peaks: {peaks:?}");
        let measured = (peaks[0] / peaks[2]).ln() / 2.0;
        let (a, d, l, g) = (0.0065, 0.5, 0.115, 9.81);
        let p_as0 = 101_325.0 + g * load / (a * d);
        let k = d * d * a * a * p_as0 / (a * l);
        let c = 0.25 * c_d * (load / 75.0f64).powf(n_cd);
        let zeta = c / (2.0 * (k * load).sqrt());
        let analytic = 2.0 * std::f64::consts::PI * zeta / (1.0 - zeta * zeta).sqrt();
        println!(
            "load {load} kg: decrement {measured:.5} vs analytic {analytic:.5} (zeta {zeta:.4})"
        );
        // Measured 0.016 % (60 kg) and 0.024 % (92 kg).
        assert!(
            (measured / analytic - 1.0).abs() < 1e-3,
            "load {load} kg: decrement {measured} vs analytic {analytic} (zeta {zeta})"
        );
    }
}

/// The frictionless seat with the whole body on it against its analytic frequency response
/// (`Plant::linear_transmissibility`, the body's apparent mass from the same matrices): the
/// steady sine response of the FMU's a_1 over the floor's, within 1 % from 0.6 to 12 Hz, at
/// both operator masses and a compression / rebound asymmetry of zero.
#[test]
fn the_frictionless_seat_follows_its_analytic_transmissibility() {
    use seat_physics::{BodyCoefficients, Plant, Suspension};
    let fmu = open("SeatPlant");
    for body_mass in [55.0, 98.0] {
        let reference = Plant::new(
            Suspension {
                f_c: 0.0,
                ..Suspension::SPECIFICATION
            },
            BodyCoefficients::DEFAULT.scaled(body_mass),
            20.0,
            9.81,
        );
        for f in [0.6, 1.0, 1.3, 2.0, 4.0, 7.6, 12.0] {
            let floor = SineFloor { amp: 1e-3, f };
            let duration = 12.0;
            let exp = Experiment::new(duration, 1e-3)
                .real("bodyMass", body_mass)
                .real("F_c", 0.0)
                .outputs(&["a_1"]);
            let rec = run_plant_sine(&fmu, exp, floor);
            // Amplitude over whole periods at the end, after the start transient has decayed.
            let periods = (6.0 * f).floor();
            let from = duration - periods / f;
            let i0 = rec.time.iter().position(|&t| t >= from - 1e-9).unwrap();
            let (t, a) = (&rec.time[i0..], &rec.column("a_1").unwrap()[i0..]);
            let amp = |g: &dyn Fn(f64) -> f64| {
                let n = t.len() as f64;
                2.0 * t.iter().zip(a).map(|(&t, &a)| a * g(t)).sum::<f64>() / n
            };
            let w = floor.w();
            let (s, c) = (amp(&|t| (w * t).sin()), amp(&|t| (w * t).cos()));
            let measured = s.hypot(c) / (floor.amp * w * w);
            let analytic = reference.linear_transmissibility(f).norm();
            println!("{body_mass} kg, {f} Hz: |H| {measured:.5} vs analytic {analytic:.5}");
            // Measured at most 0.54 % (12 Hz, where |H| is smallest: the 1 ms step), under
            // 0.04 % up to 2 Hz.
            let tolerance = if f <= 2.0 { 1e-3 } else { 0.01 };
            assert!(
                (measured / analytic - 1.0).abs() < tolerance,
                "{body_mass} kg, {f} Hz: |H| {measured} vs analytic {analytic}"
            );
        }
    }
}
