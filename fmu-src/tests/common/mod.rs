//! What the test models of these test binaries share.

use fmu_src::{DefaultExperiment, ModelInfo};

#[allow(dead_code)]
pub mod lag;

/// A test model's `Model::INFO`: its name, what it is for, its default step.
pub const fn info(name: &'static str, description: &'static str, step_size: f64) -> ModelInfo {
    ModelInfo {
        model_identifier: name,
        model_name: name,
        description,
        author: "tests",
        version: "1",
        documentation_html: "<p>test</p>",
        default_experiment: DefaultExperiment {
            start_time: 0.0,
            stop_time: 1.0,
            step_size,
        },
    }
}

/// A logger as the tests write it: the layer never passes variadic arguments.
#[allow(dead_code)]
pub type PlainLogger = unsafe extern "C" fn(
    *mut std::ffi::c_void,
    fmu_src::ffi::fmi2String,
    fmu_src::ffi::fmi2Status,
    fmu_src::ffi::fmi2String,
    fmu_src::ffi::fmi2String,
);

/// Callbacks with `logger` (if any) and the environment `env`, no memory functions.
#[allow(dead_code)]
pub fn callbacks(
    logger: Option<PlainLogger>,
    env: *mut std::ffi::c_void,
) -> fmu_src::ffi::fmi2CallbackFunctions {
    fmu_src::ffi::fmi2CallbackFunctions {
        // SAFETY: on x86-64 and AArch64 Linux a non-variadic callee is ABI-compatible with a
        // variadic call that passes no variadic arguments, which is all the layer ever does.
        logger: logger.map(|l| unsafe {
            std::mem::transmute::<
                PlainLogger,
                unsafe extern "C" fn(
                    *mut std::ffi::c_void,
                    fmu_src::ffi::fmi2String,
                    fmu_src::ffi::fmi2Status,
                    fmu_src::ffi::fmi2String,
                    fmu_src::ffi::fmi2String,
                    ...
                ),
            >(l)
        }),
        allocateMemory: None,
        freeMemory: None,
        stepFinished: None,
        componentEnvironment: env,
    }
}

/// A co-simulation instance of `M` named `name`, with `functions`; the layer must make one.
#[allow(dead_code)]
pub fn instantiate<M: fmu_src::Model>(
    name: &str,
    functions: &fmu_src::ffi::fmi2CallbackFunctions,
) -> fmu_src::ffi::fmi2Component {
    let name = std::ffi::CString::new(name).unwrap();
    let guid = std::ffi::CString::new(fmu_src::guid::<M>()).unwrap();
    // SAFETY: valid strings (the layer copies them) and callbacks that outlive the instance.
    let c = unsafe {
        fmu_src::abi::instantiate::<M>(
            name.as_ptr(),
            fmu_src::ffi::fmi2CoSimulation,
            guid.as_ptr(),
            std::ptr::null(),
            functions,
            0,
            0,
        )
    };
    assert!(!c.is_null());
    c
}
