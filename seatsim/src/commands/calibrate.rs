//! `seatsim calibrate`: the free parameters from the paper's simulated Table 1.

use super::prelude::*;

/// What `seatsim calibrate` searches for and how.
#[derive(clap::Args)]
pub struct CalibrateOptions {
    /// Largest number of cost evaluations (6 runs each) per kind, the initial simplex
    /// (one more than the free parameters) included.
    #[arg(long, default_value_t = 80)]
    pub evaluations: usize,
    /// Output directory.
    #[arg(long, default_value = "calibration")]
    pub out: PathBuf,
    /// Start from the values already in <out>/<kind>.json (a local polish) instead of the
    /// defaults.
    #[arg(long)]
    pub restart: bool,
    /// What the search minimizes.
    #[arg(long, value_enum, default_value_t = calibrate::Objective::LeastSquares)]
    pub objective: calibrate::Objective,
    /// Weight of the Fig. 8 statements beside Table 1 (0: Table 1 alone). Each statement
    /// of both masses short of a margin of 0.05 adds weight x (shortfall / 0.05)^2; the
    /// other seats' curves are those of the current systems.
    #[arg(long, default_value_t = 0.0)]
    pub fig8_weight: f64,
    /// Table 1 rows set aside, e.g. EM5:98: they count at 0.02 of their weight, so that a
    /// row no set reaches together with the rest does not spread its miss over the others.
    #[arg(long, default_value = "")]
    pub aside: String,
    /// Replace <out>/<kind>.json; without it a kind that has one gets <out>/<kind>.new.json.
    #[arg(long)]
    pub overwrite: bool,
}

/// `seatsim calibrate`: each kind's search, its file written.
pub fn calibrate(sim: &Sim, kind: &[Kind], o: &CalibrateOptions) -> Result<()> {
    let settings = sim.settings()?;
    // Every argument is checked before the Fig. 8 term's reference runs.
    let plan = kinds(kind)
        .into_iter()
        .map(|k| Ok((k, calibrate::parse_aside(&o.aside, k)?)))
        .collect::<Result<Vec<_>>>()?;
    let fig8_term = calibrate::Fig8Term::new(o.fig8_weight, &settings, sim.threads())?;
    for (k, aside) in plan {
        eprintln!(
            "calibrating the {k} seat ({} free parameters, at most {} evaluations)",
            calibrate::free_parameters(k).len(),
            o.evaluations
        );
        let (f, path) = calibrate::calibrate(
            k,
            &settings,
            sim.threads(),
            o.evaluations,
            &o.out,
            o.restart,
            o.objective,
            &aside,
            &fig8_term,
            o.overwrite,
        )?;
        println!(
            "{k}: cost {:.5} after {} evaluations; wrote {}",
            f.cost,
            f.evaluations,
            path.display()
        );
        for p in &f.parameters {
            println!(
                "  {:<6} = {:.5e} {} (bounds {} .. {}, default {})",
                p.name, p.value, p.unit, p.lower, p.upper, p.default
            );
        }
    }
    Ok(())
}
