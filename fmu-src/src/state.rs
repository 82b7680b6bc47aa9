//! The FMI 2.0 co-simulation state machine: the states, which calls each state allows, and what
//! a failed call does to the state.

use serde::{Deserialize, Serialize};

/// The states of the FMI 2.0 co-simulation state machine that a synchronous slave can be in.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum State {
    Instantiated,
    InitializationMode,
    StepComplete,
    Terminated,
    /// Latched after any fmi2Error other than an illegal call; left by reset or by restoring a state.
    Error,
}

impl State {
    const fn bit(self) -> u8 {
        match self {
            State::Instantiated => 1,
            State::InitializationMode => 2,
            State::StepComplete => 4,
            State::Terminated => 8,
            State::Error => 16,
        }
    }

    /// Refuses a call in a state where it is not allowed.
    pub fn check(self, function: &str, allowed: Allowed) -> CallResult {
        if allowed.contains(self) {
            Ok(())
        } else {
            refused(format!(
                "{function} may not be called in state {self:?} (illegal call sequence)"
            ))
        }
    }
}

/// A set of states in which a function may be called.
#[derive(Debug, Clone, Copy)]
pub struct Allowed(u8);

impl Allowed {
    const fn of(states: &[State]) -> Self {
        let mut bits = 0;
        let mut i = 0;
        while i < states.len() {
            bits |= states[i].bit();
            i += 1;
        }
        Allowed(bits)
    }
    pub const fn contains(self, s: State) -> bool {
        self.0 & s.bit() != 0
    }
}

/// Allowed states per function (FMI 2.0, section 4.2.4), for a slave that never pends.
pub mod allowed {
    use super::Allowed;
    use super::State::*;
    pub const ANY: Allowed = Allowed::of(&[
        Instantiated,
        InitializationMode,
        StepComplete,
        Terminated,
        Error,
    ]);
    pub const SETUP: Allowed = Allowed::of(&[Instantiated]);
    pub const EXIT_INIT: Allowed = Allowed::of(&[InitializationMode]);
    pub const TERMINATE: Allowed = Allowed::of(&[StepComplete]);
    pub const GET: Allowed = Allowed::of(&[InitializationMode, StepComplete, Terminated, Error]);
    pub const SET: Allowed = Allowed::of(&[Instantiated, InitializationMode, StepComplete]);
    pub const DO_STEP: Allowed = Allowed::of(&[StepComplete]);
    /// fmi2SetRealInputDerivatives: in initialization mode and between steps (FMI 2.0 4.2.4).
    pub const INPUT_DERIVATIVES: Allowed = Allowed::of(&[InitializationMode, StepComplete]);
    pub const OUTPUT_DERIVATIVES: Allowed = Allowed::of(&[StepComplete, Terminated, Error]);
    pub const STATUS: Allowed = Allowed::of(&[StepComplete, Terminated]);
}

/// Why a call returns fmi2Error. The error policy of every FMU built on this crate:
/// - a function called in a state where the FMI 2.0 state machine does not allow it, or one
///   this FMU does not support, is **refused**: fmi2Error, logged, and nothing changes (the
///   call had no effect, so the instance is as consistent as before);
/// - every other error (a null pointer, an unknown value reference or a wrong type, a value
///   that is not finite or outside its range, a variable that may not be set now, bad
///   experiment or step arguments (a start time or step beyond
///   [`crate::model::Model::START_TIMES`], [`crate::model::Model::MAX_STEP`]), a state that
///   is not an intact state of this FMU, a failed initialization or step, an output outside
///   its physical range, an internal error) **fails**: fmi2Error, logged, and the instance
///   latches the Error state, where FMI 2.0 allows only get, FMU-state, reset and free calls
///   (and logging settings);
/// - except a free of an FMU state that is not live (stale, double, foreign): the host's
///   mistake, which leaves the instance as it was, so it is refused.
#[derive(Debug)]
pub enum Fail {
    /// Not allowed in this state, or not supported: nothing changed.
    Refused(String),
    /// Anything else: the instance latches the error state.
    Failed(String),
}

pub type CallResult<T = ()> = Result<T, Fail>;

pub(crate) fn refused<T>(msg: impl Into<String>) -> CallResult<T> {
    Err(Fail::Refused(msg.into()))
}
pub(crate) fn failed<T>(msg: impl Into<String>) -> CallResult<T> {
    Err(Fail::Failed(msg.into()))
}
