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
//! These are test models, not product FMUs: they live under `testing/` and are exported by the
//! one-line cdylib crates `two_mass_a_fmu`, `two_mass_b_fmu`, `tube_fluid_fmu`, `tube_solid_fmu`.
//! The two-mass participants are written on the export layer's `Adapter` + `Table` (as the
//! product FMUs are), so `fmi2_slave::Fmu` does their get/set, reset and state serialisation;
//! the tube participants implement `fmi2_slave::Model` directly, because their directional
//! derivatives are answered to any host (`Fmu` answers them only behind its `step_jacobian`
//! switch) and the solid's output read can fail with a reason (an adapter's read cannot).
// Stencils and small dense kernels read better with indices (as in `fluid` and `structure`).

pub mod elastic_tube;
pub mod two_mass;

use fmi2_slave::{
    Decl, DefaultExperiment, ModelDescription, ModelError, Table, ValueRef, Variable,
};

/// The modelDescription of a benchmark participant, checked: what the four FMUs share (the
/// generation tool, the crate's version, the `logStep` category, no resources) around their own
/// identifier, description, capabilities, experiment and variables.
pub(crate) fn description(
    id: &str,
    description: &str,
    can_interpolate_inputs: bool,
    provides_directional_derivative: bool,
    default_experiment: DefaultExperiment,
    variables: Vec<Variable>,
) -> Result<ModelDescription, ModelError> {
    let d = ModelDescription {
        model_name: id.into(),
        model_identifier: id.into(),
        description: description.into(),
        generation_tool: "bubble-cosim fmi2_slave".into(),
        version: env!("CARGO_PKG_VERSION").into(),
        can_interpolate_inputs,
        provides_directional_derivative,
        log_categories: vec![("logStep".into(), "Per-step messages".into())],
        default_experiment,
        variables,
        resources_identity: String::new(),
        sizes: Vec::new(),
    };
    d.check()?;
    Ok(d)
}

/// A scalar continuous Real input in a [`Table`], named as given (`x[1]`): the table declares
/// inputs as arrays only, so this is a one-element array made a scalar, which lets the elements
/// of one interface array carry their own descriptions and units.
pub(crate) fn scalar_input<'t, K: Copy>(
    t: &'t mut Table<K>,
    key: K,
    name: &str,
    vr: ValueRef,
    start: f64,
    desc: &str,
) -> &'t mut Decl<K> {
    let d = t.input_array(key, name, vr, 1, start, desc);
    d.len = None;
    d
}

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

/// What the tests of both benchmarks share.
#[cfg(test)]
pub(crate) mod test_util {
    use fmi2_slave::{Causality, InstantiateContext, Model, ModelDescription, ValueRef};

    /// An in-process instance of `M`, without resources.
    pub fn instance<M: Model>() -> M {
        let d = M::describe(None).unwrap();
        M::instantiate(InstantiateContext {
            instance_name: "t",
            resources: None,
            description: &d,
        })
        .unwrap()
    }

    /// The value reference and causality of the variable `name` of `d`.
    pub fn find(d: &ModelDescription, name: &str) -> (ValueRef, Causality) {
        d.variables
            .iter()
            .find(|v| v.name == name)
            .map(|v| (v.vr, v.causality))
            .unwrap()
    }
}
