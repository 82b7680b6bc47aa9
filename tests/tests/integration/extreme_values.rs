//! Extreme values (issue 25): every Real parameter and input of every FMU, read from its model
//! description, set to the smallest subnormal, a subnormal, the smallest normal and the largest
//! finite number (and their negatives, and 0). Each call sequence must end within a bound (a
//! hang is a failure; speed is not asserted) and either run with every output finite and
//! within its declared range, or fail with a message naming the variable. Also: the
//! controllers' input ranges, start-time and step bounds, and a stale FMU-state free. The
//! extreme values run through FMI 2.0 and, on the same binaries, through FMI 3.0.

use std::collections::HashMap;
use std::sync::{mpsc, Arc};
use std::time::{Duration, Instant};

use fmi_master::{Fmu, Instance, Value};
use integration_tests::{instance, open};

/// Every packaged FMU.
fn fmus() -> impl Iterator<Item = &'static str> {
    integration_tests::models()
}

/// Far above what a call sequence takes even on a loaded machine: only a hang exceeds it.
const BOUND: Duration = Duration::from_secs(5);
const STEPS: usize = 3;

const EXTREMES: [f64; 9] = [
    5e-324,
    -5e-324,
    1e-310,
    -1e-310,
    f64::MIN_POSITIVE,
    -f64::MIN_POSITIVE,
    f64::MAX,
    -f64::MAX,
    0.0,
];

/// The configurations each FMU is tried in: its defaults, and for SeatPlant each seat kind
/// (the MR damper and valve parameters act only there). The active controller alone has no
/// plant pressure to take p_as0 from.
fn configurations(id: &str) -> Vec<Vec<(&'static str, Value)>> {
    match id {
        "SeatPlant" => (1..=3)
            .map(|k| vec![("suspension", Value::Integer(k))])
            .collect(),
        "ActiveController" => vec![vec![("p_as0", Value::Real(3e5))]],
        _ => vec![vec![]],
    }
}

#[derive(Debug, Clone)]
struct Var {
    name: String,
    vr: u32,
    causality: fmi_master::Causality,
    min: Option<f64>,
    max: Option<f64>,
}

/// The declared min and max of each Real variable, by value reference, from the packaged
/// modelDescription.xml (the master's description does not keep them).
fn ranges(fmu: &Fmu) -> HashMap<u32, (Option<f64>, Option<f64>)> {
    let xml = std::fs::read_to_string(fmu.unpacked_dir().join("modelDescription.xml")).unwrap();
    let attr = |tag: &str, name: &str| -> Option<String> {
        let key = format!(" {name}=\"");
        let i = tag.find(&key)? + key.len();
        let j = tag[i..].find('"')?;
        Some(tag[i..i + j].to_owned())
    };
    let mut out = HashMap::new();
    for block in xml.split("<ScalarVariable ").skip(1) {
        let head = &block[..block.find('>').unwrap()];
        let vr: u32 = attr(head, "valueReference").unwrap().parse().unwrap();
        let Some(i) = block.find("<Real") else {
            continue;
        };
        let tag = &block[i..i + block[i..].find('>').unwrap()];
        let num = |n: &str| attr(tag, n).map(|s| s.parse::<f64>().unwrap());
        out.insert(vr, (num("min"), num("max")));
    }
    out
}

fn variables(fmu: &Fmu) -> Vec<Var> {
    let r = ranges(fmu);
    fmu.description
        .variables
        .iter()
        .filter(|v| v.ty == fmi_master::VarType::Real)
        .map(|v| {
            let (min, max) = r.get(&v.value_reference).copied().unwrap_or((None, None));
            Var {
                name: v.name.clone(),
                vr: v.value_reference,
                causality: v.causality,
                min,
                max,
            }
        })
        .collect()
}

/// `text` names `name` as a whole word (so that "r" is not found in every message).
fn names(text: &str, name: &str) -> bool {
    let ident = |c: char| c.is_ascii_alphanumeric() || c == '_';
    text.match_indices(name).any(|(i, _)| {
        let before = text[..i].chars().next_back();
        let after = text[i + name.len()..].chars().next();
        !before.is_some_and(ident) && !after.is_some_and(ident)
    })
}

#[derive(Debug, Clone, Copy, PartialEq)]
enum When {
    /// Set in initialization mode (parameters and inputs).
    Init,
    /// Set in step mode, after initialization (inputs).
    Step,
}

#[derive(Debug)]
enum Outcome {
    Accepted,
    /// Which call failed, and its message.
    Failed(&'static str, String),
    /// An output out of range or not finite with fmi2OK.
    Violation(String),
}

/// Every Real output finite and within its declared range.
fn check_outputs(inst: &mut Instance, outputs: &[Var], when: &str) -> Result<(), String> {
    let vrs: Vec<u32> = outputs.iter().map(|v| v.vr).collect();
    let mut y = vec![0.0; vrs.len()];
    inst.get_real(&vrs, &mut y)
        .map_err(|e| format!("{when}: reading the outputs failed: {e}"))?;
    for (v, &x) in outputs.iter().zip(&y) {
        let ok = x.is_finite() && v.min.is_none_or(|m| x >= m) && v.max.is_none_or(|m| x <= m);
        if !ok {
            return Err(format!(
                "{when}: output {} = {x} outside [{:?}, {:?}] with fmi2OK",
                v.name, v.min, v.max
            ));
        }
    }
    Ok(())
}

/// Starts an instance in `config`, sets `set` (value reference and value) `when` asked,
/// and takes a few steps.
fn sequence(
    fmu: &Arc<Fmu>,
    config: &[(&str, Value)],
    set: Option<(u32, f64)>,
    when: When,
    outputs: &[Var],
) -> Outcome {
    let h = fmu
        .description
        .default_experiment
        .as_ref()
        .and_then(|d| d.step_size)
        .unwrap_or(1e-3);
    let mut inst = instance(fmu, "extreme");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    for (name, value) in config {
        inst.set_by_name(name, value).unwrap();
    }
    if let (Some((vr, x)), When::Init) = (set, when) {
        if let Err(e) = inst.set_real(&[vr], &[x]) {
            return Outcome::Failed("fmi2SetReal", e.to_string());
        }
    }
    if let Err(e) = inst.exit_initialization_mode() {
        return Outcome::Failed("fmi2ExitInitializationMode", e.to_string());
    }
    if let Err(e) = check_outputs(&mut inst, outputs, "after initialization") {
        return Outcome::Violation(e);
    }
    if let (Some((vr, x)), When::Step) = (set, when) {
        if let Err(e) = inst.set_real(&[vr], &[x]) {
            return Outcome::Failed("fmi2SetReal", e.to_string());
        }
    }
    for k in 0..STEPS {
        if let Err(e) = inst.do_step(k as f64 * h, h) {
            return Outcome::Failed("fmi2DoStep", e.to_string());
        }
        if let Err(e) = check_outputs(&mut inst, outputs, &format!("after step {k}")) {
            return Outcome::Violation(e);
        }
    }
    Outcome::Accepted
}

#[test]
fn every_extreme_value_runs_in_range_or_fails_by_name() {
    extreme_values(open);
}

#[test]
fn every_extreme_value_through_fmi3_runs_in_range_or_fails_by_name() {
    // The same FMUs as FMI 3.0: the guarantees are the layer's, whichever API calls it.
    extreme_values(integration_tests::open3);
}

fn extreme_values(open: fn(&str) -> Arc<Fmu>) {
    let clock = Instant::now();
    let (mut cases, mut accepted, mut vars_tried) = (0usize, 0usize, 0usize);
    let mut refused: HashMap<&'static str, usize> = HashMap::new();
    let mut slowest = (Duration::ZERO, String::new());
    let mut problems = Vec::new();
    for id in fmus() {
        let fmu = open(id);
        let all = variables(&fmu);
        let outputs: Vec<Var> = all
            .iter()
            .filter(|v| v.causality == fmi_master::Causality::Output)
            .cloned()
            .collect();
        let tried: Vec<&Var> = all
            .iter()
            .filter(|v| {
                v.causality == fmi_master::Causality::Parameter
                    || v.causality == fmi_master::Causality::Input
            })
            .collect();
        vars_tried += tried.len();
        for config in configurations(id) {
            // The configuration itself runs.
            match sequence(&fmu, &config, None, When::Init, &outputs) {
                Outcome::Accepted => {}
                other => panic!("{id} {config:?}: the configuration itself: {other:?}"),
            }
            for var in &tried {
                let whens: &[When] = if var.causality == fmi_master::Causality::Input {
                    &[When::Init, When::Step]
                } else {
                    &[When::Init]
                };
                for &when in whens {
                    for x in EXTREMES {
                        let label = format!("{id} {config:?}: {} = {x:e} ({when:?})", var.name);
                        let (tx, rx) = mpsc::channel();
                        let (f, c, o, vr) = (fmu.clone(), config.clone(), outputs.clone(), var.vr);
                        let start = Instant::now();
                        std::thread::spawn(move || {
                            let _ = tx.send(sequence(&f, &c, Some((vr, x)), when, &o));
                        });
                        let outcome = rx.recv_timeout(BOUND).unwrap_or_else(|_| {
                            panic!("{label}: no result within {BOUND:?} (a hang)")
                        });
                        let took = start.elapsed();
                        if took > slowest.0 {
                            slowest = (took, label.clone());
                        }
                        cases += 1;
                        match outcome {
                            Outcome::Accepted => accepted += 1,
                            Outcome::Failed(call, msg) => {
                                *refused.entry(call).or_default() += 1;
                                if call != "fmi2SetReal" {
                                    println!("{label}: {msg}");
                                }
                                if !names(&msg, &var.name) {
                                    problems.push(format!(
                                        "{label}: {call} failed without naming {}: {msg}",
                                        var.name
                                    ));
                                }
                            }
                            Outcome::Violation(msg) => problems.push(format!("{label}: {msg}")),
                        }
                    }
                }
            }
        }
    }
    println!(
        "{cases} sequences over {vars_tried} variables of {} FMUs in {:?}: {accepted} ran in \
         range, refused or failed by name at {refused:?}; slowest {:?} ({})",
        fmus().count(),
        clock.elapsed(),
        slowest.0,
        slowest.1
    );
    assert!(problems.is_empty(), "{}", problems.join("\n"));
}

fn started(id: &str) -> Instance {
    let fmu = open(id);
    let mut inst = instance(&fmu, "bounds");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    if id == "ActiveController" {
        inst.set_by_name("p_as0", &Value::Real(3e5)).unwrap();
    }
    inst.exit_initialization_mode().unwrap();
    inst
}

fn expect_err<T: std::fmt::Debug>(r: Result<T, fmi_master::Error>, needles: &[&str]) -> String {
    let e = r.expect_err("accepted what it must refuse").to_string();
    for n in needles {
        assert!(e.contains(n), "{e:?} does not mention {n:?}");
    }
    e
}

#[test]
fn the_controllers_refuse_inputs_beyond_the_plants_outputs() {
    for id in ["SemiActiveController", "ActiveController"] {
        // v_1 = 1e300 gave F_az = -6e302 N with fmi2OK: now refused, naming it.
        let mut inst = started(id);
        expect_err(
            inst.set_by_name("v_1", &Value::Real(1e300)),
            &["v_1", "maximum"],
        );
        // Every plant output in its range is an accepted controller input, and the outputs
        // stay in theirs: the plant's extremes, held for a few steps.
        let plant = variables(&open("SeatPlant"));
        let control = variables(&open(id));
        let outputs: Vec<Var> = control
            .iter()
            .filter(|v| v.causality == fmi_master::Causality::Output)
            .cloned()
            .collect();
        for corner in [-1.0, 1.0] {
            let mut inst = started(id);
            for v in control
                .iter()
                .filter(|v| v.causality == fmi_master::Causality::Input)
            {
                let Some(p) = plant.iter().find(|p| p.name == v.name) else {
                    continue;
                };
                let (lo, hi) = (p.min.unwrap(), p.max.unwrap());
                let x = if v.name == "seatKind" {
                    0.0
                } else if corner < 0.0 {
                    lo
                } else {
                    hi
                };
                inst.set_by_name(&v.name, &Value::Real(x))
                    .unwrap_or_else(|e| panic!("{id}: {} = {x} from the plant: {e}", v.name));
            }
            for k in 0..3 {
                match inst.do_step(k as f64 * 1e-3, 1e-3) {
                    Ok(()) => check_outputs(&mut inst, &outputs, id).unwrap(),
                    // An out-of-range result fails naming the output, never with fmi2OK.
                    Err(e) => {
                        let e = e.to_string();
                        assert!(e.contains("outside its physical range"), "{id}: {e}");
                        break;
                    }
                }
            }
        }
    }
}

#[test]
fn start_times_and_steps_beyond_the_bounds_are_refused() {
    for id in [
        "SeatPlant",
        "SemiActiveController",
        "ActiveController",
        "Cabin",
        "SeatExcitation",
    ] {
        let mut inst = started(id);
        expect_err(inst.do_step(0.0, 1e300), &["communicationStepSize"]);
        let fmu = open(id);
        for start in [1e300, 1e6, -1.0] {
            let mut inst = instance(&fmu, "start");
            expect_err(inst.setup_experiment(start, None), &["startTime"]);
        }
        // The bounds themselves are served.
        let mut inst = instance(&fmu, "start");
        inst.setup_experiment(1e3, None)
            .unwrap_or_else(|e| panic!("{id}: {e}"));
    }
}

#[test]
fn a_stale_free_of_an_fmu_state_leaves_the_instance_usable() {
    for id in fmus() {
        let mut inst = started(id);
        inst.do_step(0.0, 1e-3).unwrap();
        let (api, c) = inst.raw();
        let mut s: *mut std::ffi::c_void = std::ptr::null_mut();
        // SAFETY: a live component and a writable state pointer.
        assert_eq!(unsafe { (api.get_fmu_state)(c, &mut s) }, 0, "{id}");
        let stale = s;
        // SAFETY: a live state of this instance, freed once.
        assert_eq!(unsafe { (api.free_fmu_state)(c, &mut s) }, 0, "{id}");
        let mut again = stale;
        // SAFETY: the stale pointer is only handed to the FMU, which must recognize it.
        let status = unsafe { (api.free_fmu_state)(c, &mut again) };
        assert_eq!(status, 3, "{id}: a stale free must return fmi2Error");
        let last = inst.messages().last().unwrap().message.clone();
        assert!(last.contains("not a live state"), "{id}: {last}");
        // Not latched: the instance steps on, and its own states still work.
        inst.do_step(1e-3, 1e-3)
            .unwrap_or_else(|e| panic!("{id}: a stale free latched the Error state: {e}"));
        let state = inst.get_state().unwrap();
        inst.do_step(2e-3, 1e-3).unwrap();
        inst.set_state(&state).unwrap();
        inst.do_step(2e-3, 1e-3).unwrap();
        inst.free_state(state).unwrap();
    }
}
