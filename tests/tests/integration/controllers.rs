//! The controller FMUs on their own: one sample of latency, sampling, initialization whatever
//! the master does in initialization mode, the seat-kind check, FMU state.

use fmi_master::{Instance, Value};
use integration_tests::{instance, open};

fn vrs(inst: &Instance, names: &[&str]) -> Vec<u32> {
    names
        .iter()
        .map(|n| inst.description().variable(n).unwrap().value_reference)
        .collect()
}

/// Inputs r, r_dot, v_1, a_1, p_as at step k: a slow sway with a fast tremor, the pressure
/// of a loaded spring that breathes with the deflection.
fn inputs(k: usize) -> [f64; 5] {
    let t = k as f64 * 1e-3;
    let w = 2.0 * std::f64::consts::PI * 1.7;
    let r = 0.01 * (w * t).sin();
    [
        r,
        0.01 * w * (w * t).cos(),
        0.05 * (3.1 * w * t).cos(),
        -0.3 * (3.1 * w * t).sin(),
        3.0e5 * (1.0 - 4.0 * r),
    ]
}

const SEMI: (&str, &[&str], &[&str]) = (
    "SemiActiveController",
    &["r", "r_dot", "v_1", "a_1"],
    &["u_mr", "F_az", "i_mr_ref"],
);
const ACTIVE: (&str, &[&str], &[&str]) = (
    "ActiveController",
    &["r", "r_dot", "v_1", "a_1", "p_as"],
    &["u_I", "u_E", "F_az", "A_I", "A_E"],
);

/// Sets the inputs of step k (through `input`), records the outputs, steps; from step `from`.
fn drive_with(
    inst: &mut Instance,
    (_, ins, outs): (&str, &[&str], &[&str]),
    from: usize,
    n: usize,
    input: impl Fn(usize) -> [f64; 5],
) -> Vec<Vec<f64>> {
    let (iv, ov) = (vrs(inst, ins), vrs(inst, outs));
    let mut rec = Vec::new();
    for k in from..from + n {
        let t = k as f64 * 1e-3;
        inst.set_real(&iv, &input(k)[..ins.len()]).unwrap();
        let mut y = vec![0.0; ov.len()];
        inst.get_real(&ov, &mut y).unwrap();
        rec.push(y);
        inst.do_step(t, (k + 1) as f64 * 1e-3 - t)
            .unwrap_or_else(|e| panic!("step {k}: {e}"));
    }
    rec
}

fn drive(inst: &mut Instance, c: (&str, &[&str], &[&str]), from: usize, n: usize) -> Vec<Vec<f64>> {
    drive_with(inst, c, from, n, inputs)
}

/// Where a master sets a controller's inputs before its first step.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Init {
    /// Not at all: they stay at their start values (most masters).
    LeftAtStart,
    /// Before fmi2EnterInitializationMode.
    BeforeEnter,
    /// In initialization mode, propagated from the plant (our master's way).
    Propagated,
}

/// A controller started with `parameters`, its inputs of step 0 set as `init` says.
fn started_with(c: (&str, &[&str], &[&str]), parameters: &[(&str, f64)], init: Init) -> Instance {
    let fmu = open(c.0);
    let mut inst = instance(&fmu, "control");
    let iv = vrs(&inst, c.1);
    inst.setup_experiment(0.0, None).unwrap();
    if init == Init::BeforeEnter {
        inst.set_real(&iv, &inputs(0)[..c.1.len()]).unwrap();
    }
    inst.enter_initialization_mode().unwrap();
    for (name, x) in parameters {
        inst.set_by_name(name, &Value::Real(*x)).unwrap();
    }
    if init == Init::Propagated {
        inst.set_real(&iv, &inputs(0)[..c.1.len()]).unwrap();
    }
    inst.exit_initialization_mode()
        .unwrap_or_else(|e| panic!("{}: {e}", c.0));
    inst
}

/// A controller started with `parameters`, its inputs left at their start values.
fn started(c: (&str, &[&str], &[&str]), parameters: &[(&str, f64)]) -> Instance {
    started_with(c, parameters, Init::LeftAtStart)
}

#[test]
fn semi_active_outputs_follow_the_inputs_one_sample_later_and_restore_their_predictor() {
    let mut inst = started(SEMI, &[]);
    let first = drive(&mut inst, SEMI, 0, 500);
    // No sample before the first step: zero current.
    assert_eq!(first[0], vec![0.0; 3]);
    for (k, y) in first.iter().enumerate().skip(1) {
        let [r, r_dot, v_1, ..] = inputs(k - 1);
        assert!(
            (y[1] - (0.0 * r - 600.0 * v_1)).abs() < 1e-9,
            "F_az at step {k} is not the law of the inputs one step earlier"
        );
        if y[1] * r_dot > 0.0 {
            assert_eq!(y[2], 0.0, "asked for force along the motion at step {k}");
        }
    }
    assert!(first.iter().any(|y| y[2] > 0.0) && first.iter().any(|y| y[0] > 0.0));
    let state = inst.get_state().unwrap();
    let reference = drive(&mut inst, SEMI, 500, 300);
    inst.set_state(&state).unwrap();
    assert_eq!(
        drive(&mut inst, SEMI, 500, 300),
        reference,
        "the pending result and the predictor's last sample are in the state"
    );
    let bytes = inst.serialize_state(&state).unwrap();
    let mut other = started(SEMI, &[]);
    let s = other.deserialize_state(&bytes).unwrap();
    other.set_state(&s).unwrap();
    assert_eq!(drive(&mut other, SEMI, 500, 300), reference);
}

#[test]
fn a_sample_time_holds_the_outputs_and_delays_them_one_period() {
    let mut inst = started(SEMI, &[("sampleTime", 0.005)]);
    let rec = drive(&mut inst, SEMI, 0, 100);
    for (k, y) in rec.iter().enumerate() {
        if k % 5 != 0 {
            assert_eq!(
                *y,
                rec[k - k % 5],
                "output changed between samples at step {k}"
            );
        }
    }
    assert_eq!(rec[0], vec![0.0; 3]);
    // The value out at 5 ms is the sample at 0 ms.
    let v_1 = inputs(0)[2];
    assert!((rec[5][1] + 600.0 * v_1).abs() < 1e-9, "{:?}", rec[5]);
    assert_ne!(rec[5], rec[10]);
}

#[test]
fn every_controller_starts_the_same_with_or_without_propagation_in_initialization() {
    for c in [SEMI, ACTIVE] {
        let propagated = drive(&mut started_with(c, &[], Init::Propagated), c, 0, 400);
        for init in [Init::LeftAtStart, Init::BeforeEnter] {
            let other = drive(&mut started_with(c, &[], init), c, 0, 400);
            assert_eq!(other, propagated, "{}, inputs {init:?}", c.0);
        }
        assert!(
            propagated[1..].iter().any(|y| y[0] > 0.0),
            "{}: the controller never acted",
            c.0
        );
    }
}

#[test]
fn the_active_controller_takes_its_static_pressure_at_the_first_valid_sample() {
    // fmpy's simulate_ssp sets every connected input to 0 for the first step.
    let zero_first = |k: usize| if k == 0 { [0.0; 5] } else { inputs(k) };
    let mut inst = started(ACTIVE, &[]);
    let rec = drive_with(&mut inst, ACTIVE, 0, 400, zero_first);
    let p_ref = vrs(&inst, &["p_ref"]);
    let mut p = [0.0];
    inst.get_real(&p_ref, &mut p).unwrap();
    assert_eq!(
        p[0],
        inputs(1)[4],
        "p_ref is the first valid sample of p_as"
    );
    assert_eq!(
        rec[1],
        vec![0.0; 5],
        "the valves stay shut without a static pressure"
    );
    assert!(rec[2..].iter().any(|y| y[0] > 0.0) && rec[2..].iter().any(|y| y[1] > 0.0));
    // Given as a parameter, p_as0 is used from the first sample.
    let mut inst = started(ACTIVE, &[("p_as0", 2.9e5)]);
    let rec = drive_with(&mut inst, ACTIVE, 0, 10, zero_first);
    assert_ne!(rec[1], vec![0.0; 5]);
    // A p_as held at one value that is no spring pressure (not connected: a checker runs the
    // FMU on its start values) keeps the valves shut and says so once, naming the input; the
    // first valid sample after it is taken.
    let mut inst = started(ACTIVE, &[]);
    let iv = vrs(&inst, &["p_as"]);
    let outs = vrs(&inst, ACTIVE.2);
    for k in 0..50 {
        let p = if k < 40 { 101325.0 } else { 3.1e5 };
        inst.set_real(&iv, &[p]).unwrap();
        inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
        let mut y = [1.0; 5];
        inst.get_real(&outs, &mut y).unwrap();
        if k < 40 {
            assert_eq!(y, [0.0; 5], "step {k}: the valves stay shut");
        }
    }
    let warned: Vec<String> = integration_tests::warnings(&inst)
        .into_iter()
        .filter(|w| w.contains("p_as"))
        .collect();
    assert_eq!(warned.len(), 1, "{warned:?}");
    assert!(
        warned[0].contains("p_as is probably not connected"),
        "{warned:?}"
    );
    let p_ref = vrs(&inst, &["p_ref"]);
    let mut p = [0.0];
    inst.get_real(&p_ref, &mut p).unwrap();
    assert_eq!(p[0], 3.1e5);
    // One that changes but never becomes a spring pressure fails at the third sample, naming
    // the input.
    let mut inst = started(ACTIVE, &[]);
    for k in 0..3 {
        inst.set_real(&iv, &[1000.0 * (k + 1) as f64]).unwrap();
        let r = inst.do_step(k as f64 * 1e-3, 1e-3);
        assert_eq!(r.is_err(), k == 2, "step {k}: {r:?}");
        if let Err(e) = r {
            assert!(e.to_string().contains("p_as input"), "{e}");
        }
    }
    // A bad p_as0 parameter is refused at initialization, by name.
    let fmu = open(ACTIVE.0);
    let mut inst = instance(&fmu, "control");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_by_name("p_as0", &Value::Real(5e4)).unwrap();
    let e = inst.exit_initialization_mode().unwrap_err().to_string();
    assert!(e.contains("p_as0"), "{e}");
}

#[test]
fn a_controller_warns_once_about_a_plant_of_another_kind() {
    for (c, own) in [(SEMI, 2.0), (ACTIVE, 3.0)] {
        for (kind, warns) in [(0.0, false), (own, false), (1.0, true)] {
            let mut inst = started(c, &[]);
            let iv = vrs(&inst, c.1);
            let kv = vrs(&inst, &["seatKind"]);
            for k in 0..5 {
                inst.set_real(&iv, &inputs(k)[..c.1.len()]).unwrap();
                inst.set_real(&kv, &[kind]).unwrap();
                // fmi2Warning is not an error: the run goes on.
                inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
            }
            let warnings = integration_tests::warnings(&inst);
            assert_eq!(
                warnings.len(),
                warns as usize,
                "{} with seatKind {kind}: {warnings:?}",
                c.0
            );
            if warns {
                let w = &warnings[0];
                assert!(
                    w.contains("runs as passive") && w.contains("suspension"),
                    "{w}"
                );
            }
        }
    }
}
