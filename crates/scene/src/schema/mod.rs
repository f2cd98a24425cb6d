//! The typed scene: one struct per TOML section.
//!
//! Every struct rejects unknown keys (`deny_unknown_fields`). Physical data (densities, pressures, radii,
//! moduli) have no defaults: docs/PHYSICS.md, "Units and scales" asks that no unit value is ever
//! assumed silently. Discretisation and numerics keys have the defaults named in their doc comments
//! (applied by serde, so a key left out of the file and the same key written with its default give
//! the same `Scene`).
//!
//! Conventions (docs/PHYSICS.md, "Conventions" and "Boundaries"): axisymmetric about z, z points
//! up, a flat wall is the plane z = 0 with the fluid above it, a sphere of radius `R_s` is centred
//! at z = -R_s (its north pole at the origin), the bubble centre is at (r, z) = (0, Z0).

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

/// `[fluid]`: `rho` and `p_inf` required.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Fluid {
    /// Liquid density `rho_f` (> 0).
    pub rho: f64,
    /// Ambient pressure at the depth of the bubble centre `P_inf` (> 0).
    pub p_inf: f64,
    /// The bubble model (default `"boundary_element"`; docs/SPHERICAL.md for `"spherical"`;
    /// written into the effective scene only when not the default).
    #[serde(default, skip_serializing_if = "FluidKind::is_boundary_element")]
    pub model: FluidKind,
}

/// Which fluid model a run uses (`fluid.model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum FluidKind {
    /// The axisymmetric boundary-element bubble (default).
    #[default]
    BoundaryElement,
    /// A spherical bubble with translation: Rayleigh-Plesset, images, the structure's panels
    /// alone (docs/SPHERICAL.md).
    Spherical,
}

impl FluidKind {
    fn is_boundary_element(&self) -> bool {
        *self == FluidKind::BoundaryElement
    }
}

/// How the bubble starts (docs/PHYSICS.md, "Initial state").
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

/// `[gas]`, tagged by `model` (docs/PHYSICS.md, "Gas pressure", Eq. 3).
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

/// `[gravity]`: docs/PHYSICS.md, "Dynamic and kinematic conditions", `Fr = p_inf / (rho g r_max)`;
/// g acts in -z, so buoyancy lifts the bubble. Only the bubble's dynamic condition sees gravity:
/// the hydrostatic variation of the pressure along a structure is not applied (uniform preload
/// `p_inf`, docs/PHYSICS.md, "Interface pressure").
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

/// How a flat rigid wall enters the integral equation (docs/PHYSICS.md, "Boundaries").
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

/// A participant of the co-simulation (one FMU each, docs/ARCHITECTURE.md, "The FMU contract").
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

mod run;
mod structure;

pub use run::*;
pub use structure::*;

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
fn d_t_end() -> f64 {
    3.0
}
fn d_max_steps() -> u64 {
    100_000
}
fn d_half() -> f64 {
    0.5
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
