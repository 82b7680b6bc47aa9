//! The Rust master as a general FMI 2.0 harness (issue 14), on HarnessProbe, a C test FMU not
//! built with this project's layer (`tests/fmus/probe`): exact stop times, DefaultExperiment,
//! discard and terminateSimulation, percent-encoded resource URIs, canInterpolateInputs,
//! fmi2Terminate, load errors; checked against fmpy where fmpy does the same.

use std::process::Command;

use fmi_master::fmu::{Step, LAST_SUCCESSFUL_TIME, TERMINATED};
use fmi_master::{Experiment, Fmu, Value};
use integration_tests::{probe_fmu, python, python_script, run_command, scratch_dir};

/// fmpy's simulate_fmu of the probe: rows of time and the named outputs.
fn fmpy(stop: f64, step: f64, outputs: &str, start_values: &[&str]) -> Vec<Vec<f64>> {
    let out = scratch_dir("harness").join(format!(
        "fmpy_{}_{}_{}.csv",
        stop,
        step,
        start_values.join("_")
    ));
    run_command(
        Command::new(python())
            .arg(python_script("fmpy_simulate.py"))
            .arg(probe_fmu())
            .arg("-")
            .arg(&out)
            .arg(stop.to_string())
            .arg(step.to_string())
            .arg(outputs)
            .args(start_values),
    );
    let text = std::fs::read_to_string(&out).unwrap();
    text.lines()
        .skip(1)
        .map(|l| {
            l.split(',')
                .map(|x| match x {
                    "True" => 1.0,
                    "False" => 0.0,
                    x => x.parse().unwrap(),
                })
                .collect()
        })
        .collect()
}

fn probe() -> std::sync::Arc<Fmu> {
    Fmu::open(probe_fmu()).unwrap()
}

#[test]
fn a_stop_time_that_is_not_a_multiple_of_the_step_is_met_exactly() {
    let fmu = probe();
    // u = 2 from the start: y = 2 t at every point, also after the shortened last step.
    for (step, times) in [
        (0.3, vec![0.0, 0.3, 0.6, 0.9, 1.0]),
        (0.4, vec![0.0, 0.4, 0.8, 1.0]),
        (0.25, vec![0.0, 0.25, 0.5, 0.75, 1.0]),
    ] {
        let mut inst = fmi_master::Instance::new(&fmu, "probe", false).unwrap();
        let rec = Experiment::new(1.0, step)
            .real("u", 2.0)
            .outputs(&["time_out", "y"])
            .run(&mut inst, |_, _, _| {})
            .unwrap_or_else(|e| panic!("step {step}: {e}"));
        assert_eq!(rec.time.len(), times.len(), "step {step}: {:?}", rec.time);
        for (a, b) in rec.time.iter().zip(&times) {
            assert!((a - b).abs() < 1e-12, "step {step}: {:?}", rec.time);
        }
        assert_eq!(
            *rec.time.last().unwrap(),
            1.0,
            "the last point is the stop time itself"
        );
        let y = rec.column("y").unwrap();
        assert!(
            (y.last().unwrap() - 2.0).abs() < 1e-12,
            "step {step}: {y:?}"
        );
        // fmpy ends at the same points with the same values.
        let theirs = fmpy(1.0, step, "time_out,y", &["u=2.0"]);
        assert_eq!(theirs.len(), rec.time.len(), "fmpy, step {step}");
        for (row, (t, y)) in theirs.iter().zip(rec.time.iter().zip(y)) {
            assert!((row[0] - t).abs() < 1e-12 && (row[2] - y).abs() < 1e-12);
        }
    }
}

#[test]
fn the_default_experiment_is_used_where_nothing_is_given() {
    let fmu = probe();
    let exp = Experiment::from_description(&fmu.description);
    assert_eq!((exp.start, exp.stop, exp.step), (0.0, 2.0, 0.25));
    let mut inst = fmi_master::Instance::new(&fmu, "probe", false).unwrap();
    let rec = exp
        .outputs(&["time_out"])
        .run(&mut inst, |_, _, _| {})
        .unwrap();
    assert_eq!(rec.time.len(), 9);
    assert_eq!(*rec.column("time_out").unwrap().last().unwrap(), 2.0);
}

#[test]
fn a_simulation_the_fmu_terminates_ends_early_and_keeps_its_rows() {
    let fmu = probe();
    let mut inst = fmi_master::Instance::new(&fmu, "probe", false).unwrap();
    // stopAfter = 3 steps of 0.25: terminateSimulation at t = 0.75.
    let rec = Experiment::new(2.0, 0.25)
        .parameter("stopAfter", Value::Integer(3))
        .real("u", 1.0)
        .outputs(&["time_out", "y"])
        .run(&mut inst, |_, _, _| {})
        .expect("a terminated run is a result, not an error");
    let ended = rec.ended.clone().expect("the run says it ended early");
    println!("{}", ended.reason);
    assert!(ended.terminated && ended.reason.contains("terminateSimulation after 3 steps"));
    assert_eq!(rec.time, vec![0.0, 0.25, 0.5, 0.75]);
    assert_eq!(ended.last_successful_time, Some(0.75));
    assert_eq!(rec.column("y").unwrap(), &[0.0, 0.25, 0.5, 0.75]);
    // fmpy keeps the same rows.
    let theirs = fmpy(2.0, 0.25, "time_out,y", &["stopAfter=3", "u=1.0"]);
    let times: Vec<f64> = theirs.iter().map(|r| r[0]).collect();
    assert_eq!(times, rec.time);
    // The status functions, wrapped.
    assert!(inst.get_boolean_status(TERMINATED).unwrap());
    assert_eq!(inst.get_real_status(LAST_SUCCESSFUL_TIME).unwrap(), 0.75);
}

#[test]
fn a_discarded_step_ends_the_run_with_its_reason() {
    let fmu = probe();
    let mut inst = fmi_master::Instance::new(&fmu, "probe", false).unwrap();
    let rec = Experiment::new(2.0, 0.25)
        .real("discardAt", 0.6)
        .outputs(&["time_out"])
        .run(&mut inst, |_, _, _| {})
        .unwrap();
    let ended = rec.ended.expect("ended early");
    assert!(!ended.terminated);
    assert_eq!(ended.time, 0.5);
    assert_eq!(ended.last_successful_time, Some(0.5));
    assert!(ended.reason.contains("discardAt"), "{}", ended.reason);
    assert_eq!(rec.time, vec![0.0, 0.25, 0.5]);
    // The instance-level call: a discard is a status, not an error.
    let mut inst = fmi_master::Instance::new(&fmu, "probe", false).unwrap();
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_by_name("discardAt", &Value::Real(0.1)).unwrap();
    inst.exit_initialization_mode().unwrap();
    assert!(matches!(
        inst.do_step_status(0.0, 0.2).unwrap(),
        Step::Discarded {
            terminated: false,
            last_successful_time: Some(0.0),
            ..
        }
    ));
    assert_eq!(inst.do_step_status(0.0, 0.1).unwrap(), Step::Done);
}

#[test]
fn fmi2_terminate_ends_every_run() {
    let fmu = probe();
    for stop_after in [0, 2] {
        let mut inst = fmi_master::Instance::new(&fmu, "probe", true).unwrap();
        Experiment::new(1.0, 0.25)
            .parameter("stopAfter", Value::Integer(stop_after))
            .run(&mut inst, |_, _, _| {})
            .unwrap();
        assert!(
            inst.messages()
                .iter()
                .any(|m| m.message.starts_with("fmi2Terminate at t =")),
            "stopAfter {stop_after}: {:?}",
            inst.messages()
        );
    }
}

#[test]
fn the_resource_uri_is_percent_encoded() {
    // An unpack directory whose name holds "%41": an unencoded URI would make the FMU decode
    // it to "A" and miss its resources.
    let parent = scratch_dir("harness").join("odd %41 dir #1");
    std::fs::create_dir_all(&parent).unwrap();
    let fmu = Fmu::open_in(probe_fmu(), &parent).unwrap();
    let uri = fmu.resource_uri();
    assert!(
        uri.starts_with("file:///") && uri.contains("odd%20%2541%20dir%20%231"),
        "{uri}"
    );
    let mut inst =
        fmi_master::Instance::new(&fmu, "probe", false).unwrap_or_else(|e| panic!("{uri}: {e}"));
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let vr = fmu
        .description
        .variable("resourceText")
        .unwrap()
        .value_reference;
    assert_eq!(
        inst.get_string(&[vr]).unwrap(),
        vec!["probe resource line 1"]
    );
}

#[test]
fn inputs_are_held_for_an_fmu_that_cannot_interpolate_them() {
    let fmu = probe();
    assert!(!fmu.description.can_interpolate_inputs);
    let mut inst = fmi_master::Instance::new(&fmu, "probe", false).unwrap();
    let mut exp = Experiment::new(1.0, 0.25).inputs(&["u"]).outputs(&["y"]);
    exp.input_derivatives = true;
    // u = t, held over each step: y = sum of t_k h = 0.25 (0 + 0.25 + 0.5 + 0.75).
    let rec = exp
        .run(&mut inst, |t, u, du| {
            u[0] = t;
            du[0] = 1.0;
        })
        .expect("no fmi2SetRealInputDerivatives on this FMU");
    assert!((rec.column("y").unwrap().last().unwrap() - 0.375).abs() < 1e-12);
}

#[test]
fn a_binary_that_cannot_load_says_why() {
    // A library that needs a symbol nothing defines: the loader's reason must reach the user.
    let dir = scratch_dir("harness").join("broken");
    std::fs::create_dir_all(&dir).unwrap();
    let src = dir.join("broken.c");
    std::fs::write(
        &src,
        "extern int harness_symbol_nobody_defines;\nint fmi2Probe(void) { return harness_symbol_nobody_defines; }\n",
    )
    .unwrap();
    let lib = dir.join("HarnessProbe.so");
    run_command(
        Command::new("cc")
            .args(["-shared", "-fPIC", "-o"])
            .arg(&lib)
            .arg(&src),
    );
    let fmu = dir.join("broken.fmu");
    let mut zip = zip::ZipWriter::new(std::fs::File::create(&fmu).unwrap());
    let opts = zip::write::SimpleFileOptions::default();
    let md = std::fs::read(
        xtask::workspace_root()
            .join("tests")
            .join("fmus")
            .join("probe")
            .join("modelDescription.xml"),
    )
    .unwrap();
    for (entry, bytes) in [
        ("modelDescription.xml", md),
        (
            "binaries/linux64/HarnessProbe.so",
            std::fs::read(&lib).unwrap(),
        ),
    ] {
        zip.start_file(entry, opts).unwrap();
        std::io::Write::write_all(&mut zip, &bytes).unwrap();
    }
    zip.finish().unwrap();
    let err = Fmu::open(&fmu).err().expect("the load fails").to_string();
    println!("{err}");
    assert!(
        err.contains("undefined symbol") && err.contains("harness_symbol_nobody_defines"),
        "{err}"
    );
}
