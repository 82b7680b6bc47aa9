//! `ActiveController`: the desired force of eq. 8, the required net mass flow (eq. 17), the
//! inverse orifice model for the valve areas (eq. 18-21 as corrected in docs/model.md 3.2) and the
//! PD predictors of the valves (eq. 22-23).
//!
//! A digital controller with one sample of computation latency (`seat_physics::control::Clock`),
//! like SemiActiveController. The static pressure p_as0 is the `p_as0` parameter or, for 0, the
//! first sample of the `p_as` input that lies between p_0 and p_s: a value that is valid
//! whatever a master does in initialization mode (inputs left at their start values, set to 0
//! before the first step, or propagated). A p_as that stays at one value that is no spring
//! pressure (an input no master sets: a checker runs the FMU alone on its start values) keeps
//! the valves shut with one warning; one that changes and never becomes one is an error at the
//! third sample. The predictors' previous samples and the pressure in use are part of the FMU
//! state.

use fmu_src::{DefaultExperiment, Model, ModelError, ModelInfo, Store, Variable};
use seat_physics::control::{active, Clock, Gains, KindWatch, PdPredictor};
use seat_physics::pneumatics::Orifice;
use seat_physics::{Kind, Pneumatics, SpringGeometry};
use serde::{Deserialize, Serialize};

#[allow(non_upper_case_globals)]
pub mod vars {
    use fmu_src::{Variable, Vr};

    const PN: seat_physics::Pneumatics = seat_physics::Pneumatics::DEFAULT;
    // One sample of latency: no output depends on an input at the same instant, and at
    // initialization the outputs are zero (valves shut, no sample yet).
    const NONE: &[Vr] = &[];

    fmu_src::variables! {
        r = Variable::real_input(0.0, "Suspension deflection q_1 - q_s").unit("m").range(-1.0, 1.0);
        r_dot = Variable::real_input(0.0, "Suspension deflection rate").unit("m/s").range(-100.0, 100.0);
        v_1 = Variable::real_input(0.0, "Seat velocity").unit("m/s").range(-100.0, 100.0);
        a_1 = Variable::real_input(0.0, "Seat acceleration").unit("m/s2").range(-1000.0, 1000.0);
        p_as = Variable::real_input(PN.p_0, "Air spring absolute pressure").unit("Pa").range(0.0, 1e8);
        seatKind = Variable::real_input(0.0, "The plant's seatKind output: 0 (not connected) is not checked; anything but 3 (active) is warned about, once").discrete().range(0.0, 3.0);
        u_I = Variable::real_output("Inlet valve control voltage (PD predictor, eq. 22), from the sample one period earlier").unit("V").discrete().range(0.0, 1000.0).depends_on(NONE).initially_depends_on(NONE);
        u_E = Variable::real_output("Exhaust valve control voltage (PD predictor, eq. 23), from the sample one period earlier").unit("V").discrete().range(0.0, 1000.0).depends_on(NONE).initially_depends_on(NONE);
        F_az = Variable::real_output("Desired control force on the seat, eq. 8, from the sample one period earlier").unit("N").discrete().range(-1e7, 1e7).depends_on(NONE).initially_depends_on(NONE);
        A_I = Variable::real_output("Inlet valve effective area asked for, from the sample one period earlier").unit("m2").discrete().range(0.0, 1.0).depends_on(NONE).initially_depends_on(NONE);
        A_E = Variable::real_output("Exhaust valve effective area asked for, from the sample one period earlier").unit("m2").discrete().range(0.0, 1.0).depends_on(NONE).initially_depends_on(NONE);
        K_a1 = Variable::real_parameter(super::DEFAULT_GAINS.k_a1, "Gain on the relative displacement (negative: restoring)").unit("N/m").range(-1e6, 1e6);
        K_a2 = Variable::real_parameter(super::DEFAULT_GAINS.k_a2, "Gain on the absolute seat velocity (negative: skyhook damping)").unit("N.s/m").range(-1e5, 1e5);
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
        u_max = Variable::real_parameter(PN.u_max, "Largest valve control voltage").unit("V").range(0.0, 1000.0);
        k_I = Variable::real_parameter(PN.k_i, "Inlet valve static gain").unit("m2/V").range(1e-12, 1.0);
        k_E = Variable::real_parameter(PN.k_e, "Exhaust valve static gain").unit("m2/V").range(1e-12, 1.0);
        t_I = Variable::real_parameter(PN.t_i, "Inlet valve time constant").unit("s").range(0.0, 10.0);
        t_E = Variable::real_parameter(PN.t_e, "Exhaust valve time constant").unit("s").range(0.0, 10.0);
        p_as0 = Variable::real_parameter(0.0, "Static air spring pressure; 0 takes the first sample of the p_as input between p_0 and p_s").unit("Pa").range(0.0, 1e8);
        K_p = Variable::real_parameter(super::DEFAULT_K_P, "Pressure feedback on p* - p_as against drift (0: the paper's pure inverse model)").unit("Hz").range(0.0, 1e3);
        sampleTime = Variable::real_parameter(0.0, "Controller sample period (the outputs follow each sample one period later); 0 samples at every communication point").unit("s").range(0.0, 1e3);
        p_ref = Variable::real_output("The static pressure in use: p_as0, or the first valid sample of p_as (0 until then)").unit("Pa").discrete().range(0.0, 1e8).depends_on(NONE).initially_depends_on(&[p_as0]);
    }
}

use vars as v;

/// Default gains, found by a grid search on EM5 (docs/history.md).
pub const DEFAULT_GAINS: Gains = Gains {
    k_a1: -10_000.0,
    k_a2: -8_000.0,
};
/// Default pressure feedback [1/s].
pub const DEFAULT_K_P: f64 = 2.0;

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct ActiveController {
    pn: Pneumatics,
    /// The orifice constants of `pn`, computed once.
    orifice: Orifice,
    geom: SpringGeometry,
    gains: Gains,
    /// The static pressure in use; 0 until the first valid sample of p_as.
    p_as0: f64,
    /// Samples so far at which p_as was not yet a valid static pressure.
    invalid_samples: u32,
    /// p_as at the first sample, and whether every sample since has had that value: an input
    /// no master sets (a checker or catalogue runs the FMU alone on its start values).
    first_p_as: Option<f64>,
    p_as_held: bool,
    /// Said once: p_as is probably not connected.
    unconnected_warned: bool,
    k_p: f64,
    /// Published (F_az, A_I, A_E, u_I, u_E).
    clock: Clock<[f64; 5]>,
    pd_i: PdPredictor,
    pd_e: PdPredictor,
    /// The plant's reported kind, and a warning about it not yet logged.
    kind: KindWatch,
    warning: Option<String>,
}

/// Samples with p_as outside (p_0, p_s) that are tolerated before the first valid one: a
/// master may give 0 or the start value at the first sample, not later.
const INVALID_SAMPLES_ALLOWED: u32 = 2;

impl ActiveController {
    fn read(store: &Store) -> Self {
        let pn = Pneumatics::from_parameters(|name| store.real_by_name(v::VARIABLES, name));
        ActiveController {
            pn,
            orifice: pn.orifice(),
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
            invalid_samples: 0,
            first_p_as: None,
            p_as_held: true,
            unconnected_warned: false,
            k_p: store.real(v::K_p),
            clock: Clock::new(store.real(v::sampleTime)),
            pd_i: PdPredictor::default(),
            pd_e: PdPredictor::default(),
            kind: KindWatch::default(),
            warning: None,
        }
    }
}

impl Model for ActiveController {
    const LIMIT_HINT: &'static str =
        "gains K_a1, K_a2 too large for these inputs (a force beyond any seat actuator)";

    const INFO: ModelInfo = ModelInfo {
        model_identifier: "ActiveController",
        model_name: "ActiveController",
        description: "Active seat controller: desired force (eq. 8), air-spring inverse model, valve PD predictors",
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
        let same = self.pn == fresh.pn
            && self.orifice == fresh.orifice
            && self.geom == fresh.geom
            && self.gains == fresh.gains
            && self.k_p == fresh.k_p;
        if !same {
            return Err("the controller's coefficients differ from its parameters".into());
        }
        let pressure_ok = if fresh.p_as0 != 0.0 {
            self.p_as0 == fresh.p_as0
        } else {
            self.p_as0 == 0.0 || (self.p_as0 > self.pn.p_0 && self.p_as0 < self.pn.p_s)
        };
        let finite = |r: &[f64; 5]| r.iter().all(|x| x.is_finite());
        if !(pressure_ok
            && self.invalid_samples <= INVALID_SAMPLES_ALLOWED
            && self.first_p_as.is_none_or(f64::is_finite)
            && self.clock.is_valid(store.real(v::sampleTime), finite)
            && self.pd_i.is_finite()
            && self.pd_e.is_finite())
        {
            return Err("the controller's static pressure or samples are not valid".into());
        }
        Ok(())
    }

    fn initialize(&mut self, store: &mut Store, _start_time: f64) -> Result<(), ModelError> {
        *self = Self::read(store);
        let (p_0, p_s) = (self.pn.p_0, self.pn.p_s);
        if self.p_as0 != 0.0 && !(self.p_as0 > p_0 && self.p_as0 < p_s) {
            return Err(format!(
                "p_as0 = {} Pa must lie between p_0 = {p_0} and p_s = {p_s} Pa (or be 0: the \
                 first valid sample of p_as)",
                self.p_as0
            )
            .into());
        }
        store.set_real(v::p_ref, self.p_as0);
        publish(store, [0.0; 5]);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError> {
        if self.clock.due(t) {
            if let Some(w) = self.kind.check(store.real(v::seatKind), Kind::Active) {
                self.warning = Some(w);
            }
            let p_as = store.real(v::p_as);
            let first = *self.first_p_as.get_or_insert(p_as);
            self.p_as_held &= p_as == first;
            if self.p_as0 == 0.0 {
                if p_as > self.pn.p_0 && p_as < self.pn.p_s {
                    self.p_as0 = p_as;
                    store.set_real(v::p_ref, p_as);
                } else if self.invalid_samples < INVALID_SAMPLES_ALLOWED {
                    self.invalid_samples += 1;
                } else if self.p_as_held {
                    // Never set: wait with the valves shut, as the plant does for its floor.
                    if !self.unconnected_warned {
                        self.unconnected_warned = true;
                        let w = format!(
                            "p_as = {p_as} Pa at t = {t}, unchanged since the first sample: p_as is \
                             probably not connected (connect the plant's p_as output, or set \
                             p_as0); the valves stay shut until it is an air spring pressure \
                             between p_0 = {} and p_s = {} Pa",
                            self.pn.p_0, self.pn.p_s
                        );
                        self.warning = Some(match self.warning.take() {
                            Some(other) => format!("{other}; {w}"),
                            None => w,
                        });
                    }
                } else {
                    return Err(format!(
                        "p_as = {p_as} Pa at t = {t}: at three samples the p_as input has not \
                         been an air spring pressure, and it changes between p_0 = {} and p_s = {} Pa, so there \
                         is no static pressure to hold; connect the plant's p_as output (or set \
                         p_as0)",
                        self.pn.p_0, self.pn.p_s
                    )
                    .into());
                }
            }
            if self.p_as0 != 0.0 {
                let (f_az, a_i, a_e) = active(
                    &self.pn,
                    &self.orifice,
                    &self.geom,
                    &self.gains,
                    self.p_as0,
                    self.k_p,
                    store.real(v::r),
                    store.real(v::r_dot),
                    store.real(v::v_1),
                    store.real(v::a_1),
                    p_as,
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
                self.pd_i.commit(t, a_i);
                self.pd_e.commit(t, a_e);
                self.clock.sampled(t, h, [f_az, a_i, a_e, u_i, u_e]);
            }
        }
        if let Some(out) = self.clock.publish(t + h) {
            publish(store, out);
        }
        Ok(())
    }
}

fn publish(store: &mut Store, [f_az, a_i, a_e, u_i, u_e]: [f64; 5]) {
    store.set_real(v::F_az, f_az);
    store.set_real(v::A_I, a_i);
    store.set_real(v::A_E, a_e);
    store.set_real(v::u_I, u_i);
    store.set_real(v::u_E, u_e);
}

// The FMI functions, in the FMU's binary only: a composite FMU that links this model (the
// seat FMUs) exports its own, and two definitions of one symbol do not link.
#[cfg(feature = "export")]
fmu_src::export_fmi!(crate::ActiveController);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variable_table_is_well_formed() {
        fmu_src::check_table(ActiveController::variables()).unwrap();
    }
}
