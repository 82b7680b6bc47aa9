//! The body of each command, one module each: what `seatsim <command>` runs once clap has
//! parsed its arguments.

mod bound;
mod cabin;
mod calibrate;
mod classes;
mod excitation;
mod iso7096;
mod report;
mod run;
mod sensitivity;
mod table1;
mod transmissibility;

pub use bound::*;
pub use cabin::*;
pub use calibrate::*;
pub use classes::*;
pub use excitation::*;
pub use iso7096::*;
pub use report::*;
pub use run::*;
pub use sensitivity::*;
pub use table1::*;
pub use transmissibility::*;

/// What the command modules share.
mod prelude {
    pub use std::io::Write;
    pub use std::path::PathBuf;

    pub use floor_excitation::{Generator, CLASSES};
    pub use fmi_master::Value;

    pub use crate::cli::{
        check_single_run, kinds, progress_bar, CaseArgs, Sim, MAX_EXCITATION_ROWS,
    };
    pub use crate::experiments::{self, Case, Settings};
    pub use crate::{cabin, calibrate, fig8, plot, report, Error, Kind, Result};
}
