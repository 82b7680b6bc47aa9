//! `modelDescription.xml` and `documentation/index.html`, generated from the variable table.

use serde::Serialize;

use crate::identity::guid;
use crate::logging::LOG_CATEGORIES;
use crate::model::Model;
use crate::units::unit_exponents;
use crate::variables::{Causality, Initial, Start, VarType, Variability, Variable, Vr};

#[derive(Serialize)]
#[serde(rename = "fmiModelDescription")]
struct Fmi {
    #[serde(rename = "@fmiVersion")]
    fmi_version: &'static str,
    #[serde(rename = "@modelName")]
    model_name: &'static str,
    #[serde(rename = "@guid")]
    guid: String,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@author")]
    author: &'static str,
    #[serde(rename = "@version")]
    version: &'static str,
    #[serde(rename = "@generationTool")]
    generation_tool: String,
    #[serde(rename = "@variableNamingConvention")]
    naming: &'static str,
    #[serde(rename = "@numberOfEventIndicators")]
    event_indicators: u32,
    #[serde(rename = "CoSimulation")]
    co_simulation: CoSimulation,
    #[serde(rename = "UnitDefinitions")]
    units: UnitDefinitions,
    #[serde(rename = "LogCategories")]
    log_categories: LogCategories,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: DefaultExperimentXml,
    #[serde(rename = "ModelVariables")]
    variables: ModelVariables,
    #[serde(rename = "ModelStructure")]
    structure: ModelStructure,
}

#[derive(Serialize)]
struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    model_identifier: &'static str,
    #[serde(rename = "@needsExecutionTool")]
    needs_execution_tool: bool,
    #[serde(rename = "@canHandleVariableCommunicationStepSize")]
    variable_step: bool,
    #[serde(rename = "@canInterpolateInputs")]
    interpolate_inputs: bool,
    #[serde(rename = "@maxOutputDerivativeOrder")]
    max_output_derivative_order: u32,
    #[serde(rename = "@canRunAsynchronuously")]
    asynchronous: bool,
    #[serde(rename = "@canBeInstantiatedOnlyOncePerProcess")]
    once_per_process: bool,
    #[serde(rename = "@canNotUseMemoryManagementFunctions")]
    no_memory_functions: bool,
    #[serde(rename = "@canGetAndSetFMUstate")]
    get_set_state: bool,
    #[serde(rename = "@canSerializeFMUstate")]
    serialize_state: bool,
    #[serde(rename = "@providesDirectionalDerivative")]
    directional_derivative: bool,
}

#[derive(Serialize)]
struct UnitDefinitions {
    #[serde(rename = "Unit")]
    units: Vec<Unit>,
}

#[derive(Serialize)]
struct Unit {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "BaseUnit")]
    base: BaseUnit,
}

#[derive(Serialize)]
struct BaseUnit {
    #[serde(rename = "@kg", skip_serializing_if = "is_zero")]
    kg: i32,
    #[serde(rename = "@m", skip_serializing_if = "is_zero")]
    m: i32,
    #[serde(rename = "@s", skip_serializing_if = "is_zero")]
    s: i32,
    #[serde(rename = "@A", skip_serializing_if = "is_zero")]
    a: i32,
    #[serde(rename = "@K", skip_serializing_if = "is_zero")]
    k: i32,
}

fn is_zero(x: &i32) -> bool {
    *x == 0
}

#[derive(Serialize)]
struct LogCategories {
    #[serde(rename = "Category")]
    categories: Vec<Category>,
}

#[derive(Serialize)]
struct Category {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@description")]
    description: &'static str,
}

#[derive(Serialize)]
struct DefaultExperimentXml {
    #[serde(rename = "@startTime")]
    start: f64,
    #[serde(rename = "@stopTime")]
    stop: f64,
    #[serde(rename = "@stepSize")]
    step: f64,
}

#[derive(Serialize)]
struct ModelVariables {
    #[serde(rename = "ScalarVariable")]
    variables: Vec<ScalarVariable>,
}

#[derive(Serialize)]
struct ScalarVariable {
    #[serde(rename = "@name")]
    name: &'static str,
    #[serde(rename = "@valueReference")]
    vr: u32,
    #[serde(rename = "@description")]
    description: &'static str,
    #[serde(rename = "@causality")]
    causality: Causality,
    #[serde(rename = "@variability")]
    variability: Variability,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    initial: Option<Initial>,
    #[serde(rename = "$value")]
    ty: TypeElement,
}

#[derive(Serialize)]
enum TypeElement {
    Real(TypeAttrs),
    Integer(TypeAttrs),
    Boolean(TypeAttrs),
    String(TypeAttrs),
}

#[derive(Serialize)]
struct TypeAttrs {
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    unit: Option<&'static str>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    start: Option<String>,
}

#[derive(Serialize)]
struct ModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Unknowns::is_empty")]
    outputs: Unknowns,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Unknowns::is_empty")]
    initial_unknowns: Unknowns,
}

#[derive(Serialize)]
struct Unknowns {
    #[serde(rename = "Unknown")]
    unknowns: Vec<UnknownXml>,
}

impl Unknowns {
    fn is_empty(&self) -> bool {
        self.unknowns.is_empty()
    }
}

#[derive(Serialize)]
struct UnknownXml {
    #[serde(rename = "@index")]
    index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    dependencies: Option<String>,
}

fn number(x: f64, ty: VarType) -> String {
    match ty {
        VarType::Integer => format!("{}", x as i64),
        _ => format!("{x}"),
    }
}

fn start_string(s: Start) -> Option<String> {
    match s {
        Start::None => None,
        Start::Real(x) => Some(format!("{x}")),
        Start::Integer(i) => Some(i.to_string()),
        Start::Boolean(b) => Some(b.to_string()),
        Start::String(s) => Some(s.to_owned()),
    }
}

fn indices(deps: &[Vr]) -> String {
    let mut idx: Vec<usize> = deps.iter().map(|d| d.index() + 1).collect();
    idx.sort_unstable();
    idx.iter()
        .map(|i| i.to_string())
        .collect::<Vec<_>>()
        .join(" ")
}

fn scalar_variable(v: &Variable) -> ScalarVariable {
    let attrs = TypeAttrs {
        unit: v.unit,
        min: v.min.map(|x| number(x, v.ty)),
        max: v.max.map(|x| number(x, v.ty)),
        start: start_string(v.start),
    };
    ScalarVariable {
        name: v.name,
        vr: v.vr.0,
        description: v.description,
        causality: v.causality,
        variability: v.variability,
        initial: v.initial.filter(|_| v.causality != Causality::Input),
        ty: match v.ty {
            VarType::Real => TypeElement::Real(attrs),
            VarType::Integer => TypeElement::Integer(attrs),
            VarType::Boolean => TypeElement::Boolean(attrs),
            VarType::String => TypeElement::String(attrs),
        },
    }
}

/// The units the model uses, in order of first use.
fn used_units(vars: &[Variable]) -> Vec<Unit> {
    let mut names: Vec<&'static str> = Vec::new();
    for u in vars.iter().filter_map(|v| v.unit) {
        if !names.contains(&u) {
            names.push(u);
        }
    }
    names
        .into_iter()
        .map(|name| {
            let [kg, m, s, a, k] = unit_exponents(name)
                .unwrap_or_else(|| panic!("unit {name} is not in fmu_src::units::UNITS"));
            Unit {
                name,
                base: BaseUnit { kg, m, s, a, k },
            }
        })
        .collect()
}

pub fn generation_tool() -> String {
    format!("fmu-src {}", env!("CARGO_PKG_VERSION"))
}

/// The model's `modelDescription.xml`.
pub fn model_description<M: Model>() -> String {
    let vars = M::variables();
    let info = M::INFO;
    let outputs = vars
        .iter()
        .filter(|v| v.causality == Causality::Output)
        .map(|v| UnknownXml {
            index: v.vr.index() + 1,
            dependencies: v.dependencies.map(indices),
        })
        .collect();
    let initial_unknowns = vars
        .iter()
        .filter(|v| v.is_initial_unknown())
        .map(|v| UnknownXml {
            index: v.vr.index() + 1,
            dependencies: v.initial_dependencies.map(indices),
        })
        .collect();
    let doc = Fmi {
        fmi_version: "2.0",
        model_name: info.model_name,
        guid: guid::<M>(),
        description: info.description,
        author: info.author,
        version: info.version,
        generation_tool: generation_tool(),
        naming: "flat",
        event_indicators: 0,
        co_simulation: CoSimulation {
            model_identifier: info.model_identifier,
            needs_execution_tool: false,
            variable_step: true,
            interpolate_inputs: true,
            max_output_derivative_order: M::MAX_OUTPUT_DERIVATIVE_ORDER,
            asynchronous: false,
            once_per_process: false,
            no_memory_functions: true,
            get_set_state: true,
            serialize_state: true,
            directional_derivative: false,
        },
        units: UnitDefinitions {
            units: used_units(vars),
        },
        log_categories: LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|&(name, description)| Category { name, description })
                .collect(),
        },
        default_experiment: DefaultExperimentXml {
            start: info.default_experiment.start_time,
            stop: info.default_experiment.stop_time,
            step: info.default_experiment.step_size,
        },
        variables: ModelVariables {
            variables: vars.iter().map(scalar_variable).collect(),
        },
        structure: ModelStructure {
            outputs: Unknowns { unknowns: outputs },
            initial_unknowns: Unknowns {
                unknowns: initial_unknowns,
            },
        },
    };
    let mut body = String::new();
    let mut ser = quick_xml::se::Serializer::new(&mut body);
    ser.indent(' ', 2);
    doc.serialize(ser)
        .expect("the model description serializes");
    format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The model's `documentation/index.html`: its description and the table of its variables.
pub fn documentation_html<M: Model>() -> String {
    let info = M::INFO;
    let mut rows = String::new();
    for v in M::variables() {
        let opt = |x: Option<f64>| x.map(|x| number(x, v.ty)).unwrap_or_default();
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(v.name),
            v.vr.0,
            v.ty.xml_name(),
            v.causality.xml_name(),
            v.variability.xml_name(),
            html_escape(v.unit.unwrap_or("")),
            html_escape(&start_string(v.start).unwrap_or_default()),
            html_escape(&format!("{} … {}", opt(v.min), opt(v.max))),
            html_escape(v.description),
        ));
    }
    format!(
        "<!DOCTYPE html>\n<html lang=\"en\">\n<head><meta charset=\"utf-8\"><title>{id}</title>\
         <style>body{{font-family:sans-serif;max-width:70em;margin:2em auto}}\
         td,th{{border-bottom:1px solid #ccc;padding:.2em .5em;text-align:left}}\
         table{{border-collapse:collapse}}</style></head>\n<body>\n<h1>{id}</h1>\n<p>{desc}</p>\n\
         {doc}\n<p>FMI 2.0 Co-Simulation, version {version}, GUID <code>{guid}</code>, made by \
         {tool}. All quantities are SI. It serves start times of {first} to {last} s and \
         communication steps of at most {max_step} s; a value outside a variable's range below \
         is refused, naming it.</p>\n<h2>Variables</h2>\n<table>\n<tr><th>name</th>\
         <th>vr</th><th>type</th><th>causality</th><th>variability</th><th>unit</th>\
         <th>start</th><th>min … max</th><th>description</th></tr>\n{rows}</table>\n</body>\n</html>\n",
        id = info.model_identifier,
        desc = html_escape(info.description),
        doc = info.documentation_html,
        version = info.version,
        guid = guid::<M>(),
        tool = generation_tool(),
        first = M::START_TIMES.0,
        last = M::START_TIMES.1,
        max_step = M::MAX_STEP,
    )
}
