//! The scalar FMI parameters ([`Param`]), what can be set before initialisation, and the
//! scene -> [`FluidParams`] conversion (the start values).

use super::*;

/// The scalar parameters of the fluid (value references 1, 2, ... in declaration order).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Param {
    /// `rho`: fluid density.
    Rho,
    /// `p_inf`: ambient pressure.
    PInf,
    /// `r0`: initial bubble radius.
    R0,
    /// `z0`: initial height of the bubble centre.
    Z0,
    /// `r_max`: maximum radius.
    RMax,
    /// `p_g0`: initial gas pressure (polytropic gas only).
    PG0,
    /// `gamma`: polytropic exponent (polytropic gas only).
    Gamma,
    /// `p_v`: vapour pressure (vapour only).
    PV,
    /// `froude`: Froude number (with gravity only).
    Froude,
    /// `dphi_max`: step rule constant.
    DphiMax,
    /// `dt_max`: largest step.
    DtMax,
    /// `dt_min_ratio`: dt_max / dt_min.
    DtMinRatio,
    /// `tolerance`: local error tolerance of the error-controlled integrator.
    Tolerance,
}

/// What can be set before initialisation: the model parameters plus the Froude number (gravity
/// is derived from it, p_inf, rho and r_max when the model is built).
#[derive(Debug, Clone, PartialEq)]
pub(super) struct Tunables {
    pub(super) params: FluidParams,
    pub(super) froude: Option<f64>,
}

/// The largest structure velocity an input `vn[i]` may have, in characteristic speeds
/// `c = sqrt(p_inf / rho)` (the unit of velocity of the nondimensional scenes: 1 is about 10 m/s
/// in water at 1 bar). 1e3 c is seven times the speed of sound in water at 1 bar (1480 m/s =
/// 148 c): far beyond anything an incompressible potential-flow model describes, and four orders
/// of magnitude above the structure velocities of the shipped scenes (below 0.1 c). Beyond it,
/// a step of the model's own dt_next moves the interface by more than the bubble's size and the
/// model answers nonsense (a "collapse" at 1e-12 with the shape unchanged), so an input outside
/// `|vn| <= VN_LIMIT c` is refused instead.
pub const VN_LIMIT: f64 = 1e3;

impl Tunables {
    /// The characteristic speed `sqrt(p_inf / rho)` and time `r_max / c` of these parameters.
    fn scales(&self) -> (f64, f64) {
        let c = (self.params.p_inf / self.params.rho).sqrt();
        (c, self.params.r_max / c)
    }

    /// `|vn| <= VN_LIMIT c`: the input bound (see [`VN_LIMIT`]).
    pub(super) fn vn_limit(&self) -> f64 {
        VN_LIMIT * self.scales().0
    }

    /// Refuse `vn[i] = x` (`what` names it: the input or its value at a time within a step)
    /// outside `[-limit, limit]`, with the range and its scale in the message.
    pub(super) fn check_vn(&self, what: &str, x: f64) -> Result<(), ModelError> {
        let (limit, unit) = (self.vn_limit(), "VN_LIMIT sqrt(p_inf / rho)");
        if x.abs() <= limit {
            return Ok(());
        }
        Err(ModelError::new(format!(
            "{what} = {x:e} is outside the physical range [-{limit:e}, {limit:e}] \
             (|x| <= {unit}, VN_LIMIT = {VN_LIMIT:e}: a velocity of the structure far beyond the \
             speed of sound, which an incompressible model does not describe)"
        )))
    }

    pub(super) fn slot(&mut self, p: Param) -> Option<&mut f64> {
        let m = &mut self.params;
        Some(match (p, &mut m.gas) {
            (Param::Rho, _) => &mut m.rho,
            (Param::PInf, _) => &mut m.p_inf,
            (Param::R0, _) => &mut m.r0,
            (Param::Z0, _) => &mut m.z0,
            (Param::RMax, _) => &mut m.r_max,
            (Param::PG0, GasModel::Polytropic { p_g0, .. }) => p_g0,
            (Param::Gamma, GasModel::Polytropic { gamma, .. }) => gamma,
            (Param::PV, GasModel::Vapour { p_v }) => p_v,
            (Param::Froude, _) => self.froude.as_mut()?,
            (Param::DphiMax, _) => &mut m.dphi_max,
            (Param::DtMax, _) => &mut m.dt_max,
            (Param::DtMinRatio, _) => &mut m.dt_min_ratio,
            (Param::Tolerance, _) => &mut m.tolerance,
            _ => return None,
        })
    }

    pub(super) fn get(&self, p: Param) -> Option<f64> {
        self.clone().slot(p).map(|x| *x)
    }

    /// The Froude number (> 0, the one parameter that is not a [`FluidParams`] field), then
    /// [`FluidParams::validate`] of [`Tunables::model_params`].
    pub(super) fn validate(&self) -> Result<(), crate::error::FluidError> {
        if let Some(fr) = self.froude {
            if !(fr.is_finite() && fr > 0.0) {
                return Err(crate::error::FluidError::InvalidParameter {
                    field: "froude",
                    value: fr.to_string(),
                    valid: "must be > 0 and finite (Fr = p_inf / (rho g r_max))".into(),
                });
            }
        }
        self.model_params().validate()
    }

    /// The model parameters with gravity from the current Froude number.
    pub(super) fn model_params(&self) -> FluidParams {
        let mut p = self.params.clone();
        p.gravity = self.froude.map(|fr| p.p_inf / (p.rho * fr * p.r_max));
        p
    }
}

/// FluidParams of a scene (the FMU's start values).
pub fn scene_params(sc: &scene::Scene) -> FluidParams {
    start_values(sc).model_params()
}

pub(super) fn start_values(sc: &scene::Scene) -> Tunables {
    let gas = match sc.gas {
        scene::Gas::Polytropic { p_g0, gamma } => GasModel::Polytropic { p_g0, gamma },
        scene::Gas::Vapour { p_v } => GasModel::Vapour { p_v },
    };
    let boundary = match sc.boundary {
        scene::Boundary::FreeField {} => Boundary::FreeField,
        scene::Boundary::RigidWall {
            wall_model,
            wall_radius,
            wall_panels,
        } => Boundary::RigidWall {
            model: match wall_model {
                scene::WallModel::Image => WallModel::Image,
                scene::WallModel::Panels => WallModel::Panels {
                    radius: wall_radius,
                    panels: wall_panels,
                },
            },
        },
        scene::Boundary::RigidSphere {
            sphere_radius,
            sphere_panels,
        } => Boundary::RigidSphere {
            radius: sphere_radius,
            panels: sphere_panels,
        },
        scene::Boundary::CompliantPatch {
            patch_radius,
            patch_panels,
        } => Boundary::CompliantPatch {
            radius: patch_radius,
            panels: patch_panels,
        },
        scene::Boundary::CompliantSphere {
            sphere_radius,
            sphere_panels,
        } => Boundary::CompliantSphere {
            radius: sphere_radius,
            panels: sphere_panels,
        },
    };
    let params = FluidParams {
        rho: sc.fluid.rho,
        p_inf: sc.fluid.p_inf,
        gas,
        gravity: None,
        r0: sc.bubble.r0,
        z0: sc.bubble.z0,
        r_max: sc.bubble.r_max,
        start: match sc.bubble.start {
            scene::Start::Energy => StartCondition::EnergyIntegral,
            scene::Start::Rest => StartCondition::AtRest,
        },
        bubble_panels: sc.bubble.panels,
        boundary,
        dphi_max: sc.numerics.dphi_max,
        dt_max: sc.numerics.dt_max,
        integrator: match sc.numerics.integrator {
            scene::Integrator::Heun => Integrator::Heun,
            scene::Integrator::BogackiShampine => Integrator::BogackiShampine,
        },
        tolerance: sc.numerics.tolerance,
        dt_min_ratio: sc.numerics.dt_min_ratio,
        tangential: match sc.numerics.tangential() {
            scene::Tangential::Central => TangentialDerivative::CentralDifference,
            scene::Tangential::Spline => TangentialDerivative::Spline,
        },
        surface: match sc.numerics.surface {
            scene::SurfaceKind::Linear => Surface::Linear,
            scene::SurfaceKind::Spline => Surface::Spline,
        },
        smoothing_interval: (sc.numerics.smoothing_interval > 0)
            .then_some(sc.numerics.smoothing_interval as usize),
        remesh: sc.numerics.remesh,
        sphere_smoothing: (sc.numerics.sphere_smoothing > 0.0)
            .then_some(sc.numerics.sphere_smoothing),
        r_eq_end: sc.numerics.r_eq_end,
        pressure: match sc.numerics.pressure {
            scene::Pressure::Difference => PressureMethod::FiniteDifference,
            scene::Pressure::DphidtSolve => PressureMethod::DphiDtSolve,
        },
        step_limits: sc.numerics.step_rule == scene::StepRule::Limited,
        threads: (sc.numerics.threads > 0).then_some(sc.numerics.threads as usize),
        quadrature_tol: sc.numerics.quadrature_tol,
        model: match sc.fluid.model {
            scene::FluidKind::BoundaryElement => BubbleModel::BoundaryElement,
            scene::FluidKind::Spherical => BubbleModel::Spherical,
        },
        ode_tol: sc.numerics.ode_tol,
    };
    Tunables {
        params,
        froude: sc.froude(),
    }
}
