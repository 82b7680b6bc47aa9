//! Several FMUs wired output-to-input and stepped together with a fixed communication step.
//!
//! **Stepping.** `Jacobi` (the default): at each communication point every connection copies
//! the source's output at t into the target's input, then every component steps from t to
//! t + h. `GaussSeidel`: components step in the order they were added, and each one's inputs are
//! copied just before it steps, so a component sees the outputs at t + h of those before it.
//! Jacobi matches a parallel master and is the default: for a chain whose sources have no
//! direct feedthrough it is exact up to the hold of the inputs, and with input derivatives
//! the plant follows the floor within the step. Gauss-Seidel converges at first order only
//! (measured on the semi-active seat, EM5: TFE_z 0.21 % off Jacobi at 1 ms, 0.07 % at 0.25 ms;
//! 6.6 % and 4.9 % while the controllers still had direct feedthrough).
//!
//! **Coupling** (how the master treats initialization, derivatives and the order of its
//! transfers; [`Coupling`]). `Propagating`, the default, is the most a master can do:
//! outputs propagated to inputs in initialization mode, input derivatives passed, and every
//! connection copied (through any chain of direct feedthrough) before each step. The two
//! `Plain` variants behave like other masters, so that tests here see what users of them see:
//! `Plain` (most production masters) sets nothing in initialization mode, passes no derivatives
//! and copies each connection once before each step; `PlainStepFirst` (fmpy's `simulate_ssp`)
//! sets every connected input to 0 for the first step, then each step steps every component
//! and afterwards copies all outputs into the inputs at once (all read, then all written).
//! The seat FMUs give the same answer under all three (measured in the README).
//!
//! **Input derivatives** (Jacobi only: under Gauss-Seidel a component may see its source's
//! outputs at t + h, and a derivative there does not describe its input over [t, t + h]).
//! In the propagating coupling, a connection whose source declares
//! `maxOutputDerivativeOrder >= 1` and whose target `canInterpolateInputs` also passes the
//! first output derivative (fmi2GetRealOutputDerivatives -> fmi2SetRealInputDerivatives), so
//! the target can follow its inputs within the step.

use crate::fmu::{Instance, Value};
use crate::sim::Recording;
use crate::Error;

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Stepping {
    Jacobi,
    GaussSeidel,
}

/// How the master couples its components; see the module documentation.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Coupling {
    /// Outputs propagated in initialization mode, derivatives passed, transfers before steps.
    #[default]
    Propagating,
    /// Nothing set in initialization mode, no derivatives, each input set once before a step.
    Plain,
    /// Inputs 0 for the first step; step every component, then copy all outputs at once.
    PlainStepFirst,
}

impl Coupling {
    pub const ALL: [Coupling; 3] = [
        Coupling::Propagating,
        Coupling::Plain,
        Coupling::PlainStepFirst,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Coupling::Propagating => "default",
            Coupling::Plain => "plain",
            Coupling::PlainStepFirst => "plain-step-first",
        }
    }
}

impl std::str::FromStr for Coupling {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Coupling::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or_else(|| format!("{s:?}: expected default, plain or plain-step-first"))
    }
}

struct Component {
    name: String,
    instance: Instance,
    parameters: Vec<(String, Value)>,
}

#[derive(Debug, Clone, Copy)]
struct Connection {
    from: (usize, u32),
    to: (usize, u32),
    with_derivative: bool,
}

/// A system of FMU instances and connections between them.
pub struct System {
    components: Vec<Component>,
    connections: Vec<Connection>,
    pub stepping: Stepping,
    pub coupling: Coupling,
    /// One value per connection, for transfers at once (kept to avoid a per-step allocation).
    buffer: Vec<f64>,
}

impl Default for System {
    fn default() -> Self {
        System::new()
    }
}

impl System {
    pub fn new() -> System {
        System {
            components: Vec::new(),
            connections: Vec::new(),
            stepping: Stepping::Jacobi,
            coupling: Coupling::Propagating,
            buffer: Vec::new(),
        }
    }

    /// Adds a component under a unique `name`.
    pub fn add(&mut self, name: &str, instance: Instance) -> Result<(), Error> {
        if self.components.iter().any(|c| c.name == name) {
            return Err(Error::System(format!("component {name} is added twice")));
        }
        self.components.push(Component {
            name: name.to_owned(),
            instance,
            parameters: Vec::new(),
        });
        Ok(())
    }

    fn component(&self, name: &str) -> Result<usize, Error> {
        self.components
            .iter()
            .position(|c| c.name == name)
            .ok_or_else(|| Error::System(format!("no component named {name}")))
    }

    /// Resolves `component.variable`.
    fn resolve(&self, path: &str) -> Result<(usize, u32), Error> {
        let (comp, var) = path
            .split_once('.')
            .ok_or_else(|| Error::System(format!("{path}: expected component.variable")))?;
        let i = self.component(comp)?;
        let v = self.components[i].instance.description().variable(var)?;
        Ok((i, v.value_reference))
    }

    /// Sets a parameter (or start value) of a component, applied in initialization mode.
    pub fn parameter(
        &mut self,
        component: &str,
        variable: &str,
        value: Value,
    ) -> Result<(), Error> {
        let i = self.component(component)?;
        self.components[i]
            .instance
            .description()
            .variable(variable)?;
        self.components[i]
            .parameters
            .push((variable.to_owned(), value));
        Ok(())
    }

    /// Connects `a.y` to `b.u` (Real variables: an output to an input).
    pub fn connect(&mut self, from: &str, to: &str) -> Result<(), Error> {
        let (f, t) = (self.resolve(from)?, self.resolve(to)?);
        let check = |(c, vr): (usize, u32), causality: &str, path: &str| -> Result<bool, Error> {
            let md = self.components[c].instance.description();
            let v = md
                .variables
                .iter()
                .find(|v| v.value_reference == vr)
                .expect("resolved");
            if v.causality != causality || v.ty != crate::VarType::Real {
                return Err(Error::System(format!("{path} is not a Real {causality}")));
            }
            Ok(true)
        };
        check(f, "output", from)?;
        check(t, "input", to)?;
        if self.connections.iter().any(|c| c.to == t) {
            return Err(Error::System(format!("{to} is connected twice")));
        }
        let with_derivative = self.components[f.0]
            .instance
            .description()
            .max_output_derivative_order
            >= 1
            && self.components[t.0]
                .instance
                .description()
                .can_interpolate_inputs;
        self.connections.push(Connection {
            from: f,
            to: t,
            with_derivative,
        });
        Ok(())
    }

    fn transfer(&mut self, c: Connection, derivatives: bool) -> Result<(), Error> {
        let mut y = [0.0];
        self.components[c.from.0]
            .instance
            .get_real(&[c.from.1], &mut y)?;
        self.components[c.to.0].instance.set_real(&[c.to.1], &y)?;
        if derivatives && c.with_derivative {
            let mut dy = [0.0];
            self.components[c.from.0]
                .instance
                .get_real_output_derivatives(&[c.from.1], &[1], &mut dy)?;
            self.components[c.to.0]
                .instance
                .set_real_input_derivatives(&[c.to.1], &[1], &dy)?;
        }
        Ok(())
    }

    /// Copies the connections into `target` (all if None); derivatives only in step mode and
    /// in the propagating coupling. With all targets and that coupling, as many passes as
    /// components, so that values settle through any chain of direct feedthrough.
    fn transfer_into(&mut self, target: Option<usize>, stepping: bool) -> Result<(), Error> {
        let propagating = self.coupling == Coupling::Propagating;
        let derivatives = stepping && propagating;
        let passes = if target.is_none() && propagating {
            self.components.len().max(1)
        } else {
            1
        };
        for _ in 0..passes {
            for i in 0..self.connections.len() {
                let c = self.connections[i];
                if target.is_none_or(|t| t == c.to.0) {
                    self.transfer(c, derivatives)?;
                }
            }
        }
        Ok(())
    }

    /// Reads every connection's source, then writes every target (a transfer "at once"); with
    /// `zero`, writes 0 instead, as fmpy does before the first step.
    fn transfer_at_once(&mut self, zero: bool) -> Result<(), Error> {
        let mut values = std::mem::take(&mut self.buffer);
        values.clear();
        values.resize(self.connections.len(), 0.0);
        if !zero {
            for (y, c) in values.iter_mut().zip(&self.connections) {
                let mut v = [0.0];
                self.components[c.from.0]
                    .instance
                    .get_real(&[c.from.1], &mut v)?;
                *y = v[0];
            }
        }
        for (y, c) in values.iter().zip(&self.connections) {
            self.components[c.to.0]
                .instance
                .set_real(&[c.to.1], &[*y])?;
        }
        self.buffer = values;
        Ok(())
    }

    /// Runs from `start` to `stop` with step `step` and records `component.variable` Reals at
    /// every communication point.
    pub fn run(
        &mut self,
        start: f64,
        stop: f64,
        step: f64,
        record: &[&str],
    ) -> Result<Recording, Error> {
        if !(step > 0.0 && stop >= start) {
            return Err(Error::System(format!(
                "bad experiment: start {start}, stop {stop}, step {step}"
            )));
        }
        if self.coupling == Coupling::PlainStepFirst && self.stepping != Stepping::Jacobi {
            return Err(Error::System(
                "the plain-step-first coupling steps every component together (Jacobi)".into(),
            ));
        }
        let probes: Vec<(usize, u32)> = record
            .iter()
            .map(|p| self.resolve(p))
            .collect::<Result<_, _>>()?;
        let n = ((stop - start) / step).round() as usize;
        let mut rec = Recording::new(record.iter().map(|s| s.to_string()).collect(), n + 1);
        for c in &mut self.components {
            c.instance.setup_experiment(start, Some(stop))?;
            c.instance.enter_initialization_mode()?;
            for (name, value) in &c.parameters {
                c.instance.set_by_name(name, value)?;
            }
        }
        if self.coupling == Coupling::Propagating {
            self.transfer_into(None, false)?;
        }
        for c in &mut self.components {
            c.instance.exit_initialization_mode()?;
        }
        if self.coupling == Coupling::PlainStepFirst {
            self.transfer_at_once(true)?;
        }
        let mut row = vec![0.0; probes.len()];
        self.sample(&probes, &mut row)?;
        rec.push(start, &row);
        for k in 0..n {
            let t = start + k as f64 * step;
            let h = start + (k + 1) as f64 * step - t;
            match self.stepping {
                Stepping::Jacobi if self.coupling == Coupling::PlainStepFirst => {
                    for c in &mut self.components {
                        c.instance.do_step(t, h)?;
                    }
                    self.transfer_at_once(false)?;
                }
                Stepping::Jacobi => {
                    self.transfer_into(None, true)?;
                    for c in &mut self.components {
                        c.instance.do_step(t, h)?;
                    }
                }
                Stepping::GaussSeidel => {
                    for i in 0..self.components.len() {
                        self.transfer_into(Some(i), false)?;
                        self.components[i].instance.do_step(t, h)?;
                    }
                }
            }
            self.sample(&probes, &mut row)?;
            rec.push(t + h, &row);
        }
        for c in &mut self.components {
            c.instance.terminate()?;
        }
        Ok(rec)
    }

    fn sample(&mut self, probes: &[(usize, u32)], row: &mut [f64]) -> Result<(), Error> {
        for (r, &(c, vr)) in row.iter_mut().zip(probes) {
            let mut y = [0.0];
            self.components[c].instance.get_real(&[vr], &mut y)?;
            *r = y[0];
        }
        Ok(())
    }
}
