//! `modelDescription.xml` and `documentation/index.html`, generated from the variable table.

use fmi2::description as md;

use crate::identity::guid;
use crate::logging::LOG_CATEGORIES;
use crate::model::Model;
use crate::units::unit_exponents;
use crate::variables::{Causality, Start, VarType, Variable, Vr};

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

fn scalar_variable(v: &Variable) -> md::ScalarVariable {
    let attrs = Some(md::TypeAttributes {
        unit: v.unit.map(str::to_owned),
        min: v.min.map(|x| number(x, v.ty)),
        max: v.max.map(|x| number(x, v.ty)),
        start: start_string(v.start),
        ..Default::default()
    });
    let mut sv = md::ScalarVariable {
        name: v.name.to_owned(),
        value_reference: v.vr.0,
        description: Some(v.description.to_owned()),
        causality: Some(v.causality),
        variability: Some(v.variability),
        initial: v.initial.filter(|_| v.causality != Causality::Input),
        ..Default::default()
    };
    match v.ty {
        VarType::Real => sv.real = attrs,
        VarType::Integer => sv.integer = attrs,
        VarType::Boolean => sv.boolean = attrs,
        VarType::String => sv.string = attrs,
    }
    sv
}

/// The units the model uses, in order of first use.
fn used_units(vars: &[Variable]) -> Vec<md::Unit> {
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
            md::Unit {
                name: name.to_owned(),
                base_unit: Some(md::BaseUnit { kg, m, s, a, k }),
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
    // An empty list is not written.
    let unknowns = |of: &dyn Fn(&Variable) -> Option<Option<&'static [Vr]>>| {
        let unknowns: Vec<md::Unknown> = vars
            .iter()
            .filter_map(|v| {
                of(v).map(|deps| md::Unknown {
                    index: v.vr.index() + 1,
                    dependencies: deps.map(indices),
                })
            })
            .collect();
        (!unknowns.is_empty()).then_some(md::Unknowns { unknowns })
    };
    let doc = md::FmiModelDescription {
        fmi_version: "2.0".into(),
        model_name: info.model_name.into(),
        guid: guid::<M>(),
        description: Some(info.description.into()),
        author: Some(info.author.into()),
        version: Some(info.version.into()),
        generation_tool: Some(generation_tool()),
        variable_naming_convention: Some("flat".into()),
        number_of_event_indicators: Some(0),
        co_simulation: Some(md::CoSimulation {
            model_identifier: info.model_identifier.into(),
            needs_execution_tool: Some(false),
            can_handle_variable_communication_step_size: Some(true),
            can_interpolate_inputs: Some(true),
            max_output_derivative_order: Some(M::MAX_OUTPUT_DERIVATIVE_ORDER),
            can_run_asynchronuously: Some(false),
            can_be_instantiated_only_once_per_process: Some(false),
            can_not_use_memory_management_functions: Some(true),
            can_get_and_set_fmu_state: Some(true),
            can_serialize_fmu_state: Some(true),
            provides_directional_derivative: Some(false),
        }),
        unit_definitions: Some(md::UnitDefinitions {
            units: used_units(vars),
        }),
        type_definitions: None,
        log_categories: Some(md::LogCategories {
            categories: LOG_CATEGORIES
                .iter()
                .map(|&(name, description)| md::Category {
                    name: name.into(),
                    description: Some(description.into()),
                })
                .collect(),
        }),
        default_experiment: Some(md::DefaultExperiment {
            start_time: Some(info.default_experiment.start_time),
            stop_time: Some(info.default_experiment.stop_time),
            step_size: Some(info.default_experiment.step_size),
        }),
        model_variables: Some(md::ModelVariables {
            variables: vars.iter().map(scalar_variable).collect(),
        }),
        model_structure: Some(md::ModelStructure {
            outputs: unknowns(&|v| (v.causality == Causality::Output).then_some(v.dependencies)),
            initial_unknowns: unknowns(&|v| {
                v.is_initial_unknown().then_some(v.initial_dependencies)
            }),
        }),
    };
    doc.to_xml()
}

fn html_escape(s: &str) -> String {
    s.replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;")
        .replace('"', "&quot;")
}

/// The model's `documentation/index.html`: its description and the table of its variables.
pub fn documentation_html<M: Model>() -> String {
    documentation_html_as::<M>(crate::instance::Api::Fmi2)
}

/// [`documentation_html`] for the FMU of one FMI version (its name, its type names).
pub fn documentation_html_as<M: Model>(api: crate::instance::Api) -> String {
    let info = M::INFO;
    let mut rows = String::new();
    for v in M::variables() {
        let opt = |x: Option<f64>| x.map(|x| number(x, v.ty)).unwrap_or_default();
        rows.push_str(&format!(
            "<tr><td><code>{}</code></td><td>{}</td><td>{}</td><td>{}</td><td>{}</td>\
             <td>{}</td><td>{}</td><td>{}</td><td>{}</td></tr>\n",
            html_escape(v.name),
            v.vr.0,
            api.type_name(v.ty),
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
         {doc}\n<p>FMI {fmi} Co-Simulation, version {version}, {token} <code>{guid}</code>, made by \
         {tool}. All quantities are SI. It serves start times of {first} to {last} s and \
         communication steps of at most {max_step} s; a value outside a variable's range below \
         is refused, naming it.</p>\n<h2>Variables</h2>\n<table>\n<tr><th>name</th>\
         <th>vr</th><th>type</th><th>causality</th><th>variability</th><th>unit</th>\
         <th>start</th><th>min … max</th><th>description</th></tr>\n{rows}</table>\n</body>\n</html>\n",
        id = info.model_identifier,
        desc = html_escape(info.description),
        doc = info.documentation_html,
        version = info.version,
        fmi = match api {
            crate::instance::Api::Fmi2 => "2.0",
            crate::instance::Api::Fmi3 => "3.0",
        },
        token = match api {
            crate::instance::Api::Fmi2 => "GUID",
            crate::instance::Api::Fmi3 => "instantiation token",
        },
        guid = guid::<M>(),
        tool = generation_tool(),
        first = M::START_TIMES.0,
        last = M::START_TIMES.1,
        max_step = M::MAX_STEP,
    )
}
