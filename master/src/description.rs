//! What the master reads of a `modelDescription.xml`: enough to drive any FMI 2.0 CS FMU, and the
//! FMI 3.0 CS FMUs of Float64, Int32, Boolean and String variables ([`crate::description3`]).

use fmi2::description::{FmiModelDescription, TypeAttributes};
use fmi2::{Causality, Initial, Variability};

use crate::Error;

#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum VarType {
    Real,
    Integer,
    Boolean,
    String,
    Enumeration,
}

impl VarType {
    /// The FMI function family the type is read and written with (an Enumeration's is
    /// fmi2GetInteger / fmi2SetInteger).
    pub fn api(self) -> VarType {
        match self {
            VarType::Enumeration => VarType::Integer,
            t => t,
        }
    }
}

#[derive(Debug, Clone, PartialEq)]
pub struct ScalarVariable {
    pub name: String,
    pub value_reference: u32,
    pub causality: Causality,
    pub variability: Variability,
    pub initial: Option<Initial>,
    pub ty: VarType,
    pub start: Option<String>,
    pub unit: Option<String>,
    pub description: Option<String>,
    /// The declared range: the variable's `min` and `max`, else its declaredType's (`None`
    /// where not declared or not a number).
    pub min: Option<f64>,
    pub max: Option<f64>,
}

/// The description's `DefaultExperiment`, as the schema reads it.
pub use fmi2::description::DefaultExperiment;

#[derive(Debug, Clone, PartialEq)]
pub struct ModelDescription {
    pub fmi_version: String,
    pub model_name: String,
    pub guid: String,
    pub model_identifier: String,
    pub can_get_and_set_fmu_state: bool,
    pub can_serialize_fmu_state: bool,
    pub can_interpolate_inputs: bool,
    /// canHandleVariableCommunicationStepSize: whether the steps may differ (a shortened last
    /// step to the stop time is a different step).
    pub can_handle_variable_step: bool,
    pub max_output_derivative_order: u32,
    pub variables: Vec<ScalarVariable>,
    pub default_experiment: Option<DefaultExperiment>,
    /// ModelStructure/Outputs: each output's value reference and the value references it
    /// depends on directly (`None`: no `dependencies` attribute, so possibly on every input).
    pub output_dependencies: Vec<(u32, Option<Vec<u32>>)>,
}

impl ModelDescription {
    /// Reads an FMI 2.0 or FMI 3.0 description ([`crate::description3`]).
    pub fn parse(xml: &str) -> Result<Self, Error> {
        check_xml(xml).map_err(Error::Description)?;
        match crate::description3::fmi_version(xml) {
            Ok(v) if v.starts_with("3.") => return crate::description3::parse3(xml),
            Ok(v) if v != "2.0" => {
                return Err(Error::Description(format!(
                    "fmiVersion is {}, this master drives FMI 2.0 and 3.0",
                    crate::archive::short_text(&v)
                )))
            }
            _ => {}
        }
        let raw = FmiModelDescription::from_xml(xml)
            .map_err(|e| Error::Description(crate::archive::clip(&e.to_string(), 300)))?;
        let cs = raw.co_simulation.ok_or_else(|| {
            Error::Description("no <CoSimulation> element: not a co-simulation FMU".into())
        })?;
        let simple_types = raw
            .type_definitions
            .as_ref()
            .map_or(&[][..], |d| &d.types[..]);
        let bound = |x: &Option<String>| {
            x.as_deref()
                .and_then(|x| x.trim().parse::<f64>().ok())
                .filter(|x| !x.is_nan())
        };
        let variables = raw
            .model_variables
            .map(|m| m.variables)
            .unwrap_or_default()
            .into_iter()
            .map(|v| {
                let Some((name, t)) = v.type_element() else {
                    return Err(Error::Description(format!(
                        "variable {} has no type",
                        v.name
                    )));
                };
                let ty = match name {
                    "Real" => VarType::Real,
                    "Integer" => VarType::Integer,
                    "Boolean" => VarType::Boolean,
                    "String" => VarType::String,
                    _ => VarType::Enumeration,
                };
                let t = t.clone();
                let declared = simple_types
                    .iter()
                    .find(|s| Some(&s.name) == t.declared_type.as_ref())
                    .and_then(|s| s.real.as_ref().or(s.integer.as_ref()));
                let range = |own: &Option<String>, of: fn(&TypeAttributes) -> &Option<String>| {
                    bound(own).or_else(|| declared.and_then(|d| bound(of(d))))
                };
                Ok(ScalarVariable {
                    min: range(&t.min, |d| &d.min),
                    max: range(&t.max, |d| &d.max),
                    name: v.name,
                    value_reference: v.value_reference,
                    causality: v.causality.unwrap_or_default(),
                    variability: v.variability.unwrap_or_default(),
                    initial: v.initial,
                    ty,
                    start: t.start,
                    unit: t.unit,
                    description: v.description,
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let by_index = |i: usize| -> Result<u32, Error> {
            variables
                .get(i.wrapping_sub(1))
                .map(|v| v.value_reference)
                .ok_or_else(|| {
                    Error::Description(format!(
                        "ModelStructure refers to variable index {i}, which does not exist"
                    ))
                })
        };
        let mut output_dependencies = Vec::new();
        for u in raw
            .model_structure
            .and_then(|m| m.outputs)
            .map(|o| o.unknowns)
            .unwrap_or_default()
        {
            let deps = match &u.dependencies {
                None => None,
                Some(list) => Some(
                    list.split_whitespace()
                        .map(|d| {
                            d.parse::<usize>()
                                .map_err(|_| {
                                    Error::Description(format!(
                                        "ModelStructure: dependency {d:?} is not an index"
                                    ))
                                })
                                .and_then(by_index)
                        })
                        .collect::<Result<Vec<_>, _>>()?,
                ),
            };
            output_dependencies.push((by_index(u.index)?, deps));
        }
        Ok(ModelDescription {
            fmi_version: raw.fmi_version,
            model_name: raw.model_name,
            guid: raw.guid,
            model_identifier: cs.model_identifier,
            can_get_and_set_fmu_state: cs.can_get_and_set_fmu_state.unwrap_or(false),
            can_serialize_fmu_state: cs.can_serialize_fmu_state.unwrap_or(false),
            can_interpolate_inputs: cs.can_interpolate_inputs.unwrap_or(false),
            can_handle_variable_step: cs
                .can_handle_variable_communication_step_size
                .unwrap_or(false),
            max_output_derivative_order: cs.max_output_derivative_order.unwrap_or(0),
            variables,
            default_experiment: raw.default_experiment,
            output_dependencies,
        })
    }

    pub fn variable(&self, name: &str) -> Result<&ScalarVariable, Error> {
        self.variables
            .iter()
            .find(|v| v.name == name)
            .ok_or_else(|| Error::UnknownVariable {
                model: self.model_identifier.clone(),
                name: name.to_owned(),
            })
    }

    pub fn outputs(&self) -> impl Iterator<Item = &ScalarVariable> {
        self.variables
            .iter()
            .filter(|v| v.causality == Causality::Output)
    }

    /// Whether output `vr` may depend directly on the input `input` (true where the model
    /// description does not say otherwise).
    pub fn depends_directly(&self, vr: u32, input: u32) -> bool {
        match self.output_dependencies.iter().find(|(o, _)| *o == vr) {
            Some((_, Some(deps))) => deps.contains(&input),
            _ => true,
        }
    }
}

/// The deepest element nesting read (a model description nests 5 deep, an SSD about 8): the
/// serde mapping recurses per level, and a hostile file 10^5 deep would overflow the stack.
pub const XML_DEPTH: usize = 64;

/// Refuses XML nested deeper than [`XML_DEPTH`] before it is mapped; other syntax errors are
/// left to the mapping, which names them.
pub fn check_xml(xml: &str) -> Result<(), String> {
    let mut reader = quick_xml::Reader::from_str(xml);
    let mut depth = 0usize;
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Start(_)) => {
                depth += 1;
                if depth > XML_DEPTH {
                    return Err(format!(
                        "elements nested more than {XML_DEPTH} deep (at byte {})",
                        reader.buffer_position()
                    ));
                }
            }
            Ok(quick_xml::events::Event::End(_)) => depth = depth.saturating_sub(1),
            Ok(quick_xml::events::Event::Eof) | Err(_) => return Ok(()),
            Ok(_) => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_come_from_the_variable_else_its_declared_type() {
        let xml = r#"<fmiModelDescription fmiVersion="2.0" modelName="m" guid="g">
  <CoSimulation modelIdentifier="m"/>
  <TypeDefinitions>
    <SimpleType name="Angle"><Real unit="rad" min="-3.2" max="3.2"/></SimpleType>
    <SimpleType name="Count"><Integer min="0"/></SimpleType>
  </TypeDefinitions>
  <ModelVariables>
    <ScalarVariable name="a" valueReference="0"><Real declaredType="Angle"/></ScalarVariable>
    <ScalarVariable name="b" valueReference="1"><Real declaredType="Angle" max="1"/></ScalarVariable>
    <ScalarVariable name="n" valueReference="0"><Integer declaredType="Count"/></ScalarVariable>
    <ScalarVariable name="x" valueReference="2"><Real min="oops"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#;
        let md = ModelDescription::parse(xml).unwrap();
        let range = |n: &str| {
            let v = md.variable(n).unwrap();
            (v.min, v.max)
        };
        assert_eq!(range("a"), (Some(-3.2), Some(3.2)));
        assert_eq!(range("b"), (Some(-3.2), Some(1.0)));
        assert_eq!(range("n"), (Some(0.0), None));
        assert_eq!(range("x"), (None, None), "not a number: no range");
    }

    #[test]
    fn causality_variability_and_initial_are_typed() {
        let md = |attrs: &str| {
            format!(
                r#"<fmiModelDescription fmiVersion="2.0" modelName="m" guid="g">
  <CoSimulation modelIdentifier="m"/>
  <ModelVariables>
    <ScalarVariable name="a" valueReference="0" {attrs}><Real start="0"/></ScalarVariable>
  </ModelVariables>
</fmiModelDescription>"#
            )
        };
        let v = ModelDescription::parse(&md(
            r#"causality="parameter" variability="tunable" initial="exact""#,
        ))
        .unwrap()
        .variables[0]
            .clone();
        assert_eq!(
            (v.causality, v.variability, v.initial),
            (
                Causality::Parameter,
                Variability::Tunable,
                Some(Initial::Exact)
            )
        );
        let v = ModelDescription::parse(&md("")).unwrap().variables[0].clone();
        assert_eq!(
            (v.causality, v.variability, v.initial),
            (Causality::Local, Variability::Continuous, None)
        );
        let e = ModelDescription::parse(&md(r#"causality="Output""#)).unwrap_err();
        assert!(e.to_string().contains("Output"), "{e}");
        assert!(crate::validate(&md(r#"variability="steady""#)).is_err());
    }
}
