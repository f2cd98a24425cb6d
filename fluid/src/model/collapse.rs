//! Surface checks and collapse: the pole meeting within a step, its record in the run history,
//! and the projection from the last valid state after a surface failure.

use super::state::{FluidState, Status};
use super::stepper::StepReport;
use super::{Boundary, FluidModel};
use crate::error::{FluidError, SurfaceFailure};

/// Direction of the re-entrant jet at collapse.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum JetDirection {
    /// No collapse (or a symmetric one).
    None,
    /// The south pole overtakes the north pole (jet upward).
    Up,
    /// The north pole overtakes the south pole (jet downward).
    Down,
}

/// Pole meeting, interpolated within the step in which the poles crossed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Collapse {
    /// Time at which the poles meet.
    pub t_c: f64,
    /// Height at which they meet.
    pub z_c: f64,
    /// Jet direction.
    pub jet: JetDirection,
    /// False when the poles met within a step; true when the run ended on an invalid surface
    /// and `t_c`, `z_c` are projected from the pole velocities of the last valid state
    /// ("not converged").
    pub projected: bool,
}

/// The first defect of the surface `(r, z)` with `phi` near `boundary`: non-finite values, an
/// interior node on or across the axis, a node on or across a wall or sphere, or two
/// non-adjacent panels crossing.
pub(super) fn check_surface(
    boundary: &Boundary,
    r: &[f64],
    z: &[f64],
    phi: &[f64],
) -> Option<SurfaceFailure> {
    let n = r.len();
    if r.iter().chain(z).chain(phi).any(|v| !v.is_finite()) {
        return Some(SurfaceFailure::NonFinite);
    }
    if r[1..n - 1].iter().any(|&v| v <= 0.0) {
        return Some(SurfaceFailure::AxisCrossing);
    }
    match *boundary {
        Boundary::FreeField => {}
        Boundary::RigidWall { .. } | Boundary::CompliantPatch { .. } => {
            if z.iter().any(|&v| v <= 0.0) {
                return Some(SurfaceFailure::WallCrossing);
            }
        }
        Boundary::RigidSphere { radius, .. } | Boundary::CompliantSphere { radius, .. } => {
            if r.iter()
                .zip(z)
                .any(|(&a, &b)| a.hypot(b + radius) <= radius)
            {
                return Some(SurfaceFailure::SphereCrossing);
            }
        }
    }
    // non-adjacent panel intersections
    let np = n - 1;
    for i in 0..np {
        let (a0, a1) = ((r[i], z[i]), (r[i + 1], z[i + 1]));
        for j in (i + 2)..np {
            if i == 0 && j == np - 1 {
                continue; // the two pole panels meet only through the interior
            }
            if segments_cross(a0, a1, (r[j], z[j]), (r[j + 1], z[j + 1])) {
                return Some(SurfaceFailure::SelfIntersection);
            }
        }
    }
    None
}

impl FluidModel {
    /// The step failed on `reason`: back to the last valid state, status `Failed`, the collapse
    /// projected from the pole velocities.
    pub(super) fn fail(
        &mut self,
        state: &mut FluidState,
        reason: SurfaceFailure,
    ) -> Result<StepReport, FluidError> {
        self.restore(state);
        state.status = Status::Failed(reason);
        state.history.collapse = project_collapse(state.t, &state.z, &state.dphidn);
        Err(FluidError::InvalidSurface { reason, t: state.t })
    }

    /// An invalid surface after the predictor or the corrector: a collapse if the poles met
    /// (corrector or predictor poles), otherwise a failure.
    pub(super) fn collapse_or_fail(
        &mut self,
        state: &mut FluidState,
        dt: f64,
        reason: SurfaceFailure,
    ) -> Result<StepReport, FluidError> {
        // the surface at the poles: if the poles crossed, report a collapse instead
        let n = self.nb;
        let (zn_old, zs_old) = (self.work.backup[1][0], self.work.backup[1][n - 1]);
        let (zn, zs) = (state.z[0], state.z[n - 1]);
        let (pzn, pzs) = (self.work.y[1][0], self.work.y[1][n - 1]);
        if zn <= zs && zn.is_finite() && zs.is_finite() {
            return Ok(self.record_collapse(state, dt, zn_old, zs_old, zn, zs));
        }
        if pzn <= pzs && pzn.is_finite() && pzs.is_finite() && reason != SurfaceFailure::NonFinite {
            return Ok(self.record_collapse(state, dt, zn_old, zs_old, pzn, pzs));
        }
        self.fail(state, reason)
    }

    /// The poles went from `(zn_old, zs_old)` at the start of the step to `(zn, zs)`, met or
    /// crossed: back to the start state, status `Collapsed`, the meeting recorded.
    pub(super) fn record_collapse(
        &mut self,
        state: &mut FluidState,
        dt: f64,
        zn_old: f64,
        zs_old: f64,
        zn: f64,
        zs: f64,
    ) -> StepReport {
        self.restore(state);
        state.status = Status::Collapsed;
        state.history.collapse = Some(pole_meeting(state.t, dt, zn_old, zs_old, zn, zs));
        StepReport {
            t: state.t,
            dt,
            speed_max: self.speed_max_of(state),
            solves: 0,
            collapsed: true,
        }
    }
}

/// The meeting of poles that went from `(zn_old, zs_old)` at time `t` to `(zn, zs)` at `t + dt`
/// (`zn <= zs`), interpolated linearly in the gap; the jet goes the way of the faster pole.
pub(super) fn pole_meeting(
    t: f64,
    dt: f64,
    zn_old: f64,
    zs_old: f64,
    zn: f64,
    zs: f64,
) -> Collapse {
    let gap_old = zn_old - zs_old;
    let gap_new = zn - zs;
    let f = (gap_old / (gap_old - gap_new)).clamp(0.0, 1.0);
    let zc = zn_old + f * (zn - zn_old);
    let dn = (zn - zn_old).abs();
    let ds = (zs - zs_old).abs();
    let jet = if dn > ds {
        JetDirection::Down
    } else if ds > dn {
        JetDirection::Up
    } else {
        JetDirection::None
    };
    Collapse {
        t_c: t + f * dt,
        z_c: zc,
        jet,
        projected: false,
    }
}

/// Projected pole meeting from the pole velocities of the surface with heights `z` and
/// `dphi/dn` at time `t` (`w = -dphi/dn` at the north pole, `+dphi/dn` at the south pole);
/// `None` when the poles are not closing.
pub(super) fn project_collapse(t: f64, z: &[f64], dphidn: &[f64]) -> Option<Collapse> {
    let n = z.len();
    let (zn, zs) = (z[0], z[n - 1]);
    let (wn, ws) = (-dphidn[0], dphidn[n - 1]);
    let closing = ws - wn;
    if closing.is_nan() || closing <= 0.0 || zn.is_nan() || zn <= zs {
        return None;
    }
    let dt = (zn - zs) / closing;
    let jet = if -wn > ws {
        JetDirection::Down
    } else if ws > -wn {
        JetDirection::Up
    } else {
        JetDirection::None
    };
    let c = Collapse {
        t_c: t + dt,
        z_c: zn + wn * dt,
        jet,
        projected: true,
    };
    (c.t_c.is_finite() && c.z_c.is_finite()).then_some(c)
}

/// Proper crossing of two segments (touching at end points does not count).
fn segments_cross(a: (f64, f64), b: (f64, f64), c: (f64, f64), d: (f64, f64)) -> bool {
    let orient = |p: (f64, f64), q: (f64, f64), r: (f64, f64)| {
        (q.0 - p.0) * (r.1 - p.1) - (q.1 - p.1) * (r.0 - p.0)
    };
    let d1 = orient(a, b, c);
    let d2 = orient(a, b, d);
    let d3 = orient(c, d, a);
    let d4 = orient(c, d, b);
    (d1 > 0.0) != (d2 > 0.0)
        && (d3 > 0.0) != (d4 > 0.0)
        && d1 != 0.0
        && d2 != 0.0
        && d3 != 0.0
        && d4 != 0.0
}
