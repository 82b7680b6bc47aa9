//! The SeatExcitation FMU: independence of the communication steps, FMU state, output
//! derivatives, agreement with the CSV command and with fmpy, and driving SeatPlant.

use std::process::Command;

use fmi_master::{Instance, System, Value};
use integration_tests::{
    fmu_path, instance, open, python, python_script, run_command, scratch_dir, seatsim,
};

fn vrs(inst: &Instance, names: &[&str]) -> Vec<u32> {
    names
        .iter()
        .map(|n| inst.description().variable(n).unwrap().value_reference)
        .collect()
}

/// Steps an initialized excitation through `times` and returns (t, q, v, a) at each.
fn run(times: &[f64], class: i32, seed: i32) -> Vec<[f64; 4]> {
    let fmu = open("SeatExcitation");
    let mut inst = instance(&fmu, "exc");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_by_name("spectralClass", &Value::Integer(class))
        .unwrap();
    inst.set_by_name("seed", &Value::Integer(seed)).unwrap();
    inst.exit_initialization_mode().unwrap();
    let out = vrs(&inst, &["q_s", "v_s", "a_s"]);
    let mut y = [0.0; 3];
    let mut rec = Vec::with_capacity(times.len());
    inst.get_real(&out, &mut y).unwrap();
    rec.push([0.0, y[0], y[1], y[2]]);
    for w in times.windows(2) {
        inst.do_step(w[0], w[1] - w[0]).unwrap();
        inst.get_real(&out, &mut y).unwrap();
        rec.push([w[1], y[0], y[1], y[2]]);
    }
    rec
}

fn close(x: f64, y: f64) -> bool {
    (x - y).abs() <= 1e-12 * x.abs().max(y.abs())
}

#[test]
fn values_do_not_depend_on_the_communication_steps() {
    let grid = |h: f64, n: usize| (0..=n).map(|k| k as f64 * h).collect::<Vec<_>>();
    let ms = run(&grid(1e-3, 10_000), 5, 3);
    let odd = run(&grid(3.7e-4, 27_027), 5, 3);
    let mut t = 0.0;
    let mut irregular = vec![0.0];
    for i in 0u64.. {
        t += 1e-4 * (1 + i * 7919 % 70) as f64;
        if t > 10.0 {
            break;
        }
        irregular.push(t);
    }
    let irr = run(&irregular, 5, 3);
    let mut shared = 0;
    for k in (0..=10_000).step_by(37) {
        let (a, b) = (ms[k], odd[k / 37 * 100]);
        assert!((a[0] - b[0]).abs() < 1e-12);
        for i in 1..4 {
            assert!(close(a[i], b[i]), "t = {}: {a:?} vs {b:?}", a[0]);
        }
        shared += 1;
    }
    for r in &irr {
        let k = (r[0] * 1e3).round();
        if (r[0] * 1e3 - k).abs() < 1e-9 {
            let a = ms[k as usize];
            for i in 1..4 {
                assert!(close(a[i], r[i]), "t = {}: {a:?} vs {r:?}", r[0]);
            }
            shared += 1;
        }
    }
    assert!(shared > 350, "{shared} shared instants");
    assert_eq!(
        run(&grid(1e-3, 2000), 5, 3),
        ms[..=2000].to_vec(),
        "same seed, same bits"
    );
    assert_ne!(run(&grid(1e-3, 10), 5, 4), ms[..=10].to_vec());
}

#[test]
fn fmu_state_and_output_derivatives() {
    let fmu = open("SeatExcitation");
    let mut inst = instance(&fmu, "state");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_by_name("spectralClass", &Value::Integer(6))
        .unwrap();
    inst.exit_initialization_mode().unwrap();
    let out = vrs(&inst, &["q_s", "v_s", "a_s"]);
    let steps = |inst: &mut Instance, from: usize, n: usize| {
        let mut rec = Vec::new();
        let mut y = [0.0; 3];
        for k in from..from + n {
            let t = k as f64 * 1e-3;
            inst.do_step(t, (k + 1) as f64 * 1e-3 - t).unwrap();
            inst.get_real(&out, &mut y).unwrap();
            rec.push(y);
        }
        rec
    };
    steps(&mut inst, 0, 1234);
    let s = inst.get_state().unwrap();
    let reference = steps(&mut inst, 1234, 800);
    inst.set_state(&s).unwrap();
    assert_eq!(steps(&mut inst, 1234, 800), reference);
    let bytes = inst.serialize_state(&s).unwrap();
    let mut other = instance(&fmu, "other");
    let restored = other.deserialize_state(&bytes).unwrap();
    other.set_state(&restored).unwrap();
    assert_eq!(steps(&mut other, 1234, 800), reference);
    // Output derivatives: dq/dt = v, dv/dt = a, and da/dt by a central difference.
    let mut d = [0.0; 3];
    let mut y = [0.0; 3];
    other.get_real(&out, &mut y).unwrap();
    other
        .get_real_output_derivatives(&out, &[1, 1, 1], &mut d)
        .unwrap();
    assert_eq!((d[0], d[1]), (y[1], y[2]));
    assert!(d[2].is_finite() && d[2] != 0.0);
    let e = other.get_real_output_derivatives(&out[..1], &[2], &mut d[..1]);
    assert!(e
        .unwrap_err()
        .to_string()
        .contains("order 2 of q_s is not available"));
}

fn read_csv(path: &std::path::Path) -> (Vec<String>, Vec<Vec<f64>>) {
    let mut r = csv::Reader::from_path(path).unwrap();
    let names: Vec<String> = r.headers().unwrap().iter().map(|s| s.to_owned()).collect();
    let mut cols = vec![Vec::new(); names.len()];
    for row in r.records() {
        for (c, v) in cols.iter_mut().zip(row.unwrap().iter()) {
            c.push(v.parse::<f64>().unwrap());
        }
    }
    (names, cols)
}

#[test]
fn the_csv_command_fmpy_and_the_fmu_give_the_same_signal() {
    let dir = scratch_dir("excitation");
    let csv_path = dir.join("em6.csv");
    run_command(
        Command::new(seatsim())
            .args([
                "excitation",
                "--class",
                "6",
                "--seed",
                "9",
                "--duration",
                "5",
                "--step",
                "0.001",
                "--out",
            ])
            .arg(&csv_path),
    );
    let (names, cli) = read_csv(&csv_path);
    assert_eq!(names, ["time", "q_s", "v_s", "a_s"]);
    assert_eq!(cli[0].len(), 5001);
    let fmpy_out = dir.join("fmpy.csv");
    run_command(
        Command::new(python())
            .arg(python_script("fmpy_simulate.py"))
            .arg(fmu_path("SeatExcitation"))
            .arg("-")
            .arg(&fmpy_out)
            .args(["5.0", "0.001", "q_s,v_s,a_s", "spectralClass=6", "seed=9"]),
    );
    let (fnames, fm) = read_csv(&fmpy_out);
    assert_eq!(fnames, names);
    let ours = run(
        &(0..=5000).map(|k| k as f64 * 1e-3).collect::<Vec<_>>(),
        6,
        9,
    );
    for k in 0..=5000 {
        for i in 1..4 {
            assert!(
                close(cli[i][k], fm[i][k]),
                "CLI vs fmpy, {} at t = {}",
                names[i],
                cli[0][k]
            );
            assert!(
                close(cli[i][k], ours[k][i]),
                "CLI vs master, {} at t = {}",
                names[i],
                cli[0][k]
            );
        }
    }
    // A class that does not exist is refused with a message that says what to give.
    let out = Command::new(seatsim())
        .args(["excitation", "--class", "12"])
        .output()
        .unwrap();
    assert!(!out.status.success());
    assert!(String::from_utf8_lossy(&out.stderr).contains("\"12\" is not EM1..EM9 (give EM5 or 5)"));
}

#[test]
fn seat_excitation_drives_seat_plant_for_60_s_of_em5() {
    let mut sys = System::new();
    sys.add("floor", instance(&open("SeatExcitation"), "floor"))
        .unwrap();
    sys.add("seat", instance(&open("SeatPlant"), "seat"))
        .unwrap();
    sys.parameter("floor", "spectralClass", Value::Integer(5))
        .unwrap();
    sys.parameter("floor", "seed", Value::Integer(1)).unwrap();
    sys.parameter("seat", "bodyMass", Value::Real(55.0))
        .unwrap();
    sys.connect("floor.q_s", "seat.q_s").unwrap();
    sys.connect("floor.v_s", "seat.v_s").unwrap();
    let run = |sys: &mut System| {
        sys.run(
            0.0,
            60.0,
            1e-3,
            &["floor.a_s", "seat.a_1", "seat.r", "seat.p_as"],
        )
        .unwrap()
    };
    let rec = run(&mut sys);
    let path = scratch_dir("excitation").join("passive_em5_55kg.csv");
    rec.write_csv(&path).unwrap();
    assert!(std::fs::metadata(&path).unwrap().len() > 1_000_000);
    let rms = |x: &[f64]| (x.iter().map(|a| a * a).sum::<f64>() / x.len() as f64).sqrt();
    let (floor, seat) = (
        rms(rec.column("floor.a_s").unwrap()),
        rms(rec.column("seat.a_1").unwrap()),
    );
    let r = rec.column("seat.r").unwrap();
    let stroke =
        r.iter().cloned().fold(f64::MIN, f64::max) - r.iter().cloned().fold(f64::MAX, f64::min);
    println!(
        "passive seat, EM5, 55 kg, 60 s: TFE {:.3}, s_tz {:.1} mm",
        seat / floor,
        1e3 * stroke
    );
    assert!(rec.columns.iter().all(|c| c.iter().all(|x| x.is_finite())));
    // Wired by hand on the FMUs' defaults, it is the packaged passive system (whose parameter
    // set is the calibrated passive seat, SeatPlant's defaults) sample by sample.
    let mut ssp = integration_tests::open_ssp("passive");
    ssp.system
        .parameter("seat", "bodyMass", Value::Real(55.0))
        .unwrap();
    let packaged = run(&mut ssp.system);
    assert_eq!(packaged.time, rec.time);
    assert!(
        packaged.columns == rec.columns,
        "the wiring differs from passive.ssp"
    );
    // Wiring errors are caught when the system is built.
    let e = sys
        .connect("seat.a_1", "floor.q_s")
        .unwrap_err()
        .to_string();
    assert!(e.contains("is not an input: it is a Real output"), "{e}");
    assert!(sys
        .connect("floor.q_s", "seat.q_s")
        .unwrap_err()
        .to_string()
        .contains("connected twice"));
}

#[test]
fn the_fmpy_wiring_example_matches_the_rust_system() {
    let dir = scratch_dir("excitation");
    let out = dir.join("fmpy_wired.csv");
    let printed = run_command(
        integration_tests::fmpy_seat_example()
            .args([
                "--fmu-defaults",
                "--class",
                "5",
                "--seed",
                "2",
                "--mass",
                "98",
                "--stop",
                "5",
                "--out",
            ])
            .arg(&out),
    );
    assert!(printed.contains("TFE_z"), "{printed}");
    let (_, theirs) = read_csv(&out);
    let mut sys = System::new();
    sys.add("floor", instance(&open("SeatExcitation"), "floor"))
        .unwrap();
    sys.add("seat", instance(&open("SeatPlant"), "seat"))
        .unwrap();
    sys.parameter("floor", "seed", Value::Integer(2)).unwrap();
    sys.parameter("seat", "bodyMass", Value::Real(98.0))
        .unwrap();
    sys.connect("floor.q_s", "seat.q_s").unwrap();
    sys.connect("floor.v_s", "seat.v_s").unwrap();
    let ours = sys
        .run(0.0, 5.0, 1e-3, &["floor.a_s", "seat.a_1", "seat.r"])
        .unwrap();
    // A whole run each (5001 samples, t = 0 .. 5): a truncated one must not pass the zip.
    assert_eq!(ours.time.len(), 5001);
    assert_eq!(
        theirs[0].len(),
        ours.time.len(),
        "fmpy's loop wrote another length"
    );
    for (a, b) in theirs[0].iter().zip(&ours.time) {
        assert!((a - b).abs() < 1e-9, "time {a} vs {b}");
    }
    for (i, name) in ["floor.a_s", "seat.a_1", "seat.r"].iter().enumerate() {
        let mine = ours.column(name).unwrap();
        assert_eq!(theirs[i + 1].len(), mine.len(), "{name}");
        let scale = mine.iter().fold(0.0f64, |m, x| m.max(x.abs()));
        let worst = mine
            .iter()
            .zip(&theirs[i + 1])
            .map(|(a, b)| (a - b).abs())
            .fold(0.0, f64::max);
        assert!(
            worst <= 1e-9 * scale,
            "{name}: fmpy loop and System differ by {worst}"
        );
    }
}
