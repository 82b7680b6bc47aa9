//! System Structure and Parameterization (SSP 1.0): a `.ssp` archive (its
//! `SystemStructure.ssd` and the FMUs under `resources/`) becomes a [`System`].
//!
//! Read: the components of the top-level system (FMUs, by `source`), the parameter bindings of
//! the system and of its components (an inline `ssv:ParameterSet`, or a `.ssv` file inside the
//! archive named by the binding's `source`, with Real, Integer, Boolean or String values; at
//! system level the names are `component.variable`), the connections between variables of any
//! one type (Real, Integer or Enumeration, Boolean, String) and the `DefaultExperiment`. Names
//! are read by namespace, not by prefix ([`crate::ssp_xml`]); vendor annotations and any other
//! namespace's elements are skipped, as SSP asks. Not read: nested systems, signal dictionaries,
//! parameter mappings, units and unit conversions on connections, and `ssv:Enumeration` values
//! given by item name (give the Integer); a file that needs them is refused with the element
//! named, rather than run differently from what it says.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde::Deserialize;

use crate::archive::Unpacked;
use crate::fmu::{Fmu, Instance, OpenOptions, Value};
use crate::ssv::{Invalid, RawSet};
use crate::system::System;
use crate::Error;

#[derive(Debug, Clone, PartialEq)]
pub struct SspExperiment {
    pub start_time: f64,
    pub stop_time: Option<f64>,
    /// The system's communication step, where it gives one: see [`system_step`].
    pub step_size: Option<f64>,
    /// Where `step_size` came from, for the user.
    pub step_source: String,
}

/// The step a system asks for: SSP 1.0 has no step attribute, so (1) a tool annotation that
/// gives one (OMSimulator's `oms:FixedStepMaster stepSize`, which our systems carry), else
/// (2) the smallest `DefaultExperiment stepSize` of its FMUs. `None` where neither says.
fn system_step(xml: &str, components: &[(String, Arc<Fmu>)]) -> (Option<f64>, String) {
    let mut reader = quick_xml::Reader::from_str(xml);
    loop {
        match reader.read_event() {
            Ok(quick_xml::events::Event::Start(e) | quick_xml::events::Event::Empty(e))
                if e.local_name().as_ref() == "FixedStepMaster" =>
            {
                let step = e
                    .attributes()
                    .flatten()
                    .find(|a| a.key.local_name().as_ref() == "stepSize")
                    .and_then(|a| a.value.trim().parse::<f64>().ok())
                    .filter(|h| h.is_finite() && *h > 0.0);
                if let Some(h) = step {
                    return (Some(h), "the SSD's oms:FixedStepMaster annotation".into());
                }
            }
            Ok(quick_xml::events::Event::Eof) | Err(_) => break,
            _ => {}
        }
    }
    let smallest = components
        .iter()
        .filter_map(|(n, f)| {
            let h = f.description.default_experiment.as_ref()?.step_size?;
            (h.is_finite() && h > 0.0).then_some((h, n))
        })
        .min_by(|a, b| a.0.total_cmp(&b.0));
    match smallest {
        Some((h, n)) => (
            Some(h),
            format!("the smallest DefaultExperiment stepSize of its FMUs ({n})"),
        ),
        None => (None, String::new()),
    }
}

/// A system read from an SSP archive: its instances, connections and parameters.
pub struct SspSystem {
    pub name: String,
    pub system: System,
    pub experiment: SspExperiment,
}

/// An SSP archive read once: its FMUs unpacked and loaded, its bindings and connections
/// resolved. [`SspArchive::instantiate`] makes a fresh [`SspSystem`] from it without unpacking
/// again (a study runs the same system many times).
pub struct SspArchive {
    pub name: String,
    pub experiment: SspExperiment,
    components: Vec<(String, Arc<Fmu>)>,
    /// Component bindings first, then the system's, which take precedence.
    parameters: Vec<(String, String, Value)>,
    connections: Vec<(String, String)>,
}

// The serde shapes of an SSD as `ssp_xml::resolve` gives it (the mapping matches names
// without their prefix).
#[derive(Debug, PartialEq, Deserialize)]
struct Ssd {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@version")]
    version: String,
    #[serde(rename = "System")]
    system: SsdSystem,
    #[serde(rename = "DefaultExperiment")]
    default_experiment: Option<SsdExperiment>,
}

#[derive(Debug, PartialEq, Deserialize)]
struct SsdExperiment {
    #[serde(rename = "@startTime")]
    start_time: Option<f64>,
    #[serde(rename = "@stopTime")]
    stop_time: Option<f64>,
}

#[derive(Debug, PartialEq, Deserialize)]
struct SsdSystem {
    #[serde(rename = "ParameterBindings")]
    bindings: Option<ParameterBindings>,
    #[serde(rename = "Elements")]
    elements: Option<Elements>,
    #[serde(rename = "Connections")]
    connections: Option<Connections>,
}

#[derive(Debug, PartialEq, Deserialize)]
struct Elements {
    #[serde(rename = "Component", default)]
    components: Vec<Component>,
    #[serde(rename = "System", default)]
    systems: Vec<serde::de::IgnoredAny>,
}

#[derive(Debug, PartialEq, Deserialize)]
struct Component {
    #[serde(rename = "@name")]
    name: String,
    #[serde(rename = "@source")]
    source: String,
    #[serde(rename = "@type")]
    kind: Option<String>,
    #[serde(rename = "ParameterBindings")]
    bindings: Option<ParameterBindings>,
}

#[derive(Debug, PartialEq, Deserialize)]
struct ParameterBindings {
    #[serde(rename = "ParameterBinding", default)]
    bindings: Vec<ParameterBinding>,
}

#[derive(Debug, PartialEq, Deserialize)]
struct ParameterBinding {
    #[serde(rename = "@source")]
    source: Option<String>,
    #[serde(rename = "ParameterValues")]
    values: Option<ParameterValues>,
    #[serde(rename = "ParameterMapping")]
    mapping: Option<serde::de::IgnoredAny>,
}

#[derive(Debug, PartialEq, Deserialize)]
struct ParameterValues {
    #[serde(rename = "ParameterSet")]
    set: RawSet,
}

#[derive(Debug, PartialEq, Deserialize)]
struct Connections {
    #[serde(rename = "Connection", default)]
    connections: Vec<Connection>,
}

#[derive(Debug, PartialEq, Deserialize)]
struct Connection {
    #[serde(rename = "@startElement")]
    start_element: Option<String>,
    #[serde(rename = "@startConnector")]
    start_connector: String,
    #[serde(rename = "@endElement")]
    end_element: Option<String>,
    #[serde(rename = "@endConnector")]
    end_connector: String,
}

impl Ssd {
    /// Reads an SSD: its root an `ssd:SystemStructureDescription`, any prefixes.
    fn parse(xml: &str) -> Result<Ssd, String> {
        let xml = crate::ssp_xml::resolve(xml, "SystemStructureDescription", crate::ssp_xml::SSD)?;
        quick_xml::de::from_str(&xml).map_err(|e| e.to_string())
    }
}

/// What an SSD says of its top-level system, read as the archive reader reads it but without
/// opening anything it names: for tools that write SSDs (the project's packaging) and check
/// what they wrote.
#[derive(Debug, Clone, PartialEq)]
pub struct SystemStructure {
    pub name: String,
    /// The `source` of each of the system's own parameter bindings, in order.
    pub parameter_files: Vec<String>,
    pub components: Vec<SsdComponent>,
}

/// A component of the top-level system.
#[derive(Debug, Clone, PartialEq)]
pub struct SsdComponent {
    pub name: String,
    pub source: String,
    /// Whether it has a `ParameterBindings` element (even an empty one).
    pub has_bindings: bool,
    /// The parameters of its inline sets, in order (a `.ssv` it names is not read).
    pub inline_parameters: Vec<(String, Value)>,
}

impl SystemStructure {
    pub fn parse(xml: &str) -> Result<SystemStructure, String> {
        crate::description::check_xml(xml)?;
        let ssd = Ssd::parse(xml)?;
        let inline = |b: &Option<ParameterBindings>| -> Result<Vec<(String, Value)>, String> {
            let sets = b.iter().flat_map(|b| &b.bindings).flat_map(|b| &b.values);
            let mut out = Vec::new();
            for v in sets {
                out.extend(v.set.typed().map_err(|e| e.to_string())?);
            }
            Ok(out)
        };
        let components = ssd
            .system
            .elements
            .iter()
            .flat_map(|e| &e.components)
            .map(|c| {
                Ok(SsdComponent {
                    name: c.name.clone(),
                    source: c.source.clone(),
                    has_bindings: c.bindings.is_some(),
                    inline_parameters: inline(&c.bindings)
                        .map_err(|e| format!("component {}: {e}", c.name))?,
                })
            })
            .collect::<Result<_, String>>()?;
        Ok(SystemStructure {
            name: ssd.name,
            parameter_files: ssd
                .system
                .bindings
                .iter()
                .flat_map(|b| &b.bindings)
                .filter_map(|b| b.source.clone())
                .collect(),
            components,
        })
    }
}

/// An error in `file` (SystemStructure.ssd, or a .ssv) of the archive `path`.
fn bad_in(path: &Path, file: &str, msg: impl std::fmt::Display) -> Error {
    let msg = crate::archive::clip(&msg.to_string(), 300);
    Error::Ssp(format!("{}: {file}: {msg}", path.display()))
}

fn bad(path: &Path, msg: impl std::fmt::Display) -> Error {
    bad_in(path, SSD, msg)
}

const SSD: &str = "SystemStructure.ssd";

/// The largest SSD or .ssv read.
const XML_LIMIT: u64 = 64 << 20;

/// Reads `file` of the unpacked archive as XML text of at most [`XML_LIMIT`] bytes and
/// acceptable nesting.
fn read_xml(dir: &Unpacked, path: &Path, file: &str, what: &str) -> Result<String, Error> {
    let f = dir.resolve(file, what)?;
    let xml = crate::archive::read_text(&f, XML_LIMIT).map_err(|e| {
        bad_in(
            path,
            file,
            e.to_string().replace(&f.display().to_string(), file),
        )
    })?;
    crate::description::check_xml(&xml).map_err(|e| bad_in(path, file, e))?;
    Ok(xml)
}

/// The (name, value) pairs of a binding: its inline set, or the `.ssv` its `source` names
/// (relative to the archive's root, where the SSD sits). A name given twice is an error.
fn binding_parameters(
    path: &Path,
    dir: &Unpacked,
    owner: &str,
    b: &ParameterBinding,
) -> Result<Vec<(String, Value)>, Error> {
    if b.mapping.is_some() {
        return Err(bad(
            path,
            format!("{owner}: parameter mappings are not supported"),
        ));
    }
    let from_file;
    let (set, file) = match (&b.source, &b.values) {
        (Some(_), Some(_)) => {
            return Err(bad(
                path,
                format!("{owner}: a binding with both a source and inline values"),
            ))
        }
        (Some(source), None) => {
            let xml = read_xml(dir, path, source, &format!("{owner}: the parameter file"))?;
            from_file = RawSet::from_document(&xml).map_err(|e| bad_in(path, source, e))?;
            (&from_file, source.as_str())
        }
        (None, Some(values)) => (&values.set, SSD),
        (None, None) => return Ok(Vec::new()),
    };
    set.typed().map_err(|e| match e {
        Invalid::Twice(_) => bad_in(path, file, format!("{owner}: {e}")),
        Invalid::Value(_) => bad_in(path, file, e),
    })
}

impl SspSystem {
    /// Reads `path` (a `.ssp` archive) and instantiates every component.
    pub fn open(path: impl AsRef<Path>) -> Result<SspSystem, Error> {
        SspArchive::open(path)?.instantiate()
    }
}

impl SspArchive {
    /// A new system of fresh instances, parameters and connections.
    pub fn instantiate(&self) -> Result<SspSystem, Error> {
        let mut system = System::new();
        for (name, fmu) in &self.components {
            system.add(name, Instance::new(fmu, name, false)?)?;
        }
        for (c, v, x) in &self.parameters {
            system.parameter(c, v, x.clone())?;
        }
        for (from, to) in &self.connections {
            system.connect(from, to)?;
        }
        Ok(SspSystem {
            name: self.name.clone(),
            system,
            experiment: self.experiment.clone(),
        })
    }

    /// Reads `path` (a `.ssp` archive): unpacks it and its FMUs, resolves bindings.
    pub fn open(path: impl AsRef<Path>) -> Result<SspArchive, Error> {
        Self::open_opts(path, &OpenOptions::default())
    }

    /// [`SspArchive::open`] as `o` says; the archive and its FMUs share one byte limit.
    pub fn open_opts(path: impl AsRef<Path>, o: &OpenOptions) -> Result<SspArchive, Error> {
        let path = path.as_ref();
        let dir = crate::archive::unpack(path, &o.parent, &o.limits)?;
        let xml = read_xml(&dir, path, SSD, "the system structure")?;
        let ssd = Ssd::parse(&xml).map_err(|e| bad(path, e))?;
        if !ssd.version.starts_with("1.") {
            return Err(bad(
                path,
                format!("SSP version {} (this master reads 1.0)", ssd.version),
            ));
        }
        let elements = ssd
            .system
            .elements
            .ok_or_else(|| bad(path, "the system has no Elements"))?;
        if !elements.systems.is_empty() {
            return Err(bad(path, "nested ssd:System elements are not supported"));
        }
        let mut components: Vec<(String, Arc<Fmu>)> = Vec::new();
        let mut parameters = Vec::new();
        let mut budget = o.limits.bytes.saturating_sub(dir.bytes);
        let inside = dir.path().display().to_string();
        let label = format!("{}:", path.display());
        for c in &elements.components {
            if components.iter().any(|(n, _)| n == &c.name) {
                return Err(bad(path, format!("two components named {}", c.name)));
            }
            if c.kind
                .as_deref()
                .is_some_and(|k| k != "application/x-fmu-sharedlibrary")
            {
                return Err(bad(
                    path,
                    format!("component {}: type {:?} is not an FMU", c.name, c.kind),
                ));
            }
            let what = format!("component {}: source", c.name);
            let fmu_path: PathBuf = dir.resolve(&c.source, &what)?;
            let opts = OpenOptions {
                limits: crate::archive::Limits {
                    bytes: budget,
                    ..o.limits
                },
                ..o.clone()
            };
            let fmu = Fmu::open_opts(&fmu_path, &opts)
                .map_err(|e| {
                    e.relabel(
                        &fmu_path.display().to_string(),
                        &format!("{label} {}", c.source),
                    )
                })
                .map_err(|e| e.relabel(&inside, &label))?;
            budget = budget.saturating_sub(fmu.unpacked_bytes());
            components.push((c.name.clone(), fmu));
            for b in c.bindings.iter().flat_map(|b| &b.bindings) {
                let owner = format!("component {}", c.name);
                for (name, value) in binding_parameters(path, &dir, &owner, b)? {
                    parameters.push((c.name.clone(), name, value));
                }
            }
        }
        // The system's own bindings come after the components' and so take precedence.
        for b in ssd.system.bindings.iter().flat_map(|b| &b.bindings) {
            for (name, value) in binding_parameters(path, &dir, "the system", b)? {
                let (component, variable) = name.split_once('.').ok_or_else(|| {
                    bad(
                        path,
                        format!("system parameter {name}: expected component.variable"),
                    )
                })?;
                parameters.push((component.to_owned(), variable.to_owned(), value));
            }
        }
        let mut connections = Vec::new();
        for c in ssd.system.connections.iter().flat_map(|c| &c.connections) {
            let (Some(from), Some(to)) = (&c.start_element, &c.end_element) else {
                return Err(bad(
                    path,
                    "connections to the system's own connectors are not supported",
                ));
            };
            connections.push((
                format!("{from}.{}", c.start_connector),
                format!("{to}.{}", c.end_connector),
            ));
        }
        if let Some(d) = &ssd.default_experiment {
            for (what, x) in [("startTime", d.start_time), ("stopTime", d.stop_time)] {
                if let Some(x) = x.filter(|x| !x.is_finite()) {
                    return Err(bad(
                        path,
                        format!(
                            "DefaultExperiment: {what} {} is not finite",
                            crate::short(x)
                        ),
                    ));
                }
            }
        }
        let (step_size, step_source) = system_step(&xml, &components);
        let experiment = SspExperiment {
            step_size,
            step_source,
            start_time: ssd
                .default_experiment
                .as_ref()
                .and_then(|d| d.start_time)
                .unwrap_or(0.0),
            stop_time: ssd.default_experiment.as_ref().and_then(|d| d.stop_time),
        };
        Ok(SspArchive {
            name: ssd.name,
            experiment,
            components,
            parameters,
            connections,
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The shipped SSD sources, `ssp/<name>.ssd`, with their names.
    fn shipped(ext: &str) -> Vec<(String, String)> {
        let dir = Path::new(env!("CARGO_MANIFEST_DIR")).join("../ssp");
        let mut files: Vec<_> = std::fs::read_dir(&dir)
            .unwrap()
            .map(|e| e.unwrap().path())
            .filter(|p| p.extension().is_some_and(|e| e == ext))
            .map(|p| {
                let text = std::fs::read_to_string(&p).unwrap();
                (p.file_name().unwrap().to_string_lossy().into_owned(), text)
            })
            .collect();
        files.sort();
        assert_eq!(files.len(), 6, "{}", dir.display());
        files
    }

    /// How an SSD was read before namespaces were resolved: its SSP prefixes cut out as text.
    fn read_as_before(xml: &str) -> Result<Ssd, quick_xml::DeError> {
        let mut out = xml.to_owned();
        for p in ["ssd:", "ssc:", "ssv:"] {
            out = out
                .replace(&format!("<{p}"), "<")
                .replace(&format!("</{p}"), "</");
        }
        quick_xml::de::from_str(&out)
    }

    /// `xml` with the SSD namespace bound to `ssd` (a prefix with its colon, or "" for the
    /// default namespace) and the SSC one to `ssc`.
    fn with_prefixes(xml: &str, ssd: &str, ssc: &str) -> String {
        let decl = |p: &str| match p.strip_suffix(':') {
            Some(p) => format!("xmlns:{p}="),
            None => "xmlns=".to_owned(),
        };
        xml.replace("xmlns:ssd=", &decl(ssd))
            .replace("xmlns:ssc=", &decl(ssc))
            .replace("<ssd:", &format!("<{ssd}"))
            .replace("</ssd:", &format!("</{ssd}"))
            .replace("<ssc:", &format!("<{ssc}"))
            .replace("</ssc:", &format!("</{ssc}"))
    }

    #[test]
    fn the_shipped_systems_read_as_before_under_any_prefixes() {
        for (name, xml) in shipped("ssd") {
            let ssd = Ssd::parse(&xml).unwrap();
            assert_eq!(ssd, read_as_before(&xml).unwrap(), "{name}");
            // What the systems are: their components and connections, as counted in the files.
            let elements = ssd.system.elements.as_ref().unwrap();
            let counts = (
                elements.components.len(),
                ssd.system.connections.as_ref().unwrap().connections.len(),
            );
            let expected = match name.as_str() {
                "passive.ssd" => (2, 2),
                "semi-active.ssd" => (3, 8),
                "active.ssd" => (3, 10),
                "cabin-passive.ssd" => (3, 5),
                "cabin-semi-active.ssd" => (4, 11),
                "cabin-active.ssd" => (4, 13),
                _ => panic!("{name}: a system this test does not know"),
            };
            assert_eq!(counts, expected, "{name}");
            assert!(elements
                .components
                .iter()
                .all(|c| c.source.ends_with(".fmu")));
            let bindings = &ssd.system.bindings.as_ref().unwrap().bindings;
            assert_eq!(
                bindings[0].source.as_deref(),
                Some("resources/parameters.ssv")
            );
            let stop = ssd.default_experiment.as_ref().and_then(|d| d.stop_time);
            assert!(stop.is_some_and(|t| t > 0.0), "{name}");
            for (ssd_prefix, ssc_prefix) in [("s:", "c:"), ("", "ssc:"), ("x:", "")] {
                let other = with_prefixes(&xml, ssd_prefix, ssc_prefix);
                assert_ne!(other, xml);
                assert_eq!(
                    Ssd::parse(&other).unwrap(),
                    ssd,
                    "{name} with {ssd_prefix:?} {ssc_prefix:?}"
                );
            }
        }
    }

    #[test]
    fn the_shipped_parameter_sets_read_the_same_under_any_prefix() {
        for (name, xml) in shipped("ssv") {
            let set = crate::ssv::ParameterSet::parse(&xml).unwrap();
            assert!(set.parameters.len() >= 5, "{name}");
            for (prefix, decl) in [("p:", "xmlns:p="), ("", "xmlns=")] {
                let other = xml
                    .replace("xmlns:ssv=", decl)
                    .replace("<ssv:", &format!("<{prefix}"))
                    .replace("</ssv:", &format!("</{prefix}"));
                assert_eq!(
                    crate::ssv::ParameterSet::parse(&other).unwrap(),
                    set,
                    "{name} with {prefix:?}"
                );
                assert_eq!(
                    RawSet::from_document(&other).unwrap(),
                    RawSet::from_document(&xml).unwrap()
                );
            }
        }
    }

    /// A vendor's elements, even ones named like SSP elements, are not read as SSP.
    #[test]
    fn vendor_elements_in_the_system_and_default_experiment_are_ignored() {
        let (_, xml) = &shipped("ssd")[0];
        let plain = Ssd::parse(xml).unwrap();
        let vendor = xml
            .replace(
                "<ssd:Elements>",
                r#"<oms:Elements><ssd:Component name="ghost" source="x"/></oms:Elements>
    <ssd:Elements>"#,
            )
            .replace(
                "</ssd:Elements>",
                r#"  <oms:Component name="ghost" source="resources/Ghost.fmu"/>
    </ssd:Elements>"#,
            )
            .replace(
                "<ssd:Connections>",
                r#"<ssd:Connections><oms:Connection startConnector="x" endConnector="y"/>"#,
            )
            .replace(
                r#"<ssd:DefaultExperiment startTime="0" stopTime="180"/>"#,
                r#"<ssd:DefaultExperiment startTime="0" stopTime="180">
    <oms:DefaultExperiment stopTime="1e9"/>
    <ssd:Annotations>
      <ssc:Annotation type="org.openmodelica"><oms:SimulationInformation/></ssc:Annotation>
    </ssd:Annotations>
  </ssd:DefaultExperiment>"#,
            );
        assert_eq!(
            vendor.matches("ghost").count(),
            2,
            "the test edits the file"
        );
        assert_eq!(Ssd::parse(&vendor).unwrap(), plain);
        // Prefixes cut as text took them for SSP elements (and refused the file).
        let e = read_as_before(&vendor).unwrap_err();
        assert_eq!(e.to_string(), "duplicate field `Elements`");
    }

    #[test]
    fn a_root_outside_the_ssd_namespace_is_refused_with_the_reason() {
        let (_, xml) = &shipped("ssd")[0];
        let foreign = xml.replace(ssp_xml_ssd(), "http://example.com/not-ssp");
        let e = Ssd::parse(&foreign).unwrap_err();
        assert_eq!(
            e,
            "the root element <ssd:SystemStructureDescription> (in namespace \
             http://example.com/not-ssp) is not SystemStructureDescription of \
             http://ssp-standard.org/SSP1/SystemStructureDescription"
        );
        // Through the archive reader, named as the SSD's problem.
        let dir = tempfile::tempdir().unwrap();
        let path = dir.path().join("foreign.ssp");
        let mut zip = zip::ZipWriter::new(std::fs::File::create(&path).unwrap());
        zip.start_file(SSD, zip::write::SimpleFileOptions::default())
            .unwrap();
        std::io::Write::write_all(&mut zip, foreign.as_bytes()).unwrap();
        zip.finish().unwrap();
        let e = SspArchive::open(&path).err().unwrap().to_string();
        assert!(
            e.starts_with("bad SSP file: ")
                && e.contains("foreign.ssp: SystemStructure.ssd: the root element"),
            "{e}"
        );
        // A parameter file is an ssv:ParameterSet.
        let e = RawSet::from_document(xml).unwrap_err();
        assert!(e.contains("is not ParameterSet of"), "{e}");
    }

    fn ssp_xml_ssd() -> &'static str {
        crate::ssp_xml::SSD
    }
}
