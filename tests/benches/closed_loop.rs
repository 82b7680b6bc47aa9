//! Speed of the closed loops and of each FMU's fmi2DoStep, and the wall time of `table1`.
//! `cargo bench -p integration-tests` (a bench binary: measured, never asserted).

use std::process::Command;
use std::time::Instant;

use fmi_master::{Instance, SspSystem};
use integration_tests::{fmu_path, instance, open, seatsim};

fn step_cost(id: &str, inputs: &[&str]) -> f64 {
    let fmu = open(id);
    let mut inst: Instance = instance(&fmu, "bench");
    inst.setup_experiment(0.0, None).unwrap();
    inst.enter_initialization_mode().unwrap();
    if id == "ActiveController" {
        inst.set_by_name("p_as", &fmi_master::Value::Real(2.8e5))
            .unwrap();
    }
    inst.exit_initialization_mode().unwrap();
    let vrs: Vec<u32> = inputs
        .iter()
        .map(|n| inst.description().variable(n).unwrap().value_reference)
        .collect();
    let n = 20_000;
    let start = Instant::now();
    for k in 0..n {
        let t = k as f64 * 1e-3;
        if !vrs.is_empty() {
            let u: Vec<f64> = vrs.iter().map(|_| 1e-3 * (7.0 * t).sin()).collect();
            inst.set_real(&vrs, &u).unwrap();
        }
        inst.do_step(t, 1e-3).unwrap();
    }
    start.elapsed().as_secs_f64() / n as f64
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
    println!("\nfmi2DoStep at a 1 ms communication step (20 000 steps):");
    for (id, inputs) in [
        ("SeatExcitation", &[][..]),
        ("SeatPlant", &["q_s", "v_s"][..]),
        ("SemiActiveController", &["r", "r_dot", "v_1", "a_1"][..]),
        ("ActiveController", &["r", "r_dot", "v_1", "a_1"][..]),
    ] {
        println!(
            "  {id:<22} {:>8.2} us per step",
            1e6 * step_cost(id, inputs)
        );
    }
    println!("\nclosed loop from the SSP files, EM5, 75 kg, 60 s at 1 ms, one thread:");
    for kind in ["passive", "semi-active", "active"] {
        let mut ssp =
            SspSystem::open(xtask::default_out_dir().join(format!("{kind}.ssp"))).unwrap();
        let start = Instant::now();
        ssp.system.run(0.0, 60.0, 1e-3, &["seat.a_1"]).unwrap();
        let wall = start.elapsed().as_secs_f64();
        println!(
            "  {kind:<12} {:>7.1} simulated s per wall s ({wall:.2} s)",
            60.0 / wall
        );
    }
    let out = integration_tests::scratch_dir("bench");
    let start = Instant::now();
    let status = Command::new(seatsim())
        .arg("table1")
        .arg("--fmu-dir")
        .arg(xtask::default_out_dir())
        .arg("--out")
        .arg(&out)
        .stdout(std::process::Stdio::null())
        .status()
        .unwrap();
    assert!(status.success());
    println!(
        "\nseatsim table1 (18 runs x 362 s, all cores): {:.1} s wall",
        start.elapsed().as_secs_f64()
    );
}
