//! `fmu-src`: the FMI 2.0 Co-Simulation export layer shared by every FMU of the project.
//!
//! A model implements [`Model`] and declares its variables with [`variables!`]; its cdylib calls
//! [`export_fmi!`] once, which exports it as FMI 2.0 and FMI 3.0 Co-Simulation from one binary
//! (the two APIs' functions have different names). All conformance (state machine, pointer and value checks, panics,
//! logging, FMU state) lives here, so a model file holds only its physics and variables.

pub mod abi;
pub mod abi3;
pub mod ffi;
pub mod identity;
pub mod instance;
pub mod logging;
pub mod model;
pub mod nested;
pub mod snapshot;
pub mod state;
pub mod units;
pub mod variables;
pub mod xml;
pub mod xml3;

pub use identity::guid;
pub use model::{short, DefaultExperiment, Model, ModelError, ModelInfo};
pub use state::State;
pub use variables::{
    check_table, Causality, Initial, Start, Store, Value, VarType, Variability, Variable, Vr,
};

/// Exports every FMI 2.0 common and co-simulation function of `$model` from this cdylib,
/// plus `fmuSrcModelDescription` and `fmuSrcDocumentation`, which packaging tools call to
/// write `modelDescription.xml` and `documentation/index.html` from the same declaration.
#[macro_export]
macro_rules! export_fmi2 {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod fmi2_exports {
            use super::*;
            use $crate::abi;
            use $crate::ffi::*;
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> fmi2String {
                abi::get_types_platform()
            }
            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> fmi2String {
                abi::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cats: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: arguments as FMI 2.0 defines them; checked in abi.
                unsafe { abi::set_debug_logging::<M>(c, on, n, cats) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: fmi2Type,
                guid: fmi2String,
                resources: fmi2String,
                functions: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging_on: fmi2Boolean,
            ) -> fmi2Component {
                // SAFETY: as above.
                unsafe {
                    abi::instantiate::<M>(name, ty, guid, resources, functions, visible, logging_on)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                // SAFETY: as above.
                unsafe { abi::free_instance::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                tol_defined: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                stop_defined: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe {
                    abi::setup_experiment::<M>(c, tol_defined, tol, start, stop_defined, stop)
                }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::enter_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::exit_initialization_mode::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::terminate::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::reset::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::get_real::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::get_integer::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::get_boolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::get_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::set_real::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::set_integer::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::set_boolean::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::set_string::<M>(c, vr, n, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::get_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::set_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::free_fmu_state::<M>(c, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::serialized_fmu_state_size::<M>(c, s, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                data: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::serialize_fmu_state::<M>(c, s, data, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                data: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::deserialize_fmu_state::<M>(c, data, size, s) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                _unknown: *const fmi2ValueReference,
                _n_unknown: usize,
                _known: *const fmi2ValueReference,
                _n_known: usize,
                _dv_known: *const fmi2Real,
                _dv_unknown: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::get_directional_derivative::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                order: *const fmi2Integer,
                v: *const fmi2Real,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::set_real_input_derivatives::<M>(c, vr, n, order, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                order: *const fmi2Integer,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::get_real_output_derivatives::<M>(c, vr, n, order, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_prior: fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::do_step::<M>(c, t, h, no_prior) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::cancel_step::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _v: *mut fmi2Status,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::get_status::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::get_real_status::<M>(c, kind, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _v: *mut fmi2Integer,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::get_integer_status::<M>(c) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                kind: fmi2StatusKind,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::get_boolean_status::<M>(c, kind, v) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                _kind: fmi2StatusKind,
                _v: *mut fmi2String,
            ) -> fmi2Status {
                // SAFETY: as above.
                unsafe { abi::get_string_status::<M>(c) }
            }

            // Each export has the signature the importer calls.
            const _: fmi2GetTypesPlatformTYPE = fmi2GetTypesPlatform;
            const _: fmi2GetVersionTYPE = fmi2GetVersion;
            const _: fmi2SetDebugLoggingTYPE = fmi2SetDebugLogging;
            const _: fmi2InstantiateTYPE = fmi2Instantiate;
            const _: fmi2FreeInstanceTYPE = fmi2FreeInstance;
            const _: fmi2SetupExperimentTYPE = fmi2SetupExperiment;
            const _: fmi2EnterInitializationModeTYPE = fmi2EnterInitializationMode;
            const _: fmi2ExitInitializationModeTYPE = fmi2ExitInitializationMode;
            const _: fmi2TerminateTYPE = fmi2Terminate;
            const _: fmi2ResetTYPE = fmi2Reset;
            const _: fmi2GetRealTYPE = fmi2GetReal;
            const _: fmi2GetIntegerTYPE = fmi2GetInteger;
            const _: fmi2GetBooleanTYPE = fmi2GetBoolean;
            const _: fmi2GetStringTYPE = fmi2GetString;
            const _: fmi2SetRealTYPE = fmi2SetReal;
            const _: fmi2SetIntegerTYPE = fmi2SetInteger;
            const _: fmi2SetBooleanTYPE = fmi2SetBoolean;
            const _: fmi2SetStringTYPE = fmi2SetString;
            const _: fmi2GetFMUstateTYPE = fmi2GetFMUstate;
            const _: fmi2SetFMUstateTYPE = fmi2SetFMUstate;
            const _: fmi2FreeFMUstateTYPE = fmi2FreeFMUstate;
            const _: fmi2SerializedFMUstateSizeTYPE = fmi2SerializedFMUstateSize;
            const _: fmi2SerializeFMUstateTYPE = fmi2SerializeFMUstate;
            const _: fmi2DeSerializeFMUstateTYPE = fmi2DeSerializeFMUstate;
            const _: fmi2GetDirectionalDerivativeTYPE = fmi2GetDirectionalDerivative;
            const _: fmi2SetRealInputDerivativesTYPE = fmi2SetRealInputDerivatives;
            const _: fmi2GetRealOutputDerivativesTYPE = fmi2GetRealOutputDerivatives;
            const _: fmi2DoStepTYPE = fmi2DoStep;
            const _: fmi2CancelStepTYPE = fmi2CancelStep;
            const _: fmi2GetStatusTYPE = fmi2GetStatus;
            const _: fmi2GetRealStatusTYPE = fmi2GetRealStatus;
            const _: fmi2GetIntegerStatusTYPE = fmi2GetIntegerStatus;
            const _: fmi2GetBooleanStatusTYPE = fmi2GetBooleanStatus;
            const _: fmi2GetStringStatusTYPE = fmi2GetStringStatus;

            static MODEL_DESCRIPTION: std::sync::OnceLock<std::ffi::CString> =
                std::sync::OnceLock::new();
            static DOCUMENTATION: std::sync::OnceLock<std::ffi::CString> =
                std::sync::OnceLock::new();

            /// The generated modelDescription.xml (not part of FMI; for packaging).
            #[no_mangle]
            pub extern "C" fn fmuSrcModelDescription() -> *const std::ffi::c_char {
                abi::packaging_text(&MODEL_DESCRIPTION, abi::model_description_cstring::<M>)
            }
            /// The generated documentation/index.html (not part of FMI; for packaging).
            #[no_mangle]
            pub extern "C" fn fmuSrcDocumentation() -> *const std::ffi::c_char {
                abi::packaging_text(&DOCUMENTATION, abi::documentation_cstring::<M>)
            }
        }
    };
}

/// Exports every FMI 3.0 function of `$model` from this cdylib (Co-Simulation; the others log
/// why and return fmi3Error), plus `fmuSrcModelDescription3` and `fmuSrcDocumentation3`.
#[macro_export]
macro_rules! export_fmi3 {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod fmi3_exports {
            use super::*;
            use $crate::abi3;
            use $crate::ffi::fmi3::*;
            type M = $model;

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const fmi3Char {
                abi3::get_version()
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                instance: fmi3Instance,
                logging_on: fmi3Boolean,
                n_categories: usize,
                categories: *const fmi3String,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::set_debug_logging::<M>(instance, logging_on, n_categories, categories) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                _instance_name: fmi3String,
                _instantiation_token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                instance_environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                abi3::instantiate_other::<M>("fmi3InstantiateModelExchange", instance_environment, log_message)
            }
            #[allow(clippy::too_many_arguments)]
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                instance_name: fmi3String,
                instantiation_token: fmi3String,
                resource_path: fmi3String,
                visible: fmi3Boolean,
                logging_on: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                early_return_allowed: fmi3Boolean,
                required_intermediate_variables: *const fmi3ValueReference,
                n_required_intermediate_variables: usize,
                instance_environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                intermediate_update: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::instantiate_co_simulation::<M>(instance_name, instantiation_token, resource_path, visible, logging_on, event_mode_used, early_return_allowed, required_intermediate_variables, n_required_intermediate_variables, instance_environment, log_message, intermediate_update) }
            }
            #[allow(clippy::too_many_arguments)]
            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                _instance_name: fmi3String,
                _instantiation_token: fmi3String,
                _resource_path: fmi3String,
                _visible: fmi3Boolean,
                _logging_on: fmi3Boolean,
                instance_environment: fmi3InstanceEnvironment,
                log_message: fmi3LogMessageCallback,
                _clock_update: fmi3ClockUpdateCallback,
                _lock_preemption: fmi3LockPreemptionCallback,
                _unlock_preemption: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                abi3::instantiate_other::<M>("fmi3InstantiateScheduledExecution", instance_environment, log_message)
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(
                instance: fmi3Instance,
            ) {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::free_instance::<M>(instance) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                instance: fmi3Instance,
                tolerance_defined: fmi3Boolean,
                tolerance: fmi3Float64,
                start_time: fmi3Float64,
                stop_time_defined: fmi3Boolean,
                stop_time: fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::enter_initialization_mode::<M>(instance, tolerance_defined, tolerance, start_time, stop_time_defined, stop_time) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::exit_initialization_mode::<M>(instance) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterEventMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3EnterEventMode", "hasEventMode is false: this FMU has no Event Mode") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(
                instance: fmi3Instance,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::terminate::<M>(instance) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(
                instance: fmi3Instance,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::reset::<M>(instance) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat32(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *mut fmi3Float32,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3GetFloat32", value_references, n_value_references, false) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFloat64(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                values: *mut fmi3Float64,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::get_float64::<M>(instance, value_references, n_value_references, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt8(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *mut fmi3Int8,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3GetInt8", value_references, n_value_references, false) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt8(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *mut fmi3UInt8,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3GetUInt8", value_references, n_value_references, false) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt16(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *mut fmi3Int16,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3GetInt16", value_references, n_value_references, false) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt16(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *mut fmi3UInt16,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3GetUInt16", value_references, n_value_references, false) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt32(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                values: *mut fmi3Int32,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::get_int32::<M>(instance, value_references, n_value_references, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt32(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *mut fmi3UInt32,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3GetUInt32", value_references, n_value_references, false) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetInt64(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *mut fmi3Int64,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3GetInt64", value_references, n_value_references, false) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetUInt64(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *mut fmi3UInt64,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3GetUInt64", value_references, n_value_references, false) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBoolean(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                values: *mut fmi3Boolean,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::get_boolean::<M>(instance, value_references, n_value_references, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetString(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                values: *mut fmi3String,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::get_string::<M>(instance, value_references, n_value_references, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _value_sizes: *mut usize,
                _values: *mut fmi3Binary,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3GetBinary", value_references, n_value_references, false) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *mut fmi3Clock,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3GetClock", value_references, n_value_references, false) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat32(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *const fmi3Float32,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3SetFloat32", value_references, n_value_references, true) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFloat64(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                values: *const fmi3Float64,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::set_float64::<M>(instance, value_references, n_value_references, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt8(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *const fmi3Int8,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3SetInt8", value_references, n_value_references, true) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt8(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *const fmi3UInt8,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3SetUInt8", value_references, n_value_references, true) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt16(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *const fmi3Int16,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3SetInt16", value_references, n_value_references, true) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt16(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *const fmi3UInt16,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3SetUInt16", value_references, n_value_references, true) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt32(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                values: *const fmi3Int32,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::set_int32::<M>(instance, value_references, n_value_references, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt32(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *const fmi3UInt32,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3SetUInt32", value_references, n_value_references, true) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetInt64(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *const fmi3Int64,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3SetInt64", value_references, n_value_references, true) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetUInt64(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *const fmi3UInt64,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3SetUInt64", value_references, n_value_references, true) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBoolean(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                values: *const fmi3Boolean,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::set_boolean::<M>(instance, value_references, n_value_references, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetString(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                values: *const fmi3String,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::set_string::<M>(instance, value_references, n_value_references, values, n_values) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _value_sizes: *const usize,
                _values: *const fmi3Binary,
                _n_values: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3SetBinary", value_references, n_value_references, true) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                _values: *const fmi3Clock,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::no_variable_of_type::<M>(instance, "fmi3SetClock", value_references, n_value_references, true) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                instance: fmi3Instance,
                _value_reference: fmi3ValueReference,
                _n_dependencies: *mut usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3GetNumberOfVariableDependencies", "providesPerElementDependencies is false (the dependencies are in modelDescription.xml)") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                instance: fmi3Instance,
                _dependent: fmi3ValueReference,
                _element_indices_of_dependent: *mut usize,
                _independents: *mut fmi3ValueReference,
                _element_indices_of_independents: *mut usize,
                _dependency_kinds: *mut fmi3DependencyKind,
                _n_dependencies: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3GetVariableDependencies", "providesPerElementDependencies is false (the dependencies are in modelDescription.xml)") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(
                instance: fmi3Instance,
                fmu_state: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::get_fmu_state::<M>(instance, fmu_state) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(
                instance: fmi3Instance,
                fmu_state: fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::set_fmu_state::<M>(instance, fmu_state) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                instance: fmi3Instance,
                fmu_state: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::free_fmu_state::<M>(instance, fmu_state) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                instance: fmi3Instance,
                fmu_state: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::serialized_fmu_state_size::<M>(instance, fmu_state, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                instance: fmi3Instance,
                fmu_state: fmi3FMUState,
                serialized_state: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::serialize_fmu_state::<M>(instance, fmu_state, serialized_state, size) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                instance: fmi3Instance,
                serialized_state: *const fmi3Byte,
                size: usize,
                fmu_state: *mut fmi3FMUState,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::deserialize_fmu_state::<M>(instance, serialized_state, size, fmu_state) }
            }
            #[allow(clippy::too_many_arguments)]
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                instance: fmi3Instance,
                _unknowns: *const fmi3ValueReference,
                _n_unknowns: usize,
                _knowns: *const fmi3ValueReference,
                _n_knowns: usize,
                _seed: *const fmi3Float64,
                _n_seed: usize,
                _sensitivity: *mut fmi3Float64,
                _n_sensitivity: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3GetDirectionalDerivative", "providesDirectionalDerivatives is false") }
            }
            #[allow(clippy::too_many_arguments)]
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetAdjointDerivative(
                instance: fmi3Instance,
                _unknowns: *const fmi3ValueReference,
                _n_unknowns: usize,
                _knowns: *const fmi3ValueReference,
                _n_knowns: usize,
                _seed: *const fmi3Float64,
                _n_seed: usize,
                _sensitivity: *mut fmi3Float64,
                _n_sensitivity: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3GetAdjointDerivative", "providesAdjointDerivatives is false") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3EnterConfigurationMode", "this FMU has no structural parameters") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3ExitConfigurationMode", "this FMU has no structural parameters") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalDecimal(
                instance: fmi3Instance,
                _value_references: *const fmi3ValueReference,
                _n_value_references: usize,
                _intervals: *mut fmi3Float64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3GetIntervalDecimal", "this FMU has no clocks") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetIntervalFraction(
                instance: fmi3Instance,
                _value_references: *const fmi3ValueReference,
                _n_value_references: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
                _qualifiers: *mut fmi3IntervalQualifier,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3GetIntervalFraction", "this FMU has no clocks") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftDecimal(
                instance: fmi3Instance,
                _value_references: *const fmi3ValueReference,
                _n_value_references: usize,
                _shifts: *mut fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3GetShiftDecimal", "this FMU has no clocks") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetShiftFraction(
                instance: fmi3Instance,
                _value_references: *const fmi3ValueReference,
                _n_value_references: usize,
                _counters: *mut fmi3UInt64,
                _resolutions: *mut fmi3UInt64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3GetShiftFraction", "this FMU has no clocks") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalDecimal(
                instance: fmi3Instance,
                _value_references: *const fmi3ValueReference,
                _n_value_references: usize,
                _intervals: *const fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3SetIntervalDecimal", "this FMU has no clocks") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetIntervalFraction(
                instance: fmi3Instance,
                _value_references: *const fmi3ValueReference,
                _n_value_references: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3SetIntervalFraction", "this FMU has no clocks") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftDecimal(
                instance: fmi3Instance,
                _value_references: *const fmi3ValueReference,
                _n_value_references: usize,
                _shifts: *const fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3SetShiftDecimal", "this FMU has no clocks") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetShiftFraction(
                instance: fmi3Instance,
                _value_references: *const fmi3ValueReference,
                _n_value_references: usize,
                _counters: *const fmi3UInt64,
                _resolutions: *const fmi3UInt64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3SetShiftFraction", "this FMU has no clocks") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EvaluateDiscreteStates(
                instance: fmi3Instance,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3EvaluateDiscreteStates", "providesEvaluateDiscreteStates is false") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3UpdateDiscreteStates(
                instance: fmi3Instance,
                _discrete_states_need_update: *mut fmi3Boolean,
                _terminate_simulation: *mut fmi3Boolean,
                _nominals_of_continuous_states_changed: *mut fmi3Boolean,
                _values_of_continuous_states_changed: *mut fmi3Boolean,
                _next_event_time_defined: *mut fmi3Boolean,
                _next_event_time: *mut fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3UpdateDiscreteStates", "hasEventMode is false: this FMU has no Event Mode") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterContinuousTimeMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3EnterContinuousTimeMode", "a Co-Simulation FMU: no Model Exchange") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3CompletedIntegratorStep(
                instance: fmi3Instance,
                _no_set_fmu_state_prior_to_current_point: fmi3Boolean,
                _enter_event_mode: *mut fmi3Boolean,
                _terminate_simulation: *mut fmi3Boolean,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3CompletedIntegratorStep", "a Co-Simulation FMU: no Model Exchange") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetTime(
                instance: fmi3Instance,
                _time: fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3SetTime", "a Co-Simulation FMU: no Model Exchange") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetContinuousStates(
                instance: fmi3Instance,
                _continuous_states: *const fmi3Float64,
                _n_continuous_states: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3SetContinuousStates", "a Co-Simulation FMU: no Model Exchange") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStateDerivatives(
                instance: fmi3Instance,
                _derivatives: *mut fmi3Float64,
                _n_continuous_states: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3GetContinuousStateDerivatives", "a Co-Simulation FMU: no Model Exchange") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetEventIndicators(
                instance: fmi3Instance,
                _event_indicators: *mut fmi3Float64,
                _n_event_indicators: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3GetEventIndicators", "a Co-Simulation FMU: no Model Exchange") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetContinuousStates(
                instance: fmi3Instance,
                _continuous_states: *mut fmi3Float64,
                _n_continuous_states: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3GetContinuousStates", "a Co-Simulation FMU: no Model Exchange") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNominalsOfContinuousStates(
                instance: fmi3Instance,
                _nominals: *mut fmi3Float64,
                _n_continuous_states: usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3GetNominalsOfContinuousStates", "a Co-Simulation FMU: no Model Exchange") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfEventIndicators(
                instance: fmi3Instance,
                _n_event_indicators: *mut usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3GetNumberOfEventIndicators", "a Co-Simulation FMU: no Model Exchange") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfContinuousStates(
                instance: fmi3Instance,
                _n_continuous_states: *mut usize,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3GetNumberOfContinuousStates", "a Co-Simulation FMU: no Model Exchange") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterStepMode(
                instance: fmi3Instance,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3EnterStepMode", "hasEventMode is false: the FMU is in Step Mode from fmi3ExitInitializationMode on") }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetOutputDerivatives(
                instance: fmi3Instance,
                value_references: *const fmi3ValueReference,
                n_value_references: usize,
                orders: *const fmi3Int32,
                values: *mut fmi3Float64,
                n_values: usize,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::get_output_derivatives::<M>(instance, value_references, n_value_references, orders, values, n_values) }
            }
            #[allow(clippy::too_many_arguments)]
            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                instance: fmi3Instance,
                current_communication_point: fmi3Float64,
                communication_step_size: fmi3Float64,
                no_set_fmu_state_prior_to_current_point: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: arguments as FMI 3.0 defines them; checked in abi3.
                unsafe { abi3::do_step::<M>(instance, current_communication_point, communication_step_size, no_set_fmu_state_prior_to_current_point, event_handling_needed, terminate_simulation, early_return, last_successful_time) }
            }
            #[no_mangle]
            pub unsafe extern "C" fn fmi3ActivateModelPartition(
                instance: fmi3Instance,
                _clock_reference: fmi3ValueReference,
                _activation_time: fmi3Float64,
            ) -> fmi3Status {
                // SAFETY: as above.
                unsafe { abi3::not_supported::<M>(instance, "fmi3ActivateModelPartition", "a Co-Simulation FMU: no Scheduled Execution") }
            }


            static MODEL_DESCRIPTION: std::sync::OnceLock<std::ffi::CString> =
                std::sync::OnceLock::new();
            static DOCUMENTATION: std::sync::OnceLock<std::ffi::CString> =
                std::sync::OnceLock::new();

            /// The generated FMI 3.0 modelDescription.xml (not part of FMI; for packaging).
            #[no_mangle]
            pub extern "C" fn fmuSrcModelDescription3() -> *const std::ffi::c_char {
                $crate::abi::packaging_text(&MODEL_DESCRIPTION, abi3::model_description_cstring::<M>)
            }
            /// The generated documentation/index.html of the FMI 3.0 FMU (for packaging).
            #[no_mangle]
            pub extern "C" fn fmuSrcDocumentation3() -> *const std::ffi::c_char {
                $crate::abi::packaging_text(&DOCUMENTATION, abi3::documentation_cstring::<M>)
            }
        }
    };
}

/// Exports `$model` as an FMI 2.0 and an FMI 3.0 Co-Simulation FMU from one cdylib.
#[macro_export]
macro_rules! export_fmi {
    ($model:ty) => {
        $crate::export_fmi2!($model);
        $crate::export_fmi3!($model);
    };
}
