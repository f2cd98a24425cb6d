//! The coupled system built from a scene: only the participants the scene requires (no structure
//! for a rigid boundary or free field), connected by variable name, with arc-length maps between
//! the interface node sets.

use crate::mapping::ArcLengthMap;
use crate::participant::{real_vrs, Local, Participant, ParticipantError};
use crate::plan::{Plan, StructurePlan};
use fluid::fmu::FluidOutput;
use std::path::PathBuf;
use structure::fmu::StructureOutput;

/// Where participants come from.
#[derive(Debug, Clone, PartialEq)]
pub enum Backend {
    /// Models linked into the master, driven through the same model trait (no FMI).
    InProcess,
    /// Packed FMUs in this folder (`bubble_fluid.fmu`, `bubble_structure.fmu` / `bubble_membrane.fmu`).
    Fmu(PathBuf),
}

/// Interface variable names of the FMU contract (docs/ARCHITECTURE.md, "The FMU contract"). The
/// diagnostics are typed: [`fluid::fmu::FluidOutput`] and [`structure::fmu::StructureOutput`] name
/// them.
pub mod names {
    /// `base[1]`, ..., `base[n]`.
    pub fn indexed(base: &str, n: usize) -> Vec<String> {
        (1..=n).map(|i| format!("{base}[{i}]")).collect()
    }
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
    /// The diagnostics, in [`StructureOutput::ALL`] order.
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
    /// The diagnostics, in [`FluidOutput::ALL`] order.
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

/// The numerics' parameter rules over a scene, for the participants it instantiates: the
/// conversion of [`crate::plan::configure`] with its result dropped (a sweep checks each case
/// before it runs it; the case's run builds its own plan).
pub fn check(sc: &scene::Scene) -> Result<(), scene::Violation> {
    crate::plan::configure(sc).map(drop)
}

/// An in-process participant from a description and model of one configuration.
fn local<M: fmi2_slave::Model>(
    name: &str,
    made: Result<(fmi2_slave::ModelDescription, M), fmi2_slave::ModelError>,
) -> Result<Box<dyn Participant>, ParticipantError> {
    let (desc, model) = made.map_err(|e| ParticipantError::Call {
        participant: name.to_owned(),
        call: "instantiate",
        message: e.message,
    })?;
    Ok(Box::new(Local::new(name, model, &desc)))
}

/// Instantiate the participants of `plan`. The in-process path builds the adapters from the
/// plan's configurations (the scene converted once; the FMUs convert the same scene from their
/// `resources/scene.toml`, which `pack` writes from it).
pub fn build(plan: &Plan, backend: &Backend) -> Result<System, ParticipantError> {
    use fluid::fmu::FluidFmu;
    use structure::fmu::{FeStructureFmu, MembraneFmu};
    let scene = &plan.scene;
    let (fluid, structure): (Box<dyn Participant>, Option<Box<dyn Participant>>) = match backend {
        Backend::InProcess => {
            let f = local("fluid", FluidFmu::from_shared(plan.fluid.clone()))?;
            let s = match &plan.structure {
                None => None,
                Some(StructurePlan::Fe(c)) => {
                    Some(local("structure", FeStructureFmu::from_shared(c.clone()))?)
                }
                Some(StructurePlan::Membrane(c)) => {
                    Some(local("membrane", MembraneFmu::from_shared(c.clone()))?)
                }
            };
            (f, s)
        }
        Backend::Fmu(dir) => {
            // each FMU in the version it declares (an FMI 3.0 fluid with an FMI 2.0 structure)
            let f = crate::fmu::load("fluid", &dir.join("bubble_fluid.fmu"), false)?;
            let s: Option<Box<dyn Participant>> = match &plan.structure {
                None => None,
                Some(StructurePlan::Fe(_)) => Some(crate::fmu::load(
                    "structure",
                    &dir.join("bubble_structure.fmu"),
                    false,
                )?),
                Some(StructurePlan::Membrane(_)) => Some(crate::fmu::load(
                    "membrane",
                    &dir.join("bubble_membrane.fmu"),
                    false,
                )?),
            };
            (f, s)
        }
    };
    let mut sys = connect(fluid, structure)?;
    if scene.coupling.acceleration_in_effect() == scene::Acceleration::IqnJacobian {
        use_step_jacobians(&mut sys)?;
    }
    sys.p_inf = scene.fluid.p_inf;
    sys.work_floor = 1e-6 * scene.fluid.p_inf * scene.bubble.r_max.powi(3);
    Ok(sys)
}

/// The warning of a coupled run whose scheme interpolates the fluid's input over a step
/// (`coupling.interpolation` 1: the slope of vn through input derivatives) while the fluid takes
/// no input derivatives (an FMI 3.0 FMU: FMI 3.0 has none; an FMI 2.0 FMU without
/// canInterpolateInputs): its vn is then held at the step's end value, as with interpolation 0.
pub fn interpolation_warning(scene: &scene::Scene, sys: &System) -> Option<String> {
    (sys.structure.is_some()
        && scene.coupling.interpolation_order() >= 1
        && !sys.fluid.can_interpolate_inputs())
    .then(|| {
        "coupling.interpolation = 1, but the fluid takes no input derivatives (an FMI 3.0 FMU: \
         FMI 3.0 has none): its vn is held at the step's end value over each step, as with \
         coupling.interpolation = 0"
            .to_owned()
    })
}

/// Ask every participant that offers it for the derivative of its step (the Boolean parameter
/// `step_jacobian`, set before Initialization Mode): the Jacobian iqn_jacobian couples with.
/// Without it an FMU answers fmi2GetDirectionalDerivative by the FMI 2.0 meaning, the derivative
/// at one communication point, which is zero for these FMUs (docs/FMI_HOSTS.md).
pub fn use_step_jacobians(sys: &mut System) -> Result<(), ParticipantError> {
    let mut parts: Vec<&mut Box<dyn Participant>> = vec![&mut sys.fluid];
    if let Some(s) = sys.structure.as_mut() {
        parts.push(&mut s.participant);
    }
    for p in parts {
        use_step_jacobian(p.as_mut())?;
    }
    Ok(())
}

/// [`use_step_jacobians`] for one participant: an FMU of this project's export layer answers
/// the derivative of its step only when asked so before Initialization Mode; one without the
/// parameter (a foreign FMU) is left as it is.
pub fn use_step_jacobian(p: &mut dyn Participant) -> Result<(), ParticipantError> {
    if let Some(vr) = p.bool_vr(fmi2_slave::STEP_JACOBIAN) {
        p.set_boolean(vr, true)?;
    }
    Ok(())
}

/// Connect by name: fluid `vn[i]` <- structure `vn[i]`, structure `p[i]` <- fluid `p[i]`.
pub fn connect(
    fluid: Box<dyn Participant>,
    structure: Option<Box<dyn Participant>>,
) -> Result<System, ParticipantError> {
    use names::*;
    let nf = count_indexed(fluid.as_ref(), "vn");
    let nb = count_indexed(fluid.as_ref(), "r_b");
    let fluid_diag: Vec<String> = FluidOutput::ALL
        .iter()
        .map(|o| o.name().to_owned())
        .collect();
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
        let sd: Vec<String> = StructureOutput::ALL
            .iter()
            .map(|o| o.name().to_owned())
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

/// (scene parses, fluid configurations, structure configurations, FE meshes, fluid models,
/// structure solvers) made on this thread so far: the counters of `scene`, `fluid::fmu` and
/// `structure::fmu` together, for the tests that a command does each once.
pub fn build_counts() -> [usize; 6] {
    [
        scene::parse_count(),
        fluid::fmu::config_builds(),
        structure::fmu::config_builds(),
        structure::fmu::mesh_builds(),
        fluid::fmu::model_builds(),
        structure::fmu::solver_builds(),
    ]
}

#[cfg(test)]
mod tests {
    use super::*;

    use super::build_counts as counts;

    fn since(before: [usize; 6]) -> [usize; 6] {
        let now = counts();
        std::array::from_fn(|i| now[i] - before[i])
    }

    /// A run from a plan converts nothing again: one parse and one configuration of each model
    /// for the plan, one build of each model for the run. An FMU instance reads and converts
    /// its embedded scene once (`Model::load`, what fmi2Instantiate calls; here through
    /// `Local::from_resources`), one mesh for the FE structure. The CLI's commands are counted
    /// by `cli::tests` of the binary.
    #[test]
    fn a_run_reads_the_scene_once_and_builds_each_model_once() {
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../scenes/membrane_dz.toml");
        let sets = ["time.t_end=0.02".to_owned(), "bubble.panels=16".to_owned()];
        let c0 = counts();
        let plan = Plan::load(std::path::Path::new(path), &sets).unwrap();
        assert_eq!(since(c0), [1, 1, 1, 1, 0, 0], "the plan");
        let mut sys = build(&plan, &Backend::InProcess).unwrap();
        let t_end = plan.scene.time.t_end;
        crate::coupling::initialise(&mut sys, t_end).unwrap();
        let res = crate::coupling::run(&mut sys, plan.scheme, t_end, 1000, &[], &mut ()).unwrap();
        assert!(res.rows.len() > 2, "the run made steps");
        assert_eq!(since(c0), [1, 1, 1, 1, 1, 1], "the plan and its run");

        let dir = std::env::temp_dir().join(format!("fmu_instance_once_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join(scene::RESOURCE_FILE), plan.scene.to_toml_string()).unwrap();
        let c1 = counts();
        let fluid = Local::<fluid::fmu::FluidFmu>::from_resources("fluid", &dir).unwrap();
        assert_eq!(since(c1), [1, 1, 0, 0, 0, 0], "a fluid FMU instance");
        let c2 = counts();
        let structure =
            Local::<structure::fmu::FeStructureFmu>::from_resources("structure", &dir).unwrap();
        assert_eq!(since(c2)[..4], [1, 0, 1, 1], "a structure FMU instance");
        drop((fluid, structure));
        std::fs::remove_dir_all(&dir).unwrap();
    }
}
