//! Two small benchmark systems for the development of coupling schemes, each split into two
//! participants that follow the naming contract of the master's generic pair runner:
//!
//! - participant A has Real inputs `x[1..=nx]` and Real outputs `y[1..=ny]`,
//! - participant B has Real inputs `y[1..=ny]` and Real outputs `x[1..=nx]`,
//!
//! indexed with brackets, 1-based, value references contiguous in index order. Both participants
//! of a pair have a fixed communication step (no `dt_next`), and their outputs are valid right
//! after `fmi2ExitInitializationMode`.
//!
//! - [`two_mass`]: a linear two-mass spring-damper chain split at the coupling spring, with a
//!   closed-form solution and a monolithic reference of the same time integrator (the solution a
//!   converged implicit coupling with linear input interpolation must reproduce).
//! - [`elastic_tube`]: the 1-D elastic tube of the preCICE tutorials (incompressible quasi-1-D
//!   flow in a tube whose cross section follows an algebraic tube law), with a monolithic
//!   reference (joint Newton on fluid and tube law).
//!
//! These are test models, not product FMUs: they live under `tests/` and are exported by the
//! one-line cdylib crates `two_mass_a_fmu`, `two_mass_b_fmu`, `tube_fluid_fmu`, `tube_solid_fmu`.
// Stencils and small dense kernels read better with indices (as in `fluid` and `structure`).

pub mod elastic_tube;
pub mod two_mass;

use fmi2_slave::ModelError;

/// `Ok(x)` if `x` is finite and strictly positive, else a [`ModelError`] naming the parameter.
/// Shared by both benchmarks so every bad parameter is refused the same way (no panic, no NaN
/// propagating into a step).
pub(crate) fn positive(name: &str, x: f64) -> Result<f64, ModelError> {
    if x.is_finite() && x > 0.0 {
        Ok(x)
    } else {
        Err(ModelError::new(format!(
            "{name} = {x}: must be finite and > 0"
        )))
    }
}

/// `Ok(x)` if `x` is finite and not negative.
pub(crate) fn non_negative(name: &str, x: f64) -> Result<f64, ModelError> {
    if x.is_finite() && x >= 0.0 {
        Ok(x)
    } else {
        Err(ModelError::new(format!(
            "{name} = {x}: must be finite and >= 0"
        )))
    }
}

/// `Ok(x)` if `x` is finite.
pub(crate) fn finite(name: &str, x: f64) -> Result<f64, ModelError> {
    if x.is_finite() {
        Ok(x)
    } else {
        Err(ModelError::new(format!("{name} = {x}: must be finite")))
    }
}
