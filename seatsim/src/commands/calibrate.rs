//! `seatsim calibrate`: the free parameters from the paper's simulated Table 1.

use clap::ValueEnum;

use super::prelude::*;
use crate::calibrate::{catalogue, Plan, Starts, Terms};

/// What `seatsim calibrate` searches for and how. Every search that made a committed file
/// is one set of these options; the file records it (`command`).
#[derive(clap::Args)]
pub struct CalibrateOptions {
    /// Largest number of cost evaluations (one run per row each) per kind and start, the
    /// initial simplex (one more than the free parameters) included.
    #[arg(long, default_value_t = 80)]
    pub evaluations: usize,
    /// Output directory.
    #[arg(long, default_value = "calibration")]
    pub out: PathBuf,
    /// Start from the values already in <out>/<kind>.json (a local polish, simplex 0.15)
    /// instead of the defaults. The file records the values as --start.
    #[arg(long)]
    pub restart: bool,
    /// What the search minimizes.
    #[arg(long, value_enum, default_value_t = calibrate::Objective::LeastSquares)]
    pub objective: calibrate::Objective,
    /// The parameters the search moves, NAME,... of the kind's catalogue (default: all of
    /// them); the others keep the values of the kind's system.
    #[arg(long, value_delimiter = ',', value_name = "NAME,...")]
    pub free: Vec<String>,
    /// Start values NAME=VALUE,... of free parameters (the others start at their defaults,
    /// or with --restart at the file's values).
    #[arg(long, default_value = "", value_name = "NAME=VALUE,...")]
    pub start: String,
    /// Catalogue parameters held at a value in every run, NAME=VALUE,... (recorded in the
    /// file with "free": false).
    #[arg(long, default_value = "", value_name = "NAME=VALUE,...")]
    pub fix: String,
    /// One operator only: the rows of this body mass (55 or 98 kg); writes
    /// <out>/<kind>-<MASS>kg.json.
    #[arg(long, value_name = "KG")]
    pub mass: Option<f64>,
    /// Weight of the Fig. 8 statements beside Table 1 (0: Table 1 alone). Each statement
    /// of both masses short of a margin of 0.05 adds weight x (shortfall / 0.05)^2; the
    /// other seats' curves are those of the current systems.
    #[arg(long, default_value_t = 0.0)]
    pub fig8_weight: f64,
    /// Weight of the resonance peak term (0: none): per operator, W ((max(0, FLOOR - peak) /
    /// 0.05)^2 + (max(0, peak - CEILING) / 0.05)^2), the peak from the kind's EM5 row.
    #[arg(long, default_value_t = 0.0, value_name = "W")]
    pub peak_weight: f64,
    #[arg(long, default_value_t = 1.40)]
    pub peak_floor: f64,
    #[arg(long, default_value_t = 1.60)]
    pub peak_ceiling: f64,
    /// Table 1 rows set aside, e.g. EM5:98: they count at 0.02 of their weight, so that a
    /// row no set reaches together with the rest does not spread its miss over the others.
    #[arg(long, default_value = "")]
    pub aside: String,
    /// The initial simplex's step (default 0.4, with --restart 0.15).
    #[arg(long)]
    pub simplex: Option<f64>,
    /// Searches from this many random starts (the start values times a log-uniform factor
    /// in [1 / --starts-spread, --starts-spread] each), the best kept.
    #[arg(long, default_value_t = 1)]
    pub starts: usize,
    #[arg(long, default_value_t = 1)]
    pub starts_seed: u64,
    #[arg(long, default_value_t = 1.5)]
    pub starts_spread: f64,
    /// Which evaluated point the file keeps: the lowest cost, or the fewest rows outside
    /// the targets among those whose Fig. 8 statements (of the peak or the Fig. 8 term)
    /// hold, then the lowest cost.
    #[arg(long, value_enum, default_value_t = calibrate::Keep::Best)]
    pub keep: calibrate::Keep,
    /// Replace the output file; without it a kind that has one gets <kind>.new.json.
    #[arg(long)]
    pub overwrite: bool,
}

/// `NAME=VALUE,...` in catalogue order, the shortest text that reads back the same number.
fn values_text(params: &[calibrate::FreeParameter], values: &[f64]) -> String {
    params
        .iter()
        .zip(values)
        .map(|(p, x)| format!("{}={x}", p.name))
        .collect::<Vec<_>>()
        .join(",")
}

impl CalibrateOptions {
    /// The search of `kind`, every option checked.
    pub fn plan(&self, sim: &Sim, kind: Kind) -> Result<Plan> {
        let all = calibrate::free_parameters(kind);
        for name in &self.free {
            catalogue::find(kind, name).map_err(|why| Error::argument("--free", why))?;
        }
        let fixed = catalogue::parse_values(&self.fix, kind, "--fix")?;
        let free: Vec<calibrate::FreeParameter> = all
            .iter()
            .filter(|p| self.free.is_empty() || self.free.iter().any(|n| n == p.name))
            .filter(|p| !fixed.iter().any(|(q, _)| q.name == p.name))
            .copied()
            .collect();
        if free.is_empty() {
            return Err(Error::argument("--free", "nothing left to search"));
        }
        if let Some((p, _)) = fixed
            .iter()
            .find(|(p, _)| self.free.iter().any(|n| n == p.name))
        {
            return Err(Error::argument(
                "--fix",
                format!("{} is given in --free too", p.name),
            ));
        }
        let mut start: Vec<f64> = if self.restart {
            calibrate::earlier_values(kind, &free, &self.out)?
        } else {
            free.iter().map(|p| p.start).collect()
        };
        for (p, x) in catalogue::parse_values(&self.start, kind, "--start")? {
            let i = free.iter().position(|q| q.name == p.name).ok_or_else(|| {
                Error::argument(
                    format!("--start {}", p.name),
                    "not a free parameter of this search",
                )
            })?;
            start[i] = x;
        }
        if let Some(m) = self.mass {
            if m != 55.0 && m != 98.0 {
                return Err(Error::argument(
                    format!("--mass {m}"),
                    "Table 1 has 55 and 98 kg",
                ));
            }
        }
        let nonnegative = |x: f64| x.is_finite() && x >= 0.0;
        if !nonnegative(self.fig8_weight) || !nonnegative(self.peak_weight) {
            return Err(Error::argument(
                "--fig8-weight / --peak-weight",
                "give a finite weight >= 0",
            ));
        }
        let ordered = self.peak_floor.is_finite()
            && self.peak_ceiling.is_finite()
            && self.peak_floor < self.peak_ceiling;
        if !ordered {
            return Err(Error::argument(
                "--peak-floor",
                "give --peak-floor < --peak-ceiling",
            ));
        }
        let simplex = self
            .simplex
            .unwrap_or(if self.restart { 0.15 } else { 0.4 });
        if !(simplex > 0.0 && simplex <= 1.5) {
            return Err(Error::argument(
                format!("--simplex {simplex}"),
                "give a step in (0, 1.5]",
            ));
        }
        if self.starts == 0 || !(self.starts_spread >= 1.0 && self.starts_spread.is_finite()) {
            return Err(Error::argument(
                "--starts",
                "give at least 1 start and a spread >= 1",
            ));
        }
        let starts = (self.starts > 1).then_some(Starts {
            count: self.starts,
            seed: self.starts_seed,
            spread: self.starts_spread,
        });
        let peak = (self.peak_weight > 0.0).then_some(calibrate::PeakTerm {
            weight: self.peak_weight,
            floor: self.peak_floor,
            ceiling: self.peak_ceiling,
        });
        let terms = Terms {
            objective: self.objective,
            aside: calibrate::parse_aside(&self.aside, kind)?,
            fig8: calibrate::Fig8Term::default(),
            peak,
            mass: self.mass,
        };
        // Everything that changes the result, as one line (no paths, no thread count).
        let mut command = format!(
            "seatsim calibrate --kind {kind} --objective {} --free {} --start {}",
            self.objective
                .to_possible_value()
                .expect("no skipped value")
                .get_name(),
            free.iter().map(|p| p.name).collect::<Vec<_>>().join(","),
            values_text(&free, &start),
        );
        let (held, held_values): (Vec<_>, Vec<_>) = fixed.iter().copied().unzip();
        if !held.is_empty() {
            command += &format!(" --fix {}", values_text(&held, &held_values));
        }
        if let Some(m) = self.mass {
            command += &format!(" --mass {m}");
        }
        if !self.aside.is_empty() {
            command += &format!(" --aside {}", self.aside);
        }
        if self.fig8_weight > 0.0 {
            command += &format!(" --fig8-weight {}", self.fig8_weight);
        }
        if let Some(p) = &peak {
            command += &format!(
                " --peak-weight {} --peak-floor {} --peak-ceiling {}",
                p.weight, p.floor, p.ceiling
            );
        }
        command += &format!(" --simplex {simplex} --evaluations {}", self.evaluations);
        if let Some(k) = &starts {
            command += &format!(
                " --starts {} --starts-seed {} --starts-spread {}",
                k.count, k.seed, k.spread
            );
        }
        if self.keep != calibrate::Keep::Best {
            command += &format!(
                " --keep {}",
                self.keep
                    .to_possible_value()
                    .expect("no skipped value")
                    .get_name()
            );
        }
        command += &sim.command_text();
        Ok(Plan {
            kind,
            free,
            start,
            fixed,
            terms,
            evaluations: self.evaluations,
            simplex,
            starts,
            keep: self.keep,
            command,
        })
    }
}

/// `seatsim calibrate`: each kind's search, its file written.
pub fn calibrate(sim: &Sim, kind: &[Kind], o: &CalibrateOptions) -> Result<()> {
    let settings = sim.settings()?;
    // Every argument is checked before the Fig. 8 term's reference runs.
    let mut plans = kinds(kind)
        .into_iter()
        .map(|k| o.plan(sim, k))
        .collect::<Result<Vec<_>>>()?;
    let fig8_term = calibrate::Fig8Term::new(o.fig8_weight, &settings, sim.threads())?;
    for plan in &mut plans {
        plan.terms.fig8 = fig8_term.clone();
        eprintln!(
            "calibrating the {} seat ({} free parameters, at most {} evaluations per start)",
            plan.kind,
            plan.free.len(),
            o.evaluations
        );
        let (f, path) = calibrate::calibrate(plan, &settings, sim.threads(), &o.out, o.overwrite)?;
        println!(
            "{}: cost {:.5} after {} evaluations; wrote {}",
            plan.kind,
            f.cost,
            f.evaluations,
            path.display()
        );
        for p in &f.parameters {
            println!(
                "  {:<6} = {:.5e} {} (bounds {} .. {}, default {}){}",
                p.name,
                p.value,
                p.unit,
                p.lower,
                p.upper,
                p.default,
                if p.free { "" } else { ", held" }
            );
        }
    }
    Ok(())
}
