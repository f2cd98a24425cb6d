//! The fluid's parameter rules applied to a scene ([`check`], part of [`FluidConfig::new`]) and
//! the table from a [`FluidParams`] field (or the adapter's Froude number) to its scene key path.
//!
//! The rules themselves are [`FluidParams::validate`] and [`Tunables::validate`]; this file only
//! turns a scene into those parameters (the FMU's start values) and their errors into key paths.

use super::*;
use crate::error::FluidError;

/// The scene key path of a parameter field, on a scene with the boundary `b`: a [`Param`]'s
/// from its `params!` row, the other fields' from [`FIELDS`] (the boundary's radius and panel
/// count have one field each in [`Boundary`] and a key per kind in the scene). `None` for a name
/// that is no field of the fluid (a test checks that every field the rules report has a key).
pub fn scene_key(field: &str, b: &scene::Boundary) -> Option<&'static str> {
    use scene::Boundary as B;
    if let Some(p) = Param::of_field(field) {
        return Some(p.scene_key());
    }
    let per_kind = |wall, sphere, patch| match b {
        B::RigidWall { .. } => wall,
        B::RigidSphere { .. } | B::CompliantSphere { .. } => sphere,
        B::CompliantPatch { .. } => patch,
        B::FreeField {} => "boundary",
    };
    match field {
        "boundary.radius" => Some(per_kind(
            "boundary.wall_radius",
            "boundary.sphere_radius",
            "boundary.patch_radius",
        )),
        "boundary.panels" => Some(per_kind(
            "boundary.wall_panels",
            "boundary.sphere_panels",
            "boundary.patch_panels",
        )),
        _ => FIELDS.iter().find(|(f, _)| *f == field).map(|&(_, k)| k),
    }
}

/// The [`FluidParams`] fields that are no FMI parameter ([`Param`]) with their scene key paths.
pub const FIELDS: &[(&str, &str)] = &[
    ("gravity", "gravity.froude"),
    ("start", "bubble.start"),
    ("bubble_panels", "bubble.panels"),
    ("smoothing_interval", "numerics.smoothing_interval"),
    ("sphere_smoothing", "numerics.sphere_smoothing"),
    ("r_eq_end", "numerics.r_eq_end"),
    ("threads", "numerics.threads"),
    ("quadrature_tol", "numerics.quadrature_tol"),
    ("surface", "numerics.surface"),
    ("tangential", "numerics.tangential"),
    ("ode_tol", "numerics.ode_tol"),
    ("model", "fluid.model"),
];

/// A fluid error as a scene violation at the key path of its field. Other fields named in the
/// message (in backticks) become key paths too; a name that is no field stays as written, and a
/// field without a key (none, by the test) is named in the message of the `fluid` table.
pub fn violation(e: &FluidError, sc: &scene::Scene) -> scene::Violation {
    let b = &sc.boundary;
    match e {
        FluidError::InvalidParameter { field, valid, .. } => match scene_key(field, b) {
            Some(_) => scene::Violation::mapped(field, valid, |f| {
                scene_key(f, b).map_or_else(|| format!("`{f}`"), str::to_owned)
            }),
            None => scene::Violation {
                key: "fluid".into(),
                valid: format!("{e} (the fluid parameter `{field}` has no scene key)"),
            },
        },
        other => scene::Violation {
            key: "fluid".into(),
            valid: other.to_string(),
        },
    }
}

/// The fluid's rules over the start values `t` of scene `sc` (the Froude number, then
/// [`FluidParams::validate`]). Values the file gives but the run does not use are checked too
/// (the paneled wall's radius and panels under the image model, the Froude number of gravity
/// switched off), so that a `--set` of the model or of `gravity.enabled` cannot turn a checked
/// scene into a failing one. Part of [`FluidConfig::new`], the one conversion of a scene.
pub(super) fn check(start: &Tunables, sc: &scene::Scene) -> Result<(), scene::Violation> {
    let mut t = start.clone();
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
