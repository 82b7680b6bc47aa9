//! Logging through the master's callback: the categories (as `LogCategories` declares them) and
//! which messages each setting lets through.

use std::ffi::CString;

use crate::ffi::*;

/// Log categories, in the order of the XML's `LogCategories`.
pub const LOG_CATEGORIES: [(&str, &str); 4] = [
    ("logStatusWarning", "Warnings"),
    (
        "logStatusError",
        "Errors: illegal calls, bad values, failed steps",
    ),
    ("logCalls", "Every FMI call, for tracing (verbose)"),
    ("logAll", "All of the above"),
];
pub(crate) const CAT_WARNING: usize = 0;
pub(crate) const CAT_ERROR: usize = 1;
pub(crate) const CAT_CALLS: usize = 2;

/// Where an instance's messages go: the FMI 2.0 callbacks, or FMI 3.0's log callback and the
/// environment it is called with.
#[derive(Clone, Copy)]
pub enum Sink {
    Fmi2(fmi2CallbackFunctions),
    Fmi3 {
        environment: fmi3::fmi3InstanceEnvironment,
        log: fmi3::fmi3LogMessageCallback,
    },
}

/// One instance's logger: the master's callback, the instance name and the debug settings.
pub struct Logger {
    name: CString,
    sink: Sink,
    on: bool,
    categories: [bool; LOG_CATEGORIES.len()],
}

impl Logger {
    pub fn new(name: &str, sink: Sink, on: bool) -> Self {
        Logger {
            name: CString::new(name.replace('\0', "")).unwrap_or_default(),
            sink,
            on,
            categories: [on; LOG_CATEGORIES.len()],
        }
    }

    /// Sends a message to the master's logger: errors and warnings always, the rest only when
    /// debug logging is on for its category. The statuses of FMI 2.0 and 3.0 share their values
    /// (OK to Fatal).
    pub fn log(&self, status: fmi2Status, category: usize, msg: &str) {
        let always = status >= fmi2Warning;
        if !(always || self.on && self.categories[category]) {
            return;
        }
        let cat = CString::new(LOG_CATEGORIES[category].0).unwrap_or_default();
        match self.sink {
            Sink::Fmi2(callbacks) => {
                let Some(logger) = callbacks.logger else {
                    return;
                };
                // `%` is escaped: FMI 2.0's logger is printf-like.
                let text =
                    CString::new(msg.replace('%', "%%").replace('\0', " ")).unwrap_or_default();
                // SAFETY: the master gave us this logger for this environment; all strings are
                // valid, NUL-terminated and outlive the call, and no format directives are left.
                unsafe {
                    logger(
                        callbacks.componentEnvironment,
                        self.name.as_ptr(),
                        status,
                        cat.as_ptr(),
                        text.as_ptr(),
                    )
                }
            }
            Sink::Fmi3 { environment, log } => {
                let Some(log) = log else {
                    return;
                };
                let text = CString::new(msg.replace('\0', " ")).unwrap_or_default();
                // SAFETY: the master gave us this callback for this environment; the strings
                // are valid, NUL-terminated and outlive the call.
                unsafe { log(environment, status, cat.as_ptr(), text.as_ptr()) }
            }
        }
    }

    /// A trace of a call, formatted only when `logCalls` is on (it is on every call's path).
    pub fn call(&self, msg: impl FnOnce() -> String) {
        if self.on && self.categories[CAT_CALLS] {
            self.log(fmi2OK, CAT_CALLS, &msg());
        }
    }

    /// fmi2SetDebugLogging: no categories means all of them; `logAll` sets every one.
    pub fn set_debug_logging(&mut self, on: bool, categories: &[String]) -> Result<(), String> {
        if categories.is_empty() {
            self.categories = [on; LOG_CATEGORIES.len()];
        } else {
            for c in categories {
                let Some(i) = LOG_CATEGORIES.iter().position(|(n, _)| n == c) else {
                    let known: Vec<_> = LOG_CATEGORIES.iter().map(|(n, _)| *n).collect();
                    return Err(format!(
                        "unknown log category \"{c}\"; known: {}",
                        known.join(", ")
                    ));
                };
                if c == "logAll" {
                    self.categories = [on; LOG_CATEGORIES.len()];
                } else {
                    self.categories[i] = on;
                }
            }
        }
        self.on = on || self.categories.iter().any(|&b| b);
        Ok(())
    }
}
