//! `seatsim run`: one system as a CSV time series (and its PSD).

use super::prelude::*;

pub fn run(
    sim: &Sim,
    case: &CaseArgs,
    out: &std::path::Path,
    system: Option<PathBuf>,
    psd: Option<(PathBuf, f64)>,
) -> Result<()> {
    if system.is_some() && case.kind.is_some() {
        return Err(Error::NotApplicable(
            "--kind does not apply with --system: the system's own seat runs".into(),
        ));
    }
    let mut case = case.case();
    if let Some(path) = &system {
        case.kind = system_kind(path)?;
    }
    let mut settings = sim.settings()?;
    check_single_run(sim, &settings, &case)?;
    if let Some((_, segment)) = &psd {
        if !(segment.is_finite() && *segment > 0.0) {
            return Err(Error::argument(
                format!("--psd-segment {segment}"),
                "give seconds > 0",
            ));
        }
    }
    settings.system = system;
    let (c, rec) = experiments::run_case(&case, &settings)?;
    let create_dir = |path: &std::path::Path| match path.parent() {
        Some(dir) => std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e)),
        None => Ok(()),
    };
    create_dir(out)?;
    rec.write_csv(out)?;
    eprintln!(
        "wrote {} ({} rows); TFE_z {:.4}, s_tz {:.1} mm",
        out.display(),
        rec.time.len(),
        c.tfe,
        c.s_tz_mm
    );
    if let Some((path, segment)) = psd {
        create_dir(&path)?;
        let bins = experiments::write_psd(&path, &rec, sim.settle, sim.step, segment)?;
        eprintln!("wrote {} ({bins} bins)", path.display());
    }
    Ok(())
}

/// The seat kind of a system: its seat's `suspension` parameter.
pub fn system_kind(path: &std::path::Path) -> Result<Kind> {
    let ssp = fmi_master::SspSystem::open(path)?;
    let value = ssp.system.start_value("seat.suspension");
    if let Ok(Some(Value::Integer(k))) = value {
        if let Some(kind) = Kind::from_suspension(k) {
            return Ok(kind);
        }
    }
    Err(Error::SystemKind {
        path: path.to_owned(),
        found: format!("{value:?}"),
    })
}
