//! `seat_vibration_fmu._native`: the experiment runner of the seatsim library for Python. Every
//! figure is the library's (`seatsim::experiments`); this file only converts arguments and
//! results, and releases the GIL while a run computes. The Python layer
//! (`seat_vibration_fmu/__init__.py`) gives it its user-facing shape.

use std::collections::BTreeMap;
use std::path::PathBuf;
use std::sync::Mutex;

use fmi_master::{Coupling, Value};
use pyo3::exceptions::{PyRuntimeError, PyValueError};
use pyo3::prelude::*;
use pyo3::types::PyBytes;
use seatsim::experiments::{self, Archives, Case, Criteria, Exposure, Settings};
use seatsim::Kind;

/// The criteria and ISO 2631-1 figures of one run, by name (SI units: s_tz in m).
fn figures(c: &Criteria, e: &Exposure) -> BTreeMap<&'static str, f64> {
    BTreeMap::from([
        ("tfe_z", c.tfe),
        ("s_tz", 1e-3 * c.s_tz_mm),
        ("seat", c.seat),
        ("seat_wb", e.wb_seat / e.wb_floor),
        ("vdv_seat", c.vdv_seat),
        ("vdv_floor", c.vdv_floor),
        ("a_rms_seat", c.a_rms_seat),
        ("a_rms_floor", c.a_rms_floor),
        ("a_wk_seat", e.wk_seat),
        ("a_wk_floor", e.wk_floor),
        ("a_wb_seat", e.wb_seat),
        ("a_wb_floor", e.wb_floor),
        ("mtvv", e.mtvv),
        ("crest_factor", e.crest),
        ("a8", e.a8(8.0 * 3600.0)),
        ("vdv8", e.vdv(8.0 * 3600.0)),
        ("observed", e.observed),
    ])
}

/// The systems read so far, unpacked once for every run of the process (a sweep's runs would
/// each unpack their archive otherwise); `release_archives` (atexit) removes the unpacked files.
static ARCHIVES: Mutex<Option<Archives>> = Mutex::new(None);

fn settings(fmu_dir: PathBuf) -> Settings {
    let mut s = Settings::new(fmu_dir);
    let mut cache = ARCHIVES.lock().unwrap_or_else(|e| e.into_inner());
    s.archives = cache.get_or_insert_with(Archives::default).clone();
    s
}

/// Drops the unpacked systems (their temporary files); later runs unpack them again.
#[pyfunction]
fn release_archives() {
    ARCHIVES.lock().unwrap_or_else(|e| e.into_inner()).take();
}

fn value_error(e: impl std::fmt::Display) -> PyErr {
    PyValueError::new_err(e.to_string())
}

/// The bytes of f64s, native order (numpy's `frombuffer` reads them without a copy per value).
fn bytes<'py>(py: Python<'py>, x: &[f64]) -> Bound<'py, PyBytes> {
    let raw: Vec<u8> = x.iter().flat_map(|v| v.to_ne_bytes()).collect();
    PyBytes::new(py, &raw)
}

fn floats(raw: &[u8], what: &str) -> PyResult<Vec<f64>> {
    if raw.len() % 8 != 0 {
        return Err(PyValueError::new_err(format!(
            "{what}: {} bytes is not a whole number of float64 values",
            raw.len()
        )));
    }
    Ok(raw
        .chunks_exact(8)
        .map(|c| f64::from_ne_bytes(c.try_into().expect("8 bytes")))
        .collect())
}

type RunResult<'py> = (
    BTreeMap<&'static str, f64>,
    Vec<String>,
    Bound<'py, PyBytes>,
    Vec<Bound<'py, PyBytes>>,
);

/// One case through the packaged system of `kind` in `fmu_dir`: its figures, and the recorded
/// signals (names, time and one column each, as float64 bytes).
#[pyfunction]
#[allow(clippy::too_many_arguments)]
#[pyo3(signature = (fmu_dir, kind, spectral_class, body_mass, duration, settle, step, seed, coupling, overrides, record))]
fn run<'py>(
    py: Python<'py>,
    fmu_dir: PathBuf,
    kind: &str,
    spectral_class: i32,
    body_mass: f64,
    duration: f64,
    settle: f64,
    step: f64,
    seed: i32,
    coupling: &str,
    overrides: Vec<(String, String)>,
    record: Vec<String>,
) -> PyResult<RunResult<'py>> {
    let kind: Kind = kind.parse().map_err(value_error)?;
    let coupling: Coupling = coupling.parse().map_err(value_error)?;
    let mut s = settings(fmu_dir);
    s.duration = duration;
    s.settle = settle;
    s.step = step;
    s.seed = seed;
    s.coupling = coupling;
    for (path, text) in overrides {
        let Some((c, v)) = path.split_once('.') else {
            return Err(PyValueError::new_err(format!(
                "overrides: {path:?} is not component.variable"
            )));
        };
        // Parsed as the variable's declared type when the system is built.
        s.overrides
            .push((c.to_owned(), v.to_owned(), Value::String(text)));
    }
    let case = Case {
        kind,
        class: spectral_class,
        body_mass,
    };
    let extra: Vec<&str> = record.iter().map(String::as_str).collect();
    // The run computes without the GIL: other Python threads run meanwhile.
    let (c, e, rec) = py
        .detach(|| experiments::run_case_figures(&case, &s, &extra))
        .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    let columns = rec.columns.iter().map(|c| bytes(py, c)).collect();
    Ok((
        figures(&c, &e),
        rec.names.clone(),
        bytes(py, &rec.time),
        columns,
    ))
}

/// The figures of measured or simulated records: floor and seat accelerations and the
/// deflection, float64 bytes sampled every `step` over the observation period.
#[pyfunction]
fn criteria(
    py: Python<'_>,
    a_floor: &[u8],
    a_seat: &[u8],
    r: &[u8],
    step: f64,
) -> PyResult<BTreeMap<&'static str, f64>> {
    let (a_s, a_1, r) = (
        floats(a_floor, "a_floor")?,
        floats(a_seat, "a_seat")?,
        floats(r, "r")?,
    );
    let (c, e) = py.detach(|| experiments::figures_of(&a_s, &a_1, &r, step));
    Ok(figures(&c, &e))
}

/// Fig. 8's transmissibility |H1| of a seat acceleration over a floor acceleration (float64
/// bytes, every `step`, over the observation period): frequencies [Hz], |H1|, coherence and
/// random error, as float64 bytes.
#[pyfunction]
fn transmissibility<'py>(
    py: Python<'py>,
    a_floor: &[u8],
    a_seat: &[u8],
    step: f64,
) -> PyResult<[Bound<'py, PyBytes>; 4]> {
    let (x, y) = (floats(a_floor, "a_floor")?, floats(a_seat, "a_seat")?);
    let c = py.detach(|| seatsim::fig8::curve_of(Kind::Passive, 0.0, &x, &y, 1.0 / step));
    Ok([
        bytes(py, &c.f),
        bytes(py, &c.h),
        bytes(py, &c.coherence),
        bytes(py, &c.error),
    ])
}

/// One row of Table 1: kind, input class, body mass, TFE_z, s_tz [m], and the paper's
/// simulated TFE_z and s_tz [m].
type Table1Row = (String, String, f64, f64, f64, f64, f64);

/// The paper's Table 1, simulated on `threads` threads, in the paper's order.
#[pyfunction]
#[pyo3(signature = (fmu_dir, duration, threads))]
fn table1(
    py: Python<'_>,
    fmu_dir: PathBuf,
    duration: f64,
    threads: usize,
) -> PyResult<Vec<Table1Row>> {
    let mut s = settings(fmu_dir);
    s.duration = duration;
    let cases = experiments::table1_cases();
    let results = py
        .detach(|| experiments::run_parallel(&cases, &s, threads, &|_| {}))
        .map_err(|e| PyRuntimeError::new_err(e.to_string()))?;
    Ok(experiments::rows(&cases, &results)
        .into_iter()
        .map(|r| {
            (
                r.suspension,
                r.input,
                r.body_mass_kg,
                r.tfe,
                1e-3 * r.s_tz_mm,
                r.paper_sim_tfe,
                1e-3 * r.paper_sim_s_tz_mm,
            )
        })
        .collect())
}

#[pymodule]
fn _native(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add_function(wrap_pyfunction!(run, m)?)?;
    m.add_function(wrap_pyfunction!(criteria, m)?)?;
    m.add_function(wrap_pyfunction!(table1, m)?)?;
    m.add_function(wrap_pyfunction!(transmissibility, m)?)?;
    m.add_function(wrap_pyfunction!(release_archives, m)?)?;
    m.add("KINDS", Kind::NAMES.to_vec())?;
    m.add(
        "FMUS",
        xtask::FMUS
            .iter()
            .map(|f| f.model_identifier)
            .collect::<Vec<_>>(),
    )?;
    m.add("SYSTEMS", xtask::SYSTEMS.to_vec())?;
    m.add(
        "COUPLINGS",
        Coupling::ALL.iter().map(|c| c.name()).collect::<Vec<_>>(),
    )?;
    Ok(())
}
