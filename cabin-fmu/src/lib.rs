//! `Cabin`: the cab body on elastomer mounts over the machine frame, carrying the seat (issue
//! 13). Frame motion and the seat's force in, the floor motion at the seat mounting out. The
//! physics is `seat_physics::cabin`; this file declares the variables and wraps it.

use fmu_src::{DefaultExperiment, Model, ModelError, ModelInfo, Store, Variable, Vr};
use seat_physics::{floor, Cab, CabState, Floor, FloorHistory, FloorPath};
use serde::{Deserialize, Serialize};

#[allow(non_upper_case_globals)]
pub mod vars {
    use fmu_src::{Variable, Vr};

    const D: super::Cab = super::Cab::DEFAULT;
    const NONE: &[Vr] = &[];
    const MASSES: &[Vr] = &[m_c, m_seat];
    // The undamped mode: the stiffness on cab and seat; the damping ratio adds d_m.
    const MODE: &[Vr] = fmu_src::deps![MASSES, &[k_m]];
    const DAMPED: &[Vr] = fmu_src::deps![MODE, &[d_m]];
    // The weight the mounts carry, and the compression it makes.
    const WEIGHT: &[Vr] = fmu_src::deps![MASSES, &[g]];
    const STATIC: &[Vr] = fmu_src::deps![MODE, &[g]];

    fmu_src::variables! {
        // ---- inputs
        q_f = Variable::real_input(0.0, "Machine frame displacement under the mounts").unit("m").range(-1.0, 1.0);
        v_f = Variable::real_input(0.0, "Machine frame velocity").unit("m/s").range(-10.0, 10.0);
        F_seat = Variable::real_input(0.0, "Vertical force of the seat on the floor, positive up (SeatPlant's F_base: -g m_carried at rest)").unit("N").range(-1e6, 1e6);

        // ---- outputs: q_s and v_s are states (no feedthrough), a_s follows the inputs directly
        q_s = Variable::real_output("Floor displacement at the seat mounting, from the rest position under the cab's weight and g m_seat").unit("m").range(-1.0, 1.0).depends_on(NONE).initially_depends_on(&[q_f]);
        v_s = Variable::real_output("Floor velocity at the seat mounting").unit("m/s").range(-10.0, 10.0).depends_on(NONE).initially_depends_on(&[v_f]);
        a_s = Variable::real_output("Floor acceleration at the seat mounting").unit("m/s2").range(-1000.0, 1000.0).depends_on(&[q_f, v_f, F_seat]).initially_depends_on(fmu_src::deps![WEIGHT, &[F_seat]]);
        delta_m = Variable::real_output("Mount compression (positive: compressed), g (m_c + m_seat) / k_m at rest under the nominal load").unit("m").range(-1.0, 1.0).depends_on(&[q_f]).initially_depends_on(STATIC);
        F_mount = Variable::real_output("Force of the mounts on the cab, positive up (what the frame carries, reversed)").unit("N").range(-1e7, 1e7).depends_on(&[q_f, v_f]).initially_depends_on(WEIGHT);

        // ---- parameters
        m_c = Variable::real_parameter(D.m_c, "Cab mass on the mounts: shell, floor, the seat's fixed base, the operator's legs").unit("kg").range(1.0, 1e5);
        k_m = Variable::real_parameter(D.k_m, "Vertical stiffness of all mounts together").unit("N/m").range(1.0, 1e9);
        d_m = Variable::real_parameter(D.d_m, "Vertical damping of all mounts together").unit("N.s/m").range(0.0, 1e7);
        m_seat = Variable::real_parameter(D.m_seat, "Mass the seat suspension carries, its static load on the floor (set SeatPlant's m_carried): the rest position q_s = q_f refers to it").unit("kg").range(0.0, 1e4);
        g = Variable::real_parameter(D.g, "Gravitational acceleration").unit("m/s2").range(0.0, 100.0);

        // ---- calculated
        f_n = Variable::real_calculated_parameter("Undamped natural frequency of the cab with m_seat rigidly on it").unit("Hz").initially_depends_on(MODE);
        zeta = Variable::real_calculated_parameter("Damping ratio of the mounts with m_seat rigidly on it").initially_depends_on(DAMPED);
        delta_0 = Variable::real_calculated_parameter("Static mount compression under the cab and m_seat").unit("m").initially_depends_on(STATIC);
    }
}

use vars as v;

/// The paragraphs of documentation/index.html above its generated variable table (trimmed:
/// the file ends with a newline, the page has none there).
const DOCUMENTATION: &str = include_str!("../doc/index-intro.html").trim_ascii_end();

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Cabin {
    cab: Option<Cab>,
    x: CabState,
    /// Frame velocity and seat force at the previous communication point, for held inputs.
    frame_history: FloorHistory,
    force_history: FloorHistory,
    /// The frame the initial state was computed on, until the first step.
    anchor: Option<Floor>,
    /// The inputs the last step started from, and the frame, seat force and their slopes at
    /// its end: until the master sets others, a_s is computed there.
    stepped: Option<Stepped>,
}

#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
struct Stepped {
    given: [f64; 3],
    frame: Floor,
    force: f64,
    frame_acceleration: f64,
    force_rate: f64,
}

fn read_cab(store: &Store) -> Cab {
    Cab {
        m_c: store.real(v::m_c),
        k_m: store.real(v::k_m),
        d_m: store.real(v::d_m),
        m_seat: store.real(v::m_seat),
        g: store.real(v::g),
    }
}

fn inputs_now(store: &Store) -> [f64; 3] {
    [
        store.real(v::q_f),
        store.real(v::v_f),
        store.real(v::F_seat),
    ]
}

fn frame_now(store: &Store) -> Floor {
    Floor {
        q_s: store.real(v::q_f),
        v_s: store.real(v::v_f),
    }
}

impl Cabin {
    /// The frame and the seat force over the step from `t` (Taylor where the master gave
    /// derivatives, else the line through the previous point), as polynomials in tau.
    fn paths(&self, store: &Store, t: f64) -> (FloorPath, [f64; 3], [f64; 3]) {
        let v_f = store.real(v::v_f);
        let velocity = if store.has_input_derivatives(v::v_f) {
            floor::taylor(v_f, store.input_derivatives(v::v_f))
        } else {
            self.frame_history.velocity(t, v_f)
        };
        let mut frame = FloorPath::new(store.real(v::q_f), velocity);
        if store.has_input_derivatives(v::q_f) {
            frame = frame.with_displacement_taylor(store.input_derivatives(v::q_f));
        }
        let f = store.real(v::F_seat);
        let force = if store.has_input_derivatives(v::F_seat) {
            floor::taylor(f, store.input_derivatives(v::F_seat))
        } else {
            self.force_history.velocity(t, f)
        };
        (frame, velocity, force)
    }

    fn write(&self, cab: &Cab, store: &mut Store, frame: Floor, force: f64) {
        let a = cab.acceleration(&self.x, frame, force);
        store.set_real(v::q_s, self.x[0]);
        store.set_real(v::v_s, self.x[1]);
        store.set_real(v::a_s, a);
        store.set_real(v::delta_m, cab.mount_compression(&self.x, frame));
        store.set_real(v::F_mount, cab.mount_force(&self.x, frame));
    }
}

fn poly(p: &[f64; 3], tau: f64) -> f64 {
    p[0] + tau * (p[1] + tau * p[2])
}

impl Model for Cabin {
    const LIMIT_HINT: &'static str = "a frame motion or seat force no cab sees, or mounts too \
        soft for the load (k_m, m_c)";

    /// Substeps grow with the step, and each call must finish in bounded time.
    const MAX_STEP: f64 = 10.0;

    const INFO: ModelInfo = ModelInfo {
        model_identifier: "Cabin",
        model_name: "Cabin",
        description: "Cab on elastomer mounts over the machine frame, carrying the seat",
        author: "seat-vibration-fmu contributors",
        version: env!("CARGO_PKG_VERSION"),
        documentation_html: DOCUMENTATION,
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 10.0,
            step_size: 1e-3,
        },
    };

    const MAX_OUTPUT_DERIVATIVE_ORDER: u32 = 1;

    fn variables() -> &'static [Variable] {
        v::VARIABLES
    }

    fn new(_: &Store) -> Self {
        Cabin {
            cab: None,
            x: [0.0; 2],
            frame_history: FloorHistory::default(),
            force_history: FloorHistory::default(),
            anchor: None,
            stepped: None,
        }
    }

    fn initialize(&mut self, store: &mut Store, _start_time: f64) -> Result<(), ModelError> {
        let cab = read_cab(store);
        if cab.substeps(1e-3) > 1000 {
            return Err(format!(
                "the mounts are too stiff for the cab mass (sqrt(k_m / m_c) + d_m / m_c = {:.3e} \
                 1/s): raise m_c or lower k_m, d_m",
                cab.fastest_rate()
            )
            .into());
        }
        let frame = frame_now(store);
        // At rest under the nominal load, whatever F_seat a master has set by now.
        self.x = cab.equilibrium(frame, -cab.g * cab.m_seat);
        self.anchor = Some(frame);
        self.frame_history.clear();
        self.force_history.clear();
        self.stepped = None;
        store.set_real(v::f_n, cab.natural_frequency(cab.m_seat));
        store.set_real(v::zeta, cab.damping_ratio(cab.m_seat));
        store.set_real(v::delta_0, cab.g * (cab.m_c + cab.m_seat) / cab.k_m);
        self.write(&cab, store, frame, store.real(v::F_seat));
        self.cab = Some(cab);
        Ok(())
    }

    fn validate_state(&self, store: &Store) -> Result<(), String> {
        let mut values = self.x.to_vec();
        if let Some(f) = self.anchor {
            values.extend([f.q_s, f.v_s]);
        }
        if let Some(s) = self.stepped {
            values.extend(s.given);
            values.extend([
                s.frame.q_s,
                s.frame.v_s,
                s.force,
                s.frame_acceleration,
                s.force_rate,
            ]);
        }
        let finite = values.iter().all(|x| x.is_finite())
            && self.frame_history.is_finite()
            && self.force_history.is_finite();
        if !finite || self.x[0].abs() > 1.0 || self.x[1].abs() > 10.0 {
            return Err("the cab's state is not finite or not physical".into());
        }
        match self.cab {
            Some(c) if c != read_cab(store) => {
                Err("the cab's coefficients differ from its parameters".into())
            }
            _ => Ok(()),
        }
    }

    fn do_step(&mut self, store: &mut Store, t: f64, h: f64) -> Result<(), ModelError> {
        let Some(cab) = self.cab else {
            return Err("the cab was not initialized".into());
        };
        let (frame, velocity, force) = self.paths(store, t);
        // A master that set no frame in initialization mode gives it first here.
        if let Some(f0) = self.anchor.take() {
            let f = frame.at(0.0);
            if f != f0 {
                self.x = cab.equilibrium(f, -cab.g * cab.m_seat);
            }
        }
        let n = cab.substeps(h);
        cab.advance(
            &mut self.x,
            h,
            n,
            |tau| frame.at(tau),
            |tau| poly(&force, tau),
        );
        self.frame_history.push(t, store.real(v::v_f));
        self.force_history.push(t, store.real(v::F_seat));
        let end = frame.at(h);
        let f_end = poly(&force, h);
        // Slopes at the end, for a_s': the frame's acceleration and dF_seat/dt.
        let frame_acceleration = velocity[1] + 2.0 * velocity[2] * h;
        let force_rate = force[1] + 2.0 * force[2] * h;
        self.stepped = Some(Stepped {
            given: inputs_now(store),
            frame: end,
            force: f_end,
            frame_acceleration,
            force_rate,
        });
        self.write(&cab, store, end, f_end);
        Ok(())
    }

    /// a_s (and the mount outputs) at the inputs now set; until the master sets new ones after
    /// a step, at the frame and force that step ended on.
    fn calculate(&mut self, store: &mut Store, _t: f64) -> Result<(), ModelError> {
        let Some(cab) = self.cab else {
            return Ok(());
        };
        let (frame, force) = match self.stepped {
            Some(s) if s.given == inputs_now(store) => (s.frame, s.force),
            _ => (frame_now(store), store.real(v::F_seat)),
        };
        self.write(&cab, store, frame, force);
        Ok(())
    }

    fn output_derivative(&mut self, store: &Store, vr: Vr, _order: u32) -> Result<f64, ModelError> {
        let cab = self.cab.ok_or("the cab was not initialized")?;
        match vr {
            v::q_s => Ok(self.x[1]),
            v::v_s => Ok(store.real(v::a_s)),
            v::a_s => {
                let (frame, a_f, df) = match self.stepped {
                    Some(s) if s.given == inputs_now(store) => {
                        (s.frame, s.frame_acceleration, s.force_rate)
                    }
                    _ => (
                        frame_now(store),
                        store.input_derivatives(v::v_f)[0],
                        store.input_derivatives(v::F_seat)[0],
                    ),
                };
                Ok(cab.jerk(&self.x, frame, store.real(v::a_s), a_f, df))
            }
            _ => Err("only q_s, v_s and a_s have derivatives".into()),
        }
    }
}

// The FMI functions, in the FMU's binary only: a composite FMU that links this model (the
// seat FMUs) exports its own, and two definitions of one symbol do not link.
#[cfg(feature = "export")]
fmu_src::export_fmi!(crate::Cabin);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn variable_table_is_well_formed() {
        fmu_src::check_table(Cabin::variables()).unwrap();
    }
}
