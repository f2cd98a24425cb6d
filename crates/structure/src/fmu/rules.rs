//! The structure's parameter rules applied to a scene ([`check`], part of
//! [`StructureConfig::new`]) and the table from a parameter name of the numerics ([`Material`],
//! the mesh generators, [`MembraneParams`], [`IntegratorParams`]) to its scene key path.
//!
//! The rules themselves live in those types; this file only turns the scene into their
//! parameters (the densities and the mesh, which the configuration keeps) and their errors into
//! key paths.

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

/// Densities relative to the fluid's, `[DENSITY.0, DENSITY.1] rho_f`: solids are 1e-3
/// (aerogels) to 23 (osmium) times as dense as water, the idealised membrane of membrane_dz 64;
/// far beyond, the mass and stiffness terms of the Newmark matrix differ by more than double
/// precision resolves (its Cholesky pivots fail).
pub const DENSITY: (f64, f64) = (1e-6, 1e6);

/// Young's moduli relative to the ambient pressure, `[MODULUS.0, MODULUS.1] p_inf` (steel at
/// 1 bar is 2e6 p_inf, a soft foam 0.1 p_inf), and the largest ratio of the moduli of the layers
/// of one wall: beyond either, the static stiffness is singular to rounding.
pub const MODULUS: (f64, f64, f64) = (1e-6, 1e10, 1e9);

/// The ranges of [`DENSITY`] and [`MODULUS`] of material `name` (its density only when it has
/// one), against the fluid density `rho_f` and the ambient pressure `p_inf` (the scene's, or an
/// FMU's parameter values: [`StructureConfig::check_tunables`]).
pub(super) fn material_ranges(
    name: &str,
    m: &Material,
    has_density: bool,
    rho_f: f64,
    p_inf: f64,
) -> Result<(), StructureError> {
    if has_density && !(DENSITY.0 * rho_f..=DENSITY.1 * rho_f).contains(&m.rho) {
        return Err(StructureError::InvalidParameter {
            name: format!("{name}.rho"),
            value: m.rho,
            valid: format!(
                "within [{:e}, {:e}] `rho_f` (solids are 1e-3 to 23 times as dense as water; \
                 farther, the mass and stiffness terms of the Newmark matrix differ by more than \
                 double precision resolves)",
                DENSITY.0, DENSITY.1
            ),
        });
    }
    if !(MODULUS.0 * p_inf..=MODULUS.1 * p_inf).contains(&m.e) {
        return Err(StructureError::InvalidParameter {
            name: format!("{name}.e"),
            value: m.e,
            valid: format!(
                "within [{:e}, {:e}] `p_inf` (steel at 1 bar is 2e6 p_inf, a soft foam 0.1 \
                 p_inf; farther, the static stiffness is singular to rounding against the load)",
                MODULUS.0, MODULUS.1
            ),
        });
    }
    Ok(())
}

/// The layer (index) whose Young's modulus is more than [`MODULUS`]`.2` times the softest
/// layer's, with the valid range (`None`: the moduli of the wall's layers are within the ratio).
pub(super) fn modulus_ratio(moduli: &[f64]) -> Option<(usize, String)> {
    let soft = moduli.iter().copied().reduce(f64::min)?;
    let (i, &stiff) = moduli
        .iter()
        .enumerate()
        .max_by(|a, b| a.1.total_cmp(b.1))?;
    (stiff > MODULUS.2 * soft).then(|| {
        (
            i,
            format!(
                "at most {:e} times the softest layer's modulus {soft} (beyond, the static \
                 stiffness of the wall is singular to rounding; a stiffer layer is rigid for the \
                 model)",
                MODULUS.2
            ),
        )
    })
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

/// What [`check`] converted on its way: the density of each material and the finite-element
/// mesh, which [`StructureConfig::new`] keeps (the one generation of the mesh per configuration).
pub(super) struct Checked {
    /// The density of each material, in the scene's order (`None`: neither given nor derived).
    pub(super) densities: Vec<Option<f64>>,
    /// The mesh of `[structure.fe]` on its boundary (`None`: no such section, or one for another
    /// boundary, which the scene's own checks refuse for a finite-element run).
    pub(super) mesh: Option<crate::Mesh>,
}

/// The structure's rules over a scene with a `[structure]` section: every material, the FE mesh
/// that fits the boundary, the membrane and the time scheme, each section that is present (both
/// models' sections may be given so that `--set structure.model=...` swaps them; a swap must not
/// fail later). Part of [`StructureConfig::new`], the one conversion of a scene.
pub(super) fn check(sc: &scene::Scene, st: &scene::Structure) -> Result<Checked, scene::Violation> {
    let v = |e: StructureError| violation(&e, sc);
    let mut with_density = std::collections::BTreeMap::new();
    let mut densities = Vec::with_capacity(st.materials.len());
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
        material_ranges(name, &mat, rho.is_some(), sc.fluid.rho, sc.fluid.p_inf).map_err(|e| {
            match (&e, m.density, &st.fe) {
                // a density derived from the mass ratio and the thickness: name the thickness
                // (the usual cause, a shell too thin for its mass ratio) and the derived value
                (
                    StructureError::InvalidParameter { name: n, .. },
                    None,
                    Some(scene::Fe::SphericalShell {
                        mass_ratio: Some(mr),
                        thickness,
                        ..
                    }),
                ) if n.ends_with(".rho") => {
                    // too dense: the shell is too thin for its mass ratio; too light: the
                    // mass ratio is too small for the shell
                    let (key, other, fix) = if mat.rho > DENSITY.1 * sc.fluid.rho {
                        (
                            "thickness",
                            format!("mass_ratio = {mr}"),
                            "a thicker shell, or a smaller mass ratio",
                        )
                    } else {
                        (
                            "mass_ratio",
                            format!("thickness = {thickness}"),
                            "a larger mass ratio, or a thinner shell",
                        )
                    };
                    scene::Violation {
                        key: format!("structure.fe.{key}"),
                        valid: format!(
                            "with structure.fe.{other} it gives {name} the density \
                             M* rho_f r_max^3 / (R_s^3 - R_i^3) = {:e}, which must be within \
                             [{:e}, {:e}] fluid.rho ({fix})",
                            mat.rho, DENSITY.0, DENSITY.1
                        ),
                    }
                }
                _ => v(e),
            }
        })?;
        with_density.insert(name.as_str(), mat);
        densities.push(rho);
    }
    let undefined = |i: usize, name: &str| scene::Violation {
        key: format!("structure.fe.layers[{i}].material"),
        valid: format!("the material {name} is not defined in [structure.materials]"),
    };
    let mut mesh = None;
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
                .enumerate()
                .map(|(i, l)| {
                    Ok(Layer {
                        thickness: l.thickness,
                        n_elems: l.elements,
                        material: *with_density
                            .get(l.material.as_str())
                            .ok_or_else(|| undefined(i, &l.material))?,
                    })
                })
                .collect::<Result<_, scene::Violation>>()?;
            let moduli: Vec<f64> = ls.iter().map(|l| l.material.e).collect();
            if let Some((i, e)) = modulus_ratio(&moduli) {
                return Err(v(StructureError::InvalidParameter {
                    name: format!("layers[{i}].material.e"),
                    value: moduli[i],
                    valid: e,
                }));
            }
            MESH_BUILDS.with(|c| c.set(c.get() + 1));
            let (m, _) =
                layered_wall(*patch_radius, *radial_elements, &ls, edge_of(*edge)).map_err(v)?;
            mesh = Some(m);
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
            MESH_BUILDS.with(|c| c.set(c.get() + 1));
            let m = spherical_shell(
                *sphere_radius,
                *thickness,
                *meridional_elements,
                *thickness_elements,
            )
            .map_err(v)?;
            mesh = Some(m);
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
    Ok(Checked { densities, mesh })
}
