//! `seatsim table1`: the paper's Table 1 through the FMUs.

use super::prelude::*;

pub fn table1(sim: &Sim, out: &std::path::Path) -> Result<Vec<experiments::Row>> {
    let settings = sim.settings()?;
    let cases = experiments::table1_cases();
    let bar = progress_bar(cases.len());
    bar.set_prefix("table1");
    let start = std::time::Instant::now();
    let results = experiments::run_parallel(&cases, &settings, sim.threads(), &|c: &Case| {
        bar.set_message(format!("{} EM{} {} kg", c.kind, c.class, c.body_mass));
        bar.inc(1);
    })?;
    bar.finish_and_clear();
    let rows = experiments::rows(&cases, &results);
    experiments::write_table1(out, &rows)?;
    println!("{}", experiments::markdown(&rows));
    eprintln!(
        "18 runs of {} s simulated in {:.1} s wall on {} threads; wrote {}/table1.{{csv,json,md}}",
        settings.duration,
        start.elapsed().as_secs_f64(),
        sim.threads(),
        out.display()
    );
    println!("{}", experiments::agreement(&rows));
    Ok(rows)
}
