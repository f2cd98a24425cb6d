//! Surface checks and collapse: the pole meeting within a step, its record in the run history,
//! and the projection from the last valid state after a surface failure.

use super::state::{FluidState, Status};
use super::stepper::StepReport;
use super::{Boundary, BubbleEnd, FluidModel};
use crate::error::{FluidError, SurfaceFailure};
use crate::geometry::volume_on;

/// A surface failure within this fraction of the elapsed time before the projected pole meeting
/// is the jet's impact on the far side, not a failure (see `FluidModel::fail`).
pub const IMMINENT: f64 = 1e-3;

/// The leading pole of a jet moves at least this many times faster than the other one (at the
/// vapour wall collapses' last valid surfaces: 2.6); see [`IMMINENT`].
pub const JET_RATIO: f64 = 2.0;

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
    /// Is `s` a state this model could have reached (a state restored from bytes, which the seal
    /// only proves intact, not physical)? The surface as the step checks it (`check_surface`:
    /// finite, interior nodes off the axis, above a wall or outside a sphere, no crossing panels;
    /// the poles on the axis), a positive enclosed and reference volume and a finite positive gas
    /// pressure. A collapsed state's poles may have crossed and is not checked for crossings
    /// (nothing steps from it). The error names the first defect and where it is.
    pub fn check_physical(&self, s: &FluidState) -> Result<(), String> {
        let (r, z) = (&s.r, &s.z);
        let n = r.len();
        if n < 3 {
            return Err(format!("the bubble surface has {n} nodes (at least 3)"));
        }
        for (name, k) in [("north", 0), ("south", n - 1)] {
            if r[k].abs() > 1e-9 * (1.0 + z[k].abs()) {
                return Err(format!(
                    "r_b[{}] = {}: the {name} pole must lie on the axis r = 0",
                    k + 1,
                    r[k]
                ));
            }
        }
        let boundary = &self.params.boundary;
        if s.status != Status::Collapsed {
            if let Some(f) = check_surface(boundary, r, z, &s.phi) {
                let at = match f {
                    SurfaceFailure::WallCrossing => z
                        .iter()
                        .position(|&v| v <= 0.0)
                        .map(|j| format!(": z_b[{}] = {} is not above the wall z = 0", j + 1, z[j])),
                    SurfaceFailure::AxisCrossing => r[1..n - 1]
                        .iter()
                        .position(|&v| v <= 0.0)
                        .map(|j| format!(": r_b[{}] = {} must be > 0", j + 2, r[j + 1])),
                    SurfaceFailure::SphereCrossing => match *boundary {
                        Boundary::RigidSphere { radius, .. }
                        | Boundary::CompliantSphere { radius, .. } => r
                            .iter()
                            .zip(z)
                            .position(|(&a, &b)| a.hypot(b + radius) <= radius)
                            .map(|j| {
                                format!(
                                    ": node {} at (r, z) = ({}, {}) is inside the sphere of radius {radius}",
                                    j + 1,
                                    r[j],
                                    z[j]
                                )
                            }),
                        _ => None,
                    },
                    _ => None,
                };
                return Err(format!(
                    "the bubble surface is not valid ({}){}",
                    f.name(),
                    at.unwrap_or_default()
                ));
            }
        }
        let v = volume_on(self.params.surface, r, z);
        if !(v.is_finite() && v > 0.0) {
            return Err(format!("the bubble volume {v} must be > 0"));
        }
        if !(s.v0.is_finite() && s.v0 > 0.0) {
            return Err(format!("the reference volume v0 = {} must be > 0", s.v0));
        }
        let pg = self.params.gas.pressure(v, s.v0);
        if !(pg.is_finite() && pg >= 0.0) {
            return Err(format!(
                "the gas pressure {pg} of volume {v} must be finite and >= 0"
            ));
        }
        Ok(())
    }

    /// The named end of `status` (`None` while running or after a failure), as the FMU and the
    /// master report it.
    pub fn end_of(&self, status: Status) -> Option<BubbleEnd> {
        BubbleEnd::of(&self.params.boundary, status)
    }

    /// The step failed on `reason`: back to the last valid state, status `Failed`, the collapse
    /// projected from the pole velocities.
    pub(super) fn fail(
        &mut self,
        state: &mut FluidState,
        reason: SurfaceFailure,
    ) -> Result<StepReport, FluidError> {
        self.restore(state);
        let projected = project_collapse(state.t, &state.z, &state.dphidn);
        state.history.collapse = projected;
        let n = state.z.len();
        let (wn, ws) = (state.dphidn[0].abs(), state.dphidn[n - 1].abs());
        let jet = wn.max(ws) >= JET_RATIO * wn.min(ws);
        if let Some(c) = projected.filter(|c| jet && c.t_c - state.t <= IMMINENT * state.t) {
            // The jet is about to reach the far side: the poles meet within a sliver of the run
            // (the last valid state's pole velocities carry them there in 1e-3 of the elapsed
            // time), where the nodes of the rim and the jet cross first. A named end, the
            // meeting extrapolated over that sliver (`projected` stays true). Poles closing at
            // similar speeds are no jet but a failing nearly spherical surface: a failure.
            state.status = Status::Collapsed;
            return Ok(self.end_report(state, c.t_c - state.t));
        }
        state.status = Status::Failed(reason);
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
        if matches!(
            reason,
            SurfaceFailure::WallCrossing | SurfaceFailure::SphereCrossing
        ) {
            // the bubble reached the boundary within the step: a physical end, not a failure
            self.restore(state);
            state.status = Status::Contact;
            return Ok(self.end_report(state, dt));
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
        let meeting = pole_meeting(state.t, dt, zn_old, zs_old, zn, zs);
        self.record_meeting(state, dt, meeting)
    }

    /// [`FluidModel::record_collapse`] with the meeting already found: back to the start
    /// state, status `Collapsed`, `meeting` recorded.
    pub(super) fn record_meeting(
        &mut self,
        state: &mut FluidState,
        dt: f64,
        meeting: Collapse,
    ) -> StepReport {
        self.restore(state);
        state.status = Status::Collapsed;
        state.history.collapse = Some(meeting);
        self.end_report(state, dt)
    }

    /// The report of a step that ended the run at `state` (back at the step's start; `dt` the
    /// step that reached the end).
    fn end_report(&self, state: &FluidState, dt: f64) -> StepReport {
        StepReport {
            t: state.t,
            dt,
            speed_max: self.speed_max_of(state),
            solves: 0,
            rejected: 0,
            substeps: 1,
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::model::WallModel;
    use std::f64::consts::PI;

    #[test]
    fn segments_cross_only_properly() {
        let (o, x, y, xy) = ((0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (1.0, 1.0));
        // the diagonals of the unit square, either orientation
        assert!(segments_cross(o, xy, x, y));
        assert!(segments_cross(xy, o, y, x));
        // opposite sides: parallel, apart
        assert!(!segments_cross(o, x, y, xy));
        // sharing an end point
        assert!(!segments_cross(o, x, x, xy));
        // an end point on the other segment's interior (a T)
        assert!(!segments_cross(o, (2.0, 0.0), (1.0, 0.0), (1.0, 1.0)));
        // collinear and overlapping
        assert!(!segments_cross(o, (2.0, 0.0), x, (3.0, 0.0)));
        // the lines cross, the segments do not
        assert!(!segments_cross(o, (0.4, 0.4), x, y));
    }

    #[test]
    fn pole_meeting_interpolates_the_gap() {
        // gap 1 -> -0.2: met at f = 1/1.2 of the step; the north pole moved 0.8, the south 0.4
        let c = pole_meeting(2.0, 0.12, 1.0, 0.0, 0.2, 0.4);
        assert!((c.t_c - (2.0 + 0.1)).abs() < 1e-14, "{c:?}");
        assert!((c.z_c - (1.0 - 0.8 / 1.2)).abs() < 1e-14, "{c:?}");
        assert_eq!(c.jet, JetDirection::Down);
        assert!(!c.projected);
        // the south pole faster: jet up
        let c = pole_meeting(0.0, 1.0, 1.0, 0.0, 0.7, 0.9);
        assert_eq!(c.jet, JetDirection::Up);
        assert!((c.t_c - 1.0 / 1.2).abs() < 1e-14);
        assert!((c.z_c - (1.0 - 0.3 / 1.2)).abs() < 1e-14);
        // symmetric: no jet, meeting in the middle
        let c = pole_meeting(0.0, 1.0, 1.0, 0.0, 0.25, 0.75);
        assert_eq!(c.jet, JetDirection::None);
        assert!((c.t_c - 2.0 / 3.0).abs() < 1e-15 && (c.z_c - 0.5).abs() < 1e-15);
        // poles just touching at the end of the step: f = 1
        let c = pole_meeting(1.0, 0.5, 1.0, 0.0, 0.5, 0.5);
        assert_eq!((c.t_c, c.z_c), (1.5, 0.5));
    }

    #[test]
    fn projection_from_pole_velocities() {
        let z = [1.0, 0.5, 0.0];
        // north pole down at 1 (dphi/dn = 1, w = -1), south pole up at 3
        let c = project_collapse(4.0, &z, &[1.0, 0.0, 3.0]).unwrap();
        assert_eq!((c.t_c, c.z_c), (4.25, 0.75));
        assert_eq!(c.jet, JetDirection::Up);
        assert!(c.projected);
        // north pole faster
        let c = project_collapse(0.0, &z, &[3.0, 0.0, 1.0]).unwrap();
        assert_eq!((c.t_c, c.z_c), (0.25, 0.25));
        assert_eq!(c.jet, JetDirection::Down);
        // equal speeds
        let c = project_collapse(0.0, &z, &[1.0, 0.0, 1.0]).unwrap();
        assert_eq!((c.t_c, c.z_c, c.jet), (0.5, 0.5, JetDirection::None));
        // both moving up at the same speed, separating, or not finite: no projection
        assert_eq!(project_collapse(0.0, &z, &[-1.0, 0.0, 1.0]), None);
        assert_eq!(project_collapse(0.0, &z, &[-1.0, 0.0, -1.0]), None);
        assert_eq!(project_collapse(0.0, &z, &[f64::NAN, 0.0, 1.0]), None);
        assert_eq!(
            project_collapse(0.0, &[f64::NAN, 0.5, 0.0], &[1.0, 0.0, 1.0]),
            None
        );
        // poles already crossed
        assert_eq!(
            project_collapse(0.0, &[0.0, 0.5, 1.0], &[1.0, 0.0, 1.0]),
            None
        );
        // closing so slowly that the meeting time overflows
        assert_eq!(project_collapse(0.0, &z, &[0.0, 0.0, 1e-320]), None);
    }

    /// A circle of radius `a` centred at `(0, zc)`, `n` panels, north to south pole.
    fn circle(a: f64, zc: f64, n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let th = |k: usize| PI * k as f64 / n as f64;
        let r = (0..=n)
            .map(|k| {
                if k == 0 || k == n {
                    0.0
                } else {
                    a * th(k).sin()
                }
            })
            .collect();
        let z = (0..=n).map(|k| zc + a * th(k).cos()).collect();
        (r, z, vec![0.0; n + 1])
    }

    #[test]
    fn surface_checks() {
        let free = Boundary::FreeField;
        let (r, z, phi) = circle(0.4, 1.5, 12);
        assert_eq!(check_surface(&free, &r, &z, &phi), None);
        let mut p = phi.clone();
        p[3] = f64::NAN;
        assert_eq!(
            check_surface(&free, &r, &z, &p),
            Some(SurfaceFailure::NonFinite)
        );
        let mut rr = r.clone();
        rr[6] = 0.0;
        assert_eq!(
            check_surface(&free, &rr, &z, &phi),
            Some(SurfaceFailure::AxisCrossing)
        );
        // through a wall at z = 0 (the circle reaches z = -0.1)
        let (r2, z2, _) = circle(0.4, 0.3, 12);
        let wall = Boundary::RigidWall {
            model: WallModel::Image,
        };
        assert_eq!(check_surface(&free, &r2, &z2, &phi), None);
        assert_eq!(
            check_surface(&wall, &r2, &z2, &phi),
            Some(SurfaceFailure::WallCrossing)
        );
        let patch = Boundary::CompliantPatch {
            radius: 1.0,
            panels: 4,
        };
        assert_eq!(
            check_surface(&patch, &r2, &z2, &phi),
            Some(SurfaceFailure::WallCrossing)
        );
        assert_eq!(check_surface(&wall, &r, &z, &phi), None);
        // into a sphere of radius 1 centred at (0, -1)
        let sphere = Boundary::RigidSphere {
            radius: 1.0,
            panels: 8,
        };
        assert_eq!(check_surface(&sphere, &r, &z, &phi), None);
        assert_eq!(
            check_surface(&sphere, &r2, &z2, &phi),
            Some(SurfaceFailure::SphereCrossing)
        );
        // the south pole pulled up through the north pole: panels cross
        let mut zz = z.clone();
        zz[12] = 2.0;
        zz[11] = 1.95;
        assert_eq!(
            check_surface(&free, &r, &zz, &phi),
            Some(SurfaceFailure::SelfIntersection)
        );
    }
}
