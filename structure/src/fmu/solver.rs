//! The solver of either kind behind one interface, and the FE mesh of a geometry.

use super::*;

pub(super) enum Solver {
    Fe(Box<FeModel>),
    Membrane(Box<MembraneModel>),
}

impl Solver {
    pub(super) fn get(&self) -> &dyn StructureSolver {
        match self {
            Solver::Fe(m) => m.as_ref(),
            Solver::Membrane(m) => m.as_ref(),
        }
    }
    pub(super) fn get_mut(&mut self) -> &mut dyn StructureSolver {
        match self {
            Solver::Fe(m) => m.as_mut(),
            Solver::Membrane(m) => m.as_mut(),
        }
    }
}

/// The FE mesh of a geometry with the materials of `tun`.
pub(super) fn mesh(
    g: &Geometry,
    tun: &Tunables,
    names: &[String],
) -> Result<(crate::Mesh, Vec<Material>, crate::Integration), ModelError> {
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
