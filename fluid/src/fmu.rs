//! Adapter of the boundary-element bubble model to the FMI export layer's [`fmi2_slave::Model`]
//! trait, used by `fluid_fmu` and by the master's in-process path. The scene (the FMU's
//! `resources/scene.toml`, or the master's validated scene) is read once into a [`FluidConfig`];
//! scalar physical data are FMI parameters whose start values are the scene's.
//!
//! Interface (ARCHITECTURE.md section 2): inputs `vn[i]` (normal velocity of the structure at
//! interface node i, positive into the fluid; with `canInterpolateInputs`, first derivatives are
//! used: `vn(t) = vn + dvn/dt (t - t_set)`), outputs `p[i]` (absolute interface pressure), the
//! bubble nodes `r_b[j]`, `z_b[j]` (north to south pole) and diagnostics; calculated parameters
//! `r_if[i]`, `z_if[i]`; parameters `m_if[i]`, the structure's mass per area behind each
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
    Boundary, Diagnostics, FluidModel, FluidParams, FluidState, GasModel, JetDirection,
    PressureMethod, StartCondition, TangentialDerivative, WallModel,
};
use fmi2_slave::bytes::{Decode, Encode, Reader, Writer};
use fmi2_slave::{
    Adapter, AdapterState, Config, DefaultExperiment, Fmu, Log, LogLevel, ModelDescription,
    ModelError, StepOutcome, Table, VarType,
};
use std::cell::Cell;
use std::f64::consts::PI;
use std::path::Path;
use std::sync::Arc;

/// Plain-text documentation packed into the FMU.
pub const DOCUMENTATION: &str = "\
Axisymmetric potential-flow boundary-element model of a gas or vapour bubble (bubble-cosim).

Laplace's equation in the fluid; on the bubble Dphi/Dt = |grad phi|^2/2 + (p_inf - p_gas)/rho - g (z - z0),
Dx/Dt = grad phi; gas p_gas = p_g0 (V0/V)^gamma or constant vapour pressure. Linear panels,
azimuthal integrals by complete elliptic integrals, Heun predictor-corrector.

Step rule (scene key numerics.step_rule): the report's dt = dphi_max / (1 + q_max^2 / 2)
clamped to [dt_max/dt_min_ratio, dt_max] (step_rule = report), and by default
(step_rule = limited) in addition dt <= dphi_max / max|Dphi/Dt| and growth by at most a factor
1.25 per step from dt_min at the start.

Inputs vn[i]: normal velocity of the structure (positive into the fluid), dphi/dn = -vn.
Outputs p[i]: absolute pressure p_inf - rho dphi/dt on the interface (linearised at the undisturbed
position). Diagnostics: z_north, z_south, volume, p_gas, speed_max, r_eq, dt_next, collapsed,
collapse_height, collapse_time (before the collapse: the poles' mid-point and the current time),
z_centroid, jet_direction (+1 up, -1 down, 0 none).
The FMU sub-steps any communication step larger than dt_next.
";

/// Mass per area meaning "rigid" (the start value of `m_if[i]`).
pub const RIGID_MASS: f64 = 1e300;
/// The model identifier, also the identity sealed into serialised states.
pub const MODEL_IDENTIFIER: &str = "bubble_fluid";

fmi2_slave::outputs! {
    /// The scalar Real outputs, in value-reference order from 1000 (the typed diagnostics the
    /// master records: [`FluidOutput::ALL`] is the one name table).
    pub enum FluidOutput {
        /// height of the bubble's north pole
        ZNorth,
        /// height of the bubble's south pole
        ZSouth,
        /// bubble volume
        Volume,
        /// pressure in the bubble
        PGas,
        /// largest fluid speed on the bubble
        SpeedMax,
        /// equivalent radius (3V/(4 pi))^(1/3)
        REq,
        /// the model's next step by its step rule
        DtNext,
        /// height where the poles met (before the collapse: the mid-point of the poles)
        CollapseHeight,
        /// time when the poles met (before the collapse: the current time)
        CollapseTime,
        /// height of the bubble's centroid
        ZCentroid,
        /// +1 jet upward, -1 downward, 0 none yet
        JetDirection,
    }
}

impl FluidOutput {
    fn of(self, d: &Diagnostics, dt_next: f64) -> f64 {
        match self {
            FluidOutput::ZNorth => d.z_north,
            FluidOutput::ZSouth => d.z_south,
            FluidOutput::Volume => d.volume,
            FluidOutput::PGas => d.p_gas,
            FluidOutput::SpeedMax => d.speed_max,
            FluidOutput::REq => d.r_eq,
            FluidOutput::DtNext => dt_next,
            FluidOutput::CollapseHeight => d.collapse_height,
            FluidOutput::CollapseTime => d.collapse_time,
            FluidOutput::ZCentroid => d.centroid_z,
            FluidOutput::JetDirection => match d.jet {
                JetDirection::Up => 1.0,
                JetDirection::Down => -1.0,
                JetDirection::None => 0.0,
            },
        }
    }
}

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
}

/// Keys of the fluid's variable table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Var {
    /// A scalar parameter.
    Param(Param),
    /// Parameters `m_if[i]`.
    MIf,
    /// Inputs `vn[i]`.
    Vn,
    /// Outputs `p[i]`.
    P,
    /// A scalar Real output.
    Out(FluidOutput),
    /// The Boolean output `collapsed`.
    Collapsed,
    /// Outputs `r_b[j]`.
    Rb,
    /// Outputs `z_b[j]`.
    Zb,
    /// Calculated parameters `r_if[i]`.
    RIf,
    /// Calculated parameters `z_if[i]`.
    Zif,
}

/// What can be set before initialisation: the model parameters plus the Froude number (gravity
/// is derived from it, p_inf, rho and r_max when the model is built).
#[derive(Debug, Clone, PartialEq)]
struct Tunables {
    params: FluidParams,
    froude: Option<f64>,
}

impl Tunables {
    fn slot(&mut self, p: Param) -> Option<&mut f64> {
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
            _ => return None,
        })
    }

    fn get(&self, p: Param) -> Option<f64> {
        self.clone().slot(p).map(|x| *x)
    }

    /// The model parameters with gravity from the current Froude number.
    fn model_params(&self) -> FluidParams {
        let mut p = self.params.clone();
        p.gravity = self.froude.map(|fr| p.p_inf / (p.rho * fr * p.r_max));
        p
    }
}

thread_local! {
    static MODEL_BUILDS: Cell<usize> = const { Cell::new(0) };
}

/// Debug counter: how many [`FluidModel`]s the adapter has built on this thread (a test checks
/// that a run builds each model once).
pub fn model_builds() -> usize {
    MODEL_BUILDS.with(Cell::get)
}

fn err(e: impl std::fmt::Display) -> ModelError {
    ModelError::new(e.to_string())
}

/// Load `resources/scene.toml`.
pub fn scene_from_resources(resources: Option<&Path>) -> Result<scene::Scene, ModelError> {
    scene::load_resources(resources).map_err(ModelError::new)
}

/// The interface nodes of a boundary, from its geometry (the same node placement as the BEM's
/// structure nodes; a test checks them against [`FluidModel::interface_nodes`]).
fn interface_geometry(b: &Boundary) -> (Vec<f64>, Vec<f64>) {
    match *b {
        Boundary::CompliantSphere { radius, panels: n } => {
            let r = (0..=n)
                .map(|k| {
                    if k == 0 || k == n {
                        0.0
                    } else {
                        radius * (PI * k as f64 / n as f64).sin()
                    }
                })
                .collect();
            let z = (0..=n)
                .map(|k| -radius + radius * (PI * k as f64 / n as f64).cos())
                .collect();
            (r, z)
        }
        Boundary::CompliantPatch { radius, panels } => (
            (0..=panels)
                .map(|k| radius * k as f64 / panels as f64)
                .collect(),
            vec![0.0; panels + 1],
        ),
        _ => (Vec::new(), Vec::new()),
    }
}

/// FluidParams of a scene (the FMU's start values).
pub fn scene_params(sc: &scene::Scene) -> FluidParams {
    start_values(sc).model_params()
}

fn start_values(sc: &scene::Scene) -> Tunables {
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
        dt_min_ratio: sc.numerics.dt_min_ratio,
        tangential: match sc.numerics.tangential {
            scene::Tangential::Central => TangentialDerivative::CentralDifference,
            scene::Tangential::Spline => TangentialDerivative::Spline,
        },
        smoothing_interval: (sc.numerics.smoothing_interval > 0)
            .then_some(sc.numerics.smoothing_interval as usize),
        remesh: sc.numerics.remesh,
        pressure: match sc.numerics.pressure {
            scene::Pressure::Difference => PressureMethod::FiniteDifference,
            scene::Pressure::DphidtSolve => PressureMethod::DphiDtSolve,
        },
        step_limits: sc.numerics.step_rule == scene::StepRule::Limited,
        threads: (sc.numerics.threads > 0).then_some(sc.numerics.threads as usize),
        quadrature_tol: sc.numerics.quadrature_tol,
    };
    Tunables {
        params,
        froude: sc.froude(),
    }
}

/// The validated configuration of one fluid FMU: start values, node counts, interface geometry
/// and the variable table. Read once from the scene; instances share it.
#[derive(Debug)]
pub struct FluidConfig {
    start: Tunables,
    n_if: usize,
    n_b: usize,
    r_if: Vec<f64>,
    z_if: Vec<f64>,
    table: Table<Var>,
    description: ModelDescription,
}

impl FluidConfig {
    /// Validate the scene's fluid data and declare the variables.
    pub fn new(sc: &scene::Scene) -> Result<Self, ModelError> {
        let start = start_values(sc);
        start.model_params().validate().map_err(err)?;
        let (r_if, z_if) = interface_geometry(&start.params.boundary);
        let (n_if, n_b) = (r_if.len(), sc.bubble.panels + 1);
        let mut t = Table::new(Some("1"));
        let mut vr = 0;
        let mut param = |t: &mut Table<Var>, p: Param, name: &str, desc: &str| {
            if let Some(x) = start.get(p) {
                vr += 1;
                t.parameter(Var::Param(p), name, vr, x, desc);
            }
        };
        param(&mut t, Param::Rho, "rho", "fluid density");
        param(&mut t, Param::PInf, "p_inf", "ambient pressure");
        param(&mut t, Param::R0, "r0", "initial bubble radius");
        param(
            &mut t,
            Param::Z0,
            "z0",
            "initial height of the bubble centre",
        );
        param(
            &mut t,
            Param::RMax,
            "r_max",
            "maximum radius (energy-integral start)",
        );
        param(&mut t, Param::PG0, "p_g0", "initial gas pressure");
        param(&mut t, Param::Gamma, "gamma", "polytropic exponent");
        param(&mut t, Param::PV, "p_v", "vapour pressure");
        param(
            &mut t,
            Param::Froude,
            "froude",
            "Froude number p_inf/(rho g r_max)",
        );
        param(&mut t, Param::DphiMax, "dphi_max", "step rule constant");
        param(&mut t, Param::DtMax, "dt_max", "largest step");
        param(
            &mut t,
            Param::DtMinRatio,
            "dt_min_ratio",
            "dt_min = dt_max / dt_min_ratio",
        );
        t.parameter_array(Var::MIf, "m_if", 700_000, n_if, RIGID_MASS,
            "structure mass per area behind the interface node (locally reacting start); 1e300 = rigid");
        t.input_array(
            Var::Vn,
            "vn",
            100_000,
            n_if,
            0.0,
            "structure normal velocity, positive into the fluid (dphi/dn = -vn)",
        );
        t.output_array(
            Var::P,
            "p",
            200_000,
            n_if,
            "absolute pressure on the interface node",
        );
        FluidOutput::declare(&mut t, 1000, Var::Out);
        t.output(
            Var::Collapsed,
            "collapsed",
            2000,
            VarType::Boolean,
            "the poles have met",
        );
        t.output_array(
            Var::Rb,
            "r_b",
            300_000,
            n_b,
            "radial coordinate of bubble node (north to south)",
        );
        t.output_array(
            Var::Zb,
            "z_b",
            400_000,
            n_b,
            "axial coordinate of bubble node",
        );
        t.calculated_array(
            Var::RIf,
            "r_if",
            500_000,
            n_if,
            "radial coordinate of the interface node",
        );
        t.calculated_array(
            Var::Zif,
            "z_if",
            600_000,
            n_if,
            "axial coordinate of the interface node",
        );
        let description = ModelDescription {
            model_name: format!("{MODEL_IDENTIFIER} ({})", sc.case.name),
            model_identifier: MODEL_IDENTIFIER.into(),
            description: format!(
                "Axisymmetric boundary-element bubble model; scene {}",
                sc.case.name
            ),
            generation_tool: format!("bubble-cosim {}", env!("CARGO_PKG_VERSION")),
            version: env!("CARGO_PKG_VERSION").into(),
            can_interpolate_inputs: true,
            log_categories: vec![(
                "logFluid".into(),
                "Bubble model messages (sub-steps, collapse)".into(),
            )],
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: sc.time.t_end,
                step_size: sc.numerics.dt_max,
                tolerance: None,
            },
            variables: t.variables(),
        };
        description.check()?;
        Ok(FluidConfig {
            start,
            n_if,
            n_b,
            r_if,
            z_if,
            table: t,
            description,
        })
    }

    /// The modelDescription of this configuration.
    pub fn description(&self) -> &ModelDescription {
        &self.description
    }
}

/// The fluid model behind the FMU interface (the model-specific part of [`FluidFmu`]).
pub struct FluidAdapter {
    cfg: Arc<FluidConfig>,
    tun: Tunables,
    model: Option<FluidModel>,
    st: Snapshot,
    m_if: Vec<f64>,
    diag: Option<Diagnostics>,
    rb: Vec<f64>,
    zb: Vec<f64>,
    vn_now: Vec<f64>,
}

/// The time-varying part (FMU state).
#[derive(Debug, Clone)]
pub struct Snapshot {
    t: f64,
    state: Option<FluidState>,
    vn_in: Vec<f64>,
    vn_slope: Vec<f64>,
    t_set: f64,
}

impl AdapterState for Snapshot {
    fn time(&self) -> f64 {
        self.t
    }
}

/// The body of a serialised [`Snapshot`]. The [`FluidState`] goes in as its own `to_bytes` blob
/// (its fields include private enums of `fluid::model`; the model module is being split).
impl Encode for Snapshot {
    fn encode(&self, w: &mut Writer) {
        w.f64(self.t)
            .f64(self.t_set)
            .put(&self.vn_in)
            .put(&self.vn_slope);
        match &self.state {
            None => w.u8(0),
            Some(s) => w.u8(1).blob(&s.to_bytes()),
        };
    }
}

impl Decode for Snapshot {
    fn decode(r: &mut Reader<'_>) -> Result<Self, String> {
        let (t, t_set) = (r.f64()?, r.f64()?);
        let (vn_in, vn_slope) = (r.get()?, r.get()?);
        let state = match r.u8()? {
            0 => None,
            1 => Some(FluidState::from_bytes(r.blob()?).map_err(|e| e.to_string())?),
            b => return Err(format!("bad fluid state tag {b}")),
        };
        Ok(Snapshot {
            t,
            state,
            vn_in,
            vn_slope,
            t_set,
        })
    }
}

/// The fluid FMU model: the [`FluidAdapter`] behind the export layer's common [`Fmu`] body.
pub type FluidFmu = Fmu<FluidAdapter>;

/// The variable table for a scene.
pub fn describe_scene(sc: &scene::Scene) -> Result<ModelDescription, ModelError> {
    Ok(FluidConfig::new(sc)?.description)
}

/// Configure from an already validated scene and build an instance (the in-process path): the
/// description and the model of one configuration.
pub fn from_scene(sc: &scene::Scene) -> Result<(ModelDescription, FluidFmu), ModelError> {
    FluidFmu::from_config(FluidConfig::new(sc)?)
}

impl Config for FluidConfig {
    type Key = Var;
    fn declared(&self) -> (&Table<Var>, &ModelDescription) {
        (&self.table, &self.description)
    }
}

impl FluidAdapter {
    fn refresh(&mut self) {
        if let (Some(m), Some(s)) = (&self.model, &self.st.state) {
            self.diag = Some(m.diagnostics(s));
            let (r, z) = m.bubble_profile(s);
            self.rb.copy_from_slice(&r);
            self.zb.copy_from_slice(&z);
        }
    }

    fn output(&self, o: FluidOutput) -> f64 {
        let Some(d) = &self.diag else { return 0.0 };
        let dt_next = match (&self.model, &self.st.state) {
            (Some(m), Some(s)) if o == FluidOutput::DtNext => m.dt_next(s),
            _ => 0.0,
        };
        let v = o.of(d, dt_next);
        if v.is_finite() {
            v
        } else {
            0.0
        }
    }

    fn collapsed(&self) -> bool {
        self.diag.as_ref().is_some_and(|d| d.collapsed)
    }
}

impl Adapter for FluidAdapter {
    type Config = FluidConfig;
    type State = Snapshot;
    const IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    const STATE_FORMAT_VERSION: u32 = 2;

    fn new(cfg: &Arc<FluidConfig>) -> Result<Self, ModelError> {
        let (n_if, n_b) = (cfg.n_if, cfg.n_b);
        Ok(FluidAdapter {
            tun: cfg.start.clone(),
            model: None,
            st: Snapshot {
                t: 0.0,
                state: None,
                vn_in: vec![0.0; n_if],
                vn_slope: vec![0.0; n_if],
                t_set: 0.0,
            },
            m_if: vec![RIGID_MASS; n_if],
            diag: None,
            rb: vec![0.0; n_b],
            zb: vec![0.0; n_b],
            vn_now: vec![0.0; n_if],
            cfg: cfg.clone(),
        })
    }

    fn configure(resources: Option<&Path>) -> Result<FluidConfig, ModelError> {
        FluidConfig::new(&scene_from_resources(resources)?)
    }

    fn real(&self, key: Var, i: usize) -> Option<f64> {
        Some(match key {
            Var::Param(p) => self.tun.get(p)?,
            Var::MIf => self.m_if[i],
            Var::Vn => self.st.vn_in[i],
            Var::P => match (&self.model, &self.st.state) {
                (Some(m), Some(s)) => m.interface_pressure(s)[i],
                _ => self.tun.params.p_inf,
            },
            Var::Out(o) => self.output(o),
            Var::Rb => self.rb[i],
            Var::Zb => self.zb[i],
            Var::RIf => self.cfg.r_if[i],
            Var::Zif => self.cfg.z_if[i],
            Var::Collapsed => return None,
        })
    }

    fn set_real(&mut self, key: Var, i: usize, x: f64) -> Result<bool, ModelError> {
        match key {
            Var::Param(p) => match self.tun.slot(p) {
                Some(slot) => *slot = x,
                None => return Ok(false),
            },
            Var::Vn => {
                self.st.vn_in[i] = x;
                self.st.vn_slope[i] = 0.0;
                self.st.t_set = self.st.t;
            }
            Var::MIf if x.is_nan() || x <= 0.0 => {
                return Err(ModelError::new(format!(
                    "m_if[{}] = {x}: must be > 0",
                    i + 1
                )))
            }
            Var::MIf => self.m_if[i] = x,
            _ => return Ok(false),
        }
        Ok(true)
    }

    fn boolean(&self, key: Var, _: usize) -> Option<bool> {
        (key == Var::Collapsed).then(|| self.collapsed())
    }

    fn set_input_derivative(
        &mut self,
        key: Var,
        i: usize,
        order: i32,
        x: f64,
    ) -> Result<(), ModelError> {
        match (key, order) {
            (Var::Vn, 1) => {
                self.st.vn_slope[i] = x;
                self.st.t_set = self.st.t;
                Ok(())
            }
            (Var::Vn, _) => Err(ModelError::new(format!(
                "only first derivatives of vn are used (order {order})"
            ))),
            _ => Err(ModelError::new("not an input")),
        }
    }

    fn start_at(&mut self, start: f64) {
        self.st.t = start;
        self.st.t_set = start;
    }

    fn initialise(&mut self, _log: &dyn Log) -> Result<(), ModelError> {
        let p = self.tun.model_params();
        p.validate().map_err(err)?;
        let mut m = FluidModel::new(p).map_err(err)?;
        MODEL_BUILDS.with(|c| c.set(c.get() + 1));
        let n_if = self.cfg.n_if;
        let mass =
            (n_if > 0 && self.m_if.iter().any(|&x| x < 1e100)).then_some(self.m_if.as_slice());
        let mut s = m.initial_state(mass).map_err(err)?;
        s.t = self.st.t;
        self.model = Some(m);
        self.st.state = Some(s);
        self.refresh();
        Ok(())
    }

    fn step(&mut self, t: f64, h: f64, log: &dyn Log) -> Result<StepOutcome, ModelError> {
        if self.collapsed() {
            return Ok(StepOutcome::Discard {
                last_time: self.st.t,
                reason: "the bubble has collapsed".into(),
            });
        }
        let (Some(m), Some(s)) = (self.model.as_mut(), self.st.state.as_mut()) else {
            return Err(ModelError::new("not initialised"));
        };
        let t_end = t + h;
        let mut sub = 0usize;
        loop {
            let remaining = t_end - s.t;
            if remaining <= 1e-12 * t_end.abs().max(1.0) {
                break;
            }
            let rule = m.dt_next(s);
            // A host that follows dt_next asks for exactly one step (up to the rounding of t + h);
            // otherwise avoid a sliver at the end by splitting the last two steps evenly.
            let last_sub = remaining <= rule * (1.0 + 1e-9);
            let dt = if last_sub {
                remaining
            } else if remaining < 2.0 * rule {
                0.5 * remaining
            } else {
                rule
            };
            for i in 0..self.vn_now.len() {
                self.vn_now[i] = self.st.vn_in[i] + self.st.vn_slope[i] * (s.t - self.st.t_set);
            }
            if let Err(e) = m.step(s, dt, &self.vn_now, &self.st.vn_slope) {
                let last = s.t;
                self.st.t = last;
                self.refresh();
                return Ok(StepOutcome::Discard {
                    last_time: last,
                    reason: e.to_string(),
                });
            }
            sub += 1;
            if m.diagnostics(s).collapsed {
                let last = s.t;
                let final_sub = last_sub;
                self.st.t = if final_sub { t_end } else { last };
                self.refresh();
                if log.enabled("logFluid") {
                    log.log(
                        LogLevel::Info,
                        "logFluid",
                        &format!("poles met at t = {last}"),
                    );
                }
                return Ok(if final_sub {
                    StepOutcome::Complete
                } else {
                    StepOutcome::Discard {
                        last_time: last,
                        reason: format!("collapsed: the poles met at t = {last}"),
                    }
                });
            }
        }
        // The host's time is authoritative (no drift from summing sub-steps).
        s.t = t_end;
        self.st.t = t_end;
        if sub > 1 && log.enabled("logFluid") {
            log.log(
                LogLevel::Info,
                "logFluid",
                &format!("step to t = {t_end} in {sub} sub-steps"),
            );
        }
        self.refresh();
        Ok(StepOutcome::Complete)
    }

    fn state(&self) -> &Snapshot {
        &self.st
    }

    fn restore(&mut self, s: &Snapshot) {
        self.st = s.clone();
        self.refresh();
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_slave::{Model, NullLog};

    fn scene(name: &str) -> scene::Scene {
        let path = format!("{}/../scenes/{name}.toml", env!("CARGO_MANIFEST_DIR"));
        let sets = ["bubble.panels=16".to_owned()];
        scene::load_with_overrides(path, &sets).unwrap()
    }

    #[test]
    fn interface_nodes_from_the_geometry_are_the_models() {
        for name in ["membrane_dz", "compliant_sphere", "rigid_wall"] {
            let cfg = FluidConfig::new(&scene(name)).unwrap();
            let m = FluidModel::new(cfg.start.model_params()).unwrap();
            let (r, z) = m.interface_nodes();
            assert_eq!((r, z), (cfg.r_if.as_slice(), cfg.z_if.as_slice()), "{name}");
        }
    }

    #[test]
    fn resources_are_read_once_and_the_model_built_once() {
        let dir = std::env::temp_dir().join(format!("fluid_fmu_once_{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let text = scene("membrane_dz").to_toml_string();
        std::fs::write(dir.join(scene::RESOURCE_FILE), text).unwrap();
        let (p0, b0) = (scene::parse_count(), model_builds());
        let (desc, mut m) = FluidFmu::load(Some(&dir), "fluid").unwrap();
        assert_eq!(scene::parse_count() - p0, 1);
        assert_eq!(model_builds() - b0, 0, "no model before initialisation");
        assert!(desc.variables.iter().any(|v| v.name == "r_if[1]"));
        m.setup_experiment(0.0, None, None);
        m.exit_initialization_mode(&NullLog).unwrap();
        m.do_step(0.0, 1e-3, &NullLog).unwrap();
        assert_eq!(model_builds() - b0, 1);
        assert_eq!(scene::parse_count() - p0, 1);
        std::fs::remove_dir_all(&dir).unwrap();
    }

    #[test]
    fn serialised_states_carry_identity_and_checksum() {
        let (_, mut m) = from_scene(&scene("rigid_wall")).unwrap();
        m.exit_initialization_mode(&NullLog).unwrap();
        m.do_step(0.0, 1e-3, &NullLog).unwrap();
        let b = FluidFmu::serialize_state(&m.get_state());
        let back = FluidFmu::deserialize_state(&b).unwrap();
        assert_eq!(FluidFmu::serialize_state(&back), b);
        let mut bad = b.clone();
        let k = bad.len() / 2;
        bad[k] ^= 1;
        let e = FluidFmu::deserialize_state(&bad).unwrap_err();
        assert!(e.message.contains("checksum"), "{e}");
        let other = fmi2_slave::bytes::seal("bubble_structure", 2, &b);
        let e = FluidFmu::deserialize_state(&other).unwrap_err();
        assert!(e.message.contains("bubble_structure"), "{e}");
    }

    #[test]
    fn documented_diagnostics_before_the_collapse() {
        let (_, mut m) = from_scene(&scene("rigid_wall")).unwrap();
        m.exit_initialization_mode(&NullLog).unwrap();
        m.do_step(0.0, 1e-3, &NullLog).unwrap();
        let out = |o: FluidOutput| m.get_real(1000 + o.index() as u32).unwrap();
        let mid = 0.5 * (out(FluidOutput::ZNorth) + out(FluidOutput::ZSouth));
        assert!((out(FluidOutput::CollapseHeight) - mid).abs() < 1e-12);
        assert_eq!(out(FluidOutput::CollapseTime), m.time());
        let d = FluidOutput::CollapseHeight.description();
        assert!(d.contains("mid-point"), "{d}");
        // The documented default step rule is the scene's default.
        assert_eq!(scene::StepRule::default(), scene::StepRule::Limited);
        assert!(DOCUMENTATION.contains("by default\n(step_rule = limited)"));
    }
}
