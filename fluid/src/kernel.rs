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

use crate::elliptic::ellip_ked_m1;
use crate::quadrature::GaussLegendre;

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
#[inline]
pub fn ring_parts(rp: f64, rq: f64, dr: f64, dz: f64) -> (f64, f64, f64) {
    let sp = rp + rq;
    let a = sp * sp + dz * dz;
    let b = dr * dr + dz * dz;
    let m = 4.0 * rp * rq / a;
    let m1 = b / a;
    let sa = a.sqrt();
    let (k, e, dd) = ellip_ked_m1(m, m1);
    let i1 = 4.0 * k / sa;
    let i3 = 4.0 * e / (b * sa);
    (i1, i3, 8.0 * rp * dd / (a * sa))
}

/// Integrals of one straight panel against linear shape functions (report Eq. 16):
/// `[G1, G2, GN1, GN2]`, where index 1 weights the panel's first node (`(L - l)/L`) and 2 its
/// second (`l / L`), each including the Jacobian `r(l)` and the full ring integral.
pub type PanelCoefficients = [f64; 4];

/// Quadrature policy for panel integrals.
#[derive(Debug, Clone)]
pub struct PanelQuadrature {
    very_far: GaussLegendre,
    far: GaussLegendre,
    near: GaussLegendre,
    /// A field point farther than `far_ratio * L` from the panel uses one `far` rule.
    pub far_ratio: f64,
    /// Smallest graded sub-interval (fraction of the panel) next to a near-singular point; a
    /// field point closer than `h_min * L` counts as on the panel.
    pub h_min: f64,
    /// Innermost interval at a singular end point, integrated with the `u^6` substitution.
    pub h_sing: f64,
}

impl Default for PanelQuadrature {
    fn default() -> Self {
        Self::new(8, 8, 2.0)
    }
}

impl PanelQuadrature {
    /// `n_far` points on regular panels (half of them beyond `3 far_ratio` panel lengths),
    /// `n_near` points on each graded sub-interval of near and singular panels, which are those
    /// within `far_ratio` panel lengths of the field point.
    pub fn new(n_far: usize, n_near: usize, far_ratio: f64) -> Self {
        PanelQuadrature {
            very_far: GaussLegendre::new(n_far.div_ceil(2)),
            far: GaussLegendre::new(n_far),
            near: GaussLegendre::new(n_near),
            far_ratio,
            h_min: 2f64.powi(-38),
            h_sing: 2f64.powi(-16),
        }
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
        let mut c = self.panel_single(rp, zp, pa, pb);
        if image {
            let ci = self.panel_single(rp, -zp, pa, pb);
            for k in 0..4 {
                c[k] += ci[k];
            }
        }
        c
    }

    fn panel_single(&self, rp: f64, zp: f64, pa: (f64, f64), pb: (f64, f64)) -> PanelCoefficients {
        let dr = pb.0 - pa.0;
        let dzp = pb.1 - pa.1;
        let l2 = dr * dr + dzp * dzp;
        let len = l2.sqrt();
        // closest point on the segment
        let ts = (((rp - pa.0) * dr + (zp - pa.1) * dzp) / l2).clamp(0.0, 1.0);
        let cr = pa.0 + ts * dr - rp;
        let cz = pa.1 + ts * dzp - zp;
        let d = (cr * cr + cz * cz).sqrt();
        let mut acc = [0.0; 4];
        if d > 3.0 * self.far_ratio * len {
            // nearest singularity >= 12 half-lengths away: half the points suffice (~1e-11)
            self.accumulate(&self.very_far, 0.0, 1.0, rp, zp, pa, pb, &mut acc);
            return acc;
        }
        if d > self.far_ratio * len {
            self.accumulate(&self.far, 0.0, 1.0, rp, zp, pa, pb, &mut acc);
            return acc;
        }
        // a field point on the panel (a panel node) has a logarithmic end-point singularity:
        // geometric grading down to `h_sing`, then `t = h_sing u^6` on the innermost interval, which
        // turns `ln t` into the smooth-enough `u^5 ln u`
        let singular = d <= self.h_min * len;
        let h0 = if singular {
            self.h_sing
        } else {
            (0.5 * d / len).max(self.h_min)
        };
        // graded toward ts on both sides: widths h0, h0, 2 h0, 4 h0, ...
        for (side, ell) in [(-1.0, ts), (1.0, 1.0 - ts)] {
            if ell <= 0.0 {
                continue;
            }
            let mut u0 = 0.0;
            let mut u1 = h0.min(ell);
            if singular {
                self.accumulate_power(u1, side, ts, rp, zp, pa, pb, &mut acc);
                u0 = u1;
                u1 = (2.0 * u1).min(ell);
                if u0 >= ell {
                    continue;
                }
            }
            loop {
                let (t0, t1) = if side > 0.0 {
                    (ts + u0, ts + u1)
                } else {
                    (ts - u1, ts - u0)
                };
                self.accumulate(&self.near, t0, t1, rp, zp, pa, pb, &mut acc);
                if u1 >= ell {
                    break;
                }
                u0 = u1;
                u1 = (2.0 * u1).min(ell);
            }
        }
        acc
    }

    /// `int` over `t = ts + side * h u^6`, `u in [0, 1]` (the innermost interval at a singular
    /// end point).
    #[allow(clippy::too_many_arguments)]
    fn accumulate_power(
        &self,
        h: f64,
        side: f64,
        ts: f64,
        rp: f64,
        zp: f64,
        pa: (f64, f64),
        pb: (f64, f64),
        acc: &mut [f64; 4],
    ) {
        let dr = pb.0 - pa.0;
        let dz = pb.1 - pa.1;
        let len = (dr * dr + dz * dz).sqrt();
        let nr = dz / len;
        let nz = -dr / len;
        let r0 = rp - pa.0;
        let z0 = zp - pa.1;
        let delta = r0 * nr + z0 * nz;
        for (x, w) in self.near.x.iter().zip(&self.near.w) {
            let u2 = x * x;
            let u5 = u2 * u2 * x;
            let t = ts + side * h * u5 * x;
            let jac = 6.0 * h * u5; // dt/du
            let rq = pa.0 + t * dr;
            let (i1, i3, c) = ring_parts(rp, rq, r0 - t * dr, z0 - t * dz);
            let wt = w * jac * len * rq;
            let g = wt * i1;
            let hv = wt * (delta * i3 - nr * c);
            acc[0] += (1.0 - t) * g;
            acc[1] += t * g;
            acc[2] += (1.0 - t) * hv;
            acc[3] += t * hv;
        }
    }

    #[allow(clippy::too_many_arguments)]
    #[inline]
    fn accumulate(
        &self,
        rule: &GaussLegendre,
        t0: f64,
        t1: f64,
        rp: f64,
        zp: f64,
        pa: (f64, f64),
        pb: (f64, f64),
        acc: &mut [f64; 4],
    ) {
        let dr = pb.0 - pa.0;
        let dz = pb.1 - pa.1;
        let len = (dr * dr + dz * dz).sqrt();
        let nr = dz / len;
        let nz = -dr / len;
        // offsets from the panel start; the in-plane normal offset is constant along the panel
        let r0 = rp - pa.0;
        let z0 = zp - pa.1;
        let delta = r0 * nr + z0 * nz;
        let span = t1 - t0;
        for (x, w) in rule.x.iter().zip(&rule.w) {
            let t = t0 + span * x;
            let rq = pa.0 + t * dr;
            let (i1, i3, c) = ring_parts(rp, rq, r0 - t * dr, z0 - t * dz);
            let wt = w * span * len * rq;
            let g = wt * i1;
            let h = wt * (delta * i3 - nr * c);
            acc[0] += (1.0 - t) * g;
            acc[1] += t * g;
            acc[2] += (1.0 - t) * h;
            acc[3] += t * h;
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
        let q = PanelQuadrature::new(8, 8, 2.0);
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
            q.accumulate(rule, t0, t1, rp, zp, pa, pb, &mut acc);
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
}
