//! Packaging: builds each FMU crate as a release cdylib and zips it with the
//! `modelDescription.xml` and documentation the binary itself generates from its variable table.

use std::ffi::{c_char, CStr};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use fmi_master::ssp_xml::{SSD, SSV};
use fmi_master::ssv::ParameterSet;
use fmi_master::{SystemStructure, Value};
use seat_physics::plant::Suspension;

pub mod calibration;
pub mod cross_check;

use calibration::CalibrationFile;

/// An FMU of the workspace: its cargo package, library name and modelIdentifier.
#[derive(Debug, Clone, Copy)]
pub struct FmuCrate {
    pub package: &'static str,
    pub lib_name: &'static str,
    pub model_identifier: &'static str,
    /// A seat FMU, which links other FMUs' models (built without their FMI functions).
    pub composite: bool,
}

pub const FMUS: &[FmuCrate] = &[
    FmuCrate {
        package: "seat-plant",
        lib_name: "seat_plant",
        model_identifier: "SeatPlant",
        composite: false,
    },
    FmuCrate {
        package: "seat-excitation",
        lib_name: "seat_excitation",
        model_identifier: "SeatExcitation",
        composite: false,
    },
    FmuCrate {
        package: "semi-active-controller",
        lib_name: "semi_active_controller",
        model_identifier: "SemiActiveController",
        composite: false,
    },
    FmuCrate {
        package: "active-controller",
        lib_name: "active_controller",
        model_identifier: "ActiveController",
        composite: false,
    },
    FmuCrate {
        package: "cabin",
        lib_name: "cabin",
        model_identifier: "Cabin",
        composite: false,
    },
    FmuCrate {
        package: "passive-seat",
        lib_name: "passive_seat",
        model_identifier: "PassiveSeat",
        composite: true,
    },
    FmuCrate {
        package: "semi-active-seat",
        lib_name: "semi_active_seat",
        model_identifier: "SemiActiveSeat",
        composite: true,
    },
    FmuCrate {
        package: "active-seat",
        lib_name: "active_seat",
        model_identifier: "ActiveSeat",
        composite: true,
    },
];

pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .parent()
        .expect("xtask lives in the workspace")
        .to_owned()
}

/// Where packaging builds (apart from `target/`, so that it can run inside `cargo test`).
pub fn default_build_dir() -> PathBuf {
    workspace_root().join("target").join("fmu-build")
}

pub fn default_out_dir() -> PathBuf {
    workspace_root().join("target").join("fmu")
}

pub fn committed_description(id: &str) -> PathBuf {
    workspace_root()
        .join("modelDescription")
        .join(format!("{id}.xml"))
}

/// The FMI version of an archive: one binary serves both (the functions are named apart).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Fmi {
    V2,
    V3,
}

impl Fmi {
    /// The packaging exports of the binary for this version.
    fn symbols(self) -> (&'static [u8], &'static [u8]) {
        match self {
            Fmi::V2 => (b"fmuSrcModelDescription", b"fmuSrcDocumentation"),
            Fmi::V3 => (b"fmuSrcModelDescription3", b"fmuSrcDocumentation3"),
        }
    }

    fn platform_folder(self) -> &'static str {
        match self {
            Fmi::V2 => platform_folder(),
            Fmi::V3 => fmi2::fmi3::platform_folder(),
        }
    }
}

/// The committed FMI 3.0 `modelDescription/fmi3/<id>.xml`.
pub fn committed_description3(id: &str) -> PathBuf {
    workspace_root()
        .join("modelDescription")
        .join("fmi3")
        .join(format!("{id}.xml"))
}

/// Where the FMI 3.0 FMUs go beside the FMI 2.0 ones in `out_dir`: `target/fmu3` beside
/// `target/fmu`.
pub fn fmi3_dir(out_dir: &Path) -> PathBuf {
    let name = out_dir
        .file_name()
        .map(|n| n.to_string_lossy().into_owned())
        .unwrap_or_else(|| "fmu".into());
    out_dir.with_file_name(format!("{name}3"))
}

/// Builds every FMU crate in release mode: the standalone FMUs with their FMI functions (the
/// `export` feature), then the seat FMUs, which link those models without them (a second
/// build: cargo would unify the feature into the seat FMUs' dependencies, and two definitions
/// of one FMI function do not link). The seat FMUs' start values are written first.
pub fn build(build_dir: &Path) -> Result<(), String> {
    write_calibrated_source()?;
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    for composite in [false, true] {
        let mut cmd = Command::new(&cargo);
        cmd.current_dir(workspace_root())
            .args(["build", "--release", "--lib"])
            .arg("--target-dir")
            .arg(build_dir);
        let crates: Vec<&FmuCrate> = FMUS.iter().filter(|f| f.composite == composite).collect();
        for f in &crates {
            cmd.args(["-p", f.package]);
        }
        if !composite {
            let features: Vec<String> = crates
                .iter()
                .map(|f| format!("{}/export", f.package))
                .collect();
            cmd.args(["--features", &features.join(",")]);
        }
        let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
        if !status.success() {
            return Err(format!("cargo build of the FMU crates failed ({status})"));
        }
    }
    Ok(())
}

/// `seat-fmu/src/calibrated.rs`: the seat FMUs' start values.
pub fn calibrated_source_path() -> PathBuf {
    workspace_root().join("seat-fmu/src/calibrated.rs")
}

/// The text of `seat-fmu/src/calibrated.rs`: the `seat.*` and `control.*` Reals of each kind's
/// calibrated system (`calibrated_parameters`), exactly (Rust writes the shortest text that
/// reads back to the same f64).
pub fn calibrated_source() -> Result<String, String> {
    let mut out = String::from(
        "//! The seat FMUs' start values: each kind's calibrated system (calibration/<kind>.json\n\
         //! written into ssp/<kind>.ssv), as `component.variable`. Generated by `cargo xtask fmu`;\n\
         //! do not edit (a test compares it with the calibration files).\n",
    );
    for kind in KINDS {
        let set = calibrated_parameters(kind)?;
        let name = kind.to_uppercase().replace('-', "_");
        out.push_str(&format!("\npub const {name}: &[(&str, f64)] = &[\n"));
        for (path, value) in &set.parameters {
            if !(path.starts_with("seat.") || path.starts_with("control.")) {
                continue;
            }
            match value {
                Value::Real(x) => out.push_str(&format!("    (\"{path}\", {x:?}),\n")),
                // The seat kind: fixed by the FMU.
                Value::Integer(_) if path == "seat.suspension" => {}
                other => return Err(format!("{kind}: {path} = {other:?} is not a Real")),
            }
        }
        out.push_str("];\n");
    }
    Ok(out)
}

/// Writes `seat-fmu/src/calibrated.rs` where it differs from the calibration files.
pub fn write_calibrated_source() -> Result<(), String> {
    let path = calibrated_source_path();
    let text = calibrated_source()?;
    if std::fs::read_to_string(&path).ok().as_deref() != Some(text.as_str()) {
        std::fs::write(&path, text).map_err(|e| format!("{}: {e}", path.display()))?;
        eprintln!("wrote {} from the calibration files", path.display());
    }
    Ok(())
}

/// Builds the `seatsim` command-line tool in release mode; returns the binary.
pub fn build_tool(build_dir: &Path) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let status = Command::new(cargo)
        .current_dir(workspace_root())
        .args(["build", "--release", "-p", "seatsim", "--target-dir"])
        .arg(build_dir)
        .status()
        .map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build of seatsim failed ({status})"));
    }
    let tool = build_dir
        .join("release")
        .join(format!("seatsim{}", std::env::consts::EXE_SUFFIX));
    link_tool(&tool)?;
    Ok(tool)
}

/// Where the README's commands find seatsim: `target/seatsim`, a link to the binary that
/// `cargo xtask table1` and the tests build (one build, one binary).
pub fn tool_link() -> PathBuf {
    workspace_root()
        .join("target")
        .join(format!("seatsim{}", std::env::consts::EXE_SUFFIX))
}

fn link_tool(tool: &Path) -> Result<(), String> {
    let link = tool_link();
    // A link made by another build (or a copy) is replaced; a race with a parallel test
    // process that made the same link is harmless.
    let _ = std::fs::remove_file(&link);
    #[cfg(unix)]
    let made = std::os::unix::fs::symlink(tool, &link);
    #[cfg(not(unix))]
    let made = std::fs::copy(tool, &link).map(|_| ());
    match made {
        Ok(()) => Ok(()),
        Err(_) if link.exists() => Ok(()),
        Err(e) => Err(format!("{}: {e}", link.display())),
    }
}

pub fn library_path(build_dir: &Path, f: &FmuCrate) -> PathBuf {
    build_dir.join("release").join(format!(
        "{}{}{}",
        std::env::consts::DLL_PREFIX,
        f.lib_name,
        std::env::consts::DLL_SUFFIX
    ))
}

/// The model description and documentation that the binary generates.
pub fn generated_texts(lib: &Path) -> Result<(String, String), String> {
    generated_texts_of(lib, Fmi::V2)
}

/// [`generated_texts`] of the FMU of version `fmi`.
pub fn generated_texts_of(lib: &Path, fmi: Fmi) -> Result<(String, String), String> {
    // SAFETY: our own FMU binary; loading it runs no code beyond Rust's static initializers.
    let lib =
        unsafe { libloading::Library::new(lib) }.map_err(|e| format!("{}: {e}", lib.display()))?;
    let text = |sym: &[u8]| -> Result<String, String> {
        // SAFETY: fmu-src exports these with this signature.
        let f = unsafe { lib.get::<unsafe extern "C" fn() -> *const c_char>(sym) }
            .map_err(|e| format!("{e}"))?;
        // SAFETY: returns a static NUL-terminated string, or null on failure.
        let p = unsafe { f() };
        if p.is_null() {
            return Err("the FMU returned no text".into());
        }
        // SAFETY: non-null, NUL-terminated, static.
        Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
    };
    let (xml, html) = fmi.symbols();
    Ok((text(xml)?, text(html)?))
}

fn platform_folder() -> &'static str {
    match std::env::consts::OS {
        "windows" => "win64",
        "macos" => "darwin64",
        _ => "linux64",
    }
}

/// Writes `<out_dir>/<id>.fmu` (atomically: readers never see a half-written archive).
pub fn package_one(build_dir: &Path, out_dir: &Path, f: &FmuCrate) -> Result<PathBuf, String> {
    package_one_of(build_dir, out_dir, f, Fmi::V2)
}

/// [`package_one`] as the FMU of version `fmi`: its description, its binaries folder.
pub fn package_one_of(
    build_dir: &Path,
    out_dir: &Path,
    f: &FmuCrate,
    fmi: Fmi,
) -> Result<PathBuf, String> {
    let lib = library_path(build_dir, f);
    let (xml, html) = generated_texts_of(&lib, fmi)?;
    let binary = std::fs::read(&lib).map_err(|e| format!("{}: {e}", lib.display()))?;
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let path = out_dir.join(format!("{}.fmu", f.model_identifier));
    let tmp = out_dir.join(format!(
        ".{}.fmu.{}",
        f.model_identifier,
        std::process::id()
    ));
    let file = std::fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .unix_permissions(0o644);
    // SeatPlant carries the calibrated seat of every kind (its defaults are the
    // specification's): a user of the FMU alone gets the paper's seats too.
    let sets = if f.model_identifier == "SeatPlant" {
        KINDS
            .iter()
            .map(|k| {
                Ok((
                    format!("resources/{k}.ssv"),
                    plant_parameter_set(k)?.to_document().into_bytes(),
                ))
            })
            .collect::<Result<Vec<_>, String>>()?
    } else {
        Vec::new()
    };
    let mut entries: Vec<(String, &[u8])> = vec![
        ("modelDescription.xml".into(), xml.as_bytes()),
        (
            format!(
                "binaries/{}/{}{}",
                fmi.platform_folder(),
                f.model_identifier,
                std::env::consts::DLL_SUFFIX
            ),
            &binary,
        ),
        ("documentation/index.html".into(), html.as_bytes()),
    ];
    entries.extend(sets.iter().map(|(n, d)| (n.clone(), d.as_slice())));
    for (name, data) in entries {
        zip.start_file(name.as_str(), opts)
            .map_err(|e| format!("{name}: {e}"))?;
        zip.write_all(data).map_err(|e| format!("{name}: {e}"))?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, &path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// The seat kinds whose calibrated seat ships inside SeatPlant.fmu.
pub const KINDS: [&str; 3] = ["passive", "semi-active", "active"];

/// SeatPlant's own parameter set of seat kind `kind`: the `seat.*` entries of that kind's
/// calibrated system (`calibrated_parameters`), named as SeatPlant's variables, for
/// `resources/<kind>.ssv` inside the FMU (fmpy's `simulate_fmu(start_values=...)` takes it).
pub fn plant_parameter_set(kind: &str) -> Result<ParameterSet, String> {
    let system = calibrated_parameters(kind)?;
    Ok(ParameterSet {
        version: Some("1.0".into()),
        name: Some(format!("{}_seat", kind.replace('-', "_"))),
        parameters: component_parameters(&system, "seat"),
    })
}

/// The parameters of `component` in a system's set (`component.variable`), by variable name.
fn component_parameters(set: &ParameterSet, component: &str) -> Vec<(String, Value)> {
    set.parameters
        .iter()
        .filter_map(|(name, value)| {
            let variable = name.strip_prefix(component)?.strip_prefix('.')?;
            Some((variable.to_owned(), value.clone()))
        })
        .collect()
}

/// The seat systems, `ssp/<name>.ssd`, packaged as `<out_dir>/<name>.ssp`: each seat kind on
/// the ISO 7096 floor, and on a cab (`cabin-<kind>`) that the excitation moves from below.
pub const SYSTEMS: &[&str] = &[
    "passive",
    "semi-active",
    "active",
    "cabin-passive",
    "cabin-semi-active",
    "cabin-active",
];

/// The seat kind whose calibration a system takes: `cabin-<kind>` carries the `<kind>` seat.
pub fn seat_kind(system: &str) -> &str {
    system.strip_prefix("cabin-").unwrap_or(system)
}

/// Where a system's parameter set sits inside its `.ssp` (the SSD binds it at system level).
pub const PARAMETER_SET: &str = "resources/parameters.ssv";

/// The parameter set of a seat system, `ssp/<name>.ssv`, with the calibrated parameters of
/// its seat kind's `calibration/<kind>.json` (if that file exists) written into it. Each kind
/// has one set of its own (docs/model.md 6); the active seat's hydraulic damper is its own too.
pub fn calibrated_parameters(name: &str) -> Result<ParameterSet, String> {
    let ssv_path = workspace_root().join("ssp").join(format!("{name}.ssv"));
    let ssv =
        std::fs::read_to_string(&ssv_path).map_err(|e| format!("{}: {e}", ssv_path.display()))?;
    let mut set = ParameterSet::parse(&ssv).map_err(|e| format!("{}: {e}", ssv_path.display()))?;
    write_calibration(&mut set, seat_kind(name))?;
    bind_specification(&mut set)?;
    Ok(set)
}

/// Binds every seat parameter that `set` leaves unbound and whose SeatPlant default (the
/// calibrated passive seat) differs from the specification to the specification's value: the
/// semi-active and active seats were calibrated on those, so no kind's system depends on
/// which seat the FMU's defaults are. (The passive set binds them all itself.)
fn bind_specification(set: &mut ParameterSet) -> Result<(), String> {
    let (spec, default) = (Suspension::SPECIFICATION, Suspension::CALIBRATED_PASSIVE);
    for name in Suspension::PARAMETERS {
        let path = format!("seat.{name}");
        let value = spec.parameter(name).ok_or("unknown suspension parameter")?;
        if Some(value) != default.parameter(name) && set.get(&path).is_none() {
            set.set(&path, Value::Real(value));
        }
    }
    Ok(())
}

/// `calibration/<kind>.json`.
pub fn calibration_path(kind: &str) -> PathBuf {
    workspace_root()
        .join("calibration")
        .join(format!("{kind}.json"))
}

/// Writes the values of `calibration/<kind>.json`, if there is one, into `set`.
fn write_calibration(set: &mut ParameterSet, kind: &str) -> Result<(), String> {
    let cal_path = calibration_path(kind);
    let bad = |what: &dyn std::fmt::Display| format!("{}: {what}", cal_path.display());
    let Some(cal) = CalibrationFile::read(&cal_path).map_err(|e| bad(&e))? else {
        return Ok(());
    };
    for p in &cal.parameters {
        for (path, factor) in &p.sets {
            if !path.contains('.') {
                return Err(bad(&"target is not component.variable"));
            }
            set.set(path, Value::Real(p.value * factor));
        }
    }
    Ok(())
}

/// The SSD with each component's parameters from `set` also bound inline at the component:
/// tools that read only component bindings (libcosim) and tools that read the system's
/// parameter file (OMSimulator, this project) then set the same values; fmpy takes the file.
pub fn with_inline_bindings(ssd: &str, set: &ParameterSet) -> Result<String, String> {
    let system = SystemStructure::parse(ssd)?;
    let points = EditPoints::find(ssd)?;
    // Both list the SSD namespace's components of the top-level system in document order.
    assert_eq!(points.components.len(), system.components.len());
    let mut out = String::with_capacity(2 * ssd.len());
    let mut copied = 0;
    let mut insert = |at: usize, text: &str| {
        out.push_str(&ssd[copied..at]);
        out.push_str(text);
        copied = at;
    };
    if let Some(at) = points.namespace_at {
        insert(
            at,
            &format!(" xmlns:ssv=\"{}\"", fmi_master::ssv::NAMESPACE),
        );
    }
    for (c, end) in system.components.iter().zip(&points.components) {
        let parameters = component_parameters(set, &c.name);
        if parameters.is_empty() {
            continue;
        }
        let Some(end) = end else {
            return Err(format!(
                "component {}: an empty element takes no bindings",
                c.name
            ));
        };
        if c.has_bindings {
            return Err(format!(
                "component {} has parameter bindings already",
                c.name
            ));
        }
        let inline = ParameterSet {
            version: Some("1.0".into()),
            name: Some(c.name.clone()),
            parameters,
        };
        // Nested in the component's own indentation (that of its end tag), two spaces a level.
        let (i, p) = (&end.indent, &end.prefix);
        insert(
            end.at,
            &format!(
                "  <{p}ParameterBindings>\n{i}    <{p}ParameterBinding>\n{i}      \
                 <{p}ParameterValues>\n{i}        {}\n{i}      </{p}ParameterValues>\n{i}    \
                 </{p}ParameterBinding>\n{i}  </{p}ParameterBindings>\n{i}",
                inline.to_element(i.len() + 8)
            ),
        );
    }
    out.push_str(&ssd[copied..]);
    Ok(out)
}

/// Where packaging edits an SSD, as a namespace-aware reader finds them. What the SSD says is
/// read by the master's reader ([`SystemStructure`]); the edits keep the file's own text (its
/// comments, layout and vendor annotations) around them, so they go in by position.
#[derive(Debug, Default)]
struct EditPoints {
    /// Just after the root element's name, if the root binds no `ssv` prefix.
    namespace_at: Option<usize>,
    /// Each SSD component of the top-level system, in document order: where its end tag is
    /// (`None` for an empty element).
    components: Vec<Option<ComponentEnd>>,
}

#[derive(Debug)]
struct ComponentEnd {
    /// Where the end tag starts.
    at: usize,
    /// The whitespace that starts the end tag's line.
    indent: String,
    /// The end tag's prefix with its colon (`ssd:`; empty in the default namespace).
    prefix: String,
}

impl EditPoints {
    fn find(ssd: &str) -> Result<EditPoints, String> {
        use quick_xml::events::Event;
        use quick_xml::name::{Namespace, ResolveResult};
        const PATH: [&str; 4] = [
            "SystemStructureDescription",
            "System",
            "Elements",
            "Component",
        ];
        let mut reader = quick_xml::NsReader::from_str(ssd);
        let mut points = EditPoints::default();
        // Of each open element: its local name if it is in the SSD namespace.
        let mut open: Vec<Option<String>> = Vec::new();
        let in_ssd = |ns: &ResolveResult| *ns == ResolveResult::Bound(Namespace(SSD));
        loop {
            let at = reader.buffer_position() as usize;
            let bad = |e: &dyn std::fmt::Display| format!("the SSD at byte {at}: {e}");
            let (ns, event) = reader.read_resolved_event().map_err(|e| bad(&e))?;
            let ours = in_ssd(&ns);
            let (e, empty) = match event {
                Event::Start(e) => (e, false),
                Event::Empty(e) => (e, true),
                Event::End(e) => {
                    let path: Vec<Option<&str>> = open.iter().map(|n| n.as_deref()).collect();
                    if path == PATH.map(Some) {
                        let line = &ssd[ssd[..at].rfind('\n').map_or(0, |i| i + 1)..at];
                        let end = ComponentEnd {
                            at,
                            indent: line[..line.len() - line.trim_start().len()].to_owned(),
                            prefix: e
                                .name()
                                .prefix()
                                .map(|p| format!("{}:", p.as_ref()))
                                .unwrap_or_default(),
                        };
                        *points.components.last_mut().expect("an open component") = Some(end);
                    }
                    open.pop();
                    continue;
                }
                Event::Eof => break,
                _ => continue,
            };
            let local = ours.then(|| e.local_name().as_ref().to_owned());
            if open.is_empty() {
                let mut ssv = None;
                for a in e.attributes() {
                    let a = a.map_err(|e| bad(&e))?;
                    if a.key.as_ref() == "xmlns:ssv" {
                        // SSP files are XML 1.0.
                        let value = a.normalized_value(quick_xml::XmlVersion::Implicit1_0);
                        ssv = Some(value.map_err(|e| bad(&e))?.into_owned());
                    }
                }
                match ssv {
                    None => points.namespace_at = Some(at + 1 + e.name().as_ref().len()),
                    Some(ns) if ns == SSV => {}
                    Some(ns) => return Err(format!("the root binds ssv to {ns}, not {SSV}")),
                }
            }
            let path: Vec<Option<&str>> = open.iter().map(|n| n.as_deref()).collect();
            let parent = PATH[..3].iter().map(|&n| Some(n));
            if path.iter().copied().eq(parent) && local.as_deref() == Some(PATH[3]) {
                points.components.push(None);
            }
            if !empty {
                open.push(local);
            }
        }
        Ok(points)
    }
}

/// Zips `ssp/<name>.ssd` as `SystemStructure.ssd`, its calibrated parameter set as
/// [`PARAMETER_SET`], and the FMUs it names under `resources/`.
pub fn package_system(out_dir: &Path, name: &str) -> Result<PathBuf, String> {
    let ssd_path = workspace_root().join("ssp").join(format!("{name}.ssd"));
    let ssd =
        std::fs::read_to_string(&ssd_path).map_err(|e| format!("{}: {e}", ssd_path.display()))?;
    let outline =
        SystemStructure::parse(&ssd).map_err(|e| format!("{}: {e}", ssd_path.display()))?;
    if !outline.parameter_files.iter().any(|f| f == PARAMETER_SET) {
        return Err(format!(
            "{}: does not bind {PARAMETER_SET}",
            ssd_path.display()
        ));
    }
    let ssv = calibrated_parameters(name)?;
    let ssd =
        with_inline_bindings(&ssd, &ssv).map_err(|e| format!("{}: {e}", ssd_path.display()))?;
    let path = out_dir.join(format!("{name}.ssp"));
    let tmp = out_dir.join(format!(".{name}.ssp.{}", std::process::id()));
    let file = std::fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    for (entry, text) in [
        ("SystemStructure.ssd", ssd),
        (PARAMETER_SET, ssv.to_document()),
    ] {
        zip.start_file(entry, opts).map_err(|e| e.to_string())?;
        zip.write_all(text.as_bytes()).map_err(|e| e.to_string())?;
    }
    for source in outline
        .components
        .iter()
        .map(|c| c.source.as_str())
        .filter(|s| s.ends_with(".fmu"))
    {
        let fmu = source.strip_prefix("resources/").ok_or_else(|| {
            format!(
                "{}: source {source} is not under resources/",
                ssd_path.display()
            )
        })?;
        let bytes = std::fs::read(out_dir.join(fmu)).map_err(|e| format!("{fmu}: {e}"))?;
        zip.start_file(source, opts).map_err(|e| e.to_string())?;
        zip.write_all(&bytes).map_err(|e| e.to_string())?;
    }
    zip.finish()
        .map_err(|e| format!("{}: {e}", tmp.display()))?;
    std::fs::rename(&tmp, &path).map_err(|e| format!("{}: {e}", path.display()))?;
    Ok(path)
}

/// Builds and packages every FMU and then every seat system, and every FMU as FMI 3.0 into
/// [`fmi3_dir`]; returns the archive paths.
pub fn package(build_dir: &Path, out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    build(build_dir)?;
    let mut paths = FMUS
        .iter()
        .map(|f| package_one(build_dir, out_dir, f))
        .collect::<Result<Vec<_>, _>>()?;
    for s in SYSTEMS {
        paths.push(package_system(out_dir, s)?);
    }
    let fmu3 = fmi3_dir(out_dir);
    for f in FMUS {
        paths.push(package_one_of(build_dir, &fmu3, f, Fmi::V3)?);
    }
    Ok(paths)
}

/// The Python package's data directory, where `wheel` copies the FMUs and systems.
pub fn python_data_dir() -> PathBuf {
    workspace_root().join("python/seat_vibration_fmu/data")
}

/// Builds the Python wheel (`python/`, maturin) into `out_dir` with the packaged FMUs and
/// systems as its data; returns the wheel. `python` runs maturin (`python -m maturin`).
pub fn wheel(build_dir: &Path, out_dir: &Path, python: &str) -> Result<PathBuf, String> {
    package(build_dir, &default_out_dir())?;
    wheel_of(&default_out_dir(), build_dir, out_dir, python)
}

/// [`wheel`] of the FMUs and systems already packaged in `fmus` (a process that packages them
/// once, as the tests do, must not package them again while others read them).
pub fn wheel_of(
    fmus: &Path,
    build_dir: &Path,
    out_dir: &Path,
    python: &str,
) -> Result<PathBuf, String> {
    let data = python_data_dir();
    let _ = std::fs::remove_dir_all(&data);
    std::fs::create_dir_all(&data).map_err(|e| format!("{}: {e}", data.display()))?;
    let files = FMUS
        .iter()
        .map(|f| format!("{}.fmu", f.model_identifier))
        .chain(SYSTEMS.iter().map(|s| format!("{s}.ssp")));
    for name in files {
        std::fs::copy(fmus.join(&name), data.join(&name)).map_err(|e| format!("{name}: {e}"))?;
    }
    std::fs::create_dir_all(out_dir).map_err(|e| format!("{}: {e}", out_dir.display()))?;
    let before: Vec<PathBuf> = wheels_in(out_dir);
    let status = Command::new(python)
        .current_dir(workspace_root())
        .args(["-m", "maturin", "build", "--release", "--quiet", "-m"])
        .arg("python/Cargo.toml")
        .arg("--out")
        .arg(out_dir)
        .arg("--target-dir")
        .arg(build_dir)
        .status()
        .map_err(|e| format!("cannot run {python} -m maturin: {e}"))?;
    if !status.success() {
        return Err(format!(
            "maturin build failed ({status}); it needs `pip install maturin` (tests/requirements.txt pins it)"
        ));
    }
    let version = env!("CARGO_PKG_VERSION");
    wheels_in(out_dir)
        .into_iter()
        .filter(|w| {
            w.file_name()
                .and_then(|n| n.to_str())
                .is_some_and(|n| n.starts_with(&format!("seat_vibration_fmu-{version}-")))
        })
        .max_by_key(|w| {
            (
                !before.contains(w),
                w.metadata().and_then(|m| m.modified()).ok(),
            )
        })
        .ok_or_else(|| format!("maturin wrote no wheel into {}", out_dir.display()))
}

fn wheels_in(dir: &Path) -> Vec<PathBuf> {
    std::fs::read_dir(dir)
        .map(|d| {
            d.filter_map(|e| e.ok().map(|e| e.path()))
                .filter(|p| p.extension().is_some_and(|x| x == "whl"))
                .collect()
        })
        .unwrap_or_default()
}

/// Rewrites the committed `modelDescription/<id>.xml` files from freshly built binaries.
pub fn update_descriptions(build_dir: &Path) -> Result<Vec<PathBuf>, String> {
    build(build_dir)?;
    let mut written = Vec::new();
    for f in FMUS {
        for fmi in [Fmi::V2, Fmi::V3] {
            let (xml, _) = generated_texts_of(&library_path(build_dir, f), fmi)?;
            let path = match fmi {
                Fmi::V2 => committed_description(f.model_identifier),
                Fmi::V3 => committed_description3(f.model_identifier),
            };
            if let Some(dir) = path.parent() {
                std::fs::create_dir_all(dir).map_err(|e| format!("{}: {e}", dir.display()))?;
            }
            std::fs::write(&path, xml).map_err(|e| format!("{}: {e}", path.display()))?;
            written.push(path);
        }
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn calibration(kind: &str) -> CalibrationFile {
        CalibrationFile::read(&calibration_path(kind))
            .unwrap()
            .unwrap()
    }

    /// `component.variable` and value of everything a calibration file sets.
    fn calibrated_values(kind: &str) -> Vec<(String, f64)> {
        let mut out = Vec::new();
        for p in calibration(kind).parameters {
            for (path, factor) in p.sets {
                out.push((path, p.value * factor));
            }
        }
        out
    }

    #[test]
    fn the_committed_parameter_sets_read_and_write_back_byte_for_byte() {
        for name in SYSTEMS {
            let text =
                std::fs::read_to_string(workspace_root().join("ssp").join(format!("{name}.ssv")))
                    .unwrap();
            assert_eq!(
                ParameterSet::parse(&text).unwrap().to_document(),
                text,
                "{name}"
            );
        }
    }

    #[test]
    fn a_calibrated_value_replaces_or_extends_a_parameter() {
        let ssv =
            std::fs::read_to_string(workspace_root().join("ssp").join("semi-active.ssv")).unwrap();
        let mut set = ParameterSet::parse(&ssv).unwrap();
        let n = set.parameters.len();
        set.set("control.K_a2", Value::Real(-1234.5));
        set.set("seat.F_c", Value::Real(55.0));
        let text = set.to_document();
        assert!(text.contains(
            "\n    <ssv:Parameter name=\"control.K_a2\"><ssv:Real value=\"-1234.5\"/></ssv:Parameter>\n    <ssv:Parameter name=\"control.sampleTime\">"
        ));
        assert_eq!(text.matches("name=\"control.K_a2\"").count(), 1);
        assert!(text.contains(
            "    <ssv:Parameter name=\"seat.F_c\"><ssv:Real value=\"55\"/></ssv:Parameter>\n  </ssv:Parameters>"
        ));
        assert_eq!(set.parameters.len(), n + 1);
    }

    #[test]
    fn inline_bindings_go_into_each_component_that_has_parameters() {
        let ssd = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" version="1.0" name="s">
  <ssd:System name="root">
    <ssd:Elements>
      <ssd:Component name="a" source="resources/A.fmu">
      </ssd:Component>
      <ssd:Component name="b" source="resources/B.fmu"/>
    </ssd:Elements>
  </ssd:System>
</ssd:SystemStructureDescription>
"#;
        let set = ParameterSet {
            parameters: vec![
                ("a.x".into(), Value::Real(0.5)),
                ("a.n".into(), Value::Integer(3)),
                ("ab.y".into(), Value::Real(1.0)),
            ],
            ..ParameterSet::default()
        };
        let out = with_inline_bindings(ssd, &set).unwrap();
        let expected = ssd
            .replacen(
                "<ssd:SystemStructureDescription ",
                "<ssd:SystemStructureDescription xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" ",
                1,
            )
            .replace(
                "source=\"resources/A.fmu\">\n      </ssd:Component>",
                "source=\"resources/A.fmu\">
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version=\"1.0\" name=\"a\">
                <ssv:Parameters>
                  <ssv:Parameter name=\"x\"><ssv:Real value=\"0.5\"/></ssv:Parameter>
                  <ssv:Parameter name=\"n\"><ssv:Integer value=\"3\"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>",
            );
        assert_eq!(out, expected);
        // An empty component cannot take them; one with bindings of its own is not changed.
        let b = ParameterSet {
            parameters: vec![("b.x".into(), Value::Real(1.0))],
            ..ParameterSet::default()
        };
        assert!(with_inline_bindings(ssd, &b)
            .unwrap_err()
            .contains("component b"));
        let own = ssd.replace(
            "\">\n      </ssd:Component>",
            "\"><ssd:ParameterBindings/></ssd:Component>",
        );
        assert!(with_inline_bindings(&own, &set)
            .unwrap_err()
            .contains("component a"));
    }

    /// What packaging writes into each SSD, the master's reader reads back: each component's
    /// calibrated parameters inline, and the system's parameter file.
    #[test]
    fn the_packaged_systems_read_back_their_inline_parameters() {
        for name in SYSTEMS {
            let ssd =
                std::fs::read_to_string(workspace_root().join("ssp").join(format!("{name}.ssd")))
                    .unwrap();
            let set = calibrated_parameters(name).unwrap();
            let packaged = with_inline_bindings(&ssd, &set).unwrap();
            let read = SystemStructure::parse(&packaged).unwrap();
            assert_eq!(read.parameter_files, [PARAMETER_SET], "{name}");
            let mut bound = 0;
            for c in &read.components {
                assert_eq!(
                    c.inline_parameters,
                    component_parameters(&set, &c.name),
                    "{name}: {}",
                    c.name
                );
                bound += c.inline_parameters.len();
            }
            assert_eq!(
                bound,
                set.parameters.len(),
                "{name}: every parameter inline"
            );
            // The source as it was, apart from the bindings.
            let before = SystemStructure::parse(&ssd).unwrap();
            assert_eq!(read.name, before.name);
            assert!(before
                .components
                .iter()
                .all(|c| c.inline_parameters.is_empty()));
        }
    }

    /// The bindings take the prefix the file gives the SSD namespace (none in the default
    /// namespace), and a vendor's component is not one of the system's.
    #[test]
    fn inline_bindings_follow_the_file_s_own_prefixes() {
        let ssd = format!(
            r#"<SystemStructureDescription xmlns="{SSD}" xmlns:v="urn:vendor" version="1.0" name="s">
  <System name="root">
    <Elements>
      <v:Component name="a">
      </v:Component>
      <Component name="a" source="resources/A.fmu">
      </Component>
    </Elements>
  </System>
</SystemStructureDescription>
"#
        );
        let set = ParameterSet {
            parameters: vec![("a.x".into(), Value::Real(0.5))],
            ..ParameterSet::default()
        };
        let out = with_inline_bindings(&ssd, &set).unwrap();
        assert!(out.contains(&format!(
            "<SystemStructureDescription xmlns:ssv=\"{SSV}\" xmlns="
        )));
        assert!(out.contains(
            "source=\"resources/A.fmu\">\n        <ParameterBindings>\n          \
             <ParameterBinding>\n            <ParameterValues>\n              \
             <ssv:ParameterSet version=\"1.0\" name=\"a\">"
        ));
        assert!(out.contains("<v:Component name=\"a\">\n      </v:Component>"));
        let read = SystemStructure::parse(&out).unwrap();
        assert_eq!(read.components.len(), 1);
        assert_eq!(
            read.components[0].inline_parameters,
            [("x".to_owned(), Value::Real(0.5))]
        );
        // A root that binds ssv elsewhere is refused rather than written wrong.
        let other = ssd.replace("xmlns:v=", "xmlns:ssv=\"urn:other\" xmlns:v=");
        let e = with_inline_bindings(&other, &set).unwrap_err();
        assert_eq!(e, format!("the root binds ssv to urn:other, not {SSV}"));
    }

    #[test]
    fn the_seat_fmus_start_values_are_generated_from_the_calibration_files() {
        // `cargo xtask fmu` rewrites the file; a commit of a calibration without it fails here.
        let committed = std::fs::read_to_string(calibrated_source_path()).unwrap();
        assert_eq!(
            committed,
            calibrated_source().unwrap(),
            "seat-fmu/src/calibrated.rs is stale: run `cargo xtask fmu` and commit it"
        );
        assert!(committed.contains("(\"control.K_a1\", -16892.698652570194)"));
    }

    #[test]
    fn each_seat_system_takes_its_own_kind_s_calibration_only() {
        let real = |v: f64| Some(Value::Real(v));
        let active = calibrated_parameters("active").unwrap();
        let passive = calibrated_parameters("passive").unwrap();
        for (path, v) in calibrated_values("active") {
            assert_eq!(active.get(&path), real(v).as_ref(), "active lacks {path}");
        }
        for (path, v) in calibrated_values("passive") {
            assert_eq!(passive.get(&path), real(v).as_ref(), "passive lacks {path}");
        }
        // The active seat's damper is its own calibration's, not the passive seat's.
        let own: Vec<String> = calibrated_values("active")
            .into_iter()
            .map(|(p, _)| p)
            .collect();
        for path in ["seat.c_d", "seat.c_d_rebound", "seat.n_cd"] {
            assert!(own.iter().any(|p| p == path), "active.json sets no {path}");
        }
        for (path, v) in calibrated_values("passive") {
            if !own.contains(&path) {
                // The specification's value, which the active seat was calibrated on.
                let name = path.strip_prefix("seat.").unwrap();
                let spec = Suspension::SPECIFICATION.parameter(name).unwrap();
                assert_eq!(
                    active.get(&path),
                    real(spec).as_ref(),
                    "active lacks {path}"
                );
            } else {
                assert_ne!(
                    active.get(&path),
                    real(v).as_ref(),
                    "active has passive {path}"
                );
            }
        }
    }

    #[test]
    fn seat_plant_s_defaults_are_the_calibrated_passive_seat() {
        let xml = std::fs::read_to_string(committed_description("SeatPlant")).unwrap();
        let md = fmi_master::ModelDescription::parse(&xml).unwrap();
        let mut names = 0;
        for (path, v) in calibrated_values("passive") {
            let name = path.strip_prefix("seat.").unwrap();
            assert_eq!(
                Suspension::CALIBRATED_PASSIVE.parameter(name),
                Some(v),
                "{name}"
            );
            // And the shipped description says so.
            let start = md.variable(name).unwrap().start.as_deref();
            let shipped: f64 = start.expect("a start value").parse().unwrap();
            assert_eq!(shipped, v, "{name} in SeatPlant.xml");
            names += 1;
        }
        assert_eq!(names, 9);
        // Nothing else differs from the specification.
        let differ = Suspension::PARAMETERS
            .iter()
            .filter(|n| {
                Suspension::CALIBRATED_PASSIVE.parameter(n)
                    != Suspension::SPECIFICATION.parameter(n)
            })
            .count();
        assert_eq!(differ, names);
    }

    #[test]
    fn every_kind_binds_the_seat_parameters_it_does_not_share_with_the_fmu_defaults() {
        for system in SYSTEMS {
            let set = calibrated_parameters(system).unwrap();
            for name in Suspension::PARAMETERS {
                let default = Suspension::CALIBRATED_PASSIVE.parameter(name);
                if default != Suspension::SPECIFICATION.parameter(name) {
                    assert!(
                        set.get(&format!("seat.{name}")).is_some(),
                        "{system} leaves seat.{name} to the FMU default"
                    );
                }
            }
        }
    }

    #[test]
    fn each_cabin_system_carries_its_seat_kind_s_calibrated_seat() {
        for kind in ["passive", "semi-active", "active"] {
            let seat = calibrated_parameters(kind).unwrap();
            let cabin = calibrated_parameters(&format!("cabin-{kind}")).unwrap();
            let of = |set: &ParameterSet, component: &str| component_parameters(set, component);
            assert!(!of(&seat, "seat").is_empty());
            for component in ["seat", "control"] {
                assert_eq!(of(&seat, component), of(&cabin, component), "{kind}");
            }
            assert!(cabin.get("cab.m_seat").is_some() && of(&seat, "cab").is_empty());
        }
    }

    #[test]
    fn every_system_binds_its_parameter_set_and_every_calibrated_target_exists() {
        for name in SYSTEMS {
            let set = calibrated_parameters(name).unwrap();
            let ssd =
                std::fs::read_to_string(workspace_root().join("ssp").join(format!("{name}.ssd")))
                    .unwrap();
            let outline = SystemStructure::parse(&ssd).unwrap();
            assert!(
                outline.parameter_files.iter().any(|f| f == PARAMETER_SET),
                "{name}"
            );
            // Identifiers every SSP tool accepts: letters, digits and underscores.
            for attr in [
                "name=\"",
                "startElement=\"",
                "endElement=\"",
                "Connector=\"",
            ] {
                for id in ssd.split(attr).skip(1).filter_map(|s| s.split('"').next()) {
                    assert!(
                        id.chars().next().is_some_and(|c| c.is_ascii_alphabetic())
                            && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'),
                        "{name}: identifier {id:?}"
                    );
                }
            }
            for (path, _) in &set.parameters {
                let (comp, _) = path.split_once('.').unwrap();
                assert!(
                    outline.components.iter().any(|c| c.name == comp),
                    "{name}: the parameter set names a component {comp} the system lacks"
                );
            }
        }
    }
}
