//! The fmi3* symbols: [`crate::export_fmi3!`], which [`crate::export_fmu!`] invokes beside the
//! fmi2* ones. Each function is a one-line delegation into [`crate::fmi3::runtime`] (or the
//! shared [`crate::runtime`]), checked at compile time against the typedef of the FMI 3.0 header
//! (`fmi3XxxTYPE` from fmi-sys).

/// Emit every fmi3* C symbol for the model type `$model` (used by [`crate::export_fmu!`]).
#[macro_export]
#[doc(hidden)]
macro_rules! export_fmi3 {
    ($model:ty) => {
        #[allow(non_snake_case, clippy::missing_safety_doc, clippy::too_many_arguments)]
        mod __fmi3_exports {
            use super::*;
            use $crate::fmi3::runtime as rt3;
            use $crate::fmi_sys::fmi3::*;
            use $crate::runtime as rt;
            type M = $model;

            macro_rules! check_abi {
                ($name:ident, $ty:ident) => {
                    const _: $ty = Some($name);
                };
            }

            #[no_mangle]
            pub extern "C" fn fmi3GetVersion() -> *const ::std::ffi::c_char {
                rt3::get_version()
            }
            check_abi!(fmi3GetVersion, fmi3GetVersionTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetDebugLogging(
                c: fmi3Instance,
                on: fmi3Boolean,
                n: usize,
                cat: *const fmi3String,
            ) -> fmi3Status {
                unsafe { rt::set_debug_logging::<M>(c, on as i32, n, cat) }
            }
            check_abi!(fmi3SetDebugLogging, fmi3SetDebugLoggingTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateModelExchange(
                name: fmi3String,
                _token: fmi3String,
                _res: fmi3String,
                _visible: fmi3Boolean,
                _logging: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
            ) -> fmi3Instance {
                unsafe { rt3::instantiate_other("fmi3InstantiateModelExchange", name, env, log) }
            }
            check_abi!(fmi3InstantiateModelExchange, fmi3InstantiateModelExchangeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateCoSimulation(
                name: fmi3String,
                token: fmi3String,
                res: fmi3String,
                visible: fmi3Boolean,
                logging: fmi3Boolean,
                event_mode_used: fmi3Boolean,
                early_return_allowed: fmi3Boolean,
                _required: *const fmi3ValueReference,
                _n_required: usize,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
                _intermediate: fmi3IntermediateUpdateCallback,
            ) -> fmi3Instance {
                unsafe {
                    rt3::instantiate_co_simulation::<M>(
                        name,
                        token,
                        res,
                        visible,
                        logging,
                        event_mode_used,
                        early_return_allowed,
                        env,
                        log,
                    )
                }
            }
            check_abi!(fmi3InstantiateCoSimulation, fmi3InstantiateCoSimulationTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3InstantiateScheduledExecution(
                name: fmi3String,
                _token: fmi3String,
                _res: fmi3String,
                _visible: fmi3Boolean,
                _logging: fmi3Boolean,
                env: fmi3InstanceEnvironment,
                log: fmi3LogMessageCallback,
                _clock: fmi3ClockUpdateCallback,
                _lock: fmi3LockPreemptionCallback,
                _unlock: fmi3UnlockPreemptionCallback,
            ) -> fmi3Instance {
                unsafe {
                    rt3::instantiate_other("fmi3InstantiateScheduledExecution", name, env, log)
                }
            }
            check_abi!(
                fmi3InstantiateScheduledExecution,
                fmi3InstantiateScheduledExecutionTYPE
            );

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeInstance(c: fmi3Instance) {
                unsafe { rt::free_instance::<M>(c) }
            }
            check_abi!(fmi3FreeInstance, fmi3FreeInstanceTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterInitializationMode(
                c: fmi3Instance,
                tol_defined: fmi3Boolean,
                tol: fmi3Float64,
                start: fmi3Float64,
                stop_defined: fmi3Boolean,
                stop: fmi3Float64,
            ) -> fmi3Status {
                unsafe {
                    rt3::enter_initialization_mode::<M>(
                        c,
                        tol_defined,
                        tol,
                        start,
                        stop_defined,
                        stop,
                    )
                }
            }
            check_abi!(fmi3EnterInitializationMode, fmi3EnterInitializationModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitInitializationMode(c: fmi3Instance) -> fmi3Status {
                unsafe { rt::exit_initialization_mode::<M>(c) }
            }
            check_abi!(fmi3ExitInitializationMode, fmi3ExitInitializationModeTYPE);

            $crate::__fmi3_not_provided!(
                fmi3EnterEventMode,
                fmi3EnterEventModeTYPE,
                "this FMU has no Event Mode (hasEventMode = false)"
            );

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Terminate(c: fmi3Instance) -> fmi3Status {
                unsafe { rt::terminate::<M>(c) }
            }
            check_abi!(fmi3Terminate, fmi3TerminateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3Reset(c: fmi3Instance) -> fmi3Status {
                unsafe { rt::reset::<M>(c) }
            }
            check_abi!(fmi3Reset, fmi3ResetTYPE);

            $crate::__fmi3_no_such_type!(fmi3GetFloat32, fmi3GetFloat32TYPE, "Float32", *mut fmi3Float32);
            $crate::__fmi3_no_such_type!(fmi3GetInt8, fmi3GetInt8TYPE, "Int8", *mut fmi3Int8);
            $crate::__fmi3_no_such_type!(fmi3GetUInt8, fmi3GetUInt8TYPE, "UInt8", *mut fmi3UInt8);
            $crate::__fmi3_no_such_type!(fmi3GetInt16, fmi3GetInt16TYPE, "Int16", *mut fmi3Int16);
            $crate::__fmi3_no_such_type!(fmi3GetUInt16, fmi3GetUInt16TYPE, "UInt16", *mut fmi3UInt16);
            $crate::__fmi3_no_such_type!(fmi3GetUInt32, fmi3GetUInt32TYPE, "UInt32", *mut fmi3UInt32);
            $crate::__fmi3_no_such_type!(fmi3GetInt64, fmi3GetInt64TYPE, "Int64", *mut fmi3Int64);
            $crate::__fmi3_no_such_type!(fmi3SetFloat32, fmi3SetFloat32TYPE, "Float32", *const fmi3Float32);
            $crate::__fmi3_no_such_type!(fmi3SetInt8, fmi3SetInt8TYPE, "Int8", *const fmi3Int8);
            $crate::__fmi3_no_such_type!(fmi3SetUInt8, fmi3SetUInt8TYPE, "UInt8", *const fmi3UInt8);
            $crate::__fmi3_no_such_type!(fmi3SetInt16, fmi3SetInt16TYPE, "Int16", *const fmi3Int16);
            $crate::__fmi3_no_such_type!(fmi3SetUInt16, fmi3SetUInt16TYPE, "UInt16", *const fmi3UInt16);
            $crate::__fmi3_no_such_type!(fmi3SetUInt32, fmi3SetUInt32TYPE, "UInt32", *const fmi3UInt32);
            $crate::__fmi3_no_such_type!(fmi3SetInt64, fmi3SetInt64TYPE, "Int64", *const fmi3Int64);

            $crate::__fmi3_typed!(
                fmi3GetFloat64,
                fmi3GetFloat64TYPE,
                get_float64,
                fmi3SetFloat64,
                fmi3SetFloat64TYPE,
                set_float64,
                fmi3Float64
            );
            $crate::__fmi3_typed!(
                fmi3GetInt32,
                fmi3GetInt32TYPE,
                get_int32,
                fmi3SetInt32,
                fmi3SetInt32TYPE,
                set_int32,
                fmi3Int32
            );
            $crate::__fmi3_typed!(
                fmi3GetUInt64,
                fmi3GetUInt64TYPE,
                get_uint64,
                fmi3SetUInt64,
                fmi3SetUInt64TYPE,
                set_uint64,
                fmi3UInt64
            );
            $crate::__fmi3_typed!(
                fmi3GetBoolean,
                fmi3GetBooleanTYPE,
                get_boolean,
                fmi3SetBoolean,
                fmi3SetBooleanTYPE,
                set_boolean,
                fmi3Boolean
            );
            $crate::__fmi3_typed!(
                fmi3GetString,
                fmi3GetStringTYPE,
                get_string,
                fmi3SetString,
                fmi3SetStringTYPE,
                set_string,
                fmi3String
            );

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                _sizes: *mut usize,
                _values: *mut fmi3Binary,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe { rt3::no_such_type::<M>(c, "fmi3GetBinary", "Binary", vr, n) }
            }
            check_abi!(fmi3GetBinary, fmi3GetBinaryTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetBinary(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                _sizes: *const usize,
                _values: *const fmi3Binary,
                _n_values: usize,
            ) -> fmi3Status {
                unsafe { rt3::no_such_type::<M>(c, "fmi3SetBinary", "Binary", vr, n) }
            }
            check_abi!(fmi3SetBinary, fmi3SetBinaryTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetClock(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                _values: *mut fmi3Clock,
            ) -> fmi3Status {
                unsafe { rt3::no_such_type::<M>(c, "fmi3GetClock", "Clock", vr, n) }
            }
            check_abi!(fmi3GetClock, fmi3GetClockTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetClock(
                c: fmi3Instance,
                vr: *const fmi3ValueReference,
                n: usize,
                _values: *const fmi3Clock,
            ) -> fmi3Status {
                unsafe { rt3::no_such_type::<M>(c, "fmi3SetClock", "Clock", vr, n) }
            }
            check_abi!(fmi3SetClock, fmi3SetClockTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetNumberOfVariableDependencies(
                c: fmi3Instance,
                vr: fmi3ValueReference,
                n: *mut usize,
            ) -> fmi3Status {
                unsafe { rt3::get_number_of_variable_dependencies::<M>(c, vr, n) }
            }
            check_abi!(
                fmi3GetNumberOfVariableDependencies,
                fmi3GetNumberOfVariableDependenciesTYPE
            );

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetVariableDependencies(
                c: fmi3Instance,
                dependent: fmi3ValueReference,
                _element_of_dependent: *mut usize,
                _independents: *mut fmi3ValueReference,
                _element_of_independents: *mut usize,
                _kinds: *mut fmi3DependencyKind,
                n: usize,
            ) -> fmi3Status {
                unsafe { rt3::get_variable_dependencies::<M>(c, dependent, n) }
            }
            check_abi!(fmi3GetVariableDependencies, fmi3GetVariableDependenciesTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetFMUState(
                c: fmi3Instance,
                s: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { rt::get_fmu_state::<M>(c, s) }
            }
            check_abi!(fmi3GetFMUState, fmi3GetFMUStateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SetFMUState(
                c: fmi3Instance,
                s: fmi3FMUState,
            ) -> fmi3Status {
                unsafe { rt::set_fmu_state::<M>(c, s) }
            }
            check_abi!(fmi3SetFMUState, fmi3SetFMUStateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3FreeFMUState(
                c: fmi3Instance,
                s: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { rt::free_fmu_state::<M>(c, s) }
            }
            check_abi!(fmi3FreeFMUState, fmi3FreeFMUStateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializedFMUStateSize(
                c: fmi3Instance,
                s: fmi3FMUState,
                size: *mut usize,
            ) -> fmi3Status {
                unsafe { rt::serialized_fmu_state_size::<M>(c, s, size) }
            }
            check_abi!(fmi3SerializedFMUStateSize, fmi3SerializedFMUStateSizeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3SerializeFMUState(
                c: fmi3Instance,
                s: fmi3FMUState,
                bytes: *mut fmi3Byte,
                size: usize,
            ) -> fmi3Status {
                unsafe { rt::serialize_fmu_state::<M>(c, s, bytes.cast(), size) }
            }
            check_abi!(fmi3SerializeFMUState, fmi3SerializeFMUStateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DeserializeFMUState(
                c: fmi3Instance,
                bytes: *const fmi3Byte,
                size: usize,
                s: *mut fmi3FMUState,
            ) -> fmi3Status {
                unsafe { rt::deserialize_fmu_state::<M>(c, bytes.cast(), size, s) }
            }
            check_abi!(fmi3DeserializeFMUState, fmi3DeserializeFMUStateTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3GetDirectionalDerivative(
                c: fmi3Instance,
                unknowns: *const fmi3ValueReference,
                n_unknowns: usize,
                knowns: *const fmi3ValueReference,
                n_knowns: usize,
                seed: *const fmi3Float64,
                n_seed: usize,
                sensitivity: *mut fmi3Float64,
                n_sensitivity: usize,
            ) -> fmi3Status {
                unsafe {
                    rt3::get_directional_derivative::<M>(
                        c,
                        unknowns,
                        n_unknowns,
                        knowns,
                        n_knowns,
                        seed,
                        n_seed,
                        sensitivity,
                        n_sensitivity,
                    )
                }
            }
            check_abi!(fmi3GetDirectionalDerivative, fmi3GetDirectionalDerivativeTYPE);

            $crate::__fmi3_not_provided!(
                fmi3GetAdjointDerivative,
                fmi3GetAdjointDerivativeTYPE,
                "adjoint derivatives are not provided (providesAdjointDerivatives = false)",
                a: *const fmi3ValueReference,
                b: usize,
                d: *const fmi3ValueReference,
                e: usize,
                f: *const fmi3Float64,
                g: usize,
                h: *mut fmi3Float64,
                i: usize
            );

            #[no_mangle]
            pub unsafe extern "C" fn fmi3EnterConfigurationMode(c: fmi3Instance) -> fmi3Status {
                unsafe { rt3::enter_configuration_mode::<M>(c) }
            }
            check_abi!(fmi3EnterConfigurationMode, fmi3EnterConfigurationModeTYPE);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3ExitConfigurationMode(c: fmi3Instance) -> fmi3Status {
                unsafe { rt3::exit_configuration_mode::<M>(c) }
            }
            check_abi!(fmi3ExitConfigurationMode, fmi3ExitConfigurationModeTYPE);

            $crate::__fmi3_not_provided!(fmi3GetIntervalDecimal, fmi3GetIntervalDecimalTYPE,
                "this FMU has no clocks",
                a: *const fmi3ValueReference, b: usize, d: *mut fmi3Float64,
                e: *mut fmi3IntervalQualifier);
            $crate::__fmi3_not_provided!(fmi3GetIntervalFraction, fmi3GetIntervalFractionTYPE,
                "this FMU has no clocks",
                a: *const fmi3ValueReference, b: usize, d: *mut fmi3UInt64,
                e: *mut fmi3UInt64, f: *mut fmi3IntervalQualifier);
            $crate::__fmi3_not_provided!(fmi3GetShiftDecimal, fmi3GetShiftDecimalTYPE,
                "this FMU has no clocks",
                a: *const fmi3ValueReference, b: usize, d: *mut fmi3Float64);
            $crate::__fmi3_not_provided!(fmi3GetShiftFraction, fmi3GetShiftFractionTYPE,
                "this FMU has no clocks",
                a: *const fmi3ValueReference, b: usize, d: *mut fmi3UInt64, e: *mut fmi3UInt64);
            $crate::__fmi3_not_provided!(fmi3SetIntervalDecimal, fmi3SetIntervalDecimalTYPE,
                "this FMU has no clocks",
                a: *const fmi3ValueReference, b: usize, d: *const fmi3Float64);
            $crate::__fmi3_not_provided!(fmi3SetIntervalFraction, fmi3SetIntervalFractionTYPE,
                "this FMU has no clocks",
                a: *const fmi3ValueReference, b: usize, d: *const fmi3UInt64,
                e: *const fmi3UInt64);
            $crate::__fmi3_not_provided!(fmi3SetShiftDecimal, fmi3SetShiftDecimalTYPE,
                "this FMU has no clocks",
                a: *const fmi3ValueReference, b: usize, d: *const fmi3Float64);
            $crate::__fmi3_not_provided!(fmi3SetShiftFraction, fmi3SetShiftFractionTYPE,
                "this FMU has no clocks",
                a: *const fmi3ValueReference, b: usize, d: *const fmi3UInt64,
                e: *const fmi3UInt64);
            $crate::__fmi3_not_provided!(fmi3EvaluateDiscreteStates, fmi3EvaluateDiscreteStatesTYPE,
                "this FMU has no Event Mode (providesEvaluateDiscreteStates = false)");
            $crate::__fmi3_not_provided!(fmi3UpdateDiscreteStates, fmi3UpdateDiscreteStatesTYPE,
                "this FMU has no Event Mode (hasEventMode = false)",
                a: *mut fmi3Boolean, b: *mut fmi3Boolean, d: *mut fmi3Boolean,
                e: *mut fmi3Boolean, f: *mut fmi3Boolean, g: *mut fmi3Float64);
            $crate::__fmi3_not_provided!(fmi3EnterContinuousTimeMode, fmi3EnterContinuousTimeModeTYPE,
                "Model Exchange is not provided");
            $crate::__fmi3_not_provided!(fmi3CompletedIntegratorStep, fmi3CompletedIntegratorStepTYPE,
                "Model Exchange is not provided",
                a: fmi3Boolean, b: *mut fmi3Boolean, d: *mut fmi3Boolean);
            $crate::__fmi3_not_provided!(fmi3SetTime, fmi3SetTimeTYPE,
                "Model Exchange is not provided", a: fmi3Float64);
            $crate::__fmi3_not_provided!(fmi3SetContinuousStates, fmi3SetContinuousStatesTYPE,
                "Model Exchange is not provided", a: *const fmi3Float64, b: usize);
            $crate::__fmi3_not_provided!(fmi3GetContinuousStateDerivatives,
                fmi3GetContinuousStateDerivativesTYPE,
                "Model Exchange is not provided", a: *mut fmi3Float64, b: usize);
            $crate::__fmi3_not_provided!(fmi3GetEventIndicators, fmi3GetEventIndicatorsTYPE,
                "Model Exchange is not provided", a: *mut fmi3Float64, b: usize);
            $crate::__fmi3_not_provided!(fmi3GetContinuousStates, fmi3GetContinuousStatesTYPE,
                "Model Exchange is not provided", a: *mut fmi3Float64, b: usize);
            $crate::__fmi3_not_provided!(fmi3GetNominalsOfContinuousStates,
                fmi3GetNominalsOfContinuousStatesTYPE,
                "Model Exchange is not provided", a: *mut fmi3Float64, b: usize);
            $crate::__fmi3_not_provided!(fmi3GetNumberOfEventIndicators, fmi3GetNumberOfEventIndicatorsTYPE,
                "Model Exchange is not provided", a: *mut usize);
            $crate::__fmi3_not_provided!(fmi3GetNumberOfContinuousStates,
                fmi3GetNumberOfContinuousStatesTYPE,
                "Model Exchange is not provided", a: *mut usize);
            $crate::__fmi3_not_provided!(fmi3EnterStepMode, fmi3EnterStepModeTYPE,
                "Step Mode follows fmi3ExitInitializationMode directly: this FMU has no Event Mode (hasEventMode = false)");
            $crate::__fmi3_not_provided!(fmi3GetOutputDerivatives, fmi3GetOutputDerivativesTYPE,
                "output derivatives are not provided (maxOutputDerivativeOrder = 0)",
                a: *const fmi3ValueReference, b: usize, d: *const fmi3Int32,
                e: *mut fmi3Float64, f: usize);
            $crate::__fmi3_not_provided!(fmi3ActivateModelPartition, fmi3ActivateModelPartitionTYPE,
                "Scheduled Execution is not provided", a: fmi3ValueReference, b: fmi3Float64);

            #[no_mangle]
            pub unsafe extern "C" fn fmi3DoStep(
                c: fmi3Instance,
                t: fmi3Float64,
                h: fmi3Float64,
                no_set_prior: fmi3Boolean,
                event_handling_needed: *mut fmi3Boolean,
                terminate_simulation: *mut fmi3Boolean,
                early_return: *mut fmi3Boolean,
                last_successful_time: *mut fmi3Float64,
            ) -> fmi3Status {
                unsafe {
                    rt3::do_step::<M>(
                        c,
                        t,
                        h,
                        no_set_prior,
                        event_handling_needed,
                        terminate_simulation,
                        early_return,
                        last_successful_time,
                    )
                }
            }
            check_abi!(fmi3DoStep, fmi3DoStepTYPE);
        }
    };
}

/// fmi3Get*/fmi3Set* of a type without variables (inside [`crate::export_fmi3!`], where `M`,
/// `rt3` and the FMI 3.0 types are in scope).
#[macro_export]
#[doc(hidden)]
macro_rules! __fmi3_no_such_type {
    ($name:ident, $ty:ident, $tn:literal, $val:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            n: usize,
            _values: $val,
            _n_values: usize,
        ) -> fmi3Status {
            unsafe { rt3::no_such_type::<M>(c, stringify!($name), $tn, vr, n) }
        }
        const _: $ty = Some($name);
    };
}

/// A function answered with fmi3Error and the reason, whatever its arguments (inside
/// [`crate::export_fmi3!`]).
#[macro_export]
#[doc(hidden)]
macro_rules! __fmi3_not_provided {
    ($name:ident, $ty:ident, $why:literal $(, $arg:ident: $t:ty)*) => {
        #[no_mangle]
        pub unsafe extern "C" fn $name(c: fmi3Instance $(, $arg: $t)*) -> fmi3Status {
            $(let _ = $arg;)*
            unsafe { rt3::not_provided::<M>(c, stringify!($name), $why) }
        }
        const _: $ty = Some($name);
    };
}

/// fmi3Get* and fmi3Set* of a type with variables (inside [`crate::export_fmi3!`]).
#[macro_export]
#[doc(hidden)]
macro_rules! __fmi3_typed {
    ($get:ident, $gty:ident, $gf:ident, $set:ident, $sty:ident, $sf:ident, $t:ty) => {
        #[no_mangle]
        pub unsafe extern "C" fn $get(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            n: usize,
            values: *mut $t,
            n_values: usize,
        ) -> fmi3Status {
            unsafe { rt3::$gf::<M>(c, vr, n, values, n_values) }
        }
        const _: $gty = Some($get);

        #[no_mangle]
        pub unsafe extern "C" fn $set(
            c: fmi3Instance,
            vr: *const fmi3ValueReference,
            n: usize,
            values: *const $t,
            n_values: usize,
        ) -> fmi3Status {
            unsafe { rt3::$sf::<M>(c, vr, n, values, n_values) }
        }
        const _: $sty = Some($set);
    };
}
