//! `seatsim iso7096`: one seat, class and operator, with the ISO 2631-1 figures.

use super::prelude::*;

pub fn iso7096(sim: &Sim, case: &CaseArgs, exposure_h: f64) -> Result<()> {
    if !(exposure_h.is_finite() && exposure_h > 0.0) {
        return Err(Error::argument(
            format!("--exposure {exposure_h}"),
            "give hours > 0",
        ));
    }
    let case = case.case();
    let settings = sim.settings()?;
    check_single_run(sim, &settings, &case)?;
    let (c, e, _) = experiments::run_case_figures(&case, &settings, &[])?;
    let exposure = exposure_h * 3600.0;
    println!(
        "{} seat, EM{}, {} kg, {} s:",
        case.kind,
        case.class,
        case.body_mass,
        sim.duration - sim.settle
    );
    println!("  TFE_z     {:.4}", c.tfe);
    println!("  s_tz      {:.1} mm", c.s_tz_mm);
    println!("  SEAT      {:.4}  (W_k weighted, ISO 2631-1)", c.seat);
    println!(
        "  SEAT W_b  {:.4}  (W_b weighted, BS 6841 / ISO 2631-4)",
        e.wb_seat / e.wb_floor
    );
    println!(
        "  VDV seat  {:.3} m/s^1.75   floor {:.3} m/s^1.75",
        c.vdv_seat, c.vdv_floor
    );
    println!(
        "  rms       seat {:.3} m/s2   floor {:.3} m/s2",
        c.a_rms_seat, c.a_rms_floor
    );
    println!(
        "  a_w W_k   seat {:.3} m/s2   floor {:.3} m/s2",
        e.wk_seat, e.wk_floor
    );
    println!(
        "  a_w W_b   seat {:.3} m/s2   floor {:.3} m/s2",
        e.wb_seat, e.wb_floor
    );
    // ISO 2631-1 6.3: the rms method alone suffices for crest factors up to 9 and
    // MTVV / a_w up to 1.5.
    println!(
        "  MTVV      {:.3} m/s2   MTVV/a_w {:.2}   (W_k seat, 1 s running rms)",
        e.mtvv,
        e.mtvv / e.wk_seat
    );
    println!("  crest     {:.2}  (W_k seat, peak / a_w)", e.crest);
    println!(
        "  A(8)      {:.3} m/s2   VDV({}) {:.3} m/s^1.75   (W_k seat, {} h a day)",
        e.a8(exposure),
        fmi_master::short(exposure_h),
        e.vdv(exposure),
        fmi_master::short(exposure_h)
    );
    Ok(())
}
