//! A panic inside an FMI call reaches the master's logger only, never the host's panic hook
//! (which prints to stderr); panics outside FMI calls still reach it. Its own test binary, so
//! that no other test installs hooks in between.

mod common;

use std::ffi::c_void;

use std::sync::atomic::{AtomicUsize, Ordering};

use fmu_src::abi;
use fmu_src::ffi::*;
use fmu_src::{Model, ModelError, ModelInfo, Store, Variable};
use serde::{Deserialize, Serialize};

#[allow(non_upper_case_globals)]
mod vars {
    use fmu_src::Variable;
    fmu_src::variables! {
        y = Variable::real_output("a value").depends_on(&[]).initially_depends_on(&[]);
    }
}

#[derive(Clone, Serialize, Deserialize)]
struct Panicky;

impl Model for Panicky {
    const INFO: ModelInfo = common::info("Panicky", "panics in every step", 0.1);
    fn variables() -> &'static [Variable] {
        vars::VARIABLES
    }
    fn new(_: &Store) -> Self {
        Panicky
    }
    fn initialize(&mut self, _: &mut Store, _: f64) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _: &mut Store, _: f64, _: f64) -> Result<(), ModelError> {
        panic!("deliberate panic in a step")
    }
}

static HOST_HOOK_CALLS: AtomicUsize = AtomicUsize::new(0);
static LOGGED: AtomicUsize = AtomicUsize::new(0);

unsafe extern "C" fn logger(
    _: *mut c_void,
    _: fmi2String,
    status: fmi2Status,
    _: fmi2String,
    _: fmi2String,
) {
    if status == fmi2Error {
        LOGGED.fetch_add(1, Ordering::SeqCst);
    }
}

#[test]
fn panics_in_fmi_calls_go_to_the_logger_only() {
    // The host's own hook, as a Rust host (or the default one, printing to stderr) has it.
    std::panic::set_hook(Box::new(|_| {
        HOST_HOOK_CALLS.fetch_add(1, Ordering::SeqCst);
    }));
    let functions = common::callbacks(Some(logger), std::ptr::null_mut());
    let c = common::instantiate::<Panicky>("p", &functions);
    // SAFETY: a live component.
    unsafe {
        assert_eq!(
            abi::setup_experiment::<Panicky>(c, 0, 0.0, 0.0, 0, 0.0),
            fmi2OK
        );
        assert_eq!(abi::enter_initialization_mode::<Panicky>(c), fmi2OK);
        assert_eq!(abi::exit_initialization_mode::<Panicky>(c), fmi2OK);
        assert_eq!(abi::do_step::<Panicky>(c, 0.0, 0.1, 1), fmi2Error);
        abi::free_instance::<Panicky>(c);
    }
    assert_eq!(
        LOGGED.load(Ordering::SeqCst),
        1,
        "the panic is reported through the logger"
    );
    assert_eq!(
        HOST_HOOK_CALLS.load(Ordering::SeqCst),
        0,
        "the panic reached the host's hook"
    );
    // Outside FMI calls the host's hook still serves.
    let _ = std::panic::catch_unwind(|| panic!("the host's own panic"));
    assert_eq!(HOST_HOOK_CALLS.load(Ordering::SeqCst), 1);
}
