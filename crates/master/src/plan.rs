//! The plan of one command: the effective scene, converted and validated once into each
//! participant's configuration, and the coupling scheme. Every CLI command that runs, checks or
//! packs a scene builds one [`Plan`] ([`Plan::load`]) and hands it to `check`'s summary,
//! [`crate::pack`], the in-process build ([`crate::system::build`]) and the output writers (the
//! structure's mesh for the VTK series and the element stresses): nothing after it parses,
//! converts or validates the scene again, and the FE mesh is generated once, by the structure's
//! configuration.

use crate::scheme::Scheme;
use fluid::fmu::FluidConfig;
use fmi2_slave::ModelDescription;
use std::path::Path;
use std::sync::Arc;
use structure::fmu::{FeKind, Kind, MembraneKind, StructureConfig};

/// The structure's configuration, of the kind the scene asks for.
#[derive(Debug, Clone)]
pub enum StructurePlan {
    /// Finite elements (`bubble_structure`).
    Fe(Arc<StructureConfig<FeKind>>),
    /// The membrane (`bubble_membrane`).
    Membrane(Arc<StructureConfig<MembraneKind>>),
}

impl StructurePlan {
    /// The model kind.
    pub fn kind(&self) -> Kind {
        match self {
            StructurePlan::Fe(_) => Kind::Fe,
            StructurePlan::Membrane(_) => Kind::Membrane,
        }
    }

    /// The modelDescription of the structure FMU.
    pub fn description(&self) -> &ModelDescription {
        match self {
            StructurePlan::Fe(c) => c.description(),
            StructurePlan::Membrane(c) => c.description(),
        }
    }

    /// The finite-element mesh (`None` for the membrane).
    pub fn mesh(&self) -> Option<&structure::Mesh> {
        match self {
            StructurePlan::Fe(c) => c.mesh(),
            StructurePlan::Membrane(c) => c.mesh(),
        }
    }
}

/// The configurations of a scene's participants: what [`configure`] converts a scene into.
#[derive(Debug, Clone)]
pub struct Configs {
    /// The fluid's (always present).
    pub fluid: Arc<FluidConfig>,
    /// The structure's, for a compliant boundary.
    pub structure: Option<StructurePlan>,
}

/// The one conversion of a scene into its participants' configurations ([`FluidConfig::new`],
/// [`StructureConfig::new`] of the kind `structure.model` names), each applying its model's
/// rules: a broken rule is a violation at its key path. The [`scene::Configure`] of
/// [`Plan::load`]; [`crate::system::check`] is this with the result dropped.
pub fn configure(sc: &scene::Scene) -> Result<Configs, scene::Violation> {
    let fluid = Arc::new(FluidConfig::new(sc)?);
    let structure = match sc.structure.as_ref().map(|s| s.model) {
        None => None,
        Some(scene::StructureModel::Fe) => Some(StructurePlan::Fe(Arc::new(StructureConfig::<
            FeKind,
        >::new(sc)?))),
        Some(scene::StructureModel::Membrane) => {
            Some(StructurePlan::Membrane(Arc::new(StructureConfig::<
                MembraneKind,
            >::new(sc)?)))
        }
    };
    Ok(Configs { fluid, structure })
}

/// A scene with its participants' configurations and its coupling scheme, built once per
/// command.
#[derive(Debug, Clone)]
pub struct Plan {
    /// The effective scene (defaults and overrides applied), as the FMUs embed it.
    pub scene: scene::Scene,
    /// The fluid's configuration.
    pub fluid: Arc<FluidConfig>,
    /// The structure's configuration, for a compliant boundary.
    pub structure: Option<StructurePlan>,
    /// The coupling scheme of `[coupling]`.
    pub scheme: Scheme,
}

impl Plan {
    /// Read a scene file with `--set` overrides, check it and convert it once (the CLI's load
    /// path of `run`, `check` and `pack`).
    pub fn load(path: &Path, overrides: &[String]) -> Result<Plan, scene::SceneError> {
        let (scene, configs) = scene::load_configured(path, overrides, &configure)?;
        Ok(Plan::of(scene, configs))
    }

    /// [`Plan::load`] from scene text; `origin` names it in error messages.
    pub fn from_str(
        text: &str,
        origin: &str,
        overrides: &[String],
    ) -> Result<Plan, scene::SceneError> {
        let (scene, configs) = scene::from_str_configured(text, origin, overrides, &configure)?;
        Ok(Plan::of(scene, configs))
    }

    /// The plan of an already loaded scene (tests, and the cross-check's own scenes).
    pub fn from_scene(scene: scene::Scene) -> Result<Plan, scene::Violation> {
        let configs = configure(&scene)?;
        Ok(Plan::of(scene, configs))
    }

    fn of(scene: scene::Scene, configs: Configs) -> Plan {
        Plan {
            scheme: Scheme::from_coupling(&scene.coupling),
            fluid: configs.fluid,
            structure: configs.structure,
            scene,
        }
    }

    /// The modelDescriptions of the participants: the fluid's, then the structure's.
    pub fn descriptions(&self) -> Vec<&ModelDescription> {
        let mut d = vec![self.fluid.description()];
        d.extend(self.structure.as_ref().map(StructurePlan::description));
        d
    }

    /// The structure's finite-element mesh (`None` without an FE structure): the one its
    /// configuration generated, which the VTK series and the element stresses are drawn on.
    pub fn fe_mesh(&self) -> Option<&structure::Mesh> {
        self.structure.as_ref().and_then(StructurePlan::mesh)
    }
}
