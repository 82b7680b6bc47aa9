//! The library's errors. Each message includes its cause's, so no variant exposes a
//! `source()` (a chain printer would show the cause twice).

use std::path::PathBuf;

/// What a `seatsim` function can fail with.
#[derive(Debug, thiserror::Error)]
pub enum Error {
    /// The master's: an FMU, SSP system or recording.
    #[error(transparent)]
    Master(#[from] fmi_master::Error),
    /// A system that does not open or instantiate (the FMUs are likely not built).
    #[error("{0}\n(build the FMUs and systems first: cargo xtask fmu, or pass --fmu-dir)")]
    Instantiate(fmi_master::Error),
    /// One run that failed, `what` naming it (seat, class, mass).
    #[error("{what}: {error}")]
    Run {
        what: String,
        error: fmi_master::Error,
    },
    /// `seatsim simulate`'s run that failed: its summary so far, and where the rows went.
    #[error("{summary}{error}{kept}")]
    Simulation {
        summary: String,
        error: Box<fmi_master::Error>,
        kept: String,
    },
    /// A file the master read that it refused (an input table).
    #[error("{}: {error}", path.display())]
    File {
        path: PathBuf,
        error: fmi_master::Error,
    },
    #[error("{}: {error}", path.display())]
    Io {
        path: PathBuf,
        error: std::io::Error,
    },
    #[error("{}: {error}", path.display())]
    Csv { path: PathBuf, error: csv::Error },
    /// Writing CSV to standard output.
    #[error("writing the CSV: {0}")]
    CsvOutput(csv::Error),
    #[error("{}: {error}", path.display())]
    Json {
        path: PathBuf,
        error: serde_json::Error,
    },
    /// A name that is no seat kind.
    #[error("{0:?} is not a seat kind ({kinds})", kinds = crate::Kind::NAMES.join(", "))]
    UnknownKind(String),
    #[error("{0:?} is not EM1..EM9 (give EM5 or 5)")]
    UnknownClass(String),
    #[error("{0:?}: give an operator body mass of {min} to {max} kg", min = crate::cli::MASSES.start(), max = crate::cli::MASSES.end())]
    BadMass(String),
    /// A `--set` that is malformed, names no seat kind, or sets what an option says.
    #[error("--set {arg}: {reason}")]
    Set { arg: String, reason: String },
    /// A command-line value out of its range: `arg` is the option and its value.
    #[error("{arg}: {reason}")]
    Argument { arg: String, reason: String },
    /// An option that does not apply here.
    #[error("{0}")]
    NotApplicable(String),
    /// Options each valid but not together (the run's times, a record's length).
    #[error("{0}")]
    Inconsistent(String),
    /// A system whose seat kind cannot be told.
    #[error("{}: no seat.suspension of 1, 2 or 3 to tell its seat kind ({found})", path.display())]
    SystemKind { path: PathBuf, found: String },
    /// A polish (`--restart`) without an earlier calibration file.
    #[error("{}: not found (calibrate without --restart first)", path.display())]
    NoCalibration { path: PathBuf },
    /// The floor excitation's generator.
    #[error("{0}")]
    Excitation(String),
    #[error("the built-in font does not load")]
    Font,
    /// Drawing a plot into `path`.
    #[error("{}: {message}", path.display())]
    Plot { path: PathBuf, message: String },
    /// A parallel case that never ran (a worker thread ended early).
    #[error("case not run")]
    NotRun,
    /// The optimizer's own failure (not a run's: those are [`Error::Run`]).
    #[error("the search failed: {0}")]
    Search(String),
}

pub type Result<T> = std::result::Result<T, Error>;

impl Error {
    pub(crate) fn io(path: impl Into<PathBuf>, error: std::io::Error) -> Error {
        Error::Io {
            path: path.into(),
            error,
        }
    }

    pub(crate) fn csv(path: impl Into<PathBuf>, error: csv::Error) -> Error {
        Error::Csv {
            path: path.into(),
            error,
        }
    }

    pub(crate) fn json(path: impl Into<PathBuf>, error: serde_json::Error) -> Error {
        Error::Json {
            path: path.into(),
            error,
        }
    }

    pub(crate) fn set(arg: impl Into<String>, reason: impl Into<String>) -> Error {
        Error::Set {
            arg: arg.into(),
            reason: reason.into(),
        }
    }

    pub(crate) fn argument(arg: impl Into<String>, reason: impl Into<String>) -> Error {
        Error::Argument {
            arg: arg.into(),
            reason: reason.into(),
        }
    }
}
