//! `seatsim sensitivity`: each row against each free parameter.

use super::prelude::*;

/// `seatsim sensitivity`: writes <calibration-dir>/<kind>-sensitivity.md.
pub fn sensitivity(
    sim: &Sim,
    kind: &[Kind],
    calibration_dir: &std::path::Path,
    delta: f64,
) -> Result<()> {
    if !(delta > 0.0 && delta <= 0.5) {
        return Err(Error::argument(
            format!("--delta {delta}"),
            "give a fraction of the value in (0, 0.5]",
        ));
    }
    let settings = sim.settings()?;
    for k in kinds(kind) {
        let md = calibrate::sensitivity(k, &settings, sim.threads(), calibration_dir, delta)?;
        let path = calibrate::sensitivity_path(k, calibration_dir);
        std::fs::write(&path, &md).map_err(|e| Error::io(&path, e))?;
        println!("{md}");
        eprintln!("wrote {}", path.display());
    }
    Ok(())
}
