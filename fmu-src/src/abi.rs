//! The FMI 2.0 C functions, generic over the model. [`crate::export_fmi2!`] makes each of them an
//! exported `extern "C"` symbol of the model's cdylib. Every function catches panics, checks
//! pointers and the state machine, and reports through the master's logger.

use std::cell::Cell;
use std::collections::BTreeSet;
use std::ffi::{c_char, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};
use std::sync::{Mutex, Once, OnceLock};

use crate::ffi::*;
use crate::identity::guid;
use crate::instance::{Instance, INSTANCE_MAGIC};
use crate::model::Model;
use crate::snapshot::Snapshot;
use crate::state::{allowed, Allowed, CallResult, Fail};
use crate::variables::{Value, VarType};
use crate::xml;

pub(crate) const STATE_MAGIC: u64 = 0x464d_5553_5441_5445;

pub(crate) struct StateBox<M> {
    magic: u64,
    snapshot: Snapshot<M>,
}

thread_local! {
    /// How deep this thread is inside FMI calls of this library.
    static IN_CALL: Cell<u32> = const { Cell::new(0) };
}

/// Runs `f` with panics caught and kept off the host's stderr: a panic inside an FMI call is
/// reported through the master's logger only. The process's previous panic hook still serves
/// every panic outside FMI calls (a Rust host's own, a test harness's).
pub(crate) fn guarded<R>(f: impl FnOnce() -> R) -> std::thread::Result<R> {
    static QUIET: Once = Once::new();
    QUIET.call_once(|| {
        let previous = std::panic::take_hook();
        std::panic::set_hook(Box::new(move |info| {
            if IN_CALL.with(|c| c.get()) == 0 {
                previous(info);
            }
        }));
    });
    IN_CALL.with(|c| c.set(c.get() + 1));
    let r = catch_unwind(AssertUnwindSafe(f));
    IN_CALL.with(|c| c.set(c.get() - 1));
    r
}

/// The live instances and FMU states of this library, by address: a stale or double free is
/// refused without touching the memory. Consulted when instances and states are made, freed and
/// (for states) used; never on the step path.
pub(crate) static LIVE: Mutex<BTreeSet<usize>> = Mutex::new(BTreeSet::new());

pub(crate) fn live() -> std::sync::MutexGuard<'static, BTreeSet<usize>> {
    LIVE.lock().unwrap_or_else(|e| e.into_inner())
}

/// A freed instance or state is kept (not dropped) through this many later frees and dropped
/// at the next, so that its address is not reused meanwhile: a stale pointer to it cannot alias
/// a new live object, and its second free is recognized (`tests/quarantine.rs`).
pub const QUARANTINE: usize = 64;

type Dropper = unsafe fn(usize);
static FREED: Mutex<std::collections::VecDeque<(usize, Dropper)>> =
    Mutex::new(std::collections::VecDeque::new());

/// Retires a pointer that was just removed from the live set.
pub(crate) fn retire(p: usize, drop_it: Dropper) {
    let oldest = {
        let mut freed = FREED.lock().unwrap_or_else(|e| e.into_inner());
        freed.push_back((p, drop_it));
        // The one just freed and the QUARANTINE before it.
        if freed.len() > QUARANTINE + 1 {
            freed.pop_front()
        } else {
            None
        }
    };
    if let Some((q, d)) = oldest {
        // SAFETY: `q` was retired with its own dropper and is dropped exactly once, here.
        unsafe { d(q) };
    }
}

/// # Safety
/// `p` came from `Box::into_raw` of a `T` and is dropped once.
pub(crate) unsafe fn drop_box<T>(p: usize) {
    // SAFETY: as documented.
    drop(unsafe { Box::from_raw(p as *mut T) });
}

fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic".to_owned()
    }
}

/// # Safety
/// `c` is null or a pointer returned by [`instantiate`] for the same model.
pub(crate) unsafe fn instance<'a, M: Model>(c: fmi2Component) -> Option<&'a mut Instance<M>> {
    if c.is_null() {
        return None;
    }
    // SAFETY: non-null components come from `instantiate::<M>`; the magic guards against a
    // freed or foreign pointer as far as that can be checked.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    (inst.magic == INSTANCE_MAGIC).then_some(inst)
}

/// Runs one FMI call: instance lookup, state check, panic barrier, logging, error latch.
pub(crate) fn call<M: Model>(
    c: fmi2Component,
    function: &'static str,
    allowed: Allowed,
    body: impl FnOnce(&mut Instance<M>) -> CallResult<fmi2Status>,
) -> fmi2Status {
    // SAFETY: per FMI 2.0 the master passes the component it got from fmi2Instantiate.
    let Some(inst) = (unsafe { instance::<M>(c) }) else {
        return fmi2Error;
    };
    let outcome = guarded(|| {
        inst.log_call(|| function.to_owned());
        inst.check_state(function, allowed)?;
        body(&mut *inst)
    });
    let result = match outcome {
        Ok(r) => r,
        Err(p) => Err(Fail::Failed(format!(
            "{function}: internal error ({}); the instance is now in the error state",
            panic_message(&*p)
        ))),
    };
    let failure = match result {
        Ok(status) => return status,
        Err(f) => f,
    };
    // Logging itself must not unwind into the host either.
    let finish = guarded(|| match failure {
        Fail::Refused(m) => {
            inst.log_error(&m);
            fmi2Error
        }
        Fail::Failed(m) => {
            inst.log_error(&m);
            inst.latch_error();
            fmi2Error
        }
    });
    finish.unwrap_or(fmi2Error)
}

/// # Safety
/// `ptr` is null or points to `n` valid elements.
pub(crate) unsafe fn slice<'a, T>(ptr: *const T, n: usize, what: &str) -> CallResult<&'a [T]> {
    if n == 0 {
        Ok(&[])
    } else if ptr.is_null() {
        Err(Fail::Failed(format!("{what} is a null pointer")))
    } else {
        // SAFETY: the master promises n valid elements behind a non-null pointer.
        Ok(unsafe { std::slice::from_raw_parts(ptr, n) })
    }
}

/// # Safety
/// `ptr` is null or points to `n` writable elements.
pub(crate) unsafe fn slice_mut<'a, T>(
    ptr: *mut T,
    n: usize,
    what: &str,
) -> CallResult<&'a mut [T]> {
    if n == 0 {
        Ok(&mut [])
    } else if ptr.is_null() {
        Err(Fail::Failed(format!("{what} is a null pointer")))
    } else {
        // SAFETY: the master promises n writable elements behind a non-null pointer.
        Ok(unsafe { std::slice::from_raw_parts_mut(ptr, n) })
    }
}

/// # Safety
/// `s` is null or a NUL-terminated string.
pub(crate) unsafe fn string<'a>(s: fmi2String) -> Option<&'a str> {
    if s.is_null() {
        None
    } else {
        // SAFETY: FMI strings are NUL-terminated.
        unsafe { CStr::from_ptr(s) }.to_str().ok()
    }
}

pub(crate) fn ok(_: ()) -> fmi2Status {
    fmi2OK
}

pub(crate) fn unsupported<M: Model>(
    c: fmi2Component,
    function: &'static str,
    why: &str,
) -> fmi2Status {
    let why = why.to_owned();
    call::<M>(c, function, allowed::ANY, move |_| {
        Err(Fail::Refused(format!("{function} is not supported: {why}")))
    })
}

// ---------------------------------------------------------------- common functions

pub fn get_types_platform() -> fmi2String {
    TYPES_PLATFORM.as_ptr()
}

pub fn get_version() -> fmi2String {
    VERSION.as_ptr()
}

/// # Safety
/// Arguments as in FMI 2.0 `fmi2Instantiate`.
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    fmu_guid: fmi2String,
    _resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    let made = guarded(|| {
        if functions.is_null() {
            return std::ptr::null_mut();
        }
        // SAFETY: non-null, and the master keeps the struct valid during this call; we copy it.
        let callbacks = unsafe { *functions };
        // SAFETY: FMI strings are NUL-terminated or null.
        let name = unsafe { string(instance_name) };
        let inst = Instance::<M>::new(name.unwrap_or("?"), callbacks, logging_on != fmi2False);
        let fail = |msg: String| {
            inst.log_error(&format!("fmi2Instantiate: {msg}"));
            std::ptr::null_mut()
        };
        match name {
            None | Some("") => return fail("instanceName must be a non-empty string".into()),
            Some(_) => {}
        }
        if fmu_type != fmi2CoSimulation {
            return fail(format!(
                "{} supports Co-Simulation only (fmuType {fmu_type} requested)",
                M::INFO.model_identifier
            ));
        }
        let expected = guid::<M>();
        // SAFETY: as above.
        match unsafe { string(fmu_guid) } {
            Some(g) if g == expected => {}
            g => {
                return fail(format!(
                    "GUID {g:?} does not match this binary's {expected}: the modelDescription.xml \
                     belongs to another build"
                ))
            }
        }
        let c = Box::into_raw(Box::new(inst)) as fmi2Component;
        live().insert(c as usize);
        c
    });
    made.unwrap_or(std::ptr::null_mut())
}

/// # Safety
/// `c` is null or a component from [`instantiate`].
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    let _ = guarded(|| {
        // A pointer that is not a live instance (freed already, or never ours) is not touched.
        if !live().remove(&(c as usize)) {
            return;
        }
        // SAFETY: see `instance`; it is live, so not freed.
        if let Some(inst) = unsafe { instance::<M>(c) } {
            inst.log_call(|| "fmi2FreeInstance".to_owned());
            inst.magic = 0;
            // The pointer came from Box::into_raw in `instantiate` and was live until removed
            // from the registry above, so it is retired (and later dropped) once.
            retire(c as usize, drop_box::<Instance<M>>);
        }
    });
}

/// # Safety
/// Arguments as in FMI 2.0 `fmi2SetDebugLogging`.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    // SAFETY: as documented.
    unsafe {
        set_debug_logging_as::<M>(
            c,
            logging_on != fmi2False,
            n,
            categories,
            "fmi2SetDebugLogging",
        )
    }
}

/// # Safety
/// As [`set_debug_logging`]; `f` names the function in messages.
pub(crate) unsafe fn set_debug_logging_as<M: Model>(
    c: fmi2Component,
    logging_on: bool,
    n: usize,
    categories: *const fmi2String,
    f: &'static str,
) -> fmi2Status {
    call::<M>(c, f, allowed::ANY, |inst| {
        // SAFETY: n category pointers, per FMI.
        let cats = unsafe { slice(categories, n, "categories") }?;
        let mut names = Vec::with_capacity(n);
        for &p in cats {
            // SAFETY: each is a NUL-terminated string.
            match unsafe { string(p) } {
                Some(s) => names.push(s.to_owned()),
                None => return Err(Fail::Failed("a log category is null or not UTF-8".into())),
            }
        }
        inst.set_debug_logging(logging_on, &names).map(ok)
    })
}

/// # Safety
/// `c` is a component from [`instantiate`].
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    _tolerance_defined: fmi2Boolean,
    _tolerance: fmi2Real,
    start_time: fmi2Real,
    stop_time_defined: fmi2Boolean,
    stop_time: fmi2Real,
) -> fmi2Status {
    call::<M>(c, "fmi2SetupExperiment", allowed::SETUP, |inst| {
        let stop = (stop_time_defined != fmi2False).then_some(stop_time);
        inst.setup_experiment(start_time, stop).map(ok)
    })
}

/// # Safety
/// `c` is a component from [`instantiate`].
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2EnterInitializationMode", allowed::SETUP, |inst| {
        inst.enter_initialization_mode().map(ok)
    })
}

/// # Safety
/// `c` is a component from [`instantiate`].
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(
        c,
        "fmi2ExitInitializationMode",
        allowed::EXIT_INIT,
        |inst| inst.exit_initialization_mode().map(ok),
    )
}

/// # Safety
/// `c` is a component from [`instantiate`].
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2Terminate", allowed::TERMINATE, |inst| {
        inst.terminate().map(ok)
    })
}

/// # Safety
/// `c` is a component from [`instantiate`].
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    call::<M>(c, "fmi2Reset", allowed::ANY, |inst| inst.reset().map(ok))
}

macro_rules! getter {
    ($fn:ident, $name:literal, $t:ty, $ty:expr, $conv:expr) => {
        /// # Safety
        /// Arguments as in the FMI 2.0 function of this name.
        pub unsafe fn $fn<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            value: *mut $t,
        ) -> fmi2Status {
            call::<M>(c, $name, allowed::GET, |inst| {
                // SAFETY: n elements each, per FMI.
                let vrs = unsafe { slice(vr, n, "vr") }?;
                // SAFETY: as above.
                let out = unsafe { slice_mut(value, n, "value") }?;
                inst.get($name, $ty, vrs, out, $conv).map(ok)
            })
        }
    };
}

getter!(
    get_real,
    "fmi2GetReal",
    fmi2Real,
    VarType::Real,
    |v| match v {
        Value::Real(x) => *x,
        _ => f64::NAN,
    }
);
getter!(
    get_integer,
    "fmi2GetInteger",
    fmi2Integer,
    VarType::Integer,
    |v| match v {
        Value::Integer(x) => *x,
        _ => 0,
    }
);
getter!(
    get_boolean,
    "fmi2GetBoolean",
    fmi2Boolean,
    VarType::Boolean,
    |v| match v {
        Value::Boolean(true) => fmi2True,
        _ => fmi2False,
    }
);

/// # Safety
/// Arguments as in FMI 2.0 `fmi2GetString`.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: as documented.
    unsafe { get_string_as::<M>(c, vr, n, value, "fmi2GetString") }
}

/// # Safety
/// As [`get_string`]; `f` names the function in messages.
pub(crate) unsafe fn get_string_as<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
    f: &'static str,
) -> fmi2Status {
    call::<M>(c, f, allowed::GET, |inst| {
        // SAFETY: n elements each, per FMI.
        let vrs = unsafe { slice(vr, n, "vr") }?;
        // SAFETY: as above.
        let out = unsafe { slice_mut(value, n, "value") }?;
        let mut strings = vec![String::new(); n];
        inst.get(f, VarType::String, vrs, &mut strings, |v| match v {
            Value::String(s) => s.clone(),
            _ => String::new(),
        })?;
        inst.string_out = strings
            .into_iter()
            .map(|s| CString::new(s.replace('\0', "")).unwrap_or_default())
            .collect();
        for (o, s) in out.iter_mut().zip(&inst.string_out) {
            *o = s.as_ptr();
        }
        Ok(fmi2OK)
    })
}

macro_rules! setter {
    ($fn:ident, $name:literal, $t:ty, $ty:expr, $conv:expr) => {
        /// # Safety
        /// Arguments as in the FMI 2.0 function of this name.
        pub unsafe fn $fn<M: Model>(
            c: fmi2Component,
            vr: *const fmi2ValueReference,
            n: usize,
            value: *const $t,
        ) -> fmi2Status {
            call::<M>(c, $name, allowed::SET, |inst| {
                // SAFETY: n elements each, per FMI.
                let vrs = unsafe { slice(vr, n, "vr") }?;
                // SAFETY: as above.
                let vals = unsafe { slice(value, n, "value") }?;
                inst.set($name, $ty, vrs, |i| $conv(vals[i])).map(ok)
            })
        }
    };
}

setter!(
    set_real,
    "fmi2SetReal",
    fmi2Real,
    VarType::Real,
    Value::Real
);
setter!(
    set_integer,
    "fmi2SetInteger",
    fmi2Integer,
    VarType::Integer,
    Value::Integer
);
setter!(
    set_boolean,
    "fmi2SetBoolean",
    fmi2Boolean,
    VarType::Boolean,
    |b| { Value::Boolean(b != fmi2False) }
);

/// # Safety
/// Arguments as in FMI 2.0 `fmi2SetString`.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: as documented.
    unsafe { set_string_as::<M>(c, vr, n, value, "fmi2SetString") }
}

/// # Safety
/// As [`set_string`]; `f` names the function in messages.
pub(crate) unsafe fn set_string_as<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
    f: &'static str,
) -> fmi2Status {
    call::<M>(c, f, allowed::SET, |inst| {
        // SAFETY: n elements each, per FMI.
        let vrs = unsafe { slice(vr, n, "vr") }?;
        // SAFETY: as above.
        let ptrs = unsafe { slice(value, n, "value") }?;
        let mut strings = Vec::with_capacity(n);
        for &p in ptrs {
            // SAFETY: NUL-terminated strings, per FMI.
            match unsafe { string(p) } {
                Some(s) => strings.push(s.to_owned()),
                None => return Err(Fail::Failed(format!("{f}: a value is null or not UTF-8"))),
            }
        }
        inst.set(f, VarType::String, vrs, |i| {
            Value::String(strings[i].clone())
        })
        .map(ok)
    })
}

// ---------------------------------------------------------------- FMU state

/// # Safety
/// `p` is null or a state from this model's [`get_fmu_state`] / [`deserialize_fmu_state`].
pub(crate) unsafe fn state_box<'a, M: Model>(p: fmi2FMUstate) -> CallResult<&'a mut StateBox<M>> {
    if p.is_null() {
        return Err(Fail::Failed("FMUstate is a null pointer".into()));
    }
    if !live().contains(&(p as usize)) {
        return Err(Fail::Failed(
            "FMUstate is not a live state of this FMU (freed already, or never made by it)".into(),
        ));
    }
    // SAFETY: live states come from Box::into_raw of a StateBox; the magic checks the model.
    let b = unsafe { &mut *(p as *mut StateBox<M>) };
    if b.magic != STATE_MAGIC {
        return Err(Fail::Failed(
            "FMUstate was not made by this FMU, or was freed".into(),
        ));
    }
    Ok(b)
}

/// Stores a snapshot at `*out`, reusing the state already there if the pointer is not null.
///
/// # Safety
/// `out` points to null or to a state of this model.
pub(crate) unsafe fn put_state<M: Model>(
    out: *mut fmi2FMUstate,
    snapshot: Snapshot<M>,
) -> CallResult {
    if out.is_null() {
        return Err(Fail::Failed("FMUstate is a null pointer".into()));
    }
    // SAFETY: checked non-null; the master provides a writable fmi2FMUstate.
    let current = unsafe { *out };
    if current.is_null() {
        let b = Box::new(StateBox {
            magic: STATE_MAGIC,
            snapshot,
        });
        let p = Box::into_raw(b) as fmi2FMUstate;
        live().insert(p as usize);
        // SAFETY: as above.
        unsafe { *out = p };
    } else {
        // SAFETY: a non-null state given back to us must be one of ours.
        unsafe { state_box::<M>(current) }?.snapshot = snapshot;
    }
    Ok(())
}

/// # Safety
/// Arguments as in FMI 2.0 `fmi2GetFMUstate`.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: as documented.
    unsafe { get_fmu_state_as::<M>(c, state, "fmi2GetFMUstate") }
}

/// # Safety
/// As [`get_fmu_state`]; `f` names the function in messages.
pub(crate) unsafe fn get_fmu_state_as<M: Model>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
    f: &'static str,
) -> fmi2Status {
    call::<M>(c, f, allowed::ANY, |inst| {
        // SAFETY: as documented.
        unsafe { put_state(state, inst.snapshot()) }.map(ok)
    })
}

/// # Safety
/// Arguments as in FMI 2.0 `fmi2SetFMUstate`.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    // SAFETY: as documented.
    unsafe { set_fmu_state_as::<M>(c, state, "fmi2SetFMUstate") }
}

/// # Safety
/// As [`set_fmu_state`].
pub(crate) unsafe fn set_fmu_state_as<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    f: &'static str,
) -> fmi2Status {
    call::<M>(c, f, allowed::ANY, |inst| {
        // SAFETY: as documented.
        let b = unsafe { state_box::<M>(state) }?;
        inst.restore(&b.snapshot).map(ok)
    })
}

/// # Safety
/// Arguments as in FMI 2.0 `fmi2FreeFMUstate`.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    // SAFETY: as documented.
    unsafe { free_fmu_state_as::<M>(c, state, "fmi2FreeFMUstate") }
}

/// # Safety
/// As [`free_fmu_state`].
pub(crate) unsafe fn free_fmu_state_as<M: Model>(
    c: fmi2Component,
    state: *mut fmi2FMUstate,
    f: &'static str,
) -> fmi2Status {
    call::<M>(c, f, allowed::ANY, |_| {
        // SAFETY: checked for null before each dereference.
        if state.is_null() || unsafe { *state }.is_null() {
            return Ok(fmi2OK);
        }
        // SAFETY: as documented.
        let p = unsafe { *state };
        // A pointer that is not a live state is the host's error and leaves this instance as
        // it was: refused, no Error latch.
        // SAFETY: checks the registry and the magic before any use.
        let b = unsafe { state_box::<M>(p) }.map_err(|e| match e {
            Fail::Failed(m) | Fail::Refused(m) => Fail::Refused(format!("{f}: {m}")),
        })?;
        b.magic = 0;
        live().remove(&(p as usize));
        // Made by Box::into_raw in `put_state` and live until removed above.
        retire(p as usize, drop_box::<StateBox<M>>);
        // SAFETY: checked non-null above.
        unsafe { *state = std::ptr::null_mut() };
        Ok(fmi2OK)
    })
}

/// # Safety
/// Arguments as in FMI 2.0 `fmi2SerializedFMUstateSize`.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    // SAFETY: as documented.
    unsafe { serialized_fmu_state_size_as::<M>(c, state, size, "fmi2SerializedFMUstateSize") }
}

/// # Safety
/// As [`serialized_fmu_state_size`].
pub(crate) unsafe fn serialized_fmu_state_size_as<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
    f: &'static str,
) -> fmi2Status {
    call::<M>(c, f, allowed::ANY, |_| {
        // SAFETY: as documented.
        let b = unsafe { state_box::<M>(state) }?;
        let bytes = b.snapshot.to_bytes()?;
        // SAFETY: a single writable size_t.
        let out = unsafe { slice_mut(size, 1, "size") }?;
        out[0] = bytes.len();
        Ok(fmi2OK)
    })
}

/// # Safety
/// Arguments as in FMI 2.0 `fmi2SerializeFMUstate`.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    data: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    // SAFETY: as documented.
    unsafe { serialize_fmu_state_as::<M>(c, state, data as *mut u8, size, "fmi2SerializeFMUstate") }
}

/// # Safety
/// As [`serialize_fmu_state`].
pub(crate) unsafe fn serialize_fmu_state_as<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    data: *mut u8,
    size: usize,
    f: &'static str,
) -> fmi2Status {
    call::<M>(c, f, allowed::ANY, |_| {
        // SAFETY: as documented.
        let b = unsafe { state_box::<M>(state) }?;
        let bytes = b.snapshot.to_bytes()?;
        if size < bytes.len() {
            return Err(Fail::Failed(format!(
                "{f}: buffer of {size} bytes is smaller than the {} needed",
                bytes.len()
            )));
        }
        // SAFETY: `size` writable bytes, per FMI.
        let out = unsafe { slice_mut(data, size, "serializedState") }?;
        out[..bytes.len()].copy_from_slice(&bytes);
        Ok(fmi2OK)
    })
}

/// # Safety
/// Arguments as in FMI 2.0 `fmi2DeSerializeFMUstate`.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    data: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    // SAFETY: as documented.
    unsafe {
        deserialize_fmu_state_as::<M>(c, data as *const u8, size, state, "fmi2DeSerializeFMUstate")
    }
}

/// # Safety
/// As [`deserialize_fmu_state`].
pub(crate) unsafe fn deserialize_fmu_state_as<M: Model>(
    c: fmi2Component,
    data: *const u8,
    size: usize,
    state: *mut fmi2FMUstate,
    f: &'static str,
) -> fmi2Status {
    call::<M>(c, f, allowed::ANY, |_| {
        // SAFETY: `size` readable bytes, per FMI.
        let bytes = unsafe { slice(data, size, "serializedState") }?;
        let snapshot = Snapshot::<M>::from_bytes(bytes, f)?;
        // SAFETY: as documented.
        unsafe { put_state(state, snapshot) }.map(ok)
    })
}

/// # Safety
/// `c` is a component from [`instantiate`].
pub unsafe fn get_directional_derivative<M: Model>(c: fmi2Component) -> fmi2Status {
    unsupported::<M>(
        c,
        "fmi2GetDirectionalDerivative",
        "providesDirectionalDerivative is false",
    )
}

// ---------------------------------------------------------------- co-simulation

/// # Safety
/// Arguments as in FMI 2.0 `fmi2SetRealInputDerivatives`.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    call::<M>(
        c,
        "fmi2SetRealInputDerivatives",
        allowed::INPUT_DERIVATIVES,
        |inst| {
            // SAFETY: n elements each, per FMI.
            let (vrs, orders, vals) = unsafe {
                (
                    slice(vr, n, "vr")?,
                    slice(order, n, "order")?,
                    slice(value, n, "value")?,
                )
            };
            inst.set_input_derivatives(vrs, orders, vals).map(ok)
        },
    )
}

/// # Safety
/// Arguments as in FMI 2.0 `fmi2GetRealOutputDerivatives`.
pub unsafe fn get_real_output_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealOutputDerivatives";
    if M::MAX_OUTPUT_DERIVATIVE_ORDER == 0 {
        return unsupported::<M>(c, F, "maxOutputDerivativeOrder is 0");
    }
    call::<M>(c, F, allowed::OUTPUT_DERIVATIVES, |inst| {
        // SAFETY: n elements each, per FMI.
        let (vrs, orders, out) = unsafe {
            (
                slice(vr, n, "vr")?,
                slice(order, n, "order")?,
                slice_mut(value, n, "value")?,
            )
        };
        inst.output_derivatives(vrs, orders, out).map(ok)
    })
}

/// # Safety
/// `c` is a component from [`instantiate`].
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_fmu_state_prior: fmi2Boolean,
) -> fmi2Status {
    // A model's warning is logged with status fmi2Warning, and the step returns fmi2OK: the
    // step is complete and valid, and OMSimulator (2.1.3) ends a run at any doStep status
    // other than fmi2OK.
    call::<M>(c, "fmi2DoStep", allowed::DO_STEP, |inst| {
        inst.do_step(t, h).map(|()| fmi2OK)
    })
}

/// # Safety
/// `c` is a component from [`instantiate`].
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    unsupported::<M>(c, "fmi2CancelStep", "steps are synchronous, never pending")
}

/// # Safety
/// `c` is a component from [`instantiate`].
pub unsafe fn get_status<M: Model>(c: fmi2Component) -> fmi2Status {
    no_status::<M>(c, "fmi2GetStatus", "steps are synchronous, never pending")
}

/// A status the FMU cannot give: fmi2Discard, as FMI 2.0 asks (a warning in the log).
fn no_status<M: Model>(c: fmi2Component, function: &'static str, why: &'static str) -> fmi2Status {
    call::<M>(c, function, allowed::ANY, move |inst| {
        inst.log_warning(&format!("{function}: no status to give: {why}"));
        Ok(fmi2Discard)
    })
}

/// # Safety
/// Arguments as in FMI 2.0 `fmi2GetRealStatus`.
pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    call::<M>(c, "fmi2GetRealStatus", allowed::STATUS, |inst| {
        if kind != fmi2LastSuccessfulTime {
            return Err(Fail::Failed(format!(
                "fmi2GetRealStatus: status kind {kind} has no Real value"
            )));
        }
        // SAFETY: one writable value.
        unsafe { slice_mut(value, 1, "value") }?[0] = inst.time();
        Ok(fmi2OK)
    })
}

/// # Safety
/// `c` is a component from [`instantiate`].
pub unsafe fn get_integer_status<M: Model>(c: fmi2Component) -> fmi2Status {
    no_status::<M>(
        c,
        "fmi2GetIntegerStatus",
        "no status kind has an Integer value",
    )
}

/// # Safety
/// Arguments as in FMI 2.0 `fmi2GetBooleanStatus`.
pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    call::<M>(c, "fmi2GetBooleanStatus", allowed::STATUS, |_| {
        if kind != fmi2Terminated {
            return Err(Fail::Failed(format!(
                "fmi2GetBooleanStatus: status kind {kind} has no Boolean value"
            )));
        }
        // The model never asks to end the simulation.
        // SAFETY: one writable value.
        unsafe { slice_mut(value, 1, "value") }?[0] = fmi2False;
        Ok(fmi2OK)
    })
}

/// # Safety
/// `c` is a component from [`instantiate`].
pub unsafe fn get_string_status<M: Model>(c: fmi2Component) -> fmi2Status {
    no_status::<M>(
        c,
        "fmi2GetStringStatus",
        "steps are synchronous, never pending",
    )
}

/// A text for packaging tools (`fmuSrcModelDescription`, `fmuSrcDocumentation`), made once;
/// null if making it panics, since a panic must not unwind into the C caller. The panic still
/// reaches the process's hook, which tells the packager why.
pub fn packaging_text(text: &'static OnceLock<CString>, make: fn() -> CString) -> *const c_char {
    catch_unwind(|| text.get_or_init(make).as_ptr()).unwrap_or(std::ptr::null())
}

/// The modelDescription.xml of a model, as a C string (for packaging tools).
pub fn model_description_cstring<M: Model>() -> CString {
    CString::new(xml::model_description::<M>()).unwrap_or_default()
}

/// The documentation page of a model, as a C string (for packaging tools).
pub fn documentation_cstring<M: Model>() -> CString {
    CString::new(xml::documentation_html::<M>()).unwrap_or_default()
}

pub type CharPtr = *const c_char;
