//! `calibration/<kind>.json`: written by `seatsim calibrate`, read by seatsim and by packaging
//! (which writes its values into the kind's parameter sets). Here, not in seatsim, so that
//! both use one type and packaging does not build seatsim's plotting and CLI crates.

use std::path::Path;

use serde::{Deserialize, Serialize};

#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CalibratedParameter {
    pub name: String,
    pub value: f64,
    pub unit: String,
    pub lower: f64,
    pub upper: f64,
    pub default: f64,
    pub meaning: String,
    /// `component.variable` and factor of every FMU variable it sets.
    pub sets: Vec<(String, f64)>,
    /// Searched (true) or held at its value by `--fix`.
    #[serde(default = "searched", skip_serializing_if = "is_searched")]
    pub free: bool,
}

fn searched() -> bool {
    true
}

fn is_searched(free: &bool) -> bool {
    *free
}

/// One cost evaluation: the free parameters' values, in the file's order, the cost, how many
/// rows miss a target and whether the Fig. 8 statements of the search's terms hold.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
pub struct Evaluation {
    pub cost: f64,
    pub values: Vec<f64>,
    pub rows_outside: usize,
    pub fig8_holds: bool,
}

/// `calibration/<kind>.json`.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct CalibrationFile {
    pub format: u32,
    pub kind: String,
    pub objective: String,
    pub simulated_seconds: f64,
    pub seed: i32,
    pub evaluations: usize,
    pub cost: f64,
    /// The kept point's rows outside the targets and its Fig. 8 verdict (files made by the
    /// tool; see [`Evaluation`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rows_outside: Option<usize>,
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fig8_holds: Option<bool>,
    pub parameters: Vec<CalibratedParameter>,
    /// The `seatsim calibrate` command that made this file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub command: Option<String>,
    /// Its first evaluations (the initial simplex), to check a rerun against.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub first_evaluations: Vec<Evaluation>,
}

/// Why a calibration file could not be read.
#[derive(Debug)]
pub enum ReadError {
    Io(std::io::Error),
    Json(serde_json::Error),
}

impl std::fmt::Display for ReadError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            ReadError::Io(e) => e.fmt(f),
            ReadError::Json(e) => e.fmt(f),
        }
    }
}

impl CalibrationFile {
    /// The file at `path`, or `None` if there is none (a kind not calibrated yet).
    pub fn read(path: &Path) -> Result<Option<CalibrationFile>, ReadError> {
        let text = match std::fs::read_to_string(path) {
            Ok(text) => text,
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
            Err(e) => return Err(ReadError::Io(e)),
        };
        serde_json::from_str(&text)
            .map(Some)
            .map_err(ReadError::Json)
    }
}
