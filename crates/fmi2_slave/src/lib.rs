// the FMI C interface: raw pointers from the host, `extern "C"` entry points (the only crate that exports them)
#![allow(unsafe_code)]
#![deny(missing_docs)]
//! `fmi2_slave`: the one FMI 2.0 Co-Simulation export layer of the project.
//!
//! A model implements [`Model`] (plain Rust, no C types); one line,
//! `fmi2_slave::export_fmu!(MyModel);`, in a `cdylib` crate emits every fmi2* symbol of the
//! common and Co-Simulation interfaces (and the Model-Exchange ones, which answer fmi2Error), each
//! a one-line delegation into the generic [`runtime`]. [`description::to_xml`] writes the
//! modelDescription.xml from the same variable table the runtime checks against.
//!
//! Current state: everything of FMI 2.0 CS except asynchronous steps (canRunAsynchronuously =
//! false: fmi2CancelStep is always an illegal call) and output derivatives (declared absent).
//! Directional derivatives are passed to models that declare `provides_directional_derivative`
//! (for the project's adapters the step Jacobian behind the parameter `step_jacobian`,
//! [`ModelDescription::provide_derivatives`]). Input derivatives are passed to models that declare
//! `can_interpolate_inputs`.
//!
//! Safety: `unsafe` code lives here and in the master's FMU loading only; every FMI entry catches
//! panics (a panic becomes fmi2Fatal plus a log line and the instance becomes unusable).

pub mod adapter;
pub mod bytes;
pub mod description;
pub mod fmi3;
pub mod model;
pub mod runtime;
pub mod state_machine;
pub mod table;
pub mod uri;

pub use adapter::{check_derivative_pair, Adapter, AdapterState, Config, Fmu};
pub use model::{
    array_index, ArraySize, Causality, DefaultExperiment, Initial, InstantiateContext, Log,
    LogLevel, Model, ModelDescription, ModelError, NullLog, StepOutcome, Value, ValueRef, VarType,
    Variability, Variable, STEP_JACOBIAN, STEP_JACOBIAN_VR,
};
pub use table::{Decl, Table};

/// Re-exported so that FMU crates need no direct dependency on the bindings.
pub use fmi_sys;

/// Names of the 34 functions of the common and Co-Simulation interfaces (docs/FMI_NOTES.md, "The
/// shared library": hosts look up every one at load time).
pub const COMMON_AND_CS_FUNCTIONS: [&str; 34] = [
    "fmi2GetTypesPlatform",
    "fmi2GetVersion",
    "fmi2SetDebugLogging",
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2Reset",
    "fmi2GetReal",
    "fmi2GetInteger",
    "fmi2GetBoolean",
    "fmi2GetString",
    "fmi2SetReal",
    "fmi2SetInteger",
    "fmi2SetBoolean",
    "fmi2SetString",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2SerializedFMUstateSize",
    "fmi2SerializeFMUstate",
    "fmi2DeSerializeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2GetRealOutputDerivatives",
    "fmi2DoStep",
    "fmi2CancelStep",
    "fmi2GetStatus",
    "fmi2GetRealStatus",
    "fmi2GetIntegerStatus",
    "fmi2GetBooleanStatus",
    "fmi2GetStringStatus",
];

/// Emit every fmi2* C symbol for the model type `$model`. Use it once, in a `cdylib` crate that
/// nothing else links (two such crates in one binary would collide silently).
///
/// Each generated function is checked at compile time against the typedef of the FMI header
/// (`fmi2XxxTYPE` from fmi-sys), so an ABI slip does not compile.
#[macro_export]
macro_rules! export_fmu {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc)]
        mod __fmi2_exports {
            use super::*;
            use $crate::fmi_sys::fmi2::*;
            use $crate::runtime as rt;
            type M = $model;

            macro_rules! check_abi {
                ($name:ident, $ty:ident) => {
                    const _: $ty = Some($name);
                };
            }

            #[no_mangle]
            pub extern "C" fn fmi2GetTypesPlatform() -> *const ::std::ffi::c_char {
                rt::get_types_platform()
            }
            check_abi!(fmi2GetTypesPlatform, fmi2GetTypesPlatformTYPE);

            #[no_mangle]
            pub extern "C" fn fmi2GetVersion() -> *const ::std::ffi::c_char {
                rt::get_version()
            }
            check_abi!(fmi2GetVersion, fmi2GetVersionTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetDebugLogging(
                c: fmi2Component,
                on: fmi2Boolean,
                n: usize,
                cat: *const fmi2String,
            ) -> fmi2Status {
                unsafe { rt::set_debug_logging::<M>(c, on, n, cat) }
            }
            check_abi!(fmi2SetDebugLogging, fmi2SetDebugLoggingTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Instantiate(
                name: fmi2String,
                ty: fmi2Type,
                guid: fmi2String,
                res: fmi2String,
                f: *const fmi2CallbackFunctions,
                visible: fmi2Boolean,
                logging: fmi2Boolean,
            ) -> fmi2Component {
                unsafe { rt::instantiate::<M>(name, ty, guid, res, f, visible, logging) }
            }
            check_abi!(fmi2Instantiate, fmi2InstantiateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeInstance(c: fmi2Component) {
                unsafe { rt::free_instance::<M>(c) }
            }
            check_abi!(fmi2FreeInstance, fmi2FreeInstanceTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetupExperiment(
                c: fmi2Component,
                td: fmi2Boolean,
                tol: fmi2Real,
                start: fmi2Real,
                sd: fmi2Boolean,
                stop: fmi2Real,
            ) -> fmi2Status {
                unsafe { rt::setup_experiment::<M>(c, td, tol, start, sd, stop) }
            }
            check_abi!(fmi2SetupExperiment, fmi2SetupExperimentTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { rt::enter_initialization_mode::<M>(c) }
            }
            check_abi!(fmi2EnterInitializationMode, fmi2EnterInitializationModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2ExitInitializationMode(c: fmi2Component) -> fmi2Status {
                unsafe { rt::exit_initialization_mode::<M>(c) }
            }
            check_abi!(fmi2ExitInitializationMode, fmi2ExitInitializationModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Terminate(c: fmi2Component) -> fmi2Status {
                unsafe { rt::terminate::<M>(c) }
            }
            check_abi!(fmi2Terminate, fmi2TerminateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2Reset(c: fmi2Component) -> fmi2Status {
                unsafe { rt::reset::<M>(c) }
            }
            check_abi!(fmi2Reset, fmi2ResetTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { rt::get_real::<M>(c, vr, n, v) }
            }
            check_abi!(fmi2GetReal, fmi2GetRealTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { rt::get_integer::<M>(c, vr, n, v) }
            }
            check_abi!(fmi2GetInteger, fmi2GetIntegerTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { rt::get_boolean::<M>(c, vr, n, v) }
            }
            check_abi!(fmi2GetBoolean, fmi2GetBooleanTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { rt::get_string::<M>(c, vr, n, v) }
            }
            check_abi!(fmi2GetString, fmi2GetStringTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetReal(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { rt::set_real::<M>(c, vr, n, v) }
            }
            check_abi!(fmi2SetReal, fmi2SetRealTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetInteger(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Integer,
            ) -> fmi2Status {
                unsafe { rt::set_integer::<M>(c, vr, n, v) }
            }
            check_abi!(fmi2SetInteger, fmi2SetIntegerTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetBoolean(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2Boolean,
            ) -> fmi2Status {
                unsafe { rt::set_boolean::<M>(c, vr, n, v) }
            }
            check_abi!(fmi2SetBoolean, fmi2SetBooleanTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetString(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                v: *const fmi2String,
            ) -> fmi2Status {
                unsafe { rt::set_string::<M>(c, vr, n, v) }
            }
            check_abi!(fmi2SetString, fmi2SetStringTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { rt::get_fmu_state::<M>(c, s) }
            }
            check_abi!(fmi2GetFMUstate, fmi2GetFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { rt::set_fmu_state::<M>(c, s) }
            }
            check_abi!(fmi2SetFMUstate, fmi2SetFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2FreeFMUstate(
                c: fmi2Component,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { rt::free_fmu_state::<M>(c, s) }
            }
            check_abi!(fmi2FreeFMUstate, fmi2FreeFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializedFMUstateSize(
                c: fmi2Component,
                s: fmi2FMUstate,
                size: *mut usize,
            ) -> fmi2Status {
                unsafe { rt::serialized_fmu_state_size::<M>(c, s, size) }
            }
            check_abi!(fmi2SerializedFMUstateSize, fmi2SerializedFMUstateSizeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SerializeFMUstate(
                c: fmi2Component,
                s: fmi2FMUstate,
                b: *mut fmi2Byte,
                size: usize,
            ) -> fmi2Status {
                unsafe { rt::serialize_fmu_state::<M>(c, s, b, size) }
            }
            check_abi!(fmi2SerializeFMUstate, fmi2SerializeFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DeSerializeFMUstate(
                c: fmi2Component,
                b: *const fmi2Byte,
                size: usize,
                s: *mut fmi2FMUstate,
            ) -> fmi2Status {
                unsafe { rt::deserialize_fmu_state::<M>(c, b, size, s) }
            }
            check_abi!(fmi2DeSerializeFMUstate, fmi2DeSerializeFMUstateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDirectionalDerivative(
                c: fmi2Component,
                u: *const fmi2ValueReference,
                nu: usize,
                z: *const fmi2ValueReference,
                nz: usize,
                dv: *const fmi2Real,
                dz: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { rt::get_directional_derivative::<M>(c, u, nu, z, nz, dv, dz) }
            }
            check_abi!(
                fmi2GetDirectionalDerivative,
                fmi2GetDirectionalDerivativeTYPE
            );

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetRealInputDerivatives(
                c: fmi2Component,
                vr: *const fmi2ValueReference,
                n: usize,
                o: *const fmi2Integer,
                v: *const fmi2Real,
            ) -> fmi2Status {
                unsafe { rt::set_real_input_derivatives::<M>(c, vr, n, o, v) }
            }
            check_abi!(fmi2SetRealInputDerivatives, fmi2SetRealInputDerivativesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealOutputDerivatives(
                c: fmi2Component,
                _vr: *const fmi2ValueReference,
                _n: usize,
                _o: *const fmi2Integer,
                _v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { rt::get_real_output_derivatives::<M>(c) }
            }
            check_abi!(
                fmi2GetRealOutputDerivatives,
                fmi2GetRealOutputDerivativesTYPE
            );

            #[no_mangle]
            pub unsafe extern "C" fn fmi2DoStep(
                c: fmi2Component,
                t: fmi2Real,
                h: fmi2Real,
                no_prior: fmi2Boolean,
            ) -> fmi2Status {
                unsafe { rt::do_step::<M>(c, t, h, no_prior) }
            }
            check_abi!(fmi2DoStep, fmi2DoStepTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CancelStep(c: fmi2Component) -> fmi2Status {
                unsafe { rt::cancel_step::<M>(c) }
            }
            check_abi!(fmi2CancelStep, fmi2CancelStepTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Status,
            ) -> fmi2Status {
                unsafe { rt::get_status::<M>(c, k, v) }
            }
            check_abi!(fmi2GetStatus, fmi2GetStatusTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetRealStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Real,
            ) -> fmi2Status {
                unsafe { rt::get_real_status::<M>(c, k, v) }
            }
            check_abi!(fmi2GetRealStatus, fmi2GetRealStatusTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetIntegerStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                _v: *mut fmi2Integer,
            ) -> fmi2Status {
                unsafe { rt::get_integer_status::<M>(c, k) }
            }
            check_abi!(fmi2GetIntegerStatus, fmi2GetIntegerStatusTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetBooleanStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                v: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { rt::get_boolean_status::<M>(c, k, v) }
            }
            check_abi!(fmi2GetBooleanStatus, fmi2GetBooleanStatusTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetStringStatus(
                c: fmi2Component,
                k: fmi2StatusKind,
                _v: *mut fmi2String,
            ) -> fmi2Status {
                unsafe { rt::get_string_status::<M>(c, k) }
            }
            check_abi!(fmi2GetStringStatus, fmi2GetStringStatusTYPE);

            // Model Exchange: exported (some hosts resolve every symbol), always fmi2Error.
            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterEventMode(c: fmi2Component) -> fmi2Status {
                unsafe { rt::model_exchange_only::<M>(c, "fmi2EnterEventMode") }
            }
            check_abi!(fmi2EnterEventMode, fmi2EnterEventModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2NewDiscreteStates(
                c: fmi2Component,
                _e: *mut fmi2EventInfo,
            ) -> fmi2Status {
                unsafe { rt::model_exchange_only::<M>(c, "fmi2NewDiscreteStates") }
            }
            check_abi!(fmi2NewDiscreteStates, fmi2NewDiscreteStatesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2EnterContinuousTimeMode(c: fmi2Component) -> fmi2Status {
                unsafe { rt::model_exchange_only::<M>(c, "fmi2EnterContinuousTimeMode") }
            }
            check_abi!(fmi2EnterContinuousTimeMode, fmi2EnterContinuousTimeModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2CompletedIntegratorStep(
                c: fmi2Component,
                _n: fmi2Boolean,
                _e: *mut fmi2Boolean,
                _t: *mut fmi2Boolean,
            ) -> fmi2Status {
                unsafe { rt::model_exchange_only::<M>(c, "fmi2CompletedIntegratorStep") }
            }
            check_abi!(fmi2CompletedIntegratorStep, fmi2CompletedIntegratorStepTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetTime(c: fmi2Component, _t: fmi2Real) -> fmi2Status {
                unsafe { rt::model_exchange_only::<M>(c, "fmi2SetTime") }
            }
            check_abi!(fmi2SetTime, fmi2SetTimeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2SetContinuousStates(
                c: fmi2Component,
                _x: *const fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                unsafe { rt::model_exchange_only::<M>(c, "fmi2SetContinuousStates") }
            }
            check_abi!(fmi2SetContinuousStates, fmi2SetContinuousStatesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetDerivatives(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                unsafe { rt::model_exchange_only::<M>(c, "fmi2GetDerivatives") }
            }
            check_abi!(fmi2GetDerivatives, fmi2GetDerivativesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetEventIndicators(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                unsafe { rt::model_exchange_only::<M>(c, "fmi2GetEventIndicators") }
            }
            check_abi!(fmi2GetEventIndicators, fmi2GetEventIndicatorsTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetContinuousStates(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                unsafe { rt::model_exchange_only::<M>(c, "fmi2GetContinuousStates") }
            }
            check_abi!(fmi2GetContinuousStates, fmi2GetContinuousStatesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi2GetNominalsOfContinuousStates(
                c: fmi2Component,
                _x: *mut fmi2Real,
                _n: usize,
            ) -> fmi2Status {
                unsafe { rt::model_exchange_only::<M>(c, "fmi2GetNominalsOfContinuousStates") }
            }
            check_abi!(
                fmi2GetNominalsOfContinuousStates,
                fmi2GetNominalsOfContinuousStatesTYPE
            );
        }
        $crate::export_fmi3!($model);
    };
}
