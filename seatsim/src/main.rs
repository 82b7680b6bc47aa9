//! `seatsim`: the project's command-line tool.
//!
//! - `seatsim table1`: the paper's Table 1 (3 seats x EM3, EM5, EM6 x 55, 98 kg) through the
//!   FMUs, beside the paper's values, written to `results/table1.{csv,json,md}`;
//! - `seatsim iso7096`: TFE_z, s_tz, SEAT and VDV of one seat, class and body mass, with the
//!   W_b-weighted rms, MTVV, crest factor, A(8) and VDV(8) (ISO 2631-1);
//! - `seatsim run`: one system with parameter overrides, as a CSV time series (and its PSD);
//! - `seatsim simulate`: any FMI 2.0 co-simulation FMU or SSP system, CSV in and out;
//! - `seatsim cabin`: each seat on a light and a heavy cab, two-way against one-way coupled;
//! - `seatsim transmissibility`: the Fig. 8 curves (EM5, both masses, three seats) as CSV, the
//!   statements judged with their margins as `fig8.json`;
//! - `seatsim excitation`: an ISO 7096 floor signal as `time,q_s,v_s,a_s`;
//! - `seatsim calibrate`: the seat parameters identified from the paper's simulated Table 1;
//! - `seatsim bound`: the frictionless passive seat's highest Fig. 8 peak with EM3 and EM5 within;
//! - `seatsim report`: `results/report.md` (Table 1, its spread over seeds, convergence,
//!   calibration, Fig. 8, a reading).

use std::path::PathBuf;
use std::process::ExitCode;

use anyhow::Context;
use clap::{Parser, Subcommand};
use seatsim::cli::{parse_class, parse_mass, CaseArgs, Sim};
use seatsim::commands::{
    bound, cabin_study, calibrate, classes, excitation, iso7096, report, run, sensitivity, table1,
    transmissibility_command, CalibrateOptions,
};
use seatsim::{simulate, Kind};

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
    /// Reproduce the paper's Table 1 (18 runs, in parallel) and write results/table1.*.
    Table1 {
        #[command(flatten)]
        sim: Sim,
        /// Output directory.
        #[arg(long, default_value = "results")]
        out: PathBuf,
    },
    /// ISO 7096 test of one seat: TFE_z, s_tz, SEAT (W_k) and VDV; the W_k and W_b weighted
    /// rms, MTVV, crest factor, A(8) and VDV(8) of the seat (ISO 2631-1).
    Iso7096 {
        #[command(flatten)]
        sim: Sim,
        #[command(flatten)]
        case: CaseArgs,
        /// Daily exposure time for A(8) and VDV(8) [h].
        #[arg(long, default_value_t = 8.0, value_name = "HOURS")]
        exposure: f64,
    },
    /// Run one seat system and write its time series (floor.a_s, seat.a_1, seat.r) as CSV.
    Run {
        #[command(flatten)]
        sim: Sim,
        #[command(flatten)]
        case: CaseArgs,
        /// Output CSV.
        #[arg(long, default_value = "results/run.csv")]
        out: PathBuf,
        /// An SSP file to run instead of <fmu-dir>/<kind>.ssp (with components floor and seat).
        #[arg(long)]
        system: Option<PathBuf>,
        /// Also write the PSD of every recorded signal over the observation period as CSV,
        /// frequency,<signal>... (Welch, Hann, half overlap, one-sided; unit^2/Hz).
        #[arg(long, value_name = "FILE")]
        psd: Option<PathBuf>,
        /// Welch segment length of --psd [s] (bins of 1/SECONDS Hz; at most the record).
        #[arg(long, default_value_t = 5.0, value_name = "SECONDS")]
        psd_segment: f64,
    },
    /// Identify each seat kind's free parameters from the paper's simulated Table 1 values and
    /// write calibration/<kind>.json (then `cargo xtask fmu` puts them into the .ssp files).
    /// An option given twice takes its last value, so that a file's recorded command can be
    /// rerun with another budget or output directory appended.
    #[command(args_override_self = true)]
    Calibrate {
        #[command(flatten)]
        sim: Sim,
        /// Seat kinds to calibrate (default: all three).
        #[arg(long, value_enum)]
        kind: Vec<Kind>,
        #[command(flatten)]
        options: CalibrateOptions,
    },
    /// How each Table 1 row of a seat kind answers each free parameter, around its calibrated
    /// values: writes <calibration-dir>/<kind>-sensitivity.md.
    Sensitivity {
        #[command(flatten)]
        sim: Sim,
        /// Seat kinds (default: all three).
        #[arg(long, value_enum)]
        kind: Vec<Kind>,
        /// Where the calibration files are, and the tables go.
        #[arg(long, default_value = "calibration")]
        calibration_dir: PathBuf,
        /// Each parameter moves by this fraction of its value down and up (at least 1 % of
        /// its range).
        #[arg(long, default_value_t = 0.2)]
        delta: f64,
    },
    /// The frictionless passive seat's bound: the highest Fig. 8 peak a linear seat reaches
    /// with Table 1's EM3 and EM5 rows within, per operator, then that seat through the FMUs
    /// without and with the kept friction (calibration/README.md, fifth round).
    Bound {
        #[command(flatten)]
        sim: Sim,
        /// s_tz of the linear model: this factor times the suspension travel's rms (what the
        /// frictionless seat's EM5 records at the bound, 362 s, seed 1, give).
        #[arg(long, default_value_t = 7.6)]
        range_factor: f64,
        /// Instead: scan linear forms beside the spring and the damper (a reservoir behind an
        /// orifice, an inerter) for a frictionless seat that carries EM6 with the peak
        /// (calibration/README.md, sixth round). Linear model only, no FMU runs.
        #[arg(long)]
        forms: bool,
    },
    /// Table 1, the transmissibility plots and results/report.md with a reading of them.
    Report {
        #[command(flatten)]
        sim: Sim,
        /// Output directory (report.md and everything it shows) [default: results; with
        /// --quick target/report-quick, so that the committed report stays].
        #[arg(long)]
        out: Option<PathBuf>,
        /// Seeds to show Table 1's spread over (--seed and the next ones) [default: 5; 2 with
        /// --quick].
        #[arg(long)]
        seeds: Option<usize>,
        /// A report in about a minute instead of about eight: 62 s records (60 s observed)
        /// unless --duration is given, and 2 seeds.
        #[arg(long)]
        quick: bool,
        /// Where the calibration files (and their README.md) are.
        #[arg(long, default_value = "calibration")]
        calibration_dir: PathBuf,
    },
    /// Run any FMI 2.0 co-simulation FMU or SSP system and write its outputs (every type) as
    /// CSV: start, stop and step from the command line, else from the model's
    /// DefaultExperiment (stop 1 s and 500 steps where it has none).
    Simulate(simulate::Options),
    /// The seats on a cab (the cabin-<kind> systems): a light and a heavy cab, 55 and 98 kg,
    /// the seat's force fed back to the cab (two-way) or not (one-way); TFE_z from the frame
    /// and from the cab floor. Writes <out>/cabin.{md,csv}.
    Cabin {
        #[command(flatten)]
        sim: Sim,
        /// Input spectral class moving the frame: EM1..EM9 (EM5 or 5).
        #[arg(long, default_value = "EM5", value_parser = parse_class)]
        class: i32,
        /// Output directory.
        #[arg(long, default_value = "results")]
        out: PathBuf,
    },
    /// Seat/floor acceleration transmissibility (Fig. 8: EM5, 55 and 98 kg), the three seats;
    /// the Fig. 8 statements are checked for EM5 at 55 and 98 kg (written to <out>/fig8.json).
    Transmissibility {
        #[command(flatten)]
        sim: Sim,
        /// Input spectral class EM1..EM9 (EM5 or 5).
        #[arg(long, default_value = "EM5", value_parser = parse_class)]
        class: i32,
        /// Operator body mass [kg], 30 to 200; repeatable [default: 55 and 98].
        #[arg(long, value_parser = parse_mass, allow_hyphen_values = true)]
        mass: Vec<f64>,
        /// Output directory.
        #[arg(long, default_value = "results")]
        out: PathBuf,
    },
    /// Write an ISO 7096 floor excitation (EM1-EM9) as CSV: time,q_s,v_s,a_s.
    Excitation {
        /// Input spectral class: EM1..EM9, as EM5 or 5 (the paper uses 3, 5, 6).
        #[arg(long, default_value = "EM5", value_parser = parse_class)]
        class: i32,
        /// Seed of the random source; the SeatExcitation FMU gives the same signal for it.
        #[arg(long, default_value_t = 1)]
        seed: i32,
        /// Amplitude factor (the PSD scales with its square).
        #[arg(long, default_value_t = 1.0)]
        gain: f64,
        /// The signal fades in from rest over this time [s], as the FMU's fadeIn (0: none).
        #[arg(long, default_value_t = 1.0)]
        fade_in: f64,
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

fn main() -> ExitCode {
    // An interrupted run leaves no unpacked archive behind (dropping them is not reached when
    // a signal ends the process).
    let _ = ctrlc::set_handler(|| {
        fmi_master::archive::remove_all();
        eprintln!("seatsim: interrupted");
        std::process::exit(130);
    });
    let cli = Cli::parse();
    match execute(cli.command) {
        Ok(()) => ExitCode::SUCCESS,
        Err(e) => {
            // `:#`: the context, then the library's message.
            eprintln!("seatsim: {e:#}");
            ExitCode::FAILURE
        }
    }
}

/// Runs one command; its errors name the command (the library's name the files).
fn execute(command: Command) -> anyhow::Result<()> {
    match command {
        Command::Table1 { sim, out } => {
            table1(&sim, &out).context("table1")?;
        }
        Command::Iso7096 {
            sim,
            case,
            exposure,
        } => iso7096(&sim, &case, exposure).context("iso7096")?,
        Command::Run {
            sim,
            case,
            out,
            system,
            psd,
            psd_segment,
        } => run(&sim, &case, &out, system, psd.map(|p| (p, psd_segment))).context("run")?,
        Command::Transmissibility {
            sim,
            out,
            class,
            mass,
        } => transmissibility_command(&sim, &out, class, mass).context("transmissibility")?,
        Command::Bound {
            sim,
            range_factor,
            forms,
        } => bound(&sim, range_factor, forms).context("bound")?,
        Command::Cabin { sim, class, out } => cabin_study(&sim, class, &out).context("cabin")?,
        Command::Simulate(o) => {
            let summary = simulate::simulate(&o).context("simulate")?;
            print!("{summary}");
        }
        Command::Report {
            sim,
            out,
            seeds,
            quick,
            calibration_dir,
        } => report(sim, out, seeds, quick, &calibration_dir).context("report")?,
        Command::Sensitivity {
            sim,
            kind,
            calibration_dir,
            delta,
        } => sensitivity(&sim, &kind, &calibration_dir, delta).context("sensitivity")?,
        Command::Calibrate { sim, kind, options } => {
            calibrate(&sim, &kind, &options).context("calibrate")?
        }
        Command::Excitation {
            class,
            seed,
            gain,
            fade_in,
            duration,
            step,
            out,
        } => excitation(class, seed, gain, fade_in, duration, step, out).context("excitation")?,
        Command::Classes => classes(),
    }
    Ok(())
}
