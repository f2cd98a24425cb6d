//! Adapter of the structure models to the FMI export layer's [`fmi2_slave::Model`] trait, used by
//! `structure_fmu` (finite elements) and `membrane_fmu` (Duncan & Zhang membrane), and by the
//! master's in-process path. The scene (the FMU's `resources/scene.toml`, or the master's
//! validated scene) is read once into a [`StructureConfig`]; scalar physical data are FMI
//! parameters with the scene's values as start values.
//!
//! Interface (ARCHITECTURE.md section 2): inputs `p[i]` (absolute pressure at wetted node i,
//! applied as the load at the end of the step: the report's lagged pressure), outputs `vn[i]`,
//! `un[i]` (positive into the fluid, `un` total including the static preload), calculated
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
    layered_wall, spherical_shell, EdgeCondition, FeModel, FeParams, IntegratorParams, Layer,
    Material, MembraneModel, MembraneParams, StructureSolver, StructureState, TimeScheme,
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
pub struct FeKind;
/// Marker of the membrane.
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

fmi2_slave::outputs! {
    /// The scalar Real outputs, in value-reference order from 1000 (the typed diagnostics the
    /// master records: [`StructureOutput::ALL`] is the one name table).
    pub enum StructureOutput {
        /// normal velocity of interface node 1 (axis / north pole), positive into the fluid
        VnNorth,
        /// normal displacement of interface node 1, preload included
        UnNorth,
        /// normal velocity of the last interface node (south pole / wall edge)
        VnSouth,
        /// normal displacement of the last interface node
        UnSouth,
        /// strain energy of the whole body (2 pi x per radian)
        StrainEnergy,
        /// kinetic energy of the whole body
        KineticEnergy,
        /// always 0: the implicit Newmark integrator has no step preference
        DtNext,
        /// static preload displacement of node 1 under p_inf
        UnPreloadNorth,
    }
}

/// The scalar parameters; material parameters carry the index into the scene's material list.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Param {
    /// `p_inf`: ambient pressure (static preload).
    PInf,
    /// `NAME.density` of material k.
    Density(usize),
    /// `NAME.youngs_modulus` of material k.
    Youngs(usize),
    /// `NAME.poisson_ratio` of material k.
    Poisson(usize),
    /// `mass_per_area` of the membrane.
    MassPerArea,
    /// `stiffness_per_area` of the membrane.
    StiffnessPerArea,
    /// `tension` of the membrane.
    Tension,
    /// `newmark.beta`.
    Beta,
    /// `newmark.gamma`.
    Gamma,
    /// `newmark.rho_inf` (generalised-alpha).
    RhoInf,
}

/// Keys of the structure's variable table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Var {
    /// A scalar parameter.
    Param(Param),
    /// Inputs `p[i]`.
    P,
    /// Outputs `vn[i]`.
    Vn,
    /// Outputs `un[i]`.
    Un,
    /// A scalar output.
    Out(StructureOutput),
    /// Calculated parameters `r_if[i]`.
    RIf,
    /// Calculated parameters `z_if[i]`.
    ZIf,
    /// Calculated parameters `m_if[i]`.
    MIf,
}

/// What can be set before initialisation.
#[derive(Debug, Clone, PartialEq)]
struct Tunables {
    p_inf: f64,
    /// (density, Young's modulus, Poisson's ratio) of each material, in the scene's order.
    materials: Vec<[f64; 3]>,
    /// Membrane mass per area, stiffness per area, tension (the membrane only).
    membrane: Option<[f64; 3]>,
    scheme: TimeScheme,
}

impl Tunables {
    fn slot(&mut self, p: Param) -> Option<&mut f64> {
        Some(match (p, &mut self.scheme) {
            (Param::PInf, _) => &mut self.p_inf,
            (Param::Density(k), _) => &mut self.materials.get_mut(k)?[0],
            (Param::Youngs(k), _) => &mut self.materials.get_mut(k)?[1],
            (Param::Poisson(k), _) => &mut self.materials.get_mut(k)?[2],
            (Param::MassPerArea, _) => &mut self.membrane.as_mut()?[0],
            (Param::StiffnessPerArea, _) => &mut self.membrane.as_mut()?[1],
            (Param::Tension, _) => &mut self.membrane.as_mut()?[2],
            (Param::Beta, TimeScheme::Newmark { beta, .. }) => beta,
            (Param::Gamma, TimeScheme::Newmark { gamma, .. }) => gamma,
            (Param::RhoInf, TimeScheme::GeneralizedAlpha { rho_inf }) => rho_inf,
            _ => return None,
        })
    }

    fn get(&self, p: Param) -> Option<f64> {
        self.clone().slot(p).map(|x| *x)
    }
}

/// The body geometry and discretisation, validated against the scene's boundary.
#[derive(Debug, Clone)]
enum Geometry {
    Membrane {
        radius: f64,
        n: usize,
    },
    LayeredWall {
        radius: f64,
        radial_elements: usize,
        edge: EdgeCondition,
        /// (thickness, elements, material index)
        layers: Vec<(f64, usize, usize)>,
        integration: super::Integration,
    },
    SphericalShell {
        radius: f64,
        thickness: f64,
        meridional_elements: usize,
        thickness_elements: usize,
        material: usize,
        integration: super::Integration,
    },
}

thread_local! {
    static SOLVER_BUILDS: Cell<usize> = const { Cell::new(0) };
}

/// Debug counter: how many solvers (assembled FE models or membranes) the adapter has built on
/// this thread (a test checks that a run builds each model once).
pub fn solver_builds() -> usize {
    SOLVER_BUILDS.with(Cell::get)
}

enum Solver {
    Fe(Box<FeModel>),
    Membrane(Box<MembraneModel>),
}

impl Solver {
    fn get(&self) -> &dyn StructureSolver {
        match self {
            Solver::Fe(m) => m.as_ref(),
            Solver::Membrane(m) => m.as_ref(),
        }
    }
    fn get_mut(&mut self) -> &mut dyn StructureSolver {
        match self {
            Solver::Fe(m) => m.as_mut(),
            Solver::Membrane(m) => m.as_mut(),
        }
    }
}

fn err(e: impl std::fmt::Display) -> ModelError {
    ModelError::new(e.to_string())
}

/// Load `resources/scene.toml`.
pub fn scene_from_resources(resources: Option<&Path>) -> Result<scene::Scene, ModelError> {
    scene::load_resources(resources).map_err(ModelError::new)
}

/// The validated configuration of one structure FMU: geometry, start values, the interface node
/// count and the variable table. Read once from the scene; instances share it.
#[derive(Debug)]
pub struct StructureConfig<K> {
    kind: Kind,
    marker: PhantomData<fn() -> K>,
    material_names: Vec<String>,
    geometry: Geometry,
    start: Tunables,
    n_if: usize,
    table: Table<Var>,
    description: ModelDescription,
}

impl<K: StructureKind> StructureConfig<K> {
    /// Validate the scene's structure data for the kind `K` and declare the variables.
    pub fn new(sc: &scene::Scene) -> Result<Self, ModelError> {
        let kind = K::KIND;
        let st = sc
            .structure
            .as_ref()
            .ok_or_else(|| ModelError::new("the scene has no [structure] section"))?;
        let material_names: Vec<String> = st.materials.keys().cloned().collect();
        let mut materials = Vec::new();
        for (name, m) in st.materials.iter().filter(|_| kind == Kind::Fe) {
            let rho = sc
                .material_density(name)
                .or(m.density)
                .ok_or_else(|| ModelError::new(format!("material {name} has no density")))?;
            materials.push([rho, m.youngs_modulus, m.poisson_ratio]);
        }
        let index = |name: &str| {
            material_names
                .iter()
                .position(|n| n == name)
                .ok_or_else(|| ModelError::new(format!("material {name}: not defined")))
        };
        let (membrane, geometry) = match kind {
            Kind::Membrane => {
                let m = st.membrane.as_ref().ok_or_else(|| {
                    ModelError::new(
                        "structure.model = membrane needs a [structure.membrane] section",
                    )
                })?;
                let radius = match sc.boundary {
                    scene::Boundary::CompliantPatch { patch_radius, .. } => patch_radius,
                    _ => {
                        return Err(ModelError::new(
                            "the membrane model needs boundary.kind = compliant_patch",
                        ))
                    }
                };
                let g = Geometry::Membrane {
                    radius,
                    n: sc.boundary.panels(),
                };
                (Some([m.mass_per_area, m.stiffness_per_area, m.tension]), g)
            }
            Kind::Fe => {
                let fe = st.fe.as_ref().ok_or_else(|| {
                    ModelError::new("structure.model = fe needs a [structure.fe] section")
                })?;
                let integration = match fe.integration() {
                    scene::Integration::Full => super::Integration::Full,
                    scene::Integration::Selective => super::Integration::SelectiveReduced,
                    scene::Integration::Bbar => super::Integration::BBar,
                };
                let g = match (fe, &sc.boundary) {
                    (
                        scene::Fe::LayeredWall {
                            radial_elements,
                            edge,
                            layers,
                            ..
                        },
                        scene::Boundary::CompliantPatch { patch_radius, .. },
                    ) => Geometry::LayeredWall {
                        radius: *patch_radius,
                        radial_elements: *radial_elements,
                        edge: match edge {
                            scene::Edge::Free => EdgeCondition::Free,
                            scene::Edge::VerticalFixed => EdgeCondition::VerticalFixed,
                            scene::Edge::Fixed => EdgeCondition::Fixed,
                        },
                        layers: layers
                            .iter()
                            .map(|l| Ok((l.thickness, l.elements, index(&l.material)?)))
                            .collect::<Result<_, ModelError>>()?,
                        integration,
                    },
                    (scene::Fe::LayeredWall { .. }, _) => {
                        return Err(ModelError::new(
                            "a layered wall needs boundary.kind = compliant_patch",
                        ))
                    }
                    (
                        scene::Fe::SphericalShell {
                            thickness,
                            meridional_elements,
                            thickness_elements,
                            material,
                            ..
                        },
                        scene::Boundary::CompliantSphere { sphere_radius, .. },
                    ) => Geometry::SphericalShell {
                        radius: *sphere_radius,
                        thickness: *thickness,
                        meridional_elements: *meridional_elements,
                        thickness_elements: *thickness_elements,
                        material: index(material)?,
                        integration,
                    },
                    (scene::Fe::SphericalShell { .. }, _) => {
                        return Err(ModelError::new(
                            "a spherical shell needs boundary.kind = compliant_sphere",
                        ))
                    }
                };
                (None, g)
            }
        };
        let scheme = match st.newmark.rho_inf {
            None => TimeScheme::Newmark {
                beta: st.newmark.beta(),
                gamma: st.newmark.gamma(),
            },
            Some(rho_inf) => TimeScheme::GeneralizedAlpha { rho_inf },
        };
        let start = Tunables {
            p_inf: sc.fluid.p_inf,
            materials,
            membrane,
            scheme,
        };
        let n_if = match &geometry {
            Geometry::Membrane { n, .. } => n + 1,
            // The mesh generators are cheap (no assembly): the node count without a model.
            g => mesh(g, &start, &material_names)?.0.wetted.len(),
        };
        let mut cfg = StructureConfig {
            kind,
            marker: PhantomData,
            material_names,
            geometry,
            start,
            n_if,
            table: Table::new(Some("1")),
            description: ModelDescription {
                model_name: format!("{} ({})", kind.model_identifier(), sc.case.name),
                model_identifier: kind.model_identifier().into(),
                description: String::new(),
                generation_tool: format!("bubble-cosim {}", env!("CARGO_PKG_VERSION")),
                version: env!("CARGO_PKG_VERSION").into(),
                can_interpolate_inputs: false,
                log_categories: vec![("logStructure".into(), "Structure model messages".into())],
                default_experiment: DefaultExperiment {
                    start_time: 0.0,
                    stop_time: sc.time.t_end,
                    step_size: sc.numerics.dt_max,
                    tolerance: None,
                },
                variables: Vec::new(),
            },
        };
        cfg.declare(sc);
        Ok(cfg)
    }

    fn declare(&mut self, sc: &scene::Scene) {
        let (n, t) = (self.n_if, &mut self.table);
        let mut params = vec![(
            Param::PInf,
            "p_inf".to_owned(),
            "ambient pressure: static preload and the pressure at rest",
        )];
        match self.kind {
            Kind::Fe => {
                for (k, name) in self.material_names.iter().enumerate() {
                    params.push((Param::Density(k), format!("{name}.density"), "density"));
                    params.push((
                        Param::Youngs(k),
                        format!("{name}.youngs_modulus"),
                        "Young's modulus",
                    ));
                    params.push((
                        Param::Poisson(k),
                        format!("{name}.poisson_ratio"),
                        "Poisson's ratio",
                    ));
                }
            }
            Kind::Membrane => params.extend([
                (
                    Param::MassPerArea,
                    "mass_per_area".into(),
                    "membrane mass per area m",
                ),
                (
                    Param::StiffnessPerArea,
                    "stiffness_per_area".into(),
                    "spring constant per area K",
                ),
                (
                    Param::Tension,
                    "tension".into(),
                    "membrane tension per length T",
                ),
            ]),
        }
        params.extend([
            (Param::Beta, "newmark.beta".into(), "Newmark beta"),
            (Param::Gamma, "newmark.gamma".into(), "Newmark gamma"),
            (
                Param::RhoInf,
                "newmark.rho_inf".into(),
                "generalised-alpha spectral radius at infinite frequency",
            ),
        ]);
        let mut vr = 0;
        for (p, name, desc) in params {
            if let Some(x) = self.start.get(p) {
                vr += 1;
                t.parameter(Var::Param(p), &name, vr, x, desc);
            }
        }
        t.input_array(
            Var::P,
            "p",
            100_000,
            n,
            sc.fluid.p_inf,
            "absolute fluid pressure at the wetted node (load at the end of the step)",
        );
        t.output_array(
            Var::Vn,
            "vn",
            200_000,
            n,
            "normal velocity, positive into the fluid",
        );
        t.output_array(
            Var::Un,
            "un",
            300_000,
            n,
            "normal displacement (preload included), positive into the fluid",
        );
        StructureOutput::declare(t, 1000, Var::Out);
        t.calculated_array(
            Var::RIf,
            "r_if",
            400_000,
            n,
            "radial coordinate of the wetted node (undisturbed)",
        );
        t.calculated_array(
            Var::ZIf,
            "z_if",
            500_000,
            n,
            "axial coordinate of the wetted node (undisturbed)",
        );
        t.calculated_array(
            Var::MIf,
            "m_if",
            600_000,
            n,
            "mass per unit area behind the wetted node",
        );
        let (what, eq) = match self.kind {
            Kind::Fe => (
                "Axisymmetric linear-elastic finite elements (4-node quads, consistent mass, Newmark)",
                "M u'' + K u = R(p)",
            ),
            Kind::Membrane => (
                "Duncan & Zhang spring-backed membrane (finite differences, Newmark)",
                "m w'' + K w - T (1/r)(r w')' = -(p - p_inf)",
            ),
        };
        self.description.description = format!("{what}: {eq}; scene {}", sc.case.name);
        self.description.variables = t.variables();
    }

    /// Build the solver with the parameter values `tun` (the one place a model is assembled).
    fn build(&self, tun: &Tunables) -> Result<Solver, ModelError> {
        SOLVER_BUILDS.with(|c| c.set(c.get() + 1));
        let integrator = IntegratorParams {
            scheme: tun.scheme,
            ..IntegratorParams::default()
        };
        match &self.geometry {
            &Geometry::Membrane { radius, n } => {
                let [mass_per_area, stiffness_per_area, tension] = tun
                    .membrane
                    .ok_or_else(|| ModelError::new("no membrane data"))?;
                let m = MembraneModel::new(MembraneParams {
                    radius,
                    n,
                    mass_per_area,
                    stiffness_per_area,
                    tension,
                    integrator,
                })
                .map_err(err)?;
                Ok(Solver::Membrane(Box::new(m)))
            }
            g => {
                let (mesh, materials, integration) = mesh(g, tun, &self.material_names)?;
                let fe_params = FeParams {
                    integration,
                    integrator,
                };
                let m = FeModel::new(mesh, materials, fe_params).map_err(err)?;
                Ok(Solver::Fe(Box::new(m)))
            }
        }
    }
}

/// The FE mesh of a geometry with the materials of `tun`.
fn mesh(
    g: &Geometry,
    tun: &Tunables,
    names: &[String],
) -> Result<(super::Mesh, Vec<Material>, super::Integration), ModelError> {
    let material = |k: usize| -> Result<Material, ModelError> {
        let [rho, e, nu] = tun.materials[k];
        Material::new(rho, e, nu)
            .map_err(|e| ModelError::new(format!("material {}: {e}", names[k])))
    };
    match g {
        Geometry::LayeredWall {
            radius,
            radial_elements,
            edge,
            layers,
            integration,
        } => {
            let ls = layers
                .iter()
                .map(|&(thickness, n_elems, k)| {
                    Ok(Layer {
                        thickness,
                        n_elems,
                        material: material(k)?,
                    })
                })
                .collect::<Result<Vec<_>, ModelError>>()?;
            let (mesh, materials) =
                layered_wall(*radius, *radial_elements, &ls, *edge).map_err(err)?;
            Ok((mesh, materials, *integration))
        }
        Geometry::SphericalShell {
            radius,
            thickness,
            meridional_elements,
            thickness_elements,
            material: k,
            integration,
        } => {
            let mesh = spherical_shell(
                *radius,
                *thickness,
                *meridional_elements,
                *thickness_elements,
            )
            .map_err(err)?;
            Ok((mesh, vec![material(*k)?], *integration))
        }
        Geometry::Membrane { .. } => Err(ModelError::new("the membrane has no FE mesh")),
    }
}

/// The variable table of a scene's structure FMU of `kind` (what `describe` returns).
pub fn describe_scene(kind: Kind, sc: &scene::Scene) -> Result<ModelDescription, ModelError> {
    Ok(match kind {
        Kind::Fe => StructureConfig::<FeKind>::new(sc)?.description,
        Kind::Membrane => StructureConfig::<MembraneKind>::new(sc)?.description,
    })
}

/// Configure from an already validated scene and build an instance of kind `K` (the in-process
/// path): the description and the model of one configuration.
pub fn from_scene<K: StructureKind>(
    sc: &scene::Scene,
) -> Result<(ModelDescription, Fmu<StructureAdapter<K>>), ModelError> {
    Fmu::from_config(StructureConfig::<K>::new(sc)?)
}

impl<K: StructureKind> Config for StructureConfig<K> {
    type Key = Var;
    fn declared(&self) -> (&Table<Var>, &ModelDescription) {
        (&self.table, &self.description)
    }
}

/// The structure model of kind `K` behind the FMU interface (the model-specific part of
/// [`FeStructureFmu`] and [`MembraneFmu`]).
pub struct StructureAdapter<K> {
    cfg: Arc<StructureConfig<K>>,
    tun: Tunables,
    /// The parameter values the solver was built with.
    built_with: Tunables,
    solver: Solver,
    st: FmuState,
    initialised: bool,
    r_if: Vec<f64>,
    z_if: Vec<f64>,
    m_if: Vec<f64>,
    preload_north: f64,
    vn: Vec<f64>,
    un: Vec<f64>,
}

/// FMU state: the structural state plus the inputs as set.
#[derive(Debug, Clone)]
pub struct FmuState {
    t: f64,
    s: Option<StructureState>,
    p_in: Vec<f64>,
    p_prev: Vec<f64>,
}

impl AdapterState for FmuState {
    fn time(&self) -> f64 {
        self.t
    }
}

impl Encode for FmuState {
    fn encode(&self, w: &mut Writer) {
        w.f64(self.t).put(&self.p_in).put(&self.p_prev);
        match &self.s {
            None => w.u8(0),
            Some(s) => w.u8(1).f64(s.t).put(&s.u).put(&s.v).put(&s.a),
        };
    }
}

impl Decode for FmuState {
    fn decode(r: &mut Reader<'_>) -> Result<Self, String> {
        let t = r.f64()?;
        let (p_in, p_prev) = (r.get()?, r.get()?);
        let s = match r.u8()? {
            0 => None,
            1 => Some(StructureState {
                t: r.f64()?,
                u: r.get()?,
                v: r.get()?,
                a: r.get()?,
            }),
            b => return Err(format!("bad structure state tag {b}")),
        };
        Ok(FmuState { t, s, p_in, p_prev })
    }
}

impl<K: StructureKind> StructureAdapter<K> {
    fn take_interface(&mut self) {
        let s = self.solver.get();
        let (r, z) = s.interface_nodes();
        self.r_if = r.to_vec();
        self.z_if = z.to_vec();
        self.m_if = s.interface_mass_per_area();
    }

    fn refresh_outputs(&mut self) {
        if let Some(st) = &self.st.s {
            self.solver.get().normal_velocity(st, &mut self.vn);
            self.solver.get().normal_displacement(st, &mut self.un);
        }
    }

    fn scalar_output(&self, o: StructureOutput) -> f64 {
        let n = self.cfg.n_if;
        let energies = || match &self.st.s {
            Some(st) => {
                let (e, k) = self.solver.get().energies(st);
                (
                    2.0 * std::f64::consts::PI * e,
                    2.0 * std::f64::consts::PI * k,
                )
            }
            None => (0.0, 0.0),
        };
        match o {
            StructureOutput::VnNorth => self.vn[0],
            StructureOutput::UnNorth => self.un[0],
            StructureOutput::VnSouth => self.vn[n - 1],
            StructureOutput::UnSouth => self.un[n - 1],
            StructureOutput::StrainEnergy => energies().0,
            StructureOutput::KineticEnergy => energies().1,
            StructureOutput::DtNext => match &self.st.s {
                Some(st) => self.solver.get().dt_next(st).unwrap_or(0.0),
                None => 0.0,
            },
            StructureOutput::UnPreloadNorth => self.preload_north,
        }
    }

    /// Number of interface nodes.
    pub fn n_interface(&self) -> usize {
        self.cfg.n_if
    }
}

impl<K: StructureKind> Adapter for StructureAdapter<K> {
    const STATE_FORMAT_VERSION: u32 = 2;
    const IDENTIFIER: &'static str = K::IDENTIFIER;
    type State = FmuState;
    type Config = StructureConfig<K>;

    fn restore(&mut self, s: &FmuState) {
        self.st.clone_from(s);
        self.refresh_outputs();
    }

    fn state(&self) -> &FmuState {
        &self.st
    }

    fn configure(resources: Option<&Path>) -> Result<StructureConfig<K>, ModelError> {
        StructureConfig::new(&scene_from_resources(resources)?)
    }

    /// A new instance; builds the solver from the start values.
    fn new(cfg: &Arc<StructureConfig<K>>) -> Result<Self, ModelError> {
        let tun = cfg.start.clone();
        let solver = cfg.build(&tun)?;
        let n = cfg.n_if;
        let p_inf = tun.p_inf;
        let mut fmu = StructureAdapter {
            built_with: tun.clone(),
            tun,
            solver,
            st: FmuState {
                t: 0.0,
                s: None,
                p_in: vec![p_inf; n],
                p_prev: vec![p_inf; n],
            },
            initialised: false,
            r_if: Vec::new(),
            z_if: Vec::new(),
            m_if: Vec::new(),
            preload_north: 0.0,
            vn: vec![0.0; n],
            un: vec![0.0; n],
            cfg: cfg.clone(),
        };
        fmu.take_interface();
        Ok(fmu)
    }

    fn real(&self, key: Var, i: usize) -> Option<f64> {
        Some(match key {
            Var::Param(p) => self.tun.get(p)?,
            Var::P => self.st.p_in[i],
            Var::Vn => self.vn[i],
            Var::Un => self.un[i],
            Var::Out(o) => self.scalar_output(o),
            Var::RIf => self.r_if[i],
            Var::ZIf => self.z_if[i],
            Var::MIf => self.m_if[i],
        })
    }

    fn set_real(&mut self, key: Var, i: usize, value: f64) -> Result<bool, ModelError> {
        let slot = match key {
            Var::Param(p) => self.tun.slot(p),
            Var::P => Some(&mut self.st.p_in[i]),
            _ => None,
        };
        Ok(slot.map(|x| *x = value).is_some())
    }

    fn start_at(&mut self, start: f64) {
        self.st.t = start;
    }

    fn initialise(&mut self, _log: &dyn Log) -> Result<(), ModelError> {
        // Parameters set since instantiation: rebuild with their values (only then).
        if self.tun != self.built_with || self.initialised {
            self.solver = self.cfg.build(&self.tun)?;
            self.built_with = self.tun.clone();
            self.take_interface();
        }
        self.initialised = true;
        let mut st = self
            .solver
            .get_mut()
            .initial_state(self.tun.p_inf)
            .map_err(err)?;
        st.t = self.st.t;
        self.st.s = Some(st);
        self.st.p_prev.clone_from(&self.st.p_in);
        self.refresh_outputs();
        self.preload_north = self.un[0];
        Ok(())
    }

    fn step(&mut self, t: f64, h: f64, _log: &dyn Log) -> Result<StepOutcome, ModelError> {
        let Some(st) = self.st.s.as_mut() else {
            return Err(ModelError::new("not initialised"));
        };
        self.solver
            .get_mut()
            .step(st, h, &self.st.p_prev, &self.st.p_in)
            .map_err(err)?;
        st.t = t + h;
        self.st.t = t + h;
        self.st.p_prev.clone_from(&self.st.p_in);
        self.refresh_outputs();
        if let Some(bad) = self.vn.iter().chain(&self.un).find(|x| !x.is_finite()) {
            return Err(ModelError::new(format!(
                "the structural response became non-finite ({bad}) at t = {}",
                t + h
            )));
        }
        Ok(StepOutcome::Complete)
    }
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

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_slave::{Model, NullLog};

    fn scene(name: &str) -> scene::Scene {
        let path = format!("{}/../scenes/{name}.toml", env!("CARGO_MANIFEST_DIR"));
        scene::load(path).unwrap()
    }

    #[test]
    fn the_solver_is_built_once_unless_a_parameter_changes() {
        let sc = scene("shima_composite");
        let b0 = solver_builds();
        let (desc, mut m) = from_scene::<FeKind>(&sc).unwrap();
        assert_eq!(
            solver_builds() - b0,
            1,
            "describe and instantiate build once"
        );
        m.exit_initialization_mode(&NullLog).unwrap();
        m.do_step(0.0, 1e-3, &NullLog).unwrap();
        assert_eq!(solver_builds() - b0, 1, "initialisation reuses the solver");
        let dt_next = 1000 + StructureOutput::DtNext.index() as u32;
        assert_eq!(
            m.get_real(dt_next).unwrap(),
            0.0,
            "dt_next is documented as always 0"
        );
        let (_, mut m2) = from_scene::<FeKind>(&sc).unwrap();
        let vr = desc
            .variables
            .iter()
            .find(|v| v.name.ends_with(".density"))
            .unwrap()
            .vr;
        m2.set_real(vr, 2.0 * m2.get_real(vr).unwrap()).unwrap();
        m2.exit_initialization_mode(&NullLog).unwrap();
        assert_eq!(solver_builds() - b0, 3, "a changed parameter rebuilds");
    }

    #[test]
    fn states_of_another_model_or_corrupted_ones_are_refused() {
        let (_, mut m) = from_scene::<MembraneKind>(&scene("membrane_dz")).unwrap();
        m.exit_initialization_mode(&NullLog).unwrap();
        m.do_step(0.0, 1e-3, &NullLog).unwrap();
        let b = MembraneFmu::serialize_state(&m.get_state());
        let back = MembraneFmu::deserialize_state(&b).unwrap();
        assert_eq!(MembraneFmu::serialize_state(&back), b);
        let e = FeStructureFmu::deserialize_state(&b).unwrap_err();
        assert!(e.message.contains("bubble_membrane"), "{e}");
        let mut bad = b.clone();
        *bad.last_mut().unwrap() ^= 4;
        assert!(MembraneFmu::deserialize_state(&bad).is_err());
    }
}
