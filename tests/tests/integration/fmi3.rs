//! The FMI 3.0 FMUs (issue 31): the same binaries as the FMI 2.0 ones with the FMI 3.0
//! description, valid in fmpy, and computing what the FMI 2.0 FMUs compute, to the bit, alone
//! (`simulate_fmu`) and in the closed loops through fmpy's FMI 3.0 API (Table 1's cases,
//! shortened); and the Rust master driving them (`seatsim simulate`, systems of FMI 3.0 and of
//! mixed versions). These tests need fmpy; they fail, never skip, without it.

use std::io::Read;
use std::process::Command;

use integration_tests::{
    fmpy_seat_example, fmu3_path, fmu_dir, fmu_path, models, python, python_script, run_command,
    scratch_dir, seatsim,
};

fn entry(path: &std::path::Path, name: &str) -> Vec<u8> {
    let mut zip = zip::ZipArchive::new(std::fs::File::open(path).unwrap()).unwrap();
    let mut data = Vec::new();
    zip.by_name(name)
        .unwrap_or_else(|e| panic!("{}: {name}: {e}", path.display()))
        .read_to_end(&mut data)
        .unwrap();
    data
}

#[test]
fn each_fmi3_fmu_carries_the_fmi2_binary_and_the_committed_fmi3_description() {
    for f in xtask::FMUS {
        let id = f.model_identifier;
        let (three, two) = (fmu3_path(id), fmu_path(id));
        let (generated, documentation) = xtask::generated_texts_of(
            &xtask::library_path(&xtask::default_build_dir(), f),
            xtask::Fmi::V3,
        )
        .unwrap();
        let committed = std::fs::read_to_string(xtask::committed_description3(id))
            .expect("modelDescription/fmi3/<id>.xml is committed");
        assert!(
            committed == generated,
            "modelDescription/fmi3/{id}.xml is stale: run `cargo xtask model-descriptions` and commit it"
        );
        assert_eq!(
            String::from_utf8(entry(&three, "modelDescription.xml")).unwrap(),
            generated
        );
        assert_eq!(
            String::from_utf8(entry(&three, "documentation/index.html")).unwrap(),
            documentation
        );
        assert!(documentation.contains("FMI 3.0 Co-Simulation"));
        // One binary serves both versions.
        assert_eq!(
            entry(&three, &format!("binaries/x86_64-linux/{id}.so")),
            entry(&two, &format!("binaries/linux64/{id}.so")),
            "{id}"
        );
        // The same token as the FMI 2.0 GUID, the same variables under FMI 3.0's types.
        let md2 = fmi_master::ModelDescription::parse(
            &String::from_utf8(entry(&two, "modelDescription.xml")).unwrap(),
        )
        .unwrap();
        assert!(generated.contains(&format!("instantiationToken=\"{}\"", md2.guid)));
        for v in &md2.variables {
            assert!(
                generated.contains(&format!(
                    "name=\"{}\" valueReference=\"{}\"",
                    v.name, v.value_reference
                )),
                "{id}: {}",
                v.name
            );
        }
    }
}

#[test]
fn every_fmi3_fmu_is_valid_in_fmpy_and_simulates_as_its_fmi2_twin_to_the_bit() {
    let two = fmu_dir();
    let three = xtask::fmi3_dir(&two);
    let out = run_command(
        Command::new(python())
            .arg(python_script("fmpy_fmi3.py"))
            .arg(&two)
            .arg(&three)
            .arg("2")
            .args(models()),
    );
    for id in models() {
        assert!(
            out.contains(&format!("{id}: valid, ")) && out.contains("samples equal to FMI 2.0's"),
            "{out}"
        );
    }
}

/// `examples/fmpy_seat.py` on one case with `extra` options: its CSV.
fn fmpy_loop(kind: &str, class: &str, mass: &str, extra: &[&str], out: &std::path::Path) -> String {
    run_command(
        fmpy_seat_example()
            .args([
                "--kind", kind, "--class", class, "--mass", mass, "--stop", "6",
            ])
            .args(extra)
            .arg("--out")
            .arg(out),
    );
    std::fs::read_to_string(out).unwrap()
}

#[test]
fn table_1_through_fmpy_s_fmi3_api_equals_the_fmi2_fmus_to_the_bit() {
    // Table 1's 18 cases, 6 s each: the FMI 3.0 FMUs through fmpy's FMI 3.0 API against the
    // FMI 2.0 FMUs with the inputs held as FMI 3.0 holds them.
    let _ = fmu_path("SeatPlant");
    let _ = fmu3_path("SeatPlant");
    let dir = scratch_dir("fmi3_loops");
    for kind in ["passive", "semi-active", "active"] {
        for class in ["3", "5", "6"] {
            for mass in ["55", "98"] {
                let name = format!("{kind}_{class}_{mass}");
                let three = fmpy_loop(
                    kind,
                    class,
                    mass,
                    &["--fmi", "3"],
                    &dir.join(format!("{name}_3.csv")),
                );
                let two = fmpy_loop(
                    kind,
                    class,
                    mass,
                    &["--held"],
                    &dir.join(format!("{name}_2.csv")),
                );
                assert_eq!(three.lines().count(), 6002, "{name}");
                assert!(
                    three == two,
                    "{name}: the FMI 3.0 loop differs from the FMI 2.0 one"
                );
            }
        }
    }
}

// ---------------------------------------------------------------- the Rust master

/// `seatsim simulate` of one FMU with `args`: its CSV.
fn simulate(fmu: &std::path::Path, args: &[&str], out: &std::path::Path) -> String {
    run_command(
        Command::new(seatsim())
            .arg("simulate")
            .arg(fmu)
            .args(args)
            .arg("--out")
            .arg(out),
    );
    std::fs::read_to_string(out).unwrap()
}

#[test]
fn seatsim_simulate_runs_each_fmi3_fmu_as_its_fmi2_twin_to_the_bit() {
    let dir = scratch_dir("fmi3_simulate");
    for id in models() {
        // Its DefaultExperiment, then a stop time off the step grid (the last step shortened)
        // with a parameter set by name.
        let set: &[&str] = match id {
            "SeatExcitation" => &["--set", "spectralClass=3"],
            "SeatPlant" | "PassiveSeat" | "SemiActiveSeat" | "ActiveSeat" => {
                &["--set", "bodyMass=98"]
            }
            _ => &[],
        };
        for args in [
            &[][..],
            &[&["--stop", "0.7505", "--step", "0.001"][..], set].concat(),
        ] {
            let three = simulate(&fmu3_path(id), args, &dir.join(format!("{id}_3.csv")));
            let two = simulate(&fmu_path(id), args, &dir.join(format!("{id}_2.csv")));
            assert!(three == two, "{id} {args:?}: FMI 3.0 differs from FMI 2.0");
            assert!(three.lines().count() > 700, "{id}");
        }
        let last = std::fs::read_to_string(dir.join(format!("{id}_3.csv"))).unwrap();
        let t: f64 = last
            .lines()
            .last()
            .unwrap()
            .split(',')
            .next()
            .unwrap()
            .parse()
            .unwrap();
        assert_eq!(t, 0.7505, "{id}: the run ends at the stop time exactly");
    }
}

#[test]
fn the_master_s_seat_systems_of_fmi3_fmus_and_of_mixed_versions_equal_fmi2_s() {
    use fmi_master::Coupling;
    let _ = fmu3_path("SeatPlant");
    let signals = ["floor.a_s", "seat.a_1", "seat.r", "seat.F_base"];
    for kind in ["passive", "semi-active", "active"] {
        for coupling in [Coupling::Plain, Coupling::PlainStepFirst] {
            let run = |open: &dyn Fn(&str) -> std::sync::Arc<fmi_master::Fmu>| {
                let mut sys = integration_tests::seat_system_of(kind, 75.0, 5, 1, open);
                sys.coupling = coupling;
                sys.run(0.0, 5.0, 1e-3, &signals).unwrap()
            };
            let two = run(&|id| integration_tests::open(id));
            let three = run(&|id| integration_tests::open3(id));
            // The plant FMI 3.0, the floor and the controller FMI 2.0.
            let mixed = run(&|id| {
                if id == "SeatPlant" {
                    integration_tests::open3(id)
                } else {
                    integration_tests::open(id)
                }
            });
            for s in signals {
                assert_eq!(two.column(s), three.column(s), "{kind} {coupling:?} {s}");
                assert_eq!(
                    two.column(s),
                    mixed.column(s),
                    "{kind} {coupling:?} {s} mixed"
                );
            }
            let (tfe, _) = integration_tests::criteria(&three);
            assert!(tfe > 0.1 && tfe < 1.2, "{kind}: TFE_z {tfe}");
        }
    }
}

#[test]
fn the_master_keeps_its_guarantees_on_fmi3_fmus() {
    use fmi_master::{Instance, Value};
    let fmu = integration_tests::open3("SeatPlant");
    assert!(
        fmu.is_fmi3() && fmu.problems.is_empty(),
        "{:?}",
        fmu.problems
    );
    let mut inst = Instance::new(&fmu, "seat", false).unwrap();
    inst.setup_experiment(0.0, Some(1.0)).unwrap();
    inst.enter_initialization_mode().unwrap();
    inst.set_by_name("bodyMass", &Value::Real(98.0)).unwrap();
    inst.exit_initialization_mode().unwrap();
    for k in 0..100 {
        inst.do_step(k as f64 * 1e-3, 1e-3).unwrap();
    }
    // The FMU state through the master: a restored state steps as before.
    let state = inst.get_state().unwrap();
    let bytes = inst.serialize_state(&state).unwrap();
    inst.do_step(0.1, 1e-3).unwrap();
    let r = inst.real_by_name("r").unwrap();
    let back = inst.deserialize_state(&bytes).unwrap();
    inst.set_state(&back).unwrap();
    inst.do_step(0.1, 1e-3).unwrap();
    assert_eq!(inst.real_by_name("r").unwrap(), r);
    inst.free_state(state).unwrap();
    inst.free_state(back).unwrap();
    // A value out of range fails with the FMU's message, naming the variable.
    let e = inst
        .set_by_name("bodyMass", &Value::Real(-1.0))
        .unwrap_err()
        .to_string();
    assert!(
        e.contains("fmi3SetFloat64") && e.contains("bodyMass"),
        "{e}"
    );
    // A step past the stop time fails and says so.
    let mut late = Instance::new(&fmu, "late", false).unwrap();
    late.setup_experiment(0.0, Some(0.01)).unwrap();
    late.enter_initialization_mode().unwrap();
    late.exit_initialization_mode().unwrap();
    let e = late.do_step(0.0, 0.1).unwrap_err().to_string();
    assert!(e.contains("would pass the stopTime 0.01"), "{e}");
    // FMI 2.0's status functions do not exist in FMI 3.0.
    let e = late.get_real_status(2).unwrap_err().to_string();
    assert!(
        e.contains("an FMI 3.0 FMU, which has no fmi2GetRealStatus"),
        "{e}"
    );
    // A wrong instantiation token is refused by the FMU, with its message.
    let e = Instance::with_guid(&fmu, "x", "{0}", false)
        .err()
        .unwrap()
        .to_string();
    assert!(e.contains("instantiationToken"), "{e}");
}

#[test]
fn the_seat_systems_with_fmi3_fmus_inside_run_as_the_fmi2_ones() {
    // Each packaged .ssp with its FMUs swapped for their FMI 3.0 archives: the same system in
    // SspSystem, plain and plain-step-first, sample by sample.
    let dir = scratch_dir("fmi3_ssp");
    for kind in ["passive", "semi-active", "active"] {
        let two = fmu_dir().join(format!("{kind}.ssp"));
        let mut zip = zip::ZipArchive::new(std::fs::File::open(&two).unwrap()).unwrap();
        let mut entries = Vec::new();
        for i in 0..zip.len() {
            let mut e = zip.by_index(i).unwrap();
            let name = e.name().to_owned();
            let mut data = Vec::new();
            e.read_to_end(&mut data).unwrap();
            if let Some(id) = name
                .strip_prefix("resources/")
                .and_then(|n| n.strip_suffix(".fmu"))
            {
                data = std::fs::read(fmu3_path(id)).unwrap();
            }
            entries.push((name, data));
        }
        let three = dir.join(format!("{kind}.ssp"));
        integration_tests::write_zip(&three, entries);
        for coupling in [
            fmi_master::Coupling::Plain,
            fmi_master::Coupling::PlainStepFirst,
        ] {
            let run = |path: &std::path::Path| {
                let mut ssp = fmi_master::SspSystem::open(path).unwrap();
                ssp.system.coupling = coupling;
                ssp.system
                    .run(0.0, 4.0, 1e-3, &["floor.a_s", "seat.a_1", "seat.r"])
                    .unwrap()
            };
            let (a, b) = (run(&two), run(&three));
            for s in ["floor.a_s", "seat.a_1", "seat.r"] {
                assert_eq!(a.column(s), b.column(s), "{kind} {coupling:?} {s}");
            }
        }
    }
}
