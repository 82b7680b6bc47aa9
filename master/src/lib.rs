//! `fmi-master`: a minimal FMI 2.0 Co-Simulation master. It knows nothing of the project's
//! models: it unpacks any `.fmu`, resolves every FMI function, instantiates with a logger that
//! forwards to the `log` crate, sets variables by name, steps and records.

pub mod description;
pub mod fmu;
pub mod fuzz;
pub mod sim;
pub mod ssp;
pub mod system;
pub mod validate;

pub use description::{ModelDescription, ScalarVariable, VarType};
pub use fmu::{Fmu, FmuState, Instance, LogMessage, Value};
pub use sim::{Ended, Experiment, InputTable, Recording};
pub use ssp::{SspArchive, SspExperiment, SspSystem};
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
}

impl Error {
    fn io(path: &Path, e: std::io::Error) -> Error {
        Error::Io(format!("{}: {e}", path.display()))
    }
}

impl std::fmt::Display for Error {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Error::Io(m) => write!(f, "I/O error: {m}"),
            Error::Archive(m) => write!(f, "bad FMU archive: {m}"),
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
        }
    }
}

impl std::error::Error for Error {}
