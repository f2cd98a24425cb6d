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
//!   second (the log-singular quadrature of PHYSICS.md section 3). A pole node (`r_p = 0`) has
//!   no singularity (`m = 0`) and takes the plain rule.

use crate::elliptic::{d_series, ellip_ked_m1, KeSplit, D_SERIES_MAX_M};
use crate::quadrature::{GaussLegendre, GaussLog};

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

/// Lanes of [`ring_parts_batch`]: the most points of one regular rule.
pub const LANES: usize = 8;

/// `ln(x)` for positive normal `x`, lane by lane, as arithmetic that vectorises (the library
/// logarithm is a call per lane): `x = 2^e m` with `m` in `[sqrt(1/2), sqrt(2))` from the bits,
/// `ln m = 2 atanh(s)`, `s = (m - 1)/(m + 1)`, `|s| <= 0.1716`, by its series to `s^21`
/// (truncation 2e-18), `e ln 2` in two parts. Within 2 ulp of `f64::ln` (test
/// `ln_lanes_matches_the_library`). Why by hand: no vectorisable logarithm in `std`.
#[inline(always)]
pub fn ln_lanes(x: &[f64; LANES], out: &mut [f64; LANES]) {
    // ln 2 split as in fdlibm: the high part has 21 trailing zero bits, so e * LN2_HI is exact
    const LN2_HI: f64 = 6.931_471_803_691_238e-1;
    const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
    const SQRT2: f64 = std::f64::consts::SQRT_2;
    // 2 / (2k + 1), k = 1 ..= 10, highest first
    const C: [f64; 10] = [
        2.0 / 21.0,
        2.0 / 19.0,
        2.0 / 17.0,
        2.0 / 15.0,
        2.0 / 13.0,
        2.0 / 11.0,
        2.0 / 9.0,
        2.0 / 7.0,
        2.0 / 5.0,
        2.0 / 3.0,
    ];
    for i in 0..LANES {
        let bits = x[i].to_bits();
        // the biased exponent as a double without an int-to-float conversion (2^52 trick)
        let e = f64::from_bits((bits >> 52) | 0x4330_0000_0000_0000)
            - (4_503_599_627_370_496.0 + 1023.0);
        let m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
        let big = m > SQRT2;
        let m = if big { 0.5 * m } else { m };
        let e = if big { e + 1.0 } else { e };
        let s = (m - 1.0) / (m + 1.0);
        let s2 = s * s;
        let mut p = C[0];
        for &c in &C[1..] {
            p = p * s2 + c;
        }
        // ln m = 2 s + s s2 p
        out[i] = e * LN2_HI + ((e * LN2_LO + s * s2 * p) + 2.0 * s);
    }
}

/// [`ring_parts`] for [`LANES`] source rings at once, as passes over lanes so that the
/// arithmetic vectorises and the lanes' latency chains (a division, a logarithm, the
/// polynomials, a division) overlap; only the logarithm is a call per lane. Lanes the caller
/// does not need may hold any ring off the field point. Writes `(I1, I3, C)` per lane.
#[inline(always)]
pub fn ring_parts_batch(
    rp: f64,
    rq: &[f64; LANES],
    dr: &[f64; LANES],
    dz: &[f64; LANES],
    out: &mut [[f64; LANES]; 3],
) {
    let mut m = [0.0; LANES];
    let mut m1 = [0.0; LANES];
    let mut inv_a = [0.0; LANES];
    let mut inv_sa = [0.0; LANES];
    let mut inv_b = [0.0; LANES];
    for i in 0..LANES {
        let sp = rp + rq[i];
        let a = sp * sp + dz[i] * dz[i];
        let b = dr[i] * dr[i] + dz[i] * dz[i];
        // one division for both reciprocals
        let inv_ab = 1.0 / (a * b);
        inv_a[i] = b * inv_ab;
        inv_b[i] = a * inv_ab;
        m[i] = 4.0 * rp * rq[i] * inv_a[i];
        m1[i] = b * inv_a[i];
        inv_sa[i] = a.sqrt() * inv_a[i];
    }
    let mut l = [0.0; LANES];
    ln_lanes(&m1, &mut l);
    for v in &mut l {
        *v = -*v;
    }
    for i in 0..LANES {
        let (k, e) = KeSplit::new(m1[i]).ke(l[i]);
        let d = if m[i] < D_SERIES_MAX_M {
            d_series(m[i])
        } else {
            (k - e) / m[i]
        };
        out[0][i] = 4.0 * k * inv_sa[i];
        out[1][i] = 4.0 * e * inv_sa[i] * inv_b[i];
        out[2][i] = 8.0 * rp * d * inv_a[i] * inv_sa[i];
    }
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

/// The rule a field point takes on a panel.
#[derive(Debug, Clone, Copy)]
enum Zone {
    /// A regular rule: the index of its tier.
    Far(usize),
    /// Within `far_ratio` panel lengths: the closest point `ts` and squared distance `d2`.
    Close { ts: f64, d2: f64 },
}

/// Regular-rule points of one field point gathered across panels, flushed through the batched
/// kernel when full (so no lane is wasted on a 3-point rule).
#[derive(Debug, Default)]
struct Lanes {
    n: usize,
    t: [f64; LANES],
    rq: [f64; LANES],
    dr: [f64; LANES],
    dz: [f64; LANES],
    /// Gauss weight times panel length.
    w: [f64; LANES],
    /// In-plane normal offset of the field point from the panel.
    delta: [f64; LANES],
    nr: [f64; LANES],
    col: [usize; LANES],
}

impl Lanes {
    fn flush(&mut self, rp: f64, grow: &mut [f64], hrow: &mut [f64]) {
        let n = self.n;
        if n == 0 {
            return;
        }
        // unused lanes repeat the first point (a valid ring; results ignored)
        for i in n..LANES {
            self.rq[i] = self.rq[0];
            self.dr[i] = self.dr[0];
            self.dz[i] = self.dz[0];
        }
        let mut out = [[0.0; LANES]; 3];
        ring_parts_batch(rp, &self.rq, &self.dr, &self.dz, &mut out);
        for i in 0..n {
            let wt = self.w[i] * self.rq[i];
            let g = wt * out[0][i];
            let h = wt * (self.delta[i] * out[1][i] - self.nr[i] * out[2][i]);
            let (t, c) = (self.t[i], self.col[i]);
            grow[c] += (1.0 - t) * g;
            grow[c + 1] += t * g;
            hrow[c] += (1.0 - t) * h;
            hrow[c + 1] += t * h;
        }
        self.n = 0;
    }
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
        match self.zone(pan, rp, zp) {
            Zone::Far(tier) => {
                self.accumulate(&self.far[tier].rule, 0.0, 1.0, rp, zp, pan, &mut acc)
            }
            Zone::Close { ts, d2 } => self.close(pan, rp, zp, ts, d2, &mut acc),
        }
        acc
    }

    /// Which rule the field point `(rp, zp)` takes on `pan`.
    #[inline]
    fn zone(&self, pan: &Panel, rp: f64, zp: f64) -> Zone {
        let r0 = rp - pan.a.0;
        let z0 = zp - pan.a.1;
        // closest point on the segment
        let ts = ((r0 * pan.dr + z0 * pan.dz) * pan.inv_l2).clamp(0.0, 1.0);
        let cr = ts * pan.dr - r0;
        let cz = ts * pan.dz - z0;
        let d2 = cr * cr + cz * cz;
        let l2 = pan.len * pan.len;
        match self.far.iter().position(|tier| d2 > tier.ratio2 * l2) {
            Some(tier) => Zone::Far(tier),
            None => Zone::Close { ts, d2 },
        }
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
        let mut lanes = Lanes::default();
        let fields: &[f64] = if image { &[1.0, -1.0] } else { &[1.0] };
        for (k, pan) in panels.iter().enumerate() {
            let col = col0 + k;
            for &sign in fields {
                let zf = sign * zp;
                match self.zone(pan, rp, zf) {
                    Zone::Far(tier) => {
                        let rule = &self.far[tier].rule;
                        let r0 = rp - pan.a.0;
                        let z0 = zf - pan.a.1;
                        let delta = r0 * pan.nr + z0 * pan.nz;
                        for (x, w) in rule.x.iter().zip(&rule.w) {
                            let n = lanes.n;
                            lanes.t[n] = *x;
                            lanes.rq[n] = pan.a.0 + x * pan.dr;
                            lanes.dr[n] = r0 - x * pan.dr;
                            lanes.dz[n] = z0 - x * pan.dz;
                            lanes.w[n] = w * pan.len;
                            lanes.delta[n] = delta;
                            lanes.nr[n] = pan.nr;
                            lanes.col[n] = col;
                            lanes.n += 1;
                            if lanes.n == LANES {
                                lanes.flush(rp, grow, hrow);
                            }
                        }
                    }
                    Zone::Close { ts, d2 } => {
                        let mut acc = [0.0; 4];
                        self.close(pan, rp, zf, ts, d2, &mut acc);
                        grow[col] += acc[0];
                        grow[col + 1] += acc[1];
                        hrow[col] += acc[2];
                        hrow[col + 1] += acc[3];
                    }
                }
            }
        }
        lanes.flush(rp, grow, hrow);
    }

    /// A near-singular or singular panel (closest point `ts`, squared distance `d2`).
    #[allow(clippy::too_many_arguments)]
    fn close(&self, pan: &Panel, rp: f64, zp: f64, ts: f64, d2: f64, acc: &mut [f64; 4]) {
        let d = d2.sqrt();
        if d <= self.h_min * pan.len {
            self.singular(pan, rp, zp, ts, acc);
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
            loop {
                let (t0, t1) = if side > 0.0 {
                    (ts + u0, ts + u1)
                } else {
                    (ts - u1, ts - u0)
                };
                self.accumulate(&self.near, t0, t1, rp, zp, pan, acc);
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
    fn singular(&self, pan: &Panel, rp: f64, zp: f64, ts: f64, acc: &mut [f64; 4]) {
        if rp <= self.h_min * pan.len {
            self.accumulate(&self.near, 0.0, 1.0, rp, zp, pan, acc);
            return;
        }
        // a node's projection lands within rounding of the panel end: snap it (a sliver of width
        // 1e-16 would put quadrature points on the field point)
        let ts = if ts < self.h_min {
            0.0
        } else if ts > 1.0 - self.h_min {
            1.0
        } else {
            ts
        };
        for (side, ell) in [(-1.0, ts), (1.0, 1.0 - ts)] {
            if ell <= 0.0 {
                continue;
            }
            // The polynomial parts A(m1), B(m1) of K and E are smooth only where m1 is small:
            // near m1 = 1 (a source ring close to the axis) they carry the fit's high-order
            // content and the split converges slowly. Split within `r_p / 2` of the node
            // (m1 <= 1/9 there), grade the rest as a near-singular interval.
            let u_split = (0.5 * rp / pan.len).min(ell);
            self.log_split(pan, rp, zp, ts, side * u_split, acc);
            let (mut u0, mut u1) = (u_split, (2.0 * u_split).min(ell));
            while u0 < ell {
                let (t0, t1) = if side > 0.0 {
                    (ts + u0, ts + u1)
                } else {
                    (ts - u1, ts - u0)
                };
                self.accumulate(&self.near, t0, t1, rp, zp, pan, acc);
                u0 = u1;
                u1 = (2.0 * u1).min(ell);
            }
        }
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

    /// `int_{t0}^{t1}` by `rule`, regular integrand; the rule's points go through the batched
    /// kernel in groups of [`LANES`].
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
        // offsets from the panel start; the in-plane normal offset is constant along the panel
        let r0 = rp - pan.a.0;
        let z0 = zp - pan.a.1;
        let delta = r0 * pan.nr + z0 * pan.nz;
        let span = t1 - t0;
        let scale = span * pan.len;
        let mut out = [[0.0; LANES]; 3];
        for (xs, ws) in rule.x.chunks(LANES).zip(rule.w.chunks(LANES)) {
            let n = xs.len();
            let mut t = [0.0; LANES];
            let mut rq = [0.0; LANES];
            let mut dr = [0.0; LANES];
            let mut dz = [0.0; LANES];
            for i in 0..LANES {
                // unused lanes repeat the first point (a valid ring, result ignored)
                let x = xs[if i < n { i } else { 0 }];
                t[i] = t0 + span * x;
                rq[i] = pan.a.0 + t[i] * pan.dr;
                dr[i] = r0 - t[i] * pan.dr;
                dz[i] = z0 - t[i] * pan.dz;
            }
            ring_parts_batch(rp, &rq, &dr, &dz, &mut out);
            for i in 0..n {
                let wt = ws[i] * scale * rq[i];
                let g = wt * out[0][i];
                let h = wt * (delta * out[1][i] - pan.nr * out[2][i]);
                acc[0] += (1.0 - t[i]) * g;
                acc[1] += t[i] * g;
                acc[2] += (1.0 - t[i]) * h;
                acc[3] += t[i] * h;
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// Brute-force ring integrals by the periodic trapezoid rule (spectral for smooth integrands).
    fn brute(rp: f64, zp: f64, rq: f64, zq: f64, nr: f64, nz: f64, n: usize) -> (f64, f64) {
        let (mut g, mut h) = (0.0, 0.0);
        for i in 0..n {
            let th = 2.0 * PI * i as f64 / n as f64;
            let (c, s) = (th.cos(), th.sin());
            let qx = rq * c;
            let qy = rq * s;
            let (dx, dy, dz) = (rp - qx, -qy, zp - zq);
            let dd = (dx * dx + dy * dy + dz * dz).sqrt();
            g += 1.0 / dd;
            h += (dx * nr * c + dy * nr * s + dz * nz) / (dd * dd * dd);
        }
        let f = 2.0 * PI / n as f64;
        (g * f, h * f)
    }

    #[test]
    fn reference_values() {
        let k = ring(1.0, 0.0, 0.5, 0.3);
        assert!(
            (k.g - 6.285_475_636_890_85).abs() < 1e-13,
            "g = {:.15}",
            k.g
        );
        let dz = k.dn(0.0, 1.0);
        assert!(
            (dz - -2.630_115_710_845_26).abs() < 1e-13,
            "dG/dz = {:.15}",
            dz
        );
    }

    #[test]
    fn against_brute_force() {
        let cases = [
            (1.0, 0.0, 0.5, 0.3),
            (0.3, 0.2, 1.7, -0.4),
            (1.0, 0.0, 1.05, 0.02), // near-singular: m close to 1
            (2.0, 1.0, 0.01, 0.5),  // source near the axis (series branch)
            (0.0, 0.5, 0.8, -0.2),  // field point on the axis
            (0.6, 0.1, 0.0, 0.9),   // source on the axis
            (1e-3, 0.0, 0.9, 0.7),  // series branch
        ];
        for &(rp, zp, rq, zq) in &cases {
            for &(nr, nz) in &[(1.0, 0.0), (0.0, 1.0), (0.6, -0.8)] {
                let k = ring(rp, zp, rq, zq);
                let (g, h) = brute(rp, zp, rq, zq, nr, nz, 20000);
                let hk = k.dn(nr, nz);
                assert!(
                    (k.g - g).abs() < 1e-12 * g.abs().max(1.0),
                    "g {:?}: {} vs {}",
                    (rp, zp, rq, zq),
                    k.g,
                    g
                );
                assert!(
                    (hk - h).abs() < 1e-11 * h.abs().max(1.0),
                    "h {:?} n {:?}: {} vs {}",
                    (rp, zp, rq, zq),
                    (nr, nz),
                    hk,
                    h
                );
            }
        }
    }

    #[test]
    fn series_branch_is_continuous() {
        // x = B/A crosses 0.05: both branches must agree
        let rq = 1.0;
        for &rp in &[0.0250, 0.02505, 0.0251, 0.0252] {
            let k = ring(rp, 0.0, rq, 0.0);
            let (_, h) = brute(rp, 0.0, rq, 0.0, 1.0, 0.0, 4000);
            assert!(
                (k.hr - h).abs() < 1e-13 * h.abs(),
                "rp {rp}: {} vs {}",
                k.hr,
                h
            );
        }
    }

    /// Independent reference: adaptive bisection with a 10-point Gauss rule per piece.
    pub(crate) fn adaptive_reference(
        rp: f64,
        zp: f64,
        pa: (f64, f64),
        pb: (f64, f64),
        tol: f64,
    ) -> [f64; 4] {
        let rule = GaussLegendre::new(10);
        let q = PanelQuadrature::default();
        #[allow(clippy::too_many_arguments)]
        fn piece(
            q: &PanelQuadrature,
            rule: &GaussLegendre,
            t0: f64,
            t1: f64,
            rp: f64,
            zp: f64,
            pa: (f64, f64),
            pb: (f64, f64),
        ) -> [f64; 4] {
            let mut acc = [0.0; 4];
            q.accumulate(rule, t0, t1, rp, zp, &Panel::new(pa, pb), &mut acc);
            acc
        }
        #[allow(clippy::too_many_arguments)]
        fn rec(
            q: &PanelQuadrature,
            rule: &GaussLegendre,
            t0: f64,
            t1: f64,
            whole: [f64; 4],
            rp: f64,
            zp: f64,
            pa: (f64, f64),
            pb: (f64, f64),
            tol: f64,
            depth: usize,
        ) -> [f64; 4] {
            let tm = 0.5 * (t0 + t1);
            let l = piece(q, rule, t0, tm, rp, zp, pa, pb);
            let r = piece(q, rule, tm, t1, rp, zp, pa, pb);
            let mut err = 0.0f64;
            for k in 0..4 {
                err = err.max((l[k] + r[k] - whole[k]).abs());
            }
            if err < tol || depth > 40 {
                return [l[0] + r[0], l[1] + r[1], l[2] + r[2], l[3] + r[3]];
            }
            let a = rec(q, rule, t0, tm, l, rp, zp, pa, pb, tol, depth + 1);
            let b = rec(q, rule, tm, t1, r, rp, zp, pa, pb, tol, depth + 1);
            [a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]
        }
        let whole = piece(&q, &rule, 0.0, 1.0, rp, zp, pa, pb);
        let scale = whole.iter().fold(0.0f64, |s, v| s.max(v.abs()));
        rec(&q, &rule, 0.0, 1.0, whole, rp, zp, pa, pb, tol * scale, 0)
    }

    /// Prints the panel table of docs/validation/fluid.md:
    /// `cargo test -p fluid --release --lib -- --ignored --nocapture panel_table`
    #[test]
    #[ignore]
    fn panel_table() {
        let q = PanelQuadrature::default();
        let pa = (0.8, 0.6);
        let pb = (0.95, 0.31);
        let cases = [
            ("singular, first node", pa.0, pa.1),
            ("singular, second node", pb.0, pb.1),
            (
                "near, d = 0.01 (0.03 L)",
                0.5 * (pa.0 + pb.0) + 0.01,
                0.5 * (pa.1 + pb.1),
            ),
            ("near, beyond the end", pb.0 + 0.05, pb.1 - 0.1),
            ("one panel length away", 0.9, 0.75),
        ];
        println!("| field point | max rel. diff G1,G2,GN1,GN2 vs adaptive |");
        for &(name, rp, zp) in &cases {
            let c = q.panel(rp, zp, pa, pb, false);
            let r = adaptive_reference(rp, zp, pa, pb, 1e-15);
            let e = (0..4)
                .map(|k| (c[k] - r[k]).abs() / r[k].abs().max(1e-3))
                .fold(0.0, f64::max);
            println!("| {name} ({rp:.3}, {zp:.3}) | {e:.2e} |");
        }
        let k = ring(1.0, 0.0, 0.5, 0.3);
        println!(
            "ring (1,0)-(0.5,0.3): g = {:.14}, dG/dz = {:.14}",
            k.g,
            k.dn(0.0, 1.0)
        );
    }

    #[test]
    fn singular_and_near_singular_panels() {
        let q = PanelQuadrature::default();
        let pa = (0.8, 0.6);
        let pb = (0.95, 0.31);
        let cases = [
            (pa.0, pa.1),                                      // singular at the first node
            (pb.0, pb.1),                                      // singular at the second node
            (0.5 * (pa.0 + pb.0) + 0.01, 0.5 * (pa.1 + pb.1)), // near the middle
            (pb.0 + 0.05, pb.1 - 0.1),                         // near the end, beyond it
            (0.0, 1.0),                                        // axis, moderately far
            (0.9, 0.45 + 0.3),                                 // ~1 panel length away
        ];
        for &(rp, zp) in &cases {
            let c = q.panel(rp, zp, pa, pb, false);
            let r = adaptive_reference(rp, zp, pa, pb, 1e-15);
            for k in 0..4 {
                let scale = r[k].abs().max(1e-3);
                assert!(
                    (c[k] - r[k]).abs() < 1e-11 * scale,
                    "p {:?} coef {k}: {} vs {}",
                    (rp, zp),
                    c[k],
                    r[k]
                );
            }
        }
        // panel touching the axis (pole panel), field at the pole and at the other end
        let pa = (0.0, 1.0);
        let pb = (0.156, 0.988);
        for &(rp, zp) in &[pa, pb, (0.309, 0.951)] {
            let c = q.panel(rp, zp, pa, pb, false);
            let r = adaptive_reference(rp, zp, pa, pb, 1e-15);
            for k in 0..4 {
                let scale = r[k].abs().max(1e-3);
                assert!(
                    (c[k] - r[k]).abs() < 1e-11 * scale,
                    "pole p {:?} coef {k}: {} vs {}",
                    (rp, zp),
                    c[k],
                    r[k]
                );
            }
        }
    }

    #[test]
    fn far_tiers_meet_tolerance() {
        // the supported range: below 1e-10 the 8-point floor of the nearest tier (2 panel lengths)
        // limits the accuracy to ~4e-12
        for tol in [1e-6, 1e-8, 1e-10] {
            far_tiers_within(&PanelQuadrature::new(tol, 8, 2.0));
        }
    }

    /// Every regular tier against the adaptive reference: panels of report size near and away
    /// from the axis, field points on both sides, along the tangent and oblique, at distances on
    /// both sides of every tier boundary.
    fn far_tiers_within(q: &PanelQuadrature) {
        let panels = [
            ((0.8, 0.6), (0.95, 0.31)),      // a large panel, r ~ 3 L
            ((0.05, 0.999), (0.154, 0.988)), // next to the pole, r ~ L
            ((0.5, 0.87), (0.53, 0.85)),     // r ~ 14 L
            ((0.0, 0.0), (0.1, 0.0)),        // a patch panel on the axis
        ];
        let mut worst = 0.0f64;
        for &(pa, pb) in &panels {
            let pan = Panel::new(pa, pb);
            let (mr, mz) = (0.5 * (pa.0 + pb.0), 0.5 * (pa.1 + pb.1));
            let (tr, tz) = (pan.dr / pan.len, pan.dz / pan.len);
            for (ratio, _) in q.far_tiers() {
                for k in [ratio * 1.01, ratio * 1.3] {
                    let dist = k * pan.len;
                    for (ur, uz) in [
                        (pan.nr, pan.nz),
                        (-pan.nr, -pan.nz),
                        (tr, tz),
                        (0.6 * pan.nr + 0.8 * tr, 0.6 * pan.nz + 0.8 * tz),
                    ] {
                        // from the closest point: the midpoint (normal) or beyond the end
                        let (br, bz) = if (ur * tr + uz * tz).abs() > 0.5 {
                            pb
                        } else {
                            (mr, mz)
                        };
                        let (rp, zp) = (br + dist * ur, bz + dist * uz);
                        if rp < 0.0 {
                            continue;
                        }
                        let c = q.panel(rp, zp, pa, pb, false);
                        let r = adaptive_reference(rp, zp, pa, pb, 1e-15);
                        let scale = r.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                        for i in 0..4 {
                            worst = worst.max((c[i] - r[i]).abs() / scale);
                        }
                    }
                }
            }
        }
        println!(
            "worst regular-tier error {worst:.2e} (far_tol {:.0e})",
            q.far_tol
        );
        assert!(worst <= q.far_tol, "worst regular-tier error {worst:e}");
    }

    #[test]
    fn singular_panel_next_to_the_pole() {
        // field point at the node next to the pole on the pole panel (r_p ~ L): the split is
        // confined to m1 <= 1/9, against mpmath's tanh-sinh quadrature of the same integrals
        // (G1 = 0.1825127218975401087, G2 = 0.4427101787604906637, 40 digits)
        let q = PanelQuadrature::default();
        let c = q.panel(0.156, 0.988, (0.0, 1.0), (0.156, 0.988), false);
        assert!((c[0] - 0.182_512_721_897_540_1).abs() < 1e-14, "{}", c[0]);
        assert!((c[1] - 0.442_710_178_760_490_7).abs() < 1e-14, "{}", c[1]);
    }

    #[test]
    fn chain_equals_panel_by_panel() {
        // the gathered batches give the per-panel integrals up to the order of the sums
        let q = PanelQuadrature::default();
        let n = 24;
        let pts: Vec<(f64, f64)> = (0..=n)
            .map(|k| {
                let th = std::f64::consts::PI * k as f64 / n as f64;
                (0.7 * th.sin(), 1.2 + 0.9 * th.cos())
            })
            .collect();
        let panels: Vec<Panel> = (0..n).map(|k| Panel::new(pts[k], pts[k + 1])).collect();
        for image in [false, true] {
            for &(rp, zp) in &[pts[0], pts[5], pts[12], (0.3, 0.4), (2.0, 3.0)] {
                let (mut g, mut h) = (vec![0.0; n + 3], vec![0.0; n + 3]);
                q.add_chain(&panels, rp, zp, image, 2, &mut g, &mut h);
                let (mut g2, mut h2) = (vec![0.0; n + 3], vec![0.0; n + 3]);
                for (k, pan) in panels.iter().enumerate() {
                    let c = q.panel_on(pan, rp, zp, image);
                    g2[k + 2] += c[0];
                    g2[k + 3] += c[1];
                    h2[k + 2] += c[2];
                    h2[k + 3] += c[3];
                }
                let scale = g2.iter().chain(&h2).fold(0.0f64, |m, v| m.max(v.abs()));
                for j in 0..n + 3 {
                    assert!(
                        (g[j] - g2[j]).abs() <= 1e-14 * scale,
                        "G col {j}: {} {}",
                        g[j],
                        g2[j]
                    );
                    assert!(
                        (h[j] - h2[j]).abs() <= 1e-14 * scale,
                        "H col {j}: {} {}",
                        h[j],
                        h2[j]
                    );
                }
            }
        }
    }

    #[test]
    fn ln_lanes_matches_the_library() {
        // m1 = b / a spans (1e-30, 1]: log-spaced and near 1
        let mut worst = 0.0f64;
        let mut k = 0u64;
        while k < 40_000 {
            let mut x = [0.0; LANES];
            for (i, v) in x.iter_mut().enumerate() {
                let u = (k + i as u64) as f64 / 40_000.0;
                *v = if k.is_multiple_of(2) {
                    10f64.powf(-30.0 * u)
                } else {
                    1.0 - 0.999 * u
                };
            }
            let mut out = [0.0; LANES];
            ln_lanes(&x, &mut out);
            for i in 0..LANES {
                let l = x[i].ln();
                let ulp = f64::EPSILON * l.abs().max(f64::MIN_POSITIVE);
                if l != 0.0 {
                    worst = worst.max((out[i] - l).abs() / ulp);
                }
            }
            k += LANES as u64;
        }
        assert!(worst <= 2.0, "ln_lanes: {worst} ulp from f64::ln");
        let mut out = [0.0; LANES];
        ln_lanes(&[1.0; LANES], &mut out);
        assert_eq!(out, [0.0; LANES]);
    }
}
