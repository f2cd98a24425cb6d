//! Parameters of the fluid model: the enums that choose the physics and numerics, the defaults
//! and the validation.

use crate::error::FluidError;
use crate::gas::GasModel;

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

/// Interface pressure method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PressureMethod {
    /// `P_{i+1} = P_inf - rho (phi_{i+1} - phi_i) / (t_{i+1} - t_i)` (Eq. 18 corrected).
    FiniteDifference,
    /// Solve the integral equation for `dphi/dt` (harmonic, Eq. 12) at the end of each step.
    DphiDtSolve,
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
    /// Smallest step is `dt_max / dt_min_ratio` (default as the report: 200).
    pub dt_min_ratio: f64,
    /// Tangential derivative method (default [`TangentialDerivative::CentralDifference`]).
    pub tangential: TangentialDerivative,
    /// Five-point smoothing every this many steps (`None` = off, the default).
    pub smoothing_interval: Option<usize>,
    /// Redistribute nodes to equal arc length after every step (default `false`).
    pub remesh: bool,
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
}

impl Default for FluidParams {
    /// The `free_field` case of PHYSICS.md sec. 7 (gas, R0 = 0.4, P_g0 = 1.5, gamma = 1.25,
    /// Z0 = 1.5, P_inf = rho = 1), 24 bubble panels.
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
            dt_min_ratio: 200.0,
            tangential: TangentialDerivative::CentralDifference,
            smoothing_interval: None,
            remesh: false,
            pressure: PressureMethod::FiniteDifference,
            step_limits: true,
            threads: None,
            quadrature_tol: 1e-10,
        }
    }
}

fn bad(field: &'static str, value: impl std::fmt::Display, valid: &'static str) -> FluidError {
    FluidError::InvalidParameter {
        field,
        value: value.to_string(),
        valid,
    }
}

fn positive(field: &'static str, v: f64) -> Result<(), FluidError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(bad(field, v, "a finite number > 0"))
    }
}

impl FluidParams {
    /// Check every field; the error names the field, its value and the valid range.
    pub fn validate(&self) -> Result<(), FluidError> {
        positive("rho", self.rho)?;
        if !(self.quadrature_tol.is_finite() && (1e-10..=1e-4).contains(&self.quadrature_tol)) {
            return Err(bad(
                "quadrature_tol",
                self.quadrature_tol,
                "within [1e-10, 1e-4]",
            ));
        }
        if self.threads == Some(0) {
            return Err(bad("threads", 0, "at least 1 (or None for the pool size)"));
        }
        positive("p_inf", self.p_inf)?;
        match self.gas {
            GasModel::Polytropic { p_g0, gamma } => {
                positive("gas.p_g0", p_g0)?;
                if !(gamma.is_finite() && gamma > 1.0) {
                    return Err(bad("gas.gamma", gamma, "a finite number > 1"));
                }
            }
            GasModel::Vapour { p_v } => {
                if !(p_v.is_finite() && p_v >= 0.0 && p_v < self.p_inf) {
                    return Err(bad("gas.p_v", p_v, "0 <= p_v < p_inf"));
                }
            }
        }
        if let Some(g) = self.gravity {
            if !(g.is_finite() && g >= 0.0) {
                return Err(bad("gravity", g, "None or a finite number >= 0"));
            }
        }
        positive("r0", self.r0)?;
        positive("r_max", self.r_max)?;
        if !self.z0.is_finite() {
            return Err(bad("z0", self.z0, "a finite number"));
        }
        if self.start == StartCondition::EnergyIntegral {
            if self.r0 > self.r_max {
                return Err(bad(
                    "r0",
                    self.r0,
                    "r0 <= r_max for the energy-integral start",
                ));
            }
            let v = self
                .gas
                .energy_start_speed(self.rho, self.p_inf, self.r0, self.r_max);
            if !v.is_finite() {
                return Err(bad(
                    "r_max",
                    self.r_max,
                    "a value for which the energy integral gives a real start speed",
                ));
            }
        }
        if !(4..=2000).contains(&self.bubble_panels) {
            return Err(bad("bubble_panels", self.bubble_panels, "4 ..= 2000"));
        }
        positive("dphi_max", self.dphi_max)?;
        positive("dt_max", self.dt_max)?;
        if !(self.dt_min_ratio.is_finite() && self.dt_min_ratio >= 1.0) {
            return Err(bad(
                "dt_min_ratio",
                self.dt_min_ratio,
                "a finite number >= 1",
            ));
        }
        if self.smoothing_interval == Some(0) {
            return Err(bad("smoothing_interval", 0, "None or >= 1"));
        }
        let clear = |field, c: f64| -> Result<(), FluidError> {
            if c > 0.0 {
                Ok(())
            } else {
                Err(bad(
                    field,
                    self.z0,
                    "the initial bubble clear of the boundary",
                ))
            }
        };
        match self.boundary {
            Boundary::FreeField => {}
            Boundary::RigidWall { model } => {
                if let WallModel::Panels { radius, panels } = model {
                    positive("boundary.radius", radius)?;
                    if !(1..=2000).contains(&panels) {
                        return Err(bad("boundary.panels", panels, "1 ..= 2000"));
                    }
                    if radius <= self.r0 {
                        return Err(bad("boundary.radius", radius, "larger than r0"));
                    }
                }
                clear("z0", self.z0 - self.r0)?;
            }
            Boundary::CompliantPatch { radius, panels } => {
                positive("boundary.radius", radius)?;
                if !(1..=2000).contains(&panels) {
                    return Err(bad("boundary.panels", panels, "1 ..= 2000"));
                }
                clear("z0", self.z0 - self.r0)?;
            }
            Boundary::RigidSphere { radius, panels }
            | Boundary::CompliantSphere { radius, panels } => {
                positive("boundary.radius", radius)?;
                if !(2..=2000).contains(&panels) {
                    return Err(bad("boundary.panels", panels, "2 ..= 2000"));
                }
                clear("z0", self.z0 + radius - radius - self.r0)?;
            }
        }
        Ok(())
    }

    pub(super) fn dt_min(&self) -> f64 {
        self.dt_max / self.dt_min_ratio
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The field named by the validation error of `p`.
    fn failing_field(p: &FluidParams) -> &'static str {
        match p.validate() {
            Err(FluidError::InvalidParameter { field, .. }) => field,
            other => panic!("expected InvalidParameter, got {other:?}"),
        }
    }

    #[test]
    fn default_is_the_free_field_case_and_valid() {
        let p = FluidParams::default();
        p.validate().unwrap();
        assert_eq!(
            (p.rho, p.p_inf, p.r0, p.z0, p.r_max),
            (1.0, 1.0, 0.4, 1.5, 1.0)
        );
        assert_eq!(
            p.gas,
            GasModel::Polytropic {
                p_g0: 1.5,
                gamma: 1.25
            }
        );
        assert_eq!(p.bubble_panels, 24);
        assert_eq!(p.boundary, Boundary::FreeField);
        assert_eq!(p.dt_min(), 0.01 / 200.0);
    }

    #[test]
    fn every_valid_boundary_passes() {
        let wall = |model| Boundary::RigidWall { model };
        for boundary in [
            wall(WallModel::Image),
            wall(WallModel::Panels {
                radius: 5.0,
                panels: 40,
            }),
            Boundary::CompliantPatch {
                radius: 1.0,
                panels: 10,
            },
            Boundary::RigidSphere {
                radius: 1.0,
                panels: 20,
            },
            Boundary::CompliantSphere {
                radius: 1.0,
                panels: 20,
            },
        ] {
            let p = FluidParams {
                boundary,
                ..FluidParams::default()
            };
            p.validate().unwrap_or_else(|e| panic!("{boundary:?}: {e}"));
        }
    }

    #[test]
    fn a_bad_value_names_its_field() {
        let d = FluidParams::default;
        let wall_panels = |radius, panels| Boundary::RigidWall {
            model: WallModel::Panels { radius, panels },
        };
        let cases: Vec<(FluidParams, &str)> = vec![
            (FluidParams { rho: 0.0, ..d() }, "rho"),
            (
                FluidParams {
                    rho: f64::NAN,
                    ..d()
                },
                "rho",
            ),
            (FluidParams { p_inf: -1.0, ..d() }, "p_inf"),
            (
                FluidParams {
                    gas: GasModel::Polytropic {
                        p_g0: 0.0,
                        gamma: 1.4,
                    },
                    ..d()
                },
                "gas.p_g0",
            ),
            (
                FluidParams {
                    gas: GasModel::Polytropic {
                        p_g0: 1.0,
                        gamma: 1.0,
                    },
                    ..d()
                },
                "gas.gamma",
            ),
            (
                FluidParams {
                    gas: GasModel::Vapour { p_v: 1.0 },
                    ..d()
                },
                "gas.p_v",
            ),
            (
                FluidParams {
                    gravity: Some(-9.81),
                    ..d()
                },
                "gravity",
            ),
            (FluidParams { r0: 0.0, ..d() }, "r0"),
            // the energy-integral start needs r0 <= r_max
            (FluidParams { r0: 1.2, ..d() }, "r0"),
            (FluidParams { r_max: -1.0, ..d() }, "r_max"),
            // gas too weak to reach r_max = 0.41 from r0 = 0.4: no real start speed
            (FluidParams { r_max: 0.41, ..d() }, "r_max"),
            (
                FluidParams {
                    z0: f64::INFINITY,
                    ..d()
                },
                "z0",
            ),
            (
                FluidParams {
                    bubble_panels: 3,
                    ..d()
                },
                "bubble_panels",
            ),
            (
                FluidParams {
                    bubble_panels: 2001,
                    ..d()
                },
                "bubble_panels",
            ),
            (
                FluidParams {
                    dphi_max: 0.0,
                    ..d()
                },
                "dphi_max",
            ),
            (
                FluidParams {
                    dt_max: f64::INFINITY,
                    ..d()
                },
                "dt_max",
            ),
            (
                FluidParams {
                    dt_min_ratio: 0.5,
                    ..d()
                },
                "dt_min_ratio",
            ),
            (
                FluidParams {
                    smoothing_interval: Some(0),
                    ..d()
                },
                "smoothing_interval",
            ),
            (
                FluidParams {
                    boundary: wall_panels(0.3, 20),
                    ..d()
                },
                "boundary.radius",
            ),
            (
                FluidParams {
                    boundary: wall_panels(5.0, 0),
                    ..d()
                },
                "boundary.panels",
            ),
            (
                FluidParams {
                    boundary: Boundary::RigidWall {
                        model: WallModel::Image,
                    },
                    z0: 0.4,
                    ..d()
                },
                "z0",
            ),
            (
                FluidParams {
                    boundary: Boundary::CompliantPatch {
                        radius: -1.0,
                        panels: 10,
                    },
                    ..d()
                },
                "boundary.radius",
            ),
            (
                FluidParams {
                    boundary: Boundary::CompliantPatch {
                        radius: 1.0,
                        panels: 3000,
                    },
                    ..d()
                },
                "boundary.panels",
            ),
            (
                FluidParams {
                    boundary: Boundary::RigidSphere {
                        radius: 1.0,
                        panels: 1,
                    },
                    ..d()
                },
                "boundary.panels",
            ),
            (
                FluidParams {
                    boundary: Boundary::CompliantSphere {
                        radius: 1.0,
                        panels: 10,
                    },
                    z0: 0.3,
                    ..d()
                },
                "z0",
            ),
        ];
        for (p, field) in &cases {
            assert_eq!(failing_field(p), *field, "{p:?}");
            // the message names the field as well
            let msg = p.validate().unwrap_err().to_string();
            assert!(msg.contains(&format!("`{field}`")), "{msg}");
        }
    }
}
