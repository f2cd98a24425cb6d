//! The typed scene: one struct per TOML section.
//!
//! Every struct rejects unknown keys (`deny_unknown_fields`). Physical data (densities, pressures, radii,
//! moduli) have no defaults: PHYSICS.md section 1 asks that no unit value is ever assumed silently.
//! Discretisation and numerics keys have the defaults named in their doc comments (applied by serde, so
//! a key left out of the file and the same key written with its default give the same `Scene`).
//!
//! Conventions (PHYSICS.md sections 2 and 4): axisymmetric about z, z points up, a flat wall is the plane
//! z = 0 with the fluid above it, a sphere of radius `R_s` is centred at z = -R_s (its north pole at the
//! origin), the bubble centre is at (r, z) = (0, Z0).

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

/// A whole scene file.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Scene {
    /// `[case]`: name and description.
    pub case: Case,
    /// `[fluid]`: the liquid.
    pub fluid: Fluid,
    /// `[bubble]`: initial bubble.
    pub bubble: Bubble,
    /// `[gas]`: bubble contents.
    pub gas: Gas,
    /// `[gravity]`: absent section = no gravity.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gravity: Option<Gravity>,
    /// `[boundary]`: what else the fluid sees besides the bubble.
    pub boundary: Boundary,
    /// `[structure]`: required for a compliant boundary, forbidden for the others.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub structure: Option<Structure>,
    /// `[numerics]`: bubble time stepping (all keys defaulted).
    #[serde(default)]
    pub numerics: Numerics,
    /// `[time]`: run length (all keys defaulted).
    #[serde(default)]
    pub time: Time,
    /// `[coupling]`: co-simulation scheme (all keys defaulted; ignored without a structure).
    #[serde(default)]
    pub coupling: Coupling,
    /// `[output]`: what a run writes (all keys defaulted).
    #[serde(default)]
    pub output: Output,
}

/// `[case]`
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Case {
    /// Short identifier, used for output names (required).
    pub name: String,
    /// What the case reproduces (default: empty).
    #[serde(default)]
    pub description: String,
}

/// `[fluid]`: both keys required.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fluid {
    /// Liquid density `rho_f` (> 0).
    pub rho: f64,
    /// Ambient pressure at the depth of the bubble centre `P_inf` (> 0).
    pub p_inf: f64,
}

/// How the bubble starts (PHYSICS.md section 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Start {
    /// Spherical at `r0`, with the radial velocity of the energy integral (Eq. 9, corrected): the bubble
    /// is growing and will reach `r_max`.
    Energy,
    /// Spherical at `r0`, at rest (`phi = 0`).
    Rest,
}

/// `[bubble]`
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Bubble {
    /// Initial radius `R0` (> 0, at most `r_max`).
    pub r0: f64,
    /// Initial height of the centre `Z0` above the wall plane / the sphere's north pole.
    pub z0: f64,
    /// Maximum radius `Rmax`, the length scale (> 0). The gas data should make the bubble reach it; the
    /// Froude number and `mass_ratio` are defined with it.
    pub r_max: f64,
    /// `"energy"` or `"rest"` (required).
    pub start: Start,
    /// Panels on the bubble meridian, north pole to south pole (default 30, at least 4).
    #[serde(default = "d_bubble_panels")]
    pub panels: usize,
}

/// `[gas]`, tagged by `model` (PHYSICS.md section 2, Eq. 3).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "model", rename_all = "snake_case", deny_unknown_fields)]
pub enum Gas {
    /// `P_g = p_g0 (V0/V)^gamma`.
    Polytropic {
        /// Initial gas pressure `P_g0` (> 0).
        p_g0: f64,
        /// Polytropic exponent (> 1; 1.25 for explosion products).
        gamma: f64,
    },
    /// Constant vapour pressure `P_g = p_v`; `dP = p_inf - p_v` drives the collapse.
    Vapour {
        /// Vapour pressure (>= 0, < `fluid.p_inf`).
        p_v: f64,
    },
}

/// `[gravity]`: PHYSICS.md section 2, `Fr = p_inf / (rho g r_max)`; g acts in -z, so buoyancy lifts the
/// bubble. Only the bubble's dynamic condition sees gravity: the hydrostatic variation of the pressure
/// along a structure is not applied (uniform preload `p_inf`, PHYSICS.md section 5).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Gravity {
    /// Default `true`: a `[gravity]` section means gravity on, so `--set gravity.froude=100` alone turns it
    /// on; `enabled = false` keeps the section (and its Froude number) but switches gravity off.
    #[serde(default = "d_true")]
    pub enabled: bool,
    /// Froude number `Fr = d / Rmax` (> 0); required when `enabled`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub froude: Option<f64>,
}

/// How a flat rigid wall enters the integral equation (PHYSICS.md section 4).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum WallModel {
    /// Image source, exact, no wall panels (default).
    #[default]
    Image,
    /// Panels out to `wall_radius`, as in the report (to reproduce it and measure the truncation).
    Panels,
}

/// `[boundary]`, tagged by `kind`. Each kind accepts only its own keys.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "kind", rename_all = "snake_case", deny_unknown_fields)]
pub enum Boundary {
    /// Bubble panels only.
    FreeField {},
    /// Flat rigid wall z = 0.
    RigidWall {
        /// Default `"image"`.
        #[serde(default)]
        wall_model: WallModel,
        /// Outer radius of the paneled wall (`wall_model = "panels"`; default 100, > 0).
        #[serde(default = "d_wall_radius")]
        wall_radius: f64,
        /// Panels of increasing length on the wall (`wall_model = "panels"`; default 40, >= 1).
        #[serde(default = "d_wall_panels")]
        wall_panels: usize,
    },
    /// Rigid sphere of radius `sphere_radius` centred at z = -sphere_radius.
    RigidSphere {
        /// Sphere radius `R_s` (> 0, required).
        sphere_radius: f64,
        /// Equal panels from north to south pole (default 60, >= 1).
        #[serde(default = "d_sphere_panels")]
        sphere_panels: usize,
    },
    /// Compliant disc r < `patch_radius` in a flat rigid wall z = 0 (image Green's function plus patch
    /// panels). Needs `[structure]` with `model = "fe"` (`mesh = "layered_wall"`) or `"membrane"`.
    CompliantPatch {
        /// Patch radius `R_c` (> 0, required).
        patch_radius: f64,
        /// Equal panels on the patch (default 20, >= 1).
        #[serde(default = "d_patch_panels")]
        patch_panels: usize,
    },
    /// Compliant spherical shell; outer (wetted) radius `sphere_radius`, centred at z = -sphere_radius.
    /// Needs `[structure]` with `model = "fe"`, `mesh = "spherical_shell"`.
    CompliantSphere {
        /// Outer radius `R_s` (> 0, required).
        sphere_radius: f64,
        /// Equal panels from north to south pole (default 60, >= 1).
        #[serde(default = "d_sphere_panels")]
        sphere_panels: usize,
    },
}

/// A participant of the co-simulation (one FMU each, ARCHITECTURE.md section 1).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Participant {
    /// The boundary-element bubble model (always present).
    Fluid,
    /// The axisymmetric finite-element structure.
    FeStructure,
    /// The spring-backed membrane structure.
    Membrane,
}

impl Participant {
    /// Short name, as used in the summary.
    pub fn name(self) -> &'static str {
        match self {
            Participant::Fluid => "fluid",
            Participant::FeStructure => "structure",
            Participant::Membrane => "membrane",
        }
    }
}

/// Which structure model a compliant boundary uses.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StructureModel {
    /// Axisymmetric finite elements, `[structure.fe]`.
    Fe,
    /// Duncan & Zhang spring-backed membrane, `[structure.membrane]` (compliant_patch only).
    Membrane,
}

/// `[structure]`. Both `fe` and `membrane` may be present (so `--set structure.model=...` swaps them);
/// the one named by `model` is required.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Structure {
    /// `"fe"` or `"membrane"` (required).
    pub model: StructureModel,
    /// `[structure.fe]`: the finite-element mesh.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub fe: Option<Fe>,
    /// `[structure.materials.NAME]`: materials referenced by name from `fe`.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub materials: BTreeMap<String, Material>,
    /// `[structure.membrane]`: the spring-backed membrane.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub membrane: Option<Membrane>,
    /// `[structure.newmark]`: time integration of the FE model (defaulted).
    #[serde(default)]
    pub newmark: Newmark,
}

/// Element integration rule (PHYSICS.md section 6: full 2x2 Gauss locks for nu -> 0.5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Integration {
    /// 2x2 Gauss, as in the report (default).
    #[default]
    Full,
    /// Selective reduced integration of the volumetric part.
    Selective,
    /// B-bar (mean dilatation).
    Bbar,
}

/// Constraint on the outer edge r = `patch_radius` of a layered wall.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Edge {
    /// No constraint.
    Free,
    /// `u_z = 0` on the edge, `u_r` free (the report's membrane: "constrained from moving vertically").
    VerticalFixed,
    /// `u_r = u_z = 0` on the edge.
    Fixed,
}

/// `[structure.fe]`, tagged by `mesh`. Nodes on the axis always have `u_r = 0`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(tag = "mesh", rename_all = "snake_case", deny_unknown_fields)]
pub enum Fe {
    /// Flat layered disc under the patch, r in [0, `boundary.patch_radius`], wetted face z = 0, layers
    /// stacked downward in the order listed; the base (bottom face) is fixed.
    LayeredWall {
        /// Default `"full"`.
        #[serde(default)]
        integration: Integration,
        /// Elements along r (>= 1).
        radial_elements: usize,
        /// Outer edge constraint.
        edge: Edge,
        /// `[[structure.fe.layers]]`, from the wetted face down (at least one).
        layers: Vec<Layer>,
    },
    /// Spherical shell, outer radius `boundary.sphere_radius`, inner `R_i = R_s - thickness`; free in
    /// heave (the axis nodes may move vertically, PHYSICS.md section 6 for the static preload).
    SphericalShell {
        /// Default `"full"`.
        #[serde(default)]
        integration: Integration,
        /// Wall thickness `t_s` (> 0, < `sphere_radius`).
        thickness: f64,
        /// Elements from north to south pole (>= 1).
        meridional_elements: usize,
        /// Elements through the thickness (default 1).
        #[serde(default = "d_one")]
        thickness_elements: usize,
        /// Name of a `[structure.materials.NAME]`.
        material: String,
        /// Mass ratio `M* = rho_s (R_s^3 - R_i^3) / (rho_f Rmax^3)`: gives the density instead of
        /// `material.density` (exactly one of the two). See [`crate::Scene::material_density`].
        #[serde(default, skip_serializing_if = "Option::is_none")]
        mass_ratio: Option<f64>,
    },
}

/// One layer of a layered wall.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Layer {
    /// Thickness (> 0).
    pub thickness: f64,
    /// Elements through the thickness (>= 1).
    pub elements: usize,
    /// Name of a `[structure.materials.NAME]` (its density is required).
    pub material: String,
}

/// `[structure.materials.NAME]`: linear isotropic elastic.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Material {
    /// Density (> 0). Optional only for a spherical shell that gives `mass_ratio` instead.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub density: Option<f64>,
    /// Young's modulus (> 0).
    pub youngs_modulus: f64,
    /// Poisson's ratio, in (-1, 0.5).
    pub poisson_ratio: f64,
}

/// `[structure.membrane]`: Duncan & Zhang spring-backed membrane over the patch (dimensional values;
/// `M* = m / (rho_f Rmax)`, `K* = K Rmax / dP`, `T* = T / (Rmax dP)` when all scales are 1).
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Membrane {
    /// Mass per unit area `m` (> 0).
    pub mass_per_area: f64,
    /// Spring constant per unit area `K` (>= 0).
    pub stiffness_per_area: f64,
    /// Tension per unit length `T` at the rim (>= 0, default 0).
    #[serde(default)]
    pub tension: f64,
}

/// `[structure.newmark]`. Without `rho_inf`: Newmark with `beta` (default 0.25) and `gamma` (default
/// 0.5), the average-acceleration rule. With `rho_inf` in [0, 1]: generalised-alpha (Chung & Hulbert),
/// whose `beta` and `gamma` follow from `rho_inf`, so they must not be given as well.
#[derive(Debug, Clone, PartialEq, Default, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Newmark {
    /// Newmark beta, in (0, 0.5] (default 0.25; use [`Newmark::beta`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub beta: Option<f64>,
    /// Newmark gamma, in [0.5, 1] (default 0.5; use [`Newmark::gamma`]).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub gamma: Option<f64>,
    /// Spectral radius at infinite frequency for generalised-alpha, in [0, 1] (default: none, plain
    /// Newmark).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub rho_inf: Option<f64>,
}

impl Newmark {
    /// Beta of plain Newmark (no `rho_inf`): given, else 0.25. With `rho_inf`, the structure's
    /// `IntegratorParams::coefficients` derives beta and gamma (the one place of that formula).
    pub fn beta(&self) -> f64 {
        self.beta.unwrap_or(0.25)
    }
    /// Gamma of plain Newmark (no `rho_inf`): given, else 0.5.
    pub fn gamma(&self) -> f64 {
        self.gamma.unwrap_or(0.5)
    }
}

/// Tangential derivative on the bubble (PHYSICS.md section 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Tangential {
    /// Central differences in arc length, as in the report (default).
    #[default]
    Central,
    /// Cubic spline in arc length.
    Spline,
}

/// Structure pressure from the fluid (PHYSICS.md section 5).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Pressure {
    /// Eq. 18 corrected: backward difference of phi in time (default).
    #[default]
    Difference,
    /// Solve the integral equation for dphi/dt each step.
    DphidtSolve,
}

/// `[numerics]`: all defaulted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Numerics {
    /// `dPhi_max` of the step rule `dt = dPhi_max / (1 + q_max^2/2)` (default 0.01, > 0).
    #[serde(default = "d_001")]
    pub dphi_max: f64,
    /// Largest step (default 0.01, > 0).
    #[serde(default = "d_001")]
    pub dt_max: f64,
    /// Smallest step is `dt_max / dt_min_ratio` (default 200, >= 1).
    #[serde(default = "d_200")]
    pub dt_min_ratio: f64,
    /// Default `"central"`.
    #[serde(default)]
    pub tangential: Tangential,
    /// Five-point smoothing every this many steps, 0 = off (default 0).
    #[serde(default)]
    pub smoothing_interval: u32,
    /// Arc-length remeshing of the bubble each step (default false).
    #[serde(default)]
    pub remesh: bool,
    /// Default `"difference"`.
    #[serde(default)]
    pub pressure: Pressure,
    /// `"limited"` (default): the report's rule plus the fluid model's two extra limits (rate of
    /// Dphi/Dt, growth by 1.25 per step from dt_min); `"report"`: the report's rule alone.
    #[serde(default)]
    pub step_rule: StepRule,
    /// Threads of one boundary-element assembly, 0 = the process's pool size (the cores, or
    /// `BUBBLE_COSIM_THREADS`; default 0). Results do not depend on it (docs/FMI_HOSTS.md).
    #[serde(default)]
    pub threads: u32,
    /// Target error of the regular panel rules, relative (default 1e-10, within [1e-10, 1e-4]):
    /// the rule's order falls with the distance to the panel so that its error model stays below
    /// this (fluid::kernel).
    #[serde(default = "d_quadrature_tol")]
    pub quadrature_tol: f64,
}

fn d_quadrature_tol() -> f64 {
    1e-10
}

/// The fluid's step rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StepRule {
    /// The report's rule with the extra limits of the fluid model.
    #[default]
    Limited,
    /// `dt = dPhi_max / (1 + q_max^2/2)` clamped to `[dt_min, dt_max]`, as in the report.
    Report,
}

impl Default for Numerics {
    fn default() -> Self {
        Numerics {
            dphi_max: d_001(),
            dt_max: d_001(),
            dt_min_ratio: d_200(),
            tangential: Tangential::default(),
            smoothing_interval: 0,
            remesh: false,
            pressure: Pressure::default(),
            step_rule: StepRule::default(),
            threads: 0,
            quadrature_tol: d_quadrature_tol(),
        }
    }
}

impl Numerics {
    /// Smallest step `dt_max / dt_min_ratio`.
    pub fn dt_min(&self) -> f64 {
        self.dt_max / self.dt_min_ratio
    }
}

/// `[time]`: all defaulted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Time {
    /// End time if the collapse has not ended the run before (default 3.0, > 0).
    #[serde(default = "d_t_end")]
    pub t_end: f64,
    /// Step limit (default 100000, >= 1).
    #[serde(default = "d_max_steps")]
    pub max_steps: u64,
}

impl Default for Time {
    fn default() -> Self {
        Time {
            t_end: d_t_end(),
            max_steps: d_max_steps(),
        }
    }
}

/// Coupling scheme of the master (ARCHITECTURE.md section 3).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Scheme {
    /// Staggered Gauss-Seidel, structure first with the pressure lagged one step: the report's
    /// scheme (ARCHITECTURE.md section 4), the default.
    #[default]
    SerialExplicit,
    /// Staggered Gauss-Seidel, fluid first with the structure velocity of the last step.
    SerialExplicitFluidFirst,
    /// Jacobi: both participants step from the same old interface data.
    ParallelExplicit,
    /// Iterated Gauss-Seidel with rollback.
    SerialImplicit,
    /// Iterated Jacobi with rollback.
    ParallelImplicit,
}

impl Scheme {
    /// True for the iterated schemes.
    pub fn is_implicit(self) -> bool {
        matches!(self, Scheme::SerialImplicit | Scheme::ParallelImplicit)
    }
}

/// Acceleration of implicit coupling iterations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Acceleration {
    /// Plain fixed-point iteration (default).
    #[default]
    None,
    /// Constant under-relaxation by `relaxation`.
    Constant,
    /// Aitken dynamic relaxation, starting from `relaxation`.
    Aitken,
    /// Interface quasi-Newton, inverse least squares (`reuse`, `filter`).
    IqnIls,
}

/// Convergence measure of implicit coupling.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// `|x_k+1 - x_k| / |x_k+1|` (default).
    #[default]
    Relative,
    /// `|x_k+1 - x_k|`.
    Absolute,
    /// Residual relative to the first residual of the step.
    ResidualRelative,
}

/// `[coupling]`: all defaulted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Coupling {
    /// Default `"serial_explicit"`.
    #[serde(default)]
    pub scheme: Scheme,
    /// Default `"none"` for the explicit schemes (anything else needs an implicit scheme) and
    /// `"iqn_ils"` for the implicit ones (plain iteration diverges on the strongly coupled
    /// cases, measured).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acceleration: Option<Acceleration>,
    /// Relaxation factor (constant) or first factor (Aitken, IQN-ILS first iteration), in (0, 1]
    /// (default 0.5).
    #[serde(default = "d_half")]
    pub relaxation: f64,
    /// Convergence tolerance (default 1e-6, > 0).
    #[serde(default = "d_tol")]
    pub tolerance: f64,
    /// Default `"relative"`.
    #[serde(default)]
    pub measure: Measure,
    /// Default 1, >= 1.
    #[serde(default = "d_one_u32")]
    pub min_iterations: u32,
    /// Default 50, >= `min_iterations`.
    #[serde(default = "d_max_it")]
    pub max_iterations: u32,
    /// IQN-ILS: previous time steps whose columns are reused (default 8).
    #[serde(default = "d_reuse")]
    pub reuse: u32,
    /// IQN-ILS: QR filter threshold, relative (default 1e-3, >= 0): a column whose part orthogonal
    /// to the newer ones is below `filter` times its norm is dropped. 1e-8 let nearly dependent
    /// reused columns blow up the elastic-tube benchmark (docs/COUPLING.md).
    #[serde(default = "d_filter")]
    pub filter: f64,
    /// Order of the prediction of an input not yet computed for the step (the lagged input of the
    /// explicit schemes, the first guess of the implicit ones): 0 = the value at t_i, 1 = linear
    /// extrapolation from t_{i-1} and t_i (default 0).
    #[serde(default)]
    pub extrapolation: u8,
    /// Order of the interpolation over the step of an input computed for it (the second
    /// participant of a serial scheme, the iterates of the implicit ones): 0 = the new value held,
    /// 1 = linear from the value at t_i to the new value. A participant with input derivatives
    /// gets the value at t_i and the slope; one without gets the value at t_{i+1} of the polynomial
    /// (both structure integrators sample their load at the step end). Default: 1 for the serial
    /// explicit schemes (the report's), 0 for the implicit ones.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interpolation: Option<u8>,
    /// Interface field whose residual decides convergence of the implicit schemes: `"velocity"`,
    /// `"pressure"` or `"both"`. Default: velocity for serial_implicit (the iterated unknown),
    /// both for parallel_implicit (each field is iterated; one alone can pass by coincidence).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub field: Option<ConvergenceField>,
}

/// The interface field(s) an implicit scheme's convergence measure looks at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ConvergenceField {
    /// The structure's normal velocity on the fluid nodes (the iterated unknown of the serial
    /// scheme).
    #[default]
    Velocity,
    /// The fluid's interface pressure.
    Pressure,
    /// Both, each by the measure.
    Both,
}

impl Coupling {
    /// The acceleration in effect (the scheme's default unless set).
    pub fn acceleration_in_effect(&self) -> Acceleration {
        self.acceleration.unwrap_or(if self.scheme.is_implicit() {
            Acceleration::IqnIls
        } else {
            Acceleration::None
        })
    }

    /// The convergence field in effect (the scheme's default unless set).
    pub fn convergence_field(&self) -> ConvergenceField {
        self.field.unwrap_or(match self.scheme {
            Scheme::ParallelImplicit => ConvergenceField::Both,
            _ => ConvergenceField::Velocity,
        })
    }

    /// The interpolation order in effect (the scheme's default unless set).
    pub fn interpolation_order(&self) -> u8 {
        self.interpolation.unwrap_or(match self.scheme {
            Scheme::SerialExplicit | Scheme::SerialExplicitFluidFirst => 1,
            _ => 0,
        })
    }
}

impl Default for Coupling {
    fn default() -> Self {
        Coupling {
            scheme: Scheme::default(),
            acceleration: None,
            relaxation: d_half(),
            tolerance: d_tol(),
            measure: Measure::default(),
            min_iterations: 1,
            max_iterations: d_max_it(),
            reuse: d_reuse(),
            filter: d_filter(),
            extrapolation: 0,
            interpolation: None,
            field: None,
        }
    }
}

/// `[output]`: all defaulted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    /// Times at which bubble profiles are written, ascending, >= 0 (default none).
    #[serde(default)]
    pub profile_times: Vec<f64>,
    /// Write plots (default true).
    #[serde(default = "d_true")]
    pub plots: bool,
    /// Write every n-th step to the history (default 1, >= 1).
    #[serde(default = "d_one_u32")]
    pub every: u32,
}

impl Default for Output {
    fn default() -> Self {
        Output {
            profile_times: Vec::new(),
            plots: true,
            every: 1,
        }
    }
}

fn d_bubble_panels() -> usize {
    30
}
fn d_wall_radius() -> f64 {
    100.0
}
fn d_wall_panels() -> usize {
    40
}
fn d_sphere_panels() -> usize {
    60
}
fn d_patch_panels() -> usize {
    20
}
fn d_one() -> usize {
    1
}
fn d_one_u32() -> u32 {
    1
}
fn d_true() -> bool {
    true
}
fn d_001() -> f64 {
    0.01
}
fn d_200() -> f64 {
    200.0
}
fn d_t_end() -> f64 {
    3.0
}
fn d_max_steps() -> u64 {
    100_000
}
fn d_half() -> f64 {
    0.5
}
fn d_tol() -> f64 {
    1e-6
}
fn d_max_it() -> u32 {
    50
}
fn d_reuse() -> u32 {
    8
}
fn d_filter() -> f64 {
    1e-3
}
