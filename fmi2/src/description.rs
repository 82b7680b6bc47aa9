//! The elements of `modelDescription.xml` (FMI 2.0, chapter 2.2) as serde types: `fmu-src`
//! writes a model's description with them and `fmi-master` reads and validates any FMU's.
//!
//! One set for both directions: what the writer always gives and a reader must still accept
//! absent is an `Option`, skipped when `None`; attributes neither side uses are not declared
//! (serde ignores them, and unknown elements too, when reading). Fields are in the order the
//! writer puts them in the file: the serializer follows it, the deserializer accepts any.

use serde::{Deserialize, Serialize};

use crate::{Causality, Initial, Variability};

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
#[serde(rename = "fmiModelDescription")]
pub struct FmiModelDescription {
    #[serde(rename = "@fmiVersion")]
    pub fmi_version: String,
    #[serde(rename = "@modelName")]
    pub model_name: String,
    #[serde(rename = "@guid")]
    pub guid: String,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    #[serde(rename = "@author", skip_serializing_if = "Option::is_none")]
    pub author: Option<String>,
    #[serde(rename = "@version", skip_serializing_if = "Option::is_none")]
    pub version: Option<String>,
    #[serde(rename = "@generationTool", skip_serializing_if = "Option::is_none")]
    pub generation_tool: Option<String>,
    #[serde(
        rename = "@variableNamingConvention",
        skip_serializing_if = "Option::is_none"
    )]
    pub variable_naming_convention: Option<String>,
    #[serde(
        rename = "@numberOfEventIndicators",
        skip_serializing_if = "Option::is_none"
    )]
    pub number_of_event_indicators: Option<u32>,
    #[serde(rename = "CoSimulation", skip_serializing_if = "Option::is_none")]
    pub co_simulation: Option<CoSimulation>,
    #[serde(rename = "UnitDefinitions", skip_serializing_if = "Option::is_none")]
    pub unit_definitions: Option<UnitDefinitions>,
    #[serde(rename = "TypeDefinitions", skip_serializing_if = "Option::is_none")]
    pub type_definitions: Option<TypeDefinitions>,
    #[serde(rename = "LogCategories", skip_serializing_if = "Option::is_none")]
    pub log_categories: Option<LogCategories>,
    #[serde(rename = "DefaultExperiment", skip_serializing_if = "Option::is_none")]
    pub default_experiment: Option<DefaultExperiment>,
    #[serde(rename = "ModelVariables", skip_serializing_if = "Option::is_none")]
    pub model_variables: Option<ModelVariables>,
    #[serde(rename = "ModelStructure", skip_serializing_if = "Option::is_none")]
    pub model_structure: Option<ModelStructure>,
}

/// The capability flags; each one absent is `false` (`0` for the derivative order).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct CoSimulation {
    #[serde(rename = "@modelIdentifier")]
    pub model_identifier: String,
    #[serde(
        rename = "@needsExecutionTool",
        skip_serializing_if = "Option::is_none"
    )]
    pub needs_execution_tool: Option<bool>,
    #[serde(
        rename = "@canHandleVariableCommunicationStepSize",
        skip_serializing_if = "Option::is_none"
    )]
    pub can_handle_variable_communication_step_size: Option<bool>,
    #[serde(
        rename = "@canInterpolateInputs",
        skip_serializing_if = "Option::is_none"
    )]
    pub can_interpolate_inputs: Option<bool>,
    #[serde(
        rename = "@maxOutputDerivativeOrder",
        skip_serializing_if = "Option::is_none"
    )]
    pub max_output_derivative_order: Option<u32>,
    // The standard's own spelling.
    #[serde(
        rename = "@canRunAsynchronuously",
        skip_serializing_if = "Option::is_none"
    )]
    pub can_run_asynchronuously: Option<bool>,
    #[serde(
        rename = "@canBeInstantiatedOnlyOncePerProcess",
        skip_serializing_if = "Option::is_none"
    )]
    pub can_be_instantiated_only_once_per_process: Option<bool>,
    #[serde(
        rename = "@canNotUseMemoryManagementFunctions",
        skip_serializing_if = "Option::is_none"
    )]
    pub can_not_use_memory_management_functions: Option<bool>,
    #[serde(
        rename = "@canGetAndSetFMUstate",
        skip_serializing_if = "Option::is_none"
    )]
    pub can_get_and_set_fmu_state: Option<bool>,
    #[serde(
        rename = "@canSerializeFMUstate",
        skip_serializing_if = "Option::is_none"
    )]
    pub can_serialize_fmu_state: Option<bool>,
    #[serde(
        rename = "@providesDirectionalDerivative",
        skip_serializing_if = "Option::is_none"
    )]
    pub provides_directional_derivative: Option<bool>,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct UnitDefinitions {
    #[serde(rename = "Unit", default)]
    pub units: Vec<Unit>,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Unit {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "BaseUnit", skip_serializing_if = "Option::is_none")]
    pub base_unit: Option<BaseUnit>,
}

/// The SI base-unit exponents of a unit; an absent one is 0, and 0 is not written.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct BaseUnit {
    #[serde(rename = "@kg", default, skip_serializing_if = "is_zero")]
    pub kg: i32,
    #[serde(rename = "@m", default, skip_serializing_if = "is_zero")]
    pub m: i32,
    #[serde(rename = "@s", default, skip_serializing_if = "is_zero")]
    pub s: i32,
    #[serde(rename = "@A", default, skip_serializing_if = "is_zero")]
    pub a: i32,
    #[serde(rename = "@K", default, skip_serializing_if = "is_zero")]
    pub k: i32,
}

fn is_zero(x: &i32) -> bool {
    *x == 0
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TypeDefinitions {
    #[serde(rename = "SimpleType", default)]
    pub types: Vec<SimpleType>,
}

/// A `declaredType`: its Real or Integer attributes, or its enumeration items.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct SimpleType {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none")]
    pub real: Option<TypeAttributes>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none")]
    pub integer: Option<TypeAttributes>,
    #[serde(rename = "Enumeration", skip_serializing_if = "Option::is_none")]
    pub enumeration: Option<EnumerationType>,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct EnumerationType {
    #[serde(rename = "Item", default)]
    pub items: Vec<Item>,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Item {
    #[serde(rename = "@value")]
    pub value: i64,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct LogCategories {
    #[serde(rename = "Category", default)]
    pub categories: Vec<Category>,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Category {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct DefaultExperiment {
    #[serde(rename = "@startTime", skip_serializing_if = "Option::is_none")]
    pub start_time: Option<f64>,
    #[serde(rename = "@stopTime", skip_serializing_if = "Option::is_none")]
    pub stop_time: Option<f64>,
    #[serde(rename = "@stepSize", skip_serializing_if = "Option::is_none")]
    pub step_size: Option<f64>,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelVariables {
    #[serde(rename = "ScalarVariable", default)]
    pub variables: Vec<ScalarVariable>,
}

/// A variable; exactly one of its type elements is given (a reader finds out with
/// [`ScalarVariable::type_element`]). Absent causality and variability are the defaults of
/// [`Causality`] and [`Variability`].
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ScalarVariable {
    #[serde(rename = "@name")]
    pub name: String,
    #[serde(rename = "@valueReference")]
    pub value_reference: u32,
    #[serde(rename = "@description", skip_serializing_if = "Option::is_none")]
    pub description: Option<String>,
    #[serde(rename = "@causality", skip_serializing_if = "Option::is_none")]
    pub causality: Option<Causality>,
    #[serde(rename = "@variability", skip_serializing_if = "Option::is_none")]
    pub variability: Option<Variability>,
    #[serde(rename = "@initial", skip_serializing_if = "Option::is_none")]
    pub initial: Option<Initial>,
    #[serde(rename = "Real", skip_serializing_if = "Option::is_none")]
    pub real: Option<TypeAttributes>,
    #[serde(rename = "Integer", skip_serializing_if = "Option::is_none")]
    pub integer: Option<TypeAttributes>,
    #[serde(rename = "Boolean", skip_serializing_if = "Option::is_none")]
    pub boolean: Option<TypeAttributes>,
    #[serde(rename = "String", skip_serializing_if = "Option::is_none")]
    pub string: Option<TypeAttributes>,
    #[serde(rename = "Enumeration", skip_serializing_if = "Option::is_none")]
    pub enumeration: Option<TypeAttributes>,
}

/// The attributes of a type element that either side uses. Numbers stay text: a reader
/// reports one that does not parse, naming the variable, rather than refusing the file.
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct TypeAttributes {
    #[serde(rename = "@declaredType", skip_serializing_if = "Option::is_none")]
    pub declared_type: Option<String>,
    #[serde(rename = "@unit", skip_serializing_if = "Option::is_none")]
    pub unit: Option<String>,
    #[serde(rename = "@min", skip_serializing_if = "Option::is_none")]
    pub min: Option<String>,
    #[serde(rename = "@max", skip_serializing_if = "Option::is_none")]
    pub max: Option<String>,
    #[serde(rename = "@start", skip_serializing_if = "Option::is_none")]
    pub start: Option<String>,
}

impl ScalarVariable {
    /// The first of the variable's type elements that is given, with its element name
    /// ("Real", "Integer", "Boolean", "String" or "Enumeration").
    pub fn type_element(&self) -> Option<(&'static str, &TypeAttributes)> {
        [
            ("Real", &self.real),
            ("Integer", &self.integer),
            ("Boolean", &self.boolean),
            ("String", &self.string),
            ("Enumeration", &self.enumeration),
        ]
        .into_iter()
        .find_map(|(n, t)| t.as_ref().map(|t| (n, t)))
    }
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct ModelStructure {
    #[serde(rename = "Outputs", skip_serializing_if = "Option::is_none")]
    pub outputs: Option<Unknowns>,
    #[serde(rename = "InitialUnknowns", skip_serializing_if = "Option::is_none")]
    pub initial_unknowns: Option<Unknowns>,
}

#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Unknowns {
    #[serde(rename = "Unknown", default)]
    pub unknowns: Vec<Unknown>,
}

/// A 1-based index into ModelVariables, and the indices it depends on, space-separated
/// (absent: possibly on all).
#[derive(Debug, Clone, Default, PartialEq, Serialize, Deserialize)]
pub struct Unknown {
    #[serde(rename = "@index")]
    pub index: usize,
    #[serde(rename = "@dependencies", skip_serializing_if = "Option::is_none")]
    pub dependencies: Option<String>,
}

impl FmiModelDescription {
    /// Reads a model description. It does not bound the nesting: a caller reading hostile
    /// files checks that first (the mapping recurses per level).
    pub fn from_xml(xml: &str) -> Result<Self, quick_xml::DeError> {
        quick_xml::de::from_str(xml)
    }

    /// The document: the XML declaration, then the elements indented by two spaces a level.
    pub fn to_xml(&self) -> String {
        let mut body = String::new();
        let mut ser = quick_xml::se::Serializer::new(&mut body);
        ser.indent(' ', 2);
        self.serialize(ser)
            .expect("a model description serializes to a String");
        format!("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n{body}\n")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Written and read back, a description is the same one; absent attributes stay absent.
    #[test]
    fn a_description_reads_back_what_it_writes() {
        let md = FmiModelDescription {
            fmi_version: "2.0".into(),
            model_name: "m".into(),
            guid: "{g}".into(),
            description: Some("a <model> & \"more\"".into()),
            number_of_event_indicators: Some(0),
            co_simulation: Some(CoSimulation {
                model_identifier: "m".into(),
                can_get_and_set_fmu_state: Some(true),
                max_output_derivative_order: Some(1),
                ..Default::default()
            }),
            unit_definitions: Some(UnitDefinitions {
                units: vec![Unit {
                    name: "N".into(),
                    base_unit: Some(BaseUnit {
                        kg: 1,
                        m: 1,
                        s: -2,
                        ..Default::default()
                    }),
                }],
            }),
            default_experiment: Some(DefaultExperiment {
                start_time: Some(0.0),
                stop_time: Some(10.0),
                step_size: Some(0.001),
            }),
            model_variables: Some(ModelVariables {
                variables: vec![ScalarVariable {
                    name: "y".into(),
                    value_reference: 3,
                    causality: Some(Causality::Output),
                    variability: Some(Variability::Continuous),
                    initial: Some(Initial::Calculated),
                    real: Some(TypeAttributes {
                        unit: Some("N".into()),
                        min: Some("-1".into()),
                        ..Default::default()
                    }),
                    ..Default::default()
                }],
            }),
            model_structure: Some(ModelStructure {
                outputs: Some(Unknowns {
                    unknowns: vec![Unknown {
                        index: 1,
                        dependencies: Some(String::new()),
                    }],
                }),
                initial_unknowns: None,
            }),
            ..Default::default()
        };
        let xml = md.to_xml();
        assert!(xml.contains(
            "<ScalarVariable name=\"y\" valueReference=\"3\" causality=\"output\" \
             variability=\"continuous\" initial=\"calculated\">\n      \
             <Real unit=\"N\" min=\"-1\"/>"
        ));
        assert!(
            xml.contains("<BaseUnit kg=\"1\" m=\"1\" s=\"-2\"/>"),
            "{xml}"
        );
        assert!(!xml.contains("InitialUnknowns") && !xml.contains("author"));
        assert_eq!(FmiModelDescription::from_xml(&xml).unwrap(), md);
        let v = &md.model_variables.as_ref().unwrap().variables[0];
        assert_eq!(v.type_element().map(|t| t.0), Some("Real"));
    }

    /// A reader takes elements in any order and skips what it does not know.
    #[test]
    fn any_order_and_unknown_elements_are_read() {
        let md = FmiModelDescription::from_xml(
            r#"<fmiModelDescription guid="g" fmiVersion="2.0" modelName="m" vendor="x">
  <VendorAnnotations><Tool name="t"><x/></Tool></VendorAnnotations>
  <ModelVariables>
    <ScalarVariable valueReference="7" name="b"><Annotations/><Boolean/></ScalarVariable>
  </ModelVariables>
  <CoSimulation modelIdentifier="m" canInterpolateInputs="true"/>
</fmiModelDescription>"#,
        )
        .unwrap();
        let cs = md.co_simulation.unwrap();
        assert_eq!(cs.can_interpolate_inputs, Some(true));
        assert_eq!(cs.can_serialize_fmu_state, None);
        let v = &md.model_variables.unwrap().variables[0];
        assert_eq!((v.name.as_str(), v.value_reference), ("b", 7));
        assert_eq!(v.type_element().map(|t| t.0), Some("Boolean"));
        assert_eq!(v.causality, None);
    }
}
