//! Random FMI call sequences against every packaged FMU (`fmi_master::fuzz`), FMI 2.0 and FMI
//! 3.0: in all states, with hostile arguments, corrupted FMU states and double frees, judged by
//! the state machine and the error policy of `fmu-src`; and the fuzzer's negative controls (FuzzProbe,
//! one fault each). More: `cargo run -p fmi-master --release --bin
//! fmi-fuzz --features fuzz -- fuzz 100000 target/fmu/*.fmu`.

use std::time::Duration;

use fmi_master::fuzz::{self, Report};
use fmi_master::Fmu;
use integration_tests::{fuzz_probe_fmu, open};

fn fuzz(id: &str) {
    fuzz_fmu(id, &open(id));
}

fn fuzz_fmu(id: &str, fmu: &std::sync::Arc<Fmu>) {
    let start = std::time::Instant::now();
    // Every call under 1 s (README). Slowest measured here on 2 loaded cores: SeatExcitation
    // 60-425 ms (a 1000 s step: 17-32 ms of work), SeatPlant 25-43 ms, the others 8-20 ms.
    let r = fuzz::fuzz(fmu, 20261213, 10_000, fuzz::SLOW).unwrap();
    println!(
        "{id}: {} sequences, {} calls in {:.1} s, slowest call {:?} ({}), {} of {} corrupted states accepted",
        r.sequences,
        r.calls,
        start.elapsed().as_secs_f64(),
        r.slowest,
        r.slowest_call,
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
    assert_eq!(r.out_of_range_with_ok, 0, "{id}");
    assert!(r.slowest < fuzz::SLOW, "{id}: {:?}", r.slowest);
    assert_eq!(r.panics, 0, "{id}");
}

#[test]
fn every_fmi3_fmu_survives_random_fmi3_call_sequences() {
    // The same oracle through the FMI 3.0 functions: fmi3EnterInitializationMode with the
    // times, fmi3DoStep's flags (never an event, an end or an early return; lastSuccessfulTime
    // the time reached), the unsupported functions refused, a wrong type failing.
    for id in integration_tests::models() {
        let fmu = integration_tests::open3(id);
        assert!(fmu.is_fmi3());
        fuzz_fmu(&format!("{id} (FMI 3.0)"), &fmu);
    }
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

#[test]
fn passive_seat_survives_random_call_sequences() {
    fuzz("PassiveSeat");
}

#[test]
fn semi_active_seat_survives_random_call_sequences() {
    fuzz("SemiActiveSeat");
}

#[test]
fn active_seat_survives_random_call_sequences() {
    fuzz("ActiveSeat");
}

// Negative controls: FuzzProbe (`tests/fmus/fuzzprobe`, C) keeps every rule of the oracle; each
// FAULT_ build breaks one, and the fuzzer must report that fault and only that kind.

/// The bound on one call of FuzzProbe, whose calls take microseconds (slowest measured on 2
/// loaded cores: 4-20 ms, scheduling), so that FAULT_SLOW's 200 ms call is caught.
const PROBE_SLOW: Duration = Duration::from_millis(100);

fn fuzz_probe(fault: Option<&str>, sequences: usize) -> Report {
    let fmu = Fmu::open(fuzz_probe_fmu(fault)).unwrap_or_else(|e| panic!("{e}"));
    assert!(fmu.problems.is_empty(), "{:?}", fmu.problems);
    let r = fuzz::fuzz(&fmu, 20261213, sequences, PROBE_SLOW).unwrap();
    println!(
        "FuzzProbe {}: {} calls, slowest {:?}, {} violations ({} distinct), {} of {} corrupted \
         states accepted, {} non-finite and {} out of range with fmi2OK",
        fault.unwrap_or("(no fault)"),
        r.calls,
        r.slowest,
        r.violation_count,
        r.violations.len(),
        r.corrupted_accepted,
        r.corrupted_tried,
        r.nonfinite_with_ok,
        r.out_of_range_with_ok
    );
    assert_eq!(r.panics, 0);
    r
}

/// At least one violation, and every one mentions `kind`.
fn only(r: &Report, kind: &str) {
    assert!(!r.violations.is_empty(), "no violation reported");
    for v in &r.violations {
        assert!(v.contains(kind), "{v:?} is not a {kind:?} violation");
    }
}

#[test]
fn the_unbroken_fuzz_probe_has_no_violations() {
    let r = fuzz_probe(None, 10_000);
    assert!(r.calls > 300_000, "only {} calls", r.calls);
    assert!(r.corrupted_tried > 1000, "{} corrupted", r.corrupted_tried);
    assert!(r.violations.is_empty(), "{:#?}", r.violations);
    assert_eq!(
        (
            r.corrupted_accepted,
            r.nonfinite_with_ok,
            r.out_of_range_with_ok
        ),
        (0, 0, 0)
    );
}

#[test]
fn the_fuzzer_reports_a_forbidden_call_served() {
    // fmi2DoStep served before and during initialization, after fmi2Terminate and in the
    // Error state.
    let r = fuzz_probe(Some("FAULT_SEQUENCE"), 2000);
    only(&r, "not fmi2Error");
    for state in ["Instantiated", "Init", "Terminated", "Error"] {
        let what = format!("fmi2DoStep in state {state} returned 0");
        assert!(r.violations.iter().any(|v| v.contains(&what)), "{what}");
    }
}

#[test]
fn the_fuzzer_reports_nan_with_ok() {
    let r = fuzz_probe(Some("FAULT_NAN"), 2000);
    only(&r, "with fmi2OK");
    assert!(r.violations.iter().all(|v| v.contains("NaN")));
    assert!(r.nonfinite_with_ok > 0);
    assert_eq!(r.out_of_range_with_ok, 0, "NaN counts as non-finite only");
}

#[test]
fn the_fuzzer_reports_a_slow_call() {
    // One call of 200 ms (the library's 100th step).
    let r = fuzz_probe(Some("FAULT_SLOW"), 2000);
    only(&r, "fmi2DoStep took");
    assert_eq!(r.violation_count, 1, "{:#?}", r.violations);
    assert!(r.slowest >= Duration::from_millis(200), "{:?}", r.slowest);
}

#[test]
fn the_fuzzer_reports_a_corrupted_state_accepted() {
    let r = fuzz_probe(Some("FAULT_STATE"), 2000);
    only(&r, "a corrupted serialized state was accepted");
    assert!(r.corrupted_accepted > 0);
}

#[test]
fn the_fuzzer_reports_an_output_out_of_its_range() {
    let r = fuzz_probe(Some("FAULT_RANGE"), 2000);
    only(&r, "outside [-1, 1] with fmi2OK");
    assert!(r.out_of_range_with_ok > 0);
    assert_eq!(r.nonfinite_with_ok, 0);
}
