//! What a model author writes: a variable table and the physics behind this trait.

use serde::{de::DeserializeOwned, Serialize};

use crate::variables::{Store, Variable, Vr};

/// A model's failure, reported by the API layer as fmi2Error. The message names the variable
/// or the parameter combination at fault.
#[derive(Debug, Clone, PartialEq)]
pub struct ModelError(pub String);

impl<T: Into<String>> From<T> for ModelError {
    fn from(s: T) -> Self {
        ModelError(s.into())
    }
}

impl std::fmt::Display for ModelError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(&self.0)
    }
}

#[derive(Debug, Clone, Copy)]
pub struct DefaultExperiment {
    pub start_time: f64,
    pub stop_time: f64,
    pub step_size: f64,
}

/// The model's identity and the text of its documentation.
#[derive(Debug, Clone, Copy)]
pub struct ModelInfo {
    pub model_identifier: &'static str,
    pub model_name: &'static str,
    pub description: &'static str,
    pub author: &'static str,
    pub version: &'static str,
    /// HTML paragraphs for `documentation/index.html`, before the generated variable table.
    pub documentation_html: &'static str,
    pub default_experiment: DefaultExperiment,
}

/// A co-simulation model. The API layer owns the [`Store`] (variable values), time and the state
/// machine; the model owns its continuous state and reads parameters and inputs from the store.
pub trait Model: Clone + Serialize + DeserializeOwned + Send + 'static {
    const INFO: ModelInfo;

    /// What most likely drove an output out of its declared range, for the error message.
    const LIMIT_HINT: &'static str = "an input or parameter outside its physical range";

    /// The highest output derivative the model provides (`maxOutputDerivativeOrder`).
    const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 0;

    fn variables() -> &'static [Variable];

    /// The start times (fmi2SetupExperiment) and the longest communication step (fmi2DoStep)
    /// the model serves [s]. The layer refuses others, so that one call's work stays bounded
    /// and a step still moves the clock at the time it starts from.
    const START_TIMES: (f64, f64) = (0.0, 1e3);
    const MAX_STEP: f64 = 1e3;

    /// Checks the experiment a master sets up (fmi2SetupExperiment), so that a start time the
    /// model cannot serve fails there, not later. The layer has checked that the times are
    /// finite and ordered.
    fn check_experiment(start: f64, stop: Option<f64>) -> Result<(), ModelError> {
        let _ = (start, stop);
        Ok(())
    }

    /// A model before initialization; the store holds the start values.
    fn new(store: &Store) -> Self;

    /// Computes the initial state, calculated parameters and initial outputs from the parameters
    /// and inputs in the store. Called in initialization mode before any get that follows a set,
    /// and on exit from it. Bad parameter combinations are errors that name the parameters.
    fn initialize(&mut self, store: &mut Store, start_time: f64) -> Result<(), ModelError>;

    /// Advances from `t` to `t + h` and writes the outputs at `t + h` into the store. The inputs
    /// in the store are those at `t`, with the derivatives the master set, if any.
    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError>;

    /// Computes the outputs that depend directly on inputs (a controller's), from the inputs now
    /// in the store, at time `t`. The layer calls it in step mode before a get that follows a
    /// set, after each step, and before each step. Models without feedthrough keep the default.
    fn calculate(&mut self, store: &mut Store, t: f64) -> Result<(), ModelError> {
        let _ = (store, t);
        Ok(())
    }

    /// A warning about the step just taken (the result is still meaningful), which the layer
    /// logs with status fmi2Warning (the step itself returns fmi2OK). Polled after every
    /// successful step.
    fn take_warning(&mut self) -> Option<String> {
        None
    }

    /// Checks a state read from a serialized FMU state (the store has been checked against the
    /// variable table already): every value finite and in the range the model can work with,
    /// sizes consistent. The default accepts everything; models with a state override it.
    fn validate_state(&self, store: &Store) -> Result<(), String> {
        let _ = store;
        Ok(())
    }

    /// The `order`-th time derivative of output `vr` at the current time, for
    /// fmi2GetRealOutputDerivatives; the layer has checked that `vr` is a Real output and
    /// that `order` is within `1..=MAX_OUTPUT_DERIVATIVE_ORDER`.
    fn output_derivative(&mut self, store: &Store, vr: Vr, order: u32) -> Result<f64, ModelError> {
        let _ = (store, vr, order);
        Err("this model gives no output derivatives".into())
    }
}

/// `x` for a message: as Display writes it where that is short, in exponent form at extreme
/// magnitudes (Display writes 1e300 with 301 digits, 5e-324 with 324).
pub fn short(x: f64) -> String {
    if x == 0.0 || !x.is_finite() || (1e-5..1e16).contains(&x.abs()) {
        format!("{x}")
    } else {
        format!("{x:e}")
    }
}

#[cfg(test)]
mod tests {
    #[test]
    fn short_numbers_stay_short() {
        assert_eq!(super::short(75.0), "75");
        assert_eq!(super::short(1e300), "1e300");
        assert_eq!(super::short(-5e-324), "-5e-324");
        assert_eq!(super::short(0.0), "0");
    }
}
