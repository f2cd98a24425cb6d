//! FMU participants: a packed `.fmu` imported with the `fmi` crate (unzip, modelDescription,
//! shared library), driven through its raw fmi2 binding so that every call of the FMI 2.0 CS API
//! (input derivatives and FMU state included) is available. FMU log messages arrive through the
//! `log` crate (fmi-sys's C logger forwards them there, with the instance name as the target);
//! [`CapturingLogger`] keeps each instance's last warning, discard or error message so that a
//! failed call can say why (the FMU's own words) instead of only its status.

use crate::participant::{Participant, ParticipantError, StateHandle, StepOutcome};
use fmi::fmi2::import::Fmi2Import;
use fmi::schema::fmi2::ScalarVariableElement;
use fmi::traits::FmiImport;
use fmi_sys::fmi2::*;
use std::cell::Cell;
use std::collections::{BTreeMap, HashMap};
use std::ffi::CString;
use std::path::Path;
use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::Mutex;

/// The last message (status other than fmi2OK) each FMU instance logged, by instance name.
static LAST_MESSAGE: Mutex<BTreeMap<String, String>> = Mutex::new(BTreeMap::new());

/// Whether [`LAST_MESSAGE`] may hold a message: false while it is empty, so that the call
/// before every fmi2DoStep ([`take_message`]) does not lock the map in a run that logs nothing.
/// Set under the lock after an insert, cleared under the lock when the map is left empty.
static ANY_MESSAGE: AtomicBool = AtomicBool::new(false);

thread_local! {
    /// Set during an FMU call whose failure the caller handles ([`with_handled_failure`]).
    static HANDLED: Cell<bool> = const { Cell::new(false) };
}

/// Make one FMU call whose failure the caller handles, such as a directional derivative that an
/// FMU may not provide for this step (the fluid's for a step of several fluid steps, or for the
/// step that ended the run): the FMU's message is still kept as the reason the call returns, but
/// logged at debug level, not printed as the FMU's error. FMUs log from inside the call, on the
/// calling thread.
pub(crate) fn with_handled_failure<T>(call: impl FnOnce() -> T) -> T {
    let before = HANDLED.with(|h| h.replace(true));
    let out = call();
    HANDLED.with(|h| h.set(before));
    out
}

/// Whether the FMU call in progress on this thread is one whose failure the caller handles.
pub(crate) fn failure_is_handled() -> bool {
    HANDLED.with(Cell::get)
}

/// fmi-sys marks the records of its C logger with this module path.
const FMU_LOG_MODULE: &str = "logger";

/// A `log` logger that records each FMU instance's last non-OK message (fmi-sys logs discards
/// at trace level) and passes every record to `inner` (which decides what is printed).
pub struct CapturingLogger<L> {
    pub inner: L,
}

impl<L: log::Log> log::Log for CapturingLogger<L> {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        let from_fmu = r.module_path() == Some(FMU_LOG_MODULE);
        if from_fmu && r.level() != log::Level::Info {
            if let Ok(mut m) = LAST_MESSAGE.lock() {
                m.insert(r.target().to_owned(), r.args().to_string());
                ANY_MESSAGE.store(true, Ordering::Release);
            }
        }
        if from_fmu && r.level() < log::Level::Debug && failure_is_handled() {
            // the reason of a failure the caller handles: kept above, printed at debug level
            let quiet = log::Record::builder()
                .args(*r.args())
                .level(log::Level::Debug)
                .target(r.target())
                .module_path(r.module_path())
                .file(r.file())
                .line(r.line())
                .build();
            if self.inner.enabled(quiet.metadata()) {
                self.inner.log(&quiet);
            }
            return;
        }
        if self.inner.enabled(r.metadata()) {
            self.inner.log(r);
        }
    }
    fn flush(&self) {
        self.inner.flush()
    }
}

/// Take (and forget) the last non-OK message of instance `name`.
fn take_message(name: &str) -> Option<String> {
    if !ANY_MESSAGE.load(Ordering::Acquire) {
        return None;
    }
    let mut m = LAST_MESSAGE.lock().ok()?;
    let taken = m.remove(name);
    if m.is_empty() {
        ANY_MESSAGE.store(false, Ordering::Release);
    }
    taken
}

/// The standard FMI 2.0 log categories of the non-OK statuses: a participant switches on those
/// its FMU declares, so that discards and errors come with their reason (and nothing else is
/// logged).
const STATUS_CATEGORIES: [&str; 4] = [
    "logStatusWarning",
    "logStatusDiscard",
    "logStatusError",
    "logStatusFatal",
];

/// One instance of an FMU.
pub struct FmuParticipant {
    name: String,
    // Field order matters for drop: the instance is freed (Drop) before the library and the
    // unpacked folder go away.
    component: fmi2Component,
    binding: Fmi2Binding,
    _callbacks: Box<fmi2CallbackFunctions>,
    reals: HashMap<String, u32>,
    /// The causality of each Real variable, by name.
    causalities: HashMap<String, String>,
    bools: HashMap<String, u32>,
    can_interpolate: bool,
    derivatives: bool,
    states: Vec<fmi2FMUstate>,
    _import: Fmi2Import,
    /// The unpacked folder, removed by [`crate::cleanup::remove_all`] on an abrupt end.
    _unpacked: crate::cleanup::Registered,
}

// SAFETY: an FMI 2.0 instance may be used from any thread as long as calls are not concurrent;
// `&mut self` on every call guarantees that.
unsafe impl Send for FmuParticipant {}

fn status_name(s: fmi2Status) -> &'static str {
    [
        (fmi2Status_fmi2OK, "fmi2OK"),
        (fmi2Status_fmi2Warning, "fmi2Warning"),
        (fmi2Status_fmi2Discard, "fmi2Discard"),
        (fmi2Status_fmi2Error, "fmi2Error"),
        (fmi2Status_fmi2Fatal, "fmi2Fatal"),
    ]
    .iter()
    .find(|(k, _)| *k == s)
    .map(|(_, n)| *n)
    .unwrap_or("unknown status")
}

/// The FMI 2.0 functions the master calls. The binding resolves each lazily and panics at the
/// first call of one that is missing, so they are looked up before it is made.
const REQUIRED_SYMBOLS: [&str; 18] = [
    "fmi2Instantiate",
    "fmi2FreeInstance",
    "fmi2SetDebugLogging",
    "fmi2SetupExperiment",
    "fmi2EnterInitializationMode",
    "fmi2ExitInitializationMode",
    "fmi2Terminate",
    "fmi2GetReal",
    "fmi2SetReal",
    "fmi2GetBoolean",
    "fmi2SetBoolean",
    "fmi2GetFMUstate",
    "fmi2SetFMUstate",
    "fmi2FreeFMUstate",
    "fmi2GetDirectionalDerivative",
    "fmi2SetRealInputDerivatives",
    "fmi2DoStep",
    "fmi2GetRealStatus",
];

/// Every one of [`REQUIRED_SYMBOLS`] in the FMU's library, or a message naming the library and
/// the missing functions.
fn check_symbols(library: &Path) -> Result<(), String> {
    check_symbols_of(library, &REQUIRED_SYMBOLS, "2.0")
}

/// Every one of `names` (functions of FMI `version`) in the library, or a message naming the
/// library and the missing functions.
pub(crate) fn check_symbols_of(
    library: &Path,
    names: &[&str],
    version: &str,
) -> Result<(), String> {
    // SAFETY: loading runs the library's initialisers, as the binding made next does anyway;
    // the symbols are only looked up, never called, and the library outlives the lookups.
    let lib = unsafe { libloading::Library::new(library) }
        .map_err(|e| format!("cannot load {}: {e}", library.display()))?;
    let missing: Vec<&str> = names
        .iter()
        .copied()
        // SAFETY: a lookup of a symbol's address; the pointer is not used.
        .filter(|s| unsafe { lib.get::<*const ()>(s.as_bytes()) }.is_err())
        .collect();
    if missing.is_empty() {
        Ok(())
    } else {
        Err(format!(
            "{} does not export the FMI {version} function{} {} (an FMU for Co-Simulation exports them all)",
            library.display(),
            if missing.len() == 1 { "" } else { "s" },
            missing.join(", ")
        ))
    }
}

/// The `fmiVersion` attribute of the FMU's modelDescription.xml (`None`: no FMU archive, or
/// none readable; the FMI 2.0 import then says what is wrong).
pub fn fmi_version_of(fmu: &Path) -> Option<String> {
    use std::io::Read;
    let file = std::fs::File::open(fmu).ok()?;
    let mut zip = zip::ZipArchive::new(file).ok()?;
    let mut xml = String::new();
    zip.by_name("modelDescription.xml")
        .ok()?
        .read_to_string(&mut xml)
        .ok()?;
    let root = xml.find("<fmiModelDescription")?;
    let rest = &xml[root..];
    let at = rest.find("fmiVersion=")? + "fmiVersion=".len();
    let quote = rest[at..].chars().next()?;
    let value = &rest[at + 1..];
    Some(value[..value.find(quote)?].to_owned())
}

/// Import `fmu` as participant `name` in the FMI version its modelDescription.xml declares: an
/// FMI 3.0 FMU through [`crate::fmu3::Fmu3Participant`], any other through [`FmuParticipant`]
/// (which refuses what is no FMI 2.0 FMU), so either side of a coupling can be either version.
pub fn load(
    name: &str,
    fmu: &Path,
    logging: bool,
) -> Result<Box<dyn Participant>, ParticipantError> {
    match fmi_version_of(fmu) {
        Some(v) if v.starts_with("3.") => Ok(Box::new(crate::fmu3::Fmu3Participant::load(
            name, fmu, logging,
        )?)),
        _ => Ok(Box::new(FmuParticipant::load(name, fmu, logging)?)),
    }
}

/// What makes a zip archive that is no FMU: one without `modelDescription.xml` at its top level
/// (the importer only said "No such file"). `None` for an FMU, and for what is no zip archive
/// at all (the importer names that).
fn not_an_fmu_archive(fmu: &Path) -> Option<String> {
    let file = std::fs::File::open(fmu).ok()?;
    let zip = zip::ZipArchive::new(file).ok()?;
    if zip.index_for_name("modelDescription.xml").is_some() {
        return None;
    }
    Some(
        "the archive has no modelDescription.xml at its top level: an FMU is a zip archive \
         holding modelDescription.xml, binaries/ and resources/"
            .into(),
    )
}

impl FmuParticipant {
    /// Import `fmu` and instantiate it as Co-Simulation slave `name`.
    pub fn load(name: &str, fmu: &Path, logging: bool) -> Result<Self, ParticipantError> {
        let fail = |message: String| ParticipantError::Call {
            participant: name.to_owned(),
            call: "load",
            message,
        };
        // what is wrong with the file given as an FMU is the user's to fix (exit 2)
        let refuse = |message: String| ParticipantError::NotUsable {
            participant: name.to_owned(),
            message: format!("{}: {message}", fmu.display()),
        };
        if let Some(why) = not_an_fmu_archive(fmu) {
            return Err(refuse(why));
        }
        let import: Fmi2Import =
            fmi::import::from_path(fmu).map_err(|e| refuse(format!("not an FMI 2.0 FMU: {e}")))?;
        let unpacked = crate::cleanup::register(import.archive_path().to_owned());
        let md = import.model_description();
        if !md.fmi_version.starts_with("2.") {
            return Err(refuse(format!(
                "fmiVersion = \"{}\": FMI 2.0 and 3.0 FMUs are supported",
                md.fmi_version
            )));
        }
        let cs = md.co_simulation.as_ref().ok_or_else(|| {
            refuse(if md.model_exchange.is_some() {
                "has no Co-Simulation interface: its modelDescription.xml declares Model Exchange \
                 only (<ModelExchange>, no <CoSimulation>); couple and run drive Co-Simulation FMUs"
                    .into()
            } else {
                "has no Co-Simulation interface (no <CoSimulation> element in its \
                 modelDescription.xml)"
                    .into()
            })
        })?;
        let id = cs.model_identifier.clone();
        let status_categories: Vec<CString> = md
            .log_categories
            .iter()
            .flat_map(|c| &c.categories)
            .filter(|c| STATUS_CATEGORIES.contains(&c.name.as_str()))
            .filter_map(|c| CString::new(c.name.as_str()).ok())
            .collect();
        let can_interpolate = cs.can_interpolate_inputs.unwrap_or(false);
        let derivatives = cs.provides_directional_derivative.unwrap_or(false);
        let mut reals = HashMap::new();
        let mut causalities = HashMap::new();
        let mut bools = HashMap::new();
        for v in md.get_model_variables() {
            match v.elem {
                ScalarVariableElement::Real(_) => {
                    reals.insert(v.name.clone(), v.value_reference);
                    causalities.insert(v.name.clone(), v.causality.to_string());
                }
                ScalarVariableElement::Boolean(_) => {
                    bools.insert(v.name.clone(), v.value_reference);
                }
                _ => {}
            }
        }
        let library = import
            .shared_lib_path(&id)
            .map(|p| import.archive_path().join(p))
            .map_err(|e| refuse(e.to_string()))?;
        check_symbols(&library).map_err(refuse)?;
        let binding = import.binding(&id).map_err(|e| fail(e.to_string()))?;
        let callbacks = Box::new(fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        });
        let c_name = CString::new(name).map_err(|e| fail(e.to_string()))?;
        let guid = CString::new(md.guid.as_str()).map_err(|e| fail(e.to_string()))?;
        let uri = CString::new(import.canonical_resource_path_string())
            .map_err(|e| fail(e.to_string()))?;
        // SAFETY: every pointer is valid for the duration of the call; the FMU copies what it keeps.
        let component = unsafe {
            binding.fmi2Instantiate(
                c_name.as_ptr(),
                fmi2Type_fmi2CoSimulation,
                guid.as_ptr(),
                uri.as_ptr(),
                &*callbacks,
                0,
                logging as fmi2Boolean,
            )
        };
        if component.is_null() {
            let why = take_message(name).unwrap_or_else(|| "see the FMU's log above".into());
            // the FMU refused its own files (a GUID that is not its binary's, resources it
            // cannot read): the file given as an FMU is the user's to fix (exit 2)
            return Err(refuse(format!("fmi2Instantiate refused the FMU: {why}")));
        }
        if !logging && !status_categories.is_empty() {
            let ptrs: Vec<fmi2String> = status_categories.iter().map(|c| c.as_ptr()).collect();
            // SAFETY: valid component; the category strings outlive the call. A refusal only
            // means fewer reasons in messages, so its status is not an error.
            unsafe {
                binding.fmi2SetDebugLogging(component, 1, ptrs.len(), ptrs.as_ptr());
            }
        }
        Ok(FmuParticipant {
            name: name.to_owned(),
            component,
            binding,
            _callbacks: callbacks,
            reals,
            causalities,
            bools,
            can_interpolate,
            derivatives,
            states: Vec::new(),
            _import: import,
            _unpacked: unpacked,
        })
    }

    fn check(&self, call: &'static str, s: fmi2Status) -> Result<(), ParticipantError> {
        if s == fmi2Status_fmi2OK || s == fmi2Status_fmi2Warning {
            Ok(())
        } else {
            let why = take_message(&self.name)
                .map(|m| format!(": {m}"))
                .unwrap_or_default();
            Err(ParticipantError::Call {
                participant: self.name.clone(),
                call,
                message: format!("returned {}{why}", status_name(s)),
            })
        }
    }
}

impl Drop for FmuParticipant {
    fn drop(&mut self) {
        // SAFETY: the component and the states came from this binding and are freed once.
        unsafe {
            for s in &mut self.states {
                self.binding.fmi2FreeFMUstate(self.component, s);
            }
            self.binding.fmi2FreeInstance(self.component);
        }
    }
}

impl Participant for FmuParticipant {
    fn name(&self) -> &str {
        &self.name
    }
    fn real_vr(&self, name: &str) -> Option<u32> {
        self.reals.get(name).copied()
    }
    fn bool_vr(&self, name: &str) -> Option<u32> {
        self.bools.get(name).copied()
    }
    fn real_causality(&self, name: &str) -> Option<String> {
        self.causalities.get(name).cloned()
    }
    fn can_interpolate_inputs(&self) -> bool {
        self.can_interpolate
    }
    fn enter_initialization(&mut self, start: f64, stop: f64) -> Result<(), ParticipantError> {
        // SAFETY: valid component.
        let s = unsafe {
            self.binding
                .fmi2SetupExperiment(self.component, 0, 0.0, start, 1, stop)
        };
        self.check("fmi2SetupExperiment", s)?;
        // SAFETY: valid component.
        let s = unsafe { self.binding.fmi2EnterInitializationMode(self.component) };
        self.check("fmi2EnterInitializationMode", s)
    }
    fn exit_initialization(&mut self) -> Result<(), ParticipantError> {
        // SAFETY: valid component.
        let s = unsafe { self.binding.fmi2ExitInitializationMode(self.component) };
        self.check("fmi2ExitInitializationMode", s)
    }
    fn set_real(&mut self, vrs: &[u32], values: &[f64]) -> Result<(), ParticipantError> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: arrays of equal length.
        let s = unsafe {
            self.binding
                .fmi2SetReal(self.component, vrs.as_ptr(), vrs.len(), values.as_ptr())
        };
        self.check("fmi2SetReal", s)
    }
    fn get_real(&mut self, vrs: &[u32], values: &mut [f64]) -> Result<(), ParticipantError> {
        assert_eq!(vrs.len(), values.len());
        // SAFETY: arrays of equal length.
        let s = unsafe {
            self.binding
                .fmi2GetReal(self.component, vrs.as_ptr(), vrs.len(), values.as_mut_ptr())
        };
        self.check("fmi2GetReal", s)
    }
    fn get_boolean(&mut self, vr: u32) -> Result<bool, ParticipantError> {
        let mut b: fmi2Boolean = 0;
        // SAFETY: one value reference, one slot.
        let s = unsafe { self.binding.fmi2GetBoolean(self.component, &vr, 1, &mut b) };
        self.check("fmi2GetBoolean", s)?;
        Ok(b != 0)
    }
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ParticipantError> {
        let b = value as fmi2Boolean;
        // SAFETY: one value reference, one value.
        let s = unsafe { self.binding.fmi2SetBoolean(self.component, &vr, 1, &b) };
        self.check("fmi2SetBoolean", s)
    }
    fn set_input_derivatives(
        &mut self,
        vrs: &[u32],
        values: &[f64],
    ) -> Result<(), ParticipantError> {
        let orders = vec![1 as fmi2Integer; vrs.len()];
        // SAFETY: arrays of equal length.
        let s = unsafe {
            self.binding.fmi2SetRealInputDerivatives(
                self.component,
                vrs.as_ptr(),
                vrs.len(),
                orders.as_ptr(),
                values.as_ptr(),
            )
        };
        self.check("fmi2SetRealInputDerivatives", s)
    }
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, ParticipantError> {
        // a warning of an earlier call is not this step's reason
        take_message(&self.name);
        // SAFETY: valid component.
        let s = unsafe { self.binding.fmi2DoStep(self.component, t, h, 1) };
        if s == fmi2Status_fmi2Discard {
            let mut last = t;
            // SAFETY: valid out pointer.
            unsafe {
                self.binding.fmi2GetRealStatus(
                    self.component,
                    fmi2StatusKind_fmi2LastSuccessfulTime,
                    &mut last,
                )
            };
            let reason = take_message(&self.name).unwrap_or_else(|| {
                "fmi2Discard (the FMU logged no reason; rerun with --in-process to see it)".into()
            });
            return Ok(StepOutcome::Discard {
                last_time: last,
                reason,
            });
        }
        self.check("fmi2DoStep", s)?;
        Ok(StepOutcome::Complete)
    }
    fn save_state(&mut self) -> Result<StateHandle, ParticipantError> {
        let mut st: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: valid out pointer.
        let s = unsafe { self.binding.fmi2GetFMUstate(self.component, &mut st) };
        self.check("fmi2GetFMUstate", s)?;
        self.states.push(st);
        Ok(StateHandle(self.states.len() - 1))
    }
    fn update_state(&mut self, h: StateHandle) -> Result<(), ParticipantError> {
        let mut st = self.states[h.0];
        // SAFETY: a state of this FMU, overwritten in place.
        let s = unsafe { self.binding.fmi2GetFMUstate(self.component, &mut st) };
        self.states[h.0] = st;
        self.check("fmi2GetFMUstate", s)
    }
    fn restore_state(&mut self, h: StateHandle) -> Result<(), ParticipantError> {
        // SAFETY: a state of this FMU.
        let s = unsafe {
            self.binding
                .fmi2SetFMUstate(self.component, self.states[h.0])
        };
        self.check("fmi2SetFMUstate", s)
    }
    fn provides_directional_derivative(&self) -> bool {
        self.derivatives
    }
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv: &[f64],
        dz: &mut [f64],
    ) -> Result<(), ParticipantError> {
        assert!(knowns.len() == dv.len() && unknowns.len() == dz.len());
        // SAFETY: arrays of the lengths passed. Its failure is the caller's to handle (a step
        // the FMU does not linearise iterates on secants): the reason goes with the error.
        let s = with_handled_failure(|| unsafe {
            self.binding.fmi2GetDirectionalDerivative(
                self.component,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                dv.as_ptr(),
                dz.as_mut_ptr(),
            )
        });
        self.check("fmi2GetDirectionalDerivative", s)
    }
    fn terminate(&mut self) -> Result<(), ParticipantError> {
        // SAFETY: valid component.
        let s = unsafe { self.binding.fmi2Terminate(self.component) };
        self.check("fmi2Terminate", s)
    }
}
