//! Error type of the structure crate.

use thiserror::Error;

/// Everything that can go wrong when building or advancing a structural model.
///
/// Messages name the offending parameter, its value and the valid range.
#[derive(Debug, Error, Clone, PartialEq)]
#[non_exhaustive]
pub enum StructureError {
    /// A scalar parameter is outside its valid range.
    #[error("invalid parameter `{name}` = {value}: must be {valid}")]
    InvalidParameter {
        /// Parameter name, e.g. `materials[1].nu`.
        name: String,
        /// The rejected value.
        value: f64,
        /// Human-readable valid range, e.g. `in (-1, 0.5)`.
        valid: String,
    },
    /// The mesh is not usable (bad connectivity, inverted element, ...).
    #[error("invalid mesh: {0}")]
    InvalidMesh(String),
    /// An input slice has the wrong length.
    #[error("length mismatch for `{name}`: got {got}, expected {expected}")]
    LengthMismatch {
        /// Which argument.
        name: &'static str,
        /// Length received.
        got: usize,
        /// Length required.
        expected: usize,
    },
    /// A matrix that should be positive definite has a non-positive pivot.
    #[error("matrix not positive definite: pivot {pivot} at equation {equation} ({context})")]
    NotPositiveDefinite {
        /// Equation (in solver ordering) where the factorisation failed.
        equation: usize,
        /// The offending pivot.
        pivot: f64,
        /// What was being factorised.
        context: &'static str,
    },
    /// A serialized state could not be decoded.
    #[error("cannot decode structure state: {0}")]
    BadState(String),
    /// Non-finite input (NaN or infinite pressure or step).
    #[error("non-finite input in `{0}`")]
    NonFinite(&'static str),
    /// The model has no such option.
    #[error("{0}")]
    Unsupported(&'static str),
}

/// Helper to build [`StructureError::InvalidParameter`].
pub(crate) fn invalid(name: impl Into<String>, value: f64, valid: &str) -> StructureError {
    StructureError::InvalidParameter {
        name: name.into(),
        value,
        valid: valid.to_string(),
    }
}
