//! The controller FMUs on their own: direct feedthrough, sampling, FMU state.

use fmi_master::{Instance, Value};
use integration_tests::{instance, open};

fn vrs(inst: &Instance, names: &[&str]) -> Vec<u32> {
    names
        .iter()
        .map(|n| inst.description().variable(n).unwrap().value_reference)
        .collect()
}

/// Inputs r, r_dot, v_1, a_1 at step k: a slow sway with a fast tremor.
fn inputs(k: usize) -> [f64; 4] {
    let t = k as f64 * 1e-3;
    let w = 2.0 * std::f64::consts::PI * 1.7;
    [
        0.01 * (w * t).sin(),
        0.01 * w * (w * t).cos(),
        0.05 * (3.1 * w * t).cos(),
        -0.3 * (3.1 * w * t).sin(),
    ]
}

fn drive(inst: &mut Instance, from: usize, n: usize) -> Vec<[f64; 3]> {
    let ins = vrs(inst, &["r", "r_dot", "v_1", "a_1"]);
    let outs = vrs(inst, &["u_mr", "F_az", "i_mr_ref"]);
    let mut rec = Vec::new();
    let mut y = [0.0; 3];
    for k in from..from + n {
        let t = k as f64 * 1e-3;
        inst.set_real(&ins, &inputs(k)).unwrap();
        inst.get_real(&outs, &mut y).unwrap();
        rec.push(y);
        inst.do_step(t, (k + 1) as f64 * 1e-3 - t).unwrap();
    }
    rec
}

fn started(sample_time: f64) -> Instance {
    let fmu = open("SemiActiveController");
    let mut inst = instance(&fmu, "control");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_by_name("sampleTime", &Value::Real(sample_time))
        .unwrap();
    inst.exit_initialization_mode().unwrap();
    inst
}

#[test]
fn semi_active_controller_feeds_through_resists_only_and_restores_its_predictor() {
    let mut inst = started(0.0);
    let first = drive(&mut inst, 0, 500);
    // Outputs follow the inputs set at the same instant (direct feedthrough).
    for (k, y) in first.iter().enumerate() {
        let [r, r_dot, v_1, _] = inputs(k);
        assert!(
            (y[1] - (0.0 * r - 600.0 * v_1)).abs() < 1e-9,
            "F_az at step {k}"
        );
        if y[1] * r_dot > 0.0 {
            assert_eq!(y[2], 0.0, "asked for force along the motion at step {k}");
        }
    }
    assert!(first.iter().any(|y| y[2] > 0.0) && first.iter().any(|y| y[0] > 0.0));
    let state = inst.get_state().unwrap();
    let reference = drive(&mut inst, 500, 300);
    inst.set_state(&state).unwrap();
    assert_eq!(
        drive(&mut inst, 500, 300),
        reference,
        "the PD predictor's last sample is in the state"
    );
    let bytes = inst.serialize_state(&state).unwrap();
    let mut other = started(0.0);
    let s = other.deserialize_state(&bytes).unwrap();
    other.set_state(&s).unwrap();
    assert_eq!(drive(&mut other, 500, 300), reference);
}

#[test]
fn a_sample_time_holds_the_outputs_between_samples() {
    let mut inst = started(0.005);
    let rec = drive(&mut inst, 0, 100);
    for (k, y) in rec.iter().enumerate() {
        if k % 5 != 0 {
            assert_eq!(
                *y,
                rec[k - k % 5],
                "output changed between samples at step {k}"
            );
        }
    }
    assert_ne!(rec[0], rec[5]);
}
