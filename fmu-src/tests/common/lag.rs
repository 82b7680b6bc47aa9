//! The test model of the ABI tests (FMI 2.0 and 3.0): a first-order lag with a variable of
//! every type, a tunable parameter, input derivatives and a deliberate panic.

use fmu_src::{Model, ModelError, ModelInfo, Store, Variable};
use serde::{Deserialize, Serialize};

#[allow(non_upper_case_globals)]
pub mod vars {
    use fmu_src::Variable;
    fmu_src::variables! {
        u = Variable::real_input(0.0, "input").unit("m");
        y = Variable::real_output("first-order lag of u").unit("m").depends_on(&[]).initially_depends_on(&[y0]);
        T = Variable::real_parameter(0.1, "time constant").unit("s").min(1e-3).tunable();
        y0 = Variable::real_parameter(0.0, "initial output").unit("m");
        label = Variable::string_parameter("lag", "a name");
        enabled = Variable::boolean_parameter(true, "integrate at all");
        count = Variable::integer_parameter(3, "a counter").range(0.0, 10.0);
        panicAt = Variable::real_parameter(1e9, "time from which do_step panics").unit("s");
    }
}
use vars as v;

#[derive(Clone, Serialize, Deserialize)]
pub struct Lag {
    pub y: f64,
}

impl Model for Lag {
    const INFO: ModelInfo = super::info("Lag", "test model", 0.01);
    fn variables() -> &'static [Variable] {
        v::VARIABLES
    }
    fn new(_: &Store) -> Self {
        Lag { y: 0.0 }
    }
    fn initialize(&mut self, store: &mut Store, _: f64) -> Result<(), ModelError> {
        self.y = store.real(v::y0);
        store.set_real(v::y, self.y);
        Ok(())
    }
    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError> {
        if t >= store.real(v::panicAt) {
            panic!("deliberate panic at t = {t}");
        }
        if store.boolean(v::enabled) {
            // Exact solution for an input u(t + tau) = u + d1 tau.
            let (u, d1) = (store.real(v::u), store.input_derivatives(v::u)[0]);
            let tc = store.real(v::T);
            let e = (-h / tc).exp();
            self.y = (u - d1 * tc) + (self.y - (u - d1 * tc)) * e + d1 * h;
        }
        store.set_real(v::y, self.y);
        Ok(())
    }
}
