//! The packaging exports of `export_fmi2!` (`fmuSrcModelDescription`, `fmuSrcDocumentation`)
//! return null when making their text panics, rather than unwinding into the C caller (which
//! aborts the process), and make it on a later call once it can be made. Its own test binary:
//! the macro exports unmangled symbols.

mod common;

use std::ffi::CStr;
use std::sync::atomic::{AtomicBool, Ordering};

use fmu_src::{Model, ModelError, ModelInfo, Store, Variable};
use serde::{Deserialize, Serialize};

#[allow(non_upper_case_globals)]
mod vars {
    use fmu_src::Variable;
    fmu_src::variables! {
        y = Variable::real_output("a value").depends_on(&[]).initially_depends_on(&[]);
    }
}

/// While set, the variable table panics (as a table a build script got wrong might).
static BROKEN: AtomicBool = AtomicBool::new(true);

#[derive(Clone, Serialize, Deserialize)]
struct Texts;

impl Model for Texts {
    const INFO: ModelInfo = common::info("Texts", "a table that panics while BROKEN", 0.1);
    fn variables() -> &'static [Variable] {
        assert!(!BROKEN.load(Ordering::SeqCst), "deliberately broken table");
        vars::VARIABLES
    }
    fn new(_: &Store) -> Self {
        Texts
    }
    fn initialize(&mut self, _: &mut Store, _: f64) -> Result<(), ModelError> {
        Ok(())
    }
    fn do_step(&mut self, _: &mut Store, _: f64, _: f64) -> Result<(), ModelError> {
        Ok(())
    }
}

fmu_src::export_fmi2!(Texts);

#[test]
fn a_panic_making_a_packaging_text_gives_null_and_a_later_call_the_text() {
    let texts = [
        fmi2_exports::fmuSrcModelDescription as extern "C" fn() -> *const std::ffi::c_char,
        fmi2_exports::fmuSrcDocumentation,
    ];
    for text in texts {
        assert!(text().is_null());
    }
    BROKEN.store(false, Ordering::SeqCst);
    for (text, start) in texts.into_iter().zip(["<?xml", "<!DOCTYPE html>"]) {
        let p = text();
        assert!(!p.is_null());
        // SAFETY: non-null: a static NUL-terminated string.
        let s = unsafe { CStr::from_ptr(p) }.to_str().unwrap();
        assert!(s.starts_with(start), "{s}");
        assert_eq!(text(), p, "made once");
    }
}
