//! `seatsim`: the project's command-line tool.
//!
//! `seatsim excitation --class 5 --seed 1 --duration 60 --step 0.001 --out em5.csv` writes an
//! ISO 7096 floor signal as `time,q_s,v_s,a_s` (for fmpy's `input=` or any tabulated source).

use std::io::Write;
use std::path::PathBuf;
use std::process::ExitCode;

use clap::{Parser, Subcommand};
use floor_excitation::{Generator, CLASSES};

#[derive(Parser)]
#[command(
    name = "seatsim",
    version,
    about = "Operator-seat vibration co-simulation"
)]
struct Cli {
    #[command(subcommand)]
    command: Command,
}

#[derive(Subcommand)]
enum Command {
    /// Write an ISO 7096 floor excitation (EM1-EM9) as CSV: time,q_s,v_s,a_s.
    Excitation {
        /// Input spectral class: 1..9 for EM1..EM9 (the paper uses 3, 5, 6).
        #[arg(long, default_value_t = 5, value_parser = clap::value_parser!(i32).range(1..=9))]
        class: i32,
        /// Seed of the random source; the SeatExcitation FMU gives the same signal for it.
        #[arg(long, default_value_t = 1)]
        seed: i32,
        /// Amplitude factor (the PSD scales with its square).
        #[arg(long, default_value_t = 1.0)]
        gain: f64,
        /// Length of the record [s].
        #[arg(long, default_value_t = 60.0)]
        duration: f64,
        /// Time between rows [s].
        #[arg(long, default_value_t = 0.001)]
        step: f64,
        /// Output file (default: standard output).
        #[arg(long)]
        out: Option<PathBuf>,
    },
    /// List the ISO 7096 input spectral classes.
    Classes,
}

fn excitation(
    class: i32,
    seed: i32,
    gain: f64,
    duration: f64,
    step: f64,
    out: Option<PathBuf>,
) -> Result<(), String> {
    if !(step > 0.0 && step.is_finite()) {
        return Err(format!(
            "--step {step}: give a positive time step in seconds"
        ));
    }
    if !(duration >= 0.0 && duration.is_finite()) {
        return Err(format!("--duration {duration}: give a duration in seconds"));
    }
    // The FMU's Integer seed maps to the generator's seed by its 32 bits.
    let mut g = Generator::new(class, seed as u32 as u64, gain)?;
    let sink: Box<dyn Write> = match &out {
        Some(p) => Box::new(std::fs::File::create(p).map_err(|e| format!("{}: {e}", p.display()))?),
        None => Box::new(std::io::stdout().lock()),
    };
    let mut w = csv::Writer::from_writer(std::io::BufWriter::new(sink));
    let fail = |e: csv::Error| format!("writing the CSV: {e}");
    w.write_record(["time", "q_s", "v_s", "a_s"])
        .map_err(fail)?;
    let n = (duration / step).round() as usize;
    for k in 0..=n {
        let t = k as f64 * step;
        let s = g.sample(t)?;
        w.write_record([t, s.q, s.v, s.a].map(|x| format!("{x:e}")))
            .map_err(fail)?;
    }
    w.flush().map_err(|e| format!("writing the CSV: {e}"))?;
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

fn main() -> ExitCode {
    let cli = Cli::parse();
    let result = match cli.command {
        Command::Excitation {
            class,
            seed,
            gain,
            duration,
            step,
            out,
        } => excitation(class, seed, gain, duration, step, out),
        Command::Classes => {
            println!("class  machines                        high-pass (order, Hz)  low-pass (order, Hz)  G_0    a_P* [m/s2]  band [Hz]");
            for c in &CLASSES {
                println!(
                    "{:<6} {:<31} {} / {:<4}               {} / {:<4}              {:<6.2} {:<12.2} {}-{}",
                    c.name, c.machines, c.high_pass.order, c.high_pass.corner_hz, c.low_pass.order, c.low_pass.corner_hz, c.g0, c.a_p, c.band.0, c.band.1
                );
            }
            Ok(())
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            eprintln!("seatsim: {e}");
            ExitCode::FAILURE
        }
    }
}
