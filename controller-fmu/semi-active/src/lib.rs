//! `SemiActiveController`: the desired force of eq. 8, the MR damper inverse model (eq. 12-13)
//! and the PD predictor (eq. 14), per MODEL.md 3.1. It only ever asks the damper to resist.
//!
//! It samples at every communication point (`sampleTime` = 0) or every `sampleTime` seconds,
//! holding its outputs in between; the predictor's derivative comes from successive samples
//! and is part of the FMU state.

use fmu_src::{DefaultExperiment, Model, ModelError, ModelInfo, Store, Variable};
use seat_physics::control::{semi_active, Gains, PdPredictor, Sampler};
use seat_physics::MrDamper;
use serde::{Deserialize, Serialize};

#[allow(non_upper_case_globals)]
pub mod vars {
    use fmu_src::{Variable, Vr};

    const MR: seat_physics::MrDamper = seat_physics::MrDamper::DEFAULT;
    const LAW: &[Vr] = &[r, r_dot, v_1];
    const F_INIT: &[Vr] = &[r, v_1, K_a1, K_a2];
    const I_INIT: &[Vr] = &[
        r, r_dot, v_1, K_a1, K_a2, a1_mr, a0_mr, b2_mr, b1_mr, b0_mr, i_max, delta_d, v_eps,
    ];
    const U_INIT: &[Vr] = &[
        r, r_dot, v_1, K_a1, K_a2, a1_mr, a0_mr, b2_mr, b1_mr, b0_mr, i_max, delta_d, v_eps, k_mr,
        u_mr_max,
    ];

    fmu_src::variables! {
        r = Variable::real_input(0.0, "Suspension deflection q_1 - q_s").unit("m");
        r_dot = Variable::real_input(0.0, "Suspension deflection rate").unit("m/s");
        v_1 = Variable::real_input(0.0, "Seat velocity").unit("m/s");
        a_1 = Variable::real_input(0.0, "Seat acceleration (not used by the semi-active law)").unit("m/s2");
        u_mr = Variable::real_output("MR damper control voltage (PD predictor, eq. 14)").unit("V").depends_on(LAW).initially_depends_on(U_INIT);
        F_az = Variable::real_output("Desired control force on the seat, eq. 8").unit("N").depends_on(&[r, v_1]).initially_depends_on(F_INIT);
        i_mr_ref = Variable::real_output("MR current the inverse model asks for").unit("A").depends_on(LAW).initially_depends_on(I_INIT);
        K_a1 = Variable::real_parameter(super::DEFAULT_GAINS.k_a1, "Gain on the relative displacement (negative: restoring)").unit("N/m");
        K_a2 = Variable::real_parameter(super::DEFAULT_GAINS.k_a2, "Gain on the absolute seat velocity (negative: skyhook damping)").unit("N.s/m");
        a1_mr = Variable::real_parameter(MR.a1, "MR damping per ampere (model of the damper)").unit("N.s/(m.A)");
        a0_mr = Variable::real_parameter(MR.a0, "MR damping at zero current").unit("N.s/m");
        b2_mr = Variable::real_parameter(MR.b2, "MR friction, quadratic").unit("N/A2");
        b1_mr = Variable::real_parameter(MR.b1, "MR friction, linear").unit("N/A");
        b0_mr = Variable::real_parameter(MR.b0, "MR friction at zero current").unit("N");
        i_max = Variable::real_parameter(MR.i_max, "Largest MR current").unit("A").range(0.0, 100.0);
        k_mr = Variable::real_parameter(MR.k_mr, "Static gain of the current driver").unit("A/V").min(1e-9);
        t_mr = Variable::real_parameter(MR.t_mr, "Time constant of the current driver").unit("s").range(0.0, 10.0);
        u_mr_max = Variable::real_parameter(MR.u_max, "Largest control voltage").unit("V").min(0.0);
        delta_d = Variable::real_parameter(0.5, "Damper leverage").range(0.01, 10.0);
        v_eps = Variable::real_parameter(MR.v_eps, "Velocity of the tanh that stands in for sgn, as in the plant").unit("m/s").range(1e-6, 1.0);
        sampleTime = Variable::real_parameter(0.0, "Controller sample period; 0 samples at every communication point").unit("s").min(0.0);
    }
}

use vars as v;

/// Default gains, found by the grid search of docs/tuning.md: a skyhook damper only.
pub const DEFAULT_GAINS: Gains = Gains {
    k_a1: 0.0,
    k_a2: -600.0,
};

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SemiActiveController {
    mr: MrDamper,
    delta_d: f64,
    gains: Gains,
    sampler: Sampler<f64>,
    pd: PdPredictor,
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
            sampler: Sampler::new(store.real(v::sampleTime)),
            pd: PdPredictor::default(),
        }
    }
}

impl Model for SemiActiveController {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "SemiActiveController",
        model_name: "SemiActiveController",
        description: "Semi-active seat controller: desired force (eq. 8), MR damper inverse model, PD predictor",
        author: "seat-vibration-fmu contributors",
        version: env!("CARGO_PKG_VERSION"),
        documentation_html: "<p>F<sub>az</sub> = K<sub>a1</sub> r + K<sub>a2</sub> v<sub>1</sub> \
            (eq. 8). The damper can only resist: the element force wanted is F* = -F<sub>az</sub> / \
            delta<sub>d</sub> against l<sub>d</sub>' = delta<sub>d</sub> r'. The MR model of eq. 9-11 \
            (with sgn as tanh(v / v<sub>eps</sub>), as in SeatPlant) is solved for the current (eq. \
            12-13) and clamped to [0, i<sub>max</sub>]; where F* has the wrong sign or is below the \
            zero-current force the current is 0. The PD predictor u<sub>mr</sub> = (t<sub>mr</sub> i' \
            + i) / k<sub>mr</sub> (eq. 14) takes i' from successive samples. Connect r, r_dot, v_1 \
            from SeatPlant and u_mr back to it; the plant has no direct feedthrough, so there is no \
            algebraic loop.</p>",
        default_experiment: DefaultExperiment { start_time: 0.0, stop_time: 10.0, step_size: 1e-3 },
    };

    fn variables() -> &'static [Variable] {
        v::VARIABLES
    }

    fn new(store: &Store) -> Self {
        Self::read(store)
    }

    fn initialize(&mut self, store: &mut Store, start_time: f64) -> Result<(), ModelError> {
        *self = Self::read(store);
        self.calculate(store, start_time)
    }

    fn calculate(&mut self, store: &mut Store, t: f64) -> Result<(), ModelError> {
        if !self.sampler.due(t) {
            return Ok(());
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
        store.set_real(v::F_az, f_az);
        store.set_real(v::i_mr_ref, i_ref);
        store.set_real(v::u_mr, u);
        self.sampler.take(t, i_ref);
        Ok(())
    }

    fn do_step(&mut self, _store: &mut Store, t: f64, _h: f64) -> Result<(), ModelError> {
        if let Some((ts, i)) = self.sampler.commit(t) {
            self.pd.commit(ts, i);
        }
        Ok(())
    }
}

fmu_src::export_fmi2!(crate::SemiActiveController);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variable_table_is_well_formed() {
        fmu_src::check_table(SemiActiveController::variables()).unwrap();
    }
}
