//! `[structure]`: the model, the FE mesh, materials, the membrane and the time integration.

use super::*;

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
    /// How the ambient pressure reaches the structure at t = 0: `"static"` (default: the static
    /// preload, at rest) or `"sudden"` (undeformed at t = 0, the load applied at once, so the
    /// structure swings about its preload; finite elements only). Written into the effective
    /// scene only when sudden, so that the scenes of static runs are those from before the key.
    #[serde(default, skip_serializing_if = "Preload::is_static")]
    pub preload: Preload,
}

/// `structure.preload`: the structure's start under the ambient pressure.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Preload {
    /// Statically preloaded and at rest (default).
    #[default]
    Static,
    /// Undeformed and at rest at t = 0 with the full ambient load: the report's start read as a
    /// suddenly applied pressure.
    Sudden,
}

impl Preload {
    /// The default (not written into the effective scene).
    pub fn is_static(&self) -> bool {
        *self == Preload::Static
    }
}

/// Element integration rule (docs/PHYSICS.md, "The structure": full 2x2 Gauss locks for nu -> 0.5).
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
    /// heave (the axis nodes may move vertically, docs/PHYSICS.md, "The structure" for the static
    /// preload).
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
