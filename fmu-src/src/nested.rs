//! A model inside another model. A composite FMU (a seat: plant and controller in one FMU)
//! holds each part as a [`Nested`] and drives it through the calls a master makes, which
//! apply the rules of the API layer ([`crate::instance`]): a set in initialization mode
//! initializes again before the next get, a set in step mode recalculates before the next get
//! or step, a set value drops that input's derivatives, a step consumes the derivatives and is
//! range-checked. So a part computes in a composite exactly what it computes as its own FMU
//! under a master that makes the same calls, to the bit.

use serde::{Deserialize, Serialize};

use crate::instance::{in_range, out_of_range};
use crate::model::{Model, ModelError};
use crate::variables::{Causality, Store, Value, VarType, Vr};

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Nested<M> {
    store: Store,
    model: M,
    /// After the first initialization the part is in step mode.
    stepping: bool,
    init_pending: bool,
    outputs_stale: bool,
    derivatives_set: bool,
}

impl<M: Model> Default for Nested<M> {
    fn default() -> Self {
        Self::new()
    }
}

impl<M: Model> Nested<M> {
    /// The part as instantiated: start values, not initialized.
    pub fn new() -> Self {
        let store = Store::from_table(M::variables());
        let model = M::new(&store);
        Nested {
            store,
            model,
            stepping: false,
            init_pending: true,
            outputs_stale: false,
            derivatives_set: false,
        }
    }

    pub fn store(&self) -> &Store {
        &self.store
    }

    /// Sets a Real (parameter or input), as fmi2SetReal does.
    pub fn set_real(&mut self, vr: Vr, x: f64) {
        self.store.set_real(vr, x);
        self.store.clear_input_derivatives(vr);
        self.changed();
    }

    /// Sets an Integer parameter, as fmi2SetInteger does.
    pub fn set_integer(&mut self, vr: Vr, k: i32) {
        self.store.set_value(vr, Value::Integer(k));
        self.changed();
    }

    /// Sets the first and second time derivatives of a Real input for the coming step, as
    /// fmi2SetRealInputDerivatives does.
    pub fn set_input_derivatives(&mut self, vr: Vr, d: [f64; 2]) {
        self.store.set_input_derivative(vr, 1, d[0]);
        self.store.set_input_derivative(vr, 2, d[1]);
        self.derivatives_set = true;
    }

    fn changed(&mut self) {
        if self.stepping {
            self.outputs_stale = true;
        } else {
            self.init_pending = true;
        }
    }

    /// Initializes where a set requires it (fmi2ExitInitializationMode, or a get in
    /// initialization mode).
    pub fn initialize(&mut self, start_time: f64) -> Result<(), ModelError> {
        if self.init_pending {
            self.model.initialize(&mut self.store, start_time)?;
            self.check_outputs()?;
            self.init_pending = false;
        }
        Ok(())
    }

    /// Ends initialization: from now on a set recalculates.
    pub fn exit_initialization(&mut self, start_time: f64) -> Result<(), ModelError> {
        self.initialize(start_time)?;
        self.stepping = true;
        self.outputs_stale = false;
        Ok(())
    }

    /// A Real, as fmi2GetReal gives it at time `t`.
    pub fn real(&mut self, vr: Vr, t: f64) -> Result<f64, ModelError> {
        if self.stepping {
            self.calculate(t)?;
        } else {
            self.initialize(t)?;
        }
        Ok(self.store.real(vr))
    }

    fn calculate(&mut self, t: f64) -> Result<(), ModelError> {
        if self.outputs_stale {
            self.model.calculate(&mut self.store, t)?;
            self.check_outputs()?;
            self.outputs_stale = false;
        }
        Ok(())
    }

    /// A step from `t` over `h`, as fmi2DoStep takes it.
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), ModelError> {
        self.calculate(t)?;
        self.model.do_step(&mut self.store, t, h)?;
        self.check_outputs()?;
        self.outputs_stale = true;
        if std::mem::take(&mut self.derivatives_set) {
            for v in M::variables() {
                if v.causality == Causality::Input && v.ty == VarType::Real {
                    self.store.clear_input_derivatives(v.vr);
                }
            }
        }
        Ok(())
    }

    pub fn take_warning(&mut self) -> Option<String> {
        self.model.take_warning()
    }

    /// A part read from a serialized FMU state: its store fits its table and its model
    /// accepts the state.
    pub fn validate(&self) -> Result<(), String> {
        self.store.validate(M::variables())?;
        self.model.validate_state(&self.store)
    }

    /// Every Real output finite and within its declared range (as the layer checks an FMU's).
    fn check_outputs(&self) -> Result<(), ModelError> {
        for v in M::variables() {
            if v.causality != Causality::Output || v.ty != VarType::Real {
                continue;
            }
            let x = self.store.real(v.vr);
            let (lo, hi) = (
                v.min.unwrap_or(f64::NEG_INFINITY),
                v.max.unwrap_or(f64::INFINITY),
            );
            if !in_range(x, lo, hi) {
                return Err(out_of_range::<M>(v, x).into());
            }
        }
        Ok(())
    }
}
