//! Adapter of the structure models to the FMI export layer's [`fmi2_slave::Model`] trait, used by
//! `structure_fmu` (finite elements) and `membrane_fmu` (Duncan & Zhang membrane), and by the
//! master's in-process path. The scene (the FMU's `resources/scene.toml`, or the master's
//! validated scene) is read once into a [`StructureConfig`]; scalar physical data are FMI
//! parameters with the scene's values as start values.
//!
//! Interface (docs/ARCHITECTURE.md, "The FMU contract"): inputs `p[i]` (absolute pressure at wetted
//! node i, applied as the load at the end of the step: the report's lagged pressure), outputs
//! `vn[i]`, `un[i]` (positive into the fluid, `un` total including the static preload), calculated
//! parameters `r_if[i]`, `z_if[i]`, `m_if[i]` (mass per area behind each node). Node 1 is on the
//! axis (walls) or the north pole (sphere); `*_north` diagnostics refer to node 1, `*_south` to the
//! last node (the sphere's south pole, or a wall's outer edge). Energies are of the whole body of
//! revolution (2 pi times the per-radian values). `dt_next` is always 0: the implicit integrator
//! has no step preference (a master takes the fluid's; a plain host its own step).
//!
//! The solver (the assembled FE model or the membrane) is built once, at instantiation, from the
//! start values; fmi2ExitInitializationMode rebuilds it only if a parameter was set to another
//! value in between. The two FMUs are one generic adapter, [`StructureAdapter<K>`] behind the
//! export layer's [`Fmu`], with the model kind as a type parameter ([`FeStructureFmu`],
//! [`MembraneFmu`]).

use super::{
    layered_wall, sphere_density_for_m_star, spherical_shell, EdgeCondition, FeModel, FeParams,
    IntegratorParams, Layer, Material, MembraneModel, MembraneParams, StructureSolver,
    StructureState, TimeScheme,
};
use fmi2_slave::bytes::{Decode, Encode, Reader, Writer};
use fmi2_slave::{
    Adapter, AdapterState, Config, DefaultExperiment, Fmu, Log, ModelDescription, ModelError,
    StepOutcome, Table,
};
use std::cell::Cell;
use std::marker::PhantomData;
use std::path::Path;
use std::sync::Arc;

/// Plain-text documentation packed into the FMU.
pub fn documentation(kind: Kind) -> &'static str {
    match kind {
        Kind::Fe => {
            "\
Axisymmetric linear-elastic finite elements (bubble-cosim): 4-node isoparametric quadrilaterals,
strains e_r, e_z, e_theta = u_r/r, g_rz, consistent mass, 2x2 Gauss stiffness (or selective /
B-bar), M u'' + K u = R(p), Newmark-beta with variable step; statically preloaded by p_inf at
initialisation.

Inputs p[i]: absolute fluid pressure at wetted node i, acting along the inward normal, applied as
the load at the end of the step. Outputs vn[i], un[i]: normal velocity and displacement (preload
included), positive into the fluid. Calculated parameters r_if[i], z_if[i], m_if[i].
"
        }
        Kind::Membrane => {
            "\
Duncan & Zhang spring-backed membrane (bubble-cosim): m w'' + K w - T (1/r)(r w')' = -(p - p_inf) on
r < R_m, w(R_m) = 0, finite differences in r, Newmark-beta.

Inputs p[i]: absolute fluid pressure at node i (end-of-step load). Outputs vn[i] = w', un[i] = w,
positive into the fluid. Calculated parameters r_if[i], z_if[i], m_if[i].
"
        }
    }
}

/// Which of the two structure models an FMU carries.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Kind {
    /// Axisymmetric finite elements (`bubble_structure`).
    Fe,
    /// The Duncan & Zhang membrane (`bubble_membrane`).
    Membrane,
}

impl Kind {
    /// The FMU's modelIdentifier.
    pub fn model_identifier(self) -> &'static str {
        match self {
            Kind::Fe => FeKind::IDENTIFIER,
            Kind::Membrane => MembraneKind::IDENTIFIER,
        }
    }
}

/// The model kind of a [`StructureAdapter`] as a type (one exported type per FMU crate).
pub trait StructureKind: Send + 'static {
    /// The kind.
    const KIND: Kind;
    /// Its model identifier (the identity sealed into serialised states).
    const IDENTIFIER: &'static str;
}

/// Marker of the finite-element structure.
#[derive(Debug)]
pub struct FeKind;
/// Marker of the membrane.
#[derive(Debug)]
pub struct MembraneKind;

impl StructureKind for FeKind {
    const KIND: Kind = Kind::Fe;
    const IDENTIFIER: &'static str = "bubble_structure";
}
impl StructureKind for MembraneKind {
    const KIND: Kind = Kind::Membrane;
    const IDENTIFIER: &'static str = "bubble_membrane";
}

/// The finite-element structure FMU model (`bubble_structure`).
pub type FeStructureFmu = Fmu<StructureAdapter<FeKind>>;
/// The spring-backed membrane FMU model (`bubble_membrane`).
pub type MembraneFmu = Fmu<StructureAdapter<MembraneKind>>;

mod adapter;
mod config;
mod outputs;
mod params;
mod rules;
mod solver;
#[cfg(test)]
mod tests;

pub use adapter::{FmuState, StructureAdapter};
use config::Geometry;
pub use config::{StructureConfig, Var};
pub use outputs::StructureOutput;
pub use params::Param;
use params::Tunables;
use rules::{material_ranges, modulus_ratio, scheme_of};
pub use rules::{scene_key, violation};
use solver::{materials, Solver};

thread_local! {
    static SOLVER_BUILDS: Cell<usize> = const { Cell::new(0) };
    static CONFIG_BUILDS: Cell<usize> = const { Cell::new(0) };
    static MESH_BUILDS: Cell<usize> = const { Cell::new(0) };
    static RESPONSE_COUNTS: Cell<(usize, usize)> = const { Cell::new((0, 0)) };
}

/// Debug counter: how many solvers (assembled FE models or membranes) the adapter has built on
/// this thread (a test checks that a run builds each model once).
pub fn solver_builds() -> usize {
    SOLVER_BUILDS.with(Cell::get)
}

/// Debug counter: how many [`StructureConfig`]s (conversions of a scene) this thread has made
/// (a test checks that a command converts its scene once, and an FMU instance its own once).
pub fn config_builds() -> usize {
    CONFIG_BUILDS.with(Cell::get)
}

/// Debug counter: how many finite-element meshes this thread has generated (one per
/// [`StructureConfig`], which keeps it; a test checks one per command).
pub fn mesh_builds() -> usize {
    MESH_BUILDS.with(Cell::get)
}

/// Debug counter: `(matrices, answers)`: how many response matrices of a step size the
/// adapters on this thread have made for fmi2GetDirectionalDerivative, and how many requests
/// they answered from one instead of a solve (a test checks when they are made and reused).
pub fn response_counts() -> (usize, usize) {
    RESPONSE_COUNTS.with(Cell::get)
}

fn err(e: impl std::fmt::Display) -> ModelError {
    ModelError::new(e.to_string())
}

/// Read `resources/scene.toml` and convert it once into the instance's [`StructureConfig`] (its
/// rules broken: the scene's error, with the key path and line).
pub fn configure_from_resources<K: StructureKind>(
    resources: Option<&Path>,
) -> Result<StructureConfig<K>, ModelError> {
    scene::load_resources_configured(resources, &StructureConfig::<K>::new)
        .map(|(_, cfg)| cfg)
        .map_err(ModelError::new)
}

/// Configure from a scene and build an instance of kind `K` (tests; the master builds its
/// instances from the configuration of its plan): the description and the model of one
/// configuration.
pub fn from_scene<K: StructureKind>(
    sc: &scene::Scene,
) -> Result<(ModelDescription, Fmu<StructureAdapter<K>>), ModelError> {
    Fmu::from_config(StructureConfig::<K>::new(sc).map_err(err)?)
}

/// Which model the scene asks for.
pub fn kind_of(sc: &scene::Scene) -> Result<Kind, ModelError> {
    match sc.structure.as_ref().map(|s| s.model) {
        Some(scene::StructureModel::Fe) => Ok(Kind::Fe),
        Some(scene::StructureModel::Membrane) => Ok(Kind::Membrane),
        None => Err(ModelError::new(
            "the scene has no structure (rigid boundary or free field): no structure FMU is needed",
        )),
    }
}
