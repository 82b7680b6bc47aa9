//! Speed of each FMU's fmi2DoStep, of the three closed loops (Rust master, and fmpy through
//! `examples/fmpy_seat.py`, in the same run), and the wall time of `seatsim table1`.
//! `cargo bench -p integration-tests` (a bench binary: measured, never asserted). Every figure
//! is the best of several repetitions, so that a busy machine shows less.

use std::process::{Command, Stdio};
use std::time::Instant;

use fmi_master::{Instance, SspArchive, Value};
use integration_tests::{fmpy_seat_example, fmu_path, instance, open, seatsim};

const KINDS: [&str; 3] = ["passive", "semi-active", "active"];

fn best_of(reps: usize, mut f: impl FnMut() -> f64) -> f64 {
    (0..reps).map(|_| f()).fold(f64::INFINITY, f64::min)
}

/// Seconds per fmi2DoStep of 1 ms, with `inputs` set (one fmi2SetReal) before each step.
fn step_cost(id: &str, inputs: &[&str], parameters: &[(&str, Value)]) -> f64 {
    let fmu = open(id);
    best_of(5, || {
        let mut inst: Instance = instance(&fmu, "bench");
        inst.setup_experiment(0.0, None).unwrap();
        inst.enter_initialization_mode().unwrap();
        for (name, value) in parameters {
            inst.set_by_name(name, value).unwrap();
        }
        if id == "ActiveController" {
            inst.set_by_name("p_as", &Value::Real(2.8e5)).unwrap();
        }
        inst.exit_initialization_mode().unwrap();
        let vrs: Vec<u32> = inputs
            .iter()
            .map(|n| inst.description().variable(n).unwrap().value_reference)
            .collect();
        let mut u = vec![0.0; vrs.len()];
        let n = 20_000;
        let start = Instant::now();
        for k in 0..n {
            let t = k as f64 * 1e-3;
            if !vrs.is_empty() {
                // A floor moving at 1.1 Hz, 10 mm: q_s and v_s consistent.
                let w = 7.0;
                for (i, x) in u.iter_mut().enumerate() {
                    *x = 1e-2
                        * if i % 2 == 0 {
                            (w * t).sin()
                        } else {
                            w * (w * t).cos()
                        };
                }
                inst.set_real(&vrs, &u).unwrap();
            }
            inst.do_step(t, 1e-3).unwrap();
        }
        start.elapsed().as_secs_f64() / n as f64
    })
}

/// Seconds per fmi2GetReal, fmi2SetReal and fmi2SetRealInputDerivatives of two values.
fn call_costs() -> Vec<(&'static str, f64)> {
    let fmu = open("SeatPlant");
    let mut inst: Instance = instance(&fmu, "calls");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.exit_initialization_mode().unwrap();
    let vr = |n: &str| inst.description().variable(n).unwrap().value_reference;
    let (inputs, outputs) = ([vr("q_s"), vr("v_s")], [vr("a_1"), vr("r")]);
    let n = 100_000;
    let mut y = [0.0; 2];
    let mut time = |f: &mut dyn FnMut(&mut Instance)| {
        best_of(5, || {
            let start = Instant::now();
            for _ in 0..n {
                f(&mut inst);
            }
            start.elapsed().as_secs_f64() / n as f64
        })
    };
    vec![
        (
            "fmi2GetReal",
            time(&mut |i| i.get_real(&outputs, &mut y).unwrap()),
        ),
        (
            "fmi2SetReal",
            time(&mut |i| i.set_real(&inputs, &[1e-3, 0.0]).unwrap()),
        ),
        (
            "fmi2SetRealInputDerivatives",
            time(&mut |i| {
                i.set_real_input_derivatives(&inputs, &[1, 1], &[0.0, 0.0])
                    .unwrap()
            }),
        ),
    ]
}

/// Wall seconds of one closed loop, EM5, 75 kg, `stop` s at 1 ms (best of three).
fn rust_loop(archive: &SspArchive, stop: f64, seat: &[(&str, Value)]) -> f64 {
    best_of(3, || {
        let mut ssp = archive.instantiate().unwrap();
        for (name, value) in seat {
            ssp.system.parameter("seat", name, value.clone()).unwrap();
        }
        let start = Instant::now();
        ssp.system
            .run(0.0, stop, 1e-3, &["floor.a_s", "seat.a_1", "seat.r"])
            .unwrap();
        start.elapsed().as_secs_f64()
    })
}

/// Wall seconds of `examples/fmpy_seat.py` for `stop` simulated seconds.
fn fmpy_loop(kind: &str, stop: f64) -> f64 {
    let ssp = xtask::default_out_dir().join(format!("{kind}.ssp"));
    best_of(2, || {
        let start = Instant::now();
        let status = fmpy_seat_example()
            .args(["--kind", kind, "--stop", &stop.to_string()])
            .arg("--ssp")
            .arg(&ssp)
            .stdout(Stdio::null())
            .status()
            .unwrap();
        assert!(status.success(), "fmpy_seat.py failed");
        start.elapsed().as_secs_f64()
    })
}

fn main() {
    let host = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|c| {
            c.lines()
                .find(|l| l.starts_with("model name"))
                .map(|l| l.split(':').nth(1).unwrap_or("").trim().to_owned())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    println!(
        "machine: {host}, {} cores",
        std::thread::available_parallelism()
            .map(|n| n.get())
            .unwrap_or(1)
    );
    fmu_path("SeatPlant");

    println!("\nfmi2DoStep at a 1 ms communication step (best of 5 x 20 000 steps):");
    let fixed = [("internalStep", Value::Real(1e-4))];
    for (id, inputs, parameters, label) in [
        ("SeatExcitation", &[][..], &[][..], ""),
        (
            "SeatPlant",
            &["q_s", "v_s"][..],
            &[][..],
            " (internalStep = 0, automatic)",
        ),
        (
            "SeatPlant",
            &["q_s", "v_s"][..],
            &fixed[..],
            " (internalStep = 1e-4 s)",
        ),
        (
            "SemiActiveController",
            &["r", "r_dot", "v_1", "a_1"][..],
            &[][..],
            "",
        ),
        (
            "ActiveController",
            &["r", "r_dot", "v_1", "a_1"][..],
            &[][..],
            "",
        ),
    ] {
        println!(
            "  {:<44} {:>8.3} us",
            format!("{id}{label}"),
            1e6 * step_cost(id, inputs, parameters)
        );
    }

    println!(
        "\nFMI call cost on SeatPlant in step mode, two values each (best of 5 x 100 000 calls):"
    );
    for (what, cost) in call_costs() {
        println!("  {what:<44} {:>8.3} us", 1e6 * cost);
    }

    let stop = 60.0;
    println!(
        "\nclosed loop from the SSP files, EM5, 75 kg, {stop} s at 1 ms, one thread (best of 3), \
         and the same loop in fmpy (examples/fmpy_seat.py, best of 2, its start-up subtracted):"
    );
    println!(
        "  {:<12} {:>12} {:>12} {:>14} {:>14} {:>12}",
        "seat", "sim s / s", "us / step", "1e-4 s fixed", "fmpy sim s/s", "vs fmpy"
    );
    for kind in KINDS {
        let archive =
            SspArchive::open(xtask::default_out_dir().join(format!("{kind}.ssp"))).unwrap();
        let wall = rust_loop(&archive, stop, &[]);
        let wall_fixed = rust_loop(&archive, stop, &fixed);
        let fmpy = fmpy_loop(kind, stop) - fmpy_loop(kind, 1.0);
        let fmpy_rate = (stop - 1.0) / fmpy;
        println!(
            "  {kind:<12} {:>12.0} {:>12.3} {:>14.0} {:>14.1} {:>11.0}x",
            stop / wall,
            1e6 * wall / (stop * 1e3),
            stop / wall_fixed,
            fmpy_rate,
            (stop / wall) / fmpy_rate
        );
    }

    let out = integration_tests::scratch_dir("bench");
    let wall = best_of(2, || {
        let start = Instant::now();
        let status = Command::new(seatsim())
            .arg("table1")
            .arg("--fmu-dir")
            .arg(xtask::default_out_dir())
            .arg("--out")
            .arg(&out)
            .arg("--threads")
            .arg("2")
            .stdout(Stdio::null())
            .status()
            .unwrap();
        assert!(status.success());
        start.elapsed().as_secs_f64()
    });
    println!("\nseatsim table1 (18 runs x 362 s, 2 threads, best of 2): {wall:.2} s wall");
}
