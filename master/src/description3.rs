//! The FMI 3.0 `modelDescription.xml`, read into the same [`ModelDescription`] as FMI 2.0's: the
//! types the master drives (Float64 as Real, Int32 as Integer, Boolean, String), dependencies by
//! value reference. Everything else a description may hold is refused by name.

use quick_xml::events::{BytesStart, Event};
use quick_xml::Reader;

use fmi2::{Causality, Initial, Variability};

use crate::description::{DefaultExperiment, ModelDescription, ScalarVariable, VarType};
use crate::Error;

fn bad(msg: impl Into<String>) -> Error {
    Error::Description(crate::archive::clip(&msg.into(), 300))
}

/// The attributes of an element, unescaped, in order.
fn attributes(e: &BytesStart) -> Result<Vec<(String, String)>, Error> {
    let mut out = Vec::new();
    for a in e.attributes() {
        let a = a.map_err(|e| bad(format!("an attribute: {e}")))?;
        let key = a.key.0.to_owned();
        let value = a
            .normalized_value(quick_xml::XmlVersion::Implicit1_0)
            .map_err(|e| bad(format!("attribute {key}: {e}")))?
            .into_owned();
        out.push((key, value));
    }
    Ok(out)
}

fn get<'a>(attrs: &'a [(String, String)], key: &str) -> Option<&'a str> {
    attrs
        .iter()
        .find(|(k, _)| k == key)
        .map(|(_, v)| v.as_str())
}

fn flag(attrs: &[(String, String)], key: &str) -> Result<bool, Error> {
    match get(attrs, key) {
        None | Some("false") => Ok(false),
        Some("true") => Ok(true),
        Some(v) => Err(bad(format!("{key}=\"{v}\" is not true or false"))),
    }
}

fn number<T: std::str::FromStr>(attrs: &[(String, String)], key: &str) -> Result<Option<T>, Error> {
    get(attrs, key)
        .map(|v| {
            v.trim()
                .parse::<T>()
                .map_err(|_| bad(format!("{key}=\"{v}\" is not a number")))
        })
        .transpose()
}

fn closed<T: Copy + std::fmt::Display>(all: &[T], key: &str, value: &str) -> Result<T, Error> {
    all.iter()
        .copied()
        .find(|x| x.to_string() == value)
        .ok_or_else(|| {
            bad(format!(
                "{key}=\"{value}\" is not an FMI 3.0 {key} this master drives"
            ))
        })
}

/// A variable being read: its attributes, and its `<Start value>` (Strings) or `<Dimension>`.
struct Pending {
    element: String,
    attrs: Vec<(String, String)>,
    string_start: Option<String>,
    dimensions: usize,
}

/// A declared type's name and range.
type Declared = (String, Option<f64>, Option<f64>);

fn variable(p: Pending, types: &[Declared]) -> Result<ScalarVariable, Error> {
    let name = get(&p.attrs, "name")
        .ok_or_else(|| bad(format!("a <{}> without a name", p.element)))?
        .to_owned();
    let ty = match p.element.as_str() {
        "Float64" => VarType::Real,
        "Int32" => VarType::Integer,
        "Boolean" => VarType::Boolean,
        "String" => VarType::String,
        other => {
            return Err(bad(format!(
                "variable {name} is of type {other}: this master drives FMI 3.0 Float64, Int32, \
                 Boolean and String variables"
            )))
        }
    };
    if p.dimensions > 0 {
        return Err(bad(format!(
            "variable {name} is an array: this master drives scalars"
        )));
    }
    let value_reference = number::<u32>(&p.attrs, "valueReference")?
        .ok_or_else(|| bad(format!("variable {name} has no valueReference")))?;
    let causality = match get(&p.attrs, "causality") {
        None => Causality::Local,
        Some(c) => closed(Causality::ALL, "causality", c)?,
    };
    let variability = match get(&p.attrs, "variability") {
        // FMI 3.0: continuous only for floats, discrete for the others.
        None if ty == VarType::Real => Variability::Continuous,
        None => Variability::Discrete,
        Some(v) => closed(Variability::ALL, "variability", v)?,
    };
    let initial = get(&p.attrs, "initial")
        .map(|i| closed(Initial::ALL, "initial", i))
        .transpose()?;
    let declared =
        get(&p.attrs, "declaredType").and_then(|d| types.iter().find(|(n, _, _)| n == d));
    let bound = |key: &str, of: fn(&Declared) -> Option<f64>| {
        number::<f64>(&p.attrs, key)
            .map(|x| x.filter(|x| !x.is_nan()).or_else(|| declared.and_then(of)))
    };
    let start = match ty {
        VarType::String => p.string_start,
        _ => get(&p.attrs, "start").map(str::to_owned),
    };
    Ok(ScalarVariable {
        min: bound("min", |d| d.1)?,
        max: bound("max", |d| d.2)?,
        name,
        value_reference,
        causality,
        variability,
        initial,
        ty,
        start,
        unit: get(&p.attrs, "unit").map(str::to_owned),
        description: get(&p.attrs, "description").map(str::to_owned),
    })
}

/// Reads an FMI 3.0 description (its depth checked by the caller).
pub fn parse3(xml: &str) -> Result<ModelDescription, Error> {
    let mut reader = Reader::from_str(xml);
    let mut root: Option<Vec<(String, String)>> = None;
    let mut cs: Option<Vec<(String, String)>> = None;
    let mut experiment: Option<DefaultExperiment> = None;
    let mut types: Vec<Declared> = Vec::new();
    let mut variables = Vec::new();
    let mut outputs = Vec::new();
    let mut path: Vec<String> = Vec::new();
    let mut pending: Option<Pending> = None;
    loop {
        let event = reader
            .read_event()
            .map_err(|e| bad(format!("at byte {}: {e}", reader.buffer_position())))?;
        let (e, empty) = match &event {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(_) => {
                let closing = path.pop();
                if path.len() == 2 && path[1] == "ModelVariables" && closing.is_some() {
                    if let Some(p) = pending.take() {
                        variables.push(variable(p, &types)?);
                    }
                }
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let name = e.name().0.to_owned();
        let attrs = attributes(e)?;
        let parent: Vec<&str> = path.iter().map(String::as_str).collect();
        match (parent.as_slice(), name.as_str()) {
            ([], "fmiModelDescription") => root = Some(attrs),
            (["fmiModelDescription"], "CoSimulation") => cs = Some(attrs),
            (["fmiModelDescription"], "DefaultExperiment") => {
                experiment = Some(DefaultExperiment {
                    start_time: number(&attrs, "startTime")?,
                    stop_time: number(&attrs, "stopTime")?,
                    step_size: number(&attrs, "stepSize")?,
                })
            }
            (["fmiModelDescription", "TypeDefinitions"], _) => {
                if let Some(n) = get(&attrs, "name") {
                    types.push((n.to_owned(), number(&attrs, "min")?, number(&attrs, "max")?));
                }
            }
            (["fmiModelDescription", "ModelVariables"], v) => {
                let p = Pending {
                    element: v.to_owned(),
                    attrs,
                    string_start: None,
                    dimensions: 0,
                };
                if empty {
                    variables.push(variable(p, &types)?);
                } else {
                    pending = Some(p);
                }
            }
            (["fmiModelDescription", "ModelVariables", _], "Start") => {
                if let Some(p) = pending.as_mut() {
                    p.string_start = get(&attrs, "value").map(str::to_owned);
                }
            }
            (["fmiModelDescription", "ModelVariables", _], "Dimension") => {
                if let Some(p) = pending.as_mut() {
                    p.dimensions += 1;
                }
            }
            (["fmiModelDescription", "ModelStructure"], "Output") => {
                let vr = number::<u32>(&attrs, "valueReference")?
                    .ok_or_else(|| bad("an <Output> without a valueReference"))?;
                let deps = get(&attrs, "dependencies")
                    .map(|d| {
                        d.split_whitespace()
                            .map(|x| {
                                x.parse::<u32>().map_err(|_| {
                                    bad(format!(
                                        "ModelStructure: dependency {x:?} is not a value reference"
                                    ))
                                })
                            })
                            .collect::<Result<Vec<_>, _>>()
                    })
                    .transpose()?;
                outputs.push((vr, deps));
            }
            _ => {}
        }
        if !empty {
            path.push(name);
        }
    }
    let root = root.ok_or_else(|| bad("no <fmiModelDescription> element"))?;
    let cs = cs.ok_or_else(|| bad("no <CoSimulation> element: not a co-simulation FMU"))?;
    let text = |attrs: &[(String, String)], key: &str| -> Result<String, Error> {
        get(attrs, key)
            .map(str::to_owned)
            .ok_or_else(|| bad(format!("no {key}")))
    };
    for (vr, _) in &outputs {
        if !variables
            .iter()
            .any(|v: &ScalarVariable| v.value_reference == *vr)
        {
            return Err(bad(format!(
                "ModelStructure: output value reference {vr} is no variable"
            )));
        }
    }
    Ok(ModelDescription {
        fmi_version: text(&root, "fmiVersion")?,
        model_name: text(&root, "modelName")?,
        guid: text(&root, "instantiationToken")?,
        model_identifier: text(&cs, "modelIdentifier")?,
        can_get_and_set_fmu_state: flag(&cs, "canGetAndSetFMUState")?,
        can_serialize_fmu_state: flag(&cs, "canSerializeFMUState")?,
        // FMI 3.0 has no input derivatives: inputs are held over a step.
        can_interpolate_inputs: false,
        can_handle_variable_step: flag(&cs, "canHandleVariableCommunicationStepSize")?,
        max_output_derivative_order: number(&cs, "maxOutputDerivativeOrder")?.unwrap_or(0),
        variables,
        default_experiment: experiment,
        output_dependencies: outputs,
    })
}

/// The `fmiVersion` of a description's root element.
pub fn fmi_version(xml: &str) -> Result<String, Error> {
    let mut reader = Reader::from_str(xml);
    loop {
        match reader.read_event() {
            Ok(Event::Start(e) | Event::Empty(e)) => {
                let attrs = attributes(&e)?;
                return get(&attrs, "fmiVersion")
                    .map(str::to_owned)
                    .ok_or_else(|| bad("the root element has no fmiVersion"));
            }
            Ok(Event::Eof) => return Err(bad("no root element")),
            Err(e) => return Err(bad(format!("at byte {}: {e}", reader.buffer_position()))),
            Ok(_) => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const XML: &str = r#"<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="m" instantiationToken="{t}">
  <CoSimulation modelIdentifier="m" canGetAndSetFMUState="true" canHandleVariableCommunicationStepSize="true"/>
  <TypeDefinitions><Float64Type name="Pos" min="0" max="5"/></TypeDefinitions>
  <DefaultExperiment startTime="0" stopTime="2" stepSize="0.01"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous"/>
    <Float64 name="x" valueReference="1" causality="output" declaredType="Pos" max="4"/>
    <Int32 name="n" valueReference="2" causality="parameter" variability="fixed" start="3"/>
    <Boolean name="b" valueReference="3" causality="input" start="true"/>
    <String name="s" valueReference="4" causality="parameter" variability="fixed"><Start value="a &amp; b"/></String>
  </ModelVariables>
  <ModelStructure><Output valueReference="1" dependencies="3"/></ModelStructure>
</fmiModelDescription>"#;

    #[test]
    fn an_fmi3_description_reads_into_the_master_s_types() {
        assert_eq!(fmi_version(XML).unwrap(), "3.0");
        let md = parse3(XML).unwrap();
        assert_eq!(
            (md.guid.as_str(), md.model_identifier.as_str()),
            ("{t}", "m")
        );
        assert!(md.can_get_and_set_fmu_state && !md.can_serialize_fmu_state);
        assert!(!md.can_interpolate_inputs && md.can_handle_variable_step);
        assert_eq!(
            md.default_experiment.as_ref().unwrap().step_size,
            Some(0.01)
        );
        let v = |n: &str| md.variable(n).unwrap().clone();
        assert_eq!(v("time").causality, Causality::Independent);
        // The range: the variable's own max, its declared type's min.
        assert_eq!(
            (v("x").ty, v("x").min, v("x").max),
            (VarType::Real, Some(0.0), Some(4.0))
        );
        assert_eq!(v("x").variability, Variability::Continuous);
        assert_eq!(
            (v("n").ty, v("n").start.as_deref()),
            (VarType::Integer, Some("3"))
        );
        // Not a float: discrete unless said otherwise.
        assert_eq!(
            (v("b").ty, v("b").variability),
            (VarType::Boolean, Variability::Discrete)
        );
        assert_eq!(v("s").start.as_deref(), Some("a & b"));
        assert_eq!(md.output_dependencies, vec![(1, Some(vec![3]))]);
    }

    #[test]
    fn what_the_master_does_not_drive_is_refused_by_name() {
        for (from, to, says) in [
            (
                r#"<Int32 name="n""#,
                r#"<Float32 name="n""#,
                "n is of type Float32",
            ),
            (
                r#"<Int32 name="n""#,
                r#"<Binary name="n""#,
                "n is of type Binary",
            ),
            ("<CoSimulation ", "<ModelExchange ", "no <CoSimulation>"),
            (
                r#"causality="parameter" variability="fixed" start="3""#,
                r#"causality="structuralParameter""#,
                "causality=\"structuralParameter\"",
            ),
            (
                r#"dependencies="3""#,
                r#"dependencies="x""#,
                "is not a value reference",
            ),
            (
                r#"<Output valueReference="1""#,
                r#"<Output valueReference="9""#,
                "output value reference 9 is no variable",
            ),
        ] {
            assert!(XML.contains(from), "{from}");
            let e = parse3(&XML.replace(from, to)).unwrap_err().to_string();
            assert!(e.contains(says), "{to}: {e}");
        }
        let array = XML.replace(
            r#"<Float64 name="x" valueReference="1" causality="output" declaredType="Pos" max="4"/>"#,
            r#"<Float64 name="x" valueReference="1" causality="output"><Dimension start="3"/></Float64>"#,
        );
        assert!(parse3(&array)
            .unwrap_err()
            .to_string()
            .contains("x is an array"));
    }

    #[test]
    fn validate3_names_each_broken_rule() {
        assert!(crate::validate::validate3(&parse3(XML).unwrap()).is_empty());
        for (from, to, says) in [
            (
                r#"name="n" valueReference="2""#,
                r#"name="n" valueReference="1""#,
                "valueReference 1 is another variable's too",
            ),
            (
                r#"causality="independent""#,
                r#"causality="local""#,
                "0 independent variables",
            ),
            (
                r#"<Output valueReference="1" dependencies="3"/>"#,
                "",
                "output x is not in ModelStructure",
            ),
            (
                r#"dependencies="3""#,
                r#"dependencies="7""#,
                "depends on value reference 7, which is no variable",
            ),
            (r#"start="3""#, r#"start="x""#, "n: start"),
            (r#"max="4""#, r#"max="-1""#, "min 0 is above max -1"),
            (
                r#"name="b" valueReference="3" causality="input" start="true""#,
                r#"name="b" valueReference="3" causality="input""#,
                "needs a start value",
            ),
            (
                r#"<Boolean name="b" valueReference="3" causality="input" start="true"/>"#,
                r#"<Int32 name="b" valueReference="3" causality="input" variability="continuous" start="1"/>"#,
                "only a Float64 can be continuous",
            ),
            (
                r#"stepSize="0.01""#,
                r#"stepSize="-1""#,
                "stepSize must be positive",
            ),
        ] {
            assert!(XML.contains(from), "{from}");
            let p = crate::validate::validate3(&parse3(&XML.replace(from, to)).unwrap());
            assert!(p.iter().any(|p| p.contains(says)), "{to}: {p:?}");
        }
    }
}
