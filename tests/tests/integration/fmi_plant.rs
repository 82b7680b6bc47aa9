//! FMI 2.0 conformance of the packaged SeatPlant FMU, through the Rust master: the call
//! sequence, instantiation checks, value checks, reset, instances side by side, FMU state.

use std::ffi::CString;
use std::ptr::{null, null_mut};

use fmi_master::{Error, Experiment, Instance, Recording, Value};
use integration_tests::{instance, open, SineFloor};

const FLOOR: SineFloor = SineFloor { amp: 0.01, f: 1.5 };
const ERROR: i32 = 3;

fn vr(inst: &Instance, name: &str) -> u32 {
    inst.description().variable(name).unwrap().value_reference
}

fn last_error(inst: &Instance) -> String {
    inst.messages()
        .last()
        .map(|m| m.message.clone())
        .unwrap_or_default()
}

fn expect_err<T: std::fmt::Debug>(r: Result<T, Error>, needles: &[&str]) -> String {
    let e = r
        .expect_err("the FMU accepted what it must refuse")
        .to_string();
    for n in needles {
        assert!(e.contains(n), "error message {e:?} does not mention {n:?}");
    }
    e
}

/// After an error that latched the Error state: reset, and back into step mode.
fn reinit(inst: &mut Instance, stop: Option<f64>) {
    expect_err(inst.do_step(0.0, 1e-3), &["state Error"]);
    inst.reset().unwrap();
    inst.setup_experiment(0.0, stop).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
}

#[test]
fn illegal_call_sequences_are_refused_without_crashing() {
    let fmu = open("SeatPlant");
    let mut inst = instance(&fmu, "sequence");
    let (api, c) = inst.raw();
    let a_1 = vr(&inst, "a_1");
    let q_s = vr(&inst, "q_s");
    let mut x = [0.0];
    // SAFETY: a live component; pointers valid (or deliberately null, which the FMU must check).
    unsafe {
        assert_eq!(
            (api.do_step)(c, 0.0, 1e-3, 1),
            ERROR,
            "doStep before initialization"
        );
        assert_eq!(
            (api.exit_initialization_mode)(c),
            ERROR,
            "exit before enter"
        );
        assert_eq!(
            (api.get_real)(c, &a_1, 1, x.as_mut_ptr()),
            ERROR,
            "get before initialization"
        );
        assert_eq!((api.terminate)(c), ERROR, "terminate before initialization");
        // Null pointers and a null component.
        assert_eq!((api.set_real)(c, &q_s, 1, null()), ERROR);
        assert_eq!((api.set_real)(c, null(), 1, x.as_ptr()), ERROR);
        assert_eq!((api.do_step)(null_mut(), 0.0, 1e-3, 1), ERROR);
        assert_eq!((api.get_fmu_state)(c, null_mut()), ERROR);
        (api.free_instance)(null_mut());
        // Functions the FMU does not support log and return fmi2Error.
        assert_eq!(
            (api.get_directional_derivative)(c, null(), 0, null(), 0, null(), null_mut()),
            ERROR
        );
        assert_eq!((api.cancel_step)(c), ERROR);
        assert_eq!(
            (api.get_real_output_derivatives)(c, null(), 0, null(), null_mut()),
            ERROR
        );
    }
    assert!(last_error(&inst).contains("fmi2GetRealOutputDerivatives is not supported"));
    let text: Vec<String> = inst.messages().iter().map(|m| m.message.clone()).collect();
    assert!(
        text[0].contains("fmi2DoStep") && text[0].contains("illegal call sequence"),
        "{text:?}"
    );
    assert!(text.iter().any(|m| m.contains("null pointer")), "{text:?}");
    // Calls in the wrong state changed nothing; the null pointers latched the Error state, in
    // which a new sequence is refused until a reset.
    expect_err(inst.setup_experiment(0.0, Some(1.0)), &["state Error"]);
    inst.reset().unwrap();
    inst.setup_experiment(0.0, Some(1.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    expect_err(
        inst.enter_initialization_mode(),
        &["fmi2EnterInitializationMode", "InitializationMode"],
    );
    inst.exit_initialization_mode().unwrap();
    // Outputs and fixed parameters cannot be set; doStep checks time and step size. Each of
    // these errors latches the Error state.
    expect_err(
        inst.set_by_name("a_1", &Value::Real(1.0)),
        &["a_1", "cannot be set"],
    );
    reinit(&mut inst, Some(1.0));
    expect_err(
        inst.set_by_name("bodyMass", &Value::Real(80.0)),
        &["bodyMass", "cannot be set"],
    );
    reinit(&mut inst, Some(1.0));
    expect_err(inst.do_step(0.5, 1e-3), &["currentCommunicationPoint 0.5"]);
    reinit(&mut inst, Some(1.0));
    expect_err(inst.do_step(0.0, -1e-3), &["communicationStepSize"]);
    reinit(&mut inst, Some(1.0));
    expect_err(inst.do_step(0.0, 2.0), &["stopTime"]);
    reinit(&mut inst, Some(1.0));
    // A master's rounded communication point is accepted.
    inst.do_step(0.0, 0.009999999999999998).unwrap();
    inst.do_step(0.01, 1e-3).unwrap();
    inst.terminate().unwrap();
    expect_err(inst.do_step(0.011, 1e-3), &["Terminated"]);
    assert!(
        inst.real_by_name("q_1").is_ok(),
        "values stay readable after terminate"
    );
}

#[test]
fn wrong_guid_or_model_exchange_gives_null() {
    let fmu = open("SeatPlant");
    let e = Instance::with_guid(
        &fmu,
        "wrong",
        "{00000000-0000-0000-0000-000000000000}",
        false,
    );
    let msg = expect_err(e.map(|_| ()), &["GUID", "does not match"]);
    assert!(msg.contains(&fmu.description.guid), "{msg}");
    // Model exchange is refused; so is a missing callback struct.
    let me = Instance::instantiate_as(&fmu, "me", &fmu.description.guid, 0, false);
    expect_err(me.map(|_| ()), &["Co-Simulation only"]);
    let name = CString::new("me").unwrap();
    let guid = CString::new(fmu.description.guid.clone()).unwrap();
    // SAFETY: valid strings; a null functions pointer must be refused, not dereferenced.
    let api = fmu.api().expect("an FMI 2.0 FMU");
    let c = unsafe { (api.instantiate)(name.as_ptr(), 1, guid.as_ptr(), null(), null(), 0, 0) };
    assert!(c.is_null());
    let inst = instance(&fmu, "ok");
    drop(inst);
}

#[test]
fn bad_parameters_and_nan_inputs_are_errors_that_name_the_variable() {
    let fmu = open("SeatPlant");
    let mut inst = instance(&fmu, "values");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    expect_err(
        inst.set_by_name("bodyMass", &Value::Real(-5.0)),
        &["bodyMass", "below its minimum"],
    );
    inst.reset().unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    expect_err(
        inst.set_by_name("m_1", &Value::Real(f64::NAN)),
        &["m_1", "not a finite number"],
    );
    // The error latches: nothing but reset, get, free and FMU state until then.
    expect_err(inst.enter_initialization_mode(), &["state Error"]);
    inst.reset().unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    expect_err(
        inst.set_by_name("suspension", &Value::Integer(7)),
        &["suspension", "above its maximum"],
    );
    inst.reset().unwrap();
    // A combination checked at initialization names the parameter too.
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_by_name("l_s0", &Value::Real(0.01)).unwrap();
    inst.set_by_name("r_0", &Value::Real(-0.1)).unwrap();
    expect_err(inst.exit_initialization_mode(), &["r_0", "l_s0"]);
    inst.reset().unwrap();
    // NaN and infinite inputs during the run.
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    inst.do_step(0.0, 1e-3).unwrap();
    let q_s = vr(&inst, "q_s");
    let v_s = vr(&inst, "v_s");
    expect_err(
        inst.set_real(&[q_s], &[f64::NAN]),
        &["q_s", "not a finite number"],
    );
    inst.reset().unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    expect_err(inst.set_real(&[v_s], &[f64::INFINITY]), &["v_s"]);
    inst.reset().unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    expect_err(
        inst.set_real_input_derivatives(&[q_s], &[1], &[f64::NAN]),
        &["q_s"],
    );
    // An input that drives the plant off its stroke fails the step with a reason, never NaN.
    inst.reset().unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    // (After a first step: at the first step the seat starts on the floor it is given.)
    inst.do_step(0.0, 1e-3).unwrap();
    // A floor beyond any cabin's motion is refused by name; one within it that drives the
    // seat off its stroke fails the step.
    expect_err(
        inst.set_real(&[q_s], &[5.0]),
        &["q_s", "above its maximum 1"],
    );
    reinit(&mut inst, None);
    inst.do_step(0.0, 1e-3).unwrap();
    inst.set_real(&[q_s], &[0.9]).unwrap();
    expect_err(
        inst.do_step(1e-3, 1e-3),
        &["air spring", "r = ", "floor input q_s = 0.9"],
    );
    assert!(inst.real_by_name("a_1").unwrap().is_finite());
    expect_err(inst.do_step(1e-3, 1e-3), &["state Error"]);
}

fn sine_run(inst: &mut Instance, stop: f64) -> Recording {
    Experiment::new(stop, 1e-3)
        .inputs(&["q_s", "v_s"])
        .outputs(&["a_1", "r", "p_as", "a_5"])
        .run(inst, FLOOR.input())
        .unwrap()
}

#[test]
fn reset_restores_start_values_and_time() {
    let fmu = open("SeatPlant");
    let mut inst = instance(&fmu, "reset");
    let first = sine_run(&mut inst, 1.0);
    inst.reset().unwrap();
    let second = sine_run(&mut inst, 1.0);
    assert_eq!(first, second);
    // Parameters go back to their start values too.
    inst.reset().unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_by_name("bodyMass", &Value::Real(98.0)).unwrap();
    assert_ne!(
        inst.real_by_name("p_as0").unwrap(),
        first.column("p_as").unwrap()[0]
    );
    inst.reset().unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    assert_eq!(inst.real_by_name("bodyMass").unwrap(), 75.0);
    assert_eq!(
        inst.real_by_name("p_as0").unwrap(),
        first.column("p_as").unwrap()[0]
    );
}

#[test]
fn two_instances_stepping_side_by_side_match_one_at_a_time() {
    let fmu = open("SeatPlant");
    let alone = |mass: f64| {
        let mut inst = instance(&fmu, "alone");
        Experiment::new(2.0, 1e-3)
            .real("bodyMass", mass)
            .inputs(&["q_s", "v_s"])
            .outputs(&["a_1", "r"])
            .run(&mut inst, FLOOR.input())
            .unwrap()
    };
    let (ref55, ref98) = (alone(55.0), alone(98.0));
    let mut a = instance(&fmu, "a");
    let mut b = instance(&fmu, "b");
    let ins = [vr(&a, "q_s"), vr(&a, "v_s")];
    let outs = [vr(&a, "a_1"), vr(&a, "r")];
    for (inst, mass) in [(&mut a, 55.0), (&mut b, 98.0)] {
        inst.setup_experiment(0.0, Some(2.0)).unwrap();
        inst.enter_initialization_mode().unwrap();
        inst.set_by_name("bodyMass", &Value::Real(mass)).unwrap();
        inst.set_real(&ins, &[FLOOR.q(0.0), FLOOR.v(0.0)]).unwrap();
        inst.exit_initialization_mode().unwrap();
    }
    let mut y = [0.0; 2];
    for k in 0..2000 {
        let t = k as f64 * 1e-3;
        for (inst, reference) in [(&mut a, &ref55), (&mut b, &ref98)] {
            inst.set_real(&ins, &[FLOOR.q(t), FLOOR.v(t)]).unwrap();
            inst.do_step(t, (k + 1) as f64 * 1e-3 - t).unwrap();
            inst.get_real(&outs, &mut y).unwrap();
            assert_eq!(y[0], reference.column("a_1").unwrap()[k + 1]);
            assert_eq!(y[1], reference.column("r").unwrap()[k + 1]);
        }
    }
    assert_ne!(ref55.column("a_1"), ref98.column("a_1"));
}

/// Steps on from the current state for `n` steps of 1 ms starting at `t0`, recording a_1.
fn continue_run(inst: &mut Instance, t0_step: usize, n: usize) -> Vec<f64> {
    let ins = [vr(inst, "q_s"), vr(inst, "v_s")];
    let outs = [vr(inst, "a_1"), vr(inst, "r"), vr(inst, "p_as")];
    let mut y = [0.0; 3];
    let mut rec = Vec::new();
    for k in t0_step..t0_step + n {
        let t = k as f64 * 1e-3;
        inst.set_real(&ins, &[FLOOR.q(t), FLOOR.v(t)]).unwrap();
        inst.do_step(t, (k + 1) as f64 * 1e-3 - t).unwrap();
        inst.get_real(&outs, &mut y).unwrap();
        rec.extend_from_slice(&y);
    }
    rec
}

#[test]
fn fmu_state_round_trip_continues_bit_identically() {
    let fmu = open("SeatPlant");
    let mut inst = instance(&fmu, "state");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_by_name("bodyMass", &Value::Real(98.0)).unwrap();
    inst.exit_initialization_mode().unwrap();
    continue_run(&mut inst, 0, 700);
    let state = inst.get_state().unwrap();
    let reference = continue_run(&mut inst, 700, 500);
    // In memory.
    inst.set_state(&state).unwrap();
    assert_eq!(continue_run(&mut inst, 700, 500), reference);
    // Serialized, restored into a fresh instance with default parameters.
    let bytes = inst.serialize_state(&state).unwrap();
    inst.free_state(state).unwrap();
    let mut fresh = instance(&fmu, "fresh");
    let restored = fresh.deserialize_state(&bytes).unwrap();
    fresh.set_state(&restored).unwrap();
    assert_eq!(fresh.real_by_name("bodyMass").unwrap(), 98.0);
    assert_eq!(continue_run(&mut fresh, 700, 500), reference);
    // Reusing a state handle overwrites it in place.
    let mut reused = restored;
    fresh.update_state(&mut reused).unwrap();
    let again = continue_run(&mut fresh, 1200, 10);
    fresh.set_state(&reused).unwrap();
    assert_eq!(continue_run(&mut fresh, 1200, 10), again);
    fresh.free_state(reused).unwrap();
    // Corrupt or foreign bytes are refused.
    let mut bad = bytes.clone();
    bad[0] ^= 0xff;
    expect_err(
        fresh.deserialize_state(&bad),
        &["fmi2DeSerializeFMUstate", "header"],
    );
    expect_err(
        fresh.deserialize_state(&bytes[..bytes.len() / 2]),
        &["truncated"],
    );
}

#[test]
fn logging_categories_and_percent_signs() {
    let fmu = open("SeatPlant");
    let mut inst = instance(&fmu, "log");
    expect_err(
        inst.set_debug_logging(true, &["100% noise"]),
        &["100% noise", "logStatusError"],
    );
    let raw = inst.messages().last().unwrap().message.clone();
    assert!(
        raw.contains("\"100% noise\"") && !raw.contains("%%"),
        "{raw}"
    );
    // (An unknown category is an error like any other: reset to go on.)
    inst.reset().unwrap();
    inst.set_debug_logging(true, &["logCalls"]).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    let calls: Vec<_> = inst
        .messages()
        .into_iter()
        .filter(|m| m.category == "logCalls")
        .collect();
    assert!(
        calls
            .iter()
            .any(|m| m.message == "fmi2SetupExperiment" && m.status == 0),
        "{calls:?}"
    );
    inst.set_debug_logging(false, &[]).unwrap();
    let n = inst.messages().len();
    inst.enter_initialization_mode().unwrap();
    assert_eq!(inst.messages().len(), n, "logging off logs no calls");
}

#[test]
fn string_and_boolean_access_is_checked_against_types() {
    let fmu = open("SeatPlant");
    let mut inst = instance(&fmu, "types");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    let body = vr(&inst, "bodyMass");
    let susp = vr(&inst, "suspension");
    expect_err(
        inst.get_integer(&[body], &mut [0]),
        &["bodyMass", "Real, not Integer"],
    );
    // Each error latches the Error state, in which get calls stay allowed.
    expect_err(
        inst.get_boolean(&[susp], &mut [false]),
        &["suspension", "not Boolean"],
    );
    expect_err(inst.get_string(&[body]), &["not String"]);
    inst.reset().unwrap();
    expect_err(
        inst.set_string(&[9999], &["x"]),
        &["unknown value reference 9999"],
    );
    let mut s = [0];
    inst.get_integer(&[susp], &mut s).unwrap();
    assert_eq!(s[0], 1);
}
