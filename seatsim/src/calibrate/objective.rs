//! What a search minimizes: the kind's Table 1 rows against the paper's simulated values,
//! rows set aside, the Fig. 8 statements and the passive resonance peak.

use crate::experiments::{
    kind_cases, paper, run_case, s_tz_tolerance_mm, within, Case, Settings, TFE_TOLERANCE,
};
use crate::{fig8, Error, Kind, Result};

/// What the search minimizes, over the kind's six rows against the paper's simulated values.
#[derive(Debug, Clone, Copy, PartialEq, Eq, clap::ValueEnum)]
pub enum Objective {
    /// Relative least squares, s_tz at a quarter weight.
    LeastSquares,
    /// The targets as a smooth function: each error in units of its tolerance (TFE_z 10 %,
    /// s_tz 15 % or 5 mm), squared, s_tz at half weight, plus a penalty that dominates once an
    /// error passes 0.9 of its tolerance, so that the search trades a good row for a failing one.
    Targets,
}

impl Objective {
    /// The formula, as recorded in the calibration file.
    pub fn text(self) -> &'static str {
        match self {
            Objective::LeastSquares => "sum over EM3, EM5, EM6 x 55, 98 kg of (TFE_z/TFE_z,paper,sim - 1)^2 + 0.25 (s_tz/s_tz,paper,sim - 1)^2",
            Objective::Targets => "sum over EM3, EM5, EM6 x 55, 98 kg of e_T^2 + 0.5 e_s^2 + 200 (max(0, |e_T| - 0.9)^2 + max(0, |e_s| - 0.9)^2), e_T = (TFE_z/TFE_z,paper,sim - 1)/0.10, e_s = (s_tz - s_tz,paper,sim)/max(0.15 s_tz,paper,sim, 5 mm)",
        }
    }

    /// One row's share of the cost, from its TFE_z and s_tz [mm] and the paper's values.
    pub fn row_cost(self, tfe: f64, s_tz_mm: f64, paper_tfe: f64, paper_s_tz_mm: f64) -> f64 {
        match self {
            Objective::LeastSquares => {
                (tfe / paper_tfe - 1.0).powi(2) + 0.25 * (s_tz_mm / paper_s_tz_mm - 1.0).powi(2)
            }
            Objective::Targets => {
                let e_t = (tfe / paper_tfe - 1.0) / TFE_TOLERANCE;
                let e_s = (s_tz_mm - paper_s_tz_mm) / s_tz_tolerance_mm(paper_s_tz_mm);
                let hinge = |e: f64| (e.abs() - 0.9).max(0.0).powi(2);
                e_t * e_t + 0.5 * e_s * e_s + 200.0 * (hinge(e_t) + hinge(e_s))
            }
        }
    }
}

/// The Fig. 8 part of the objective: its weight, and the EM5 curves of every seat kind as
/// they are now (the kind being calibrated replaces its own by each candidate's).
#[derive(Debug, Clone, Default)]
pub struct Fig8Term {
    pub weight: f64,
    pub reference: Vec<fig8::Curve>,
}

impl Fig8Term {
    /// The EM5 curves, 55 and 98 kg, of the three seats as `s` runs them.
    pub fn new(weight: f64, s: &Settings, threads: usize) -> Result<Fig8Term> {
        if weight <= 0.0 {
            return Ok(Fig8Term::default());
        }
        let cases: Vec<Case> = Kind::ALL
            .iter()
            .flat_map(|&kind| {
                [55.0, 98.0].map(|body_mass| Case {
                    kind,
                    class: 5,
                    body_mass,
                })
            })
            .collect();
        let reference = crate::experiments::parallel_map(
            &cases,
            threads,
            &|c: &Case| {
                let (_, rec) = run_case(c, s)?;
                Ok(fig8::curve(c.kind, c.body_mass, &rec, s.settle, s.step))
            },
            &|_: &Case| {},
        )?;
        Ok(Fig8Term { weight, reference })
    }

    /// Weight times the penalty of the statements with `own` in place of the kind's curves.
    /// Weight times the penalty of the statements with `own` in place of the kind's curves.
    pub fn cost(&self, own: &[fig8::Curve]) -> f64 {
        if self.weight <= 0.0 {
            return 0.0;
        }
        self.weight * fig8::penalty(&self.checks(own))
    }

    /// Whether every statement holds with `own` in place of the kind's curves (true without
    /// the term).
    pub fn holds(&self, own: &[fig8::Curve]) -> bool {
        self.weight <= 0.0 || self.checks(own).iter().flatten().all(|s| s.holds)
    }

    fn checks(&self, own: &[fig8::Curve]) -> Vec<Vec<fig8::Statement>> {
        [55.0, 98.0]
            .iter()
            .map(|&mass| {
                let get = |k: Kind| {
                    own.iter()
                        .chain(&self.reference)
                        .find(|c| c.kind == k && c.mass == mass)
                        .expect("a curve of every kind and mass")
                };
                fig8::check(get(Kind::Passive), get(Kind::SemiActive), get(Kind::Active))
            })
            .collect()
    }
}

/// The weight of a row set aside (`--aside`): small, so that a row no set reaches together with
/// the rest does not spread its miss over the others, but not 0, so that it does not run off.
pub const ASIDE_WEIGHT: f64 = 0.02;

/// Table 1 rows `(class, mass)` from `EM5:98,EM3:55`; each must be a row of `kind`.
pub fn parse_aside(text: &str, kind: Kind) -> Result<Vec<(i32, f64)>> {
    text.split(',')
        .filter(|t| !t.is_empty())
        .map(|item| {
            let bad = || {
                Error::argument(
                    format!("--aside {item}"),
                    format!("not a Table 1 row of the {kind} seat (EM3:55 .. EM6:98)"),
                )
            };
            let (em, mass) = item.split_once(':').ok_or_else(bad)?;
            let class: i32 = em
                .strip_prefix("EM")
                .and_then(|c| c.parse().ok())
                .ok_or_else(bad)?;
            let mass: f64 = mass.parse().map_err(|_| bad())?;
            paper(kind, class, mass).ok_or_else(bad)?;
            Ok((class, mass))
        })
        .collect()
}

/// The weight of one row in the cost: [`ASIDE_WEIGHT`] for the rows in `aside`, else 1.
pub fn row_weight(c: &Case, aside: &[(i32, f64)]) -> f64 {
    if aside.iter().any(|&(k, m)| k == c.class && m == c.body_mass) {
        ASIDE_WEIGHT
    } else {
        1.0
    }
}

/// The resonance peak term: per operator, `weight ((max(0, floor - peak) / 0.05)^2 +
/// (max(0, peak - ceiling) / 0.05)^2)`, the peak the largest |H1| over [`fig8::LOW`] of the
/// kind's EM5 row (0.2 Hz bins, as `seatsim transmissibility`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PeakTerm {
    pub weight: f64,
    pub floor: f64,
    pub ceiling: f64,
}

impl PeakTerm {
    /// The width of the penalty's unit: the peak target's half-width is 0.15.
    pub const UNIT: f64 = 0.05;

    pub fn cost(&self, peak: f64) -> f64 {
        let below = (self.floor - peak).max(0.0) / Self::UNIT;
        let above = (peak - self.ceiling).max(0.0) / Self::UNIT;
        self.weight * (below * below + above * above)
    }

    pub fn text(&self) -> String {
        format!(
            "{} ((max(0, {} - peak) / {u})^2 + (max(0, peak - {}) / {u})^2) per operator, peak = \
             max |H1| {}-{} Hz of EM5 (0.2 Hz bins)",
            self.weight,
            self.floor,
            self.ceiling,
            fig8::LOW.0,
            fig8::LOW.1,
            u = Self::UNIT
        )
    }
}

/// Everything a search's cost is made of.
#[derive(Debug, Clone)]
pub struct Terms {
    pub objective: Objective,
    /// Rows `(class, mass)` at [`ASIDE_WEIGHT`].
    pub aside: Vec<(i32, f64)>,
    pub fig8: Fig8Term,
    pub peak: Option<PeakTerm>,
    /// Only this operator's rows (a per-operator search).
    pub mass: Option<f64>,
}

impl Terms {
    /// The rows of `kind` this search runs.
    pub fn cases(&self, kind: Kind) -> Vec<Case> {
        kind_cases(kind)
            .into_iter()
            .filter(|c| self.mass.is_none_or(|m| m == c.body_mass))
            .collect()
    }

    /// The formula, as recorded in the calibration file.
    pub fn text(&self) -> String {
        let mut text = self.objective.text().to_owned();
        if let Some(m) = self.mass {
            text = text.replace("55, 98 kg", &format!("{m} kg"));
        }
        if !self.aside.is_empty() {
            let rows: Vec<String> = self
                .aside
                .iter()
                .map(|(k, m)| format!("EM{k} {m} kg"))
                .collect();
            text += &format!(
                ", the rows {} at {ASIDE_WEIGHT} of their weight",
                rows.join(", ")
            );
        }
        if let Some(p) = &self.peak {
            text += &format!(" + {}", p.text());
        }
        if self.fig8.weight > 0.0 {
            text += &format!(
                " + {} x the Fig. 8 penalty (sum over the four statements and both masses of \
                 (max(0, {} - margin) / {})^2)",
                self.fig8.weight,
                fig8::MARGIN,
                fig8::MARGIN
            );
        }
        text
    }
}

/// One evaluation: its cost, how many of its rows miss a target, and whether the Fig. 8
/// statements its terms speak for hold (the peak term: each peak within its floor and
/// ceiling, which may ask a margin of the statement's 1.35-1.65; the Fig. 8 term: all eight).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Outcome {
    pub cost: f64,
    pub rows_outside: usize,
    pub fig8_holds: bool,
}

/// The outcome of the settings `s` (the candidate's values among their overrides).
pub fn evaluate(kind: Kind, s: &Settings, threads: usize, terms: &Terms) -> Result<Outcome> {
    let cases = terms.cases(kind);
    let curves = terms.fig8.weight > 0.0 || terms.peak.is_some();
    let results = crate::experiments::parallel_map(
        &cases,
        threads,
        &|c: &Case| {
            let (criteria, rec) = run_case(c, s)?;
            let curve = (curves && c.class == 5)
                .then(|| fig8::curve(c.kind, c.body_mass, &rec, s.settle, s.step));
            Ok((criteria, curve))
        },
        &|_: &Case| {},
    )?;
    let mut total = 0.0;
    let mut rows_outside = 0;
    for (c, (r, _)) in cases.iter().zip(&results) {
        let (tfe, s_tz, _, _) = paper(c.kind, c.class, c.body_mass).expect("Table 1 row");
        total +=
            row_weight(c, &terms.aside) * terms.objective.row_cost(r.tfe, r.s_tz_mm, tfe, s_tz);
        if within(r.tfe, r.s_tz_mm, tfe, s_tz) != (true, true) {
            rows_outside += 1;
        }
    }
    let own: Vec<fig8::Curve> = results.into_iter().filter_map(|(_, c)| c).collect();
    let mut fig8_holds = terms.fig8.holds(&own);
    if let Some(p) = &terms.peak {
        for curve in &own {
            // A curve without a usable bin in the band has no peak to speak of: worst case.
            let peak = curve.peak(fig8::LOW).map_or(0.0, |(_, h)| h);
            total += p.cost(peak);
            fig8_holds &= (p.floor..=p.ceiling).contains(&peak);
        }
    }
    Ok(Outcome {
        cost: total + terms.fig8.cost(&own),
        rows_outside,
        fig8_holds,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn objectives_vanish_at_the_paper_and_the_targets_one_penalizes_a_failing_row() {
        for o in [Objective::LeastSquares, Objective::Targets] {
            assert_eq!(o.row_cost(0.5, 40.0, 0.5, 40.0), 0.0);
        }
        let ls = Objective::LeastSquares;
        assert!((ls.row_cost(0.55, 40.0, 0.5, 40.0) - 0.01).abs() < 1e-12);
        assert!((ls.row_cost(0.5, 50.0, 0.5, 40.0) - 0.25 * 0.0625).abs() < 1e-12);
        let t = Objective::Targets;
        // TFE_z 10 % off: one tolerance, 0.1 past the knee.
        assert!((t.row_cost(0.55, 40.0, 0.5, 40.0) - (1.0 + 200.0 * 0.01)).abs() < 1e-9);
        // s_tz 8 mm off where the tolerance is 5 mm (15 % of 12 mm is less).
        let e: f64 = 8.0 / 5.0;
        let want = 0.5 * e * e + 200.0 * (e - 0.9).powi(2);
        assert!((t.row_cost(0.5, 20.0, 0.5, 12.0) - want).abs() < 1e-9);
        // Inside 0.9 of both tolerances, only the squares count.
        assert!((t.row_cost(0.54, 40.0, 0.5, 40.0) - 0.64).abs() < 1e-9);
    }

    #[test]
    fn rows_set_aside_are_table_1_rows_and_weigh_little() {
        let aside = parse_aside("EM5:98,EM3:55", Kind::Active).unwrap();
        assert_eq!(aside, vec![(5, 98.0), (3, 55.0)]);
        assert!(parse_aside("", Kind::Active).unwrap().is_empty());
        for bad in ["EM4:55", "EM5:70", "5:98", "EM5", "EM5:x"] {
            let e = parse_aside(bad, Kind::Active).unwrap_err().to_string();
            assert!(e.contains(bad) && e.contains("not a Table 1 row"), "{e}");
        }
        let case = |class, body_mass| Case {
            kind: Kind::Active,
            class,
            body_mass,
        };
        assert_eq!(row_weight(&case(5, 98.0), &aside), ASIDE_WEIGHT);
        assert_eq!(row_weight(&case(5, 55.0), &aside), 1.0);
        assert_eq!(row_weight(&case(5, 98.0), &[]), 1.0);
    }

    #[test]
    fn the_peak_term_vanishes_within_its_floor_and_ceiling() {
        let p = PeakTerm {
            weight: 200.0,
            floor: 1.36,
            ceiling: 1.60,
        };
        assert_eq!(p.cost(1.36), 0.0);
        assert_eq!(p.cost(1.5), 0.0);
        assert_eq!(p.cost(1.60), 0.0);
        // One unit (0.05) below the floor or above the ceiling: the weight.
        assert!((p.cost(1.31) - 200.0).abs() < 1e-9);
        assert!((p.cost(1.65) - 200.0).abs() < 1e-9);
        assert!(p.text().starts_with("200 ((max(0, 1.36 - peak) / 0.05)^2"));
    }

    #[test]
    fn one_operator_runs_its_three_rows_and_says_so() {
        let terms = Terms {
            objective: Objective::Targets,
            aside: vec![],
            fig8: Fig8Term::default(),
            peak: None,
            mass: Some(55.0),
        };
        let cases = terms.cases(Kind::Passive);
        assert_eq!(cases.len(), 3);
        assert!(cases.iter().all(|c| c.body_mass == 55.0));
        assert!(
            terms.text().contains("EM3, EM5, EM6 x 55 kg"),
            "{}",
            terms.text()
        );
        assert_eq!(
            Terms {
                mass: None,
                ..terms
            }
            .cases(Kind::Passive)
            .len(),
            6
        );
    }
}
