//! The error-controlled time step: an explicit embedded Runge-Kutta pair, first same as last,
//! beside the report's Heun step (stepper.rs). Two pairs ([`Tableau`]): Bogacki-Shampine 3(2)
//! (Bogacki & Shampine 1989, the pair of MATLAB's ode23; four stages) and Dormand-Prince 5(4)
//! (Dormand & Prince 1980, the pair of MATLAB's ode45; seven stages).
//!
//! Each step advances with the higher-order solution and estimates its local error from the
//! embedded lower-order one. The last stage is the rate at the new surface, which needs the
//! solve at that surface; the state keeps its `dphi/dn` for the next step's first stage (that is
//! the "first same as last"), so an accepted step costs one solve per stage after the first
//! (Bogacki-Shampine three, Dormand-Prince six; Heun two) and a rejected one as many. Smoothing or
//! a remesh changes the surface after the estimate, which then costs one more solve.
//!
//! The error norm is the largest over the nodes of
//! `|e_r|, |e_z|` over `tolerance * R_eq` and `|e_phi|` over `tolerance * Phi`, with `R_eq` the
//! bubble's equivalent radius and `Phi = max(max_i |phi_i|, R_eq U)`, `U = sqrt(p_scale / rho)`,
//! at the start of the step. Relative to the bubble rather than to `r_max`, so that the shape of a
//! collapsing bubble is held to the same relative accuracy when it is a tenth of its largest
//! size (the collapse times, minimum radii and jets measured are decided there); the largest
//! potential as the relative scale of `phi` (its gauge is fixed: phi -> 0 at infinity) with the
//! floor `R_eq U` for a bubble at rest. The maximum over the nodes, not a mean, so a jet's few
//! nodes are held as tightly as the rest.
//!
//! The controller: `h_new = h min(FAC_MAX, max(FAC_MIN, SAFETY err^(-1/(q+1))))` with `q` the
//! embedded order (Bogacki-Shampine 1/3, Dormand-Prince 1/5), no growth in the step after a
//! rejection, within `[dt_min, dt_max]`. A
//! step whose error exceeds the tolerance, or one of whose stage surfaces is invalid, is restored
//! and retried shorter within the same call, so the call still ends at `t + dt`; at `dt_min` it
//! is accepted (as Heun's clamped step is). The poles meeting or contact in the new surface end
//! the run as after a Heun step; a step that carries the poles far past each other (their
//! meeting in its first half) is first retried shorter, so that the meeting interpolated in the
//! step is that of a step ending just past it. An intermediate stage that carries them past
//! each other is retried to end just past the meeting when that lies in the step's first three
//! quarters; later in the step (only Dormand-Prince's stages at c = 8/9 and 1 get there) the
//! meeting interpolated to the stage is recorded once it agrees within the error scale with the
//! one projected from the start's pole velocities, and the step is otherwise retried to end
//! halfway to it (docs/ACCURACY.md, "Fourth order in time"). The interface velocity over a step is linear,
//! `vn_start + vn_slope c h` at a stage of time `c`.

use super::collapse::{check_surface, pole_meeting, Collapse};
use super::state::FluidState;
use super::stepper::{solve_into, StepReport};
use super::FluidModel;
use crate::error::{FluidError, SurfaceFailure};
use crate::geometry::{equivalent_radius, volume};

/// Safety factor of the step-size controller.
pub const SAFETY: f64 = 0.9;
/// Largest growth of the step from one step to the next.
pub const FAC_MAX: f64 = 4.0;
/// Largest shrink of the step after a rejection.
pub const FAC_MIN: f64 = 0.2;

/// Smallest shrink of a step retried to end just past the poles' meeting.
const MEETING_SHRINK: f64 = 0.05;

/// The fraction of a step beyond which a pole meeting found at an intermediate stage is recorded
/// rather than retried: a retry ends at 1.2 times the meeting, which from here on is no shorter
/// than 0.9 of the step. Bogacki-Shampine's latest intermediate stage (c = 0.75) never gets
/// there; Dormand-Prince's at c = 8/9 and c = 1 do.
const MEETING_LATE: f64 = 0.75;

/// An explicit embedded Runge-Kutta pair with the first stage same as the last: stage 1 is the
/// rate at the step's start, stages `2 ..= s-1` at `c_i` with the nodes
/// `x + sum_j a_ij h k_j`, and stage `s` (at `c = 1`) the rate at the new solution
/// `x + h sum_j b_j k_j` (so `a_sj = b_j`, `b_s = 0`), which is the next step's first stage.
#[derive(Debug)]
pub struct Tableau {
    /// `c_2 ..= c_{s-1}`: the times of the intermediate stages (`c_1 = 0`, `c_s = 1`).
    pub c: &'static [f64],
    /// `a_ij` of the intermediate stages: row `i - 2` holds `a_i1 ..= a_i,i-1`.
    pub a: &'static [&'static [f64]],
    /// The weights `b_1 ..= b_{s-1}` of the solution carried (`b_s = 0`).
    pub b: &'static [f64],
    /// The error weights `e = b - b*` (`b*` the embedded solution's), `e_1 ..= e_s`.
    pub e: &'static [f64],
    /// The order `q` of the embedded solution: the controller's exponent is `1 / (q + 1)`.
    pub embedded_order: u32,
}

impl Tableau {
    /// The number of stages `s` (the first and last included).
    pub fn stages(&self) -> usize {
        self.e.len()
    }
}

/// Bogacki-Shampine 3(2): `b* = (7/24, 1/4, 1/3, 1/8)`.
pub const BOGACKI_SHAMPINE: Tableau = Tableau {
    c: &[0.5, 0.75],
    a: &[&[0.5], &[0.0, 0.75]],
    b: &[2.0 / 9.0, 1.0 / 3.0, 4.0 / 9.0],
    e: &[-5.0 / 72.0, 1.0 / 12.0, 1.0 / 9.0, -1.0 / 8.0],
    embedded_order: 2,
};

/// Dormand-Prince 5(4) (Dormand & Prince 1980, Table 2; Hairer, Norsett & Wanner I, Table 5.2):
/// `b* = (5179/57600, 0, 7571/16695, 393/640, -92097/339200, 187/2100, 1/40)`.
pub const DORMAND_PRINCE: Tableau = Tableau {
    c: &[0.2, 0.3, 0.8, 8.0 / 9.0, 1.0],
    a: &[
        &[0.2],
        &[3.0 / 40.0, 9.0 / 40.0],
        &[44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0],
        &[
            19372.0 / 6561.0,
            -25360.0 / 2187.0,
            64448.0 / 6561.0,
            -212.0 / 729.0,
        ],
        &[
            9017.0 / 3168.0,
            -355.0 / 33.0,
            46732.0 / 5247.0,
            49.0 / 176.0,
            -5103.0 / 18656.0,
        ],
    ],
    b: &[
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
    e: &[
        71.0 / 57600.0,
        0.0,
        -71.0 / 16695.0,
        71.0 / 1920.0,
        -17253.0 / 339200.0,
        22.0 / 525.0,
        -1.0 / 40.0,
    ],
    embedded_order: 4,
};

/// The most stages of a pair ([`DORMAND_PRINCE`]'s seven): the workspace holds the rates of all
/// but the last.
pub(super) const MAX_STAGES: usize = 7;

impl super::Integrator {
    /// The embedded pair of an error-controlled integrator (`None` for Heun).
    pub fn tableau(self) -> Option<&'static Tableau> {
        match self {
            super::Integrator::Heun => None,
            super::Integrator::BogackiShampine => Some(&BOGACKI_SHAMPINE),
            super::Integrator::DormandPrince => Some(&DORMAND_PRINCE),
        }
    }
}

/// `sum_j w_j k(j)` over the nonzero weights, left to right (the first term not added to a zero,
/// so that the sums are those of the pairs written out term by term).
#[inline]
fn weighted(w: &[f64], k: impl Fn(usize) -> f64) -> f64 {
    let mut acc: Option<f64> = None;
    for (j, &wj) in w.iter().enumerate() {
        if wj != 0.0 {
            let t = wj * k(j);
            acc = Some(acc.map_or(t, |a| a + t));
        }
    }
    acc.unwrap_or(0.0)
}

/// What one attempt of a step did.
enum Attempt {
    /// Accepted with this scaled error (<= 1, or > 1 at dt_min).
    Accepted(f64),
    /// Rejected and restored; retry with the step times this factor.
    Rejected(f64),
    /// The run ended in the attempt (poles met, contact, or a projected jet impact).
    Ended(StepReport),
}

/// The factor of the next step after an error `err` of a pair with embedded order `q`, growth
/// capped at `grow`.
fn factor(err: f64, q: u32, grow: f64) -> f64 {
    if err <= 0.0 {
        return grow;
    }
    (SAFETY * err.powf(-1.0 / f64::from(q + 1))).clamp(FAC_MIN, grow)
}

impl FluidModel {
    /// The first step of a run (Hairer, Norsett & Wanner's starting step, without its second
    /// evaluation): 1 % of the time in which the start's rates change the state by its error
    /// scale, `0.01 / max(max|u| / R_eq, max|Dphi/Dt| / Phi)`, within `[dt_min, dt_max]`. A
    /// step too long for the tolerance is rejected and retried as any other.
    pub(super) fn first_step(&mut self, state: &FluidState) -> f64 {
        let p = &self.params;
        let ell = equivalent_radius(volume(&state.r, &state.z));
        let u = (p.pressure_scale() / p.rho).sqrt();
        let phi_scale = state.phi.iter().fold(ell * u, |a, &v| a.max(v.abs()));
        let w = &mut self.work;
        w.rates
            .eval(p, &state.r, &state.z, &state.phi, &state.dphidn, state.v0);
        let mut rate = 0.0f64;
        for i in 0..self.nb {
            let speed = w.rates.k[0][i].hypot(w.rates.k[1][i]);
            rate = rate.max(speed / ell).max(w.rates.k[2][i].abs() / phi_scale);
        }
        let h = if rate > 0.0 { 0.01 / rate } else { p.dt_max };
        h.clamp(p.dt_min(), p.dt_max)
    }

    /// [`FluidModel::step`] for an error-controlled integrator (the arguments checked there):
    /// sub-steps of the pair `tab` from `state.t` to `state.t + dt`.
    pub(super) fn step_embedded(
        &mut self,
        tab: &'static Tableau,
        state: &mut FluidState,
        dt: f64,
        vn_value: &[f64],
        vn_slope: &[f64],
    ) -> Result<StepReport, FluidError> {
        let nif = self.n_interface();
        let mut solves = 0u32;
        // a changed input at t_i needs a fresh solve at the start state (as Heun)
        if nif > 0 && vn_value != state.vn.as_slice() {
            for j in 0..nif {
                self.work.q_s[j] = -vn_value[j];
            }
            self.solve_at_state(state)?;
            solves += 1;
            state.vn.copy_from_slice(vn_value);
        }
        let (dt_min, dt_max) = (self.params.dt_min(), self.params.dt_max);
        let t_end = state.t + dt;
        let next = |remaining: f64, proposal: f64| {
            // land on t_end without a sliver: the last two sub-steps split evenly
            if remaining <= proposal * (1.0 + 1e-9) {
                remaining
            } else if remaining < 2.0 * proposal {
                0.5 * remaining
            } else {
                proposal
            }
        };
        let mut h = next(dt, self.dt_next(state));
        let (mut rejected, mut after_rejection, mut accepted) = (0u32, false, 0u32);
        loop {
            match self.attempt(tab, state, h, vn_slope, &mut solves)? {
                Attempt::Ended(mut rep) => {
                    rep.rejected = rejected;
                    rep.substeps = accepted + 1;
                    return Ok(rep);
                }
                Attempt::Rejected(shrink) => {
                    rejected += 1;
                    state.history.rejected += 1;
                    after_rejection = true;
                    h = (h * shrink).max(dt_min);
                }
                Attempt::Accepted(err) => {
                    let mut rep = self.finish(state, h, vn_slope, solves);
                    solves = rep.solves;
                    accepted += 1;
                    let grow = if after_rejection { 1.0 } else { FAC_MAX };
                    state.dt_proposal =
                        (h * factor(err, tab.embedded_order, grow)).clamp(dt_min, dt_max);
                    after_rejection = false;
                    let remaining = t_end - state.t;
                    if rep.collapsed || remaining <= 1e-12 * t_end.abs().max(1.0) {
                        if !rep.collapsed {
                            state.t = t_end;
                            rep.t = t_end;
                        }
                        rep.dt = if rep.collapsed { h } else { dt };
                        rep.rejected = rejected;
                        rep.substeps = accepted;
                        return Ok(rep);
                    }
                    h = next(remaining, state.dt_proposal);
                }
            }
        }
    }

    /// One attempt of a step `h` of the pair `tab` from `state` (interface velocity `state.vn`
    /// at its start, `vn_slope` over it); `solves` counts the integral-equation solves.
    fn attempt(
        &mut self,
        tab: &Tableau,
        state: &mut FluidState,
        h: f64,
        vn_slope: &[f64],
        solves: &mut u32,
    ) -> Result<Attempt, FluidError> {
        let (nb, nif) = (self.nb, self.n_interface());
        let w = &mut self.work;
        w.backup[0].copy_from_slice(&state.r);
        w.backup[1].copy_from_slice(&state.z);
        w.backup[2].copy_from_slice(&state.phi);
        w.backup[3].copy_from_slice(&state.dphidn);
        w.backup_struct.copy_from_slice(&state.phi_struct);
        w.vn_start[..nif].copy_from_slice(&state.vn);
        let can_retry = h > self.params.dt_min() * (1.0 + 1e-9);
        let tol = self.params.tolerance;
        let ell = equivalent_radius(volume(&state.r, &state.z));
        let u = (self.params.pressure_scale() / self.params.rho).sqrt();
        let phi_scale = state.phi.iter().fold(ell * u, |a, &v| a.max(v.abs()));
        // k1 from the state's dphi/dn (the last stage of the step before)
        w.rates.eval_state(&self.params, state);
        std::mem::swap(&mut w.ks[0], &mut w.rates.k);
        // the intermediate stages, their nodes into work.y
        for (stage, (&c, row)) in tab.c.iter().zip(tab.a).enumerate() {
            let w = &mut self.work;
            for (f, x) in [&state.r, &state.z, &state.phi].into_iter().enumerate() {
                let y = &mut w.y[f];
                y.copy_from_slice(x);
                for (j, &a) in row.iter().enumerate() {
                    if a == 0.0 {
                        continue;
                    }
                    let (ah, k) = (a * h, &w.ks[j][f]);
                    for i in 0..nb {
                        y[i] += ah * k[i];
                    }
                }
            }
            if let Some(reason) = check_surface(&self.params.boundary, &w.y[0], &w.y[1], &w.y[2]) {
                return self.defect(state, c * h, reason, can_retry, true);
            }
            let (yzn, yzs) = (w.y[1][0], w.y[1][nb - 1]);
            if yzn <= yzs {
                // The stage carried the poles past each other: a solve at its inverted surface
                // gives garbage rates (see the Heun predictor). The meeting lies at `g` of the
                // step (interpolated between the start and the stage).
                let (zn_old, zs_old) = (state.z[0], state.z[nb - 1]);
                let g = c * (zn_old - zs_old) / ((zn_old - zs_old) - (yzn - yzs));
                if can_retry && g <= MEETING_LATE {
                    // early in the step: retry to end just past it
                    self.restore(state);
                    return Ok(Attempt::Rejected((1.2 * g).max(MEETING_SHRINK)));
                }
                // Late in it the step already ends just past it (a retry to `1.2 g` would be
                // no shorter: Dormand-Prince's stages at c = 8/9 and 1 would retry the same
                // step for ever). The meeting interpolated to the stage is recorded when it
                // agrees with the start's projection (its poles moving on at their start
                // velocities) within the step's error scale; else the step is retried to end
                // halfway to the meeting, so that the last surface before it is closer.
                let meeting = pole_meeting(state.t, c * h, zn_old, zs_old, yzn, yzs);
                if can_retry && !self.meeting_agrees(state, &meeting, tol * ell) {
                    self.restore(state);
                    return Ok(Attempt::Rejected(0.5 * g));
                }
                return Ok(Attempt::Ended(self.record_meeting(state, c * h, meeting)));
            }
            for j in 0..nif {
                w.q_s[j] = -(w.vn_start[j] + vn_slope[j] * c * h);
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
            *solves += 1;
            if let Err(reason) = res {
                return self.defect(state, c * h, reason, can_retry, true);
            }
            w.rates
                .eval(&self.params, &w.y[0], &w.y[1], &w.y[2], &w.q_pred, state.v0);
            std::mem::swap(&mut w.ks[stage + 1], &mut w.rates.k);
        }
        // the solution carried into the state
        let w = &mut self.work;
        for (f, x) in [&mut state.r, &mut state.z, &mut state.phi]
            .into_iter()
            .enumerate()
        {
            for i in 0..nb {
                x[i] += h * weighted(tab.b, |j| w.ks[j][f][i]);
            }
        }
        state.r[0] = 0.0;
        state.r[nb - 1] = 0.0;
        let (zn_old, zs_old) = (w.backup[1][0], w.backup[1][nb - 1]);
        let (zn, zs) = (state.z[0], state.z[nb - 1]);
        if zn <= zs {
            // The meeting is interpolated within the step: a step that carries the poles far
            // past each other (the meeting in its first half) is retried to end just past it.
            let f = (zn_old - zs_old) / ((zn_old - zs_old) - (zn - zs));
            if can_retry && f < 0.5 {
                self.restore(state);
                return Ok(Attempt::Rejected((1.2 * f).max(MEETING_SHRINK)));
            }
            return Ok(Attempt::Ended(
                self.record_collapse(state, h, zn_old, zs_old, zn, zs),
            ));
        }
        if let Some(reason) = check_surface(&self.params.boundary, &state.r, &state.z, &state.phi) {
            return self.defect(state, h, reason, can_retry, false);
        }
        for j in 0..nif {
            self.work.q_s[j] = -(self.work.vn_start[j] + vn_slope[j] * h);
        }
        let res = self.solve_at_state(state);
        *solves += 1;
        let res = match res {
            Err(FluidError::InvalidSurface { reason, .. }) => Err(reason),
            Err(e) => return Err(e),
            Ok(()) if !self.solution_finite(state) => Err(SurfaceFailure::NonFinite),
            Ok(()) => Ok(()),
        };
        if let Err(reason) = res {
            return self.defect(state, h, reason, can_retry, false);
        }
        // the last stage at the new surface, and the error of the embedded pair
        let w = &mut self.work;
        w.rates.eval_state(&self.params, state);
        let last = tab.stages() - 1;
        let mut err = 0.0f64;
        for f in 0..3 {
            let scale = tol * if f == 2 { phi_scale } else { ell };
            let (ks, kl) = (&w.ks, &w.rates.k[f]);
            for i in 0..nb {
                let e = h * weighted(tab.e, |j| if j < last { ks[j][f][i] } else { kl[i] });
                err = err.max(e.abs() / scale);
            }
        }
        if !err.is_finite() {
            err = f64::INFINITY;
        }
        if err > 1.0 && can_retry {
            self.restore(state);
            return Ok(Attempt::Rejected(factor(err, tab.embedded_order, 1.0)));
        }
        // accepted: smoothing and remesh as after a Heun step, then the solve at that surface
        if self.smooth_and_remesh(state) {
            if let Some(reason) =
                check_surface(&self.params.boundary, &state.r, &state.z, &state.phi)
            {
                return self.collapse_or_fail(state, h, reason).map(Attempt::Ended);
            }
            let res = self.solve_at_state(state);
            *solves += 1;
            if let Err(FluidError::InvalidSurface { reason, .. }) = res {
                return self.fail(state, reason).map(Attempt::Ended);
            }
            if !self.solution_finite(state) {
                return self
                    .fail(state, SurfaceFailure::NonFinite)
                    .map(Attempt::Ended);
            }
        }
        Ok(Attempt::Accepted(err))
    }

    /// Whether `meeting`, interpolated between `state` and a stage, is within `scale` in height
    /// of the meeting projected from `state` with its poles' velocities (the first stage's
    /// rates, `work.ks[0]`): the two differ by the poles' acceleration over the time to the
    /// meeting, which near a jet's impact is large (rigid_sphere: the south pole from 2.5 to
    /// 3.2 in its last 3e-4).
    fn meeting_agrees(&self, state: &FluidState, meeting: &Collapse, scale: f64) -> bool {
        let n = self.nb;
        let (wn, ws) = (self.work.ks[0][1][0], self.work.ks[0][1][n - 1]);
        let (gap, closing) = (state.z[0] - state.z[n - 1], ws - wn);
        if !(closing > 0.0 && gap > 0.0) {
            return false;
        }
        let z_projected = state.z[0] + wn * gap / closing;
        (meeting.z_c - z_projected).abs() <= scale
    }

    /// The solve at `state` left finite values (its `dphi/dn`, the structure potential).
    fn solution_finite(&self, state: &FluidState) -> bool {
        state.dphidn.iter().all(|v| v.is_finite())
            && self.work.phi_s_tmp.iter().all(|v| v.is_finite())
    }

    /// An invalid surface `reason` reached in `dt` from the step's start: at an intermediate
    /// `stage` (its nodes in `work.y`) a rejection while the step can shrink (a stage of a long
    /// step can overshoot a pole meeting or a wall that the step itself does not reach); on the
    /// new surface (in `state`) the poles meeting and contact end the run as in the Heun step,
    /// any other defect is a rejection; at `dt_min`, as Heun's corrector would.
    fn defect(
        &mut self,
        state: &mut FluidState,
        dt: f64,
        reason: SurfaceFailure,
        can_retry: bool,
        stage: bool,
    ) -> Result<Attempt, FluidError> {
        let n = self.nb;
        let poles = |z: &[f64]| z[0] <= z[n - 1] && z[0].is_finite() && z[n - 1].is_finite();
        let physical = !stage
            && (poles(&state.z)
                || matches!(
                    reason,
                    SurfaceFailure::WallCrossing | SurfaceFailure::SphereCrossing
                ));
        if physical || !can_retry {
            return self.collapse_or_fail(state, dt, reason).map(Attempt::Ended);
        }
        self.restore(state);
        Ok(Attempt::Rejected(FAC_MIN))
    }
}

#[cfg(test)]
mod tests {
    use super::Attempt;
    use crate::geometry::{equivalent_radius, volume};
    use crate::model::{Boundary, FluidModel, FluidParams, Integrator, Status};
    use crate::rayleigh_plesset::{integrate, radius_at};

    fn pair(integrator: Integrator, n: usize, tol: f64) -> FluidModel {
        FluidModel::new(FluidParams {
            bubble_panels: n,
            integrator,
            tolerance: tol,
            dt_max: 0.1,
            ..FluidParams::default()
        })
        .unwrap()
    }

    /// R_eq at `t_end` of the free-field bubble (the default parameters, `n` panels) under
    /// `integrator` at `tol`, and the steps taken.
    fn free_field_radius(integrator: Integrator, n: usize, tol: f64, t_end: f64) -> (f64, u64) {
        let mut m = pair(integrator, n, tol);
        let mut st = m.initial_state(None).unwrap();
        while st.t < t_end {
            let dt = m.dt_next(&st).min(t_end - st.t);
            m.step(&mut st, dt, &[], &[]).unwrap();
        }
        (equivalent_radius(volume(&st.r, &st.z)), st.steps)
    }

    /// The pair's order on the free-field bubble against the Rayleigh-Plesset ODE (t = 0.6, the
    /// growth from R = 0.4 to 0.98): the error is the panels' (falling as N^-2, independent of
    /// the tolerance) plus the time stepping's; the latter, `err(tol) - err(1e-8)`, falls in
    /// proportion to the tolerance (global error ~ tol for a local error held at tol per step
    /// with the third-order solution carried), as steps^-3.
    #[test]
    fn the_pair_shows_its_order_on_the_free_field_bubble() {
        let p = FluidParams::default();
        let rdot0 = p.gas.energy_start_speed(p.rho, p.p_inf, p.r0, p.r_max);
        let t_end = 0.6;
        let rp = radius_at(&integrate(p.gas, p.rho, p.p_inf, p.r0, rdot0, t_end), t_end);
        let err = |n, tol| {
            let (r, steps) = free_field_radius(Integrator::BogackiShampine, n, tol, t_end);
            ((r - rp) / rp, steps as f64)
        };
        let (space24, _) = err(24, 1e-8);
        let (space48, _) = err(48, 1e-8);
        // measured: -1.182e-3 and -2.955e-4, ratio 4.00
        let space_order = (space24 / space48).log2();
        assert!((1.8..2.2).contains(&space_order), "{space24:e} {space48:e}");
        let tols = [1e-4, 1e-5, 1e-6];
        let runs: Vec<(f64, f64)> = tols.iter().map(|&t| err(24, t)).collect();
        let time: Vec<f64> = runs.iter().map(|r| (r.0 - space24).abs()).collect();
        // measured: 1.87e-5, 2.30e-6, 2.55e-7 (slope 0.93 per decade) in 16, 29, 58 steps
        let per_decade = (time[0] / time[2]).log10() / 2.0;
        assert!((0.8..1.2).contains(&per_decade), "{time:?}");
        let in_steps = (time[0] / time[2]).ln() / (runs[2].1 / runs[0].1).ln();
        assert!(in_steps > 2.7, "{in_steps} from {runs:?}");
        // and the time error is below the panels' already at the default tolerance
        assert!(time[0] < 0.05 * space24.abs(), "{time:?}");
    }

    /// Dormand-Prince 5(4) error-controlled on the same free-field growth: the panels' error is
    /// separated as in Bogacki-Shampine's test (order 2 in N at tolerance 1e-8), the time
    /// stepping's, `err(tol) - err(1e-8)`, is below 1e-3 of it from tolerance 1e-3 on, and it
    /// takes a fifth of Bogacki-Shampine's steps at 1e-6. (Here `dt_max` = 0.1 decides most
    /// steps; the order in steps is the fixed-step test's below.)
    #[test]
    fn the_dormand_prince_pair_shows_its_order_on_the_free_field_bubble() {
        let p = FluidParams::default();
        let rdot0 = p.gas.energy_start_speed(p.rho, p.p_inf, p.r0, p.r_max);
        let t_end = 0.6;
        let rp = radius_at(&integrate(p.gas, p.rho, p.p_inf, p.r0, rdot0, t_end), t_end);
        let err = |n, tol| {
            let (r, steps) = free_field_radius(Integrator::DormandPrince, n, tol, t_end);
            ((r - rp) / rp, steps as f64)
        };
        let (space24, _) = err(24, 1e-8);
        let (space48, _) = err(48, 1e-8);
        // measured: -1.1818e-3 and -2.9548e-4 (Bogacki-Shampine's to four digits)
        let space_order = (space24 / space48).log2();
        assert!((1.8..2.2).contains(&space_order), "{space24:e} {space48:e}");
        let tols = [1e-3, 1e-4, 1e-5, 1e-6];
        let runs: Vec<(f64, f64)> = tols.iter().map(|&t| err(24, t)).collect();
        let time: Vec<f64> = runs.iter().map(|r| (r.0 - space24).abs()).collect();
        // measured: 5.5e-7, 5.4e-7, 4.2e-7, 7.5e-8 in 9, 9, 10, 11 steps
        assert!(time.iter().all(|&e| e < 1e-3 * space24.abs()), "{time:?}");
        assert!(time[3] < time[0], "{time:?}");
        // measured: 11 against 58
        let (_, bs_steps) = free_field_radius(Integrator::BogackiShampine, 24, 1e-6, t_end);
        assert!(
            runs[3].1 < 0.25 * bs_steps as f64,
            "{} {bs_steps}",
            runs[3].1
        );
    }

    /// R_eq at `t_end` of the free-field bubble (24 panels) in `n` equal steps of `integrator`:
    /// each call's proposal is set to the step and the tolerance is loose enough (0.1) that no
    /// step is rejected, so the pair runs as a fixed-step method.
    fn fixed_steps(integrator: Integrator, n: u32, t_end: f64) -> f64 {
        let mut m = pair(integrator, 24, 0.1);
        let mut st = m.initial_state(None).unwrap();
        let h = t_end / f64::from(n);
        for k in 0..n {
            st.dt_proposal = h;
            let dt = if k + 1 == n { t_end - st.t } else { h };
            let rep = m.step(&mut st, dt, &[], &[]).unwrap();
            assert_eq!((rep.rejected, rep.substeps), (0, 1), "{rep:?}");
        }
        equivalent_radius(volume(&st.r, &st.z))
    }

    /// The orders of the pairs in fixed steps on the free-field bubble (t = 1.2: the growth from
    /// R = 0.4 to 1 and the start of the collapse), against the same surface in 192 steps (which
    /// leaves the panels' error out): from 24 to 48 steps Dormand-Prince's error falls as
    /// steps^-6.3 (measured 6.73e-6 to 8.28e-8; 5.8 from 12 to 24), at least the order 5 of the
    /// solution it carries, and Bogacki-Shampine's as steps^-3.1 (1.12e-4 to 1.31e-5).
    #[test]
    fn the_pairs_show_their_orders_in_fixed_steps() {
        let t_end = 1.2;
        for (integ, lo, hi) in [
            (Integrator::DormandPrince, 4.0, 7.0),
            (Integrator::BogackiShampine, 2.7, 3.4),
        ] {
            let fine = fixed_steps(integ, 192, t_end);
            let e: Vec<f64> = [12, 24, 48]
                .iter()
                .map(|&n| (fixed_steps(integ, n, t_end) - fine).abs())
                .collect();
            let order = (e[1] / e[2]).log2();
            assert!((lo..hi).contains(&order), "{integ:?}: {e:?}, order {order}");
        }
    }

    /// The pairs' tables are consistent: every intermediate row sums to its `c`, the solution
    /// weights and the embedded ones to one (the error weights to zero), and the solution's
    /// weights meet the quadrature conditions `sum b c^k = 1/(k+1)` below its order (k <= 3).
    #[test]
    fn the_tables_are_consistent() {
        for tab in [&super::BOGACKI_SHAMPINE, &super::DORMAND_PRINCE] {
            assert_eq!(tab.c.len(), tab.a.len());
            assert_eq!(tab.b.len() + 1, tab.stages());
            for (c, row) in tab.c.iter().zip(tab.a) {
                assert!((row.iter().sum::<f64>() - c).abs() < 1e-14, "{c} {row:?}");
            }
            assert!((tab.b.iter().sum::<f64>() - 1.0).abs() < 1e-14);
            assert!(tab.e.iter().sum::<f64>().abs() < 1e-14);
            let cs: Vec<f64> = std::iter::once(0.0).chain(tab.c.iter().copied()).collect();
            let moment = |k: i32| {
                tab.b
                    .iter()
                    .zip(&cs)
                    .map(|(b, c)| b * c.powi(k))
                    .sum::<f64>()
            };
            let order = tab.embedded_order + 1;
            for k in 1..order.min(4) as i32 {
                assert!(
                    (moment(k) - 1.0 / f64::from(k + 1)).abs() < 1e-14,
                    "b c^{k}"
                );
            }
        }
    }

    /// A rejected attempt of `integrator` leaves the state as it was, bit for bit, and a step
    /// of at most `cap` that starts with a rejection retries shorter and still ends where it was
    /// asked to.
    fn a_rejected_attempt_restores_the_state(integrator: Integrator, cap: f64) {
        let tableau = integrator.tableau().expect("an embedded pair");
        let mut m = pair(integrator, 16, 1e-6);
        let mut st = m.initial_state(None).unwrap();
        for _ in 0..3 {
            let dt = m.dt_next(&st);
            m.step(&mut st, dt, &[], &[]).unwrap();
        }
        let before = st.clone();
        let mut solves = 0;
        // far beyond the proposal: the error is too large, or a stage surface invalid
        let h = 200.0 * m.dt_next(&st);
        match m.attempt(tableau, &mut st, h, &[], &mut solves).unwrap() {
            Attempt::Rejected(shrink) => assert!(shrink < 1.0),
            _ => panic!("{integrator:?}: a step of 200 proposals was accepted"),
        }
        assert_eq!(st, before);
        // a proposal that optimistic: the step tries it, rejects and retries within the call
        let h = h.min(cap);
        st.dt_proposal = h;
        let rep = m.step(&mut st, h, &[], &[]).unwrap();
        assert!(
            rep.rejected >= 1 && rep.substeps > 1,
            "{integrator:?}: {rep:?}"
        );
        assert_eq!((st.status, st.t), (Status::Running, before.t + h));
        assert_eq!(st.history.rejected, rep.rejected as u64);
        assert_eq!(st.steps, before.steps + rep.substeps as u64);
    }

    /// Dormand-Prince's rejected attempt restores the state bit for bit, as Bogacki-Shampine's;
    /// 200 of its long steps run past the collapse, so its retried call is of at most 0.2.
    #[test]
    fn a_rejected_dormand_prince_step_restores_the_state() {
        a_rejected_attempt_restores_the_state(Integrator::DormandPrince, 0.2);
    }

    /// Bogacki-Shampine's (the whole optimistic proposal retried within one call).
    #[test]
    fn a_rejected_step_restores_the_state() {
        a_rejected_attempt_restores_the_state(Integrator::BogackiShampine, f64::INFINITY);
    }

    /// The rigid_sphere case at 16 bubble panels and 30 on the sphere, uncoupled, to the poles'
    /// meeting under `integrator` at `tol`: the meeting and the accepted and rejected steps.
    fn sphere_collapse(integrator: Integrator, tol: f64) -> (crate::model::Collapse, u64, u64) {
        let mut m = FluidModel::new(FluidParams {
            bubble_panels: 16,
            boundary: Boundary::RigidSphere {
                radius: 4.0,
                panels: 30,
            },
            integrator,
            tolerance: tol,
            ..FluidParams::default()
        })
        .unwrap();
        let mut st = m.initial_state(None).unwrap();
        // the collapse is at t = 1.9033; a stalled step would never return from `step`
        while st.status == Status::Running && st.t < 2.5 && st.steps < 2000 {
            let dt = m.dt_next(&st).min(2.5 - st.t);
            m.step(&mut st, dt, &[], &[]).unwrap();
        }
        assert_eq!(
            st.status,
            Status::Collapsed,
            "{integrator:?} {tol}: t = {}",
            st.t
        );
        (st.history.collapse.unwrap(), st.steps, st.history.rejected)
    }

    /// Dormand-Prince reaches the collapse on a rigid sphere in as few steps as
    /// Bogacki-Shampine, and its meeting converges in the tolerance to Bogacki-Shampine's.
    /// Before, a stage at c = 8/9 that carried the poles past each other was retried to end at
    /// 1.2 times the meeting, which there is the step itself (1.2 x 0.9375 x 8/9 = 1): the same
    /// step for ever at t = 1.90322 (and on the 60-panel scene at 1.9035). Recording that
    /// meeting straight from the stage ended the run, with z_c off by up to 5.3e-5 at tolerance
    /// 1e-7 (from a surface 2.9e-4 before the meeting, whose south pole then still accelerates
    /// from 2.6 to 3.2); held to agree with the start's projection it converges.
    #[test]
    fn dormand_prince_reaches_the_collapse_on_a_rigid_sphere() {
        let (dp, dp_steps, dp_rejected) = sphere_collapse(Integrator::DormandPrince, 1e-4);
        let (fine, fine_steps, _) = sphere_collapse(Integrator::DormandPrince, 1e-7);
        let (bs, bs_steps, _) = sphere_collapse(Integrator::BogackiShampine, 1e-7);
        // measured: 211 steps (11 rejected) at 1e-4, 249 at 1e-7; Bogacki-Shampine 765 at 1e-7
        assert!(
            dp_steps < 300 && dp_rejected < 40,
            "{dp_steps} {dp_rejected}"
        );
        assert!(fine_steps < bs_steps / 2, "{fine_steps} {bs_steps}");
        // measured: t_c 1.9032516, 1.90325017 and 1.90325019; z_c 0.9712805, 0.97128248 and
        // 0.97128258 (3.6e-8 and 1.2e-7 from their values at 1e-8)
        assert!((dp.t_c - fine.t_c).abs() < 5e-6, "{dp:?} {fine:?}");
        assert!((dp.z_c - fine.z_c).abs() < 5e-6, "{dp:?} {fine:?}");
        assert!((fine.t_c - bs.t_c).abs() < 2e-7, "{fine:?} {bs:?}");
        assert!((fine.z_c - bs.z_c).abs() < 1e-6, "{fine:?} {bs:?}");
    }

    /// A stage whose surface is invalid (a step long enough to turn the bubble inside out) is a
    /// rejection, not a failure, while the step can still shrink.
    #[test]
    fn an_invalid_stage_is_retried_shorter() {
        let mut m = FluidModel::new(FluidParams {
            bubble_panels: 16,
            integrator: Integrator::BogackiShampine,
            boundary: Boundary::FreeField,
            ..FluidParams::default()
        })
        .unwrap();
        let mut st = m.initial_state(None).unwrap();
        let before = st.clone();
        let mut solves = 0;
        // the start's speed (about 2) carries the poles through each other in 0.5
        match m
            .attempt(&super::BOGACKI_SHAMPINE, &mut st, 0.5, &[], &mut solves)
            .unwrap()
        {
            Attempt::Rejected(shrink) => assert_eq!(shrink, super::FAC_MIN),
            Attempt::Accepted(e) => panic!("accepted with {e}"),
            Attempt::Ended(r) => panic!("ended: {r:?}"),
        }
        assert_eq!(st, before);
    }
}
