//! Packaging: builds each FMU crate as a release cdylib and zips it with the
//! `modelDescription.xml` and documentation the binary itself generates from its variable table.

use std::ffi::{c_char, CStr};
use std::io::Write;
use std::path::{Path, PathBuf};
use std::process::Command;

use seat_physics::plant::Suspension;

/// An FMU of the workspace: its cargo package, library name and modelIdentifier.
#[derive(Debug, Clone, Copy)]
pub struct FmuCrate {
    pub package: &'static str,
    pub lib_name: &'static str,
    pub model_identifier: &'static str,
}

pub const FMUS: &[FmuCrate] = &[
    FmuCrate {
        package: "seat-plant",
        lib_name: "seat_plant",
        model_identifier: "SeatPlant",
    },
    FmuCrate {
        package: "seat-excitation",
        lib_name: "seat_excitation",
        model_identifier: "SeatExcitation",
    },
    FmuCrate {
        package: "semi-active-controller",
        lib_name: "semi_active_controller",
        model_identifier: "SemiActiveController",
    },
    FmuCrate {
        package: "active-controller",
        lib_name: "active_controller",
        model_identifier: "ActiveController",
    },
    FmuCrate {
        package: "cabin",
        lib_name: "cabin",
        model_identifier: "Cabin",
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

/// Builds every FMU crate in release mode.
pub fn build(build_dir: &Path) -> Result<(), String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.current_dir(workspace_root())
        .args(["build", "--release", "--lib"])
        .arg("--target-dir")
        .arg(build_dir);
    for f in FMUS {
        cmd.args(["-p", f.package]);
    }
    let status = cmd.status().map_err(|e| format!("cannot run cargo: {e}"))?;
    if !status.success() {
        return Err(format!("cargo build of the FMU crates failed ({status})"));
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
    Ok((
        text(b"fmuSrcModelDescription")?,
        text(b"fmuSrcDocumentation")?,
    ))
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
    let lib = library_path(build_dir, f);
    let (xml, html) = generated_texts(&lib)?;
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
                    plant_parameter_set(k)?.into_bytes(),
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
                platform_folder(),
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
pub fn plant_parameter_set(kind: &str) -> Result<String, String> {
    let system = calibrated_parameters(kind)?;
    let mut out = format!(
        "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n<ssv:ParameterSet \
         xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" \
         version=\"1.0\" name=\"{}_seat\">\n  <ssv:Parameters>\n",
        kind.replace('-', "_")
    );
    for line in system.lines() {
        if let Some(rest) = line.trim().strip_prefix("<ssv:Parameter name=\"seat.") {
            out.push_str(&format!("    <ssv:Parameter name=\"{rest}\n"));
        }
    }
    out.push_str("  </ssv:Parameters>\n</ssv:ParameterSet>\n");
    Ok(out)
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

/// Sets the Real parameter `name` (`component.variable`) in the parameter set `ssv`,
/// replacing a parameter of that name or adding one.
pub fn set_parameter(ssv: &str, name: &str, value: f64) -> Result<String, String> {
    let line =
        format!("<ssv:Parameter name=\"{name}\"><ssv:Real value=\"{value}\"/></ssv:Parameter>");
    let open = format!("<ssv:Parameter name=\"{name}\">");
    if let Some(i) = ssv.find(&open) {
        let j = i
            + ssv[i..]
                .find("</ssv:Parameter>")
                .ok_or("unterminated parameter")?
            + "</ssv:Parameter>".len();
        Ok(format!("{}{line}{}", &ssv[..i], &ssv[j..]))
    } else {
        let i = ssv
            .find("  </ssv:Parameters>")
            .ok_or("the parameter set has no </ssv:Parameters>")?;
        Ok(format!("{}    {line}\n{}", &ssv[..i], &ssv[i..]))
    }
}

/// The parameter set of a seat system, `ssp/<name>.ssv`, with the calibrated parameters of
/// its seat kind's `calibration/<kind>.json` (if that file exists) written into it. Each kind
/// has one set of its own (docs/model.md 6); the active seat's hydraulic damper is its own too.
pub fn calibrated_parameters(name: &str) -> Result<String, String> {
    let ssv_path = workspace_root().join("ssp").join(format!("{name}.ssv"));
    let ssv =
        std::fs::read_to_string(&ssv_path).map_err(|e| format!("{}: {e}", ssv_path.display()))?;
    bind_specification(write_calibration(ssv, seat_kind(name))?)
}

/// `ssv` with every seat parameter that it leaves unbound and whose SeatPlant default (the
/// calibrated passive seat) differs from the specification bound to the specification's
/// value: the semi-active and active seats were calibrated on those, so no kind's system
/// depends on which seat the FMU's defaults are. (The passive set binds them all itself.)
fn bind_specification(mut ssv: String) -> Result<String, String> {
    let (spec, default) = (Suspension::SPECIFICATION, Suspension::CALIBRATED_PASSIVE);
    for name in Suspension::PARAMETERS {
        let path = format!("seat.{name}");
        let value = spec.parameter(name).ok_or("unknown suspension parameter")?;
        if Some(value) != default.parameter(name)
            && !ssv.contains(&format!("<ssv:Parameter name=\"{path}\">"))
        {
            ssv = set_parameter(&ssv, &path, value)?;
        }
    }
    Ok(ssv)
}

/// `ssv` with the values of `calibration/<name>.json` written into it.
fn write_calibration(mut ssv: String, name: &str) -> Result<String, String> {
    let cal_path = workspace_root()
        .join("calibration")
        .join(format!("{name}.json"));
    let Ok(text) = std::fs::read_to_string(&cal_path) else {
        return Ok(ssv);
    };
    let cal: serde_json::Value =
        serde_json::from_str(&text).map_err(|e| format!("{}: {e}", cal_path.display()))?;
    let bad = |what: &str| format!("{}: {what}", cal_path.display());
    for p in cal["parameters"]
        .as_array()
        .ok_or_else(|| bad("no parameters"))?
    {
        let value = p["value"]
            .as_f64()
            .ok_or_else(|| bad("a parameter has no value"))?;
        for target in p["sets"]
            .as_array()
            .ok_or_else(|| bad("a parameter sets nothing"))?
        {
            let path = target[0].as_str().ok_or_else(|| bad("bad target"))?;
            let factor = target[1].as_f64().ok_or_else(|| bad("bad factor"))?;
            if !path.contains('.') {
                return Err(bad("target is not component.variable"));
            }
            ssv = set_parameter(&ssv, path, value * factor).map_err(|e| bad(&e))?;
        }
    }
    Ok(ssv)
}

/// The SSD with each component's parameters from `ssv` also bound inline at the component:
/// tools that read only component bindings (libcosim) and tools that read the system's
/// parameter file (OMSimulator, this project) then set the same values; fmpy takes the file.
pub fn with_inline_bindings(ssd: &str, ssv: &str) -> Result<String, String> {
    let mut out = String::with_capacity(ssd.len() + ssv.len());
    let mut rest = ssd;
    while let Some(i) = rest.find("<ssd:Component name=\"") {
        let name_start = i + "<ssd:Component name=\"".len();
        let name = rest[name_start..]
            .split('"')
            .next()
            .ok_or("unterminated component name")?;
        let end = i + rest[i..]
            .find("</ssd:Component>")
            .ok_or("unterminated component")?;
        let prefix = format!("<ssv:Parameter name=\"{name}.");
        let lines: Vec<String> = ssv
            .lines()
            .filter_map(|l| l.trim().strip_prefix(&prefix))
            .map(|l| format!("                  <ssv:Parameter name=\"{l}"))
            .collect();
        out.push_str(&rest[..end]);
        if !lines.is_empty() {
            out.push_str(&format!(
                "  <ssd:ParameterBindings>\n          <ssd:ParameterBinding>\n            \
                 <ssd:ParameterValues>\n              <ssv:ParameterSet version=\"1.0\" \
                 name=\"{name}\">\n                <ssv:Parameters>\n{}\n                \
                 </ssv:Parameters>\n              </ssv:ParameterSet>\n            \
                 </ssd:ParameterValues>\n          </ssd:ParameterBinding>\n        \
                 </ssd:ParameterBindings>\n      ",
                lines.join("\n")
            ));
        }
        rest = &rest[end..];
    }
    out.push_str(rest);
    if !out.contains("xmlns:ssv=") {
        out = out.replacen(
            "<ssd:SystemStructureDescription ",
            "<ssd:SystemStructureDescription xmlns:ssv=\"http://ssp-standard.org/SSP1/SystemStructureParameterValues\" ",
            1,
        );
    }
    Ok(out)
}

/// Zips `ssp/<name>.ssd` as `SystemStructure.ssd`, its calibrated parameter set as
/// [`PARAMETER_SET`], and the FMUs it names under `resources/`.
pub fn package_system(out_dir: &Path, name: &str) -> Result<PathBuf, String> {
    let ssd_path = workspace_root().join("ssp").join(format!("{name}.ssd"));
    let ssd =
        std::fs::read_to_string(&ssd_path).map_err(|e| format!("{}: {e}", ssd_path.display()))?;
    if !ssd.contains(&format!("source=\"{PARAMETER_SET}\"")) {
        return Err(format!(
            "{}: does not bind {PARAMETER_SET}",
            ssd_path.display()
        ));
    }
    let ssv = calibrated_parameters(name)?;
    let ssd = with_inline_bindings(&ssd, &ssv)?;
    let path = out_dir.join(format!("{name}.ssp"));
    let tmp = out_dir.join(format!(".{name}.ssp.{}", std::process::id()));
    let file = std::fs::File::create(&tmp).map_err(|e| format!("{}: {e}", tmp.display()))?;
    let mut zip = zip::ZipWriter::new(file);
    let opts =
        zip::write::SimpleFileOptions::default().compression_method(zip::CompressionMethod::Stored);
    for (entry, text) in [("SystemStructure.ssd", &ssd), (PARAMETER_SET, &ssv)] {
        zip.start_file(entry, opts).map_err(|e| e.to_string())?;
        zip.write_all(text.as_bytes()).map_err(|e| e.to_string())?;
    }
    for source in ssd
        .split("source=\"")
        .skip(1)
        .filter_map(|s| s.split('"').next())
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

/// Builds and packages every FMU and then every seat system; returns the archive paths.
pub fn package(build_dir: &Path, out_dir: &Path) -> Result<Vec<PathBuf>, String> {
    build(build_dir)?;
    let mut paths = FMUS
        .iter()
        .map(|f| package_one(build_dir, out_dir, f))
        .collect::<Result<Vec<_>, _>>()?;
    for s in SYSTEMS {
        paths.push(package_system(out_dir, s)?);
    }
    Ok(paths)
}

/// Rewrites the committed `modelDescription/<id>.xml` files from freshly built binaries.
pub fn update_descriptions(build_dir: &Path) -> Result<Vec<PathBuf>, String> {
    build(build_dir)?;
    let mut written = Vec::new();
    for f in FMUS {
        let (xml, _) = generated_texts(&library_path(build_dir, f))?;
        let path = committed_description(f.model_identifier);
        std::fs::write(&path, xml).map_err(|e| format!("{}: {e}", path.display()))?;
        written.push(path);
    }
    Ok(written)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_calibrated_value_replaces_or_extends_a_parameter() {
        let ssv =
            std::fs::read_to_string(workspace_root().join("ssp").join("semi-active.ssv")).unwrap();
        let replaced = set_parameter(&ssv, "control.K_a2", -1234.5).unwrap();
        assert!(replaced.contains(
            "<ssv:Parameter name=\"control.K_a2\"><ssv:Real value=\"-1234.5\"/></ssv:Parameter>"
        ));
        assert_eq!(replaced.matches("name=\"control.K_a2\"").count(), 1);
        let added = set_parameter(&replaced, "seat.F_c", 55.0).unwrap();
        assert!(added.contains(
            "    <ssv:Parameter name=\"seat.F_c\"><ssv:Real value=\"55\"/></ssv:Parameter>\n  </ssv:Parameters>"
        ));
        assert!(set_parameter("<ssv:ParameterSet/>", "seat.x", 1.0).is_err());
    }

    #[test]
    fn each_seat_system_takes_its_own_kind_s_calibration_only() {
        let values = |kind: &str| -> Vec<(String, f64)> {
            let path = workspace_root()
                .join("calibration")
                .join(format!("{kind}.json"));
            let file: serde_json::Value =
                serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
            let mut out = Vec::new();
            for p in file["parameters"].as_array().unwrap() {
                for t in p["sets"].as_array().unwrap() {
                    let v = p["value"].as_f64().unwrap() * t[1].as_f64().unwrap();
                    out.push((t[0].as_str().unwrap().to_owned(), v));
                }
            }
            out
        };
        let line = |path: &str, v: f64| {
            format!("<ssv:Parameter name=\"{path}\"><ssv:Real value=\"{v}\"/></ssv:Parameter>")
        };
        let active = calibrated_parameters("active").unwrap();
        let passive = calibrated_parameters("passive").unwrap();
        for (path, v) in values("active") {
            assert!(active.contains(&line(&path, v)), "active lacks {path}");
        }
        for (path, v) in values("passive") {
            assert!(passive.contains(&line(&path, v)), "passive lacks {path}");
        }
        // The active seat's damper is its own calibration's, not the passive seat's.
        let own: Vec<String> = values("active").into_iter().map(|(p, _)| p).collect();
        for path in ["seat.c_d", "seat.c_d_rebound", "seat.n_cd"] {
            assert!(own.iter().any(|p| p == path), "active.json sets no {path}");
        }
        for (path, v) in values("passive") {
            if !own.contains(&path) {
                // The specification's value, which the active seat was calibrated on.
                let name = path.strip_prefix("seat.").unwrap();
                let spec = Suspension::SPECIFICATION.parameter(name).unwrap();
                assert!(active.contains(&line(&path, spec)), "active lacks {path}");
            } else {
                assert!(
                    !active.contains(&line(&path, v)),
                    "active has passive {path}"
                );
            }
        }
    }

    #[test]
    fn seat_plant_s_defaults_are_the_calibrated_passive_seat() {
        let path = workspace_root().join("calibration/passive.json");
        let file: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap();
        let xml = std::fs::read_to_string(workspace_root().join("modelDescription/SeatPlant.xml"))
            .unwrap();
        let mut names = 0;
        for p in file["parameters"].as_array().unwrap() {
            let value = p["value"].as_f64().unwrap();
            for t in p["sets"].as_array().unwrap() {
                let name = t[0].as_str().unwrap().strip_prefix("seat.").unwrap();
                let v = value * t[1].as_f64().unwrap();
                assert_eq!(
                    Suspension::CALIBRATED_PASSIVE.parameter(name),
                    Some(v),
                    "{name}"
                );
                // And the shipped description says so.
                let at = xml.find(&format!("name=\"{name}\"")).unwrap();
                let start = &xml[at..][xml[at..].find("start=\"").unwrap() + 7..];
                let shipped: f64 = start[..start.find('"').unwrap()].parse().unwrap();
                assert_eq!(shipped, v, "{name} in SeatPlant.xml");
                names += 1;
            }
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
                        set.contains(&format!("<ssv:Parameter name=\"seat.{name}\">")),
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
            let lines = |ssv: &str| -> Vec<String> {
                ssv.lines()
                    .map(str::trim)
                    .filter(|l| l.contains("\"seat.") || l.contains("\"control."))
                    .map(String::from)
                    .collect()
            };
            assert!(!lines(&seat).is_empty());
            assert_eq!(lines(&seat), lines(&cabin), "{kind}");
            assert!(cabin.contains("\"cab.m_seat\"") && !seat.contains("\"cab."));
        }
    }

    #[test]
    fn every_system_binds_its_parameter_set_and_every_calibrated_target_exists() {
        for name in SYSTEMS {
            let ssv = calibrated_parameters(name).unwrap();
            let ssd =
                std::fs::read_to_string(workspace_root().join("ssp").join(format!("{name}.ssd")))
                    .unwrap();
            assert!(ssd.contains(PARAMETER_SET), "{name}");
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
            for comp in ssv
                .split("name=\"")
                .skip(2)
                .filter_map(|s| s.split('.').next())
            {
                assert!(
                    ssd.contains(&format!("<ssd:Component name=\"{comp}\"")),
                    "{name}: the parameter set names a component {comp} the system lacks"
                );
            }
        }
    }
}
