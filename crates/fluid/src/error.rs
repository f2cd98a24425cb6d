//! Error type of the fluid crate.

use thiserror::Error;

/// Why a bubble surface was rejected.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum SurfaceFailure {
    /// A coordinate or potential became NaN or infinite.
    NonFinite,
    /// An interior node reached or crossed the axis r = 0.
    AxisCrossing,
    /// Two non-adjacent panels intersect.
    SelfIntersection,
    /// A node reached or crossed the wall z = 0.
    WallCrossing,
    /// A node entered the sphere.
    SphereCrossing,
    /// The integral-equation matrix was singular.
    SingularMatrix,
}

impl SurfaceFailure {
    /// Short name used in messages and logs.
    pub fn name(self) -> &'static str {
        match self {
            SurfaceFailure::NonFinite => "non-finite value",
            SurfaceFailure::AxisCrossing => "node crossed the axis",
            SurfaceFailure::SelfIntersection => "surface self-intersection",
            SurfaceFailure::WallCrossing => "node crossed the wall",
            SurfaceFailure::SphereCrossing => "node entered the sphere",
            SurfaceFailure::SingularMatrix => "singular integral-equation matrix",
        }
    }
}

/// Errors of the fluid model.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum FluidError {
    /// A parameter is out of its valid range.
    #[error("invalid parameter `{field}` = {value}: {valid}")]
    InvalidParameter {
        /// Field name in `FluidParams` (`gas.p_g0`, `boundary.radius` for fields of its enums;
        /// `froude` for the adapter's Froude number).
        field: &'static str,
        /// The offending value.
        value: String,
        /// What would be valid, completing "`field` = value: ..." (`must be > 0 and finite`);
        /// other fields are named in backticks, so an adapter can rename them (scene key paths).
        valid: String,
    },
    /// A step input had the wrong length or a non-finite value.
    #[error("invalid input: {0}")]
    InvalidInput(String),
    /// The surface became invalid; the state was left at the last valid state.
    #[error("bubble surface invalid at t = {t}: {}", reason.name())]
    InvalidSurface {
        /// What went wrong.
        reason: SurfaceFailure,
        /// Time of the last valid state.
        t: f64,
    },
    /// The run already ended (collapse or failure); no further steps.
    #[error("the run has ended ({0}); no further steps")]
    Terminated(&'static str),
}
