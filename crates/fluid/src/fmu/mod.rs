//! Adapter of the boundary-element bubble model to the FMI export layer's [`fmi2_slave::Model`]
//! trait, used by `fluid_fmu` and by the master's in-process path. The scene (the FMU's
//! `resources/scene.toml`, or the master's validated scene) is read once into a [`FluidConfig`];
//! scalar physical data are FMI parameters whose start values are the scene's.
//!
//! Interface (docs/ARCHITECTURE.md, "The FMU contract"): inputs `vn[i]` (normal velocity of the
//! structure at interface node i, positive into the fluid; with `canInterpolateInputs`, first
//! derivatives are used: `vn(t) = vn + dvn/dt (t - t_set)`), outputs `p[i]` (absolute interface
//! pressure), the bubble nodes `r_b[j]`, `z_b[j]` (north to south pole) and diagnostics; calculated
//! parameters `r_if[i]`, `z_if[i]`; parameters `m_if[i]`, the structure's mass per area behind each
//! interface node, for the locally reacting start (default 1e300: a rigid start).
//!
//! The variables are declared once, in [`FluidConfig`]'s [`Table`]; the modelDescription and
//! get/set both read it. The [`FluidModel`] is built once, at fmi2ExitInitializationMode, from
//! the parameters as set; the interface nodes are computed from the boundary's geometry before.
//!
//! A host step larger than the model's own step (`dt_next`) is sub-stepped internally. When the
//! poles meet the step completes with `collapsed = true` if it was the step's last sub-step, and
//! is discarded (fmi2Discard, terminated) at the collapse time otherwise; any later step is
//! discarded. An invalid surface discards the step at the last valid state with the reason logged.

use super::{
    interface_nodes, Boundary, BubbleEnd, BubbleModel, Diagnostics, FluidModel, FluidParams,
    FluidState, GasModel, Integrator, JetDirection, PressureMethod, StartCondition, Surface,
    TangentialDerivative, WallModel,
};
use fmi2_slave::bytes::{Decode, Encode, Reader, Writer};
use fmi2_slave::{
    Adapter, AdapterState, Config, DefaultExperiment, Fmu, Log, LogLevel, ModelDescription,
    ModelError, StepOutcome, Table, VarType,
};
use std::cell::Cell;
use std::path::Path;
use std::sync::Arc;

/// Plain-text documentation packed into the FMU.
pub const DOCUMENTATION: &str = "\
Axisymmetric potential-flow boundary-element model of a gas or vapour bubble (bubble-cosim).

Laplace's equation in the fluid; on the bubble Dphi/Dt = |grad phi|^2/2 + (p_inf - p_gas)/rho - g (z - z0),
Dx/Dt = grad phi; gas p_gas = p_g0 (V0/V)^gamma or constant vapour pressure. Linear panels,
azimuthal integrals by complete elliptic integrals, Heun predictor-corrector (the default) or
Bogacki-Shampine 3(2) with local error control (scene key numerics.integrator).

Step rule of Heun (scene key numerics.step_rule): the report's dt = dphi_max / (1 + q_max^2 / 2)
clamped to [dt_max/dt_min_ratio, dt_max] (step_rule = report), and by default
(step_rule = limited) in addition dt <= dphi_max / max|Dphi/Dt| and growth by at most a factor
1.25 per step from dt_min at the start. Bogacki-Shampine: dt_next is the error controller's
proposal for a local error below tolerance (node positions relative to the bubble's equivalent
radius, the potential relative to its largest value), within the same bounds; a step whose error
is too large is retried shorter within the communication step.

Inputs vn[i]: normal velocity of the structure (positive into the fluid), dphi/dn = -vn.
Outputs p[i]: absolute pressure p_inf - rho dphi/dt on the interface (linearised at the undisturbed
position). Diagnostics: z_north, z_south, volume, p_gas, speed_max, r_eq, dt_next, collapsed,
collapse_height, collapse_time (before the collapse: the poles' mid-point and the current time),
z_centroid, jet_direction (+1 up, -1 down, 0 none).
The FMU sub-steps any communication step larger than dt_next.

With fluid.model = \"spherical\" in the scene the same interface runs a spherical bubble of radius R and
centre z_b (Rayleigh-Plesset with translation; the wall by its image, a structure by its panels
alone; Dormand-Prince 5(4), numerics.ode_tol): z_north/z_south = z_b +- R, the run ends at the first
volume minimum; the step Jacobian dp/dvn behind step_jacobian as the boundary elements'
(docs/SPHERICAL.md).
";

/// Mass per area meaning "rigid" (the start value of `m_if[i]`).
pub const RIGID_MASS: f64 = 1e300;
/// The model identifier, also the identity sealed into serialised states.
pub const MODEL_IDENTIFIER: &str = "bubble_fluid";

mod adapter;
mod bubble;
mod config;
mod outputs;
mod params;
mod rules;
mod state_codec;
#[cfg(test)]
mod tests;

pub use adapter::{FluidAdapter, FmuState};
pub use bubble::BubbleState;
pub use config::{FluidConfig, Var};
pub use outputs::FluidOutput;
pub use params::{scene_params, Param, VN_LIMIT};
use params::{start_values, Tunables};
pub use rules::{scene_key, violation, FIELDS};
pub use state_codec::{state_bytes, state_from_bytes};

thread_local! {
    static MODEL_BUILDS: Cell<usize> = const { Cell::new(0) };
    static CONFIG_BUILDS: Cell<usize> = const { Cell::new(0) };
}

/// Debug counter: how many [`FluidModel`]s the adapter has built on this thread (a test checks
/// that a run builds each model once).
pub fn model_builds() -> usize {
    MODEL_BUILDS.with(Cell::get)
}

/// Debug counter: how many [`FluidConfig`]s (conversions of a scene) this thread has made (a
/// test checks that a command converts its scene once, and an FMU instance its own once).
pub fn config_builds() -> usize {
    CONFIG_BUILDS.with(Cell::get)
}

fn err(e: impl std::fmt::Display) -> ModelError {
    ModelError::new(e.to_string())
}

/// Read `resources/scene.toml` and convert it once into the instance's [`FluidConfig`] (its
/// rules broken: the scene's error, with the key path and line).
pub fn configure_from_resources(resources: Option<&Path>) -> Result<FluidConfig, ModelError> {
    scene::load_resources_configured(resources, &FluidConfig::new)
        .map(|(_, cfg)| cfg)
        .map_err(ModelError::new)
}

/// The fluid FMU model: the [`FluidAdapter`] behind the export layer's common [`Fmu`] body.
pub type FluidFmu = Fmu<FluidAdapter>;

/// Configure from a scene and build an instance (tests; the master builds its instances from
/// the configuration of its plan): the description and the model of one configuration.
pub fn from_scene(sc: &scene::Scene) -> Result<(ModelDescription, FluidFmu), ModelError> {
    FluidFmu::from_config(FluidConfig::new(sc).map_err(err)?)
}
