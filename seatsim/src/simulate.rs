//! `seatsim simulate`: any FMI 2.0 co-simulation FMU or SSP system through the Rust master,
//! with every variable type, inputs from CSV, parameter overrides and the run's end reason.

use std::path::PathBuf;

use fmi_master::description::DefaultExperiment;
use fmi_master::{short, Coupling, Experiment, Fmu, InputTable, Recording, Validation, Value};

use crate::{Error, Result};

/// What to run and how.
#[derive(clap::Args)]
pub struct Options {
    /// The .fmu or .ssp file.
    pub path: PathBuf,
    /// Start time [s] (default: the model's or system's DefaultExperiment, else 0).
    #[arg(long, allow_hyphen_values = true)]
    pub start: Option<f64>,
    /// Stop time [s] (default: the DefaultExperiment's, else 1 s after the start).
    #[arg(long, allow_hyphen_values = true)]
    pub stop: Option<f64>,
    /// Communication step [s] (the last step is shortened to end at --stop).
    #[arg(long)]
    pub step: Option<f64>,
    /// Inputs (FMU only): CSV with a time column and one column per input, each parsed as its
    /// variable's type; Reals interpolated linearly, other types held.
    #[arg(long)]
    pub input: Option<PathBuf>,
    /// NAME=VALUE (FMU) or COMPONENT.NAME=VALUE (SSP), the value parsed as the variable's
    /// type; repeatable.
    #[arg(long = "set", value_name = "NAME=VALUE")]
    pub set: Vec<String>,
    /// Output CSV (default: <name>_out.csv); --output is the same.
    #[arg(long = "out", alias = "output")]
    pub output: Option<PathBuf>,
    /// As most masters do: nothing set in initialization mode, no input derivatives (and, for
    /// an SSP system, each connection copied once before each step).
    #[arg(long, conflicts_with = "master")]
    pub plain: bool,
    /// SSP only: how the master couples the FMUs (default, plain, plain-step-first, or
    /// extrapolating: OMSimulator's --inputExtrapolation); --plain is `--master plain`.
    #[arg(long)]
    pub master: Option<Coupling>,
    /// Refuse an FMU (or an SSP system's FMU) whose modelDescription.xml has problems
    /// (default: warn).
    #[arg(long)]
    pub strict: bool,
    /// The most memory the recording may take [MiB]; a longer run is refused before it starts.
    #[arg(long, value_name = "MIB", default_value_t = 2048)]
    pub max_recording: u64,
    /// The most an archive (with the FMUs of a system) may unpack to [MiB].
    #[arg(long, value_name = "MIB", default_value_t = 1024)]
    pub max_unpacked: u64,
}

/// Runs `o.path` (an `.fmu` or an `.ssp`) and writes its outputs as CSV; returns a summary.
pub fn simulate(o: &Options) -> Result<String> {
    let ext = o.path.extension().and_then(|e| e.to_str()).unwrap_or("");
    let output = o.output.clone().unwrap_or_else(|| {
        let stem = o.path.file_stem().and_then(|s| s.to_str()).unwrap_or("out");
        PathBuf::from(format!("{stem}_out.csv"))
    });
    let (rec, mut summary, result) = match ext {
        "fmu" => simulate_fmu(o)?,
        "ssp" => simulate_ssp(o)?,
        _ => {
            return Err(Error::argument(
                o.path.display().to_string(),
                "expected an .fmu or an .ssp file",
            ))
        }
    };
    if let Err(error) = result {
        // The rows before the failure are what a user debugs it with.
        let kept = match &rec {
            Some(r) if !r.time.is_empty() => match r.write_csv(&output) {
                Ok(()) => format!(
                    " (the {} rows up to t = {} are in {})",
                    r.time.len(),
                    r.time.last().copied().unwrap_or(f64::NAN),
                    output.display()
                ),
                Err(w) => format!(" (writing the rows so far failed too: {w})"),
            },
            _ => String::new(),
        };
        return Err(Error::Simulation {
            summary,
            error: Box::new(error),
            kept,
        });
    }
    let rec = rec.expect("a recording when the run succeeds");
    rec.write_csv(&output)?;
    summary.push_str(&format!(
        "wrote {} ({} rows, {} columns, t = {} .. {})\n",
        output.display(),
        rec.time.len(),
        rec.names.len(),
        rec.time.first().copied().unwrap_or(f64::NAN),
        rec.time.last().copied().unwrap_or(f64::NAN)
    ));
    if let Some(e) = &rec.ended {
        summary.push_str(&format!("ended early at t = {}: {}\n", e.time, e.reason));
    }
    Ok(summary)
}

impl Options {
    fn open_options(&self) -> fmi_master::OpenOptions {
        fmi_master::OpenOptions {
            validation: self.validation(),
            limits: fmi_master::archive::Limits {
                bytes: self.max_unpacked.saturating_mul(1 << 20),
                ..Default::default()
            },
            ..Default::default()
        }
    }

    fn run_limits(&self) -> fmi_master::RunLimits {
        fmi_master::RunLimits {
            recording_bytes: self.max_recording.saturating_mul(1 << 20),
            ..Default::default()
        }
    }

    fn validation(&self) -> Validation {
        if self.strict {
            Validation::Refuse
        } else {
            Validation::Warn
        }
    }

    /// The model's or system's experiment `d` with what the command line gives over it.
    fn over(&self, d: DefaultExperiment) -> DefaultExperiment {
        DefaultExperiment {
            start_time: self.start.or(d.start_time),
            stop_time: self.stop.or(d.stop_time),
            step_size: self.step.or(d.step_size),
        }
    }
}

/// `NAME=VALUE` split, the value parsed as the variable's type.
fn assignment(
    text: &str,
    ty: impl Fn(&str) -> Result<fmi_master::VarType>,
) -> Result<(String, Value)> {
    let (name, value) = text
        .split_once('=')
        .ok_or_else(|| Error::set(text, "expected NAME=VALUE"))?;
    let v = Value::parse(ty(name)?, value).map_err(|e| Error::set(text, e))?;
    Ok((name.to_owned(), v))
}

/// The recording (as far as it got), the summary, and how the run ended.
type Outcome = (
    Option<Recording>,
    String,
    std::result::Result<(), fmi_master::Error>,
);

fn simulate_fmu(o: &Options) -> Result<Outcome> {
    if o.master.is_some() {
        return Err(Error::NotApplicable(
            "--master applies to an SSP system; one FMU runs held (--plain) or as given".into(),
        ));
    }
    let fmu = Fmu::open_opts(&o.path, &o.open_options())?;
    let md = &fmu.description;
    let mut summary = String::new();
    for p in &fmu.problems {
        summary.push_str(&format!("warning: modelDescription.xml: {p}\n"));
    }
    let d = md.default_experiment.clone().unwrap_or_default();
    let mut exp = Experiment::from_default(&o.over(d));
    exp.plain = o.plain;
    exp.limits = o.run_limits();
    for s in &o.set {
        let (name, v) = assignment(s, |n| Ok(md.variable(n)?.ty))?;
        exp.parameters.push((name, v));
    }
    let outputs: Vec<String> = md.outputs().map(|v| v.name.clone()).collect();
    exp.outputs = outputs;
    let mut inst = fmi_master::Instance::new(&fmu, "instance", false)?;
    let table = match &o.input {
        Some(p) => {
            let text = std::fs::read_to_string(p).map_err(|e| Error::io(p, e))?;
            InputTable::from_csv(&text, md).map_err(|error| Error::File {
                path: p.clone(),
                error,
            })?
        }
        None => InputTable::empty(exp.start),
    };
    if !table.ignored.is_empty() {
        summary.push_str(&format!(
            "warning: {} has no variables named {}: those input columns are ignored\n",
            md.model_name,
            table.ignored.join(", ")
        ));
    }
    summary.push_str(&format!(
        "{} ({}): start {}, stop {}, step {}{}\n",
        md.model_name,
        o.path.display(),
        short(exp.start),
        short(exp.stop),
        short(exp.step),
        if o.plain { ", plain" } else { "" }
    ));
    let (rec, result) = exp.run_table_keep(&mut inst, &table);
    // The FMU's own warnings (an input it thinks unconnected, a value it clipped): a user
    // running one FMU alone has no other place to see them. Errors are in the failure.
    const SHOWN: usize = 20;
    let warnings: Vec<_> = inst
        .messages()
        .into_iter()
        .filter(|m| m.status == fmi2::fmi2Warning || m.status == fmi2::fmi2Discard)
        .collect();
    for m in warnings.iter().take(SHOWN) {
        summary.push_str(&format!(
            "warning from {} ({}): {}\n",
            md.model_name, m.category, m.message
        ));
    }
    if warnings.len() > SHOWN {
        summary.push_str(&format!(
            "... and {} more warnings from {}\n",
            warnings.len() - SHOWN,
            md.model_name
        ));
    }
    Ok((rec, summary, result))
}

fn simulate_ssp(o: &Options) -> Result<Outcome> {
    if o.input.is_some() {
        return Err(Error::NotApplicable(
            "--input applies to an FMU; an SSP system takes its inputs from its connections".into(),
        ));
    }
    let mut ssp = fmi_master::SspArchive::open_opts(&o.path, &o.open_options())?.instantiate()?;
    let sys = &mut ssp.system;
    sys.limits = o.run_limits();
    for s in &o.set {
        let (path, v) = assignment(s, |n| Ok(sys.variable_type(n)?))?;
        let (c, n) = path.split_once('.').expect("checked by variable_type");
        sys.parameter(c, n, v)?;
    }
    if o.plain {
        sys.coupling = Coupling::Plain;
    }
    if let Some(m) = o.master {
        sys.coupling = m;
    }
    let exp = Experiment::from_default(&o.over(DefaultExperiment {
        start_time: Some(ssp.experiment.start_time),
        stop_time: ssp.experiment.stop_time,
        step_size: ssp.experiment.step_size,
    }));
    let (start, stop, step) = (exp.start, exp.stop, exp.step);
    let mut warnings = String::new();
    let step_from = match (o.step, &ssp.experiment.step_size) {
        (Some(_), _) => "--step".to_owned(),
        (None, Some(_)) => ssp.experiment.step_source.clone(),
        (None, None) => {
            warnings.push_str(&format!(
                "warning: the system gives no step (no oms:FixedStepMaster annotation, no \
                 DefaultExperiment stepSize in its FMUs): 500 steps, {} s; give --step\n",
                short(step)
            ));
            "500 steps".to_owned()
        }
    };
    // A sampled component (a Real parameter sampleTime > 0, as our controllers have) sees
    // only communication points: a longer step samples less often than it was designed for.
    for c in sys.component_names() {
        if let Ok(Some(Value::Real(ts))) = sys.start_value(&format!("{c}.sampleTime")) {
            if ts > 0.0 && step > ts * (1.0 + 1e-9) {
                warnings.push_str(&format!(
                    "warning: the step {step} s is longer than {c}.sampleTime = {ts} s: {c} \
                     samples once per step instead\n"
                ));
            }
        }
    }
    let record = sys.outputs();
    let names: Vec<&str> = record.iter().map(String::as_str).collect();
    let summary = format!(
        "{warnings}system {} ({}): start {}, stop {}, step {} (from {step_from}), {} coupling\n",
        ssp.name,
        o.path.display(),
        short(start),
        short(stop),
        short(step),
        sys.coupling.name()
    );
    let (rec, result) = sys.run_keep(start, stop, step, &names);
    Ok((rec, summary, result))
}
