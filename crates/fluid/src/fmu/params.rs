//! The scalar FMI parameters ([`Param`], declared once in the `params!` table), what can be set
//! before initialisation, and the scene -> [`FluidParams`] conversion (the start values).

use super::*;

/// Declare the fluid's scalar FMI parameters once, one row each: the [`Param`] variant, its FMI
/// name, its description and unit in the modelDescription, the [`FluidParams`] field as the
/// numerics' rules name it ([`crate::error::FluidError::InvalidParameter`]), its scene key path,
/// and the slot in [`Tunables`] it writes (`None` where the scene does not use it: the gas
/// pressure of a vapour bubble). The enum, [`Tunables::slot`], the variable table rows
/// ([`Param::declare`]) and the field -> key mapping of a violation ([`Param::of_field`]) all
/// derive from the rows; adding a parameter is adding a row.
macro_rules! params {
    (
        $(#[$meta:meta])*
        $vis:vis enum $name:ident {
            $(
                $variant:ident {
                    fmi: $fmi:literal,
                    doc: $doc:literal,
                    unit: $unit:literal,
                    field: $field:literal,
                    key: $key:literal,
                    slot: |$t:ident| $slot:expr $(,)?
                },
            )+
        }
    ) => {
        $(#[$meta])*
        #[derive(Debug, Clone, Copy, PartialEq, Eq)]
        $vis enum $name {
            $( #[doc = concat!("`", $fmi, "`: ", $doc, " (scene key `", $key, "`).")] $variant, )+
        }

        impl $name {
            /// Every parameter, in declaration (value-reference) order.
            pub const ALL: &'static [$name] = &[$($name::$variant),+];

            /// The FMI variable name.
            pub fn name(self) -> &'static str {
                match self { $($name::$variant => $fmi,)+ }
            }

            /// The description in the modelDescription.
            pub fn description(self) -> &'static str {
                match self { $($name::$variant => $doc,)+ }
            }

            /// The unit in the modelDescription.
            pub fn unit(self) -> &'static str {
                match self { $($name::$variant => $unit,)+ }
            }

            /// The [`FluidParams`] field (or the adapter's `froude`) as the numerics' rules name it.
            pub fn field(self) -> &'static str {
                match self { $($name::$variant => $field,)+ }
            }

            /// The scene key path the start value comes from.
            pub fn scene_key(self) -> &'static str {
                match self { $($name::$variant => $key,)+ }
            }

            /// The parameter whose numerics field is `field`.
            pub fn of_field(field: &str) -> Option<$name> {
                match field { $($field => Some($name::$variant),)+ _ => None }
            }

            /// Declare the parameters the start values `start` have (a gas's, not a vapour's
            /// pressure) as Real parameters of `table`, with the value references 1, 2, ... in
            /// declaration order and the keys `key(param)`.
            pub(super) fn declare<K: Copy>(
                table: &mut Table<K>,
                start: &Tunables,
                key: impl Fn($name) -> K,
            ) {
                let mut vr = 0;
                for &p in Self::ALL {
                    if let Some(x) = start.get(p) {
                        vr += 1;
                        table
                            .parameter(key(p), p.name(), vr, x, p.description())
                            .unit(p.unit());
                    }
                }
            }
        }

        /// The value of parameter `p` in `tun`, where the scene uses it.
        fn slot(tun: &mut Tunables, p: $name) -> Option<&mut f64> {
            match p {
                $($name::$variant => { let $t = tun; $slot })+
            }
        }
    };
}

params! {
    /// The scalar parameters of the fluid (value references 1, 2, ... in declaration order, among
    /// those the scene uses).
    pub enum Param {
        Rho {
            fmi: "rho", doc: "fluid density", unit: "1", field: "rho", key: "fluid.rho",
            slot: |t| Some(&mut t.params.rho),
        },
        PInf {
            fmi: "p_inf", doc: "ambient pressure", unit: "1", field: "p_inf", key: "fluid.p_inf",
            slot: |t| Some(&mut t.params.p_inf),
        },
        R0 {
            fmi: "r0", doc: "initial bubble radius", unit: "1", field: "r0", key: "bubble.r0",
            slot: |t| Some(&mut t.params.r0),
        },
        Z0 {
            fmi: "z0", doc: "initial height of the bubble centre", unit: "1", field: "z0",
            key: "bubble.z0",
            slot: |t| Some(&mut t.params.z0),
        },
        RMax {
            fmi: "r_max", doc: "maximum radius (energy-integral start)", unit: "1",
            field: "r_max", key: "bubble.r_max",
            slot: |t| Some(&mut t.params.r_max),
        },
        PG0 {
            fmi: "p_g0", doc: "initial gas pressure", unit: "1", field: "gas.p_g0",
            key: "gas.p_g0",
            slot: |t| match &mut t.params.gas {
                GasModel::Polytropic { p_g0, .. } => Some(p_g0),
                GasModel::Vapour { .. } => None,
            },
        },
        Gamma {
            fmi: "gamma", doc: "polytropic exponent", unit: "1", field: "gas.gamma",
            key: "gas.gamma",
            slot: |t| match &mut t.params.gas {
                GasModel::Polytropic { gamma, .. } => Some(gamma),
                GasModel::Vapour { .. } => None,
            },
        },
        PV {
            fmi: "p_v", doc: "vapour pressure", unit: "1", field: "gas.p_v", key: "gas.p_v",
            slot: |t| match &mut t.params.gas {
                GasModel::Vapour { p_v } => Some(p_v),
                GasModel::Polytropic { .. } => None,
            },
        },
        Froude {
            fmi: "froude", doc: "Froude number p_inf/(rho g r_max)", unit: "1", field: "froude",
            key: "gravity.froude",
            slot: |t| t.froude.as_mut(),
        },
        DphiMax {
            fmi: "dphi_max", doc: "step rule constant", unit: "1", field: "dphi_max",
            key: "numerics.dphi_max",
            slot: |t| Some(&mut t.params.dphi_max),
        },
        DtMax {
            fmi: "dt_max", doc: "largest step", unit: "1", field: "dt_max",
            key: "numerics.dt_max",
            slot: |t| Some(&mut t.params.dt_max),
        },
        DtMinRatio {
            fmi: "dt_min_ratio", doc: "dt_min = dt_max / dt_min_ratio", unit: "1",
            field: "dt_min_ratio", key: "numerics.dt_min_ratio",
            slot: |t| Some(&mut t.params.dt_min_ratio),
        },
        Tolerance {
            fmi: "tolerance", doc: "local error tolerance (integrators bogacki_shampine, dormand_prince)",
            unit: "1", field: "tolerance", key: "numerics.tolerance",
            slot: |t| Some(&mut t.params.tolerance),
        },
    }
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

    /// Refuse `vn[i + 1] = x` (the input, or its value at a time within a step) outside
    /// `[-limit, limit]`, with the range and its scale in the message (the name is formatted
    /// only for an error: the check runs for every value a host sets).
    pub(super) fn check_vn(&self, i: usize, x: f64) -> Result<(), ModelError> {
        let (limit, unit) = (self.vn_limit(), "VN_LIMIT sqrt(p_inf / rho)");
        if x.abs() <= limit {
            return Ok(());
        }
        let what = format!("vn[{}]", i + 1);
        Err(ModelError::new(format!(
            "{what} = {x:e} is outside the physical range [-{limit:e}, {limit:e}] \
             (|x| <= {unit}, VN_LIMIT = {VN_LIMIT:e}: a velocity of the structure far beyond the \
             speed of sound, which an incompressible model does not describe)"
        )))
    }

    pub(super) fn slot(&mut self, p: Param) -> Option<&mut f64> {
        slot(self, p)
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
            scene::Integrator::DormandPrince => Integrator::DormandPrince,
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
