//! The FMI 3.0 C types, as in `fmi3PlatformTypes.h` and `fmi3FunctionTypes.h`: the part of the
//! shared types the FMI 3.0 Co-Simulation layer of `fmu-src` exports with.
//!
//! `fmi3Boolean` is C's `bool`; the layer reads it as a byte ([`fmi3Byte`]), so that a host's
//! value other than 0 and 1 is not undefined behaviour in Rust.

use std::ffi::{c_char, c_int, c_void};

pub type fmi3Instance = *mut c_void;
pub type fmi3InstanceEnvironment = *mut c_void;
pub type fmi3FMUState = *mut c_void;
pub type fmi3ValueReference = u32;
pub type fmi3Float32 = f32;
pub type fmi3Float64 = f64;
pub type fmi3Int8 = i8;
pub type fmi3UInt8 = u8;
pub type fmi3Int16 = i16;
pub type fmi3UInt16 = u16;
pub type fmi3Int32 = i32;
pub type fmi3UInt32 = u32;
pub type fmi3Int64 = i64;
pub type fmi3UInt64 = u64;
/// C `bool`, one byte on every platform FMI 3.0 names.
pub type fmi3Boolean = u8;
pub type fmi3Char = c_char;
pub type fmi3String = *const fmi3Char;
pub type fmi3Byte = u8;
pub type fmi3Binary = *const fmi3Byte;
pub type fmi3Clock = u8;

pub const fmi3True: fmi3Boolean = 1;
pub const fmi3False: fmi3Boolean = 0;

pub type fmi3Status = c_int;
pub const fmi3OK: fmi3Status = 0;
pub const fmi3Warning: fmi3Status = 1;
pub const fmi3Discard: fmi3Status = 2;
pub const fmi3Error: fmi3Status = 3;
pub const fmi3Fatal: fmi3Status = 4;

pub type fmi3DependencyKind = c_int;
pub type fmi3IntervalQualifier = c_int;

pub type fmi3LogMessageCallback =
    Option<unsafe extern "C" fn(fmi3InstanceEnvironment, fmi3Status, fmi3String, fmi3String)>;
pub type fmi3IntermediateUpdateCallback = Option<
    unsafe extern "C" fn(
        fmi3InstanceEnvironment,
        fmi3Float64,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        fmi3Boolean,
        *mut fmi3Boolean,
        *mut fmi3Float64,
    ),
>;
pub type fmi3ClockUpdateCallback = Option<unsafe extern "C" fn(fmi3InstanceEnvironment)>;
pub type fmi3LockPreemptionCallback = Option<unsafe extern "C" fn()>;
pub type fmi3UnlockPreemptionCallback = Option<unsafe extern "C" fn()>;

/// The version string `fmi3GetVersion` returns.
pub const fmi3Version: &std::ffi::CStr = c"3.0";

/// The C name of a status, e.g. "fmi3Warning".
pub fn status_name(s: fmi3Status) -> &'static str {
    match s {
        fmi3OK => "fmi3OK",
        fmi3Warning => "fmi3Warning",
        fmi3Discard => "fmi3Discard",
        fmi3Error => "fmi3Error",
        fmi3Fatal => "fmi3Fatal",
        _ => "unknown status",
    }
}

/// The platform folder of FMI 3.0 binaries on this machine (`<arch>-<sys>`).
pub fn platform_folder() -> &'static str {
    match (std::env::consts::ARCH, std::env::consts::OS) {
        ("x86_64", "windows") => "x86_64-windows",
        ("x86_64", "macos") => "x86_64-darwin",
        ("aarch64", "macos") => "aarch64-darwin",
        ("aarch64", "linux") => "aarch64-linux",
        _ => "x86_64-linux",
    }
}
