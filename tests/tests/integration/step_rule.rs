//! SeatPlant's automatic internal step (`internalStep = 0`, the default) against a very fine
//! fixed step on every seat kind and on a stiff parameter set, in the closed loop of the SSP
//! systems; and parameter sets beyond what the rule can handle, which must fail naming the
//! parameters, never return NaN.

use fmi_master::{Instance, Value};
use integration_tests::{instance, open, open_ssp, settled_record_criteria};

/// The issue's accuracy target against internalStep = 1e-5 s.
const TFE_TOLERANCE: f64 = 1e-3;
const STROKE_TOLERANCE: f64 = 0.2e-3;

/// TFE_z, s_tz [m] and the most substeps any step took, EM5 at 55 kg.
fn run(kind: &str, seat: &[(&str, f64)], stop: f64) -> (f64, f64, f64) {
    let mut ssp = open_ssp(kind);
    ssp.system
        .parameter("seat", "bodyMass", Value::Real(55.0))
        .unwrap();
    for (name, value) in seat {
        ssp.system
            .parameter("seat", name, Value::Real(*value))
            .unwrap();
    }
    let rec = ssp
        .system
        .run(
            0.0,
            stop,
            1e-3,
            &["floor.a_s", "seat.a_1", "seat.r", "seat.substeps"],
        )
        .unwrap_or_else(|e| panic!("{kind} {seat:?}: {e}"));
    let most = rec
        .column("seat.substeps")
        .unwrap()
        .iter()
        .cloned()
        .fold(0.0, f64::max);
    let (tfe, s_tz) = settled_record_criteria(&rec);
    (tfe, s_tz, most)
}

fn assert_close(what: &str, auto: (f64, f64, f64), fine: (f64, f64, f64)) {
    let dt = auto.0 / fine.0 - 1.0;
    let ds = auto.1 - fine.1;
    println!(
        "{what}: TFE_z {:.5} vs {:.5} ({:+.4} %), s_tz {:.2} vs {:.2} mm, at most {} substeps",
        auto.0,
        fine.0,
        100.0 * dt,
        1e3 * auto.1,
        1e3 * fine.1,
        auto.2
    );
    assert!(
        dt.abs() <= TFE_TOLERANCE && ds.abs() <= STROKE_TOLERANCE,
        "{what}: automatic {auto:?} vs internalStep 1e-5 {fine:?}"
    );
}

#[test]
fn the_automatic_step_matches_a_very_fine_fixed_step_on_every_seat_kind() {
    for kind in ["passive", "semi-active", "active"] {
        let auto = run(kind, &[], 40.0);
        let fine = run(kind, &[("internalStep", 1e-5)], 40.0);
        assert_eq!(fine.2, 100.0, "{kind}: 1e-5 s substeps of 1 ms steps");
        assert_close(kind, auto, fine);
    }
}

/// Higher friction with a sharper regularization, harder and closer end-stops: the rule asks
/// for several substeps, and the error control for more around the stick-slip transitions.
const STIFF: [(&str, f64); 5] = [
    ("F_c", 150.0),
    ("v_eps", 5e-4),
    ("k_es", 1e6),
    ("d_es", 3000.0),
    ("r_free", 0.018),
];

#[test]
fn the_automatic_step_matches_a_very_fine_fixed_step_on_a_stiff_set() {
    for kind in ["passive", "semi-active"] {
        let auto = run(kind, &STIFF, 40.0);
        let mut fine_set = STIFF.to_vec();
        fine_set.push(("internalStep", 1e-5));
        let fine = run(kind, &fine_set, 40.0);
        assert!(
            auto.2 >= 2.0,
            "{kind}: the stiff set needs substeps ({auto:?})"
        );
        assert_close(&format!("{kind}, stiff set"), auto, fine);
    }
}

fn started(parameters: &[(&str, f64)]) -> (Instance, Result<(), String>) {
    let fmu = open("SeatPlant");
    let mut inst = instance(&fmu, "stiff");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    // The specification's seat, then the test's own values.
    for (name, value) in integration_tests::specification_seat()
        .iter()
        .chain(parameters)
    {
        inst.set_by_name(name, &Value::Real(*value)).unwrap();
    }
    let r = inst.exit_initialization_mode().map_err(|e| e.to_string());
    (inst, r)
}

#[test]
fn the_stability_limit_is_reported_and_follows_the_friction_slope() {
    let (mut inst, r) = started(&[]);
    r.unwrap();
    let h = inst.real_by_name("stableStep").unwrap();
    // RK4 on the friction mode F_c / (v_eps m) = 400 1/s with the seat's other damping.
    assert!(h > 4e-3 && h < 7e-3, "default stable step {h}");
    let (mut stiff, r) = started(&[("F_c", 400.0), ("v_eps", 5e-4)]);
    r.unwrap();
    let hs = stiff.real_by_name("stableStep").unwrap();
    // A friction slope 80 times steeper: the limit shrinks about as much.
    assert!(hs < h / 50.0 && hs > h / 120.0, "{hs} vs {h}");
    stiff.do_step(0.0, 1e-3).unwrap();
    let n = stiff.real_by_name("substeps").unwrap();
    assert!(n >= (1e-3 / (0.9 * hs)).ceil(), "{n} substeps for {hs} s");
}

#[test]
fn parameters_beyond_the_rule_fail_naming_them_never_nan() {
    // A friction slope no integrator can follow at this cost: refused at initialization.
    let (_, r) = started(&[("F_c", 1e5), ("v_eps", 1e-6), ("m_1", 0.1)]);
    let e = r.expect_err("an impossible set must fail");
    assert!(
        e.contains("F_c") && e.contains("v_eps") && e.contains("too stiff"),
        "{e}"
    );
    // Stiff enough that a long communication step would need more substeps than one call may
    // take: that step fails naming the cause, and no output is handed out afterwards.
    let (mut inst, r) = started(&[("F_c", 200.0), ("v_eps", 1e-6)]);
    r.unwrap();
    let e = inst
        .do_step(0.0, 0.01)
        .expect_err("the step exceeds the substep limit")
        .to_string();
    assert!(
        e.contains("F_c") && e.contains("v_eps") && e.contains("communication steps"),
        "{e}"
    );
    match inst.real_by_name("a_1") {
        Ok(a) => assert!(a.is_finite(), "a_1 = {a}"),
        Err(e) => assert!(e.to_string().contains("a_1"), "{e}"),
    }
    // An explicit internalStep beyond the stability limit is honoured, with a warning; the
    // friction's saturation keeps the result bounded (wrong, but never NaN with fmi2OK), or the
    // step fails.
    let (mut inst, r) = started(&[
        ("F_c", 200.0),
        ("v_eps", 1e-4),
        ("internalStep", 1e-3),
        ("r_0", 0.02),
    ]);
    r.unwrap();
    for k in 0..2000 {
        match inst.do_step(k as f64 * 1e-3, 1e-3) {
            Ok(()) => {
                let v = inst.real_by_name("v_1").unwrap();
                assert!(v.is_finite() && v.abs() <= 100.0, "v_1 = {v} with OK");
            }
            Err(e) => {
                let e = e.to_string();
                assert!(
                    e.contains("internalStep") || e.contains("outside its physical range"),
                    "{e}"
                );
                break;
            }
        }
    }
    let warned = integration_tests::warnings(&inst);
    assert!(
        warned.iter().any(|w| w.contains("stability limit")),
        "{warned:?}"
    );
}
