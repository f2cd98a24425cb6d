// a host over the raw C bindings: every call an FMU can receive, wrong ones included
#![allow(unsafe_code)]
//! The FMI 3.0 face of the thin host: [`Library3`] loads `binaries/x86_64-linux/<id>.so` of an
//! unpacked FMI 3.0 FMU with fmi-sys's raw fmi3 binding, [`Instance3`] is one Co-Simulation
//! instance with safe methods for the calls the tests make (and its `lib.b` / `c` for the raw
//! ones). The FMU's messages go through the log callback here into the `log` crate, so
//! [`crate::take_log`] and [`crate::log_contains`] see them as they see the FMI 2.0 ones: a line
//! reads `[LEVEL] fmi3: <instance> <status> [<category>] <message>`.

use fmi_sys::fmi3::*;
use std::ffi::{c_char, CStr, CString};
use std::path::Path;

pub use fmi_sys::fmi3 as sys;

/// fmi3OK .. fmi3Fatal (the numbers of FMI 2.0).
pub const OK: fmi3Status = fmi3Status_fmi3OK;
/// fmi3Warning.
pub const WARNING: fmi3Status = fmi3Status_fmi3Warning;
/// fmi3Discard.
pub const DISCARD: fmi3Status = fmi3Status_fmi3Discard;
/// fmi3Error.
pub const ERROR: fmi3Status = fmi3Status_fmi3Error;
/// fmi3Fatal.
pub const FATAL: fmi3Status = fmi3Status_fmi3Fatal;

/// The name of a status, for messages.
pub fn status_name(s: fmi3Status) -> &'static str {
    match s {
        OK => "fmi3OK",
        WARNING => "fmi3Warning",
        DISCARD => "fmi3Discard",
        ERROR => "fmi3Error",
        FATAL => "fmi3Fatal",
        _ => "unknown status",
    }
}

/// The fmi3LogMessageCallback: the environment is the instance name (a leaked C string).
unsafe extern "C" fn log_message(
    env: fmi3InstanceEnvironment,
    status: fmi3Status,
    category: fmi3String,
    message: fmi3String,
) {
    let text = |s: *const c_char| {
        if s.is_null() {
            String::new()
        } else {
            // SAFETY: the FMU passes NUL-terminated strings that live for the call; the
            // environment is a leaked C string.
            unsafe { CStr::from_ptr(s) }.to_string_lossy().into_owned()
        }
    };
    let level = match status {
        OK => log::Level::Info,
        WARNING | DISCARD => log::Level::Warn,
        _ => log::Level::Error,
    };
    log::log!(
        target: "fmi3",
        level,
        "{} {} [{}] {}",
        text(env as *const c_char),
        status_name(status),
        text(category),
        text(message)
    );
}

/// A loaded FMI 3.0 FMU library.
pub struct Library3 {
    pub b: Fmi3Binding,
    /// The modelDescription's instantiationToken.
    pub token: String,
    /// The absolute path of `resources/` with a trailing separator (FMI 3.0's resourcePath).
    pub resource_path: String,
}

/// How to instantiate: the FMI 3.0 arguments a test varies.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Options {
    pub event_mode_used: bool,
    pub early_return_allowed: bool,
    pub logging_on: bool,
}

impl Library3 {
    /// Load `binaries/x86_64-linux/<id>.so` of an unpacked FMI 3.0 FMU; the token is read from
    /// its modelDescription.xml.
    pub fn load(unpacked: &Path, id: &str) -> Library3 {
        crate::init_logging();
        let so = unpacked
            .join("binaries/x86_64-linux")
            .join(format!("{id}.so"));
        // SAFETY: loading our own FMU library; its initialisers are Rust's (none with side effects).
        let b = unsafe { Fmi3Binding::new(&so) }.expect("load the FMU library");
        let md = std::fs::read_to_string(unpacked.join("modelDescription.xml")).unwrap();
        assert!(md.contains("fmiVersion=\"3.0\""), "not an FMI 3.0 FMU");
        let token = md
            .split("instantiationToken=\"")
            .nth(1)
            .expect("an instantiationToken")
            .split('"')
            .next()
            .unwrap()
            .to_owned();
        Library3 {
            b,
            token,
            resource_path: format!("{}/", unpacked.join("resources").display()),
        }
    }

    /// fmi3InstantiateCoSimulation with the capturing logger; null on refusal.
    pub fn instantiate_raw(
        &self,
        name: &str,
        token: &str,
        resource_path: Option<&str>,
        o: Options,
    ) -> fmi3Instance {
        // the environment lives as long as the instance may log: leaked (a few bytes a test)
        let env: &'static CStr = Box::leak(CString::new(name).unwrap().into_boxed_c_str());
        let t = CString::new(token).unwrap();
        let r = resource_path.map(|p| CString::new(p).unwrap());
        // SAFETY: every pointer is valid for the call; the environment is leaked.
        unsafe {
            self.b.fmi3InstantiateCoSimulation(
                env.as_ptr(),
                t.as_ptr(),
                r.as_ref().map_or(std::ptr::null(), |r| r.as_ptr()),
                false,
                o.logging_on,
                o.event_mode_used,
                o.early_return_allowed,
                std::ptr::null(),
                0,
                env.as_ptr() as fmi3InstanceEnvironment,
                Some(log_message),
                None,
            )
        }
    }

    /// fmi3InstantiateModelExchange with the right token and resources and the capturing
    /// logger (these FMUs implement Co-Simulation only: null).
    pub fn instantiate_model_exchange_raw(&self, name: &str) -> fmi3Instance {
        let env: &'static CStr = Box::leak(CString::new(name).unwrap().into_boxed_c_str());
        let t = CString::new(self.token.as_str()).unwrap();
        let r = CString::new(self.resource_path.as_str()).unwrap();
        // SAFETY: every pointer is valid for the call; the environment is leaked.
        unsafe {
            self.b.fmi3InstantiateModelExchange(
                env.as_ptr(),
                t.as_ptr(),
                r.as_ptr(),
                false,
                false,
                env.as_ptr() as fmi3InstanceEnvironment,
                Some(log_message),
            )
        }
    }

    /// Instantiate with the right token and resources; panics on refusal.
    pub fn instance_with(&self, name: &str, o: Options) -> Instance3<'_> {
        let c = self.instantiate_raw(name, &self.token, Some(&self.resource_path), o);
        assert!(!c.is_null(), "instantiate failed: {:?}", crate::take_log());
        Instance3 { lib: self, c }
    }

    /// [`Library3::instance_with`] with the default options (no early return).
    pub fn instance(&self, name: &str) -> Instance3<'_> {
        self.instance_with(name, Options::default())
    }
}

/// An FMU state owned by the host.
#[derive(Debug, Clone, Copy)]
pub struct FmuState3(pub fmi3FMUState);

/// What fmi3DoStep answers.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Step {
    pub status: fmi3Status,
    pub event_handling_needed: bool,
    pub terminate: bool,
    pub early_return: bool,
    pub last_time: f64,
}

/// One FMI 3.0 instance; freed on drop.
pub struct Instance3<'a> {
    pub lib: &'a Library3,
    pub c: fmi3Instance,
}

// SAFETY: FMI instances may be used from any thread, one thread at a time.
unsafe impl Send for Instance3<'_> {}

fn result<T>(s: fmi3Status, v: T) -> Result<T, fmi3Status> {
    if s == OK {
        Ok(v)
    } else {
        Err(s)
    }
}

impl Instance3<'_> {
    fn b(&self) -> &Fmi3Binding {
        &self.lib.b
    }
    /// fmi3EnterInitializationMode at `start`, without tolerance or stop time.
    pub fn enter_init(&self, start: f64) -> fmi3Status {
        // SAFETY: valid instance.
        unsafe {
            self.b()
                .fmi3EnterInitializationMode(self.c, false, 0.0, start, false, 0.0)
        }
    }
    pub fn exit_init(&self) -> fmi3Status {
        // SAFETY: valid instance.
        unsafe { self.b().fmi3ExitInitializationMode(self.c) }
    }
    /// enter (at 0) + exit, asserting OK.
    pub fn initialise(&self) {
        assert_eq!(self.enter_init(0.0), OK, "{:?}", crate::take_log());
        assert_eq!(self.exit_init(), OK, "{:?}", crate::take_log());
    }
    pub fn enter_configuration_mode(&self) -> fmi3Status {
        // SAFETY: valid instance.
        unsafe { self.b().fmi3EnterConfigurationMode(self.c) }
    }
    pub fn exit_configuration_mode(&self) -> fmi3Status {
        // SAFETY: valid instance.
        unsafe { self.b().fmi3ExitConfigurationMode(self.c) }
    }
    pub fn do_step(&self, t: f64, h: f64) -> Step {
        let (mut ev, mut term, mut early, mut last) = (true, true, true, f64::NAN);
        // SAFETY: valid instance and out pointers.
        let status = unsafe {
            self.b().fmi3DoStep(
                self.c, t, h, false, &mut ev, &mut term, &mut early, &mut last,
            )
        };
        Step {
            status,
            event_handling_needed: ev,
            terminate: term,
            early_return: early,
            last_time: last,
        }
    }
    /// fmi3GetFloat64 of `vr` into `n_values` values (an array moves all its elements).
    pub fn get_float64_n(&self, vr: &[u32], n_values: usize) -> Result<Vec<f64>, fmi3Status> {
        let mut v = vec![0.0; n_values];
        // SAFETY: arrays of the counts passed.
        let s = unsafe {
            self.b()
                .fmi3GetFloat64(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), n_values)
        };
        result(s, v)
    }
    /// fmi3GetFloat64 of scalars.
    pub fn get_float64(&self, vr: &[u32]) -> Result<Vec<f64>, fmi3Status> {
        self.get_float64_n(vr, vr.len())
    }
    /// fmi3SetFloat64 of `vr` with `v` (nValues = `v.len()`).
    pub fn set_float64(&self, vr: &[u32], v: &[f64]) -> fmi3Status {
        // SAFETY: arrays of the counts passed.
        unsafe {
            self.b()
                .fmi3SetFloat64(self.c, vr.as_ptr(), vr.len(), v.as_ptr(), v.len())
        }
    }
    pub fn get_float32(&self, vr: &[u32]) -> Result<Vec<f32>, fmi3Status> {
        let mut v = vec![0.0f32; vr.len()];
        // SAFETY: arrays of the counts passed.
        let s = unsafe {
            self.b()
                .fmi3GetFloat32(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), v.len())
        };
        result(s, v)
    }
    pub fn get_boolean(&self, vr: &[u32]) -> Result<Vec<bool>, fmi3Status> {
        let mut v = vec![false; vr.len()];
        // SAFETY: arrays of the counts passed.
        let s = unsafe {
            self.b()
                .fmi3GetBoolean(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), v.len())
        };
        result(s, v)
    }
    pub fn set_boolean(&self, vr: &[u32], v: &[bool]) -> fmi3Status {
        // SAFETY: arrays of the counts passed.
        unsafe {
            self.b()
                .fmi3SetBoolean(self.c, vr.as_ptr(), vr.len(), v.as_ptr(), v.len())
        }
    }
    pub fn get_uint64(&self, vr: &[u32]) -> Result<Vec<u64>, fmi3Status> {
        let mut v = vec![0u64; vr.len()];
        // SAFETY: arrays of the counts passed.
        let s = unsafe {
            self.b()
                .fmi3GetUInt64(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr(), v.len())
        };
        result(s, v)
    }
    pub fn set_uint64(&self, vr: &[u32], v: &[u64]) -> fmi3Status {
        // SAFETY: arrays of the counts passed.
        unsafe {
            self.b()
                .fmi3SetUInt64(self.c, vr.as_ptr(), vr.len(), v.as_ptr(), v.len())
        }
    }
    pub fn set_int32(&self, vr: &[u32], v: &[i32]) -> fmi3Status {
        // SAFETY: arrays of the counts passed.
        unsafe {
            self.b()
                .fmi3SetInt32(self.c, vr.as_ptr(), vr.len(), v.as_ptr(), v.len())
        }
    }
    /// fmi3GetDirectionalDerivative of `unknowns` (holding `n_sensitivity` values) along `seed`
    /// on `knowns`.
    pub fn directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        n_sensitivity: usize,
    ) -> Result<Vec<f64>, fmi3Status> {
        let mut dz = vec![0.0; n_sensitivity];
        // SAFETY: arrays of the counts passed.
        let s = unsafe {
            self.b().fmi3GetDirectionalDerivative(
                self.c,
                unknowns.as_ptr(),
                unknowns.len(),
                knowns.as_ptr(),
                knowns.len(),
                seed.as_ptr(),
                seed.len(),
                dz.as_mut_ptr(),
                dz.len(),
            )
        };
        result(s, dz)
    }
    /// fmi3GetFMUState; `Err` with the status if refused.
    pub fn try_get_state(&self) -> Result<FmuState3, fmi3Status> {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        // SAFETY: valid out pointer.
        let st = unsafe { self.b().fmi3GetFMUState(self.c, &mut s) };
        result(st, FmuState3(s))
    }
    pub fn get_state(&self) -> FmuState3 {
        self.try_get_state()
            .unwrap_or_else(|s| panic!("fmi3GetFMUState: {s}: {:?}", crate::take_log()))
    }
    pub fn set_state(&self, s: FmuState3) -> fmi3Status {
        // SAFETY: a state from this FMU.
        unsafe { self.b().fmi3SetFMUState(self.c, s.0) }
    }
    pub fn free_state(&self, s: FmuState3) {
        let mut s = s.0;
        // SAFETY: a state from this FMU.
        assert_eq!(unsafe { self.b().fmi3FreeFMUState(self.c, &mut s) }, OK);
    }
    pub fn serialize(&self, s: FmuState3) -> Vec<u8> {
        let mut n = 0usize;
        // SAFETY: valid pointers.
        assert_eq!(
            unsafe { self.b().fmi3SerializedFMUStateSize(self.c, s.0, &mut n) },
            OK
        );
        let mut buf = vec![0u8; n];
        // SAFETY: a buffer of the size the FMU asked for.
        let st = unsafe {
            self.b()
                .fmi3SerializeFMUState(self.c, s.0, buf.as_mut_ptr() as *mut fmi3Byte, n)
        };
        assert_eq!(st, OK);
        buf
    }
    pub fn deserialize(&self, bytes: &[u8]) -> Result<FmuState3, fmi3Status> {
        let mut s: fmi3FMUState = std::ptr::null_mut();
        // SAFETY: valid buffer and out pointer.
        let st = unsafe {
            self.b().fmi3DeserializeFMUState(
                self.c,
                bytes.as_ptr() as *const fmi3Byte,
                bytes.len(),
                &mut s,
            )
        };
        result(st, FmuState3(s))
    }
    pub fn reset(&self) -> fmi3Status {
        // SAFETY: valid instance.
        unsafe { self.b().fmi3Reset(self.c) }
    }
    pub fn terminate(&self) -> fmi3Status {
        // SAFETY: valid instance.
        unsafe { self.b().fmi3Terminate(self.c) }
    }
}

impl Drop for Instance3<'_> {
    fn drop(&mut self) {
        // SAFETY: instance from fmi3InstantiateCoSimulation, freed once.
        unsafe { self.lib.b.fmi3FreeInstance(self.c) }
    }
}
