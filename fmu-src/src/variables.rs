//! The variable table: the one declaration from which value references, get/set dispatch,
//! start values, `modelDescription.xml` and the documentation are all derived.

use serde::{Deserialize, Serialize};

/// A value reference. Value references are unique across all types of one model.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, Serialize, Deserialize)]
pub struct Vr(pub u32);

impl Vr {
    pub const fn index(self) -> usize {
        self.0 as usize
    }
}

#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
}

impl VarType {
    pub const fn xml_name(self) -> &'static str {
        match self {
            VarType::Real => "Real",
            VarType::Integer => "Integer",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }

    /// The FMI 3.0 name of the type (its element in modelDescription.xml, its get/set suffix).
    pub const fn fmi3_name(self) -> &'static str {
        match self {
            VarType::Real => "Float64",
            VarType::Integer => "Int32",
            VarType::Boolean => "Boolean",
            VarType::String => "String",
        }
    }
}

pub use fmi2::{Causality, Initial, Variability};

/// A start value (`None` for calculated variables, which have none).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Start {
    None,
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(&'static str),
}

/// One scalar variable. Built with the `const fn` builders, usually inside [`crate::variables!`],
/// which fills in the name and the value reference.
#[derive(Debug, Clone, Copy)]
pub struct Variable {
    pub name: &'static str,
    pub vr: Vr,
    pub ty: VarType,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub start: Start,
    pub min: Option<f64>,
    pub max: Option<f64>,
    pub unit: Option<&'static str>,
    pub description: &'static str,
    /// Outputs: the inputs they depend on directly (`&[]`: no direct feedthrough).
    pub dependencies: Option<&'static [Vr]>,
    /// Initial unknowns: the knowns (inputs, exact parameters) their initial value depends on.
    pub initial_dependencies: Option<&'static [Vr]>,
}

impl Variable {
    const fn base(ty: VarType, start: Start, description: &'static str) -> Self {
        Variable {
            name: "",
            vr: Vr(u32::MAX),
            ty,
            causality: Causality::Local,
            variability: Variability::Continuous,
            initial: None,
            start,
            min: None,
            max: None,
            unit: None,
            description,
            dependencies: None,
            initial_dependencies: None,
        }
    }

    /// A tunable-free (fixed) Real parameter with an exact start value.
    pub const fn real_parameter(start: f64, description: &'static str) -> Self {
        Self::base(VarType::Real, Start::Real(start), description).parameter()
    }
    pub const fn integer_parameter(start: i32, description: &'static str) -> Self {
        Self::base(VarType::Integer, Start::Integer(start), description).parameter()
    }
    pub const fn boolean_parameter(start: bool, description: &'static str) -> Self {
        Self::base(VarType::Boolean, Start::Boolean(start), description).parameter()
    }
    pub const fn string_parameter(start: &'static str, description: &'static str) -> Self {
        Self::base(VarType::String, Start::String(start), description).parameter()
    }
    /// A continuous Real input with a start value.
    pub const fn real_input(start: f64, description: &'static str) -> Self {
        let mut v = Self::base(VarType::Real, Start::Real(start), description);
        v.causality = Causality::Input;
        v
    }
    /// A continuous Real output computed by the model (initial = calculated).
    pub const fn real_output(description: &'static str) -> Self {
        let mut v = Self::base(VarType::Real, Start::None, description);
        v.causality = Causality::Output;
        v.initial = Some(Initial::Calculated);
        v
    }
    /// A Real parameter computed from other parameters during initialization.
    pub const fn real_calculated_parameter(description: &'static str) -> Self {
        let mut v = Self::base(VarType::Real, Start::None, description);
        v.causality = Causality::CalculatedParameter;
        v.variability = Variability::Fixed;
        v.initial = Some(Initial::Calculated);
        v
    }

    const fn parameter(mut self) -> Self {
        self.causality = Causality::Parameter;
        self.variability = Variability::Fixed;
        self.initial = Some(Initial::Exact);
        self
    }

    pub const fn tunable(mut self) -> Self {
        self.variability = Variability::Tunable;
        self
    }
    pub const fn discrete(mut self) -> Self {
        self.variability = Variability::Discrete;
        self
    }
    pub const fn unit(mut self, unit: &'static str) -> Self {
        self.unit = Some(unit);
        self
    }
    pub const fn min(mut self, min: f64) -> Self {
        self.min = Some(min);
        self
    }
    pub const fn max(mut self, max: f64) -> Self {
        self.max = Some(max);
        self
    }
    pub const fn range(self, min: f64, max: f64) -> Self {
        self.min(min).max(max)
    }
    /// Direct feedthrough of an output: the inputs it depends on (`&[]` for none).
    pub const fn depends_on(mut self, deps: &'static [Vr]) -> Self {
        self.dependencies = Some(deps);
        self
    }
    /// The knowns the initial value depends on.
    pub const fn initially_depends_on(mut self, deps: &'static [Vr]) -> Self {
        self.initial_dependencies = Some(deps);
        self
    }
    /// Used by [`crate::variables!`].
    pub const fn declared(mut self, name: &'static str, vr: Vr) -> Self {
        self.name = name;
        self.vr = vr;
        self
    }

    pub fn is_initial_unknown(&self) -> bool {
        matches!(
            (self.causality, self.initial),
            (
                Causality::Output,
                Some(Initial::Approx | Initial::Calculated)
            ) | (
                Causality::CalculatedParameter,
                Some(Initial::Approx | Initial::Calculated)
            )
        )
    }

    /// Can this variable be set before `fmi2ExitInitializationMode`?
    pub fn settable_before_init(&self) -> bool {
        self.variability != Variability::Constant
            && (self.causality == Causality::Input
                || matches!(self.initial, Some(Initial::Exact | Initial::Approx)))
    }

    /// Can this variable be set after initialization (in step mode)?
    pub fn settable_in_step(&self) -> bool {
        self.causality == Causality::Input
            || (self.causality == Causality::Parameter && self.variability == Variability::Tunable)
    }
}

/// A declared table is well formed: value references 0..n in order, unique names, start values
/// of the declared type, and the rules of the FMI 2.0 causality/variability/initial table.
pub fn check_table(table: &[Variable]) -> Result<(), String> {
    let mut names = std::collections::HashSet::new();
    for (i, v) in table.iter().enumerate() {
        if v.vr.index() != i {
            return Err(format!("{}: value reference {} is not {i}", v.name, v.vr.0));
        }
        if !names.insert(v.name) {
            return Err(format!("{}: declared twice", v.name));
        }
        let start_ok = matches!(
            (v.ty, v.start),
            (_, Start::None)
                | (VarType::Real, Start::Real(_))
                | (VarType::Integer, Start::Integer(_))
                | (VarType::Boolean, Start::Boolean(_))
                | (VarType::String, Start::String(_))
        );
        if !start_ok {
            return Err(format!("{}: start value is not of type {:?}", v.name, v.ty));
        }
        let needs_start = v.causality == Causality::Input
            || matches!(v.initial, Some(Initial::Exact | Initial::Approx));
        if needs_start == matches!(v.start, Start::None) {
            return Err(format!(
                "{}: start value given where none belongs, or missing",
                v.name
            ));
        }
        if v.causality == Causality::Output && v.dependencies.is_none() {
            return Err(format!(
                "{}: an output must declare its dependencies",
                v.name
            ));
        }
        for d in v.dependencies.unwrap_or(&[]) {
            match table.get(d.index()) {
                Some(dep) if dep.causality == Causality::Input => {}
                _ => return Err(format!("{}: dependency {} is not an input", v.name, d.0)),
            }
        }
        for d in v.initial_dependencies.unwrap_or(&[]) {
            let known = table.get(d.index()).is_some_and(|dep| {
                dep.causality == Causality::Input
                    || (dep.causality == Causality::Parameter
                        && dep.initial == Some(Initial::Exact))
            });
            if !known {
                return Err(format!(
                    "{}: initial dependency {} is not an input or exact parameter",
                    v.name, d.0
                ));
            }
        }
        if v.is_initial_unknown() && v.initial_dependencies.is_none() {
            return Err(format!(
                "{}: an initial unknown must declare its initial dependencies",
                v.name
            ));
        }
        if let Some(u) = v.unit {
            if crate::units::unit_exponents(u).is_none() {
                return Err(format!(
                    "{}: unit {u} is not in fmu_src::units::UNITS",
                    v.name
                ));
            }
        }
        if v.ty == VarType::Real {
            if let Start::Real(s) = v.start {
                let below = v.min.is_some_and(|m| s < m);
                let above = v.max.is_some_and(|m| s > m);
                if !s.is_finite() || below || above {
                    return Err(format!("{}: start {s} outside [min, max]", v.name));
                }
            }
        }
    }
    Ok(())
}

/// Declares a model's variables once, inside a module: defines a `Vr` constant per name
/// (numbered in order of declaration) and `pub static VARIABLES`.
///
/// ```
/// mod vars {
///     use fmu_src::Variable;
///     fmu_src::variables! {
///         q_s = Variable::real_input(0.0, "Floor displacement").unit("m");
///         q_1 = Variable::real_output("Seat displacement").unit("m")
///             .depends_on(&[]).initially_depends_on(&[q_s]);
///     }
/// }
/// assert_eq!(vars::q_1.0, 1);
/// assert_eq!(vars::VARIABLES[1].name, "q_1");
/// fmu_src::check_table(vars::VARIABLES).unwrap();
/// ```
#[macro_export]
macro_rules! variables {
    ($( $name:ident = $def:expr; )*) => {
        #[allow(non_camel_case_types, dead_code, clippy::upper_case_acronyms)]
        #[repr(u32)]
        enum VrIndex { $($name),* }
        $(
            #[allow(non_upper_case_globals, dead_code)]
            pub const $name: $crate::Vr = $crate::Vr(VrIndex::$name as u32);
        )*
        pub static VARIABLES: &[$crate::Variable] =
            &[ $( ($def).declared(stringify!($name), $name) ),* ];
    };
}

/// How many value references `parts` hold together (for [`crate::deps!`]).
pub const fn joined_len(parts: &[&[Vr]]) -> usize {
    let mut n = 0;
    let mut i = 0;
    while i < parts.len() {
        n += parts[i].len();
        i += 1;
    }
    n
}

/// `parts` one after the other (for [`crate::deps!`]); panics, so fails to compile in a
/// constant, where a value reference comes twice: each is named in one part only.
pub const fn join<const N: usize>(parts: &[&[Vr]]) -> [Vr; N] {
    let mut out = [Vr(u32::MAX); N];
    let mut n = 0;
    let mut i = 0;
    while i < parts.len() {
        let mut j = 0;
        while j < parts[i].len() {
            let vr = parts[i][j];
            let mut k = 0;
            while k < n {
                assert!(out[k].0 != vr.0, "a value reference is in two parts");
                k += 1;
            }
            out[n] = vr;
            n += 1;
            j += 1;
        }
        i += 1;
    }
    assert!(n == N, "N is not the joined length");
    out
}

/// A dependency list made of parts, as a `&'static [Vr]` constant: other lists and value
/// references, each named once (one in two parts does not compile). The order is free, as
/// the XML sorts dependencies by index.
///
/// ```
/// mod vars {
///     use fmu_src::{Variable, Vr};
///     const MASS: &[Vr] = &[m, g];
///     const FORCE: &[Vr] = fmu_src::deps![MASS, &[r_0]];
///     fmu_src::variables! {
///         m = Variable::real_parameter(1.0, "mass").unit("kg");
///         g = Variable::real_parameter(9.81, "gravity").unit("m/s2");
///         r_0 = Variable::real_parameter(0.0, "initial deflection").unit("m");
///         w = Variable::real_calculated_parameter("weight").unit("N").initially_depends_on(MASS);
///         f = Variable::real_calculated_parameter("force").unit("N").initially_depends_on(FORCE);
///     }
///     pub const JOINED: &[Vr] = FORCE;
/// }
/// assert_eq!(vars::JOINED, &[vars::m, vars::g, vars::r_0]);
/// ```
///
/// ```compile_fail
/// use fmu_src::Vr;
/// const A: &[Vr] = &[Vr(0), Vr(1)];
/// const B: &[Vr] = fmu_src::deps![A, &[Vr(1)]];
/// let _ = B;
/// ```
#[macro_export]
macro_rules! deps {
    ($($part:expr),+ $(,)?) => {{
        const PARTS: &[&[$crate::Vr]] = &[$($part),+];
        const JOINED: [$crate::Vr; $crate::variables::joined_len(PARTS)] =
            $crate::variables::join(PARTS);
        &JOINED
    }};
}

/// One value of the store.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

/// The current values of all variables, indexed by value reference, plus the input derivatives
/// a master has set for the next step.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Store {
    values: Vec<Value>,
    /// `[first, second]` time derivative of each Real input, zero where none was set.
    input_derivatives: Vec<[f64; 2]>,
    /// Whether the master set any derivative of the input for the coming step.
    derivatives_set: Vec<bool>,
}

impl Store {
    pub fn from_table(table: &[Variable]) -> Self {
        let values = table
            .iter()
            .map(|v| match (v.ty, v.start) {
                (_, Start::Real(x)) => Value::Real(x),
                (_, Start::Integer(x)) => Value::Integer(x),
                (_, Start::Boolean(x)) => Value::Boolean(x),
                (_, Start::String(x)) => Value::String(x.to_owned()),
                (VarType::Real, Start::None) => Value::Real(0.0),
                (VarType::Integer, Start::None) => Value::Integer(0),
                (VarType::Boolean, Start::None) => Value::Boolean(false),
                (VarType::String, Start::None) => Value::String(String::new()),
            })
            .collect();
        Store {
            values,
            input_derivatives: vec![[0.0; 2]; table.len()],
            derivatives_set: vec![false; table.len()],
        }
    }

    /// A store read from outside (a deserialized FMU state) fits `table`: one value of the
    /// declared type per variable, finite Reals, parameters and inputs within their range.
    pub fn validate(&self, table: &[Variable]) -> Result<(), String> {
        if self.values.len() != table.len()
            || self.input_derivatives.len() != table.len()
            || self.derivatives_set.len() != table.len()
        {
            return Err(format!(
                "{} values for {} variables",
                self.values.len(),
                table.len()
            ));
        }
        for (v, value) in table.iter().zip(&self.values) {
            let x = match (v.ty, value) {
                (VarType::Real, Value::Real(x)) => *x,
                (VarType::Integer, Value::Integer(i)) => *i as f64,
                (VarType::Boolean, Value::Boolean(_)) | (VarType::String, Value::String(_)) => {
                    continue
                }
                _ => return Err(format!("{} holds a {value:?}", v.name)),
            };
            let ranged = matches!(v.causality, Causality::Parameter | Causality::Input);
            if !x.is_finite()
                || (ranged && (v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m)))
            {
                return Err(format!("{} = {x} is not a valid value", v.name));
            }
        }
        if self
            .input_derivatives
            .iter()
            .flatten()
            .any(|d| !d.is_finite())
        {
            return Err("a non-finite input derivative".into());
        }
        Ok(())
    }

    #[inline]
    pub fn value(&self, vr: Vr) -> &Value {
        &self.values[vr.index()]
    }

    #[inline]
    pub fn set_value(&mut self, vr: Vr, value: Value) {
        self.values[vr.index()] = value;
    }

    #[inline]
    pub fn real(&self, vr: Vr) -> f64 {
        match self.values[vr.index()] {
            Value::Real(x) => x,
            ref other => panic!("value reference {} is not Real: {other:?}", vr.0),
        }
    }

    #[inline]
    pub fn set_real(&mut self, vr: Vr, x: f64) {
        self.values[vr.index()] = Value::Real(x);
    }

    /// The Real named `name` in `table` (for reading parameter sets by their FMU names at
    /// initialization; a name the table lacks is a programming error).
    pub fn real_by_name(&self, table: &[Variable], name: &str) -> f64 {
        let v = table
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("no variable named {name}"));
        self.real(v.vr)
    }

    #[inline]
    pub fn integer(&self, vr: Vr) -> i32 {
        match self.values[vr.index()] {
            Value::Integer(x) => x,
            ref other => panic!("value reference {} is not Integer: {other:?}", vr.0),
        }
    }

    pub fn boolean(&self, vr: Vr) -> bool {
        match self.values[vr.index()] {
            Value::Boolean(x) => x,
            ref other => panic!("value reference {} is not Boolean: {other:?}", vr.0),
        }
    }

    pub fn string(&self, vr: Vr) -> &str {
        match &self.values[vr.index()] {
            Value::String(x) => x,
            other => panic!("value reference {} is not String: {other:?}", vr.0),
        }
    }

    #[inline]
    pub fn input_derivatives(&self, vr: Vr) -> [f64; 2] {
        self.input_derivatives[vr.index()]
    }

    #[inline]
    pub fn set_input_derivative(&mut self, vr: Vr, order: usize, x: f64) {
        self.input_derivatives[vr.index()][order - 1] = x;
        self.derivatives_set[vr.index()] = true;
    }

    #[inline]
    pub fn clear_input_derivatives(&mut self, vr: Vr) {
        self.input_derivatives[vr.index()] = [0.0; 2];
        self.derivatives_set[vr.index()] = false;
    }

    /// Did the master set a derivative of this input for the coming step? (A derivative that
    /// is set to zero counts: it says the input is constant.)
    #[inline]
    pub fn has_input_derivatives(&self, vr: Vr) -> bool {
        self.derivatives_set[vr.index()]
    }
}
