//! `SeatPlant`: the seated operator (ISO 5982-type 4-mass body) on a scissor-linkage seat with
//! an air spring, a hydraulic or MR damper, linkage friction, end-stop buffers and, for the
//! active seat, inlet and exhaust valves on the air spring (docs/model.md 1, 2, 7).
//!
//! The physics is in the `seat-physics` crate; this file declares the variables and wraps it as
//! an FMI 2.0 co-simulation model.

use fmu_src::{short, DefaultExperiment, Model, ModelError, ModelInfo, Store, Variable};
use seat_physics::integrate::{state_name, MAX_SUBSTEPS};
use seat_physics::plant::{A_E, A_I, I_MR};
use seat_physics::{
    floor, BodyCoefficients, Controls, Floor, FloorHistory, FloorPath, Forces, InputConsistency,
    Kind, Mode, MrDamper, Plant, Pneumatics, State, StepError, Stepper, Suspension, Tolerance,
    N_MASS, N_STATE,
};
use serde::{Deserialize, Serialize};

/// The variables of SeatPlant: names, units and defaults as in docs/model.md.
#[allow(non_upper_case_globals)]
pub mod vars {
    use fmu_src::{Variable, Vr};

    // Each list is smaller ones plus what its unknown reads besides (fmu_src::deps! refuses
    // a name twice).
    // The supported body mass: the body masses at bodyMassRef, scaled.
    const BODY_DEPS: &[Vr] = &[bodyMass, bodyMassRef, m_2, m_3, m_4, m_5];
    const CARRIED_DEPS: &[Vr] = fmu_src::deps![BODY_DEPS, &[m_1]];
    // The static pressure: the carried weight on the spring's area.
    const P0_DEPS: &[Vr] = fmu_src::deps![CARRIED_DEPS, &[g, A_ef, delta_s, p_0]];
    // The spring's stiffness at ride height: its volume and exponent too.
    const F_N_DEPS: &[Vr] = fmu_src::deps![P0_DEPS, &[l_s0, V_res, n_poly]];
    // The pressure at the initial deflection r_0.
    const P_DEPS: &[Vr] = fmu_src::deps![F_N_DEPS, &[r_0]];
    const END_STOPS: &[Vr] = &[r_free, k_es];
    // The suspension force at r_0 (at rest: no damping, no friction).
    const F_DEPS: &[Vr] = fmu_src::deps![P_DEPS, END_STOPS];
    // The energy: the floor velocity moves the whole seat; the active seat's open spring
    // counts its buffers only.
    const E_DEPS: &[Vr] = fmu_src::deps![F_DEPS, &[v_s, suspension]];
    const NONE: &[Vr] = &[];
    // Everything the step rule reads: the stiffest linearization of the whole plant.
    const STEP_DEPS: &[Vr] = fmu_src::deps![
        F_N_DEPS,
        END_STOPS,
        &[
            suspension,
            c_12,
            c_23,
            c_24,
            c_45,
            d_12,
            d_23,
            d_24,
            d_45,
            c_d,
            c_d_rebound,
            n_cd,
            m_cd_ref,
            delta_d,
            F_c,
            v_eps,
            F_st,
            d_es,
            a1_mr,
            a0_mr,
            b2_mr,
            b1_mr,
            b0_mr,
            i_max,
            t_mr,
            R,
            T_0,
            kappa,
            A_max,
            t_I,
            t_E,
        ]
    ];

    const D: [f64; 4] = super::BodyCoefficients::DEFAULT.d;
    const C: [f64; 4] = super::BodyCoefficients::DEFAULT.c;
    const M: [f64; 4] = super::BodyCoefficients::DEFAULT.m;
    const S: super::Suspension = super::Suspension::CALIBRATED_PASSIVE;
    const MR: super::MrDamper = super::MrDamper::DEFAULT;
    const PN: super::Pneumatics = super::Pneumatics::DEFAULT;

    fmu_src::variables! {
        // ---- inputs
        q_s = Variable::real_input(0.0, "Cabin floor (suspension base) displacement").unit("m").range(-1.0, 1.0);
        v_s = Variable::real_input(0.0, "Cabin floor velocity").unit("m/s").range(-10.0, 10.0);
        // A digital controller's output: held over each step (discrete: no derivatives).
        u_mr = Variable::real_input(0.0, "MR damper control voltage, held over each step (semi-active seat; the passive seat ignores it)").unit("V").discrete().range(-1000.0, 1000.0);
        u_I = Variable::real_input(0.0, "Inlet valve control voltage, held over each step (active seat; the passive seat ignores it)").unit("V").discrete().range(-1000.0, 1000.0);
        u_E = Variable::real_input(0.0, "Exhaust valve control voltage, held over each step (active seat; the passive seat ignores it)").unit("V").discrete().range(-1000.0, 1000.0);

        // ---- outputs: functions of the state only, so no direct feedthrough
        a_1 = Variable::real_output("Seat acceleration (the seat accelerometer)").unit("m/s2").range(-1000.0, 1000.0).depends_on(NONE).initially_depends_on(F_DEPS);
        v_1 = Variable::real_output("Seat velocity").unit("m/s").range(-100.0, 100.0).depends_on(NONE).initially_depends_on(&[v_s]);
        q_1 = Variable::real_output("Seat displacement").unit("m").range(-100.0, 100.0).depends_on(NONE).initially_depends_on(&[q_s, r_0]);
        r = Variable::real_output("Suspension deflection q_1 - q_s (0 at ride height)").unit("m").range(-1.0, 1.0).depends_on(NONE).initially_depends_on(&[r_0]);
        r_dot = Variable::real_output("Suspension deflection rate").unit("m/s").range(-100.0, 100.0).depends_on(NONE).initially_depends_on(NONE);
        p_as = Variable::real_output("Air spring absolute pressure").unit("Pa").range(0.0, 1e8).depends_on(NONE).initially_depends_on(P_DEPS);
        F_s = Variable::real_output("Air spring element force over its static value, A_ef (p_as - p_as0)").unit("N").range(-1e7, 1e7).depends_on(NONE).initially_depends_on(P_DEPS);
        i_mr = Variable::real_output("MR damper current (0 but for the semi-active seat)").unit("A").range(0.0, 100.0).depends_on(NONE).initially_depends_on(NONE);
        a_2 = Variable::real_output("Pelvis and thighs acceleration").unit("m/s2").range(-1000.0, 1000.0).depends_on(NONE).initially_depends_on(NONE);
        a_3 = Variable::real_output("Viscera acceleration").unit("m/s2").range(-1000.0, 1000.0).depends_on(NONE).initially_depends_on(NONE);
        a_4 = Variable::real_output("Upper torso acceleration").unit("m/s2").range(-1000.0, 1000.0).depends_on(NONE).initially_depends_on(NONE);
        a_5 = Variable::real_output("Head and neck acceleration").unit("m/s2").range(-1000.0, 1000.0).depends_on(NONE).initially_depends_on(NONE);
        F_d = Variable::real_output("Damper element force").unit("N").range(-1e7, 1e7).depends_on(NONE).initially_depends_on(NONE);
        F_sz = Variable::real_output("Total suspension force on the seat (spring, damper, friction, end-stops)").unit("N").range(-1e7, 1e7).depends_on(NONE).initially_depends_on(F_DEPS);
        E_mech = Variable::real_output("Mechanical energy of seat and body (kinetic, links, closed air spring, buffers); with the floor at rest it can only decrease (the active seat's open spring is not counted)").unit("J").range(-1e9, 1e9).depends_on(NONE).initially_depends_on(E_DEPS);
        A_Iv = Variable::real_output("Inlet valve effective area in effect (active seat)").unit("m2").range(0.0, 1.0).depends_on(NONE).initially_depends_on(NONE);
        A_Ev = Variable::real_output("Exhaust valve effective area in effect (active seat)").unit("m2").range(0.0, 1.0).depends_on(NONE).initially_depends_on(NONE);
        mdot_I = Variable::real_output("Air mass flow into the spring (active seat)").unit("kg/s").range(0.0, 1e3).depends_on(NONE).initially_depends_on(NONE);
        mdot_E = Variable::real_output("Air mass flow out of the spring (active seat)").unit("kg/s").range(0.0, 1e3).depends_on(NONE).initially_depends_on(NONE);
        substeps = Variable::real_output("RK4 substeps the last communication step took (0 before the first step): what internalStep = 0 chose for it").discrete().range(0.0, 20000.0).depends_on(NONE).initially_depends_on(NONE);
        F_base = Variable::real_output("Vertical force of the seat on the cabin floor at its mounting, positive up: the reaction to F_sz plus the weight the suspension carries, so -g m_carried at rest. It depends directly on q_s and v_s (through the deflection and its rate): connect it to a cab model's seat force input").unit("N").range(-1e6, 1e6).depends_on(&[q_s, v_s]).initially_depends_on(F_DEPS);
        seatKind = Variable::real_output("The seat kind this plant runs (the suspension parameter): connect it to a controller's seatKind, which warns about a plant of another kind").discrete().range(1.0, 3.0).depends_on(NONE).initially_depends_on(&[suspension]);

        // ---- seat kind and operator
        suspension = Variable::integer_parameter(1, "Seat kind: 1 passive, 2 semi-active (MR damper), 3 active (valves on the air spring)").range(1.0, 3.0);
        bodyMass = Variable::real_parameter(75.0, "Operator body mass; every body coefficient is scaled by bodyMass / bodyMassRef").unit("kg").range(0.0, 250.0);
        bodyMassRef = Variable::real_parameter(75.0, "Body mass that m_2..m_5, c_ij, d_ij describe").unit("kg").range(1.0, 250.0);
        m_1 = Variable::real_parameter(seat_physics::plant::SEAT_MASS, "Suspended seat mass (frame, cushion base)").unit("kg").range(0.1, 500.0);

        // ---- body (ISO 5982 type), at bodyMassRef
        m_2 = Variable::real_parameter(M[0], "Pelvis and thighs mass").unit("kg").range(0.0, 250.0);
        m_3 = Variable::real_parameter(M[1], "Viscera mass").unit("kg").range(0.0, 250.0);
        m_4 = Variable::real_parameter(M[2], "Upper torso mass").unit("kg").range(0.0, 250.0);
        m_5 = Variable::real_parameter(M[3], "Head and neck mass").unit("kg").range(0.0, 250.0);
        c_12 = Variable::real_parameter(C[0], "Cushion / buttocks stiffness").unit("N/m").range(0.0, 1e8);
        c_23 = Variable::real_parameter(C[1], "Pelvis-viscera stiffness").unit("N/m").range(0.0, 1e8);
        c_24 = Variable::real_parameter(C[2], "Pelvis-torso stiffness").unit("N/m").range(0.0, 1e8);
        c_45 = Variable::real_parameter(C[3], "Torso-head stiffness").unit("N/m").range(0.0, 1e8);
        d_12 = Variable::real_parameter(D[0], "Cushion / buttocks damping").unit("N.s/m").range(0.0, 1e6);
        d_23 = Variable::real_parameter(D[1], "Pelvis-viscera damping").unit("N.s/m").range(0.0, 1e6);
        d_24 = Variable::real_parameter(D[2], "Pelvis-torso damping").unit("N.s/m").range(0.0, 1e6);
        d_45 = Variable::real_parameter(D[3], "Torso-head damping").unit("N.s/m").range(0.0, 1e6);

        // ---- air spring
        g = Variable::real_parameter(9.81, "Gravitational acceleration").unit("m/s2").range(0.0, 100.0);
        A_ef = Variable::real_parameter(S.a_ef, "Air spring effective area").unit("m2").range(1e-5, 1.0);
        delta_s = Variable::real_parameter(S.delta_s, "Spring leverage: the spring moves delta_s r").range(0.01, 10.0);
        l_s0 = Variable::real_parameter(S.l_s0, "Air spring length at ride height").unit("m").range(1e-3, 10.0);
        V_res = Variable::real_parameter(S.v_res, "Additional fixed reservoir volume").unit("m3").range(0.0, 1.0);
        p_0 = Variable::real_parameter(S.p_0, "Atmospheric pressure").unit("Pa").range(0.0, 1e7);
        n_poly = Variable::real_parameter(S.n_poly, "Polytropic exponent of the air (1 isothermal, 1.4 adiabatic)").range(1.0, 1.67);

        // ---- damper, friction, end-stops
        c_d = Variable::real_parameter(S.c_d, "Hydraulic damper coefficient at the element, compression").unit("N.s/m").range(0.0, 1e6);
        c_d_rebound = Variable::real_parameter(S.c_d_rebound, "Hydraulic damper coefficient at the element, rebound").unit("N.s/m").range(0.0, 1e6);
        n_cd = Variable::real_parameter(S.n_cd, "Load exponent of the damper: c_d and c_d_rebound act as c (m_carried / m_cd_ref)^n_cd (0: a fixed damper; 0.5: the same damping ratio for every operator, as a damper valve set by the air-spring pressure)").range(-2.0, 2.0);
        m_cd_ref = Variable::real_parameter(S.m_cd_ref, "Carried mass at which the damper has c_d and c_d_rebound").unit("kg").range(1.0, 1e4);
        delta_d = Variable::real_parameter(S.delta_d, "Damper leverage: the damper moves delta_d r").range(0.01, 10.0);
        F_c = Variable::real_parameter(S.f_c, "Linkage Coulomb friction force").unit("N").range(0.0, 1e5);
        v_eps = Variable::real_parameter(S.v_eps, "Velocity that regularizes sgn as tanh(v / v_eps)").unit("m/s").range(1e-6, 1.0);
        F_st = Variable::real_parameter(S.f_st, "Stribeck excess of the linkage friction: F_fr = -(F_c + F_st exp(-(r_dot / v_st)^2)) tanh(r_dot / v_eps), breakaway F_c + F_st (0: Coulomb)").unit("N").range(0.0, 1e5);
        v_st = Variable::real_parameter(S.v_st, "Stribeck velocity: the friction falls from F_c + F_st at rest to F_c above it").unit("m/s").range(1e-5, 10.0);
        r_free = Variable::real_parameter(S.r_free, "Free travel either side of ride height before the buffers").unit("m").range(0.0, 1.0);
        k_es = Variable::real_parameter(S.k_es, "End-stop buffer stiffness").unit("N/m").range(0.0, 1e8);
        d_es = Variable::real_parameter(S.d_es, "End-stop buffer damping").unit("N.s/m").range(0.0, 1e6);

        // ---- MR damper (semi-active seat)
        a1_mr = Variable::real_parameter(MR.a1, "MR damping per ampere: d_mr = a1_mr i + a0_mr").unit("N.s/(m.A)").range(0.0, 1e6);
        a0_mr = Variable::real_parameter(MR.a0, "MR damping at zero current").unit("N.s/m").range(0.0, 1e6);
        b2_mr = Variable::real_parameter(MR.b2, "MR friction, quadratic: f_mr = b2_mr i^2 + b1_mr i + b0_mr").unit("N/A2").range(-1e5, 1e5);
        b1_mr = Variable::real_parameter(MR.b1, "MR friction, linear").unit("N/A").range(-1e5, 1e5);
        b0_mr = Variable::real_parameter(MR.b0, "MR friction at zero current").unit("N").range(0.0, 1e5);
        i_max = Variable::real_parameter(MR.i_max, "Largest MR current").unit("A").range(0.0, 100.0);
        k_mr = Variable::real_parameter(MR.k_mr, "MR current driver gain: t_mr i' + i = k_mr u_mr").unit("A/V").range(0.0, 100.0);
        t_mr = Variable::real_parameter(MR.t_mr, "MR current driver time constant (0: ideal)").unit("s").range(0.0, 10.0);
        u_mr_max = Variable::real_parameter(MR.u_max, "Largest MR control voltage (u_mr is clamped to [0, u_mr_max])").unit("V").range(0.0, 1000.0);

        // ---- valves and air (active seat)
        R = Variable::real_parameter(PN.r_gas, "Gas constant of air").unit("J/(kg.K)").range(1.0, 1e4);
        T_0 = Variable::real_parameter(PN.t0, "Air temperature").unit("K").range(1.0, 1e4);
        kappa = Variable::real_parameter(PN.kappa, "Isentropic exponent of the orifice flow").range(1.01, 2.0);
        p_s = Variable::real_parameter(PN.p_s, "Supply pressure (absolute)").unit("Pa").range(0.0, 1e8);
        A_max = Variable::real_parameter(PN.a_max, "Largest valve effective area").unit("m2").range(0.0, 1.0);
        u_max = Variable::real_parameter(PN.u_max, "Largest valve control voltage (u_I, u_E are clamped to [0, u_max])").unit("V").range(0.0, 1000.0);
        k_I = Variable::real_parameter(PN.k_i, "Inlet valve gain: t_I A_I' + A_I = k_I u_I").unit("m2/V").range(0.0, 1.0);
        k_E = Variable::real_parameter(PN.k_e, "Exhaust valve gain: t_E A_E' + A_E = k_E u_E").unit("m2/V").range(0.0, 1.0);
        t_I = Variable::real_parameter(PN.t_i, "Inlet valve time constant (0: ideal)").unit("s").range(0.0, 10.0);
        t_E = Variable::real_parameter(PN.t_e, "Exhaust valve time constant (0: ideal)").unit("s").range(0.0, 10.0);

        // ---- simulation
        r_0 = Variable::real_parameter(0.0, "Initial deflection from ride height (free-decay tests)").unit("m").range(-0.2, 0.2);
        internalStep = Variable::real_parameter(0.0, "Internal RK4 step: 0 (default) chooses the substeps automatically from the stability limit of these parameters and an error estimate; a positive value fixes the longest substep (each communication step is split evenly)").unit("s").range(0.0, 0.01);

        // ---- calculated
        p_as0 = Variable::real_calculated_parameter("Static air spring pressure carrying seat and operator at ride height").unit("Pa").initially_depends_on(P0_DEPS);
        m_carried = Variable::real_calculated_parameter("Mass the seat suspension carries, m_1 + m_supported: the floor carries its weight through F_base (a cab model's static load from the seat)").unit("kg").initially_depends_on(CARRIED_DEPS);
        m_supported = Variable::real_calculated_parameter("Body mass supported by the seat (m_2 + m_3 + m_4 + m_5, scaled)").unit("kg").initially_depends_on(BODY_DEPS);
        stableStep = Variable::real_calculated_parameter("Longest RK4 step that is stable on every mode of the plant linearized at its stiffest (friction slope (F_c + F_st) / v_eps and MR damper at zero velocity, end-stops engaged); internalStep = 0 uses 0.9 of it at most").unit("s").initially_depends_on(STEP_DEPS);
        f_n = Variable::real_calculated_parameter("Linearized natural frequency of the seat with the body as a rigid load").unit("Hz").initially_depends_on(F_N_DEPS);
    }
}

use vars as v;

/// The paragraphs of documentation/index.html above its generated variable table (trimmed:
/// the file ends with a newline, the page has none there).
const DOCUMENTATION: &str = include_str!("../doc/index-intro.html").trim_ascii_end();

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct SeatPlant {
    plant: Option<Plant>,
    x: State,
    /// The integrator, made at initialization.
    stepper: Option<Stepper>,
    /// Floor velocities at earlier communication points, for held inputs.
    history: FloorHistory,
    /// The floor and r_0 the initial equilibrium was computed with, until the first step.
    anchor: Option<(Floor, f64)>,
    /// Whether q_s follows v_s, and a warning about it not yet reported.
    inputs: InputConsistency,
    warning: Option<String>,
    /// The floor inputs the last step started from and the floor it ended on: until the master
    /// sets other inputs, F_base is the force on that end floor.
    stepped: Option<(Floor, Floor)>,
}

fn read_plant(store: &Store) -> Plant {
    let named = |name: &str| store.real_by_name(v::VARIABLES, name);
    let body = BodyCoefficients::from_parameters(named);
    let susp = Suspension::from_parameters(named);
    let mr = MrDamper::from_parameters(named);
    let pn = Pneumatics::from_parameters(named);
    let kind = Kind::from_code(store.integer(v::suspension)).unwrap_or(Kind::Passive);
    Plant::new(
        susp,
        body.scaled(store.real(v::bodyMass)),
        store.real(v::m_1),
        store.real(v::g),
    )
    .with_kind(kind, mr, pn)
}

/// The control signals at the communication point.
fn controls_now(store: &Store) -> Controls {
    Controls {
        u_mr: store.real(v::u_mr),
        u_i: store.real(v::u_I),
        u_e: store.real(v::u_E),
    }
}

/// `internalStep` as a stepping mode.
fn mode(store: &Store) -> Mode {
    match store.real(v::internalStep) {
        h if h > 0.0 => Mode::Fixed(h),
        _ => Mode::Automatic,
    }
}

/// The floor over the step from `t`: each input's Taylor polynomial where the master set its
/// derivatives, otherwise the reconstruction of `seat_physics::floor` from earlier points.
fn floor_path(store: &Store, history: &FloorHistory, t: f64) -> FloorPath {
    let v_s = store.real(v::v_s);
    let velocity = if store.has_input_derivatives(v::v_s) {
        floor::taylor(v_s, store.input_derivatives(v::v_s))
    } else {
        history.velocity(t, v_s)
    };
    let path = FloorPath::new(store.real(v::q_s), velocity);
    if store.has_input_derivatives(v::q_s) {
        path.with_displacement_taylor(store.input_derivatives(v::q_s))
    } else {
        path
    }
}

fn floor_now(store: &Store) -> Floor {
    Floor {
        q_s: store.real(v::q_s),
        v_s: store.real(v::v_s),
    }
}

/// The outputs at the state, from dx/dt and the forces there.
fn write_outputs(
    plant: &Plant,
    x: &State,
    store: &mut Store,
    floor: Floor,
    dx: &State,
    f: &Forces,
    substeps: usize,
) {
    let outputs = [
        (v::a_1, dx[N_MASS]),
        (v::v_1, x[N_MASS]),
        (v::q_1, x[0]),
        (v::r, x[0] - floor.q_s),
        (v::r_dot, x[N_MASS] - floor.v_s),
        (v::p_as, f.p_as),
        (v::F_s, f.f_s),
        (v::i_mr, f.i_mr),
        (v::a_2, dx[N_MASS + 1]),
        (v::a_3, dx[N_MASS + 2]),
        (v::a_4, dx[N_MASS + 3]),
        (v::a_5, dx[N_MASS + 4]),
        (v::F_d, f.f_d),
        (v::F_sz, f.f_sz),
        (v::E_mech, plant.energy(x, floor)),
        (v::A_Iv, f.a_i),
        (v::A_Ev, f.a_e),
        (v::mdot_I, f.m_i),
        (v::mdot_E, f.m_e),
        (v::F_base, plant.floor_force(f, store.real(v::g))),
        (v::seatKind, plant.kind as i32 as f64),
        (v::substeps, substeps as f64),
    ];
    for (vr, value) in outputs {
        store.set_real(vr, value);
    }
}

impl Model for SeatPlant {
    const LIMIT_HINT: &'static str = "an input or parameter outside its physical range (a floor \
        motion no cabin makes, a stiffness or damping too high), or internalStep too long for \
        these parameters";

    const INFO: ModelInfo = ModelInfo {
        model_identifier: "SeatPlant",
        model_name: "SeatPlant",
        description: "Seated operator (ISO 5982-type 4-mass body) on a scissor-linkage seat with \
                      air spring, damper, friction and end-stops",
        author: "seat-vibration-fmu contributors",
        version: env!("CARGO_PKG_VERSION"),
        documentation_html: DOCUMENTATION,
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 1e-3,
        },
    };

    fn variables() -> &'static [Variable] {
        v::VARIABLES
    }

    fn new(_store: &Store) -> Self {
        SeatPlant {
            plant: None,
            x: [0.0; N_STATE],
            stepper: None,
            history: FloorHistory::default(),
            anchor: None,
            inputs: InputConsistency::default(),
            warning: None,
            stepped: None,
        }
    }

    fn initialize(&mut self, store: &mut Store, _start_time: f64) -> Result<(), ModelError> {
        let plant = read_plant(store);
        check_magnitudes(&plant, store)?;
        let r_0 = store.real(v::r_0);
        if plant.susp.volume(r_0) <= 0.0 {
            return Err(format!(
                "r_0 = {r_0} m compresses the air spring to nothing (l_s0 + delta_s r_0 <= 0)"
            )
            .into());
        }
        if plant.kind == Kind::Active && plant.p_as0 >= plant.pn.p_s {
            return Err(format!(
                "the static pressure p_as0 = {} Pa needs a supply p_s above it (p_s = {} Pa)",
                plant.p_as0, plant.pn.p_s
            )
            .into());
        }
        let floor = floor_now(store);
        self.x = equilibrium(&plant, floor, r_0);
        self.anchor = Some((floor, r_0));
        self.history.clear();
        self.inputs = InputConsistency::default();
        self.warning = None;
        self.stepped = None;
        let stepper = Stepper::new(&plant, mode(store), Tolerance::DEFAULT);
        let rule = &stepper.rule;
        if rule.max_substep() < MIN_SUBSTEP {
            return Err(format!(
                "these parameters make the plant too stiff to integrate: its fastest mode \
                 decays at {:.3e} 1/s, which needs RK4 steps below {:.1e} s; it comes from {} \
                 (raise v_eps, lower the friction, damping or stiffness, or raise the mass)",
                rule.fastest_rate, rule.stable_step, rule.cause
            )
            .into());
        }
        if let Mode::Fixed(h) = stepper.mode {
            if h > rule.stable_step {
                self.warning = Some(format!(
                    "internalStep = {h} s is beyond RK4's stability limit {:.3e} s for these \
                     parameters (set by {}): the result may diverge; internalStep = 0 chooses \
                     the substeps automatically",
                    rule.stable_step, rule.cause
                ));
            }
        }
        store.set_real(v::p_as0, plant.p_as0);
        store.set_real(v::m_supported, plant.body.supported_mass());
        store.set_real(v::m_carried, plant.carried_mass());
        store.set_real(v::f_n, plant.rigid_load_natural_frequency());
        store.set_real(v::stableStep, stepper.rule.stable_step);
        let (dx, f) = plant.rhs(&self.x, floor, controls_now(store));
        write_outputs(&plant, &self.x, store, floor, &dx, &f, 0);
        self.stepper = Some(stepper);
        self.plant = Some(plant);
        Ok(())
    }

    fn take_warning(&mut self) -> Option<String> {
        self.warning.take()
    }

    /// F_base at the inputs now set; until the master sets new ones after a step, at the floor
    /// that step ended on (the plant's own estimate of the floor there, so a master that reads
    /// the outputs before it sets the inputs gets the force at t + h, not at a stale floor).
    fn calculate(&mut self, store: &mut Store, _t: f64) -> Result<(), ModelError> {
        let Some(plant) = self.plant.as_ref() else {
            return Ok(());
        };
        let now = floor_now(store);
        let floor = match self.stepped {
            Some((given, end)) if given == now => end,
            _ => now,
        };
        let f = plant.forces(&self.x, floor, controls_now(store));
        store.set_real(v::F_base, plant.floor_force(&f, store.real(v::g)));
        Ok(())
    }

    fn validate_state(&self, store: &Store) -> Result<(), String> {
        let finite = |x: &[f64]| x.iter().all(|v| v.is_finite());
        let mut extra = vec![];
        if let Some((f, r_0)) = self.anchor {
            extra.extend([f.q_s, f.v_s, r_0]);
        }
        if let Some((a, b)) = self.stepped {
            extra.extend([a.q_s, a.v_s, b.q_s, b.v_s]);
        }
        let positions_ok = self.plant.is_none()
            || (self.x[..N_MASS].iter().all(|q| q.abs() < 100.0)
                && self.x[N_MASS..2 * N_MASS].iter().all(|v| v.abs() < 1e3)
                && self.x[seat_physics::plant::P_AS] > 0.0);
        let inputs_ok = self.history.is_finite() && self.inputs.is_finite();
        if !(finite(&self.x) && finite(&extra) && positions_ok && inputs_ok) {
            return Err("the plant's state is not finite or not physical".into());
        }
        match (&self.plant, &self.stepper) {
            (None, None) => Ok(()),
            (Some(p), Some(s)) => {
                if *p != read_plant(store) {
                    Err("the plant's coefficients differ from its parameters".into())
                } else if !s.fits(p, mode(store), Tolerance::DEFAULT) {
                    Err(
                        "the integrator's settings differ from internalStep and the parameters"
                            .into(),
                    )
                } else {
                    Ok(())
                }
            }
            _ => Err("the plant and its integrator are not both initialized".into()),
        }
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError> {
        // Borrowed field by field: the plant and its integrator stay in place (no copies).
        let (Some(plant), Some(stepper)) = (self.plant.as_ref(), self.stepper.as_mut()) else {
            return Err("the plant was not initialized".into());
        };
        let path = floor_path(store, &self.history, t);
        // A master that did not set the floor in initialization mode gives it first here: the
        // seat starts at ride height on the floor as it is at the start of the first step.
        if let Some((f0, r_0)) = self.anchor.take() {
            let f = path.at(0.0);
            if f != f0 {
                self.x = equilibrium(plant, f, r_0);
            }
        }
        // Held over the step: a digital controller's output (discrete inputs).
        let u = controls_now(store);
        let (dx, forces) = stepper
            .advance(plant, &mut self.x, h, &path, u)
            .map_err(|e| ModelError(step_error(e, &stepper.rule, h, t)))?;
        self.history.push(t, store.real(v::v_s));
        if let Some(w) = self
            .inputs
            .observe(t, store.real(v::q_s), store.real(v::v_s))
        {
            self.warning = Some(w);
        }
        let floor = path.at(h);
        self.stepped = Some((floor_now(store), floor));
        let r = self.x[0] - floor.q_s;
        if plant.susp.volume(r) <= 0.0 {
            return Err(ModelError(format!(
                "the air spring was compressed to nothing at t = {} (deflection r = {r} m, with \
                 the floor input q_s = {} m, v_s = {} m/s): a floor motion no seat can follow, \
                 or end-stops (k_es, r_free) too soft for this load",
                t + h,
                floor.q_s,
                floor.v_s
            )));
        }
        if plant.kind == Kind::Active && self.x[seat_physics::plant::P_AS] <= 0.0 {
            return Err(ModelError(format!(
                "the air spring pressure fell to zero at t = {}",
                t + h
            )));
        }
        let substeps = stepper.substeps_taken();
        write_outputs(plant, &self.x, store, floor, &dx, &forces, substeps);
        Ok(())
    }
}

/// Static equilibrium at ride height + r_0 on `floor`, actuators at rest.
fn equilibrium(plant: &Plant, floor: Floor, r_0: f64) -> State {
    let mut x = plant.equilibrium(floor, r_0);
    x[I_MR] = 0.0;
    x[A_I] = 0.0;
    x[A_E] = 0.0;
    x
}

/// The shortest substep the automatic rule may need (a step of 1 ms then takes 1e4 substeps),
/// and the shortest internalStep.
const MIN_SUBSTEP: f64 = 1e-7;

/// The lightest body mass, at the operator's size, that is not 0 (none): lighter ones are no
/// part of a body, and a subnormal one's inverse overflows.
const MIN_BODY_MASS: f64 = 1e-3;

/// Refuses, by name, values within their ranges that no seat has and that would defeat the
/// numbers (1 / m overflowing, an internal step too short to count).
fn check_magnitudes(plant: &Plant, store: &Store) -> Result<(), ModelError> {
    for (k, name) in ["m_2", "m_3", "m_4", "m_5"].into_iter().enumerate() {
        let m = plant.body.m[k];
        if m != 0.0 && m < MIN_BODY_MASS {
            return Err(format!(
                "{name} bodyMass / bodyMassRef = {} kg ({name} = {} kg, bodyMass = {} kg): a \
                 body mass is 0 (none) or at least {MIN_BODY_MASS} kg",
                short(m),
                short(store.real_by_name(v::VARIABLES, name)),
                short(store.real(v::bodyMass))
            )
            .into());
        }
    }
    let h = store.real(v::internalStep);
    if h != 0.0 && h < MIN_SUBSTEP {
        return Err(format!(
            "internalStep = {} s: 0 (automatic) or at least {MIN_SUBSTEP:e} s",
            short(h)
        )
        .into());
    }
    Ok(())
}

/// The message of a step the integrator could not take.
fn step_error(e: StepError, rule: &seat_physics::StepRule, h: f64, t: f64) -> String {
    match e {
        StepError::TooStiff { substeps, substep } => format!(
            "communicationStepSize {h} s would take {substeps:.0} internal steps of {substep:.3e} \
             s, more than {MAX_SUBSTEPS} per call: take shorter communication steps{}",
            if rule.stable_step < substep {
                format!(" (or a longer internalStep; the stability limit is {:.3e} s)", rule.stable_step)
            } else {
                format!("; the stiffest term is {}", rule.cause)
            }
        ),
        StepError::NotConverged { state, error } => format!(
            "the integration did not converge by t = {}: {} kept a local error {error:.3e} times \
             its tolerance at {MAX_SUBSTEPS} substeps; likely cause: a stiffness the step rule does \
             not cover (the stiffest term it knows is {})",
            t + h,
            state_name(state),
            rule.cause
        ),
        StepError::NonFinite { substep } => format!(
            "the state became non-finite by t = {}; internalStep = {substep:.3e} s is too long \
             for these parameters (stability limit {:.3e} s, set by {}); 0 chooses automatically",
            t + h,
            rule.stable_step,
            rule.cause
        ),
    }
}

// The FMI functions, in the FMU's binary only: a composite FMU that links this model (the
// seat FMUs) exports its own, and two definitions of one symbol do not link.
#[cfg(feature = "export")]
fmu_src::export_fmi!(crate::SeatPlant);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variable_table_is_well_formed() {
        fmu_src::check_table(SeatPlant::variables()).unwrap();
    }
}
