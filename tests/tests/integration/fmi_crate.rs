//! The third-party `fmi` crate, an independent importer, loads SeatPlant.fmu and the seat
//! FMUs and reproduces our master's outputs bit for bit.

use fmi::fmi2::import::Fmi2Import;
use fmi::fmi2::instance::{CoSimulation, Common};
use fmi::traits::FmiImport;
use fmi_master::Experiment;
use integration_tests::{fmu_path, instance, open, SineFloor};

#[test]
fn fmi_crate_reproduces_our_master() {
    for id in ["SeatPlant", "PassiveSeat", "SemiActiveSeat", "ActiveSeat"] {
        reproduces(id);
    }
}

fn reproduces(id: &str) {
    let floor = SineFloor { amp: 0.01, f: 1.5 };
    let (stop, step) = (2.0, 1e-3);
    let exp = Experiment::new(stop, step).real("bodyMass", 55.0);
    let n = exp.steps();

    let fmu = open(id);
    let mut inst = instance(&fmu, "ours");
    let ours = exp
        .clone()
        .inputs(&["q_s", "v_s"])
        .outputs(&["a_1", "r"])
        .run(&mut inst, floor.input())
        .unwrap();

    let import: Fmi2Import = fmi::import::from_path(fmu_path(id)).unwrap();
    let md = import.model_description();
    assert_eq!(md.guid, fmu.description.guid);
    let vr = |name: &str| md.model_variable_by_name(name).unwrap().value_reference;
    let (inputs, outputs, body) = ([vr("q_s"), vr("v_s")], [vr("a_1"), vr("r")], vr("bodyMass"));
    let mut cs = import.instantiate_cs("theirs", false, true).unwrap();
    cs.setup_experiment(None, 0.0, Some(stop)).unwrap();
    cs.enter_initialization_mode().unwrap();
    cs.set_real(&[body], &[55.0]).unwrap();
    cs.set_real(&inputs, &[floor.q(0.0), floor.v(0.0)]).unwrap();
    cs.exit_initialization_mode().unwrap();
    let mut y = [0.0; 2];
    cs.get_real(&outputs, &mut y).unwrap();
    assert_eq!(y[0], ours.column("a_1").unwrap()[0]);
    for k in 0..n {
        let t = exp.time(k);
        cs.set_real(&inputs, &[floor.q(t), floor.v(t)]).unwrap();
        cs.do_step(t, exp.time(k + 1) - t, true).unwrap();
        cs.get_real(&outputs, &mut y).unwrap();
        assert_eq!(
            y[0],
            ours.column("a_1").unwrap()[k + 1],
            "{id}: a_1 at step {k}"
        );
        assert_eq!(
            y[1],
            ours.column("r").unwrap()[k + 1],
            "{id}: r at step {k}"
        );
    }
    cs.terminate().unwrap();
}
