//! Running one FMU with a fixed communication step and recording its outputs.

use std::path::Path;

use crate::description::{DefaultExperiment, ModelDescription, VarType};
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

/// Bounds on a run, checked before it starts (issue 25): a huge stop time or a tiny step is
/// refused with the figures rather than exhausting memory or running for ever.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct RunLimits {
    /// Communication steps.
    pub steps: u64,
    /// Bytes the recording may take (8 per value, the time column included).
    pub recording_bytes: u64,
}

impl Default for RunLimits {
    /// 10^9 steps, a 2 GiB recording: a twelfth of the 24 GiB this project's machines have.
    fn default() -> RunLimits {
        RunLimits {
            steps: 1_000_000_000,
            recording_bytes: 2 << 30,
        }
    }
}

/// The number of steps of a run from `start` to `stop` at `step` recording `columns` values
/// per communication point, or why it cannot run: times not finite, `stop` not after `start`,
/// a step longer than the run or below the resolution of the times, more steps than
/// `limits.steps`, a recording larger than `limits.recording_bytes`.
pub fn plan(
    start: f64,
    stop: f64,
    step: f64,
    columns: usize,
    limits: &RunLimits,
) -> Result<usize, Error> {
    use crate::short;
    let figures = format!(
        "start {}, stop {}, step {}",
        short(start),
        short(stop),
        short(step)
    );
    let fail = |why: String| Err(Error::Experiment(format!("{figures}: {why}")));
    if !(start.is_finite() && stop.is_finite() && step.is_finite()) {
        return fail("every time must be finite".into());
    }
    if step <= 0.0 {
        return fail("the step must be positive".into());
    }
    if stop <= start {
        return fail("the stop time must be after the start time".into());
    }
    let duration = stop - start;
    if step > duration * (1.0 + 1e-12) {
        return fail(format!(
            "the step is longer than the run ({} s): give a step of at most the duration",
            short(duration)
        ));
    }
    let x = duration / step;
    if x.is_nan() || x > limits.steps as f64 {
        return fail(format!(
            "{} steps, more than the limit of {}",
            short(x.ceil()),
            limits.steps
        ));
    }
    // Communication points start + k step must differ by more than rounding.
    let resolution = f64::EPSILON * start.abs().max(stop.abs());
    if step < 1024.0 * resolution {
        return fail(format!(
            "the step is below the resolution of the times ({} s at t = {})",
            short(resolution),
            short(stop)
        ));
    }
    let n = step_count(start, stop, step);
    let bytes = (n as f64 + 1.0) * (columns as f64 + 1.0) * 8.0;
    if bytes > limits.recording_bytes as f64 {
        return fail(format!(
            "{n} steps of {columns} recorded values would take {}, more than the limit of {}: \
             record fewer values, take a longer step or raise the limit",
            size(bytes),
            size(limits.recording_bytes as f64)
        ));
    }
    Ok(n)
}

/// `bytes` in MiB or GiB.
fn size(bytes: f64) -> String {
    let gib = f64::from(1u32 << 30);
    if bytes >= gib {
        format!("{:.1} GiB", bytes / gib)
    } else {
        format!("{:.1} MiB", bytes / f64::from(1u32 << 20))
    }
}

/// Whether step `k`, of `h`, is the last one shortened below the step size `step`.
pub fn shortened(k: usize, h: f64, step: f64) -> bool {
    k > 0 && h < step * (1.0 - 1e-9)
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
    /// As most masters do: no inputs set in initialization mode (the FMU starts from their
    /// start values and gets them first before the first step), and no derivatives.
    pub plain: bool,
    pub limits: RunLimits,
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
            plain: false,
            limits: RunLimits::default(),
        }
    }

    /// The experiment the model description proposes (DefaultExperiment), as fmpy takes it:
    /// start 0, stop 1 and 500 steps where it says nothing.
    pub fn from_description(md: &ModelDescription) -> Experiment {
        Experiment::from_default(&md.default_experiment.clone().unwrap_or_default())
    }

    /// The experiment `d` gives, with fmpy's rule where it is silent: start 0, stop 1 s after
    /// the start, 500 steps.
    pub fn from_default(d: &DefaultExperiment) -> Experiment {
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

    /// Runs the experiment. `input(t, values, derivatives)` fills the Real inputs named in
    /// `inputs` at time t (and their first derivatives, passed when `input_derivatives` is set
    /// and the FMU declares canInterpolateInputs; otherwise the inputs are held, as the
    /// standard asks). Outputs of every type are recorded (see [`Recording`]).
    pub fn run(
        &self,
        inst: &mut Instance,
        mut input: impl FnMut(f64, &mut [f64], &mut [f64]),
    ) -> Result<Recording, Error> {
        let md = inst.description().clone();
        let mut in_vrs = Vec::new();
        for n in &self.inputs {
            let v = md.variable(n)?;
            if v.ty != VarType::Real {
                return Err(Error::Type {
                    name: n.clone(),
                    expected: "a Real input (use Experiment::run_table for other types)".into(),
                    got: format!("{:?}", v.ty),
                });
            }
            in_vrs.push(v.value_reference);
        }
        let orders = vec![1; in_vrs.len()];
        let derivatives = self.input_derivatives && md.can_interpolate_inputs && !self.plain;
        if self.input_derivatives && !derivatives {
            log::warn!(
                "{}: canInterpolateInputs is false, so the inputs are held (no derivatives)",
                md.model_identifier
            );
        }
        let mut u = vec![0.0; in_vrs.len()];
        let mut du = vec![0.0; in_vrs.len()];
        self.run_with(inst, |inst, t| {
            if in_vrs.is_empty() {
                return Ok(());
            }
            input(t, &mut u, &mut du);
            inst.set_real(&in_vrs, &u)?;
            if derivatives {
                inst.set_real_input_derivatives(&in_vrs, &orders, &du)?;
            }
            Ok(())
        })
    }

    /// Runs the experiment with the inputs of `table` (any types; columns named as the FMU's
    /// inputs): Reals interpolated linearly between its rows, other types held from the last
    /// row at or before each communication point; before the first row the first, after the
    /// last the last. The `inputs` field is not used.
    pub fn run_table(&self, inst: &mut Instance, table: &InputTable) -> Result<Recording, Error> {
        let apply = self.table_apply(inst, table)?;
        self.run_with(inst, apply)
    }

    /// The input function of `table` for `inst`: each column's values set by type.
    fn table_apply<'a>(
        &self,
        inst: &Instance,
        table: &'a InputTable,
    ) -> Result<impl FnMut(&mut Instance, f64) -> Result<(), Error> + 'a, Error> {
        let md = inst.description().clone();
        let mut groups: Vec<(VarType, Vec<u32>, Vec<usize>)> = Vec::new();
        for (k, name) in table.names.iter().enumerate() {
            let v = md.variable(name)?;
            if v.causality != fmi2::Causality::Input && v.causality != fmi2::Causality::Parameter {
                return Err(Error::Type {
                    name: name.clone(),
                    expected: "an input".into(),
                    got: v.causality.to_string(),
                });
            }
            if v.ty.api() != table.types[k].api() {
                return Err(Error::Type {
                    name: name.clone(),
                    expected: format!("{:?}", v.ty),
                    got: format!("{:?} column", table.types[k]),
                });
            }
            // Tunable parameters may change in step mode; fixed ones only at the start.
            if v.causality == fmi2::Causality::Parameter
                && v.variability != fmi2::Variability::Tunable
            {
                continue;
            }
            match groups.iter_mut().find(|g| g.0 == v.ty.api()) {
                Some(g) => {
                    g.1.push(v.value_reference);
                    g.2.push(k);
                }
                None => groups.push((v.ty.api(), vec![v.value_reference], vec![k])),
            }
        }
        Ok(move |inst: &mut Instance, t: f64| {
            for (ty, vrs, cols) in &groups {
                let values: Vec<Value> = cols.iter().map(|&k| table.value(k, t)).collect();
                inst.set_values(*ty, vrs, &values)?;
            }
            Ok(())
        })
    }

    /// The loop: `apply(inst, t)` sets the inputs at each communication point (and at the
    /// start, in initialization mode).
    fn run_with(
        &self,
        inst: &mut Instance,
        apply: impl FnMut(&mut Instance, f64) -> Result<(), Error>,
    ) -> Result<Recording, Error> {
        let mut rec = None;
        self.run_into(inst, apply, &mut rec)?;
        Ok(rec.expect("a recording when the run succeeds"))
    }

    /// [`Experiment::run_table`], keeping the rows recorded before an error (`None` if it
    /// failed before the first), so that a failed run can still be looked at.
    pub fn run_table_keep(
        &self,
        inst: &mut Instance,
        table: &InputTable,
    ) -> (Option<Recording>, Result<(), Error>) {
        let mut rec = None;
        let result = self
            .table_apply(inst, table)
            .and_then(|mut apply| self.run_into(inst, &mut apply, &mut rec));
        (rec, result)
    }

    fn run_into(
        &self,
        inst: &mut Instance,
        mut apply: impl FnMut(&mut Instance, f64) -> Result<(), Error>,
        out: &mut Option<Recording>,
    ) -> Result<(), Error> {
        let md = inst.description().clone();
        let mut outputs = Vec::new();
        for n in &self.outputs {
            let v = md.variable(n)?;
            outputs.push((v.ty, v.value_reference));
        }
        let n = plan(
            self.start,
            self.stop,
            self.step,
            outputs.len(),
            &self.limits,
        )?;
        let mut reader = Reader::new(&outputs);
        let types = outputs.iter().map(|o| o.0).collect();
        let rec = out.insert(Recording::typed(self.outputs.clone(), types, n + 1));

        inst.setup_experiment(self.start, Some(self.stop))?;
        inst.enter_initialization_mode()?;
        for (name, value) in &self.parameters {
            inst.set_by_name(name, value)?;
        }
        if !self.plain {
            apply(inst, self.start)?;
        }
        inst.exit_initialization_mode()?;
        reader.read(inst, rec, self.start)?;
        let point = |k| communication_point(self.start, self.stop, self.step, n, k);
        for k in 0..n {
            let t = point(k);
            let h = point(k + 1) - t;
            // An FMU that takes one step size only does not get the shortened last step.
            if !md.can_handle_variable_step && shortened(k, h, self.step) {
                rec.ended = Some(Ended::fixed_step(t, self.stop, h, &md.model_identifier));
                break;
            }
            apply(inst, t)?;
            if let Step::Discarded {
                terminated,
                last_successful_time,
                messages,
            } = inst.do_step_status(t, h)?
            {
                rec.ended = Some(Ended::discarded(
                    t,
                    terminated,
                    last_successful_time,
                    &messages,
                    inst.fmu().is_fmi3(),
                ));
                // After terminateSimulation the outputs at the end of the step are valid.
                if terminated && last_successful_time.is_some_and(|l| l > t) {
                    reader.read(inst, rec, point(k + 1))?;
                }
                break;
            }
            reader.read(inst, rec, point(k + 1))?;
        }
        inst.terminate()?;
        Ok(())
    }
}

/// Reads the recorded variables of every type, one get per type; Reals without allocating.
struct Reader {
    real: (Vec<u32>, Vec<usize>, Vec<f64>),
    other: Vec<(VarType, Vec<u32>, Vec<usize>)>,
    row: Vec<f64>,
}

impl Reader {
    fn new(outputs: &[(VarType, u32)]) -> Reader {
        let mut r = Reader {
            real: (vec![], vec![], vec![]),
            other: vec![],
            row: vec![0.0; outputs.len()],
        };
        for (k, &(ty, vr)) in outputs.iter().enumerate() {
            if ty == VarType::Real {
                r.real.0.push(vr);
                r.real.1.push(k);
                r.real.2.push(0.0);
            } else {
                match r.other.iter_mut().find(|g| g.0 == ty.api()) {
                    Some(g) => {
                        g.1.push(vr);
                        g.2.push(k);
                    }
                    None => r.other.push((ty.api(), vec![vr], vec![k])),
                }
            }
        }
        r
    }

    fn read(&mut self, inst: &mut Instance, rec: &mut Recording, t: f64) -> Result<(), Error> {
        let (vrs, slots, buf) = &mut self.real;
        if !vrs.is_empty() {
            inst.get_real(vrs, buf)?;
            for (&k, &y) in slots.iter().zip(buf.iter()) {
                self.row[k] = y;
            }
        }
        for (ty, vrs, slots) in &self.other {
            for (&k, v) in slots.iter().zip(inst.get_values(*ty, vrs)?) {
                self.row[k] = v.as_f64();
                if let Value::String(s) = v {
                    rec.text[k].push(s);
                }
            }
        }
        rec.push(t, &self.row);
        Ok(())
    }
}

/// Input values over time, one typed column per input (e.g. read from a CSV file whose
/// column types come from the model description).
#[derive(Debug, Clone, PartialEq)]
pub struct InputTable {
    pub names: Vec<String>,
    pub types: Vec<VarType>,
    pub time: Vec<f64>,
    /// `columns[k][row]`.
    pub columns: Vec<Vec<Value>>,
    /// Columns of the CSV that name no variable of the model, left out.
    pub ignored: Vec<String>,
}

impl InputTable {
    /// No inputs (a table of one row at `t`).
    pub fn empty(t: f64) -> InputTable {
        InputTable {
            names: vec![],
            types: vec![],
            time: vec![t],
            columns: vec![],
            ignored: vec![],
        }
    }

    /// Reads `time,<input>...` from CSV text, each column parsed as its variable's type in
    /// `md` (Booleans as true/false or 1/0). Times must be finite and not decrease; a column
    /// must name an input or a tunable parameter once. A column naming no variable of `md` is
    /// left out and listed in `ignored`, as fmpy ignores it (so one CSV can drive several
    /// FMUs).
    pub fn from_csv(text: &str, md: &ModelDescription) -> Result<InputTable, Error> {
        let mut reader = csv::ReaderBuilder::new()
            .trim(csv::Trim::Headers)
            .from_reader(text.as_bytes());
        let header: Vec<String> = reader
            .headers()
            .map_err(|e| Error::Csv(e.to_string()))?
            .iter()
            .map(String::from)
            .collect();
        if header.first().map(String::as_str) != Some("time") {
            return Err(Error::Csv("the first column must be time".into()));
        }
        let mut table = InputTable {
            names: vec![],
            types: vec![],
            time: vec![],
            columns: vec![],
            ignored: vec![],
        };
        // The CSV column of each kept one.
        let mut source = Vec::new();
        for (k, name) in header.iter().enumerate().skip(1) {
            let column = || format!("column {} ({})", k + 1, crate::archive::short_text(name));
            if header[..k].contains(name) {
                return Err(Error::Csv(format!("{}: given twice", column())));
            }
            let Ok(v) = md.variable(name) else {
                table.ignored.push(name.clone());
                continue;
            };
            let settable = v.causality == fmi2::Causality::Input
                || (v.causality == fmi2::Causality::Parameter
                    && v.variability == fmi2::Variability::Tunable);
            if !settable {
                return Err(Error::Csv(format!(
                    "{}: a {} {} cannot be set during the run{}",
                    column(),
                    v.variability,
                    v.causality,
                    if v.causality == fmi2::Causality::Parameter {
                        " (set it once, as a start value)"
                    } else {
                        ""
                    }
                )));
            }
            table.names.push(name.clone());
            table.types.push(v.ty);
            source.push(k);
        }
        table.columns = vec![Vec::new(); table.names.len()];
        for (line, record) in reader.records().enumerate() {
            let record = record.map_err(|e| Error::Csv(e.to_string()))?;
            let bad = |what: String| Error::Csv(format!("row {}: {what}", line + 2));
            let cell = record.get(0).unwrap_or("").trim();
            let t: f64 = cell.parse().map_err(|_| {
                bad(format!(
                    "time {:?} is not a number",
                    crate::archive::short_text(cell)
                ))
            })?;
            if !t.is_finite() {
                return Err(bad(format!("time {cell} is not finite")));
            }
            if table.time.last().is_some_and(|&last| t < last) {
                return Err(bad(format!("time {} goes back", crate::short(t))));
            }
            if record.len() != header.len() {
                return Err(bad(format!(
                    "{} cells, the header has {}",
                    record.len(),
                    header.len()
                )));
            }
            table.time.push(t);
            for (k, &c) in source.iter().enumerate() {
                let v = Value::parse(table.types[k], &record[c])
                    .map_err(|e| bad(format!("{}: {e}", table.names[k])))?;
                table.columns[k].push(v);
            }
        }
        if table.time.is_empty() {
            return Err(Error::Csv("no rows".into()));
        }
        Ok(table)
    }

    /// Column `k` at time `t`.
    pub fn value(&self, k: usize, t: f64) -> Value {
        let col = &self.columns[k];
        let tol = 1e-12 * t.abs().max(1.0);
        // The last row at or before t (the first if t is before it).
        let i = self.time.partition_point(|&x| x <= t + tol).max(1) - 1;
        match (&col[i], col.get(i + 1)) {
            (Value::Real(a), Some(Value::Real(b))) if self.time[i] <= t => {
                let (t0, t1) = (self.time[i], self.time[i + 1]);
                if t1 > t0 {
                    // The weights as fmpy computes them, so that both give the same bits.
                    let w0 = (t1 - t) / (t1 - t0);
                    Value::Real(w0 * a + (1.0 - w0) * b)
                } else {
                    Value::Real(*b)
                }
            }
            (v, _) => v.clone(),
        }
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
    /// The shortened last step at `time` not taken, because `who` (FMUs) take one step size only.
    pub fn fixed_step(time: f64, stop: f64, h: f64, who: &str) -> Ended {
        Ended {
            time,
            terminated: false,
            last_successful_time: Some(time),
            reason: format!(
                "the last step to the stop time {stop} would be {h} s, shorter than the others, \
                 and {who}: no canHandleVariableCommunicationStepSize"
            ),
        }
    }

    /// A step that ended the run; `fmi3` names FMI 3.0's step (which may also ask to end the
    /// run with fmi3OK and terminateSimulation).
    pub fn discarded(
        time: f64,
        terminated: bool,
        last_successful_time: Option<f64>,
        messages: &[String],
        fmi3: bool,
    ) -> Ended {
        Ended {
            time,
            terminated,
            last_successful_time,
            reason: format!(
                "{} from t = {time} {} ({}){}",
                if fmi3 { "fmi3DoStep" } else { "fmi2DoStep" },
                if fmi3 {
                    "set terminateSimulation or returned fmi3Discard"
                } else {
                    "returned fmi2Discard"
                },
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
    /// One column per name: the value, a Boolean as 0 / 1, an Enumeration as its Integer;
    /// NaN for a String, whose values are in `text`.
    pub columns: Vec<Vec<f64>>,
    /// Each column's variable type.
    pub types: Vec<VarType>,
    /// The values of String columns (empty for the others).
    pub text: Vec<Vec<String>>,
    /// Set when the run ended early (a step was discarded): why.
    pub ended: Option<Ended>,
}

impl Recording {
    /// A recording of Real columns.
    pub fn new(names: Vec<String>, capacity: usize) -> Recording {
        let types = vec![VarType::Real; names.len()];
        Recording::typed(names, types, capacity)
    }

    pub fn typed(names: Vec<String>, types: Vec<VarType>, capacity: usize) -> Recording {
        let columns = names.iter().map(|_| Vec::with_capacity(capacity)).collect();
        Recording {
            text: names.iter().map(|_| Vec::new()).collect(),
            names,
            time: Vec::with_capacity(capacity),
            columns,
            types,
            ended: None,
        }
    }

    /// Row `i` of column `name` as its type.
    pub fn value(&self, name: &str, i: usize) -> Option<Value> {
        let k = self.names.iter().position(|n| n == name)?;
        let x = *self.columns[k].get(i)?;
        Some(match self.types[k] {
            VarType::Real => Value::Real(x),
            VarType::Integer | VarType::Enumeration => Value::Integer(x as i32),
            VarType::Boolean => Value::Boolean(x != 0.0),
            VarType::String => Value::String(self.text[k].get(i)?.clone()),
        })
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
            row.extend(self.names.iter().map(|n| {
                self.value(n, i)
                    .expect("every column has every row")
                    .to_text()
            }));
            w.write_record(&row)
                .map_err(|e| Error::Csv(e.to_string()))?;
        }
        w.flush().map_err(|e| Error::Csv(e.to_string()))
    }
}
