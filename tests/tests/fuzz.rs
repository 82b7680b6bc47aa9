//! Random FMI call sequences against every packaged FMU (`fmi_master::fuzz`): in all states,
//! with hostile arguments, corrupted FMU states and double frees, judged by the FMI 2.0 state
//! machine and the error policy of `fmu-src`. More: `cargo run -p fmi-master --release --bin
//! fmi-fuzz -- fuzz 100000 target/fmu/*.fmu`.

use integration_tests::open;

fn fuzz(id: &str) {
    let fmu = open(id);
    let start = std::time::Instant::now();
    // On CI's loaded 2 cores the bound on one call is wider than the tool's 1 s: this catches
    // hangs; the tool's runs (README) hold the 1 s target.
    let slow = std::time::Duration::from_secs(10);
    let r = fmi_master::fuzz::fuzz(&fmu, 20261213, 10_000, slow).unwrap();
    println!(
        "{id}: {} sequences, {} calls in {:.1} s, slowest call {:?}, {} of {} corrupted states accepted",
        r.sequences,
        r.calls,
        start.elapsed().as_secs_f64(),
        r.slowest,
        r.corrupted_accepted,
        r.corrupted_tried
    );
    assert_eq!(r.sequences, 10_000);
    assert!(r.calls > 300_000, "{id}: only {} calls", r.calls);
    assert!(
        r.corrupted_tried > 1000,
        "{id}: {} corrupted states tried",
        r.corrupted_tried
    );
    assert!(r.violations.is_empty(), "{id}: {:#?}", r.violations);
    assert_eq!(r.corrupted_accepted, 0, "{id}");
    assert_eq!(r.nonfinite_with_ok, 0, "{id}");
    assert_eq!(r.panics, 0, "{id}");
}

#[test]
fn seat_plant_survives_random_call_sequences() {
    fuzz("SeatPlant");
}

#[test]
fn seat_excitation_survives_random_call_sequences() {
    fuzz("SeatExcitation");
}

#[test]
fn semi_active_controller_survives_random_call_sequences() {
    fuzz("SemiActiveController");
}

#[test]
fn active_controller_survives_random_call_sequences() {
    fuzz("ActiveController");
}

#[test]
fn cabin_survives_random_call_sequences() {
    fuzz("Cabin");
}
