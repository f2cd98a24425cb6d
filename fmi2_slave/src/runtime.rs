//! The generic runtime behind every exported fmi2* function.
//!
//! Each entry point of [`crate::export_fmu!`] calls one function here, generic over the model type.
//! Every function: checks the instance pointer, asks the call-sequence table
//! ([`crate::state_machine`]), checks pointers and value references, calls the model inside
//! `catch_unwind` (a panic becomes fmi2Fatal plus a log line and the instance becomes unusable),
//! and maps the result to an fmi2Status. There is no global state: everything lives in the boxed
//! [`Instance`] the host holds.

use crate::model::{
    Causality, Log, LogLevel, Model, ModelDescription, ModelError, StepOutcome, ValueRef, VarType,
    Variability,
};
use crate::state_machine::{allowed, Call, MachineState};
use crate::uri::resource_path_from_uri;
use fmi_sys::fmi2::*;
use std::collections::HashMap;
use std::ffi::{c_char, c_void, CStr, CString};
use std::panic::{catch_unwind, AssertUnwindSafe};

const INSTANCE_MAGIC: u64 = 0x4243_4f53_494d_4632; // "BCOSIMF2"
const SNAPSHOT_MAGIC: u64 = 0x4243_534e_4150_5332;
const SERIAL_MAGIC: &[u8; 8] = b"BCFMUST\0";
const SERIAL_RUNTIME_VERSION: u32 = 1;

/// The host's logger plus the categories it enabled.
pub struct HostLogger {
    callback: fmi2CallbackLogger,
    env: fmi2ComponentEnvironment,
    instance_name: CString,
    categories: Vec<String>,
    enabled: Vec<bool>,
}

// SAFETY: the environment pointer is only handed back to the host's own callback, which FMI
// requires to be callable from any thread that calls into the FMU.
unsafe impl Send for HostLogger {}

impl HostLogger {
    fn new(
        callback: fmi2CallbackLogger,
        env: fmi2ComponentEnvironment,
        name: &str,
        categories: Vec<String>,
        logging_on: bool,
    ) -> Self {
        let n = categories.len();
        HostLogger {
            callback,
            env,
            instance_name: to_cstring(name),
            categories,
            enabled: vec![logging_on; n],
        }
    }

    /// Send one message; errors and fatal errors are always sent, the rest only when enabled.
    pub fn send(&self, status: fmi2Status, category: &str, message: &str) {
        let always = status == fmi2Status_fmi2Error || status == fmi2Status_fmi2Fatal;
        if !always && !self.enabled(category) {
            return;
        }
        if let Some(cb) = self.callback {
            let cat = to_cstring(category);
            let msg = to_cstring(message);
            // SAFETY: the callback comes from the host's fmi2CallbackFunctions; FMI requires it
            // to be a printf-style function, which we call with the format "%s" and one C string.
            unsafe {
                cb(
                    self.env,
                    self.instance_name.as_ptr(),
                    status,
                    cat.as_ptr(),
                    c"%s".as_ptr(),
                    msg.as_ptr(),
                )
            };
        }
    }

    fn set(&mut self, on: bool, names: &[String]) -> Result<(), String> {
        if names.is_empty() {
            self.enabled.iter_mut().for_each(|e| *e = on);
            return Ok(());
        }
        for n in names {
            match self.categories.iter().position(|c| c == n) {
                Some(i) => self.enabled[i] = on,
                None => {
                    return Err(format!(
                        "unknown log category \"{n}\"; declared: {}",
                        self.categories.join(", ")
                    ))
                }
            }
        }
        Ok(())
    }
}

impl Log for HostLogger {
    fn log(&self, level: LogLevel, category: &str, message: &str) {
        let status = match level {
            LogLevel::Info => fmi2Status_fmi2OK,
            LogLevel::Warning => fmi2Status_fmi2Warning,
            LogLevel::Error => fmi2Status_fmi2Error,
        };
        self.send(status, category, message);
    }

    fn enabled(&self, category: &str) -> bool {
        let on = |name: &str| {
            self.categories
                .iter()
                .position(|c| c == name)
                .map(|i| self.enabled[i])
                .unwrap_or(false)
        };
        on(category) || on("logAll")
    }
}

fn to_cstring(s: &str) -> CString {
    CString::new(s.replace('\0', " ")).expect("NULs were replaced")
}

/// One FMU instance: the model plus everything the runtime tracks around it.
pub struct Instance<M: Model> {
    magic: u64,
    model: M,
    desc: ModelDescription,
    guid: String,
    index: HashMap<(ValueRef, VarType), usize>,
    state: MachineState,
    logger: HostLogger,
    strings: Vec<CString>,
    last_successful_time: f64,
    terminated: bool,
    last_step_status: fmi2Status,
}

/// The FMU state handed to the host by fmi2GetFMUstate.
struct Snapshot<S> {
    magic: u64,
    model: S,
    machine: MachineState,
    last_successful_time: f64,
    terminated: bool,
}

impl<M: Model> Instance<M> {
    fn error(&self, function: &str, message: &str) -> fmi2Status {
        self.logger.send(
            fmi2Status_fmi2Error,
            "logStatusError",
            &format!("{function}: {message}"),
        );
        fmi2Status_fmi2Error
    }

    fn variable_index(&self, vr: ValueRef, ty: VarType) -> Option<usize> {
        self.index.get(&(vr, ty)).copied()
    }

    fn set_check(&self, function: &str, vr: ValueRef, ty: VarType) -> Result<(), fmi2Status> {
        let Some(i) = self.variable_index(vr, ty) else {
            return Err(self.error(
                function,
                &format!(
                    "unknown value reference {vr} (no {} variable has it)",
                    ty.xml_name()
                ),
            ));
        };
        let v = &self.desc.variables[i];
        if !v.is_settable() {
            return Err(self.error(
                function,
                &format!(
                    "variable {} (vr {vr}) has causality {} and cannot be set",
                    v.name,
                    v.causality.xml_name()
                ),
            ));
        }
        let call = if v.causality == Causality::Parameter && v.variability == Variability::Fixed {
            Call::SetFixedParameter
        } else {
            Call::SetTunable
        };
        if !allowed(call, self.state) {
            return Err(self.error(
                function,
                &format!(
                    "illegal call sequence: {} {} (vr {vr}) cannot be set in state {}",
                    v.variability.xml_name(),
                    v.name,
                    self.state.name()
                ),
            ));
        }
        Ok(())
    }

    fn model_error(&mut self, function: &str, e: ModelError) -> fmi2Status {
        self.state = MachineState::Error;
        self.error(function, &e.message)
    }
}

/// Panic payload as text.
fn panic_message(p: &(dyn std::any::Any + Send)) -> String {
    if let Some(s) = p.downcast_ref::<&str>() {
        (*s).to_owned()
    } else if let Some(s) = p.downcast_ref::<String>() {
        s.clone()
    } else {
        "unknown panic payload".to_owned()
    }
}

/// Check the instance pointer and the call sequence, then run `f` with panics contained.
///
/// # Safety
/// `c` must be null or a pointer returned by [`instantiate`] for the same model type and not yet
/// freed.
unsafe fn with_instance<M: Model>(
    c: fmi2Component,
    function: &str,
    call: Call,
    f: impl FnOnce(&mut Instance<M>) -> fmi2Status,
) -> fmi2Status {
    if c.is_null() {
        return fmi2Status_fmi2Error;
    }
    // SAFETY: per the contract above, a non-null `c` points to a live `Instance<M>`.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    if inst.magic != INSTANCE_MAGIC {
        return fmi2Status_fmi2Error;
    }
    if inst.state == MachineState::Fatal && call != Call::FreeInstance {
        inst.logger.send(
            fmi2Status_fmi2Fatal,
            "logStatusFatal",
            &format!("{function}: the instance had a fatal error and is unusable"),
        );
        return fmi2Status_fmi2Fatal;
    }
    if !allowed(call, inst.state) {
        return inst.error(
            function,
            &format!(
                "illegal call sequence: {function} is not allowed in state {}",
                inst.state.name()
            ),
        );
    }
    if inst.logger.enabled("logAll") {
        inst.logger.send(fmi2Status_fmi2OK, "logAll", function);
    }
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(s) => s,
        Err(p) => {
            inst.state = MachineState::Fatal;
            inst.logger.send(
                fmi2Status_fmi2Fatal,
                "logStatusFatal",
                &format!(
                    "{function}: internal error (panic: {}); the instance is unusable",
                    panic_message(&*p)
                ),
            );
            fmi2Status_fmi2Fatal
        }
    }
}

/// `fmi2GetTypesPlatform`.
pub fn get_types_platform() -> *const c_char {
    c"default".as_ptr()
}

/// `fmi2GetVersion`.
pub fn get_version() -> *const c_char {
    c"2.0".as_ptr()
}

/// Read a C string the host passed, None for null or invalid UTF-8.
///
/// # Safety
/// `s` must be null or point to a NUL-terminated string.
unsafe fn c_str<'a>(s: fmi2String) -> Option<&'a str> {
    if s.is_null() {
        None
    } else {
        // SAFETY: non-null and NUL-terminated per the FMI contract.
        unsafe { CStr::from_ptr(s) }.to_str().ok()
    }
}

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
    // SAFETY: FMI strings are NUL-terminated or null.
    let name = unsafe { c_str(instance_name) }.unwrap_or("");
    let result = catch_unwind(AssertUnwindSafe(
        || -> Result<Box<Instance<M>>, (String, String)> {
            let resources = match unsafe { c_str(resource_location) } {
                None | Some("") => None,
                Some(uri) => Some(resource_path_from_uri(uri).map_err(|e| (name.to_owned(), e))?),
            };
            // One read of the resources gives both the description and the model (ARCHITECTURE.md:
            // the scene is parsed once per instance).
            let (desc, model) = M::load(resources.as_deref(), name)
                .map_err(|e| (name.to_owned(), format!("cannot instantiate: {e}")))?;
            let categories: Vec<String> = desc
                .all_log_categories()
                .into_iter()
                .map(|(n, _)| n)
                .collect();
            let logger = HostLogger::new(
                cbs.logger,
                cbs.componentEnvironment,
                name,
                categories,
                logging_on != 0,
            );
            let fail = |msg: String| {
                logger.send(
                    fmi2Status_fmi2Error,
                    "logStatusError",
                    &format!("fmi2Instantiate: {msg}"),
                );
                (String::new(), msg)
            };
            if fmu_type != fmi2Type_fmi2CoSimulation {
                return Err(fail(format!(
                    "fmuType {fmu_type} is not supported: this FMU implements Co-Simulation only"
                )));
            }
            let expected = desc.guid();
            // SAFETY: as above.
            match unsafe { c_str(guid) } {
            Some(g) if g == expected => {}
            Some(g) => {
                return Err(fail(format!(
                    "GUID {g} does not match this FMU's GUID {expected}: the modelDescription.xml and the binary are from different builds"
                )))
            }
            None => return Err(fail("the GUID is null".to_owned())),
        }
            let index = desc
                .variables
                .iter()
                .enumerate()
                .map(|(i, v)| ((v.vr, v.ty), i))
                .collect();
            Ok(Box::new(Instance {
                magic: INSTANCE_MAGIC,
                model,
                guid: expected,
                desc,
                index,
                state: MachineState::Instantiated,
                logger,
                strings: Vec::new(),
                last_successful_time: 0.0,
                terminated: false,
                last_step_status: fmi2Status_fmi2OK,
            }))
        },
    ));
    match result {
        Ok(Ok(b)) => Box::into_raw(b) as fmi2Component,
        Ok(Err((n, msg))) => {
            if !n.is_empty() {
                // The logger did not exist yet: report through a temporary one.
                let l = HostLogger::new(cbs.logger, cbs.componentEnvironment, &n, vec![], true);
                l.send(
                    fmi2Status_fmi2Error,
                    "logStatusError",
                    &format!("fmi2Instantiate: {msg}"),
                );
            }
            std::ptr::null_mut()
        }
        Err(p) => {
            let l = HostLogger::new(cbs.logger, cbs.componentEnvironment, name, vec![], true);
            l.send(
                fmi2Status_fmi2Fatal,
                "logStatusFatal",
                &format!(
                    "fmi2Instantiate: internal error (panic: {})",
                    panic_message(&*p)
                ),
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
            match inst.model.exit_initialization_mode(&inst.logger) {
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

/// Shared body of the four fmi2Get* functions.
///
/// # Safety
/// `vr` and `value` null or arrays of `n` elements.
unsafe fn get_values<M: Model, T>(
    c: fmi2Component,
    function: &str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut T,
    get: impl Fn(&mut Instance<M>, ValueRef) -> Result<T, ModelError>,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, function, Call::GetValue, |inst| {
            if n == 0 {
                return fmi2Status_fmi2OK;
            }
            if vr.is_null() || value.is_null() {
                return inst.error(function, "vr or value is a null pointer");
            }
            for i in 0..n {
                let r = *vr.add(i);
                if inst.variable_index(r, ty).is_none() {
                    return inst.error(
                        function,
                        &format!(
                            "unknown value reference {r} (no {} variable has it)",
                            ty.xml_name()
                        ),
                    );
                }
                match get(inst, r) {
                    Ok(x) => value.add(i).write(x),
                    Err(e) => return inst.error(function, &e.message),
                }
            }
            fmi2Status_fmi2OK
        })
    }
}

/// Shared body of the four fmi2Set* functions.
///
/// # Safety
/// `vr` and `value` null or arrays of `n` elements.
unsafe fn set_values<M: Model, T: Copy>(
    c: fmi2Component,
    function: &str,
    ty: VarType,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const T,
    set: impl Fn(&mut Instance<M>, ValueRef, T) -> Result<(), ModelError>,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, function, Call::SetValue, |inst| {
            if n == 0 {
                return fmi2Status_fmi2OK;
            }
            if vr.is_null() || value.is_null() {
                return inst.error(function, "vr or value is a null pointer");
            }
            for i in 0..n {
                let r = *vr.add(i);
                if let Err(s) = inst.set_check(function, r, ty) {
                    return s;
                }
                if let Err(e) = set(inst, r, *value.add(i)) {
                    return inst.error(function, &e.message);
                }
            }
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2GetReal`.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn get_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values::<M, f64>(c, "fmi2GetReal", VarType::Real, vr, n, value, |i, r| {
            let x = i.model.get_real(r)?;
            if x.is_finite() {
                Ok(x)
            } else {
                Err(ModelError::new(format!(
                    "variable with vr {r} is not finite ({x})"
                )))
            }
        })
    }
}

/// `fmi2GetInteger`.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn get_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values::<M, i32>(
            c,
            "fmi2GetInteger",
            VarType::Integer,
            vr,
            n,
            value,
            |i, r| i.model.get_integer(r),
        )
    }
}

/// `fmi2GetBoolean`.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn get_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        get_values::<M, fmi2Boolean>(
            c,
            "fmi2GetBoolean",
            VarType::Boolean,
            vr,
            n,
            value,
            |i, r| i.model.get_boolean(r).map(|b| b as fmi2Boolean),
        )
    }
}

/// `fmi2GetString`: the returned pointers stay valid until the next fmi2GetString call.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn get_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *mut fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        if !c.is_null() && (*(c as *mut Instance<M>)).magic == INSTANCE_MAGIC {
            (*(c as *mut Instance<M>)).strings.clear();
        }
        get_values::<M, fmi2String>(c, "fmi2GetString", VarType::String, vr, n, value, |i, r| {
            let s = to_cstring(&i.model.get_string(r)?);
            let p = s.as_ptr();
            i.strings.push(s);
            Ok(p)
        })
    }
}

/// `fmi2SetReal`.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn set_real<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Real,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, f64>(c, "fmi2SetReal", VarType::Real, vr, n, value, |i, r, x| {
            if !x.is_finite() {
                return Err(ModelError::new(format!(
                    "value {x} for vr {r} is not finite"
                )));
            }
            i.model.set_real(r, x)
        })
    }
}

/// `fmi2SetInteger`.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn set_integer<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Integer,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, i32>(
            c,
            "fmi2SetInteger",
            VarType::Integer,
            vr,
            n,
            value,
            |i, r, x| i.model.set_integer(r, x),
        )
    }
}

/// `fmi2SetBoolean`.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn set_boolean<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2Boolean,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, fmi2Boolean>(
            c,
            "fmi2SetBoolean",
            VarType::Boolean,
            vr,
            n,
            value,
            |i, r, x| i.model.set_boolean(r, x != 0),
        )
    }
}

/// `fmi2SetString`.
///
/// # Safety
/// FMI 2.0 pointer contract.
pub unsafe fn set_string<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    value: *const fmi2String,
) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        set_values::<M, fmi2String>(
            c,
            "fmi2SetString",
            VarType::String,
            vr,
            n,
            value,
            |i, r, s| match c_str(s) {
                Some(s) => i.model.set_string(r, s),
                None => Err(ModelError::new(format!(
                    "string for vr {r} is null or not UTF-8"
                ))),
            },
        )
    }
}

/// `fmi2GetFMUstate`: a new snapshot, or the host's previous one overwritten in place.
///
/// # Safety
/// `state` null or a valid pointer to an fmi2FMUstate that is null or from this FMU.
pub unsafe fn get_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2GetFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetFmuState, |inst| {
            if state.is_null() {
                return inst.error(F, "FMUstate pointer is null");
            }
            let snap = Snapshot {
                magic: SNAPSHOT_MAGIC,
                model: inst.model.get_state(),
                machine: inst.state,
                last_successful_time: inst.last_successful_time,
                terminated: inst.terminated,
            };
            let existing = *state as *mut Snapshot<M::State>;
            if !existing.is_null() && (*existing).magic == SNAPSHOT_MAGIC {
                *existing = snap;
            } else {
                *state = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
            }
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2SetFMUstate`.
///
/// # Safety
/// `state` null or from [`get_fmu_state`] / [`deserialize_fmu_state`] of this FMU.
pub unsafe fn set_fmu_state<M: Model>(c: fmi2Component, state: fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2SetFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::SetFmuState, |inst| {
            let snap = state as *const Snapshot<M::State>;
            if snap.is_null() || (*snap).magic != SNAPSHOT_MAGIC {
                return inst.error(F, "FMUstate is null or not a state of this FMU");
            }
            let s = &*snap;
            inst.model.set_state(&s.model);
            inst.state = s.machine;
            inst.last_successful_time = s.last_successful_time;
            inst.terminated = s.terminated;
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2FreeFMUstate`.
///
/// # Safety
/// `state` null, or pointing to null or to a state of this FMU.
pub unsafe fn free_fmu_state<M: Model>(c: fmi2Component, state: *mut fmi2FMUstate) -> fmi2Status {
    const F: &str = "fmi2FreeFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::FreeFmuState, |inst| {
            if state.is_null() {
                return inst.error(F, "FMUstate pointer is null");
            }
            let snap = *state as *mut Snapshot<M::State>;
            if snap.is_null() {
                return fmi2Status_fmi2OK;
            }
            if (*snap).magic != SNAPSHOT_MAGIC {
                return inst.error(F, "not a state of this FMU");
            }
            (*snap).magic = 0;
            drop(Box::from_raw(snap));
            *state = std::ptr::null_mut();
            fmi2Status_fmi2OK
        })
    }
}

fn serialize<M: Model>(inst: &Instance<M>, s: &Snapshot<M::State>) -> Vec<u8> {
    let body = M::serialize_state(&s.model);
    let mut out = Vec::with_capacity(body.len() + 80);
    out.extend_from_slice(SERIAL_MAGIC);
    out.extend_from_slice(&SERIAL_RUNTIME_VERSION.to_le_bytes());
    out.extend_from_slice(&M::STATE_FORMAT_VERSION.to_le_bytes());
    out.extend_from_slice(&(inst.guid.len() as u32).to_le_bytes());
    out.extend_from_slice(inst.guid.as_bytes());
    out.push(machine_to_u8(s.machine));
    out.push(s.terminated as u8);
    out.extend_from_slice(&s.last_successful_time.to_le_bytes());
    out.extend_from_slice(&(body.len() as u64).to_le_bytes());
    out.extend_from_slice(&body);
    out
}

fn machine_to_u8(m: MachineState) -> u8 {
    match m {
        MachineState::Instantiated => 0,
        MachineState::InitializationMode => 1,
        MachineState::StepComplete => 2,
        MachineState::StepFailed => 3,
        MachineState::Terminated => 4,
        MachineState::Error => 5,
        MachineState::Fatal => 6,
    }
}

fn machine_from_u8(b: u8) -> Option<MachineState> {
    Some(match b {
        0 => MachineState::Instantiated,
        1 => MachineState::InitializationMode,
        2 => MachineState::StepComplete,
        3 => MachineState::StepFailed,
        4 => MachineState::Terminated,
        5 => MachineState::Error,
        _ => return None,
    })
}

fn deserialize<M: Model>(inst: &Instance<M>, b: &[u8]) -> Result<Snapshot<M::State>, String> {
    let mut r = crate::bytes::Reader::new(b);
    let magic = r.take(8)?;
    if magic != SERIAL_MAGIC {
        return Err("not a serialised state of a bubble-cosim FMU".into());
    }
    let rv = r.u32()?;
    if rv != SERIAL_RUNTIME_VERSION {
        return Err(format!(
            "runtime format version {rv}, expected {SERIAL_RUNTIME_VERSION}"
        ));
    }
    let mv = r.u32()?;
    if mv != M::STATE_FORMAT_VERSION {
        return Err(format!(
            "model state format version {mv}, expected {}",
            M::STATE_FORMAT_VERSION
        ));
    }
    let n = r.u32()? as usize;
    let guid = r.take(n)?;
    if guid != inst.guid.as_bytes() {
        return Err(format!(
            "state of another FMU (GUID {}), this one is {}",
            String::from_utf8_lossy(guid),
            inst.guid
        ));
    }
    let machine = machine_from_u8(r.u8()?).ok_or("bad machine state byte")?;
    let terminated = r.u8()? != 0;
    let last_successful_time = r.f64()?;
    let len = r.u64()? as usize;
    let body = r.take(len)?;
    r.finish()?;
    let model = M::deserialize_state(body).map_err(|e| e.message)?;
    Ok(Snapshot {
        magic: SNAPSHOT_MAGIC,
        model,
        machine,
        last_successful_time,
        terminated,
    })
}

/// `fmi2SerializedFMUstateSize`.
///
/// # Safety
/// `state` from this FMU, `size` null or valid.
pub unsafe fn serialized_fmu_state_size<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    size: *mut usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializedFMUstateSize";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::SerializeFmuState, |inst| {
            let snap = state as *const Snapshot<M::State>;
            if snap.is_null() || (*snap).magic != SNAPSHOT_MAGIC || size.is_null() {
                return inst.error(F, "FMUstate is not a state of this FMU, or size is null");
            }
            *size = serialize(inst, &*snap).len();
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2SerializeFMUstate`.
///
/// # Safety
/// `state` from this FMU, `bytes` null or an array of `size` bytes.
pub unsafe fn serialize_fmu_state<M: Model>(
    c: fmi2Component,
    state: fmi2FMUstate,
    bytes: *mut fmi2Byte,
    size: usize,
) -> fmi2Status {
    const F: &str = "fmi2SerializeFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::SerializeFmuState, |inst| {
            let snap = state as *const Snapshot<M::State>;
            if snap.is_null() || (*snap).magic != SNAPSHOT_MAGIC || bytes.is_null() {
                return inst.error(
                    F,
                    "FMUstate is not a state of this FMU, or the buffer is null",
                );
            }
            let data = serialize(inst, &*snap);
            if data.len() != size {
                return inst.error(
                    F,
                    &format!("buffer of {size} bytes, the state needs {}", data.len()),
                );
            }
            std::ptr::copy_nonoverlapping(data.as_ptr(), bytes as *mut u8, size);
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2DeSerializeFMUstate`.
///
/// # Safety
/// `bytes` an array of `size` bytes, `state` null or valid.
pub unsafe fn deserialize_fmu_state<M: Model>(
    c: fmi2Component,
    bytes: *const fmi2Byte,
    size: usize,
    state: *mut fmi2FMUstate,
) -> fmi2Status {
    const F: &str = "fmi2DeSerializeFMUstate";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::DeSerializeFmuState, |inst| {
            if bytes.is_null() || state.is_null() {
                return inst.error(F, "bytes or FMUstate pointer is null");
            }
            let data = std::slice::from_raw_parts(bytes as *const u8, size);
            let snap = match deserialize(inst, data) {
                Ok(s) => s,
                Err(m) => return inst.error(F, &format!("cannot read the state: {m}")),
            };
            let existing = *state as *mut Snapshot<M::State>;
            if !existing.is_null() && (*existing).magic == SNAPSHOT_MAGIC {
                *existing = snap;
            } else {
                *state = Box::into_raw(Box::new(snap)) as fmi2FMUstate;
            }
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2GetDirectionalDerivative`: not provided (providesDirectionalDerivative = false).
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn get_directional_derivative<M: Model>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2GetDirectionalDerivative";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetDirectionalDerivative, |inst| {
            inst.error(F, "directional derivatives are not provided by this FMU")
        })
    }
}

/// `fmi2SetRealInputDerivatives`.
///
/// # Safety
/// Arrays of `n` elements or null.
pub unsafe fn set_real_input_derivatives<M: Model>(
    c: fmi2Component,
    vr: *const fmi2ValueReference,
    n: usize,
    order: *const fmi2Integer,
    value: *const fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2SetRealInputDerivatives";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::SetRealInputDerivatives, |inst| {
            if !inst.desc.can_interpolate_inputs {
                return inst.error(F, "this FMU does not declare canInterpolateInputs");
            }
            if n == 0 {
                return fmi2Status_fmi2OK;
            }
            if vr.is_null() || order.is_null() || value.is_null() {
                return inst.error(F, "vr, order or value is a null pointer");
            }
            for i in 0..n {
                let (r, o, x) = (*vr.add(i), *order.add(i), *value.add(i));
                match inst.variable_index(r, VarType::Real) {
                    Some(k) if inst.desc.variables[k].causality == Causality::Input => {}
                    _ => return inst.error(F, &format!("value reference {r} is not a Real input")),
                }
                if o < 1 || !x.is_finite() {
                    return inst.error(
                        F,
                        &format!("order {o} must be >= 1 and the value finite (got {x})"),
                    );
                }
                if let Err(e) = inst.model.set_real_input_derivative(r, o, x) {
                    return inst.error(F, &e.message);
                }
            }
            fmi2Status_fmi2OK
        })
    }
}

/// `fmi2GetRealOutputDerivatives`: maxOutputDerivativeOrder is 0.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn get_real_output_derivatives<M: Model>(c: fmi2Component) -> fmi2Status {
    const F: &str = "fmi2GetRealOutputDerivatives";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetRealOutputDerivatives, |inst| {
            inst.error(
                F,
                "output derivatives are not provided (maxOutputDerivativeOrder = 0)",
            )
        })
    }
}

/// `fmi2DoStep`.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn do_step<M: Model>(
    c: fmi2Component,
    t: fmi2Real,
    h: fmi2Real,
    _no_set_prior: fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2DoStep";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::DoStep, |inst| {
            if h.is_nan() || h <= 0.0 || !h.is_finite() {
                return inst.error(
                    F,
                    &format!("communicationStepSize {h} must be > 0 and finite"),
                );
            }
            let now = inst.model.time();
            let tol = (1e-9 * t.abs()).max(1e-6 * h).max(1e-12);
            if !t.is_finite() || (t - now).abs() > tol {
                return inst.error(
                    F,
                    &format!("currentCommunicationPoint {t} does not match the FMU time {now} (tolerance {tol:.3e})"),
                );
            }
            let status = match inst.model.do_step(t, h, &inst.logger) {
                Ok(StepOutcome::Complete) => {
                    inst.last_successful_time = t + h;
                    fmi2Status_fmi2OK
                }
                Ok(StepOutcome::Discard { last_time, reason }) => {
                    inst.state = MachineState::StepFailed;
                    inst.terminated = true;
                    inst.last_successful_time = last_time;
                    inst.logger.send(
                        fmi2Status_fmi2Discard,
                        "logStatusDiscard",
                        &format!(
                            "{F}: step from {t} by {h} discarded at t = {last_time}: {reason}"
                        ),
                    );
                    fmi2Status_fmi2Discard
                }
                Err(e) => inst.model_error(F, e),
            };
            inst.last_step_status = status;
            status
        })
    }
}

/// `fmi2CancelStep`: steps are synchronous, so this is always an illegal call (fmi2Error).
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn cancel_step<M: Model>(c: fmi2Component) -> fmi2Status {
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, "fmi2CancelStep", Call::CancelStep, |_| {
            fmi2Status_fmi2Error
        })
    }
}

/// `fmi2GetStatus`.
///
/// # Safety
/// `value` null or valid.
pub unsafe fn get_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Status,
) -> fmi2Status {
    const F: &str = "fmi2GetStatus";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetStatus, |inst| {
            if value.is_null() {
                return inst.error(F, "value is a null pointer");
            }
            if kind == fmi2StatusKind_fmi2DoStepStatus {
                *value = inst.last_step_status;
                fmi2Status_fmi2OK
            } else {
                inst.error(
                    F,
                    &format!("status kind {kind} has no fmi2Status value (steps are synchronous)"),
                )
            }
        })
    }
}

/// `fmi2GetRealStatus`: fmi2LastSuccessfulTime.
///
/// # Safety
/// `value` null or valid.
pub unsafe fn get_real_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Real,
) -> fmi2Status {
    const F: &str = "fmi2GetRealStatus";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetStatus, |inst| {
            if value.is_null() {
                return inst.error(F, "value is a null pointer");
            }
            if kind == fmi2StatusKind_fmi2LastSuccessfulTime {
                *value = inst.last_successful_time;
                fmi2Status_fmi2OK
            } else {
                inst.error(F, &format!("status kind {kind} is not a Real status"))
            }
        })
    }
}

/// `fmi2GetIntegerStatus`: no Integer status kinds exist in FMI 2.0 CS.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn get_integer_status<M: Model>(c: fmi2Component, kind: fmi2StatusKind) -> fmi2Status {
    const F: &str = "fmi2GetIntegerStatus";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetStatus, |inst| {
            inst.error(F, &format!("status kind {kind} is not an Integer status"))
        })
    }
}

/// `fmi2GetBooleanStatus`: fmi2Terminated (true after a discarded step).
///
/// # Safety
/// `value` null or valid.
pub unsafe fn get_boolean_status<M: Model>(
    c: fmi2Component,
    kind: fmi2StatusKind,
    value: *mut fmi2Boolean,
) -> fmi2Status {
    const F: &str = "fmi2GetBooleanStatus";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetStatus, |inst| {
            if value.is_null() {
                return inst.error(F, "value is a null pointer");
            }
            if kind == fmi2StatusKind_fmi2Terminated {
                *value = inst.terminated as fmi2Boolean;
                fmi2Status_fmi2OK
            } else {
                inst.error(F, &format!("status kind {kind} is not a Boolean status"))
            }
        })
    }
}

/// `fmi2GetStringStatus`: no pending steps, so no status string.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn get_string_status<M: Model>(c: fmi2Component, kind: fmi2StatusKind) -> fmi2Status {
    const F: &str = "fmi2GetStringStatus";
    // SAFETY: forwarded contract.
    unsafe {
        with_instance::<M>(c, F, Call::GetStatus, |inst| {
            inst.error(
                F,
                &format!("status kind {kind}: no pending step, no status string"),
            )
        })
    }
}

/// Any Model-Exchange function: this FMU is Co-Simulation only.
///
/// # Safety
/// `c` as for [`free_instance`].
pub unsafe fn model_exchange_only<M: Model>(c: fmi2Component, function: &str) -> fmi2Status {
    if c.is_null() {
        return fmi2Status_fmi2Error;
    }
    // SAFETY: forwarded contract.
    let inst = unsafe { &mut *(c as *mut Instance<M>) };
    if inst.magic != INSTANCE_MAGIC {
        return fmi2Status_fmi2Error;
    }
    inst.error(
        function,
        "Model Exchange is not supported: this FMU implements Co-Simulation only",
    )
}

/// Keep `c_void` in scope for the macro's generated signatures.
pub type Void = c_void;
