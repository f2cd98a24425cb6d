//! Adapter of the boundary-element bubble model to the FMI export layer's [`fmi2_slave::Model`]
//! trait, used by `fluid_fmu` and by the master's in-process path. The model is built from the
//! scene in the FMU's `resources/scene.toml`; scalar physical data are FMI parameters whose start
//! values are the scene's.
//!
//! Interface (ARCHITECTURE.md section 2): inputs `vn[i]` (normal velocity of the structure at
//! interface node i, positive into the fluid; with `canInterpolateInputs`, first derivatives are
//! used: `vn(t) = vn + dvn/dt (t - t_set)`), outputs `p[i]` (absolute interface pressure), the
//! bubble nodes `r_b[j]`, `z_b[j]` (north to south pole) and diagnostics; calculated parameters
//! `r_if[i]`, `z_if[i]`; parameters `m_if[i]`, the structure's mass per area behind each
//! interface node, for the locally reacting start (default 1e300: a rigid start).
//!
//! A host step larger than the model's own step (`dt_next`) is sub-stepped internally. When the
//! poles meet the step completes with `collapsed = true` if it was the step's last sub-step, and
//! is discarded (fmi2Discard, terminated) at the collapse time otherwise; any later step is
//! discarded. An invalid surface discards the step at the last valid state with the reason logged.
#![allow(missing_docs)]

use super::{
    Boundary, Diagnostics, FluidModel, FluidParams, FluidState, GasModel, JetDirection,
    PressureMethod, StartCondition, TangentialDerivative, WallModel,
};
use fmi2_slave::{
    array_index, DefaultExperiment, InstantiateContext, Log, LogLevel, Model, ModelDescription,
    ModelError, StepOutcome, Value, ValueRef, VarType, Variability, Variable,
};
use std::path::Path;

/// Plain-text documentation packed into the FMU.
pub const DOCUMENTATION: &str = "\
Axisymmetric potential-flow boundary-element model of a gas or vapour bubble (bubble-cosim).

Laplace's equation in the fluid; on the bubble Dphi/Dt = |grad phi|^2/2 + (p_inf - p_gas)/rho - g (z - z0),
Dx/Dt = grad phi; gas p_gas = p_g0 (V0/V)^gamma or constant vapour pressure. Linear panels,
azimuthal integrals by complete elliptic integrals, Heun predictor-corrector, step
dt = dphi_max / (1 + q_max^2 / 2) clamped to [dt_max/dt_min_ratio, dt_max].

Inputs vn[i]: normal velocity of the structure (positive into the fluid), dphi/dn = -vn.
Outputs p[i]: absolute pressure p_inf - rho dphi/dt on the interface (linearised at the undisturbed
position). Diagnostics: z_north, z_south, volume, p_gas, speed_max, r_eq, dt_next, collapsed,
collapse_height, collapse_time, z_centroid, jet_direction (+1 up, -1 down, 0 none).
The FMU sub-steps any communication step larger than dt_next.
";

const VR_VN: u32 = 100_000;
const VR_P: u32 = 200_000;
const VR_RB: u32 = 300_000;
const VR_ZB: u32 = 400_000;
const VR_R_IF: u32 = 500_000;
const VR_Z_IF: u32 = 600_000;
const VR_M_IF: u32 = 700_000;
const VR_OUT: u32 = 1000;
const VR_COLLAPSED: u32 = 2000;
/// Mass per area meaning "rigid" (the start value of `m_if[i]`).
pub const RIGID_MASS: f64 = 1e300;

/// Scalar outputs in value-reference order from `VR_OUT` (the master's FLUID_DIAGNOSTICS order).
pub const OUTPUTS: [(&str, &str); 11] = [
    ("z_north", "height of the bubble's north pole"),
    ("z_south", "height of the bubble's south pole"),
    ("volume", "bubble volume"),
    ("p_gas", "pressure in the bubble"),
    ("speed_max", "largest fluid speed on the bubble"),
    ("r_eq", "equivalent radius (3V/(4 pi))^(1/3)"),
    ("dt_next", "the model's next step by its step rule"),
    (
        "collapse_height",
        "height where the poles met (0 before the collapse)",
    ),
    ("collapse_time", "time when the poles met (0 before)"),
    ("z_centroid", "height of the bubble's centroid"),
    ("jet_direction", "+1 jet upward, -1 downward, 0 none yet"),
];

#[derive(Debug, Clone)]
struct Param {
    name: &'static str,
    value: f64,
    description: &'static str,
}

fn err(e: impl std::fmt::Display) -> ModelError {
    ModelError::new(e.to_string())
}

/// Load `resources/scene.toml`.
pub fn scene_from_resources(resources: Option<&Path>) -> Result<scene::Scene, ModelError> {
    scene::load_resources(resources).map_err(ModelError::new)
}

fn initial_params(sc: &scene::Scene) -> Vec<Param> {
    let mut v = vec![
        Param {
            name: "rho",
            value: sc.fluid.rho,
            description: "fluid density",
        },
        Param {
            name: "p_inf",
            value: sc.fluid.p_inf,
            description: "ambient pressure",
        },
        Param {
            name: "r0",
            value: sc.bubble.r0,
            description: "initial bubble radius",
        },
        Param {
            name: "z0",
            value: sc.bubble.z0,
            description: "initial height of the bubble centre",
        },
        Param {
            name: "r_max",
            value: sc.bubble.r_max,
            description: "maximum radius (energy-integral start)",
        },
    ];
    match sc.gas {
        scene::Gas::Polytropic { p_g0, gamma } => {
            v.push(Param {
                name: "p_g0",
                value: p_g0,
                description: "initial gas pressure",
            });
            v.push(Param {
                name: "gamma",
                value: gamma,
                description: "polytropic exponent",
            });
        }
        scene::Gas::Vapour { p_v } => {
            v.push(Param {
                name: "p_v",
                value: p_v,
                description: "vapour pressure",
            });
        }
    }
    if let Some(fr) = sc.froude() {
        v.push(Param {
            name: "froude",
            value: fr,
            description: "Froude number p_inf/(rho g r_max)",
        });
    }
    v.push(Param {
        name: "dphi_max",
        value: sc.numerics.dphi_max,
        description: "step rule constant",
    });
    v.push(Param {
        name: "dt_max",
        value: sc.numerics.dt_max,
        description: "largest step",
    });
    v.push(Param {
        name: "dt_min_ratio",
        value: sc.numerics.dt_min_ratio,
        description: "dt_min = dt_max / dt_min_ratio",
    });
    v
}

fn value(params: &[Param], name: &str) -> f64 {
    params
        .iter()
        .find(|p| p.name == name)
        .map(|p| p.value)
        .unwrap_or(f64::NAN)
}

/// FluidParams of a scene (the FMU's start values).
pub fn scene_params(sc: &scene::Scene) -> FluidParams {
    fluid_params(sc, &initial_params(sc))
}

/// FluidParams from the scene and the current parameter values.
fn fluid_params(sc: &scene::Scene, params: &[Param]) -> FluidParams {
    let v = |n: &str| value(params, n);
    let gas = match sc.gas {
        scene::Gas::Polytropic { .. } => GasModel::Polytropic {
            p_g0: v("p_g0"),
            gamma: v("gamma"),
        },
        scene::Gas::Vapour { .. } => GasModel::Vapour { p_v: v("p_v") },
    };
    let gravity = sc
        .froude()
        .map(|_| v("p_inf") / (v("rho") * v("froude") * v("r_max")));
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
    FluidParams {
        rho: v("rho"),
        p_inf: v("p_inf"),
        gas,
        gravity,
        r0: v("r0"),
        z0: v("z0"),
        r_max: v("r_max"),
        start: match sc.bubble.start {
            scene::Start::Energy => StartCondition::EnergyIntegral,
            scene::Start::Rest => StartCondition::AtRest,
        },
        bubble_panels: sc.bubble.panels,
        boundary,
        dphi_max: v("dphi_max"),
        dt_max: v("dt_max"),
        dt_min_ratio: v("dt_min_ratio"),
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
    }
}

/// The fluid FMU model.
pub struct FluidFmu {
    scene: scene::Scene,
    params: Vec<Param>,
    n_if: usize,
    n_b: usize,
    model: Option<FluidModel>,
    st: Snapshot,
    r_if: Vec<f64>,
    z_if: Vec<f64>,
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

impl FluidFmu {
    /// The variable table for a scene.
    pub fn describe_scene(sc: &scene::Scene) -> Result<ModelDescription, ModelError> {
        let params = initial_params(sc);
        let n_if = if sc.boundary.is_compliant() {
            sc.boundary.panels() + 1
        } else {
            0
        };
        let n_b = sc.bubble.panels + 1;
        let mut vars = Vec::new();
        for (k, p) in params.iter().enumerate() {
            vars.push(
                Variable::parameter(
                    p.name,
                    1 + k as u32,
                    Value::Real(p.value),
                    Variability::Fixed,
                )
                .with_description(p.description)
                .with_unit("1"),
            );
        }
        for i in 0..n_if {
            vars.push(
                Variable::parameter(&format!("m_if[{}]", i + 1), VR_M_IF + i as u32, Value::Real(RIGID_MASS), Variability::Fixed)
                    .with_description("structure mass per area behind the interface node (locally reacting start); 1e300 = rigid")
                    .with_unit("1"),
            );
        }
        for i in 0..n_if {
            vars.push(
                Variable::input(
                    &format!("vn[{}]", i + 1),
                    VR_VN + i as u32,
                    Value::Real(0.0),
                )
                .with_description(
                    "structure normal velocity, positive into the fluid (dphi/dn = -vn)",
                )
                .with_unit("1"),
            );
        }
        for i in 0..n_if {
            vars.push(
                Variable::output(&format!("p[{}]", i + 1), VR_P + i as u32, VarType::Real)
                    .with_description("absolute pressure on the interface node")
                    .with_unit("1"),
            );
        }
        for (k, (name, d)) in OUTPUTS.iter().enumerate() {
            vars.push(
                Variable::output(name, VR_OUT + k as u32, VarType::Real)
                    .with_description(d)
                    .with_unit("1"),
            );
        }
        vars.push(
            Variable::output("collapsed", VR_COLLAPSED, VarType::Boolean)
                .with_description("the poles have met"),
        );
        for j in 0..n_b {
            vars.push(
                Variable::output(&format!("r_b[{}]", j + 1), VR_RB + j as u32, VarType::Real)
                    .with_description("radial coordinate of bubble node (north to south)")
                    .with_unit("1"),
            );
        }
        for j in 0..n_b {
            vars.push(
                Variable::output(&format!("z_b[{}]", j + 1), VR_ZB + j as u32, VarType::Real)
                    .with_description("axial coordinate of bubble node")
                    .with_unit("1"),
            );
        }
        for (base, vr0, d) in [
            ("r_if", VR_R_IF, "radial coordinate of the interface node"),
            ("z_if", VR_Z_IF, "axial coordinate of the interface node"),
        ] {
            for i in 0..n_if {
                vars.push(
                    Variable::calculated_parameter(
                        &format!("{base}[{}]", i + 1),
                        vr0 + i as u32,
                        VarType::Real,
                    )
                    .with_description(d)
                    .with_unit("1"),
                );
            }
        }
        let d = ModelDescription {
            model_name: format!("bubble_fluid ({})", sc.case.name),
            model_identifier: "bubble_fluid".into(),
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
            variables: vars,
        };
        d.check()?;
        Ok(d)
    }

    /// Build from a scene (in-process path and `instantiate`).
    pub fn from_scene(sc: scene::Scene) -> Result<Self, ModelError> {
        let params = initial_params(&sc);
        let n_if = if sc.boundary.is_compliant() {
            sc.boundary.panels() + 1
        } else {
            0
        };
        let n_b = sc.bubble.panels + 1;
        let fp = fluid_params(&sc, &params);
        fp.validate().map_err(err)?;
        // The interface nodes depend on the geometry only: known from instantiation on, so a
        // master can read them in Initialization Mode (before it sets m_if[i]).
        let probe = FluidModel::new(fp).map_err(err)?;
        let (r, z) = probe.interface_nodes();
        let (r_if, z_if) = (r.to_vec(), z.to_vec());
        Ok(FluidFmu {
            scene: sc,
            params,
            n_if,
            n_b,
            model: None,
            st: Snapshot {
                t: 0.0,
                state: None,
                vn_in: vec![0.0; n_if],
                vn_slope: vec![0.0; n_if],
                t_set: 0.0,
            },
            r_if,
            z_if,
            m_if: vec![RIGID_MASS; n_if],
            diag: None,
            rb: vec![0.0; n_b],
            zb: vec![0.0; n_b],
            vn_now: vec![0.0; n_if],
        })
    }

    fn refresh(&mut self) {
        if let (Some(m), Some(s)) = (&self.model, &self.st.state) {
            self.diag = Some(m.diagnostics(s));
            let (r, z) = m.bubble_profile(s);
            self.rb.copy_from_slice(&r);
            self.zb.copy_from_slice(&z);
        }
    }

    fn output(&self, k: usize) -> f64 {
        let Some(d) = &self.diag else { return 0.0 };
        let v = match k {
            0 => d.z_north,
            1 => d.z_south,
            2 => d.volume,
            3 => d.p_gas,
            4 => d.speed_max,
            5 => d.r_eq,
            6 => match (&self.model, &self.st.state) {
                (Some(m), Some(s)) => m.dt_next(s),
                _ => 0.0,
            },
            7 => d.collapse_height,
            8 => d.collapse_time,
            9 => d.centroid_z,
            10 => match d.jet {
                JetDirection::Up => 1.0,
                JetDirection::Down => -1.0,
                JetDirection::None => 0.0,
            },
            _ => f64::NAN,
        };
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

impl Model for FluidFmu {
    type State = Snapshot;
    const STATE_FORMAT_VERSION: u32 = 1;

    fn describe(resources: Option<&Path>) -> Result<ModelDescription, ModelError> {
        Self::describe_scene(&scene_from_resources(resources)?)
    }

    fn instantiate(ctx: InstantiateContext<'_>) -> Result<Self, ModelError> {
        Self::from_scene(scene_from_resources(ctx.resources.as_deref())?)
    }

    fn get_real(&self, vr: ValueRef) -> Result<f64, ModelError> {
        if (1..=self.params.len() as u32).contains(&vr) {
            return Ok(self.params[vr as usize - 1].value);
        }
        let (ni, nb) = (self.n_if, self.n_b);
        if let Some(i) = array_index(vr, VR_VN, ni) {
            return Ok(self.st.vn_in[i]);
        }
        if let Some(i) = array_index(vr, VR_P, ni) {
            return Ok(match (&self.model, &self.st.state) {
                (Some(m), Some(s)) => m.interface_pressure(s)[i],
                _ => value(&self.params, "p_inf"),
            });
        }
        if let Some(j) = array_index(vr, VR_RB, nb) {
            return Ok(self.rb[j]);
        }
        if let Some(j) = array_index(vr, VR_ZB, nb) {
            return Ok(self.zb[j]);
        }
        if let Some(i) = array_index(vr, VR_R_IF, ni) {
            return Ok(self.r_if[i]);
        }
        if let Some(i) = array_index(vr, VR_Z_IF, ni) {
            return Ok(self.z_if[i]);
        }
        if let Some(i) = array_index(vr, VR_M_IF, ni) {
            return Ok(self.m_if[i]);
        }
        if let Some(k) = array_index(vr, VR_OUT, OUTPUTS.len()) {
            return Ok(self.output(k));
        }
        Err(ModelError::new(format!("no Real variable {vr}")))
    }

    fn set_real(&mut self, vr: ValueRef, x: f64) -> Result<(), ModelError> {
        if (1..=self.params.len() as u32).contains(&vr) {
            self.params[vr as usize - 1].value = x;
            return Ok(());
        }
        if let Some(i) = array_index(vr, VR_VN, self.n_if) {
            self.st.vn_in[i] = x;
            self.st.vn_slope[i] = 0.0;
            self.st.t_set = self.st.t;
            return Ok(());
        }
        if let Some(i) = array_index(vr, VR_M_IF, self.n_if) {
            if x.is_nan() || x <= 0.0 {
                return Err(ModelError::new(format!(
                    "m_if[{}] = {x}: must be > 0",
                    i + 1
                )));
            }
            self.m_if[i] = x;
            return Ok(());
        }
        Err(ModelError::new(format!("Real variable {vr} cannot be set")))
    }

    fn get_boolean(&self, vr: ValueRef) -> Result<bool, ModelError> {
        if vr == VR_COLLAPSED {
            Ok(self.collapsed())
        } else {
            Err(ModelError::new(format!("no Boolean variable {vr}")))
        }
    }

    fn set_real_input_derivative(
        &mut self,
        vr: ValueRef,
        order: i32,
        x: f64,
    ) -> Result<(), ModelError> {
        match (array_index(vr, VR_VN, self.n_if), order) {
            (Some(i), 1) => {
                self.st.vn_slope[i] = x;
                self.st.t_set = self.st.t;
                Ok(())
            }
            (Some(_), _) => Err(ModelError::new(format!(
                "only first derivatives of vn are used (order {order})"
            ))),
            _ => Err(ModelError::new(format!("vr {vr} is not an input"))),
        }
    }

    fn setup_experiment(&mut self, start: f64, _stop: Option<f64>, _tol: Option<f64>) {
        self.st.t = start;
        self.st.t_set = start;
    }

    fn exit_initialization_mode(&mut self, _log: &dyn Log) -> Result<(), ModelError> {
        let p = fluid_params(&self.scene, &self.params);
        p.validate().map_err(err)?;
        let mut m = FluidModel::new(p).map_err(err)?;
        let mass =
            (self.n_if > 0 && self.m_if.iter().any(|&x| x < 1e100)).then_some(self.m_if.as_slice());
        let mut s = m.initial_state(mass).map_err(err)?;
        s.t = self.st.t;
        let (r, z) = m.interface_nodes();
        self.r_if = r.to_vec();
        self.z_if = z.to_vec();
        self.model = Some(m);
        self.st.state = Some(s);
        self.refresh();
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &dyn Log) -> Result<StepOutcome, ModelError> {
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

    fn reset(&mut self) -> Result<(), ModelError> {
        *self = Self::from_scene(self.scene.clone())?;
        Ok(())
    }

    fn time(&self) -> f64 {
        self.st.t
    }

    fn get_state(&self) -> Snapshot {
        self.st.clone()
    }

    fn set_state(&mut self, s: &Snapshot) {
        self.st = s.clone();
        self.refresh();
    }

    fn serialize_state(s: &Snapshot) -> Vec<u8> {
        let mut w = fmi2_slave::bytes::Writer::new();
        w.f64(s.t).f64(s.t_set).f64s(&s.vn_in).f64s(&s.vn_slope);
        let body = s.state.as_ref().map(|x| x.to_bytes()).unwrap_or_default();
        w.u64(body.len() as u64);
        w.buf.extend_from_slice(&body);
        w.finish()
    }

    fn deserialize_state(b: &[u8]) -> Result<Snapshot, ModelError> {
        let mut r = fmi2_slave::bytes::Reader::new(b);
        let t = r.f64().map_err(err)?;
        let t_set = r.f64().map_err(err)?;
        let vn_in = r.f64s().map_err(err)?;
        let vn_slope = r.f64s().map_err(err)?;
        let n = r.u64().map_err(err)? as usize;
        let body = r.take(n).map_err(err)?;
        r.finish().map_err(err)?;
        let state = if n == 0 {
            None
        } else {
            Some(FluidState::from_bytes(body).map_err(err)?)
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
