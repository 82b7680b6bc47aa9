//! SSP 1.0 parameter sets (`ssv:ParameterSet`): a `.ssv` file, or a binding's inline set.
//! The SSP reader ([`crate::ssp`]) reads them here; the project's packaging (xtask) reads,
//! edits and writes them with the same types.

use quick_xml::events::{BytesDecl, BytesEnd, BytesStart, BytesText, Event};
use serde::{Deserialize, Serialize};

use crate::fmu::Value;

/// The SSV namespace, which a `.ssv` document declares as `xmlns:ssv`.
pub const NAMESPACE: &str = crate::ssp_xml::SSV;

/// A parameter set: its `(name, value)` pairs in the order given, each name once.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct ParameterSet {
    pub version: Option<String>,
    pub name: Option<String>,
    pub parameters: Vec<(String, Value)>,
}

/// Why the parameters of a set do not make a [`ParameterSet`].
#[derive(Debug, Clone, PartialEq)]
pub enum Invalid {
    /// A name given twice.
    Twice(String),
    /// A parameter without a value, or with one its type does not parse.
    Value(String),
}

impl std::fmt::Display for Invalid {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Invalid::Twice(name) => write!(f, "parameter {name} is given twice"),
            Invalid::Value(msg) => f.write_str(msg),
        }
    }
}

// The serde shapes, read from the document as `ssp_xml::resolve` gives it and written with
// the `ssv:` prefix (the mapping matches names without their prefix). The SSP reader reads no
// attribute of the set (a malformed one would refuse a set it runs); `parse` reads them in
// `Header`.
#[derive(Debug, PartialEq, Deserialize)]
pub(crate) struct RawSet {
    #[serde(rename = "Parameters")]
    parameters: RawParameters,
}

#[derive(Deserialize)]
struct Header {
    #[serde(rename = "@version")]
    version: Option<String>,
    #[serde(rename = "@name")]
    name: Option<String>,
}

#[derive(Debug, PartialEq, Deserialize)]
struct RawParameters {
    #[serde(rename = "Parameter", default)]
    parameters: Vec<RawParameter>,
}

/// One `ssv:Parameter`, as read and as [`ParameterSet`] writes it.
#[derive(Debug, Default, PartialEq, Serialize, Deserialize)]
struct RawParameter {
    #[serde(rename = "@name")]
    name: String,
    #[serde(
        rename(serialize = "ssv:Real", deserialize = "Real"),
        skip_serializing_if = "Option::is_none"
    )]
    real: Option<Typed>,
    #[serde(
        rename(serialize = "ssv:Integer", deserialize = "Integer"),
        skip_serializing_if = "Option::is_none"
    )]
    integer: Option<Typed>,
    #[serde(
        rename(serialize = "ssv:Boolean", deserialize = "Boolean"),
        skip_serializing_if = "Option::is_none"
    )]
    boolean: Option<Typed>,
    #[serde(
        rename(serialize = "ssv:String", deserialize = "String"),
        skip_serializing_if = "Option::is_none"
    )]
    string: Option<Typed>,
}

#[derive(Debug, PartialEq, Serialize, Deserialize)]
struct Typed {
    #[serde(rename = "@value")]
    value: String,
}

impl RawParameter {
    fn of(name: &str, value: &Value) -> RawParameter {
        let typed = |value: String| Some(Typed { value });
        let mut p = RawParameter {
            name: name.to_owned(),
            ..RawParameter::default()
        };
        match value {
            Value::Real(x) => p.real = typed(x.to_string()),
            Value::Integer(i) => p.integer = typed(i.to_string()),
            Value::Boolean(b) => p.boolean = typed(b.to_string()),
            Value::String(s) => p.string = typed(s.clone()),
        }
        p
    }
}

impl RawParameter {
    fn value(&self) -> Result<Value, Invalid> {
        let parse_err = |t: &str, v: &str| {
            Invalid::Value(format!(
                "parameter {}: {:?} is not a {t}",
                self.name,
                crate::archive::short_text(v)
            ))
        };
        if let Some(t) = &self.real {
            t.value
                .trim()
                .parse::<f64>()
                .ok()
                .filter(|x| x.is_finite())
                .map(Value::Real)
                .ok_or_else(|| parse_err("finite Real", &t.value))
        } else if let Some(t) = &self.integer {
            t.value
                .trim()
                .parse()
                .map(Value::Integer)
                .map_err(|_| parse_err("Integer", &t.value))
        } else if let Some(t) = &self.boolean {
            match t.value.trim() {
                "true" | "1" => Ok(Value::Boolean(true)),
                "false" | "0" => Ok(Value::Boolean(false)),
                v => Err(parse_err("Boolean", v)),
            }
        } else if let Some(t) = &self.string {
            Ok(Value::String(t.value.clone()))
        } else {
            Err(Invalid::Value(format!(
                "parameter {} has no Real, Integer, Boolean or String value",
                self.name
            )))
        }
    }
}

impl RawSet {
    /// Reads a `.ssv` document (its root an `ssv:ParameterSet`).
    pub(crate) fn from_document(xml: &str) -> Result<RawSet, String> {
        let xml = crate::ssp_xml::resolve(xml, "ParameterSet", NAMESPACE)?;
        quick_xml::de::from_str(&xml).map_err(|e| e.to_string())
    }

    /// The typed parameters; the first problem in document order otherwise.
    pub(crate) fn typed(&self) -> Result<Vec<(String, Value)>, Invalid> {
        let mut seen = std::collections::HashSet::new();
        self.parameters
            .parameters
            .iter()
            .map(|p| {
                if !seen.insert(p.name.as_str()) {
                    return Err(Invalid::Twice(p.name.clone()));
                }
                Ok((p.name.clone(), p.value()?))
            })
            .collect()
    }
}

impl ParameterSet {
    /// Reads a `.ssv` document.
    pub fn parse(xml: &str) -> Result<ParameterSet, String> {
        crate::description::check_xml(xml)?;
        let xml = crate::ssp_xml::resolve(xml, "ParameterSet", NAMESPACE)?;
        let header: Header = quick_xml::de::from_str(&xml).map_err(|e| e.to_string())?;
        let raw: RawSet = quick_xml::de::from_str(&xml).map_err(|e| e.to_string())?;
        Ok(ParameterSet {
            version: header.version,
            name: header.name,
            parameters: raw.typed().map_err(|e| e.to_string())?,
        })
    }

    pub fn get(&self, name: &str) -> Option<&Value> {
        self.parameters
            .iter()
            .find(|(n, _)| n == name)
            .map(|(_, v)| v)
    }

    /// Gives `name` the value `value`: in its place if the set has it, else at the end.
    pub fn set(&mut self, name: &str, value: Value) {
        match self.parameters.iter_mut().find(|(n, _)| n == name) {
            Some((_, v)) => *v = value,
            None => self.parameters.push((name.to_owned(), value)),
        }
    }

    /// The set as a `.ssv` document.
    pub fn to_document(&self) -> String {
        self.write(0, true)
    }

    /// The set as an inline `ssv:ParameterSet` element that starts at column `indent` (the
    /// caller places it there); an enclosing element declares the namespace.
    pub fn to_element(&self, indent: usize) -> String {
        self.write(indent, false)
    }

    /// One parameter a line, its value on the same line; two spaces a level.
    fn write(&self, indent: usize, document: bool) -> String {
        // Writing to a Vec cannot fail.
        const MEMORY: &str = "writing to memory";
        let mut w = quick_xml::Writer::new(Vec::new());
        let line =
            |n: usize| Event::Text(BytesText::new(&format!("\n{}", " ".repeat(n))).into_owned());
        let mut events = Vec::new();
        if document {
            events.push(Event::Decl(BytesDecl::new("1.0", Some("UTF-8"), None)));
            events.push(line(0));
        }
        let mut set = BytesStart::new("ssv:ParameterSet");
        if document {
            set.push_attribute(("xmlns:ssv", NAMESPACE));
        }
        for (key, value) in [("version", &self.version), ("name", &self.name)] {
            if let Some(v) = value {
                set.push_attribute((key, v.as_str()));
            }
        }
        events.extend([
            Event::Start(set),
            line(indent + 2),
            Event::Start(BytesStart::new("ssv:Parameters")),
        ]);
        for e in events {
            w.write_event(e).expect(MEMORY);
        }
        for (name, value) in &self.parameters {
            w.write_event(line(indent + 4)).expect(MEMORY);
            w.write_serializable("ssv:Parameter", &RawParameter::of(name, value))
                .expect(MEMORY);
        }
        let mut end = vec![
            line(indent + 2),
            Event::End(BytesEnd::new("ssv:Parameters")),
            line(indent),
            Event::End(BytesEnd::new("ssv:ParameterSet")),
        ];
        if document {
            end.push(line(0));
        }
        for e in end {
            w.write_event(e).expect(MEMORY);
        }
        String::from_utf8(w.into_inner()).expect("the writer writes UTF-8")
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_set_reads_and_writes_back_every_type() {
        let text = format!(
            r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="{NAMESPACE}" version="1.0" name="p">
  <ssv:Parameters>
    <ssv:Parameter name="a.x"><ssv:Real value="-0.00125"/></ssv:Parameter>
    <ssv:Parameter name="a.n"><ssv:Integer value="3"/></ssv:Parameter>
    <ssv:Parameter name="a.b"><ssv:Boolean value="true"/></ssv:Parameter>
    <ssv:Parameter name="a.s"><ssv:String value="&lt;&amp;&quot;"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#
        );
        let set = ParameterSet::parse(&text).unwrap();
        assert_eq!(set.name.as_deref(), Some("p"));
        assert_eq!(set.get("a.s"), Some(&Value::String("<&\"".into())));
        assert_eq!(set.get("a.b"), Some(&Value::Boolean(true)));
        assert_eq!(set.to_document(), text);
        let mut inline = set.clone();
        inline.parameters.truncate(1);
        assert_eq!(
            inline.to_element(4),
            "<ssv:ParameterSet version=\"1.0\" name=\"p\">\n      <ssv:Parameters>\n        \
             <ssv:Parameter name=\"a.x\"><ssv:Real value=\"-0.00125\"/></ssv:Parameter>\n      \
             </ssv:Parameters>\n    </ssv:ParameterSet>"
        );
    }

    #[test]
    fn a_name_given_twice_or_a_bad_value_is_refused() {
        let set = |body: &str| {
            ParameterSet::parse(&format!(
                "<ssv:ParameterSet xmlns:ssv=\"{NAMESPACE}\"><ssv:Parameters>{body}\
                 </ssv:Parameters></ssv:ParameterSet>"
            ))
        };
        let x = "<ssv:Parameter name=\"x\"><ssv:Real value=\"1\"/></ssv:Parameter>";
        assert_eq!(
            set(&format!("{x}{x}")).unwrap_err(),
            "parameter x is given twice"
        );
        assert_eq!(
            set("<ssv:Parameter name=\"y\"><ssv:Integer value=\"1.5\"/></ssv:Parameter>")
                .unwrap_err(),
            "parameter y: \"1.5\" is not a Integer"
        );
        assert_eq!(
            set("<ssv:Parameter name=\"z\"/>").unwrap_err(),
            "parameter z has no Real, Integer, Boolean or String value"
        );
    }
}
