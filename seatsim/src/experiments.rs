//! Seat experiments through the packaged FMUs and the SSP systems: one case, or Table 1.

use std::path::{Path, PathBuf};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::{Arc, Mutex};

use fmi_master::{Coupling, Recording, SspArchive, Value};
use serde::Serialize;

use crate::{Error, Kind, Result};

/// How a case is run.
#[derive(Debug, Clone)]
pub struct Settings {
    /// Where `<kind>.ssp` and the FMUs are (`target/fmu`).
    pub fmu_dir: PathBuf,
    /// Simulated time [s].
    pub duration: f64,
    /// Start of the observation period [s]: the first seconds settle the start from rest.
    pub settle: f64,
    /// Communication step [s].
    pub step: f64,
    pub seed: i32,
    /// Extra parameter values, `(component, variable, value)`, after the SSP bindings.
    pub overrides: Vec<(String, String, Value)>,
    /// Extra parameter values for one seat kind only, `(kind, component, variable, value)`,
    /// after `overrides`: what-if studies that compare the kinds (Fig. 8).
    pub kind_overrides: Vec<(Kind, String, String, Value)>,
    /// An SSP file to run instead of `<fmu_dir>/<kind>.ssp` (components `floor` and `seat`).
    pub system: Option<PathBuf>,
    /// How the master couples the FMUs.
    pub coupling: Coupling,
    /// The SSP archives read so far, unpacked once for all the runs of these settings.
    pub archives: Archives,
}

/// SSP archives by path, shared by the runs (and threads) of one study.
#[derive(Clone, Default)]
pub struct Archives(Arc<Mutex<ArchiveList>>);

type ArchiveList = Vec<(PathBuf, Arc<SspArchive>)>;

impl std::fmt::Debug for Archives {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str("Archives")
    }
}

impl Archives {
    fn get(&self, path: &Path) -> std::result::Result<Arc<SspArchive>, fmi_master::Error> {
        let mut cache = self.0.lock().expect("no thread panics holding the lock");
        if let Some((_, a)) = cache.iter().find(|(p, _)| p == path) {
            return Ok(a.clone());
        }
        let a = Arc::new(SspArchive::open(path)?);
        cache.push((path.to_owned(), a.clone()));
        Ok(a)
    }
}

impl Settings {
    /// A fresh system from the SSP archive at `path` (read once per study), coupled as set.
    pub fn instantiate(&self, path: &Path) -> Result<fmi_master::SspSystem> {
        let mut ssp = self
            .archives
            .get(path)
            .and_then(|a| a.instantiate())
            .map_err(Error::Instantiate)?;
        ssp.system.coupling = self.coupling;
        Ok(ssp)
    }

    /// The overrides a run of `kind` takes, in order: those for every kind, then its own.
    pub fn overrides_for(&self, kind: Kind) -> impl Iterator<Item = (&str, &str, &Value)> {
        let all = self
            .overrides
            .iter()
            .map(|(c, v, x)| (c.as_str(), v.as_str(), x));
        let own = self
            .kind_overrides
            .iter()
            .filter(move |(k, ..)| *k == kind)
            .map(|(_, c, v, x)| (c.as_str(), v.as_str(), x));
        all.chain(own)
    }

    pub fn new(fmu_dir: impl Into<PathBuf>) -> Settings {
        Settings {
            fmu_dir: fmu_dir.into(),
            duration: 362.0,
            settle: 2.0,
            step: 1e-3,
            seed: 1,
            overrides: Vec::new(),
            kind_overrides: Vec::new(),
            system: None,
            coupling: Coupling::Propagating,
            archives: Archives::default(),
        }
    }
}

#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Case {
    pub kind: Kind,
    /// ISO 7096 class, 1..9 for EM1..EM9.
    pub class: i32,
    pub body_mass: f64,
}

/// The criteria of one run, over the observation period.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Criteria {
    pub tfe: f64,
    pub s_tz_mm: f64,
    pub seat: f64,
    pub vdv_seat: f64,
    pub vdv_floor: f64,
    pub a_rms_floor: f64,
    pub a_rms_seat: f64,
}

/// Sets an override on `sys`: a value given as text (`--set`) is parsed as the variable's
/// declared type, so that `1` sets a Boolean, `0.5` a Real and `2` a String where they are.
pub fn apply_override(
    sys: &mut fmi_master::System,
    component: &str,
    name: &str,
    value: &Value,
) -> Result<()> {
    let path = format!("{component}.{name}");
    let value = match value {
        Value::String(text) => {
            let ty = sys.variable_type(&path)?;
            Value::parse(ty, text).map_err(|e| Error::set(format!("{path}={text}"), e))?
        }
        v => v.clone(),
    };
    Ok(sys.parameter(component, name, value)?)
}

pub fn ssp_path(fmu_dir: &Path, kind: Kind) -> PathBuf {
    fmu_dir.join(format!("{kind}.ssp"))
}

/// Runs one case and returns its criteria and the recording (floor.a_s, seat.a_1, seat.r).
pub fn run_case(case: &Case, s: &Settings) -> Result<(Criteria, Recording)> {
    run_case_recording(case, s, &[])
}

/// The signals every run records, which the criteria need.
pub const CRITERIA_SIGNALS: [&str; 3] = ["floor.a_s", "seat.a_1", "seat.r"];

/// [`run_case`], recording `extra` (`component.variable`) too, after the three it needs.
pub fn run_case_recording(
    case: &Case,
    s: &Settings,
    extra: &[&str],
) -> Result<(Criteria, Recording)> {
    let rec = record_case(case, s, extra)?;
    Ok((criteria(&rec, s.settle, s.step), rec))
}

/// [`run_case_recording`] with the ISO 2631-1 figures too (one weighting of each record).
pub fn run_case_figures(
    case: &Case,
    s: &Settings,
    extra: &[&str],
) -> Result<(Criteria, Exposure, Recording)> {
    let rec = record_case(case, s, extra)?;
    let (c, e) = figures(&rec, s.settle, s.step);
    Ok((c, e, rec))
}

/// The recording of one case: [`CRITERIA_SIGNALS`], then `extra`.
fn record_case(case: &Case, s: &Settings, extra: &[&str]) -> Result<Recording> {
    let path = s
        .system
        .clone()
        .unwrap_or_else(|| ssp_path(&s.fmu_dir, case.kind));
    let mut ssp = s.instantiate(&path)?;
    let sys = &mut ssp.system;
    sys.parameter("floor", "spectralClass", Value::Integer(case.class))?;
    sys.parameter("floor", "seed", Value::Integer(s.seed))?;
    sys.parameter("seat", "bodyMass", Value::Real(case.body_mass))?;
    for (c, v, x) in s.overrides_for(case.kind) {
        apply_override(sys, c, v, x)?;
    }
    let mut record: Vec<&str> = CRITERIA_SIGNALS.to_vec();
    record.extend(extra.iter().filter(|e| !CRITERIA_SIGNALS.contains(e)));
    sys.run(0.0, s.duration, s.step, &record)
        .map_err(|error| Error::Run {
            what: format!(
                "{} seat, EM{}, {} kg",
                case.kind, case.class, case.body_mass
            ),
            error,
        })
}

/// The first row at or after `settle` (within rounding of the communication points).
pub fn settled_from(rec: &Recording, settle: f64) -> usize {
    rec.time
        .iter()
        .position(|&t| t >= settle - 1e-9)
        .unwrap_or(0)
}

pub fn criteria(rec: &Recording, settle: f64, step: f64) -> Criteria {
    let i0 = settled_from(rec, settle);
    let col = |n: &str| &rec.column(n).expect("recorded")[i0..];
    criteria_of(col("floor.a_s"), col("seat.a_1"), col("seat.r"), step)
}

/// The criteria of the floor and seat accelerations and the deflection sampled every `step`
/// over the observation period (a run's, or measured data).
pub fn criteria_of(a_s: &[f64], a_1: &[f64], r: &[f64], step: f64) -> Criteria {
    // Both records weighted in one FFT pair, used for SEAT and both VDVs.
    let (w_1, w_s) = seat_criteria::weighted_pair(a_1, a_s, 1.0 / step);
    criteria_weighted(a_s, a_1, r, step, &w_s, &w_1)
}

/// The criteria, given the W_k-weighted floor and seat accelerations.
fn criteria_weighted(
    a_s: &[f64],
    a_1: &[f64],
    r: &[f64],
    step: f64,
    w_s: &[f64],
    w_1: &[f64],
) -> Criteria {
    let fs = 1.0 / step;
    Criteria {
        tfe: seat_criteria::tfe(a_1, a_s),
        s_tz_mm: 1e3 * seat_criteria::s_tz(r),
        seat: seat_criteria::rms(w_1) / seat_criteria::rms(w_s),
        vdv_seat: seat_criteria::dose(w_1, fs),
        vdv_floor: seat_criteria::dose(w_s, fs),
        a_rms_floor: seat_criteria::rms(a_s),
        a_rms_seat: seat_criteria::rms(a_1),
    }
}

/// ISO 2631-1 figures of one run over the observation period (docs/model.md section 5.1), for
/// `seatsim iso7096`. Apart from `Criteria`: those are results/table1.json's fields.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Exposure {
    /// Observed time [s].
    pub observed: f64,
    /// W_k- and W_b-weighted rms of the seat and the floor [m/s2].
    pub wk_seat: f64,
    pub wk_floor: f64,
    pub wb_seat: f64,
    pub wb_floor: f64,
    /// MTVV of the W_k-weighted seat acceleration [m/s2].
    pub mtvv: f64,
    /// Its crest factor.
    pub crest: f64,
    /// VDV of the W_k-weighted seat acceleration over `observed` [m/s^1.75].
    pub vdv_seat: f64,
}

impl Exposure {
    /// A(8) of the seat for `exposure` seconds a day at this run's a_w [m/s2].
    pub fn a8(&self, exposure: f64) -> f64 {
        seat_criteria::iso2631::a8(self.wk_seat, exposure)
    }

    /// The seat's VDV over `exposure` seconds [m/s^1.75].
    pub fn vdv(&self, exposure: f64) -> f64 {
        seat_criteria::iso2631::vdv_exposure(self.vdv_seat, self.observed, exposure)
    }
}

/// The criteria and the ISO 2631-1 figures of one run over the observation period.
pub fn figures(rec: &Recording, settle: f64, step: f64) -> (Criteria, Exposure) {
    let i0 = settled_from(rec, settle);
    let col = |n: &str| &rec.column(n).expect("recorded")[i0..];
    figures_of(col("floor.a_s"), col("seat.a_1"), col("seat.r"), step)
}

/// [`criteria_of`] and the ISO 2631-1 figures of the same records, each weighting computed
/// once (one forward FFT of both records, one inverse per weighting): the criteria are
/// bit-identical to `criteria_of`'s.
pub fn figures_of(a_s: &[f64], a_1: &[f64], r: &[f64], step: f64) -> (Criteria, Exposure) {
    use seat_criteria::{iso2631, rms, weighted_pairs, Weighting};
    let fs = 1.0 / step;
    let [(k_1, k_s), (b_1, b_s)] = weighted_pairs([Weighting::Wk, Weighting::Wb], a_1, a_s, fs);
    let c = criteria_weighted(a_s, a_1, r, step, &k_s, &k_1);
    let e = Exposure {
        observed: a_1.len() as f64 * step,
        wk_seat: rms(&k_1),
        wk_floor: rms(&k_s),
        wb_seat: rms(&b_1),
        wb_floor: rms(&b_s),
        mtvv: iso2631::mtvv(&k_1, fs),
        crest: iso2631::crest_factor(&k_1),
        vdv_seat: c.vdv_seat,
    };
    (c, e)
}

/// Welch PSD (Hann, half overlap, one-sided) of every column of `rec` after `settle`, segments
/// of `segment` seconds (at most the observed record): the frequencies and one PSD per column,
/// in the column's unit squared per Hz.
pub fn psd(
    rec: &Recording,
    settle: f64,
    step: f64,
    segment: f64,
) -> Result<(Vec<f64>, Vec<Vec<f64>>)> {
    let i0 = settled_from(rec, settle);
    let len = rec.time.len() - i0;
    let n = ((segment / step).round() as usize).min(len);
    if n < 2 {
        return Err(Error::argument(
            format!("--psd-segment {segment}"),
            format!("need at least two samples of the {len} observed"),
        ));
    }
    let mut f = Vec::new();
    let mut p = Vec::with_capacity(rec.columns.len());
    for c in &rec.columns {
        let w = seat_criteria::welch::welch(&c[i0..], 1.0 / step, n);
        f = w.f;
        p.push(w.p);
    }
    Ok((f, p))
}

/// Writes `psd` of `rec` as CSV: `frequency,<column>...`.
pub fn write_psd(
    path: &Path,
    rec: &Recording,
    settle: f64,
    step: f64,
    segment: f64,
) -> Result<usize> {
    let (f, p) = psd(rec, settle, step, segment)?;
    let fail = |e| Error::csv(path, e);
    let mut w = csv::Writer::from_path(path).map_err(fail)?;
    let mut header = vec!["frequency".to_owned()];
    header.extend(rec.names.iter().cloned());
    w.write_record(&header).map_err(fail)?;
    let mut row = Vec::with_capacity(header.len());
    for (i, fi) in f.iter().enumerate() {
        row.clear();
        row.push(fi.to_string());
        row.extend(p.iter().map(|c| c[i].to_string()));
        w.write_record(&row).map_err(fail)?;
    }
    w.flush().map_err(|e| Error::io(path, e))?;
    Ok(f.len())
}

/// One row of the paper's Table 1: simulated TFE_z, s_tz [mm], measured TFE_z, s_tz [mm].
pub type PaperRow = (f64, f64, f64, f64);

/// Table 1 of the paper, per (kind, class, mass).
pub fn paper(kind: Kind, class: i32, mass: f64) -> Option<PaperRow> {
    const T: [(Kind, i32, [PaperRow; 2]); 9] = [
        (
            Kind::Passive,
            3,
            [(0.891, 83.0, 0.953, 79.0), (0.783, 102.0, 0.852, 96.0)],
        ),
        (
            Kind::Passive,
            5,
            [(0.547, 48.0, 0.585, 47.0), (0.472, 54.0, 0.496, 60.0)],
        ),
        (
            Kind::Passive,
            6,
            [(0.576, 8.0, 0.579, 9.0), (0.432, 10.0, 0.447, 11.0)],
        ),
        (
            Kind::SemiActive,
            3,
            [(0.787, 80.0, 0.795, 79.0), (0.659, 81.0, 0.693, 77.0)],
        ),
        (
            Kind::SemiActive,
            5,
            [(0.498, 46.0, 0.492, 49.0), (0.406, 44.0, 0.401, 48.0)],
        ),
        (
            Kind::SemiActive,
            6,
            [(0.505, 14.0, 0.555, 16.0), (0.399, 12.0, 0.406, 14.0)],
        ),
        (
            Kind::Active,
            3,
            [(0.444, 77.0, 0.481, 81.0), (0.465, 80.0, 0.515, 85.0)],
        ),
        (
            Kind::Active,
            5,
            [(0.332, 40.0, 0.329, 42.0), (0.381, 47.0, 0.349, 43.0)],
        ),
        (
            Kind::Active,
            6,
            [(0.384, 12.0, 0.356, 14.0), (0.322, 15.0, 0.366, 16.0)],
        ),
    ];
    let m = if mass == 55.0 {
        0
    } else if mass == 98.0 {
        1
    } else {
        return None;
    };
    T.iter()
        .find(|(k, c, _)| *k == kind && *c == class)
        .map(|(_, _, v)| v[m])
}

/// One row of `results/table1.json`.
#[derive(Debug, Clone, Serialize)]
pub struct Row {
    pub suspension: String,
    pub input: String,
    pub body_mass_kg: f64,
    pub tfe: f64,
    pub s_tz_mm: f64,
    pub paper_sim_tfe: f64,
    pub paper_sim_s_tz_mm: f64,
    pub paper_meas_tfe: f64,
    pub paper_meas_s_tz_mm: f64,
    pub seat: f64,
    pub vdv_seat: f64,
}

/// The six Table 1 cases of `kind`: EM3, EM5, EM6 x 55, 98 kg.
pub fn kind_cases(kind: Kind) -> Vec<Case> {
    [3, 5, 6]
        .iter()
        .flat_map(|&class| {
            [55.0, 98.0].map(|body_mass| Case {
                kind,
                class,
                body_mass,
            })
        })
        .collect()
}

/// The 18 cases of Table 1, in the paper's order.
pub fn table1_cases() -> Vec<Case> {
    Kind::ALL.into_iter().flat_map(kind_cases).collect()
}

/// Runs `cases` on `threads` threads; `progress` is called after each case.
pub fn run_parallel(
    cases: &[Case],
    s: &Settings,
    threads: usize,
    progress: &(dyn Fn(&Case) + Sync),
) -> Result<Vec<Criteria>> {
    parallel_map(
        cases,
        threads,
        &|case: &Case| run_case(case, s).map(|(c, _)| c),
        progress,
    )
}

/// `f` of every case, in order, computed on `threads` threads; `progress` after each case.
pub fn parallel_map<C: Sync, T: Send>(
    cases: &[C],
    threads: usize,
    f: &(dyn Fn(&C) -> Result<T> + Sync),
    progress: &(dyn Fn(&C) + Sync),
) -> Result<Vec<T>> {
    let next = AtomicUsize::new(0);
    let results: Mutex<Vec<Option<Result<T>>>> =
        Mutex::new((0..cases.len()).map(|_| None).collect());
    std::thread::scope(|scope| {
        for _ in 0..threads.max(1).min(cases.len().max(1)) {
            scope.spawn(|| loop {
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(case) = cases.get(i) else { break };
                let r = f(case);
                results.lock().expect("no thread panics holding the lock")[i] = Some(r);
                progress(case);
            });
        }
    });
    results
        .into_inner()
        .expect("threads joined")
        .into_iter()
        .map(|r| r.unwrap_or(Err(Error::NotRun)))
        .collect()
}

pub fn rows(cases: &[Case], results: &[Criteria]) -> Vec<Row> {
    cases
        .iter()
        .zip(results)
        .map(|(c, r)| {
            let (ps, pss, pm, pms) = paper(c.kind, c.class, c.body_mass).unwrap_or((
                f64::NAN,
                f64::NAN,
                f64::NAN,
                f64::NAN,
            ));
            Row {
                suspension: c.kind.to_string(),
                input: format!("EM{}", c.class),
                body_mass_kg: c.body_mass,
                tfe: r.tfe,
                s_tz_mm: r.s_tz_mm,
                paper_sim_tfe: ps,
                paper_sim_s_tz_mm: pss,
                paper_meas_tfe: pm,
                paper_meas_s_tz_mm: pms,
                seat: r.seat,
                vdv_seat: r.vdv_seat,
            }
        })
        .collect()
}

fn pct(x: f64, reference: f64) -> String {
    format!("{:+.1} %", 100.0 * (x / reference - 1.0))
}

/// The table as Markdown, with the deviation from the paper's simulation.
pub fn markdown(rows: &[Row]) -> String {
    let mut s = String::from(
        "| suspension | input | mass [kg] | TFE_z | paper sim | dev | paper meas | s_tz [mm] | paper sim | dev | paper meas | SEAT | VDV seat |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|---|\n",
    );
    for r in rows {
        s.push_str(&format!(
            "| {} | {} | {} | {:.3} | {:.3} | {} | {:.3} | {:.1} | {:.0} | {} | {:.0} | {:.3} | {:.2} |\n",
            r.suspension,
            r.input,
            r.body_mass_kg,
            r.tfe,
            r.paper_sim_tfe,
            pct(r.tfe, r.paper_sim_tfe),
            r.paper_meas_tfe,
            r.s_tz_mm,
            r.paper_sim_s_tz_mm,
            pct(r.s_tz_mm, r.paper_sim_s_tz_mm),
            r.paper_meas_s_tz_mm,
            r.seat,
            r.vdv_seat
        ));
    }
    s
}

/// Writes `table1.csv`, `table1.json` and `table1.md` into `dir`.
pub fn write_table1(dir: &Path, rows: &[Row]) -> Result<()> {
    std::fs::create_dir_all(dir).map_err(|e| Error::io(dir, e))?;
    let csv_path = dir.join("table1.csv");
    let mut w = csv::Writer::from_path(&csv_path).map_err(|e| Error::csv(&csv_path, e))?;
    for r in rows {
        w.serialize(r).map_err(|e| Error::csv(&csv_path, e))?;
    }
    w.flush().map_err(|e| Error::io(&csv_path, e))?;
    let json_path = dir.join("table1.json");
    let json = serde_json::to_string_pretty(rows).map_err(|e| Error::json(&json_path, e))?;
    std::fs::write(&json_path, json + "\n").map_err(|e| Error::io(&json_path, e))?;
    let md_path = dir.join("table1.md");
    std::fs::write(&md_path, markdown(rows)).map_err(|e| Error::io(&md_path, e))
}

/// The TFE_z target: within this fraction of the reference value.
pub const TFE_TOLERANCE: f64 = 0.10;

/// The s_tz target around a reference [mm]: 15 % or 5 mm, whichever is larger.
pub fn s_tz_tolerance_mm(reference_mm: f64) -> f64 {
    (0.15 * reference_mm).max(5.0)
}

/// Whether TFE_z and s_tz [mm] meet the targets against reference values.
pub fn within(tfe: f64, s_tz_mm: f64, reference_tfe: f64, reference_s_tz_mm: f64) -> (bool, bool) {
    (
        (tfe / reference_tfe - 1.0).abs() <= TFE_TOLERANCE,
        (s_tz_mm - reference_s_tz_mm).abs() <= s_tz_tolerance_mm(reference_s_tz_mm),
    )
}

/// Whether a row meets the targets against the paper's simulation.
pub fn within_targets(r: &Row) -> (bool, bool) {
    within(r.tfe, r.s_tz_mm, r.paper_sim_tfe, r.paper_sim_s_tz_mm)
}

/// For each input and mass: is active < semi-active < passive?
pub fn ordering(rows: &[Row]) -> Vec<(String, f64, bool)> {
    let mut out = Vec::new();
    for input in ["EM3", "EM5", "EM6"] {
        for mass in [55.0, 98.0] {
            let tfe = |k: &str| {
                rows.iter()
                    .find(|r| r.suspension == k && r.input == input && r.body_mass_kg == mass)
                    .map(|r| r.tfe)
            };
            if let (Some(p), Some(s), Some(a)) = (tfe("passive"), tfe("semi-active"), tfe("active"))
            {
                out.push((input.to_owned(), mass, a < s && s < p));
            }
        }
    }
    out
}

/// A short summary of the agreement with the targets.
pub fn agreement(rows: &[Row]) -> String {
    let t = rows.iter().filter(|r| within_targets(r).0).count();
    let s = rows.iter().filter(|r| within_targets(r).1).count();
    let o = ordering(rows);
    let ok = o.iter().filter(|x| x.2).count();
    let mut text = format!(
        "TFE_z within 10 % of the paper's simulation: {t} of {n}; s_tz within 15 % or 5 mm: {s} of {n}; \
         active < semi-active < passive: {ok} of {m} input/mass pairs",
        n = rows.len(),
        m = o.len()
    );
    for (input, mass, good) in &o {
        if !good {
            text.push_str(&format!("\n  the ordering fails for {input}, {mass} kg"));
        }
    }
    text
}

#[cfg(test)]
mod tests {
    use super::*;
    use seat_criteria::{rms, weighted_pair_with, Weighting};

    #[test]
    fn figures_of_weights_once_and_equals_each_figure_computed_alone() {
        // Two tones on the floor, the seat a filtered copy, 20 s at 1 ms.
        let step = 1e-3;
        let t: Vec<f64> = (0..20_000).map(|i| i as f64 * step).collect();
        let tau = 2.0 * std::f64::consts::PI;
        let a_s: Vec<f64> = t
            .iter()
            .map(|t| (tau * 2.0 * t).sin() + 0.3 * (tau * 7.0 * t).cos())
            .collect();
        let a_1: Vec<f64> = t
            .iter()
            .map(|t| 0.8 * (tau * 2.0 * t - 0.4).sin() + 0.1 * (tau * 7.0 * t).cos())
            .collect();
        let r: Vec<f64> = t.iter().map(|t| 0.02 * (tau * 2.0 * t).sin()).collect();
        let (c, e) = figures_of(&a_s, &a_1, &r, step);
        // The criteria are criteria_of's to the bit: table1 and the CLI print those.
        assert_eq!(c, criteria_of(&a_s, &a_1, &r, step));
        // Each ISO 2631-1 figure is its weighting computed alone, to the bit.
        let (k_1, k_s) = weighted_pair_with(Weighting::Wk, &a_1, &a_s, 1e3);
        let (b_1, b_s) = weighted_pair_with(Weighting::Wb, &a_1, &a_s, 1e3);
        assert_eq!(
            (e.wk_seat, e.wk_floor, e.wb_seat, e.wb_floor),
            (rms(&k_1), rms(&k_s), rms(&b_1), rms(&b_s))
        );
        assert_eq!(e.mtvv, seat_criteria::iso2631::mtvv(&k_1, 1e3));
        assert_eq!(e.vdv_seat, seat_criteria::dose(&k_1, 1e3));
        assert_eq!(e.observed, 20.0);
        // Whole periods of both tones: a_w is |W| times each tone's rms, summed in power
        // (measured within 6e-15).
        let aw = |w: Weighting, a: f64, b: f64| {
            ((a * w.at(2.0).norm()).powi(2) / 2.0 + (b * w.at(7.0).norm()).powi(2) / 2.0).sqrt()
        };
        assert!((e.wk_floor / aw(Weighting::Wk, 1.0, 0.3) - 1.0).abs() < 1e-13);
        assert!((e.wb_seat / aw(Weighting::Wb, 0.8, 0.1) - 1.0).abs() < 1e-13);
    }
}
