//! The FMI 3.0 Co-Simulation C functions, generic over the model: the same [`Instance`], store,
//! state machine, error policy, FMU state format and panic barrier as FMI 2.0 ([`crate::abi`]);
//! only the signatures differ. [`crate::export_fmi3!`] exports them.
//!
//! Supported: Co-Simulation without Event Mode, early return or intermediate update; Float64,
//! Int32, Boolean and String scalars; FMU state get, set and serialization; output derivatives
//! where the model gives them. Every other function logs why and returns fmi3Error.

use std::ffi::CString;

use crate::abi::{
    call, deserialize_fmu_state_as, free_fmu_state_as, get_fmu_state_as, get_string_as, guarded,
    live, ok, serialize_fmu_state_as, serialized_fmu_state_size_as, set_debug_logging_as,
    set_fmu_state_as, set_string_as, slice, slice_mut, string, unsupported,
};
use crate::ffi::fmi2Error;
use crate::ffi::fmi3::*;
use crate::identity::guid;
use crate::instance::Instance;
use crate::logging::Sink;
use crate::model::Model;
use crate::state::{allowed, CallResult, Fail};
use crate::variables::{Value, VarType};
use crate::xml3::{self, time_vr};

pub fn get_version() -> *const fmi3Char {
    fmi3Version.as_ptr()
}

/// Logs `msg` as an error through an FMI 3.0 log callback that has no instance yet.
fn log_without_instance(env: fmi3InstanceEnvironment, log: fmi3LogMessageCallback, msg: &str) {
    let Some(log) = log else { return };
    let text = CString::new(msg.replace('\0', " ")).unwrap_or_default();
    // SAFETY: the master's callback and environment; valid NUL-terminated strings.
    unsafe { log(env, fmi3Error, c"logStatusError".as_ptr(), text.as_ptr()) }
}

/// # Safety
/// Arguments as in FMI 3.0 `fmi3InstantiateCoSimulation`.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String,
    token: fmi3String,
    _resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    _early_return_allowed: fmi3Boolean,
    _required_intermediate: *const fmi3ValueReference,
    n_required_intermediate: usize,
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
    _intermediate_update: fmi3IntermediateUpdateCallback,
) -> fmi3Instance {
    let made = guarded(|| {
        // SAFETY: FMI strings are NUL-terminated or null.
        let name = unsafe { string(instance_name) };
        let inst = Instance::<M>::with_sink(
            name.unwrap_or("?"),
            Sink::Fmi3 { environment, log },
            logging_on != fmi3False,
        );
        let fail = |msg: String| {
            inst.log_error(&format!("fmi3InstantiateCoSimulation: {msg}"));
            std::ptr::null_mut()
        };
        if matches!(name, None | Some("")) {
            return fail("instanceName must be a non-empty string".into());
        }
        let expected = guid::<M>();
        // SAFETY: as above.
        match unsafe { string(token) } {
            Some(t) if t == expected => {}
            t => {
                return fail(format!(
                    "instantiationToken {t:?} does not match this binary's {expected}: the \
                     modelDescription.xml belongs to another build"
                ))
            }
        }
        if event_mode_used != fmi3False {
            return fail(
                "eventModeUsed: this FMU has no Event Mode (hasEventMode=\"false\")".into(),
            );
        }
        if n_required_intermediate != 0 {
            return fail(format!(
                "{n_required_intermediate} requiredIntermediateVariables: this FMU provides no \
                 intermediate update (providesIntermediateUpdate=\"false\")"
            ));
        }
        let c = Box::into_raw(Box::new(inst)) as fmi3Instance;
        live().insert(c as usize);
        c
    });
    made.unwrap_or(std::ptr::null_mut())
}

/// An interface type this FMU does not implement: logged through the host's callback, null.
pub fn instantiate_other<M: Model>(
    function: &str,
    environment: fmi3InstanceEnvironment,
    log: fmi3LogMessageCallback,
) -> fmi3Instance {
    let _ = guarded(|| {
        log_without_instance(
            environment,
            log,
            &format!(
                "{function}: {} is a Co-Simulation FMU only (use fmi3InstantiateCoSimulation)",
                M::INFO.model_identifier
            ),
        )
    });
    std::ptr::null_mut()
}

/// # Safety
/// `c` is null or an instance from [`instantiate_co_simulation`].
pub unsafe fn free_instance<M: Model>(c: fmi3Instance) {
    // SAFETY: the same instance type and registry as FMI 2.0's.
    unsafe { crate::abi::free_instance::<M>(c) }
}

/// # Safety
/// Arguments as in FMI 3.0 `fmi3SetDebugLogging`.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi3Instance,
    logging_on: fmi3Boolean,
    n: usize,
    categories: *const fmi3String,
) -> fmi3Status {
    // SAFETY: as documented; the same arguments as FMI 2.0's.
    unsafe {
        set_debug_logging_as::<M>(
            c,
            logging_on != fmi3False,
            n,
            categories,
            "fmi3SetDebugLogging",
        )
    }
}

/// # Safety
/// `c` is an instance from [`instantiate_co_simulation`].
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    _tolerance_defined: fmi3Boolean,
    _tolerance: fmi3Float64,
    start_time: fmi3Float64,
    stop_time_defined: fmi3Boolean,
    stop_time: fmi3Float64,
) -> fmi3Status {
    call::<M>(c, "fmi3EnterInitializationMode", allowed::SETUP, |inst| {
        let stop = (stop_time_defined != fmi3False).then_some(stop_time);
        inst.setup_experiment(start_time, stop)?;
        inst.enter_initialization_mode().map(ok)
    })
}

/// # Safety
/// `c` is an instance from [`instantiate_co_simulation`].
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    call::<M>(
        c,
        "fmi3ExitInitializationMode",
        allowed::EXIT_INIT,
        |inst| inst.exit_initialization_mode().map(ok),
    )
}

/// # Safety
/// `c` is an instance from [`instantiate_co_simulation`].
pub unsafe fn terminate<M: Model>(c: fmi3Instance) -> fmi3Status {
    call::<M>(c, "fmi3Terminate", allowed::TERMINATE, |inst| {
        inst.terminate().map(ok)
    })
}

/// # Safety
/// `c` is an instance from [`instantiate_co_simulation`].
pub unsafe fn reset<M: Model>(c: fmi3Instance) -> fmi3Status {
    call::<M>(c, "fmi3Reset", allowed::ANY, |inst| inst.reset().map(ok))
}

/// Scalar variables only: one value per value reference.
fn scalar_count(function: &str, n_vr: usize, n_values: usize) -> CallResult {
    if n_vr == n_values {
        Ok(())
    } else {
        Err(Fail::Failed(format!(
            "{function}: nValues {n_values} differs from nValueReferences {n_vr} (every \
             variable of this FMU is a scalar)"
        )))
    }
}

macro_rules! getter3 {
    ($fn:ident, $name:literal, $t:ty, $ty:expr, $conv:expr) => {
        /// # Safety
        /// Arguments as in the FMI 3.0 function of this name.
        pub unsafe fn $fn<M: Model>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            n: usize,
            value: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            call::<M>(c, $name, allowed::GET, |inst| {
                scalar_count($name, n, n_values)?;
                // SAFETY: n elements each, per FMI.
                let vrs = unsafe { slice(vr, n, "valueReferences") }?;
                // SAFETY: as above.
                let out = unsafe { slice_mut(value, n, "values") }?;
                inst.get($name, $ty, vrs, out, $conv).map(ok)
            })
        }
    };
}

/// # Safety
/// Arguments as in FMI 3.0 `fmi3GetFloat64`.
pub unsafe fn get_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    value: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetFloat64";
    let real = |v: &Value| match v {
        Value::Real(x) => *x,
        _ => f64::NAN,
    };
    call::<M>(c, F, allowed::GET, |inst| {
        scalar_count(F, n, n_values)?;
        // SAFETY: n elements each, per FMI.
        let vrs = unsafe { slice(vr, n, "valueReferences") }?;
        // SAFETY: as above.
        let out = unsafe { slice_mut(value, n, "values") }?;
        let time = time_vr::<M>();
        if !vrs.contains(&time) {
            return inst.get(F, VarType::Real, vrs, out, real).map(ok);
        }
        // The independent variable is the instance's time, not a stored value.
        let others: Vec<u32> = vrs.iter().copied().filter(|&v| v != time).collect();
        let mut values = vec![0.0; others.len()];
        inst.get(F, VarType::Real, &others, &mut values, real)?;
        let mut values = values.into_iter();
        for (o, &v) in out.iter_mut().zip(vrs) {
            *o = if v == time {
                inst.time()
            } else {
                values.next().unwrap_or(f64::NAN)
            };
        }
        Ok(fmi3OK)
    })
}
getter3!(
    get_int32,
    "fmi3GetInt32",
    fmi3Int32,
    VarType::Integer,
    |v| match v {
        Value::Integer(x) => *x,
        _ => 0,
    }
);
getter3!(
    get_boolean,
    "fmi3GetBoolean",
    fmi3Boolean,
    VarType::Boolean,
    |v| match v {
        Value::Boolean(true) => fmi3True,
        _ => fmi3False,
    }
);

/// A call that fails because `nValues` differs from `nValueReferences`.
fn not_scalar<M: Model>(
    c: fmi3Instance,
    f: &'static str,
    states: crate::state::Allowed,
    n: usize,
    n_values: usize,
) -> fmi3Status {
    call::<M>(c, f, states, |_| scalar_count(f, n, n_values).map(ok))
}

/// # Safety
/// Arguments as in FMI 3.0 `fmi3GetString`.
pub unsafe fn get_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    value: *mut fmi3String,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetString";
    if n != n_values {
        return not_scalar::<M>(c, F, allowed::GET, n, n_values);
    }
    // SAFETY: as documented; FMI 3.0's strings are FMI 2.0's.
    unsafe { get_string_as::<M>(c, vr, n, value, F) }
}

macro_rules! setter3 {
    ($fn:ident, $name:literal, $t:ty, $ty:expr, $conv:expr) => {
        /// # Safety
        /// Arguments as in the FMI 3.0 function of this name.
        pub unsafe fn $fn<M: Model>(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            n: usize,
            value: *const $t,
            n_values: usize,
        ) -> fmi3Status {
            call::<M>(c, $name, allowed::SET, |inst| {
                scalar_count($name, n, n_values)?;
                // SAFETY: n elements each, per FMI.
                let vrs = unsafe { slice(vr, n, "valueReferences") }?;
                // SAFETY: as above.
                let vals = unsafe { slice(value, n, "values") }?;
                inst.set($name, $ty, vrs, |i| $conv(vals[i])).map(ok)
            })
        }
    };
}

/// # Safety
/// Arguments as in FMI 3.0 `fmi3SetFloat64`.
pub unsafe fn set_float64<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    value: *const fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetFloat64";
    call::<M>(c, F, allowed::SET, |inst| {
        scalar_count(F, n, n_values)?;
        // SAFETY: n elements each, per FMI.
        let vrs = unsafe { slice(vr, n, "valueReferences") }?;
        // SAFETY: as above.
        let vals = unsafe { slice(value, n, "values") }?;
        if vrs.contains(&time_vr::<M>()) {
            return Err(Fail::Failed(format!(
                "{F}: time (value reference {}) is the independent variable: it cannot be set",
                time_vr::<M>()
            )));
        }
        inst.set(F, VarType::Real, vrs, |i| Value::Real(vals[i]))
            .map(ok)
    })
}

setter3!(
    set_int32,
    "fmi3SetInt32",
    fmi3Int32,
    VarType::Integer,
    Value::Integer
);
setter3!(
    set_boolean,
    "fmi3SetBoolean",
    fmi3Boolean,
    VarType::Boolean,
    |b| { Value::Boolean(b != fmi3False) }
);

/// # Safety
/// Arguments as in FMI 3.0 `fmi3SetString`.
pub unsafe fn set_string<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    value: *const fmi3String,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3SetString";
    if n != n_values {
        return not_scalar::<M>(c, F, allowed::SET, n, n_values);
    }
    // SAFETY: as documented.
    unsafe { set_string_as::<M>(c, vr, n, value, F) }
}

/// A get or set of a type no variable of this FMU has (Float32, Int8 ... UInt64, Binary,
/// Clock): each value reference is unknown or of another type, which fails naming it; with
/// no value references the call does nothing.
///
/// # Safety
/// `vr` is null or points to `n` value references.
pub unsafe fn no_variable_of_type<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    vr: *const fmi3ValueReference,
    n: usize,
    setting: bool,
) -> fmi3Status {
    let states = if setting { allowed::SET } else { allowed::GET };
    call::<M>(c, function, states, |inst| {
        // SAFETY: n elements, per FMI.
        let vrs = unsafe { slice(vr, n, "valueReferences") }?;
        let Some(&first) = vrs.first() else {
            return Ok(fmi3OK);
        };
        let what = function
            .trim_start_matches("fmi3Get")
            .trim_start_matches("fmi3Set");
        let known = M::variables().get(first as usize);
        Err(Fail::Failed(match known {
            None if first == time_vr::<M>() => {
                format!("{function}: value reference {first} is time, of type Float64, not {what}")
            }
            Some(v) => format!(
                "{function}: value reference {first} is {} of type {}, not {what} (this FMU \
                 has Float64, Int32, Boolean and String variables only)",
                v.name,
                inst.api().type_name(v.ty)
            ),
            None => format!(
                "{function}: unknown value reference {first} (this model has 0..{})",
                M::variables().len().saturating_sub(1)
            ),
        }))
    })
}

/// A function of a capability this FMU does not declare: logged, fmi3Error, nothing changed.
///
/// # Safety
/// `c` is null or an instance from [`instantiate_co_simulation`].
pub unsafe fn not_supported<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    why: &str,
) -> fmi3Status {
    unsupported::<M>(c, function, why)
}

// ---------------------------------------------------------------- FMU state

/// # Safety
/// Arguments as in FMI 3.0 `fmi3GetFMUState`.
pub unsafe fn get_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: as documented; one state format for both APIs.
    unsafe { get_fmu_state_as::<M>(c, state, "fmi3GetFMUState") }
}

/// # Safety
/// Arguments as in FMI 3.0 `fmi3SetFMUState`.
pub unsafe fn set_fmu_state<M: Model>(c: fmi3Instance, state: fmi3FMUState) -> fmi3Status {
    // SAFETY: as documented.
    unsafe { set_fmu_state_as::<M>(c, state, "fmi3SetFMUState") }
}

/// # Safety
/// Arguments as in FMI 3.0 `fmi3FreeFMUState`.
pub unsafe fn free_fmu_state<M: Model>(c: fmi3Instance, state: *mut fmi3FMUState) -> fmi3Status {
    // SAFETY: as documented.
    unsafe { free_fmu_state_as::<M>(c, state, "fmi3FreeFMUState") }
}

/// # Safety
/// Arguments as in FMI 3.0 `fmi3SerializedFMUStateSize`.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    size: *mut usize,
) -> fmi3Status {
    // SAFETY: as documented.
    unsafe { serialized_fmu_state_size_as::<M>(c, state, size, "fmi3SerializedFMUStateSize") }
}

/// # Safety
/// Arguments as in FMI 3.0 `fmi3SerializeFMUState`.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi3Instance,
    state: fmi3FMUState,
    data: *mut fmi3Byte,
    size: usize,
) -> fmi3Status {
    // SAFETY: as documented.
    unsafe { serialize_fmu_state_as::<M>(c, state, data, size, "fmi3SerializeFMUState") }
}

/// # Safety
/// Arguments as in FMI 3.0 `fmi3DeserializeFMUState`.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi3Instance,
    data: *const fmi3Byte,
    size: usize,
    state: *mut fmi3FMUState,
) -> fmi3Status {
    // SAFETY: as documented.
    unsafe { deserialize_fmu_state_as::<M>(c, data, size, state, "fmi3DeserializeFMUState") }
}

// ---------------------------------------------------------------- co-simulation

/// # Safety
/// Arguments as in FMI 3.0 `fmi3GetOutputDerivatives`.
pub unsafe fn get_output_derivatives<M: Model>(
    c: fmi3Instance,
    vr: *const fmi3ValueReference,
    n: usize,
    order: *const fmi3Int32,
    value: *mut fmi3Float64,
    n_values: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetOutputDerivatives";
    if M::MAX_OUTPUT_DERIVATIVE_ORDER == 0 {
        return unsupported::<M>(c, F, "maxOutputDerivativeOrder is 0");
    }
    call::<M>(c, F, allowed::OUTPUT_DERIVATIVES, |inst| {
        scalar_count(F, n, n_values)?;
        // SAFETY: n elements each, per FMI.
        let (vrs, orders, out) = unsafe {
            (
                slice(vr, n, "valueReferences")?,
                slice(order, n, "orders")?,
                slice_mut(value, n, "values")?,
            )
        };
        inst.output_derivatives(vrs, orders, out).map(ok)
    })
}

/// # Safety
/// Arguments as in FMI 3.0 `fmi3DoStep`.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    t: fmi3Float64,
    h: fmi3Float64,
    _no_set_fmu_state_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut fmi3Float64,
) -> fmi3Status {
    const F: &str = "fmi3DoStep";
    call::<M>(c, F, allowed::DO_STEP, |inst| {
        // SAFETY: one writable value each, per FMI; checked before the step.
        let (event, terminate, early, last) = unsafe {
            (
                slice_mut(event_handling_needed, 1, "eventHandlingNeeded")?,
                slice_mut(terminate_simulation, 1, "terminateSimulation")?,
                slice_mut(early_return, 1, "earlyReturn")?,
                slice_mut(last_successful_time, 1, "lastSuccessfulTime")?,
            )
        };
        // No events, no request to end, never early. Written before the step too, so that a
        // step that fails (or panics) leaves the time it started from: it did not move the clock.
        event[0] = fmi3False;
        terminate[0] = fmi3False;
        early[0] = fmi3False;
        last[0] = inst.time();
        let stepped = inst.do_step(t, h);
        last[0] = inst.time();
        stepped.map(ok)
    })
}

/// The documentation page of a model's FMI 3.0 FMU, as a C string (for packaging).
pub fn documentation_cstring<M: Model>() -> CString {
    CString::new(crate::xml::documentation_html_as::<M>(
        crate::instance::Api::Fmi3,
    ))
    .unwrap_or_default()
}

/// The modelDescription.xml of a model as FMI 3.0 declares it, as a C string (for packaging).
pub fn model_description_cstring<M: Model>() -> CString {
    CString::new(xml3::model_description::<M>()).unwrap_or_default()
}

const _: () = assert!(fmi2Error == fmi3Error);
