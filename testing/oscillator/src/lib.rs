//! A damped oscillator `m x'' + c x' + k x = F(t)` as a model of the FMI export layer.
//!
//! It exists to test `fmi2_slave` end to end (it is packed as an FMU in the tests, never shipped):
//! parameters of both variabilities, a Real input with input derivatives (F(t) = F + dF/dt (t -
//! t_set)), outputs, a String and a Boolean, internal sub-stepping by RK4 with a step no larger
//! than `dt_internal`, a state snapshot, and fault injection (`fault` = 1 panics inside fmi2DoStep,
//! 2 returns a model error, 3 discards steps past `t_fault`) so that the runtime's handling of
//! each can be tested from a host.

use fmi2_slave::bytes::{Reader, Writer};
use fmi2_slave::{
    DefaultExperiment, InstantiateContext, Log, LogLevel, Model, ModelDescription, ModelError,
    StepOutcome, Value, ValueRef, VarType, Variability, Variable,
};
use std::path::Path;

/// Value references.
pub mod vr {
    pub const MASS: u32 = 1;
    pub const STIFFNESS: u32 = 2;
    pub const DAMPING: u32 = 3;
    pub const X0: u32 = 4;
    pub const V0: u32 = 5;
    pub const DT_INTERNAL: u32 = 6;
    pub const FORCE: u32 = 10;
    pub const X: u32 = 20;
    pub const V: u32 = 21;
    pub const ENERGY: u32 = 22;
    pub const NATURAL_FREQUENCY: u32 = 23;
    pub const FAULT: u32 = 30;
    pub const T_FAULT: u32 = 7;
    pub const LABEL: u32 = 40;
    pub const MOVING: u32 = 50;
}

/// Parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    pub m: f64,
    pub k: f64,
    pub c: f64,
    pub x0: f64,
    pub v0: f64,
    pub dt_internal: f64,
}

impl Default for Params {
    fn default() -> Self {
        Params {
            m: 1.0,
            k: 4.0 * std::f64::consts::PI * std::f64::consts::PI,
            c: 0.4,
            x0: 1.0,
            v0: 0.0,
            dt_internal: 1e-3,
        }
    }
}

/// Closed-form free response (F = 0) of the underdamped oscillator.
pub fn closed_form(p: &Params, t: f64) -> (f64, f64) {
    let wn = (p.k / p.m).sqrt();
    let zeta = p.c / (2.0 * (p.k * p.m).sqrt());
    assert!(zeta < 1.0, "closed form written for the underdamped case");
    let wd = wn * (1.0 - zeta * zeta).sqrt();
    let s = zeta * wn;
    let a = p.x0;
    let b = (p.v0 + s * p.x0) / wd;
    let e = (-s * t).exp();
    let (sn, cs) = (wd * t).sin_cos();
    let x = e * (a * cs + b * sn);
    let v = e * (-s * (a * cs + b * sn) + (-a * wd * sn + b * wd * cs));
    (x, v)
}

/// The time-varying part: cheap to clone.
#[derive(Debug, Clone, PartialEq)]
pub struct State {
    pub t: f64,
    pub x: f64,
    pub v: f64,
    pub force: f64,
    pub force_slope: f64,
}

pub struct Oscillator {
    params: Params,
    fault: i32,
    t_fault: f64,
    label: String,
    state: State,
}

impl Oscillator {
    fn energy(&self) -> f64 {
        0.5 * self.params.m * self.state.v * self.state.v
            + 0.5 * self.params.k * self.state.x * self.state.x
    }

    fn fresh() -> Self {
        let p = Params::default();
        Oscillator {
            params: p,
            fault: 0,
            t_fault: 1.0,
            label: "oscillator".into(),
            state: State {
                t: 0.0,
                x: p.x0,
                v: p.v0,
                force: 0.0,
                force_slope: 0.0,
            },
        }
    }
}

impl Model for Oscillator {
    type State = State;
    const STATE_FORMAT_VERSION: u32 = 1;

    fn describe(_resources: Option<&Path>) -> Result<ModelDescription, ModelError> {
        let p = Params::default();
        let par = |n: &str, r: ValueRef, x: f64, d: &str| {
            Variable::parameter(n, r, Value::Real(x), Variability::Fixed).with_description(d)
        };
        let variables = vec![
            par("m", vr::MASS, p.m, "mass").with_unit("kg"),
            par("k", vr::STIFFNESS, p.k, "spring stiffness").with_unit("N/m"),
            par("c", vr::DAMPING, p.c, "viscous damping").with_unit("N.s/m"),
            par("x0", vr::X0, p.x0, "initial displacement").with_unit("m"),
            par("v0", vr::V0, p.v0, "initial velocity").with_unit("m/s"),
            Variable::parameter(
                "dt_internal",
                vr::DT_INTERNAL,
                Value::Real(p.dt_internal),
                Variability::Tunable,
            )
            .with_description("largest internal RK4 step")
            .with_unit("s"),
            par(
                "t_fault",
                vr::T_FAULT,
                1.0,
                "fault = 3: steps past this time are discarded",
            )
            .with_unit("s"),
            Variable::input("F", vr::FORCE, Value::Real(0.0))
                .with_description("external force")
                .with_unit("N"),
            Variable::output("x", vr::X, VarType::Real)
                .with_description("displacement")
                .with_unit("m"),
            Variable::output("v", vr::V, VarType::Real)
                .with_description("velocity")
                .with_unit("m/s"),
            Variable::output("energy", vr::ENERGY, VarType::Real)
                .with_description("kinetic plus strain energy")
                .with_unit("J"),
            Variable::calculated_parameter("omega_n", vr::NATURAL_FREQUENCY, VarType::Real)
                .with_description("natural angular frequency sqrt(k/m)")
                .with_unit("rad/s"),
            Variable::parameter("fault", vr::FAULT, Value::Integer(0), Variability::Fixed)
                .with_description("fault injection: 0 none, 1 panic, 2 error, 3 discard"),
            Variable::parameter(
                "label",
                vr::LABEL,
                Value::String("oscillator".into()),
                Variability::Fixed,
            )
            .with_description("a free text"),
            Variable::output("moving", vr::MOVING, VarType::Boolean)
                .with_description("|v| > 1e-12"),
        ];
        let d = ModelDescription {
            model_name: "oscillator".into(),
            model_identifier: "oscillator".into(),
            description: "Damped oscillator m x'' + c x' + k x = F (test model of fmi2_slave)"
                .into(),
            generation_tool: "bubble-cosim fmi2_slave".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            can_interpolate_inputs: true,
            provides_directional_derivative: false,
            log_categories: vec![("logStep".into(), "Per-step messages".into())],
            default_experiment: DefaultExperiment {
                start_time: 0.0,
                stop_time: 5.0,
                step_size: 0.01,
                tolerance: None,
            },
            variables,
            resources_identity: String::new(),
            sizes: Vec::new(),
        };
        d.check()?;
        Ok(d)
    }

    fn instantiate(ctx: InstantiateContext<'_>) -> Result<Self, ModelError> {
        let _ = ctx.instance_name;
        Ok(Oscillator::fresh())
    }

    fn get_real(&self, r: ValueRef) -> Result<f64, ModelError> {
        let p = &self.params;
        Ok(match r {
            vr::MASS => p.m,
            vr::STIFFNESS => p.k,
            vr::DAMPING => p.c,
            vr::X0 => p.x0,
            vr::V0 => p.v0,
            vr::DT_INTERNAL => p.dt_internal,
            vr::T_FAULT => self.t_fault,
            vr::FORCE => self.state.force,
            vr::X => self.state.x,
            vr::V => self.state.v,
            vr::ENERGY => self.energy(),
            vr::NATURAL_FREQUENCY => (p.k / p.m).sqrt(),
            _ => return Err(ModelError::new(format!("no Real {r}"))),
        })
    }

    fn set_real(&mut self, r: ValueRef, x: f64) -> Result<(), ModelError> {
        let positive = |name: &str| {
            if x > 0.0 {
                Ok(x)
            } else {
                Err(ModelError::new(format!("{name} = {x}: must be > 0")))
            }
        };
        match r {
            vr::MASS => self.params.m = positive("m")?,
            vr::STIFFNESS => self.params.k = positive("k")?,
            vr::DAMPING => self.params.c = x,
            vr::X0 => self.params.x0 = x,
            vr::V0 => self.params.v0 = x,
            vr::DT_INTERNAL => self.params.dt_internal = positive("dt_internal")?,
            vr::T_FAULT => self.t_fault = x,
            vr::FORCE => {
                self.state.force = x;
                self.state.force_slope = 0.0;
            }
            _ => return Err(ModelError::new(format!("no Real {r}"))),
        }
        Ok(())
    }

    fn get_integer(&self, r: ValueRef) -> Result<i32, ModelError> {
        match r {
            vr::FAULT => Ok(self.fault),
            _ => Err(ModelError::new(format!("no Integer {r}"))),
        }
    }

    fn set_integer(&mut self, r: ValueRef, x: i32) -> Result<(), ModelError> {
        match r {
            vr::FAULT if (0..=3).contains(&x) => {
                self.fault = x;
                Ok(())
            }
            vr::FAULT => Err(ModelError::new(format!(
                "fault = {x}: must be 0, 1, 2 or 3"
            ))),
            _ => Err(ModelError::new(format!("no Integer {r}"))),
        }
    }

    fn get_boolean(&self, r: ValueRef) -> Result<bool, ModelError> {
        match r {
            vr::MOVING => Ok(self.state.v.abs() > 1e-12),
            _ => Err(ModelError::new(format!("no Boolean {r}"))),
        }
    }

    fn get_string(&self, r: ValueRef) -> Result<String, ModelError> {
        match r {
            vr::LABEL => Ok(self.label.clone()),
            _ => Err(ModelError::new(format!("no String {r}"))),
        }
    }

    fn set_string(&mut self, r: ValueRef, s: &str) -> Result<(), ModelError> {
        match r {
            vr::LABEL => {
                self.label = s.to_owned();
                Ok(())
            }
            _ => Err(ModelError::new(format!("no String {r}"))),
        }
    }

    fn set_real_input_derivative(
        &mut self,
        r: ValueRef,
        order: i32,
        x: f64,
    ) -> Result<(), ModelError> {
        match (r, order) {
            (vr::FORCE, 1) => {
                self.state.force_slope = x;
                Ok(())
            }
            _ => Err(ModelError::new(format!(
                "only the first derivative of F is used (vr {r}, order {order})"
            ))),
        }
    }

    fn setup_experiment(&mut self, start: f64, _stop: Option<f64>, _tol: Option<f64>) {
        self.state.t = start;
    }

    fn exit_initialization_mode(&mut self, _log: &dyn Log) -> Result<(), ModelError> {
        self.state.x = self.params.x0;
        self.state.v = self.params.v0;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &dyn Log) -> Result<StepOutcome, ModelError> {
        match self.fault {
            1 => panic!("injected fault at t = {t}"),
            2 => return Err(ModelError::new(format!("injected model error at t = {t}"))),
            3 if t + h > self.t_fault => {
                return Ok(StepOutcome::Discard {
                    last_time: t,
                    reason: format!("injected discard past t_fault = {}", self.t_fault),
                })
            }
            _ => {}
        }
        let n = (h / self.params.dt_internal).ceil().max(1.0) as usize;
        let dt = h / n as f64;
        let t_set = self.state.t;
        let (mut x, mut v) = (self.state.x, self.state.v);
        for i in 0..n {
            let ti = t + i as f64 * dt;
            // Accelerations use the input as set at t_set, extrapolated by its slope.
            let a = |s: f64, x: f64, v: f64| {
                let f = self.state.force + self.state.force_slope * (s - t_set);
                (f - self.params.c * v - self.params.k * x) / self.params.m
            };
            let (k1x, k1v) = (v, a(ti, x, v));
            let (k2x, k2v) = (
                v + 0.5 * dt * k1v,
                a(ti + 0.5 * dt, x + 0.5 * dt * k1x, v + 0.5 * dt * k1v),
            );
            let (k3x, k3v) = (
                v + 0.5 * dt * k2v,
                a(ti + 0.5 * dt, x + 0.5 * dt * k2x, v + 0.5 * dt * k2v),
            );
            let (k4x, k4v) = (v + dt * k3v, a(ti + dt, x + dt * k3x, v + dt * k3v));
            x += dt / 6.0 * (k1x + 2.0 * k2x + 2.0 * k3x + k4x);
            v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        }
        // The input is extrapolated from where it was set; keep its value current.
        self.state.force += self.state.force_slope * (t + h - t_set);
        self.state.t = t + h;
        self.state.x = x;
        self.state.v = v;
        if log.enabled("logStep") {
            log.log(
                LogLevel::Info,
                "logStep",
                &format!("t = {}: x = {x}, {n} sub-steps", t + h),
            );
        }
        Ok(StepOutcome::Complete)
    }

    fn non_finite(&self) -> Option<String> {
        let s = &self.state;
        fmi2_slave::adapter::first_non_finite([("x", &[s.x][..]), ("v", &[s.v][..])])
    }

    fn reset(&mut self) -> Result<(), ModelError> {
        *self = Oscillator::fresh();
        Ok(())
    }

    fn time(&self) -> f64 {
        self.state.t
    }

    fn get_state(&self) -> State {
        self.state.clone()
    }

    fn set_state(&mut self, s: &State) {
        self.state = s.clone();
    }

    fn serialize_state(s: &State) -> Vec<u8> {
        let mut w = Writer::new();
        w.f64(s.t).f64(s.x).f64(s.v).f64(s.force).f64(s.force_slope);
        w.finish()
    }

    fn deserialize_state(b: &[u8]) -> Result<State, ModelError> {
        let mut r = Reader::new(b);
        let s = (|| -> Result<State, String> {
            let s = State {
                t: r.f64()?,
                x: r.f64()?,
                v: r.f64()?,
                force: r.f64()?,
                force_slope: r.f64()?,
            };
            r.finish()?;
            Ok(s)
        })()
        .map_err(ModelError::new)?;
        Ok(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use fmi2_slave::NullLog;

    #[test]
    fn in_process_matches_closed_form() {
        let d = Oscillator::describe(None).unwrap();
        let mut m = Oscillator::instantiate(InstantiateContext {
            instance_name: "a",
            resources: None,
            description: &d,
        })
        .unwrap();
        m.exit_initialization_mode(&NullLog).unwrap();
        let h = 0.01;
        for i in 0..500 {
            m.do_step(i as f64 * h, h, &NullLog).unwrap();
        }
        let (x, v) = closed_form(&Params::default(), 5.0);
        assert!((m.state.x - x).abs() < 1e-9, "{} vs {x}", m.state.x);
        assert!((m.state.v - v).abs() < 1e-8, "{} vs {v}", m.state.v);
    }
}
