//! `SemiActiveController`: the desired force of eq. 8, the MR damper inverse model (eq. 12-13)
//! and the PD predictor (eq. 14), per docs/model.md 3.1. It only ever asks the damper to resist.
//!
//! A digital controller with one sample of computation latency (`seat_physics::control::Clock`):
//! it samples its inputs at a communication point every `sampleTime` seconds (0: at every
//! communication point) and publishes the outputs computed from them one sample later. No
//! output depends on an input at the same instant, so every master closes the same loop.
//! The predictor's previous sample is part of the FMU state.

use fmu_src::{DefaultExperiment, Model, ModelError, ModelInfo, Store, Variable};
use seat_physics::control::{semi_active, Clock, Gains, KindWatch, PdPredictor};
use seat_physics::{Kind, MrDamper};
use serde::{Deserialize, Serialize};

#[allow(non_upper_case_globals)]
pub mod vars {
    use fmu_src::{Variable, Vr};

    const MR: seat_physics::MrDamper = seat_physics::MrDamper::DEFAULT;
    // One sample of latency: no output depends on an input at the same instant, and at
    // initialization the outputs are zero (no sample yet).
    const NONE: &[Vr] = &[];

    fmu_src::variables! {
        r = Variable::real_input(0.0, "Suspension deflection q_1 - q_s").unit("m").range(-1.0, 1.0);
        r_dot = Variable::real_input(0.0, "Suspension deflection rate").unit("m/s").range(-100.0, 100.0);
        v_1 = Variable::real_input(0.0, "Seat velocity").unit("m/s").range(-100.0, 100.0);
        a_1 = Variable::real_input(0.0, "Seat acceleration (not used by the semi-active law)").unit("m/s2").range(-1000.0, 1000.0);
        seatKind = Variable::real_input(0.0, "The plant's seatKind output: 0 (not connected) is not checked; anything but 2 (semi-active) is warned about, once").discrete().range(0.0, 3.0);
        u_mr = Variable::real_output("MR damper control voltage (PD predictor, eq. 14), from the sample one period earlier").unit("V").discrete().range(0.0, 1000.0).depends_on(NONE).initially_depends_on(NONE);
        F_az = Variable::real_output("Desired control force on the seat, eq. 8, from the sample one period earlier").unit("N").discrete().range(-1e7, 1e7).depends_on(NONE).initially_depends_on(NONE);
        i_mr_ref = Variable::real_output("MR current the inverse model asks for, from the sample one period earlier").unit("A").discrete().range(0.0, 100.0).depends_on(NONE).initially_depends_on(NONE);
        K_a1 = Variable::real_parameter(super::DEFAULT_GAINS.k_a1, "Gain on the relative displacement (negative: restoring)").unit("N/m").range(-1e6, 1e6);
        K_a2 = Variable::real_parameter(super::DEFAULT_GAINS.k_a2, "Gain on the absolute seat velocity (negative: skyhook damping)").unit("N.s/m").range(-1e5, 1e5);
        a1_mr = Variable::real_parameter(MR.a1, "MR damping per ampere (model of the damper)").unit("N.s/(m.A)").range(0.0, 1e6);
        a0_mr = Variable::real_parameter(MR.a0, "MR damping at zero current").unit("N.s/m").range(0.0, 1e6);
        b2_mr = Variable::real_parameter(MR.b2, "MR friction, quadratic").unit("N/A2").range(-1e5, 1e5);
        b1_mr = Variable::real_parameter(MR.b1, "MR friction, linear").unit("N/A").range(-1e5, 1e5);
        b0_mr = Variable::real_parameter(MR.b0, "MR friction at zero current").unit("N").range(0.0, 1e5);
        i_max = Variable::real_parameter(MR.i_max, "Largest MR current").unit("A").range(0.0, 100.0);
        k_mr = Variable::real_parameter(MR.k_mr, "Static gain of the current driver").unit("A/V").range(1e-9, 100.0);
        t_mr = Variable::real_parameter(MR.t_mr, "Time constant of the current driver").unit("s").range(0.0, 10.0);
        u_mr_max = Variable::real_parameter(MR.u_max, "Largest control voltage").unit("V").range(0.0, 1000.0);
        delta_d = Variable::real_parameter(0.5, "Damper leverage").range(0.01, 10.0);
        v_eps = Variable::real_parameter(MR.v_eps, "Velocity of the tanh that stands in for sgn, as in the plant").unit("m/s").range(1e-6, 1.0);
        sampleTime = Variable::real_parameter(0.0, "Controller sample period (the outputs follow each sample one period later); 0 samples at every communication point").unit("s").range(0.0, 1e3);
    }
}

use vars as v;

/// Default gains, found by a grid search on EM5 (docs/history.md): a skyhook damper only.
pub const DEFAULT_GAINS: Gains = Gains {
    k_a1: 0.0,
    k_a2: -600.0,
};

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SemiActiveController {
    mr: MrDamper,
    delta_d: f64,
    gains: Gains,
    /// Published (F_az, i_ref, u_mr).
    clock: Clock<(f64, f64, f64)>,
    pd: PdPredictor,
    /// The plant's reported kind, and a warning about it not yet logged.
    kind: KindWatch,
    warning: Option<String>,
}

impl SemiActiveController {
    fn read(store: &Store) -> Self {
        SemiActiveController {
            mr: MrDamper::from_parameters(|name| store.real_by_name(v::VARIABLES, name)),
            delta_d: store.real(v::delta_d),
            gains: Gains {
                k_a1: store.real(v::K_a1),
                k_a2: store.real(v::K_a2),
            },
            clock: Clock::new(store.real(v::sampleTime)),
            pd: PdPredictor::default(),
            kind: KindWatch::default(),
            warning: None,
        }
    }
}

impl Model for SemiActiveController {
    const LIMIT_HINT: &'static str =
        "gains K_a1, K_a2 too large for these inputs (a force beyond any seat actuator)";

    const INFO: ModelInfo = ModelInfo {
        model_identifier: "SemiActiveController",
        model_name: "SemiActiveController",
        description: "Semi-active seat controller: desired force (eq. 8), MR damper inverse model, PD predictor",
        author: "seat-vibration-fmu contributors",
        version: env!("CARGO_PKG_VERSION"),
        documentation_html: include_str!("../doc/index-intro.html").trim_ascii_end(),
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 10.0, step_size: 1e-3 },
    };

    fn variables() -> &'static [Variable] {
        v::VARIABLES
    }

    fn new(store: &Store) -> Self {
        Self::read(store)
    }

    fn take_warning(&mut self) -> Option<String> {
        self.warning.take()
    }

    fn validate_state(&self, store: &Store) -> Result<(), String> {
        let fresh = Self::read(store);
        let finite = |r: &(f64, f64, f64)| [r.0, r.1, r.2].iter().all(|x| x.is_finite());
        if self.mr != fresh.mr || self.delta_d != fresh.delta_d || self.gains != fresh.gains {
            return Err("the controller's coefficients differ from its parameters".into());
        }
        if !(self.clock.is_valid(store.real(v::sampleTime), finite) && self.pd.is_finite()) {
            return Err("the controller's samples are not valid".into());
        }
        Ok(())
    }

    fn initialize(&mut self, store: &mut Store, _start_time: f64) -> Result<(), ModelError> {
        *self = Self::read(store);
        publish(store, (0.0, 0.0, 0.0));
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError> {
        if self.clock.due(t) {
            if let Some(w) = self.kind.check(store.real(v::seatKind), Kind::SemiActive) {
                self.warning = Some(w);
            }
            let (f_az, i_ref) = semi_active(
                &self.mr,
                self.delta_d,
                &self.gains,
                store.real(v::r),
                store.real(v::r_dot),
                store.real(v::v_1),
            );
            let u = self
                .pd
                .signal(t, i_ref, self.mr.t_mr, self.mr.k_mr)
                .clamp(0.0, self.mr.u_max);
            self.pd.commit(t, i_ref);
            self.clock.sampled(t, h, (f_az, i_ref, u));
        }
        if let Some(out) = self.clock.publish(t + h) {
            publish(store, out);
        }
        Ok(())
    }
}

fn publish(store: &mut Store, (f_az, i_ref, u): (f64, f64, f64)) {
    store.set_real(v::F_az, f_az);
    store.set_real(v::i_mr_ref, i_ref);
    store.set_real(v::u_mr, u);
}

// The FMI functions, in the FMU's binary only: a composite FMU that links this model (the
// seat FMUs) exports its own, and two definitions of one symbol do not link.
#[cfg(feature = "export")]
fmu_src::export_fmi!(crate::SemiActiveController);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variable_table_is_well_formed() {
        fmu_src::check_table(SemiActiveController::variables()).unwrap();
    }
}
