//! The search: argmin's Nelder-Mead on the unit cube of the free parameters, with a budget
//! of cost evaluations, and seeded random starts.

use std::cell::RefCell;

use argmin::core::{CostFunction, Executor};
use argmin::solver::neldermead::NelderMead;
use rand_chacha::ChaCha8Rng;
use rand_core::{Rng, SeedableRng};

use crate::{Error, Result};

type Cost<'a> = &'a mut dyn FnMut(&[f64]) -> Result<f64>;

/// The cost on the unit cube, reached through u = (1 + sin z) / 2 with z free, so that the
/// simplex never collapses on a face; counts evaluations against the budget and keeps the best.
struct Budgeted<'a> {
    f: RefCell<Cost<'a>>,
    /// The start, in u and in z.
    x0: Vec<f64>,
    z0: Vec<f64>,
    max_evaluations: usize,
    state: RefCell<State>,
}

#[derive(Default)]
struct State {
    /// Calls of the cost, the initial simplex's n + 1 first.
    calls: usize,
    evaluations: usize,
    best: Option<(Vec<f64>, f64)>,
    /// The cost's own error, or the budget spent: the search stops at its next evaluation.
    stop: Option<Stop>,
}

enum Stop {
    Budget,
    Failed(Error),
}

impl Budgeted<'_> {
    /// u = (1 + sin z) / 2, written as the start plus a difference so that the start itself
    /// is evaluated exactly (sin(asin(x)) is not x to the bit).
    fn to_unit(&self, z: &[f64]) -> Vec<f64> {
        z.iter()
            .zip(&self.z0)
            .zip(&self.x0)
            .map(|((z, z0), x0)| x0 + 0.5 * (z.sin() - z0.sin()))
            .collect()
    }
}

/// What argmin owns: the budgeted cost stays here, to be read after the run however it ended.
struct Problem<'a, 'b>(&'a Budgeted<'b>);

impl CostFunction for Problem<'_, '_> {
    type Param = Vec<f64>;
    type Output = f64;

    fn cost(&self, z: &Vec<f64>) -> std::result::Result<f64, argmin::core::Error> {
        self.0.cost(z)
    }
}

impl Budgeted<'_> {
    fn cost(&self, z: &[f64]) -> std::result::Result<f64, argmin::core::Error> {
        let mut state = self.state.borrow_mut();
        state.calls += 1;
        if state.stop.is_none() && state.evaluations >= self.max_evaluations {
            state.stop = Some(Stop::Budget);
        }
        if state.stop.is_some() {
            // argmin unwraps the initial simplex's costs: a point not evaluated there is
            // infinitely bad, and the next step's error ends the run.
            return if state.calls > z.len() + 1 {
                Err(argmin::core::Error::msg("stop"))
            } else {
                Ok(f64::INFINITY)
            };
        }
        state.evaluations += 1;
        match (self.f.borrow_mut())(&self.to_unit(z)) {
            Ok(fz) => {
                if state.best.as_ref().is_none_or(|b| fz < b.1) {
                    state.best = Some((z.to_vec(), fz));
                }
                Ok(fz)
            }
            Err(e) => {
                state.stop = Some(Stop::Failed(e));
                Ok(f64::INFINITY)
            }
        }
    }
}

/// Nelder-Mead on the unit cube, from `x0`, the initial simplex `x0` and one point `step`
/// away in each coordinate (in z); returns (x, f, evaluations): the best point evaluated,
/// after at most `max_evaluations` evaluations, the initial simplex included (a budget below
/// its n + 1 points evaluates the first ones only).
pub fn nelder_mead(
    f: &mut dyn FnMut(&[f64]) -> Result<f64>,
    x0: &[f64],
    step: f64,
    max_evaluations: usize,
) -> Result<(Vec<f64>, f64, usize)> {
    if max_evaluations == 0 {
        return Err(Error::argument(
            "--evaluations 0",
            "the search needs at least one evaluation",
        ));
    }
    let x0: Vec<f64> = x0.iter().map(|u| u.clamp(0.0, 1.0)).collect();
    let z0: Vec<f64> = x0.iter().map(|u| (2.0 * u - 1.0).asin()).collect();
    let mut simplex = vec![z0.clone()];
    for i in 0..z0.len() {
        let mut z = z0.clone();
        z[i] += if z[i] > 0.0 { -step } else { step };
        simplex.push(z);
    }
    let problem = Budgeted {
        f: RefCell::new(f),
        x0,
        z0,
        max_evaluations,
        state: RefCell::new(State::default()),
    };
    let solver = NelderMead::new(simplex)
        .with_sd_tolerance(1e-12)
        .map_err(|e| Error::Search(e.to_string()))?;
    // The iteration cap only bounds a search whose evaluations all stop being counted.
    let run = Executor::new(Problem(&problem), solver)
        .configure(|s| s.max_iters(100 * max_evaluations as u64))
        .run()
        .map(|_| ())
        .map_err(|e| e.to_string());
    let state = problem.state.take();
    match (run, state.stop) {
        (_, Some(Stop::Failed(e))) => return Err(e),
        // The budget ends the run with the cost's "stop".
        (Err(e), None) => return Err(Error::Search(e)),
        _ => {}
    }
    let (z, fz) = state.best.expect("at least one evaluation");
    Ok((problem.to_unit(&z), fz, state.evaluations))
}

/// `k` starts, each of `start`'s values times a log-uniform factor in [1 / spread, spread]
/// (ChaCha8 from `seed`), clamped to `bounds`.
pub fn random_starts(
    start: &[f64],
    bounds: &[(f64, f64)],
    k: usize,
    seed: u64,
    spread: f64,
) -> Vec<Vec<f64>> {
    let mut rng = ChaCha8Rng::seed_from_u64(seed);
    let ln = spread.ln();
    (0..k)
        .map(|_| {
            start
                .iter()
                .zip(bounds)
                .map(|(&x, &(lo, hi))| {
                    let u = (rng.next_u64() >> 11) as f64 / (1u64 << 53) as f64;
                    (x * (ln * (2.0 * u - 1.0)).exp()).clamp(lo, hi)
                })
                .collect()
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn nelder_mead_finds_a_bounded_minimum() {
        // Rosenbrock in the unit cube, minimum at (0.6, 0.36).
        let mut f = |x: &[f64]| Ok((0.6 - x[0]).powi(2) + 100.0 * (x[1] - x[0] * x[0]).powi(2));
        let (x, fx, n) = nelder_mead(&mut f, &[0.1, 0.9], 0.4, 3000).unwrap();
        assert!(
            fx < 1e-8 && (x[0] - 0.6).abs() < 1e-3 && (x[1] - 0.36).abs() < 2e-3,
            "{x:?} {fx} after {n}"
        );
        // A minimum outside the cube ends on its face.
        let mut g = |x: &[f64]| Ok((x[0] - 1.5).powi(2) + (x[1] - 0.3).powi(2));
        let (x, _, _) = nelder_mead(&mut g, &[0.5, 0.5], 0.4, 1000).unwrap();
        assert!(
            (x[0] - 1.0).abs() < 1e-6 && (x[1] - 0.3).abs() < 1e-3,
            "{x:?}"
        );
    }

    #[test]
    fn nelder_mead_never_evaluates_more_than_its_budget() {
        for budget in [1, 3, 9, 10, 25] {
            let mut calls = 0;
            let mut f = |x: &[f64]| {
                calls += 1;
                Ok(x.iter().map(|v| (v - 0.3).powi(2)).sum::<f64>())
            };
            let (x, fx, n) = nelder_mead(&mut f, &[0.5; 8], 0.4, budget).unwrap();
            assert_eq!((calls, n), (budget, budget));
            // The answer is the best point evaluated, never worse than the start.
            assert!(fx <= 8.0 * 0.2f64.powi(2) + 1e-12, "{fx}");
            assert!((x.iter().map(|v| (v - 0.3).powi(2)).sum::<f64>() - fx).abs() < 1e-12);
        }
        assert!(nelder_mead(&mut |_| Ok(0.0), &[0.5], 0.4, 0).is_err());
    }

    #[test]
    fn the_start_is_evaluated_exactly_and_random_starts_follow_their_seed() {
        let x0 = [0.123456789, 0.987654321, 0.0, 1.0];
        let mut first = None;
        let mut f = |u: &[f64]| {
            first.get_or_insert_with(|| u.to_vec());
            Ok(u.iter().sum::<f64>())
        };
        nelder_mead(&mut f, &x0, 0.15, 3).unwrap();
        assert_eq!(first.unwrap(), x0);
        let bounds = [(0.0, 10.0), (-5.0, 0.0)];
        let a = random_starts(&[4.0, -2.0], &bounds, 4, 1, 1.5);
        assert_eq!(a, random_starts(&[4.0, -2.0], &bounds, 4, 1, 1.5));
        assert_ne!(a, random_starts(&[4.0, -2.0], &bounds, 4, 2, 1.5));
        for s in &a {
            assert!((4.0 / 1.5..=6.0).contains(&s[0]), "{s:?}");
            // A negative value keeps its sign: its magnitude is scaled.
            assert!((-3.0..=-2.0 / 1.5).contains(&s[1]), "{s:?}");
        }
    }
}
