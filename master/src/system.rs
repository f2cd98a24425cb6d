//! The coupled system built from a scene: only the participants the scene requires (no structure
//! for a rigid boundary or free field), connected by variable name, with arc-length maps between
//! the interface node sets.

use crate::fmu::FmuParticipant;
use crate::mapping::ArcLengthMap;
use crate::participant::{real_vrs, Local, Participant, ParticipantError};
use std::path::{Path, PathBuf};

/// Where participants come from.
#[derive(Debug, Clone, PartialEq)]
pub enum Backend {
    /// Models linked into the master, driven through the same model trait (no FMI).
    InProcess,
    /// Packed FMUs in this folder (`bubble_fluid.fmu`, `bubble_structure.fmu` / `bubble_membrane.fmu`).
    Fmu(PathBuf),
}

/// Interface and diagnostic variable names of the FMU contract (ARCHITECTURE.md section 2).
pub mod names {
    pub fn indexed(base: &str, n: usize) -> Vec<String> {
        (1..=n).map(|i| format!("{base}[{i}]")).collect()
    }
    pub const FLUID_DIAGNOSTICS: [&str; 11] = [
        "z_north",
        "z_south",
        "volume",
        "p_gas",
        "speed_max",
        "r_eq",
        "dt_next",
        "collapse_height",
        "collapse_time",
        "z_centroid",
        "jet_direction",
    ];
    pub const STRUCTURE_DIAGNOSTICS: [&str; 7] = [
        "vn_north",
        "un_north",
        "vn_south",
        "un_south",
        "strain_energy",
        "kinetic_energy",
        "dt_next",
    ];
}

/// Count `base[1]`, `base[2]`, ... present in a participant.
pub fn count_indexed(p: &dyn Participant, base: &str) -> usize {
    (1..)
        .take_while(|i| p.real_vr(&format!("{base}[{i}]")).is_some())
        .count()
}

/// The structure side and its connection to the fluid.
pub struct StructureLink {
    pub participant: Box<dyn Participant>,
    /// Structure inputs `p[i]`, outputs `vn[i]`, `un[i]`, calculated `m_if[i]`, `r_if`, `z_if`.
    pub p_vr: Vec<u32>,
    pub vn_vr: Vec<u32>,
    pub un_vr: Vec<u32>,
    pub m_vr: Vec<u32>,
    pub diag_vr: Vec<u32>,
    pub fluid_to_structure: ArcLengthMap,
    pub structure_to_fluid: ArcLengthMap,
    pub n: usize,
}

/// The system.
pub struct System {
    pub fluid: Box<dyn Participant>,
    pub fluid_vn_vr: Vec<u32>,
    pub fluid_p_vr: Vec<u32>,
    pub fluid_m_vr: Vec<u32>,
    pub fluid_diag_vr: Vec<u32>,
    pub fluid_rb_vr: Vec<u32>,
    pub fluid_zb_vr: Vec<u32>,
    pub fluid_collapsed_vr: Option<u32>,
    pub n_fluid_if: usize,
    pub structure: Option<StructureLink>,
    /// Undisturbed interface outline (r, z) for plots.
    pub interface_outline: (Vec<f64>, Vec<f64>),
    /// Area of the surface of revolution belonging to each fluid / structure interface node
    /// (trapezoidal shares of 2 pi r ds), for the interface energy.
    pub fluid_if_area: Vec<f64>,
    pub structure_if_area: Vec<f64>,
    /// Ambient pressure (the work is of the gauge pressure) and the work below which the energy
    /// check stays quiet (1e-6 p_inf r_max^3: nothing has been exchanged yet).
    pub p_inf: f64,
    pub work_floor: f64,
}

/// Nodal areas of a meridian polyline swept about the axis: node i gets half of each adjacent
/// segment's area 2 pi r_mid ds.
pub fn nodal_areas(r: &[f64], z: &[f64]) -> Vec<f64> {
    let mut a = vec![0.0; r.len()];
    for i in 1..r.len() {
        let ds = (r[i] - r[i - 1]).hypot(z[i] - z[i - 1]);
        let seg = std::f64::consts::PI * (r[i] + r[i - 1]) * ds;
        a[i - 1] += 0.5 * seg;
        a[i] += 0.5 * seg;
    }
    a
}

fn write_resources(scene: &scene::Scene, dir: &Path) -> Result<PathBuf, ParticipantError> {
    let res = dir.join("resources");
    std::fs::create_dir_all(&res)
        .and_then(|_| std::fs::write(res.join("scene.toml"), scene.to_toml_string()))
        .map_err(|e| ParticipantError::Call {
            participant: "master".into(),
            call: "write resources",
            message: e.to_string(),
        })?;
    Ok(res)
}

/// Instantiate the participants of `scene` (the in-process path writes the effective scene into
/// `work/resources/scene.toml`, exactly what `pack` puts into an FMU).
pub fn build(
    scene: &scene::Scene,
    backend: &Backend,
    work: &Path,
) -> Result<System, ParticipantError> {
    let kind = scene.structure.as_ref().map(|s| s.model);
    let (fluid, structure): (Box<dyn Participant>, Option<Box<dyn Participant>>) = match backend {
        Backend::InProcess => {
            let res = write_resources(scene, work)?;
            let f: Box<dyn Participant> = Box::new(Local::<fluid::fmu::FluidFmu>::from_resources(
                "fluid", &res,
            )?);
            let s: Option<Box<dyn Participant>> = match kind {
                None => None,
                Some(scene::StructureModel::Fe) => {
                    Some(Box::new(
                        Local::<structure::fmu::FeStructureFmu>::from_resources("structure", &res)?,
                    ))
                }
                Some(scene::StructureModel::Membrane) => {
                    Some(Box::new(
                        Local::<structure::fmu::MembraneFmu>::from_resources("membrane", &res)?,
                    ))
                }
            };
            (f, s)
        }
        Backend::Fmu(dir) => {
            let f: Box<dyn Participant> = Box::new(FmuParticipant::load(
                "fluid",
                &dir.join("bubble_fluid.fmu"),
                false,
            )?);
            let s: Option<Box<dyn Participant>> = match kind {
                None => None,
                Some(scene::StructureModel::Fe) => Some(Box::new(FmuParticipant::load(
                    "structure",
                    &dir.join("bubble_structure.fmu"),
                    false,
                )?)),
                Some(scene::StructureModel::Membrane) => Some(Box::new(FmuParticipant::load(
                    "membrane",
                    &dir.join("bubble_membrane.fmu"),
                    false,
                )?)),
            };
            (f, s)
        }
    };
    let mut sys = connect(fluid, structure)?;
    sys.p_inf = scene.fluid.p_inf;
    sys.work_floor = 1e-6 * scene.fluid.p_inf * scene.bubble.r_max.powi(3);
    Ok(sys)
}

/// Connect by name: fluid `vn[i]` <- structure `vn[i]`, structure `p[i]` <- fluid `p[i]`.
pub fn connect(
    fluid: Box<dyn Participant>,
    structure: Option<Box<dyn Participant>>,
) -> Result<System, ParticipantError> {
    use names::*;
    let nf = count_indexed(fluid.as_ref(), "vn");
    let nb = count_indexed(fluid.as_ref(), "r_b");
    let fluid_diag: Vec<String> = FLUID_DIAGNOSTICS.iter().map(|s| s.to_string()).collect();
    let mut sys = System {
        fluid_vn_vr: real_vrs(fluid.as_ref(), &indexed("vn", nf))?,
        fluid_p_vr: real_vrs(fluid.as_ref(), &indexed("p", nf))?,
        fluid_m_vr: real_vrs(fluid.as_ref(), &indexed("m_if", nf))?,
        fluid_diag_vr: real_vrs(fluid.as_ref(), &fluid_diag)?,
        fluid_rb_vr: real_vrs(fluid.as_ref(), &indexed("r_b", nb))?,
        fluid_zb_vr: real_vrs(fluid.as_ref(), &indexed("z_b", nb))?,
        fluid_collapsed_vr: fluid.bool_vr("collapsed"),
        n_fluid_if: nf,
        fluid,
        structure: None,
        interface_outline: (Vec::new(), Vec::new()),
        fluid_if_area: Vec::new(),
        structure_if_area: Vec::new(),
        p_inf: 0.0,
        work_floor: 0.0,
    };
    if let Some(s) = structure {
        let ns = count_indexed(s.as_ref(), "vn");
        if nf == 0 {
            return Err(ParticipantError::Call {
                participant: "fluid".into(),
                call: "connect",
                message: "the scene has a structure but the fluid has no interface inputs vn[i]"
                    .into(),
            });
        }
        let sd: Vec<String> = STRUCTURE_DIAGNOSTICS
            .iter()
            .map(|s| s.to_string())
            .collect();
        sys.structure = Some(StructureLink {
            p_vr: real_vrs(s.as_ref(), &indexed("p", ns))?,
            vn_vr: real_vrs(s.as_ref(), &indexed("vn", ns))?,
            un_vr: real_vrs(s.as_ref(), &indexed("un", ns))?,
            m_vr: real_vrs(s.as_ref(), &indexed("m_if", ns))?,
            diag_vr: real_vrs(s.as_ref(), &sd)?,
            // Maps are set at initialisation, when the node coordinates are known.
            fluid_to_structure: ArcLengthMap::new(&[0.0], &[0.0], &[0.0], &[0.0]),
            structure_to_fluid: ArcLengthMap::new(&[0.0], &[0.0], &[0.0], &[0.0]),
            n: ns,
            participant: s,
        });
    }
    Ok(sys)
}
