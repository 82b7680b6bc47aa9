//! What a hostile master finds (issue 10), on the packaged FMUs: bounded work per call,
//! corrupted FMU states refused, values beyond physics refused or failing by name; the last two
//! through FMI 2.0 and through FMI 3.0.

use std::time::{Duration, Instant};

use std::sync::Arc;

use fmi_master::{Fmu, Instance, Value};
use integration_tests::{instance, open, open3};

/// How a test opens an FMU by model identifier: its FMI 2.0 or its FMI 3.0 archive.
type Open = fn(&str) -> Arc<Fmu>;

fn started(id: &str, parameters: &[(&str, Value)]) -> Instance {
    started_from(&open(id), parameters)
}

fn started_from(fmu: &std::sync::Arc<fmi_master::Fmu>, parameters: &[(&str, Value)]) -> Instance {
    let id = fmu.description.model_identifier.clone();
    let mut inst = instance(fmu, "hostile");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    for (name, value) in parameters {
        inst.set_by_name(name, value).unwrap();
    }
    inst.exit_initialization_mode()
        .unwrap_or_else(|e| panic!("{id}: {e}"));
    inst
}

fn expect_err<T: std::fmt::Debug>(r: Result<T, fmi_master::Error>, needles: &[&str]) {
    let e = r.expect_err("accepted what it must refuse").to_string();
    for n in needles {
        assert!(e.contains(n), "{e:?} does not mention {n:?}");
    }
}

/// The bound on one call on a loaded machine, as in `tests/tests/integration/fuzz.rs` (README).
const CALL: Duration = fmi_master::fuzz::SLOW;

/// The fastest of three runs of `call`, which times one FMI call and checks its result: its
/// work, without a loaded machine's scheduling. Every run is under [`CALL`].
fn fastest_of_3(what: &str, mut call: impl FnMut() -> Duration) -> Duration {
    let fastest = (0..3)
        .map(|_| {
            let took = call();
            assert!(took < CALL, "{what} took {took:?}");
            took
        })
        .min()
        .unwrap();
    println!("{what}: {fastest:?}");
    fastest
}

fn timed<T>(f: impl FnOnce() -> T) -> (T, Duration) {
    let start = Instant::now();
    let r = f();
    (r, start.elapsed())
}

#[test]
fn every_call_finishes_in_bounded_work() {
    // Steps that would take without bound fail at once, with the reason.
    let mut refusals = vec![fastest_of_3("SeatPlant refusing a 1000 s step", || {
        let mut plant = started("SeatPlant", &[]);
        let (r, took) = timed(|| plant.do_step(0.0, 1e3));
        expect_err(r, &["internal steps", "communicationStepSize"]);
        took
    })];
    refusals.push(fastest_of_3("SeatExcitation refusing a 1e5 s step", || {
        let mut floor = started("SeatExcitation", &[]);
        let (r, took) = timed(|| floor.do_step(0.0, 1e5));
        expect_err(r, &["communicationStepSize", "at most"]);
        took
    }));
    // A start time the generator cannot reach in bounded work is refused at setup, as is one
    // before the signal starts.
    let fmu = open("SeatExcitation");
    for start in [1e300, 1e6, -1.0] {
        refusals.push(fastest_of_3(
            &format!("SeatExcitation refusing startTime {start:e}"),
            || {
                let mut inst = instance(&fmu, "start");
                let (r, took) = timed(|| inst.setup_experiment(start, None));
                expect_err(r, &["startTime"]);
                took
            },
        ));
    }
    // Measured: 1-16 us each (1 ms allowed: a scheduler tick).
    for took in refusals {
        assert!(took < Duration::from_millis(1), "a refusal took {took:?}");
    }
    // The longest call served: SeatExcitation's longest step, 1000 s of floor signal.
    // Measured: 17-32 ms (100 ms allowed).
    let longest = fastest_of_3("SeatExcitation serving a 1000 s step", || {
        let mut floor = started("SeatExcitation", &[]);
        let (r, took) = timed(|| floor.do_step(0.0, 1e3));
        r.unwrap();
        took
    });
    assert!(longest < Duration::from_millis(100), "{longest:?}");
}

#[test]
fn corrupted_states_of_every_fmu_are_refused() {
    corrupted_states_are_refused(open);
}

#[test]
fn corrupted_states_of_every_fmi3_fmu_are_refused() {
    corrupted_states_are_refused(open3);
}

fn corrupted_states_are_refused(open: Open) {
    for id in integration_tests::models() {
        let fmu = open(id);
        // The active controller alone has no plant pressure to take p_as0 from.
        let p: &[(&str, Value)] = if id == "ActiveController" {
            &[("p_as0", Value::Real(3e5))]
        } else {
            &[]
        };
        let mut inst = started_from(&fmu, p);
        for k in 0..5 {
            inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        }
        let state = inst.get_state().unwrap();
        let bytes = inst.serialize_state(&state).unwrap();
        let mut fresh = started_from(&fmu, p);
        assert!(
            fresh.deserialize_state(&bytes).is_ok(),
            "{id}: the intact state"
        );
        // Changed bytes anywhere (a deterministic spread over the whole state).
        let mut accepted = 0;
        for n in 0..400usize {
            let mut b = bytes.clone();
            let i = (n * 7919) % b.len();
            b[i] ^= 1 << (n % 8);
            if n % 3 == 0 {
                let j = (n * 104_729 + 13) % b.len();
                b[j] = b[j].wrapping_add(1);
            }
            let mut other = started_from(&fmu, p);
            accepted += other.deserialize_state(&b).is_ok() as usize;
        }
        assert_eq!(accepted, 0, "{id}: corrupted states accepted");
        let mut longer = bytes.clone();
        longer.extend_from_slice(b"trailing");
        expect_err(
            started_from(&fmu, p).deserialize_state(&longer),
            &["trailing"],
        );
    }
}

#[test]
fn values_beyond_physics_are_refused_or_fail_by_name() {
    beyond_physics(open);
}

#[test]
fn values_beyond_physics_through_fmi3_are_refused_or_fail_by_name() {
    beyond_physics(open3);
}

fn beyond_physics(open: Open) {
    let started = |id: &str, p: &[(&str, Value)]| started_from(&open(id), p);
    // Inputs and parameters beyond any seat or cabin are refused where they are set.
    let fmu = open("SeatPlant");
    let mut inst = instance(&fmu, "ranges");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    expect_err(
        inst.set_by_name("q_s", &Value::Real(1e300)),
        &["q_s", "maximum"],
    );
    let fmu = open("SeatPlant");
    let mut inst = instance(&fmu, "ranges");
    inst.setup_experiment(0.0, None).unwrap();
    expect_err(
        inst.set_by_name("c_d", &Value::Real(1e9)),
        &["c_d", "maximum"],
    );
    let mut inst = started("SeatPlant", &[]);
    expect_err(
        inst.set_by_name("v_s", &Value::Real(100.0)),
        &["v_s", "maximum"],
    );
    let fmu = open("SeatExcitation");
    let mut inst = instance(&fmu, "gain");
    inst.setup_experiment(0.0, None).unwrap();
    expect_err(
        inst.set_by_name("gain", &Value::Real(1.7e308)),
        &["gain", "maximum"],
    );
    // Parameters within their ranges but too stiff for the internal step: the step fails
    // naming the output that left its physical range and the likely cause, never NaN with OK.
    let mut inst = started(
        "SeatPlant",
        &[
            ("c_12", Value::Real(1e8)),
            ("internalStep", Value::Real(0.01)),
            ("r_0", Value::Real(0.02)),
        ],
    );
    let mut failed = None;
    for k in 0..1000 {
        if let Err(e) = inst.do_step(k as f64 * 1e-2, 1e-2) {
            failed = Some(e.to_string());
            break;
        }
        let a = inst.real_by_name("a_1").unwrap();
        assert!(
            a.is_finite() && a.abs() <= 1000.0,
            "a_1 = {a} returned with OK"
        );
    }
    let e = failed.expect("an unstable internal step must fail");
    assert!(
        (e.contains("outside its physical range") && e.contains("internalStep"))
            || e.contains("non-finite"),
        "{e}"
    );
}

#[test]
fn a_floor_velocity_without_its_displacement_is_named_in_a_warning() {
    // A master that connects v_s but not q_s: the step still runs (fmi2Warning), once.
    let mut inst = started("SeatPlant", &[]);
    let v_s = inst.description().variable("v_s").unwrap().value_reference;
    for k in 0..2000 {
        inst.set_real(&[v_s], &[0.01]).unwrap();
        inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    let warnings = integration_tests::warnings(&inst);
    assert_eq!(warnings.len(), 1, "{warnings:?}");
    assert!(
        warnings[0].contains("q_s is probably not connected"),
        "{warnings:?}"
    );
    // Consistent inputs give no warning.
    let mut inst = started("SeatPlant", &[]);
    let q_s = inst.description().variable("q_s").unwrap().value_reference;
    for k in 0..2000 {
        let t = k as f64 * 1e-3;
        inst.set_real(&[q_s, v_s], &[0.01 * t, 0.01]).unwrap();
        inst.do_step(t, 1e-3).unwrap();
    }
    assert!(integration_tests::warnings(&inst).is_empty());
}
