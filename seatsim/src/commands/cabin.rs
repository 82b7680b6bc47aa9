//! `seatsim cabin`: the seats on a light and a heavy cab.

use super::prelude::*;

pub fn cabin_study(sim: &Sim, class: i32, out: &std::path::Path) -> Result<()> {
    let settings = sim.settings()?;
    let start = std::time::Instant::now();
    let rows = cabin::study(&settings, class, sim.threads())?;
    cabin::write(out, &rows, class)?;
    print!("{}", cabin::markdown(&rows, class));
    eprintln!(
        "{} runs of {} s in {:.1} s wall; wrote {}/cabin.{{md,csv}}",
        2 * rows.len(),
        settings.duration,
        start.elapsed().as_secs_f64(),
        out.display()
    );
    Ok(())
}
