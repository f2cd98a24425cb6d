// a host over the raw C bindings: every call an FMU can receive, wrong ones included
#![allow(unsafe_code)]
//! A deliberately thin FMI 2.0 host over the raw fmi-sys bindings, so tests can make every call a
//! real host could make, including wrong ones (null pointers, wrong order, unknown value
//! references), and see the status and the log line. Log messages of all instances are captured
//! through the `log` crate (fmi-sys's C logger forwards to it). The FMI 3.0 host is [`fmi3`]; the
//! pack helpers write either standard (`pack_*_as` with an [`FmiVersion`]), and [`fuzz`] holds
//! what the property tests of both standards share.

use fmi_sys::fmi2::*;
use std::ffi::{CStr, CString};
use std::path::{Path, PathBuf};
use std::sync::{Mutex, Once};

mod build;
pub mod fmi3;
pub mod fuzz;
pub use build::{build_cdylib, build_cdylibs, target_dir, workspace_root};
pub use fmi2_slave::description::FmiVersion;

pub use fmi_sys::fmi2;

static LOG: Mutex<Vec<String>> = Mutex::new(Vec::new());
static INIT: Once = Once::new();

struct Capture;

impl log::Log for Capture {
    fn enabled(&self, _: &log::Metadata) -> bool {
        true
    }
    fn log(&self, r: &log::Record) {
        LOG.lock()
            .unwrap()
            .push(format!("[{}] {}: {}", r.level(), r.target(), r.args()));
    }
    fn flush(&self) {}
}

/// Install the capturing logger (idempotent).
pub fn init_logging() {
    INIT.call_once(|| {
        log::set_logger(&Capture).expect("no other logger in tests");
        log::set_max_level(log::LevelFilter::Trace);
    });
}

/// All captured log lines so far, and clear them.
pub fn take_log() -> Vec<String> {
    std::mem::take(&mut *LOG.lock().unwrap())
}

/// Does any captured line contain `needle`?
pub fn log_contains(needle: &str) -> bool {
    LOG.lock().unwrap().iter().any(|l| l.contains(needle))
}

/// The output folder of the packing binaries: their first argument (default `out/test_fmus`),
/// created if missing.
pub fn out_dir_from_args() -> PathBuf {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "out/test_fmus".into());
    let dir = PathBuf::from(dir);
    std::fs::create_dir_all(&dir).expect("create the output folder");
    dir
}

/// Pack the oscillator test FMU into `dir` and return the unpacked folder of the FMU (the .fmu
/// is written too, for fmpy).
pub fn pack_oscillator(dir: &Path) -> PathBuf {
    pack_oscillator_as(dir, FmiVersion::V2)
}

/// [`pack_oscillator`] in FMI version `version`: `oscillator.fmu` (FMI 2.0) or
/// `oscillator_fmi3.fmu` (FMI 3.0), unpacked beside it under the same name.
pub fn pack_oscillator_as(dir: &Path, version: FmiVersion) -> PathBuf {
    let lib = build_cdylib("oscillator_fmu").expect("build oscillator_fmu");
    let desc = <oscillator::Oscillator as fmi2_slave::Model>::describe(None).unwrap();
    let name = match version {
        FmiVersion::V2 => "oscillator",
        FmiVersion::V3 => "oscillator_fmi3",
    };
    let fmu = dir.join(format!("{name}.fmu"));
    write_fmu(
        version,
        &lib,
        &desc,
        vec![("readme.txt".into(), b"test model".to_vec())],
        fmu_pack::documentation_page("oscillator", "m x'' + c x' + k x = F"),
        &fmu,
    );
    let unpacked = dir.join(name);
    unzip(&fmu, &unpacked);
    unpacked
}

/// Write the FMU of `desc` (its model identifier) in FMI version `version` with the library
/// `lib` to `fmu`: the one place where the versions differ in packing (the modelDescription.xml
/// and the folder under `binaries/`).
fn write_fmu(
    version: FmiVersion,
    lib: &Path,
    desc: &fmi2_slave::ModelDescription,
    resources: Vec<(String, Vec<u8>)>,
    documentation_html: String,
    fmu: &Path,
) {
    let id = &desc.model_identifier;
    let xml = version
        .model_description(desc)
        .unwrap_or_else(|e| panic!("{id}: FMI {} description: {e}", version.attribute()));
    fmu_pack::write_fmu(
        &fmu_pack::FmuSpec {
            model_identifier: id,
            library: lib,
            model_description_xml: &xml,
            platform: version.linux_binaries(),
            resources,
            documentation_html,
        },
        fmu,
    )
    .unwrap_or_else(|e| panic!("pack {id}: {e}"));
}

/// Build and pack one benchmark participant `M` (cdylib crate `<id>_fmu`) as `dir/<id>.fmu`.
fn pack_benchmark<M: fmi2_slave::Model>(dir: &Path, id: &str, doc: &str) -> PathBuf {
    let lib = build_cdylib(&format!("{id}_fmu")).unwrap_or_else(|e| panic!("build {id}_fmu: {e}"));
    let desc = M::describe(None).unwrap();
    assert_eq!(
        desc.model_identifier, id,
        "crate and model identifier disagree"
    );
    let fmu = dir.join(format!("{id}.fmu"));
    write_fmu(
        FmiVersion::V2,
        &lib,
        &desc,
        vec![("readme.txt".into(), doc.as_bytes().to_vec())],
        fmu_pack::documentation_page(id, doc),
        &fmu,
    );
    fmu
}

/// Pack the four benchmark FMUs of `testing/benchmarks` into `dir` and return the paths of the
/// `.fmu` files, in the order two_mass_a, two_mass_b, tube_fluid, tube_solid (unzip them with
/// [`unzip`] to load them with [`Library::load`]).
pub fn pack_benchmarks(dir: &Path) -> Vec<PathBuf> {
    use benchmarks::{elastic_tube, two_mass};
    vec![
        pack_benchmark::<two_mass::TwoMassA>(
            dir,
            "two_mass_a",
            "Two-mass benchmark, participant A: mass 1 and the coupling spring; inputs x[1] = u2, x[2] = v2, output y[1] = kc (u1 - u2) + cc (v1 - v2)",
        ),
        pack_benchmark::<two_mass::TwoMassB>(
            dir,
            "two_mass_b",
            "Two-mass benchmark, participant B: mass 2; input y[1] = coupling force, outputs x[1] = u2, x[2] = v2",
        ),
        pack_benchmark::<elastic_tube::TubeFluid>(
            dir,
            "tube_fluid",
            "preCICE elastic-tube-1d, participant A: the fluid; inputs x[1..=101] = cross sections, outputs y[1..=101] = pressures",
        ),
        pack_benchmark::<elastic_tube::TubeSolid>(
            dir,
            "tube_solid",
            "preCICE elastic-tube-1d, participant B: the tube law; inputs y[1..=101] = pressures, outputs x[1..=101] = cross sections",
        ),
    ]
}

/// One product FMU of a scene, packed and unpacked: its identifier, unpacked folder and the
/// variable table it reports.
pub struct ProductFmu {
    pub id: String,
    pub unpacked: PathBuf,
    pub desc: fmi2_slave::ModelDescription,
    /// The FMI version it was packed in.
    pub version: FmiVersion,
}

impl ProductFmu {
    /// Load the unpacked FMU's library (FMI 2.0).
    pub fn load(&self) -> Library {
        assert_eq!(self.version, FmiVersion::V2, "{}: an FMI 3.0 FMU", self.id);
        Library::load(&self.unpacked, &self.id)
    }

    /// Load the unpacked FMU's library (FMI 3.0).
    pub fn load3(&self) -> fmi3::Library3 {
        assert_eq!(self.version, FmiVersion::V3, "{}: an FMI 2.0 FMU", self.id);
        fmi3::Library3::load(&self.unpacked, &self.id)
    }

    /// Value references of the Real variables of `causality`.
    pub fn reals(&self, causality: fmi2_slave::Causality) -> Vec<u32> {
        self.desc
            .variables
            .iter()
            .filter(|v| v.causality == causality && v.ty == fmi2_slave::VarType::Real)
            .map(|v| v.vr)
            .collect()
    }

    /// Value references of the Real array `base[1..]`.
    pub fn array(&self, base: &str) -> Vec<u32> {
        let prefix = format!("{base}[");
        self.desc
            .variables
            .iter()
            .filter(|v| v.name.starts_with(&prefix) && v.ty == fmi2_slave::VarType::Real)
            .map(|v| v.vr)
            .collect()
    }

    /// The value reference of the variable `name`.
    pub fn vr(&self, name: &str) -> u32 {
        self.desc
            .variables
            .iter()
            .find(|v| v.name == name)
            .unwrap_or_else(|| panic!("{}: no variable {name}", self.id))
            .vr
    }
}

/// Pack the product FMUs of the shipped scene `scene_name` with `--set` style overrides into
/// `dir/<label>/` (as `bubble-cosim pack` does: the effective scene in `resources/scene.toml`) and
/// unpack them: the fluid first, then the structure or membrane if the scene has one.
pub fn pack_scene(dir: &Path, label: &str, scene_name: &str, sets: &[&str]) -> Vec<ProductFmu> {
    pack_scene_as(dir, label, scene_name, sets, FmiVersion::V2)
}

/// [`pack_scene`] in FMI version `version` (load an FMI 3.0 one with [`ProductFmu::load3`]).
pub fn pack_scene_as(
    dir: &Path,
    label: &str,
    scene_name: &str,
    sets: &[&str],
    version: FmiVersion,
) -> Vec<ProductFmu> {
    let path = workspace_root()
        .join("scenes")
        .join(format!("{scene_name}.toml"));
    let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
    let sc = scene::load_with_overrides(path, &sets).expect("scene");
    let mut plans = vec![(
        "fluid_fmu",
        fluid::fmu::FluidConfig::new(&sc)
            .expect("fluid description")
            .description()
            .clone(),
        fluid::fmu::DOCUMENTATION,
    )];
    if let Ok(kind) = structure::fmu::kind_of(&sc) {
        use structure::fmu::{FeKind, MembraneKind, StructureConfig};
        let (krate, desc) = match kind {
            structure::fmu::Kind::Fe => (
                "structure_fmu",
                StructureConfig::<FeKind>::new(&sc).map(|c| c.description().clone()),
            ),
            structure::fmu::Kind::Membrane => (
                "membrane_fmu",
                StructureConfig::<MembraneKind>::new(&sc).map(|c| c.description().clone()),
            ),
        };
        plans.push((
            krate,
            desc.expect("structure description"),
            structure::fmu::documentation(kind),
        ));
    }
    let text = sc.to_toml_string();
    let out = dir.join(label);
    std::fs::create_dir_all(&out).unwrap();
    plans
        .into_iter()
        .map(|(krate, desc, doc)| {
            let lib = build_cdylib(krate).unwrap_or_else(|e| panic!("build {krate}: {e}"));
            let id = desc.model_identifier.clone();
            let fmu = out.join(format!("{id}.fmu"));
            write_fmu(
                version,
                &lib,
                &desc,
                vec![(scene::RESOURCE_FILE.into(), text.as_bytes().to_vec())],
                fmu_pack::documentation_page(&id, doc),
                &fmu,
            );
            let unpacked = out.join(&id);
            unzip(&fmu, &unpacked);
            ProductFmu {
                id,
                unpacked,
                desc,
                version,
            }
        })
        .collect()
}

/// Extract a zip into `dir`.
pub fn unzip(zip_path: &Path, dir: &Path) {
    let f = std::fs::File::open(zip_path).unwrap();
    let mut z = zip::ZipArchive::new(f).unwrap();
    z.extract(dir).unwrap();
}

/// A loaded FMU library.
pub struct Library {
    pub b: Fmi2Binding,
    pub guid: String,
    pub resources_uri: String,
}

impl Library {
    /// Load `binaries/linux64/<id>.so` of an unpacked FMU; the GUID is read from its
    /// modelDescription.xml.
    pub fn load(unpacked: &Path, id: &str) -> Library {
        init_logging();
        let so = unpacked.join("binaries/linux64").join(format!("{id}.so"));
        // SAFETY: loading our own FMU library; its initialisers are Rust's (none with side effects).
        let b = unsafe { Fmi2Binding::new(&so) }.expect("load the FMU library");
        let md = std::fs::read_to_string(unpacked.join("modelDescription.xml")).unwrap();
        let g = md
            .split("guid=\"")
            .nth(1)
            .unwrap()
            .split('"')
            .next()
            .unwrap()
            .to_owned();
        Library {
            b,
            guid: g,
            resources_uri: format!("file://{}", unpacked.join("resources").display()),
        }
    }

    /// fmi2Instantiate with the capturing logger; null on failure.
    pub fn instantiate_raw(
        &self,
        name: &str,
        guid: &str,
        uri: &str,
        ty: fmi2Type,
    ) -> fmi2Component {
        let cbs = Box::leak(Box::new(fmi2CallbackFunctions {
            logger: Some(fmi_sys::fmi2::logger::callback_logger_handler),
            allocateMemory: None,
            freeMemory: None,
            stepFinished: None,
            componentEnvironment: std::ptr::null_mut(),
        }));
        let n = CString::new(name).unwrap();
        let g = CString::new(guid).unwrap();
        let u = CString::new(uri).unwrap();
        // SAFETY: all pointers valid for the call; the callbacks struct is leaked (lives forever).
        unsafe {
            self.b
                .fmi2Instantiate(n.as_ptr(), ty, g.as_ptr(), u.as_ptr(), cbs, 0, 1)
        }
    }

    /// Instantiate with the right GUID and resources; panics on failure.
    pub fn instance(&self, name: &str) -> Instance<'_> {
        let c = self.instantiate_raw(
            name,
            &self.guid,
            &self.resources_uri,
            fmi2Type_fmi2CoSimulation,
        );
        assert!(!c.is_null(), "instantiate failed: {:?}", take_log());
        Instance { lib: self, c }
    }
}

/// An FMU state owned by the host (a newtype so that safe methods take it by value).
#[derive(Debug, Clone, Copy)]
pub struct FmuState(fmi2FMUstate);

/// One instance; freed on drop.
pub struct Instance<'a> {
    pub lib: &'a Library,
    pub c: fmi2Component,
}

// SAFETY: FMI instances may be used from any thread, one thread at a time.
unsafe impl Send for Instance<'_> {}

impl Instance<'_> {
    fn b(&self) -> &Fmi2Binding {
        &self.lib.b
    }
    pub fn setup(&self, start: f64) -> fmi2Status {
        // SAFETY: valid instance.
        unsafe { self.b().fmi2SetupExperiment(self.c, 0, 0.0, start, 0, 0.0) }
    }
    pub fn enter_init(&self) -> fmi2Status {
        // SAFETY: valid instance.
        unsafe { self.b().fmi2EnterInitializationMode(self.c) }
    }
    pub fn exit_init(&self) -> fmi2Status {
        // SAFETY: valid instance.
        unsafe { self.b().fmi2ExitInitializationMode(self.c) }
    }
    /// setup + enter + exit, asserting OK.
    pub fn initialise(&self) {
        assert_eq!(self.setup(0.0), fmi2Status_fmi2OK);
        assert_eq!(self.enter_init(), fmi2Status_fmi2OK);
        assert_eq!(self.exit_init(), fmi2Status_fmi2OK);
    }
    pub fn do_step(&self, t: f64, h: f64) -> fmi2Status {
        // SAFETY: valid instance.
        unsafe { self.b().fmi2DoStep(self.c, t, h, 1) }
    }
    pub fn get_real(&self, vr: &[u32]) -> Result<Vec<f64>, fmi2Status> {
        let mut v = vec![0.0; vr.len()];
        // SAFETY: arrays of matching length.
        let s = unsafe {
            self.b()
                .fmi2GetReal(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr())
        };
        if s == fmi2Status_fmi2OK {
            Ok(v)
        } else {
            Err(s)
        }
    }
    pub fn set_real(&self, vr: &[u32], v: &[f64]) -> fmi2Status {
        // SAFETY: arrays of matching length.
        unsafe {
            self.b()
                .fmi2SetReal(self.c, vr.as_ptr(), vr.len(), v.as_ptr())
        }
    }
    pub fn set_boolean(&self, vr: &[u32], v: &[bool]) -> fmi2Status {
        let b: Vec<fmi2Boolean> = v.iter().map(|&x| x as _).collect();
        // SAFETY: arrays of matching length.
        unsafe {
            self.b()
                .fmi2SetBoolean(self.c, vr.as_ptr(), vr.len(), b.as_ptr())
        }
    }
    pub fn get_boolean(&self, vr: &[u32]) -> Result<Vec<bool>, fmi2Status> {
        let mut v: Vec<fmi2Boolean> = vec![0; vr.len()];
        // SAFETY: arrays of matching length.
        let s = unsafe {
            self.b()
                .fmi2GetBoolean(self.c, vr.as_ptr(), vr.len(), v.as_mut_ptr())
        };
        if s == fmi2Status_fmi2OK {
            Ok(v.into_iter().map(|x| x != 0).collect())
        } else {
            Err(s)
        }
    }
    /// fmi2GetDirectionalDerivative of `unknowns` along `seed` on `knowns`; `null` passes null
    /// pointers with the counts (the refusal of a broken call).
    pub fn directional_derivative(
        &self,
        unknowns: &[u32],
        knowns: &[u32],
        seed: &[f64],
        null: bool,
    ) -> Result<Vec<f64>, fmi2Status> {
        assert_eq!(knowns.len(), seed.len());
        let mut dz = vec![0.0; unknowns.len()];
        let (u, k, d, z) = if null {
            (
                std::ptr::null(),
                std::ptr::null(),
                std::ptr::null(),
                std::ptr::null_mut(),
            )
        } else {
            (
                unknowns.as_ptr(),
                knowns.as_ptr(),
                seed.as_ptr(),
                dz.as_mut_ptr(),
            )
        };
        // SAFETY: arrays of the counts passed, or null (which the FMU must refuse).
        let s = unsafe {
            self.b()
                .fmi2GetDirectionalDerivative(self.c, u, unknowns.len(), k, knowns.len(), d, z)
        };
        if s == fmi2Status_fmi2OK {
            Ok(dz)
        } else {
            Err(s)
        }
    }
    /// fmi2SetRealInputDerivatives with one order per value reference.
    pub fn set_real_input_derivatives(&self, vr: &[u32], order: &[i32], v: &[f64]) -> fmi2Status {
        assert!(vr.len() == order.len() && vr.len() == v.len());
        // SAFETY: arrays of matching length.
        unsafe {
            self.b().fmi2SetRealInputDerivatives(
                self.c,
                vr.as_ptr(),
                vr.len(),
                order.as_ptr(),
                v.as_ptr(),
            )
        }
    }
    pub fn set_integer(&self, vr: &[u32], v: &[i32]) -> fmi2Status {
        // SAFETY: arrays of matching length.
        unsafe {
            self.b()
                .fmi2SetInteger(self.c, vr.as_ptr(), vr.len(), v.as_ptr())
        }
    }
    pub fn get_string(&self, vr: u32) -> Result<String, fmi2Status> {
        let mut p: fmi2String = std::ptr::null();
        // SAFETY: one value reference, one output slot.
        let s = unsafe { self.b().fmi2GetString(self.c, &vr, 1, &mut p) };
        if s == fmi2Status_fmi2OK {
            // SAFETY: the FMU returns a NUL-terminated string valid until the next call.
            Ok(unsafe { CStr::from_ptr(p) }.to_string_lossy().into_owned())
        } else {
            Err(s)
        }
    }
    pub fn get_state(&self) -> FmuState {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: valid out pointer.
        assert_eq!(
            unsafe { self.b().fmi2GetFMUstate(self.c, &mut s) },
            fmi2Status_fmi2OK
        );
        FmuState(s)
    }
    pub fn set_state(&self, s: FmuState) -> fmi2Status {
        // SAFETY: a state from this FMU.
        unsafe { self.b().fmi2SetFMUstate(self.c, s.0) }
    }
    pub fn free_state(&self, s: FmuState) {
        let mut s = s.0;
        // SAFETY: a state from this FMU.
        assert_eq!(
            unsafe { self.b().fmi2FreeFMUstate(self.c, &mut s) },
            fmi2Status_fmi2OK
        );
    }
    pub fn serialize(&self, s: FmuState) -> Vec<u8> {
        let s = s.0;
        let mut n = 0usize;
        // SAFETY: valid pointers.
        assert_eq!(
            unsafe { self.b().fmi2SerializedFMUstateSize(self.c, s, &mut n) },
            fmi2Status_fmi2OK
        );
        let mut buf = vec![0u8; n];
        // SAFETY: buffer of the size the FMU asked for.
        let st = unsafe {
            self.b()
                .fmi2SerializeFMUstate(self.c, s, buf.as_mut_ptr() as *mut fmi2Byte, n)
        };
        assert_eq!(st, fmi2Status_fmi2OK);
        buf
    }
    pub fn deserialize(&self, bytes: &[u8]) -> Result<FmuState, fmi2Status> {
        let mut s: fmi2FMUstate = std::ptr::null_mut();
        // SAFETY: valid buffer and out pointer.
        let st = unsafe {
            self.b().fmi2DeSerializeFMUstate(
                self.c,
                bytes.as_ptr() as *const fmi2Byte,
                bytes.len(),
                &mut s,
            )
        };
        if st == fmi2Status_fmi2OK {
            Ok(FmuState(s))
        } else {
            Err(st)
        }
    }
    pub fn terminated(&self) -> Result<bool, fmi2Status> {
        let mut v: fmi2Boolean = 0;
        // SAFETY: valid out pointer.
        let s = unsafe {
            self.b()
                .fmi2GetBooleanStatus(self.c, fmi2StatusKind_fmi2Terminated, &mut v)
        };
        if s == fmi2Status_fmi2OK {
            Ok(v != 0)
        } else {
            Err(s)
        }
    }
    pub fn last_successful_time(&self) -> Result<f64, fmi2Status> {
        let mut v = 0.0;
        // SAFETY: valid out pointer.
        let s = unsafe {
            self.b()
                .fmi2GetRealStatus(self.c, fmi2StatusKind_fmi2LastSuccessfulTime, &mut v)
        };
        if s == fmi2Status_fmi2OK {
            Ok(v)
        } else {
            Err(s)
        }
    }
    pub fn reset(&self) -> fmi2Status {
        // SAFETY: valid instance.
        unsafe { self.b().fmi2Reset(self.c) }
    }
    pub fn terminate(&self) -> fmi2Status {
        // SAFETY: valid instance.
        unsafe { self.b().fmi2Terminate(self.c) }
    }
}

impl Drop for Instance<'_> {
    fn drop(&mut self) {
        // SAFETY: instance from fmi2Instantiate, freed once.
        unsafe { self.lib.b.fmi2FreeInstance(self.c) }
    }
}
