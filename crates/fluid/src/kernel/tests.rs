//! Tests of the panel integrals against brute-force and adaptive quadrature.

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

/// The panel table of docs/validation/fluid.md, asserted (measured: <= 7.9e-16 singular,
/// 4.2e-13 near, 2e-15 one panel length away):
/// `cargo test -p fluid --release --lib -- --nocapture panel_table`
#[test]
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
        let bound = if name.starts_with("near, d") {
            1e-12
        } else {
            1e-14
        };
        assert!(e <= bound, "{name}: {e:e} > {bound:e}");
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

/// `n` straight panels from pole to pole of the ellipse `r = a sin(th)`, `z = zc + c cos(th)`
/// (`(a, c)` its semi-axes), and their nodes.
fn meridian_chain(n: usize, (a, c): (f64, f64), zc: f64) -> (Vec<(f64, f64)>, Vec<Panel>) {
    let pts: Vec<(f64, f64)> = (0..=n)
        .map(|k| {
            let th = PI * k as f64 / n as f64;
            (a * th.sin(), zc + c * th.cos())
        })
        .collect();
    let panels = (0..n).map(|k| Panel::new(pts[k], pts[k + 1])).collect();
    (pts, panels)
}

#[test]
fn chain_equals_panel_by_panel() {
    // the gathered batches give the per-panel integrals up to the order of the sums
    let q = PanelQuadrature::default();
    let n = 24;
    let (pts, panels) = meridian_chain(n, (0.7, 0.9), 1.2);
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

/// A panel of underflowed length (`r0 = 1e-300`: squared coordinates are 0, the length 0 and
/// the graded interval NaN) once looped forever in the near-singular grading; the loops are
/// bounded, so it returns (with NaN coefficients, which the callers never assemble).
#[test]
fn a_degenerate_panel_ends() {
    let q = PanelQuadrature::default();
    let (pa, pb) = ((1e-300, 1.5), (2e-300, 1.5 - 1e-300));
    for &(rp, zp) in &[pa, pb, (1.5e-300, 1.5)] {
        let _ = q.panel(rp, zp, pa, pb, false);
        let _ = q.panel(rp, zp, pa, pb, true);
    }
    let nan = (f64::NAN, 1.0);
    let _ = q.panel(0.5, 1.0, nan, (0.6, 1.1), false);
    let _ = q.panel(f64::NAN, f64::NAN, (0.5, 1.0), (0.6, 1.1), false);
}

/// The curved segments' integrals (regular, near-singular at 1e-3 of the segment length on
/// either side, singular at either node, a pole) against a brute-force reference: 40 pieces
/// graded geometrically toward the closest point, 16 Gauss points each, the ring kernel as it is.
#[test]
fn spline_segment_integrals_match_brute_force() {
    use crate::quadrature::GaussLegendre;
    let n = 8;
    let th: Vec<f64> = (0..=n)
        .map(|k| {
            let u = k as f64 / n as f64;
            PI * u + 0.3 * (PI * u).sin()
        })
        .collect();
    // an oblate bubble, so that the segments' curvature varies
    let r: Vec<f64> = th.iter().map(|t| 0.7 * t.sin()).collect();
    let z: Vec<f64> = th.iter().map(|t| 1.5 + 0.5 * t.cos()).collect();
    let mut fit = SplineFit::new(n + 1);
    let mut segs = vec![Segment::default(); n];
    fit.fit(&r, &z, &mut segs);
    let quad = PanelQuadrature::default();
    let per = quad.tier_points();
    let mut pts = vec![CurvePoint::default(); n * per];
    quad.tabulate(&segs, &mut pts);
    let fine = GaussLegendre::new(16);
    // the brute force integrates in the distance u from tc along the parameter and, when tc is
    // a node, forms the offsets from the Taylor coefficients at that node (so that no offset is
    // lost to rounding near the node)
    let brute = |seg: &Segment, rp: f64, zp: f64, tc: f64| -> [f64; 8] {
        let mut acc = [0.0; 8];
        let c6 = seg.len * seg.len / 6.0;
        let (cr, cz) = (seg.r, seg.z);
        // x(1 - u) = x(1) - u x'(1) + u^2 x''(1)/2 - u^3 c3
        let back = |c: [f64; 4]| [c[1] + 2.0 * c[2] + 3.0 * c[3], c[2] + 3.0 * c[3], c[3]];
        let (br, bz) = (back(cr), back(cz));
        let mut point = |u: f64, side: f64, wt: f64| {
            let t = tc + side * u;
            let (rq, _, r1, z1) = seg.at(t);
            let jac = (r1 * r1 + z1 * z1).sqrt();
            let (dr, dz) = if tc == 0.0 {
                (
                    (rp - cr[0]) - u * (cr[1] + u * (cr[2] + u * cr[3])),
                    (zp - cz[0]) - u * (cz[1] + u * (cz[2] + u * cz[3])),
                )
            } else if tc == 1.0 {
                // rp is the node: rp - x(1 - u) = u (x'(1) - u (x''(1)/2 - u c3))
                (
                    u * (br[0] - u * (br[1] - u * br[2])),
                    u * (bz[0] - u * (bz[1] - u * bz[2])),
                )
            } else {
                (rp - rq, zp - seg.at(t).1)
            };
            let (i1, i3, c) = ring_parts(rp, rq, dr, dz);
            let (nr, nz) = (z1 / jac, -r1 / jac);
            let w = wt * jac * rq;
            let (g, h) = (w * i1, w * ((dr * nr + dz * nz) * i3 - nr * c));
            let v = 1.0 - t;
            let sh = [v, t, c6 * (v * v * v - v), c6 * (t * t * t - t)];
            for j in 0..4 {
                acc[j] += sh[j] * g;
                acc[4 + j] += sh[j] * h;
            }
        };
        for (side, ell) in [(-1.0, tc), (1.0, 1.0 - tc)] {
            if ell <= 0.0 {
                continue;
            }
            // 40 pieces from tc, each half the next (the last 1e-12 of a log-singular
            // integrand is below the tolerance)
            let mut u: Vec<f64> = (0..40).map(|i| ell * 0.5f64.powi(i)).collect();
            u.push(0.0);
            u.reverse();
            for e in u.windows(2) {
                for (x, w) in fine.x.iter().zip(&fine.w) {
                    point(e[0] + (e[1] - e[0]) * x, side, w * (e[1] - e[0]));
                }
            }
        }
        acc
    };
    let k = 3;
    let seg = segs[k];
    let (rm, zm, r1, z1) = seg.at(0.5);
    let jm = (r1 * r1 + z1 * z1).sqrt();
    let (nr, nz) = (z1 / jm, -r1 / jm);
    let eps = 1e-3 * seg.len;
    let (r0, z0, _, _) = seg.at(0.0);
    // node b as the segment's own end (the sum of its coefficients, as the fit wrote it)
    let (rb, zb) = (seg.r.iter().sum::<f64>(), seg.z.iter().sum::<f64>());
    let cases = [
        ("far", rm + 0.8 * nr, zm + 0.8 * nz, 0.5),
        ("near inside", rm + eps * nr, zm + eps * nz, 0.5),
        ("near outside", rm - eps * nr, zm - eps * nz, 0.5),
        ("node a", r0, z0, 0.0),
        ("node b", rb, zb, 1.0),
    ];
    for (name, rp, zp, tc) in cases {
        let mut out = [[0.0; 2]; 4];
        let [g, h, gm, hm] = &mut out;
        quad.add_spline_chain(
            &segs[k..k + 1],
            &pts[k * per..(k + 1) * per],
            rp,
            zp,
            false,
            g,
            h,
            gm,
            hm,
        );
        let got = [
            out[0][0], out[0][1], out[2][0], out[2][1], out[1][0], out[1][1], out[3][0], out[3][1],
        ];
        let want = brute(&seg, rp, zp, tc);
        let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        for j in 0..8 {
            assert!(
                (got[j] - want[j]).abs() < 1e-9 * scale,
                "{name} [{j}]: {} vs {} (scale {scale})",
                got[j],
                want[j]
            );
        }
    }
    // the pole segment seen from the pole: no singularity, one plain rule
    let mut out = [[0.0; 2]; 4];
    let [g, h, gm, hm] = &mut out;
    quad.add_spline_chain(&segs[..1], &pts[..per], r[0], z[0], false, g, h, gm, hm);
    let want = brute(&segs[0], r[0], z[0], 0.0);
    let got = [
        out[0][0], out[0][1], out[2][0], out[2][1], out[1][0], out[1][1], out[3][0], out[3][1],
    ];
    let scale = want.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    for j in 0..8 {
        assert!(
            (got[j] - want[j]).abs() < 1e-9 * scale,
            "pole [{j}]: {} vs {}",
            got[j],
            want[j]
        );
    }
}

/// The axis kernel (`add_chain_on_axis`) gives the general kernel's rows at `r_p = 0` to
/// rounding, for far, near and touching panels (a sphere's chain from pole to pole, field points
/// on the axis above, near and at its pole), with and without the image; and the ring values
/// themselves are the elementary `2 pi / rho`, `2 pi / rho^3`.
#[test]
fn the_axis_kernel_agrees_with_the_general_one() {
    let q = PanelQuadrature::default();
    let n = 30;
    let (_, panels) = meridian_chain(n, (4.0, 4.0), -4.0);
    let mut worst = 0.0f64;
    for image in [false, true] {
        for zp in [1.5, 0.3, 1e-3, 0.0, -2.0, -8.0 - 1e-3] {
            let (mut g, mut h) = (vec![0.0; n + 1], vec![0.0; n + 1]);
            q.add_chain_on_axis(&panels, zp, image, (&mut g, &mut h));
            let (mut g2, mut h2) = (vec![0.0; n + 1], vec![0.0; n + 1]);
            q.add_chain(&panels, 0.0, zp, image, 0, &mut g2, &mut h2);
            let scale = g2.iter().chain(&h2).fold(0.0f64, |m, v| m.max(v.abs()));
            for j in 0..=n {
                for (a, b) in [(g[j], g2[j]), (h[j], h2[j])] {
                    let rel = (a - b).abs() / scale;
                    worst = worst.max(rel);
                    assert!(
                        rel <= 4e-15,
                        "zp {zp} image {image} col {j}: {a} against {b}"
                    );
                }
            }
        }
    }
    println!("largest relative difference {worst:e}");
    let (dr, dz) = ([-0.5; LANES], [1.5; LANES]);
    let mut out = [[0.0; LANES]; 3];
    axis_parts_batch(&dr, &dz, &mut out);
    let rho: f64 = 2.5f64.sqrt();
    assert!((out[0][0] - 2.0 * PI / rho).abs() < 1e-15);
    assert!((out[1][0] - 2.0 * PI / rho.powi(3)).abs() < 1e-15);
    let v = ring(0.0, 1.5, 0.5, 0.0);
    // the fit's K(0) within 1.94e-16, then the rounding of 4 / sqrt(a) and of 2 pi / rho
    assert!(
        (v.g - out[0][0]).abs() <= 4e-16 * v.g,
        "{} {}",
        v.g,
        out[0][0]
    );
}

/// The axis rows' derivative in `zp` (`add_chain_on_axis_with_derivative`, the spherical model's
/// external velocity) against central differences of the rows over `zp +- 1e-6`: far and near
/// panels, with and without the image, within 1e-7 of the largest entry (the differences'
/// rounding is about 1e-10); the rows themselves are those of `add_chain_on_axis` to the bit.
#[test]
fn the_axis_rows_derivative_matches_differences_of_the_rows() {
    let q = PanelQuadrature::default();
    let n = 30;
    let (_, panels) = meridian_chain(n, (4.0, 4.0), -4.0);
    let rows = |zp: f64, image: bool| {
        let (mut g, mut h) = (vec![0.0; n + 1], vec![0.0; n + 1]);
        q.add_chain_on_axis(&panels, zp, image, (&mut g, &mut h));
        (g, h)
    };
    let eps = 1e-6;
    for image in [false, true] {
        // 1.5: every panel far; 0.3 and 0.05: the top panels near
        for zp in [1.5, 0.3, 0.05, 3.7] {
            let (mut g, mut h) = (vec![0.0; n + 1], vec![0.0; n + 1]);
            let (mut dg, mut dh) = (vec![0.0; n + 1], vec![0.0; n + 1]);
            q.add_chain_on_axis_with_derivative(
                &panels,
                zp,
                image,
                1e-5 * zp,
                (&mut g, &mut h),
                (&mut dg, &mut dh),
            );
            assert_eq!((&g, &h), (&rows(zp, image).0, &rows(zp, image).1));
            let ((gp, hp), (gm, hm)) = (rows(zp + eps, image), rows(zp - eps, image));
            let scale = dg.iter().chain(&dh).fold(0.0f64, |m, v| m.max(v.abs()));
            for j in 0..=n {
                let fd = [(gp[j] - gm[j]) / (2.0 * eps), (hp[j] - hm[j]) / (2.0 * eps)];
                for (a, b) in [(dg[j], fd[0]), (dh[j], fd[1])] {
                    assert!(
                        (a - b).abs() <= 1e-7 * scale,
                        "zp {zp} image {image} col {j}: {a} against {b} (scale {scale:e})"
                    );
                }
            }
        }
    }
}
