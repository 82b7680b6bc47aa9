//! The seated operator on the scissor-linkage seat (docs/model.md sections 1 and 2), for the three
//! seat kinds. Plain, allocation-free functions of the state; the FMU wraps them.
//!
//! Displacements are measured from static equilibrium, positive up; gravity is carried by the
//! static air-spring pressure and the static preload of the body links.

use nalgebra::{Complex, SMatrix, SVector};
use serde::{Deserialize, Serialize};

use crate::mr::MrDamper;
use crate::pneumatics::{Orifice, Pneumatics};

/// Masses: seat (1) and the four body masses (2 pelvis, 3 viscera, 4 torso, 5 head).
pub const N_MASS: usize = 5;
/// State: q_1..q_5, v_1..v_5, then the air-spring pressure (active seat), the MR current
/// (semi-active seat) and the inlet and exhaust valve areas (active seat).
pub const N_STATE: usize = 2 * N_MASS + 4;
pub const P_AS: usize = 2 * N_MASS;
pub const I_MR: usize = P_AS + 1;
pub const A_I: usize = P_AS + 2;
pub const A_E: usize = P_AS + 3;

/// The seat kinds of the `suspension` parameter.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
pub enum Kind {
    /// Closed air spring, hydraulic damper.
    Passive = 1,
    /// Closed air spring, MR damper driven by u_mr.
    SemiActive = 2,
    /// Air spring inflated and vented through valves driven by u_I, u_E; hydraulic damper.
    Active = 3,
}

impl Kind {
    pub fn from_code(code: i32) -> Option<Kind> {
        match code {
            1 => Some(Kind::Passive),
            2 => Some(Kind::SemiActive),
            3 => Some(Kind::Active),
            _ => None,
        }
    }

    pub fn name(self) -> &'static str {
        match self {
            Kind::Passive => "passive",
            Kind::SemiActive => "semi-active",
            Kind::Active => "active",
        }
    }
}

/// The control signals of the controllable seats.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Controls {
    pub u_mr: f64,
    pub u_i: f64,
    pub u_e: f64,
}

pub type Mat5 = SMatrix<f64, N_MASS, N_MASS>;
pub type Vec5 = SVector<f64, N_MASS>;
pub type State = [f64; N_STATE];

/// The masses (0 seat, 1 pelvis, 2 viscera, 3 torso, 4 head) each body link joins, in the
/// order of the coefficients c_12, c_23, c_24, c_45 (and d_..).
pub const LINKS: [(usize, usize); 4] = [(0, 1), (1, 2), (1, 3), (3, 4)];

/// The ISO 5982-type body coefficients for the reference body mass (docs/model.md 1.1).
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct BodyCoefficients {
    /// m_2 .. m_5 [kg]
    pub m: [f64; 4],
    /// c_12, c_23, c_24, c_45 [N/m]
    pub c: [f64; 4],
    /// d_12, d_23, d_24, d_45 [N s/m]
    pub d: [f64; 4],
    /// The body mass these coefficients describe [kg].
    pub reference_mass: f64,
}

/// SeatPlant's default suspended seat mass m_1 [kg] (frame, cushion base).
pub const SEAT_MASS: f64 = 20.0;

/// What the suspension of SeatPlant's default seat carries for an operator of `body_mass`:
/// [`SEAT_MASS`] and the supported share of the default body.
pub fn default_carried_mass(body_mass: f64) -> f64 {
    SEAT_MASS + BodyCoefficients::DEFAULT.scaled(body_mass).supported_mass()
}

impl BodyCoefficients {
    /// The coefficients from parameters named as SeatPlant's (m_2 .. m_5, c_12 .., d_12 ..,
    /// bodyMassRef).
    pub fn from_parameters(p: impl Fn(&str) -> f64) -> BodyCoefficients {
        let four = |names: [&str; 4]| names.map(&p);
        BodyCoefficients {
            m: four(["m_2", "m_3", "m_4", "m_5"]),
            c: four(["c_12", "c_23", "c_24", "c_45"]),
            d: four(["d_12", "d_23", "d_24", "d_45"]),
            reference_mass: p("bodyMassRef"),
        }
    }

    pub const DEFAULT: BodyCoefficients = BodyCoefficients {
        m: [27.0, 6.0, 17.0, 5.0],
        c: [100_000.0, 60_000.0, 30_000.0, 90_000.0],
        d: [1_500.0, 700.0, 1_200.0, 400.0],
        reference_mass: 75.0,
    };

    /// Every mass, stiffness and damping scaled by `body_mass / reference_mass`, which keeps
    /// the resonance frequencies.
    pub fn scaled(&self, body_mass: f64) -> BodyCoefficients {
        let s = body_mass / self.reference_mass;
        BodyCoefficients {
            m: self.m.map(|x| x * s),
            c: self.c.map(|x| x * s),
            d: self.d.map(|x| x * s),
            reference_mass: body_mass,
        }
    }

    pub fn supported_mass(&self) -> f64 {
        self.m.iter().sum()
    }

    /// The link matrix of eq. 4-5 for link coefficients k = (k_12, k_23, k_24, k_45).
    pub fn link_matrix(k: [f64; 4]) -> Mat5 {
        let mut a = Mat5::zeros();
        for (&(i, j), &k) in LINKS.iter().zip(&k) {
            a[(i, i)] += k;
            a[(j, j)] += k;
            a[(i, j)] -= k;
            a[(j, i)] -= k;
        }
        a
    }

    /// Apparent mass of the body on a rigid seat moving harmonically at `f` Hz: the force the
    /// seat exerts on the body over the seat acceleration, from the same matrices the plant uses.
    pub fn apparent_mass(&self, f: f64) -> Complex<f64> {
        let w = 2.0 * std::f64::consts::PI * f;
        let c = Self::link_matrix(self.c);
        let d = Self::link_matrix(self.d);
        let m = [0.0, self.m[0], self.m[1], self.m[2], self.m[3]];
        // Dynamic stiffness of the five DOFs; the seat (0) is prescribed with unit displacement.
        let kd = |i: usize, j: usize| {
            Complex::new(
                c[(i, j)] - if i == j { w * w * m[i] } else { 0.0 },
                w * d[(i, j)],
            )
        };
        let kbb = SMatrix::<Complex<f64>, 4, 4>::from_fn(|i, j| kd(i + 1, j + 1));
        let kb1 = SVector::<Complex<f64>, 4>::from_fn(|i, _| kd(i + 1, 0));
        let xb = kbb
            .lu()
            .solve(&(-kb1))
            .expect("body dynamic stiffness is regular");
        // The force that prescribes the seat DOF is the seat's force on the body (link 1-2).
        let f_on_body = kd(0, 0) + kd(0, 1) * xb[0];
        f_on_body / Complex::new(-w * w, 0.0)
    }
}

/// q_1'' / q_s'' at `f` Hz of a seat on a suspension of dynamic stiffness `z` (its force on the
/// seat is -z r; k + i w c for a spring and a damper at the seat), carrying `mass`: the seat's
/// mass plus the body's apparent mass at `f`.
pub fn base_excited_response(z: Complex<f64>, f: f64, mass: Complex<f64>) -> Complex<f64> {
    let w2 = (2.0 * std::f64::consts::PI * f).powi(2);
    z / (z - mass * w2)
}

/// The passive suspension: closed air spring, hydraulic damper, friction, end-stops.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
pub struct Suspension {
    /// Effective area A_ef [m2]
    pub a_ef: f64,
    /// Spring leverage delta_s [1]
    pub delta_s: f64,
    /// Spring length at ride height l_s0 [m]
    pub l_s0: f64,
    /// Extra fixed reservoir volume [m3]
    pub v_res: f64,
    /// Atmospheric pressure p_0 [Pa]
    pub p_0: f64,
    /// Polytropic exponent (1 = isothermal, the paper's assumption)
    pub n_poly: f64,
    /// Damper coefficient in compression and in rebound, at the element [N s/m]
    pub c_d: f64,
    pub c_d_rebound: f64,
    /// Load law of the damper: both coefficients scale with (carried mass / m_cd_ref)^n_cd
    /// [1, kg]. n_cd = 0 (the default) is docs/model.md's fixed damper; 0.5 keeps the damping ratio
    /// for every operator, like a damper valve set by the air-spring pressure.
    pub n_cd: f64,
    pub m_cd_ref: f64,
    /// Damper leverage delta_d [1]
    pub delta_d: f64,
    /// Linkage Coulomb friction F_c [N] and the tanh regularization velocity v_eps [m/s]
    pub f_c: f64,
    pub v_eps: f64,
    /// Stribeck term: breakaway friction F_c + F_st at rest, falling to F_c above about v_st
    /// [N, m/s]; F_st = 0 (the default) is the pure Coulomb law of docs/model.md.
    pub f_st: f64,
    pub v_st: f64,
    /// End-stop free travel r_free [m], stiffness k_es [N/m], damping d_es [N s/m]
    pub r_free: f64,
    pub k_es: f64,
    pub d_es: f64,
}

impl Suspension {
    /// The specification's seat (docs/model.md 2, 9): the physics tests' baseline, and what the
    /// semi-active and active seats keep where their calibration does not move it.
    pub const SPECIFICATION: Suspension = Suspension {
        a_ef: 0.0065,
        delta_s: 0.5,
        l_s0: 0.115,
        v_res: 0.0,
        p_0: 101_325.0,
        n_poly: 1.0,
        c_d: 1_400.0,
        c_d_rebound: 1_400.0,
        n_cd: 0.0,
        m_cd_ref: 75.0,
        delta_d: 0.5,
        f_c: 40.0,
        v_eps: 0.005,
        f_st: 0.0,
        v_st: 0.02,
        r_free: 0.04,
        k_es: 50_000.0,
        d_es: 500.0,
    };

    /// The calibrated passive seat, `calibration/passive.json` (a test keeps the two equal):
    /// SeatPlant's defaults, so that an FMU run with no parameter set is the paper's seat.
    pub const CALIBRATED_PASSIVE: Suspension = Suspension {
        c_d: 2676.0,
        c_d_rebound: 2958.0,
        f_c: 1.033,
        v_eps: 0.004,
        l_s0: 0.09728,
        r_free: 0.046,
        n_cd: 0.9058,
        f_st: 52.11,
        v_st: 0.019,
        ..Suspension::SPECIFICATION
    };

    /// The parameter named as SeatPlant's (the inverse of [`Suspension::from_parameters`]).
    pub fn parameter(&self, name: &str) -> Option<f64> {
        Some(match name {
            "A_ef" => self.a_ef,
            "delta_s" => self.delta_s,
            "l_s0" => self.l_s0,
            "V_res" => self.v_res,
            "p_0" => self.p_0,
            "n_poly" => self.n_poly,
            "c_d" => self.c_d,
            "c_d_rebound" => self.c_d_rebound,
            "n_cd" => self.n_cd,
            "m_cd_ref" => self.m_cd_ref,
            "delta_d" => self.delta_d,
            "F_c" => self.f_c,
            "v_eps" => self.v_eps,
            "F_st" => self.f_st,
            "v_st" => self.v_st,
            "r_free" => self.r_free,
            "k_es" => self.k_es,
            "d_es" => self.d_es,
            _ => return None,
        })
    }

    /// The names [`Suspension::parameter`] knows.
    pub const PARAMETERS: [&'static str; 18] = [
        "A_ef",
        "delta_s",
        "l_s0",
        "V_res",
        "p_0",
        "n_poly",
        "c_d",
        "c_d_rebound",
        "n_cd",
        "m_cd_ref",
        "delta_d",
        "F_c",
        "v_eps",
        "F_st",
        "v_st",
        "r_free",
        "k_es",
        "d_es",
    ];

    /// The suspension from parameters named as SeatPlant's.
    pub fn from_parameters(p: impl Fn(&str) -> f64) -> Suspension {
        Suspension {
            a_ef: p("A_ef"),
            delta_s: p("delta_s"),
            l_s0: p("l_s0"),
            v_res: p("V_res"),
            p_0: p("p_0"),
            n_poly: p("n_poly"),
            c_d: p("c_d"),
            c_d_rebound: p("c_d_rebound"),
            n_cd: p("n_cd"),
            m_cd_ref: p("m_cd_ref"),
            delta_d: p("delta_d"),
            f_c: p("F_c"),
            v_eps: p("v_eps"),
            f_st: p("F_st"),
            v_st: p("v_st"),
            r_free: p("r_free"),
            k_es: p("k_es"),
            d_es: p("d_es"),
        }
    }

    /// The suspension as it acts with `carried_mass` on it: the damper's load law applied.
    pub fn at_load(mut self, carried_mass: f64) -> Suspension {
        if self.n_cd != 0.0 {
            let gain = (carried_mass / self.m_cd_ref).powf(self.n_cd);
            self.c_d *= gain;
            self.c_d_rebound *= gain;
        }
        self
    }

    /// Chamber volume at ride height.
    pub fn v0(&self) -> f64 {
        self.a_ef * self.l_s0 + self.v_res
    }

    pub fn volume(&self, r: f64) -> f64 {
        self.a_ef * (self.l_s0 + self.delta_s * r) + self.v_res
    }

    /// Static absolute pressure that carries `load_mass` at ride height:
    /// A_ef (p_as0 - p_0) delta_s = g m.
    pub fn static_pressure(&self, load_mass: f64, g: f64) -> f64 {
        self.p_0 + g * load_mass / (self.a_ef * self.delta_s)
    }

    /// Closed chamber, fixed air mass: p V^n = p_as0 V0^n.
    pub fn closed_pressure(&self, p_as0: f64, r: f64) -> f64 {
        self.pressure_at(p_as0, self.v0(), self.volume(r))
    }

    /// The closed chamber's pressure at volume `vol`, from p_as0 at `v0`; exactly p_as0 there.
    #[inline]
    pub fn pressure_at(&self, p_as0: f64, v0: f64, vol: f64) -> f64 {
        let ratio = v0 / vol;
        if self.n_poly == 1.0 {
            p_as0 * ratio
        } else {
            p_as0 * ratio.powf(self.n_poly)
        }
    }

    /// Linearized stiffness of the air spring at the seat, at ride height [N/m].
    pub fn linear_stiffness(&self, p_as0: f64) -> f64 {
        self.delta_s.powi(2) * self.a_ef.powi(2) * self.n_poly * p_as0 / self.v0()
    }

    /// Hydraulic damper force at the element, F_d = -c_d l_d'.
    pub fn damper_force(&self, l_d_dot: f64) -> f64 {
        let c = if l_d_dot > 0.0 {
            self.c_d_rebound
        } else {
            self.c_d
        };
        -c * l_d_dot
    }

    /// F_fr = -(F_c + F_st exp(-(r'/v_st)^2)) tanh(r'/v_eps): always against r', so it only
    /// dissipates.
    #[inline]
    pub fn friction_force(&self, r_dot: f64) -> f64 {
        let level = if self.f_st == 0.0 {
            self.f_c
        } else {
            let u = r_dot / self.v_st;
            self.f_c + self.f_st * (-u * u).exp()
        };
        -level * crate::math::tanh(r_dot / self.v_eps)
    }

    /// The friction at rest (breakaway), F_c + F_st [N].
    pub fn breakaway_friction(&self) -> f64 {
        self.f_c + self.f_st
    }

    /// End-stop buffer force on the seat. A rubber buffer only pushes: its damping never pulls
    /// the seat back into the stop.
    pub fn end_stop_force(&self, r: f64, r_dot: f64) -> f64 {
        let pen = r.abs() - self.r_free;
        if pen <= 0.0 {
            return 0.0;
        }
        let f = -self.k_es * pen * r.signum() - self.d_es * r_dot;
        if r > 0.0 {
            f.min(0.0)
        } else {
            f.max(0.0)
        }
    }

    /// Elastic energy of the air spring (with the static load) and the end-stops at deflection r.
    pub fn potential_energy(&self, p_as0: f64, r: f64) -> f64 {
        let (v0, v) = (self.v0(), self.volume(r));
        let n = self.n_poly;
        // ∫ p dV from V0 to V for p V^n = p_as0 V0^n
        let work = if n == 1.0 {
            p_as0 * v0 * (v / v0).ln()
        } else {
            p_as0 * v0.powf(n) * (v.powf(1.0 - n) - v0.powf(1.0 - n)) / (1.0 - n)
        };
        let pen = (r.abs() - self.r_free).max(0.0);
        p_as0 * (v - v0) - work + 0.5 * self.k_es * pen * pen
    }
}

/// Floor motion at one instant.
#[derive(Debug, Clone, Copy, Default, PartialEq, Serialize, Deserialize)]
pub struct Floor {
    pub q_s: f64,
    pub v_s: f64,
}

/// Forces and derived quantities at one instant, for outputs.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Forces {
    pub p_as: f64,
    /// Air-spring element force over its static value, A_ef (p_as - p_as0) [N]
    pub f_s: f64,
    /// Damper element force [N]
    pub f_d: f64,
    pub f_fr: f64,
    pub f_es: f64,
    /// Total suspension force on the seat [N]
    pub f_sz: f64,
    /// MR current [A], valve areas [m2] and mass flows [kg/s] in effect
    pub i_mr: f64,
    pub a_i: f64,
    pub a_e: f64,
    pub m_i: f64,
    pub m_e: f64,
}

/// Everything the right-hand side needs, fixed after initialization.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Plant {
    pub kind: Kind,
    pub susp: Suspension,
    pub body: BodyCoefficients,
    pub mr: MrDamper,
    pub pn: Pneumatics,
    pub m_1: f64,
    pub p_as0: f64,
    inv_mass: [f64; N_MASS],
    /// Stiffness and damping of the body links 1-2, 2-3, 2-4, 4-5 (the nonzero pattern of the
    /// link matrices of eq. 4-5, used directly).
    link_c: [f64; 4],
    link_d: [f64; 4],
    /// Chamber volume at ride height.
    v0: f64,
    orifice: Orifice,
}

impl Plant {
    /// A plant for `body` already scaled to the operator, on seat mass `m_1`. Its `susp` is the
    /// suspension at that load ([`Suspension::at_load`]).
    pub fn new(susp: Suspension, body: BodyCoefficients, m_1: f64, g: f64) -> Plant {
        let susp = susp.at_load(m_1 + body.supported_mass());
        let masses = [m_1, body.m[0], body.m[1], body.m[2], body.m[3]];
        // A massless body DOF (body mass 0) carries no link either; it is frozen.
        let inv_mass = masses.map(|m| if m > 0.0 { 1.0 / m } else { 0.0 });
        Plant {
            kind: Kind::Passive,
            susp,
            body,
            mr: MrDamper::DEFAULT,
            pn: Pneumatics::DEFAULT,
            m_1,
            p_as0: susp.static_pressure(m_1 + body.supported_mass(), g),
            inv_mass,
            link_c: body.c,
            link_d: body.d,
            v0: 0.0,
            orifice: Pneumatics::DEFAULT.orifice(),
        }
        .derived()
    }

    /// Recomputes the per-run constants from the parameters.
    fn derived(mut self) -> Plant {
        self.v0 = self.susp.v0();
        self.orifice = self.pn.orifice();
        self
    }

    /// The forces of the body links on their lower and upper masses: link k between masses
    /// (i, j) pulls i with +f_k and j with -f_k.
    #[inline]
    fn link_forces(&self, x: &State) -> [f64; 4] {
        let (c, d) = (&self.link_c, &self.link_d);
        let v = &x[N_MASS..2 * N_MASS];
        let link = |k: usize| {
            let (i, j) = LINKS[k];
            c[k] * (x[j] - x[i]) + d[k] * (v[j] - v[i])
        };
        [link(0), link(1), link(2), link(3)]
    }

    /// The same plant as a seat of another kind, with its MR damper and valves.
    pub fn with_kind(mut self, kind: Kind, mr: MrDamper, pn: Pneumatics) -> Plant {
        self.kind = kind;
        self.mr = mr;
        self.pn = pn;
        self.derived()
    }

    /// The mass the suspension carries: seat frame and supported body.
    pub fn carried_mass(&self) -> f64 {
        self.m_1 + self.body.supported_mass()
    }

    /// The vertical force of the seat on the floor at its mounting, positive up: the reaction
    /// to the suspension's force on the seat plus the static weight it carries (the linkage is
    /// massless, so it passes both on). At rest -g times [`Plant::carried_mass`].
    pub fn floor_force(&self, forces: &Forces, g: f64) -> f64 {
        -(forces.f_sz + g * self.carried_mass())
    }

    pub fn masses(&self) -> [f64; N_MASS] {
        [
            self.m_1,
            self.body.m[0],
            self.body.m[1],
            self.body.m[2],
            self.body.m[3],
        ]
    }

    /// State at static equilibrium on a floor at `floor`, the seat `r_0` off ride height, the
    /// body resting on it and everything moving with the floor.
    pub fn equilibrium(&self, floor: Floor, r_0: f64) -> State {
        let mut x = [0.0; N_STATE];
        for i in 0..N_MASS {
            x[i] = floor.q_s + r_0;
            x[N_MASS + i] = floor.v_s;
        }
        x[P_AS] = self.susp.closed_pressure(self.p_as0, r_0);
        x
    }

    /// The MR current, valve areas and flows in effect: the lag states, or, for a time constant
    /// of zero (an ideal driver or valve), the target itself.
    fn actuators(&self, x: &State, u: Controls) -> (f64, f64, f64) {
        let ideal = |t: f64, state: f64, target: f64| if t > 0.0 { state } else { target };
        let i = match self.kind {
            Kind::SemiActive => ideal(self.mr.t_mr, x[I_MR], self.mr.current_target(u.u_mr)),
            _ => 0.0,
        };
        let (a_i, a_e) = match self.kind {
            Kind::Active => (
                ideal(self.pn.t_i, x[A_I], self.pn.area_target(u.u_i, self.pn.k_i)),
                ideal(self.pn.t_e, x[A_E], self.pn.area_target(u.u_e, self.pn.k_e)),
            ),
            _ => (0.0, 0.0),
        };
        (i, a_i, a_e)
    }

    #[inline]
    pub fn forces(&self, x: &State, floor: Floor, u: Controls) -> Forces {
        let s = &self.susp;
        let r = x[0] - floor.q_s;
        let r_dot = x[N_MASS] - floor.v_s;
        let (i_mr, a_i, a_e) = self.actuators(x, u);
        let p_as = match self.kind {
            Kind::Active => x[P_AS],
            _ => s.pressure_at(self.p_as0, self.v0, s.volume(r)),
        };
        let (m_i, m_e) = match self.kind {
            Kind::Active => (
                self.orifice.mass_flow(a_i, self.pn.p_s, p_as),
                self.orifice.mass_flow(a_e, p_as, self.pn.p_0),
            ),
            _ => (0.0, 0.0),
        };
        let f_s = s.a_ef * (p_as - self.p_as0);
        let l_d_dot = s.delta_d * r_dot;
        let f_d = match self.kind {
            Kind::SemiActive => self.mr.force(i_mr, l_d_dot),
            _ => s.damper_force(l_d_dot),
        };
        let f_fr = s.friction_force(r_dot);
        let f_es = s.end_stop_force(r, r_dot);
        Forces {
            p_as,
            f_s,
            f_d,
            f_fr,
            f_es,
            f_sz: s.delta_s * f_s + s.delta_d * f_d + f_fr + f_es,
            i_mr,
            a_i,
            a_e,
            m_i,
            m_e,
        }
    }

    /// dx/dt of eq. 2, M q'' + D q' + C q = F_sz, with the actuator lags and, for the active
    /// seat, the pressure of eq. 15 (polytropic: p' = n (R T0 (m_I - m_E) - p V') / V).
    pub fn rhs(&self, x: &State, floor: Floor, u: Controls) -> (State, Forces) {
        let forces = self.forces(x, floor, u);
        (self.derivative_with(x, floor, u, &forces), forces)
    }

    /// dx/dt alone: what the integrator evaluates.
    #[inline]
    pub fn derivative(&self, x: &State, floor: Floor, u: Controls) -> State {
        let forces = self.forces(x, floor, u);
        self.derivative_with(x, floor, u, &forces)
    }

    #[inline]
    fn derivative_with(&self, x: &State, floor: Floor, u: Controls, forces: &Forces) -> State {
        let [f12, f23, f24, f45] = self.link_forces(x);
        let f = [forces.f_sz + f12, f23 + f24 - f12, -f23, f45 - f24, -f45];
        let mut dx = [0.0; N_STATE];
        for i in 0..N_MASS {
            dx[i] = x[N_MASS + i];
            dx[N_MASS + i] = f[i] * self.inv_mass[i];
        }
        let lag =
            |t: f64, state: f64, target: f64| if t > 0.0 { (target - state) / t } else { 0.0 };
        match self.kind {
            Kind::Passive => {}
            Kind::SemiActive => {
                dx[I_MR] = lag(self.mr.t_mr, x[I_MR], self.mr.current_target(u.u_mr))
            }
            Kind::Active => {
                let s = &self.susp;
                let r = x[0] - floor.q_s;
                let r_dot = x[N_MASS] - floor.v_s;
                let vol = s.volume(r);
                let vol_dot = s.a_ef * s.delta_s * r_dot;
                let rt = self.pn.r_gas * self.pn.t0;
                dx[P_AS] = s.n_poly * (rt * (forces.m_i - forces.m_e) - x[P_AS] * vol_dot) / vol;
                dx[A_I] = lag(self.pn.t_i, x[A_I], self.pn.area_target(u.u_i, self.pn.k_i));
                dx[A_E] = lag(self.pn.t_e, x[A_E], self.pn.area_target(u.u_e, self.pn.k_e));
            }
        }
        dx
    }

    /// Mechanical energy relative to the ground frame: kinetic, body links, air spring, buffers.
    /// With the floor at rest it can only decrease.
    pub fn energy(&self, x: &State, floor: Floor) -> f64 {
        let m = self.masses();
        let kinetic: f64 = (0..N_MASS)
            .map(|i| 0.5 * m[i] * x[N_MASS + i].powi(2))
            .sum();
        let stretch = [x[1] - x[0], x[2] - x[1], x[3] - x[1], x[4] - x[3]];
        let links: f64 = (0..4)
            .map(|k| 0.5 * self.link_c[k] * stretch[k].powi(2))
            .sum();
        let r = x[0] - floor.q_s;
        let spring = match self.kind {
            // The open spring trades energy with the supply: count only its buffers.
            Kind::Active => 0.5 * self.susp.k_es * (r.abs() - self.susp.r_free).max(0.0).powi(2),
            _ => self.susp.potential_energy(self.p_as0, r),
        };
        kinetic + links + spring
    }

    /// One classical Runge-Kutta step of `dt` from local time `tau`; `floor(tau)` gives the
    /// floor motion within the communication step.
    pub fn rk4_step(
        &self,
        x: &mut State,
        tau: f64,
        dt: f64,
        floor: impl Fn(f64) -> Floor,
        u: Controls,
    ) {
        let add = |x: &State, k: &State, h: f64| {
            let mut y = *x;
            for i in 0..N_STATE {
                y[i] += h * k[i];
            }
            y
        };
        let f_mid = floor(tau + 0.5 * dt);
        let k1 = self.derivative(x, floor(tau), u);
        let k2 = self.derivative(&add(x, &k1, 0.5 * dt), f_mid, u);
        let k3 = self.derivative(&add(x, &k2, 0.5 * dt), f_mid, u);
        let k4 = self.derivative(&add(x, &k3, dt), floor(tau + dt), u);
        for i in 0..N_STATE {
            x[i] += dt / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }

    /// The passive seat as a linear system: q_1'' / q_s'' at `f` Hz for a seat without
    /// friction that stays off its end-stops, with the air spring linearized at ride height and
    /// the damper's mean of compression and rebound. The analytic reference for the frictionless
    /// plant, and the bound of what any friction law can add to it.
    pub fn linear_transmissibility(&self, f: f64) -> Complex<f64> {
        let s = &self.susp;
        let c = s.delta_d.powi(2) * 0.5 * (s.c_d + s.c_d_rebound);
        let mass = self.body.apparent_mass(f) + self.m_1;
        let w = 2.0 * std::f64::consts::PI * f;
        base_excited_response(Complex::new(s.linear_stiffness(self.p_as0), w * c), f, mass)
    }

    /// Linearized natural frequency of the seat with the body taken as a rigid load [Hz].
    pub fn rigid_load_natural_frequency(&self) -> f64 {
        let k = self.susp.linear_stiffness(self.p_as0);
        (k / (self.m_1 + self.body.supported_mass())).sqrt() / (2.0 * std::f64::consts::PI)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const G: f64 = 9.81;

    fn plant(body_mass: f64) -> Plant {
        Plant::new(
            Suspension::SPECIFICATION,
            BodyCoefficients::DEFAULT.scaled(body_mass),
            20.0,
            G,
        )
    }

    #[test]
    fn static_pressure_and_frequency_match_model_md() {
        let p55 = plant(55.0);
        let p98 = plant(98.0);
        assert!((p55.p_as0 / 1e6 - 0.28).abs() < 0.01, "{}", p55.p_as0);
        assert!((p98.p_as0 / 1e6 - 0.38).abs() < 0.01, "{}", p98.p_as0);
        assert!((p55.rigid_load_natural_frequency() - 1.3).abs() < 0.05);
        assert!((p98.rigid_load_natural_frequency() - 1.2).abs() < 0.05);
    }

    #[test]
    fn linear_transmissibility_is_one_at_rest_and_the_oscillator_with_a_rigid_body() {
        let p = plant(55.0);
        let h0 = p.linear_transmissibility(1e-3);
        assert!((h0 - 1.0).norm() < 1e-4, "{h0}");
        // Links a thousand times stiffer: the body is one rigid mass on the seat, so the seat is
        // the base-excited oscillator (k + i w c) / (k - w^2 m + i w c).
        let mut rigid = BodyCoefficients::DEFAULT.scaled(55.0);
        rigid.c = rigid.c.map(|c| c * 1e3);
        rigid.d = rigid.d.map(|d| d * 1e3);
        let p = Plant::new(Suspension::SPECIFICATION, rigid, 20.0, G);
        let (k, c, m) = (
            p.susp.linear_stiffness(p.p_as0),
            0.25 * 1_400.0,
            p.carried_mass(),
        );
        for f in [0.5, 1.3, 2.0, 5.0] {
            let w = 2.0 * std::f64::consts::PI * f;
            let z = Complex::new(k, w * c);
            let sdof = z / (z - m * w * w);
            let h = p.linear_transmissibility(f);
            assert!(
                (h - sdof).norm() < 2e-3 * sdof.norm(),
                "{f} Hz: {h} vs {sdof}"
            );
        }
    }

    #[test]
    fn equilibrium_is_a_fixed_point() {
        let p = plant(75.0);
        let x = p.equilibrium(Floor::default(), 0.0);
        let (dx, f) = p.rhs(&x, Floor::default(), Controls::default());
        assert!(dx.iter().all(|&d| d == 0.0), "{dx:?}");
        assert_eq!(f.p_as, p.p_as0);
    }

    #[test]
    fn apparent_mass_matches_model_md() {
        let body = BodyCoefficients::DEFAULT;
        let m0 = body.apparent_mass(0.01).norm();
        assert!((m0 - 55.0).abs() < 0.01, "static apparent mass {m0}");
        // In phase with the acceleration at rest: the force it takes is + m a.
        assert!(body.apparent_mass(0.01).re > 54.9);
        let (mut f_peak, mut m_peak) = (0.0, 0.0);
        for k in 1..=4000 {
            let f = k as f64 * 0.005;
            let m = body.apparent_mass(f).norm();
            if m > m_peak {
                (f_peak, m_peak) = (f, m);
            }
        }
        let ratio = m_peak / m0;
        assert!((ratio - 1.63).abs() < 0.03, "peak ratio {ratio}");
        assert!((f_peak - 4.85).abs() < 0.15, "peak frequency {f_peak}");
        let r10 = body.apparent_mass(10.0).norm() / m0;
        assert!((r10 - 0.64).abs() < 0.02, "ratio at 10 Hz {r10}");
        // Scaling keeps the shape and the resonance.
        let heavy = body.scaled(98.0);
        let s = 98.0 / 75.0;
        assert!((heavy.apparent_mass(f_peak).norm() / (s * m_peak) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn apparent_mass_agrees_with_time_domain_rhs() {
        // Drive the seat DOF of the plant's own rhs harmonically and measure the body's force;
        // a near-infinite seat mass keeps the seat on its prescribed path within each step.
        let p = Plant::new(Suspension::SPECIFICATION, BodyCoefficients::DEFAULT, 1e9, G);
        let f = 4.0;
        let w = 2.0 * std::f64::consts::PI * f;
        let amp = 1e-3;
        let dt = 1e-4;
        let mut x = [0.0; N_STATE];
        x[N_MASS] = amp * w;
        for i in 1..N_MASS {
            x[N_MASS + i] = amp * w;
        }
        let (mut re, mut im, mut n) = (0.0, 0.0, 0);
        let steps = (12.0 / f / dt) as usize;
        for k in 0..steps {
            let t = k as f64 * dt;
            // Prescribe the seat; integrate the body with the same link matrices.
            x[0] = amp * (w * t).sin();
            x[N_MASS] = amp * w * (w * t).cos();
            let floor = Floor {
                q_s: x[0],
                v_s: x[N_MASS],
            };
            p.rk4_step(&mut x, 0.0, dt, |_| floor, Controls::default());
            if t > 6.0 / f {
                let t1 = t + dt;
                // Force of the body on the seat through link 1-2.
                let (c, d) = (p.link_c[0], p.link_d[0]);
                let fz = c * (amp * (w * t1).sin() - x[1])
                    + d * (amp * w * (w * t1).cos() - x[N_MASS + 1]);
                re += -fz * (w * t1).sin();
                im += -fz * (w * t1).cos();
                n += 1;
            }
        }
        let force_amp = 2.0 * (re * re + im * im).sqrt() / n as f64;
        let measured = force_amp / (amp * w * w);
        let analytic = BodyCoefficients::DEFAULT.apparent_mass(f).norm();
        assert!(
            (measured / analytic - 1.0).abs() < 0.01,
            "time domain {measured} vs frequency domain {analytic}"
        );
    }

    #[test]
    fn stribeck_friction_breaks_away_at_f_c_plus_f_st_slides_at_f_c_and_only_dissipates() {
        let s = Suspension {
            f_c: 10.0,
            f_st: 40.0,
            v_st: 0.02,
            v_eps: 0.005,
            ..Suspension::SPECIFICATION
        };
        // Slope at rest (F_c + F_st) / v_eps, and the level there.
        let h = 1e-9;
        let slope = -(s.friction_force(h) - s.friction_force(-h)) / (2.0 * h);
        assert!((slope / (50.0 / 0.005) - 1.0).abs() < 1e-6, "{slope}");
        let level = 10.0 + 40.0 * (-(0.003f64 / 0.02).powi(2)).exp();
        let expected = level * crate::math::tanh(0.003 / 0.005);
        assert!((s.friction_force(-0.003) - expected).abs() < 1e-12);
        // Well above v_st the pure Coulomb level.
        assert!((s.friction_force(0.2) + 10.0).abs() < 1e-6);
        assert!((s.friction_force(-0.2) - 10.0).abs() < 1e-6);
        for k in -400..=400 {
            let v = k as f64 * 2.5e-4;
            assert!(s.friction_force(v) * v <= 0.0, "friction pushes at {v}");
        }
        // F_st = 0 is docs/model.md's law exactly.
        let plain = Suspension::SPECIFICATION;
        for v in [-0.1, -0.004, 0.0, 0.001, 0.03] {
            assert_eq!(
                plain.friction_force(v),
                -40.0 * crate::math::tanh(v / 0.005)
            );
        }
    }

    #[test]
    fn the_damper_load_law_scales_both_coefficients() {
        let s = Suspension {
            c_d: 2000.0,
            c_d_rebound: 3000.0,
            n_cd: 0.5,
            m_cd_ref: 75.0,
            ..Suspension::SPECIFICATION
        };
        let heavy = s.at_load(4.0 * 75.0);
        assert!((heavy.c_d - 4000.0).abs() < 1e-9 && (heavy.c_d_rebound - 6000.0).abs() < 1e-9);
        assert_eq!(s.at_load(75.0).c_d, 2000.0);
        // n_cd = 0 leaves the damper as given, whatever the load.
        assert_eq!(
            Suspension::SPECIFICATION.at_load(300.0),
            Suspension::SPECIFICATION
        );
        let p = Plant::new(s, BodyCoefficients::DEFAULT.scaled(98.0), 20.0, G);
        let gain = (p.carried_mass() / 75.0).sqrt();
        assert!((p.susp.c_d / (2000.0 * gain) - 1.0).abs() < 1e-12);
    }

    #[test]
    fn parameters_by_name_round_trip() {
        let s = Suspension::CALIBRATED_PASSIVE;
        let back = Suspension::from_parameters(|n| s.parameter(n).expect(n));
        assert_eq!(back, s);
        assert_eq!(s.parameter("nonsense"), None);
        // Every field is named once: a field missed would keep its default above.
        let distinct: std::collections::BTreeSet<_> = Suspension::PARAMETERS.iter().collect();
        assert_eq!(distinct.len(), Suspension::PARAMETERS.len());
        for n in Suspension::PARAMETERS {
            assert!(s.parameter(n).is_some(), "{n}");
        }
    }

    #[test]
    fn potential_energy_is_the_work_of_the_spring_force() {
        let p = plant(75.0);
        let s = p.susp;
        for &r in &[-0.045, -0.02, 0.01, 0.03, 0.048] {
            let h = 1e-6;
            let du = (s.potential_energy(p.p_as0, r + h) - s.potential_energy(p.p_as0, r - h))
                / (2.0 * h);
            let fl = Floor::default();
            let mut x = p.equilibrium(fl, 0.0);
            x[0] = r;
            let f = p.forces(&x, fl, Controls::default());
            let elastic = s.delta_s * f.f_s + f.f_es;
            assert!(
                (du + elastic).abs() < 1e-4 * elastic.abs().max(1.0),
                "r {r}: {du} vs {elastic}"
            );
        }
    }
}
