//! The solver of either kind behind one interface, and the materials of an FE geometry.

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

/// The materials of the finite-element geometry `g` with the values of `tun` (one per layer of
/// a layered wall, in the mesh's group order; the shell's one) and its integration rule.
pub(super) fn materials(
    g: &Geometry,
    tun: &Tunables,
    names: &[String],
) -> Result<(Vec<Material>, crate::Integration), ModelError> {
    let material = |k: usize| -> Result<Material, ModelError> {
        let [rho, e, nu] = tun.materials[k];
        Material::new(rho, e, nu)
            .map_err(|e| ModelError::new(format!("material {}: {e}", names[k])))
    };
    match g {
        Geometry::LayeredWall {
            layers,
            integration,
            ..
        } => {
            let ms = layers
                .iter()
                .map(|&k| material(k))
                .collect::<Result<Vec<_>, ModelError>>()?;
            Ok((ms, *integration))
        }
        Geometry::SphericalShell {
            material: k,
            integration,
            ..
        } => Ok((vec![material(*k)?], *integration)),
        Geometry::Membrane { .. } => Err(ModelError::new("the membrane has no FE mesh")),
    }
}
