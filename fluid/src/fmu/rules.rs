//! The fluid's parameter rules applied to a scene: [`check_scene`] and the table from a
//! [`FluidParams`] field (or the adapter's Froude number) to its scene key path.
//!
//! The rules themselves are [`FluidParams::validate`] and [`Tunables::validate`]; this file only
//! turns a scene into those parameters (the FMU's start values) and their errors into key paths.

use super::*;
use crate::error::FluidError;

/// The scene key path of a parameter field, on a scene with the boundary `b` (the boundary's
/// radius and panel count have one field each in [`Boundary`] and a key per kind in the scene).
pub fn scene_key(field: &str, b: &scene::Boundary) -> &'static str {
    use scene::Boundary as B;
    match field {
        "rho" => "fluid.rho",
        "p_inf" => "fluid.p_inf",
        "gas.p_g0" => "gas.p_g0",
        "gas.gamma" => "gas.gamma",
        "gas.p_v" => "gas.p_v",
        "gravity" | "froude" => "gravity.froude",
        "r0" => "bubble.r0",
        "z0" => "bubble.z0",
        "r_max" => "bubble.r_max",
        "start" => "bubble.start",
        "bubble_panels" => "bubble.panels",
        "boundary.radius" => match b {
            B::RigidWall { .. } => "boundary.wall_radius",
            B::RigidSphere { .. } | B::CompliantSphere { .. } => "boundary.sphere_radius",
            B::CompliantPatch { .. } => "boundary.patch_radius",
            B::FreeField {} => "boundary",
        },
        "boundary.panels" => match b {
            B::RigidWall { .. } => "boundary.wall_panels",
            B::RigidSphere { .. } | B::CompliantSphere { .. } => "boundary.sphere_panels",
            B::CompliantPatch { .. } => "boundary.patch_panels",
            B::FreeField {} => "boundary",
        },
        "dphi_max" => "numerics.dphi_max",
        "dt_max" => "numerics.dt_max",
        "tolerance" => "numerics.tolerance",
        "dt_min_ratio" => "numerics.dt_min_ratio",
        "smoothing_interval" => "numerics.smoothing_interval",
        "sphere_smoothing" => "numerics.sphere_smoothing",
        "r_eq_end" => "numerics.r_eq_end",
        "threads" => "numerics.threads",
        "quadrature_tol" => "numerics.quadrature_tol",
        "surface" => "numerics.surface",
        "tangential" => "numerics.tangential",
        "ode_tol" => "numerics.ode_tol",
        "model" => "fluid.model",
        _ => "fluid",
    }
}

/// A fluid error as a scene violation at the key path of its field.
pub fn violation(e: &FluidError, sc: &scene::Scene) -> scene::Violation {
    match e {
        FluidError::InvalidParameter { field, valid, .. } => {
            scene::Violation::mapped(field, valid, |f| scene_key(f, &sc.boundary).to_owned())
        }
        other => scene::Violation {
            key: "fluid".into(),
            valid: other.to_string(),
        },
    }
}

/// The fluid's rules over a scene: its start values through the adapter's parameter check (the
/// Froude number, then [`FluidParams::validate`]). Values the file gives but the run does not
/// use are checked too (the paneled wall's radius and panels under the image model, the Froude
/// number of gravity switched off), so that a `--set` of the model or of `gravity.enabled` cannot
/// turn a checked scene into a failing one.
pub fn check_scene(sc: &scene::Scene) -> Result<(), scene::Violation> {
    let mut t = start_values(sc);
    if t.froude.is_none() {
        t.froude = sc.gravity.as_ref().and_then(|g| g.froude);
    }
    t.validate().map_err(|e| violation(&e, sc))?;
    if let scene::Boundary::RigidWall {
        wall_model: scene::WallModel::Image,
        wall_radius,
        wall_panels,
    } = sc.boundary
    {
        t.params.boundary = Boundary::RigidWall {
            model: WallModel::Panels {
                radius: wall_radius,
                panels: wall_panels,
            },
        };
        t.validate().map_err(|e| violation(&e, sc))?;
    }
    Ok(())
}
