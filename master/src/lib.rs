//! `fmi-master`: a minimal FMI 2.0 Co-Simulation master. It knows nothing of the project's
//! models: it unpacks any `.fmu`, resolves every FMI function, instantiates with a logger that
//! forwards to the `log` crate, sets variables by name, steps and records.

pub mod api3;
pub mod archive;
pub mod description;
pub mod description3;
pub mod fmu;
#[cfg(feature = "fuzz")]
pub mod fuzz;
pub mod sim;
pub mod ssp;
pub mod ssp_xml;
pub mod ssv;
pub mod system;
pub mod validate;

pub use description::{ModelDescription, ScalarVariable, VarType};
pub use fmi2::{Causality, Initial, Variability};
pub use fmu::{Fmu, FmuState, Instance, LogMessage, OpenOptions, Value};
pub use sim::{Ended, Experiment, InputTable, Recording, RunLimits};
pub use ssp::{SspArchive, SspExperiment, SspSystem, SystemStructure};
pub use system::{Coupling, Stepping, System};
pub use validate::{validate, Validation};

use std::path::Path;

#[derive(Debug)]
pub enum Error {
    Io(String),
    Archive(String),
    Description(String),
    Library(String),
    MissingFunctions(Vec<String>),
    Instantiate {
        model: String,
        messages: Vec<String>,
    },
    Call {
        instance: String,
        function: String,
        status: i32,
        messages: Vec<String>,
    },
    UnknownVariable {
        model: String,
        name: String,
    },
    Type {
        name: String,
        expected: String,
        got: String,
    },
    Csv(String),
    System(String),
    /// An SSP file's SystemStructure.ssd or .ssv (the message names which, and where).
    Ssp(String),
    /// Experiment settings that cannot run: bad times, or a run past a limit.
    Experiment(String),
}

impl Error {
    fn io(path: &Path, e: std::io::Error) -> Error {
        Error::Io(format!("{}: {e}", path.display()))
    }

    /// The same error with `from` replaced by `to` in its text (a temporary path by the
    /// archive it came from).
    pub fn relabel(self, from: &str, to: &str) -> Error {
        let r = |m: String| m.replace(from, to);
        match self {
            Error::Io(m) => Error::Io(r(m)),
            Error::Archive(m) => Error::Archive(r(m)),
            Error::Description(m) => Error::Description(r(m)),
            Error::Library(m) => Error::Library(r(m)),
            Error::Csv(m) => Error::Csv(r(m)),
            Error::System(m) => Error::System(r(m)),
            Error::Ssp(m) => Error::Ssp(r(m)),
            Error::Experiment(m) => Error::Experiment(r(m)),
            e => e,
        }
    }
}

/// `x` for a message: as Rust prints it where that is short, else in exponent form (`1e300`,
/// not 301 digits), rounded to 5 digits where even that is long.
pub fn short(x: f64) -> String {
    let plain = format!("{x}");
    let exp = format!("{x:e}");
    if plain.len() <= 13 {
        plain
    } else if exp.len() <= 13 {
        exp
    } else {
        format!("{x:.4e}")
    }
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Io(m) => write!(f, "I/O error: {m}"),
            Error::Archive(m) => write!(f, "bad archive: {m}"),
            Error::Description(m) => write!(f, "bad modelDescription.xml: {m}"),
            Error::Library(m) => write!(f, "cannot load the FMU binary: {m}"),
            Error::MissingFunctions(names) => {
                write!(f, "the FMU binary does not export: {}", names.join(", "))
            }
            Error::Instantiate { model, messages } => write!(
                f,
                "fmi2Instantiate of {model} failed: {}",
                if messages.is_empty() {
                    "no message".to_owned()
                } else {
                    messages.join("; ")
                }
            ),
            Error::Call {
                instance,
                function,
                status,
                messages,
            } => write!(
                f,
                "{function} on {instance} returned {}: {}",
                fmu::status_name(*status),
                if messages.is_empty() {
                    "no message".to_owned()
                } else {
                    messages.join("; ")
                }
            ),
            Error::UnknownVariable { model, name } => {
                write!(f, "{model} has no variable named {name}")
            }
            Error::Type {
                name,
                expected,
                got,
            } => {
                write!(f, "{name}: expected {expected}, got {got}")
            }
            Error::Csv(m) => write!(f, "CSV: {m}"),
            Error::System(m) => write!(f, "system: {m}"),
            Error::Ssp(m) => write!(f, "bad SSP file: {m}"),
            Error::Experiment(m) => write!(f, "bad experiment: {m}"),
        }
    }
}

impl std::error::Error for Error {}
