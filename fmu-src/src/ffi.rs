//! The FMI 2.0 C types, from the `fmi2` crate shared with the importer.
pub use fmi2::*;
