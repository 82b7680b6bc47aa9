//! The FMI 3.0 layer driven through the functions `export_fmi3!` exports, as a host calls them:
//! instantiation and its refusals, every type, the independent variable, the state machine,
//! every unsupported function, the FMU state (shared with FMI 2.0), panics and the logger.

mod common;

use std::ffi::{CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use fmu_src::ffi::fmi3::*;

use common::lag::{vars as v, Lag};

fmu_src::export_fmi!(Lag);
use fmi3_exports::*;

static LOG: Mutex<Vec<(usize, i32, String, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn log_message(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    // SAFETY: the layer passes NUL-terminated strings.
    let (cat, text) = unsafe {
        (
            CStr::from_ptr(category).to_string_lossy().into_owned(),
            CStr::from_ptr(message).to_string_lossy().into_owned(),
        )
    };
    LOG.lock().unwrap().push((env as usize, status, cat, text));
}

fn messages(env: usize) -> Vec<(i32, String, String)> {
    LOG.lock()
        .unwrap()
        .iter()
        .filter(|m| m.0 == env)
        .map(|m| (m.1, m.2.clone(), m.3.clone()))
        .collect()
}

fn last(env: usize) -> String {
    messages(env)
        .last()
        .map(|m| m.2.clone())
        .unwrap_or_default()
}

/// `fmi3InstantiateCoSimulation` with these arguments (the token this binary's unless given).
fn instantiate(
    env: usize,
    token: Option<&str>,
    event_mode: bool,
    required: &[u32],
) -> fmi3Instance {
    let name = CString::new("lag").unwrap();
    let token = CString::new(token.map_or_else(fmu_src::guid::<Lag>, str::to_owned)).unwrap();
    // SAFETY: valid strings and arrays; the callback lives for the process.
    unsafe {
        fmi3InstantiateCoSimulation(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            fmi3False,
            fmi3False,
            event_mode as fmi3Boolean,
            fmi3False,
            required.as_ptr(),
            required.len(),
            env as fmi3InstanceEnvironment,
            Some(log_message),
            None,
        )
    }
}

struct Inst {
    c: fmi3Instance,
    env: usize,
}

impl Inst {
    fn new(env: usize) -> Inst {
        let c = instantiate(env, None, false, &[]);
        assert!(!c.is_null(), "{}", last(env));
        Inst { c, env }
    }
    fn init(&self, stop: Option<f64>) {
        // SAFETY: a live instance.
        unsafe {
            assert_eq!(
                fmi3EnterInitializationMode(
                    self.c,
                    fmi3False,
                    0.0,
                    0.0,
                    stop.is_some() as fmi3Boolean,
                    stop.unwrap_or(0.0)
                ),
                fmi3OK
            );
            assert_eq!(fmi3ExitInitializationMode(self.c), fmi3OK);
        }
    }
    /// Back to a fresh instance (out of the error state), initialized.
    fn restart(&self) {
        // SAFETY: a live instance.
        assert_eq!(unsafe { fmi3Reset(self.c) }, fmi3OK);
        self.init(None);
    }
    fn set(&self, vr: u32, x: f64) -> fmi3Status {
        // SAFETY: one value.
        unsafe { fmi3SetFloat64(self.c, &vr, 1, &x, 1) }
    }
    fn get(&self, vr: u32) -> f64 {
        let mut x = f64::NAN;
        // SAFETY: one value.
        assert_eq!(
            unsafe { fmi3GetFloat64(self.c, &vr, 1, &mut x, 1) },
            fmi3OK,
            "{}",
            last(self.env)
        );
        x
    }
    /// A step: its status and (eventHandlingNeeded, terminateSimulation, earlyReturn,
    /// lastSuccessfulTime).
    fn step(&self, t: f64, h: f64) -> (fmi3Status, (u8, u8, u8, f64)) {
        let (mut e, mut term, mut early, mut last) = (9u8, 9u8, 9u8, f64::NAN);
        // SAFETY: a live instance, writable flags.
        let s = unsafe {
            fmi3DoStep(
                self.c, t, h, fmi3True, &mut e, &mut term, &mut early, &mut last,
            )
        };
        (s, (e, term, early, last))
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        // SAFETY: freed once.
        unsafe { fmi3FreeInstance(self.c) }
    }
}

#[test]
fn the_version_and_the_description_are_fmi_3() {
    // SAFETY: a static string.
    assert_eq!(unsafe { CStr::from_ptr(fmi3GetVersion()) }, c"3.0");
    // SAFETY: the packaging export returns a static string.
    let xml = unsafe { CStr::from_ptr(fmuSrcModelDescription3()) }
        .to_str()
        .unwrap()
        .to_owned();
    assert!(xml.contains("fmiVersion=\"3.0\""), "{xml}");
    assert!(xml.contains(&format!(
        "instantiationToken=\"{}\"",
        fmu_src::guid::<Lag>()
    )));
    // Every variable under its FMI 3.0 type, time the independent one after them.
    for (element, name) in [
        ("Float64", "u"),
        ("Float64", "T"),
        ("String", "label"),
        ("Boolean", "enabled"),
        ("Int32", "count"),
    ] {
        assert!(
            xml.contains(&format!("<{element} name=\"{name}\"")),
            "{element} {name}"
        );
    }
    assert!(xml.contains(
        "<Float64 name=\"time\" valueReference=\"8\" description=\"Simulation time [s]\" \
         causality=\"independent\" variability=\"continuous\"/>"
    ));
    assert!(xml.contains("<Start value=\"lag\"/>"));
    // Dependencies by value reference: y depends on no input, initially on y0 (vr 3).
    assert!(xml.contains("<Output valueReference=\"1\" dependencies=\"\"/>"));
    assert!(xml.contains("<InitialUnknown valueReference=\"1\" dependencies=\"3\"/>"));
    // SAFETY: as above.
    let html = unsafe { CStr::from_ptr(fmuSrcDocumentation3()) }.to_string_lossy();
    assert!(html.contains("FMI 3.0 Co-Simulation") && html.contains("<td>Float64</td>"));
}

#[test]
fn instantiation_refuses_what_this_fmu_cannot_serve_naming_it() {
    assert!(instantiate(1, Some("{not-this}"), false, &[]).is_null());
    assert!(last(1).contains("instantiationToken") && last(1).contains("another build"));
    assert!(instantiate(1, None, true, &[]).is_null());
    assert!(last(1).contains("hasEventMode"), "{}", last(1));
    assert!(instantiate(1, None, false, &[1]).is_null());
    assert!(
        last(1).contains("providesIntermediateUpdate"),
        "{}",
        last(1)
    );
    let name = CString::new("lag").unwrap();
    let token = CString::new(fmu_src::guid::<Lag>()).unwrap();
    // SAFETY: valid strings; the callback lives for the process.
    unsafe {
        let me = fmi3InstantiateModelExchange(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            fmi3False,
            fmi3False,
            1 as fmi3InstanceEnvironment,
            Some(log_message),
        );
        assert!(me.is_null());
        assert!(last(1).contains("Co-Simulation FMU only"), "{}", last(1));
        let se = fmi3InstantiateScheduledExecution(
            name.as_ptr(),
            token.as_ptr(),
            null(),
            fmi3False,
            fmi3False,
            1 as fmi3InstanceEnvironment,
            Some(log_message),
            None,
            None,
            None,
        );
        assert!(se.is_null());
        let empty = CString::new("").unwrap();
        let c = fmi3InstantiateCoSimulation(
            empty.as_ptr(),
            token.as_ptr(),
            null(),
            0,
            0,
            0,
            0,
            null(),
            0,
            1 as fmi3InstanceEnvironment,
            Some(log_message),
            None,
        );
        assert!(c.is_null() && last(1).contains("instanceName"));
    }
    // Errors reach the log as fmi3Error in the error category, unescaped.
    let (status, cat, _) = messages(1).pop().unwrap();
    assert_eq!((status, cat.as_str()), (fmi3Error, "logStatusError"));
}

#[test]
fn every_type_round_trips_and_a_step_reports_no_event_nor_early_return() {
    let inst = Inst::new(2);
    // SAFETY: valid arrays of the stated lengths throughout.
    unsafe {
        let (count, enabled, label) = (v::count.0, v::enabled.0, v::label.0);
        assert_eq!(fmi3SetInt32(inst.c, &count, 1, &7, 1), fmi3OK);
        assert_eq!(fmi3SetBoolean(inst.c, &enabled, 1, &fmi3False, 1), fmi3OK);
        let text = CString::new("100% lag").unwrap();
        assert_eq!(fmi3SetString(inst.c, &label, 1, &text.as_ptr(), 1), fmi3OK);
        assert_eq!(inst.set(v::y0.0, 0.5), fmi3OK);
        inst.init(Some(1.0));
        let (mut k, mut b, mut s) = (0i32, 9u8, null());
        assert_eq!(fmi3GetInt32(inst.c, &count, 1, &mut k, 1), fmi3OK);
        assert_eq!(fmi3GetBoolean(inst.c, &enabled, 1, &mut b, 1), fmi3OK);
        assert_eq!(fmi3GetString(inst.c, &label, 1, &mut s, 1), fmi3OK);
        assert_eq!((k, b), (7, fmi3False));
        assert_eq!(CStr::from_ptr(s), c"100% lag");
        // A fixed parameter is not set while stepping.
        assert_eq!(fmi3SetBoolean(inst.c, &enabled, 1, &fmi3True, 1), fmi3Error);
        assert!(
            last(2).contains("enabled (parameter fixed) cannot be set in state StepComplete"),
            "{}",
            last(2)
        );
        // A Boolean byte other than 0 and 1 is true, not undefined behaviour.
        let other = Inst::new(2);
        assert_eq!(fmi3SetBoolean(other.c, &enabled, 1, &7, 1), fmi3OK);
        other.init(None);
        assert_eq!(fmi3GetBoolean(other.c, &enabled, 1, &mut b, 1), fmi3OK);
        assert_eq!(b, fmi3True);
    }
}

#[test]
fn steps_the_clock_and_time_is_the_independent_variable() {
    let inst = Inst::new(3);
    inst.init(Some(1.0));
    let time = 8;
    assert_eq!(inst.get(time), 0.0);
    assert_eq!(inst.set(v::u.0, 1.0), fmi3OK);
    let (status, flags) = inst.step(0.0, 0.1);
    assert_eq!((status, flags), (fmi3OK, (0, 0, 0, 0.1)));
    assert!((inst.get(v::y.0) - (1.0 - (-1.0f64).exp())).abs() < 1e-15);
    // time among other values, in any order.
    let vrs = [v::y.0, time, v::u.0];
    let mut out = [0.0; 3];
    // SAFETY: three values each.
    assert_eq!(
        unsafe { fmi3GetFloat64(inst.c, vrs.as_ptr(), 3, out.as_mut_ptr(), 3) },
        fmi3OK
    );
    assert_eq!(out, [inst.get(v::y.0), 0.1, 1.0]);
    assert_eq!(inst.set(time, 5.0), fmi3Error);
    assert!(last(3).contains("time (value reference 8) is the independent variable"));
}

#[test]
fn a_step_that_fails_says_why_and_keeps_the_last_successful_time() {
    let inst = Inst::new(4);
    inst.init(Some(0.3));
    assert_eq!(inst.step(0.0, 0.1).0, fmi3OK);
    // Past the stop time: fails, the clock stays.
    let (status, flags) = inst.step(0.1, 0.5);
    assert_eq!(status, fmi3Error);
    assert_eq!(flags, (0, 0, 0, 0.1));
    assert!(last(4).contains("fmi3DoStep: a step to 0.6 would pass the stopTime 0.3 set in fmi3EnterInitializationMode"), "{}", last(4));
    // Now in the error state: only gets, FMU state, reset and free.
    assert_eq!(inst.step(0.1, 0.1).0, fmi3Error);
    assert!(
        last(4).contains("may not be called in state Error"),
        "{}",
        last(4)
    );
    inst.restart();
    assert_eq!(inst.step(0.0, 0.1).0, fmi3OK);
}

#[test]
fn calls_out_of_sequence_are_refused_and_change_nothing() {
    let inst = Inst::new(5);
    // Before initialization: no step, no get.
    assert_eq!(inst.step(0.0, 0.1).0, fmi3Error);
    assert!(last(5).contains("fmi3DoStep may not be called in state Instantiated"));
    inst.init(None);
    // SAFETY: a live instance.
    unsafe {
        assert_eq!(fmi3ExitInitializationMode(inst.c), fmi3Error);
        assert_eq!(
            fmi3EnterInitializationMode(inst.c, 0, 0.0, 0.0, 0, 0.0),
            fmi3Error
        );
    }
    // Refused calls leave the instance stepping.
    assert_eq!(inst.step(0.0, 0.1).0, fmi3OK);
    // SAFETY: a live instance.
    assert_eq!(unsafe { fmi3Terminate(inst.c) }, fmi3OK);
    assert_eq!(inst.step(0.1, 0.1).0, fmi3Error);
    assert!(last(5).contains("Terminated"));
}

#[test]
fn every_unsupported_function_logs_why_and_returns_error() {
    let inst = Inst::new(6);
    inst.init(None);
    let vr = [v::u.0];
    let (mut f, mut n, mut b) = (0.0f64, 0usize, 0u8);
    let check = |status: fmi3Status, why: &str| {
        assert_eq!(status, fmi3Error, "{why}");
        let said = last(6);
        assert!(
            said.contains("is not supported") && said.contains(why),
            "{said}"
        );
    };
    // SAFETY: valid pointers where any are read; the unsupported ones read none.
    unsafe {
        check(fmi3EnterEventMode(inst.c), "hasEventMode");
        check(fmi3EnterStepMode(inst.c), "hasEventMode");
        check(
            fmi3UpdateDiscreteStates(inst.c, &mut b, &mut b, &mut b, &mut b, &mut b, &mut f),
            "Event Mode",
        );
        check(
            fmi3EvaluateDiscreteStates(inst.c),
            "providesEvaluateDiscreteStates",
        );
        check(fmi3EnterConfigurationMode(inst.c), "structural parameters");
        check(fmi3ExitConfigurationMode(inst.c), "structural parameters");
        check(
            fmi3GetNumberOfVariableDependencies(inst.c, 1, &mut n),
            "providesPerElementDependencies",
        );
        check(
            fmi3GetVariableDependencies(
                inst.c,
                1,
                null_mut(),
                null_mut(),
                null_mut(),
                null_mut(),
                0,
            ),
            "providesPerElementDependencies",
        );
        check(
            fmi3GetDirectionalDerivative(inst.c, vr.as_ptr(), 1, vr.as_ptr(), 1, &f, 1, &mut f, 1),
            "providesDirectionalDerivatives",
        );
        check(
            fmi3GetAdjointDerivative(inst.c, vr.as_ptr(), 1, vr.as_ptr(), 1, &f, 1, &mut f, 1),
            "providesAdjointDerivatives",
        );
        check(
            fmi3GetIntervalDecimal(inst.c, vr.as_ptr(), 1, &mut f, null_mut()),
            "no clocks",
        );
        check(fmi3SetShiftDecimal(inst.c, vr.as_ptr(), 1, &f), "no clocks");
        check(
            fmi3ActivateModelPartition(inst.c, 0, 0.0),
            "Scheduled Execution",
        );
        check(fmi3SetTime(inst.c, 0.0), "Model Exchange");
        check(
            fmi3GetNumberOfContinuousStates(inst.c, &mut n),
            "Model Exchange",
        );
        check(
            fmi3CompletedIntegratorStep(inst.c, 1, &mut b, &mut b),
            "Model Exchange",
        );
        check(
            fmi3GetOutputDerivatives(inst.c, vr.as_ptr(), 1, &1, &mut f, 1),
            "maxOutputDerivativeOrder is 0",
        );
    }
    // Refused, not failed: the instance still steps.
    assert_eq!(inst.step(0.0, 0.1).0, fmi3OK);
}

#[test]
fn types_no_variable_has_and_array_sizes_fail_naming_the_variable() {
    let inst = Inst::new(7);
    inst.init(None);
    let u = v::u.0;
    // SAFETY: one value each.
    unsafe {
        let mut x = 0f32;
        assert_eq!(fmi3GetFloat32(inst.c, &u, 1, &mut x, 1), fmi3Error);
        assert!(
            last(7).contains("fmi3GetFloat32: value reference 0 is u of type Float64, not Float32"),
            "{}",
            last(7)
        );
        inst.restart();
        assert_eq!(fmi3SetUInt64(inst.c, &8, 1, &1, 1), fmi3Error);
        assert!(
            last(7).contains("value reference 8 is time, of type Float64, not UInt64"),
            "{}",
            last(7)
        );
        inst.restart();
        // No value references: nothing to do.
        assert_eq!(fmi3GetInt8(inst.c, null(), 0, null_mut(), 0), fmi3OK);
        let mut y = [0.0; 2];
        assert_eq!(fmi3GetFloat64(inst.c, &u, 1, y.as_mut_ptr(), 2), fmi3Error);
        assert!(last(7).contains("nValues 2 differs from nValueReferences 1"));
        inst.restart();
        let mut k = 0;
        assert_eq!(fmi3GetInt32(inst.c, &u, 1, &mut k, 1), fmi3Error);
        assert!(
            last(7).contains("u of type Float64, not Int32"),
            "{}",
            last(7)
        );
    }
}

#[test]
fn the_fmu_state_is_fmi_2_s_format_and_only_an_intact_one_is_taken() {
    let inst = Inst::new(8);
    inst.init(None);
    assert_eq!(inst.set(v::u.0, 1.0), fmi3OK);
    assert_eq!(inst.step(0.0, 0.1).0, fmi3OK);
    let y = inst.get(v::y.0);
    // SAFETY: pointers valid; sizes what the layer reported.
    unsafe {
        let mut s: fmi3FMUState = null_mut();
        assert_eq!(fmi3GetFMUState(inst.c, &mut s), fmi3OK);
        let mut size = 0;
        assert_eq!(fmi3SerializedFMUStateSize(inst.c, s, &mut size), fmi3OK);
        let mut bytes = vec![0u8; size];
        assert_eq!(
            fmi3SerializeFMUState(inst.c, s, bytes.as_mut_ptr(), size),
            fmi3OK
        );
        assert_eq!(inst.step(0.1, 0.1).0, fmi3OK);
        let mut back: fmi3FMUState = null_mut();
        assert_eq!(
            fmi3DeserializeFMUState(inst.c, bytes.as_ptr(), size, &mut back),
            fmi3OK
        );
        assert_eq!(fmi3SetFMUState(inst.c, back), fmi3OK);
        assert_eq!(inst.get(v::y.0), y);
        assert_eq!(inst.step(0.1, 0.1).1 .3, 0.2);
        // The FMI 2.0 functions of the same binary take the same bytes.
        let c2 = common::instantiate::<Lag>("lag2", &common::callbacks(None, null_mut()));
        let mut s2: fmu_src::ffi::fmi2FMUstate = null_mut();
        assert_eq!(
            fmu_src::abi::deserialize_fmu_state::<Lag>(
                c2,
                bytes.as_ptr() as *const _,
                size,
                &mut s2
            ),
            fmu_src::ffi::fmi2OK
        );
        assert_eq!(
            fmu_src::abi::free_fmu_state::<Lag>(c2, &mut s2),
            fmu_src::ffi::fmi2OK
        );
        fmu_src::abi::free_instance::<Lag>(c2);
        // A flipped bit anywhere is refused.
        for i in 0..size {
            let mut b = bytes.clone();
            b[i] ^= 0x10;
            let mut out: fmi3FMUState = null_mut();
            assert_eq!(
                fmi3DeserializeFMUState(inst.c, b.as_ptr(), size, &mut out),
                fmi3Error,
                "byte {i}"
            );
            assert!(out.is_null());
            assert_eq!(fmi3Reset(inst.c), fmi3OK);
        }
        assert!(last(8).contains("fmi3DeserializeFMUState"), "{}", last(8));
        assert_eq!(fmi3FreeFMUState(inst.c, &mut s), fmi3OK);
        assert_eq!(fmi3FreeFMUState(inst.c, &mut back), fmi3OK);
        assert!(s.is_null() && back.is_null());
        // A pointer that is not a live state is refused without touching it.
        let mut junk = [0u64; 8];
        let mut p = junk.as_mut_ptr() as fmi3FMUState;
        assert_eq!(fmi3FreeFMUState(inst.c, &mut p), fmi3Error);
        assert!(
            last(8).contains("fmi3FreeFMUState: FMUstate is not a live state"),
            "{}",
            last(8)
        );
    }
}

#[test]
fn a_panicking_step_returns_error_through_the_logger_and_the_host_lives_on() {
    let inst = Inst::new(9);
    assert_eq!(inst.set(v::panicAt.0, 0.05), fmi3OK);
    inst.init(None);
    assert_eq!(inst.step(0.0, 0.1).0, fmi3OK);
    let (status, flags) = inst.step(0.1, 0.1);
    assert_eq!(status, fmi3Error, "{}", last(9));
    assert_eq!(flags.3, 0.1, "the clock stays where the failed step began");
    assert!(
        last(9).contains("internal error (deliberate panic at t = 0.1)"),
        "{}",
        last(9)
    );
}

#[test]
fn null_pointers_fail_by_name() {
    let inst = Inst::new(10);
    inst.init(None);
    let (mut e, mut t) = (0u8, 0.0);
    // SAFETY: null where the test says so; the layer checks before use.
    unsafe {
        assert_eq!(
            fmi3DoStep(inst.c, 0.0, 0.1, 1, &mut e, null_mut(), &mut e, &mut t),
            fmi3Error
        );
        assert!(
            last(10).contains("terminateSimulation is a null pointer"),
            "{}",
            last(10)
        );
        inst.restart();
        assert_eq!(fmi3GetFloat64(inst.c, null(), 1, &mut t, 1), fmi3Error);
        assert!(last(10).contains("valueReferences is a null pointer"));
        assert_eq!(fmi3SetDebugLogging(null_mut(), 1, 0, null()), fmi3Error);
        fmi3FreeInstance(null_mut());
    }
}
