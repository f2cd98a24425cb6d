//! Axisymmetric ring kernels and panel integrals (report Eq. 16).
//!
//! Conventions (see the crate docs): field point `p = (r_p, z_p)` in the meridian plane
//! `theta = 0`, source ring `q = (r_q, z_q)` swept through `theta in [0, 2 pi)`,
//! `G = 1 / |p - q|`, the normal `n_q = (n_r, n_z)` rotates with the ring, and
//! `dG/dn_q = (p - q) . n_q / |p - q|^3`. All quantities are full ring integrals
//! (`int_0^{2 pi} ... d theta`, no division by `2 pi`).
//!
//! With `a = (r_p + r_q)^2 + dz^2`, `b = (r_p - r_q)^2 + dz^2`, `m = 4 r_p r_q / a`, `m1 = b / a`,
//! `A = r_p^2 + r_q^2 + dz^2`, `B = 2 r_p r_q`:
//! - `I1 = int dtheta / D = 4 K(m) / sqrt(a)`,
//! - `I3 = int dtheta / D^3 = 4 E(m) / (b sqrt(a))`,
//! - `J3 = int cos(theta) dtheta / D^3 = (A I3 - I1) / B`,
//! - `int dG/dn_q dtheta = n_r (r_p J3 - r_q I3) + n_z dz I3`, `dz = z_p - z_q`,
//!   because `(p - q) . n_q = n_r (r_p cos(theta) - r_q) + n_z dz`.
//!
//! The radial part is evaluated as `r_p J3 - r_q I3 = (r_p - r_q) I3 - 8 r_p D(m) / a^{3/2}` with
//! `D = (K - E)/m` (derivation: `r_p J3 = (A I3 - I1)/(2 r_q)`, `A - 2 r_q^2 = b + 2 r_q (r_p - r_q)`,
//! `K - E = m D`). This form has no cancellation as `q -> p` (where `I3 ~ 1/b`) and no division
//! by `r_p r_q` on the axis.
//!
//! Panel integrals ([`PanelQuadrature`]) choose their rule by the distance `d` from the field
//! point to the panel (length `L`):
//! - regular (`d > far_ratio L`): one Gauss-Legendre rule whose order falls with `d / L` so that
//!   `(4 d / L)^(-2 n)`, the convergence factor of an `n`-point rule for an integrand analytic
//!   at distance `d`, stays below `far_tol`;
//! - near-singular: geometric grading toward the closest point, `n_near` points per piece;
//! - singular (the field point is a node of the panel): `K = A_K + L B_K` with
//!   `L = ln(1/m1) = ln(a / (s L)^2) + 2 ln(1/s)` (`s` the distance from the node in panel
//!   lengths), so every kernel is `f(s) = [f(s) - ln(1/s) f_log(s)] + ln(1/s) f_log(s)` with both
//!   brackets smooth: Gauss-Legendre for the first, the Gauss rule of weight `ln(1/s)` for the
//!   second (the log-singular quadrature of docs/PHYSICS.md, "Singular and regular quadrature"). A
//!   pole node (`r_p = 0`) has no singularity (`m = 0`) and takes the plain rule.

mod batch;
mod spline;
#[cfg(test)]
mod tests;

use crate::elliptic::{ellip_ked_m1, KeSplit};
use crate::quadrature::{GaussLegendre, GaussLog};
pub use batch::{axis_parts_batch, ln_lanes, ring_parts_batch, LANES};
use batch::{AxialRows, Lanes, RingKernel};
pub use spline::{CurvePoint, Segment, SplineFit};

/// Ring integrals of `G` and of `grad_q G` at one source ring.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RingValues {
    /// `int_0^{2pi} dtheta / |p - q|`.
    pub g: f64,
    /// Radial part: `int (p - q) . e_r(theta) / |p - q|^3 dtheta`; multiply by `n_r`.
    pub hr: f64,
    /// Axial part: `int (z_p - z_q) / |p - q|^3 dtheta`; multiply by `n_z`.
    pub hz: f64,
}

impl RingValues {
    /// `int dG/dn_q dtheta` for the source normal `(n_r, n_z)`.
    pub fn dn(&self, nr: f64, nz: f64) -> f64 {
        nr * self.hr + nz * self.hz
    }
}

/// Ring kernels for field point `(rp, zp)` and source ring `(rq, zq)`; `rp, rq >= 0`.
/// Singular (infinite) when the points coincide; finite on the axis.
pub fn ring(rp: f64, zp: f64, rq: f64, zq: f64) -> RingValues {
    let dr = rp - rq;
    let dz = zp - zq;
    let (i1, i3, c) = ring_parts(rp, rq, dr, dz);
    RingValues {
        g: i1,
        hr: dr * i3 - c,
        hz: dz * i3,
    }
}

/// `(I1, I3, C)` with `C = 8 r_p D(m) / a^{3/2}`, from `rp`, `rq` and the differences
/// `dr = rp - rq`, `dz = zp - zq` (passed separately so that callers can form them without
/// cancellation). Then `int dG/dn = I3 (p - q).n - n_r C` with `(p - q).n` the in-plane offset.
#[inline(always)]
pub fn ring_parts(rp: f64, rq: f64, dr: f64, dz: f64) -> (f64, f64, f64) {
    let sp = rp + rq;
    let a = sp * sp + dz * dz;
    let b = dr * dr + dz * dz;
    let inv_a = 1.0 / a;
    let m = 4.0 * rp * rq * inv_a;
    let m1 = b * inv_a;
    let inv_sa = a.sqrt() * inv_a;
    let (k, e, dd) = ellip_ked_m1(m, m1);
    let i1 = 4.0 * k * inv_sa;
    let i3 = 4.0 * e * inv_sa / b;
    (i1, i3, 8.0 * rp * dd * inv_a * inv_sa)
}

/// The coefficients of `ln(1/s)` in `r_q I1` and in `-n_r r_q C` at a source ring a distance
/// `s` (in units of the straight interval from the singular node) along a panel from the field
/// point: `(8 r_q B_K / sqrt(a), -4 n_r (B_K - B_E) / sqrt(a))`. Derivation: `L = ln(a / b)`,
/// `b = (s l)^2`, so `L` carries `2 ln(1/s)`; `I1 = 4 K / sqrt(a)`, `r_q C = 2 (K - E) / sqrt(a)`.
#[inline(always)]
fn log_coefficients(rp: f64, rq: f64, dz: f64, nr: f64) -> (f64, f64) {
    let sp = rp + rq;
    let a = sp * sp + dz * dz;
    let dr = rp - rq;
    let m1 = (dr * dr + dz * dz) / a;
    let split = KeSplit::new(m1);
    let inv_sa = 1.0 / a.sqrt();
    let bk = split.bk();
    (
        8.0 * rq * bk * inv_sa,
        -4.0 * nr * (bk - split.be()) * inv_sa,
    )
}

/// Integrals of one straight panel against linear shape functions (report Eq. 16):
/// `[G1, G2, GN1, GN2]`, where index 1 weights the panel's first node (`(L - l)/L`) and 2 its
/// second (`l / L`), each including the Jacobian `r(l)` and the full ring integral.
pub type PanelCoefficients = [f64; 4];

/// A straight panel's geometry, computed once per assembly and shared by all field points.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Panel {
    /// First node `(r, z)`.
    pub a: (f64, f64),
    /// `r_b - r_a`.
    pub dr: f64,
    /// `z_b - z_a`.
    pub dz: f64,
    /// Length.
    pub len: f64,
    /// `1 / len^2`.
    pub inv_l2: f64,
    /// Unit normal `(dz, -dr) / len` (out of the fluid for a chain ordered north to south).
    pub nr: f64,
    /// See `nr`.
    pub nz: f64,
}

impl Panel {
    /// The panel from `pa` to `pb`.
    #[inline]
    pub fn new(pa: (f64, f64), pb: (f64, f64)) -> Self {
        let dr = pb.0 - pa.0;
        let dz = pb.1 - pa.1;
        let l2 = dr * dr + dz * dz;
        let len = l2.sqrt();
        Panel {
            a: pa,
            dr,
            dz,
            len,
            inv_l2: 1.0 / l2,
            nr: dz / len,
            nz: -dr / len,
        }
    }
}

/// `C` of the regular rules' error model `(C d / L)^(-2 n)`. The ideal is 4 (a Bernstein
/// ellipse through the field point); measured against the adaptive reference the error falls
/// more slowly (large panels near the axis, where the ring kernel varies on the scale of `r`),
/// and 1 keeps the worst measured case within `far_tol` (test `far_tiers_meet_tolerance`).
const FAR_RATE: f64 = 1.0;

/// The highest regular order; it serves the whole zone from `far_ratio` out to its own tier.
const MAX_FAR_ORDER: usize = 8;

/// Most graded pieces on one side of a near-singular or singular point: the widths double from
/// at least `h_min = 2^-38` of the panel, so 40 reach any end of it; the bound only ends the
/// loop on a NaN geometry.
const MAX_PIECES: usize = 64;

/// The rule a field point takes on a panel.
#[derive(Debug, Clone, Copy)]
enum Zone {
    /// A regular rule: the index of its tier.
    Far(usize),
    /// Within `far_ratio` panel lengths: the closest point `ts` and squared distance `d2`.
    Close { ts: f64, d2: f64 },
}

/// One tier of the regular rules: beyond `ratio2 = (d / L)^2`, use `rule`.
#[derive(Debug, Clone)]
struct FarTier {
    ratio2: f64,
    rule: GaussLegendre,
}

/// Quadrature policy for panel integrals.
#[derive(Debug, Clone)]
pub struct PanelQuadrature {
    far: Vec<FarTier>,
    near: GaussLegendre,
    log: GaussLog,
    /// A field point farther than `far_ratio * L` from the panel uses one regular rule.
    pub far_ratio: f64,
    /// Target of the regular rules' convergence factor `(4 d / L)^(-2 n)`.
    pub far_tol: f64,
    /// Smallest graded sub-interval (fraction of the panel) next to a near-singular point; a
    /// field point closer than `h_min * L` counts as on the panel.
    pub h_min: f64,
}

impl Default for PanelQuadrature {
    /// `far_tol = 1e-10`, 8 points per near piece, the near zone within 2 panel lengths.
    fn default() -> Self {
        Self::new(1e-10, 8, 2.0)
    }
}

impl PanelQuadrature {
    /// Regular rules chosen per distance for the tolerance `far_tol` (orders 3 to 8), `n_near`
    /// points on each graded piece of a near panel, the near zone within `far_ratio` panel
    /// lengths; singular panels take the `n_near`-point Gauss-Legendre rule for the smooth part
    /// and the 8-point logarithmic rule.
    pub fn new(far_tol: f64, n_near: usize, far_ratio: f64) -> Self {
        // the smallest n with (C d / L)^(-2n) <= tol holds beyond d / L = tol^(-1/(2n)) / C
        let mut far = Vec::new();
        for n in 3..=MAX_FAR_ORDER {
            let ratio = if n == MAX_FAR_ORDER {
                far_ratio
            } else {
                (far_tol.powf(-1.0 / (2.0 * n as f64)) / FAR_RATE).max(far_ratio)
            };
            if far
                .last()
                .is_some_and(|t: &FarTier| t.ratio2 <= ratio * ratio)
            {
                continue;
            }
            far.push(FarTier {
                ratio2: ratio * ratio,
                rule: GaussLegendre::new(n),
            });
            if ratio <= far_ratio {
                break;
            }
        }
        PanelQuadrature {
            far,
            near: GaussLegendre::new(n_near),
            log: GaussLog::new(8),
            far_ratio,
            far_tol,
            h_min: 2f64.powi(-38),
        }
    }

    /// The regular tiers as `(d / L beyond which, points)`, nearest last.
    pub fn far_tiers(&self) -> Vec<(f64, usize)> {
        self.far
            .iter()
            .map(|t| (t.ratio2.sqrt(), t.rule.len()))
            .collect()
    }

    /// Panel coefficients for field point `(rp, zp)` and the panel from `pa` to `pb`
    /// (each `(r, z)`); with `image`, the image field point `(rp, -zp)` is added (rigid wall
    /// `z = 0` by the image source `G = 1/|p - q| + 1/|p' - q|`).
    pub fn panel(
        &self,
        rp: f64,
        zp: f64,
        pa: (f64, f64),
        pb: (f64, f64),
        image: bool,
    ) -> PanelCoefficients {
        self.panel_on(&Panel::new(pa, pb), rp, zp, image)
    }

    /// [`Self::panel`] with the panel geometry precomputed.
    #[inline]
    pub fn panel_on(&self, pan: &Panel, rp: f64, zp: f64, image: bool) -> PanelCoefficients {
        let mut c = self.panel_single(pan, rp, zp);
        if image {
            let ci = self.panel_single(pan, rp, -zp);
            for k in 0..4 {
                c[k] += ci[k];
            }
        }
        c
    }

    fn panel_single(&self, pan: &Panel, rp: f64, zp: f64) -> PanelCoefficients {
        let mut acc = [0.0; 4];
        let kernel = RingKernel::General;
        match self.zone(pan, rp, zp) {
            Zone::Far(tier) => self.accumulate_with(
                &self.far[tier].rule,
                (0.0, 1.0),
                (rp, zp),
                pan,
                kernel,
                &mut acc,
            ),
            Zone::Close { ts, d2 } => self.close(pan, rp, zp, (ts, d2), kernel, &mut acc),
        }
        acc
    }

    /// Which rule the field point `(rp, zp)` takes on `pan`.
    #[inline]
    fn zone(&self, pan: &Panel, rp: f64, zp: f64) -> Zone {
        let Zone::Close { ts, d2 } = self.close_zone(pan, rp, zp) else {
            unreachable!("close_zone is close")
        };
        let l2 = pan.len * pan.len;
        match self.far.iter().position(|tier| d2 > tier.ratio2 * l2) {
            Some(tier) => Zone::Far(tier),
            None => Zone::Close { ts, d2 },
        }
    }

    /// The closest point `ts` of `pan` to `(rp, zp)` and its squared distance `d2`, as the
    /// near-singular rule takes them.
    #[inline]
    fn close_zone(&self, pan: &Panel, rp: f64, zp: f64) -> Zone {
        let r0 = rp - pan.a.0;
        let z0 = zp - pan.a.1;
        // closest point on the segment
        let ts = ((r0 * pan.dr + z0 * pan.dz) * pan.inv_l2).clamp(0.0, 1.0);
        let cr = ts * pan.dr - r0;
        let cz = ts * pan.dz - z0;
        let d2 = cr * cr + cz * cz;
        Zone::Close { ts, d2 }
    }

    /// Add the coefficients of a chain of panels (panel `k` joins columns `col0 + k` and
    /// `col0 + k + 1`) for the field point `(rp, zp)` (and its image) to a row of `G` and `H`.
    /// The regular panels' points are gathered across panels into full batches of the kernel;
    /// near and singular panels are integrated one by one.
    #[allow(clippy::too_many_arguments)]
    pub fn add_chain(
        &self,
        panels: &[Panel],
        rp: f64,
        zp: f64,
        image: bool,
        col0: usize,
        grow: &mut [f64],
        hrow: &mut [f64],
    ) {
        self.chain_with(
            panels,
            (rp, zp),
            image,
            col0,
            RingKernel::General,
            grow,
            hrow,
            None,
        );
    }

    /// [`Self::add_chain`] for a field point on the axis, `(0, zp)`, with the elementary ring
    /// kernel of the axis ([`axis_parts_batch`]): the same rules and sums, equal to rounding.
    /// The spherical model's external field is read at axis points only.
    pub fn add_chain_on_axis(
        &self,
        panels: &[Panel],
        zp: f64,
        image: bool,
        (grow, hrow): (&mut [f64], &mut [f64]),
    ) {
        self.chain_with(
            panels,
            (0.0, zp),
            image,
            0,
            RingKernel::Axis,
            grow,
            hrow,
            None,
        );
    }

    /// [`Self::add_chain_on_axis`] and the rows' derivatives in `zp` (`dgrow`, `dhrow`) in the
    /// same pass: at the regular panels' points analytically from the same square roots; on near
    /// panels (their pieces move with `zp`) by the central difference of their integrals over
    /// `zp +- delta`. The rows are those of [`Self::add_chain_on_axis`] to the bit.
    pub fn add_chain_on_axis_with_derivative(
        &self,
        panels: &[Panel],
        zp: f64,
        image: bool,
        delta: f64,
        (grow, hrow): (&mut [f64], &mut [f64]),
        (dgrow, dhrow): (&mut [f64], &mut [f64]),
    ) {
        let mut d = AxialRows { g: dgrow, h: dhrow };
        let near = Some((delta, &mut d));
        self.chain_with(
            panels,
            (0.0, zp),
            image,
            0,
            RingKernel::Axis,
            grow,
            hrow,
            near,
        );
    }

    #[allow(clippy::too_many_arguments)]
    fn chain_with(
        &self,
        panels: &[Panel],
        (rp, zp): (f64, f64),
        image: bool,
        col0: usize,
        kernel: RingKernel,
        grow: &mut [f64],
        hrow: &mut [f64],
        mut axial: Option<(f64, &mut AxialRows<'_>)>,
    ) {
        let mut lanes = Lanes {
            kernel,
            ..Lanes::default()
        };
        let fields: &[f64] = if image { &[1.0, -1.0] } else { &[1.0] };
        for (k, pan) in panels.iter().enumerate() {
            let col = col0 + k;
            for &sign in fields {
                let zf = sign * zp;
                match self.zone(pan, rp, zf) {
                    Zone::Far(tier) => self.push_rule(
                        &mut lanes,
                        &self.far[tier].rule,
                        (0.0, 1.0),
                        (rp, zf),
                        pan,
                        col,
                        grow,
                        hrow,
                        axial.as_mut().map(|(_, d)| (sign, &mut **d)),
                    ),
                    Zone::Close { ts, d2 } => {
                        let mut acc = [0.0; 4];
                        self.close(pan, rp, zf, (ts, d2), kernel, &mut acc);
                        grow[col] += acc[0];
                        grow[col + 1] += acc[1];
                        hrow[col] += acc[2];
                        hrow[col + 1] += acc[3];
                        if let Some((delta, d)) = axial.as_mut() {
                            // d/dzp of the integrals at zf = sign zp
                            let mut ends = [[0.0; 4]; 2];
                            for (e, s) in ends.iter_mut().zip([1.0, -1.0]) {
                                let z = zf + s * sign * *delta;
                                let Zone::Close { ts, d2 } = self.close_zone(pan, rp, z) else {
                                    unreachable!()
                                };
                                self.close(pan, rp, z, (ts, d2), kernel, e);
                            }
                            let q = |k: usize| (ends[0][k] - ends[1][k]) / (2.0 * *delta);
                            d.g[col] += q(0);
                            d.g[col + 1] += q(1);
                            d.h[col] += q(2);
                            d.h[col + 1] += q(3);
                        }
                    }
                }
            }
        }
        lanes.flush_with(rp, grow, hrow, axial.map(|(_, d)| d));
    }

    /// A near-singular or singular panel (closest point `ts`, squared distance `d2`). The graded
    /// pieces double from at least `h_min` to at most the whole panel, so [`MAX_PIECES`] bounds
    /// their number also for a NaN geometry (which the assembly's callers refuse before).
    fn close(
        &self,
        pan: &Panel,
        rp: f64,
        zp: f64,
        (ts, d2): (f64, f64),
        kernel: RingKernel,
        acc: &mut [f64; 4],
    ) {
        let d = d2.sqrt();
        if d <= self.h_min * pan.len {
            self.singular(pan, rp, zp, ts, kernel, acc);
            return;
        }
        // near-singular: geometric grading toward ts on both sides, widths h0, h0, 2 h0, ...
        let h0 = (0.5 * d / pan.len).max(self.h_min);
        for (side, ell) in [(-1.0, ts), (1.0, 1.0 - ts)] {
            if ell <= 0.0 {
                continue;
            }
            let mut u0 = 0.0;
            let mut u1 = h0.min(ell);
            for _ in 0..MAX_PIECES {
                let (t0, t1) = if side > 0.0 {
                    (ts + u0, ts + u1)
                } else {
                    (ts - u1, ts - u0)
                };
                self.accumulate_with(&self.near, (t0, t1), (rp, zp), pan, kernel, acc);
                if u1 >= ell {
                    break;
                }
                u0 = u1;
                u1 = (2.0 * u1).min(ell);
            }
        }
    }

    /// A field point on the panel at `t = ts`: each side `[ts, ts +- ell]` by the logarithmic
    /// split (module docs). A pole (`rp = 0`, or within rounding of the axis: a pole node's `r`
    /// is `R sin(pi)` ~ 1e-16 on a generated sphere) is not singular: `m = 0`, and `r_q /
    /// sqrt(a)` is constant along a panel from it.
    fn singular(
        &self,
        pan: &Panel,
        rp: f64,
        zp: f64,
        ts: f64,
        kernel: RingKernel,
        acc: &mut [f64; 4],
    ) {
        if rp <= self.h_min * pan.len {
            self.accumulate_with(&self.near, (0.0, 1.0), (rp, zp), pan, kernel, acc);
            return;
        }
        let u_split = 0.5 * rp / pan.len;
        singular_pieces(
            ts,
            u_split,
            self.h_min,
            acc,
            |ts, span, acc| self.log_split(pan, rp, zp, ts, span, acc),
            |t0, t1, acc| self.accumulate(&self.near, t0, t1, rp, zp, pan, acc),
        );
    }

    /// `int` over `t = ts + span s`, `s in [0, 1]`, with the field point at `s = 0` on the panel
    /// line (so the in-plane normal offset is zero and only `-n_r C` remains of `dG/dn`).
    #[allow(clippy::too_many_arguments)]
    fn log_split(&self, pan: &Panel, rp: f64, zp: f64, ts: f64, span: f64, acc: &mut [f64; 4]) {
        let r0 = rp - pan.a.0;
        let z0 = zp - pan.a.1;
        let scale = span.abs() * pan.len;
        let nr = pan.nr;
        for (x, w) in self.near.x.iter().zip(&self.near.w) {
            let t = ts + span * x;
            let rq = pan.a.0 + t * pan.dr;
            let (dr, dz) = (r0 - t * pan.dr, z0 - t * pan.dz);
            let (i1, _, c) = ring_parts(rp, rq, dr, dz);
            let (lg, lh) = log_coefficients(rp, rq, dz, nr);
            let lns = -x.ln();
            let g = w * scale * (rq * i1 - lns * lg);
            let h = w * scale * (-nr * rq * c - lns * lh);
            acc[0] += (1.0 - t) * g;
            acc[1] += t * g;
            acc[2] += (1.0 - t) * h;
            acc[3] += t * h;
        }
        for (x, w) in self.log.x.iter().zip(&self.log.w) {
            let t = ts + span * x;
            let rq = pan.a.0 + t * pan.dr;
            let (lg, lh) = log_coefficients(rp, rq, z0 - t * pan.dz, nr);
            let g = w * scale * lg;
            let h = w * scale * lh;
            acc[0] += (1.0 - t) * g;
            acc[1] += t * g;
            acc[2] += (1.0 - t) * h;
            acc[3] += t * h;
        }
    }

    /// `int_{t0}^{t1}` by `rule`, regular integrand, into one panel's `[G1, G2, GN1, GN2]`.
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn accumulate(
        &self,
        rule: &GaussLegendre,
        t0: f64,
        t1: f64,
        rp: f64,
        zp: f64,
        pan: &Panel,
        acc: &mut [f64; 4],
    ) {
        self.accumulate_with(rule, (t0, t1), (rp, zp), pan, RingKernel::General, acc);
    }

    /// [`Self::accumulate`] with the ring kernel chosen.
    #[inline]
    fn accumulate_with(
        &self,
        rule: &GaussLegendre,
        span: (f64, f64),
        p: (f64, f64),
        pan: &Panel,
        kernel: RingKernel,
        acc: &mut [f64; 4],
    ) {
        let mut lanes = Lanes {
            kernel,
            ..Lanes::default()
        };
        let (g, h) = acc.split_at_mut(2);
        self.push_rule(&mut lanes, rule, span, p, pan, 0, g, h, None);
        lanes.flush(p.0, g, h);
    }

    /// Put the points of `rule` on `[t0, t1]` of `pan` into the batch for field point `p` (the
    /// batch flushes into columns `col`, `col + 1` of `grow` and `hrow` whenever it is full).
    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn push_rule(
        &self,
        lanes: &mut Lanes,
        rule: &GaussLegendre,
        (t0, t1): (f64, f64),
        (rp, zp): (f64, f64),
        pan: &Panel,
        col: usize,
        grow: &mut [f64],
        hrow: &mut [f64],
        mut axial: Option<(f64, &mut AxialRows<'_>)>,
    ) {
        let sgn = axial.as_ref().map_or(1.0, |(s, _)| *s);
        // offsets from the panel start; the in-plane normal offset is constant along the panel
        let r0 = rp - pan.a.0;
        let z0 = zp - pan.a.1;
        let delta = r0 * pan.nr + z0 * pan.nz;
        let span = t1 - t0;
        let scale = span * pan.len;
        for (x, w) in rule.x.iter().zip(&rule.w) {
            let n = lanes.n;
            let t = t0 + span * x;
            lanes.t[n] = t;
            lanes.rq[n] = pan.a.0 + t * pan.dr;
            lanes.dr[n] = r0 - t * pan.dr;
            lanes.dz[n] = z0 - t * pan.dz;
            lanes.w[n] = w * scale;
            lanes.delta[n] = delta;
            lanes.nr[n] = pan.nr;
            lanes.col[n] = col;
            lanes.nz[n] = pan.nz;
            lanes.sgn[n] = sgn;
            lanes.n += 1;
            if lanes.n == LANES {
                lanes.flush_with(rp, grow, hrow, axial.as_mut().map(|(_, d)| &mut **d));
            }
        }
    }
}

/// The pieces of a panel or segment `t in [0, 1]` with the field point at its node `t = ts`: each
/// side `[ts, ts +- ell]` gets the logarithmic split over `u_split` (in `t`, capped at `ell`) by
/// `log(ts, +-span)`, then graded pieces of doubling length to its end by `piece(t0, t1)`, in
/// this order (the straight panels' and the spline segments' rule, written once).
///
/// The polynomial parts A(m1), B(m1) of K and E are smooth only where m1 is small: near m1 = 1
/// (a source ring close to the axis) they carry the fit's high-order content and the split
/// converges slowly. The callers split within `r_p / 2` of the node (m1 <= 1/9 there) and grade
/// the rest as a near-singular interval.
pub(crate) fn singular_pieces<A: ?Sized>(
    ts: f64,
    u_split: f64,
    h_min: f64,
    acc: &mut A,
    log: impl Fn(f64, f64, &mut A),
    piece: impl Fn(f64, f64, &mut A),
) {
    // a node's projection lands within rounding of the panel end: snap it (a sliver of width
    // 1e-16 would put quadrature points on the field point)
    let ts = if ts < h_min {
        0.0
    } else if ts > 1.0 - h_min {
        1.0
    } else {
        ts
    };
    for (side, ell) in [(-1.0, ts), (1.0, 1.0 - ts)] {
        if ell <= 0.0 {
            continue;
        }
        let u_split = u_split.min(ell);
        log(ts, side * u_split, acc);
        let (mut u0, mut u1) = (u_split, (2.0 * u_split).min(ell));
        for _ in 0..MAX_PIECES {
            // (not `u0 >= ell`: a NaN `ell` ends the loop, as `while u0 < ell` did)
            if u0.partial_cmp(&ell) != Some(std::cmp::Ordering::Less) {
                break;
            }
            let (t0, t1) = if side > 0.0 {
                (ts + u0, ts + u1)
            } else {
                (ts - u1, ts - u0)
            };
            piece(t0, t1, acc);
            u0 = u1;
            u1 = (2.0 * u1).min(ell);
        }
    }
}
