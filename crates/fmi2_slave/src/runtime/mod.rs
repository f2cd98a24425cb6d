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
use std::hash::{BuildHasherDefault, Hasher};
use std::panic::{catch_unwind, AssertUnwindSafe};

pub(crate) const INSTANCE_MAGIC: u64 = 0x4243_4f53_494d_4632; // "BCOSIMF2"
const SNAPSHOT_MAGIC: u64 = 0x4243_534e_4150_5332;
/// Version of the runtime's part of a serialised FMU state (2: sealed with the GUID as identity
/// and a checksum over every byte).
const SERIAL_RUNTIME_VERSION: u32 = 2;

/// Where log messages go: the host's callback of the standard the instance was made by.
#[derive(Clone, Copy)]
pub enum Sink {
    /// fmi2CallbackFunctions.logger with the component environment (printf-style).
    Fmi2(fmi2CallbackLogger, fmi2ComponentEnvironment),
    /// fmi3LogMessageCallback with the instance environment (the message as text).
    Fmi3(
        fmi_sys::fmi3::fmi3LogMessageCallback,
        fmi_sys::fmi3::fmi3InstanceEnvironment,
    ),
}

/// The host's logger plus the categories it enabled.
pub struct HostLogger {
    sink: Sink,
    instance_name: CString,
    categories: Vec<String>,
    enabled: Vec<bool>,
}

// SAFETY: the environment pointer is only handed back to the host's own callback, which FMI
// requires to be callable from any thread that calls into the FMU.
unsafe impl Send for HostLogger {}

impl HostLogger {
    pub(crate) fn new(sink: Sink, name: &str, categories: Vec<String>, logging_on: bool) -> Self {
        let n = categories.len();
        HostLogger {
            sink,
            instance_name: to_cstring(name),
            categories,
            enabled: vec![logging_on; n],
        }
    }

    /// Send one message; errors and fatal errors are always sent, the rest only when enabled.
    /// The status numbers of FMI 2.0 and 3.0 agree (OK 0 .. Fatal 4).
    pub fn send(&self, status: fmi2Status, category: &str, message: &str) {
        let always = status == fmi2Status_fmi2Error || status == fmi2Status_fmi2Fatal;
        if !always && !self.enabled(category) {
            return;
        }
        let cat = to_cstring(category);
        let msg = to_cstring(message);
        match self.sink {
            // SAFETY: the callback comes from the host's fmi2CallbackFunctions; FMI requires it
            // to be a printf-style function, which we call with the format "%s" and one C string.
            Sink::Fmi2(Some(cb), env) => unsafe {
                cb(
                    env,
                    self.instance_name.as_ptr(),
                    status,
                    cat.as_ptr(),
                    c"%s".as_ptr(),
                    msg.as_ptr(),
                )
            },
            // SAFETY: the host's fmi3LogMessageCallback, called with NUL-terminated strings that
            // live for the call.
            Sink::Fmi3(Some(cb), env) => unsafe { cb(env, status, cat.as_ptr(), msg.as_ptr()) },
            Sink::Fmi2(None, _) | Sink::Fmi3(None, _) => {}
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

/// The hasher of [`Instance::index`]: every fmi2Get/Set value and the check of the outputs after
/// each step looks a value reference up (about 1,500 a step on compliant_sphere), and the
/// standard SipHash was the larger part of that lookup. Keys are the host's value references,
/// not data an attacker chooses to collide, so a multiplicative hash suffices.
#[derive(Default)]
struct VrHasher(u64);

impl Hasher for VrHasher {
    fn write(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.write_u64(u64::from(b));
        }
    }
    fn write_u32(&mut self, x: u32) {
        self.write_u64(u64::from(x));
    }
    fn write_u64(&mut self, x: u64) {
        // FxHash's step: rotate, mix in, multiply by a large odd constant
        self.0 = (self.0.rotate_left(5) ^ x).wrapping_mul(0x51_7c_c1_b7_27_22_0a_95);
    }
    fn write_usize(&mut self, x: usize) {
        self.write_u64(x as u64);
    }
    fn finish(&self) -> u64 {
        self.0
    }
}

/// One FMU instance: the model plus everything the runtime tracks around it.
pub struct Instance<M: Model> {
    pub(crate) magic: u64,
    pub(crate) model: M,
    pub(crate) desc: ModelDescription,
    pub(crate) guid: String,
    index: HashMap<(ValueRef, VarType), usize, BuildHasherDefault<VrHasher>>,
    /// The variables [`Instance::first_non_finite`] reads after each step: the Real outputs
    /// and calculated parameters of the description (their indices), found once.
    pub(crate) checked: Vec<usize>,
    pub(crate) state: MachineState,
    pub(crate) logger: HostLogger,
    pub(crate) strings: Vec<CString>,
    pub(crate) last_successful_time: f64,
    pub(crate) terminated: bool,
    pub(crate) last_step_status: fmi2Status,
    /// The last step was discarded because its end state was non-finite (no state to return
    /// early to).
    pub(crate) last_step_non_finite: bool,
    /// The standard whose entry points made the instance (and what FMI 3.0 adds).
    pub(crate) api: Api,
}

/// Which standard's entry points made an instance.
pub(crate) enum Api {
    /// fmi2Instantiate.
    Fmi2,
    /// fmi3InstantiateCoSimulation: the FMI 3.0 variables and the instance's options.
    Fmi3(Box<crate::fmi3::Fmi3Part>),
}

/// The FMU state handed to the host by fmi2GetFMUstate. `repr(C)` with the magic and the owner
/// first: those two fields are at the same place in the snapshot of any model, so a pointer to
/// another FMU's state (or another instance's) is recognised before anything else is read.
#[repr(C)]
struct Snapshot<S> {
    magic: u64,
    /// [`owner_of`] the GUID of the FMU that made it.
    owner: u64,
    model: S,
    machine: MachineState,
    last_successful_time: f64,
    terminated: bool,
}

impl<M: Model> Instance<M> {
    /// The first non-finite value a host could read, named: the model's own check
    /// ([`Model::non_finite`]: its state), then every Real output and calculated parameter of the
    /// description (what a model's list might miss, e.g. a frequency of extreme parameters).
    pub(crate) fn first_non_finite(&self) -> Option<String> {
        self.model.non_finite().or_else(|| {
            self.checked.iter().find_map(|&k| {
                let v = &self.desc.variables[k];
                match self.model.get_real(v.vr) {
                    Ok(x) if !x.is_finite() => Some(format!("{} = {x}", v.name)),
                    _ => None,
                }
            })
        })
    }

    /// The indices of the variables [`Instance::first_non_finite`] reads.
    fn checked_variables(desc: &ModelDescription) -> Vec<usize> {
        desc.variables
            .iter()
            .enumerate()
            .filter(|(_, v)| {
                v.ty == VarType::Real
                    && matches!(
                        v.causality,
                        Causality::Output | Causality::CalculatedParameter
                    )
            })
            .map(|(k, _)| k)
            .collect()
    }

    pub(crate) fn error(&self, function: &str, message: &str) -> fmi2Status {
        self.logger.send(
            fmi2Status_fmi2Error,
            "logStatusError",
            &format!("{}: {message}", self.shown(function)),
        );
        fmi2Status_fmi2Error
    }

    /// The name of the entry point the host called: the shared code names the FMI 2.0 function
    /// it implements, an FMI 3.0 instance reports the FMI 3.0 one.
    pub(crate) fn shown<'a>(&self, function: &'a str) -> std::borrow::Cow<'a, str> {
        match self.api {
            Api::Fmi2 => function.into(),
            Api::Fmi3(_) => crate::fmi3::name_of(function),
        }
    }

    pub(crate) fn variable_index(&self, vr: ValueRef, ty: VarType) -> Option<usize> {
        self.index.get(&(vr, ty)).copied()
    }

    pub(crate) fn set_check(
        &self,
        function: &str,
        vr: ValueRef,
        ty: VarType,
    ) -> Result<(), fmi2Status> {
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

    pub(crate) fn model_error(&mut self, function: &str, e: ModelError) -> fmi2Status {
        self.state = MachineState::Error;
        self.error(function, &e.message)
    }
}

/// The owner tag of snapshots of an FMU with this GUID.
fn owner_of(guid: &str) -> u64 {
    crate::bytes::checksum(guid.as_bytes())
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
pub(crate) unsafe fn with_instance<M: Model>(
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
            &format!(
                "{}: the instance had a fatal error and is unusable",
                inst.shown(function)
            ),
        );
        return fmi2Status_fmi2Fatal;
    }
    if !allowed(call, inst.state) {
        return inst.error(
            function,
            &format!(
                "illegal call sequence: {} is not allowed in state {}",
                inst.shown(function),
                inst.state.name()
            ),
        );
    }
    if inst.logger.enabled("logAll") {
        inst.logger
            .send(fmi2Status_fmi2OK, "logAll", &inst.shown(function));
    }
    match catch_unwind(AssertUnwindSafe(|| f(&mut *inst))) {
        Ok(s) => s,
        Err(p) => {
            inst.state = MachineState::Fatal;
            inst.logger.send(
                fmi2Status_fmi2Fatal,
                "logStatusFatal",
                &format!(
                    "{}: internal error (panic: {}); the instance is unusable",
                    inst.shown(function),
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
pub(crate) unsafe fn c_str<'a>(s: fmi2String) -> Option<&'a str> {
    if s.is_null() {
        None
    } else {
        // SAFETY: non-null and NUL-terminated per the FMI contract.
        unsafe { CStr::from_ptr(s) }.to_str().ok()
    }
}

mod fmu_state;
mod lifecycle;
mod step;
mod values;

pub use fmu_state::*;
pub use lifecycle::*;
pub use step::*;
pub use values::*;

/// Keep `c_void` in scope for the macro's generated signatures.
pub type Void = c_void;
