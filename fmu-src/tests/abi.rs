//! The generic API layer driven through its C functions with a small test model: every type of
//! variable, tunable parameters, input derivatives, panics, and the FMU state buffers.

mod common;

use std::ffi::{c_char, c_void, CStr, CString};
use std::ptr::{null, null_mut};
use std::sync::Mutex;

use fmu_src::abi;
use fmu_src::ffi::*;
use fmu_src::Model;

use common::lag::{vars as v, Lag};

static LOG: Mutex<Vec<(usize, i32, String)>> = Mutex::new(Vec::new());

unsafe extern "C" fn logger(
    env: *mut c_void,
    _name: fmi2String,
    status: fmi2Status,
    _cat: fmi2String,
    msg: fmi2String,
) {
    // SAFETY: the layer passes a NUL-terminated message.
    let text = unsafe { CStr::from_ptr(msg) }
        .to_string_lossy()
        .into_owned();
    LOG.lock().unwrap().push((env as usize, status, text));
}

fn messages(env: usize) -> Vec<String> {
    LOG.lock()
        .unwrap()
        .iter()
        .filter(|m| m.0 == env)
        .map(|m| m.2.clone())
        .collect()
}

struct Inst {
    c: fmi2Component,
    env: usize,
}

impl Inst {
    fn new(env: usize) -> Inst {
        let functions = common::callbacks(Some(logger), env as *mut c_void);
        let c = common::instantiate::<Lag>("lag", &functions);
        Inst { c, env }
    }
    fn init(&self) {
        // SAFETY: live component.
        unsafe {
            assert_eq!(
                abi::setup_experiment::<Lag>(self.c, 0, 0.0, 0.0, 0, 0.0),
                fmi2OK
            );
            assert_eq!(abi::enter_initialization_mode::<Lag>(self.c), fmi2OK);
            assert_eq!(abi::exit_initialization_mode::<Lag>(self.c), fmi2OK);
        }
    }
    fn set(&self, vr: fmu_src::Vr, x: f64) -> fmi2Status {
        // SAFETY: one value.
        unsafe { abi::set_real::<Lag>(self.c, &vr.0, 1, &x) }
    }
    fn get(&self, vr: fmu_src::Vr) -> f64 {
        let mut x = f64::NAN;
        // SAFETY: one value.
        assert_eq!(
            unsafe { abi::get_real::<Lag>(self.c, &vr.0, 1, &mut x) },
            fmi2OK
        );
        x
    }
    fn step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: live component.
        unsafe { abi::do_step::<Lag>(self.c, t, h, 1) }
    }
    fn last(&self) -> String {
        messages(self.env).last().cloned().unwrap_or_default()
    }
    /// The instance's state, taken, serialized and freed again.
    fn serialized(&self) -> Vec<c_char> {
        let mut s: fmi2FMUstate = null_mut();
        let mut size = 0usize;
        // SAFETY: pointers valid; the size is what the layer reported.
        unsafe {
            assert_eq!(abi::get_fmu_state::<Lag>(self.c, &mut s), fmi2OK);
            assert_eq!(
                abi::serialized_fmu_state_size::<Lag>(self.c, s, &mut size),
                fmi2OK
            );
            let mut buf = vec![0 as c_char; size];
            assert_eq!(
                abi::serialize_fmu_state::<Lag>(self.c, s, buf.as_mut_ptr(), size),
                fmi2OK
            );
            assert_eq!(abi::free_fmu_state::<Lag>(self.c, &mut s), fmi2OK);
            buf
        }
    }
}

impl Drop for Inst {
    fn drop(&mut self) {
        // SAFETY: freed once.
        unsafe { abi::free_instance::<Lag>(self.c) }
    }
}

#[test]
fn table_is_well_formed_and_xml_names_every_variable() {
    fmu_src::check_table(Lag::variables()).unwrap();
    let xml = fmu_src::xml::model_description::<Lag>();
    for name in [
        "\"u\"",
        "\"y\"",
        "\"T\"",
        "\"label\"",
        "\"enabled\"",
        "\"count\"",
    ] {
        assert!(xml.contains(&format!("name={name}")), "{name} missing");
    }
    assert!(
        xml.contains("<String start=\"lag\"/>") && xml.contains("<Boolean start=\"true\"/>"),
        "{xml}"
    );
    assert!(xml.contains("variability=\"tunable\""));
    assert!(xml.contains("<Unknown index=\"2\" dependencies=\"\"/>"));
    assert!(
        xml.contains("<Unknown index=\"2\" dependencies=\"4\"/>"),
        "initial unknown y depends on y0"
    );
}

#[test]
fn strings_booleans_and_integers_round_trip() {
    let inst = Inst::new(1);
    let (label, enabled, count) = (v::label.0, v::enabled.0, v::count.0);
    let new_label = CString::new("seat 50%").unwrap();
    let p = new_label.as_ptr();
    // SAFETY: one value each; pointers valid.
    unsafe {
        assert_eq!(abi::set_string::<Lag>(inst.c, &label, 1, &p), fmi2OK);
        assert_eq!(
            abi::set_boolean::<Lag>(inst.c, &enabled, 1, &fmi2False),
            fmi2OK
        );
        assert_eq!(abi::set_integer::<Lag>(inst.c, &count, 1, &11), fmi2Error);
        assert!(
            inst.last().contains("count = 11 is above its maximum 10"),
            "{}",
            inst.last()
        );
        assert_eq!(abi::reset::<Lag>(inst.c), fmi2OK);
        assert_eq!(abi::set_string::<Lag>(inst.c, &label, 1, &p), fmi2OK);
        assert_eq!(
            abi::set_boolean::<Lag>(inst.c, &enabled, 1, &fmi2False),
            fmi2OK
        );
        assert_eq!(abi::set_integer::<Lag>(inst.c, &count, 1, &7), fmi2OK);
        assert_eq!(abi::enter_initialization_mode::<Lag>(inst.c), fmi2OK);
        let mut out: fmi2String = null();
        assert_eq!(abi::get_string::<Lag>(inst.c, &label, 1, &mut out), fmi2OK);
        assert_eq!(CStr::from_ptr(out).to_str().unwrap(), "seat 50%");
        let mut b = fmi2True;
        assert_eq!(abi::get_boolean::<Lag>(inst.c, &enabled, 1, &mut b), fmi2OK);
        assert_eq!(b, fmi2False);
        let mut i = 0;
        assert_eq!(abi::get_integer::<Lag>(inst.c, &count, 1, &mut i), fmi2OK);
        assert_eq!(i, 7);
        let null_string: fmi2String = null();
        assert_eq!(
            abi::set_string::<Lag>(inst.c, &label, 1, &null_string),
            fmi2Error
        );
    }
}

#[test]
fn tunable_parameters_change_in_step_mode_fixed_ones_do_not() {
    let inst = Inst::new(2);
    inst.init();
    assert_eq!(inst.set(v::T, 0.5), fmi2OK);
    assert_eq!(inst.set(v::y0, 1.0), fmi2Error);
    assert!(
        inst.last()
            .contains("y0 (parameter fixed) cannot be set in state StepComplete"),
        "{}",
        inst.last()
    );
    // Every error but a call in the wrong state latches the Error state.
    assert_eq!(inst.step(0.0, 0.1), fmi2Error);
    assert!(inst.last().contains("state Error"));
    // SAFETY: live component.
    assert_eq!(unsafe { abi::reset::<Lag>(inst.c) }, fmi2OK);
    inst.init();
    assert_eq!(inst.step(0.0, 0.1), fmi2OK);
    assert_eq!(inst.set(v::T, 0.0), fmi2Error);
    assert!(inst.last().contains("T = 0 is below its minimum 0.001"));
    assert_eq!(inst.step(0.1, 0.1), fmi2Error);
    assert!(inst.last().contains("state Error"));
}

#[test]
fn a_tunable_parameter_acts_from_the_next_step_on() {
    // y declares no dependency on T (none in Outputs): setting T between steps leaves y as it
    // is until the next step, which then uses the new T.
    let inst = Inst::new(20);
    assert_eq!(inst.set(v::y0, 1.0), fmi2OK);
    inst.init();
    assert_eq!(inst.step(0.0, 0.1), fmi2OK);
    let y = inst.get(v::y);
    assert_eq!(y, (-0.1f64 / 0.1).exp());
    assert_eq!(inst.set(v::T, 0.5), fmi2OK);
    assert_eq!(inst.get(v::y), y);
    assert_eq!(inst.step(0.1, 0.1), fmi2OK);
    assert_eq!(inst.get(v::y), y * (-0.1f64 / 0.5).exp());
}

/// Every variable's value (Reals by their bits, Strings by their bytes) and the serialized
/// FMU state of `inst`.
fn fingerprint(inst: &Inst) -> (Vec<Vec<u8>>, Vec<c_char>) {
    let mut values = Vec::new();
    for var in v::VARIABLES {
        let vr = var.vr.0;
        // SAFETY: one value of the variable's type each.
        let (status, bytes) = unsafe {
            match var.ty {
                fmu_src::VarType::Real => {
                    let mut x = 0.0f64;
                    let st = abi::get_real::<Lag>(inst.c, &vr, 1, &mut x);
                    (st, x.to_bits().to_le_bytes().to_vec())
                }
                fmu_src::VarType::Integer => {
                    let mut x = 0;
                    let st = abi::get_integer::<Lag>(inst.c, &vr, 1, &mut x);
                    (st, x.to_le_bytes().to_vec())
                }
                fmu_src::VarType::Boolean => {
                    let mut x = 0;
                    let st = abi::get_boolean::<Lag>(inst.c, &vr, 1, &mut x);
                    (st, x.to_le_bytes().to_vec())
                }
                fmu_src::VarType::String => {
                    let mut x: fmi2String = null();
                    let st = abi::get_string::<Lag>(inst.c, &vr, 1, &mut x);
                    (st, CStr::from_ptr(x).to_bytes().to_vec())
                }
            }
        };
        assert_eq!(status, fmi2OK, "reading {}", var.name);
        values.push(bytes);
    }
    (values, inst.serialized())
}

#[test]
fn a_call_in_the_wrong_state_is_refused_and_changes_nothing() {
    let inst = Inst::new(6);
    inst.init();
    assert_eq!(inst.set(v::u, 0.7), fmi2OK);
    assert_eq!(inst.step(0.0, 0.1), fmi2OK);
    let before = fingerprint(&inst);
    // Each is refused in StepComplete.
    // SAFETY: live component; valid arguments.
    let refused = unsafe {
        [
            abi::exit_initialization_mode::<Lag>(inst.c),
            abi::enter_initialization_mode::<Lag>(inst.c),
            abi::setup_experiment::<Lag>(inst.c, 0, 0.0, 5.0, 0, 0.0),
        ]
    };
    assert_eq!(refused, [fmi2Error; 3]);
    assert!(
        inst.last().contains("illegal call sequence"),
        "{}",
        inst.last()
    );
    let after = fingerprint(&inst);
    assert_eq!(before.0, after.0, "a value changed");
    assert_eq!(before.1, after.1, "the serialized state changed");
    assert_eq!(inst.step(0.1, 0.1), fmi2OK, "the instance carries on");
}

#[test]
fn input_derivatives_are_used_for_one_step_and_checked() {
    let inst = Inst::new(3);
    inst.init();
    let u = v::u.0;
    // SAFETY: one value each.
    unsafe {
        assert_eq!(
            abi::set_real_input_derivatives::<Lag>(inst.c, &u, 1, &1, &2.0),
            fmi2OK
        );
        let bad = Inst::new(7);
        bad.init();
        assert_eq!(
            abi::set_real_input_derivatives::<Lag>(bad.c, &u, 1, &3, &2.0),
            fmi2Error
        );
        assert!(bad
            .last()
            .contains("derivative order 3 of u is not supported"));
        let bad = Inst::new(8);
        bad.init();
        let y = v::y.0;
        assert_eq!(
            abi::set_real_input_derivatives::<Lag>(bad.c, &y, 1, &1, &2.0),
            fmi2Error
        );
        assert!(bad.last().contains("y is not a continuous input"));
    }
    // u(t) = 2 t: y follows the ramp with lag T.
    assert_eq!(inst.step(0.0, 0.1), fmi2OK);
    let (tc, t) = (0.1f64, 0.1f64);
    let exact = 2.0 * (t - tc + tc * (-t / tc).exp());
    assert!((inst.get(v::y) - exact).abs() < 1e-15);
    // Derivatives were for that step only: now u is held at its value, 0.
    let y1 = inst.get(v::y);
    assert_eq!(inst.step(0.1, 0.1), fmi2OK);
    assert!((inst.get(v::y) - y1 * (-1.0f64).exp()).abs() < 1e-15);
}

#[test]
fn a_panicking_model_returns_error_and_the_host_lives_on() {
    let inst = Inst::new(4);
    // SAFETY: one value.
    unsafe {
        assert_eq!(
            abi::setup_experiment::<Lag>(inst.c, 0, 0.0, 0.0, 0, 0.0),
            fmi2OK
        );
        assert_eq!(abi::enter_initialization_mode::<Lag>(inst.c), fmi2OK);
    }
    assert_eq!(inst.set(v::panicAt, 0.05), fmi2OK);
    // SAFETY: live component.
    assert_eq!(
        unsafe { abi::exit_initialization_mode::<Lag>(inst.c) },
        fmi2OK
    );
    assert_eq!(inst.step(0.0, 0.1), fmi2OK);
    assert_eq!(inst.step(0.1, 0.1), fmi2Error);
    assert!(
        inst.last()
            .contains("internal error (deliberate panic at t = 0.1)"),
        "{}",
        inst.last()
    );
    // SAFETY: live component.
    assert_eq!(unsafe { abi::reset::<Lag>(inst.c) }, fmi2OK);
    inst.init();
    assert_eq!(inst.step(0.0, 0.1), fmi2OK);
}

#[test]
fn fmu_state_buffers_are_checked() {
    let inst = Inst::new(5);
    inst.init();
    assert_eq!(inst.set(v::u, 1.0), fmi2OK);
    assert_eq!(inst.step(0.0, 0.1), fmi2OK);
    let mut s: fmi2FMUstate = null_mut();
    let mut size = 0usize;
    // SAFETY: pointers valid; the sizes are what the layer reported.
    unsafe {
        assert_eq!(abi::get_fmu_state::<Lag>(inst.c, &mut s), fmi2OK);
        assert_eq!(
            abi::serialized_fmu_state_size::<Lag>(inst.c, s, &mut size),
            fmi2OK
        );
        let mut buf = vec![0 as c_char; size];
        assert_eq!(
            abi::serialize_fmu_state::<Lag>(inst.c, s, buf.as_mut_ptr(), size),
            fmi2OK
        );
        let y_saved = inst.get(v::y);
        assert_eq!(inst.step(0.1, 0.1), fmi2OK);
        let mut s2: fmi2FMUstate = null_mut();
        assert_eq!(
            abi::deserialize_fmu_state::<Lag>(inst.c, buf.as_ptr(), size, &mut s2),
            fmi2OK
        );
        assert_eq!(abi::set_fmu_state::<Lag>(inst.c, s2), fmi2OK);
        assert_eq!(inst.get(v::y), y_saved);
        // Time comes back with the state: the next step starts at 0.1 again.
        assert_eq!(inst.step(0.1, 0.1), fmi2OK);
        assert_eq!(abi::free_fmu_state::<Lag>(inst.c, &mut s), fmi2OK);
        assert!(s.is_null());
        assert_eq!(
            abi::free_fmu_state::<Lag>(inst.c, &mut s),
            fmi2OK,
            "freeing null is a no-op"
        );
        assert_eq!(abi::free_fmu_state::<Lag>(inst.c, &mut s2), fmi2OK);
        let mut junk = [0u64; 8];
        assert_eq!(
            abi::set_fmu_state::<Lag>(inst.c, junk.as_mut_ptr() as fmi2FMUstate),
            fmi2Error
        );
        assert!(inst.last().contains("not a live state"), "{}", inst.last());
        // A buffer too small fails (and latches the error state).
        let other = Inst::new(9);
        other.init();
        let mut s3: fmi2FMUstate = null_mut();
        assert_eq!(abi::get_fmu_state::<Lag>(other.c, &mut s3), fmi2OK);
        assert_eq!(
            abi::serialize_fmu_state::<Lag>(other.c, s3, buf.as_mut_ptr(), 8),
            fmi2Error
        );
        assert!(other.last().contains("smaller than"));
        assert_eq!(abi::free_fmu_state::<Lag>(other.c, &mut s3), fmi2OK);
    }
}

#[test]
fn a_serialized_state_is_accepted_only_intact() {
    let inst = Inst::new(10);
    inst.init();
    assert_eq!(inst.set(v::u, 1.0), fmi2OK);
    assert_eq!(inst.step(0.0, 0.1), fmi2OK);
    let bytes = inst.serialized();
    let try_state = |data: &[c_char]| {
        let fresh = Inst::new(11);
        fresh.init();
        let mut out: fmi2FMUstate = null_mut();
        // SAFETY: `data` is valid for its length.
        let status = unsafe {
            abi::deserialize_fmu_state::<Lag>(fresh.c, data.as_ptr(), data.len(), &mut out)
        };
        if !out.is_null() {
            // SAFETY: a state we were given.
            unsafe { abi::free_fmu_state::<Lag>(fresh.c, &mut out) };
        }
        (status, fresh.last())
    };
    assert_eq!(try_state(&bytes).0, fmi2OK);
    // Every single-bit change of every byte, truncation and trailing bytes are refused.
    let (mut accepted, mut tried) = (0, 0);
    for i in 0..bytes.len() {
        for bit in 0..8 {
            let mut b = bytes.clone();
            b[i] ^= (1u8 << bit) as c_char;
            accepted += (try_state(&b).0 == fmi2OK) as usize;
            tried += 1;
        }
    }
    assert_eq!(tried, 8 * bytes.len());
    println!("{tried} single-bit changes of a {}-byte state", bytes.len());
    assert_eq!(accepted, 0, "corrupted states accepted");
    let (status, msg) = try_state(&bytes[..bytes.len() - 1]);
    assert_eq!(status, fmi2Error);
    assert!(msg.contains("truncated or with trailing bytes"), "{msg}");
    let mut longer = bytes.clone();
    longer.push(0);
    assert_eq!(try_state(&longer).0, fmi2Error);
    let (status, msg) = try_state(&bytes[..16]);
    assert_eq!(status, fmi2Error);
    assert!(msg.contains("bad header"), "{msg}");
}

#[test]
fn a_stale_or_double_free_touches_nothing() {
    // Free an instance, make another (which may reuse the address), free the first again:
    // the live one must be unharmed.
    let a = Inst::new(12);
    let stale = a.c;
    // SAFETY: a live component, freed once here; the stale copy is never dereferenced by us.
    unsafe { abi::free_instance::<Lag>(stale) };
    std::mem::forget(a);
    let b = Inst::new(13);
    b.init();
    // SAFETY: the stale pointer is only handed to the FMU, which must refuse it.
    unsafe { abi::free_instance::<Lag>(stale) };
    assert_eq!(
        b.step(0.0, 0.1),
        fmi2OK,
        "a stale free harmed a live instance"
    );
    // The same for FMU states.
    let mut s1: fmi2FMUstate = null_mut();
    // SAFETY: valid pointers.
    unsafe {
        assert_eq!(abi::get_fmu_state::<Lag>(b.c, &mut s1), fmi2OK);
        let mut stale_state = s1;
        assert_eq!(abi::free_fmu_state::<Lag>(b.c, &mut s1), fmi2OK);
        let mut s2: fmi2FMUstate = null_mut();
        assert_eq!(abi::get_fmu_state::<Lag>(b.c, &mut s2), fmi2OK);
        let other = Inst::new(14);
        other.init();
        assert_eq!(
            abi::free_fmu_state::<Lag>(other.c, &mut stale_state),
            fmi2Error
        );
        assert!(
            other.last().contains("not a live state"),
            "{}",
            other.last()
        );
        // The host's mistake, not the instance's: no Error latch, it steps on.
        assert_eq!(
            other.step(0.0, 0.1),
            fmi2OK,
            "a stale free latched the Error state"
        );
        assert_eq!(
            abi::set_fmu_state::<Lag>(b.c, s2),
            fmi2OK,
            "the live state is intact"
        );
        assert_eq!(abi::free_fmu_state::<Lag>(b.c, &mut s2), fmi2OK);
    }
}

#[test]
fn status_functions_without_a_status_discard() {
    let inst = Inst::new(15);
    inst.init();
    // SAFETY: live component.
    unsafe {
        assert_eq!(abi::get_status::<Lag>(inst.c), fmi2Discard);
        assert_eq!(abi::get_integer_status::<Lag>(inst.c), fmi2Discard);
        assert_eq!(abi::get_string_status::<Lag>(inst.c), fmi2Discard);
    }
    assert_eq!(inst.step(0.0, 0.1), fmi2OK, "a Discard changes nothing");
}

#[test]
fn start_times_and_steps_beyond_the_models_bounds_fail_by_name() {
    let (first, last) = Lag::START_TIMES;
    for start in [first - 1.0, last * 2.0, 1e300] {
        let inst = Inst::new(16);
        // SAFETY: live component.
        let status = unsafe { abi::setup_experiment::<Lag>(inst.c, 0, 0.0, start, 0, 0.0) };
        assert_eq!(status, fmi2Error, "startTime {start}");
        assert!(inst.last().contains("startTime"), "{}", inst.last());
    }
    let inst = Inst::new(17);
    inst.init();
    assert_eq!(inst.step(0.0, 1e300), fmi2Error);
    assert!(
        inst.last().contains("communicationStepSize") && inst.last().contains("at most"),
        "{}",
        inst.last()
    );
    // A step at the bound is served.
    let inst = Inst::new(18);
    inst.init();
    assert_eq!(inst.step(0.0, Lag::MAX_STEP), fmi2OK);
}

/// The GUID and the serialized state's bytes are interface: a change to either strands the
/// committed modelDescription.xml files and every state a host saved. Pinned from the layer
/// before its modules were split.
#[test]
fn guid_and_serialized_state_are_pinned() {
    assert_eq!(
        fmu_src::guid::<Lag>(),
        "{1ade2e8d-d8bc-d369-9079-8c7e35c5c628}"
    );
    let inst = Inst::new(19);
    inst.init();
    assert_eq!(inst.set(v::u, 1.0), fmi2OK);
    assert_eq!(inst.step(0.0, 0.1), fmi2OK);
    let (_, state) = fingerprint(&inst);
    let hex: String = state.iter().map(|&b| format!("{:02x}", b as u8)).collect();
    // Header (magic, GUID tag, length, checksum), then the postcard payload.
    let pinned = concat!(
        "464d55535243303269d3bcd88d2ede1ae60000000000000073735d3b221fab71e9a6f3c5ddd18bef",
        "1a029a9999999999b93f00000000000000000000000800000000000000f03f006488e9e4543ae43f",
        "009a9999999999b93f00000000000000000003036c616702010106000000000065cdcd4108000000",
        "00000000000000000000000000000000000000000000000000000000000000000000000000000000",
        "00000000000000000000000000000000000000000000000000000000000000000000000000000000",
        "00000000000000000000000000000000000000000000000000000000000000000000000000000000",
        "00000000000800000000000000006488e9e4543ae43f",
    );
    assert_eq!(hex, pinned);
}
