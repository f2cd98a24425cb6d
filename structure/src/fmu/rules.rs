//! The structure's parameter rules applied to a scene: [`check_scene`] and the table from a
//! parameter name of the numerics ([`Material`], the mesh generators, [`MembraneParams`],
//! [`IntegratorParams`]) to its scene key path.
//!
//! The rules themselves live in those types; this file only turns the scene into their
//! parameters (the same conversions as [`StructureConfig::new`]) and their errors into key paths.

use super::*;
use crate::error::StructureError;

/// The density of material `name`: its own, or for the spherical shell's material with a mass
/// ratio, `M* rho_f r_max^3 / (R_s^3 - R_i^3)` by [`sphere_density_for_m_star`] (the one place of
/// that formula and its rules). `None` for a material without density that nothing derives one for.
pub(super) fn density(sc: &scene::Scene, name: &str) -> Result<Option<f64>, StructureError> {
    let Some(st) = &sc.structure else {
        return Ok(None);
    };
    let Some(m) = st.materials.get(name) else {
        return Ok(None);
    };
    if m.density.is_some() {
        return Ok(m.density);
    }
    match (&st.fe, &sc.boundary) {
        (
            Some(scene::Fe::SphericalShell {
                material,
                mass_ratio: Some(mr),
                thickness,
                ..
            }),
            scene::Boundary::CompliantSphere { sphere_radius, .. },
        ) if material == name => sphere_density_for_m_star(
            *mr,
            *sphere_radius,
            *thickness,
            sc.fluid.rho,
            sc.bubble.r_max,
        )
        .map(Some),
        _ => Ok(None),
    }
}

/// The time scheme of `[structure.newmark]`.
pub(super) fn scheme_of(nm: &scene::Newmark) -> TimeScheme {
    match nm.rho_inf {
        None => TimeScheme::Newmark {
            beta: nm.beta(),
            gamma: nm.gamma(),
        },
        Some(rho_inf) => TimeScheme::GeneralizedAlpha { rho_inf },
    }
}

/// The edge condition of a layered wall.
pub(super) fn edge_of(e: scene::Edge) -> EdgeCondition {
    match e {
        scene::Edge::Free => EdgeCondition::Free,
        scene::Edge::VerticalFixed => EdgeCondition::VerticalFixed,
        scene::Edge::Fixed => EdgeCondition::Fixed,
    }
}

/// The scene key path of a parameter name as the structure's numerics report it (`NAME.rho`,
/// `layers[1].thickness`, `n_meridional`, `beta` ...), on the scene `sc`.
pub fn scene_key(name: &str, sc: &scene::Scene) -> String {
    let Some(st) = &sc.structure else {
        return "structure".into();
    };
    let material = |mat: &str, what: &str| -> String {
        let derived = st.materials.get(mat).is_some_and(|m| m.density.is_none());
        match what {
            "rho" if derived => "structure.fe.mass_ratio".into(),
            "rho" => format!("structure.materials.{mat}.density"),
            "e" => format!("structure.materials.{mat}.youngs_modulus"),
            "nu" => format!("structure.materials.{mat}.poisson_ratio"),
            _ => format!("structure.materials.{mat}"),
        }
    };
    let fixed = match name {
        "p_inf" => "fluid.p_inf",
        "rho_f" => "fluid.rho",
        "r_max" => "bubble.r_max",
        "radius" => "boundary.patch_radius",
        "n" => "boundary.patch_panels",
        "outer_radius" => "boundary.sphere_radius",
        "n_radial" => "structure.fe.radial_elements",
        "layers" => "structure.fe.layers",
        "thickness" => "structure.fe.thickness",
        "n_meridional" => "structure.fe.meridional_elements",
        "n_thickness" => "structure.fe.thickness_elements",
        "m_star" => "structure.fe.mass_ratio",
        "mass_per_area" | "stiffness_per_area" | "tension" => {
            return format!("structure.membrane.{name}")
        }
        "beta" | "gamma" | "rho_inf" => return format!("structure.newmark.{name}"),
        _ => "",
    };
    if !fixed.is_empty() {
        return fixed.into();
    }
    if let Some(rest) = name.strip_prefix("layers[") {
        if let Some((i, tail)) = rest.split_once("].") {
            let layer = i.parse::<usize>().ok().and_then(|i| match &st.fe {
                Some(scene::Fe::LayeredWall { layers, .. }) => layers.get(i),
                _ => None,
            });
            return match (tail, layer) {
                ("thickness", _) => format!("structure.fe.layers[{i}].thickness"),
                ("n_elems", _) => format!("structure.fe.layers[{i}].elements"),
                (t, Some(l)) if t.starts_with("material.") => {
                    material(&l.material, &t["material.".len()..])
                }
                _ => format!("structure.fe.layers[{i}]"),
            };
        }
    }
    match name.rsplit_once('.') {
        Some((mat, what)) if st.materials.contains_key(mat) => material(mat, what),
        _ => "structure".into(),
    }
}

/// A structure error as a scene violation at the key path of its parameter.
pub fn violation(e: &StructureError, sc: &scene::Scene) -> scene::Violation {
    match e {
        StructureError::InvalidParameter { name, valid, .. } => {
            scene::Violation::mapped(name, &format!("must be {valid}"), |f| scene_key(f, sc))
        }
        StructureError::InvalidMesh(m) => scene::Violation {
            key: "structure.fe".into(),
            valid: m.clone(),
        },
        other => scene::Violation {
            key: "structure".into(),
            valid: other.to_string(),
        },
    }
}

/// The structure's rules over a scene: every material, the FE mesh that fits the boundary, the
/// membrane and the time scheme, each section that is present (both models' sections may be
/// given so that `--set structure.model=...` swaps them; a swap must not fail later). A scene
/// without structure has nothing to check.
pub fn check_scene(sc: &scene::Scene) -> Result<(), scene::Violation> {
    let Some(st) = &sc.structure else {
        return Ok(());
    };
    let v = |e: StructureError| violation(&e, sc);
    let mut with_density = std::collections::BTreeMap::new();
    for (name, m) in &st.materials {
        let rho = density(sc, name).map_err(v)?;
        let mat = Material {
            rho: rho.unwrap_or(1.0),
            e: m.youngs_modulus,
            nu: m.poisson_ratio,
        };
        match rho {
            Some(_) => mat.validate(name),
            None => mat.validate_elastic(name),
        }
        .map_err(v)?;
        with_density.insert(name.as_str(), mat);
    }
    match (&st.fe, &sc.boundary) {
        (
            Some(scene::Fe::LayeredWall {
                radial_elements,
                edge,
                layers,
                ..
            }),
            scene::Boundary::CompliantPatch { patch_radius, .. },
        ) => {
            let ls: Vec<Layer> = layers
                .iter()
                .filter_map(|l| {
                    Some(Layer {
                        thickness: l.thickness,
                        n_elems: l.elements,
                        material: *with_density.get(l.material.as_str())?,
                    })
                })
                .collect();
            layered_wall(*patch_radius, *radial_elements, &ls, edge_of(*edge)).map_err(v)?;
        }
        (
            Some(scene::Fe::SphericalShell {
                thickness,
                meridional_elements,
                thickness_elements,
                ..
            }),
            scene::Boundary::CompliantSphere { sphere_radius, .. },
        ) => {
            spherical_shell(
                *sphere_radius,
                *thickness,
                *meridional_elements,
                *thickness_elements,
            )
            .map_err(v)?;
        }
        _ => {}
    }
    if let Some(m) = &st.membrane {
        // The membrane lies on a patch; on another boundary only its own values are checked.
        let (radius, n) = match sc.boundary {
            scene::Boundary::CompliantPatch {
                patch_radius,
                patch_panels,
            } => (patch_radius, patch_panels),
            _ => {
                let d = MembraneParams::default();
                (d.radius, d.n)
            }
        };
        MembraneParams {
            radius,
            n,
            mass_per_area: m.mass_per_area,
            stiffness_per_area: m.stiffness_per_area,
            tension: m.tension,
            integrator: IntegratorParams::default(),
        }
        .validate()
        .map_err(v)?;
    }
    IntegratorParams {
        scheme: scheme_of(&st.newmark),
        ..IntegratorParams::default()
    }
    .coefficients()
    .map_err(v)?;
    Ok(())
}
