//! The Heun time step (Eqs. 14-15), the step rule, the rates and the workspace.

use super::collapse::check_surface;
use super::collapse::{Collapse, JetDirection};
use super::params::{FluidParams, PressureMethod, TangentialDerivative, SPHERE_SMOOTHING_EVERY};
use super::rk::MAX_STAGES;
use super::state::{FluidState, Status};
use super::{BubbleEnd, FluidModel};
use crate::bem::Bem;
use crate::error::{FluidError, SurfaceFailure};
use crate::gas::dphi_dt;
use crate::geometry::{
    arc_lengths, central_derivative, centroid_z_on, equivalent_radius, smooth5, volume_on, Parity,
    SplineWork,
};

/// Largest ratio of consecutive steps proposed by [`FluidModel::dt_next`].
pub const DT_GROWTH: f64 = 1.25;

/// What one step did.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepReport {
    /// Time after the step (the pre-collapse time when the poles met).
    pub t: f64,
    /// Step taken.
    pub dt: f64,
    /// Largest fluid speed on the bubble at the end of the step.
    pub speed_max: f64,
    /// Integral-equation solves in this step.
    pub solves: u32,
    /// Attempts the error controller rejected within this step (Bogacki-Shampine; 0 for Heun).
    pub rejected: u32,
    /// Accepted steps within this call (Heun: 1; Bogacki-Shampine: more after a rejection).
    pub substeps: u32,
    /// True when the poles met in this step.
    pub collapsed: bool,
}

/// Scratch of the tangential derivatives: chord arc lengths and the derivatives of `r`, `z`,
/// `phi` along them.
#[derive(Debug, Clone)]
pub(super) struct Tangents {
    s: Vec<f64>,
    tr: Vec<f64>,
    tz: Vec<f64>,
    phis: Vec<f64>,
    spline: SplineWork,
}

impl Tangents {
    fn new(nb: usize) -> Self {
        Tangents {
            s: vec![0.0; nb],
            tr: vec![0.0; nb],
            tz: vec![0.0; nb],
            phis: vec![0.0; nb],
            spline: SplineWork::new(nb),
        }
    }
}

/// The rates of one Heun stage and their scratch.
#[derive(Debug, Clone)]
pub(super) struct Rates {
    /// `(dr/dt, dz/dt, Dphi/Dt)` on the bubble nodes.
    pub(super) k: [Vec<f64>; 3],
    /// `|grad phi|^2` on the bubble nodes.
    pub(super) speed2: Vec<f64>,
    tan: Tangents,
}

impl Rates {
    fn new(nb: usize) -> Self {
        Rates {
            k: [vec![0.0; nb], vec![0.0; nb], vec![0.0; nb]],
            speed2: vec![0.0; nb],
            tan: Tangents::new(nb),
        }
    }

    /// [`Rates::eval`] at the state's own surface, potential and `dphi/dn`.
    pub(super) fn eval_state(&mut self, p: &FluidParams, state: &FluidState) -> f64 {
        self.eval(p, &state.r, &state.z, &state.phi, &state.dphidn, state.v0)
    }

    /// Rates `(dr/dt, dz/dt, Dphi/Dt)` into `k` and `|grad phi|^2` into `speed2` at the surface
    /// `(r, z)` with `phi` and `q = dphi/dn`; returns the largest speed.
    pub(super) fn eval(
        &mut self,
        p: &FluidParams,
        r: &[f64],
        z: &[f64],
        phi: &[f64],
        q: &[f64],
        v0: f64,
    ) -> f64 {
        let w = &mut self.tan;
        arc_lengths(r, z, &mut w.s);
        match p.tangential {
            TangentialDerivative::CentralDifference => {
                central_derivative(&w.s, r, Parity::Odd, &mut w.tr);
                central_derivative(&w.s, z, Parity::Even, &mut w.tz);
                central_derivative(&w.s, phi, Parity::Even, &mut w.phis);
            }
            TangentialDerivative::Spline => {
                w.spline.derivative(&w.s, r, Parity::Odd, &mut w.tr);
                w.spline.derivative(&w.s, z, Parity::Even, &mut w.tz);
                w.spline.derivative(&w.s, phi, Parity::Even, &mut w.phis);
            }
        }
        let pg = p.gas.pressure(volume_on(p.surface, r, z), v0);
        let n = r.len();
        let mut qmax = 0.0f64;
        for i in 0..n {
            let l = w.tr[i].hypot(w.tz[i]);
            let (tr, tz) = (w.tr[i] / l, w.tz[i] / l);
            // d phi/ds along the chord arc length, scaled to unit tangent
            let ps = if i == 0 || i == n - 1 {
                0.0
            } else {
                w.phis[i] / l
            };
            let pn = q[i];
            // velocity = ps t + pn n, n = (tz, -tr)
            let mut u = ps * tr + pn * tz;
            let wv = ps * tz - pn * tr;
            if i == 0 || i == n - 1 {
                u = 0.0;
            }
            let s2 = ps * ps + pn * pn;
            self.k[0][i] = u;
            self.k[1][i] = wv;
            self.k[2][i] = dphi_dt(s2, p.p_inf, pg, p.rho, p.gravity, z[i], p.z0);
            self.speed2[i] = s2;
            qmax = qmax.max(s2);
        }
        qmax.sqrt()
    }
}

/// The stepper's workspace (allocated once per model, so that a step does not allocate).
#[derive(Debug, Clone)]
pub(super) struct Workspace {
    /// Rates of the latest stage (the corrector's `k2`, or the start state's).
    pub(super) rates: Rates,
    /// Rates at the start of the step.
    pub(super) k1: [Vec<f64>; 3],
    /// Predictor `(r, z, phi)`; also the scratch of the remesh.
    pub(super) y: [Vec<f64>; 3],
    /// `dphi/dn` at the predictor.
    pub(super) q_pred: Vec<f64>,
    /// Structure potential of the latest solve.
    pub(super) phi_s_tmp: Vec<f64>,
    /// Structure Neumann data (`-vn`) of the next solve.
    pub(super) q_s: Vec<f64>,
    /// `(r, z, phi, dphi/dn)` at the start of the step (the last valid state).
    pub(super) backup: [Vec<f64>; 4],
    /// Structure potential at the start of the step.
    pub(super) backup_struct: Vec<f64>,
    /// Rates of the stages of an embedded pair but its last (model/rk.rs; the last is `rates`).
    pub(super) ks: [[Vec<f64>; 3]; MAX_STAGES - 1],
    /// Interface velocity at the start of the (sub-)step being finished.
    pub(super) vn_start: Vec<f64>,
    tmp: Vec<f64>,
    tmp2: Vec<f64>,
    tmp3: Vec<f64>,
}

impl Workspace {
    pub(super) fn new(nb: usize, ns: usize) -> Self {
        let v = |n| vec![0.0; n];
        Workspace {
            rates: Rates::new(nb),
            k1: [v(nb), v(nb), v(nb)],
            y: [v(nb), v(nb), v(nb)],
            q_pred: v(nb),
            phi_s_tmp: v(ns),
            q_s: v(ns),
            backup: [v(nb), v(nb), v(nb), v(nb)],
            backup_struct: v(ns),
            ks: std::array::from_fn(|_| [v(nb), v(nb), v(nb)]),
            vn_start: v(ns),
            tmp: v(nb.max(ns)),
            tmp2: v(nb),
            tmp3: v(nb),
        }
    }
}

/// Assemble, factor and solve at the geometry `(r, z)` with `phi` on the bubble and `q_s` on the
/// structure: `dphi/dn` on the bubble into `q_b`, the structure potential into `phi_s`. A
/// degenerate panel fails as [`SurfaceFailure::NonFinite`], a singular matrix as
/// [`SurfaceFailure::SingularMatrix`]; the caller adds the time.
pub(super) fn solve_into(
    bem: &mut Bem,
    r: &[f64],
    z: &[f64],
    phi: &[f64],
    q_s: &[f64],
    q_b: &mut [f64],
    phi_s: &mut [f64],
) -> Result<(), SurfaceFailure> {
    // A panel of zero, subnormal or non-finite length has no normal and no quadrature (the
    // kernel's graded intervals would be NaN): refuse the geometry instead of assembling it.
    if crate::bem::degenerate_panel(r, z).is_some() {
        return Err(SurfaceFailure::NonFinite);
    }
    bem.assemble(r, z);
    bem.factor(None)
        .map_err(|_| SurfaceFailure::SingularMatrix)?;
    bem.solve(phi, q_s, q_b, phi_s);
    Ok(())
}

/// Redistribute the nodes of `state` to equal chord arc length (cubic Hermite with spline
/// slopes); `y` is scratch.
fn remesh(w: &mut Tangents, y: &mut [Vec<f64>; 3], state: &mut FluidState) {
    let n = state.r.len();
    arc_lengths(&state.r, &state.z, &mut w.s);
    let total = w.s[n - 1];
    w.spline.derivative(&w.s, &state.r, Parity::Odd, &mut w.tr);
    w.spline.derivative(&w.s, &state.z, Parity::Even, &mut w.tz);
    w.spline
        .derivative(&w.s, &state.phi, Parity::Even, &mut w.phis);
    // new values into y[0..3]
    let mut k = 0;
    for i in 0..n {
        let target = total * i as f64 / (n - 1) as f64;
        while k < n - 2 && w.s[k + 1] < target {
            k += 1;
        }
        let h = w.s[k + 1] - w.s[k];
        let t = ((target - w.s[k]) / h).clamp(0.0, 1.0);
        let (h00, h10, h01, h11) = (
            (1.0 + 2.0 * t) * (1.0 - t) * (1.0 - t),
            t * (1.0 - t) * (1.0 - t),
            t * t * (3.0 - 2.0 * t),
            t * t * (t - 1.0),
        );
        let herm = |f: &[f64], d: &[f64]| {
            h00 * f[k] + h10 * h * d[k] + h01 * f[k + 1] + h11 * h * d[k + 1]
        };
        y[0][i] = herm(&state.r, &w.tr);
        y[1][i] = herm(&state.z, &w.tz);
        y[2][i] = herm(&state.phi, &w.phis);
    }
    state.r.copy_from_slice(&y[0]);
    state.z.copy_from_slice(&y[1]);
    state.phi.copy_from_slice(&y[2]);
    state.r[0] = 0.0;
    state.r[n - 1] = 0.0;
}

impl FluidModel {
    /// The step rule of the report, `dPhi_max / (p_inf/rho + q_max^2/2)` (the report's
    /// dimensionless `1 + q_max^2/2` with the pressure scale `p_inf/rho` written out), also
    /// limited to `dPhi_max / max|Dphi/Dt|` and to [`DT_GROWTH`] times the last step, then
    /// clamped to `[dt_max/ratio, dt_max]`. The two extra limits are not in the report: at the
    /// minimum of a rebounding gas bubble (and at an explosive start from rest) the speed is
    /// near zero while the gas pressure, and so `Dphi/Dt`, is largest; the speed rule alone then
    /// takes steps that destroy the surface. Where `P_g <= P_inf` the report's rule is the binding
    /// one.
    ///
    /// Under an error-controlled integrator ([`super::Integrator::tableau`]) the controller's
    /// proposal instead, clamped to the same bounds.
    pub fn dt_next(&self, state: &FluidState) -> f64 {
        let p = &self.params;
        if p.integrator.tableau().is_some() {
            return state.dt_proposal.clamp(p.dt_min(), p.dt_max);
        }
        let (qmax, rate) = self.speed_and_rate_max(state);
        let mut dt = p.dphi_max / (p.p_inf / p.rho + 0.5 * qmax * qmax);
        if p.step_limits && rate > 0.0 {
            dt = dt.min(p.dphi_max / rate);
        }
        if p.step_limits && state.dt_last > 0.0 {
            dt = dt.min(DT_GROWTH * state.dt_last);
        }
        dt.clamp(p.dt_min(), p.dt_max)
    }

    /// Advance by `dt` (Heun, Eqs. 14-15, or an embedded pair in error-controlled sub-steps
    /// that end at `t + dt`: [`FluidParams::integrator`]). `vn(t) = vn_value + vn_slope
    /// (t - state.t)` on the interface (positive into the fluid, so dphi/dn = -vn). On an invalid
    /// surface returns `Err(InvalidSurface)` with `state` left at the last valid state (status
    /// `Failed`). When the poles meet, the state is left at the last pre-collapse state,
    /// `collapse` is filled in and the report says `collapsed`; further steps return
    /// `Err(Terminated)`.
    pub fn step(
        &mut self,
        state: &mut FluidState,
        dt: f64,
        vn_value: &[f64],
        vn_slope: &[f64],
    ) -> Result<StepReport, FluidError> {
        match state.status {
            Status::Running => {}
            Status::Failed(r) => return Err(FluidError::Terminated(r.name())),
            ended => {
                let name = self.end_of(ended).map_or("ended", BubbleEnd::text);
                return Err(FluidError::Terminated(name));
            }
        }
        let nif = self.n_interface();
        if vn_value.len() != nif || vn_slope.len() != nif {
            return Err(FluidError::InvalidInput(format!(
                "vn_value/vn_slope have {}/{} values, expected {nif}",
                vn_value.len(),
                vn_slope.len()
            )));
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(FluidError::InvalidInput(format!(
                "dt = {dt}: must be finite and > 0"
            )));
        }
        if vn_value.iter().chain(vn_slope).any(|v| !v.is_finite()) {
            return Err(FluidError::InvalidInput("non-finite vn".into()));
        }
        if state.r.len() != self.nb || state.phi_struct.len() != self.rs.len() {
            return Err(FluidError::InvalidInput(
                "state does not belong to this model".into(),
            ));
        }
        if let Some(tab) = self.params.integrator.tableau() {
            return self.step_embedded(tab, state, dt, vn_value, vn_slope);
        }
        let mut solves = 0u32;
        // backup of the last valid state (no allocation: copies into the workspace)
        self.work.backup[0].copy_from_slice(&state.r);
        self.work.backup[1].copy_from_slice(&state.z);
        self.work.backup[2].copy_from_slice(&state.phi);
        self.work.backup[3].copy_from_slice(&state.dphidn);
        self.work.backup_struct.copy_from_slice(&state.phi_struct);
        // a changed input at t_i needs a fresh solve at the start state
        if nif > 0 && vn_value != state.vn.as_slice() {
            for j in 0..nif {
                self.work.q_s[j] = -vn_value[j];
            }
            self.solve_at_state(state)?;
            solves += 1;
            state.vn.copy_from_slice(vn_value);
        }
        // k1
        let w = &mut self.work;
        w.rates.eval_state(&self.params, state);
        std::mem::swap(&mut w.k1, &mut w.rates.k);
        // predictor
        for i in 0..self.nb {
            w.y[0][i] = state.r[i] + dt * w.k1[0][i];
            w.y[1][i] = state.z[i] + dt * w.k1[1][i];
            w.y[2][i] = state.phi[i] + dt * w.k1[2][i];
        }
        let bad = check_surface(
            &self.params.boundary,
            &self.work.y[0],
            &self.work.y[1],
            &self.work.y[2],
        );
        if let Some(reason) = bad {
            // a pole crossing in the predictor is a collapse as well
            return self.collapse_or_fail(state, dt, reason);
        }
        let (pzn, pzs) = (self.work.y[1][0], self.work.y[1][self.nb - 1]);
        if pzn <= pzs {
            // The predictor carried the poles past each other: its surface is inverted at the
            // axis, and a solve there gives the corrector garbage that can still pass the pole
            // test (rigid_wall, 32 panels, dphi_max 0.005: poles at z = -14 and z_c 0.827 against
            // 0.8415). The predictor's poles move with the start velocities, so the meeting
            // interpolated in its gap is the linear projection from the step's start.
            let (zn_old, zs_old) = (state.z[0], state.z[self.nb - 1]);
            return Ok(self.record_collapse(state, dt, zn_old, zs_old, pzn, pzs));
        }
        let w = &mut self.work;
        for j in 0..nif {
            w.q_s[j] = -(vn_value[j] + vn_slope[j] * dt);
        }
        let res = solve_into(
            &mut self.bem,
            &w.y[0],
            &w.y[1],
            &w.y[2],
            &w.q_s,
            &mut w.q_pred,
            &mut w.phi_s_tmp,
        );
        solves += 1;
        if let Err(reason) = res {
            return self.fail(state, reason);
        }
        w.rates
            .eval(&self.params, &w.y[0], &w.y[1], &w.y[2], &w.q_pred, state.v0);
        // corrector into state arrays
        for i in 0..self.nb {
            state.r[i] += 0.5 * dt * (w.k1[0][i] + w.rates.k[0][i]);
            state.z[i] += 0.5 * dt * (w.k1[1][i] + w.rates.k[1][i]);
            state.phi[i] += 0.5 * dt * (w.k1[2][i] + w.rates.k[2][i]);
        }
        state.r[0] = 0.0;
        state.r[self.nb - 1] = 0.0;
        // collapse: poles met or crossed
        let (zn_old, zs_old) = (self.work.backup[1][0], self.work.backup[1][self.nb - 1]);
        let (zn, zs) = (state.z[0], state.z[self.nb - 1]);
        if zn <= zs {
            return Ok(self.record_collapse(state, dt, zn_old, zs_old, zn, zs));
        }
        self.smooth_and_remesh(state);
        if let Some(reason) = check_surface(&self.params.boundary, &state.r, &state.z, &state.phi) {
            return self.collapse_or_fail(state, dt, reason);
        }
        // solve at the corrected state (also gives dphi/dn for the next k1)
        let res = self.solve_at_state(state);
        solves += 1;
        if let Err(FluidError::InvalidSurface { reason, .. }) = res {
            return self.fail(state, reason);
        }
        if state.dphidn.iter().any(|v| !v.is_finite())
            || self.work.phi_s_tmp.iter().any(|v| !v.is_finite())
        {
            return self.fail(state, SurfaceFailure::NonFinite);
        }
        self.work.vn_start[..nif].copy_from_slice(vn_value);
        Ok(self.finish(state, dt, vn_slope, solves))
    }

    /// The end of an accepted step of `dt` from the interface velocity `work.vn_start` with
    /// `vn_slope`, after the solve at the new surface (its structure potential in
    /// `work.phi_s_tmp`): the interface outputs, time, counters, the equivalent radius and the
    /// minimum-volume end.
    pub(super) fn finish(
        &mut self,
        state: &mut FluidState,
        dt: f64,
        vn_slope: &[f64],
        mut solves: u32,
    ) -> StepReport {
        let nif = self.n_interface();
        let t_new = state.t + dt;
        // interface outputs
        if nif > 0 {
            state.phi_if_prev.copy_from_slice(&state.phi_struct);
            for j in 0..nif {
                state.vn[j] = self.work.vn_start[j] + vn_slope[j] * dt;
            }
        }
        state.phi_struct.copy_from_slice(&self.work.phi_s_tmp);
        if nif > 0 {
            match self.params.pressure {
                PressureMethod::FiniteDifference => {
                    for j in 0..nif {
                        state.p_if[j] = self.params.p_inf
                            - self.params.rho * (state.phi_struct[j] - state.phi_if_prev[j]) / dt;
                    }
                }
                PressureMethod::DphiDtSolve => {
                    // phi_t harmonic: phi_t = Dphi/Dt - |grad phi|^2 on the bubble,
                    // d(phi_t)/dn = -dvn/dt on the interface; same matrix as the last solve.
                    let w = &mut self.work;
                    w.rates.eval_state(&self.params, state);
                    for i in 0..self.nb {
                        w.tmp2[i] = w.rates.k[2][i] - w.rates.speed2[i];
                    }
                    for j in 0..nif {
                        w.q_s[j] = -vn_slope[j];
                    }
                    self.bem
                        .solve(&w.tmp2, &w.q_s, &mut w.tmp3, &mut w.phi_s_tmp);
                    for j in 0..nif {
                        state.p_if[j] = self.params.p_inf - self.params.rho * w.phi_s_tmp[j];
                    }
                    solves += 1;
                }
            }
        }
        state.t = t_new;
        state.steps += 1;
        state.dt_last = dt;
        let surface = self.params.surface;
        let req = equivalent_radius(volume_on(surface, &state.r, &state.z));
        state.history.record_r_eq(req, t_new);
        if req < self.params.r_eq_end * self.params.r_max {
            // the collapse reached its minimum volume: a measured end, the state kept
            state.status = Status::MinimumVolume;
            state.history.collapse = Some(Collapse {
                t_c: t_new,
                z_c: centroid_z_on(surface, &state.r, &state.z),
                jet: JetDirection::None,
                projected: false,
            });
        }
        StepReport {
            t: t_new,
            dt,
            speed_max: self.speed_max_of(state),
            solves,
            rejected: 0,
            substeps: 1,
            collapsed: state.status == Status::MinimumVolume,
        }
    }

    /// The scheduled and the sphere smoothing and the remesh after a step (before the solve at
    /// the new surface); true when the surface was changed.
    pub(super) fn smooth_and_remesh(&mut self, state: &mut FluidState) -> bool {
        let scheduled = self
            .params
            .smoothing_interval
            .is_some_and(|every| (state.steps + 1).is_multiple_of(every as u64));
        let smooth = scheduled || self.sphere_smoothing_due(state);
        if smooth {
            let t = &mut self.work.tmp;
            smooth5(&mut state.r, Parity::Odd, t);
            smooth5(&mut state.z, Parity::Even, t);
            smooth5(&mut state.phi, Parity::Even, t);
            state.history.smoothings += 1;
        }
        if self.params.remesh {
            remesh(&mut self.work.rates.tan, &mut self.work.y, state);
        }
        smooth || self.params.remesh
    }

    /// Whether [`FluidParams::sphere_smoothing`] smooths after this step: every
    /// [`SPHERE_SMOOTHING_EVERY`] steps while `state` is within the deviation of a sphere about
    /// its centroid and below half its largest equivalent radius.
    fn sphere_smoothing_due(&self, state: &FluidState) -> bool {
        let Some(tol) = self.params.sphere_smoothing else {
            return false;
        };
        if !(state.steps + 1).is_multiple_of(SPHERE_SMOOTHING_EVERY) {
            return false;
        }
        let surface = self.params.surface;
        let req = equivalent_radius(volume_on(surface, &state.r, &state.z));
        if req >= 0.5 * state.history.r_eq_max.0 {
            return false;
        }
        let zc = centroid_z_on(surface, &state.r, &state.z);
        let dev = state
            .r
            .iter()
            .zip(&state.z)
            .map(|(&r, &z)| (r.hypot(z - zc) - req).abs())
            .fold(0.0, f64::max);
        dev <= tol * req
    }

    /// Solve at `state` with `work.q_s` on the structure: `dphi/dn` into the state, the structure
    /// potential into `work.phi_s_tmp`.
    pub(super) fn solve_at_state(&mut self, state: &mut FluidState) -> Result<(), FluidError> {
        solve_into(
            &mut self.bem,
            &state.r,
            &state.z,
            &state.phi,
            &self.work.q_s,
            &mut state.dphidn,
            &mut self.work.phi_s_tmp,
        )
        .map_err(|reason| FluidError::InvalidSurface { reason, t: state.t })
    }

    pub(super) fn restore(&mut self, state: &mut FluidState) {
        state.r.copy_from_slice(&self.work.backup[0]);
        state.z.copy_from_slice(&self.work.backup[1]);
        state.phi.copy_from_slice(&self.work.backup[2]);
        state.dphidn.copy_from_slice(&self.work.backup[3]);
        state.phi_struct.copy_from_slice(&self.work.backup_struct);
    }
}

#[cfg(test)]
mod tests {
    use crate::model::{FluidModel, FluidParams, Status, DT_GROWTH};
    use crate::rayleigh_plesset::{integrate, radius_at};

    /// Mean and largest deviation from it of the node distances from the axis point `(0, zc)`.
    fn radius_stats(r: &[f64], z: &[f64], zc: f64) -> (f64, f64) {
        let d: Vec<f64> = r.iter().zip(z).map(|(&a, &b)| a.hypot(b - zc)).collect();
        let mean = d.iter().sum::<f64>() / d.len() as f64;
        let spread = d.iter().map(|v| (v - mean).abs()).fold(0.0, f64::max);
        (mean, spread)
    }

    #[test]
    fn spherical_bubble_follows_rayleigh_plesset() {
        let p = FluidParams::default();
        let mut m = FluidModel::new(p.clone()).unwrap();
        let mut st = m.initial_state(None).unwrap();
        let rdot0 = p.gas.energy_start_speed(p.rho, p.p_inf, p.r0, p.r_max);
        let mut dt_prev = st.dt_last;
        let mut samples = vec![];
        // from dt_min the steps grow by DT_GROWTH per step to the rule's: 80 steps to t ~ 0.09
        for _ in 0..80 {
            let dt = m.dt_next(&st);
            assert!(dt <= DT_GROWTH * dt_prev * (1.0 + 1e-15) && dt <= p.dt_max);
            let rep = m.step(&mut st, dt, &[], &[]).unwrap();
            assert!(!rep.collapsed);
            // predictor and corrector solves (no interface input)
            assert_eq!((rep.t, rep.dt, rep.solves), (st.t, dt, 2));
            dt_prev = dt;
            samples.push((st.t, radius_stats(&st.r, &st.z, p.z0)));
        }
        assert_eq!(st.steps, 80);
        assert_eq!(st.status, Status::Running);
        let t_end = st.t;
        assert!(t_end > 0.05, "t_end {t_end}");
        let rp = integrate(p.gas, p.rho, p.p_inf, p.r0, rdot0, t_end);
        let (mut worst, mut worst_spread) = (0.0f64, 0.0f64);
        for (t, (mean, spread)) in samples {
            let r_rp = radius_at(&rp, t);
            // the bubble stays a sphere about z0 ...
            worst_spread = worst_spread.max(spread / mean);
            // ... and grows like the Rayleigh-Plesset bubble
            worst = worst.max((mean - r_rp).abs() / r_rp);
        }
        // measured (24 panels, 40 steps to t = 0.088, R = 0.4 -> 0.58): 3.1e-4 and 2.0e-4
        assert!(worst < 1e-3, "worst relative radius error {worst}");
        assert!(worst_spread < 1e-3, "worst relative spread {worst_spread}");
        // it has grown well beyond r0 meanwhile
        assert!(radius_at(&rp, t_end) > 1.2 * p.r0);
        // the potential stays uniform over the surface
        let (lo, hi) = st
            .phi
            .iter()
            .fold((f64::MAX, f64::MIN), |(a, b), &v| (a.min(v), b.max(v)));
        assert!(hi - lo < 1e-3 * lo.abs(), "phi {lo} .. {hi}");
    }

    #[test]
    fn step_is_reproducible_from_a_cloned_state() {
        let mut m = FluidModel::new(FluidParams {
            bubble_panels: 12,
            ..FluidParams::default()
        })
        .unwrap();
        let mut a = m.initial_state(None).unwrap();
        for _ in 0..3 {
            let dt = m.dt_next(&a);
            m.step(&mut a, dt, &[], &[]).unwrap();
        }
        let mut b = a.clone();
        let dt = m.dt_next(&a);
        let ra = m.step(&mut a, dt, &[], &[]).unwrap();
        // the workspace carries nothing from one step into the next
        let mut other = FluidModel::new(FluidParams {
            bubble_panels: 12,
            ..FluidParams::default()
        })
        .unwrap();
        let rb = other.step(&mut b, dt, &[], &[]).unwrap();
        assert_eq!(ra, rb);
        assert_eq!(a, b);
    }

    /// FNV-1a over the bits of the node arrays after 150 Heun steps near a rigid wall with a
    /// scheduled smoothing (16 panels).
    fn heun_digest() -> u64 {
        let mut m = FluidModel::new(FluidParams {
            bubble_panels: 16,
            boundary: crate::model::Boundary::RigidWall {
                model: crate::model::WallModel::Image,
            },
            smoothing_interval: Some(7),
            ..FluidParams::default()
        })
        .unwrap();
        let mut st = m.initial_state(None).unwrap();
        for _ in 0..150 {
            let dt = m.dt_next(&st);
            m.step(&mut st, dt, &[], &[]).unwrap();
        }
        let mut h = 0xcbf2_9ce4_8422_2325u64;
        for a in [&st.r, &st.z, &st.phi, &st.dphidn] {
            for v in a.iter() {
                for b in v.to_bits().to_le_bytes() {
                    h = (h ^ b as u64).wrapping_mul(0x0100_0000_01b3);
                }
            }
        }
        h ^ st.t.to_bits()
    }

    /// Heun with the dPhi rule is the report's integrator, kept bit for bit beside the
    /// error-controlled one: the digest was taken before Bogacki-Shampine was added (and the
    /// shipped scenes' histories compared byte for byte against that build).
    #[test]
    fn heun_is_bit_identical_to_before_the_error_controlled_integrator() {
        assert_eq!(heun_digest(), 3_473_117_430_315_446_698);
    }
}
