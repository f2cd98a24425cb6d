//! [`FluidAdapter`]: the model behind the FMU interface, its FMU state ([`FmuState`]) and the
//! stepping (sub-steps, collapse, discards).

use super::bubble::{check_state_values, Bubble, BubbleState, NodeFields};
use super::*;
use fmi2_slave::adapter::{check_array, first_non_finite};
use std::cell::OnceCell;

/// The fluid model behind the FMU interface (the model-specific part of [`FluidFmu`]).
pub struct FluidAdapter {
    cfg: Arc<FluidConfig>,
    tun: Tunables,
    model: Option<Bubble>,
    /// The parameters `model` was built with.
    built_with: Option<Tunables>,
    st: FmuState,
    m_if: Vec<f64>,
    diag: Option<Diagnostics>,
    rb: Vec<f64>,
    zb: Vec<f64>,
    vn_now: Vec<f64>,
    /// The node fields of the state, computed at the first read after the state changed
    /// ([`FluidAdapter::refresh`] empties it): once per step for a host that reads them all,
    /// as the runtime's check of the outputs does, and not at all for one that reads none.
    fields: OnceCell<NodeFields>,
    /// Fluid steps of the last communication step (0 after a restore or initialisation: no step
    /// to linearise).
    substeps_last: usize,
    /// `dp_i / dvn_j` of the last communication step, column-major, computed at the first
    /// fmi2GetDirectionalDerivative after it.
    jacobian: Option<Vec<f64>>,
}

/// The time-varying part (FMU state).
#[derive(Debug, Clone)]
pub struct FmuState {
    t: f64,
    state: Option<BubbleState>,
    vn_in: Vec<f64>,
    vn_slope: Vec<f64>,
    t_set: f64,
}

#[cfg(test)]
impl FmuState {
    /// The model's state, for tests that forge a state.
    pub(super) fn model_state_mut(&mut self) -> Option<&mut BubbleState> {
        self.state.as_mut()
    }
}

impl AdapterState for FmuState {
    fn time(&self) -> f64 {
        self.t
    }
}

/// The body of a serialised [`FmuState`], the model's state in the same format
/// (`state_codec.rs`): tag 0 none, 1 boundary-element, 2 spherical.
impl Encode for FmuState {
    fn encode(&self, w: &mut Writer) {
        w.f64(self.t)
            .f64(self.t_set)
            .put(&self.vn_in)
            .put(&self.vn_slope);
        match &self.state {
            None => w.u8(0),
            Some(BubbleState::Boundary(s)) => w.u8(1).put(s),
            Some(BubbleState::Spherical(s)) => w.u8(2).put(s),
        };
    }
}

impl Decode for FmuState {
    fn decode(r: &mut Reader<'_>) -> Result<Self, String> {
        let (t, t_set) = (r.f64()?, r.f64()?);
        let (vn_in, vn_slope) = (r.get()?, r.get()?);
        let state = match r.u8()? {
            0 => None,
            1 => Some(BubbleState::Boundary(r.get()?)),
            2 => Some(BubbleState::Spherical(r.get()?)),
            b => return Err(format!("bad fluid state tag {b}")),
        };
        Ok(FmuState {
            t,
            state,
            vn_in,
            vn_slope,
            t_set,
        })
    }
}

impl FluidAdapter {
    fn refresh(&mut self) {
        self.fields.take();
        if let (Some(m), Some(s)) = (&self.model, &self.st.state) {
            self.diag = m.diagnostics(s);
            if let Some((r, z)) = m.bubble_profile(s) {
                self.rb.copy_from_slice(&r);
                self.zb.copy_from_slice(&z);
            }
        }
    }

    fn output(&self, o: FluidOutput) -> f64 {
        let Some(d) = &self.diag else { return 0.0 };
        let dt_next = match (&self.model, &self.st.state) {
            (Some(m), Some(s)) if o == FluidOutput::DtNext => m.dt_next(s),
            _ => 0.0,
        };
        let end_state = self
            .model
            .as_ref()
            .and_then(|m| m.end_of(d.status))
            .map_or(0, BubbleEnd::code);
        let v = o.of(d, dt_next, end_state);
        if v.is_finite() {
            v
        } else {
            0.0
        }
    }

    /// A node field of the state (0 before initialisation).
    fn field(&self, key: Var, i: usize) -> f64 {
        let (Some(m), Some(s)) = (&self.model, &self.st.state) else {
            return 0.0;
        };
        self.fields
            .get_or_init(|| m.fields(s, self.cfg.n_b, self.cfg.n_if))
            .get(key, i)
    }

    fn collapsed(&self) -> bool {
        self.diag.as_ref().is_some_and(|d| d.collapsed)
    }
}

impl Adapter for FluidAdapter {
    type Config = FluidConfig;
    type State = FmuState;
    const IDENTIFIER: &'static str = MODEL_IDENTIFIER;
    // 3: the fluid state's fields directly in the one format (2 held its own FLST blob);
    // 4: inside the export layer's WithParameters (the parameters before the state); 6: the error
    // controller's proposal and rejection count; 7: the model's state tagged (1 boundary-element,
    // 2 spherical); 8: the spherical state's last step length (its step Jacobian)
    const STATE_FORMAT_VERSION: u32 = 8;

    fn new(cfg: &Arc<FluidConfig>) -> Result<Self, ModelError> {
        let (n_if, n_b) = (cfg.n_if, cfg.n_b);
        Ok(FluidAdapter {
            tun: cfg.start.clone(),
            model: None,
            built_with: None,
            st: FmuState {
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
            fields: OnceCell::new(),
            substeps_last: 0,
            jacobian: None,
            cfg: cfg.clone(),
        })
    }

    fn configure(resources: Option<&Path>) -> Result<FluidConfig, ModelError> {
        configure_from_resources(resources)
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
            Var::PhiB | Var::VnB | Var::SpeedB | Var::PhiIf | Var::SpeedIf => self.field(key, i),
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
                self.tun.check_vn(i, x)?;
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
                if !x.is_finite() {
                    return Err(ModelError::new(format!(
                        "the derivative of vn[{}] = {x}: must be finite",
                        i + 1
                    )));
                }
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

    /// `dp / dvn` of the last communication step (`FluidModel::pressure_jacobian`, the
    /// linearised step, exact up to the bubble's own response; or
    /// `SphericalModel::pressure_jacobian`, exact up to the end state's response), the input
    /// held over the step.
    /// Provided after a communication step of one fluid step (a host that follows `dt_next`, as
    /// bubble-cosim does); a step split into sub-steps, or none since a restore, is refused.
    fn directional_derivative(
        &mut self,
        unknowns: &[(Var, usize)],
        knowns: &[(Var, usize)],
        dv: &[f64],
        dz: &mut [f64],
    ) -> Result<(), ModelError> {
        fmi2_slave::check_derivative_pair(unknowns, knowns, (Var::P, "p"), (Var::Vn, "vn"))?;
        if self.jacobian.is_none() {
            // a step that ended the run stopped at the event, not at its end: not linearised
            // (named as such, not as "no step", which the counter below would say)
            if let (Some(m), Some(s)) = (&self.model, &self.st.state) {
                if let Some(end) = m.end_of(s.status()) {
                    return Err(ModelError::new(format!(
                        "the run has ended ({}): there is no step to linearise",
                        end.text()
                    )));
                }
            }
            match self.substeps_last {
                1 => {}
                0 => {
                    return Err(ModelError::new(
                        "no communication step since initialisation or the last fmi2SetFMUstate: nothing to linearise",
                    ))
                }
                k => {
                    return Err(ModelError::new(format!(
                        "the last communication step took {k} fluid steps: the derivative is provided for a step of one (h <= dt_next)"
                    )))
                }
            }
            let (Some(m), Some(s)) = (self.model.as_mut(), self.st.state.as_ref()) else {
                return Err(ModelError::new("not initialised"));
            };
            let n = self.cfg.n_if;
            let mut jac = vec![0.0; n * n];
            m.pressure_jacobian(s, &mut jac).map_err(err)?;
            self.jacobian = Some(jac);
        }
        let (Some(jac), n) = (self.jacobian.as_ref(), self.cfg.n_if) else {
            return Err(ModelError::new("no Jacobian"));
        };
        for (z, &(_, i)) in dz.iter_mut().zip(unknowns) {
            *z = knowns
                .iter()
                .zip(dv)
                .map(|(&(_, j), &d)| jac[j * n + i] * d)
                .sum();
        }
        Ok(())
    }

    fn start_at(&mut self, start: f64) {
        self.st.t = start;
        self.st.t_set = start;
    }

    fn initialise(&mut self, _log: &dyn Log) -> Result<(), ModelError> {
        self.tun.validate().map_err(err)?;
        let p = self.tun.model_params();
        let mut m = Bubble::new(p).map_err(err)?;
        MODEL_BUILDS.with(|c| c.set(c.get() + 1));
        let n_if = self.cfg.n_if;
        let mass =
            (n_if > 0 && self.m_if.iter().any(|&x| x < 1e100)).then_some(self.m_if.as_slice());
        let mut s = m.initial_state(mass).map_err(err)?;
        s.set_t(self.st.t);
        self.model = Some(m);
        self.built_with = Some(self.tun.clone());
        self.st.state = Some(s);
        self.substeps_last = 0;
        self.jacobian = None;
        self.refresh();
        Ok(())
    }

    fn step(&mut self, t: f64, h: f64, log: &dyn Log) -> Result<StepOutcome, ModelError> {
        // A host's communication step longer than the step rule is sub-stepped; this bounds the
        // work of one call (a whole run is about 1e3 steps), so that a host asking for h = 1e300
        // gets a discard, not an endless call.
        const MAX_SUBSTEPS: usize = 100_000;
        self.substeps_last = 0;
        self.jacobian = None;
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
        // The input over the step, `vn_in + vn_slope (t - t_set)`, is linear in t: within the
        // physical range at both ends of the step means within it all along. The value alone was
        // checked when it was set; a derivative can carry it out of range (a host setting order 1
        // to 1e300), which would otherwise give a "collapse" with the shape unchanged.
        for i in 0..self.st.vn_in.len() {
            for at in [t, t_end] {
                let v = self.st.vn_in[i] + self.st.vn_slope[i] * (at - self.st.t_set);
                if let Err(e) = self.tun.check_vn(i, v) {
                    return Ok(StepOutcome::Discard {
                        last_time: self.st.t,
                        reason: format!(
                            "the input over the step, vn[{i1}] + d(vn[{i1}])/dt (t - t_set) with \
                             d(vn[{i1}])/dt = {slope:e}, at t = {at}: {msg}",
                            i1 = i + 1,
                            slope = self.st.vn_slope[i],
                            msg = e.message
                        ),
                    });
                }
            }
        }
        let mut sub = 0usize;
        loop {
            let remaining = t_end - s.t();
            if crate::landing::arrived(s.t(), t_end) {
                break;
            }
            if sub >= MAX_SUBSTEPS {
                let last = s.t();
                self.st.t = last;
                self.refresh();
                return Ok(StepOutcome::Discard {
                    last_time: last,
                    reason: format!(
                        "the communication step h = {h} needs more than {MAX_SUBSTEPS} sub-steps of the bubble's step rule (stopped at t = {last}); use a communication step near dt_next"
                    ),
                });
            }
            let rule = m.dt_next(s);
            // a host that follows dt_next asks for exactly one step (up to the rounding of t + h)
            let dt = crate::landing::step_toward(remaining, rule);
            let last_sub = dt == remaining;
            for i in 0..self.vn_now.len() {
                self.vn_now[i] = self.st.vn_in[i] + self.st.vn_slope[i] * (s.t() - self.st.t_set);
            }
            match m.step(s, dt, &self.vn_now, &self.st.vn_slope) {
                Ok(n) => sub += n as usize,
                Err(e) => {
                    let last = s.t();
                    self.st.t = last;
                    self.refresh();
                    return Ok(StepOutcome::Discard {
                        last_time: last,
                        reason: e.to_string(),
                    });
                }
            }
            if let Some(end) = m.end_of(s.status()).map(BubbleEnd::text) {
                let last = s.t();
                let final_sub = last_sub;
                self.st.t = if final_sub { t_end } else { last };
                self.refresh();
                if log.enabled("logFluid") {
                    log.log(LogLevel::Info, "logFluid", &format!("{end} at t = {last}"));
                }
                return Ok(if final_sub {
                    StepOutcome::Complete
                } else {
                    StepOutcome::Discard {
                        last_time: last,
                        reason: format!("{end} at t = {last}"),
                    }
                });
            }
        }
        self.substeps_last = sub;
        // The host's time is authoritative (no drift from summing sub-steps).
        s.set_t(t_end);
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

    fn state(&self) -> &FmuState {
        &self.st
    }

    fn check_state(&self, s: &FmuState) -> Result<(), String> {
        let (n_if, n_b) = (self.cfg.n_if, self.cfg.n_b);
        check_array("t", &[s.t, s.t_set], 2)?;
        check_array("vn", &s.vn_in, n_if)?;
        check_array("the derivatives of vn", &s.vn_slope, n_if)?;
        for (i, &v) in s.vn_in.iter().enumerate() {
            let bound = |e: ModelError| e.message;
            self.tun.check_vn(i, v).map_err(bound)?;
        }
        let Some(f) = &s.state else { return Ok(()) };
        match &self.model {
            Some(m) => m.check(f, n_b, n_if),
            None => check_state_values(f, n_b, n_if, f.phi_struct().len()),
        }
    }

    /// Restore; a fresh instance (or one whose parameters the state changed) first builds the
    /// model as fmi2ExitInitializationMode does, with the state's parameters.
    fn restore(&mut self, s: &FmuState) -> Result<(), ModelError> {
        if let Some(f) = &s.state {
            if self.model.is_none() || self.built_with.as_ref() != Some(&self.tun) {
                self.tun.validate().map_err(err)?;
                let m = Bubble::new(self.tun.model_params()).map_err(err)?;
                MODEL_BUILDS.with(|c| c.set(c.get() + 1));
                m.check(f, self.cfg.n_b, self.cfg.n_if)
                    .map_err(ModelError::new)?;
                self.model = Some(m);
                self.built_with = Some(self.tun.clone());
            }
        }
        self.st = s.clone();
        self.substeps_last = 0;
        self.jacobian = None;
        self.refresh();
        Ok(())
    }

    fn non_finite(&self) -> Option<String> {
        match self.st.state.as_ref()? {
            BubbleState::Boundary(f) => first_non_finite([
                ("r_b", f.r.as_slice()),
                ("z_b", f.z.as_slice()),
                ("phi", f.phi.as_slice()),
                ("dphi/dn", f.dphidn.as_slice()),
                ("phi_struct", f.phi_struct.as_slice()),
                ("p", f.p_if.as_slice()),
            ]),
            BubbleState::Spherical(f) => first_non_finite([
                ("the spherical state", f.y.as_slice()),
                ("phi_struct", f.phi_struct.as_slice()),
                ("p", f.p_if.as_slice()),
            ]),
        }
    }
}
