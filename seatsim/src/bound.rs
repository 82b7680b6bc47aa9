//! The linear bound of the passive seat (calibration/README.md, fifth round): how high can the
//! Fig. 8 peak go with Table 1's EM3 and EM5 rows within their tolerances, for the seat without
//! friction, whose response is known exactly (`Plant::linear_transmissibility`, tested against
//! the FMU)? A grid of natural frequency and damping ratio per operator, each point evaluated on
//! the target spectra; the best point is then run through the FMUs without friction, and again
//! with the kept friction, to show what the friction that EM6 needs costs.

use floor_excitation::spectral_class;
use fmi_master::Value;
use seat_physics::plant::base_excited_response;
use seat_physics::{BodyCoefficients, Plant, Suspension};

use crate::experiments::{self, paper, within, Case, Settings};
use crate::fig8;

/// One grid point: the seat's parameters and what the linear model predicts.
#[derive(Debug, Clone)]
pub struct Point {
    /// Natural frequency with the body as a rigid load [Hz], damping ratio.
    pub f_n: f64,
    pub zeta: f64,
    /// The SeatPlant parameters that give it (n_cd = 0, V_res = 0).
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

/// The grid for one operator mass (MODEL.md's defaults otherwise, m_1 = 20 kg).
pub fn sweep(body_mass: f64) -> Vec<Point> {
    let body = BodyCoefficients::DEFAULT.scaled(body_mass);
    let base = Plant::new(Suspension::DEFAULT, body, 20.0, 9.81);
    let m = base.carried_mass();
    let n = (F_MAX / DF) as usize;
    let f: Vec<f64> = (1..=n).map(|i| i as f64 * DF).collect();
    // The body's apparent mass does not depend on the seat: one solve per frequency.
    let mass: Vec<_> = f
        .iter()
        .map(|&f| body.apparent_mass(f) + base.m_1)
        .collect();
    let psd: Vec<Vec<f64>> = CLASSES
        .iter()
        .map(|&c| {
            let class = spectral_class(c).expect("EM3, EM5, EM6 exist");
            f.iter().map(|&f| class.target_psd(f)).collect()
        })
        .collect();
    let s = &base.susp;
    let mut out = Vec::new();
    for i in 0..=24 {
        let f_n = 1.0 + 0.05 * i as f64;
        let k = m * (2.0 * std::f64::consts::PI * f_n).powi(2);
        for j in 0..=80 {
            let zeta = 0.2 + 0.01 * j as f64;
            let c = 2.0 * zeta * (k * m).sqrt();
            let (mut peak, mut peak_hz) = (0.0, 0.0);
            let mut sums = [[0.0; 3]; 3];
            for (l, &fl) in f.iter().enumerate() {
                let w = 2.0 * std::f64::consts::PI * fl;
                let h = base_excited_response(k, c, fl, mass[l]);
                if (fig8::LOW.0..fig8::LOW.1).contains(&fl) && h.norm() > peak {
                    (peak, peak_hz) = (h.norm(), fl);
                }
                for (q, g) in psd.iter().enumerate() {
                    sums[q][0] += h.norm_sqr() * g[l];
                    sums[q][1] += g[l];
                    sums[q][2] += (h - 1.0).norm_sqr() * g[l] / w.powi(4);
                }
            }
            out.push(Point {
                f_n,
                zeta,
                // k = delta_s^2 A_ef n p_as0 / l_s0 for V_res = 0; c = delta_d^2 c_d.
                l_s0: s.delta_s.powi(2) * s.a_ef * s.n_poly * base.p_as0 / k,
                c_d: c / s.delta_d.powi(2),
                peak,
                peak_hz,
                tfe: sums.map(|s| (s[0] / s[1]).sqrt()),
                travel_rms_mm: sums.map(|s| 1e3 * (s[2] * DF).sqrt()),
            });
        }
    }
    out
}

/// A row against the paper's simulation: TFE_z deviation and s_tz deviation [mm], and whether
/// both are within the targets.
pub fn deviation(class: i32, mass: f64, tfe: f64, s_tz_mm: f64) -> (f64, f64, bool) {
    let (pt, ps, _, _) = paper("passive", class, mass).expect("a Table 1 row");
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

/// The best point of each operator, then its three rows and peak through the FMUs without
/// friction and with the passive system's kept friction.
pub fn run(settings: &Settings, threads: usize, range_factor: f64) -> Result<(), String> {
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
                    kind: "passive",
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
                    let curve = fig8::curve("passive", mass, rec, s.settle, s.step);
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
            ..Suspension::DEFAULT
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
}
