//! Adapter of the structure models to the FMI export layer's [`fmi2_slave::Model`] trait, used by
//! `structure_fmu` (finite elements) and `membrane_fmu` (Duncan & Zhang membrane), and by the
//! master's in-process path. The model is built from the scene in the FMU's `resources/scene.toml`;
//! scalar physical data are FMI parameters with the scene's values as start values.
//!
//! Interface (ARCHITECTURE.md section 2): inputs `p[i]` (absolute pressure at wetted node i,
//! applied as the load at the end of the step: the report's lagged pressure), outputs `vn[i]`,
//! `un[i]` (positive into the fluid, `un` total including the static preload), calculated
//! parameters `r_if[i]`, `z_if[i]`, `m_if[i]` (mass per area behind each node). Node 1 is on the
//! axis (walls) or the north pole (sphere); `*_north` diagnostics refer to node 1, `*_south` to the
//! last node (the sphere's south pole, or a wall's outer edge). Energies are of the whole body of
//! revolution (2 pi times the per-radian values). `dt_next` is 0: the implicit integrator has no
//! step preference.
#![allow(missing_docs)]

use super::{
    layered_wall, spherical_shell, EdgeCondition, FeModel, FeParams, IntegratorParams, Layer,
    Material, MembraneModel, MembraneParams, StructureSolver, StructureState, TimeScheme,
};
use fmi2_slave::{
    array_index, DefaultExperiment, InstantiateContext, Log, Model, ModelDescription, ModelError,
    StepOutcome, Value, ValueRef, VarType, Variability, Variable,
};
use std::path::Path;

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
    Fe,
    Membrane,
}

impl Kind {
    pub fn model_identifier(self) -> &'static str {
        match self {
            Kind::Fe => "bubble_structure",
            Kind::Membrane => "bubble_membrane",
        }
    }
}

const VR_P: u32 = 100_000;
const VR_VN: u32 = 200_000;
const VR_UN: u32 = 300_000;
const VR_R_IF: u32 = 400_000;
const VR_Z_IF: u32 = 500_000;
const VR_M_IF: u32 = 600_000;
const VR_SCALAR_OUT: u32 = 1000;

/// Scalar outputs, in value-reference order from `VR_SCALAR_OUT`.
const SCALAR_OUTPUTS: [(&str, &str, &str); 8] = [
    (
        "vn_north",
        "normal velocity of interface node 1 (axis / north pole), positive into the fluid",
        "1",
    ),
    (
        "un_north",
        "normal displacement of interface node 1, preload included",
        "1",
    ),
    (
        "vn_south",
        "normal velocity of the last interface node (south pole / wall edge)",
        "1",
    ),
    (
        "un_south",
        "normal displacement of the last interface node",
        "1",
    ),
    (
        "strain_energy",
        "strain energy of the whole body (2 pi x per radian)",
        "1",
    ),
    ("kinetic_energy", "kinetic energy of the whole body", "1"),
    (
        "dt_next",
        "preferred next step; 0 = no preference (implicit integrator)",
        "1",
    ),
    (
        "un_preload_north",
        "static preload displacement of node 1 under p_inf",
        "1",
    ),
];

/// A named scalar parameter and its current value.
#[derive(Debug, Clone)]
struct Param {
    name: String,
    value: f64,
    description: &'static str,
}

/// The structure FMU model.
pub struct StructureFmu {
    kind: Kind,
    scene: scene::Scene,
    params: Vec<Param>,
    n_if: usize,
    solver: Option<Solver>,
    state: Option<StructureState>,
    p_in: Vec<f64>,
    p_prev: Vec<f64>,
    r_if: Vec<f64>,
    z_if: Vec<f64>,
    m_if: Vec<f64>,
    preload_north: f64,
    t: f64,
    vn: Vec<f64>,
    un: Vec<f64>,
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

/// FMU state: the structural state plus the inputs as set.
#[derive(Debug, Clone)]
pub struct FmuState {
    t: f64,
    s: Option<StructureState>,
    p_in: Vec<f64>,
    p_prev: Vec<f64>,
}

fn err(e: impl std::fmt::Display) -> ModelError {
    ModelError::new(e.to_string())
}

/// Load `resources/scene.toml`.
pub fn scene_from_resources(resources: Option<&Path>) -> Result<scene::Scene, ModelError> {
    scene::load_resources(resources).map_err(ModelError::new)
}

fn initial_params(kind: Kind, sc: &scene::Scene) -> Result<Vec<Param>, ModelError> {
    let st = sc
        .structure
        .as_ref()
        .ok_or_else(|| ModelError::new("the scene has no [structure] section"))?;
    let mut v = vec![Param {
        name: "p_inf".into(),
        value: sc.fluid.p_inf,
        description: "ambient pressure: static preload and the pressure at rest",
    }];
    match kind {
        Kind::Fe => {
            for (name, m) in &st.materials {
                let rho = sc
                    .material_density(name)
                    .or(m.density)
                    .ok_or_else(|| ModelError::new(format!("material {name} has no density")))?;
                v.push(Param {
                    name: format!("{name}.density"),
                    value: rho,
                    description: "density",
                });
                v.push(Param {
                    name: format!("{name}.youngs_modulus"),
                    value: m.youngs_modulus,
                    description: "Young's modulus",
                });
                v.push(Param {
                    name: format!("{name}.poisson_ratio"),
                    value: m.poisson_ratio,
                    description: "Poisson's ratio",
                });
            }
        }
        Kind::Membrane => {
            let m = st.membrane.as_ref().ok_or_else(|| {
                ModelError::new("structure.model = membrane needs a [structure.membrane] section")
            })?;
            v.push(Param {
                name: "mass_per_area".into(),
                value: m.mass_per_area,
                description: "membrane mass per area m",
            });
            v.push(Param {
                name: "stiffness_per_area".into(),
                value: m.stiffness_per_area,
                description: "spring constant per area K",
            });
            v.push(Param {
                name: "tension".into(),
                value: m.tension,
                description: "membrane tension per length T",
            });
        }
    }
    if st.newmark.rho_inf.is_none() {
        v.push(Param {
            name: "newmark.beta".into(),
            value: st.newmark.beta(),
            description: "Newmark beta",
        });
        v.push(Param {
            name: "newmark.gamma".into(),
            value: st.newmark.gamma(),
            description: "Newmark gamma",
        });
    } else {
        v.push(Param {
            name: "newmark.rho_inf".into(),
            value: st.newmark.rho_inf.unwrap_or(1.0),
            description: "generalised-alpha spectral radius at infinite frequency",
        });
    }
    Ok(v)
}

fn param(params: &[Param], name: &str) -> f64 {
    params
        .iter()
        .find(|p| p.name == name)
        .map(|p| p.value)
        .unwrap_or(f64::NAN)
}

/// Build the solver of the scene with the current parameter values.
fn build(kind: Kind, sc: &scene::Scene, params: &[Param]) -> Result<Solver, ModelError> {
    let st = sc
        .structure
        .as_ref()
        .ok_or_else(|| ModelError::new("the scene has no [structure] section"))?;
    let scheme = if params.iter().any(|p| p.name == "newmark.rho_inf") {
        TimeScheme::GeneralizedAlpha {
            rho_inf: param(params, "newmark.rho_inf"),
        }
    } else {
        TimeScheme::Newmark {
            beta: param(params, "newmark.beta"),
            gamma: param(params, "newmark.gamma"),
        }
    };
    let integrator = IntegratorParams {
        scheme,
        ..IntegratorParams::default()
    };
    let material = |name: &str| -> Result<Material, ModelError> {
        Material::new(
            param(params, &format!("{name}.density")),
            param(params, &format!("{name}.youngs_modulus")),
            param(params, &format!("{name}.poisson_ratio")),
        )
        .map_err(|e| ModelError::new(format!("material {name}: {e}")))
    };
    match kind {
        Kind::Membrane => {
            let radius = match sc.boundary {
                scene::Boundary::CompliantPatch { patch_radius, .. } => patch_radius,
                _ => {
                    return Err(ModelError::new(
                        "the membrane model needs boundary.kind = compliant_patch",
                    ))
                }
            };
            let n = sc.boundary.panels();
            let m = MembraneModel::new(MembraneParams {
                radius,
                n,
                mass_per_area: param(params, "mass_per_area"),
                stiffness_per_area: param(params, "stiffness_per_area"),
                tension: param(params, "tension"),
                integrator,
            })
            .map_err(err)?;
            Ok(Solver::Membrane(Box::new(m)))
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
            let fe_params = FeParams {
                integration,
                integrator,
            };
            let (mesh, materials) = match fe {
                scene::Fe::LayeredWall {
                    radial_elements,
                    edge,
                    layers,
                    ..
                } => {
                    let radius = match sc.boundary {
                        scene::Boundary::CompliantPatch { patch_radius, .. } => patch_radius,
                        _ => {
                            return Err(ModelError::new(
                                "a layered wall needs boundary.kind = compliant_patch",
                            ))
                        }
                    };
                    let ls = layers
                        .iter()
                        .map(|l| {
                            Ok(Layer {
                                thickness: l.thickness,
                                n_elems: l.elements,
                                material: material(&l.material)?,
                            })
                        })
                        .collect::<Result<Vec<_>, ModelError>>()?;
                    let edge = match edge {
                        scene::Edge::Free => EdgeCondition::Free,
                        scene::Edge::VerticalFixed => EdgeCondition::VerticalFixed,
                        scene::Edge::Fixed => EdgeCondition::Fixed,
                    };
                    layered_wall(radius, *radial_elements, &ls, edge).map_err(err)?
                }
                scene::Fe::SphericalShell {
                    thickness,
                    meridional_elements,
                    thickness_elements,
                    material: mat,
                    ..
                } => {
                    let radius = match sc.boundary {
                        scene::Boundary::CompliantSphere { sphere_radius, .. } => sphere_radius,
                        _ => {
                            return Err(ModelError::new(
                                "a spherical shell needs boundary.kind = compliant_sphere",
                            ))
                        }
                    };
                    let mesh = spherical_shell(
                        radius,
                        *thickness,
                        *meridional_elements,
                        *thickness_elements,
                    )
                    .map_err(err)?;
                    (mesh, vec![material(mat)?])
                }
            };
            let m = FeModel::new(mesh, materials, fe_params).map_err(err)?;
            Ok(Solver::Fe(Box::new(m)))
        }
    }
}

impl StructureFmu {
    /// The variable table for a scene (what `describe` returns for `resources/scene.toml`).
    pub fn describe_scene(kind: Kind, sc: &scene::Scene) -> Result<ModelDescription, ModelError> {
        let params = initial_params(kind, sc)?;
        let solver = build(kind, sc, &params)?;
        let n = solver.get().n_interface();
        let mut vars = Vec::new();
        for (k, p) in params.iter().enumerate() {
            vars.push(
                Variable::parameter(
                    &p.name,
                    1 + k as u32,
                    Value::Real(p.value),
                    Variability::Fixed,
                )
                .with_description(p.description)
                .with_unit("1"),
            );
        }
        for i in 0..n {
            vars.push(
                Variable::input(
                    &format!("p[{}]", i + 1),
                    VR_P + i as u32,
                    Value::Real(sc.fluid.p_inf),
                )
                .with_description(
                    "absolute fluid pressure at the wetted node (load at the end of the step)",
                )
                .with_unit("1"),
            );
        }
        for i in 0..n {
            vars.push(
                Variable::output(&format!("vn[{}]", i + 1), VR_VN + i as u32, VarType::Real)
                    .with_description("normal velocity, positive into the fluid")
                    .with_unit("1"),
            );
        }
        for i in 0..n {
            vars.push(
                Variable::output(&format!("un[{}]", i + 1), VR_UN + i as u32, VarType::Real)
                    .with_description(
                        "normal displacement (preload included), positive into the fluid",
                    )
                    .with_unit("1"),
            );
        }
        for (k, (name, d, u)) in SCALAR_OUTPUTS.iter().enumerate() {
            vars.push(
                Variable::output(name, VR_SCALAR_OUT + k as u32, VarType::Real)
                    .with_description(d)
                    .with_unit(u),
            );
        }
        for (base, vr0, d) in [
            (
                "r_if",
                VR_R_IF,
                "radial coordinate of the wetted node (undisturbed)",
            ),
            (
                "z_if",
                VR_Z_IF,
                "axial coordinate of the wetted node (undisturbed)",
            ),
            ("m_if", VR_M_IF, "mass per unit area behind the wetted node"),
        ] {
            for i in 0..n {
                vars.push(
                    Variable::calculated_parameter(
                        &format!("{base}[{}]", i + 1),
                        vr0 + i as u32,
                        VarType::Real,
                    )
                    .with_description(d)
                    .with_unit("1"),
                );
            }
        }
        let (what, eq) = match kind {
            Kind::Fe => (
                "Axisymmetric linear-elastic finite elements (4-node quads, consistent mass, Newmark)",
                "M u'' + K u = R(p)",
            ),
            Kind::Membrane => (
                "Duncan & Zhang spring-backed membrane (finite differences, Newmark)",
                "m w'' + K w - T (1/r)(r w')' = -(p - p_inf)",
            ),
        };
        let d = ModelDescription {
            model_name: format!("{} ({})", kind.model_identifier(), sc.case.name),
            model_identifier: kind.model_identifier().into(),
            description: format!("{what}: {eq}; scene {}", sc.case.name),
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
            variables: vars,
        };
        d.check()?;
        Ok(d)
    }

    /// Build from a scene (the in-process path and `instantiate`).
    pub fn from_scene(kind: Kind, sc: scene::Scene) -> Result<Self, ModelError> {
        let params = initial_params(kind, &sc)?;
        let solver = build(kind, &sc, &params)?;
        let n = solver.get().n_interface();
        let (r, z) = solver.get().interface_nodes();
        let (r_if, z_if) = (r.to_vec(), z.to_vec());
        let m_if = solver.get().interface_mass_per_area();
        Ok(StructureFmu {
            kind,
            p_in: vec![sc.fluid.p_inf; n],
            p_prev: vec![sc.fluid.p_inf; n],
            scene: sc,
            params,
            n_if: n,
            solver: None,
            state: None,
            r_if,
            z_if,
            m_if,
            preload_north: 0.0,
            t: 0.0,
            vn: vec![0.0; n],
            un: vec![0.0; n],
        })
    }

    fn refresh_outputs(&mut self) {
        if let (Some(s), Some(st)) = (&self.solver, &self.state) {
            s.get().normal_velocity(st, &mut self.vn);
            s.get().normal_displacement(st, &mut self.un);
        }
    }

    fn scalar_output(&self, k: usize) -> f64 {
        let n = self.n_if;
        let energies = || match (&self.solver, &self.state) {
            (Some(s), Some(st)) => {
                let (e, k) = s.get().energies(st);
                (
                    2.0 * std::f64::consts::PI * e,
                    2.0 * std::f64::consts::PI * k,
                )
            }
            _ => (0.0, 0.0),
        };
        match k {
            0 => self.vn[0],
            1 => self.un[0],
            2 => self.vn[n - 1],
            3 => self.un[n - 1],
            4 => energies().0,
            5 => energies().1,
            6 => match (&self.solver, &self.state) {
                (Some(s), Some(st)) => s.get().dt_next(st).unwrap_or(0.0),
                _ => 0.0,
            },
            7 => self.preload_north,
            _ => f64::NAN,
        }
    }

    /// Number of interface nodes.
    pub fn n_interface(&self) -> usize {
        self.n_if
    }
}

impl Model for StructureFmu {
    type State = FmuState;
    const STATE_FORMAT_VERSION: u32 = 1;

    fn describe(resources: Option<&Path>) -> Result<ModelDescription, ModelError> {
        let sc = scene_from_resources(resources)?;
        let kind = kind_of(&sc)?;
        Self::describe_scene(kind, &sc)
    }

    fn instantiate(ctx: InstantiateContext<'_>) -> Result<Self, ModelError> {
        let sc = scene_from_resources(ctx.resources.as_deref())?;
        let kind = kind_of(&sc)?;
        Self::from_scene(kind, sc)
    }

    fn get_real(&self, vr: ValueRef) -> Result<f64, ModelError> {
        let n = self.n_if;
        if (1..=self.params.len() as u32).contains(&vr) {
            return Ok(self.params[vr as usize - 1].value);
        }
        if let Some(i) = array_index(vr, VR_P, n) {
            return Ok(self.p_in[i]);
        }
        if let Some(i) = array_index(vr, VR_VN, n) {
            return Ok(self.vn[i]);
        }
        if let Some(i) = array_index(vr, VR_UN, n) {
            return Ok(self.un[i]);
        }
        if let Some(i) = array_index(vr, VR_R_IF, n) {
            return Ok(self.r_if[i]);
        }
        if let Some(i) = array_index(vr, VR_Z_IF, n) {
            return Ok(self.z_if[i]);
        }
        if let Some(i) = array_index(vr, VR_M_IF, n) {
            return Ok(self.m_if[i]);
        }
        if let Some(k) = array_index(vr, VR_SCALAR_OUT, SCALAR_OUTPUTS.len()) {
            return Ok(self.scalar_output(k));
        }
        Err(ModelError::new(format!("no Real variable {vr}")))
    }

    fn set_real(&mut self, vr: ValueRef, value: f64) -> Result<(), ModelError> {
        if (1..=self.params.len() as u32).contains(&vr) {
            self.params[vr as usize - 1].value = value;
            return Ok(());
        }
        if let Some(i) = array_index(vr, VR_P, self.n_if) {
            self.p_in[i] = value;
            return Ok(());
        }
        Err(ModelError::new(format!("Real variable {vr} cannot be set")))
    }

    fn setup_experiment(&mut self, start: f64, _stop: Option<f64>, _tol: Option<f64>) {
        self.t = start;
    }

    fn exit_initialization_mode(&mut self, _log: &dyn Log) -> Result<(), ModelError> {
        // Parameters may have changed since instantiation: rebuild with their values.
        let mut solver = build(self.kind, &self.scene, &self.params)?;
        let p_inf = param(&self.params, "p_inf");
        let mut st = solver.get_mut().initial_state(p_inf).map_err(err)?;
        st.t = self.t;
        self.m_if = solver.get().interface_mass_per_area();
        let (r, z) = solver.get().interface_nodes();
        self.r_if = r.to_vec();
        self.z_if = z.to_vec();
        self.solver = Some(solver);
        self.state = Some(st);
        self.p_prev.clone_from(&self.p_in);
        self.refresh_outputs();
        self.preload_north = self.un[0];
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &dyn Log) -> Result<StepOutcome, ModelError> {
        let (Some(solver), Some(st)) = (self.solver.as_mut(), self.state.as_mut()) else {
            return Err(ModelError::new("not initialised"));
        };
        solver
            .get_mut()
            .step(st, h, &self.p_prev, &self.p_in)
            .map_err(err)?;
        st.t = t + h;
        self.t = t + h;
        self.p_prev.clone_from(&self.p_in);
        self.refresh_outputs();
        if let Some(bad) = self.vn.iter().chain(&self.un).find(|x| !x.is_finite()) {
            return Err(ModelError::new(format!(
                "the structural response became non-finite ({bad}) at t = {}",
                t + h
            )));
        }
        Ok(StepOutcome::Complete)
    }

    fn reset(&mut self) -> Result<(), ModelError> {
        *self = Self::from_scene(self.kind, self.scene.clone())?;
        Ok(())
    }

    fn time(&self) -> f64 {
        self.t
    }

    fn get_state(&self) -> FmuState {
        FmuState {
            t: self.t,
            s: self.state.clone(),
            p_in: self.p_in.clone(),
            p_prev: self.p_prev.clone(),
        }
    }

    fn set_state(&mut self, s: &FmuState) {
        self.t = s.t;
        self.state.clone_from(&s.s);
        self.p_in.clone_from(&s.p_in);
        self.p_prev.clone_from(&s.p_prev);
        self.refresh_outputs();
    }

    fn serialize_state(s: &FmuState) -> Vec<u8> {
        let mut w = fmi2_slave::bytes::Writer::new();
        w.f64(s.t).f64s(&s.p_in).f64s(&s.p_prev);
        let body = s.s.as_ref().map(|x| x.to_bytes()).unwrap_or_default();
        w.u64(body.len() as u64);
        w.buf.extend_from_slice(&body);
        w.finish()
    }

    fn deserialize_state(b: &[u8]) -> Result<FmuState, ModelError> {
        let mut r = fmi2_slave::bytes::Reader::new(b);
        let t = r.f64().map_err(err)?;
        let p_in = r.f64s().map_err(err)?;
        let p_prev = r.f64s().map_err(err)?;
        let n = r.u64().map_err(err)? as usize;
        let body = r.take(n).map_err(err)?;
        r.finish().map_err(err)?;
        let s = if n == 0 {
            None
        } else {
            Some(StructureState::from_bytes(body).map_err(err)?)
        };
        Ok(FmuState { t, s, p_in, p_prev })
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

/// Implement [`Model`] for a newtype around [`StructureFmu`] with a fixed [`Kind`], so that each
/// FMU crate exports a type of its own (one `export_fmu!` per type).
macro_rules! fixed_kind_model {
    ($name:ident, $kind:expr, $doc:literal) => {
        #[doc = $doc]
        pub struct $name(pub StructureFmu);

        impl Model for $name {
            type State = FmuState;
            const STATE_FORMAT_VERSION: u32 = StructureFmu::STATE_FORMAT_VERSION;

            fn describe(resources: Option<&Path>) -> Result<ModelDescription, ModelError> {
                let sc = scene_from_resources(resources)?;
                StructureFmu::describe_scene($kind, &sc)
            }
            fn instantiate(ctx: InstantiateContext<'_>) -> Result<Self, ModelError> {
                let sc = scene_from_resources(ctx.resources.as_deref())?;
                StructureFmu::from_scene($kind, sc).map($name)
            }
            fn get_real(&self, vr: ValueRef) -> Result<f64, ModelError> {
                self.0.get_real(vr)
            }
            fn set_real(&mut self, vr: ValueRef, value: f64) -> Result<(), ModelError> {
                self.0.set_real(vr, value)
            }
            fn setup_experiment(&mut self, start: f64, stop: Option<f64>, tol: Option<f64>) {
                self.0.setup_experiment(start, stop, tol)
            }
            fn exit_initialization_mode(&mut self, log: &dyn Log) -> Result<(), ModelError> {
                self.0.exit_initialization_mode(log)
            }
            fn do_step(
                &mut self,
                t: f64,
                h: f64,
                log: &dyn Log,
            ) -> Result<StepOutcome, ModelError> {
                self.0.do_step(t, h, log)
            }
            fn reset(&mut self) -> Result<(), ModelError> {
                self.0.reset()
            }
            fn time(&self) -> f64 {
                self.0.time()
            }
            fn get_state(&self) -> FmuState {
                self.0.get_state()
            }
            fn set_state(&mut self, s: &FmuState) {
                self.0.set_state(s)
            }
            fn serialize_state(s: &FmuState) -> Vec<u8> {
                StructureFmu::serialize_state(s)
            }
            fn deserialize_state(b: &[u8]) -> Result<FmuState, ModelError> {
                StructureFmu::deserialize_state(b)
            }
        }
    };
}

fixed_kind_model!(
    FeStructureFmu,
    Kind::Fe,
    "The finite-element structure FMU model (`bubble_structure`)."
);
fixed_kind_model!(
    MembraneFmu,
    Kind::Membrane,
    "The spring-backed membrane FMU model (`bubble_membrane`)."
);
