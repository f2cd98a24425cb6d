//! The cubic-spline bubble surface: position, `phi` and `dphi/dn` are cubic splines through the
//! nodes in the chord arc length `s`, with the parities of an axisymmetric surface at the poles
//! (`r` odd: `r'' = 0`; `z`, `phi`, `dphi/dn` even: zero slope), as in BIMBAMBUM and most
//! modern axisymmetric BEM codes. The integral equation stays collocated at the nodes.
//!
//! On segment `j` (`t = (s - s_j) / h_j` in `[0, 1]`) a splined quantity is
//! `f(t) = (1 - t) f_j + t f_{j+1} + h_j^2/6 [((1-t)^3 - (1-t)) M_j + (t^3 - t) M_{j+1}]` with
//! `M = f''` from `T M = D f` (`T` the symmetric tridiagonal spline matrix, `D` the symmetric
//! second-difference matrix). A row therefore gathers the four shape functions' integrals
//! per segment, the linear two into the nodal columns and the two curvature ones into `gm`;
//! [`SplineFit::fold`] then adds `D T^-1 gm` to the nodal columns (`gm . M = (T^-1 gm) . D f`,
//! `T` and `D` symmetric), `O(N)` per row.
//!
//! The ring integrals use the rules of [`PanelQuadrature`] on the curved segments: the regular
//! tiers by the distance to the chord less a bound of the bulge, graded pieces around the
//! closest point of the curve (Newton from the chord's), and at a node the logarithmic split of
//! the straight panels with the curvature term `r_q delta I3` split as well (`delta`, the normal
//! offset, is `O(t^2)` on a curve and carries `ln(1/s)` through `E`).

use super::batch::{ring_parts_batch, LANES};
use super::{ring_parts, PanelQuadrature, MAX_PIECES};
use crate::elliptic::KeSplit;
use crate::quadrature::GaussLegendre;

/// One cubic segment `x(t) = c0 + c1 t + c2 t^2 + c3 t^3`, `t in [0, 1]`, for `r` and `z`.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct Segment {
    /// Coefficients of `r(t)`.
    pub r: [f64; 4],
    /// Coefficients of `z(t)`.
    pub z: [f64; 4],
    /// `h^2 / 6` of the curvature shape functions (`h` the chord length).
    pub c6: f64,
    /// Chord length.
    pub len: f64,
    /// `r_b - r_a`, `z_b - z_a` of the chord.
    pub dr: f64,
    /// See `dr`.
    pub dz: f64,
    /// Bound of the distance from the curve to its chord.
    pub bulge: f64,
}

impl Segment {
    /// The segment between nodes `a` and `b` with second derivatives `(M_r, M_z)` at either end
    /// (in the chord arc length).
    pub fn new(a: (f64, f64), b: (f64, f64), ma: (f64, f64), mb: (f64, f64)) -> Self {
        let dr = b.0 - a.0;
        let dz = b.1 - a.1;
        let len = dr.hypot(dz);
        let c6 = len * len / 6.0;
        let coef = |f0: f64, f1: f64, m0: f64, m1: f64| {
            [
                f0,
                f1 - f0 - c6 * (2.0 * m0 + m1),
                3.0 * c6 * m0,
                c6 * (m1 - m0),
            ]
        };
        // max of |(1-t)^3 - (1-t)| and |t^3 - t| on [0, 1] is 2 / (3 sqrt 3)
        let bulge = c6 * 0.385 * (ma.0.hypot(ma.1) + mb.0.hypot(mb.1));
        Segment {
            r: coef(a.0, b.0, ma.0, mb.0),
            z: coef(a.1, b.1, ma.1, mb.1),
            c6,
            len,
            dr,
            dz,
            bulge,
        }
    }

    /// `(r, z, r', z')` at `t`.
    #[inline(always)]
    pub fn at(&self, t: f64) -> (f64, f64, f64, f64) {
        let (r, z) = (&self.r, &self.z);
        (
            r[0] + t * (r[1] + t * (r[2] + t * r[3])),
            z[0] + t * (z[1] + t * (z[2] + t * z[3])),
            r[1] + t * (2.0 * r[2] + 3.0 * t * r[3]),
            z[1] + t * (2.0 * z[2] + 3.0 * t * z[3]),
        )
    }

    /// The offset `(r_p - r(t), z_p - z(t))` without the cancellation of forming `r(t)` first.
    #[inline(always)]
    fn offset(&self, rp: f64, zp: f64, t: f64) -> (f64, f64) {
        let (r, z) = (&self.r, &self.z);
        (
            (rp - r[0]) - t * (r[1] + t * (r[2] + t * r[3])),
            (zp - z[0]) - t * (z[1] + t * (z[2] + t * z[3])),
        )
    }

    /// The shape functions `[1 - t, t, c6 ((1-t)^3 - (1-t)), c6 (t^3 - t)]`.
    #[inline(always)]
    fn shapes(&self, t: f64) -> [f64; 4] {
        let u = 1.0 - t;
        [u, t, self.c6 * (u * u * u - u), self.c6 * (t * t * t - t)]
    }

    /// The point of the curve closest to `(rp, zp)`: Newton on `(x(t) - p) . x'(t)` from the
    /// chord's closest point, kept in `[0, 1]`; returns `(t, squared distance)`.
    fn closest(&self, rp: f64, zp: f64, t0: f64) -> (f64, f64) {
        let mut t = t0;
        for _ in 0..6 {
            let (dr, dz) = self.offset(rp, zp, t);
            let (_, _, r1, z1) = self.at(t);
            let r2 = 2.0 * self.r[2] + 6.0 * t * self.r[3];
            let z2 = 2.0 * self.z[2] + 6.0 * t * self.z[3];
            // f = -(p - x) . x', f' = |x'|^2 - (p - x) . x''
            let f = -(dr * r1 + dz * z1);
            let fp = r1 * r1 + z1 * z1 - (dr * r2 + dz * z2);
            if fp.partial_cmp(&0.0) != Some(std::cmp::Ordering::Greater) {
                break;
            }
            let tn = (t - f / fp).clamp(0.0, 1.0);
            let done = (tn - t).abs() < 1e-14;
            t = tn;
            if done {
                break;
            }
        }
        let (dr, dz) = self.offset(rp, zp, t);
        (t, dr * dr + dz * dz)
    }
}

/// A regular rule's point on a segment, tabulated once per assembly (it does not depend on the
/// field point): position, Gauss weight times the Jacobian, unit normal, the curvature shape
/// functions.
#[derive(Debug, Clone, Copy, Default, PartialEq)]
pub struct CurvePoint {
    t: f64,
    r: f64,
    z: f64,
    wj: f64,
    nr: f64,
    nz: f64,
    s2: f64,
    s3: f64,
}

/// The natural (odd) and zero-slope (even) cubic splines of a chain of nodes in its chord arc
/// length, and the factors of the even spline's matrix `T` for [`SplineFit::fold`]. Allocated
/// once for `nb` nodes.
#[derive(Debug, Clone)]
pub struct SplineFit {
    h: Vec<f64>,
    /// `L D L^T` of the even `T`: the subdiagonal of `L` and the diagonal `D`.
    l: Vec<f64>,
    d: Vec<f64>,
    mr: Vec<f64>,
    mz: Vec<f64>,
    tmp: Vec<f64>,
}

impl SplineFit {
    /// Workspace for `nb >= 2` nodes.
    pub fn new(nb: usize) -> Self {
        let v = || vec![0.0; nb];
        SplineFit {
            h: v(),
            l: v(),
            d: v(),
            mr: v(),
            mz: v(),
            tmp: v(),
        }
    }

    /// Fit the chain `(r, z)` (poles at both ends) and write its segments.
    pub fn fit(&mut self, r: &[f64], z: &[f64], segs: &mut [Segment]) {
        let n = r.len() - 1;
        for j in 0..n {
            self.h[j] = (r[j + 1] - r[j]).hypot(z[j + 1] - z[j]);
        }
        // even T = L D L^T: diag 2h_0, 2(h_{j-1} + h_j), 2h_{n-1}; off-diagonal h_j
        self.d[0] = 2.0 * self.h[0];
        for j in 1..=n {
            let dj = 2.0 * (self.h[j - 1] + if j < n { self.h[j] } else { 0.0 });
            self.l[j] = self.h[j - 1] / self.d[j - 1];
            self.d[j] = dj - self.l[j] * self.h[j - 1];
        }
        // z (even): T Mz = D z
        self.second_difference(z);
        self.solve_even_into_mz();
        // r (odd, natural): M_0 = M_n = 0, interior rows of T
        self.second_difference(r);
        self.solve_natural_into_mr(n);
        for j in 0..n {
            segs[j] = Segment::new(
                (r[j], z[j]),
                (r[j + 1], z[j + 1]),
                (self.mr[j], self.mz[j]),
                (self.mr[j + 1], self.mz[j + 1]),
            );
        }
    }

    /// `tmp = D f` (the even `D`; the odd spline uses only its interior rows).
    fn second_difference(&mut self, f: &[f64]) {
        let n = f.len() - 1;
        let h = &self.h;
        for j in 0..=n {
            let up = if j < n { (f[j + 1] - f[j]) / h[j] } else { 0.0 };
            let dn = if j > 0 {
                (f[j] - f[j - 1]) / h[j - 1]
            } else {
                0.0
            };
            self.tmp[j] = 6.0 * (up - dn);
        }
    }

    /// `mz = T^-1 tmp` with the even factors.
    fn solve_even_into_mz(&mut self) {
        self.mz.copy_from_slice(&self.tmp);
        ldl_solve(&self.l, &self.d, &mut self.mz);
    }

    /// `mr` from the natural spline's interior system (Thomas, diagonally dominant).
    fn solve_natural_into_mr(&mut self, n: usize) {
        let h = &self.h;
        let m = &mut self.mr;
        m[0] = 0.0;
        m[n] = 0.0;
        if n < 2 {
            return;
        }
        // forward sweep over rows 1 .. n-1: lower h_{j-1}, diag 2(h_{j-1}+h_j), upper h_j;
        // `l` is taken by the even factors, so the sweep's factors go into `m` itself
        let mut c_prev = 0.0;
        let mut y_prev = 0.0;
        for j in 1..n {
            let lo = if j > 1 { h[j - 1] } else { 0.0 };
            let den = 2.0 * (h[j - 1] + h[j]) - lo * c_prev;
            let c = if j < n - 1 { h[j] / den } else { 0.0 };
            let y = (self.tmp[j] - lo * y_prev) / den;
            // keep c in tmp (consumed already), y in m
            self.tmp[j] = c;
            m[j] = y;
            c_prev = c;
            y_prev = y;
        }
        for j in (1..n - 1).rev() {
            m[j] -= self.tmp[j] * m[j + 1];
        }
    }

    /// Fold a row's curvature integrals into its nodal columns: `row += D T^-1 gm` for the
    /// even spline (`phi`, `dphi/dn`); `gm` is overwritten.
    pub fn fold(&self, gm: &mut [f64], row: &mut [f64]) {
        let n = gm.len() - 1;
        ldl_solve(&self.l, &self.d, gm);
        let h = &self.h;
        for j in 0..=n {
            let up = if j < n {
                (gm[j + 1] - gm[j]) / h[j]
            } else {
                0.0
            };
            let dn = if j > 0 {
                (gm[j] - gm[j - 1]) / h[j - 1]
            } else {
                0.0
            };
            row[j] += 6.0 * (up - dn);
        }
    }

    /// The second derivatives of the even spline through `f` (into `out`), the `M` of
    /// [`SplineFit::fold`]'s shape functions: for tests and for interpolating a nodal field.
    pub fn even_second_derivatives(&mut self, f: &[f64], out: &mut [f64]) {
        self.second_difference(f);
        out.copy_from_slice(&self.tmp[..f.len()]);
        ldl_solve(&self.l, &self.d, out);
    }
}

/// Solve `L D L^T x = b` in place (unit lower bidiagonal `L` with subdiagonal `l[1..]`).
fn ldl_solve(l: &[f64], d: &[f64], x: &mut [f64]) {
    let n = x.len();
    for j in 1..n {
        x[j] -= l[j] * x[j - 1];
    }
    for j in 0..n {
        x[j] /= d[j];
    }
    for j in (0..n - 1).rev() {
        x[j] -= l[j + 1] * x[j + 1];
    }
}

/// The four shape functions' integrals of `G` and of `dG/dn` over one segment:
/// `[g0, g1, gm0, gm1, h0, h1, hm0, hm1]`.
type SegmentCoefficients = [f64; 8];

/// Regular points of one field point gathered across segments (as the straight panels'
/// lanes, with the normal offset and normal per point).
#[derive(Debug, Default)]
struct CurvedLanes {
    n: usize,
    t: [f64; LANES],
    rq: [f64; LANES],
    dr: [f64; LANES],
    dz: [f64; LANES],
    w: [f64; LANES],
    delta: [f64; LANES],
    nr: [f64; LANES],
    s2: [f64; LANES],
    s3: [f64; LANES],
    col: [usize; LANES],
}

/// The row being gathered: nodal columns of `G`, `H` and the curvature integrals.
struct RowOut<'a> {
    g: &'a mut [f64],
    h: &'a mut [f64],
    gm: &'a mut [f64],
    hm: &'a mut [f64],
}

impl RowOut<'_> {
    #[inline]
    fn add(&mut self, col: usize, c: &SegmentCoefficients) {
        self.g[col] += c[0];
        self.g[col + 1] += c[1];
        self.gm[col] += c[2];
        self.gm[col + 1] += c[3];
        self.h[col] += c[4];
        self.h[col + 1] += c[5];
        self.hm[col] += c[6];
        self.hm[col + 1] += c[7];
    }
}

impl CurvedLanes {
    #[allow(clippy::too_many_arguments)]
    #[inline(always)]
    fn push(
        &mut self,
        seg: &Segment,
        rp: f64,
        zp: f64,
        t: f64,
        w: f64,
        col: usize,
        out: &mut RowOut<'_>,
    ) {
        let n = self.n;
        let (rq, _, r1, z1) = seg.at(t);
        let (dr, dz) = seg.offset(rp, zp, t);
        let jac = (r1 * r1 + z1 * z1).sqrt();
        let (nr, nz) = (z1 / jac, -r1 / jac);
        self.t[n] = t;
        self.rq[n] = rq;
        self.dr[n] = dr;
        self.dz[n] = dz;
        self.w[n] = w * jac;
        self.delta[n] = dr * nr + dz * nz;
        self.nr[n] = nr;
        let s = seg.shapes(t);
        self.s2[n] = s[2];
        self.s3[n] = s[3];
        self.col[n] = col;
        self.n += 1;
        if self.n == LANES {
            self.flush(rp, out);
        }
    }

    /// A tabulated point for the field point `(rp, zp)`.
    #[inline(always)]
    fn push_point(&mut self, q: &CurvePoint, rp: f64, zp: f64, col: usize, out: &mut RowOut<'_>) {
        let n = self.n;
        let (dr, dz) = (rp - q.r, zp - q.z);
        self.t[n] = q.t;
        self.rq[n] = q.r;
        self.dr[n] = dr;
        self.dz[n] = dz;
        self.w[n] = q.wj;
        self.delta[n] = dr * q.nr + dz * q.nz;
        self.nr[n] = q.nr;
        self.s2[n] = q.s2;
        self.s3[n] = q.s3;
        self.col[n] = col;
        self.n += 1;
        if self.n == LANES {
            self.flush(rp, out);
        }
    }

    fn flush(&mut self, rp: f64, out: &mut RowOut<'_>) {
        let n = self.n;
        if n == 0 {
            return;
        }
        for i in n..LANES {
            self.rq[i] = self.rq[0];
            self.dr[i] = self.dr[0];
            self.dz[i] = self.dz[0];
        }
        let mut k = [[0.0; LANES]; 3];
        ring_parts_batch(rp, &self.rq, &self.dr, &self.dz, &mut k);
        for i in 0..n {
            let wt = self.w[i] * self.rq[i];
            let g = wt * k[0][i];
            let h = wt * (self.delta[i] * k[1][i] - self.nr[i] * k[2][i]);
            let t = self.t[i];
            let s = [1.0 - t, t, self.s2[i], self.s3[i]];
            let c = self.col[i];
            out.g[c] += s[0] * g;
            out.g[c + 1] += s[1] * g;
            out.gm[c] += s[2] * g;
            out.gm[c + 1] += s[3] * g;
            out.h[c] += s[0] * h;
            out.h[c + 1] += s[1] * h;
            out.hm[c] += s[2] * h;
            out.hm[c + 1] += s[3] * h;
        }
        self.n = 0;
    }
}

impl PanelQuadrature {
    /// Points of all regular tiers on one segment (the length of a segment's block in
    /// [`Self::tabulate`]).
    pub fn tier_points(&self) -> usize {
        self.far.iter().map(|t| t.rule.len()).sum()
    }

    /// Tabulate the regular tiers' points on every segment into `pts`
    /// (`segs.len() * tier_points()` long), segment by segment, tier by tier.
    pub fn tabulate(&self, segs: &[Segment], pts: &mut [CurvePoint]) {
        let per = self.tier_points();
        for (seg, block) in segs.iter().zip(pts.chunks_exact_mut(per)) {
            let mut k = 0;
            for tier in &self.far {
                for (x, w) in tier.rule.x.iter().zip(&tier.rule.w) {
                    let (r, z, r1, z1) = seg.at(*x);
                    let jac = (r1 * r1 + z1 * z1).sqrt();
                    let s = seg.shapes(*x);
                    block[k] = CurvePoint {
                        t: *x,
                        r,
                        z,
                        wj: w * jac,
                        nr: z1 / jac,
                        nz: -r1 / jac,
                        s2: s[2],
                        s3: s[3],
                    };
                    k += 1;
                }
            }
        }
    }

    /// Add the integrals over the spline segments `segs` (segment `k` joins nodes `k`, `k + 1`)
    /// for the field point `(rp, zp)` (and its image) to a row: the nodal columns of `G` and
    /// `H` (`grow`, `hrow`, one per node) and the curvature integrals (`gm`, `hm`), which
    /// [`SplineFit::fold`] adds to the nodal columns afterwards.
    #[allow(clippy::too_many_arguments)]
    pub fn add_spline_chain(
        &self,
        segs: &[Segment],
        pts: &[CurvePoint],
        rp: f64,
        zp: f64,
        image: bool,
        grow: &mut [f64],
        hrow: &mut [f64],
        gm: &mut [f64],
        hm: &mut [f64],
    ) {
        let mut out = RowOut {
            g: grow,
            h: hrow,
            gm,
            hm,
        };
        let mut lanes = CurvedLanes::default();
        let fields: &[f64] = if image { &[1.0, -1.0] } else { &[1.0] };
        let per = self.tier_points();
        // each tier's distance ratio and the offset of its points in a segment's block
        let mut tiers = [(0.0, 0usize, 0usize); 8];
        let mut off = 0;
        for (slot, tier) in tiers.iter_mut().zip(&self.far) {
            *slot = (tier.ratio2.sqrt(), off, tier.rule.len());
            off += tier.rule.len();
        }
        let tiers = &tiers[..self.far.len()];
        for &sign in fields {
            let zf = sign * zp;
            for (k, seg) in segs.iter().enumerate() {
                // distance to the chord, less the bulge: the regular tier it allows
                let r0 = rp - seg.r[0];
                let z0 = zf - seg.z[0];
                let ts = ((r0 * seg.dr + z0 * seg.dz) / (seg.len * seg.len)).clamp(0.0, 1.0);
                let (cr, cz) = (ts * seg.dr - r0, ts * seg.dz - z0);
                let d2 = cr * cr + cz * cz;
                // the curve is at least `d - bulge` away: beyond `ratio L` when
                // d^2 > (ratio L + bulge)^2
                match tiers.iter().position(|&(ratio, _, _)| {
                    let lim = ratio * seg.len + seg.bulge;
                    d2 > lim * lim
                }) {
                    Some(tier) => {
                        let (_, first, len) = tiers[tier];
                        let first = k * per + first;
                        for q in &pts[first..first + len] {
                            lanes.push_point(q, rp, zf, k, &mut out);
                        }
                    }
                    None => {
                        let mut acc = [0.0; 8];
                        self.curved_close(seg, rp, zf, ts, &mut acc);
                        out.add(k, &acc);
                    }
                }
            }
        }
        lanes.flush(rp, &mut out);
    }

    /// A segment within the near zone: singular when the field point is on it, else graded
    /// pieces around the curve's closest point.
    fn curved_close(&self, seg: &Segment, rp: f64, zp: f64, ts: f64, acc: &mut [f64; 8]) {
        let (tc, d2) = seg.closest(rp, zp, ts);
        let d = d2.sqrt();
        if d <= self.h_min * seg.len {
            self.curved_singular(seg, rp, zp, tc, acc);
            return;
        }
        let (_, _, r1, z1) = seg.at(tc);
        let speed = (r1 * r1 + z1 * z1).sqrt();
        let h0 = (0.5 * d / speed).max(self.h_min);
        graded(tc, h0, |t0, t1| {
            self.curved_rule(&self.near, t0, t1, seg, rp, zp, acc)
        });
    }

    /// The field point on the segment at `ts` (a node: `ts` is 0 or 1): the logarithmic split
    /// within `r_p / 2` of it, graded pieces beyond (as [`PanelQuadrature`]'s straight panels).
    fn curved_singular(&self, seg: &Segment, rp: f64, zp: f64, ts: f64, acc: &mut [f64; 8]) {
        if rp <= self.h_min * seg.len {
            // a pole: m = 0, no logarithm
            self.curved_rule(&self.near, 0.0, 1.0, seg, rp, zp, acc);
            return;
        }
        super::singular_pieces(
            ts,
            0.5 * rp / seg.len,
            self.h_min,
            acc,
            |ts, span, acc| self.curved_log_split(seg, rp, zp, ts, span, acc),
            |t0, t1, acc| self.curved_rule(&self.near, t0, t1, seg, rp, zp, acc),
        );
    }

    /// `int` over `t = ts + span s`, `s in [0, 1]`, the field point at `s = 0` on the curve:
    /// `f = [f - ln(1/s) f_log] + ln(1/s) f_log`, Gauss-Legendre for the first bracket and the
    /// Gauss rule of weight `ln(1/s)` for the second.
    #[allow(clippy::too_many_arguments)]
    fn curved_log_split(
        &self,
        seg: &Segment,
        rp: f64,
        zp: f64,
        ts: f64,
        span: f64,
        acc: &mut [f64; 8],
    ) {
        let scale = span.abs();
        for (x, w) in self.near.x.iter().zip(&self.near.w) {
            let t = ts + span * x;
            let (rq, _, r1, z1) = seg.at(t);
            let (dr, dz) = seg.offset(rp, zp, t);
            let jac = (r1 * r1 + z1 * z1).sqrt();
            let (nr, nz) = (z1 / jac, -r1 / jac);
            let delta = dr * nr + dz * nz;
            let (i1, i3, c) = ring_parts(rp, rq, dr, dz);
            let (lg, lh) = curved_log_coefficients(rp, rq, dr, dz, nr, delta);
            let lns = -x.ln();
            let wj = w * scale * jac;
            let g = wj * (rq * i1 - lns * lg);
            let h = wj * (rq * (delta * i3 - nr * c) - lns * lh);
            add_shapes(acc, &seg.shapes(t), g, h);
        }
        for (x, w) in self.log.x.iter().zip(&self.log.w) {
            let t = ts + span * x;
            let (rq, _, r1, z1) = seg.at(t);
            let (dr, dz) = seg.offset(rp, zp, t);
            let jac = (r1 * r1 + z1 * z1).sqrt();
            let (nr, nz) = (z1 / jac, -r1 / jac);
            let delta = dr * nr + dz * nz;
            let (lg, lh) = curved_log_coefficients(rp, rq, dr, dz, nr, delta);
            let wj = w * scale * jac;
            add_shapes(acc, &seg.shapes(t), wj * lg, wj * lh);
        }
    }

    /// `int_{t0}^{t1}` by `rule`, regular integrand, into one segment's coefficients (through
    /// the batched kernel, as the straight panels' near pieces).
    #[allow(clippy::too_many_arguments)]
    fn curved_rule(
        &self,
        rule: &GaussLegendre,
        t0: f64,
        t1: f64,
        seg: &Segment,
        rp: f64,
        zp: f64,
        acc: &mut [f64; 8],
    ) {
        let span = t1 - t0;
        let (g, rest) = acc.split_at_mut(2);
        let (gm, rest) = rest.split_at_mut(2);
        let (h, hm) = rest.split_at_mut(2);
        let mut out = RowOut { g, h, gm, hm };
        let mut lanes = CurvedLanes::default();
        for (x, w) in rule.x.iter().zip(&rule.w) {
            lanes.push(seg, rp, zp, t0 + span * x, w * span, 0, &mut out);
        }
        lanes.flush(rp, &mut out);
    }
}

#[inline(always)]
fn add_shapes(acc: &mut [f64; 8], s: &[f64; 4], g: f64, h: f64) {
    for k in 0..4 {
        acc[k] += s[k] * g;
        acc[4 + k] += s[k] * h;
    }
}

/// The coefficients of `ln(1/s)` in `r_q I1` and in `r_q (delta I3 - n_r C)` (the straight
/// panels' `log_coefficients` plus the curvature term: `I3 = 4 E / (b sqrt a)` carries
/// `2 B_E ln(1/s)`).
#[inline(always)]
fn curved_log_coefficients(rp: f64, rq: f64, dr: f64, dz: f64, nr: f64, delta: f64) -> (f64, f64) {
    let sp = rp + rq;
    let a = sp * sp + dz * dz;
    let split = KeSplit::new((dr * dr + dz * dz) / a);
    let inv_sa = 1.0 / a.sqrt();
    let (bk, be) = (split.bk(), split.be());
    (
        8.0 * rq * bk * inv_sa,
        // B_E / b = QE / a: no division by the vanishing b
        -4.0 * nr * (bk - be) * inv_sa + 8.0 * rq * delta * split.qe * inv_sa / a,
    )
}

/// Geometric grading toward `tc` on both sides within `[0, 1]`: widths `h0, h0, 2 h0, ...`.
fn graded(tc: f64, h0: f64, mut piece: impl FnMut(f64, f64)) {
    for (side, ell) in [(-1.0, tc), (1.0, 1.0 - tc)] {
        if ell <= 0.0 {
            continue;
        }
        let mut u0 = 0.0;
        let mut u1 = h0.min(ell);
        for _ in 0..MAX_PIECES {
            let (t0, t1) = if side > 0.0 {
                (tc + u0, tc + u1)
            } else {
                (tc - u1, tc - u0)
            };
            piece(t0, t1);
            if u1 >= ell {
                break;
            }
            u0 = u1;
            u1 = (2.0 * u1).min(ell);
        }
    }
}
