//! The seat FMUs: `PassiveSeat`, `SemiActiveSeat` and `ActiveSeat`, each one FMI 2.0
//! Co-Simulation FMU holding SeatPlant and its controller with the loop closed inside, for
//! masters that import one FMU and no SSP system (Simulink, Dymola, most vehicle tools).
//!
//! **No second copy of the physics.** The plant and the controller are the model crates
//! themselves (`seat-plant`, `semi-active-controller`, `active-controller`), linked in and
//! driven through [`fmu_src::nested::Nested`], which makes the calls our master makes on
//! their FMUs (linked rather than nested as FMUs: one binary, no archive to unpack at
//! instantiation, no second logger, and a state that serializes as one). Their variable
//! tables make this one ([`Layout`]): the floor inputs, the plant's outputs and parameters (the
//! control inputs and the `suspension` are wired inside; the parameters of the other kinds'
//! actuators are left out), the controller's outputs and its parameters; a controller
//! parameter named as a plant parameter (the spring geometry, the MR damper model, the
//! valves) is one parameter that sets both, as the calibration sets both. The start values are
//! the calibrated set of the kind ([`calibrated`], generated from calibration/*.json).
//!
//! **The loop** is closed as our master closes it in the kind's .ssp system (Jacobi, one
//! transfer before each step): at each internal step the controller's inputs are the plant's
//! outputs and the plant's control inputs the controller's outputs, both at the step's start;
//! then both step. A communication step longer than the controller's `sampleTime` is split
//! into equal internal steps no longer than it, so the controller samples at its rate
//! whatever step the master takes; the floor over those internal steps is the one the plant
//! would follow over the whole step (the master's derivatives, or the plant's own
//! reconstruction of a held floor, `seat_physics::floor`). At a communication step of at most
//! `sampleTime` there is one internal step, and the FMU computes what the .ssp system
//! computes in our master at that step, to the bit (a test in tests/).

pub mod calibrated;

use std::marker::PhantomData;
use std::sync::OnceLock;

use fmu_src::nested::Nested;
use fmu_src::{
    Causality, DefaultExperiment, Model, ModelError, ModelInfo, Start, Store, VarType, Variable, Vr,
};
use seat_physics::{floor, FloorHistory, FloorPath, Kind};
use seat_plant::SeatPlant;
use serde::{Deserialize, Serialize};

/// What makes one seat FMU of the three.
pub trait SeatKind: Clone + Send + 'static {
    /// The controller model (`NoController` for the passive seat).
    type Control: Model;
    const KIND: Kind;
    const INFO: ModelInfo;
    /// The calibrated set, `component.variable` as in the kind's .ssp system.
    const CALIBRATED: &'static [(&'static str, f64)];
    /// Plant parameters and outputs this kind does not use (another kind's actuator).
    const UNUSED: &'static [&'static str];
    /// Initial unknowns that, for this kind, do not depend on knowns SeatPlant declares for
    /// them (its declaration covers every kind): (unknown, those knowns).
    const INDEPENDENT: &'static [(&'static str, &'static [&'static str])];
    /// The table, made once per process.
    fn layout() -> &'static Layout;
}

const MR_PARAMETERS: &[&str] = &[
    "a1_mr", "a0_mr", "b2_mr", "b1_mr", "b0_mr", "i_max", "k_mr", "t_mr", "u_mr_max", "i_mr",
];
/// The semi-active seat's damper is the MR damper: no valves, no hydraulic damper.
const SEMI_ACTIVE_UNUSED: &[&str] = &[
    "R",
    "T_0",
    "kappa",
    "p_s",
    "A_max",
    "u_max",
    "k_I",
    "k_E",
    "t_I",
    "t_E",
    "A_Iv",
    "A_Ev",
    "mdot_I",
    "mdot_E",
    "c_d",
    "c_d_rebound",
    "n_cd",
    "m_cd_ref",
];
const PASSIVE_UNUSED: &[&str] = &[
    "a1_mr", "a0_mr", "b2_mr", "b1_mr", "b0_mr", "i_max", "k_mr", "t_mr", "u_mr_max", "i_mr", "R",
    "T_0", "kappa", "p_s", "A_max", "u_max", "k_I", "k_E", "t_I", "t_E", "A_Iv", "A_Ev", "mdot_I",
    "mdot_E",
];

/// With a closed spring the step rule has no valve flow, whose rate is the one taken at the
/// buffers (r_free).
const CLOSED_SPRING: &[(&str, &[&str])] = &[("stableStep", &["r_free"])];

/// The author, as the other FMUs name it.
macro_rules! author {
    () => {
        "seat-vibration-fmu contributors"
    };
}

const EXPERIMENT: DefaultExperiment = DefaultExperiment {
    start_time: 0.0,
    stop_time: 10.0,
    step_size: 1e-3,
};

#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Passive;
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct SemiActive;
#[derive(Debug, Clone, Copy, Serialize, Deserialize)]
pub struct Active;

impl SeatKind for Passive {
    type Control = NoController;
    const KIND: Kind = Kind::Passive;
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "PassiveSeat",
        model_name: "PassiveSeat",
        description: "The calibrated passive seat (air spring, hydraulic damper, friction, end-stops) with the seated operator, as one FMU",
        author: author!(),
        version: env!("CARGO_PKG_VERSION"),
        documentation_html: include_str!("../doc/passive-intro.html").trim_ascii_end(),
        default_experiment: EXPERIMENT,
    };
    const CALIBRATED: &'static [(&'static str, f64)] = calibrated::PASSIVE;
    const UNUSED: &'static [&'static str] = PASSIVE_UNUSED;
    const INDEPENDENT: &'static [(&'static str, &'static [&'static str])] = CLOSED_SPRING;
    fn layout() -> &'static Layout {
        static L: OnceLock<Layout> = OnceLock::new();
        L.get_or_init(Layout::new::<Self>)
    }
}

impl SeatKind for SemiActive {
    type Control = semi_active_controller::SemiActiveController;
    const KIND: Kind = Kind::SemiActive;
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "SemiActiveSeat",
        model_name: "SemiActiveSeat",
        description: "The calibrated semi-active seat (MR damper) with its controller and the seated operator, as one FMU",
        author: author!(),
        version: env!("CARGO_PKG_VERSION"),
        documentation_html: include_str!("../doc/semi-active-intro.html").trim_ascii_end(),
        default_experiment: EXPERIMENT,
    };
    const CALIBRATED: &'static [(&'static str, f64)] = calibrated::SEMI_ACTIVE;
    const UNUSED: &'static [&'static str] = SEMI_ACTIVE_UNUSED;
    const INDEPENDENT: &'static [(&'static str, &'static [&'static str])] = CLOSED_SPRING;
    fn layout() -> &'static Layout {
        static L: OnceLock<Layout> = OnceLock::new();
        L.get_or_init(Layout::new::<Self>)
    }
}

impl SeatKind for Active {
    type Control = active_controller::ActiveController;
    const KIND: Kind = Kind::Active;
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "ActiveSeat",
        model_name: "ActiveSeat",
        description: "The calibrated active seat (valves on the air spring) with its controller and the seated operator, as one FMU",
        author: author!(),
        version: env!("CARGO_PKG_VERSION"),
        documentation_html: include_str!("../doc/active-intro.html").trim_ascii_end(),
        default_experiment: EXPERIMENT,
    };
    const CALIBRATED: &'static [(&'static str, f64)] = calibrated::ACTIVE;
    const UNUSED: &'static [&'static str] = MR_PARAMETERS;
    // Its energy counts the buffers of the open spring only.
    const INDEPENDENT: &'static [(&'static str, &'static [&'static str])] = &[(
        "E_mech",
        &["g", "A_ef", "delta_s", "l_s0", "V_res", "p_0", "n_poly"],
    )];
    fn layout() -> &'static Layout {
        static L: OnceLock<Layout> = OnceLock::new();
        L.get_or_init(Layout::new::<Self>)
    }
}

pub type PassiveSeat = Seat<Passive>;
pub type SemiActiveSeat = Seat<SemiActive>;
pub type ActiveSeat = Seat<Active>;

/// The passive seat's controller: none.
#[derive(Debug, Clone, Copy, Default, Serialize, Deserialize)]
pub struct NoController;

impl Model for NoController {
    const INFO: ModelInfo = ModelInfo {
        model_identifier: "NoController",
        model_name: "NoController",
        description: "",
        author: author!(),
        version: env!("CARGO_PKG_VERSION"),
        documentation_html: "",
        default_experiment: EXPERIMENT,
    };
    fn variables() -> &'static [Variable] {
        &[]
    }
    fn new(_: &Store) -> Self {
        NoController
    }
    fn initialize(&mut self, _: &mut Store, _: f64) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _: &mut Store, _: f64, _: f64) -> Result<(), ModelError> {
        Ok(())
    }
}

/// Where each variable of a seat FMU comes from, and the wires inside.
#[derive(Debug)]
pub struct Layout {
    pub variables: Vec<Variable>,
    /// (seat FMU, plant) value references of the parameters, inputs and outputs taken over.
    plant_parameters: Vec<(Vr, Vr)>,
    plant_outputs: Vec<(Vr, Vr)>,
    /// Plant outputs that are calculated parameters, copied after initialization.
    plant_calculated: Vec<(Vr, Vr)>,
    /// (seat FMU, controller): parameters (own and shared with the plant) and outputs.
    control_parameters: Vec<(Vr, Vr)>,
    control_outputs: Vec<(Vr, Vr)>,
    /// Plant output -> controller input, controller output -> plant input.
    to_control: Vec<(Vr, Vr)>,
    to_plant: Vec<(Vr, Vr)>,
    /// The floor inputs: (seat FMU, plant) for q_s and v_s.
    q_s: (Vr, Vr),
    v_s: (Vr, Vr),
    f_base: (Vr, Vr),
    /// The controller's sampleTime, if it has one.
    sample_time: Option<Vr>,
}

impl Layout {
    fn new<K: SeatKind>() -> Layout {
        let plant = SeatPlant::variables();
        let control = <K::Control as Model>::variables();
        let mut vars: Vec<Variable> = Vec::new();
        // For each inner table, the seat FMU's value reference of each variable taken over.
        let mut of_plant: Vec<Option<Vr>> = vec![None; plant.len()];
        let mut of_control: Vec<Option<Vr>> = vec![None; control.len()];
        // The seat FMU's variables declared by the controller.
        let mut from_control: Vec<Vr> = Vec::new();
        let by_name = |table: &'static [Variable], name: &str| {
            table.iter().find(|v| v.name == name).map(|v| v.vr)
        };
        let mut l = Layout {
            variables: Vec::new(),
            plant_parameters: Vec::new(),
            plant_outputs: Vec::new(),
            plant_calculated: Vec::new(),
            control_parameters: Vec::new(),
            control_outputs: Vec::new(),
            to_control: Vec::new(),
            to_plant: Vec::new(),
            q_s: (Vr(0), Vr(0)),
            v_s: (Vr(0), Vr(0)),
            f_base: (Vr(0), Vr(0)),
            sample_time: None,
        };
        for v in plant {
            let floor_input = matches!(v.name, "q_s" | "v_s");
            let wired = v.causality == Causality::Input && !floor_input;
            if wired || v.name == "suspension" || K::UNUSED.contains(&v.name) {
                continue;
            }
            let outer = Vr(vars.len() as u32);
            of_plant[v.vr.index()] = Some(outer);
            vars.push(v.declared(v.name, outer));
            match (v.causality, v.name) {
                (Causality::Input, "q_s") => l.q_s = (outer, v.vr),
                (Causality::Input, _) => l.v_s = (outer, v.vr),
                (Causality::Output, name) => {
                    if name == "F_base" {
                        l.f_base = (outer, v.vr);
                    }
                    l.plant_outputs.push((outer, v.vr))
                }
                (Causality::CalculatedParameter, _) => l.plant_calculated.push((outer, v.vr)),
                _ => l.plant_parameters.push((outer, v.vr)),
            }
        }
        for v in control {
            match v.causality {
                Causality::Input => {
                    let from = by_name(plant, v.name)
                        .unwrap_or_else(|| panic!("no plant output for {}", v.name));
                    l.to_control.push((from, v.vr));
                }
                Causality::Parameter => match by_name(plant, v.name) {
                    // The plant's parameter of that name sets both.
                    Some(p) if of_plant[p.index()].is_some() => {
                        let outer = of_plant[p.index()].expect("taken over");
                        let shared = &mut vars[outer.index()];
                        if shared.causality == Causality::Parameter {
                            assert_eq!(shared.unit, v.unit, "{}", v.name);
                            // What both parts accept (the controller divides by k_mr, k_I, k_E,
                            // which the plant allows to be 0).
                            shared.min = match (shared.min, v.min) {
                                (Some(a), Some(b)) => Some(a.max(b)),
                                (a, b) => a.or(b),
                            };
                            shared.max = match (shared.max, v.max) {
                                (Some(a), Some(b)) => Some(a.min(b)),
                                (a, b) => a.or(b),
                            };
                            of_control[v.vr.index()] = Some(outer);
                            l.control_parameters.push((outer, v.vr));
                        }
                        // Otherwise (the controller's p_as0 beside the plant's calculated
                        // p_as0) it keeps its start value, as in the .ssp system.
                    }
                    Some(_) => {}
                    None => {
                        let outer = Vr(vars.len() as u32);
                        of_control[v.vr.index()] = Some(outer);
                        from_control.push(outer);
                        vars.push(v.declared(v.name, outer));
                        l.control_parameters.push((outer, v.vr));
                        if v.name == "sampleTime" {
                            l.sample_time = Some(outer);
                        }
                    }
                },
                _ => {
                    assert!(vars.iter().all(|o| o.name != v.name), "{} is taken", v.name);
                    let outer = Vr(vars.len() as u32);
                    of_control[v.vr.index()] = Some(outer);
                    from_control.push(outer);
                    vars.push(v.declared(v.name, outer));
                    if v.causality == Causality::Output {
                        l.control_outputs.push((outer, v.vr));
                        if let Some(to) = by_name(plant, v.name) {
                            l.to_plant.push((v.vr, to));
                        }
                    }
                }
            }
        }
        // Dependencies in this table's value references; those on variables wired inside or
        // fixed by the kind are constants here and drop out, and so do those the kind lacks.
        let names: Vec<&'static str> = vars.iter().map(|v| v.name).collect();
        for v in vars.iter_mut() {
            let map = if from_control.contains(&v.vr) {
                &of_control
            } else {
                &of_plant
            };
            let lacks: &[&str] = K::INDEPENDENT
                .iter()
                .find(|(unknown, _)| *unknown == v.name)
                .map_or(&[], |(_, knowns)| knowns);
            let remap = |deps: Option<&'static [Vr]>| {
                deps.map(|d| {
                    let mapped: Vec<Vr> = d
                        .iter()
                        .filter_map(|x| map[x.index()])
                        .filter(|x| !lacks.contains(&names[x.index()]))
                        .collect();
                    // Once per process, for the table's lifetime (it is static).
                    &*Vec::leak(mapped)
                })
            };
            v.dependencies = remap(v.dependencies);
            v.initial_dependencies = remap(v.initial_dependencies);
        }
        // The calibrated set as start values.
        for &(path, value) in K::CALIBRATED {
            let (component, name) = path.split_once('.').expect("component.variable");
            let (table, map) = match component {
                "seat" => (plant, &of_plant),
                "control" => (control, &of_control),
                _ => panic!("{path}: not a seat or control parameter"),
            };
            let vr = by_name(table, name).unwrap_or_else(|| panic!("{path}: no such variable"));
            if let Some(outer) = map[vr.index()] {
                vars[outer.index()].start = Start::Real(value);
            }
        }
        l.variables = vars;
        l
    }

    /// Sets a part's parameter `inner` to the seat FMU's `outer` (Real or Integer).
    fn copy_parameter<M: Model>(store: &Store, part: &mut Nested<M>, outer: Vr, inner: Vr) {
        match M::variables()[inner.index()].ty {
            VarType::Integer => part.set_integer(inner, store.integer(outer)),
            _ => part.set_real(inner, store.real(outer)),
        }
    }
}

/// A seat FMU's model: the plant and the controller, each as the layer drives it.
#[derive(Debug, Clone, Serialize, Deserialize)]
#[serde(bound = "")]
pub struct Seat<K: SeatKind> {
    plant: Nested<SeatPlant>,
    control: Nested<K::Control>,
    start_time: f64,
    /// The floor the master gave at the start of the last step: while the inputs are still
    /// those, F_base is the plant's at the floor that step ended on.
    given: Option<(f64, f64)>,
    /// The floor the plant's last internal step started from.
    last_internal: Option<(f64, f64)>,
    /// The floor velocities at earlier communication points, for a held floor over several
    /// internal steps.
    history: FloorHistory,
    warning: Option<String>,
    #[serde(skip)]
    kind: PhantomData<K>,
}

/// Controller samples one call may take: a bound on the work of one call.
pub const MAX_INTERNAL_STEPS: usize = 100_000;

impl<K: SeatKind> Seat<K> {
    fn fresh() -> Self {
        Seat {
            plant: Nested::new(),
            control: Nested::new(),
            start_time: 0.0,
            given: None,
            last_internal: None,
            history: FloorHistory::default(),
            warning: None,
            kind: PhantomData,
        }
    }

    fn note(&mut self, part: &str, w: Option<String>) {
        if let Some(w) = w {
            let w = format!("{part}: {w}");
            self.warning = Some(match self.warning.take() {
                Some(earlier) => format!("{earlier}; {w}"),
                None => w,
            });
        }
    }

    fn publish(&mut self, store: &mut Store, t: f64) -> Result<(), ModelError> {
        let l = K::layout();
        for &(outer, inner) in &l.plant_outputs {
            store.set_real(outer, self.plant.real(inner, t).map_err(plant_error)?);
        }
        for &(outer, inner) in &l.control_outputs {
            store.set_real(outer, self.control.real(inner, t).map_err(control_error)?);
        }
        Ok(())
    }

    /// The loop's transfer before an internal step from `t`.
    fn close_loop(&mut self, t: f64) -> Result<(), ModelError> {
        let l = K::layout();
        for &(from, to) in &l.to_control {
            let x = self.plant.real(from, t).map_err(plant_error)?;
            self.control.set_real(to, x);
        }
        for &(from, to) in &l.to_plant {
            let x = self.control.real(from, t).map_err(control_error)?;
            self.plant.set_real(to, x);
        }
        Ok(())
    }

    fn leave_initialization(&mut self) -> Result<(), ModelError> {
        self.plant
            .exit_initialization(self.start_time)
            .map_err(plant_error)?;
        self.control
            .exit_initialization(self.start_time)
            .map_err(control_error)
    }
}

fn plant_error(e: ModelError) -> ModelError {
    ModelError(format!("the plant: {e}"))
}
fn control_error(e: ModelError) -> ModelError {
    ModelError(format!("the controller: {e}"))
}

impl<K: SeatKind> Model for Seat<K> {
    const INFO: ModelInfo = K::INFO;
    const LIMIT_HINT: &'static str = SeatPlant::LIMIT_HINT;
    const START_TIMES: (f64, f64) = SeatPlant::START_TIMES;
    const MAX_STEP: f64 = SeatPlant::MAX_STEP;

    fn variables() -> &'static [Variable] {
        &K::layout().variables
    }

    fn check_experiment(start: f64, stop: Option<f64>) -> Result<(), ModelError> {
        SeatPlant::check_experiment(start, stop)?;
        K::Control::check_experiment(start, stop)
    }

    fn new(_: &Store) -> Self {
        Self::fresh()
    }

    fn initialize(&mut self, store: &mut Store, start_time: f64) -> Result<(), ModelError> {
        let l = K::layout();
        *self = Self::fresh();
        self.start_time = start_time;
        let suspension = SeatPlant::variables()
            .iter()
            .find(|v| v.name == "suspension")
            .expect("SeatPlant has suspension")
            .vr;
        self.plant.set_integer(suspension, K::KIND as i32);
        for &(outer, inner) in &l.plant_parameters {
            Layout::copy_parameter(store, &mut self.plant, outer, inner);
        }
        for &(outer, inner) in &l.control_parameters {
            Layout::copy_parameter(store, &mut self.control, outer, inner);
        }
        for (outer, inner) in [l.q_s, l.v_s] {
            self.plant.set_real(inner, store.real(outer));
        }
        // As a propagating master initializes the system: the plant, then the controller on
        // the plant's initial outputs, then the plant on the controller's.
        self.plant.initialize(start_time).map_err(plant_error)?;
        self.close_loop(start_time)?;
        self.plant.initialize(start_time).map_err(plant_error)?;
        self.control.initialize(start_time).map_err(control_error)?;
        for &(outer, inner) in &l.plant_calculated {
            store.set_real(outer, self.plant.store().real(inner));
        }
        self.publish(store, start_time)?;
        let w = self.plant.take_warning();
        self.note("plant", w);
        Ok(())
    }

    fn calculate(&mut self, store: &mut Store, t: f64) -> Result<(), ModelError> {
        let l = K::layout();
        self.leave_initialization()?;
        let now = (store.real(l.q_s.0), store.real(l.v_s.0));
        // The inputs the master set; while they are those the last step started from, the
        // ones the plant's last internal step started from, so that it gives its force at the
        // floor that step ended on.
        let (q_s, v_s) = match (self.given, self.last_internal) {
            (Some(given), Some(internal)) if given == now => internal,
            _ => now,
        };
        self.plant.set_real(l.q_s.1, q_s);
        self.plant.set_real(l.v_s.1, v_s);
        let f = self.plant.real(l.f_base.1, t).map_err(plant_error)?;
        store.set_real(l.f_base.0, f);
        Ok(())
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError> {
        let l = K::layout();
        self.leave_initialization()?;
        let period = l.sample_time.map_or(0.0, |vr| store.real(vr));
        let n = if period > 0.0 && h > period * (1.0 + 1e-9) {
            let n = (h / period * (1.0 - 1e-9)).ceil();
            if n > MAX_INTERNAL_STEPS as f64 {
                return Err(format!(
                    "communicationStepSize {h} s would take {n:.0} controller samples of \
                     sampleTime = {period} s, more than {MAX_INTERNAL_STEPS} per call: take \
                     shorter communication steps"
                )
                .into());
            }
            n as usize
        } else {
            1
        };
        let (q_s, v_s) = (store.real(l.q_s.0), store.real(l.v_s.0));
        let (dq, dv) = (
            store.input_derivatives(l.q_s.0),
            store.input_derivatives(l.v_s.0),
        );
        let (has_dq, has_dv) = (
            store.has_input_derivatives(l.q_s.0),
            store.has_input_derivatives(l.v_s.0),
        );
        // Over more than one internal step: the floor the plant would follow over the whole
        // step (the master's derivatives, or the plant's reconstruction of a held floor).
        let path = (n > 1).then(|| {
            let velocity = if has_dv {
                floor::taylor(v_s, dv)
            } else {
                self.history.velocity(t, v_s)
            };
            let path = FloorPath::new(q_s, velocity);
            if has_dq {
                path.with_displacement_taylor(dq)
            } else {
                path
            }
        });
        for i in 0..n {
            let at = |k: usize| match k {
                0 => t,
                k if k == n => t + h,
                k => t + h * k as f64 / n as f64,
            };
            let (a, b) = (at(i), at(i + 1));
            match &path {
                // One internal step: what the master gave, as it gave it.
                None => {
                    self.plant.set_real(l.q_s.1, q_s);
                    self.plant.set_real(l.v_s.1, v_s);
                    if has_dq {
                        self.plant.set_input_derivatives(l.q_s.1, dq);
                    }
                    if has_dv {
                        self.plant.set_input_derivatives(l.v_s.1, dv);
                    }
                }
                Some(path) => {
                    let tau = a - t;
                    let f = path.at(tau);
                    let (dq_at, dv_at) = path.derivatives_at(tau);
                    self.plant.set_real(l.q_s.1, f.q_s);
                    self.plant.set_real(l.v_s.1, f.v_s);
                    self.plant.set_input_derivatives(l.q_s.1, dq_at);
                    self.plant.set_input_derivatives(l.v_s.1, dv_at);
                }
            }
            self.last_internal = Some((
                self.plant.store().real(l.q_s.1),
                self.plant.store().real(l.v_s.1),
            ));
            self.close_loop(a)?;
            self.control.do_step(a, b - a).map_err(control_error)?;
            self.plant.do_step(a, b - a).map_err(plant_error)?;
            let w = self.control.take_warning();
            self.note("controller", w);
            let w = self.plant.take_warning();
            self.note("plant", w);
        }
        self.history.push(t, v_s);
        self.given = Some((q_s, v_s));
        self.publish(store, t + h)
    }

    fn take_warning(&mut self) -> Option<String> {
        self.warning.take()
    }

    fn validate_state(&self, store: &Store) -> Result<(), String> {
        let l = K::layout();
        self.plant
            .validate()
            .map_err(|e| format!("the plant: {e}"))?;
        self.control
            .validate()
            .map_err(|e| format!("the controller: {e}"))?;
        let same = |outer: Vr, inner: &Store, vr: Vr| inner.value(vr) == store.value(outer);
        let parameters_agree = l
            .plant_parameters
            .iter()
            .all(|&(o, i)| same(o, self.plant.store(), i))
            && l.control_parameters
                .iter()
                .all(|&(o, i)| same(o, self.control.store(), i));
        let finite = self.start_time.is_finite()
            && self.history.is_finite()
            && [self.given, self.last_internal]
                .iter()
                .flatten()
                .all(|(q, v)| q.is_finite() && v.is_finite());
        if !(parameters_agree && finite) {
            return Err("the plant's or controller's parameters differ from the seat's".into());
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tables<K: SeatKind>() {
        fmu_src::check_table(Seat::<K>::variables()).unwrap();
    }

    #[test]
    fn the_three_tables_are_well_formed() {
        tables::<Passive>();
        tables::<SemiActive>();
        tables::<Active>();
    }
}
