//! Instantiation, experiment setup, mode changes, termination and reset.

use super::*;

/// `fmi2Instantiate`.
///
/// # Safety
/// Pointers as in the FMI 2.0 standard: strings NUL-terminated or null, `functions` null or valid.
pub unsafe fn instantiate<M: Model>(
    instance_name: fmi2String,
    fmu_type: fmi2Type,
    guid: fmi2String,
    resource_location: fmi2String,
    functions: *const fmi2CallbackFunctions,
    _visible: fmi2Boolean,
    logging_on: fmi2Boolean,
) -> fmi2Component {
    if functions.is_null() {
        return std::ptr::null_mut();
    }
    // SAFETY: checked non-null; the host owns it for the duration of this call, we copy it.
    let cbs = unsafe { *functions };
    let sink = Sink::Fmi2(cbs.logger, cbs.componentEnvironment);
    // SAFETY: FMI strings are NUL-terminated or null.
    let (name, token) = unsafe { (c_str(instance_name).unwrap_or(""), c_str(guid)) };
    let resources = match unsafe { c_str(resource_location) } {
        None | Some("") => Ok(None),
        Some(uri) => resource_path_from_uri(uri).map(Some),
    };
    let refused = (fmu_type != fmi2Type_fmi2CoSimulation).then(|| {
        format!("fmuType {fmu_type} is not supported: this FMU implements Co-Simulation only")
    });
    new_instance::<M>(
        "fmi2Instantiate",
        name,
        token,
        resources,
        refused,
        sink,
        logging_on != 0,
        |_| Ok(Api::Fmi2),
    )
}

/// The instantiation both standards share: read the resources once (the description and the
/// model), check the GUID (FMI 3.0: the instantiation token, the same text), make the instance.
/// `refused` is a reason to refuse found before (reported through the host's logger),
/// `api` what the calling standard adds to the instance.
#[allow(clippy::too_many_arguments)]
pub(crate) fn new_instance<M: Model>(
    function: &str,
    name: &str,
    token: Option<&str>,
    resources: Result<Option<std::path::PathBuf>, String>,
    refused: Option<String>,
    sink: Sink,
    logging_on: bool,
    api: impl FnOnce(&ModelDescription) -> Result<Api, String>,
) -> fmi2Component {
    let result = catch_unwind(AssertUnwindSafe(
        || -> Result<Box<Instance<M>>, (String, String)> {
            let resources = resources.map_err(|e| (name.to_owned(), e))?;
            // One read of the resources gives both the description and the model (ARCHITECTURE.md:
            // the scene is parsed once per instance).
            let (desc, model) = M::load(resources.as_deref(), name)
                .map_err(|e| (name.to_owned(), format!("cannot instantiate: {e}")))?;
            let categories: Vec<String> = desc
                .all_log_categories()
                .into_iter()
                .map(|(n, _)| n)
                .collect();
            let logger = HostLogger::new(sink, name, categories, logging_on);
            let fail = |msg: String| {
                logger.send(
                    fmi2Status_fmi2Error,
                    "logStatusError",
                    &format!("{function}: {msg}"),
                );
                (String::new(), msg)
            };
            if let Some(why) = refused {
                return Err(fail(why));
            }
            let expected = desc.guid();
            match token {
                Some(g) if g == expected => {}
                Some(g) => {
                    return Err(fail(format!(
                        "GUID {g} does not match this FMU's GUID {expected}: {}",
                        guid_mismatch_reason(
                            &desc,
                            g,
                            resources.as_deref(),
                            function.starts_with("fmi3")
                        )
                    )))
                }
                None => return Err(fail("the GUID is null".to_owned())),
            }
            let api = api(&desc).map_err(fail)?;
            let index = desc
                .variables
                .iter()
                .enumerate()
                .map(|(i, v)| ((v.vr, v.ty), i))
                .collect();
            let checked = Instance::<M>::checked_variables(&desc);
            Ok(Box::new(Instance {
                magic: INSTANCE_MAGIC,
                model,
                guid: expected,
                desc,
                index,
                checked,
                state: MachineState::Instantiated,
                logger,
                strings: Vec::new(),
                last_successful_time: 0.0,
                terminated: false,
                last_step_status: fmi2Status_fmi2OK,
                last_step_non_finite: false,
                api,
            }))
        },
    ));
    match result {
        Ok(Ok(b)) => Box::into_raw(b) as fmi2Component,
        Ok(Err((n, msg))) => {
            if !n.is_empty() {
                // The logger did not exist yet: report through a temporary one.
                let l = HostLogger::new(sink, &n, vec![], true);
                l.send(
                    fmi2Status_fmi2Error,
                    "logStatusError",
                    &format!("{function}: {msg}"),
                );
            }
            std::ptr::null_mut()
        }
        Err(p) => {
            let l = HostLogger::new(sink, name, vec![], true);
            l.send(
                fmi2Status_fmi2Fatal,
                "logStatusFatal",
                &format!("{function}: internal error (panic: {})", panic_message(&*p)),
            );
            std::ptr::null_mut()
        }
    }
}

/// `fmi2FreeInstance`.
///
/// # Safety
/// `c` null or from [`instantiate`] of the same model type, not yet freed.
pub unsafe fn free_instance<M: Model>(c: fmi2Component) {
    // SAFETY: forwarded contract.
    let status = unsafe {
        with_instance::<M>(c, "fmi2FreeInstance", Call::FreeInstance, |_| {
            fmi2Status_fmi2OK
        })
    };
    if status == fmi2Status_fmi2OK {
        // SAFETY: `c` came from Box::into_raw in `instantiate` and is freed exactly once here.
        let mut b = unsafe { Box::from_raw(c as *mut Instance<M>) };
        b.magic = 0;
        let _ = catch_unwind(AssertUnwindSafe(move || drop(b)));
    }
}

/// `fmi2SetDebugLogging`.
///
/// # Safety
/// `categories` null or an array of `n` C strings.
pub unsafe fn set_debug_logging<M: Model>(
    c: fmi2Component,
    logging_on: fmi2Boolean,
    n: usize,
    categories: *const fmi2String,
) -> fmi2Status {
    const F: &str = "fmi2SetDebugLogging";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::SetDebugLogging, |inst| {
            if n > 0 && categories.is_null() {
                return inst.error(F, "categories is null but nCategories > 0");
            }
            let mut names = Vec::with_capacity(n);
            for i in 0..n {
                match c_str(*categories.add(i)) {
                    Some(s) => names.push(s.to_owned()),
                    None => return inst.error(F, &format!("category {i} is null or not UTF-8")),
                }
            }
            match inst.logger.set(logging_on != 0, &names) {
                Ok(()) => fmi2Status_fmi2OK,
                Err(m) => inst.error(F, &m),
            }
        })
    }
}

/// `fmi2SetupExperiment`.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn setup_experiment<M: Model>(
    c: fmi2Component,
    tolerance_defined: fmi2Boolean,
    tolerance: fmi2Real,
    start: fmi2Real,
    stop_defined: fmi2Boolean,
    stop: fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetupExperiment";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::SetupExperiment, |inst| {
            if !start.is_finite() {
                return inst.error(F, &format!("startTime {start} is not finite"));
            }
            if stop_defined != 0 && stop < start {
                return inst.error(F, &format!("stopTime {stop} is before startTime {start}"));
            }
            inst.model.setup_experiment(
                start,
                (stop_defined != 0).then_some(stop),
                (tolerance_defined != 0).then_some(tolerance),
            );
            inst.last_successful_time = start;
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2EnterInitializationMode`.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn enter_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2EnterInitializationMode";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::EnterInitializationMode, |inst| {
            match inst.model.enter_initialization_mode(&inst.logger) {
                Ok(()) => {
                    inst.state = MachineState::InitializationMode;
                    fmi2Status_fmi2OK
                }
                Err(e) => inst.model_error(F, e),
            }
        })
    }
}

/// `fmi2ExitInitializationMode`.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn exit_initialization_mode<M: Model>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2ExitInitializationMode";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::ExitInitializationMode, |inst| {
            let result =
                inst.model
                    .exit_initialization_mode(&inst.logger)
                    .and_then(|()| match inst.first_non_finite() {
                        Some(bad) => Err(ModelError::new(format!(
                            "{bad}: the initial state is not finite"
                        ))),
                        None => Ok(()),
                    });
            match result {
                Ok(()) => {
                    inst.state = MachineState::StepComplete;
                    inst.last_successful_time = inst.model.time();
                    fmi2Status_fmi2OK
                }
                Err(e) => inst.model_error(F, e),
            }
        })
    }
}

/// `fmi2Terminate`.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn terminate<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, "fmi2Terminate", Call::Terminate, |inst| {
            inst.state = MachineState::Terminated;
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2Reset`.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn reset<M: Model>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2Reset";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::Reset, |inst| match inst.model.reset() {
            Ok(()) => {
                inst.state = MachineState::Instantiated;
                inst.terminated = false;
                inst.last_successful_time = 0.0;
                inst.last_step_status = fmi2Status_fmi2OK;
                fmi2Status_fmi2OK
            }
            Err(e) => inst.model_error(F, e),
        })
    }
}

/// Why the GUID a host passes (the modelDescription.xml's) is not the one the resources give.
/// The GUID hashes the description and the embedded scene, so the FMU's own
/// modelDescription.xml (beside `resources/`) is compared with the description the scene gives:
/// equal, only the scene can differ; otherwise the first differing line names the variable.
fn guid_mismatch_reason(
    desc: &crate::model::ModelDescription,
    guid: &str,
    resources: Option<&std::path::Path>,
    fmi3: bool,
) -> String {
    let theirs = resources
        .and_then(|r| r.parent())
        .map(|d| d.join("modelDescription.xml"))
        .and_then(|p| std::fs::read_to_string(p).ok());
    let Some(theirs) = theirs else {
        return "the modelDescription.xml the host read is not this binary's (another build or \
                another scene)"
            .to_owned();
    };
    // the description in the host's standard, with the host's GUID (instantiation token)
    let ours = if fmi3 {
        match crate::fmi3::xml::to_xml(desc) {
            Ok(x) => x.replace(&desc.guid(), guid),
            Err(e) => return format!("the description has no FMI 3.0 form: {e}"),
        }
    } else {
        crate::description::to_xml_with_guid(desc, guid)
    };
    let mut variable = None;
    let mut diff = None;
    for (a, b) in ours.lines().zip(theirs.lines()) {
        if a != b {
            diff = Some((a.trim(), b.trim()));
            break;
        }
        if let Some(n) = a.split("name=\"").nth(1).and_then(|r| r.split('"').next()) {
            variable = Some(n);
        }
    }
    match diff {
        None if ours.lines().count() == theirs.lines().count() => {
            "the modelDescription.xml is the one resources/scene.toml describes apart from its \
             guid attribute: either the embedded scene was edited after packing (a value that \
             changes no variable of the description) or the guid attribute was (restore them \
             or pack the FMU again)"
                .to_owned()
        }
        None => "the embedded scene (resources/scene.toml) describes another number of \
                 variables than modelDescription.xml: it is not the scene this FMU was packed \
                 with (restore it or pack the FMU again)"
            .to_owned(),
        Some((a, b)) => format!(
            "the embedded scene (resources/scene.toml) is not the one this FMU was packed with: \
             it gives `{a}` where modelDescription.xml has `{b}`{} (restore the scene or pack \
             the FMU again)",
            variable
                .map(|v| format!(" (at variable {v})"))
                .unwrap_or_default()
        ),
    }
}
