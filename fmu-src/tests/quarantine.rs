//! The quarantine of freed instances and FMU states (README: "a freed one is kept out of reuse
//! for 64 later frees"), shown on a model whose every object records its own drop. The window
//! is global to the library, so this file holds one test.

mod common;

use std::ptr::null_mut;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::Mutex;

use fmu_src::abi::{self, QUARANTINE};
use fmu_src::ffi::*;
use fmu_src::{Model, ModelError, ModelInfo, Store, Variable};
use serde::{Deserialize, Serialize};

#[allow(non_upper_case_globals)]
mod vars {
    use fmu_src::Variable;
    fmu_src::variables! {
        x = Variable::real_output("a constant").depends_on(&[]);
    }
}

static NEXT: AtomicU64 = AtomicU64::new(1);
static DROPPED: Mutex<Vec<u64>> = Mutex::new(Vec::new());

/// A model object with its own id: a clone (an FMU state's copy) gets a new one.
#[derive(Serialize, Deserialize)]
struct Tag {
    id: u64,
}

impl Tag {
    fn fresh() -> Tag {
        Tag {
            id: NEXT.fetch_add(1, Ordering::SeqCst),
        }
    }
}

impl Clone for Tag {
    fn clone(&self) -> Tag {
        Tag::fresh()
    }
}

impl Drop for Tag {
    fn drop(&mut self) {
        DROPPED.lock().unwrap().push(self.id);
    }
}

fn dropped(id: u64) -> bool {
    DROPPED.lock().unwrap().contains(&id)
}

impl Model for Tag {
    const INFO: ModelInfo = common::info("Tag", "test model", 0.01);
    fn variables() -> &'static [Variable] {
        vars::VARIABLES
    }
    fn new(_: &Store) -> Self {
        Tag::fresh()
    }
    fn initialize(&mut self, _: &mut Store, _: f64) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _: &mut Store, _: f64, _: f64) -> Result<(), ModelError> {
        Ok(())
    }
}

/// A new instance and the id of its model.
fn instantiate() -> (fmi2Component, u64) {
    let functions = common::callbacks(None, null_mut());
    let id = NEXT.load(Ordering::SeqCst);
    let c = common::instantiate::<Tag>("tag", &functions);
    assert_eq!(
        NEXT.load(Ordering::SeqCst),
        id + 1,
        "one model per instance"
    );
    (c, id)
}

/// A new FMU state of `c` and the id of its model copy.
fn get_state(c: fmi2Component) -> (fmi2FMUstate, u64) {
    let mut s: fmi2FMUstate = null_mut();
    let id = NEXT.load(Ordering::SeqCst);
    // SAFETY: a live component and a writable state pointer.
    assert_eq!(unsafe { abi::get_fmu_state::<Tag>(c, &mut s) }, fmi2OK);
    assert_eq!(NEXT.load(Ordering::SeqCst), id + 1, "one copy per state");
    (s, id)
}

/// One more free, of an instance (`k` odd) or an FMU state of `live`: both count. Returns the
/// address of what was freed.
fn another_free(k: usize, live: fmi2Component) -> usize {
    if k % 2 == 1 {
        let (c, _) = instantiate();
        // SAFETY: live, freed once.
        unsafe { abi::free_instance::<Tag>(c) };
        c as usize
    } else {
        let (mut s, _) = get_state(live);
        let p = s as usize;
        // SAFETY: a live state of `live`, freed once.
        assert_eq!(unsafe { abi::free_fmu_state::<Tag>(live, &mut s) }, fmi2OK);
        p
    }
}

fn start(c: fmi2Component) {
    // SAFETY: a live component.
    unsafe {
        assert_eq!(abi::setup_experiment::<Tag>(c, 0, 0.0, 0.0, 0, 0.0), fmi2OK);
        assert_eq!(abi::enter_initialization_mode::<Tag>(c), fmi2OK);
        assert_eq!(abi::exit_initialization_mode::<Tag>(c), fmi2OK);
    }
}

#[test]
fn a_stale_handle_is_refused_through_64_later_frees() {
    assert_eq!(QUARANTINE, 64, "the README's figure");
    let (live, _) = instantiate();
    start(live);
    // Fill the quarantine, so that the windows below start from its steady state.
    for k in 0..=QUARANTINE {
        another_free(k, live);
    }
    let mut t = 0.0;
    let mut step = |c: fmi2Component| {
        // SAFETY: a live component.
        let status = unsafe { abi::do_step::<Tag>(c, t, 0.1, 1) };
        t += 0.1;
        status
    };

    // A stale instance: within the window its memory is kept (its model not dropped), every
    // call on it returns fmi2Error (freeing it again: nothing), and no new object takes its
    // address. It is dropped at the 65th later free.
    let (a, a_model) = instantiate();
    start(a);
    // SAFETY: live, freed once here; the stale copy is only handed back to the layer while
    // quarantined (and, past the window, to fmi2FreeInstance, which reads the registry only).
    unsafe { abi::free_instance::<Tag>(a) };
    for k in 1..=QUARANTINE + 1 {
        assert!(!dropped(a_model), "dropped before later free {k}");
        // SAFETY: `a` is quarantined: its memory is still allocated.
        unsafe {
            assert_eq!(abi::do_step::<Tag>(a, 0.0, 0.1, 1), fmi2Error);
            assert_eq!(abi::reset::<Tag>(a), fmi2Error);
            abi::free_instance::<Tag>(a);
        }
        assert_eq!(step(live), fmi2OK, "a stale call harmed a live instance");
        assert_ne!(
            another_free(k, live),
            a as usize,
            "reused at later free {k}"
        );
        assert_eq!(dropped(a_model), k > QUARANTINE, "after later free {k}");
    }
    // Past the window the memory is released. Any call but fmi2FreeInstance would read it
    // (the host's undefined behaviour, not tried); a free is a registry lookup, refused as
    // long as the address is not live again.
    // SAFETY: fmi2FreeInstance does not read a pointer that is not registered as live.
    unsafe { abi::free_instance::<Tag>(a) };
    assert_eq!(step(live), fmi2OK);

    // A stale FMU state: refused with fmi2Error (no Error latch: `live` steps on) within the
    // window and after it, since a state is looked up in the registry before it is read.
    let (s, s_model) = get_state(live);
    let mut stale = s;
    let mut copy = s;
    // SAFETY: a live state, freed once.
    assert_eq!(
        unsafe { abi::free_fmu_state::<Tag>(live, &mut copy) },
        fmi2OK
    );
    for k in 1..=QUARANTINE + 1 {
        assert!(!dropped(s_model), "dropped before later free {k}");
        // SAFETY: the layer checks the registry before reading a state.
        assert_eq!(
            unsafe { abi::free_fmu_state::<Tag>(live, &mut stale) },
            fmi2Error
        );
        assert_eq!(stale, s, "a refused free leaves the pointer");
        assert_eq!(step(live), fmi2OK, "a stale free latched the Error state");
        assert_ne!(
            another_free(k, live),
            s as usize,
            "reused at later free {k}"
        );
        assert_eq!(dropped(s_model), k > QUARANTINE, "after later free {k}");
    }
    // SAFETY: as above; no object was made since the state was dropped.
    assert_eq!(
        unsafe { abi::free_fmu_state::<Tag>(live, &mut stale) },
        fmi2Error
    );
    assert_eq!(step(live), fmi2OK);
    // SAFETY: live, freed once.
    unsafe { abi::free_instance::<Tag>(live) };
}
