//! The linear bound of the passive seat (calibration/README.md, fifth round): how high can the
//! Fig. 8 peak go with Table 1's EM3 and EM5 rows within their tolerances, for the seat without
//! friction, whose response is known exactly (`Plant::linear_transmissibility`, tested against
//! the FMU)? A grid of natural frequency and damping ratio per operator, each point evaluated on
//! the target spectra; the best point is then run through the FMUs without friction, and again
//! with the kept friction, to show what the friction that EM6 needs costs.

use floor_excitation::spectral_class;
use fmi_master::Value;
use seat_physics::plant::base_excited_response;
use seat_physics::{BodyCoefficients, Complex, Plant, Suspension};

use crate::experiments::{self, paper, within, Case, Settings};
use crate::{fig8, Kind, Result};

/// One grid point: the seat's parameters and what the linear model predicts.
#[derive(Debug, Clone)]
pub struct Point {
    /// Natural frequency with the body as a rigid load [Hz], damping ratio (of the spring's
    /// low-frequency stiffness and the damper).
    pub f_n: f64,
    pub zeta: f64,
    /// The SeatPlant parameters that give it (n_cd = 0, V_res = 0; `Form::Plain` only).
    pub l_s0: f64,
    pub c_d: f64,
    /// Largest |H| over the Fig. 8 peak band, and where.
    pub peak: f64,
    pub peak_hz: f64,
    /// TFE_z and the rms of the suspension travel [mm] on the target spectra of EM3, EM5, EM6.
    pub tfe: [f64; 3],
    pub travel_rms_mm: [f64; 3],
}

pub const CLASSES: [i32; 3] = [3, 5, 6];
const DF: f64 = 0.005;
const F_MAX: f64 = 40.0;

/// A linear element beside the spring and the damper: is there a linear seat that carries
/// EM6 without friction (calibration/README.md, sixth round)?
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Form {
    /// docs/model.md's seat without friction: the air spring linearized, the damper.
    Plain,
    /// A reservoir behind an orifice: the spring's stiffness is k at low frequency, where the
    /// air flows, and `ratio` k above about `f_t` [Hz], where the orifice closes the reservoir
    /// off (ratio = 1 + V_reservoir / V_spring); on the way the orifice dissipates. A Zener
    /// element: k + (ratio - 1) k i x / (1 + i x), x = f / f_t.
    Reservoir { ratio: f64, f_t: f64 },
    /// An inerter of `b` [kg] between floor and seat, as the linkage's arms would be if their
    /// inertia were that large: force b (q_s'' - q_1'').
    Inerter { b: f64 },
}

impl Form {
    /// The suspension's dynamic stiffness at `f` [Hz] with the spring `k` and damper `c` at
    /// the seat.
    pub fn dynamic_stiffness(self, k: f64, c: f64, f: f64) -> Complex<f64> {
        let w = 2.0 * std::f64::consts::PI * f;
        let plain = Complex::new(k, w * c);
        match self {
            Form::Plain => plain,
            Form::Reservoir { ratio, f_t } => {
                let ix = Complex::new(0.0, f / f_t);
                plain + (ratio - 1.0) * k * ix / (1.0 + ix)
            }
            Form::Inerter { b } => plain - b * w * w,
        }
    }

    pub fn label(self) -> String {
        match self {
            Form::Plain => "spring and damper".into(),
            Form::Reservoir { ratio, f_t } => {
                format!("reservoir: stiffness x{ratio} above {f_t} Hz")
            }
            Form::Inerter { b } => format!("inerter of {b} kg"),
        }
    }

    /// The forms `seatsim bound --forms` scans.
    pub fn scanned() -> Vec<Form> {
        let mut out = vec![Form::Plain];
        for ratio in [2.0, 4.0, 8.0, 16.0] {
            for f_t in [1.0, 2.0, 4.0, 8.0, 16.0] {
                out.push(Form::Reservoir { ratio, f_t });
            }
        }
        out.extend([5.0, 10.0, 20.0, 30.0, 40.0].map(|b| Form::Inerter { b }));
        out
    }
}

/// The grid of natural frequency and damping ratio: (first, step, count) of each.
#[derive(Debug, Clone, Copy)]
pub struct Grid {
    pub f_n: (f64, f64, usize),
    pub zeta: (f64, f64, usize),
}

/// The fifth round's grid: f_n 1.0-2.2 Hz, zeta 0.2-1.0.
pub const BOUND: Grid = Grid {
    f_n: (1.0, 0.05, 25),
    zeta: (0.2, 0.01, 81),
};
/// Wider for the other forms, whose elements add stiffness and damping of their own: f_n
/// 0.7-2.2 Hz, zeta 0.05-1.0.
pub const FORMS: Grid = Grid {
    f_n: (0.7, 0.05, 31),
    zeta: (0.05, 0.01, 96),
};

/// One operator's seat and load and the target spectra, on the frequency grid.
pub struct Spectra {
    plant: Plant,
    f: Vec<f64>,
    mass: Vec<Complex<f64>>,
    psd: Vec<Vec<f64>>,
    /// Each class's sum of `psd` over the grid, the denominator of TFE_z.
    psd_sum: Vec<f64>,
}

impl Spectra {
    /// docs/model.md's defaults otherwise, m_1 = 20 kg.
    pub fn new(body_mass: f64) -> Self {
        let body = BodyCoefficients::DEFAULT.scaled(body_mass);
        let plant = Plant::new(Suspension::SPECIFICATION, body, 20.0, 9.81);
        let n = (F_MAX / DF) as usize;
        let f: Vec<f64> = (1..=n).map(|i| i as f64 * DF).collect();
        // The body's apparent mass does not depend on the seat: one solve per frequency.
        let mass = f
            .iter()
            .map(|&f| body.apparent_mass(f) + plant.m_1)
            .collect();
        let psd: Vec<Vec<f64>> = CLASSES
            .iter()
            .map(|&c| {
                let class = spectral_class(c).expect("EM3, EM5, EM6 exist");
                f.iter().map(|&f| class.target_psd(f)).collect()
            })
            .collect();
        let psd_sum = psd.iter().map(|g| g.iter().sum()).collect();
        Spectra {
            plant,
            f,
            mass,
            psd,
            psd_sum,
        }
    }

    /// Every point of `grid` with `form` beside the spring and the damper.
    pub fn sweep(&self, form: Form, grid: Grid) -> Vec<Point> {
        let m = self.plant.carried_mass();
        let s = &self.plant.susp;
        let mut out = Vec::with_capacity(grid.f_n.2 * grid.zeta.2);
        for i in 0..grid.f_n.2 {
            let f_n = grid.f_n.0 + grid.f_n.1 * i as f64;
            let k = m * (2.0 * std::f64::consts::PI * f_n).powi(2);
            for j in 0..grid.zeta.2 {
                let zeta = grid.zeta.0 + grid.zeta.1 * j as f64;
                let c = 2.0 * zeta * (k * m).sqrt();
                let (mut peak, mut peak_hz) = (0.0, 0.0);
                let mut sums = [[0.0; 2]; 3];
                for (l, &fl) in self.f.iter().enumerate() {
                    let w = 2.0 * std::f64::consts::PI * fl;
                    let h =
                        base_excited_response(form.dynamic_stiffness(k, c, fl), fl, self.mass[l]);
                    if (fig8::LOW.0..fig8::LOW.1).contains(&fl) && h.norm() > peak {
                        (peak, peak_hz) = (h.norm(), fl);
                    }
                    for (q, g) in self.psd.iter().enumerate() {
                        sums[q][0] += h.norm_sqr() * g[l];
                        sums[q][1] += (h - 1.0).norm_sqr() * g[l] / w.powi(4);
                    }
                }
                out.push(Point {
                    f_n,
                    zeta,
                    // k = delta_s^2 A_ef n p_as0 / l_s0 for V_res = 0; c = delta_d^2 c_d.
                    l_s0: s.delta_s.powi(2) * s.a_ef * s.n_poly * self.plant.p_as0 / k,
                    c_d: c / s.delta_d.powi(2),
                    peak,
                    peak_hz,
                    tfe: std::array::from_fn(|q| (sums[q][0] / self.psd_sum[q]).sqrt()),
                    travel_rms_mm: sums.map(|s| 1e3 * (s[1] * DF).sqrt()),
                });
            }
        }
        out
    }
}

/// The fifth round's grid for one operator mass.
pub fn sweep(body_mass: f64) -> Vec<Point> {
    Spectra::new(body_mass).sweep(Form::Plain, BOUND)
}

/// A row against the paper's simulation: TFE_z deviation and s_tz deviation [mm], and whether
/// both are within the targets.
pub fn deviation(class: i32, mass: f64, tfe: f64, s_tz_mm: f64) -> (f64, f64, bool) {
    let (pt, ps, _, _) = paper(Kind::Passive, class, mass).expect("a Table 1 row");
    let (tfe_ok, s_tz_ok) = within(tfe, s_tz_mm, pt, ps);
    (tfe / pt - 1.0, s_tz_mm - ps, tfe_ok && s_tz_ok)
}

/// The point with the highest peak whose EM3 and EM5 rows are within, the stroke taken as
/// `range_factor` times the travel's rms.
pub fn best(points: &[Point], mass: f64, range_factor: f64) -> Option<&Point> {
    points
        .iter()
        .filter(|p| {
            (0..2).all(|q| {
                deviation(
                    CLASSES[q],
                    mass,
                    p.tfe[q],
                    range_factor * p.travel_rms_mm[q],
                )
                .2
            })
        })
        .max_by(|a, b| a.peak.total_cmp(&b.peak))
}

/// What one form reaches for one operator: of the seats with EM3 and EM5 within, the EM6
/// TFE_z deviation nearest the paper's with the Fig. 8 peak in its target's lower bound or
/// above, and with any peak; and whether any seat has all three rows within with that peak.
#[derive(Debug, Clone)]
pub struct FormResult {
    pub form: Form,
    pub with_peak: Option<(f64, Point)>,
    pub any_peak: Option<(f64, Point)>,
    pub all_within_with_peak: bool,
}

pub fn scan_form(spectra: &Spectra, form: Form, mass: f64, range_factor: f64) -> FormResult {
    let mut r = FormResult {
        form,
        with_peak: None,
        any_peak: None,
        all_within_with_peak: false,
    };
    for p in spectra.sweep(form, FORMS) {
        let row = |q: usize| {
            deviation(
                CLASSES[q],
                mass,
                p.tfe[q],
                range_factor * p.travel_rms_mm[q],
            )
        };
        if !(row(0).2 && row(1).2) {
            continue;
        }
        let (em6, _, em6_ok) = row(2);
        let peak_ok = p.peak >= fig8::PEAK.0;
        r.all_within_with_peak |= peak_ok && em6_ok;
        let nearer =
            |best: &Option<(f64, Point)>| best.as_ref().is_none_or(|b| em6.abs() < b.0.abs());
        if peak_ok && nearer(&r.with_peak) {
            r.with_peak = Some((em6, p.clone()));
        }
        if nearer(&r.any_peak) {
            r.any_peak = Some((em6, p));
        }
    }
    r
}

/// `seatsim bound --forms`: every scanned form, both operators.
pub fn forms(threads: usize, range_factor: f64) -> Result<()> {
    println!(
        "Linear seats without friction (target spectra; f_n 0.7-2.2 Hz x zeta 0.05-1.0; s_tz = \
         {range_factor} x the travel's rms). Of the seats with EM3 and EM5 within, the EM6 \
         TFE_z nearest the paper's, with the Fig. 8 peak >= {} and with any peak:",
        fig8::PEAK.0
    );
    let forms = Form::scanned();
    for mass in [55.0, 98.0] {
        let spectra = Spectra::new(mass);
        let results = experiments::parallel_map(
            &forms,
            threads,
            &|&f: &Form| Ok(scan_form(&spectra, f, mass, range_factor)),
            &|_: &Form| {},
        )?;
        println!("\n{mass} kg");
        let show = |best: &Option<(f64, Point)>| match best {
            Some((d, p)) => format!(
                "EM6 {:+.1} % (f_n {:.2} Hz, zeta {:.2}, peak {:.3}, EM5 TFE_z {:.3})",
                100.0 * d,
                p.f_n,
                p.zeta,
                p.peak,
                p.tfe[1]
            ),
            None => "none".into(),
        };
        for r in &results {
            println!(
                "  {}: peak >= {}: {}; any peak: {}",
                r.form.label(),
                fig8::PEAK.0,
                show(&r.with_peak),
                show(&r.any_peak)
            );
        }
        let reach: Vec<String> = results
            .iter()
            .filter(|r| r.all_within_with_peak)
            .map(|r| r.form.label())
            .collect();
        if reach.is_empty() {
            println!(
                "{mass} kg: EM3, EM5 and EM6 within with the peak: none of {} forms",
                forms.len()
            );
        } else {
            println!(
                "{mass} kg: EM3, EM5 and EM6 within with the peak: {}",
                reach.join("; ")
            );
        }
    }
    Ok(())
}

/// The best point of each operator, then its three rows and peak through the FMUs without
/// friction and with the passive system's kept friction.
pub fn run(settings: &Settings, threads: usize, range_factor: f64) -> Result<()> {
    println!(
        "The frictionless passive seat (linear model, target spectra; s_tz = {range_factor} x the \
         travel's rms): the highest Fig. 8 peak with the EM3 and EM5 rows within"
    );
    for mass in [55.0, 98.0] {
        let points = sweep(mass);
        let Some(p) = best(&points, mass, range_factor) else {
            println!("{mass} kg: no point of the grid has both rows within");
            continue;
        };
        println!(
            "\n{mass} kg: f_n {:.2} Hz, zeta {:.2} (l_s0 {:.4} m, c_d {:.0} N s/m): \
             peak {:.3} at {:.2} Hz",
            p.f_n, p.zeta, p.l_s0, p.c_d, p.peak, p.peak_hz
        );
        for (q, &c) in CLASSES.iter().enumerate() {
            let (dt, ds, ok) = deviation(c, mass, p.tfe[q], range_factor * p.travel_rms_mm[q]);
            println!(
                "  linear EM{c}: TFE_z {:.3} ({:+.1} %), s_tz {:.1} mm ({ds:+.1}){}",
                p.tfe[q],
                100.0 * dt,
                range_factor * p.travel_rms_mm[q],
                if ok { "" } else { "  outside" }
            );
        }
        for friction in [false, true] {
            let mut s = settings.clone();
            for (name, x) in [("l_s0", p.l_s0), ("c_d", p.c_d), ("c_d_rebound", p.c_d)] {
                s.overrides
                    .push(("seat".into(), name.into(), Value::Real(x)));
            }
            s.overrides
                .push(("seat".into(), "n_cd".into(), Value::Real(0.0)));
            if !friction {
                for name in ["F_c", "F_st"] {
                    s.overrides
                        .push(("seat".into(), name.into(), Value::Real(0.0)));
                }
            }
            let cases: Vec<Case> = CLASSES
                .iter()
                .map(|&class| Case {
                    kind: Kind::Passive,
                    class,
                    body_mass: mass,
                })
                .collect();
            let runs = experiments::parallel_map(
                &cases,
                threads,
                &|c: &Case| experiments::run_case(c, &s),
                &|_: &Case| {},
            )?;
            let label = if friction {
                "with the kept friction"
            } else {
                "FMUs, no friction"
            };
            for (case, (crit, rec)) in cases.iter().zip(&runs) {
                let (dt, ds, ok) = deviation(case.class, mass, crit.tfe, crit.s_tz_mm);
                let peak = if case.class == 5 {
                    let curve = fig8::curve(Kind::Passive, mass, rec, s.settle, s.step);
                    curve
                        .peak(fig8::LOW)
                        .map(|(f, h)| format!(", peak {h:.3} at {f:.1} Hz"))
                        .unwrap_or_default()
                } else {
                    String::new()
                };
                println!(
                    "  {label} EM{}: TFE_z {:.3} ({:+.1} %), s_tz {:.1} mm ({ds:+.1}){}{peak}",
                    case.class,
                    crit.tfe,
                    100.0 * dt,
                    crit.s_tz_mm,
                    if ok { "" } else { "  outside" }
                );
            }
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_grid_agrees_with_the_plant_and_the_stiffer_seat_isolates_less() {
        let points = sweep(55.0);
        let p = points
            .iter()
            .find(|p| (p.f_n - 1.5).abs() < 1e-9 && (p.zeta - 0.5).abs() < 1e-9)
            .expect("on the grid");
        // The parameters it prints give the plant this natural frequency.
        let susp = Suspension {
            l_s0: p.l_s0,
            c_d: p.c_d,
            c_d_rebound: p.c_d,
            ..Suspension::SPECIFICATION
        };
        let plant = Plant::new(susp, BodyCoefficients::DEFAULT.scaled(55.0), 20.0, 9.81);
        assert!((plant.rigid_load_natural_frequency() - 1.5).abs() < 1e-9);
        let h = plant.linear_transmissibility(p.peak_hz).norm();
        assert!((h / p.peak - 1.0).abs() < 1e-9, "{h} vs {}", p.peak);
        // A stiffer spring at the same damping ratio transmits more of EM5.
        let stiffer = points
            .iter()
            .find(|q| (q.f_n - 2.0).abs() < 1e-9 && (q.zeta - 0.5).abs() < 1e-9)
            .unwrap();
        assert!(stiffer.tfe[1] > p.tfe[1] && stiffer.travel_rms_mm[1] < p.travel_rms_mm[1]);
    }

    #[test]
    fn the_forms_reach_their_limits_and_only_dissipate() {
        let (k, c) = (5_000.0, 800.0);
        let w = |f: f64| 2.0 * std::f64::consts::PI * f;
        let reservoir = Form::Reservoir {
            ratio: 4.0,
            f_t: 2.0,
        };
        // Below f_t the air flows to the reservoir (k), far above it the orifice holds (4 k).
        let low = reservoir.dynamic_stiffness(k, c, 0.01);
        assert!(
            (low.re / k - 1.0).abs() < 1e-4 && (low.im - w(0.01) * c) < 0.02 * k,
            "{low}"
        );
        let high = reservoir.dynamic_stiffness(k, c, 2_000.0);
        assert!((high.re / (4.0 * k) - 1.0).abs() < 1e-5, "{high}");
        // The orifice only dissipates, most at f_t: (ratio - 1) k / 2.
        let loss = |f: f64| reservoir.dynamic_stiffness(k, c, f).im - w(f) * c;
        assert!((0..400).all(|i| loss(0.05 * (i + 1) as f64) >= 0.0));
        assert!((loss(2.0) / (1.5 * k) - 1.0).abs() < 1e-12);
        assert!(loss(1.5) < loss(2.0) && loss(2.7) < loss(2.0));
        // The inerter: on a rigid mass m the seat transmits b / (b + m) far above resonance.
        let (b, m) = (20.0, 60.0);
        let inerter = Form::Inerter { b };
        let z = inerter.dynamic_stiffness(k, c, 3.0);
        assert!((z.re - (k - b * w(3.0).powi(2))).abs() < 1e-9);
        let h = base_excited_response(
            inerter.dynamic_stiffness(k, c, 500.0),
            500.0,
            Complex::new(m, 0.0),
        );
        assert!((h.norm() / (b / (b + m)) - 1.0).abs() < 0.01, "{h}");
        assert_eq!(
            Form::Plain.dynamic_stiffness(k, c, 3.0),
            Complex::new(k, w(3.0) * c)
        );
        assert_eq!(Form::scanned().len(), 26);
    }
}
