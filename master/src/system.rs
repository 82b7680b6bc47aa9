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
//! `Extrapolating` is OMSimulator's input extrapolation (`--inputExtrapolation=true`, its
//! `oms-ma` master, `SystemWC.cpp`): nothing set in initialization mode; at each step the FMU
//! states are saved, every component takes a trial step on the inputs as they are, the first
//! derivative of every connected Real input is taken as (u(t + h) - u(t)) / h from that trial,
//! the states are restored and the step taken again with those derivatives (then the sources'
//! own output derivatives are passed as in the propagating coupling, as OMSimulator does for
//! the next trial). The seat FMUs give the same answer under all four (measured in the README).
//!
//! **Transfers** are grouped once per run (`Plan`): after each step one fmi2GetReal per FMU
//! reads its connected and its recorded outputs together, and before the next step one
//! fmi2SetReal per FMU writes all its connected inputs (derivatives likewise, one call each
//! way). Where the model descriptions show that no connected output depends directly on a
//! connected input (ModelStructure `dependencies`), one such transfer settles every input, and
//! the propagating coupling needs no passes; otherwise it copies connection by connection, as
//! many passes as components. Nothing is allocated per step.
//!
//! **Input derivatives** (Jacobi only: under Gauss-Seidel a component may see its source's
//! outputs at t + h, and a derivative there does not describe its input over [t, t + h]).
//! In the propagating coupling, a connection whose source declares
//! `maxOutputDerivativeOrder >= 1` and whose target `canInterpolateInputs` also passes the
//! first output derivative (fmi2GetRealOutputDerivatives -> fmi2SetRealInputDerivatives), so
//! the target can follow its inputs within the step.

use crate::description::{ScalarVariable, VarType};
use crate::fmu::{FmuState, Instance, Step, Value};
use crate::sim::{Ended, Recording};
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
    /// OMSimulator's input extrapolation: a trial step gives every input's derivative, then
    /// the states are restored and the step taken again with them.
    Extrapolating,
}

impl Coupling {
    pub const ALL: [Coupling; 4] = [
        Coupling::Propagating,
        Coupling::Plain,
        Coupling::PlainStepFirst,
        Coupling::Extrapolating,
    ];

    pub fn name(self) -> &'static str {
        match self {
            Coupling::Propagating => "default",
            Coupling::Plain => "plain",
            Coupling::PlainStepFirst => "plain-step-first",
            Coupling::Extrapolating => "extrapolating",
        }
    }
}

impl std::str::FromStr for Coupling {
    type Err = String;
    fn from_str(s: &str) -> Result<Self, String> {
        Coupling::ALL
            .into_iter()
            .find(|c| c.name() == s)
            .ok_or_else(|| {
                format!("{s:?}: expected default, plain, plain-step-first or extrapolating")
            })
    }
}

struct Component {
    name: String,
    instance: Instance,
    parameters: Vec<(String, Value)>,
}

/// A connection of Integer, Enumeration, Boolean or String variables (copied one by one:
/// they are rare, and never on a hot path of the seat systems).
#[derive(Debug, Clone, Copy)]
struct TypedConnection {
    from: (usize, u32),
    to: (usize, u32),
    ty: VarType,
}

#[derive(Debug, Clone, Copy)]
struct Connection {
    from: (usize, u32),
    to: (usize, u32),
    with_derivative: bool,
}

/// One FMU's share of a grouped transfer: its value references and, for each, the slot of
/// its value in the plan's buffer.
struct Batch {
    component: usize,
    vrs: Vec<u32>,
    slots: Vec<usize>,
    scratch: Vec<f64>,
}

impl Batch {
    /// Groups `(component, vr, slot)` by component, in the order components first appear.
    fn group(items: impl Iterator<Item = (usize, u32, usize)>) -> Vec<Batch> {
        let mut batches: Vec<Batch> = Vec::new();
        for (c, vr, slot) in items {
            let i = match batches.iter().position(|b| b.component == c) {
                Some(i) => i,
                None => {
                    batches.push(Batch {
                        component: c,
                        vrs: Vec::new(),
                        slots: Vec::new(),
                        scratch: Vec::new(),
                    });
                    batches.len() - 1
                }
            };
            batches[i].vrs.push(vr);
            batches[i].slots.push(slot);
            batches[i].scratch.push(0.0);
        }
        batches
    }
}

/// The transfers of a run, grouped once before it starts: one fmi2GetReal per FMU after each
/// step for its connected and its recorded outputs together, one fmi2SetReal per target FMU
/// for all its connections, the derivatives the same way. Nothing is allocated per step.
struct Plan {
    gets: Vec<Batch>,
    sets: Vec<Batch>,
    derivative_gets: Vec<Batch>,
    derivative_sets: Vec<Batch>,
    /// Connected and recorded outputs per FMU: slot k < connections is `values[k]`, the others
    /// the recorded row's `k - connections`.
    reads: Vec<Batch>,
    /// `values` hold the sources' outputs now (read with the recorded ones after the last
    /// step), so a grouped transfer need not get them again.
    fresh: bool,
    /// One value per connection, one derivative per connection (used where it has one).
    values: Vec<f64>,
    derivatives: Vec<f64>,
    /// Derivative orders (all 1), as long as the longest batch.
    orders: Vec<i32>,
    /// The extrapolating coupling: every connection into an FMU that takes derivatives, the
    /// inputs before the trial step and the derivatives from it, and each FMU's saved state.
    trial_sets: Vec<Batch>,
    before_trial: Vec<f64>,
    trial_derivatives: Vec<f64>,
    saved: Vec<Option<FmuState>>,
    /// No connected output depends directly on a connected input of its own FMU, so one
    /// grouped transfer settles every input (the propagating coupling needs no passes).
    settles_at_once: bool,
}

impl Plan {
    fn gather(
        components: &mut [Component],
        batches: &mut [Batch],
        into: &mut [f64],
        orders: Option<&[i32]>,
    ) -> Result<(), Error> {
        for b in batches {
            let inst = &mut components[b.component].instance;
            match orders {
                None => inst.get_real(&b.vrs, &mut b.scratch)?,
                Some(o) => {
                    inst.get_real_output_derivatives(&b.vrs, &o[..b.vrs.len()], &mut b.scratch)?
                }
            }
            for (&slot, &y) in b.slots.iter().zip(&b.scratch) {
                into[slot] = y;
            }
        }
        Ok(())
    }

    fn scatter(
        components: &mut [Component],
        batches: &mut [Batch],
        from: Option<&[f64]>,
        orders: Option<&[i32]>,
    ) -> Result<(), Error> {
        for b in batches {
            for (y, &slot) in b.scratch.iter_mut().zip(&b.slots) {
                *y = from.map_or(0.0, |v| v[slot]);
            }
            let inst = &mut components[b.component].instance;
            match orders {
                None => inst.set_real(&b.vrs, &b.scratch)?,
                Some(o) => {
                    inst.set_real_input_derivatives(&b.vrs, &o[..b.vrs.len()], &b.scratch)?
                }
            }
        }
        Ok(())
    }
}

/// A system of FMU instances and connections between them.
pub struct System {
    components: Vec<Component>,
    connections: Vec<Connection>,
    typed: Vec<TypedConnection>,
    pub stepping: Stepping,
    pub coupling: Coupling,
    /// Bounds on a run, checked before it starts.
    pub limits: crate::sim::RunLimits,
    /// The grouped transfers of the current run.
    plan: Option<Plan>,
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
            typed: Vec::new(),
            stepping: Stepping::Jacobi,
            coupling: Coupling::Propagating,
            limits: crate::sim::RunLimits::default(),
            plan: None,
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

    /// The component and the variable `component.variable` names.
    fn variable(&self, path: &str) -> Result<(usize, &ScalarVariable), Error> {
        let (comp, var) = path
            .split_once('.')
            .ok_or_else(|| Error::System(format!("{path}: expected component.variable")))?;
        let i = self.component(comp)?;
        Ok((i, self.components[i].instance.description().variable(var)?))
    }

    /// Resolves `component.variable` to the component and the value reference.
    fn resolve(&self, path: &str) -> Result<(usize, u32), Error> {
        self.variable(path).map(|(i, v)| (i, v.value_reference))
    }

    /// Every output of every component, as `component.variable`, in the order added.
    pub fn outputs(&self) -> Vec<String> {
        self.components
            .iter()
            .flat_map(|c| {
                c.instance
                    .description()
                    .outputs()
                    .map(|v| format!("{}.{}", c.name, v.name))
                    .collect::<Vec<_>>()
            })
            .collect()
    }

    /// The type of `component.variable`.
    pub fn variable_type(&self, path: &str) -> Result<VarType, Error> {
        self.variable(path).map(|(_, v)| v.ty)
    }

    /// The value `component.variable` starts a run with: the last one set with
    /// [`System::parameter`], else its start value; `None` without either.
    pub fn start_value(&self, path: &str) -> Result<Option<Value>, Error> {
        let (i, v) = self.variable(path)?;
        let set = self.components[i]
            .parameters
            .iter()
            .rev()
            .find(|(n, _)| n == &v.name)
            .map(|(_, x)| x.clone());
        Ok(match set {
            Some(x) => Some(x),
            None => match &v.start {
                Some(t) => Some(Value::parse(v.ty, t).map_err(Error::System)?),
                None => None,
            },
        })
    }

    /// The components' names, in the order added.
    pub fn component_names(&self) -> Vec<String> {
        self.components.iter().map(|c| c.name.clone()).collect()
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

    /// Removes the connection into input `to` (the input then keeps the value it is given, its
    /// start value by default): e.g. a one-way coupling of a system read from an SSP file.
    pub fn disconnect(&mut self, to: &str) -> Result<(), Error> {
        let t = self.resolve(to)?;
        let ty = self.variable_type(to)?.api();
        let before = self.connections.len() + self.typed.len();
        if ty == VarType::Real {
            self.connections.retain(|c| c.to != t);
        } else {
            self.typed.retain(|c| c.to != t || c.ty != ty);
        }
        if self.connections.len() + self.typed.len() == before {
            return Err(Error::System(format!("{to} is not connected")));
        }
        self.plan = None;
        Ok(())
    }

    /// Connects output `a.y` to input `b.u` of the same type (Integer and Enumeration go
    /// together: both are set with fmi2SetInteger).
    pub fn connect(&mut self, from: &str, to: &str) -> Result<(), Error> {
        let (f, t) = (self.resolve(from)?, self.resolve(to)?);
        let check = |causality: fmi2::Causality, path: &str| -> Result<VarType, Error> {
            let (_, v) = self.variable(path)?;
            if v.causality != causality {
                return Err(Error::System(format!(
                    "{path} is not an {causality}: it is a {:?} {}",
                    v.ty, v.causality
                )));
            }
            Ok(v.ty)
        };
        let (from_ty, to_ty) = (
            check(fmi2::Causality::Output, from)?,
            check(fmi2::Causality::Input, to)?,
        );
        if from_ty.api() != to_ty.api() {
            return Err(Error::System(format!(
                "{from} ({from_ty:?}) and {to} ({to_ty:?}) have different types"
            )));
        }
        // Value references are unique per type only.
        let taken = if to_ty == VarType::Real {
            self.connections.iter().any(|c| c.to == t)
        } else {
            self.typed.iter().any(|c| c.to == t && c.ty == to_ty.api())
        };
        if taken {
            return Err(Error::System(format!("{to} is connected twice")));
        }
        if from_ty != VarType::Real {
            self.typed.push(TypedConnection {
                from: f,
                to: t,
                ty: from_ty.api(),
            });
            return Ok(());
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

    /// Groups the connections and `probes` for a run.
    fn make_plan(&self, probes: &[(usize, u32, usize)]) -> Plan {
        let n = self.connections.len();
        let conns = || self.connections.iter().enumerate();
        let gets = Batch::group(conns().map(|(k, c)| (c.from.0, c.from.1, k)));
        let sets = Batch::group(conns().map(|(k, c)| (c.to.0, c.to.1, k)));
        let with_d = || conns().filter(|(_, c)| c.with_derivative);
        let derivative_gets = Batch::group(with_d().map(|(k, c)| (c.from.0, c.from.1, k)));
        let derivative_sets = Batch::group(with_d().map(|(k, c)| (c.to.0, c.to.1, k)));
        let reads = Batch::group(
            conns()
                .map(|(k, c)| (c.from.0, c.from.1, k))
                .chain(probes.iter().map(|&(c, vr, k)| (c, vr, n + k))),
        );
        let settles_at_once = self.connections.iter().all(|out| {
            let md = self.components[out.from.0].instance.description();
            self.connections
                .iter()
                .filter(|inp| inp.to.0 == out.from.0)
                .all(|inp| !md.depends_directly(out.from.1, inp.to.1))
        });
        let takes_derivatives = |c: &Connection| {
            self.components[c.to.0]
                .instance
                .description()
                .can_interpolate_inputs
        };
        let trial_sets = Batch::group(
            conns()
                .filter(|(_, c)| takes_derivatives(c))
                .map(|(k, c)| (c.to.0, c.to.1, k)),
        );
        let longest = gets
            .iter()
            .chain(&sets)
            .map(|b| b.vrs.len())
            .max()
            .unwrap_or(0);
        Plan {
            gets,
            sets,
            derivative_gets,
            derivative_sets,
            reads,
            fresh: false,
            values: vec![0.0; n],
            derivatives: vec![0.0; n],
            orders: vec![1; longest],
            trial_sets,
            before_trial: vec![0.0; n],
            trial_derivatives: vec![0.0; n],
            saved: Vec::new(),
            settles_at_once,
        }
    }

    /// Copies the connections into `target` (all if None); derivatives only in step mode and
    /// in the propagating coupling. All targets go by the plan: one grouped transfer, or, in
    /// the propagating coupling with direct feedthrough between connections, as many passes
    /// as components, so that values settle through any chain of it.
    fn transfer_into(&mut self, target: Option<usize>, stepping: bool) -> Result<(), Error> {
        let propagating = self.coupling == Coupling::Propagating;
        // OMSimulator passes the sources' output derivatives too (for its trial step).
        let derivatives = stepping && (propagating || self.coupling == Coupling::Extrapolating);
        let mut plan = self.plan.take().expect("a plan for the run");
        let grouped = target.is_none() && (plan.settles_at_once || !propagating);
        let result = if grouped {
            self.transfer_grouped(&mut plan, false, derivatives)
        } else {
            let passes = if target.is_none() {
                self.components.len().max(1)
            } else {
                1
            };
            (|| {
                for _ in 0..passes {
                    for i in 0..self.connections.len() {
                        let c = self.connections[i];
                        if target.is_none_or(|t| t == c.to.0) {
                            self.transfer(c, derivatives)?;
                        }
                    }
                }
                Ok(())
            })()
        };
        self.plan = Some(plan);
        result?;
        self.transfer_typed(target, false)
    }

    /// Reads every connection's source, then writes every target, grouped per FMU; with
    /// `zero`, writes 0 instead (as fmpy does before the first step).
    fn transfer_grouped(
        &mut self,
        plan: &mut Plan,
        zero: bool,
        derivatives: bool,
    ) -> Result<(), Error> {
        let comps = &mut self.components;
        if !zero && !plan.fresh {
            Plan::gather(comps, &mut plan.gets, &mut plan.values, None)?;
        }
        Plan::scatter(
            comps,
            &mut plan.sets,
            (!zero).then_some(&plan.values[..]),
            None,
        )?;
        if derivatives && !zero {
            let orders = &plan.orders[..];
            Plan::gather(
                comps,
                &mut plan.derivative_gets,
                &mut plan.derivatives,
                Some(orders),
            )?;
            Plan::scatter(
                comps,
                &mut plan.derivative_sets,
                Some(&plan.derivatives[..]),
                Some(orders),
            )?;
        }
        Ok(())
    }

    /// All connections at once (plain-step-first); `zero` writes 0.
    fn transfer_at_once(&mut self, zero: bool) -> Result<(), Error> {
        let mut plan = self.plan.take().expect("a plan for the run");
        let result = self.transfer_grouped(&mut plan, zero, false);
        self.plan = Some(plan);
        result?;
        self.transfer_typed(None, zero)
    }

    /// Runs from `start` to `stop` with step `step` and records `component.variable` (any type) at
    /// every communication point.
    pub fn run(
        &mut self,
        start: f64,
        stop: f64,
        step: f64,
        record: &[&str],
    ) -> Result<Recording, Error> {
        let (rec, result) = self.run_keep(start, stop, step, record);
        result.map(|()| rec.expect("a recording when the run succeeds"))
    }

    /// [`System::run`], keeping the rows recorded before an error (`None` if it failed before
    /// the first), so that a failed run can still be looked at.
    pub fn run_keep(
        &mut self,
        start: f64,
        stop: f64,
        step: f64,
        record: &[&str],
    ) -> (Option<Recording>, Result<(), Error>) {
        let mut rec = None;
        let result = self.run_inner(start, stop, step, record, &mut rec);
        (rec, result)
    }

    fn run_inner(
        &mut self,
        start: f64,
        stop: f64,
        step: f64,
        record: &[&str],
        out: &mut Option<Recording>,
    ) -> Result<(), Error> {
        let n = crate::sim::plan(start, stop, step, record.len(), &self.limits)?;
        if matches!(
            self.coupling,
            Coupling::PlainStepFirst | Coupling::Extrapolating
        ) && self.stepping != Stepping::Jacobi
        {
            return Err(Error::System(format!(
                "the {} coupling steps every component together (Jacobi)",
                self.coupling.name()
            )));
        }
        let mut probes = Vec::new();
        let mut typed_probes = Vec::new();
        let mut types = Vec::new();
        for (k, p) in record.iter().enumerate() {
            let (c, v) = self.variable(p)?;
            let (vr, ty) = (v.value_reference, v.ty);
            types.push(ty);
            if ty == VarType::Real {
                probes.push((c, vr, k));
            } else {
                typed_probes.push((c, ty.api(), vr, k));
            }
        }
        let point = |k| crate::sim::communication_point(start, stop, step, n, k);
        let names = record.iter().map(|s| s.to_string()).collect();
        let rec = out.insert(Recording::typed(names, types, n + 1));
        self.plan = Some(self.make_plan(&probes));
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
        let mut row = vec![0.0; record.len()];
        self.sample(&mut row)?;
        self.read_typed(&typed_probes, &mut row, rec)?;
        rec.push(start, &row);
        let fixed_step: Vec<&str> = self
            .components
            .iter()
            .filter(|c| !c.instance.description().can_handle_variable_step)
            .map(|c| c.name.as_str())
            .collect();
        let fixed_step = (!fixed_step.is_empty()).then(|| fixed_step.join(", "));
        for k in 0..n {
            let t = point(k);
            let h = point(k + 1) - t;
            if let Some(names) = fixed_step
                .as_ref()
                .filter(|_| crate::sim::shortened(k, h, step))
            {
                rec.ended = Some(Ended::fixed_step(t, stop, h, names));
                break;
            }
            let ended = match self.stepping {
                Stepping::Jacobi if self.coupling == Coupling::PlainStepFirst => {
                    let ended = self.step_all(t, h)?;
                    if ended.is_none() {
                        // Read (outputs and recorded values at once), then write every input.
                        self.sample(&mut row)?;
                        self.transfer_at_once(false)?;
                    }
                    ended
                }
                Stepping::Jacobi if self.coupling == Coupling::Extrapolating => {
                    self.transfer_into(None, true)?;
                    self.extrapolated_step(t, h, &mut row)?
                }
                Stepping::Jacobi => {
                    self.transfer_into(None, true)?;
                    let ended = self.step_all(t, h)?;
                    if ended.is_none() {
                        self.sample(&mut row)?;
                    }
                    ended
                }
                Stepping::GaussSeidel => {
                    if let Some(plan) = self.plan.as_mut() {
                        plan.fresh = false;
                    }
                    let mut ended = None;
                    for i in 0..self.components.len() {
                        self.transfer_into(Some(i), false)?;
                        ended = self.step_one(i, t, h)?;
                        if ended.is_some() {
                            break;
                        }
                    }
                    if ended.is_none() {
                        self.sample(&mut row)?;
                    }
                    ended
                }
            };
            if let Some(e) = ended {
                // The components are no longer at one time: the rows end at t.
                rec.ended = Some(e);
                break;
            }
            self.read_typed(&typed_probes, &mut row, rec)?;
            rec.push(t + h, &row);
        }
        if let Some(plan) = self.plan.as_mut() {
            for (c, saved) in self.components.iter_mut().zip(plan.saved.drain(..)) {
                if let Some(s) = saved {
                    c.instance.free_state(s)?;
                }
            }
        }
        for c in &mut self.components {
            c.instance.terminate()?;
        }
        Ok(())
    }

    /// OMSimulator's extrapolating step from `t` (the inputs at `t` set): save every FMU's
    /// state, a trial step, each input's derivative (u(t + h) - u(t)) / h, the states
    /// restored (with them the inputs at `t`), the derivatives set, the step again.
    fn extrapolated_step(
        &mut self,
        t: f64,
        h: f64,
        row: &mut [f64],
    ) -> Result<Option<Ended>, Error> {
        let mut plan = self.plan.take().expect("a plan for the run");
        let result = (|| {
            plan.saved.resize_with(self.components.len(), || None);
            for (c, saved) in self.components.iter_mut().zip(&mut plan.saved) {
                match saved {
                    Some(s) => c.instance.update_state(s)?,
                    None => *saved = Some(c.instance.get_state()?),
                }
            }
            plan.before_trial.copy_from_slice(&plan.values);
            Ok::<_, Error>(())
        })();
        self.plan = Some(plan);
        result?;
        if let Some(e) = self.step_all(t, h)? {
            return Ok(Some(e));
        }
        self.sample(row)?;
        let mut plan = self.plan.take().expect("a plan for the run");
        let result = (|| {
            for ((d, &after), &before) in plan
                .trial_derivatives
                .iter_mut()
                .zip(&plan.values)
                .zip(&plan.before_trial)
            {
                *d = (after - before) / h;
            }
            for (c, saved) in self.components.iter_mut().zip(&plan.saved) {
                c.instance.set_state(saved.as_ref().expect("saved"))?;
            }
            let orders = &plan.orders[..];
            Plan::scatter(
                &mut self.components,
                &mut plan.trial_sets,
                Some(&plan.trial_derivatives[..]),
                Some(orders),
            )
        })();
        self.plan = Some(plan);
        result?;
        let ended = self.step_all(t, h)?;
        if ended.is_none() {
            self.sample(row)?;
        }
        Ok(ended)
    }

    /// Steps every component; the first discard (if any) ends the run.
    fn step_all(&mut self, t: f64, h: f64) -> Result<Option<Ended>, Error> {
        if let Some(plan) = self.plan.as_mut() {
            plan.fresh = false;
        }
        let mut ended = None;
        for i in 0..self.components.len() {
            let e = self.step_one(i, t, h)?;
            ended = ended.or(e);
        }
        Ok(ended)
    }

    fn step_one(&mut self, i: usize, t: f64, h: f64) -> Result<Option<Ended>, Error> {
        let c = &mut self.components[i];
        Ok(match c.instance.do_step_status(t, h)? {
            Step::Done => None,
            Step::Discarded {
                terminated,
                last_successful_time,
                messages,
            } => {
                let fmi3 = c.instance.fmu().is_fmi3();
                let mut e = Ended::discarded(t, terminated, last_successful_time, &messages, fmi3);
                e.reason = format!("{}: {}", c.name, e.reason);
                Some(e)
            }
        })
    }

    /// The recorded variables of types other than Real, into `row` (and Strings into `rec`).
    fn read_typed(
        &mut self,
        probes: &[(usize, VarType, u32, usize)],
        row: &mut [f64],
        rec: &mut Recording,
    ) -> Result<(), Error> {
        for &(c, ty, vr, k) in probes {
            let v = self.components[c].instance.get_values(ty, &[vr])?.remove(0);
            row[k] = v.as_f64();
            if let Value::String(s) = v {
                rec.text[k].push(s);
            }
        }
        Ok(())
    }

    /// Copies the typed connections into `target` (all if None); with `zero`, writes each
    /// type's zero (0, false, "") instead, as fmpy does before the first step.
    fn transfer_typed(&mut self, target: Option<usize>, zero: bool) -> Result<(), Error> {
        for i in 0..self.typed.len() {
            let c = self.typed[i];
            if target.is_some_and(|t| t != c.to.0) {
                continue;
            }
            let v = if zero {
                match c.ty {
                    VarType::Boolean => Value::Boolean(false),
                    VarType::String => Value::String(String::new()),
                    _ => Value::Integer(0),
                }
            } else {
                self.components[c.from.0]
                    .instance
                    .get_values(c.ty, &[c.from.1])?
                    .remove(0)
            };
            self.components[c.to.0]
                .instance
                .set_values(c.ty, &[c.to.1], &[v])?;
        }
        Ok(())
    }

    /// The recorded variables and the connected outputs, one get per FMU.
    fn sample(&mut self, row: &mut [f64]) -> Result<(), Error> {
        let plan = self.plan.as_mut().expect("a plan for the run");
        let n = plan.values.len();
        for b in &mut plan.reads {
            self.components[b.component]
                .instance
                .get_real(&b.vrs, &mut b.scratch)?;
            for (&slot, &y) in b.slots.iter().zip(&b.scratch) {
                if slot < n {
                    plan.values[slot] = y;
                } else {
                    row[slot - n] = y;
                }
            }
        }
        plan.fresh = true;
        Ok(())
    }
}
