//! Random FMI 2.0 or FMI 3.0 call sequences against any co-simulation FMU, judged by an oracle.
//!
//! Each sequence instantiates the FMU and makes up to [`CALLS`] calls drawn from every
//! exported function, in every state, with good and hostile arguments: value references in and
//! out of range, non-finite and extreme values, wrong communication points, steps from zero to
//! very long, FMU states saved, restored, freed twice, serialized and corrupted, and a double
//! free of the instance at the end. The oracle follows the FMI 2.0 co-simulation state machine
//! and the error policy of `fmu-src`:
//! - a call not allowed in the current state returns fmi2Error and changes nothing;
//! - any other fmi2Error puts the instance in the Error state, where only get, FMU-state, reset,
//!   free and logging calls may succeed;
//! - a successful call moves the state as the standard says (and fmi2SetFMUstate to the state
//!   the FMU state was saved in);
//! - Real values read with fmi2OK are finite, and every value read with fmi2OK is in its
//!   declared range (min, max); a corrupted serialized state is never accepted; no call takes
//!   longer than a bound ([`SLOW`] by default); no call reports an internal error (a caught
//!   panic).
//!
//! A violation is recorded with the seed, the sequence and the call, so it can be replayed.

use std::collections::HashMap;
use std::ffi::{c_char, c_int, CString};
use std::ptr::null_mut;
use std::sync::Arc;
use std::time::{Duration, Instant};

use crate::fmu::{Binding, Fmu, FmuStatePtr, Instance};
use crate::Error;

/// The most calls in one sequence.
pub const CALLS: usize = 40;
/// A call slower than this is a violation, unless the caller gives its own bound. CI holds the
/// packaged FMUs to it on 2 loaded cores (slowest measured: 425 ms).
pub const SLOW: Duration = Duration::from_secs(1);

use fmi2::{fmi2Discard as DISCARD, fmi2Error as ERROR, fmi2OK as OK, fmi2Warning as WARNING};
/// fmi2True, for noSetFMUStatePriorCurrentPoint.
const TRUE: fmi2::fmi2Boolean = fmi2::fmi2True;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum St {
    Instantiated,
    Init,
    Step,
    Terminated,
    Error,
}
use St::*;

/// What a run found.
#[derive(Debug, Default, Clone)]
pub struct Report {
    pub sequences: usize,
    pub calls: usize,
    /// The first 50 distinct violations (by what was found), each with where.
    pub violations: Vec<String>,
    /// All violations.
    pub violation_count: usize,
    pub slowest: Duration,
    /// Where the slowest call was made, and which.
    pub slowest_call: String,
    pub corrupted_tried: usize,
    pub corrupted_accepted: usize,
    pub nonfinite_with_ok: usize,
    /// Get calls that returned a value outside its declared range with fmi2OK.
    pub out_of_range_with_ok: usize,
    pub panics: usize,
    /// The bound on one call.
    pub slow: Duration,
}

/// A small deterministic generator (xorshift64*), so that a seed replays a run.
struct Rng(u64);

impl Rng {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        self.0.wrapping_mul(0x2545_f491_4f6c_dd1d)
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }
    fn chance(&mut self, p: f64) -> bool {
        ((self.next() >> 11) as f64 / (1u64 << 53) as f64) < p
    }
    fn pick<T: Copy>(&mut self, xs: &[T]) -> T {
        xs[self.below(xs.len())]
    }
}

/// Runs `sequences` sequences from `seed`; a call slower than `slow` is a violation.
pub fn fuzz(fmu: &Arc<Fmu>, seed: u64, sequences: usize, slow: Duration) -> Result<Report, Error> {
    let mut report = Report {
        slow,
        ..Report::default()
    };
    let mut rng = Rng(seed.wrapping_mul(0x9e37_79b9_7f4a_7c15) | 1);
    for n in 0..sequences {
        sequence(fmu, &mut rng, n, &mut report)?;
        report.sequences += 1;
    }
    Ok(report)
}

/// The declared ranges by function family and value reference: name, min, max.
type Ranges = HashMap<(crate::VarType, u32), Vec<(String, f64, f64)>>;

struct Seq<'a> {
    inst: Instance,
    st: St,
    time: f64,
    /// Live FMU states and the instance state each was saved in.
    states: Vec<(FmuStatePtr, St, f64)>,
    /// Pointers already freed, to hand back as stale ones.
    stale: Vec<FmuStatePtr>,
    serialized: Option<(Vec<c_char>, St, f64)>,
    report: &'a mut Report,
    label: String,
    ranges: Ranges,
}

impl Seq<'_> {
    fn violation(&mut self, what: String) {
        self.report.violation_count += 1;
        let seen = |v: &String| v.split_once(": ").is_some_and(|(_, w)| w == what);
        if self.report.violations.len() < 50 && !self.report.violations.iter().any(seen) {
            self.report
                .violations
                .push(format!("{}: {what}", self.label));
        }
    }

    /// A violation for each value read with fmi2OK outside its declared range.
    fn check_ranges(&mut self, name: &str, ty: crate::VarType, vrs: &[u32], xs: &[f64]) {
        let mut outside = Vec::new();
        for (vr, &x) in vrs.iter().zip(xs) {
            for (var, lo, hi) in self.ranges.get(&(ty, *vr)).into_iter().flatten() {
                // A value not finite is reported on its own.
                if x.is_finite() && (x < *lo || x > *hi) {
                    outside.push(format!("{var} = {x} outside [{lo}, {hi}]"));
                }
            }
        }
        if !outside.is_empty() {
            self.report.out_of_range_with_ok += 1;
            self.violation(format!(
                "{name} returned {} with fmi2OK",
                outside.join(", ")
            ));
        }
    }

    /// Times a call and applies the oracle: `allowed` in the current state, `unsupported`
    /// functions that are always refused, and `ok_to` the state after a success.
    fn call(
        &mut self,
        name: &str,
        allowed: &[St],
        ok_to: Option<St>,
        f: impl FnOnce() -> fmi2::fmi2Status,
    ) -> fmi2::fmi2Status {
        let start = Instant::now();
        let status = f();
        let took = start.elapsed();
        if std::env::var_os("FMI_FUZZ_TRACE").is_some() {
            eprintln!("{}: {name} in {:?} -> {status}", self.label, self.st);
        }
        self.report.calls += 1;
        if took > self.report.slowest {
            self.report.slowest = took;
            self.report.slowest_call = format!("{}: {name} in state {:?}", self.label, self.st);
        }
        if took > self.report.slow {
            self.violation(format!("{name} took {took:?}"));
        }
        if !allowed.contains(&self.st) {
            if status != ERROR {
                self.violation(format!(
                    "{name} in state {:?} returned {status}, not fmi2Error",
                    self.st
                ));
            }
            return status;
        }
        match status {
            ERROR => self.st = Error,
            OK | WARNING | DISCARD => {
                if let Some(to) = ok_to {
                    self.st = to;
                }
            }
            other => self.violation(format!("{name} returned status {other}")),
        }
        status
    }
}

const ANY: &[St] = &[Instantiated, Init, Step, Terminated, Error];
const GET: &[St] = &[Init, Step, Terminated, Error];
const SET: &[St] = &[Instantiated, Init, Step];
const DERIV: &[St] = &[Init, Step];

/// The raw functions a sequence calls: FMI 2.0's, or FMI 3.0's in their place (FMI 3.0 sets
/// the experiment on entering initialization mode; its unsupported functions stand where FMI
/// 2.0's are).
#[derive(Clone, Copy)]
enum Raw<'a> {
    V2(&'a crate::fmu::Api),
    V3(&'a crate::api3::Api3),
}

type C = *mut std::ffi::c_void;

impl Raw<'_> {
    fn name(self, fmi2: &'static str, fmi3: &'static str) -> &'static str {
        match self {
            Raw::V2(_) => fmi2,
            Raw::V3(_) => fmi3,
        }
    }

    /// # Safety
    /// `c` is a live instance of this API; `cats` valid strings.
    unsafe fn set_debug_logging(self, c: C, cats: &[*const c_char]) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.set_debug_logging)(c, 1, cats.len(), cats.as_ptr()),
                Raw::V3(a) => (a.set_debug_logging)(c, 1, cats.len(), cats.as_ptr()),
            }
        }
    }

    /// FMI 2.0's fmi2SetupExperiment; FMI 3.0's fmi3EnterInitializationMode with the times.
    ///
    /// # Safety
    /// `c` is a live instance of this API.
    unsafe fn setup(self, c: C, start: f64, has_stop: bool, stop: f64) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.setup_experiment)(c, 0, 0.0, start, has_stop as c_int, stop),
                Raw::V3(a) => (a.enter_initialization_mode)(c, 0, 0.0, start, has_stop as u8, stop),
            }
        }
    }

    /// # Safety
    /// As above.
    unsafe fn enter(self, c: C) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.enter_initialization_mode)(c),
                Raw::V3(a) => (a.enter_initialization_mode)(c, 0, 0.0, 0.0, 0, 0.0),
            }
        }
    }

    /// # Safety
    /// As above.
    unsafe fn exit(self, c: C) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.exit_initialization_mode)(c),
                Raw::V3(a) => (a.exit_initialization_mode)(c),
            }
        }
    }

    /// A step; FMI 3.0's flags must say no event, no termination, no early return.
    ///
    /// # Safety
    /// As above.
    unsafe fn do_step(self, c: C, t: f64, h: f64, flags: &mut (u8, u8, u8, f64)) -> c_int {
        // SAFETY: as documented; writable flags.
        unsafe {
            match self {
                Raw::V2(a) => (a.do_step)(c, t, h, TRUE),
                Raw::V3(a) => (a.do_step)(
                    c,
                    t,
                    h,
                    1,
                    &mut flags.0,
                    &mut flags.1,
                    &mut flags.2,
                    &mut flags.3,
                ),
            }
        }
    }

    /// # Safety
    /// As above; `vr` and `out` of one length.
    unsafe fn get_real(self, c: C, vr: &[u32], out: &mut [f64]) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.get_real)(c, vr.as_ptr(), vr.len(), out.as_mut_ptr()),
                Raw::V3(a) => {
                    (a.get_float64)(c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), out.len())
                }
            }
        }
    }

    /// # Safety
    /// As above.
    unsafe fn set_real(self, c: C, vr: &[u32], x: &[f64]) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.set_real)(c, vr.as_ptr(), vr.len(), x.as_ptr()),
                Raw::V3(a) => (a.set_float64)(c, vr.as_ptr(), vr.len(), x.as_ptr(), x.len()),
            }
        }
    }

    /// # Safety
    /// As above.
    unsafe fn set_integer(self, c: C, vr: &[u32], x: &[c_int]) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.set_integer)(c, vr.as_ptr(), vr.len(), x.as_ptr()),
                Raw::V3(a) => (a.set_int32)(c, vr.as_ptr(), vr.len(), x.as_ptr(), x.len()),
            }
        }
    }

    /// # Safety
    /// As above.
    unsafe fn get_integer(self, c: C, vr: &[u32], out: &mut [c_int]) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.get_integer)(c, vr.as_ptr(), vr.len(), out.as_mut_ptr()),
                Raw::V3(a) => (a.get_int32)(c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), out.len()),
            }
        }
    }

    /// # Safety
    /// As above.
    unsafe fn get_state(self, c: C, p: &mut FmuStatePtr) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.get_fmu_state)(c, p),
                Raw::V3(a) => (a.get_fmu_state)(c, p),
            }
        }
    }

    /// # Safety
    /// As above; `p` a state (live or stale).
    unsafe fn set_state(self, c: C, p: FmuStatePtr) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.set_fmu_state)(c, p),
                Raw::V3(a) => (a.set_fmu_state)(c, p),
            }
        }
    }

    /// # Safety
    /// As above.
    unsafe fn free_state(self, c: C, p: &mut FmuStatePtr) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.free_fmu_state)(c, p),
                Raw::V3(a) => (a.free_fmu_state)(c, p),
            }
        }
    }

    /// # Safety
    /// As above.
    unsafe fn state_size(self, c: C, p: FmuStatePtr, size: &mut usize) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.serialized_fmu_state_size)(c, p, size),
                Raw::V3(a) => (a.serialized_fmu_state_size)(c, p, size),
            }
        }
    }

    /// # Safety
    /// As above; `buf` writable.
    unsafe fn serialize(self, c: C, p: FmuStatePtr, buf: &mut [c_char]) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.serialize_fmu_state)(c, p, buf.as_mut_ptr(), buf.len()),
                Raw::V3(a) => (a.serialize_fmu_state)(c, p, buf.as_mut_ptr() as *mut u8, buf.len()),
            }
        }
    }

    /// # Safety
    /// As above.
    unsafe fn deserialize(self, c: C, buf: &[c_char], p: &mut FmuStatePtr) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.deserialize_fmu_state)(c, buf.as_ptr(), buf.len(), p),
                Raw::V3(a) => (a.deserialize_fmu_state)(c, buf.as_ptr() as *const u8, buf.len(), p),
            }
        }
    }

    /// # Safety
    /// As above.
    unsafe fn terminate(self, c: C) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.terminate)(c),
                Raw::V3(a) => (a.terminate)(c),
            }
        }
    }

    /// # Safety
    /// As above.
    unsafe fn reset(self, c: C) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.reset)(c),
                Raw::V3(a) => (a.reset)(c),
            }
        }
    }

    /// A function the FMU does not support in its place: FMI 2.0's fmi2CancelStep
    /// (`which` 0) or fmi2GetStatus (1); FMI 3.0's fmi3EnterEventMode or fmi3EnterStepMode.
    ///
    /// # Safety
    /// As above.
    unsafe fn unsupported(self, c: C, which: usize) -> c_int {
        // SAFETY: as documented; fmi2GetStatus's value is not given.
        unsafe {
            match (self, which) {
                (Raw::V2(a), 0) => (a.cancel_step)(c),
                (Raw::V2(a), _) => (a.get_status)(c, 0, null_mut()),
                (Raw::V3(a), 0) => (a.enter_event_mode)(c),
                (Raw::V3(a), _) => (a.enter_step_mode)(c),
            }
        }
    }

    /// FMI 2.0's fmi2SetRealInputDerivatives; FMI 3.0 has none, and fmi3GetFloat32 of a
    /// Float64 variable stands in its place (a wrong type: it must fail).
    ///
    /// # Safety
    /// As above.
    unsafe fn derivative_or_wrong_type(
        self,
        c: C,
        vr: &[u32],
        order: &[c_int],
        x: &[f64],
    ) -> c_int {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.set_real_input_derivatives)(
                    c,
                    vr.as_ptr(),
                    vr.len(),
                    order.as_ptr(),
                    x.as_ptr(),
                ),
                Raw::V3(a) => {
                    let mut out = vec![0f32; vr.len()];
                    (a.get_float32)(c, vr.as_ptr(), vr.len(), out.as_mut_ptr(), out.len())
                }
            }
        }
    }

    /// # Safety
    /// `c` is a live instance (or one freed already: the FMU must recognize it).
    unsafe fn free_instance(self, c: C) {
        // SAFETY: as documented.
        unsafe {
            match self {
                Raw::V2(a) => (a.free_instance)(c),
                Raw::V3(a) => (a.free_instance)(c),
            }
        }
    }
}

fn sequence(fmu: &Arc<Fmu>, rng: &mut Rng, n: usize, report: &mut Report) -> Result<(), Error> {
    let inst = Instance::new(fmu, "fuzz", false)?;
    let md = fmu.description.clone();
    let reals: Vec<u32> = md
        .variables
        .iter()
        .filter(|v| v.ty == crate::VarType::Real)
        .map(|v| v.value_reference)
        .collect();
    let outputs: Vec<u32> = md.outputs().map(|v| v.value_reference).collect();
    let inputs: Vec<u32> = md
        .variables
        .iter()
        .filter(|v| v.causality == fmi2::Causality::Input && v.ty == crate::VarType::Real)
        .map(|v| v.value_reference)
        .collect();
    let integers: Vec<u32> = md
        .variables
        .iter()
        .filter(|v| v.ty == crate::VarType::Integer)
        .map(|v| v.value_reference)
        .collect();
    let mut ranges = Ranges::new();
    for v in md
        .variables
        .iter()
        .filter(|v| v.min.is_some() || v.max.is_some())
    {
        ranges
            .entry((v.ty.api(), v.value_reference))
            .or_default()
            .push((
                v.name.clone(),
                v.min.unwrap_or(f64::NEG_INFINITY),
                v.max.unwrap_or(f64::INFINITY),
            ));
    }
    let mut s = Seq {
        inst,
        st: Instantiated,
        time: 0.0,
        states: Vec::new(),
        stale: Vec::new(),
        serialized: None,
        report,
        label: format!("sequence {n}"),
        ranges,
    };
    let raw = match &fmu.binding {
        Binding::Fmi2(a) => Raw::V2(a),
        Binding::Fmi3(a) => Raw::V3(a),
    };
    let fmi3 = matches!(raw, Raw::V3(_));
    let c = s.inst.handle();
    let errors_on = CString::new("logStatusError").expect("no NUL");
    let cats = [errors_on.as_ptr()];
    // SAFETY: a live component and one valid category string.
    s.call(
        raw.name("fmi2SetDebugLogging", "fmi3SetDebugLogging"),
        ANY,
        None,
        || unsafe { raw.set_debug_logging(c, &cats) },
    );
    let values = [
        0.0,
        1e-3,
        -0.01,
        0.5,
        75.0,
        1e300,
        -1e300,
        f64::NAN,
        f64::INFINITY,
        3e5,
    ];
    let steps = [
        1e-3,
        1e-3,
        1e-3,
        1e-2,
        0.1,
        1.0,
        1e3,
        1e6,
        0.0,
        -1e-3,
        f64::NAN,
        1e-9,
    ];
    let reference = |rng: &mut Rng, pool: &[u32]| -> u32 {
        if pool.is_empty() || rng.chance(0.04) {
            rng.pick(&[u32::MAX, 1_000_000, md.variables.len() as u32])
        } else {
            rng.pick(pool)
        }
    };
    if rng.chance(0.7) {
        // Most sequences start as a master would, to reach step mode with something to break.
        s.label = format!("sequence {n}, start");
        if !fmi3 {
            // SAFETY: a live component.
            s.call("fmi2SetupExperiment", &[Instantiated], None, || unsafe {
                raw.setup(c, 0.0, false, 0.0)
            });
        }
        // SAFETY: a live component.
        s.call(
            raw.name("fmi2EnterInitializationMode", "fmi3EnterInitializationMode"),
            &[Instantiated],
            Some(Init),
            || unsafe { raw.enter(c) },
        );
        // SAFETY: a live component.
        s.call(
            raw.name("fmi2ExitInitializationMode", "fmi3ExitInitializationMode"),
            &[Init],
            Some(Step),
            || unsafe { raw.exit(c) },
        );
    }
    for k in 0..CALLS {
        s.label = format!("sequence {n}, call {k}");
        let choice = if s.st == Error && rng.chance(0.3) {
            21 // a reset, below
        } else if s.st == Step && rng.chance(0.3) {
            4 // a step
        } else {
            rng.below(20)
        };
        match choice {
            0 => {
                let start = rng.pick(&[0.0, 0.0, 0.0, 1.0, -1.0, 1e300, f64::NAN]);
                let stop = rng.pick(&[0.0, 10.0, 1e9, -5.0]);
                let has_stop = rng.chance(0.5);
                // FMI 3.0 sets the experiment on entering initialization mode.
                let ok = (s.st == Instantiated).then_some(if fmi3 { Init } else { Instantiated });
                let name = raw.name("fmi2SetupExperiment", "fmi3EnterInitializationMode");
                let status = s.call(name, &[Instantiated], ok, || unsafe {
                    // SAFETY: a live component; plain values.
                    raw.setup(c, start, has_stop, stop)
                });
                if status == OK {
                    s.time = start;
                }
            }
            1 => {
                // SAFETY: a live component.
                let status = s.call(
                    raw.name("fmi2EnterInitializationMode", "fmi3EnterInitializationMode"),
                    &[Instantiated],
                    Some(Init),
                    || unsafe { raw.enter(c) },
                );
                if fmi3 && status == OK {
                    s.time = 0.0;
                }
            }
            2 | 3 => {
                // SAFETY: a live component.
                s.call(
                    raw.name("fmi2ExitInitializationMode", "fmi3ExitInitializationMode"),
                    &[Init],
                    Some(Step),
                    || unsafe { raw.exit(c) },
                );
            }
            4..=7 => {
                let h = if rng.chance(0.7) {
                    1e-3
                } else {
                    rng.pick(&steps)
                };
                let t = if rng.chance(0.9) {
                    s.time
                } else {
                    s.time + 0.5
                };
                let mut flags = (9, 9, 9, f64::NAN);
                let was = s.st;
                let name = raw.name("fmi2DoStep", "fmi3DoStep");
                let status = s.call(name, &[Step], Some(Step), || unsafe {
                    // SAFETY: a live component and writable flags.
                    raw.do_step(c, t, h, &mut flags)
                });
                if status == OK {
                    s.time = t + h;
                }
                if fmi3 && was == Step {
                    // Never an event, an end or an early return; the time reached, if any.
                    let reached = if status == OK { t + h } else { s.time };
                    if flags.0 != 0 || flags.1 != 0 || flags.2 != 0 {
                        s.violation(format!("fmi3DoStep set the flags {flags:?}"));
                    } else if status == OK && flags.3 != reached {
                        s.violation(format!(
                            "fmi3DoStep to {reached} gave lastSuccessfulTime {}",
                            flags.3
                        ));
                    }
                }
            }
            8 | 9 => {
                let pool = if rng.chance(0.7) { &outputs } else { &reals };
                let vr = [reference(rng, pool), reference(rng, pool)];
                let mut out = [0.0; 2];
                // SAFETY: two value references and two writable values.
                let name = raw.name("fmi2GetReal", "fmi3GetFloat64");
                let status = s.call(name, GET, None, || unsafe {
                    raw.get_real(c, &vr, &mut out)
                });
                if status == OK && out.iter().any(|x| !x.is_finite()) {
                    s.report.nonfinite_with_ok += 1;
                    let ok = raw.name("fmi2OK", "fmi3OK");
                    s.violation(format!("{name} {vr:?} returned {out:?} with {ok}"));
                }
                if status == OK {
                    s.check_ranges(name, crate::VarType::Real, &vr, &out);
                }
            }
            10 | 11 => {
                let pool = if rng.chance(0.6) { &inputs } else { &reals };
                let vr = [reference(rng, pool)];
                let x = [if rng.chance(0.5) {
                    rng.pick(&values)
                } else {
                    0.0
                }];
                // SAFETY: one value reference and one value.
                s.call(
                    raw.name("fmi2SetReal", "fmi3SetFloat64"),
                    SET,
                    None,
                    || unsafe { raw.set_real(c, &vr, &x) },
                );
            }
            12 => {
                let vr = [reference(rng, &integers)];
                let x = [rng.pick(&[1, 2, 3, 5, 9, 0, -1, 1000, c_int::MAX])];
                // SAFETY: one value reference and one value.
                s.call(
                    raw.name("fmi2SetInteger", "fmi3SetInt32"),
                    SET,
                    None,
                    || unsafe { raw.set_integer(c, &vr, &x) },
                );
            }
            13 => {
                let vr = [reference(rng, if fmi3 { &reals } else { &inputs })];
                let order = [rng.pick(&[1, 2, 3, 0])];
                let x = [rng.pick(&values)];
                let (name, states) = if fmi3 {
                    ("fmi3GetFloat32", GET)
                } else {
                    ("fmi2SetRealInputDerivatives", DERIV)
                };
                // SAFETY: one of each.
                let status = s.call(name, states, None, || unsafe {
                    raw.derivative_or_wrong_type(c, &vr, &order, &x)
                });
                if fmi3 && status != ERROR {
                    s.violation(format!("fmi3GetFloat32 of {vr:?} returned {status}"));
                }
            }
            14 => {
                let mut p: FmuStatePtr = null_mut();
                let (st, time) = (s.st, s.time);
                // SAFETY: a writable state pointer.
                let name = raw.name("fmi2GetFMUstate", "fmi3GetFMUState");
                let status = s.call(name, ANY, None, || unsafe { raw.get_state(c, &mut p) });
                if status == OK && !p.is_null() {
                    s.states.push((p, st, time));
                }
            }
            15 => {
                if s.states.is_empty() {
                    continue;
                }
                let (p, st, time) = s.states[rng.below(s.states.len())];
                // SAFETY: a live state of this instance.
                let name = raw.name("fmi2SetFMUstate", "fmi3SetFMUState");
                let status = s.call(name, ANY, None, || unsafe { raw.set_state(c, p) });
                if status == OK {
                    s.st = st;
                    s.time = time;
                }
            }
            16 => {
                // Free a live state, or hand back a stale one (which must be refused).
                let stale = !s.stale.is_empty() && rng.chance(0.3);
                let mut p = if stale {
                    s.stale[rng.below(s.stale.len())]
                } else if let Some((p, _, _)) = s.states.pop() {
                    p
                } else {
                    continue;
                };
                let keep = p;
                let before = s.st;
                // SAFETY: a live state, or a stale pointer the FMU must recognize.
                let name = raw.name("fmi2FreeFMUstate", "fmi3FreeFMUState");
                let status = s.call(name, ANY, None, || unsafe { raw.free_state(c, &mut p) });
                if stale {
                    if status != ERROR {
                        s.violation("a stale FMU state was freed again".into());
                    }
                    // Refused without the Error latch: the host's mistake leaves the instance
                    // as it was.
                    s.st = before;
                }
                if !stale {
                    s.stale.push(keep);
                }
            }
            17 => {
                let Some(&(p, st, time)) = s.states.last() else {
                    continue;
                };
                let mut size = 0usize;
                // SAFETY: a live state and a writable size.
                let name = raw.name("fmi2SerializedFMUstateSize", "fmi3SerializedFMUStateSize");
                let status = s.call(name, ANY, None, || unsafe {
                    raw.state_size(c, p, &mut size)
                });
                if status != OK || size > 1 << 24 {
                    continue;
                }
                let mut buf = vec![0 as c_char; size];
                // SAFETY: `size` writable bytes.
                let name = raw.name("fmi2SerializeFMUstate", "fmi3SerializeFMUState");
                let status = s.call(name, ANY, None, || unsafe { raw.serialize(c, p, &mut buf) });
                if status == OK {
                    s.serialized = Some((buf, st, time));
                }
            }
            18 => {
                let Some((mut buf, st, time)) = s.serialized.clone() else {
                    continue;
                };
                let corrupt = rng.chance(0.7) && !buf.is_empty();
                if corrupt {
                    for _ in 0..1 + rng.below(4) {
                        let i = rng.below(buf.len());
                        buf[i] ^= (1 + rng.below(255)) as c_char;
                    }
                    if rng.chance(0.2) {
                        buf.push(7);
                    }
                }
                let mut p: FmuStatePtr = null_mut();
                // SAFETY: `buf` is valid for its length; a writable state pointer.
                let name = raw.name("fmi2DeSerializeFMUstate", "fmi3DeserializeFMUState");
                let status = s.call(name, ANY, None, || unsafe {
                    raw.deserialize(c, &buf, &mut p)
                });
                if corrupt {
                    s.report.corrupted_tried += 1;
                    if status == OK {
                        s.report.corrupted_accepted += 1;
                        s.violation("a corrupted serialized state was accepted".into());
                    }
                }
                if status == OK && !p.is_null() {
                    s.states.push((p, st, time));
                }
            }
            _ => match if choice == 21 { 1 } else { rng.below(5) } {
                0 => {
                    // SAFETY: a live component.
                    let name = raw.name("fmi2Terminate", "fmi3Terminate");
                    s.call(name, &[Step], Some(Terminated), || unsafe {
                        raw.terminate(c)
                    });
                }
                1 => {
                    // SAFETY: a live component.
                    let name = raw.name("fmi2Reset", "fmi3Reset");
                    let status = s.call(name, ANY, Some(Instantiated), || unsafe { raw.reset(c) });
                    if status == OK {
                        s.time = 0.0;
                    }
                }
                2 => {
                    // SAFETY: a live component.
                    let status = unsafe { raw.unsupported(c, 0) };
                    s.report.calls += 1;
                    let name = raw.name("fmi2CancelStep", "fmi3EnterEventMode");
                    if status != ERROR {
                        s.violation(format!("{name} is unsupported but did not return Error"));
                    }
                }
                3 => {
                    // SAFETY: a live component.
                    let status = unsafe { raw.unsupported(c, 1) };
                    s.report.calls += 1;
                    let name = raw.name("fmi2GetStatus", "fmi3EnterStepMode");
                    if status != ERROR && (fmi3 || status != DISCARD) {
                        s.violation(format!("{name} returned {status}"));
                    }
                }
                _ => {
                    let pool = if rng.chance(0.6) { &integers } else { &reals };
                    let vr = [reference(rng, pool)];
                    let mut out = [0 as c_int];
                    // SAFETY: one of each.
                    let name = raw.name("fmi2GetInteger", "fmi3GetInt32");
                    let status = s.call(name, GET, None, || unsafe {
                        raw.get_integer(c, &vr, &mut out)
                    });
                    if status == OK {
                        let x = [out[0] as f64];
                        s.check_ranges(name, crate::VarType::Integer, &vr, &x);
                    }
                }
            },
        }
    }
    for (mut p, _, _) in std::mem::take(&mut s.states) {
        // SAFETY: live states of this instance, freed once.
        unsafe { raw.free_state(c, &mut p) };
    }
    s.report.panics += s
        .inst
        .messages()
        .iter()
        .filter(|m| m.message.contains("internal error"))
        .count();
    if rng.chance(0.2) {
        // A double free: here, and again when the Instance is dropped.
        // SAFETY: the FMU must recognize the second free of the same pointer.
        unsafe { raw.free_instance(c) };
    }
    Ok(())
}
