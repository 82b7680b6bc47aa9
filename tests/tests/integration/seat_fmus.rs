//! The seat FMUs (PassiveSeat, SemiActiveSeat, ActiveSeat): plant and controller in one FMU.
//! At the controller's sample time they compute what the kind's .ssp system computes in our
//! master, to the bit, under every coupling; their start values are the calibrated sets; a
//! longer communication step keeps the controller at its rate.

use fmi_master::{Causality, Coupling, System, Value};
use integration_tests::{fmu_path, instance, open, open_ssp, settled_criteria, KINDS};

/// The seat FMU of a kind.
pub fn seat_fmu(kind: &str) -> &'static str {
    match kind {
        "passive" => "PassiveSeat",
        "semi-active" => "SemiActiveSeat",
        "active" => "ActiveSeat",
        other => panic!("unknown seat kind {other}"),
    }
}

/// The controller's outputs a seat FMU also has.
fn control_outputs(kind: &str) -> &'static [&'static str] {
    match kind {
        "passive" => &[],
        "semi-active" => &["u_mr", "F_az", "i_mr_ref"],
        _ => &["u_I", "u_E", "F_az", "A_I", "A_E", "p_ref"],
    }
}

/// The plant's outputs, as both record them.
const PLANT_OUTPUTS: &[&str] = &[
    "a_1", "v_1", "q_1", "r", "r_dot", "p_as", "F_s", "a_2", "a_3", "a_4", "a_5", "F_d", "F_sz",
    "E_mech", "F_base", "seatKind", "substeps",
];

/// The floor of the kind's .ssp system driving the kind's seat FMU, with the system's floor
/// parameters.
pub fn seat_fmu_system(kind: &str) -> System {
    let mut sys = System::new();
    sys.add("floor", instance(&open("SeatExcitation"), "floor"))
        .unwrap();
    sys.add("seat", instance(&open(seat_fmu(kind)), "seat"))
        .unwrap();
    let set = xtask::calibrated_parameters(kind).unwrap();
    for (path, value) in &set.parameters {
        if let Some(name) = path.strip_prefix("floor.") {
            sys.parameter("floor", name, value.clone()).unwrap();
        }
    }
    sys.connect("floor.q_s", "seat.q_s").unwrap();
    sys.connect("floor.v_s", "seat.v_s").unwrap();
    sys
}

fn columns(kind: &str, composite: bool) -> Vec<String> {
    let mut out = vec!["floor.a_s".to_owned()];
    out.extend(PLANT_OUTPUTS.iter().map(|o| format!("seat.{o}")));
    let control = if composite { "seat" } else { "control" };
    out.extend(
        control_outputs(kind)
            .iter()
            .map(|o| format!("{control}.{o}")),
    );
    out
}

#[test]
fn each_seat_fmu_computes_its_ssp_system_to_the_bit() {
    let mut compared = 0;
    for kind in KINDS {
        for coupling in Coupling::ALL {
            // At the sample time, half of it (the controller samples every other step), and
            // with another operator.
            for (step, mass) in [(1e-3, 75.0), (5e-4, 75.0), (1e-3, 98.0)] {
                if coupling != Coupling::Propagating && step != 1e-3 {
                    continue;
                }
                let stop = 10.0;
                let mut ssp = open_ssp(kind);
                ssp.system.coupling = coupling;
                ssp.system
                    .parameter("seat", "bodyMass", Value::Real(mass))
                    .unwrap();
                let names = columns(kind, false);
                let names: Vec<&str> = names.iter().map(String::as_str).collect();
                let system = ssp.system.run(0.0, stop, step, &names).unwrap();
                let mut one = seat_fmu_system(kind);
                one.coupling = coupling;
                one.parameter("seat", "bodyMass", Value::Real(mass))
                    .unwrap();
                let names = columns(kind, true);
                let names: Vec<&str> = names.iter().map(String::as_str).collect();
                let fmu = one.run(0.0, stop, step, &names).unwrap();
                assert_eq!(system.time, fmu.time);
                // fmpy's first step gives the controller zeros (p_as = 0: no valid sample)
                // where inside the FMU it samples the plant at rest: the active seat's first
                // sample differs (p_ref, and F_az's sign of zero), nothing after it.
                let first = if kind == "active" && coupling == Coupling::PlainStepFirst {
                    2
                } else {
                    0
                };
                for (k, name) in names.iter().enumerate() {
                    let (a, b) = (&system.columns[k], &fmu.columns[k]);
                    if let Some(i) = (first..a.len()).find(|&i| a[i].to_bits() != b[i].to_bits()) {
                        panic!(
                            "{kind}, {}, {step} s, {mass} kg: {name} differs at t = {}: system {} \
                             seat FMU {}",
                            coupling.name(),
                            system.time[i],
                            a[i],
                            b[i]
                        );
                    }
                }
                compared += 1;
            }
        }
    }
    assert_eq!(compared, 3 * 9);
}

#[test]
fn the_seat_fmus_start_values_are_the_calibrated_sets() {
    for kind in KINDS {
        let fmu = open(seat_fmu(kind));
        let d = &fmu.description;
        let start = |name: &str| {
            let v = d
                .variables
                .iter()
                .find(|v| v.name == name)
                .unwrap_or_else(|| panic!("{kind}: no {name}"));
            v.start
                .as_deref()
                .and_then(|s| s.parse::<f64>().ok())
                .unwrap_or_else(|| panic!("{kind}: {name} starts at {:?}", v.start))
        };
        let plant = open("SeatPlant");
        let default = |fmu: &fmi_master::Fmu, name: &str| {
            fmu.description
                .variables
                .iter()
                .find(|v| v.name == name)
                .filter(|v| v.ty == fmi_master::VarType::Real)
                .and_then(|v| v.start.as_deref()?.parse::<f64>().ok())
        };
        let set = xtask::calibrated_parameters(kind).unwrap();
        let value = |path: &str| {
            set.parameters
                .iter()
                .find(|(p, _)| p == path)
                .map(|(_, v)| match v {
                    Value::Real(x) => *x,
                    other => panic!("{path} = {other:?}"),
                })
        };
        let mut checked = 0;
        for (path, v) in &set.parameters {
            let Value::Real(x) = v else { continue };
            let Some((component, name)) = path.split_once('.') else {
                continue;
            };
            if component == "floor" || d.variables.iter().all(|v| v.name != name) {
                continue;
            }
            assert_eq!(start(name).to_bits(), x.to_bits(), "{kind}: {path}");
            checked += 1;
        }
        assert!(checked >= 10, "{kind}: {checked} calibrated values");
        // A parameter of the plant and the controller is one here: the system gives both the
        // same value (its set's, or the FMUs' equal defaults).
        if kind != "passive" {
            let control = open(match kind {
                "semi-active" => "SemiActiveController",
                _ => "ActiveController",
            });
            let mut shared = 0;
            for v in &control.description.variables {
                let name = v.name.as_str();
                if v.causality != Causality::Parameter
                    || default(&plant, name).is_none()
                    || name == "p_as0"
                {
                    continue;
                }
                let in_plant = value(&format!("seat.{name}")).or(default(&plant, name));
                let in_control = value(&format!("control.{name}")).or(default(&control, name));
                assert_eq!(
                    in_plant, in_control,
                    "{kind}: seat.{name} and control.{name}"
                );
                assert_eq!(Some(start(name)), in_plant, "{kind}: {name}");
                shared += 1;
            }
            assert!(shared >= 10, "{kind}: {shared} shared parameters");
        }
    }
}

#[test]
fn the_seat_fmus_wire_the_loop_as_the_ssp_files_do() {
    // Each controller input is the plant output of its name, and each controller output that
    // is a plant input drives it: the SSD connections, read from the files.
    for kind in ["semi-active", "active"] {
        let ssd = integration_tests::read(
            xtask::workspace_root()
                .join("ssp")
                .join(format!("{kind}.ssd")),
        );
        let attribute = |line: &str, name: &str| {
            let at = line.find(&format!(" {name}=\"")).expect(name) + name.len() + 3;
            line[at..at + line[at..].find('"').unwrap()].to_owned()
        };
        let mut wires: Vec<(String, String)> = ssd
            .lines()
            .filter(|l| l.contains("<ssd:Connection ") && !l.contains("startElement=\"floor\""))
            .map(|l| {
                (
                    format!(
                        "{}.{}",
                        attribute(l, "startElement"),
                        attribute(l, "startConnector")
                    ),
                    format!(
                        "{}.{}",
                        attribute(l, "endElement"),
                        attribute(l, "endConnector")
                    ),
                )
            })
            .collect();
        wires.sort();
        let control = open(match kind {
            "semi-active" => "SemiActiveController",
            _ => "ActiveController",
        });
        let plant = open("SeatPlant");
        let mut by_name: Vec<(String, String)> = Vec::new();
        for v in &control.description.variables {
            let in_plant = plant
                .description
                .variables
                .iter()
                .find(|p| p.name == v.name);
            match (v.causality, in_plant.map(|p| p.causality)) {
                (Causality::Input, Some(Causality::Output)) => {
                    by_name.push((format!("seat.{}", v.name), format!("control.{}", v.name)))
                }
                (Causality::Output, Some(Causality::Input)) => {
                    by_name.push((format!("control.{}", v.name), format!("seat.{}", v.name)))
                }
                _ => {}
            }
        }
        by_name.sort();
        assert_eq!(wires, by_name, "{kind}");
    }
}

/// TFE_z and s_tz of a seat FMU at `step` on EM5, 75 kg, 30 s.
fn criteria_at(kind: &str, step: f64, composite: bool) -> (f64, f64) {
    let names = ["floor.a_s", "seat.a_1", "seat.r"];
    let rec = if composite {
        seat_fmu_system(kind).run(0.0, 30.0, step, &names)
    } else {
        open_ssp(kind).system.run(0.0, 30.0, step, &names)
    }
    .unwrap();
    let col = |n: &str| rec.column(n).unwrap();
    settled_criteria(&rec.time, col("floor.a_s"), col("seat.a_1"), col("seat.r"))
}

#[test]
fn a_long_communication_step_keeps_the_controller_at_its_rate() {
    for kind in ["semi-active", "active"] {
        let reference = criteria_at(kind, 1e-3, false);
        let fmu = criteria_at(kind, 5e-3, true);
        let system = criteria_at(kind, 5e-3, false);
        let off = |x: (f64, f64)| 100.0 * (x.0 / reference.0 - 1.0);
        println!(
            "{kind}, EM5, 75 kg, 30 s: TFE_z at 5 ms seat FMU {:+.3} %, .ssp system {:+.3} % \
             against the system at 1 ms; s_tz {:.2} / {:.2} / {:.2} mm",
            off(fmu),
            off(system),
            1e3 * fmu.1,
            1e3 * system.1,
            1e3 * reference.1
        );
        // Measured: seat FMU -0.62 % (semi-active) and +1.63 % (active); the .ssp system at
        // 5 ms, whose controller samples every 5 ms, +16.4 % both.
        assert!(
            off(fmu).abs() < 2.5,
            "{kind}: {fmu:?} against {reference:?}"
        );
        assert!(off(fmu).abs() < off(system).abs() / 5.0, "{kind}");
    }
}

#[test]
fn a_seat_fmu_packs_its_model_s_documentation_and_runs_alone() {
    for kind in KINDS {
        let id = seat_fmu(kind);
        assert!(fmu_path(id).exists());
        let fmu = open(id);
        assert_eq!(fmu.description.model_name, id);
        let names: Vec<&str> = fmu
            .description
            .variables
            .iter()
            .map(|v| v.name.as_str())
            .collect();
        for gone in ["suspension", "u_mr", "u_I", "u_E"] {
            if control_outputs(kind).contains(&gone) {
                continue;
            }
            assert!(!names.contains(&gone), "{id} has {gone}");
        }
        let inputs: Vec<&str> = fmu
            .description
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Input)
            .map(|v| v.name.as_str())
            .collect();
        assert_eq!(inputs, ["q_s", "v_s"], "{id}");
    }
}

/// Rows of a CSV the Python scripts write (after the header).
fn csv_rows(path: &std::path::Path) -> Vec<Vec<f64>> {
    csv::Reader::from_path(path)
        .unwrap()
        .records()
        .map(|r| r.unwrap().iter().map(|x| x.parse().unwrap()).collect())
        .collect()
}

/// TFE_z and s_tz of the seat FMU system in our master at 1 ms, 20 s, 98 kg.
fn ours(kind: &str, coupling: Coupling) -> (f64, f64) {
    let mut sys = seat_fmu_system(kind);
    sys.coupling = coupling;
    sys.parameter("seat", "bodyMass", Value::Real(98.0))
        .unwrap();
    let names = ["floor.a_s", "seat.a_1", "seat.r"];
    let rec = sys.run(0.0, 20.0, 1e-3, &names).unwrap();
    let col = |n: &str| rec.column(n).unwrap();
    settled_criteria(&rec.time, col("floor.a_s"), col("seat.a_1"), col("seat.r"))
}

#[test]
fn libcosim_runs_each_seat_fmu_as_our_master_does() {
    // A production C++ master, wired by its API (no SSP): it holds the inputs and transfers
    // after the steps, as our plain-step-first coupling.
    let dir = integration_tests::scratch_dir("seat_fmus_libcosim");
    for kind in KINDS {
        let out = dir.join(format!("{kind}.csv"));
        integration_tests::run_command(
            std::process::Command::new(integration_tests::python())
                .arg(integration_tests::python_script("libcosim_ssp.py"))
                .arg("--fmus")
                .arg(fmu_path("SeatExcitation"))
                .arg(fmu_path(seat_fmu(kind)))
                .arg(&out)
                .args(["20", "0.001", "seat.bodyMass=98.0"]),
        );
        let rows = csv_rows(&out);
        assert_eq!(rows.len(), 20_000, "{kind}");
        let col = |i: usize| rows.iter().map(|r| r[i]).collect::<Vec<f64>>();
        let code = (KINDS.iter().position(|k| *k == kind).unwrap() + 1) as f64;
        assert!(col(4).iter().all(|&k| k == code), "{kind}: seatKind");
        let cosim = settled_criteria(&col(0), &col(1), &col(2), &col(3));
        let same_way = ours(kind, Coupling::PlainStepFirst);
        let default = ours(kind, Coupling::Propagating);
        println!(
            "{kind}: TFE_z libcosim {:.5}, ours {:.5} (default coupling {:.5}); s_tz {:.2} / {:.2} mm",
            cosim.0,
            same_way.0,
            default.0,
            1e3 * cosim.1,
            1e3 * same_way.1
        );
        // The same loop: the same numbers.
        assert!(
            (cosim.0 / same_way.0 - 1.0).abs() < 1e-12 && (cosim.1 - same_way.1).abs() < 1e-12,
            "{kind}: {cosim:?} against {same_way:?}"
        );
    }
}

#[test]
fn fmpy_simulate_fmu_runs_each_seat_fmu_on_a_floor_csv_like_its_system() {
    // What a user of fmpy (or of any tool that imports one FMU) does: the floor from
    // `seatsim excitation` as a CSV input, the seat FMU with its own start values, held inputs.
    let dir = integration_tests::scratch_dir("seat_fmus_fmpy");
    let floor = integration_tests::em5_floor(&dir);
    let floor_rows = csv_rows(&floor);
    for kind in KINDS {
        let out = dir.join(format!("{kind}.csv"));
        integration_tests::run_command(
            std::process::Command::new(integration_tests::python())
                .arg(integration_tests::python_script("fmpy_simulate.py"))
                .arg(fmu_path(seat_fmu(kind)))
                .arg(&floor)
                .arg(&out)
                .args(["20.0", "0.001", "a_1,r", "bodyMass=98.0"]),
        );
        let rows = csv_rows(&out);
        assert_eq!(rows.len(), floor_rows.len(), "{kind}");
        let time: Vec<f64> = rows.iter().map(|r| r[0]).collect();
        let a_s: Vec<f64> = floor_rows.iter().map(|r| r[3]).collect();
        let a_1: Vec<f64> = rows.iter().map(|r| r[1]).collect();
        let r: Vec<f64> = rows.iter().map(|r| r[2]).collect();
        let fmpy = settled_criteria(&time, &a_s, &a_1, &r);
        let system = ours(kind, Coupling::Propagating);
        println!(
            "{kind}, EM5, 98 kg, 20 s: TFE_z fmpy simulate_fmu {:.5}, system {:.5}; s_tz {:.2} / {:.2} mm",
            fmpy.0,
            system.0,
            1e3 * fmpy.1,
            1e3 * system.1
        );
        // Held inputs against the system's derivatives: within the couplings' band (0.3 %).
        assert!(
            (fmpy.0 / system.0 - 1.0).abs() < 0.003,
            "{kind}: {fmpy:?} {system:?}"
        );
        assert!(
            (fmpy.1 - system.1).abs() < 3e-4,
            "{kind}: {fmpy:?} {system:?}"
        );
    }
}
