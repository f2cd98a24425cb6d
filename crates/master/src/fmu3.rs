//! FMI 3.0 Co-Simulation FMUs as participants, beside the FMI 2.0 ones of [`crate::fmu`]:
//! unzipped into a temporary folder, their modelDescription.xml read here (what the coupling
//! needs: the Float64, Boolean and UInt64 variables with their dimensions), the shared library
//! driven through fmi-sys's raw fmi3 binding. (The `fmi` crate's FMI 3.0 schema, 0.8, refuses
//! the standard's `unit` attribute of a Float64, which every FMU with units has.)
//!
//! The coupling addresses variables by scalar names (`p[3]`), as it does for FMI 2.0, so that
//! every scheme drives both alike; this participant connects them by the FMU's array variables:
//! each Float64 array `p` of `n` elements gives the names `p[1]..p[n]`, and a get or set of the
//! interface is one fmi3GetFloat64 / fmi3SetFloat64 of the array (all its elements at once, as
//! FMI 3.0 requires), not one value reference per node. The value references the coupling sees
//! are this participant's own element indices (`Element`), never passed to the FMU.

use crate::participant::{Participant, ParticipantError, StateHandle, StepOutcome};
use fmi_sys::fmi3::*;
use std::collections::{BTreeMap, HashMap};
use std::ffi::{c_char, CStr, CString};
use std::path::Path;
use std::sync::Mutex;

/// The last non-OK message of each FMI 3.0 instance, by instance name (the FMI 2.0 import keeps
/// its own, fed through fmi-sys's logger).
static LAST_MESSAGE: Mutex<BTreeMap<String, String>> = Mutex::new(BTreeMap::new());

/// The fmi3LogMessageCallback: the instance environment is the participant's name (a C string). A
/// message with a status other than OK is kept (the reason of a failed call); every message
/// goes to the `log` crate with the instance name as the target, as the FMI 2.0 import's do.
unsafe extern "C" fn log_message(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let text = |s: fmi3String| {
        if s.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings that live for the call.
            unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned()
        }
    };
    if env.is_null() {
        return;
    }
    // SAFETY: `env` is the participant's name as a C string, which it keeps while the instance lives.
    let name = unsafe { CStr::from_ptr(env as *const c_char) }
        .to_string_lossy()
        .into_owned();
    let msg = text(message);
    let level = [
        (fmi3Status_fmi3OK, log::Level::Info),
        (fmi3Status_fmi3Warning, log::Level::Warn),
        (fmi3Status_fmi3Discard, log::Level::Trace),
    ]
    .iter()
    .find(|(k, _)| *k == status)
    .map_or(log::Level::Error, |(_, l)| *l);
    // the reason of a failure the caller handles (crate::fmu::with_handled_failure): kept, and
    // printed at debug level only
    let level = if crate::fmu::failure_is_handled() {
        level.max(log::Level::Debug)
    } else {
        level
    };
    // a status other than OK, or the reason of an early return (fmi3OK in logStatusDiscard)
    if status != fmi3Status_fmi3OK || text(category) == "logStatusDiscard" {
        if let Ok(mut m) = LAST_MESSAGE.lock() {
            m.insert(name.clone(), msg.clone());
        }
    }
    log::log!(target: name.as_str(), level, "[{}] {msg}", text(category));
}

fn take_message(name: &str) -> Option<String> {
    LAST_MESSAGE.lock().ok()?.remove(name)
}

fn status_name(s: fmi3Status) -> &'static str {
    [
        (fmi3Status_fmi3OK, "fmi3OK"),
        (fmi3Status_fmi3Warning, "fmi3Warning"),
        (fmi3Status_fmi3Discard, "fmi3Discard"),
        (fmi3Status_fmi3Error, "fmi3Error"),
        (fmi3Status_fmi3Fatal, "fmi3Fatal"),
    ]
    .iter()
    .find(|(k, _)| *k == s)
    .map_or("unknown status", |(_, n)| *n)
}

/// One Float64 variable of the FMU: its value reference, number of elements and causality.
struct Float64Var {
    vr: fmi3ValueReference,
    len: usize,
    causality: String,
}

/// One FMI 3.0 instance.
pub struct Fmu3Participant {
    name: String,
    // Field order matters for drop: the instance is freed (Drop) before the library and the
    // unpacked folder go away.
    instance: fmi3Instance,
    binding: Fmi3Binding,
    /// The environment the log callback receives (this participant's name; its bytes do not move).
    _env: CString,
    vars: Vec<Float64Var>,
    /// Scalar names (`p[3]`, `rho`) to element indices into `elements`.
    reals: HashMap<String, u32>,
    /// Each element: (index into `vars`, position in the array).
    elements: Vec<(usize, usize)>,
    bools: HashMap<String, u32>,
    derivatives: bool,
    states: Vec<fmi3FMUState>,
    /// The unpacked FMU, removed when the participant is dropped, or by
    /// [`crate::cleanup::remove_all`] on an abrupt end.
    _registered: crate::cleanup::Registered,
    _unpacked: tempfile::TempDir,
}

/// The FMI 3.0 platform tuple of this build.
const PLATFORM: &str = "x86_64-linux";

// SAFETY: an FMI 3.0 instance may be used from any thread as long as calls are not concurrent;
// `&mut self` on every call guarantees that.
unsafe impl Send for Fmu3Participant {}

/// The FMI 3.0 functions the master calls, looked up before the first call (the binding panics
/// at the first call of a missing one).
const REQUIRED_SYMBOLS: [&str; 16] = [
    "fmi3InstantiateCoSimulation",
    "fmi3FreeInstance",
    "fmi3SetDebugLogging",
    "fmi3EnterInitializationMode",
    "fmi3ExitInitializationMode",
    "fmi3Terminate",
    "fmi3GetFloat64",
    "fmi3SetFloat64",
    "fmi3GetBoolean",
    "fmi3SetBoolean",
    "fmi3DoStep",
    "fmi3GetFMUState",
    "fmi3SetFMUState",
    "fmi3FreeFMUState",
    "fmi3GetDirectionalDerivative",
    "fmi3GetUInt64",
];

/// What the coupling reads of an FMI 3.0 modelDescription.xml.
#[derive(Debug, Default)]
struct Description {
    fmi_version: String,
    token: String,
    model_identifier: Option<String>,
    directional_derivatives: bool,
    categories: Vec<String>,
    /// (element, name, value reference, causality, start, dimensions) of each variable.
    variables: Vec<Declared>,
}

#[derive(Debug, Default)]
struct Declared {
    element: String,
    name: String,
    vr: fmi3ValueReference,
    causality: String,
    start: Option<String>,
    /// Each `<Dimension>`: `Ok(start)` or `Err(valueReference)`.
    dims: Vec<Result<u64, fmi3ValueReference>>,
}

/// The elements of FMI 3.0 variables.
const VARIABLE_ELEMENTS: [&str; 14] = [
    "Float32", "Float64", "Int8", "UInt8", "Int16", "UInt16", "Int32", "UInt32", "Int64", "UInt64",
    "Boolean", "String", "Binary", "Clock",
];

/// Read the parts of an FMI 3.0 modelDescription.xml the coupling uses.
fn read_description(xml: &str) -> Result<Description, String> {
    use quick_xml::events::Event;
    let mut r = quick_xml::Reader::from_str(xml);
    let mut d = Description::default();
    let mut in_variables = false;
    loop {
        let ev = r
            .read_event()
            .map_err(|e| format!("modelDescription.xml: {e}"))?;
        let (e, empty) = match &ev {
            Event::Start(e) => (e, false),
            Event::Empty(e) => (e, true),
            Event::End(e) if e.name().as_ref() == b"ModelVariables" => {
                in_variables = false;
                continue;
            }
            Event::Eof => break,
            _ => continue,
        };
        let attr = |key: &str| -> Option<String> {
            e.try_get_attribute(key)
                .ok()
                .flatten()
                .and_then(|a| a.unescape_value().ok().map(|v| v.into_owned()))
        };
        let tag = String::from_utf8_lossy(e.name().as_ref()).into_owned();
        match tag.as_str() {
            "fmiModelDescription" => {
                d.fmi_version = attr("fmiVersion").unwrap_or_default();
                d.token = attr("instantiationToken").unwrap_or_default();
            }
            "CoSimulation" => {
                d.model_identifier = attr("modelIdentifier");
                d.directional_derivatives =
                    attr("providesDirectionalDerivatives").as_deref() == Some("true");
            }
            "Category" => d.categories.extend(attr("name")),
            "ModelVariables" => in_variables = !empty,
            "ScalarVariable" => {
                return Err(format!(
                    "fmiVersion = \"{}\", but its variables are FMI 2.0 <ScalarVariable> \
                     elements: an FMI 2.0 modelDescription with another version number",
                    d.fmi_version
                ))
            }
            "Dimension" if in_variables => {
                let v = d
                    .variables
                    .last_mut()
                    .ok_or("a <Dimension> outside a variable")?;
                let dim = match (attr("start"), attr("valueReference")) {
                    (Some(n), _) => Ok(n
                        .parse()
                        .map_err(|_| format!("{}: Dimension start {n}", v.name))?),
                    (None, Some(r)) => Err(r
                        .parse()
                        .map_err(|_| format!("{}: Dimension valueReference {r}", v.name))?),
                    _ => {
                        return Err(format!(
                            "{}: a <Dimension> with neither start nor valueReference",
                            v.name
                        ))
                    }
                };
                v.dims.push(dim);
            }
            t if in_variables && VARIABLE_ELEMENTS.contains(&t) => {
                let name = attr("name").ok_or_else(|| format!("a <{t}> without a name"))?;
                let vr = attr("valueReference")
                    .and_then(|v| v.parse().ok())
                    .ok_or_else(|| format!("{name}: no valueReference"))?;
                d.variables.push(Declared {
                    element: t.to_owned(),
                    name,
                    vr,
                    causality: attr("causality").unwrap_or_else(|| "local".into()),
                    start: attr("start"),
                    dims: Vec::new(),
                });
            }
            _ => {}
        }
    }
    Ok(d)
}

impl Fmu3Participant {
    /// Import the FMI 3.0 FMU `fmu` and instantiate it for Co-Simulation as `name` (early
    /// return allowed: a model that cannot complete a step returns at the time it reached).
    pub fn load(name: &str, fmu: &Path, logging: bool) -> Result<Self, ParticipantError> {
        let fail = |message: String| ParticipantError::Call {
            participant: name.to_owned(),
            call: "load",
            message,
        };
        let refuse = |message: String| ParticipantError::NotUsable {
            participant: name.to_owned(),
            message: format!("{}: {message}", fmu.display()),
        };
        let unpacked = tempfile::Builder::new()
            .prefix("bubble-cosim-fmu3-")
            .tempdir()
            .map_err(|e| fail(format!("a temporary folder: {e}")))?;
        let registered = crate::cleanup::register(unpacked.path().to_owned());
        let file = std::fs::File::open(fmu).map_err(|e| refuse(e.to_string()))?;
        zip::ZipArchive::new(file)
            .and_then(|mut z| z.extract(unpacked.path()))
            .map_err(|e| refuse(format!("not an FMU archive: {e}")))?;
        let xml = std::fs::read_to_string(unpacked.path().join("modelDescription.xml"))
            .map_err(|e| refuse(format!("modelDescription.xml: {e}")))?;
        let md = read_description(&xml).map_err(refuse)?;
        if !md.fmi_version.starts_with("3.") {
            return Err(refuse(format!(
                "fmiVersion = \"{}\" where an FMI 3.0 FMU was expected",
                md.fmi_version
            )));
        }
        let id = md.model_identifier.clone().ok_or_else(|| {
            refuse("has no Co-Simulation interface (no <CoSimulation> element)".into())
        })?;
        let derivatives = md.directional_derivatives;
        // the sizes: UInt64 variables with a start value (structural parameters, constants)
        let sizes: HashMap<fmi3ValueReference, usize> = md
            .variables
            .iter()
            .filter(|v| v.element == "UInt64")
            .filter_map(|v| Some((v.vr, v.start.as_deref()?.trim().parse().ok()?)))
            .collect();
        let mut vars = Vec::new();
        let mut reals = HashMap::new();
        let mut elements = Vec::new();
        let mut bools = HashMap::new();
        for v in &md.variables {
            match v.element.as_str() {
                "Float64" if v.causality != "independent" => {
                    let len = match v.dims.as_slice() {
                        [] => None,
                        [Ok(n)] => Some(*n as usize),
                        [Err(r)] => Some(*sizes.get(r).ok_or_else(|| {
                            refuse(format!(
                                "array {}: its dimension refers to value reference {r}, which is \
                                 no UInt64 variable with a start value",
                                v.name
                            ))
                        })?),
                        dims => {
                            return Err(refuse(format!(
                                "array {} has {} dimensions: only one-dimensional arrays are \
                                 coupled",
                                v.name,
                                dims.len()
                            )))
                        }
                    };
                    let k = vars.len();
                    match len {
                        None => {
                            reals.insert(v.name.clone(), elements.len() as u32);
                            elements.push((k, 0));
                        }
                        Some(n) => {
                            for i in 0..n {
                                reals.insert(
                                    format!("{}[{}]", v.name, i + 1),
                                    elements.len() as u32,
                                );
                                elements.push((k, i));
                            }
                        }
                    }
                    vars.push(Float64Var {
                        vr: v.vr,
                        len: len.unwrap_or(1),
                        causality: v.causality.clone(),
                    });
                }
                "Boolean" if v.dims.is_empty() => {
                    bools.insert(v.name.clone(), v.vr);
                }
                _ => {}
            }
        }
        let library = unpacked
            .path()
            .join("binaries")
            .join(PLATFORM)
            .join(format!("{id}{}", std::env::consts::DLL_SUFFIX));
        if !library.is_file() {
            return Err(refuse(format!(
                "has no binary for this platform (binaries/{PLATFORM}/{id}{})",
                std::env::consts::DLL_SUFFIX
            )));
        }
        crate::fmu::check_symbols_of(&library, &REQUIRED_SYMBOLS, "3.0").map_err(refuse)?;
        // SAFETY: loading runs the library's initialisers; every function is looked up above.
        let binding = unsafe { Fmi3Binding::new(&library) }.map_err(|e| fail(e.to_string()))?;
        let env = CString::new(name).map_err(|e| fail(e.to_string()))?;
        let c_name = CString::new(name).map_err(|e| fail(e.to_string()))?;
        let token = CString::new(md.token.as_str()).map_err(|e| fail(e.to_string()))?;
        // FMI 3.0: the absolute path of resources/ with a trailing separator
        let resources = format!("{}/", unpacked.path().join("resources").display());
        let resources = CString::new(resources).map_err(|e| fail(e.to_string()))?;
        // SAFETY: every pointer is valid for the duration of the call; the environment (the boxed
        // name) lives as long as the instance.
        let instance = unsafe {
            binding.fmi3InstantiateCoSimulation(
                c_name.as_ptr(),
                token.as_ptr(),
                resources.as_ptr(),
                false,
                logging,
                false,
                true,
                std::ptr::null(),
                0,
                env.as_ptr() as fmi3InstanceEnvironment,
                Some(log_message),
                None,
            )
        };
        if instance.is_null() {
            let why = take_message(name).unwrap_or_else(|| "see the FMU's log above".into());
            return Err(refuse(format!(
                "fmi3InstantiateCoSimulation refused the FMU: {why}"
            )));
        }
        if !logging {
            let cats: Vec<CString> = md
                .categories
                .iter()
                .filter(|c| {
                    [
                        "logStatusWarning",
                        "logStatusDiscard",
                        "logStatusError",
                        "logStatusFatal",
                    ]
                    .contains(&c.as_str())
                })
                .filter_map(|c| CString::new(c.as_str()).ok())
                .collect();
            if !cats.is_empty() {
                let ptrs: Vec<*const c_char> = cats.iter().map(|c| c.as_ptr()).collect();
                // SAFETY: a valid instance; the strings outlive the call. A refusal only means
                // fewer reasons in messages.
                unsafe { binding.fmi3SetDebugLogging(instance, true, ptrs.len(), ptrs.as_ptr()) };
            }
        }
        Ok(Fmu3Participant {
            name: name.to_owned(),
            instance,
            binding,
            _env: env,
            vars,
            reals,
            elements,
            bools,
            derivatives,
            states: Vec::new(),
            _registered: registered,
            _unpacked: unpacked,
        })
    }

    fn check(&self, call: &'static str, s: fmi3Status) -> Result<(), ParticipantError> {
        if s == fmi3Status_fmi3OK || s == fmi3Status_fmi3Warning {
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

    /// The variables the elements `ids` belong to, each once, in order of first appearance.
    fn variables_of(&self, ids: &[u32]) -> Vec<usize> {
        let mut out: Vec<usize> = Vec::new();
        for &i in ids {
            let k = self.elements[i as usize].0;
            if !out.contains(&k) {
                out.push(k);
            }
        }
        out
    }

    /// The values of whole variables `vars`, concatenated, in one fmi3GetFloat64.
    fn get_whole(&mut self, vars: &[usize]) -> Result<Vec<f64>, ParticipantError> {
        let vrs: Vec<fmi3ValueReference> = vars.iter().map(|&k| self.vars[k].vr).collect();
        let n: usize = vars.iter().map(|&k| self.vars[k].len).sum();
        let mut values = vec![0.0; n];
        // SAFETY: `vrs` and `values` of the lengths passed.
        let s = unsafe {
            self.binding.fmi3GetFloat64(
                self.instance,
                vrs.as_ptr(),
                vrs.len(),
                values.as_mut_ptr(),
                n,
            )
        };
        self.check("fmi3GetFloat64", s)?;
        Ok(values)
    }

    /// Where element `id` is in the concatenated values of `vars`.
    fn position(&self, vars: &[usize], id: u32) -> usize {
        let (k, i) = self.elements[id as usize];
        let mut offset = 0;
        for &v in vars {
            if v == k {
                return offset + i;
            }
            offset += self.vars[v].len;
        }
        unreachable!("the element's variable is among vars")
    }
}

impl Drop for Fmu3Participant {
    fn drop(&mut self) {
        // SAFETY: the instance and the states came from this binding and are freed once.
        unsafe {
            for s in &mut self.states {
                self.binding.fmi3FreeFMUState(self.instance, s);
            }
            self.binding.fmi3FreeInstance(self.instance);
        }
    }
}

impl Participant for Fmu3Participant {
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
        let id = *self.reals.get(name)?;
        Some(self.vars[self.elements[id as usize].0].causality.clone())
    }
    /// FMI 3.0 has no input derivatives: an input is held over the step.
    fn can_interpolate_inputs(&self) -> bool {
        false
    }
    fn enter_initialization(&mut self, start: f64, stop: f64) -> Result<(), ParticipantError> {
        // SAFETY: a valid instance.
        let s = unsafe {
            self.binding
                .fmi3EnterInitializationMode(self.instance, false, 0.0, start, true, stop)
        };
        self.check("fmi3EnterInitializationMode", s)
    }
    fn exit_initialization(&mut self) -> Result<(), ParticipantError> {
        // SAFETY: a valid instance.
        let s = unsafe { self.binding.fmi3ExitInitializationMode(self.instance) };
        self.check("fmi3ExitInitializationMode", s)
    }
    /// Each variable touched is set whole (FMI 3.0 sets an array with all its elements): a
    /// variable only some of whose elements are given is read first.
    fn set_real(&mut self, ids: &[u32], values: &[f64]) -> Result<(), ParticipantError> {
        assert_eq!(ids.len(), values.len());
        let vars = self.variables_of(ids);
        let n: usize = vars.iter().map(|&k| self.vars[k].len).sum();
        let mut whole = if ids.len() == n {
            vec![0.0; n]
        } else {
            self.get_whole(&vars)?
        };
        for (&id, &x) in ids.iter().zip(values) {
            let at = self.position(&vars, id);
            whole[at] = x;
        }
        let vrs: Vec<fmi3ValueReference> = vars.iter().map(|&k| self.vars[k].vr).collect();
        // SAFETY: `vrs` and `whole` of the lengths passed.
        let s = unsafe {
            self.binding
                .fmi3SetFloat64(self.instance, vrs.as_ptr(), vrs.len(), whole.as_ptr(), n)
        };
        self.check("fmi3SetFloat64", s)
    }
    fn get_real(&mut self, ids: &[u32], values: &mut [f64]) -> Result<(), ParticipantError> {
        assert_eq!(ids.len(), values.len());
        let vars = self.variables_of(ids);
        let whole = self.get_whole(&vars)?;
        for (&id, x) in ids.iter().zip(values.iter_mut()) {
            *x = whole[self.position(&vars, id)];
        }
        Ok(())
    }
    fn get_boolean(&mut self, vr: u32) -> Result<bool, ParticipantError> {
        let mut b = false;
        // SAFETY: one value reference, one slot.
        let s = unsafe {
            self.binding
                .fmi3GetBoolean(self.instance, &vr, 1, &mut b, 1)
        };
        self.check("fmi3GetBoolean", s)?;
        Ok(b)
    }
    fn set_boolean(&mut self, vr: u32, value: bool) -> Result<(), ParticipantError> {
        // SAFETY: one value reference, one value.
        let s = unsafe {
            self.binding
                .fmi3SetBoolean(self.instance, &vr, 1, &value, 1)
        };
        self.check("fmi3SetBoolean", s)
    }
    fn set_input_derivatives(&mut self, _: &[u32], _: &[f64]) -> Result<(), ParticipantError> {
        Err(ParticipantError::Call {
            participant: self.name.clone(),
            call: "set_input_derivatives",
            message: "FMI 3.0 has no input derivatives".into(),
        })
    }
    /// A step the FMU could not complete, by fmi3Discard or by an early return that ends the
    /// simulation, is the model's end at the time it reached.
    fn do_step(&mut self, t: f64, h: f64) -> Result<StepOutcome, ParticipantError> {
        take_message(&self.name);
        let (mut event, mut terminate, mut early, mut last) = (false, false, false, t);
        // SAFETY: a valid instance and out pointers.
        let s = unsafe {
            self.binding.fmi3DoStep(
                self.instance,
                t,
                h,
                true,
                &mut event,
                &mut terminate,
                &mut early,
                &mut last,
            )
        };
        let ended = s == fmi3Status_fmi3Discard
            || ((s == fmi3Status_fmi3OK || s == fmi3Status_fmi3Warning) && terminate);
        if ended {
            let reason = take_message(&self.name).unwrap_or_else(|| {
                format!(
                    "{} with terminateSimulation (the FMU logged no reason)",
                    status_name(s)
                )
            });
            return Ok(StepOutcome::Discard {
                last_time: last,
                reason,
            });
        }
        self.check("fmi3DoStep", s)?;
        Ok(StepOutcome::Complete)
    }
    fn save_state(&mut self) -> Result<StateHandle, ParticipantError> {
        let mut st: fmi3FMUState = std::ptr::null_mut();
        // SAFETY: a valid out pointer.
        let s = unsafe { self.binding.fmi3GetFMUState(self.instance, &mut st) };
        self.check("fmi3GetFMUState", s)?;
        self.states.push(st);
        Ok(StateHandle(self.states.len() - 1))
    }
    fn update_state(&mut self, h: StateHandle) -> Result<(), ParticipantError> {
        let mut st = self.states[h.0];
        // SAFETY: a state of this FMU, overwritten in place.
        let s = unsafe { self.binding.fmi3GetFMUState(self.instance, &mut st) };
        self.states[h.0] = st;
        self.check("fmi3GetFMUState", s)
    }
    fn restore_state(&mut self, h: StateHandle) -> Result<(), ParticipantError> {
        // SAFETY: a state of this FMU.
        let s = unsafe {
            self.binding
                .fmi3SetFMUState(self.instance, self.states[h.0])
        };
        self.check("fmi3SetFMUState", s)
    }
    fn provides_directional_derivative(&self) -> bool {
        self.derivatives
    }
    /// On whole arrays: the seed is zero on the known elements not listed, and the sensitivity
    /// is read at the unknown elements listed (the derivative is linear in the seed).
    fn directional_derivative(
        &mut self,
        unknowns: &[u32],
        knowns: &[u32],
        dv: &[f64],
        dz: &mut [f64],
    ) -> Result<(), ParticipantError> {
        assert!(knowns.len() == dv.len() && unknowns.len() == dz.len());
        let (u, k) = (self.variables_of(unknowns), self.variables_of(knowns));
        let nu: usize = u.iter().map(|&v| self.vars[v].len).sum();
        let nk: usize = k.iter().map(|&v| self.vars[v].len).sum();
        let mut seed = vec![0.0; nk];
        for (&id, &x) in knowns.iter().zip(dv) {
            let at = self.position(&k, id);
            seed[at] += x;
        }
        let mut sens = vec![0.0; nu];
        let uvr: Vec<fmi3ValueReference> = u.iter().map(|&v| self.vars[v].vr).collect();
        let kvr: Vec<fmi3ValueReference> = k.iter().map(|&v| self.vars[v].vr).collect();
        // SAFETY: arrays of the lengths passed. Its failure is the caller's to handle, as in
        // the FMI 2.0 import.
        let s = crate::fmu::with_handled_failure(|| unsafe {
            self.binding.fmi3GetDirectionalDerivative(
                self.instance,
                uvr.as_ptr(),
                uvr.len(),
                kvr.as_ptr(),
                kvr.len(),
                seed.as_ptr(),
                nk,
                sens.as_mut_ptr(),
                nu,
            )
        });
        self.check("fmi3GetDirectionalDerivative", s)?;
        for (&id, z) in unknowns.iter().zip(dz.iter_mut()) {
            *z = sens[self.position(&u, id)];
        }
        Ok(())
    }
    fn terminate(&mut self) -> Result<(), ParticipantError> {
        // SAFETY: a valid instance.
        let s = unsafe { self.binding.fmi3Terminate(self.instance) };
        self.check("fmi3Terminate", s)
    }
}
