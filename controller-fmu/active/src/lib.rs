//! `ActiveController`: the desired force of eq. 8, the required net mass flow (eq. 17), the
//! inverse orifice model for the valve areas (eq. 18-21 as corrected in MODEL.md 3.2) and the
//! PD predictors of the valves (eq. 22-23).
//!
//! It samples at every communication point (`sampleTime` = 0) or every `sampleTime` seconds,
//! holding its outputs in between; the predictors' derivatives come from successive samples
//! and are part of the FMU state.

use fmu_src::{DefaultExperiment, Model, ModelError, ModelInfo, Store, Variable};
use seat_physics::control::{active, Gains, PdPredictor, Sampler};
use seat_physics::{Pneumatics, SpringGeometry};
use serde::{Deserialize, Serialize};

#[allow(non_upper_case_globals)]
pub mod vars {
    use fmu_src::{Variable, Vr};

    const PN: seat_physics::Pneumatics = seat_physics::Pneumatics::DEFAULT;
    const LAW: &[Vr] = &[r, r_dot, v_1, a_1, p_as];
    const F_INIT: &[Vr] = &[r, v_1, K_a1, K_a2];
    const A_INIT: &[Vr] = &[
        r, r_dot, v_1, a_1, p_as, K_a1, K_a2, A_ef, delta_s, l_s0, V_res, p_0, p_s, R, T_0, kappa,
        A_max, p_as0, K_p,
    ];
    const U_INIT: &[Vr] = &[
        r, r_dot, v_1, a_1, p_as, K_a1, K_a2, A_ef, delta_s, l_s0, V_res, p_0, p_s, R, T_0, kappa,
        A_max, p_as0, K_p, k_I, k_E, u_max,
    ];

    fmu_src::variables! {
        r = Variable::real_input(0.0, "Suspension deflection q_1 - q_s").unit("m");
        r_dot = Variable::real_input(0.0, "Suspension deflection rate").unit("m/s");
        v_1 = Variable::real_input(0.0, "Seat velocity").unit("m/s");
        a_1 = Variable::real_input(0.0, "Seat acceleration").unit("m/s2");
        p_as = Variable::real_input(PN.p_0, "Air spring absolute pressure").unit("Pa");
        u_I = Variable::real_output("Inlet valve control voltage (PD predictor, eq. 22)").unit("V").depends_on(LAW).initially_depends_on(U_INIT);
        u_E = Variable::real_output("Exhaust valve control voltage (PD predictor, eq. 23)").unit("V").depends_on(LAW).initially_depends_on(U_INIT);
        F_az = Variable::real_output("Desired control force on the seat, eq. 8").unit("N").depends_on(&[r, v_1]).initially_depends_on(F_INIT);
        A_I = Variable::real_output("Inlet valve effective area asked for").unit("m2").depends_on(LAW).initially_depends_on(A_INIT);
        A_E = Variable::real_output("Exhaust valve effective area asked for").unit("m2").depends_on(LAW).initially_depends_on(A_INIT);
        K_a1 = Variable::real_parameter(super::DEFAULT_GAINS.k_a1, "Gain on the relative displacement (negative: restoring)").unit("N/m");
        K_a2 = Variable::real_parameter(super::DEFAULT_GAINS.k_a2, "Gain on the absolute seat velocity (negative: skyhook damping)").unit("N.s/m");
        A_ef = Variable::real_parameter(0.0065, "Air spring effective area").unit("m2").range(1e-5, 1.0);
        delta_s = Variable::real_parameter(0.5, "Spring leverage").range(0.01, 10.0);
        l_s0 = Variable::real_parameter(0.115, "Air spring length at ride height").unit("m").range(1e-3, 10.0);
        V_res = Variable::real_parameter(0.0, "Additional fixed reservoir volume").unit("m3").range(0.0, 1.0);
        p_0 = Variable::real_parameter(PN.p_0, "Atmospheric pressure").unit("Pa").range(0.0, 1e7);
        p_s = Variable::real_parameter(PN.p_s, "Supply pressure (absolute)").unit("Pa").range(0.0, 1e8);
        R = Variable::real_parameter(PN.r_gas, "Gas constant of air").unit("J/(kg.K)").range(1.0, 1e4);
        T_0 = Variable::real_parameter(PN.t0, "Air temperature").unit("K").range(1.0, 1e4);
        kappa = Variable::real_parameter(PN.kappa, "Isentropic exponent").range(1.01, 2.0);
        A_max = Variable::real_parameter(PN.a_max, "Largest valve effective area").unit("m2").range(0.0, 1.0);
        u_max = Variable::real_parameter(PN.u_max, "Largest valve control voltage").unit("V").min(0.0);
        k_I = Variable::real_parameter(PN.k_i, "Inlet valve static gain").unit("m2/V").min(1e-12);
        k_E = Variable::real_parameter(PN.k_e, "Exhaust valve static gain").unit("m2/V").min(1e-12);
        t_I = Variable::real_parameter(PN.t_i, "Inlet valve time constant").unit("s").range(0.0, 10.0);
        t_E = Variable::real_parameter(PN.t_e, "Exhaust valve time constant").unit("s").range(0.0, 10.0);
        p_as0 = Variable::real_parameter(0.0, "Static air spring pressure; 0 takes the p_as input at initialization").unit("Pa").min(0.0);
        K_p = Variable::real_parameter(super::DEFAULT_K_P, "Pressure feedback on p* - p_as against drift (0: the paper's pure inverse model)").unit("Hz").min(0.0);
        sampleTime = Variable::real_parameter(0.0, "Controller sample period; 0 samples at every communication point").unit("s").min(0.0);
        p_ref = Variable::real_calculated_parameter("The static pressure in use (p_as0, or p_as at initialization)").unit("Pa").initially_depends_on(&[p_as, p_as0]);
    }
}

use vars as v;

/// Default gains, found by the grid search of docs/tuning.md.
pub const DEFAULT_GAINS: Gains = Gains {
    k_a1: -10_000.0,
    k_a2: -8_000.0,
};
/// Default pressure feedback [1/s].
pub const DEFAULT_K_P: f64 = 2.0;

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ActiveController {
    pn: Pneumatics,
    geom: SpringGeometry,
    gains: Gains,
    p_as0: f64,
    k_p: f64,
    sampler: Sampler<(f64, f64)>,
    pd_i: PdPredictor,
    pd_e: PdPredictor,
}

impl ActiveController {
    fn read(store: &Store) -> Self {
        ActiveController {
            pn: Pneumatics::from_parameters(|name| store.real_by_name(v::VARIABLES, name)),
            geom: SpringGeometry {
                a_ef: store.real(v::A_ef),
                delta_s: store.real(v::delta_s),
                l_s0: store.real(v::l_s0),
                v_res: store.real(v::V_res),
            },
            gains: Gains {
                k_a1: store.real(v::K_a1),
                k_a2: store.real(v::K_a2),
            },
            p_as0: store.real(v::p_as0),
            k_p: store.real(v::K_p),
            sampler: Sampler::new(store.real(v::sampleTime)),
            pd_i: PdPredictor::default(),
            pd_e: PdPredictor::default(),
        }
    }
}

impl Model for ActiveController {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "ActiveController",
        model_name: "ActiveController",
        description: "Active seat controller: desired force (eq. 8), air-spring inverse model, valve PD predictors",
        author: "seat-vibration-fmu contributors",
        version: env!("CARGO_PKG_VERSION"),
        documentation_html: "<p>F<sub>az</sub> = K<sub>a1</sub> r + K<sub>a2</sub> v<sub>1</sub> \
            and its rate (eq. 8). The air spring must make F<sub>s</sub> = F<sub>az</sub> / \
            delta<sub>s</sub>, i.e. hold p* = F<sub>az</sub> / (delta<sub>s</sub> A<sub>ef</sub>) + \
            p<sub>as0</sub>; the net mass flow of eq. 17 (with the reservoir volume, if any) plus an \
            optional pressure feedback K<sub>p</sub> (p* - p<sub>as</sub>) V / (R T<sub>0</sub>) \
            against drift is passed by the inlet valve when positive and the exhaust valve when \
            negative. The areas come from the Saint-Venant - Wantzel orifice flow at p* (choked or \
            subcritical by the same test as the plant), clamped to [0, A<sub>max</sub>]; the PD \
            predictors u = (t A' + A) / k (eq. 22-23) take A' from successive samples. Connect r, \
            r_dot, v_1, a_1, p_as from SeatPlant and u_I, u_E back to it.</p>",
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
        if self.p_as0 == 0.0 {
            self.p_as0 = store.real(v::p_as);
        }
        if !(self.p_as0 > self.pn.p_0 && self.p_as0 < self.pn.p_s) {
            return Err(format!(
                "p_as0 = {} Pa (from {}) must lie between p_0 = {} and p_s = {} Pa",
                self.p_as0,
                if store.real(v::p_as0) == 0.0 {
                    "the p_as input"
                } else {
                    "the parameter"
                },
                self.pn.p_0,
                self.pn.p_s
            )
            .into());
        }
        store.set_real(v::p_ref, self.p_as0);
        self.calculate(store, start_time)
    }

    fn calculate(&mut self, store: &mut Store, t: f64) -> Result<(), ModelError> {
        if !self.sampler.due(t) {
            return Ok(());
        }
        let (f_az, a_i, a_e) = active(
            &self.pn,
            &self.geom,
            &self.gains,
            self.p_as0,
            self.k_p,
            store.real(v::r),
            store.real(v::r_dot),
            store.real(v::v_1),
            store.real(v::a_1),
            store.real(v::p_as),
        );
        let pn = &self.pn;
        let u_i = self
            .pd_i
            .signal(t, a_i, pn.t_i, pn.k_i)
            .clamp(0.0, pn.u_max);
        let u_e = self
            .pd_e
            .signal(t, a_e, pn.t_e, pn.k_e)
            .clamp(0.0, pn.u_max);
        store.set_real(v::F_az, f_az);
        store.set_real(v::A_I, a_i);
        store.set_real(v::A_E, a_e);
        store.set_real(v::u_I, u_i);
        store.set_real(v::u_E, u_e);
        self.sampler.take(t, (a_i, a_e));
        Ok(())
    }

    fn do_step(&mut self, _store: &mut Store, t: f64, _h: f64) -> Result<(), ModelError> {
        if let Some((ts, (a_i, a_e))) = self.sampler.commit(t) {
            self.pd_i.commit(ts, a_i);
            self.pd_e.commit(ts, a_e);
        }
        Ok(())
    }
}

fmu_src::export_fmi2!(crate::ActiveController);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variable_table_is_well_formed() {
        fmu_src::check_table(ActiveController::variables()).unwrap();
    }
}
