//! Checks of a `modelDescription.xml` before the master drives it (issue 14): the rules of the
//! FMI 2.0 standard that apply to co-simulation, as fmpy's `validate` makes them. Each problem
//! names the variable or element and the rule; [`Validation`] says whether the master only
//! warns about them or refuses the FMU.

use std::collections::HashSet;

use fmi2::description::{FmiModelDescription, ScalarVariable, TypeDefinitions, Unknowns};
use fmi2::{Causality, Initial, Variability};

use crate::Error;

/// What [`crate::Fmu::open_with`] does with the problems it finds.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Validation {
    /// Log each problem as a warning and go on (the default: other tools' FMUs often have
    /// harmless ones).
    #[default]
    Warn,
    /// Refuse the FMU with all problems in the error.
    Refuse,
    /// Do not check.
    Off,
}

/// The problems of `xml`; an error only if it is not a model description at all.
pub fn validate(xml: &str) -> Result<Vec<String>, Error> {
    crate::description::check_xml(xml).map_err(Error::Description)?;
    let md = FmiModelDescription::from_xml(xml)
        .map_err(|e| Error::Description(crate::archive::clip(&e.to_string(), 300)))?;
    let mut p = Vec::new();
    if md.fmi_version != "2.0" {
        p.push(format!("fmiVersion is {:?}, not \"2.0\"", md.fmi_version));
    }
    match &md.co_simulation {
        None => p.push("no <CoSimulation> element".into()),
        Some(cs) => {
            let id = &cs.model_identifier;
            if !crate::fmu::is_c_identifier(id) {
                p.push(format!(
                    "modelIdentifier {id:?} is not a valid C identifier"
                ));
            }
        }
    }
    if let Some(d) = &md.default_experiment {
        check_experiment(d, &mut p);
        for (what, x) in [
            ("startTime", d.start_time),
            ("stopTime", d.stop_time),
            ("stepSize", d.step_size),
        ] {
            if x.is_some_and(|x| !x.is_finite()) {
                p.push(format!("DefaultExperiment: {what} is not finite"));
            }
        }
    }
    let units: HashSet<&str> = md
        .unit_definitions
        .iter()
        .flat_map(|u| u.units.iter().map(|u| u.name.as_str()))
        .collect();
    let types = md.type_definitions.as_ref();
    let vars: &[ScalarVariable] = md.model_variables.as_ref().map_or(&[], |v| &v.variables);
    let mut names = HashSet::new();
    for v in vars {
        if !names.insert(v.name.as_str()) {
            p.push(format!("variable {:?} is declared twice", v.name));
        }
        check_variable(v, &units, types, &mut p);
    }
    check_aliases(vars, &mut p);
    let structure = md.model_structure.as_ref();
    let outputs = structure.and_then(|s| s.outputs.as_ref());
    let initial = structure.and_then(|s| s.initial_unknowns.as_ref());
    check_unknowns("Outputs", outputs, vars, &mut p);
    check_unknowns("InitialUnknowns", initial, vars, &mut p);
    let listed = |u: Option<&Unknowns>| -> HashSet<usize> {
        u.iter()
            .flat_map(|u| u.unknowns.iter().map(|x| x.index))
            .collect()
    };
    let (in_outputs, in_initial) = (listed(outputs), listed(initial));
    for (i, v) in vars.iter().enumerate() {
        let causality = v.causality.unwrap_or_default();
        let initial = v.initial.or(default_initial(v));
        if causality == Causality::Output && !in_outputs.contains(&(i + 1)) {
            p.push(format!(
                "output {:?} is missing from ModelStructure/Outputs",
                v.name
            ));
        }
        let needs_initial = (causality == Causality::Output && initial != Some(Initial::Exact))
            || causality == Causality::CalculatedParameter;
        if needs_initial && !in_initial.contains(&(i + 1)) {
            p.push(format!(
                "{causality} {:?} (initial {}) is missing from ModelStructure/InitialUnknowns",
                v.name,
                initial.map_or("none", Initial::xml_name)
            ));
        }
    }
    for u in outputs.iter().flat_map(|u| &u.unknowns) {
        if let Some(v) = vars.get(u.index.wrapping_sub(1)) {
            if v.causality != Some(Causality::Output) {
                p.push(format!(
                    "ModelStructure/Outputs lists {:?}, which is not an output",
                    v.name
                ));
            }
        }
    }
    Ok(p)
}

/// `initial`'s default for the variable's causality and variability (FMI 2.0, 2.2.7).
/// The DefaultExperiment's order of times and its step.
fn check_experiment(d: &fmi2::description::DefaultExperiment, p: &mut Vec<String>) {
    if let (Some(a), Some(b)) = (d.start_time, d.stop_time) {
        if b < a {
            p.push(format!(
                "DefaultExperiment: stopTime {b} is before startTime {a}"
            ));
        }
    }
    if d.step_size.is_some_and(|h| h.is_nan() || h <= 0.0) {
        p.push("DefaultExperiment: stepSize must be positive".into());
    }
}

fn default_initial(v: &ScalarVariable) -> Option<Initial> {
    Initial::default_for(
        v.causality.unwrap_or_default(),
        v.variability.unwrap_or_default(),
    )
}

fn check_variable(
    v: &ScalarVariable,
    units: &HashSet<&str>,
    types: Option<&TypeDefinitions>,
    p: &mut Vec<String>,
) {
    let name = &v.name;
    let causality = v.causality.unwrap_or_default();
    let variability = v.variability.unwrap_or_default();
    if name.is_empty() || name.chars().any(char::is_control) {
        p.push(format!(
            "variable {name:?} has an empty name or a control character in it"
        ));
    }
    let Some((ty, t)) = v.type_element() else {
        p.push(format!("variable {name:?} has no type element"));
        return;
    };
    // Unknown causalities and variabilities are refused when the XML is mapped.
    let allowed = Variability::allowed(causality);
    if !allowed.contains(&variability) {
        p.push(format!(
            "{name:?}: causality {causality} does not allow variability {variability}"
        ));
    }
    if variability == Variability::Continuous && ty != "Real" {
        p.push(format!(
            "{name:?}: an {ty} variable cannot be continuous (only Reals are; use discrete)"
        ));
    }
    if let Some(initial) = v.initial {
        let allowed = Initial::allowed(causality, variability);
        if !allowed.contains(&initial) {
            p.push(format!(
                "{name:?}: initial=\"{initial}\" is not allowed for a {variability} {causality}{}",
                if allowed.is_empty() {
                    " (it must have no initial attribute)".to_owned()
                } else {
                    let names: Vec<_> = allowed.iter().map(|i| i.xml_name()).collect();
                    format!(" (allowed: {})", names.join(", "))
                }
            ));
        }
    }
    let initial = v.initial.or(default_initial(v));
    let needs_start =
        matches!(initial, Some(Initial::Exact | Initial::Approx)) || causality == Causality::Input;
    let forbids_start = initial == Some(Initial::Calculated) || causality == Causality::Independent;
    match (&t.start, needs_start, forbids_start) {
        (None, true, _) => p.push(format!(
            "{name:?}: a {causality} with initial {} needs a start value",
            initial.map_or("none", Initial::xml_name)
        )),
        (Some(_), _, true) => p.push(format!(
            "{name:?}: a start value is not allowed with initial {} ({causality})",
            initial.map_or("none", Initial::xml_name)
        )),
        _ => {}
    }
    if let Some(u) = &t.unit {
        if !units.contains(u.as_str()) {
            p.push(format!("{name:?}: unit {u:?} is not in UnitDefinitions"));
        }
    }
    let declared = types.and_then(|d| {
        t.declared_type
            .as_ref()
            .map(|n| d.types.iter().find(|s| &s.name == n))
    });
    match (&t.declared_type, declared) {
        (Some(n), None | Some(None)) => p.push(format!(
            "{name:?}: declaredType {n:?} is not in TypeDefinitions"
        )),
        (None, _) if ty == "Enumeration" => {
            p.push(format!("{name:?}: an Enumeration needs a declaredType"))
        }
        _ => {}
    }
    if ty == "Enumeration" {
        if let (Some(Some(d)), Some(start)) = (declared, &t.start) {
            let items = d.enumeration.as_ref().map_or(&[][..], |e| &e.items[..]);
            if let Ok(s) = start.parse::<i64>() {
                if !items.iter().any(|i| i.value == s) {
                    p.push(format!("{name:?}: start {s} is not an item of {}", d.name));
                }
            }
        }
    }
    if ty == "Real" || ty == "Integer" {
        let num = |x: &Option<String>| x.as_deref().and_then(|x| x.trim().parse::<f64>().ok());
        let (min, max, start) = (num(&t.min), num(&t.max), num(&t.start));
        if let (Some(a), Some(b)) = (min, max) {
            if a > b {
                p.push(format!("{name:?}: min {a} is above max {b}"));
            }
        }
        if let Some(s) = start {
            if min.is_some_and(|m| s < m) || max.is_some_and(|m| s > m) {
                p.push(format!("{name:?}: start {s} is outside [min, max]"));
            }
        }
        for (what, x) in [("start", &t.start), ("min", &t.min), ("max", &t.max)] {
            if x.is_some() && num(x).is_none() {
                p.push(format!("{name:?}: {what} {x:?} is not a number"));
            }
        }
        // A start value must be a value the variable can take; a range bound may be infinite.
        if start.is_some_and(|s| !s.is_finite()) {
            p.push(format!("{name:?}: start {} is not finite", short(start)));
        }
        for (what, x) in [("min", min), ("max", max)] {
            if x.is_some_and(f64::is_nan) {
                p.push(format!("{name:?}: {what} is NaN"));
            }
        }
    }
}

fn check_unknowns(what: &str, u: Option<&Unknowns>, vars: &[ScalarVariable], p: &mut Vec<String>) {
    let n = vars.len();
    let mut seen = HashSet::new();
    for x in u.iter().flat_map(|u| &u.unknowns) {
        if x.index == 0 || x.index > n {
            p.push(format!(
                "ModelStructure/{what}: index {} is not a variable (1..{n})",
                x.index
            ));
            continue;
        }
        if !seen.insert(x.index) {
            p.push(format!(
                "ModelStructure/{what}: index {} listed twice",
                x.index
            ));
        }
        for d in x.dependencies.as_deref().unwrap_or("").split_whitespace() {
            match d.parse::<usize>() {
                Ok(i) if (1..=n).contains(&i) => {
                    let dep = &vars[i - 1];
                    let c = dep.causality.unwrap_or_default();
                    // Outputs depend on inputs (and states, which CS does not expose); initial
                    // unknowns also on parameters.
                    use Causality::*;
                    let ok = match what {
                        "Outputs" => matches!(c, Input | Local | Independent),
                        _ => matches!(c, Input | Parameter | Local | Independent),
                    };
                    if !ok {
                        p.push(format!(
                            "ModelStructure/{what}: {:?} depends on {:?}, a {c}",
                            vars[x.index - 1].name,
                            dep.name
                        ));
                    }
                }
                _ => p.push(format!(
                    "ModelStructure/{what}: dependency {d:?} of index {} is not a variable index",
                    x.index
                )),
            }
        }
    }
}

fn short(x: Option<f64>) -> String {
    x.map_or("none".into(), crate::short)
}

/// Variables of one base type sharing a value reference are aliases of one value (FMI 2.0,
/// 2.2.7): allowed, but then at most one of them has a start value (constants aside), and
/// neither is an input or a parameter (a value the master sets would change the other),
/// and they have one variability and one unit. A hostile or broken file that shares a value
/// reference between different quantities breaks one of these.
fn check_aliases(vars: &[ScalarVariable], p: &mut Vec<String>) {
    let mut first: std::collections::HashMap<(&str, u32), &ScalarVariable> = Default::default();
    for v in vars {
        let Some((ty, t)) = v.type_element() else {
            continue;
        };
        let base = if ty == "Enumeration" { "Integer" } else { ty };
        let Some(a) = first.get(&(base, v.value_reference)).copied() else {
            first.insert((base, v.value_reference), v);
            continue;
        };
        let at = a.type_element().map(|x| x.1);
        let causality = |x: &ScalarVariable| x.causality.unwrap_or_default();
        let variability = |x: &ScalarVariable| x.variability.unwrap_or_default();
        let mut why = Vec::new();
        if variability(v) != Variability::Constant
            && t.start.is_some()
            && at.is_some_and(|t| t.start.is_some())
        {
            why.push("both have a start value".to_owned());
        }
        for x in [a, v] {
            if matches!(causality(x), Causality::Input | Causality::Parameter) {
                why.push(format!("{:?} is a {}", x.name, causality(x)));
            }
        }
        if variability(a) != variability(v) {
            why.push(format!(
                "variabilities {} and {}",
                variability(a),
                variability(v)
            ));
        }
        if at.and_then(|t| t.unit.clone()) != t.unit {
            why.push("different units".to_owned());
        }
        if !why.is_empty() {
            p.push(format!(
                "{:?} and {:?} share the {base} valueReference {} but cannot be aliases ({})",
                a.name,
                v.name,
                v.value_reference,
                why.join(", ")
            ));
        }
    }
}
/// The problems of an FMI 3.0 description already read ([`crate::description::parse3`]): the
/// rules of the standard the master relies on, as [`validate`] checks FMI 2.0's.
pub fn validate3(md: &crate::ModelDescription) -> Vec<String> {
    let mut p = Vec::new();
    if !crate::fmu::is_c_identifier(&md.model_identifier) {
        p.push(format!(
            "modelIdentifier {:?} is not a valid C identifier",
            md.model_identifier
        ));
    }
    if let Some(d) = &md.default_experiment {
        check_experiment(d, &mut p);
    }
    let (mut names, mut vrs) = (HashSet::new(), HashSet::new());
    let mut independent = 0;
    for v in &md.variables {
        if !names.insert(v.name.as_str()) {
            p.push(format!("variable name {:?} is not unique", v.name));
        }
        if !vrs.insert(v.value_reference) {
            p.push(format!(
                "{}: valueReference {} is another variable's too (FMI 3.0 has no aliases)",
                v.name, v.value_reference
            ));
        }
        independent += (v.causality == Causality::Independent) as usize;
        if let (Some(lo), Some(hi)) = (v.min, v.max) {
            if lo > hi {
                p.push(format!("{}: min {lo} is above max {hi}", v.name));
            }
        }
        match (&v.start, v.causality, v.initial) {
            (Some(s), ..) => {
                if let Err(e) = crate::Value::parse(v.ty, s) {
                    p.push(format!("{}: start {e}", v.name));
                } else if let Ok(x) = s.trim().parse::<f64>() {
                    if v.min.is_some_and(|m| x < m) || v.max.is_some_and(|m| x > m) {
                        p.push(format!("{}: start {x} is outside [min, max]", v.name));
                    }
                }
            }
            (None, Causality::Input | Causality::Parameter, _) => p.push(format!(
                "{}: an input or parameter needs a start value",
                v.name
            )),
            (None, _, Some(Initial::Exact | Initial::Approx)) => p.push(format!(
                "{}: initial exact or approx needs a start value",
                v.name
            )),
            _ => {}
        }
        if v.variability == Variability::Continuous && v.ty != crate::VarType::Real {
            p.push(format!("{}: only a Float64 can be continuous", v.name));
        }
    }
    if independent != 1 {
        p.push(format!(
            "{independent} independent variables: exactly one must be defined"
        ));
    }
    for v in md.outputs() {
        if !md
            .output_dependencies
            .iter()
            .any(|(o, _)| *o == v.value_reference)
        {
            p.push(format!("output {} is not in ModelStructure", v.name));
        }
    }
    for (o, deps) in &md.output_dependencies {
        for d in deps.iter().flatten() {
            if !vrs.contains(d) {
                p.push(format!(
                    "ModelStructure: output {o} depends on value reference {d}, which is no variable"
                ));
            }
        }
    }
    p
}
