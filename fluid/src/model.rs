//! The bubble model: parameters, state, Heun time stepping (Eqs. 14-15), boundaries, interface
//! outputs and diagnostics.

use crate::bem::{Bem, Closure};
use crate::error::{FluidError, SurfaceFailure};
use crate::gas::{dphi_dt, GasModel};
use crate::geometry::{
    arc_lengths, central_derivative, centroid_z, smooth5, volume, Parity, SplineWork,
};
use crate::kernel::PanelQuadrature;
use std::f64::consts::PI;

/// How the simulation starts.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum StartCondition {
    /// Spherical bubble of radius `r0` with `phi0 = -R0 R0dot` from the energy integral (Eq. 9).
    EnergyIntegral,
    /// Bubble at rest (`phi = 0`).
    AtRest,
}

/// Model of a flat rigid wall at z = 0.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum WallModel {
    /// Image source, no wall panels (exact for an infinite wall).
    Image,
    /// Paneled wall out to `radius` with `panels` panels of increasing length (the report).
    Panels {
        /// Outer radius of the paneled wall.
        radius: f64,
        /// Number of wall panels.
        panels: usize,
    },
}

/// Boundaries other than the bubble. The fluid is `z > 0` for walls and patches; spheres are
/// centred at `(0, -radius)`, so their north pole is at the origin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Boundary {
    /// Unbounded fluid.
    FreeField,
    /// Rigid flat wall z = 0.
    RigidWall {
        /// Image or panels.
        model: WallModel,
    },
    /// Rigid sphere, `panels` equal panels north to south pole.
    RigidSphere {
        /// Sphere radius.
        radius: f64,
        /// Number of panels.
        panels: usize,
    },
    /// Compliant disc `r < radius` in a rigid wall z = 0 (image + patch panels).
    CompliantPatch {
        /// Patch radius.
        radius: f64,
        /// Number of equal patch panels.
        panels: usize,
    },
    /// Compliant sphere, `panels` equal panels north to south pole.
    CompliantSphere {
        /// Sphere radius.
        radius: f64,
        /// Number of panels.
        panels: usize,
    },
}

/// Tangential derivative on the bubble.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum TangentialDerivative {
    /// Three-point central differences in arc length (the report).
    CentralDifference,
    /// Periodic cubic spline in arc length over the mirrored meridian.
    Spline,
}

/// Interface pressure method.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PressureMethod {
    /// `P_{i+1} = P_inf - rho (phi_{i+1} - phi_i) / (t_{i+1} - t_i)` (Eq. 18 corrected).
    FiniteDifference,
    /// Solve the integral equation for `dphi/dt` (harmonic, Eq. 12) at the end of each step.
    DphiDtSolve,
}

/// Parameters of the fluid model (consistent units; see the crate docs for conventions).
#[derive(Debug, Clone, PartialEq)]
pub struct FluidParams {
    /// Fluid density.
    pub rho: f64,
    /// Ambient pressure at the depth of the initial bubble centre.
    pub p_inf: f64,
    /// Bubble contents.
    pub gas: GasModel,
    /// Gravitational acceleration `g` (acting in -z); `None` = off.
    pub gravity: Option<f64>,
    /// Initial radius.
    pub r0: f64,
    /// Initial centre height.
    pub z0: f64,
    /// Maximum radius of the energy-integral start.
    pub r_max: f64,
    /// Start condition.
    pub start: StartCondition,
    /// Number of bubble panels (nodes = panels + 1, poles included).
    pub bubble_panels: usize,
    /// Other boundaries.
    pub boundary: Boundary,
    /// `dPhi_max` of the step rule `dt = dPhi_max / (1 + q_max^2/2)`.
    pub dphi_max: f64,
    /// Largest step.
    pub dt_max: f64,
    /// Smallest step is `dt_max / dt_min_ratio` (the report: 200).
    pub dt_min_ratio: f64,
    /// Tangential derivative method.
    pub tangential: TangentialDerivative,
    /// Five-point smoothing every this many steps (`None` = off).
    pub smoothing_interval: Option<usize>,
    /// Redistribute nodes to equal arc length after every step.
    pub remesh: bool,
    /// Interface pressure method.
    pub pressure: PressureMethod,
    /// The step rule: the report's `dPhi_max / (p_inf/rho + q_max^2/2)` alone (`false`), or with
    /// two extra limits (`true`, the default): `dPhi_max / max|Dphi/Dt|` and growth by at most
    /// [`DT_GROWTH`] per step from `dt_min` at the start. Without them the gas bubble's rebound
    /// and the explosive start are less accurate (docs/validation/fluid.md).
    pub step_limits: bool,
}

impl Default for FluidParams {
    /// The `free_field` case of PHYSICS.md sec. 7 (gas, R0 = 0.4, P_g0 = 1.5, gamma = 1.25,
    /// Z0 = 1.5, P_inf = rho = 1), 24 bubble panels.
    fn default() -> Self {
        FluidParams {
            rho: 1.0,
            p_inf: 1.0,
            gas: GasModel::Polytropic {
                p_g0: 1.5,
                gamma: 1.25,
            },
            gravity: None,
            r0: 0.4,
            z0: 1.5,
            r_max: 1.0,
            start: StartCondition::EnergyIntegral,
            bubble_panels: 24,
            boundary: Boundary::FreeField,
            dphi_max: 0.01,
            dt_max: 0.01,
            dt_min_ratio: 200.0,
            tangential: TangentialDerivative::CentralDifference,
            smoothing_interval: None,
            remesh: false,
            pressure: PressureMethod::FiniteDifference,
            step_limits: true,
        }
    }
}

fn bad(field: &'static str, value: impl std::fmt::Display, valid: &'static str) -> FluidError {
    FluidError::InvalidParameter {
        field,
        value: value.to_string(),
        valid,
    }
}

fn positive(field: &'static str, v: f64) -> Result<(), FluidError> {
    if v.is_finite() && v > 0.0 {
        Ok(())
    } else {
        Err(bad(field, v, "a finite number > 0"))
    }
}

impl FluidParams {
    /// Check every field; the error names the field, its value and the valid range.
    pub fn validate(&self) -> Result<(), FluidError> {
        positive("rho", self.rho)?;
        positive("p_inf", self.p_inf)?;
        match self.gas {
            GasModel::Polytropic { p_g0, gamma } => {
                positive("gas.p_g0", p_g0)?;
                if !(gamma.is_finite() && gamma > 1.0) {
                    return Err(bad("gas.gamma", gamma, "a finite number > 1"));
                }
            }
            GasModel::Vapour { p_v } => {
                if !(p_v.is_finite() && p_v >= 0.0 && p_v < self.p_inf) {
                    return Err(bad("gas.p_v", p_v, "0 <= p_v < p_inf"));
                }
            }
        }
        if let Some(g) = self.gravity {
            if !(g.is_finite() && g >= 0.0) {
                return Err(bad("gravity", g, "None or a finite number >= 0"));
            }
        }
        positive("r0", self.r0)?;
        positive("r_max", self.r_max)?;
        if !self.z0.is_finite() {
            return Err(bad("z0", self.z0, "a finite number"));
        }
        if self.start == StartCondition::EnergyIntegral {
            if self.r0 > self.r_max {
                return Err(bad(
                    "r0",
                    self.r0,
                    "r0 <= r_max for the energy-integral start",
                ));
            }
            let v = self
                .gas
                .energy_start_speed(self.rho, self.p_inf, self.r0, self.r_max);
            if !v.is_finite() {
                return Err(bad(
                    "r_max",
                    self.r_max,
                    "a value for which the energy integral gives a real start speed",
                ));
            }
        }
        if !(4..=2000).contains(&self.bubble_panels) {
            return Err(bad("bubble_panels", self.bubble_panels, "4 ..= 2000"));
        }
        positive("dphi_max", self.dphi_max)?;
        positive("dt_max", self.dt_max)?;
        if !(self.dt_min_ratio.is_finite() && self.dt_min_ratio >= 1.0) {
            return Err(bad(
                "dt_min_ratio",
                self.dt_min_ratio,
                "a finite number >= 1",
            ));
        }
        if self.smoothing_interval == Some(0) {
            return Err(bad("smoothing_interval", 0, "None or >= 1"));
        }
        let clear = |field, c: f64| -> Result<(), FluidError> {
            if c > 0.0 {
                Ok(())
            } else {
                Err(bad(
                    field,
                    self.z0,
                    "the initial bubble clear of the boundary",
                ))
            }
        };
        match self.boundary {
            Boundary::FreeField => {}
            Boundary::RigidWall { model } => {
                if let WallModel::Panels { radius, panels } = model {
                    positive("boundary.radius", radius)?;
                    if !(1..=2000).contains(&panels) {
                        return Err(bad("boundary.panels", panels, "1 ..= 2000"));
                    }
                    if radius <= self.r0 {
                        return Err(bad("boundary.radius", radius, "larger than r0"));
                    }
                }
                clear("z0", self.z0 - self.r0)?;
            }
            Boundary::CompliantPatch { radius, panels } => {
                positive("boundary.radius", radius)?;
                if !(1..=2000).contains(&panels) {
                    return Err(bad("boundary.panels", panels, "1 ..= 2000"));
                }
                clear("z0", self.z0 - self.r0)?;
            }
            Boundary::RigidSphere { radius, panels }
            | Boundary::CompliantSphere { radius, panels } => {
                positive("boundary.radius", radius)?;
                if !(2..=2000).contains(&panels) {
                    return Err(bad("boundary.panels", panels, "2 ..= 2000"));
                }
                clear("z0", self.z0 + radius - radius - self.r0)?;
            }
        }
        Ok(())
    }

    fn dt_min(&self) -> f64 {
        self.dt_max / self.dt_min_ratio
    }
}

/// Run status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Steps can continue.
    Running,
    /// The poles met (see [`Collapse`]).
    Collapsed,
    /// The surface became invalid; the state is the last valid one.
    Failed(SurfaceFailure),
}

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

/// The evolving state; cheap to clone (a few vectors of node values).
#[derive(Debug, Clone, PartialEq)]
pub struct FluidState {
    /// Time.
    pub t: f64,
    /// Bubble node radii, north to south pole.
    pub r: Vec<f64>,
    /// Bubble node heights.
    pub z: Vec<f64>,
    /// Potential on the bubble nodes.
    pub phi: Vec<f64>,
    /// `dphi/dn` on the bubble nodes (n into the bubble), consistent with `r, z, phi`.
    pub dphidn: Vec<f64>,
    /// Potential on all structure nodes (rigid or compliant).
    pub phi_struct: Vec<f64>,
    /// Interface potential at the previous step (finite-difference pressure).
    pub phi_if_prev: Vec<f64>,
    /// Interface absolute pressure.
    pub p_if: Vec<f64>,
    /// Interface normal velocity used in the last solve (positive into the fluid).
    pub vn: Vec<f64>,
    /// Initial bubble volume (gas law).
    pub v0: f64,
    /// Steps taken.
    pub steps: u64,
    /// Last step size.
    pub dt_last: f64,
    /// Status.
    pub status: Status,
    /// Collapse, once the poles met.
    pub collapse: Option<Collapse>,
    /// Largest equivalent radius so far and its time.
    pub r_eq_max: (f64, f64),
    /// Smallest equivalent radius so far (the start included) and its time.
    pub r_eq_min: (f64, f64),
}

/// Largest ratio of consecutive steps proposed by [`FluidModel::dt_next`].
pub const DT_GROWTH: f64 = 1.25;

const STATE_MAGIC: &[u8; 4] = b"FLST";
const STATE_VERSION: u32 = 1;

impl FluidState {
    /// Serialize (little endian, magic `FLST` and a version tag).
    pub fn to_bytes(&self) -> Vec<u8> {
        let mut b = Vec::with_capacity(
            64 + 8 * (5 * self.r.len() + 4 * self.p_if.len() + self.phi_struct.len()),
        );
        b.extend_from_slice(STATE_MAGIC);
        b.extend_from_slice(&STATE_VERSION.to_le_bytes());
        let f = |b: &mut Vec<u8>, v: f64| b.extend_from_slice(&v.to_le_bytes());
        let arr = |b: &mut Vec<u8>, a: &[f64]| {
            b.extend_from_slice(&(a.len() as u64).to_le_bytes());
            for v in a {
                b.extend_from_slice(&v.to_le_bytes());
            }
        };
        f(&mut b, self.t);
        for a in [
            &self.r,
            &self.z,
            &self.phi,
            &self.dphidn,
            &self.phi_struct,
            &self.phi_if_prev,
            &self.p_if,
            &self.vn,
        ] {
            arr(&mut b, a);
        }
        f(&mut b, self.v0);
        b.extend_from_slice(&self.steps.to_le_bytes());
        f(&mut b, self.dt_last);
        let (st, sub) = match self.status {
            Status::Running => (0u8, 0u8),
            Status::Collapsed => (1, 0),
            Status::Failed(r) => (2, r as u8),
        };
        b.push(st);
        b.push(sub);
        match self.collapse {
            None => b.push(0),
            Some(c) => {
                b.push(1);
                f(&mut b, c.t_c);
                f(&mut b, c.z_c);
                b.push(match c.jet {
                    JetDirection::None => 0,
                    JetDirection::Up => 1,
                    JetDirection::Down => 2,
                });
                b.push(c.projected as u8);
            }
        }
        for v in [
            self.r_eq_max.0,
            self.r_eq_max.1,
            self.r_eq_min.0,
            self.r_eq_min.1,
        ] {
            f(&mut b, v);
        }
        b
    }

    /// Read a state written by [`FluidState::to_bytes`].
    pub fn from_bytes(bytes: &[u8]) -> Result<Self, FluidError> {
        let mut rd = Reader { b: bytes, pos: 0 };
        if rd.take(4)? != STATE_MAGIC {
            return Err(FluidError::Deserialize(
                "bad magic (not a fluid state)".into(),
            ));
        }
        let ver = u32::from_le_bytes(rd.take(4)?.try_into().expect("4 bytes"));
        if ver != STATE_VERSION {
            return Err(FluidError::Deserialize(format!(
                "version {ver}, expected {STATE_VERSION}"
            )));
        }
        let t = rd.f64()?;
        let mut arrs: [Vec<f64>; 8] = Default::default();
        for a in arrs.iter_mut() {
            *a = rd.arr()?;
        }
        let v0 = rd.f64()?;
        let steps = u64::from_le_bytes(rd.take(8)?.try_into().expect("8 bytes"));
        let dt_last = rd.f64()?;
        let st = rd.take(2)?;
        let failures = [
            SurfaceFailure::NonFinite,
            SurfaceFailure::AxisCrossing,
            SurfaceFailure::SelfIntersection,
            SurfaceFailure::WallCrossing,
            SurfaceFailure::SphereCrossing,
            SurfaceFailure::SingularMatrix,
        ];
        let status = match (st[0], st[1]) {
            (0, _) => Status::Running,
            (1, _) => Status::Collapsed,
            (2, k) if (k as usize) < failures.len() => Status::Failed(failures[k as usize]),
            other => return Err(FluidError::Deserialize(format!("bad status {other:?}"))),
        };
        let collapse = match rd.take(1)?[0] {
            0 => None,
            1 => {
                let t_c = rd.f64()?;
                let z_c = rd.f64()?;
                let jet = match rd.take(1)?[0] {
                    0 => JetDirection::None,
                    1 => JetDirection::Up,
                    2 => JetDirection::Down,
                    k => return Err(FluidError::Deserialize(format!("bad jet tag {k}"))),
                };
                let projected = rd.take(1)?[0] != 0;
                Some(Collapse {
                    t_c,
                    z_c,
                    jet,
                    projected,
                })
            }
            k => return Err(FluidError::Deserialize(format!("bad collapse tag {k}"))),
        };
        let e = [rd.f64()?, rd.f64()?, rd.f64()?, rd.f64()?];
        if rd.pos != bytes.len() {
            return Err(FluidError::Deserialize("trailing bytes".into()));
        }
        let [r, z, phi, dphidn, phi_struct, phi_if_prev, p_if, vn] = arrs;
        let n = r.len();
        if z.len() != n
            || phi.len() != n
            || dphidn.len() != n
            || phi_if_prev.len() != p_if.len()
            || vn.len() != p_if.len()
        {
            return Err(FluidError::Deserialize("inconsistent array lengths".into()));
        }
        Ok(FluidState {
            t,
            r,
            z,
            phi,
            dphidn,
            phi_struct,
            phi_if_prev,
            p_if,
            vn,
            v0,
            steps,
            dt_last,
            status,
            collapse,
            r_eq_max: (e[0], e[1]),
            r_eq_min: (e[2], e[3]),
        })
    }
}

struct Reader<'a> {
    b: &'a [u8],
    pos: usize,
}

impl<'a> Reader<'a> {
    fn take(&mut self, n: usize) -> Result<&'a [u8], FluidError> {
        if self.pos + n > self.b.len() {
            return Err(FluidError::Deserialize("truncated".into()));
        }
        let s = &self.b[self.pos..self.pos + n];
        self.pos += n;
        Ok(s)
    }
    fn f64(&mut self) -> Result<f64, FluidError> {
        Ok(f64::from_le_bytes(
            self.take(8)?.try_into().expect("8 bytes"),
        ))
    }
    fn arr(&mut self) -> Result<Vec<f64>, FluidError> {
        let n = u64::from_le_bytes(self.take(8)?.try_into().expect("8 bytes")) as usize;
        if n > (self.b.len() - self.pos) / 8 {
            return Err(FluidError::Deserialize(
                "array length beyond the data".into(),
            ));
        }
        (0..n).map(|_| self.f64()).collect()
    }
}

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
    /// True when the poles met in this step.
    pub collapsed: bool,
}

/// Diagnostics of a state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Diagnostics {
    /// Height of the north pole.
    pub z_north: f64,
    /// Height of the south pole.
    pub z_south: f64,
    /// Bubble volume (polygonal body of revolution).
    pub volume: f64,
    /// Axial centroid of the bubble.
    pub centroid_z: f64,
    /// Gas pressure.
    pub p_gas: f64,
    /// Largest fluid speed on the bubble.
    pub speed_max: f64,
    /// Equivalent radius `(3V/(4 pi))^(1/3)`.
    pub r_eq: f64,
    /// Largest / smallest equivalent radius so far `(value, time)`.
    pub r_eq_max: (f64, f64),
    /// Smallest equivalent radius so far `(value, time)`.
    pub r_eq_min: (f64, f64),
    /// Kinetic energy of the fluid `(rho/2) int phi dphi/dn dS`.
    pub kinetic_energy: f64,
    /// `KE + p_inf V + gas energy - rho g V (z_centroid - z0)`; the last term (work against the
    /// hydrostatic ambient pressure `p_inf - rho g (z - z0)`) only with gravity on.
    pub energy: f64,
    /// The poles met.
    pub collapsed: bool,
    /// Meeting height (projected after a surface failure; before any collapse the mid-point of
    /// the poles, so that the output is never NaN).
    pub collapse_height: f64,
    /// Meeting time (projected after a surface failure; before any collapse the current time).
    pub collapse_time: f64,
    /// Smallest volume so far, `4/3 pi r_eq_min^3`.
    pub volume_min: f64,
    /// Jet direction at collapse.
    pub jet: JetDirection,
    /// Run status.
    pub status: Status,
}

#[derive(Debug, Clone)]
struct Work {
    s: Vec<f64>,
    tr: Vec<f64>,
    tz: Vec<f64>,
    phis: Vec<f64>,
    speed2: Vec<f64>,
    k1: [Vec<f64>; 3],
    k2: [Vec<f64>; 3],
    y: [Vec<f64>; 3],
    q_pred: Vec<f64>,
    phi_s_tmp: Vec<f64>,
    q_s: Vec<f64>,
    backup: [Vec<f64>; 4],
    backup_struct: Vec<f64>,
    tmp: Vec<f64>,
    tmp2: Vec<f64>,
    tmp3: Vec<f64>,
    spline: SplineWork,
}

impl Work {
    fn new(nb: usize, ns: usize) -> Self {
        let v = |n| vec![0.0; n];
        Work {
            s: v(nb),
            tr: v(nb),
            tz: v(nb),
            phis: v(nb),
            speed2: v(nb),
            k1: [v(nb), v(nb), v(nb)],
            k2: [v(nb), v(nb), v(nb)],
            y: [v(nb), v(nb), v(nb)],
            q_pred: v(nb),
            phi_s_tmp: v(ns),
            q_s: v(ns),
            backup: [v(nb), v(nb), v(nb), v(nb)],
            backup_struct: v(ns),
            tmp: v(nb.max(ns)),
            tmp2: v(nb),
            tmp3: v(nb),
            spline: SplineWork::new(nb),
        }
    }
}

/// The fluid model: immutable setup, the cached structure block, and the workspace.
#[derive(Debug, Clone)]
pub struct FluidModel {
    params: FluidParams,
    nb: usize,
    rs: Vec<f64>,
    zs: Vec<f64>,
    interface: bool,
    bem: Bem,
    work: Work,
}

/// Structure nodes for a boundary: `(r, z, is_interface, image, closure)`.
fn structure_nodes(b: &Boundary, r_max: f64) -> (Vec<f64>, Vec<f64>, bool, bool, Closure) {
    let sphere = |radius: f64, n: usize| -> (Vec<f64>, Vec<f64>) {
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
    };
    match *b {
        Boundary::FreeField => (vec![], vec![], false, false, Closure::FullSpace),
        Boundary::RigidWall {
            model: WallModel::Image,
        } => (vec![], vec![], false, true, Closure::ImageHalfSpace),
        Boundary::RigidWall {
            model: WallModel::Panels { radius, panels },
        } => {
            let r = graded_wall(radius, panels, 0.1 * r_max);
            let z = vec![0.0; r.len()];
            (r, z, false, false, Closure::TruncatedWall { radius })
        }
        Boundary::RigidSphere { radius, panels } => {
            let (r, z) = sphere(radius, panels);
            (r, z, false, false, Closure::FullSpace)
        }
        Boundary::CompliantSphere { radius, panels } => {
            let (r, z) = sphere(radius, panels);
            (r, z, true, false, Closure::FullSpace)
        }
        Boundary::CompliantPatch { radius, panels } => {
            let r = (0..=panels)
                .map(|k| radius * k as f64 / panels as f64)
                .collect();
            (
                r,
                vec![0.0; panels + 1],
                true,
                true,
                Closure::ImageHalfSpace,
            )
        }
    }
}

/// Wall node radii from 0 to `radius`: equal panels if they are no longer than `h1`, otherwise a
/// geometric progression whose first panel is `h1`.
pub fn graded_wall(radius: f64, panels: usize, h1: f64) -> Vec<f64> {
    if radius / panels as f64 <= h1 {
        return (0..=panels)
            .map(|k| radius * k as f64 / panels as f64)
            .collect();
    }
    // h1 (q^n - 1)/(q - 1) = radius, solve for q > 1 by bisection
    let n = panels as i32;
    let total = |q: f64| h1 * (q.powi(n) - 1.0) / (q - 1.0);
    let (mut lo, mut hi) = (1.0 + 1e-12, 2.0);
    while total(hi) < radius {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if total(mid) < radius {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let q = 0.5 * (lo + hi);
    let mut r = vec![0.0; panels + 1];
    let mut h = h1;
    for k in 1..=panels {
        r[k] = r[k - 1] + h;
        h *= q;
    }
    r[panels] = radius;
    r
}

impl FluidModel {
    /// Validate the parameters, build the boundary and precompute the structure block.
    pub fn new(params: FluidParams) -> Result<Self, FluidError> {
        params.validate()?;
        let nb = params.bubble_panels + 1;
        let (rs, zs, interface, image, closure) = structure_nodes(&params.boundary, params.r_max);
        let bem = Bem::new(nb, &rs, &zs, image, closure, PanelQuadrature::default());
        let work = Work::new(nb, rs.len());
        Ok(FluidModel {
            params,
            nb,
            rs,
            zs,
            interface,
            bem,
            work,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &FluidParams {
        &self.params
    }

    /// Number of interface nodes (0 for rigid boundaries and the free field).
    pub fn n_interface(&self) -> usize {
        if self.interface {
            self.rs.len()
        } else {
            0
        }
    }

    /// `(r, z)` of the interface nodes: from the axis outward (patch) or from the north pole
    /// (sphere). Empty without an interface.
    pub fn interface_nodes(&self) -> (&[f64], &[f64]) {
        if self.interface {
            (&self.rs, &self.zs)
        } else {
            (&[], &[])
        }
    }

    /// `(r, z)` of all structure nodes (rigid ones included).
    pub fn structure_nodes(&self) -> (&[f64], &[f64]) {
        (&self.rs, &self.zs)
    }

    /// Initial state: spherical bubble, the start potential, the first solve, and the initial
    /// interface pressure from the locally reacting condition `m d(phi_t)/dn = -rho phi_t`
    /// (`interface_mass_per_area[j]` = m at interface node j; `None` = rigid, m -> infinity).
    pub fn initial_state(
        &mut self,
        interface_mass_per_area: Option<&[f64]>,
    ) -> Result<FluidState, FluidError> {
        let p = self.params.clone();
        let n = p.bubble_panels;
        let nif = self.n_interface();
        if let Some(m) = interface_mass_per_area {
            if m.len() != nif {
                return Err(FluidError::InvalidInput(format!(
                    "interface_mass_per_area has {} values, expected {nif}",
                    m.len()
                )));
            }
            if let Some(v) = m.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
                return Err(FluidError::InvalidInput(format!(
                    "interface mass per area {v}: must be finite and >= 0"
                )));
            }
        }
        let r: Vec<f64> = (0..=n)
            .map(|k| {
                if k == 0 || k == n {
                    0.0
                } else {
                    p.r0 * (PI * k as f64 / n as f64).sin()
                }
            })
            .collect();
        let z: Vec<f64> = (0..=n)
            .map(|k| p.z0 + p.r0 * (PI * k as f64 / n as f64).cos())
            .collect();
        let phi0 = match p.start {
            StartCondition::AtRest => 0.0,
            StartCondition::EnergyIntegral => {
                -p.r0 * p.gas.energy_start_speed(p.rho, p.p_inf, p.r0, p.r_max)
            }
        };
        let phi = vec![phi0; n + 1];
        let v0 = volume(&r, &z);
        let req0 = (3.0 * v0 / (4.0 * PI)).cbrt();
        let ns = self.rs.len();
        let mut st = FluidState {
            t: 0.0,
            r,
            z,
            phi,
            dphidn: vec![0.0; n + 1],
            phi_struct: vec![0.0; ns],
            phi_if_prev: vec![0.0; nif],
            p_if: vec![p.p_inf; nif],
            vn: vec![0.0; nif],
            v0,
            steps: 0,
            // the step rule ramps up from the minimum step (a start at rest has zero speed but
            // the largest acceleration)
            dt_last: p.dt_min(),
            status: Status::Running,
            collapse: None,
            r_eq_max: (req0, 0.0),
            r_eq_min: (req0, 0.0),
        };
        self.work.q_s.iter_mut().for_each(|v| *v = 0.0);
        self.solve_into(
            &st.r.clone(),
            &st.z.clone(),
            &st.phi.clone(),
            &mut st.dphidn,
            &mut st.phi_struct,
        )?;
        if nif > 0 {
            st.phi_if_prev.copy_from_slice(&st.phi_struct);
            // phi_t on the bubble (Eq. 11 with gravity), Robin data on the interface
            self.rates(&st.r, &st.z, &st.phi, &st.dphidn, st.v0);
            let pg = p.gas.pressure(v0, v0);
            let mut phit_b = vec![0.0; n + 1];
            for i in 0..=n {
                let s2 = self.work.speed2[i];
                phit_b[i] = dphi_dt(s2, p.p_inf, pg, p.rho, p.gravity, st.z[i], p.z0) - s2;
            }
            let beta: Vec<f64> = match interface_mass_per_area {
                None => vec![0.0; nif],
                Some(m) => m
                    .iter()
                    .map(|&mj| p.rho / mj.max(1e-12 * p.rho * p.r_max))
                    .collect(),
            };
            self.bem
                .factor(Some(&beta))
                .map_err(|_| FluidError::InvalidSurface {
                    reason: SurfaceFailure::SingularMatrix,
                    t: 0.0,
                })?;
            let mut qb = vec![0.0; n + 1];
            let mut phit_s = vec![0.0; ns];
            self.bem
                .solve(&phit_b, &vec![0.0; ns], &mut qb, &mut phit_s);
            for j in 0..nif {
                st.p_if[j] = p.p_inf - p.rho * phit_s[j];
            }
            // restore the Neumann factorisation for later use of the factors
            self.bem
                .factor(None)
                .map_err(|_| FluidError::InvalidSurface {
                    reason: SurfaceFailure::SingularMatrix,
                    t: 0.0,
                })?;
        }
        Ok(st)
    }

    /// Assemble, factor and solve at the geometry `(r, z)` with `phi` on the bubble and
    /// `work.q_s` on the structure.
    fn solve_into(
        &mut self,
        r: &[f64],
        z: &[f64],
        phi: &[f64],
        q_b: &mut [f64],
        phi_s: &mut [f64],
    ) -> Result<(), FluidError> {
        self.bem.assemble(r, z);
        self.bem
            .factor(None)
            .map_err(|_| FluidError::InvalidSurface {
                reason: SurfaceFailure::SingularMatrix,
                t: f64::NAN,
            })?;
        self.bem.solve(phi, &self.work.q_s, q_b, phi_s);
        Ok(())
    }

    /// Rates `(dr/dt, dz/dt, Dphi/Dt)` into `work.k2` and `|grad phi|^2` into `work.speed2`;
    /// returns the largest speed.
    fn rates(&mut self, r: &[f64], z: &[f64], phi: &[f64], q: &[f64], v0: f64) -> f64 {
        let p = &self.params;
        let w = &mut self.work;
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
        let pg = p.gas.pressure(volume(r, z), v0);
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
            w.k2[0][i] = u;
            w.k2[1][i] = wv;
            w.k2[2][i] = dphi_dt(s2, p.p_inf, pg, p.rho, p.gravity, z[i], p.z0);
            w.speed2[i] = s2;
            qmax = qmax.max(s2);
        }
        qmax.sqrt()
    }

    /// The step rule of the report, `dPhi_max / (p_inf/rho + q_max^2/2)` (the report's
    /// dimensionless `1 + q_max^2/2` with the pressure scale `p_inf/rho` written out), also
    /// limited to `dPhi_max / max|Dphi/Dt|` and to [`DT_GROWTH`] times the last step, then
    /// clamped to `[dt_max/ratio, dt_max]`. The two extra limits are not in the report: at the
    /// minimum of a rebounding gas bubble (and at an explosive start from rest) the speed is
    /// near zero while the gas pressure, and so `Dphi/Dt`, is largest; the speed rule alone then
    /// takes steps that destroy the surface. Where `P_g <= P_inf` the report's rule is the binding
    /// one.
    pub fn dt_next(&self, state: &FluidState) -> f64 {
        let p = &self.params;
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

    fn speed_max_of(&self, st: &FluidState) -> f64 {
        self.speed_and_rate_max(st).0
    }

    /// Largest speed and largest `|Dphi/Dt|` on the bubble (central differences; read only).
    fn speed_and_rate_max(&self, st: &FluidState) -> (f64, f64) {
        let p = &self.params;
        let n = st.r.len();
        let pg = p.gas.pressure(volume(&st.r, &st.z), st.v0);
        let mut qmax = 0.0f64;
        let mut rmax = 0.0f64;
        for i in 0..n {
            let pn = st.dphidn[i];
            let mut ps = 0.0;
            if i > 0 && i < n - 1 {
                let hm = (st.r[i] - st.r[i - 1]).hypot(st.z[i] - st.z[i - 1]);
                let hp = (st.r[i + 1] - st.r[i]).hypot(st.z[i + 1] - st.z[i]);
                ps = (hm * hm * st.phi[i + 1] - hp * hp * st.phi[i - 1]
                    + (hp * hp - hm * hm) * st.phi[i])
                    / (hm * hp * (hm + hp));
            }
            let s2 = ps * ps + pn * pn;
            qmax = qmax.max(s2.sqrt());
            rmax = rmax.max(dphi_dt(s2, p.p_inf, pg, p.rho, p.gravity, st.z[i], p.z0).abs());
        }
        (qmax, rmax)
    }

    fn check_surface(&self, r: &[f64], z: &[f64], phi: &[f64]) -> Option<SurfaceFailure> {
        let n = r.len();
        if r.iter().chain(z).chain(phi).any(|v| !v.is_finite()) {
            return Some(SurfaceFailure::NonFinite);
        }
        if r[1..n - 1].iter().any(|&v| v <= 0.0) {
            return Some(SurfaceFailure::AxisCrossing);
        }
        match self.params.boundary {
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

    /// Advance by `dt` (Heun, Eqs. 14-15). `vn(t) = vn_value + vn_slope (t - state.t)` on the
    /// interface (positive into the fluid, so dphi/dn = -vn). On an invalid surface returns
    /// `Err(InvalidSurface)` with `state` left at the last valid state (status `Failed`). When the
    /// poles meet, the state is left at the last pre-collapse state, `collapse` is filled in and
    /// the report says `collapsed`; further steps return `Err(Terminated)`.
    pub fn step(
        &mut self,
        state: &mut FluidState,
        dt: f64,
        vn_value: &[f64],
        vn_slope: &[f64],
    ) -> Result<StepReport, FluidError> {
        match state.status {
            Status::Running => {}
            Status::Collapsed => return Err(FluidError::Terminated("the poles met")),
            Status::Failed(r) => return Err(FluidError::Terminated(r.name())),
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
            let mut phs = std::mem::take(&mut self.work.phi_s_tmp);
            let res = self.solve_at_state(state, &mut phs);
            self.work.phi_s_tmp = phs;
            res?;
            solves += 1;
            state.vn.copy_from_slice(vn_value);
        }
        // k1
        let (r, z, phi, q) = (
            std::mem::take(&mut state.r),
            std::mem::take(&mut state.z),
            std::mem::take(&mut state.phi),
            std::mem::take(&mut state.dphidn),
        );
        self.rates(&r, &z, &phi, &q, state.v0);
        std::mem::swap(&mut self.work.k1, &mut self.work.k2);
        // predictor
        for i in 0..self.nb {
            self.work.y[0][i] = r[i] + dt * self.work.k1[0][i];
            self.work.y[1][i] = z[i] + dt * self.work.k1[1][i];
            self.work.y[2][i] = phi[i] + dt * self.work.k1[2][i];
        }
        state.r = r;
        state.z = z;
        state.phi = phi;
        state.dphidn = q;
        let fail = |this: &mut Self,
                    state: &mut FluidState,
                    reason: SurfaceFailure|
         -> Result<StepReport, FluidError> {
            this.restore(state);
            state.status = Status::Failed(reason);
            state.collapse = project_collapse(state);
            Err(FluidError::InvalidSurface { reason, t: state.t })
        };
        let y = std::mem::take(&mut self.work.y);
        let bad = self.check_surface(&y[0], &y[1], &y[2]);
        if let Some(reason) = bad {
            self.work.y = y;
            // a pole crossing in the predictor is a collapse as well
            return self.collapse_or_fail(state, dt, reason, fail);
        }
        for j in 0..nif {
            self.work.q_s[j] = -(vn_value[j] + vn_slope[j] * dt);
        }
        let mut qp = std::mem::take(&mut self.work.q_pred);
        let mut phs = std::mem::take(&mut self.work.phi_s_tmp);
        let res = self.solve_into(&y[0], &y[1], &y[2], &mut qp, &mut phs);
        solves += 1;
        if res.is_err() {
            self.work.y = y;
            self.work.q_pred = qp;
            self.work.phi_s_tmp = phs;
            return fail(self, state, SurfaceFailure::SingularMatrix);
        }
        self.rates(&y[0], &y[1], &y[2], &qp, state.v0);
        self.work.y = y;
        self.work.q_pred = qp;
        self.work.phi_s_tmp = phs;
        // corrector into state arrays
        for i in 0..self.nb {
            state.r[i] += 0.5 * dt * (self.work.k1[0][i] + self.work.k2[0][i]);
            state.z[i] += 0.5 * dt * (self.work.k1[1][i] + self.work.k2[1][i]);
            state.phi[i] += 0.5 * dt * (self.work.k1[2][i] + self.work.k2[2][i]);
        }
        state.r[0] = 0.0;
        state.r[self.nb - 1] = 0.0;
        // collapse: poles met or crossed
        let (zn_old, zs_old) = (self.work.backup[1][0], self.work.backup[1][self.nb - 1]);
        let (zn, zs) = (state.z[0], state.z[self.nb - 1]);
        if zn <= zs {
            return Ok(self.record_collapse(state, dt, zn_old, zs_old, zn, zs));
        }
        if let Some(every) = self.params.smoothing_interval {
            if (state.steps + 1).is_multiple_of(every as u64) {
                let t = &mut self.work.tmp;
                smooth5(&mut state.r, Parity::Odd, t);
                smooth5(&mut state.z, Parity::Even, t);
                smooth5(&mut state.phi, Parity::Even, t);
            }
        }
        if self.params.remesh {
            self.remesh(state);
        }
        if let Some(reason) = self.check_surface(&state.r, &state.z, &state.phi) {
            return self.collapse_or_fail(state, dt, reason, fail);
        }
        // solve at the corrected state (also gives dphi/dn for the next k1)
        let mut phs = std::mem::take(&mut self.work.phi_s_tmp);
        let res = self.solve_at_state(state, &mut phs);
        solves += 1;
        self.work.phi_s_tmp = phs;
        if res.is_err() {
            return fail(self, state, SurfaceFailure::SingularMatrix);
        }
        if state.dphidn.iter().any(|v| !v.is_finite())
            || self.work.phi_s_tmp.iter().any(|v| !v.is_finite())
        {
            return fail(self, state, SurfaceFailure::NonFinite);
        }
        let t_new = state.t + dt;
        // interface outputs
        if nif > 0 {
            state.phi_if_prev.copy_from_slice(&state.phi_struct);
            for j in 0..nif {
                state.vn[j] = vn_value[j] + vn_slope[j] * dt;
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
                    let (r, z, phi, q) = (
                        std::mem::take(&mut state.r),
                        std::mem::take(&mut state.z),
                        std::mem::take(&mut state.phi),
                        std::mem::take(&mut state.dphidn),
                    );
                    self.rates(&r, &z, &phi, &q, state.v0);
                    state.r = r;
                    state.z = z;
                    state.phi = phi;
                    state.dphidn = q;
                    for i in 0..self.nb {
                        self.work.tmp2[i] = self.work.k2[2][i] - self.work.speed2[i];
                    }
                    for j in 0..nif {
                        self.work.q_s[j] = -vn_slope[j];
                    }
                    let mut qb = std::mem::take(&mut self.work.tmp3);
                    let mut pts = std::mem::take(&mut self.work.phi_s_tmp);
                    let tmp2 = std::mem::take(&mut self.work.tmp2);
                    self.bem.solve(&tmp2, &self.work.q_s, &mut qb, &mut pts);
                    for j in 0..nif {
                        state.p_if[j] = self.params.p_inf - self.params.rho * pts[j];
                    }
                    self.work.tmp2 = tmp2;
                    self.work.tmp3 = qb;
                    self.work.phi_s_tmp = pts;
                    solves += 1;
                }
            }
        }
        state.t = t_new;
        state.steps += 1;
        state.dt_last = dt;
        let req = (3.0 * volume(&state.r, &state.z) / (4.0 * PI)).cbrt();
        if req > state.r_eq_max.0 {
            state.r_eq_max = (req, t_new);
        }
        if req < state.r_eq_min.0 {
            state.r_eq_min = (req, t_new);
        }
        Ok(StepReport {
            t: t_new,
            dt,
            speed_max: self.speed_max_of(state),
            solves,
            collapsed: false,
        })
    }

    fn solve_at_state(
        &mut self,
        state: &mut FluidState,
        phi_s: &mut [f64],
    ) -> Result<(), FluidError> {
        let (r, z, phi) = (
            std::mem::take(&mut state.r),
            std::mem::take(&mut state.z),
            std::mem::take(&mut state.phi),
        );
        let res = self.solve_into(&r, &z, &phi, &mut state.dphidn, phi_s);
        state.r = r;
        state.z = z;
        state.phi = phi;
        res
    }

    fn restore(&mut self, state: &mut FluidState) {
        state.r.copy_from_slice(&self.work.backup[0]);
        state.z.copy_from_slice(&self.work.backup[1]);
        state.phi.copy_from_slice(&self.work.backup[2]);
        state.dphidn.copy_from_slice(&self.work.backup[3]);
        state.phi_struct.copy_from_slice(&self.work.backup_struct);
    }

    fn collapse_or_fail(
        &mut self,
        state: &mut FluidState,
        dt: f64,
        reason: SurfaceFailure,
        fail: impl Fn(&mut Self, &mut FluidState, SurfaceFailure) -> Result<StepReport, FluidError>,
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
        fail(self, state, reason)
    }

    fn record_collapse(
        &mut self,
        state: &mut FluidState,
        dt: f64,
        zn_old: f64,
        zs_old: f64,
        zn: f64,
        zs: f64,
    ) -> StepReport {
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
        self.restore(state);
        state.status = Status::Collapsed;
        state.collapse = Some(Collapse {
            t_c: state.t + f * dt,
            z_c: zc,
            jet,
            projected: false,
        });
        StepReport {
            t: state.t,
            dt,
            speed_max: self.speed_max_of(state),
            solves: 0,
            collapsed: true,
        }
    }

    /// Redistribute the nodes to equal chord arc length (cubic Hermite with spline slopes).
    fn remesh(&mut self, state: &mut FluidState) {
        let n = self.nb;
        let w = &mut self.work;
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
            w.y[0][i] = herm(&state.r, &w.tr);
            w.y[1][i] = herm(&state.z, &w.tz);
            w.y[2][i] = herm(&state.phi, &w.phis);
        }
        state.r.copy_from_slice(&w.y[0]);
        state.z.copy_from_slice(&w.y[1]);
        state.phi.copy_from_slice(&w.y[2]);
        state.r[0] = 0.0;
        state.r[n - 1] = 0.0;
    }

    /// Diagnostics of `state`.
    pub fn diagnostics(&self, state: &FluidState) -> Diagnostics {
        let n = state.r.len();
        let v = volume(&state.r, &state.z);
        let p = &self.params;
        let pg = p.gas.pressure(v, state.v0);
        let cz = centroid_z(&state.r, &state.z);
        let mut ke = 0.0;
        let g = 0.5 / 3f64.sqrt();
        let mut panel_ke =
            |ra: f64, za: f64, rb: f64, zb: f64, fa: f64, fb: f64, qa: f64, qb: f64| {
                let l = (rb - ra).hypot(zb - za);
                for t in [0.5 - g, 0.5 + g] {
                    let rr = ra + t * (rb - ra);
                    let ff = fa + t * (fb - fa);
                    let qq = qa + t * (qb - qa);
                    ke += 0.5 * l * 2.0 * PI * rr * ff * qq;
                }
            };
        for k in 0..n - 1 {
            panel_ke(
                state.r[k],
                state.z[k],
                state.r[k + 1],
                state.z[k + 1],
                state.phi[k],
                state.phi[k + 1],
                state.dphidn[k],
                state.dphidn[k + 1],
            );
        }
        if self.interface {
            for k in 0..self.rs.len().saturating_sub(1) {
                panel_ke(
                    self.rs[k],
                    self.zs[k],
                    self.rs[k + 1],
                    self.zs[k + 1],
                    state.phi_struct[k],
                    state.phi_struct[k + 1],
                    -state.vn[k],
                    -state.vn[k + 1],
                );
            }
        }
        ke *= 0.5 * p.rho;
        let (collapsed, ch, ct, jet) = match state.collapse {
            Some(c) => (!c.projected, c.z_c, c.t_c, c.jet),
            // no NaN in outputs: before a collapse, the pole mid-point and the current time
            None => (
                false,
                0.5 * (state.z[0] + state.z[n - 1]),
                state.t,
                JetDirection::None,
            ),
        };
        Diagnostics {
            z_north: state.z[0],
            z_south: state.z[n - 1],
            volume: v,
            centroid_z: cz,
            p_gas: pg,
            speed_max: self.speed_max_of(state),
            r_eq: (3.0 * v / (4.0 * PI)).cbrt(),
            r_eq_max: state.r_eq_max,
            r_eq_min: state.r_eq_min,
            kinetic_energy: ke,
            energy: ke + p.p_inf * v + p.gas.energy(v, state.v0)
                - p.gravity.map_or(0.0, |g| p.rho * g * v * (cz - p.z0)),
            collapsed,
            collapse_height: ch,
            collapse_time: ct,
            volume_min: 4.0 / 3.0 * PI * state.r_eq_min.0.powi(3),
            jet,
            status: state.status,
        }
    }

    /// Absolute pressure at the interface nodes.
    pub fn interface_pressure<'a>(&self, state: &'a FluidState) -> &'a [f64] {
        &state.p_if
    }

    /// Interface potential.
    pub fn interface_phi<'a>(&self, state: &'a FluidState) -> &'a [f64] {
        if self.interface {
            &state.phi_struct
        } else {
            &[]
        }
    }

    /// Copy of the bubble profile `(r, z)`, north to south pole.
    pub fn bubble_profile(&self, state: &FluidState) -> (Vec<f64>, Vec<f64>) {
        (state.r.clone(), state.z.clone())
    }
}

/// Projected pole meeting from the pole velocities of `st` (`w = -dphi/dn` at the north pole,
/// `+dphi/dn` at the south pole); `None` when the poles are not closing.
fn project_collapse(st: &FluidState) -> Option<Collapse> {
    let n = st.z.len();
    let (zn, zs) = (st.z[0], st.z[n - 1]);
    let (wn, ws) = (-st.dphidn[0], st.dphidn[n - 1]);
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
        t_c: st.t + dt,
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
