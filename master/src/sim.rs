//! Running one FMU with a fixed communication step and recording its outputs.

use std::path::Path;

use crate::description::ModelDescription;
use crate::fmu::{Instance, Step, Value};
use crate::Error;

/// The number of steps from `start` to `stop` of at most `step` each: a stop time that is a
/// multiple of the step within rounding (`0.3 / 0.1` is 2.9999999999999996) takes that many, any
/// other one more, whose last step is shortened to end exactly at `stop`.
pub fn step_count(start: f64, stop: f64, step: f64) -> usize {
    let x = (stop - start) / step;
    let n = x.round();
    if (x - n).abs() <= 1e-9 * n.max(1.0) {
        n as usize
    } else {
        x.ceil() as usize
    }
}

/// Communication point `k` of `n` steps: `start + k step`, the last exactly `stop`.
pub fn communication_point(start: f64, stop: f64, step: f64, n: usize, k: usize) -> f64 {
    if k >= n {
        stop
    } else {
        start + k as f64 * step
    }
}

/// A fixed-step experiment on one instance, in the order fmpy uses: setup, initialization mode,
/// parameters, inputs at the start time, exit; then for each step: inputs at t, `fmi2DoStep`,
/// outputs at t + h; fmi2Terminate at the end. Communication points are `start + k * step`, not
/// sums of steps, and the last one is `stop` (the last step shortened where the step does not
/// divide the interval). A step the FMU discards ends the run early: the rows so far are
/// returned, with the reason in [`Recording::ended`].
#[derive(Debug, Clone)]
pub struct Experiment {
    pub start: f64,
    pub stop: f64,
    pub step: f64,
    pub parameters: Vec<(String, Value)>,
    /// Names of the Real variables to record.
    pub outputs: Vec<String>,
    /// Names of the Real inputs the input function provides.
    pub inputs: Vec<String>,
    /// Also pass each input's first derivative with fmi2SetRealInputDerivatives.
    pub input_derivatives: bool,
}

impl Experiment {
    pub fn new(stop: f64, step: f64) -> Experiment {
        Experiment {
            start: 0.0,
            stop,
            step,
            parameters: Vec::new(),
            outputs: Vec::new(),
            inputs: Vec::new(),
            input_derivatives: false,
        }
    }

    /// The experiment the model description proposes (DefaultExperiment), as fmpy takes it:
    /// start 0, stop 1 and 500 steps where it says nothing.
    pub fn from_description(md: &ModelDescription) -> Experiment {
        let d = md.default_experiment.clone().unwrap_or_default();
        let start = d.start_time.unwrap_or(0.0);
        let stop = d.stop_time.unwrap_or(start + 1.0);
        let step = d.step_size.unwrap_or((stop - start) / 500.0);
        Experiment {
            start,
            ..Experiment::new(stop, step)
        }
    }

    pub fn parameter(mut self, name: &str, value: Value) -> Self {
        self.parameters.push((name.to_owned(), value));
        self
    }

    pub fn real(self, name: &str, value: f64) -> Self {
        self.parameter(name, Value::Real(value))
    }

    pub fn outputs(mut self, names: &[&str]) -> Self {
        self.outputs = names.iter().map(|s| s.to_string()).collect();
        self
    }

    pub fn inputs(mut self, names: &[&str]) -> Self {
        self.inputs = names.iter().map(|s| s.to_string()).collect();
        self
    }

    pub fn steps(&self) -> usize {
        step_count(self.start, self.stop, self.step)
    }

    pub fn time(&self, k: usize) -> f64 {
        communication_point(self.start, self.stop, self.step, self.steps(), k)
    }

    /// Runs the experiment. `input(t, values, derivatives)` fills the inputs at time t (and
    /// their first derivatives, passed when `input_derivatives` is set and the FMU declares
    /// canInterpolateInputs; otherwise the inputs are held, as the standard asks).
    pub fn run(
        &self,
        inst: &mut Instance,
        mut input: impl FnMut(f64, &mut [f64], &mut [f64]),
    ) -> Result<Recording, Error> {
        let md = inst.description().clone();
        let resolve = |names: &[String]| -> Result<Vec<u32>, Error> {
            names
                .iter()
                .map(|n| md.variable(n).map(|v| v.value_reference))
                .collect()
        };
        let in_vrs = resolve(&self.inputs)?;
        let out_vrs = resolve(&self.outputs)?;
        let orders = vec![1; in_vrs.len()];
        let derivatives = self.input_derivatives && md.can_interpolate_inputs;
        if self.input_derivatives && !derivatives {
            log::warn!(
                "{}: canInterpolateInputs is false, so the inputs are held (no derivatives)",
                md.model_identifier
            );
        }
        let mut u = vec![0.0; in_vrs.len()];
        let mut du = vec![0.0; in_vrs.len()];
        let mut y = vec![0.0; out_vrs.len()];
        let n = self.steps();
        let mut rec = Recording::new(self.outputs.clone(), n + 1);

        let mut apply = |inst: &mut Instance, t: f64, u: &mut [f64], du: &mut [f64]| {
            if in_vrs.is_empty() {
                return Ok(());
            }
            input(t, u, du);
            inst.set_real(&in_vrs, u)?;
            if derivatives {
                inst.set_real_input_derivatives(&in_vrs, &orders, du)?;
            }
            Ok::<(), Error>(())
        };

        inst.setup_experiment(self.start, Some(self.stop))?;
        inst.enter_initialization_mode()?;
        for (name, value) in &self.parameters {
            inst.set_by_name(name, value)?;
        }
        apply(inst, self.start, &mut u, &mut du)?;
        inst.exit_initialization_mode()?;
        inst.get_real(&out_vrs, &mut y)?;
        rec.push(self.start, &y);
        let point = |k| communication_point(self.start, self.stop, self.step, n, k);
        for k in 0..n {
            let t = point(k);
            apply(inst, t, &mut u, &mut du)?;
            if let Step::Discarded {
                terminated,
                last_successful_time,
                messages,
            } = inst.do_step_status(t, point(k + 1) - t)?
            {
                rec.ended = Some(Ended::discarded(
                    t,
                    terminated,
                    last_successful_time,
                    &messages,
                ));
                // After terminateSimulation the outputs at the end of the step are valid.
                if terminated && last_successful_time.is_some_and(|l| l > t) {
                    inst.get_real(&out_vrs, &mut y)?;
                    rec.push(point(k + 1), &y);
                }
                break;
            }
            inst.get_real(&out_vrs, &mut y)?;
            rec.push(point(k + 1), &y);
        }
        inst.terminate()?;
        Ok(rec)
    }
}

/// Why a run ended before its stop time.
#[derive(Debug, Clone, PartialEq)]
pub struct Ended {
    /// The start of the step that was not completed (or that completed and asked to end).
    pub time: f64,
    /// The FMU asked to end the simulation (terminateSimulation, fmi2Terminated), rather than
    /// failing to complete a step it could retry shorter.
    pub terminated: bool,
    pub last_successful_time: Option<f64>,
    pub reason: String,
}

impl Ended {
    pub fn discarded(
        time: f64,
        terminated: bool,
        last_successful_time: Option<f64>,
        messages: &[String],
    ) -> Ended {
        Ended {
            time,
            terminated,
            last_successful_time,
            reason: format!(
                "fmi2DoStep from t = {time} returned fmi2Discard ({}){}",
                if terminated {
                    "the FMU terminated the simulation"
                } else {
                    "the step was not completed"
                },
                if messages.is_empty() {
                    String::new()
                } else {
                    format!(": {}", messages.join("; "))
                }
            ),
        }
    }
}

/// Recorded time series: one row per communication point.
#[derive(Debug, Clone, PartialEq)]
pub struct Recording {
    pub names: Vec<String>,
    pub time: Vec<f64>,
    /// One column per name.
    pub columns: Vec<Vec<f64>>,
    /// Set when the run ended early (a step was discarded): why.
    pub ended: Option<Ended>,
}

impl Recording {
    pub fn new(names: Vec<String>, capacity: usize) -> Recording {
        let columns = names.iter().map(|_| Vec::with_capacity(capacity)).collect();
        Recording {
            names,
            time: Vec::with_capacity(capacity),
            columns,
            ended: None,
        }
    }

    pub fn push(&mut self, t: f64, values: &[f64]) {
        self.time.push(t);
        for (c, &v) in self.columns.iter_mut().zip(values) {
            c.push(v);
        }
    }

    pub fn column(&self, name: &str) -> Option<&[f64]> {
        self.names
            .iter()
            .position(|n| n == name)
            .map(|i| self.columns[i].as_slice())
    }

    /// Writes `time,<names...>` with full precision.
    pub fn write_csv(&self, path: &Path) -> Result<(), Error> {
        let mut w = csv::Writer::from_path(path)
            .map_err(|e| Error::Csv(format!("{}: {e}", path.display())))?;
        let mut header = vec!["time".to_owned()];
        header.extend(self.names.iter().cloned());
        w.write_record(&header)
            .map_err(|e| Error::Csv(e.to_string()))?;
        for (i, t) in self.time.iter().enumerate() {
            let mut row = vec![format!("{t:e}")];
            row.extend(self.columns.iter().map(|c| format!("{:e}", c[i])));
            w.write_record(&row)
                .map_err(|e| Error::Csv(e.to_string()))?;
        }
        w.flush().map_err(|e| Error::Csv(e.to_string()))
    }
}
