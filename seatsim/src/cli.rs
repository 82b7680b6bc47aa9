//! The arguments the commands share: the simulation options, one case (seat kind, class,
//! body mass) and their parsers, typed so that a wrong value is refused with the valid range.

use std::path::PathBuf;

use clap::Args;
use fmi_master::Value;

use crate::experiments::{Case, Settings};
use crate::{Error, Kind, Result};

/// The fewest communication steps in the observation period of a run.
pub const MIN_OBSERVED: usize = 64;

/// The most rows `seatsim excitation` writes (about 8 GB of CSV).
pub const MAX_EXCITATION_ROWS: f64 = 1e8;

/// Options shared by the simulation commands.
#[derive(Args, Clone)]
pub struct Sim {
    /// Where the packaged FMUs and <kind>.ssp systems are (made by `cargo xtask fmu`).
    #[arg(long, default_value = "target/fmu")]
    pub fmu_dir: PathBuf,
    /// Simulated time per run [s] (the first --settle seconds are not evaluated).
    #[arg(long, default_value_t = 362.0)]
    pub duration: f64,
    /// Start of the observation period [s].
    #[arg(long, default_value_t = 2.0)]
    pub settle: f64,
    /// Communication step [s].
    #[arg(long, default_value_t = 0.001)]
    pub step: f64,
    /// Seed of the floor excitation.
    #[arg(long, default_value_t = 1)]
    pub seed: i32,
    /// Parameter override COMPONENT.NAME=VALUE (components: floor, seat, control); repeatable.
    /// KIND:COMPONENT.NAME=VALUE sets it for one seat kind only (e.g. active:seat.F_c=10).
    #[arg(long = "set", value_name = "[KIND:]COMPONENT.NAME=VALUE")]
    pub overrides: Vec<String>,
    /// Parallel runs (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// How the master couples the FMUs: default (outputs propagated in initialization mode,
    /// input derivatives passed), plain (like most masters: neither, inputs set once before
    /// each step), plain-step-first (like fmpy's simulate_ssp: inputs 0 for the first step,
    /// then every FMU steps and all outputs are copied at once) or extrapolating (like
    /// OMSimulator's --inputExtrapolation: a trial step gives each input's derivative, the FMU
    /// states are restored and the step taken again).
    #[arg(long, default_value = "default")]
    pub master: fmi_master::Coupling,
}

impl Sim {
    pub fn settings(&self) -> Result<Settings> {
        let finite = [self.step, self.duration, self.settle]
            .iter()
            .all(|x| x.is_finite());
        let ordered = self.step > 0.0 && self.duration > self.settle && self.settle >= 0.0;
        if !(finite && ordered) {
            return Err(Error::Inconsistent(
                "need finite --step > 0 and --duration > --settle >= 0".into(),
            ));
        }
        // The criteria need samples of the observation period: W_k filtering and spectra of
        // a handful of samples are meaningless (TFE_z 0, SEAT NaN).
        let observed = (self.duration - self.settle) / self.step;
        if observed < MIN_OBSERVED as f64 {
            return Err(Error::Inconsistent(format!(
                "--step {} leaves {} samples in the observation period (--duration {} minus \
                 --settle {}); the criteria need at least {MIN_OBSERVED}",
                fmi_master::short(self.step),
                observed.floor(),
                fmi_master::short(self.duration),
                fmi_master::short(self.settle)
            )));
        }
        let mut s = Settings::new(&self.fmu_dir);
        s.duration = self.duration;
        s.settle = self.settle;
        s.step = self.step;
        s.seed = self.seed;
        s.coupling = self.master;
        for o in &self.overrides {
            let bad = || Error::set(o, "expected [KIND:]COMPONENT.NAME=VALUE");
            let (path, value) = o.split_once('=').ok_or_else(bad)?;
            let (kind, path) = match path.split_once(':') {
                Some((k, p)) => match k.parse::<Kind>() {
                    Ok(k) => (Some(k), p),
                    Err(_) => {
                        let kinds = Kind::NAMES.join(", ");
                        return Err(Error::set(o, format!("{k} is not a seat kind ({kinds})")));
                    }
                },
                None => (None, path),
            };
            let (comp, name) = path.split_once('.').ok_or_else(bad)?;
            // These are the case's own options: a --set of them would run another case than
            // the header says.
            for (c, n, option) in [
                ("seat", "bodyMass", "--mass"),
                ("seat", "suspension", "--kind"),
                ("floor", "spectralClass", "--class"),
                ("floor", "seed", "--seed"),
            ] {
                if comp == c && name == n {
                    return Err(Error::set(o, format!("give {option} instead")));
                }
            }
            // Text until it is set: then parsed as the variable's declared type.
            let value = Value::String(value.to_owned());
            let (comp, name) = (comp.to_owned(), name.to_owned());
            match kind {
                Some(k) => s.kind_overrides.push((k, comp, name, value)),
                None => s.overrides.push((comp, name, value)),
            }
        }
        Ok(s)
    }

    /// The options that change a run's result, as command-line text (each with a space
    /// before it): those not at their defaults, and every --set. No paths, no thread count.
    pub fn command_text(&self) -> String {
        let mut out = String::new();
        for (flag, value, default) in [
            ("--duration", self.duration, 362.0),
            ("--settle", self.settle, 2.0),
            ("--step", self.step, 0.001),
        ] {
            if value != default {
                out += &format!(" {flag} {value}");
            }
        }
        if self.seed != 1 {
            out += &format!(" --seed {}", self.seed);
        }
        if self.master != fmi_master::Coupling::Propagating {
            out += &format!(" --master {}", self.master.name());
        }
        for o in &self.overrides {
            out += &format!(" --set {o}");
        }
        out
    }

    pub fn threads(&self) -> usize {
        self.threads.unwrap_or_else(|| {
            std::thread::available_parallelism()
                .map(|n| n.get())
                .unwrap_or(1)
        })
    }
}

/// An ISO 7096 input spectral class, as the tool prints it (EM5) or as its number (5).
pub fn parse_class(text: &str) -> Result<i32> {
    let t = text.trim();
    let digits = t
        .strip_prefix("EM")
        .or_else(|| t.strip_prefix("em"))
        .unwrap_or(t);
    match digits.parse::<i32>() {
        Ok(k) if (1..=9).contains(&k) => Ok(k),
        _ => Err(Error::UnknownClass(text.to_owned())),
    }
}

/// The operator masses the body model is meant for.
pub const MASSES: std::ops::RangeInclusive<f64> = 30.0..=200.0;

pub fn parse_mass(text: &str) -> Result<f64> {
    match text.trim().parse::<f64>() {
        Ok(m) if MASSES.contains(&m) => Ok(m),
        _ => Err(Error::BadMass(text.to_owned())),
    }
}

/// One seat, input class and operator.
#[derive(Args, Clone)]
pub struct CaseArgs {
    /// Seat kind [default: passive; with --system the system's own].
    #[arg(long, value_enum)]
    pub kind: Option<Kind>,
    /// Input spectral class EM1..EM9 (EM5 or 5).
    #[arg(long, default_value = "EM5", value_parser = parse_class)]
    pub class: i32,
    /// Operator body mass [kg], 30 to 200.
    #[arg(long, default_value = "75", value_parser = parse_mass, allow_hyphen_values = true)]
    pub mass: f64,
}

impl CaseArgs {
    pub fn case(&self) -> Case {
        Case {
            kind: self.kind.unwrap_or(Kind::Passive),
            class: self.class,
            body_mass: self.mass,
        }
    }
}

/// What a run of one case may not be given: --threads (one run), a --set for another seat
/// kind, or a --set of what --kind, --class, --mass and --seed say.
pub fn check_single_run(sim: &Sim, s: &Settings, case: &Case) -> Result<()> {
    if sim.threads.is_some() {
        return Err(Error::NotApplicable(
            "--threads does not apply to a single run".into(),
        ));
    }
    if let Some((k, c, n, _)) = s.kind_overrides.iter().find(|o| o.0 != case.kind) {
        return Err(Error::NotApplicable(format!(
            "--set {k}:{c}.{n} applies to the {k} seat; this run is the {} seat",
            case.kind
        )));
    }
    Ok(())
}

/// The seat kinds named, or all three.
pub fn kinds(names: &[Kind]) -> Vec<Kind> {
    if names.is_empty() {
        Kind::ALL.to_vec()
    } else {
        names.to_vec()
    }
}

pub fn progress_bar(n: usize) -> indicatif::ProgressBar {
    let bar = indicatif::ProgressBar::new(n as u64);
    if let Ok(style) =
        indicatif::ProgressStyle::with_template("{prefix} [{bar:30}] {pos}/{len} {msg} ({elapsed})")
    {
        bar.set_style(style.progress_chars("=> "));
    }
    bar
}
