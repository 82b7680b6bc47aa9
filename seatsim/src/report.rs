//! `results/report.md`: Table 1 with its spread over seeds, the convergence checks, the
//! calibration and the Fig. 8 curves, with a reading computed from the numbers (so that a new
//! calibration cannot leave a stale sentence behind).

use std::fmt::Write;

use crate::calibrate::{sig, CalibrationFile};
use crate::experiments::{agreement, markdown, within, within_targets, Criteria, Row, Settings};
use crate::Kind;

/// A transmissibility curve, reduced to what the reading needs.
#[derive(Debug, Clone, PartialEq)]
pub struct CurveSummary {
    pub kind: Kind,
    pub mass: f64,
    pub peak_hz: f64,
    pub peak: f64,
    /// Lowest frequency above the peak where the seat isolates (|H| < 1).
    pub isolates_from_hz: Option<f64>,
    /// Mean |H| over 0.5-4 Hz and over 4-20 Hz.
    pub mean_low: f64,
    pub mean_high: f64,
    /// The peak of the resonance curve ([`crate::fig8::resonance`]) over its usable bins.
    pub resonance: Option<Peak>,
}

/// A curve's peak: where, how high, the normalized random error of that |H1|, and the span
/// of the bins level with it within [`LEVEL`] standard errors.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Peak {
    pub hz: f64,
    pub h: f64,
    pub error: f64,
    pub level: (f64, f64),
}

/// Standard errors of a difference within which a bin is level with the peak (about 95 %).
pub const LEVEL: f64 = 2.0;

impl CurveSummary {
    pub fn new(kind: Kind, mass: f64, f: &[f64], h: &[f64]) -> CurveSummary {
        let band = |a: f64, b: f64| {
            let v: Vec<f64> = f
                .iter()
                .zip(h)
                .filter(|(f, _)| (a..b).contains(*f))
                .map(|(_, h)| *h)
                .collect();
            v.iter().sum::<f64>() / v.len().max(1) as f64
        };
        let (peak_hz, peak) = f
            .iter()
            .zip(h)
            .filter(|(f, _)| (0.5..=20.0).contains(*f))
            .fold((0.0, 0.0), |b, (f, h)| if *h > b.1 { (*f, *h) } else { b });
        let isolates_from_hz = f
            .iter()
            .zip(h)
            .find(|(f, h)| **f > peak_hz && **f <= 20.0 && **h < 1.0)
            .map(|(f, _)| *f);
        CurveSummary {
            kind,
            mass,
            peak_hz,
            peak,
            isolates_from_hz,
            mean_low: band(0.5, 4.0),
            mean_high: band(4.0, 20.0),
            resonance: None,
        }
    }

    /// With the peak of `resonance` over [`crate::fig8::LOW`].
    pub fn with_resonance(mut self, resonance: &crate::fig8::Curve) -> CurveSummary {
        let band = crate::fig8::LOW;
        self.resonance = resonance
            .peak_bin(band)
            .zip(resonance.level_with_peak(band, LEVEL))
            .map(|(i, level)| Peak {
                hz: resonance.f[i],
                h: resonance.h[i],
                error: resonance.error[i],
                level,
            });
        self
    }

    /// "1.40 at 1.10 Hz (random error 0.013; level with it 1.00-1.25 Hz)", or "-".
    pub fn resonance_text(&self) -> String {
        self.resonance.map_or("-".to_owned(), |p| {
            format!(
                "{:.2} at {:.2} Hz (random error {:.3}; level with it {:.2}-{:.2} Hz)",
                p.h, p.hz, p.error, p.level.0, p.level.1
            )
        })
    }
}

/// Everything the report states.
pub struct Study {
    pub settings: Settings,
    /// Table 1 at `settings`.
    pub rows: Vec<Row>,
    /// Table 1 for other seeds.
    pub other_seeds: Vec<(i32, Vec<Criteria>)>,
    /// Table 1 at half the communication step, and over twice the observation period.
    pub half_step: Vec<Criteria>,
    pub double_duration: Vec<Criteria>,
    /// Table 1 with the plant's internalStep fixed at [`FINE_STEP`] instead of automatic.
    pub fine_step: Vec<Criteria>,
    pub curves: Vec<CurveSummary>,
    /// The Fig. 8 statements per operator mass.
    pub fig8: Vec<(f64, Vec<crate::fig8::Statement>)>,
    pub calibrations: Vec<CalibrationFile>,
    /// The hand-written account of the calibration (`calibration/README.md`), if any: linked
    /// from the report, not copied into it.
    pub calibration_notes: Option<String>,
    /// `calibration/<kind>-sensitivity.md` tables, by kind.
    pub sensitivities: Vec<(Kind, String)>,
}

/// The fixed internal step the automatic one is checked against [s].
pub const FINE_STEP: f64 = 1e-5;

/// Text for a Markdown table cell (a `|` would end the cell).
pub fn cell(s: &str) -> String {
    s.replace('|', "\\|")
}

fn pct(x: f64, reference: f64) -> f64 {
    100.0 * (x / reference - 1.0)
}

fn label(r: &Row) -> String {
    format!("{} {} {} kg", r.suspension, r.input, r.body_mass_kg)
}

impl Study {
    /// Smallest and largest TFE_z and s_tz of row `i` over all seeds.
    fn spread(&self, i: usize) -> ((f64, f64), (f64, f64)) {
        let r = &self.rows[i];
        let mut t = (r.tfe, r.tfe);
        let mut s = (r.s_tz_mm, r.s_tz_mm);
        for (_, c) in &self.other_seeds {
            t = (t.0.min(c[i].tfe), t.1.max(c[i].tfe));
            s = (s.0.min(c[i].s_tz_mm), s.1.max(c[i].s_tz_mm));
        }
        (t, s)
    }

    fn seeds(&self) -> String {
        let mut v = vec![self.settings.seed];
        v.extend(self.other_seeds.iter().map(|(s, _)| *s));
        v.iter()
            .map(|s| s.to_string())
            .collect::<Vec<_>>()
            .join(", ")
    }

    /// Largest |change(row, other row)| against `other`, and its row.
    fn largest(
        &self,
        other: &[Criteria],
        change: impl Fn(&Row, &Criteria) -> f64,
    ) -> (f64, String) {
        self.rows
            .iter()
            .zip(other)
            .map(|(r, c)| (change(r, c), label(r)))
            .fold((0.0, String::new()), |b, x| {
                if x.0.abs() > b.0.abs() {
                    x
                } else {
                    b
                }
            })
    }

    /// Largest |change| of TFE_z [%] against `other`, and its row.
    fn largest_change(&self, other: &[Criteria]) -> (f64, String) {
        self.largest(other, |r, c| pct(c.tfe, r.tfe))
    }

    /// The sentence on the automatic internal step against the fine fixed one.
    pub fn internal_step(&self) -> String {
        let (t, tr) = self.largest_change(&self.fine_step);
        let (m, mr) = self.largest(&self.fine_step, |r, c| c.s_tz_mm - r.s_tz_mm);
        let within = t.abs() <= 0.1 && m.abs() <= 0.2;
        format!(
            "The automatic internal step (internalStep = 0) against internalStep = {FINE_STEP:e} s: \
             TFE_z differs by at most {:+.3} % ({tr}), s_tz by at most {:+.3} mm ({mr}), {} \
             (0.1 % and 0.2 mm).",
            -t / (1.0 + t / 100.0),
            -m,
            if within {
                "within the target"
            } else {
                "outside the target"
            }
        )
    }

    /// How many of the Fig. 8 statements hold.
    pub fn fig8_agreement(&self) -> String {
        let all: Vec<&crate::fig8::Statement> = self.fig8.iter().flat_map(|(_, s)| s).collect();
        format!(
            "{} of {} Fig. 8 statements hold for the two masses",
            all.iter().filter(|s| s.holds).count(),
            all.len()
        )
    }

    /// The convergence sentence, also used by the tests.
    pub fn convergence(&self) -> String {
        let (h, hr) = self.largest_change(&self.half_step);
        let (d, dr) = self.largest_change(&self.double_duration);
        let verdict = |x: f64| {
            if x.abs() <= 1.0 {
                "within the 1 % target"
            } else {
                "outside the 1 % target"
            }
        };
        format!(
            "Halving the communication step changes TFE_z by at most {h:+.2} % ({hr}), {}; \
             doubling the observation period by at most {d:+.2} % ({dr}), {}.",
            verdict(h),
            verdict(d)
        )
    }

    pub fn markdown(&self) -> String {
        let s = &self.settings;
        let mut r = String::from("# Reproduction of Maciejewski et al., Table 1 and Fig. 8\n\n");
        let _ = write!(
            r,
            "Generated by `seatsim report`: every run goes through the packaged FMUs (SeatExcitation, \
             SeatPlant, the controllers) wired by the SSP files, {} ms communication step, {} s simulated \
             of which the first {} s settle, floor seed {}. The calibrated parameters of \
             `calibration/*.json` are in the SSP parameter bindings.\n\n",
            1e3 * s.step,
            s.duration,
            s.settle,
            s.seed
        );
        r.push_str("## Table 1\n\n");
        r.push_str(&markdown(&self.rows));
        let _ = write!(r, "\n{}\n\n", agreement(&self.rows));
        self.misses(&mut r);
        self.spread_table(&mut r);
        self.convergence_table(&mut r);
        self.calibration(&mut r);
        self.figure(&mut r);
        r
    }

    fn misses(&self, r: &mut String) {
        r.push_str("### Rows outside the targets\n\n");
        let mut n = 0;
        let mut near_measured = 0;
        for (i, row) in self.rows.iter().enumerate() {
            let (t_ok, s_ok) = within_targets(row);
            if t_ok && s_ok {
                continue;
            }
            n += 1;
            let (mt, ms) = within(
                row.tfe,
                row.s_tz_mm,
                row.paper_meas_tfe,
                row.paper_meas_s_tz_mm,
            );
            if (t_ok || mt) && (s_ok || ms) {
                near_measured += 1;
            }
            let ((t0, t1), (s0, s1)) = self.spread(i);
            let inside = |x: f64, (a, b): (f64, f64)| {
                if (a..=b).contains(&x) {
                    "inside"
                } else {
                    "outside"
                }
            };
            let _ = writeln!(
                r,
                "- **{}**: TFE_z {:.3} vs {:.3} ({:+.1} %{}), s_tz {:.1} vs {:.0} mm ({:+.1} mm{}). \
                 Against the paper's measurement ({:.3}, {:.0} mm): {:+.1} %, {:+.1} mm. Over seeds {}: \
                 TFE_z {:.3}-{:.3} (the paper's simulated value is {} this range), s_tz {:.0}-{:.0} mm ({}).",
                label(row),
                row.tfe,
                row.paper_sim_tfe,
                pct(row.tfe, row.paper_sim_tfe),
                if t_ok { "" } else { ", outside 10 %" },
                row.s_tz_mm,
                row.paper_sim_s_tz_mm,
                row.s_tz_mm - row.paper_sim_s_tz_mm,
                if s_ok { "" } else { ", outside 15 % / 5 mm" },
                row.paper_meas_tfe,
                row.paper_meas_s_tz_mm,
                pct(row.tfe, row.paper_meas_tfe),
                row.s_tz_mm - row.paper_meas_s_tz_mm,
                self.seeds(),
                t0,
                t1,
                inside(row.paper_sim_tfe, (t0, t1)),
                s0,
                s1,
                inside(row.paper_sim_s_tz_mm, (s0, s1)),
            );
        }
        if n == 0 {
            r.push_str("None: every row meets its targets.\n");
        } else {
            let gap = |f: &dyn Fn(&Row) -> f64| {
                self.rows.iter().map(|x| f(x).abs()).sum::<f64>() / self.rows.len() as f64
            };
            let _ = writeln!(
                r,
                "\n{near_measured} of these {n} rows meet the same tolerances against the paper's *measured* \
                 values instead (the check the calibration never saw). For scale: the paper's own simulation \
                 departs from its measurement by {:.1} % in TFE_z and {:.1} % in s_tz on average over the 18 rows.",
                gap(&|x| pct(x.paper_sim_tfe, x.paper_meas_tfe)),
                gap(&|x| pct(x.paper_sim_s_tz_mm, x.paper_meas_s_tz_mm)),
            );
        }
        r.push('\n');
    }

    fn spread_table(&self, r: &mut String) {
        if self.other_seeds.is_empty() {
            return;
        }
        let _ = write!(
            r,
            "## Spread over floor seeds\n\nTable 1 again with seeds {}: a seed is one random floor record, so \
             this is how much a row moves with the record alone.\n\n\
             | row | TFE_z | over seeds | paper sim | s_tz [mm] | over seeds | paper sim |\n\
             |---|---|---|---|---|---|---|\n",
            self.seeds()
        );
        for (i, row) in self.rows.iter().enumerate() {
            let ((t0, t1), (s0, s1)) = self.spread(i);
            let _ = writeln!(
                r,
                "| {} | {:.3} | {:.3}-{:.3} | {:.3} | {:.1} | {:.0}-{:.0} | {:.0} |",
                label(row),
                row.tfe,
                t0,
                t1,
                row.paper_sim_tfe,
                row.s_tz_mm,
                s0,
                s1,
                row.paper_sim_s_tz_mm
            );
        }
        r.push('\n');
    }

    fn convergence_table(&self, r: &mut String) {
        let s = &self.settings;
        let _ = write!(
            r,
            "## Convergence\n\n{}\n\n{}\n\nColumns: TFE_z at the {} ms step and {} s observed; at a {} ms step; over \
             {} s; with internalStep = {FINE_STEP:e} s. s_tz is the range of one record, an extreme value: it grows \
             with the record length, which the paper does not state.\n\n\
             | row | TFE_z | half step | change | double period | change | internalStep {FINE_STEP:e} | change | s_tz [mm] | double period | internalStep {FINE_STEP:e} |\n\
             |---|---|---|---|---|---|---|---|---|---|---|\n",
            self.convergence(),
            self.internal_step(),
            1e3 * s.step,
            s.duration - s.settle,
            0.5e3 * s.step,
            2.0 * (s.duration - s.settle),
        );
        for (((row, h), d), f) in self
            .rows
            .iter()
            .zip(&self.half_step)
            .zip(&self.double_duration)
            .zip(&self.fine_step)
        {
            let _ = writeln!(
                r,
                "| {} | {:.4} | {:.4} | {:+.2} % | {:.4} | {:+.2} % | {:.5} | {:+.3} % | {:.1} | {:.1} | {:.2} |",
                label(row),
                row.tfe,
                h.tfe,
                pct(h.tfe, row.tfe),
                d.tfe,
                pct(d.tfe, row.tfe),
                f.tfe,
                pct(f.tfe, row.tfe),
                row.s_tz_mm,
                d.s_tz_mm,
                f.s_tz_mm
            );
        }
        r.push('\n');
    }

    fn calibration(&self, r: &mut String) {
        r.push_str("## Calibration\n\n");
        if self.calibrations.is_empty() {
            r.push_str(
                "No calibration files were found: the SSP systems run the FMU defaults.\n\n",
            );
        }
        for c in &self.calibrations {
            let _ = write!(
                r,
                "**{}** (`calibration/{}.json`): cost {:.4} after {} evaluations on {} s records, seed {}; \
                 objective: {}.\n\n\
                 | parameter | value | unit | bounds | default | meaning |\n|---|---|---|---|---|---|\n",
                c.kind, c.kind, c.cost, c.evaluations, c.simulated_seconds, c.seed, c.objective
            );
            for p in &c.parameters {
                let _ = writeln!(
                    r,
                    "| {} | {} | {} | {} .. {} | {} | {} |",
                    p.name,
                    sig(p.value),
                    p.unit,
                    sig(p.lower),
                    sig(p.upper),
                    sig(p.default),
                    p.meaning
                );
            }
            r.push('\n');
        }
        // The report keeps the results; the account of how they were reached is linked.
        if self.calibration_notes.is_some() {
            r.push_str(
                "### Provenance and limits\n\nHow each set was chosen, the calibration's history \
                 and the evidence for every row outside the targets: \
                 [calibration/README.md](../calibration/README.md).\n\n",
            );
        }
        if !self.sensitivities.is_empty() {
            r.push_str("### Sensitivities\n\n");
        }
        for (_, table) in &self.sensitivities {
            let _ = writeln!(r, "{table}");
        }
    }

    fn figure(&self, r: &mut String) {
        let fine = crate::fig8::FINE_BIN;
        let _ = write!(
            r,
            "## Fig. 8: transmissibility, EM5\n\n![55 kg](transmissibility_55kg.png)\n\n\
             ![98 kg](transmissibility_98kg.png)\n\n\
             Over {}-{} Hz the line is the resonance curve: {fine} Hz bins (Welch segments of {} s, \
             a quarter of the averages of the 0.2 Hz bins, the circles, on which the targets below \
             are judged; `transmissibility_fine.csv`). Its peak is over the bins whose normalized \
             random error is at most {}, given with that error and the span of the bins level with \
             it (within {LEVEL} standard errors of the difference).\n\n\
             | curve | peak | at | peak, {fine} Hz bins | isolates from | mean 0.5-4 Hz | mean 4-20 Hz |\n\
             |---|---|---|---|---|---|---|\n",
            crate::fig8::LOW.0,
            crate::fig8::LOW.1,
            1.0 / fine,
            crate::fig8::ERROR_MAX,
        );
        for c in &self.curves {
            let _ = writeln!(
                r,
                "| {} {} kg | {:.2} | {:.1} Hz | {} | {} | {:.2} | {:.2} |",
                c.kind,
                c.mass,
                c.peak,
                c.peak_hz,
                c.resonance_text(),
                c.isolates_from_hz
                    .map_or("-".to_owned(), |f| format!("{f:.1} Hz")),
                c.mean_low,
                c.mean_high
            );
        }
        let _ = write!(
            r,
            "\n### Fig. 8 targets\n\nThe paper's statements as checks on the H1 estimates (0.2 Hz bins \
             below 4 Hz, 1 Hz bins above), over the bins whose normalized random error is at most {} \
             (for a comparison, in every curve compared): {}.\n\n\
             | mass | statement | measured | holds |\n|---|---|---|---|\n",
            crate::fig8::ERROR_MAX,
            self.fig8_agreement()
        );
        for (mass, statements) in &self.fig8 {
            for s in statements {
                let _ = writeln!(
                    r,
                    "| {mass} kg | {} | {} | {} |",
                    cell(s.what),
                    cell(&s.measured),
                    if s.holds { "yes" } else { "no" }
                );
            }
        }
        r.push_str("\n## Reading\n\n");
        let get = |k: Kind, m: f64| self.curves.iter().find(|c| c.kind == k && c.mass == m);
        for mass in [55.0, 98.0] {
            let (Some(p), Some(s), Some(a)) = (
                get(Kind::Passive, mass),
                get(Kind::SemiActive, mass),
                get(Kind::Active, mass),
            ) else {
                continue;
            };
            let lowest = |x: f64, y: f64, z: f64| {
                if x < y && x < z {
                    "the lowest"
                } else {
                    "not the lowest"
                }
            };
            let fine = p.resonance.map_or(String::new(), |q| {
                format!(
                    "; in {} Hz bins {:.2} at {:.2} Hz, level with it {:.2}-{:.2} Hz",
                    crate::fig8::FINE_BIN,
                    q.h,
                    q.hz,
                    q.level.0,
                    q.level.1
                )
            });
            let _ = writeln!(
                r,
                "- {mass} kg: the passive seat peaks at {:.2} at {:.1} Hz (the paper: about 1.5 near the \
                 natural frequency{fine}) and isolates from {}; the semi-active seat lowers the peak to {:.2} \
                 ({:+.0} %); the active seat's mean transmissibility is {} below 4 Hz ({:.2}, against {:.2} \
                 semi-active and {:.2} passive) and {} above ({:.2}, against {:.2} and {:.2}).",
                p.peak,
                p.peak_hz,
                p.isolates_from_hz
                    .map_or("nowhere in the band".to_owned(), |f| format!("{f:.1} Hz")),
                s.peak,
                pct(s.peak, p.peak),
                lowest(a.mean_low, s.mean_low, p.mean_low),
                a.mean_low,
                s.mean_low,
                p.mean_low,
                lowest(a.mean_high, s.mean_high, p.mean_high),
                a.mean_high,
                s.mean_high,
                p.mean_high,
            );
        }
        r.push_str(
            "\nThe paper's Fig. 8 has the passive seat amplifying by about 50 % near its natural frequency and \
             isolating above it, the semi-active seat lowering the low-frequency peak, and the active seat best \
             over the whole band, most of all below about 4 Hz. The measured columns of Table 1 were kept out of \
             the calibration and are the check.\n",
        );
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn curve_summary_finds_peak_isolation_and_band_means() {
        let f: Vec<f64> = (1..=100).map(|i| 0.2 * i as f64).collect();
        // A resonance-like curve: 1.5 at 1.2 Hz, below 1 from 1.8 Hz.
        let h: Vec<f64> = f
            .iter()
            .map(|&f| {
                if f <= 1.2 {
                    1.0 + 0.5 * f / 1.2
                } else {
                    1.5 / (f - 0.2)
                }
            })
            .collect();
        let c = CurveSummary::new(Kind::Passive, 55.0, &f, &h);
        assert!((c.peak_hz - 1.2).abs() < 1e-9 && (c.peak - 1.5).abs() < 1e-9);
        assert!((c.isolates_from_hz.unwrap() - 1.8).abs() < 1e-9);
        let expect: f64 = f
            .iter()
            .zip(&h)
            .filter(|(f, _)| (0.5..4.0).contains(*f))
            .map(|(_, h)| h)
            .sum::<f64>()
            / 17.0;
        assert!((c.mean_low - expect).abs() < 1e-12);
        assert_eq!(c.resonance_text(), "-");
    }

    #[test]
    fn the_resonance_peak_comes_with_its_error_and_the_bins_level_with_it() {
        // 0.05 Hz bins over 0.4-2.6 Hz: a peak of 1.40 at 1.10 Hz, 1.39 beside it (level with
        // it at error 0.01), everything else 0.1 lower; the bins outside 0.5-2.5 Hz left out.
        let f: Vec<f64> = (8..=52).map(|i| 0.05 * i as f64).collect();
        let h = f
            .iter()
            .map(|&f| match (100.0 * f).round() as i64 {
                110 => 1.40,
                105 | 115 => 1.39,
                40 => 3.0,
                _ => 1.30,
            })
            .collect();
        let t = seat_criteria::Transmissibility {
            coherence: vec![1.0 / (1.0 + 2.0 * 18.0 * 1e-4); f.len()],
            f,
            h,
            averages: 18.0,
        };
        let fine = crate::fig8::Curve::band(crate::Kind::Passive, 98.0, &t, crate::fig8::LOW);
        assert_eq!((fine.f.len(), fine.f[0]), (41, 0.5));
        let c =
            CurveSummary::new(crate::Kind::Passive, 98.0, &[1.0], &[1.36]).with_resonance(&fine);
        assert_eq!(
            c.resonance_text(),
            "1.40 at 1.10 Hz (random error 0.010; level with it 1.05-1.15 Hz)"
        );
    }
}
