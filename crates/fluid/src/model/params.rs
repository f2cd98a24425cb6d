//! Parameters of the fluid model: the enums that choose the physics and numerics, the defaults
//! and the validation.

use crate::error::FluidError;
use crate::gas::GasModel;
pub use crate::geometry::Surface;

/// How the simulation starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StartCondition {
    /// Spherical bubble of radius `r0` with `phi0 = -R0 R0dot` from the energy integral (Eq. 9).
    EnergyIntegral,
    /// Bubble at rest (`phi = 0`).
    AtRest,
}

/// Model of a flat rigid wall at z = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WallModel {
    /// Image source, no wall panels (exact for an infinite wall).
    Image,
    /// Paneled wall out to `radius` with `panels` panels of increasing length (the report).
    Panels {
        /// Outer radius of the paneled wall.
        radius: f64,
        /// Number of wall panels.
        panels: usize,
    },
}

/// Boundaries other than the bubble. The fluid is `z > 0` for walls and patches; spheres are
/// centred at `(0, -radius)`, so their north pole is at the origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Boundary {
    /// Unbounded fluid.
    FreeField,
    /// Rigid flat wall z = 0.
    RigidWall {
        /// Image or panels.
        model: WallModel,
    },
    /// Rigid sphere, `panels` equal panels north to south pole.
    RigidSphere {
        /// Sphere radius.
        radius: f64,
        /// Number of panels.
        panels: usize,
    },
    /// Compliant disc `r < radius` in a rigid wall z = 0 (image + patch panels).
    CompliantPatch {
        /// Patch radius.
        radius: f64,
        /// Number of equal patch panels.
        panels: usize,
    },
    /// Compliant sphere, `panels` equal panels north to south pole.
    CompliantSphere {
        /// Sphere radius.
        radius: f64,
        /// Number of panels.
        panels: usize,
    },
}

/// Tangential derivative on the bubble.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TangentialDerivative {
    /// Three-point central differences in arc length (the report).
    CentralDifference,
    /// Periodic cubic spline in arc length over the mirrored meridian.
    Spline,
}

/// Which bubble model runs (`fluid.model`).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BubbleModel {
    /// The axisymmetric boundary-element bubble (the default).
    BoundaryElement,
    /// The spherical bubble with translation, [`crate::spherical`] (docs/SPHERICAL.md).
    Spherical,
}

/// Interface pressure method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PressureMethod {
    /// `P_{i+1} = P_inf - rho (phi_{i+1} - phi_i) / (t_{i+1} - t_i)` (Eq. 18 corrected).
    FiniteDifference,
    /// Solve the integral equation for `dphi/dt` (harmonic, Eq. 12) at the end of each step.
    DphiDtSolve,
}

/// The time integrator of the bubble surface.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Integrator {
    /// Heun predictor-corrector (Eqs. 14-15) with the step rule of `dphi_max` (the report).
    Heun,
    /// Bogacki-Shampine 3(2), first same as last, with the local error held below
    /// [`FluidParams::tolerance`] (model/rk.rs).
    BogackiShampine,
    /// Dormand-Prince 5(4), first same as last (seven stages, six solves per accepted step),
    /// with the local error held below [`FluidParams::tolerance`] (model/rk.rs).
    DormandPrince,
}

/// Parameters of the fluid model (consistent units; see the crate docs for conventions).
#[derive(Debug, Clone, PartialEq)]
pub struct FluidParams {
    /// Fluid density (default 1).
    pub rho: f64,
    /// Ambient pressure at the depth of the initial bubble centre (default 1).
    pub p_inf: f64,
    /// Bubble contents (default polytropic gas, `p_g0 = 1.5`, `gamma = 1.25`).
    pub gas: GasModel,
    /// Gravitational acceleration `g` (acting in -z); `None` = off (the default).
    pub gravity: Option<f64>,
    /// Initial radius (default 0.4).
    pub r0: f64,
    /// Initial centre height (default 1.5).
    pub z0: f64,
    /// Maximum radius of the energy-integral start (default 1).
    pub r_max: f64,
    /// Start condition (default [`StartCondition::EnergyIntegral`]).
    pub start: StartCondition,
    /// Number of bubble panels (nodes = panels + 1, poles included; default 24).
    pub bubble_panels: usize,
    /// Other boundaries (default [`Boundary::FreeField`]).
    pub boundary: Boundary,
    /// `dPhi_max` of the step rule `dt = dPhi_max / (1 + q_max^2/2)` (default 0.01).
    pub dphi_max: f64,
    /// Largest step (default 0.01).
    pub dt_max: f64,
    /// Time integrator (default [`Integrator::Heun`]).
    pub integrator: Integrator,
    /// Local error tolerance of the error-controlled integrators (default [`TOLERANCE`], within
    /// [`TOLERANCE_RANGE`]): node positions relative to the bubble's equivalent radius, the
    /// potential relative to its largest magnitude on the bubble (model/rk.rs).
    pub tolerance: f64,
    /// Smallest step is `dt_max / dt_min_ratio` (default [`DT_MIN_RATIO`]; the report's 200 forces
    /// steps up to 100 times longer than the step rule asks near a collapse's minimum).
    pub dt_min_ratio: f64,
    /// Tangential derivative method (default [`TangentialDerivative::CentralDifference`]).
    pub tangential: TangentialDerivative,
    /// The bubble surface between its nodes (default [`Surface::Linear`], the report's straight
    /// panels; [`Surface::Spline`]: cubic splines, fourth order on the sphere potentials, with
    /// the volume from [`crate::geometry::volume_cubic`]). Pair it with
    /// [`TangentialDerivative::Spline`] for the node velocities of the same order (the scene's
    /// `numerics.tangential` follows the surface when left out).
    pub surface: Surface,
    /// Five-point smoothing every this many steps (`None` = off, the default).
    pub smoothing_interval: Option<usize>,
    /// Redistribute nodes to equal arc length after every step (default `false`).
    pub remesh: bool,
    /// Smoothing where it is needed: while the bubble is within this relative deviation of a
    /// sphere about its centroid and below half its largest equivalent radius so far, the
    /// five-point smoothing is applied every [`SPHERE_SMOOTHING_EVERY`] steps (`None` = never;
    /// default [`SPHERE_SMOOTHING`]). There, near the minimum of a nearly spherical collapse, the
    /// surface's shape modes are unstable and, without surface tension or viscosity, the shortest
    /// (node-to-node) grow fastest; a jetting bubble is far from spherical and is left alone.
    pub sphere_smoothing: Option<f64>,
    /// The collapse has reached its minimum volume when the equivalent radius falls below
    /// `r_eq_end * r_max` (default 0.01; 0 = never): the run ends in
    /// [`Status::MinimumVolume`](super::Status::MinimumVolume).
    pub r_eq_end: f64,
    /// Interface pressure method (default [`PressureMethod::FiniteDifference`]).
    pub pressure: PressureMethod,
    /// The step rule: the report's `dPhi_max / (p_inf/rho + q_max^2/2)` alone (`false`), or with
    /// two extra limits (`true`, the default): `dPhi_max / max|Dphi/Dt|` and growth by at most
    /// [`DT_GROWTH`](super::DT_GROWTH) per step from `dt_min` at the start. Without them the gas bubble's rebound
    /// and the explosive start are less accurate (docs/validation/fluid.md).
    pub step_limits: bool,
    /// Threads of one assembly (`None`, the default: the process pool's size, the cores or
    /// `BUBBLE_COSIM_THREADS`). Results are bitwise the same for any count.
    pub threads: Option<usize>,
    /// Target relative error of the regular panel rules (default 1e-10, within [1e-10, 1e-4]).
    pub quadrature_tol: f64,
    /// The bubble model (default [`BubbleModel::BoundaryElement`]).
    pub model: BubbleModel,
    /// Relative error per step of the spherical model's Dormand-Prince integrator (default
    /// [`ODE_TOL`], within [`ODE_TOL_RANGE`]).
    pub ode_tol: f64,
}

/// Default [`FluidParams::ode_tol`]: the free-field radius within 1e-7 of the Rayleigh-Plesset
/// reference over a whole cycle (docs/SPHERICAL.md).
pub const ODE_TOL: f64 = 1e-9;

/// Range of [`FluidParams::ode_tol`]: below 1e-12 the error estimate is rounding; above 1e-3
/// the steps miss the gas bubble's minimum.
pub const ODE_TOL_RANGE: (f64, f64) = (1e-12, 1e-3);

/// Default [`FluidParams::sphere_smoothing`]: within 1 % of a sphere (docs/STABILITY.md: at 5 %
/// the smoothing reaches the rigid-wall jet and moves its z_c by 5e-4, at 2 % the membrane_dz
/// collapse's z_c by 1.6e-3 (at 1 %: 2.6e-4); at 0.5 % the free-field gas bubble fails in its
/// second cycle at N = 20 and 24).
pub const SPHERE_SMOOTHING: f64 = 0.01;

/// Steps between two smoothings of [`FluidParams::sphere_smoothing`].
pub const SPHERE_SMOOTHING_EVERY: u64 = 5;

/// Default [`FluidParams::tolerance`].
pub const TOLERANCE: f64 = 1e-4;

/// Range of [`FluidParams::tolerance`]: above 0.1 the error estimate (the leading term of an
/// expansion in the step) no longer describes the error and the steps are those of `dt_max`;
/// below 1e-8 the estimate of a step approaches the rounding of the node coordinates (1e-16 of
/// `z0`) and the step count grows as tol^(-1/3) into the hundreds of thousands.
pub const TOLERANCE_RANGE: (f64, f64) = (1e-8, 0.1);

/// Default [`FluidParams::dt_min_ratio`]: dt_min = 1e-7 T0 at the default dt_max. The report's
/// 200 (5e-5 T0) clamps the last steps of a Rayleigh collapse at 150 times the rule's step and the
/// surface fails at R_eq = 0.022 (docs/STABILITY.md).
pub const DT_MIN_RATIO: f64 = 1e5;

/// Default [`FluidParams::r_eq_end`]: the collapse ends at 1 % of `r_max`.
pub const R_EQ_END: f64 = 0.01;

impl Default for FluidParams {
    /// The `free_field` case of docs/PHYSICS.md, "Validation cases" (gas, R0 = 0.4, P_g0 = 1.5,
    /// gamma = 1.25, Z0 = 1.5, P_inf = rho = 1), 24 bubble panels.
    fn default() -> Self {
        FluidParams {
            rho: 1.0,
            p_inf: 1.0,
            gas: GasModel::Polytropic {
                p_g0: 1.5,
                gamma: 1.25,
            },
            gravity: None,
            r0: 0.4,
            z0: 1.5,
            r_max: 1.0,
            start: StartCondition::EnergyIntegral,
            bubble_panels: 24,
            boundary: Boundary::FreeField,
            dphi_max: 0.01,
            dt_max: 0.01,
            integrator: Integrator::Heun,
            tolerance: TOLERANCE,
            dt_min_ratio: DT_MIN_RATIO,
            tangential: TangentialDerivative::CentralDifference,
            surface: Surface::Linear,
            smoothing_interval: None,
            remesh: false,
            sphere_smoothing: Some(SPHERE_SMOOTHING),
            r_eq_end: R_EQ_END,
            pressure: PressureMethod::FiniteDifference,
            step_limits: true,
            threads: None,
            quadrature_tol: 1e-10,
            model: BubbleModel::BoundaryElement,
            ode_tol: ODE_TOL,
        }
    }
}

fn bad(field: &'static str, value: impl std::fmt::Display, valid: impl Into<String>) -> FluidError {
    FluidError::InvalidParameter {
        field,
        value: value.to_string(),
        valid: valid.into(),
    }
}

const POSITIVE: &str = "must be > 0 and finite";

fn positive(field: &'static str, v: f64) -> Result<(), FluidError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(bad(field, v, POSITIVE))
    }
}

/// Most panels of one surface: the dense integral-equation system grows as the square of the
/// count (the report's surfaces have 20 to 60 panels), and the FMU's value-reference layout gives
/// each node array room for 99999 nodes.
pub const MAX_PANELS: usize = 2000;

fn count(field: &'static str, n: usize, min: usize) -> Result<(), FluidError> {
    if (min..=MAX_PANELS).contains(&n) {
        Ok(())
    } else {
        Err(bad(
            field,
            n,
            format!(
                "must be >= {min} and <= {MAX_PANELS} (the dense integral-equation system grows \
                 as the square of the panel count; the report uses 20 to 60)"
            ),
        ))
    }
}

/// The range of a dimensional scale (`rho`, `p_inf`, `r_max`): any consistent units, but far
/// enough from the limits of double precision that the model's products (volumes `r_max^3`,
/// energies `p_inf r_max^3`, the start speed) neither overflow nor underflow.
const SCALE: (f64, f64) = (1e-30, 1e30);

fn scale(field: &'static str, v: f64) -> Result<(), FluidError> {
    positive(field, v)?;
    if (SCALE.0..=SCALE.1).contains(&v) {
        Ok(())
    } else {
        Err(bad(
            field,
            v,
            format!(
                "must be within [{:e}, {:e}] (any consistent units; beyond them the products of \
                 the model, such as p_inf r_max^3, leave double precision)",
                SCALE.0, SCALE.1
            ),
        ))
    }
}

/// Lengths relative to `r_max`, the model's length scale (docs/PHYSICS.md, "Units and scales"): a
/// start radius or a boundary radius smaller than [`LENGTH.0`](LENGTH) `r_max` is not resolved by
/// panels sized for the bubble at `r_max`, and coordinates (`|z0|`, boundary radii) beyond
/// [`LENGTH.1`](LENGTH) `r_max` carry rounding errors (1e-16 of the coordinate) that reach the
/// bubble's panel size. The standoff from a wall or sphere only has to be positive.
pub const LENGTH: (f64, f64) = (1e-3, 1e4);

/// Largest `dt_max` and `dt_min` as fractions of the time scale `T0` (docs/PHYSICS.md, "Units and
/// scales"; a Rayleigh collapse takes 0.915 T0, the defaults are 0.01 T0 and 5e-5 T0), and the
/// smallest `dt_min`: a step beyond `0.1 T0` skips the dynamics, a smallest step beyond `1e-3 T0`
/// overrides the step rule near every collapse, and one below `1e-12 T0` is lost in the
/// rounding of `t`.
pub const STEP: (f64, f64, f64) = (0.1, 1e-3, 1e-12);

/// The Froude number `Fr = p_inf / (rho g r_max)` is the depth of the bubble centre in units of
/// `r_max`: below 1 the hydrostatic pressure at the top of the bubble at its maximum size
/// would be negative.
pub const MIN_FROUDE: f64 = 1.0;

/// Largest polytropic exponent: 3, the gamma-law fit of condensed-explosive detonation products
/// near their Chapman-Jouguet state (the largest exponent in use; an ideal gas has at most 5/3,
/// expanded explosion products about 1.25). The polytropic law is a model fit, so exponents above
/// 5/3 are valid input (the stability matrix of docs/STABILITY.md runs 1.001 ... 3).
pub const MAX_GAMMA: f64 = 3.0;

/// Largest `p_g0 / p_inf`: the explosion cases use 100; beyond 1e6 the start's acceleration
/// needs steps far below any `dt_min` the step bounds allow.
pub const MAX_GAS_RATIO: f64 = 1e6;

/// A computed number for a message, rounded to 12 significant digits (`0.3 - 0.4` as `-0.1`).
fn sig(x: f64) -> String {
    if !x.is_finite() || x == 0.0 {
        return format!("{x}");
    }
    let r: f64 = format!("{x:.11e}").parse().unwrap_or(x);
    if (1e-4..1e12).contains(&r.abs()) {
        format!("{r}")
    } else {
        format!("{r:e}")
    }
}

impl FluidParams {
    /// Check every field (the one place of these rules: the scene reaches them through the
    /// adapter's `fluid::fmu::FluidConfig::new`). The error names the field, its value and what
    /// would be valid; other fields in the message are in backticks.
    pub fn validate(&self) -> Result<(), FluidError> {
        scale("rho", self.rho)?;
        scale("p_inf", self.p_inf)?;
        if !(self.quadrature_tol.is_finite() && (1e-10..=1e-4).contains(&self.quadrature_tol)) {
            return Err(bad(
                "quadrature_tol",
                self.quadrature_tol,
                "must be within [1e-10, 1e-4] (below 1e-10 the nearest regular rule cannot \
                 deliver it)",
            ));
        }
        if !(self.ode_tol.is_finite()
            && (ODE_TOL_RANGE.0..=ODE_TOL_RANGE.1).contains(&self.ode_tol))
        {
            return Err(bad(
                "ode_tol",
                self.ode_tol,
                format!(
                    "must be within [{:e}, {:e}] (below, the error estimate is rounding; above, \
                     the steps miss the gas bubble's minimum)",
                    ODE_TOL_RANGE.0, ODE_TOL_RANGE.1
                ),
            ));
        }
        if self.threads == Some(0) {
            return Err(bad(
                "threads",
                0,
                "must be at least 1 (or None for the pool size)",
            ));
        }
        match self.gas {
            GasModel::Polytropic { p_g0, gamma } => {
                positive("gas.p_g0", p_g0)?;
                if p_g0 > MAX_GAS_RATIO * self.p_inf {
                    return Err(bad(
                        "gas.p_g0",
                        sig(p_g0),
                        format!(
                            "must be <= {MAX_GAS_RATIO:e} `p_inf` = {} (the explosion cases use \
                             100 p_inf; a stronger start needs steps far below dt_min)",
                            sig(MAX_GAS_RATIO * self.p_inf)
                        ),
                    ));
                }
                // docs/PHYSICS.md, "Gas pressure" and Eq. 9: the gas energy P V / (gamma - 1) and
                // the energy-integral start need gamma > 1 (1.25 for explosion products).
                if !(gamma.is_finite() && gamma > 1.0 && gamma <= MAX_GAMMA) {
                    return Err(bad(
                        "gas.gamma",
                        gamma,
                        "must be > 1 and <= 3 (the gas energy P V / (gamma - 1) needs gamma > \
                         1; 3, the gamma-law fit of detonation products, is the largest exponent \
                         in use; 1.4 for air, 1.25 for expanded explosion products)",
                    ));
                }
            }
            GasModel::Vapour { p_v } => {
                if !(p_v.is_finite() && p_v >= 0.0) {
                    return Err(bad("gas.p_v", p_v, "must be >= 0 and finite"));
                }
                if p_v >= self.p_inf {
                    return Err(bad(
                        "gas.p_v",
                        p_v,
                        format!(
                            "must be < `p_inf` = {} (dP = p_inf - p_v drives the collapse)",
                            self.p_inf
                        ),
                    ));
                }
            }
        }
        positive("r0", self.r0)?;
        scale("r_max", self.r_max)?;
        if !self.z0.is_finite() {
            return Err(bad("z0", self.z0, "must be finite"));
        }
        // r_max is the maximum radius, the length scale (docs/PHYSICS.md, "Units and scales"),
        // whatever the start.
        if self.r0 > self.r_max {
            return Err(bad(
                "r0",
                self.r0,
                format!("must not exceed `r_max` = {}", sig(self.r_max)),
            ));
        }
        self.length("r0", self.r0, "the start radius")?;
        if self.z0.abs() > LENGTH.1 * self.r_max {
            return Err(bad(
                "z0",
                sig(self.z0),
                format!(
                    "must be within +-{:e} `r_max` = {} (node coordinates carry the rounding of \
                     z0, 1e-16 |z0|, which must stay far below the bubble's panel size)",
                    LENGTH.1,
                    sig(LENGTH.1 * self.r_max)
                ),
            ));
        }
        if self.start == StartCondition::EnergyIntegral {
            // docs/PHYSICS.md, "Initial state", Eq. 9 with the square root restored: R0dot^2 must
            // be >= 0.
            let v2 = self
                .gas
                .energy_start_speed_squared(self.rho, self.p_inf, self.r0, self.r_max);
            if !v2.is_finite() || v2 < 0.0 {
                return Err(bad(
                    "start",
                    "energy integral",
                    format!(
                        "the energy integral gives R0dot^2 = {} < 0 for `r0` = {}, `r_max` = {} \
                         and these gas data (the gas alone would drive the bubble past `r_max`, \
                         so no initial velocity makes it stop there); start at rest, or use a \
                         smaller `gas.p_g0` or a larger `r_max`",
                        sig(v2),
                        self.r0,
                        self.r_max
                    ),
                ));
            }
        }
        if let Some(g) = self.gravity {
            if !(g.is_finite() && g >= 0.0) {
                return Err(bad("gravity", g, "must be None or finite and >= 0"));
            }
            let fr = self.p_inf / (self.rho * g * self.r_max);
            if fr < MIN_FROUDE {
                return Err(bad(
                    "gravity",
                    sig(g),
                    format!(
                        "gives the Froude number `p_inf` / (`rho` g `r_max`) = {}, which must be \
                         >= {MIN_FROUDE} (Fr is the depth of the bubble centre in units of r_max: \
                         shallower, the hydrostatic pressure at the top of the bubble at its \
                         maximum size is negative)",
                        sig(fr)
                    ),
                ));
            }
        }
        count("bubble_panels", self.bubble_panels, 4)?;
        positive("dphi_max", self.dphi_max)?;
        positive("dt_max", self.dt_max)?;
        if !(self.tolerance.is_finite()
            && (TOLERANCE_RANGE.0..=TOLERANCE_RANGE.1).contains(&self.tolerance))
        {
            return Err(bad(
                "tolerance",
                self.tolerance,
                format!(
                    "must be within [{:e}, {:e}] (a local error relative to the bubble's size \
                     and potential; above {:e} the error estimate no longer describes the error, \
                     below {:e} it approaches the rounding of the coordinates; the default is \
                     {TOLERANCE:e})",
                    TOLERANCE_RANGE.0, TOLERANCE_RANGE.1, TOLERANCE_RANGE.1, TOLERANCE_RANGE.0
                ),
            ));
        }
        if !(self.dt_min_ratio.is_finite() && self.dt_min_ratio >= 1.0) {
            return Err(bad(
                "dt_min_ratio",
                self.dt_min_ratio,
                "must be >= 1 and finite (dt_min = dt_max / dt_min_ratio)",
            ));
        }
        self.steps()?;
        if self.smoothing_interval == Some(0) {
            return Err(bad("smoothing_interval", 0, "must be None or >= 1"));
        }
        if let Some(l) = self.sphere_smoothing {
            if !(l.is_finite() && l > 0.0 && l <= 0.5) {
                return Err(bad(
                    "sphere_smoothing",
                    l,
                    "must be in (0, 0.5] (a relative deviation from a sphere), or off",
                ));
            }
        }
        if !(self.r_eq_end.is_finite() && (0.0..0.5).contains(&self.r_eq_end)) {
            return Err(bad(
                "r_eq_end",
                self.r_eq_end,
                "must be in [0, 0.5) (a fraction of r_max; 0 = never)",
            ));
        }
        let clear = |what: &str, gap: f64| -> Result<(), FluidError> {
            if gap > 0.0 {
                Ok(())
            } else {
                Err(bad(
                    "z0",
                    self.z0,
                    format!(
                        "bubble intersects the {what}: `z0` - `r0` = {} must be > 0",
                        sig(gap)
                    ),
                ))
            }
        };
        match self.boundary {
            Boundary::FreeField => {}
            Boundary::RigidWall { model } => {
                if let WallModel::Panels { radius, panels } = model {
                    positive("boundary.radius", radius)?;
                    self.length("boundary.radius", radius, "the wall radius")?;
                    count("boundary.panels", panels, 1)?;
                    // The bubble grows to r_max: a wall truncated inside its reach measures nothing.
                    if radius <= self.r_max {
                        return Err(bad(
                            "boundary.radius",
                            radius,
                            format!(
                                "must exceed `r_max` = {} (the report uses 100)",
                                sig(self.r_max)
                            ),
                        ));
                    }
                }
                clear("wall", self.z0 - self.r0)?;
            }
            Boundary::CompliantPatch { radius, panels } => {
                positive("boundary.radius", radius)?;
                self.length("boundary.radius", radius, "the patch radius")?;
                count("boundary.panels", panels, 1)?;
                clear("wall", self.z0 - self.r0)?;
            }
            Boundary::RigidSphere { radius, panels }
            | Boundary::CompliantSphere { radius, panels } => {
                positive("boundary.radius", radius)?;
                self.length("boundary.radius", radius, "the sphere radius")?;
                // One panel would lie on the axis (both ends at r = 0).
                count("boundary.panels", panels, 2)?;
                // Centred at z = -radius: the centre distance z0 + radius must exceed radius + r0.
                clear("sphere", self.z0 + radius - radius - self.r0)?;
            }
        }
        Ok(())
    }

    pub(crate) fn dt_min(&self) -> f64 {
        self.dt_max / self.dt_min_ratio
    }

    /// The pressure scale: `p_inf - p_v` for vapour, `p_inf` for gas (docs/PHYSICS.md, "Units and
    /// scales").
    pub fn pressure_scale(&self) -> f64 {
        match self.gas {
            GasModel::Vapour { p_v } => self.p_inf - p_v,
            GasModel::Polytropic { .. } => self.p_inf,
        }
    }

    /// The time scale `T0 = r_max sqrt(rho / p_scale)` (docs/PHYSICS.md, "Units and scales").
    pub fn time_scale(&self) -> f64 {
        self.r_max * (self.rho / self.pressure_scale()).sqrt()
    }

    /// A length in `[LENGTH.0, LENGTH.1] r_max` (see [`LENGTH`]); `what` says what the length is.
    fn length(&self, field: &'static str, v: f64, what: &str) -> Result<(), FluidError> {
        let (lo, hi) = (LENGTH.0 * self.r_max, LENGTH.1 * self.r_max);
        if v.is_finite() && (lo..=hi).contains(&v) {
            Ok(())
        } else {
            Err(bad(
                field,
                sig(v),
                format!(
                    "{what} must be within [{:e}, {:e}] `r_max` = [{}, {}] (r_max is the length \
                     scale: shorter lengths are not resolved by panels sized for the bubble, \
                     longer ones carry rounding errors of the bubble's panel size)",
                    LENGTH.0,
                    LENGTH.1,
                    sig(lo),
                    sig(hi)
                ),
            ))
        }
    }

    /// The step bounds against the time scale ([`STEP`]).
    fn steps(&self) -> Result<(), FluidError> {
        let t0 = self.time_scale();
        let scale = "T0 = `r_max` sqrt(`rho` / p_scale), p_scale = `p_inf` (- `gas.p_v` for \
                     vapour), the time scale: a Rayleigh collapse takes 0.915 T0";
        if self.dt_max > STEP.0 * t0 {
            return Err(bad(
                "dt_max",
                sig(self.dt_max),
                format!(
                    "must be <= {} T0 = {} (longer steps skip the dynamics; {scale}; the \
                     default is 0.01 T0)",
                    STEP.0,
                    sig(STEP.0 * t0)
                ),
            ));
        }
        let dt_min = self.dt_min();
        if !(STEP.2 * t0..=STEP.1 * t0).contains(&dt_min) {
            return Err(bad(
                "dt_min_ratio",
                sig(self.dt_min_ratio),
                format!(
                    "gives dt_min = `dt_max` / dt_min_ratio = {}, which must be within [{:e}, \
                     {:e}] T0 = [{}, {}] (no step is shorter than dt_min, and the step rule \
                     needs shorter ones near a collapse; steps below {:e} T0 are lost in the \
                     rounding of t; {scale}; the default is 1e-7 T0)",
                    sig(dt_min),
                    STEP.2,
                    STEP.1,
                    sig(STEP.2 * t0),
                    sig(STEP.1 * t0),
                    STEP.2
                ),
            ));
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests;
