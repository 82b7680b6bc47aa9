//! The FMI 3.0 `modelDescription.xml`, from the same variable table as FMI 2.0's ([`crate::xml`]):
//! Real -> Float64, Integer -> Int32, Boolean, String; dependencies by value reference.

use std::fmt::Write;

use crate::identity::guid;
use crate::logging::LOG_CATEGORIES;
use crate::model::Model;
use crate::units::unit_exponents;
use crate::variables::{Causality, Start, VarType, Variable, Vr};

/// The value reference of FMI 3.0's explicit independent variable `time`: the one after the
/// model's variables (FMI 2.0 has none).
pub fn time_vr<M: Model>() -> u32 {
    M::variables().len() as u32
}

fn escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
        .replace('\n', "&#10;")
}

/// ` name="value"`, escaped.
fn attr(out: &mut String, name: &str, value: &str) {
    let _ = write!(out, " {name}=\"{}\"", escape(value));
}

fn number(x: f64, ty: VarType) -> String {
    match ty {
        VarType::Integer => format!("{}", x as i64),
        _ => format!("{x}"),
    }
}

/// Value references, ascending, space-separated.
fn references(deps: &[Vr]) -> String {
    let mut vrs: Vec<u32> = deps.iter().map(|d| d.0).collect();
    vrs.sort_unstable();
    vrs.iter()
        .map(|v| v.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

fn variable(out: &mut String, v: &Variable) {
    let element = v.ty.fmi3_name();
    let _ = write!(out, "    <{element}");
    attr(out, "name", v.name);
    attr(out, "valueReference", &v.vr.0.to_string());
    attr(out, "description", v.description);
    attr(out, "causality", v.causality.xml_name());
    attr(out, "variability", v.variability.xml_name());
    if let Some(i) = v.initial.filter(|_| v.causality != Causality::Input) {
        attr(out, "initial", i.xml_name());
    }
    if let Some(u) = v.unit {
        attr(out, "unit", u);
    }
    if let Some(m) = v.min {
        attr(out, "min", &number(m, v.ty));
    }
    if let Some(m) = v.max {
        attr(out, "max", &number(m, v.ty));
    }
    match v.start {
        Start::None => out.push_str("/>\n"),
        Start::Real(x) => {
            attr(out, "start", &format!("{x}"));
            out.push_str("/>\n");
        }
        Start::Integer(i) => {
            attr(out, "start", &i.to_string());
            out.push_str("/>\n");
        }
        Start::Boolean(b) => {
            attr(out, "start", &b.to_string());
            out.push_str("/>\n");
        }
        // A String's start is an element of its own in FMI 3.0.
        Start::String(s) => {
            out.push_str(">\n      <Start");
            attr(out, "value", s);
            let _ = writeln!(out, "/>\n    </{element}>");
        }
    }
}

/// The units the model uses, in order of first use.
fn units(out: &mut String, vars: &[Variable]) {
    let mut names: Vec<&'static str> = Vec::new();
    for u in vars.iter().filter_map(|v| v.unit) {
        if !names.contains(&u) {
            names.push(u);
        }
    }
    if names.is_empty() {
        return;
    }
    out.push_str("  <UnitDefinitions>\n");
    for name in names {
        let exps = unit_exponents(name)
            .unwrap_or_else(|| panic!("unit {name} is not in fmu_src::units::UNITS"));
        let _ = write!(out, "    <Unit");
        attr(out, "name", name);
        out.push_str(">\n      <BaseUnit");
        for (base, e) in ["kg", "m", "s", "A", "K"].iter().zip(exps) {
            if e != 0 {
                attr(out, base, &e.to_string());
            }
        }
        out.push_str("/>\n    </Unit>\n");
    }
    out.push_str("  </UnitDefinitions>\n");
}

/// The model's FMI 3.0 `modelDescription.xml`, with `time` as its independent variable.
pub fn model_description<M: Model>() -> String {
    let vars = M::variables();
    let info = M::INFO;
    let mut out = String::from("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<fmiModelDescription");
    attr(&mut out, "fmiVersion", "3.0");
    attr(&mut out, "modelName", info.model_name);
    attr(&mut out, "instantiationToken", &guid::<M>());
    attr(&mut out, "description", info.description);
    attr(&mut out, "author", info.author);
    attr(&mut out, "version", info.version);
    attr(&mut out, "generationTool", &crate::xml::generation_tool());
    attr(&mut out, "variableNamingConvention", "flat");
    out.push_str(">\n  <CoSimulation");
    attr(&mut out, "modelIdentifier", info.model_identifier);
    for (name, value) in [
        ("needsExecutionTool", "false"),
        ("canBeInstantiatedOnlyOncePerProcess", "false"),
        ("canGetAndSetFMUState", "true"),
        ("canSerializeFMUState", "true"),
        ("providesDirectionalDerivatives", "false"),
        ("providesAdjointDerivatives", "false"),
        ("providesPerElementDependencies", "false"),
        ("canHandleVariableCommunicationStepSize", "true"),
        (
            "maxOutputDerivativeOrder",
            &M::MAX_OUTPUT_DERIVATIVE_ORDER.to_string(),
        ),
        ("providesIntermediateUpdate", "false"),
        ("mightReturnEarlyFromDoStep", "false"),
        ("canReturnEarlyAfterIntermediateUpdate", "false"),
        ("hasEventMode", "false"),
        ("providesEvaluateDiscreteStates", "false"),
    ] {
        attr(&mut out, name, value);
    }
    out.push_str("/>\n");
    units(&mut out, vars);
    out.push_str("  <LogCategories>\n");
    for (name, description) in LOG_CATEGORIES {
        out.push_str("    <Category");
        attr(&mut out, "name", name);
        attr(&mut out, "description", description);
        out.push_str("/>\n");
    }
    out.push_str("  </LogCategories>\n  <DefaultExperiment");
    let e = info.default_experiment;
    attr(&mut out, "startTime", &format!("{}", e.start_time));
    attr(&mut out, "stopTime", &format!("{}", e.stop_time));
    attr(&mut out, "stepSize", &format!("{}", e.step_size));
    out.push_str("/>\n  <ModelVariables>\n    <Float64");
    attr(&mut out, "name", "time");
    attr(&mut out, "valueReference", &time_vr::<M>().to_string());
    attr(&mut out, "description", "Simulation time [s]");
    attr(&mut out, "causality", "independent");
    attr(&mut out, "variability", "continuous");
    out.push_str("/>\n");
    for v in vars {
        variable(&mut out, v);
    }
    out.push_str("  </ModelVariables>\n  <ModelStructure>\n");
    let unknown = |out: &mut String, element: &str, v: &Variable, deps: Option<&[Vr]>| {
        let _ = write!(out, "    <{element}");
        attr(out, "valueReference", &v.vr.0.to_string());
        if let Some(d) = deps {
            attr(out, "dependencies", &references(d));
        }
        out.push_str("/>\n");
    };
    for v in vars.iter().filter(|v| v.causality == Causality::Output) {
        unknown(&mut out, "Output", v, v.dependencies);
    }
    for v in vars.iter().filter(|v| v.is_initial_unknown()) {
        unknown(&mut out, "InitialUnknown", v, v.initial_dependencies);
    }
    out.push_str("  </ModelStructure>\n</fmiModelDescription>\n");
    out
}
