//! The reference cases' fluid set-ups that several examples run (run_case, integrators,
//! surfaces, speed_accuracy): one definition each, applied to parameters the example built.
//! docs/PHYSICS.md, "Validation cases" and docs/ACCURACY.md describe the cases.
#![allow(dead_code)] // each example uses the set-ups it needs

use fluid::*;

/// The Rayleigh collapse: an empty (p_v = 0) cavity of radius 1 from rest.
pub fn rayleigh(p: &mut FluidParams) {
    p.gas = GasModel::Vapour { p_v: 0.0 };
    p.r0 = 1.0;
    p.start = StartCondition::AtRest;
}

/// The explosion bubble with epsilon = 100 (p_g0 = 100, gamma = 1.25) from rest at R0 = 0.148509.
pub fn explosion(p: &mut FluidParams) {
    p.gas = GasModel::Polytropic {
        p_g0: 100.0,
        gamma: 1.25,
    };
    p.r0 = 0.148509;
    p.start = StartCondition::AtRest;
}

/// The rigid wall z = 0 by the image source.
pub fn image_wall(p: &mut FluidParams) {
    p.boundary = Boundary::RigidWall {
        model: WallModel::Image,
    };
}
