//! The generated floor acceleration of every class meets ISO 7096: PSD inside the tolerance
//! zone, band rms equal to a_P*; displacement and velocity are bounded, consistent integrals.

use floor_excitation::{Generator, CLASSES, SAMPLE_RATE};
use seat_criteria::welch::welch;

const SEEDS: [u64; 3] = [1, 20_261_212, 0xdead_beef];

fn record(class: i32, seed: u64, hours: f64) -> Vec<f64> {
    Generator::samples(class, seed, (hours * 3600.0 * SAMPLE_RATE) as usize).unwrap()
}

fn check_class(n: i32) {
    let c = &CLASSES[n as usize - 1];
    let peak = c.peak().1;
    let mut worst = 0.0f64;
    let mut rms_errors = Vec::new();
    for seed in SEEDS {
        // 4 h at 0.125 Hz resolution: about 3600 averages, 1.7 % scatter per bin.
        let x = record(n, seed, 4.0);
        let psd = welch(&x, SAMPLE_RATE, (SAMPLE_RATE / 0.125) as usize);
        for (f, p) in psd.f.iter().zip(&psd.p) {
            if (0.5..=20.0).contains(f) {
                let (lo, hi) = c.tolerance(*f);
                let dev = (p - c.target_psd(*f)).abs() / peak;
                worst = worst.max(dev);
                assert!(
                    *p >= lo && *p <= hi,
                    "{} seed {seed}: PSD {p:.4} at {f} Hz outside [{lo:.4}, {hi:.4}]",
                    c.name
                );
            }
        }
        // Band rms of the first hour.
        let hour = &x[..(3600.0 * SAMPLE_RATE) as usize];
        let psd = welch(hour, SAMPLE_RATE, (SAMPLE_RATE / 0.125) as usize);
        let rms = psd.band_power(c.band.0, c.band.1).sqrt();
        let err = rms / c.a_p - 1.0;
        rms_errors.push(err);
        // The generator reproduces its target PSD's own band rms closely (measured within
        // 1.3 %, EM1 seed 2)...
        let own = rms / c.target_band_rms() - 1.0;
        assert!(
            own.abs() < 0.02,
            "{} seed {seed}: band rms {rms:.4} vs the target's {:.4}",
            c.name,
            c.target_band_rms()
        );
        // ...and a_P* within 2 % (measured 1.16 %, EM3 seed 2), but for EM7, whose a_P* (2.36)
        // in docs/model.md is 4.5 % above the band rms of its own G_0 and filters (2.255):
        // there 6 % (measured -5.07 %).
        let limit = if c.name == "EM7" { 0.06 } else { 0.02 };
        assert!(
            err.abs() < limit,
            "{} seed {seed}: band rms {rms:.4} vs a_P* {}",
            c.name,
            c.a_p
        );
    }
    println!(
        "{}: worst PSD bin deviation {:.2} % of peak; band rms error {} (target PSD's own: {:+.2} %)",
        c.name,
        100.0 * worst,
        rms_errors.iter().map(|e| format!("{:+.2} %", 100.0 * e)).collect::<Vec<_>>().join(", "),
        100.0 * (c.target_band_rms() / c.a_p - 1.0)
    );
}

#[test]
fn em1_psd_and_rms() {
    check_class(1);
}
#[test]
fn em2_psd_and_rms() {
    check_class(2);
}
#[test]
fn em3_psd_and_rms() {
    check_class(3);
}
#[test]
fn em4_psd_and_rms() {
    check_class(4);
}
#[test]
fn em5_psd_and_rms() {
    check_class(5);
}
#[test]
fn em6_psd_and_rms() {
    check_class(6);
}
#[test]
fn em7_psd_and_rms() {
    check_class(7);
}
#[test]
fn em8_psd_and_rms() {
    check_class(8);
}
#[test]
fn em9_psd_and_rms() {
    check_class(9);
}

#[test]
fn displacement_and_velocity_are_bounded_and_consistent_integrals() {
    for n in [3, 5, 6, 7] {
        let mut g = Generator::new(n, 11, 1.0).unwrap();
        // One hour at 100 Hz: no drift, no growth.
        let m = 360_000;
        let (mut q, mut v) = (Vec::with_capacity(m), Vec::with_capacity(m));
        for k in 0..m {
            let s = g.sample(k as f64 * 0.01).unwrap();
            q.push(s.q);
            v.push(s.v);
        }
        for (name, x) in [("q", &q), ("v", &v)] {
            let rms = (x.iter().map(|a| a * a).sum::<f64>() / m as f64).sqrt();
            let max = x.iter().fold(0.0f64, |a, b| a.max(b.abs()));
            let tenth = m / 10;
            let first = x[..tenth].iter().sum::<f64>() / tenth as f64;
            let last = x[m - tenth..].iter().sum::<f64>() / tenth as f64;
            assert!(max < 6.0 * rms, "EM{n} {name}: max {max} vs rms {rms}");
            assert!(
                first.abs() < 0.1 * rms && last.abs() < 0.1 * rms,
                "EM{n} {name} drifts: {first}, {last} (rms {rms})"
            );
        }
        // Central differences match the next derivative, between and at samples.
        let mut g = Generator::new(n, 11, 1.0).unwrap();
        let dt = 1e-5;
        for i in 0..2000 {
            let t = 100.0 + i as f64 * 0.00731;
            let (m1, p1, c) = (
                g.sample(t - dt).unwrap(),
                g.sample(t + dt).unwrap(),
                g.sample(t).unwrap(),
            );
            let dq = (p1.q - m1.q) / (2.0 * dt);
            let dv = (p1.v - m1.v) / (2.0 * dt);
            assert!(
                (dq - c.v).abs() < 1e-6 * (1.0 + c.v.abs()),
                "EM{n} dq/dt {dq} vs v {}",
                c.v
            );
            assert!(
                (dv - c.a).abs() < 1e-4 * (1.0 + c.a.abs()),
                "EM{n} dv/dt {dv} vs a {}",
                c.a
            );
            // The jerk is the derivative within the sample interval (u' jumps at samples).
            let same = |a: f64, b: f64| (a * SAMPLE_RATE).floor() == (b * SAMPLE_RATE).floor();
            if same(t - dt, t + dt) {
                let da = (p1.a - m1.a) / (2.0 * dt);
                assert!(
                    (da - c.j).abs() < 1e-2 * (1.0 + c.j.abs()),
                    "EM{n} da/dt {da} vs j {}",
                    c.j
                );
            }
        }
    }
}

#[test]
fn same_seed_same_signal_and_any_step_sequence_gives_the_same_values() {
    let times = |h: f64, n: usize| (0..n).map(move |k| k as f64 * h);
    let values = |ts: &mut dyn Iterator<Item = f64>| {
        let mut g = Generator::new(5, 42, 1.3).unwrap();
        ts.map(|t| (t, g.sample(t).unwrap())).collect::<Vec<_>>()
    };
    let a = values(&mut times(1e-3, 20_001));
    let b = values(&mut times(1e-3, 20_001));
    assert_eq!(a, b, "same seed, same samples to the bit");
    let c = values(&mut times(3.7e-4, 54_055));
    // Irregular steps: 0.1 ms to 7 ms, a deterministic pattern.
    let mut t = 0.0;
    let mut irregular = vec![0.0];
    let mut i = 0u64;
    while t < 20.0 {
        t += 1e-4 * (1 + (i * 7919 % 70)) as f64;
        irregular.push(t);
        i += 1;
    }
    let d = values(&mut irregular.clone().into_iter());
    let close = |x: f64, y: f64| (x - y).abs() <= 1e-12 * x.abs().max(y.abs()).max(1e-300);
    // Shared instants: multiples of 37 ms are in both the 1 ms and the 0.37 ms grids.
    let mut shared = 0;
    for k in (0..20_000).step_by(37) {
        let (ta, sa) = a[k];
        let (tc, sc) = c[k / 37 * 100];
        assert!((ta - tc).abs() < 1e-12);
        assert!(
            close(sa.q, sc.q) && close(sa.v, sc.v) && close(sa.a, sc.a),
            "t = {ta}: {sa:?} vs {sc:?}"
        );
        shared += 1;
    }
    assert!(shared > 500);
    // Against the irregular grid, at the instants it shares with the 1 ms grid.
    let mut matched = 0;
    for (ti, si) in &d {
        let k = (ti * 1e3).round();
        if (ti * 1e3 - k).abs() < 1e-9 && (k as usize) < a.len() {
            let sa = a[k as usize].1;
            assert!(close(sa.a, si.a) && close(sa.q, si.q), "t = {ti}");
            matched += 1;
        }
    }
    assert!(matched > 100, "only {matched} shared instants");
    // Other seeds give other signals; gain scales all three.
    let mut g1 = Generator::new(5, 43, 1.3).unwrap();
    assert_ne!(g1.sample(1.0).unwrap(), a[1000].1);
    let mut g2 = Generator::new(5, 42, 2.6).unwrap();
    let s2 = g2.sample(1.0).unwrap();
    assert!((s2.a - 2.0 * a[1000].1.a).abs() < 1e-12 * s2.a.abs());
}
