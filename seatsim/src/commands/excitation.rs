//! `seatsim excitation`: an ISO 7096 floor signal as CSV.

use super::prelude::*;

#[allow(clippy::too_many_arguments)]
pub fn excitation(
    class: i32,
    seed: i32,
    gain: f64,
    fade_in: f64,
    duration: f64,
    step: f64,
    out: Option<PathBuf>,
) -> Result<()> {
    if !(step > 0.0 && step.is_finite()) {
        return Err(Error::argument(
            format!("--step {step}"),
            "give a positive time step in seconds",
        ));
    }
    if !(duration >= 0.0 && duration.is_finite()) {
        return Err(Error::argument(
            format!("--duration {duration}"),
            "give a duration in seconds",
        ));
    }
    if !(0.0..=100.0).contains(&fade_in) {
        return Err(Error::argument(
            format!("--fade-in {fade_in}"),
            "give 0 to 100 seconds",
        ));
    }
    if duration / step > MAX_EXCITATION_ROWS {
        return Err(Error::Inconsistent(format!(
            "--duration {} at --step {} is {} rows, more than {}",
            fmi_master::short(duration),
            fmi_master::short(step),
            fmi_master::short((duration / step).round()),
            fmi_master::short(MAX_EXCITATION_ROWS)
        )));
    }
    // The FMU's Integer seed maps to the generator's seed by its 32 bits.
    let mut g = Generator::new(class, seed as u32 as u64, gain).map_err(Error::Excitation)?;
    let sink: Box<dyn Write> = match &out {
        Some(p) => Box::new(std::fs::File::create(p).map_err(|e| Error::io(p, e))?),
        None => Box::new(std::io::stdout().lock()),
    };
    let mut w = csv::Writer::from_writer(std::io::BufWriter::new(sink));
    let fail = |e| match &out {
        Some(p) => Error::csv(p, e),
        None => Error::CsvOutput(e),
    };
    w.write_record(["time", "q_s", "v_s", "a_s"])
        .map_err(fail)?;
    let n = (duration / step).round() as usize;
    for k in 0..=n {
        let t = k as f64 * step;
        let s = g.sample(t).map_err(Error::Excitation)?.faded_in(t, fade_in);
        w.write_record([t, s.q, s.v, s.a].map(|x| format!("{x:e}")))
            .map_err(fail)?;
    }
    w.flush().map_err(|e| fail(e.into()))?;
    if let Some(p) = out {
        eprintln!(
            "wrote {} rows of {} to {}",
            n + 1,
            CLASSES[(class - 1) as usize].name,
            p.display()
        );
    }
    Ok(())
}
