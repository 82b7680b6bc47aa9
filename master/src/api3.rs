//! The FMI 3.0 Co-Simulation functions the master calls, resolved from an FMU binary.

use std::path::Path;

use crate::fmu::{chain, fmi_api};
use crate::Error;

use fmi2::fmi3::*;

type Inst = fmi3Instance;
type Vrs = *const fmi3ValueReference;

fmi_api! {
    /// The FMI 3.0 Co-Simulation functions the master calls, resolved from the binary.
    Api3 {
    get_version: "fmi3GetVersion" => unsafe extern "C" fn() -> *const std::ffi::c_char;
    set_debug_logging: "fmi3SetDebugLogging" => unsafe extern "C" fn(Inst, fmi3Boolean, usize, *const fmi3String) -> fmi3Status;
    instantiate: "fmi3InstantiateCoSimulation" => unsafe extern "C" fn(fmi3String, fmi3String, fmi3String, fmi3Boolean, fmi3Boolean, fmi3Boolean, fmi3Boolean, Vrs, usize, fmi3InstanceEnvironment, fmi3LogMessageCallback, fmi3IntermediateUpdateCallback) -> Inst;
    free_instance: "fmi3FreeInstance" => unsafe extern "C" fn(Inst);
    enter_initialization_mode: "fmi3EnterInitializationMode" => unsafe extern "C" fn(Inst, fmi3Boolean, f64, f64, fmi3Boolean, f64) -> fmi3Status;
    exit_initialization_mode: "fmi3ExitInitializationMode" => unsafe extern "C" fn(Inst) -> fmi3Status;
    terminate: "fmi3Terminate" => unsafe extern "C" fn(Inst) -> fmi3Status;
    reset: "fmi3Reset" => unsafe extern "C" fn(Inst) -> fmi3Status;
    get_float64: "fmi3GetFloat64" => unsafe extern "C" fn(Inst, Vrs, usize, *mut f64, usize) -> fmi3Status;
    get_int32: "fmi3GetInt32" => unsafe extern "C" fn(Inst, Vrs, usize, *mut i32, usize) -> fmi3Status;
    get_boolean: "fmi3GetBoolean" => unsafe extern "C" fn(Inst, Vrs, usize, *mut fmi3Boolean, usize) -> fmi3Status;
    get_string: "fmi3GetString" => unsafe extern "C" fn(Inst, Vrs, usize, *mut fmi3String, usize) -> fmi3Status;
    set_float64: "fmi3SetFloat64" => unsafe extern "C" fn(Inst, Vrs, usize, *const f64, usize) -> fmi3Status;
    set_int32: "fmi3SetInt32" => unsafe extern "C" fn(Inst, Vrs, usize, *const i32, usize) -> fmi3Status;
    set_boolean: "fmi3SetBoolean" => unsafe extern "C" fn(Inst, Vrs, usize, *const fmi3Boolean, usize) -> fmi3Status;
    set_string: "fmi3SetString" => unsafe extern "C" fn(Inst, Vrs, usize, *const fmi3String, usize) -> fmi3Status;
    get_fmu_state: "fmi3GetFMUState" => unsafe extern "C" fn(Inst, *mut fmi3FMUState) -> fmi3Status;
    set_fmu_state: "fmi3SetFMUState" => unsafe extern "C" fn(Inst, fmi3FMUState) -> fmi3Status;
    free_fmu_state: "fmi3FreeFMUState" => unsafe extern "C" fn(Inst, *mut fmi3FMUState) -> fmi3Status;
    serialized_fmu_state_size: "fmi3SerializedFMUStateSize" => unsafe extern "C" fn(Inst, fmi3FMUState, *mut usize) -> fmi3Status;
    serialize_fmu_state: "fmi3SerializeFMUState" => unsafe extern "C" fn(Inst, fmi3FMUState, *mut fmi3Byte, usize) -> fmi3Status;
    deserialize_fmu_state: "fmi3DeserializeFMUState" => unsafe extern "C" fn(Inst, *const fmi3Byte, usize, *mut fmi3FMUState) -> fmi3Status;
    get_output_derivatives: "fmi3GetOutputDerivatives" => unsafe extern "C" fn(Inst, Vrs, usize, *const i32, *mut f64, usize) -> fmi3Status;
    enter_event_mode: "fmi3EnterEventMode" => unsafe extern "C" fn(Inst) -> fmi3Status;
    enter_step_mode: "fmi3EnterStepMode" => unsafe extern "C" fn(Inst) -> fmi3Status;
    get_float32: "fmi3GetFloat32" => unsafe extern "C" fn(Inst, Vrs, usize, *mut f32, usize) -> fmi3Status;
    do_step: "fmi3DoStep" => unsafe extern "C" fn(Inst, f64, f64, fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut fmi3Boolean, *mut f64) -> fmi3Status;
}
}
