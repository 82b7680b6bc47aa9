//! Loading an FMU and calling it: the unpacked archive, the resolved FMI 2.0 or FMI 3.0
//! functions, and a safe instance type whose calls return `Result`, the same for both versions.

use std::ffi::{c_int, c_void, CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};

use crate::description::ModelDescription;
use crate::Error;

use fmi2::fmi3;
use fmi2::*;

use crate::api3::Api3;

pub use fmi2::status_name;
pub type FmuStatePtr = fmi2FMUstate;
type Str = fmi2String;

extern "C" {
    /// The variadic logger, in logger.c.
    fn fmi_master_logger(
        env: fmi2ComponentEnvironment,
        instance: Str,
        status: fmi2Status,
        cat: Str,
        msg: Str,
        ...
    );
}

/// A table of an FMI version's functions, resolved from a binary: `$name` with one field per
/// function, and `$name::load`.
macro_rules! fmi_api {
    ($(#[$doc:meta])* $name:ident { $( $field:ident : $sym:literal => $ty:ty ; )* }) => {
        $(#[$doc])*
        #[allow(non_snake_case)]
        pub struct $name {
            $( pub $field: $ty, )*
            _lib: libloading::Library,
        }

        impl $name {
            /// Resolves all functions; names every one that is missing.
            pub(crate) fn load(path: &Path, label: &str) -> Result<$name, Error> {
                // SAFETY: loading an FMU binary runs its initializers; that is what importing
                // an FMU means, and the archive was chosen by the caller.
                let lib = unsafe { libloading::Library::new(path) }
                    .map_err(|e| Error::Library(format!("{label}: {}", chain(&e))))?;
                let mut missing = Vec::new();
                $(
                    // SAFETY: the symbol has the FMI 2.0 signature declared in fmi2.
                    let $field = unsafe { lib.get::<$ty>($sym.as_bytes()) }
                        .map(|s| *s)
                        .map_err(|_| missing.push($sym.to_string()))
                        .ok();
                )*
                if !missing.is_empty() {
                    return Err(Error::MissingFunctions(missing));
                }
                Ok($name { $( $field: $field.expect("checked above"), )* _lib: lib })
            }
        }
    };
}
pub(crate) use fmi_api;

fmi_api! {
    /// Every FMI 2.0 common and co-simulation function, resolved from the binary.
    Api {
    get_types_platform: "fmi2GetTypesPlatform" => fmi2GetTypesPlatformTYPE;
    get_version: "fmi2GetVersion" => fmi2GetVersionTYPE;
    set_debug_logging: "fmi2SetDebugLogging" => fmi2SetDebugLoggingTYPE;
    instantiate: "fmi2Instantiate" => fmi2InstantiateTYPE;
    free_instance: "fmi2FreeInstance" => fmi2FreeInstanceTYPE;
    setup_experiment: "fmi2SetupExperiment" => fmi2SetupExperimentTYPE;
    enter_initialization_mode: "fmi2EnterInitializationMode" => fmi2EnterInitializationModeTYPE;
    exit_initialization_mode: "fmi2ExitInitializationMode" => fmi2ExitInitializationModeTYPE;
    terminate: "fmi2Terminate" => fmi2TerminateTYPE;
    reset: "fmi2Reset" => fmi2ResetTYPE;
    get_real: "fmi2GetReal" => fmi2GetRealTYPE;
    get_integer: "fmi2GetInteger" => fmi2GetIntegerTYPE;
    get_boolean: "fmi2GetBoolean" => fmi2GetBooleanTYPE;
    get_string: "fmi2GetString" => fmi2GetStringTYPE;
    set_real: "fmi2SetReal" => fmi2SetRealTYPE;
    set_integer: "fmi2SetInteger" => fmi2SetIntegerTYPE;
    set_boolean: "fmi2SetBoolean" => fmi2SetBooleanTYPE;
    set_string: "fmi2SetString" => fmi2SetStringTYPE;
    get_fmu_state: "fmi2GetFMUstate" => fmi2GetFMUstateTYPE;
    set_fmu_state: "fmi2SetFMUstate" => fmi2SetFMUstateTYPE;
    free_fmu_state: "fmi2FreeFMUstate" => fmi2FreeFMUstateTYPE;
    serialized_fmu_state_size: "fmi2SerializedFMUstateSize" => fmi2SerializedFMUstateSizeTYPE;
    serialize_fmu_state: "fmi2SerializeFMUstate" => fmi2SerializeFMUstateTYPE;
    deserialize_fmu_state: "fmi2DeSerializeFMUstate" => fmi2DeSerializeFMUstateTYPE;
    get_directional_derivative: "fmi2GetDirectionalDerivative" => fmi2GetDirectionalDerivativeTYPE;
    set_real_input_derivatives: "fmi2SetRealInputDerivatives" => fmi2SetRealInputDerivativesTYPE;
    get_real_output_derivatives: "fmi2GetRealOutputDerivatives" => fmi2GetRealOutputDerivativesTYPE;
    do_step: "fmi2DoStep" => fmi2DoStepTYPE;
    cancel_step: "fmi2CancelStep" => fmi2CancelStepTYPE;
    get_status: "fmi2GetStatus" => fmi2GetStatusTYPE;
    get_real_status: "fmi2GetRealStatus" => fmi2GetRealStatusTYPE;
    get_integer_status: "fmi2GetIntegerStatus" => fmi2GetIntegerStatusTYPE;
    get_boolean_status: "fmi2GetBooleanStatus" => fmi2GetBooleanStatusTYPE;
    get_string_status: "fmi2GetStringStatus" => fmi2GetStringStatusTYPE;
}
}

/// The first problems of a description, joined, with how many more there are: a hostile
/// description can have thousands, and a message must stay readable.
fn first(problems: &[String]) -> String {
    const SHOWN: usize = 8;
    let mut text = problems
        .iter()
        .take(SHOWN)
        .map(|p| crate::archive::clip(p, 200))
        .collect::<Vec<_>>()
        .join("; ");
    if problems.len() > SHOWN {
        text.push_str(&format!("; and {} more", problems.len() - SHOWN));
    }
    text
}

/// The functions of an FMU's binary: FMI 2.0's or FMI 3.0's, as its description says.
pub enum Binding {
    Fmi2(Api),
    Fmi3(Api3),
}

/// An unpacked FMU with its binary loaded.
pub struct Fmu {
    pub description: ModelDescription,
    /// What [`crate::validate`] found in the model description (empty when not checked).
    pub problems: Vec<String>,
    pub binding: Binding,
    dir: crate::archive::Unpacked,
}

/// How an archive is opened: where it is unpacked, how its description is checked, and the
/// limits of [`crate::archive`].
#[derive(Debug, Clone)]
pub struct OpenOptions {
    pub parent: PathBuf,
    pub validation: crate::Validation,
    pub limits: crate::archive::Limits,
}

impl Default for OpenOptions {
    fn default() -> OpenOptions {
        OpenOptions {
            parent: std::env::temp_dir(),
            validation: crate::Validation::Warn,
            limits: crate::archive::Limits::default(),
        }
    }
}

/// The largest model description read (a real one is some kB to a few MB).
pub const DESCRIPTION_LIMIT: u64 = 64 << 20;

/// Whether `id` is a C identifier, as the standard requires of a modelIdentifier (it names
/// the binary and prefixes its functions; a path here would make the master load that path).
pub fn is_c_identifier(id: &str) -> bool {
    id.chars()
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && id.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
}

impl Fmu {
    /// Unpacks `path` into a temporary directory, reads its model description and resolves all
    /// FMI functions from `binaries/<platform>/<modelIdentifier>.so`.
    pub fn open(path: impl AsRef<Path>) -> Result<Arc<Fmu>, Error> {
        Self::open_opts(path, &OpenOptions::default())
    }

    /// [`Fmu::open`], unpacking into a new directory under `parent`.
    pub fn open_in(path: impl AsRef<Path>, parent: &Path) -> Result<Arc<Fmu>, Error> {
        Self::open_with(path, parent, crate::Validation::Warn)
    }

    /// [`Fmu::open_in`] with the model description checked as `validation` says: problems
    /// logged as warnings and kept in [`Fmu::problems`], or the FMU refused with them.
    pub fn open_with(
        path: impl AsRef<Path>,
        parent: &Path,
        validation: crate::Validation,
    ) -> Result<Arc<Fmu>, Error> {
        Self::open_opts(
            path,
            &OpenOptions {
                parent: parent.to_owned(),
                validation,
                ..OpenOptions::default()
            },
        )
    }

    /// Unpacks and checks `path` as `o` says, without loading its binary: the unpacked
    /// archive, its model description and its problems.
    pub fn inspect(
        path: impl AsRef<Path>,
        o: &OpenOptions,
    ) -> Result<(crate::archive::Unpacked, ModelDescription, Vec<String>), Error> {
        let path = path.as_ref();
        let dir = crate::archive::unpack(path, &o.parent, &o.limits)?;
        let md_path = dir.resolve("modelDescription.xml", "the model description")?;
        let label = format!("{}: modelDescription.xml", path.display());
        let xml = crate::archive::read_text(&md_path, DESCRIPTION_LIMIT)
            .map_err(|e| Error::Description(format!("{label}: {e}")))?;
        // The nesting is checked by `validate` and `ModelDescription::parse` themselves. An
        // FMI 3.0 description is checked once read (`validate3`).
        let fmi3 = crate::description3::fmi_version(&xml).is_ok_and(|v| v.starts_with("3."));
        let mut problems = match o.validation {
            crate::Validation::Off => Vec::new(),
            _ if fmi3 => Vec::new(),
            _ => crate::validate(&xml).map_err(|e| match e {
                Error::Description(m) => Error::Description(format!("{label}: {m}")),
                e => e,
            })?,
        };
        if !problems.is_empty() {
            if o.validation == crate::Validation::Refuse {
                return Err(Error::Description(format!("{label}: {}", first(&problems))));
            }
            for p in &problems {
                log::warn!("{label}: {p}");
            }
        }
        let description = ModelDescription::parse(&xml).map_err(|e| match e {
            Error::Description(m) if !problems.is_empty() => {
                Error::Description(format!("{label}: {m} (its problems: {})", first(&problems)))
            }
            Error::Description(m) => Error::Description(format!("{label}: {m}")),
            e => e,
        })?;
        if fmi3 && o.validation != crate::Validation::Off {
            problems = crate::validate::validate3(&description);
            if !problems.is_empty() {
                if o.validation == crate::Validation::Refuse {
                    return Err(Error::Description(format!("{label}: {}", first(&problems))));
                }
                for p in &problems {
                    log::warn!("{label}: {p}");
                }
            }
        }
        let id = &description.model_identifier;
        if !is_c_identifier(id) {
            return Err(Error::Description(format!(
                "{label}: modelIdentifier {:?} is not a C identifier (it names the binary: \
                 refused)",
                crate::archive::short_text(id)
            )));
        }
        Ok((dir, description, problems))
    }

    /// [`Fmu::open`] as `o` says.
    pub fn open_opts(path: impl AsRef<Path>, o: &OpenOptions) -> Result<Arc<Fmu>, Error> {
        let path = path.as_ref();
        let (dir, description, problems) = Self::inspect(path, o)?;
        let fmi3 = description.fmi_version.starts_with("3.");
        let rel = format!(
            "binaries/{}/{}{}",
            if fmi3 {
                fmi3::platform_folder()
            } else {
                platform_folder()
            },
            description.model_identifier,
            std::env::consts::DLL_SUFFIX
        );
        let lib = dir.resolve(&rel, "the binary").map_err(|_| {
            Error::Library(format!(
                "{}: {rel}: no such binary for this platform in the archive",
                path.display()
            ))
        })?;
        let label = format!("{}: {rel}", path.display());
        check_binary(&lib).map_err(|e| Error::Library(format!("{label}: {e}")))?;
        let binding = if fmi3 {
            Binding::Fmi3(Api3::load(&lib, &label)?)
        } else {
            Binding::Fmi2(Api::load(&lib, &label)?)
        };
        Ok(Arc::new(Fmu {
            description,
            problems,
            binding,
            dir,
        }))
    }

    /// The FMI 2.0 functions, if it is an FMI 2.0 FMU.
    pub fn api(&self) -> Option<&Api> {
        match &self.binding {
            Binding::Fmi2(a) => Some(a),
            Binding::Fmi3(_) => None,
        }
    }

    /// Whether it is an FMI 3.0 FMU.
    pub fn is_fmi3(&self) -> bool {
        matches!(self.binding, Binding::Fmi3(_))
    }

    /// The `resources` directory as a file URI (RFC 3986, RFC 8089): `file:///...`, every byte
    /// of the path but unreserved characters and `/` percent-encoded.
    pub fn resource_uri(&self) -> String {
        file_uri(&self.dir.path().join("resources"))
    }

    pub fn unpacked_dir(&self) -> PathBuf {
        self.dir.path().to_owned()
    }

    /// The bytes its archive unpacked to.
    pub fn unpacked_bytes(&self) -> u64 {
        self.dir.bytes
    }
}

/// Refuses a file that is not a shared library of this platform before the loader sees it
/// (its own messages for a corrupt file can be misleading).
fn check_binary(lib: &Path) -> Result<(), String> {
    let mut head = [0u8; 4];
    let n = std::fs::File::open(lib)
        .and_then(|mut f| std::io::Read::read(&mut f, &mut head))
        .map_err(|e| e.to_string())?;
    let expected: &[u8] = match std::env::consts::OS {
        "linux" => b"\x7fELF",
        _ => return Ok(()),
    };
    if &head[..n] != expected {
        return Err(format!(
            "not an ELF shared library (it starts with {:02x?}, {} bytes in all)",
            &head[..n],
            std::fs::metadata(lib).map(|m| m.len()).unwrap_or(0)
        ));
    }
    Ok(())
}

/// `path` (absolute) as a `file:///` URI, percent-encoded.
pub fn file_uri(path: &Path) -> String {
    #[cfg(unix)]
    let bytes = std::os::unix::ffi::OsStrExt::as_bytes(path.as_os_str()).to_vec();
    // Elsewhere the UTF-8 of the path with `/` separators, under a leading `/`.
    #[cfg(not(unix))]
    let bytes = format!("/{}", path.to_string_lossy().replace('\\', "/")).into_bytes();
    let mut uri = String::from("file://");
    for &b in &bytes {
        if b.is_ascii_alphanumeric() || b"-._~/".contains(&b) {
            uri.push(b as char);
        } else {
            uri.push_str(&format!("%{b:02X}"));
        }
    }
    uri
}

/// An error with its sources, as `outer: inner: ...` (libloading says only "dlopen failed" and
/// keeps the loader's reason in its source).
pub(crate) fn chain(e: &dyn std::error::Error) -> String {
    let mut text = e.to_string();
    let mut source = e.source();
    while let Some(s) = source {
        let inner = s.to_string();
        if !text.contains(&inner) {
            text.push_str(": ");
            text.push_str(&inner);
        }
        source = s.source();
    }
    text
}

fn platform_folder() -> &'static str {
    match (std::env::consts::OS, std::env::consts::ARCH) {
        ("windows", "x86") => "win32",
        ("windows", _) => "win64",
        ("macos", _) => "darwin64",
        ("linux", "x86") => "linux32",
        _ => "linux64",
    }
}

/// One message an FMU logged.
#[derive(Debug, Clone, PartialEq)]
pub struct LogMessage {
    pub instance: String,
    pub status: i32,
    pub category: String,
    pub message: String,
}

/// Collects an instance's messages and forwards them to the `log` crate.
#[derive(Default)]
struct LogSink {
    /// The instance's name, for FMI 3.0's messages (which do not carry it).
    name: CString,
    messages: Mutex<Vec<LogMessage>>,
    /// The number of messages, read on every call without taking the lock.
    count: std::sync::atomic::AtomicUsize,
}

/// # Safety
/// Called by logger.c with the environment pointer we registered and valid C strings.
#[no_mangle]
#[allow(non_upper_case_globals)] // the fmi2 status names in patterns
unsafe extern "C" fn fmi_master_log(
    env: *mut c_void,
    instance: Str,
    status: fmi2Status,
    cat: Str,
    msg: Str,
) {
    let _ = std::panic::catch_unwind(|| {
        let text = |p: Str| {
            if p.is_null() {
                String::new()
            } else {
                // SAFETY: the FMU passes NUL-terminated strings.
                unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
            }
        };
        let m = LogMessage {
            instance: text(instance),
            status,
            category: text(cat),
            message: text(msg),
        };
        let level = match status {
            fmi2OK => log::Level::Info,
            fmi2Warning | fmi2Discard => log::Level::Warn,
            _ => log::Level::Error,
        };
        log::log!(target: "fmu", level, "[{}] {} {}: {}", m.instance, status_name(status), m.category, m.message);
        if !env.is_null() {
            // SAFETY: env is the LogSink owned by the Instance, alive as long as the component.
            let sink = unsafe { &*(env as *const LogSink) };
            if let Ok(mut v) = sink.messages.lock() {
                v.push(m);
                sink.count
                    .store(v.len(), std::sync::atomic::Ordering::Release);
            }
        }
    });
}

/// FMI 3.0's log callback: not printf-like, no instance name (the sink has it).
///
/// # Safety
/// Called by the FMU with the environment pointer we registered and valid C strings.
unsafe extern "C" fn fmi3_log(
    env: fmi3::fmi3InstanceEnvironment,
    status: fmi3::fmi3Status,
    cat: fmi3::fmi3String,
    msg: fmi3::fmi3String,
) {
    let _ = std::panic::catch_unwind(|| {
        let name = if env.is_null() {
            c"".as_ptr()
        } else {
            // SAFETY: env is the LogSink owned by the Instance, alive as long as the instance.
            unsafe { &*(env as *const LogSink) }.name.as_ptr()
        };
        // SAFETY: as documented; the statuses of FMI 2.0 and 3.0 share their values.
        unsafe { fmi_master_log(env, name, status, cat, msg) }
    });
}

unsafe extern "C" fn allocate(n: usize, size: usize) -> *mut c_void {
    // SAFETY: calloc with any sizes is sound; it returns null on failure.
    unsafe { libc::calloc(n, size) }
}

unsafe extern "C" fn release(p: *mut c_void) {
    // SAFETY: only pointers from `allocate` are passed back by the FMU.
    unsafe { libc::free(p) }
}

/// A handle to an FMU state held by an instance; free it with [`Instance::free_state`].
#[derive(Debug)]
pub struct FmuState(FmuStatePtr);

/// fmi2StatusKind values.
pub const LAST_SUCCESSFUL_TIME: fmi2StatusKind = fmi2LastSuccessfulTime;
pub const TERMINATED: fmi2StatusKind = fmi2Terminated;

/// What became of a step.
#[derive(Debug, Clone, PartialEq)]
pub enum Step {
    Done,
    /// fmi2Discard: the FMU could not complete the step, or asks to end the simulation.
    Discarded {
        terminated: bool,
        last_successful_time: Option<f64>,
        messages: Vec<String>,
    },
}

/// A value of any FMI 2.0 type (an Enumeration's is its Integer).
#[derive(Debug, Clone, PartialEq)]
pub enum Value {
    Real(f64),
    Integer(i32),
    Boolean(bool),
    String(String),
}

impl Value {
    /// The number a numeric value stands for (Boolean 0 or 1); NaN for a String.
    pub fn as_f64(&self) -> f64 {
        match self {
            Value::Real(x) => *x,
            Value::Integer(i) => *i as f64,
            Value::Boolean(b) => *b as i32 as f64,
            Value::String(_) => f64::NAN,
        }
    }

    /// Parses `text` as a value of `ty` (Booleans as true/false or 1/0).
    pub fn parse(ty: crate::VarType, text: &str) -> Result<Value, String> {
        use crate::VarType as T;
        let t = text.trim();
        let bad = || format!("{text:?} is not a {ty:?}");
        Ok(match ty {
            T::Real => Value::Real(t.parse().map_err(|_| bad())?),
            T::Integer | T::Enumeration => Value::Integer(match t.parse::<i32>() {
                Ok(i) => i,
                // "3.0" from a tool that writes every column as a float.
                Err(_) => {
                    let x: f64 = t.parse().map_err(|_| bad())?;
                    if x.fract() != 0.0 || x.abs() > i32::MAX as f64 {
                        return Err(bad());
                    }
                    x as i32
                }
            }),
            T::Boolean => Value::Boolean(match t.to_ascii_lowercase().as_str() {
                "true" | "1" | "1.0" => true,
                "false" | "0" | "0.0" => false,
                _ => return Err(bad()),
            }),
            T::String => Value::String(text.to_owned()),
        })
    }

    /// As text for a CSV cell: Reals with full precision, Booleans as 1 / 0.
    pub fn to_text(&self) -> String {
        match self {
            Value::Real(x) => format!("{x:e}"),
            Value::Integer(i) => i.to_string(),
            Value::Boolean(b) => (*b as i32).to_string(),
            Value::String(s) => s.clone(),
        }
    }
}

/// A co-simulation instance. Its methods check the status of every call: OK and Warning are
/// `Ok`, anything else an [`Error::Call`] with the messages the FMU logged during the call. One
/// type for FMI 2.0 and FMI 3.0 FMUs: each call goes to the API its binary has.
pub struct Instance {
    fmu: Arc<Fmu>,
    c: fmi2Component,
    sink: Box<LogSink>,
    _callbacks: Option<Box<fmi2CallbackFunctions>>,
    /// FMI 3.0 takes the experiment's times on entering initialization mode.
    experiment: (f64, Option<f64>),
    pub name: String,
}

// SAFETY: an FMI instance may be used from any one thread at a time; `Instance` is not Sync.
unsafe impl Send for Instance {}

impl Instance {
    /// Instantiates a co-simulation slave with the GUID (instantiation token) of the model
    /// description.
    pub fn new(fmu: &Arc<Fmu>, name: &str, logging_on: bool) -> Result<Instance, Error> {
        let guid = fmu.description.guid.clone();
        Self::with_guid(fmu, name, &guid, logging_on)
    }

    /// Instantiates with an explicit GUID (a wrong one must make the FMU refuse).
    pub fn with_guid(
        fmu: &Arc<Fmu>,
        name: &str,
        guid: &str,
        logging_on: bool,
    ) -> Result<Instance, Error> {
        Self::instantiate_as(fmu, name, guid, 1, logging_on)
    }

    /// Instantiates with an explicit GUID and fmuType (0 model exchange, 1 co-simulation; an
    /// FMI 3.0 FMU is instantiated for Co-Simulation, whatever `fmu_type` says).
    pub fn instantiate_as(
        fmu: &Arc<Fmu>,
        name: &str,
        guid: &str,
        fmu_type: i32,
        logging_on: bool,
    ) -> Result<Instance, Error> {
        let cname = cstring(name)?;
        let sink = Box::new(LogSink {
            name: cname.clone(),
            ..LogSink::default()
        });
        let env = &*sink as *const LogSink as fmi2ComponentEnvironment;
        let cguid = cstring(guid)?;
        let (c, callbacks) = match &fmu.binding {
            Binding::Fmi2(api) => {
                let callbacks = Box::new(fmi2CallbackFunctions {
                    logger: Some(fmi_master_logger),
                    allocateMemory: Some(allocate),
                    freeMemory: Some(release),
                    stepFinished: None,
                    componentEnvironment: env,
                });
                let uri = cstring(&fmu.resource_uri())?;
                // SAFETY: all strings are valid for the call; the callbacks and sink are boxed
                // and live as long as the instance.
                let c = unsafe {
                    (api.instantiate)(
                        cname.as_ptr(),
                        fmu_type,
                        cguid.as_ptr(),
                        uri.as_ptr(),
                        &*callbacks,
                        0,
                        logging_on as fmi2Boolean,
                    )
                };
                (c, Some(callbacks))
            }
            Binding::Fmi3(api) => {
                // FMI 3.0 passes the resources as a path ending in a separator.
                let mut path = fmu.unpacked_dir().join("resources").display().to_string();
                path.push(std::path::MAIN_SEPARATOR);
                let path = cstring(&path)?;
                // SAFETY: as above; no event mode, no early return, no intermediate update.
                let c = unsafe {
                    (api.instantiate)(
                        cname.as_ptr(),
                        cguid.as_ptr(),
                        path.as_ptr(),
                        fmi3::fmi3False,
                        logging_on as fmi3::fmi3Boolean,
                        fmi3::fmi3False,
                        fmi3::fmi3False,
                        std::ptr::null(),
                        0,
                        env,
                        Some(fmi3_log),
                        None,
                    )
                };
                (c, None)
            }
        };
        if c.is_null() {
            let messages = sink.messages.lock().map(|m| m.clone()).unwrap_or_default();
            return Err(Error::Instantiate {
                model: fmu.description.model_identifier.clone(),
                messages: messages.into_iter().map(|m| m.message).collect(),
            });
        }
        Ok(Instance {
            fmu: fmu.clone(),
            c,
            sink,
            _callbacks: callbacks,
            experiment: (0.0, None),
            name: name.to_owned(),
        })
    }

    pub fn fmu(&self) -> &Arc<Fmu> {
        &self.fmu
    }

    pub fn description(&self) -> &ModelDescription {
        &self.fmu.description
    }

    /// The raw component and FMI 2.0 functions, for calls this type does not wrap (e.g. to test
    /// an FMU's handling of illegal calls). Panics for an FMI 3.0 FMU (see [`Instance::raw3`]).
    pub fn raw(&self) -> (&Api, fmi2Component) {
        (
            self.fmu
                .api()
                .expect("Instance::raw of an FMI 3.0 FMU: use raw3"),
            self.c,
        )
    }

    /// The raw component (FMI 2.0) or instance (FMI 3.0) pointer.
    pub fn handle(&self) -> *mut c_void {
        self.c
    }

    /// The raw instance and FMI 3.0 functions, if it is an FMI 3.0 FMU.
    pub fn raw3(&self) -> Option<(&Api3, fmi3::fmi3Instance)> {
        match &self.fmu.binding {
            Binding::Fmi3(a) => Some((a, self.c)),
            Binding::Fmi2(_) => None,
        }
    }

    /// Every message logged so far.
    pub fn messages(&self) -> Vec<LogMessage> {
        self.sink
            .messages
            .lock()
            .map(|m| m.clone())
            .unwrap_or_default()
    }

    fn message_count(&self) -> usize {
        self.sink.count.load(std::sync::atomic::Ordering::Acquire)
    }

    /// Turns a status into a Result, with the messages logged since `mark`.
    pub fn check(&self, function: &str, status: fmi2Status, mark: usize) -> Result<(), Error> {
        if status == fmi2OK || status == fmi2Warning {
            return Ok(());
        }
        let messages = self
            .sink
            .messages
            .lock()
            .map(|m| m[mark.min(m.len())..].to_vec())
            .unwrap_or_default();
        Err(Error::Call {
            instance: self.name.clone(),
            function: function.to_owned(),
            status,
            messages: messages.into_iter().map(|m| m.message).collect(),
        })
    }

    /// An FMI 2.0 call (an FMI 3.0 FMU has none: an error naming it).
    fn call(
        &self,
        function: &str,
        f: impl FnOnce(&Api, fmi2Component) -> fmi2Status,
    ) -> Result<(), Error> {
        let Some(api) = self.fmu.api() else {
            return Err(self.not_in_fmi3(function));
        };
        let mark = self.message_count();
        let status = f(api, self.c);
        self.check(function, status, mark)
    }

    /// An FMI 3.0 call; `Some` for an FMI 3.0 FMU.
    fn call3(
        &self,
        function: &str,
        f: impl FnOnce(&Api3, fmi3::fmi3Instance) -> fmi3::fmi3Status,
    ) -> Option<Result<(), Error>> {
        let Binding::Fmi3(api) = &self.fmu.binding else {
            return None;
        };
        let mark = self.message_count();
        let status = f(api, self.c);
        Some(self.check(function, status, mark))
    }

    fn not_in_fmi3(&self, function: &str) -> Error {
        Error::Call {
            instance: self.name.clone(),
            function: function.to_owned(),
            status: fmi2Error,
            messages: vec![format!(
                "{} is an FMI 3.0 FMU, which has no {function}",
                self.fmu.description.model_identifier
            )],
        }
    }

    pub fn set_debug_logging(&mut self, on: bool, categories: &[&str]) -> Result<(), Error> {
        let cats: Vec<CString> = categories
            .iter()
            .map(|c| cstring(c))
            .collect::<Result<_, _>>()?;
        let ptrs: Vec<Str> = cats.iter().map(|c| c.as_ptr()).collect();
        // SAFETY: `ptrs` holds `len` valid strings for the duration of the call.
        if let Some(r) = self.call3("fmi3SetDebugLogging", |a, c| unsafe {
            (a.set_debug_logging)(c, on as fmi3::fmi3Boolean, ptrs.len(), ptrs.as_ptr())
        }) {
            return r;
        }
        // SAFETY: as above.
        self.call("fmi2SetDebugLogging", |a, c| unsafe {
            (a.set_debug_logging)(c, on as fmi2Boolean, ptrs.len(), ptrs.as_ptr())
        })
    }

    pub fn setup_experiment(&mut self, start: f64, stop: Option<f64>) -> Result<(), Error> {
        if self.fmu.is_fmi3() {
            // Given to fmi3EnterInitializationMode.
            self.experiment = (start, stop);
            return Ok(());
        }
        // SAFETY: a live component.
        self.call("fmi2SetupExperiment", |a, c| unsafe {
            (a.setup_experiment)(
                c,
                0,
                0.0,
                start,
                stop.is_some() as fmi2Boolean,
                stop.unwrap_or(0.0),
            )
        })
    }

    pub fn enter_initialization_mode(&mut self) -> Result<(), Error> {
        let (start, stop) = self.experiment;
        // SAFETY: a live instance.
        if let Some(r) = self.call3("fmi3EnterInitializationMode", |a, c| unsafe {
            (a.enter_initialization_mode)(
                c,
                fmi3::fmi3False,
                0.0,
                start,
                stop.is_some() as fmi3::fmi3Boolean,
                stop.unwrap_or(0.0),
            )
        }) {
            return r;
        }
        // SAFETY: a live component.
        self.call("fmi2EnterInitializationMode", |a, c| unsafe {
            (a.enter_initialization_mode)(c)
        })
    }

    pub fn exit_initialization_mode(&mut self) -> Result<(), Error> {
        // SAFETY: a live instance.
        if let Some(r) = self.call3("fmi3ExitInitializationMode", |a, c| unsafe {
            (a.exit_initialization_mode)(c)
        }) {
            return r;
        }
        // SAFETY: a live component.
        self.call("fmi2ExitInitializationMode", |a, c| unsafe {
            (a.exit_initialization_mode)(c)
        })
    }

    pub fn terminate(&mut self) -> Result<(), Error> {
        // SAFETY: a live instance.
        if let Some(r) = self.call3("fmi3Terminate", |a, c| unsafe { (a.terminate)(c) }) {
            return r;
        }
        // SAFETY: a live component.
        self.call("fmi2Terminate", |a, c| unsafe { (a.terminate)(c) })
    }

    pub fn reset(&mut self) -> Result<(), Error> {
        // SAFETY: a live instance.
        if let Some(r) = self.call3("fmi3Reset", |a, c| unsafe { (a.reset)(c) }) {
            return r;
        }
        // SAFETY: a live component.
        self.call("fmi2Reset", |a, c| unsafe { (a.reset)(c) })
    }

    /// A step; fmi2Discard is an error here (see [`Instance::do_step_status`]).
    pub fn do_step(&mut self, t: f64, h: f64) -> Result<(), Error> {
        if self.fmu.is_fmi3() {
            return match self.do_step_status(t, h)? {
                Step::Done => Ok(()),
                Step::Discarded { messages, .. } => Err(Error::Call {
                    instance: self.name.clone(),
                    function: "fmi3DoStep".into(),
                    status: fmi2Discard,
                    messages,
                }),
            };
        }
        // SAFETY: a live component.
        self.call("fmi2DoStep", |a, c| unsafe { (a.do_step)(c, t, h, 1) })
    }

    /// A step that may be discarded: fmi2OK and fmi2Warning give [`Step::Done`], fmi2Discard
    /// [`Step::Discarded`] with whether the FMU asked to terminate (fmi2GetBooleanStatus
    /// fmi2Terminated), the last time it reached (fmi2GetRealStatus fmi2LastSuccessfulTime, if
    /// it says) and its messages; anything else an error.
    pub fn do_step_status(&mut self, t: f64, h: f64) -> Result<Step, Error> {
        if let Binding::Fmi3(api) = &self.fmu.binding {
            let mark = self.message_count();
            let (mut event, mut terminate, mut early, mut last) = (0u8, 0u8, 0u8, t);
            // SAFETY: a live instance and writable flags.
            let status = unsafe {
                (api.do_step)(
                    self.c,
                    t,
                    h,
                    fmi3::fmi3True,
                    &mut event,
                    &mut terminate,
                    &mut early,
                    &mut last,
                )
            };
            // FMI 3.0 ends a simulation with terminateSimulation, on OK as on Discard; without
            // early return allowed, a step either completes or is discarded.
            if status != fmi3::fmi3Discard && terminate == 0 {
                return self.check("fmi3DoStep", status, mark).map(|_| Step::Done);
            }
            if status != fmi3::fmi3Discard {
                self.check("fmi3DoStep", status, mark)?;
            }
            return Ok(Step::Discarded {
                terminated: terminate != 0,
                last_successful_time: Some(last),
                messages: self.messages_since(mark),
            });
        }
        let mark = self.message_count();
        let api = self
            .fmu
            .api()
            .expect("an FMI 2.0 FMU: FMI 3.0 returned above");
        // SAFETY: a live component.
        let status = unsafe { (api.do_step)(self.c, t, h, 1) };
        if status != fmi2Discard {
            return self.check("fmi2DoStep", status, mark).map(|_| Step::Done);
        }
        let messages = self.messages_since(mark);
        Ok(Step::Discarded {
            terminated: self.get_boolean_status(TERMINATED).unwrap_or(false),
            last_successful_time: self.get_real_status(LAST_SUCCESSFUL_TIME).ok(),
            messages,
        })
    }

    /// The messages logged since `mark`.
    fn messages_since(&self, mark: usize) -> Vec<String> {
        self.sink
            .messages
            .lock()
            .map(|m| {
                m[mark.min(m.len())..]
                    .iter()
                    .map(|m| m.message.clone())
                    .collect()
            })
            .unwrap_or_default()
    }

    /// fmi2GetBooleanStatus of `kind` (fmi2StatusKind: 3 is fmi2Terminated).
    pub fn get_boolean_status(&mut self, kind: i32) -> Result<bool, Error> {
        let mut v: fmi2Boolean = 0;
        // SAFETY: a live component and a valid out pointer.
        self.call("fmi2GetBooleanStatus", |a, c| unsafe {
            (a.get_boolean_status)(c, kind, &mut v)
        })?;
        Ok(v != 0)
    }

    /// fmi2GetStatus of `kind` (0 is fmi2DoStepStatus, 1 fmi2PendingStatus): a status code.
    pub fn get_status(&mut self, kind: i32) -> Result<i32, Error> {
        let mut v: fmi2Status = fmi2OK;
        // SAFETY: a live component and a valid out pointer.
        self.call("fmi2GetStatus", |a, c| unsafe {
            (a.get_status)(c, kind, &mut v)
        })?;
        Ok(v)
    }

    /// fmi2GetIntegerStatus of `kind` (FMI 2.0 defines none; an FMU may).
    pub fn get_integer_status(&mut self, kind: i32) -> Result<i32, Error> {
        let mut v: c_int = 0;
        // SAFETY: a live component and a valid out pointer.
        self.call("fmi2GetIntegerStatus", |a, c| unsafe {
            (a.get_integer_status)(c, kind, &mut v)
        })?;
        Ok(v)
    }

    /// fmi2GetStringStatus of `kind` (1 is fmi2PendingStatus: the pending step's description).
    pub fn get_string_status(&mut self, kind: i32) -> Result<String, Error> {
        let mut v: Str = std::ptr::null();
        // SAFETY: a live component and a valid out pointer.
        self.call("fmi2GetStringStatus", |a, c| unsafe {
            (a.get_string_status)(c, kind, &mut v)
        })?;
        Ok(if v.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU returns a NUL-terminated string valid until its next call.
            unsafe { CStr::from_ptr(v) }.to_string_lossy().into_owned()
        })
    }

    /// fmi2GetRealStatus of `kind` (2 is fmi2LastSuccessfulTime).
    pub fn get_real_status(&mut self, kind: i32) -> Result<f64, Error> {
        let mut v = 0.0;
        // SAFETY: a live component and a valid out pointer.
        self.call("fmi2GetRealStatus", |a, c| unsafe {
            (a.get_real_status)(c, kind, &mut v)
        })?;
        Ok(v)
    }

    /// Values of one type (Integer for Enumerations).
    pub fn get_values(&mut self, ty: crate::VarType, vrs: &[u32]) -> Result<Vec<Value>, Error> {
        use crate::VarType as T;
        Ok(match ty {
            T::Real => {
                let mut v = vec![0.0; vrs.len()];
                self.get_real(vrs, &mut v)?;
                v.into_iter().map(Value::Real).collect()
            }
            T::Integer | T::Enumeration => {
                let mut v = vec![0; vrs.len()];
                self.get_integer(vrs, &mut v)?;
                v.into_iter().map(Value::Integer).collect()
            }
            T::Boolean => {
                let mut v = vec![false; vrs.len()];
                self.get_boolean(vrs, &mut v)?;
                v.into_iter().map(Value::Boolean).collect()
            }
            T::String => self
                .get_string(vrs)?
                .into_iter()
                .map(Value::String)
                .collect(),
        })
    }

    /// Sets values of one type; each must be of it (an Integer for a Real is taken).
    pub fn set_values(
        &mut self,
        ty: crate::VarType,
        vrs: &[u32],
        values: &[Value],
    ) -> Result<(), Error> {
        use crate::VarType as T;
        let wrong = |v: &Value| Error::Type {
            name: format!("value reference of {}", self.name),
            expected: format!("{ty:?}"),
            got: format!("{v:?}"),
        };
        match ty {
            T::Real => {
                let v = values
                    .iter()
                    .map(|v| match v {
                        Value::Real(x) => Ok(*x),
                        Value::Integer(i) => Ok(*i as f64),
                        v => Err(wrong(v)),
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                self.set_real(vrs, &v)
            }
            T::Integer | T::Enumeration => {
                let v = values
                    .iter()
                    .map(|v| match v {
                        Value::Integer(i) => Ok(*i),
                        v => Err(wrong(v)),
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                self.set_integer(vrs, &v)
            }
            T::Boolean => {
                let v = values
                    .iter()
                    .map(|v| match v {
                        Value::Boolean(b) => Ok(*b),
                        v => Err(wrong(v)),
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                self.set_boolean(vrs, &v)
            }
            T::String => {
                let v = values
                    .iter()
                    .map(|v| match v {
                        Value::String(s) => Ok(s.as_str()),
                        v => Err(wrong(v)),
                    })
                    .collect::<Result<Vec<_>, _>>()?;
                self.set_string(vrs, &v)
            }
        }
    }

    pub fn get_real(&mut self, vrs: &[u32], out: &mut [f64]) -> Result<(), Error> {
        // SAFETY: both slices hold `len` elements.
        if let Some(r) = self.call3("fmi3GetFloat64", |a, c| unsafe {
            (a.get_float64)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
        }) {
            return r;
        }
        assert_eq!(vrs.len(), out.len());
        // SAFETY: both slices hold `len` elements.
        self.call("fmi2GetReal", |a, c| unsafe {
            (a.get_real)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        })
    }

    pub fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), Error> {
        // SAFETY: both slices hold `len` elements.
        if let Some(r) = self.call3("fmi3SetFloat64", |a, c| unsafe {
            (a.set_float64)(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len())
        }) {
            return r;
        }
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both slices hold `len` elements.
        self.call("fmi2SetReal", |a, c| unsafe {
            (a.set_real)(c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    pub fn get_integer(&mut self, vrs: &[u32], out: &mut [i32]) -> Result<(), Error> {
        // SAFETY: both slices hold `len` elements.
        if let Some(r) = self.call3("fmi3GetInt32", |a, c| unsafe {
            (a.get_int32)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr(), out.len())
        }) {
            return r;
        }
        assert_eq!(vrs.len(), out.len());
        // SAFETY: both slices hold `len` elements.
        self.call("fmi2GetInteger", |a, c| unsafe {
            (a.get_integer)(c, vrs.as_ptr(), vrs.len(), out.as_mut_ptr())
        })
    }

    pub fn set_integer(&mut self, vrs: &[u32], values: &[i32]) -> Result<(), Error> {
        // SAFETY: both slices hold `len` elements.
        if let Some(r) = self.call3("fmi3SetInt32", |a, c| unsafe {
            (a.set_int32)(c, vrs.as_ptr(), vrs.len(), values.as_ptr(), values.len())
        }) {
            return r;
        }
        assert_eq!(vrs.len(), values.len());
        // SAFETY: both slices hold `len` elements.
        self.call("fmi2SetInteger", |a, c| unsafe {
            (a.set_integer)(c, vrs.as_ptr(), vrs.len(), values.as_ptr())
        })
    }

    pub fn get_boolean(&mut self, vrs: &[u32], out: &mut [bool]) -> Result<(), Error> {
        if self.fmu.is_fmi3() {
            let mut raw = vec![0 as fmi3::fmi3Boolean; vrs.len()];
            // SAFETY: both buffers hold `len` elements.
            if let Some(r) = self.call3("fmi3GetBoolean", |a, c| unsafe {
                (a.get_boolean)(c, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr(), raw.len())
            }) {
                r?;
            }
            for (o, r) in out.iter_mut().zip(raw) {
                *o = r != 0;
            }
            return Ok(());
        }
        let mut raw = vec![0 as fmi2Boolean; vrs.len()];
        // SAFETY: both buffers hold `len` elements.
        self.call("fmi2GetBoolean", |a, c| unsafe {
            (a.get_boolean)(c, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr())
        })?;
        for (o, r) in out.iter_mut().zip(raw) {
            *o = r != 0;
        }
        Ok(())
    }

    pub fn set_boolean(&mut self, vrs: &[u32], values: &[bool]) -> Result<(), Error> {
        if self.fmu.is_fmi3() {
            let raw: Vec<fmi3::fmi3Boolean> = values.iter().map(|&b| b as u8).collect();
            // SAFETY: both buffers hold `len` elements.
            return self
                .call3("fmi3SetBoolean", |a, c| unsafe {
                    (a.set_boolean)(c, vrs.as_ptr(), vrs.len(), raw.as_ptr(), raw.len())
                })
                .unwrap_or(Ok(()));
        }
        let raw: Vec<fmi2Boolean> = values.iter().map(|&b| b as fmi2Boolean).collect();
        // SAFETY: both buffers hold `len` elements.
        self.call("fmi2SetBoolean", |a, c| unsafe {
            (a.set_boolean)(c, vrs.as_ptr(), vrs.len(), raw.as_ptr())
        })
    }

    pub fn get_string(&mut self, vrs: &[u32]) -> Result<Vec<String>, Error> {
        let mut raw: Vec<Str> = vec![std::ptr::null(); vrs.len()];
        // SAFETY: both buffers hold `len` elements.
        match self.call3("fmi3GetString", |a, c| unsafe {
            (a.get_string)(c, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr(), raw.len())
        }) {
            Some(r) => r?,
            // SAFETY: as above.
            None => self.call("fmi2GetString", |a, c| unsafe {
                (a.get_string)(c, vrs.as_ptr(), vrs.len(), raw.as_mut_ptr())
            })?,
        }
        Ok(raw
            .into_iter()
            .map(|p| {
                if p.is_null() {
                    String::new()
                } else {
                    // SAFETY: the FMU returns NUL-terminated strings valid until its next call.
                    unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned()
                }
            })
            .collect())
    }

    pub fn set_string(&mut self, vrs: &[u32], values: &[&str]) -> Result<(), Error> {
        let owned: Vec<CString> = values
            .iter()
            .map(|s| cstring(s))
            .collect::<Result<_, _>>()?;
        let ptrs: Vec<Str> = owned.iter().map(|s| s.as_ptr()).collect();
        // SAFETY: both buffers hold `len` elements; the strings outlive the call.
        if let Some(r) = self.call3("fmi3SetString", |a, c| unsafe {
            (a.set_string)(c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr(), ptrs.len())
        }) {
            return r;
        }
        // SAFETY: as above.
        self.call("fmi2SetString", |a, c| unsafe {
            (a.set_string)(c, vrs.as_ptr(), vrs.len(), ptrs.as_ptr())
        })
    }

    pub fn set_real_input_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        values: &[f64],
    ) -> Result<(), Error> {
        assert!(vrs.len() == orders.len() && vrs.len() == values.len());
        // SAFETY: all slices hold `len` elements.
        self.call("fmi2SetRealInputDerivatives", |a, c| unsafe {
            (a.set_real_input_derivatives)(
                c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_ptr(),
            )
        })
    }

    pub fn get_real_output_derivatives(
        &mut self,
        vrs: &[u32],
        orders: &[i32],
        out: &mut [f64],
    ) -> Result<(), Error> {
        assert!(vrs.len() == orders.len() && vrs.len() == out.len());
        // SAFETY: all slices hold `len` elements.
        if let Some(r) = self.call3("fmi3GetOutputDerivatives", |a, c| unsafe {
            (a.get_output_derivatives)(
                c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                out.as_mut_ptr(),
                out.len(),
            )
        }) {
            return r;
        }
        assert!(vrs.len() == orders.len() && vrs.len() == out.len());
        // SAFETY: all slices hold `len` elements.
        self.call("fmi2GetRealOutputDerivatives", |a, c| unsafe {
            (a.get_real_output_derivatives)(
                c,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                out.as_mut_ptr(),
            )
        })
    }

    /// Sets one variable by name, converting to its declared type.
    pub fn set_by_name(&mut self, name: &str, value: &Value) -> Result<(), Error> {
        let var = self.fmu.description.variable(name)?.clone();
        let vr = [var.value_reference];
        use crate::description::VarType as T;
        match (var.ty, value) {
            (T::Real, Value::Real(x)) => self.set_real(&vr, &[*x]),
            (T::Real, Value::Integer(i)) => self.set_real(&vr, &[*i as f64]),
            (T::Integer | T::Enumeration, Value::Integer(i)) => self.set_integer(&vr, &[*i]),
            (T::Integer | T::Enumeration, Value::Real(x)) if x.fract() == 0.0 => {
                self.set_integer(&vr, &[*x as i32])
            }
            (T::Boolean, Value::Boolean(b)) => self.set_boolean(&vr, &[*b]),
            (T::String, Value::String(s)) => self.set_string(&vr, &[s]),
            (ty, v) => Err(Error::Type {
                name: name.to_owned(),
                expected: format!("{ty:?}"),
                got: format!("{v:?}"),
            }),
        }
    }

    /// Reads one Real by name.
    pub fn real_by_name(&mut self, name: &str) -> Result<f64, Error> {
        let vr = self.fmu.description.variable(name)?.value_reference;
        let mut out = [0.0];
        self.get_real(&[vr], &mut out)?;
        Ok(out[0])
    }

    pub fn get_state(&mut self) -> Result<FmuState, Error> {
        if self.fmu.is_fmi3() {
            let mut s: FmuStatePtr = std::ptr::null_mut();
            // SAFETY: a live instance and a writable state pointer.
            if let Some(r) = self.call3("fmi3GetFMUState", |a, c| unsafe {
                (a.get_fmu_state)(c, &mut s)
            }) {
                r?;
            }
            return Ok(FmuState(s));
        }
        let mut s: FmuStatePtr = std::ptr::null_mut();
        // SAFETY: a live component and a writable state pointer.
        self.call("fmi2GetFMUstate", |a, c| unsafe {
            (a.get_fmu_state)(c, &mut s)
        })?;
        Ok(FmuState(s))
    }

    /// Overwrites an existing state with the current one.
    pub fn update_state(&mut self, state: &mut FmuState) -> Result<(), Error> {
        // SAFETY: a live instance and a state it made.
        if let Some(r) = self.call3("fmi3GetFMUState", |a, c| unsafe {
            (a.get_fmu_state)(c, &mut state.0)
        }) {
            return r;
        }
        // SAFETY: a live component and a state it made.
        self.call("fmi2GetFMUstate", |a, c| unsafe {
            (a.get_fmu_state)(c, &mut state.0)
        })
    }

    pub fn set_state(&mut self, state: &FmuState) -> Result<(), Error> {
        // SAFETY: a live instance and a state it made.
        if let Some(r) = self.call3("fmi3SetFMUState", |a, c| unsafe {
            (a.set_fmu_state)(c, state.0)
        }) {
            return r;
        }
        // SAFETY: a live component and a state it made.
        self.call("fmi2SetFMUstate", |a, c| unsafe {
            (a.set_fmu_state)(c, state.0)
        })
    }

    pub fn free_state(&mut self, mut state: FmuState) -> Result<(), Error> {
        // SAFETY: a live instance and a state it made.
        if let Some(r) = self.call3("fmi3FreeFMUState", |a, c| unsafe {
            (a.free_fmu_state)(c, &mut state.0)
        }) {
            return r;
        }
        // SAFETY: a live component and a state it made.
        self.call("fmi2FreeFMUstate", |a, c| unsafe {
            (a.free_fmu_state)(c, &mut state.0)
        })
    }

    pub fn serialize_state(&mut self, state: &FmuState) -> Result<Vec<u8>, Error> {
        if self.fmu.is_fmi3() {
            let mut size = 0usize;
            // SAFETY: a live instance and a state it made.
            if let Some(r) = self.call3("fmi3SerializedFMUStateSize", |a, c| unsafe {
                (a.serialized_fmu_state_size)(c, state.0, &mut size)
            }) {
                r?;
            }
            let mut bytes = vec![0u8; size];
            // SAFETY: the buffer holds `size` bytes.
            if let Some(r) = self.call3("fmi3SerializeFMUState", |a, c| unsafe {
                (a.serialize_fmu_state)(c, state.0, bytes.as_mut_ptr(), size)
            }) {
                r?;
            }
            return Ok(bytes);
        }
        let mut size = 0usize;
        // SAFETY: a live component and a state it made.
        self.call("fmi2SerializedFMUstateSize", |a, c| unsafe {
            (a.serialized_fmu_state_size)(c, state.0, &mut size)
        })?;
        let mut bytes = vec![0u8; size];
        // SAFETY: the buffer holds `size` bytes.
        self.call("fmi2SerializeFMUstate", |a, c| unsafe {
            (a.serialize_fmu_state)(c, state.0, bytes.as_mut_ptr() as *mut fmi2Byte, size)
        })?;
        Ok(bytes)
    }

    pub fn deserialize_state(&mut self, bytes: &[u8]) -> Result<FmuState, Error> {
        if self.fmu.is_fmi3() {
            let mut s: FmuStatePtr = std::ptr::null_mut();
            // SAFETY: the buffer holds `len` bytes.
            if let Some(r) = self.call3("fmi3DeserializeFMUState", |a, c| unsafe {
                (a.deserialize_fmu_state)(c, bytes.as_ptr(), bytes.len(), &mut s)
            }) {
                r?;
            }
            return Ok(FmuState(s));
        }
        let mut s: FmuStatePtr = std::ptr::null_mut();
        // SAFETY: the buffer holds `len` bytes.
        self.call("fmi2DeSerializeFMUstate", |a, c| unsafe {
            (a.deserialize_fmu_state)(c, bytes.as_ptr() as *const fmi2Byte, bytes.len(), &mut s)
        })?;
        Ok(FmuState(s))
    }
}

impl Drop for Instance {
    fn drop(&mut self) {
        match &self.fmu.binding {
            // SAFETY: the component is live and freed exactly once, here.
            Binding::Fmi2(a) => unsafe { (a.free_instance)(self.c) },
            // SAFETY: as above.
            Binding::Fmi3(a) => unsafe { (a.free_instance)(self.c) },
        }
    }
}

fn cstring(s: &str) -> Result<CString, Error> {
    CString::new(s).map_err(|_| Error::Type {
        name: s.to_owned(),
        expected: "a string without NUL".into(),
        got: "NUL byte".into(),
    })
}

#[cfg(test)]
mod tests {
    #[test]
    fn a_description_s_problems_are_listed_briefly() {
        let many: Vec<String> = (0..5000)
            .map(|i| format!("index {i} is not a variable"))
            .collect();
        let text = super::first(&many);
        assert!(
            text.starts_with("index 0 is not a variable; index 1"),
            "{text}"
        );
        assert!(text.ends_with("; and 4992 more"), "{text}");
        assert!(text.len() < 400, "{}", text.len());
        let long = vec!["x".repeat(10_000)];
        assert!(super::first(&long).len() <= 200);
        assert_eq!(super::first(&["one".into(), "two".into()]), "one; two");
    }
}
