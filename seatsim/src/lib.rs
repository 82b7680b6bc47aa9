//! `seatsim` as a library: the experiments, calibration, report and every command of the
//! `seatsim` tool, so that other front ends (the Python package) call the same code.

pub mod bound;
pub mod cabin;
pub mod calibrate;
pub mod cli;
pub mod commands;
mod error;
pub mod experiments;
pub mod fig8;
mod kind;
pub mod plot;
pub mod report;
pub mod simulate;

pub use error::{Error, Result};
pub use kind::Kind;
