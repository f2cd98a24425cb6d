//! The scalar FMI parameters ([`Param`]) and what can be set before initialisation.

use super::*;

/// The scalar parameters; material parameters carry the index into the scene's material list.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Param {
    /// `p_inf`: ambient pressure (static preload).
    PInf,
    /// `NAME.density` of material k.
    Density(usize),
    /// `NAME.youngs_modulus` of material k.
    Youngs(usize),
    /// `NAME.poisson_ratio` of material k.
    Poisson(usize),
    /// `mass_per_area` of the membrane.
    MassPerArea,
    /// `stiffness_per_area` of the membrane.
    StiffnessPerArea,
    /// `tension` of the membrane.
    Tension,
    /// `newmark.beta`.
    Beta,
    /// `newmark.gamma`.
    Gamma,
    /// `newmark.rho_inf` (generalised-alpha).
    RhoInf,
}

/// What can be set before initialisation.
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Tunables {
    pub(super) p_inf: f64,
    /// (density, Young's modulus, Poisson's ratio) of each material, in the scene's order.
    pub(super) materials: Vec<[f64; 3]>,
    /// Membrane mass per area, stiffness per area, tension (the membrane only).
    pub(super) membrane: Option<[f64; 3]>,
    pub(super) scheme: TimeScheme,
}

impl Tunables {
    pub(super) fn slot(&mut self, p: Param) -> Option<&mut f64> {
        Some(match (p, &mut self.scheme) {
            (Param::PInf, _) => &mut self.p_inf,
            (Param::Density(k), _) => &mut self.materials.get_mut(k)?[0],
            (Param::Youngs(k), _) => &mut self.materials.get_mut(k)?[1],
            (Param::Poisson(k), _) => &mut self.materials.get_mut(k)?[2],
            (Param::MassPerArea, _) => &mut self.membrane.as_mut()?[0],
            (Param::StiffnessPerArea, _) => &mut self.membrane.as_mut()?[1],
            (Param::Tension, _) => &mut self.membrane.as_mut()?[2],
            (Param::Beta, TimeScheme::Newmark { beta, .. }) => beta,
            (Param::Gamma, TimeScheme::Newmark { gamma, .. }) => gamma,
            (Param::RhoInf, TimeScheme::GeneralizedAlpha { rho_inf }) => rho_inf,
            _ => return None,
        })
    }

    pub(super) fn get(&self, p: Param) -> Option<f64> {
        self.clone().slot(p).map(|x| *x)
    }
}
