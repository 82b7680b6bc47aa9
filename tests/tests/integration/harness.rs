//! The Rust master as a general FMI 2.0 harness (issue 14), on HarnessProbe, a C test FMU not
//! built with this project's layer (`tests/fmus/probe`): exact stop times, DefaultExperiment,
//! discard and terminateSimulation, percent-encoded resource URIs, canInterpolateInputs,
//! fmi2Terminate, load errors; checked against fmpy where fmpy does the same.

use std::process::Command;

use fmi_master::fmu::{Step, LAST_SUCCESSFUL_TIME, TERMINATED};
use fmi_master::{Experiment, Fmu, Value};
use integration_tests::{probe_fmu, python, python_script, run_command, scratch_dir, write_zip};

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
    rows(&std::fs::read_to_string(&out).unwrap())
}

/// The rows of fmpy_simulate.py's CSV (Booleans as True / False) as numbers.
fn rows(text: &str) -> Vec<Vec<f64>> {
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
    // The status functions, wrapped: those the probe supports answer, the others are errors
    // with its message.
    assert!(inst.get_boolean_status(TERMINATED).unwrap());
    assert_eq!(inst.get_real_status(LAST_SUCCESSFUL_TIME).unwrap(), 0.75);
    assert_eq!(inst.get_status(0).unwrap(), 0);
    let e = inst.get_integer_status(0).unwrap_err().to_string();
    assert!(e.contains("fmi2GetIntegerStatus is not supported"), "{e}");
    assert!(inst.get_string_status(1).is_err());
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
    let md = std::fs::read(
        xtask::workspace_root()
            .join("tests")
            .join("fmus")
            .join("probe")
            .join("modelDescription.xml"),
    )
    .unwrap();
    write_zip(
        &fmu,
        [
            ("modelDescription.xml", md),
            (
                "binaries/linux64/HarnessProbe.so",
                std::fs::read(&lib).unwrap(),
            ),
        ],
    );
    let err = Fmu::open(&fmu).err().expect("the load fails").to_string();
    println!("{err}");
    assert!(
        err.contains("undefined symbol") && err.contains("harness_symbol_nobody_defines"),
        "{err}"
    );
}

/// The probe's inputs of every type over 1 s: `time,u,n_in,mode_in,flag_in[,label_in]`.
fn typed_inputs(with_string: bool) -> String {
    let mut csv = String::from("time,u,n_in,mode_in,flag_in");
    if with_string {
        csv.push_str(",label_in");
    }
    csv.push('\n');
    for (t, u, n, mode, flag, label) in [
        (0.0, 0.0, 1, 1, "false", "a"),
        (0.3, 1.5, 2, 2, "true", "b c"),
        (0.6, -1.0, 5, 3, "false", "d"),
        (1.0, 2.0, 7, 1, "true", "e"),
    ] {
        csv.push_str(&format!("{t},{u},{n},{mode},{flag}"));
        if with_string {
            csv.push_str(&format!(",{label}"));
        } else {
            // fmpy reads the CSV as numbers: Booleans as 0 / 1.
            csv = csv.replace(",false", ",0").replace(",true", ",1");
        }
        csv.push('\n');
    }
    csv
}

const TYPED_OUTPUTS: [&str; 6] = ["y", "counter", "n_out", "mode_out", "flag_out", "label_out"];

#[test]
fn every_variable_type_is_an_input_an_output_and_a_recorded_column() {
    let fmu = probe();
    let table = fmi_master::InputTable::from_csv(&typed_inputs(true), &fmu.description).unwrap();
    assert_eq!(
        table.types,
        [
            fmi_master::VarType::Real,
            fmi_master::VarType::Integer,
            fmi_master::VarType::Enumeration,
            fmi_master::VarType::Boolean,
            fmi_master::VarType::String
        ]
    );
    let mut inst = fmi_master::Instance::new(&fmu, "probe", false).unwrap();
    let mut outputs = TYPED_OUTPUTS.to_vec();
    outputs.push("resourceText");
    let rec = Experiment::new(1.0, 0.1)
        .parameter("gain", Value::Real(2.0))
        .outputs(&outputs)
        .run_table(&mut inst, &table)
        .unwrap();
    assert_eq!(rec.time.len(), 11);
    // At t = 0.5 the inputs are those of the row at 0.3 (held), u interpolated.
    let i = 5;
    assert_eq!(rec.value("n_out", i), Some(Value::Integer(4)));
    assert_eq!(rec.value("mode_out", i), Some(Value::Integer(2)));
    assert_eq!(rec.value("flag_out", i), Some(Value::Boolean(false)));
    assert_eq!(
        rec.value("label_out", i),
        Some(Value::String("got b c".into()))
    );
    assert_eq!(
        rec.value("resourceText", 0),
        Some(Value::String("probe resource line 1".into()))
    );
    assert_eq!(rec.value("counter", 10), Some(Value::Integer(10)));
    // The CSV keeps each type.
    let out = scratch_dir("harness").join("typed.csv");
    rec.write_csv(&out).unwrap();
    let text = std::fs::read_to_string(&out).unwrap();
    assert!(
        text.lines()
            .nth(6)
            .unwrap()
            .ends_with(",4,2,0,got b c,probe resource line 1"),
        "{text}"
    );

    // fmpy's simulate_fmu with the same (numeric) inputs: the same values.
    let input = scratch_dir("harness").join("typed_in.csv");
    std::fs::write(&input, typed_inputs(false)).unwrap();
    let fmpy_out = scratch_dir("harness").join("typed_fmpy.csv");
    run_command(
        Command::new(python())
            .arg(python_script("fmpy_simulate.py"))
            .arg(probe_fmu())
            .arg(&input)
            .arg(&fmpy_out)
            .arg("1.0")
            .arg("0.1")
            .arg(TYPED_OUTPUTS[..5].join(","))
            .arg("gain=2.0"),
    );
    let numeric = fmi_master::InputTable::from_csv(&typed_inputs(false), &fmu.description).unwrap();
    let mut inst = fmi_master::Instance::new(&fmu, "probe", false).unwrap();
    let ours = Experiment::new(1.0, 0.1)
        .parameter("gain", Value::Real(2.0))
        .outputs(&TYPED_OUTPUTS[..5])
        .run_table(&mut inst, &numeric)
        .unwrap();
    let rows = rows(&std::fs::read_to_string(&fmpy_out).unwrap());
    assert_eq!(rows.len(), ours.time.len());
    for (k, name) in TYPED_OUTPUTS[..5].iter().enumerate() {
        let mine = ours.column(name).unwrap();
        let col: Vec<f64> = rows.iter().map(|r| r[k + 1]).collect();
        // Bit for bit: the Real input is interpolated with fmpy's weights.
        assert_eq!(&col[..], mine, "{name}: fmpy {col:?}, ours {mine:?}");
    }
}

#[test]
fn connections_of_every_type_carry_their_values() {
    let fmu = probe();
    let mut sys = fmi_master::System::new();
    for name in ["a", "b"] {
        sys.add(name, fmi_master::Instance::new(&fmu, name, false).unwrap())
            .unwrap();
    }
    sys.parameter("a", "n_in", Value::Integer(3)).unwrap();
    sys.parameter("a", "mode_in", Value::Integer(2)).unwrap();
    sys.parameter("a", "flag_in", Value::Boolean(true)).unwrap();
    sys.parameter("a", "label_in", Value::String("x".into()))
        .unwrap();
    for (from, to) in [
        ("a.n_out", "b.n_in"),
        ("a.mode_out", "b.mode_in"),
        ("a.flag_out", "b.flag_in"),
        ("a.label_out", "b.label_in"),
        ("a.y", "b.u"),
    ] {
        sys.connect(from, to).unwrap();
    }
    let err = sys.connect("a.counter", "b.u").unwrap_err().to_string();
    assert!(err.contains("different types"), "{err}");
    for coupling in [
        fmi_master::Coupling::Propagating,
        fmi_master::Coupling::Plain,
        fmi_master::Coupling::PlainStepFirst,
    ] {
        sys.coupling = coupling;
        let rec = sys
            .run(
                0.0,
                0.5,
                0.1,
                &["b.n_out", "b.mode_out", "b.flag_out", "b.label_out"],
            )
            .unwrap();
        let last = rec.time.len() - 1;
        assert_eq!(
            rec.value("b.n_out", last),
            Some(Value::Integer(12)),
            "{coupling:?}"
        );
        assert_eq!(rec.value("b.mode_out", last), Some(Value::Integer(2)));
        assert_eq!(rec.value("b.flag_out", last), Some(Value::Boolean(true)));
        assert_eq!(
            rec.value("b.label_out", last),
            Some(Value::String("got got x".into()))
        );
    }
}

/// The probe with its model description edited by `edit` (old, new).
fn probe_with(tag: &str, edit: (&str, &str)) -> std::path::PathBuf {
    let src = probe_fmu();
    let mut zin = zip::ZipArchive::new(std::fs::File::open(&src).unwrap()).unwrap();
    let out = scratch_dir("harness").join(format!("probe_{tag}.fmu"));
    let mut entries = Vec::new();
    for i in 0..zin.len() {
        let mut f = zin.by_index(i).unwrap();
        let name = f.name().to_owned();
        let mut bytes = Vec::new();
        std::io::Read::read_to_end(&mut f, &mut bytes).unwrap();
        if name == "modelDescription.xml" {
            let xml = String::from_utf8(bytes).unwrap();
            assert!(
                xml.contains(edit.0),
                "{tag}: {} not in the description",
                edit.0
            );
            bytes = xml.replacen(edit.0, edit.1, 1).into_bytes();
        }
        entries.push((name, bytes));
    }
    write_zip(&out, entries);
    out
}

#[test]
fn model_descriptions_are_validated_as_fmpy_does() {
    // The intact probe and every FMU of this project: no problems, here and in fmpy.
    assert_eq!(probe().problems, Vec::<String>::new());
    for f in xtask::FMUS {
        let fmu = Fmu::open(integration_tests::fmu_path(f.model_identifier)).unwrap();
        assert_eq!(fmu.problems, Vec::<String>::new(), "{}", f.model_identifier);
    }
    // (case, edit, what our check says, whether fmpy's validate flags it too: it does not check
    // that inputs have no initial attribute, which FMI 2.0's table 2.2.7 requires)
    let cases: [(&str, (&str, &str), &str, bool); 8] = [
        (
            "continuous_integer",
            (
                r#"name="counter" valueReference="0" causality="output" variability="discrete""#,
                r#"name="counter" valueReference="0" causality="output" variability="continuous""#,
            ),
            "cannot be continuous",
            true,
        ),
        (
            "input_initial",
            (
                r#"name="u" valueReference="1" causality="input" variability="continuous""#,
                r#"name="u" valueReference="1" causality="input" variability="continuous" initial="exact""#,
            ),
            "must have no initial attribute",
            false,
        ),
        (
            "parameter_without_start",
            (
                r#"initial="exact"><Real start="1"/>"#,
                r#"initial="exact"><Real/>"#,
            ),
            "needs a start value",
            true,
        ),
        (
            "calculated_with_start",
            (
                r#"initial="calculated" description="2 n_in"><Integer/>"#,
                r#"initial="calculated" description="2 n_in"><Integer start="3"/>"#,
            ),
            "start value is not allowed",
            true,
        ),
        (
            "missing_output",
            (r#"<Unknown index="3" dependencies=""/>"#, ""),
            "missing from ModelStructure/Outputs",
            true,
        ),
        (
            "index_out_of_range",
            (
                r#"<Unknown index="16" dependencies=""/>"#,
                r#"<Unknown index="16" dependencies="99"/>"#,
            ),
            "is not a variable index",
            true,
        ),
        (
            "enumeration_without_type",
            (
                r#"<Enumeration declaredType="Mode" start="1"/>"#,
                r#"<Enumeration start="1"/>"#,
            ),
            "needs a declaredType",
            true,
        ),
        (
            "causality_variability",
            (
                r#"name="gain" valueReference="3" causality="parameter" variability="fixed""#,
                r#"name="gain" valueReference="3" causality="parameter" variability="continuous""#,
            ),
            "does not allow variability continuous",
            true,
        ),
    ];
    for (tag, edit, expected, fmpy_flags) in cases {
        let path = probe_with(tag, edit);
        // Warned about, and opened where the master can still drive it.
        let found = match Fmu::open(&path) {
            Ok(f) => f.problems.join("; "),
            Err(e) => e.to_string(),
        };
        assert!(found.contains(expected), "{tag}: {found}");
        let refused = Fmu::open_with(&path, &std::env::temp_dir(), fmi_master::Validation::Refuse)
            .err()
            .map(|e| e.to_string())
            .unwrap_or_default();
        assert!(refused.contains(expected), "{tag}: {refused}");
        // fmpy's validate finds a problem in each too.
        let out = Command::new(python())
            .args(["-m", "fmpy.cli", "validate"])
            .arg(&path)
            .output()
            .unwrap();
        let text = String::from_utf8_lossy(&out.stdout);
        println!("{tag}: ours {found}; fmpy: {}", text.trim());
        let fmpy_found = !out.status.success() && text.contains("problem");
        assert_eq!(fmpy_found, fmpy_flags, "{tag}: fmpy {text}");
    }
}

#[test]
fn seatsim_simulate_runs_any_fmu_and_any_ssp_system() {
    let dir = scratch_dir("harness_cli");
    let input = dir.join("in.csv");
    std::fs::write(
        &input,
        "time,u,n_in,mode_in,flag_in,label_in\n0,0,1,1,false,a\n0.5,1,2,3,true,hello world\n",
    )
    .unwrap();
    let out = dir.join("probe.csv");
    let text = run_command(
        Command::new(integration_tests::seatsim())
            .arg("simulate")
            .arg(probe_fmu())
            .args(["--stop", "1", "--step", "0.3", "--set", "gain=2", "--input"])
            .arg(&input)
            .arg("--output")
            .arg(&out),
    );
    assert!(
        text.contains("5 rows") && text.contains("t = 0 .. 1"),
        "{text}"
    );
    let csv = std::fs::read_to_string(&out).unwrap();
    let lines: Vec<&str> = csv.lines().collect();
    assert_eq!(
        lines[0],
        "time,time_out,y,counter,n_out,mode_out,flag_out,label_out,resourceText"
    );
    // t = 0.9: the row at 0.5 held for the discrete inputs, u interpolated for y.
    assert!(
        lines[4].ends_with(",3,4,3,0,got hello world,probe resource line 1"),
        "{csv}"
    );
    assert!(lines[5].starts_with("1e0,1e0,"), "{csv}");
    // The DefaultExperiment (0 .. 2 s by 0.25) and an early end, with its reason.
    let text = run_command(
        Command::new(integration_tests::seatsim())
            .arg("simulate")
            .arg(probe_fmu())
            .args(["--set", "stopAfter=3", "--plain", "--output"])
            .arg(dir.join("stop.csv")),
    );
    assert!(
        text.contains("start 0, stop 2, step 0.25, plain")
            && text.contains("4 rows")
            && text.contains("ended early")
            && text.contains("terminateSimulation after 3 steps"),
        "{text}"
    );
    // A type error in --set names the variable and its type.
    let bad = Command::new(integration_tests::seatsim())
        .arg("simulate")
        .arg(probe_fmu())
        .args(["--set", "stopAfter=1.5"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&bad.stderr);
    assert!(!bad.status.success() && err.contains("stopAfter"), "{err}");
    // An SSP system, every output of every component recorded.
    integration_tests::fmu_path("Cabin");
    let ssp = xtask::default_out_dir().join("cabin-passive.ssp");
    let out = dir.join("cabin.csv");
    let text = run_command(
        Command::new(integration_tests::seatsim())
            .arg("simulate")
            .arg(&ssp)
            .args([
                "--stop",
                "1",
                "--step",
                "0.001",
                "--set",
                "seat.bodyMass=98",
                "--output",
            ])
            .arg(&out),
    );
    assert!(
        text.contains("cabin_passive_seat") && text.contains("1001 rows"),
        "{text}"
    );
    let header = std::fs::read_to_string(&out)
        .unwrap()
        .lines()
        .next()
        .unwrap()
        .to_owned();
    for col in [
        "floor.a_s",
        "cab.q_s",
        "cab.delta_m",
        "seat.F_base",
        "seat.a_1",
    ] {
        assert!(header.split(',').any(|c| c == col), "{col} in {header}");
    }
}

#[test]
fn a_generic_ssp_file_with_inline_bindings_an_ssv_and_typed_connections_runs() {
    // Two probes: a's Integer, Enumeration, Boolean and String outputs drive b's inputs; a's
    // inputs come from an inline binding at the component, b's gain from an .ssv file bound
    // at system level.
    let ssd = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon"
    xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription"
    xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues"
    version="1.0" name="typed_probes">
  <ssd:System name="root">
    <ssd:ParameterBindings>
      <ssd:ParameterBinding type="application/x-ssp-parameter-set" source="resources/b.ssv"/>
    </ssd:ParameterBindings>
    <ssd:Elements>
      <ssd:Component name="a" type="application/x-fmu-sharedlibrary" source="resources/HarnessProbe.fmu">
        <ssd:Connectors>
          <ssd:Connector name="n_out" kind="output"><ssc:Integer/></ssd:Connector>
          <ssd:Connector name="mode_out" kind="output"><ssc:Enumeration name="Mode"/></ssd:Connector>
          <ssd:Connector name="flag_out" kind="output"><ssc:Boolean/></ssd:Connector>
          <ssd:Connector name="label_out" kind="output"><ssc:String/></ssd:Connector>
          <ssd:Connector name="time_out" kind="output"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
        <ssd:ParameterBindings>
          <ssd:ParameterBinding>
            <ssd:ParameterValues>
              <ssv:ParameterSet version="1.0" name="a">
                <ssv:Parameters>
                  <ssv:Parameter name="n_in"><ssv:Integer value="5"/></ssv:Parameter>
                  <ssv:Parameter name="mode_in"><ssv:Integer value="3"/></ssv:Parameter>
                  <ssv:Parameter name="flag_in"><ssv:Boolean value="false"/></ssv:Parameter>
                  <ssv:Parameter name="label_in"><ssv:String value="ssp"/></ssv:Parameter>
                </ssv:Parameters>
              </ssv:ParameterSet>
            </ssd:ParameterValues>
          </ssd:ParameterBinding>
        </ssd:ParameterBindings>
      </ssd:Component>
      <ssd:Component name="b" type="application/x-fmu-sharedlibrary" source="resources/HarnessProbe.fmu">
        <ssd:Connectors>
          <ssd:Connector name="n_in" kind="input"><ssc:Integer/></ssd:Connector>
          <ssd:Connector name="mode_in" kind="input"><ssc:Enumeration name="Mode"/></ssd:Connector>
          <ssd:Connector name="flag_in" kind="input"><ssc:Boolean/></ssd:Connector>
          <ssd:Connector name="label_in" kind="input"><ssc:String/></ssd:Connector>
          <ssd:Connector name="u" kind="input"><ssc:Real/></ssd:Connector>
        </ssd:Connectors>
      </ssd:Component>
    </ssd:Elements>
    <ssd:Connections>
      <ssd:Connection startElement="a" startConnector="n_out" endElement="b" endConnector="n_in"/>
      <ssd:Connection startElement="a" startConnector="mode_out" endElement="b" endConnector="mode_in"/>
      <ssd:Connection startElement="a" startConnector="flag_out" endElement="b" endConnector="flag_in"/>
      <ssd:Connection startElement="a" startConnector="label_out" endElement="b" endConnector="label_in"/>
      <ssd:Connection startElement="a" startConnector="time_out" endElement="b" endConnector="u"/>
    </ssd:Connections>
  </ssd:System>
  <ssd:DefaultExperiment startTime="0" stopTime="1"/>
</ssd:SystemStructureDescription>
"#;
    let ssv = r#"<?xml version="1.0" encoding="UTF-8"?>
<ssv:ParameterSet xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="b">
  <ssv:Parameters>
    <ssv:Parameter name="b.gain"><ssv:Real value="3"/></ssv:Parameter>
  </ssv:Parameters>
</ssv:ParameterSet>
"#;
    let path = scratch_dir("harness").join("typed_probes.ssp");
    write_zip(
        &path,
        [
            ("SystemStructure.ssd", ssd.as_bytes().to_vec()),
            ("resources/b.ssv", ssv.as_bytes().to_vec()),
            (
                "resources/HarnessProbe.fmu",
                std::fs::read(probe_fmu()).unwrap(),
            ),
        ],
    );
    let mut ssp = fmi_master::SspSystem::open(&path).unwrap();
    assert_eq!(ssp.experiment.stop_time, Some(1.0));
    let rec = ssp
        .system
        .run(
            0.0,
            1.0,
            0.25,
            &["b.n_out", "b.mode_out", "b.flag_out", "b.label_out", "b.y"],
        )
        .unwrap();
    let last = rec.time.len() - 1;
    assert_eq!(rec.value("b.n_out", last), Some(Value::Integer(20)));
    assert_eq!(rec.value("b.mode_out", last), Some(Value::Integer(3)));
    assert_eq!(rec.value("b.flag_out", last), Some(Value::Boolean(false)));
    assert_eq!(
        rec.value("b.label_out", last),
        Some(Value::String("got got ssp".into()))
    );
    // y' = 3 u with u = a's time, held over each step: 3 * 0.25 * (0 + 0.25 + 0.5 + 0.75).
    assert_eq!(rec.value("b.y", last), Some(Value::Real(1.125)));
    // And on the command line, every output of both.
    let out = scratch_dir("harness").join("typed_probes.csv");
    let text = run_command(
        Command::new(integration_tests::seatsim())
            .arg("simulate")
            .arg(&path)
            .args(["--step", "0.25", "--output"])
            .arg(&out),
    );
    assert!(
        text.contains("system typed_probes") && text.contains("5 rows"),
        "{text}"
    );
    let csv = std::fs::read_to_string(&out).unwrap();
    assert!(
        csv.lines().last().unwrap().contains(",got got ssp,"),
        "{csv}"
    );
}

#[test]
fn an_fmu_with_one_step_size_does_not_get_a_shortened_last_step() {
    let path = probe_with(
        "fixed_step",
        (
            r#"canHandleVariableCommunicationStepSize="true""#,
            r#"canHandleVariableCommunicationStepSize="false""#,
        ),
    );
    let fmu = Fmu::open(&path).unwrap();
    let run = |step: f64| {
        let mut inst = fmi_master::Instance::new(&fmu, "probe", false).unwrap();
        Experiment::new(1.0, step)
            .outputs(&["time_out"])
            .run(&mut inst, |_, _, _| {})
            .unwrap()
    };
    let rec = run(0.3);
    assert_eq!(rec.time.len(), 4);
    assert!((rec.time[3] - 0.9).abs() < 1e-12);
    let reason = rec.ended.expect("said why it stopped at 0.9").reason;
    assert!(
        reason.contains("canHandleVariableCommunicationStepSize"),
        "{reason}"
    );
    // A stop time the step divides is reached as usual.
    let rec = run(0.25);
    assert_eq!(*rec.time.last().unwrap(), 1.0);
    assert!(rec.ended.is_none());
}
