//! The generic runtime behind every exported fmi3* function: a translation into the shared
//! FMI 2.0 code of [`crate::runtime`] where the standards agree (module documentation of
//! [`crate::fmi3`]), the rest here. Every function checks the instance pointer, the call
//! sequence and the pointers it reads, and contains panics (through
//! `with_instance`).

pub use super::values::*;
use super::values::{resolve, scalars};
use super::Fmi3Part;
use crate::model::{Model, ValueRef};
use crate::runtime::{self as rt, c_str, with_instance, Api, Instance, Sink, INSTANCE_MAGIC};
use crate::state_machine::{Call, MachineState};
use fmi_sys::fmi2::{fmi2Boolean, fmi2Status_fmi2Discard, fmi2Status_fmi2Error, fmi2Status_fmi2OK};
use fmi_sys::fmi3::*;
use std::ffi::c_char;
use std::path::PathBuf;

const OK: fmi3Status = fmi2Status_fmi2OK;
const ERROR: fmi3Status = fmi2Status_fmi2Error;

/// `fmi3GetVersion`.
pub fn get_version() -> *const c_char {
    c"3.0".as_ptr()
}

/// The FMI 3.0 part of the instance behind `c`, read without a call-sequence check (for the
/// translation before the shared code checks); `None` for a pointer that is no live FMI 3.0
/// instance of this model.
///
/// # Safety
/// `c` null or from [`instantiate_co_simulation`] of the same model type, not yet freed.
unsafe fn part<'a, M: Model>(c: fmi3Instance) -> Option<&'a Fmi3Part> {
    if c.is_null() {
        return None;
    }
    // SAFETY: per the contract, a non-null `c` points to a live `Instance<M>`.
    let inst = unsafe { &*(c as *const Instance<M>) };
    (inst.magic == INSTANCE_MAGIC)
        .then(|| inst.fmi3())
        .flatten()
}

/// `fmi3InstantiateCoSimulation`. Event Mode is not provided (`hasEventMode = false`), so an
/// instance asked for it is refused; intermediate update is not provided, so the callback and the
/// required intermediate variables are not used.
///
/// # Safety
/// Strings NUL-terminated or null, callbacks null or valid for the instance's life.
#[allow(clippy::too_many_arguments)]
pub unsafe fn instantiate_co_simulation<M: Model>(
    instance_name: fmi3String,
    token: fmi3String,
    resource_path: fmi3String,
    _visible: fmi3Boolean,
    logging_on: fmi3Boolean,
    event_mode_used: fmi3Boolean,
    early_return_allowed: fmi3Boolean,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    let sink = Sink::Fmi3(log_message, env);
    // SAFETY: FMI strings are NUL-terminated or null.
    let (name, token, path) = unsafe {
        (
            c_str(instance_name).unwrap_or(""),
            c_str(token),
            c_str(resource_path),
        )
    };
    // FMI 3.0: the absolute path of resources/ with a trailing separator, or null
    let resources = Ok(path.filter(|p| !p.is_empty()).map(PathBuf::from));
    let refused = event_mode_used.then(|| {
        "eventModeUsed = true: this FMU has no Event Mode (hasEventMode = false in its \
         modelDescription.xml)"
            .to_owned()
    });
    rt::new_instance::<M>(
        "fmi3InstantiateCoSimulation",
        name,
        token,
        resources,
        refused,
        sink,
        logging_on,
        |desc| {
            let view = super::view::View::new(desc).map_err(|e| e.message)?;
            Ok(Api::Fmi3(Box::new(Fmi3Part {
                view,
                early_return_allowed,
            })))
        },
    )
}

/// `fmi3InstantiateModelExchange` and `fmi3InstantiateScheduledExecution`: not provided (null,
/// with the reason through the host's logger).
///
/// # Safety
/// `instance_name` NUL-terminated or null; `log_message` null or valid.
pub unsafe fn instantiate_other(
    function: &str,
    instance_name: fmi3String,
    env: fmi3InstanceEnvironment,
    log_message: fmi3LogMessageCallback,
) -> fmi3Instance {
    // SAFETY: FMI strings are NUL-terminated or null.
    let name = unsafe { c_str(instance_name) }.unwrap_or("");
    let l = rt::HostLogger::new(Sink::Fmi3(log_message, env), name, vec![], true);
    l.send(
        ERROR,
        "logStatusError",
        &format!("{function}: this FMU implements Co-Simulation only"),
    );
    std::ptr::null_mut()
}

/// `fmi3EnterInitializationMode`: fmi2SetupExperiment and fmi2EnterInitializationMode.
///
/// # Safety
/// `c` as for `part`.
pub unsafe fn enter_initialization_mode<M: Model>(
    c: fmi3Instance,
    tolerance_defined: fmi3Boolean,
    tolerance: f64,
    start: f64,
    stop_defined: fmi3Boolean,
    stop: f64,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        if part::<M>(c).is_none() {
            return ERROR;
        }
        let s = rt::setup_experiment::<M>(
            c,
            tolerance_defined as fmi2Boolean,
            tolerance,
            start,
            stop_defined as fmi2Boolean,
            stop,
        );
        if s != OK {
            return s;
        }
        rt::enter_initialization_mode::<M>(c)
    }
}

/// `fmi3EnterConfigurationMode` (from Instantiated; there is no Reconfiguration Mode: no size is
/// tunable).
///
/// # Safety
/// `c` as for `part`.
pub unsafe fn enter_configuration_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(
            c,
            "fmi3EnterConfigurationMode",
            Call::EnterConfigurationMode,
            |inst| {
                inst.state = MachineState::ConfigurationMode;
                OK
            },
        )
    }
}

/// `fmi3ExitConfigurationMode`.
///
/// # Safety
/// `c` as for `part`.
pub unsafe fn exit_configuration_mode<M: Model>(c: fmi3Instance) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(
            c,
            "fmi3ExitConfigurationMode",
            Call::ExitConfigurationMode,
            |inst| {
                inst.state = MachineState::Instantiated;
                OK
            },
        )
    }
}

/// `fmi3GetDirectionalDerivative`: the shared FMI 2.0 code on the arrays' elements (the step
/// Jacobian behind `step_jacobian`, as in FMI 2.0; docs/FMI_HOSTS.md).
///
/// # Safety
/// FMI 3.0 pointer contract.
#[allow(clippy::too_many_arguments)]
pub unsafe fn get_directional_derivative<M: Model>(
    c: fmi3Instance,
    unknowns: *const fmi3ValueReference,
    n_unknowns: usize,
    knowns: *const fmi3ValueReference,
    n_knowns: usize,
    seed: *const f64,
    n_seed: usize,
    sensitivity: *mut f64,
    n_sensitivity: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetDirectionalDerivative";
    // SAFETY: forwarded contract.
    unsafe {
        let u = match resolve::<M>(
            c,
            F,
            Ty::Float64,
            unknowns,
            n_unknowns,
            !sensitivity.is_null(),
            n_sensitivity,
        ) {
            Ok(p) => p,
            Err(s) => return s,
        };
        let k = match resolve::<M>(c, F, Ty::Float64, knowns, n_knowns, !seed.is_null(), n_seed) {
            Ok(p) => p,
            Err(s) => return s,
        };
        let u: Vec<ValueRef> = u.iter().flat_map(scalars).collect();
        let k: Vec<ValueRef> = k.iter().flat_map(scalars).collect();
        // A known of an array is all its elements, so a Jacobian's column (one element seeded)
        // comes with n - 1 zero seeds: they add nothing to the linear answer, and the shared
        // code gets only the seeded elements (as an FMI 2.0 host passes them).
        let seeds = if n_seed == 0 {
            &[][..]
        } else {
            std::slice::from_raw_parts(seed, n_seed)
        };
        let (k, seeds): (Vec<ValueRef>, Vec<f64>) = k
            .iter()
            .zip(seeds)
            .filter(|(_, &x)| x != 0.0)
            .map(|(&r, &x)| (r, x))
            .unzip();
        rt::get_directional_derivative::<M>(
            c,
            u.as_ptr(),
            u.len(),
            k.as_ptr(),
            k.len(),
            seeds.as_ptr(),
            sensitivity,
        )
    }
}

/// `fmi3GetNumberOfVariableDependencies`: an output depends on no input directly (an input acts
/// through the next step), as `<ModelStructure>` declares; for other variables the dependencies
/// are not declared.
///
/// # Safety
/// `c` as for `part`; `n` null or valid.
pub unsafe fn get_number_of_variable_dependencies<M: Model>(
    c: fmi3Instance,
    vr: fmi3ValueReference,
    n: *mut usize,
) -> fmi3Status {
    const F: &str = "fmi3GetNumberOfVariableDependencies";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetStructural, |inst| {
            let Some(p) = inst.fmi3() else {
                return ERROR;
            };
            if n.is_null() {
                return inst.error(F, "nDependencies is a null pointer");
            }
            match p.view.find(vr) {
                Some(v) if p.view.is_output(&inst.desc, v) => {
                    *n = 0;
                    OK
                }
                _ => inst.error(
                    F,
                    &format!("value reference {vr} is not an output: dependencies are declared for outputs only"),
                ),
            }
        })
    }
}

/// `fmi3GetVariableDependencies`: none (see [`get_number_of_variable_dependencies`]).
///
/// # Safety
/// `c` as for `part`.
pub unsafe fn get_variable_dependencies<M: Model>(
    c: fmi3Instance,
    vr: fmi3ValueReference,
    n: usize,
) -> fmi3Status {
    const F: &str = "fmi3GetVariableDependencies";
    let mut count = 0usize;
    // SAFETY: forwarded contract.
    let s = unsafe { get_number_of_variable_dependencies::<M>(c, vr, &mut count) };
    if s != OK {
        return s;
    }
    if n == count {
        return OK;
    }
    // SAFETY: as above.
    unsafe {
        with_instance::<M>(c, F, Call::GetStructural, |inst| {
            inst.error(
                F,
                &format!("nDependencies is {n}: value reference {vr} has {count}"),
            )
        })
    }
}

/// `fmi3DoStep`: the shared step, with what FMI 3.0 reports beside the status. A step the model
/// cannot complete (the collapse) is an early return with `terminateSimulation` and fmi3OK where
/// the host allows early return, otherwise fmi3Discard with `terminateSimulation`,
/// `lastSuccessfulTime` the model's time in both; a step whose state went non-finite is always
/// fmi3Discard, at the step's start (there is no valid state to return early to).
///
/// # Safety
/// `c` as for `part`; the four output pointers valid.
#[allow(clippy::too_many_arguments)]
pub unsafe fn do_step<M: Model>(
    c: fmi3Instance,
    t: f64,
    h: f64,
    no_set_prior: fmi3Boolean,
    event_handling_needed: *mut fmi3Boolean,
    terminate_simulation: *mut fmi3Boolean,
    early_return: *mut fmi3Boolean,
    last_successful_time: *mut f64,
) -> fmi3Status {
    const F: &str = "fmi3DoStep";
    // SAFETY: forwarded contract.
    unsafe {
        let Some(early_allowed) = part::<M>(c).map(|p| p.early_return_allowed) else {
            return ERROR;
        };
        if event_handling_needed.is_null()
            || terminate_simulation.is_null()
            || early_return.is_null()
            || last_successful_time.is_null()
        {
            return with_instance::<M>(c, F, Call::DoStep, |inst| {
                inst.error(
                    F,
                    "eventHandlingNeeded, terminateSimulation, earlyReturn or lastSuccessfulTime is a null pointer",
                )
            });
        }
        let s = rt::do_step::<M>(c, t, h, no_set_prior as fmi2Boolean);
        let inst = &*(c as *const Instance<M>);
        *event_handling_needed = false;
        *terminate_simulation = inst.terminated;
        *last_successful_time = inst.last_successful_time;
        *early_return = false;
        // an early return hands the host a valid state at lastSuccessfulTime, inside the step:
        // the model's end (the collapse) is one, a state gone non-finite is not (fmi3Discard)
        if s == fmi2Status_fmi2Discard
            && early_allowed
            && !inst.last_step_non_finite
            && inst.last_successful_time >= t
        {
            *early_return = true;
            return OK;
        }
        s
    }
}

/// A function of FMI 3.0 this FMU does not provide: fmi3Error with the reason.
///
/// # Safety
/// `c` as for `part`.
pub unsafe fn not_provided<M: Model>(
    c: fmi3Instance,
    function: &'static str,
    why: &'static str,
) -> fmi3Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, function, Call::NotProvided, |inst| {
            inst.error(function, why)
        })
    }
}
