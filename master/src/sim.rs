//! Running one FMU with a fixed communication step and recording its outputs.

use std::path::Path;

use crate::fmu::{Instance, Value};
use crate::Error;

/// A fixed-step experiment on one instance, in the order fmpy uses: setup, initialization mode,
/// parameters, inputs at the start time, exit; then for each step: inputs at t, `fmi2DoStep`,
/// outputs at t + h. Communication points are `start + k * step`, not sums of steps.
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
        ((self.stop - self.start) / self.step).round() as usize
    }

    pub fn time(&self, k: usize) -> f64 {
        self.start + k as f64 * self.step
    }

    /// Runs the experiment. `input(t, values, derivatives)` fills the inputs at time t (and
    /// their first derivatives, used when `input_derivatives` is set).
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
            if self.input_derivatives {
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
        for k in 0..n {
            let t = self.time(k);
            apply(inst, t, &mut u, &mut du)?;
            inst.do_step(t, self.time(k + 1) - t)?;
            inst.get_real(&out_vrs, &mut y)?;
            rec.push(self.time(k + 1), &y);
        }
        Ok(rec)
    }
}

/// Recorded time series: one row per communication point.
#[derive(Debug, Clone, PartialEq)]
pub struct Recording {
    pub names: Vec<String>,
    pub time: Vec<f64>,
    /// One column per name.
    pub columns: Vec<Vec<f64>>,
}

impl Recording {
    pub fn new(names: Vec<String>, capacity: usize) -> Recording {
        let columns = names.iter().map(|_| Vec::with_capacity(capacity)).collect();
        Recording {
            names,
            time: Vec::with_capacity(capacity),
            columns,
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
