//! The generic instance around a [`Model`]: time, variable values, get and set, stepping.
//! Nothing here is unsafe; pointers are handled in [`crate::abi`].

use std::ffi::CString;

use crate::ffi::*;
use crate::identity::guid_tag;
use crate::logging::{Logger, Sink, CAT_ERROR, CAT_WARNING};
use crate::model::{short, Model};
use crate::snapshot::Snapshot;
use crate::state::{failed, Allowed, CallResult, State, State::*};
use crate::variables::{Causality, Store, Value, VarType, Variability, Variable, Vr};

/// What get and set check of a variable, found once per instance from the variable table so
/// that a call does not interpret the table for every value.
#[derive(Debug, Clone, Copy)]
struct Meta {
    ty: VarType,
    before_init: bool,
    in_step: bool,
    input: bool,
    output: bool,
    /// The declared range (infinite where none is declared).
    lo: f64,
    hi: f64,
}

impl Meta {
    fn of(v: &Variable) -> Meta {
        Meta {
            ty: v.ty,
            before_init: v.settable_before_init(),
            in_step: v.settable_in_step(),
            input: v.causality == Causality::Input,
            output: v.causality == Causality::Output,
            lo: v.min.unwrap_or(f64::NEG_INFINITY),
            hi: v.max.unwrap_or(f64::INFINITY),
        }
    }
}

/// Which FMI a host drives an instance through: the messages name its functions.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Api {
    Fmi2,
    Fmi3,
}

impl Api {
    /// The C name of function `base` (e.g. "DoStep") in this API.
    pub fn name(self, base: &str) -> String {
        match self {
            Api::Fmi2 => format!("fmi2{base}"),
            Api::Fmi3 => format!("fmi3{base}"),
        }
    }

    /// A variable type as this API names it.
    pub fn type_name(self, ty: VarType) -> &'static str {
        match self {
            Api::Fmi2 => ty.xml_name(),
            Api::Fmi3 => ty.fmi3_name(),
        }
    }

    fn do_step(self) -> &'static str {
        match self {
            Api::Fmi2 => "fmi2DoStep",
            Api::Fmi3 => "fmi3DoStep",
        }
    }

    /// The function that sets the start and stop times.
    fn experiment(self) -> &'static str {
        match self {
            Api::Fmi2 => "fmi2SetupExperiment",
            Api::Fmi3 => "fmi3EnterInitializationMode",
        }
    }
}

/// Relative tolerance on the communication point a master passes to fmi2DoStep.
pub const TIME_TOLERANCE: f64 = 1e-9;

pub struct Instance<M: Model> {
    pub(crate) magic: u64,
    logger: Logger,
    api: Api,
    pub(crate) state: State,
    time: f64,
    start_time: f64,
    stop_time: Option<f64>,
    /// Parameters or inputs changed in initialization mode since the model last initialized.
    init_pending: bool,
    /// Inputs changed (or time moved) in step mode since the model last calculated.
    outputs_stale: bool,
    store: Store,
    model: M,
    /// Keeps the strings fmi2GetString returned alive until the next call.
    pub(crate) string_out: Vec<CString>,
    /// The Real outputs (checked after every step) and Real inputs (whose derivatives a step
    /// consumes), found once so that a step does not walk the whole variable table.
    real_outputs: Vec<usize>,
    real_inputs: Vec<Vr>,
    /// Some input derivative was set since the last step.
    derivatives_set: bool,
    /// A master passed derivatives of a discrete input (OMSimulator's input extrapolation
    /// does for every Real input); said once.
    discrete_derivatives_warned: bool,
    meta: Vec<Meta>,
    /// Some output depends directly on an input: only then can a calculation change outputs.
    feedthrough: bool,
}

pub(crate) const INSTANCE_MAGIC: u64 = 0x5345_4154_5349_4d31;

impl<M: Model> Instance<M> {
    pub fn new(name: &str, callbacks: fmi2CallbackFunctions, logging_on: bool) -> Self {
        Self::with_sink(name, Sink::Fmi2(callbacks), logging_on)
    }

    /// An instance whose messages go to `sink` (FMI 2.0 callbacks or FMI 3.0's log callback).
    pub fn with_sink(name: &str, sink: Sink, logging_on: bool) -> Self {
        let store = Store::from_table(M::variables());
        let model = M::new(&store);
        Instance {
            magic: INSTANCE_MAGIC,
            api: match sink {
                Sink::Fmi2(_) => Api::Fmi2,
                Sink::Fmi3 { .. } => Api::Fmi3,
            },
            logger: Logger::new(name, sink, logging_on),
            state: Instantiated,
            time: 0.0,
            start_time: 0.0,
            stop_time: None,
            init_pending: true,
            outputs_stale: false,
            store,
            model,
            string_out: Vec::new(),
            real_outputs: M::variables()
                .iter()
                .filter(|v| v.causality == Causality::Output && v.ty == VarType::Real)
                .map(|v| v.vr.index())
                .collect(),
            real_inputs: M::variables()
                .iter()
                .filter(|v| v.causality == Causality::Input && v.ty == VarType::Real)
                .map(|v| v.vr)
                .collect(),
            derivatives_set: false,
            discrete_derivatives_warned: false,
            meta: M::variables().iter().map(Meta::of).collect(),
            feedthrough: M::variables().iter().any(|v| {
                v.causality == Causality::Output && v.dependencies.is_none_or(|d| !d.is_empty())
            }),
        }
    }

    pub fn state(&self) -> State {
        self.state
    }
    pub fn api(&self) -> Api {
        self.api
    }
    pub fn time(&self) -> f64 {
        self.time
    }
    pub fn store(&self) -> &Store {
        &self.store
    }

    // ---- logging ----

    pub fn log_error(&self, msg: &str) {
        self.logger.log(fmi2Error, CAT_ERROR, msg);
    }

    pub fn log_warning(&self, msg: &str) {
        self.logger.log(fmi2Warning, CAT_WARNING, msg);
    }

    pub fn log_call(&self, msg: impl FnOnce() -> String) {
        self.logger.call(msg);
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> CallResult {
        self.logger
            .set_debug_logging(on, categories)
            .or_else(failed)
    }

    /// Applies the state machine: refuses a call in a state where it is not allowed.
    pub fn check_state(&self, function: &str, allowed: Allowed) -> CallResult {
        self.state.check(function, allowed)
    }

    pub fn latch_error(&mut self) {
        self.state = Error;
    }

    // ---- life cycle ----

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> CallResult {
        if !start.is_finite() {
            return failed(format!("startTime {start} is not finite"));
        }
        if let Some(stop) = stop {
            if !(stop.is_finite() && stop >= start) {
                return failed(format!(
                    "stopTime {stop} is not a finite time after startTime {start}"
                ));
            }
        }
        let (first, last) = M::START_TIMES;
        if !(first..=last).contains(&start) {
            return failed(format!(
                "{}: startTime {} s is outside the start times this FMU serves, {first} to \
                 {last} s",
                self.api.experiment(),
                short(start)
            ));
        }
        M::check_experiment(start, stop)
            .or_else(|e| failed(format!("{}: {e}", self.api.experiment())))?;
        self.start_time = start;
        self.time = start;
        self.stop_time = stop;
        Ok(())
    }

    pub fn enter_initialization_mode(&mut self) -> CallResult {
        self.state = InitializationMode;
        self.init_pending = true;
        Ok(())
    }

    fn initialize_if_pending(&mut self) -> CallResult {
        if self.init_pending {
            self.model
                .initialize(&mut self.store, self.start_time)
                .or_else(|e| failed(format!("initialization failed: {e}")))?;
            self.check_outputs(|| "initialization".into())?;
            self.init_pending = false;
        }
        Ok(())
    }

    pub fn exit_initialization_mode(&mut self) -> CallResult {
        self.initialize_if_pending()?;
        self.state = StepComplete;
        self.outputs_stale = false;
        Ok(())
    }

    fn calculate_if_stale(&mut self, function: &str) -> CallResult {
        if self.outputs_stale {
            let t = self.time;
            self.model
                .calculate(&mut self.store, t)
                .or_else(|e| failed(format!("{function} at t = {t}: {e}")))?;
            if self.feedthrough {
                self.check_outputs(|| format!("{function} at t = {t}"))?;
            }
            self.outputs_stale = false;
        }
        Ok(())
    }

    /// Every Real output finite and within its declared range, or an error naming it: the host
    /// never gets an absurd value with fmi2OK.
    /// `when` describes the call; it is formatted only for a failure, off the step path.
    fn check_outputs(&self, when: impl Fn() -> String) -> CallResult {
        for &i in &self.real_outputs {
            let x = self.store.real(Vr(i as u32));
            if in_range(x, self.meta[i].lo, self.meta[i].hi) {
                continue;
            }
            return failed(format!(
                "{}: {}",
                when(),
                out_of_range::<M>(&M::variables()[i], x)
            ));
        }
        Ok(())
    }

    pub fn terminate(&mut self) -> CallResult {
        self.state = Terminated;
        Ok(())
    }

    /// Back to the freshly instantiated instance: start values, time zero. Logging settings stay.
    pub fn reset(&mut self) -> CallResult {
        self.store = Store::from_table(M::variables());
        self.model = M::new(&self.store);
        self.state = Instantiated;
        self.time = 0.0;
        self.start_time = 0.0;
        self.stop_time = None;
        self.init_pending = true;
        self.outputs_stale = false;
        self.derivatives_set = false;
        Ok(())
    }

    // ---- get and set ----

    fn variable(&self, function: &str, vr: u32, ty: VarType) -> CallResult<&'static Variable> {
        match M::variables().get(vr as usize) {
            Some(v) if v.ty == ty => Ok(v),
            Some(v) => failed(format!(
                "{function}: value reference {vr} is {} of type {}, not {}",
                v.name,
                self.api.type_name(v.ty),
                self.api.type_name(ty)
            )),
            None => failed(format!(
                "{function}: unknown value reference {vr} (this model has 0..{})",
                M::variables().len().saturating_sub(1)
            )),
        }
    }

    /// Reads values, initializing the model first where a set in initialization mode requires it.
    pub fn get<T>(
        &mut self,
        function: &str,
        ty: VarType,
        vrs: &[u32],
        out: &mut [T],
        convert: impl Fn(&Value) -> T,
    ) -> CallResult {
        if self.state == InitializationMode {
            self.initialize_if_pending()?;
        }
        if self.state == StepComplete {
            self.calculate_if_stale(function)?;
        }
        for &vr in vrs {
            let m = match self.meta.get(vr as usize) {
                Some(m) if m.ty == ty => m,
                _ => return self.variable(function, vr, ty).map(|_| ()),
            };
            // Outputs were range-checked when computed (initialization, step, calculation),
            // except after a failed step (in the Error state), where they may be what made it
            // fail: never hand those out with fmi2OK.
            if self.state == Error && m.output {
                if let Value::Real(x) = *self.store.value(Vr(vr)) {
                    if !in_range(x, m.lo, m.hi) {
                        return failed(format!(
                            "{function}: output {} = {x} is outside its physical range (the \
                             result of the failed step before)",
                            M::variables()[vr as usize].name
                        ));
                    }
                }
            }
        }
        for (o, &vr) in out.iter_mut().zip(vrs) {
            *o = convert(self.store.value(Vr(vr)));
        }
        Ok(())
    }

    /// Checks every value first, then writes them all: a refused call changes nothing.
    pub fn set(
        &mut self,
        function: &str,
        ty: VarType,
        vrs: &[u32],
        value: impl Fn(usize) -> Value,
    ) -> CallResult {
        for (i, &vr) in vrs.iter().enumerate() {
            let m = match self.meta.get(vr as usize) {
                Some(m) if m.ty == ty => *m,
                _ => return self.variable(function, vr, ty).map(|_| ()),
            };
            let settable = match self.state {
                Instantiated | InitializationMode => m.before_init,
                StepComplete => m.in_step,
                _ => false,
            };
            let x = value(i);
            let fine = settable
                && match x {
                    Value::Real(x) => in_range(x, m.lo, m.hi),
                    Value::Integer(k) => in_range(k as f64, m.lo, m.hi),
                    _ => true,
                };
            if fine {
                continue;
            }
            // The message, off the common path.
            let v = &M::variables()[vr as usize];
            if !settable {
                return failed(format!(
                    "{function}: {} ({} {}) cannot be set in state {:?}",
                    v.name,
                    v.causality.xml_name(),
                    v.variability.xml_name(),
                    self.state
                ));
            }
            check_value(function, v, &x)?;
        }
        for (i, &vr) in vrs.iter().enumerate() {
            self.store.set_value(Vr(vr), value(i));
            if self.meta[vr as usize].input {
                self.store.clear_input_derivatives(Vr(vr));
            }
        }
        if !vrs.is_empty() {
            if self.state == InitializationMode || self.state == Instantiated {
                self.init_pending = true;
            } else {
                self.outputs_stale = true;
            }
        }
        Ok(())
    }

    pub fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> CallResult {
        const F: &str = "fmi2SetRealInputDerivatives";
        let mut discrete: Option<&'static str> = None;
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            let v = self.variable(F, vr, VarType::Real)?;
            if v.causality != Causality::Input {
                return failed(format!("{F}: {} is not a continuous input", v.name));
            }
            if v.variability == Variability::Discrete {
                // A discrete input holds between events: its derivative has no meaning, and a
                // master that extrapolates every Real input must not break the FMU over it.
                discrete.get_or_insert(v.name);
                continue;
            }
            if v.variability != Variability::Continuous {
                return failed(format!("{F}: {} is not a continuous input", v.name));
            }
            if !(1..=2).contains(&order) {
                return failed(format!(
                    "{F}: derivative order {order} of {} is not supported (1 or 2)",
                    v.name
                ));
            }
            if !x.is_finite() {
                return failed(format!(
                    "{F}: derivative {order} of {} is {x}, not finite",
                    v.name
                ));
            }
        }
        if let Some(name) = discrete.filter(|_| !self.discrete_derivatives_warned) {
            self.discrete_derivatives_warned = true;
            self.log_warning(&format!(
                "{F}: {name} is a discrete input (it holds between events); its derivatives \
                 are ignored, here and from now on"
            ));
        }
        let mut any = false;
        for ((&vr, &order), &x) in vrs.iter().zip(orders).zip(values) {
            if M::variables()[vr as usize].variability == Variability::Discrete {
                continue;
            }
            self.store.set_input_derivative(Vr(vr), order as usize, x);
            any = true;
        }
        self.derivatives_set |= any;
        Ok(())
    }

    pub fn output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> CallResult {
        let f = match self.api {
            Api::Fmi2 => "fmi2GetRealOutputDerivatives",
            Api::Fmi3 => "fmi3GetOutputDerivatives",
        };
        for (&vr, &order) in vrs.iter().zip(orders) {
            let v = self.variable(f, vr, VarType::Real)?;
            if v.causality != Causality::Output {
                return failed(format!("{f}: {} is not an output", v.name));
            }
            if order < 1 || order as u32 > M::MAX_OUTPUT_DERIVATIVE_ORDER {
                return failed(format!(
                    "{f}: derivative order {order} of {} is not available (1..{})",
                    v.name,
                    M::MAX_OUTPUT_DERIVATIVE_ORDER
                ));
            }
        }
        for ((o, &vr), &order) in out.iter_mut().zip(vrs).zip(orders) {
            *o = self
                .model
                .output_derivative(&self.store, Vr(vr), order as u32)
                .or_else(|e| failed(format!("{f}: {e}")))?;
        }
        Ok(())
    }

    // ---- stepping ----

    /// A step; a model's warning is logged with status fmi2Warning (the step returns fmi2OK).
    pub fn do_step(&mut self, t: f64, h: f64) -> CallResult {
        let f = self.api.do_step();
        if !(h > 0.0 && h.is_finite()) {
            return failed(format!(
                "{}: communicationStepSize {h} must be positive and finite",
                f
            ));
        }
        if h > M::MAX_STEP {
            return failed(format!(
                "{}: communicationStepSize {} s: at most {} s per step (a bound on the work of \
                 one call)",
                f,
                short(h),
                M::MAX_STEP
            ));
        }
        let tol = TIME_TOLERANCE * self.time.abs().max(h).max(1.0);
        if !t.is_finite() || (t - self.time).abs() > tol {
            return failed(format!(
                "{}: currentCommunicationPoint {t} differs from the instance's time {}",
                f, self.time
            ));
        }
        if let Some(stop) = self.stop_time {
            if t + h > stop + tol {
                return failed(format!(
                    "{}: a step to {} would pass the stopTime {stop} set in {}",
                    f,
                    t + h,
                    self.api.experiment()
                ));
            }
        }
        self.calculate_if_stale(f)?;
        self.model
            .do_step(&mut self.store, t, h)
            .or_else(|e| failed(format!("{} from t = {t} s over {h} s failed: {e}", f)))?;
        self.check_outputs(|| format!("{} to t = {}", f, t + h))?;
        self.outputs_stale = true;
        if self.derivatives_set {
            for &vr in &self.real_inputs {
                self.store.clear_input_derivatives(vr);
            }
            self.derivatives_set = false;
        }
        self.time = t + h;
        if let Some(w) = self.model.take_warning() {
            self.log_warning(&format!("{} to t = {}: {w}", f, t + h));
        }
        Ok(())
    }

    // ---- FMU state ----

    pub(crate) fn snapshot(&self) -> Snapshot<M> {
        Snapshot {
            guid_tag: guid_tag::<M>(),
            state: self.state,
            time: self.time,
            start_time: self.start_time,
            stop_time: self.stop_time,
            init_pending: self.init_pending,
            outputs_stale: self.outputs_stale,
            store: self.store.clone(),
            model: self.model.clone(),
        }
    }

    pub(crate) fn restore(&mut self, s: &Snapshot<M>) -> CallResult {
        if !s.is_of_this_model() {
            return failed(format!(
                "{}: the state belongs to another model or version",
                match self.api {
                    Api::Fmi2 => "fmi2SetFMUstate",
                    Api::Fmi3 => "fmi3SetFMUState",
                }
            ));
        }
        self.state = s.state;
        self.time = s.time;
        self.start_time = s.start_time;
        self.stop_time = s.stop_time;
        self.init_pending = s.init_pending;
        self.outputs_stale = s.outputs_stale;
        self.store.clone_from(&s.store);
        // The restored store may hold derivatives set before the state was taken.
        self.derivatives_set = true;
        self.model.clone_from(&s.model);
        Ok(())
    }
}

/// Finite and in [lo, hi].
#[inline]
pub(crate) fn in_range(x: f64, lo: f64, hi: f64) -> bool {
    x.is_finite() && x >= lo && x <= hi
}

/// What the error of an output outside its declared range says (the layer's check of an FMU's
/// outputs, and of a nested part's).
pub(crate) fn out_of_range<M: Model>(v: &Variable, x: f64) -> String {
    format!(
        "output {} = {x} {} is outside its physical range [{}, {}]; likely cause: {}",
        v.name,
        v.unit.unwrap_or(""),
        v.min.map_or("-inf".into(), |m| m.to_string()),
        v.max.map_or("inf".into(), |m| m.to_string()),
        M::LIMIT_HINT
    )
}

/// Rejects non-finite Reals and values outside `[min, max]`, naming the variable.
fn check_value(function: &str, v: &Variable, value: &Value) -> CallResult {
    let x = match *value {
        Value::Real(x) => x,
        Value::Integer(i) => i as f64,
        _ => return Ok(()),
    };
    let (name, sx) = (v.name, short(x));
    if !x.is_finite() {
        return failed(format!("{function}: {name} = {sx} is not a finite number"));
    }
    if let Some(min) = v.min {
        if x < min {
            return failed(format!(
                "{function}: {name} = {sx} is below its minimum {}",
                short(min)
            ));
        }
    }
    if let Some(max) = v.max {
        if x > max {
            return failed(format!(
                "{function}: {name} = {sx} is above its maximum {}",
                short(max)
            ));
        }
    }
    Ok(())
}
