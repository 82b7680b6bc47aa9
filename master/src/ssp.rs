//! System Structure and Parameterization (SSP 1.0): a `.ssp` archive (its
//! `SystemStructure.ssd` and the FMUs under `resources/`) becomes a [`System`].
//!
//! Read: the components of the top-level system (FMUs, by `source`), the parameter bindings of
//! the system and of its components (an inline `ssv:ParameterSet`, or a `.ssv` file inside the
//! archive named by the binding's `source`, with Real, Integer, Boolean or String values; at
//! system level the names are `component.variable`), the connections between variables of any
//! one type (Real, Integer or Enumeration, Boolean, String) and the `DefaultExperiment`. Vendor
//! annotations are skipped, as SSP asks. Not read: nested systems, signal dictionaries,
//! parameter mappings, units and unit conversions on connections, and `ssv:Enumeration` values
//! given by item name (give the Integer); a file that needs them is refused with the element
//! named, rather than run differently from what it says.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use serde::Deserialize;

use crate::archive::Unpacked;
use crate::fmu::{Fmu, Instance, OpenOptions, Value};
use crate::ssv::{strip_prefixes, Invalid, RawSet};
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

#[derive(Deserialize)]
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

#[derive(Deserialize)]
struct SsdExperiment {
    #[serde(rename = "@startTime")]
    start_time: Option<f64>,
    #[serde(rename = "@stopTime")]
    stop_time: Option<f64>,
}

#[derive(Deserialize)]
struct SsdSystem {
    #[serde(rename = "ParameterBindings")]
    bindings: Option<ParameterBindings>,
    #[serde(rename = "Elements")]
    elements: Option<Elements>,
    #[serde(rename = "Connections")]
    connections: Option<Connections>,
}

#[derive(Deserialize)]
struct Elements {
    #[serde(rename = "Component", default)]
    components: Vec<Component>,
    #[serde(rename = "System", default)]
    systems: Vec<serde::de::IgnoredAny>,
}

#[derive(Deserialize)]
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

#[derive(Deserialize)]
struct ParameterBindings {
    #[serde(rename = "ParameterBinding", default)]
    bindings: Vec<ParameterBinding>,
}

#[derive(Deserialize)]
struct ParameterBinding {
    #[serde(rename = "@source")]
    source: Option<String>,
    #[serde(rename = "ParameterValues")]
    values: Option<ParameterValues>,
    #[serde(rename = "ParameterMapping")]
    mapping: Option<serde::de::IgnoredAny>,
}

#[derive(Deserialize)]
struct ParameterValues {
    #[serde(rename = "ParameterSet")]
    set: RawSet,
}

#[derive(Deserialize)]
struct Connections {
    #[serde(rename = "Connection", default)]
    connections: Vec<Connection>,
}

#[derive(Deserialize)]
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
            from_file = quick_xml::de::from_str::<RawSet>(&strip_prefixes(&xml))
                .map_err(|e| bad_in(path, source, e))?;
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
        let ssd: Ssd = quick_xml::de::from_str(&strip_prefixes(&xml)).map_err(|e| bad(path, e))?;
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
