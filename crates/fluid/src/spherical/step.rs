//! The spherical model's time step: Dormand-Prince 5(4) with error control, the events (volume
//! minimum, `R < r_eq_end r_max`, contact) located on the step's cubic Hermite interpolant, and
//! the interface pressure at the step's end.

use super::*;

// Dormand-Prince 5(4): the boundary elements' tableau (crates/fluid/src/model/rk.rs)
use crate::model::DORMAND_PRINCE as DP;

/// The time of stage `st` (from 0) within the step: 0 for the first, 1 for the last (the first
/// of the next step).
fn stage_time(st: usize) -> f64 {
    match st {
        0 => 0.0,
        s if s <= DP.c.len() => DP.c[s - 1],
        _ => 1.0,
    }
}

/// The coefficient of stage `j`'s rate in stage `st` (`j < st`): the tableau's row, and for the
/// last stage the weights of the solution.
fn stage_weight(st: usize, j: usize) -> f64 {
    if st <= DP.a.len() {
        DP.a[st - 1][j]
    } else {
        DP.b[j]
    }
}

/// Most integrator attempts of one call of [`SphericalModel::step`].
const MAX_ATTEMPTS: usize = 1_000_000;
impl SphericalModel {
    /// The first step: 1e-3 of the start's shortest time scale (`R/|R'|`, `sqrt(R/|R''|)`,
    /// `T0`); the error control takes over from there.
    pub(super) fn first_step(&self, y: &[f64; 4], v0: f64, vn: &[f64]) -> f64 {
        let (f, m) = self.rates(y, v0, vn);
        let r = y[0];
        // dPhi/dt = -R R'' - R'^2 + (terms of the external field)
        let acc = ((f[1] + m.rdot * m.rdot) / r).abs();
        let tau = (r / (m.rdot.abs() + 1e-300))
            .min((r / (acc + 1e-300)).sqrt())
            .min(self.params.time_scale());
        (1e-3 * tau).clamp(self.params.dt_min(), self.params.dt_max)
    }

    /// The step the integrator proposes, within `[dt_min, dt_max]`.
    pub fn dt_next(&self, s: &SphericalState) -> f64 {
        s.dt_next.clamp(self.params.dt_min(), self.params.dt_max)
    }

    pub(super) fn scales(&self) -> [f64; 4] {
        let p = &self.params;
        let c = (p.pressure_scale() / p.rho).sqrt();
        let l = p.r_max;
        [l, l * c, l, l.powi(4) * c]
    }

    /// The event functions at `y`: `R'` (a minimum where it turns positive), `R - r_eq_end
    /// r_max` and the gap to the boundary `z_b - R` (walls and spheres alike: their nearest
    /// point is at z = 0 on the axis).
    fn events(&self, y: &[f64; 4], m: &Motion) -> [f64; 3] {
        let gap = match self.params.boundary {
            Boundary::FreeField => f64::INFINITY,
            _ => y[2] - y[0],
        };
        [m.rdot, y[0] - self.params.r_eq_end * self.params.r_max, gap]
    }

    /// Advance by `dt` with `vn(t') = vn + slope (t' - t)`; ends at the first volume minimum, at
    /// `R < r_eq_end r_max` or at contact, located within the step (the state is then at that
    /// time).
    pub fn step(
        &self,
        s: &mut SphericalState,
        dt: f64,
        vn: &[f64],
        slope: &[f64],
    ) -> Result<(), FluidError> {
        match s.status {
            Status::Running => {}
            Status::Failed(r) => return Err(FluidError::Terminated(r.name())),
            ended => {
                let name = self.end_of(ended).map_or("ended", BubbleEnd::text);
                return Err(FluidError::Terminated(name));
            }
        }
        let nif = self.n_interface();
        if vn.len() != nif || slope.len() != nif {
            return Err(FluidError::InvalidInput(format!(
                "vn has {} values and its slope {}, expected {nif}",
                vn.len(),
                slope.len()
            )));
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(FluidError::InvalidInput(format!(
                "step {dt}: must be > 0 and finite"
            )));
        }
        if vn.iter().chain(slope).any(|v| !v.is_finite()) {
            return Err(FluidError::InvalidInput("non-finite vn".into()));
        }
        let p = &self.params;
        let (t0, t_end) = (s.t, s.t + dt);
        s.dt_last = dt;
        // the structure's acceleration over the step for the pressure: from the velocity the
        // state last saw, so that a held input's jump at t0 acts as in the BEM's Eq. 18
        // (over the whole step asked for, also when an event ends it early: an event right after
        // a held input's jump must not divide the jump by a sliver)
        let accel: Vec<f64> = vn
            .iter()
            .zip(slope)
            .zip(&s.vn)
            .map(|((v, sl), a)| (v + sl * dt - a) / dt)
            .collect();
        let vn_at = |t: f64| -> Vec<f64> {
            vn.iter()
                .zip(slope)
                .map(|(a, b)| a + b * (t - t0))
                .collect()
        };
        let tol = p.ode_tol;
        let sc = self.scales();
        let (mut t, mut y) = (s.t, s.y);
        let (mut f, m0) = self.rates(&y, s.v0, &vn_at(t));
        let mut ev = self.events(&y, &m0);
        // a held input's jump at t0 changes R' at once: a minimum passed in that jump (R' < 0
        // with the velocity the state last saw, >= 0 with the new one) is found in the first step
        let before = self.events(&y, &self.motion(&y, &s.vn))[0];
        if before < 0.0 && ev[0] >= 0.0 {
            ev[0] = before;
        }
        let mut h = s.dt_next.min(p.dt_max);
        let mut h_taken = h;
        let mut attempts = 0;
        while t < t_end {
            attempts += 1;
            if attempts > MAX_ATTEMPTS {
                return Err(FluidError::InvalidSurface {
                    reason: SurfaceFailure::NonFinite,
                    t,
                });
            }
            // the last attempt lands on t_end (a host that follows dt_next asks for one step)
            let last = t + h * (1.0 + 1e-12) >= t_end;
            let hh = if last { t_end - t } else { h };
            let mut k = [[0.0; 4]; 7];
            k[0] = f;
            let mut ok = true;
            for st in 1..7 {
                let mut ys = y;
                for (j, kj) in k.iter().enumerate().take(st) {
                    for c in 0..4 {
                        ys[c] += hh * stage_weight(st, j) * kj[c];
                    }
                }
                if ys[0] <= 0.0 || ys.iter().any(|v| !v.is_finite()) {
                    ok = false;
                    break;
                }
                k[st] = self.rates(&ys, s.v0, &vn_at(t + stage_time(st) * hh)).0;
            }
            let mut y1 = y;
            let mut err2 = 0.0;
            if ok {
                for c in 0..4 {
                    let mut inc = 0.0;
                    let mut e = 0.0;
                    for st in 0..7 {
                        let b = DP.b.get(st).copied().unwrap_or(0.0);
                        inc += b * k[st][c];
                        e += DP.e[st] * k[st][c];
                    }
                    y1[c] += hh * inc;
                    let scale = tol * (sc[c] + y[c].abs().max(y1[c].abs()));
                    err2 += (hh * e / scale).powi(2);
                }
                ok = y1[0] > 0.0 && y1.iter().all(|v| v.is_finite());
            }
            let err = if ok {
                (err2 / 4.0).sqrt()
            } else {
                f64::INFINITY
            };
            if err.is_nan() || err > 1.0 {
                h = hh
                    * if err.is_finite() {
                        (0.9 * err.powf(-0.2)).clamp(0.2, 1.0)
                    } else {
                        0.25
                    };
                if h < 1e-14 * (t.abs() + p.time_scale()) {
                    return Err(FluidError::InvalidSurface {
                        reason: SurfaceFailure::NonFinite,
                        t,
                    });
                }
                continue;
            }
            let t1 = if last { t_end } else { t + hh };
            let (f1, m1) = self.rates(&y1, s.v0, &vn_at(t1));
            let ev1 = self.events(&y1, &m1);
            s.steps += 1;
            h_taken = hh;
            // the limited step rule's growth bound (as the BEM's): an explicit coupling with a
            // light structure is unstable after a few fivefold steps (membrane_dz, docs/SPHERICAL.md)
            let most = if p.step_limits { DT_GROWTH } else { 5.0 };
            let growth = if err > 0.0 {
                (0.9 * err.powf(-0.2)).clamp(0.2, most)
            } else {
                most
            };
            // a step shortened to land on t_end says nothing against the longer one
            let h_prop = (hh * growth).max(if last { h.min(hh * most) } else { 0.0 });
            let h_prop = h_prop.min(p.dt_max);
            // events: a volume minimum (R' from < 0 to >= 0), R below r_eq_end r_max, contact
            let which = if ev[0] < 0.0 && ev1[0] >= 0.0 {
                Some((0, Status::MinimumVolume))
            } else if p.r_eq_end > 0.0 && ev1[1] < 0.0 {
                Some((1, Status::MinimumVolume))
            } else if ev1[2] <= 0.0 {
                Some((2, Status::Contact))
            } else {
                None
            };
            // the root of event e in (t, t1) on the Hermite interpolant, by bisection
            let locate = |e: usize| -> (f64, [f64; 4]) {
                let herm = |tt: f64| hermite(t, t1, &y, &f, &y1, &f1, tt);
                let (mut lo, mut hi) = (t, t1);
                let g_lo = ev[e];
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if mid <= lo || mid >= hi {
                        break;
                    }
                    let ym = herm(mid);
                    let gm = self.events(&ym, &self.motion(&ym, &vn_at(mid)))[e];
                    if (gm < 0.0) == (g_lo < 0.0) && (e != 2 || gm > 0.0) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                (hi, herm(hi))
            };
            if ev[0] > 0.0 && ev1[0] <= 0.0 {
                // a maximum of R: recorded where it is, not at the step's end
                let (tm, ym) = locate(0);
                s.history.record_r_eq(ym[0], tm);
            }
            if let Some((e, status)) = which {
                let (hi, ye) = locate(e);
                s.t = hi;
                s.y = ye;
                s.status = status;
                s.history.collapse = Some(Collapse {
                    t_c: hi,
                    z_c: ye[2],
                    jet: JetDirection::None,
                    projected: false,
                });
                s.history.record_r_eq(ye[0], hi);
                s.dt_next = h_prop;
                self.finish(s, &vn_at(hi), &accel, h_taken);
                return Ok(());
            }
            t = t1;
            y = y1;
            f = f1;
            ev = ev1;
            s.history.record_r_eq(y[0], t);
            h = h_prop;
            s.dt_next = h_prop;
        }
        s.t = t_end;
        s.y = y;
        self.finish(s, &vn_at(t_end), &accel, h_taken);
        Ok(())
    }

    /// The node potential and interface pressure at the state's end (`an`: the structure's
    /// acceleration).
    fn finish(&self, s: &mut SphericalState, vn: &[f64], an: &[f64], dt: f64) {
        s.vn.copy_from_slice(vn);
        s.h_last = dt;
        self.phi_nodes(&s.y, vn, &mut s.phi_struct);
        let nif = self.n_interface();
        if nif > 0 {
            let (_, m) = self.rates(&s.y, s.v0, vn);
            let eps = self.rate_eps(&s.y, &m, dt);
            let mut rate = vec![0.0; self.rs.len()];
            self.phi_rate(&s.y, s.v0, vn, an, eps, &mut rate);
            for j in 0..nif {
                s.p_if[j] = self.params.p_inf - self.params.rho * rate[j];
            }
        }
    }
}

/// Cubic Hermite interpolation of `y` between `(ta, ya, fa)` and `(tb, yb, fb)`.
fn hermite(
    ta: f64,
    tb: f64,
    ya: &[f64; 4],
    fa: &[f64; 4],
    yb: &[f64; 4],
    fb: &[f64; 4],
    t: f64,
) -> [f64; 4] {
    let h = tb - ta;
    let s = (t - ta) / h;
    let (h00, h10) = ((1.0 + 2.0 * s) * (1.0 - s).powi(2), s * (1.0 - s).powi(2));
    let (h01, h11) = (s * s * (3.0 - 2.0 * s), s * s * (s - 1.0));
    let mut out = [0.0; 4];
    for c in 0..4 {
        out[c] = h00 * ya[c] + h10 * h * fa[c] + h01 * yb[c] + h11 * h * fb[c];
    }
    out
}
