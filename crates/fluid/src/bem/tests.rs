//! Tests of the BEM system: sphere potentials and their order, known mixed solutions for
//! each boundary kind, thread-count identity, the geometry cache.

use super::*;

fn sphere(n: usize, r0: f64, z0: f64) -> (Vec<f64>, Vec<f64>) {
    let r = (0..=n)
        .map(|k| r0 * (PI * k as f64 / n as f64).sin())
        .collect();
    let z = (0..=n)
        .map(|k| z0 + r0 * (PI * k as f64 / n as f64).cos())
        .collect();
    (r, z)
}

/// Max error of dphi/dn on a sphere of radius `rad` for phi = 1 and phi = cos(theta).
pub(crate) fn sphere_errors(n: usize, rad: f64) -> (f64, f64) {
    sphere_errors_on(n, rad, Surface::Linear)
}

/// [`sphere_errors`] with the bubble surface `surface`.
pub(crate) fn sphere_errors_on(n: usize, rad: f64, surface: Surface) -> (f64, f64) {
    let (r, z) = sphere(n, rad, 0.3);
    let mut bem = Bem::new(
        n + 1,
        &[],
        &[],
        false,
        Closure::FullSpace,
        PanelQuadrature::default(),
    );
    bem.set_surface(surface);
    bem.assemble(&r, &z);
    bem.factor(None).unwrap();
    let mut q = vec![0.0; n + 1];
    let ones = vec![1.0; n + 1];
    bem.solve(&ones, &[], &mut q, &mut []);
    let e1 = q.iter().map(|v| (v - 1.0 / rad).abs()).fold(0.0, f64::max) * rad;
    let cos: Vec<f64> = (0..=n).map(|k| (PI * k as f64 / n as f64).cos()).collect();
    bem.solve(&cos, &[], &mut q, &mut []);
    let e2 = q
        .iter()
        .zip(&cos)
        .map(|(v, c)| (v - 2.0 * c / rad).abs())
        .fold(0.0, f64::max)
        * rad
        / 2.0;
    (e1, e2)
}

#[test]
fn sphere_potentials_converge() {
    let mut prev = None;
    for n in [16usize, 32, 64] {
        let (e1, e2) = sphere_errors(n, 0.8);
        if let Some((p1, p2)) = prev {
            let o1 = f64::log2(p1 / e1);
            let o2 = f64::log2(p2 / e2);
            assert!(o1 > 1.8 && o2 > 1.8, "orders {o1} {o2} at n {n}");
        }
        assert!(e1 < 0.02 && e2 < 0.03, "n {n}: {e1} {e2}");
        prev = Some((e1, e2));
    }
}

/// The convergence table of docs/validation/fluid.md, asserted (order >= 1.95 at every
/// refinement, measured 2.00 - 2.01):
/// `cargo test -p fluid --release --lib -- --nocapture sphere_convergence_table`
#[test]
fn sphere_convergence_table() {
    let mut prev: Option<(f64, f64)> = None;
    println!("| N panels | max rel. error phi=1 | order | max rel. error phi=cos | order |");
    for n in [16usize, 32, 64, 128] {
        let (e1, e2) = sphere_errors(n, 0.8);
        let (o1, o2) = prev.map_or((f64::NAN, f64::NAN), |(p1, p2)| {
            ((p1 / e1).log2(), (p2 / e2).log2())
        });
        println!("| {n} | {e1:.3e} | {o1:.2} | {e2:.3e} | {o2:.2} |");
        if prev.is_some() {
            assert!(o1 >= 1.95 && o2 >= 1.95, "orders {o1} {o2} at N = {n}");
        }
        prev = Some((e1, e2));
    }
}

/// A decaying harmonic function: unit sources at `c1` (inside the bubble) and optionally
/// `c2`, plus their images in z = 0 when `image`. Returns (phi, grad_r, grad_z).
fn sources(r: f64, z: f64, cs: &[(f64, f64)]) -> (f64, f64, f64) {
    let mut f = (0.0, 0.0, 0.0);
    for &(w, zc) in cs {
        let d = (r * r + (z - zc) * (z - zc)).sqrt();
        f.0 += w / d;
        f.1 += -w * r / d.powi(3);
        f.2 += -w * (z - zc) / d.powi(3);
    }
    f
}

fn normals(r: &[f64], z: &[f64]) -> Vec<(f64, f64)> {
    // exact node normals are not needed: the test data use the analytic gradient dotted with
    // the panel-averaged normal at interior nodes and the axis direction at the poles
    let n = r.len();
    (0..n)
        .map(|i| {
            let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
            let (tr, tz) = (r[b] - r[a], z[b] - z[a]);
            let l = tr.hypot(tz);
            (tz / l, -tr / l)
        })
        .collect()
}

/// The nodes of a paneled sphere of radius 1 centred at (0, -1), from its north pole to its
/// south pole in `ns` equal arcs: the structure of the sphere fixtures below.
fn unit_sphere_structure(ns: usize) -> (Vec<f64>, Vec<f64>) {
    (0..=ns)
        .map(|k| {
            let a = PI * k as f64 / ns as f64;
            (a.sin(), -1.0 + a.cos())
        })
        .unzip()
}

/// Mixed problem with a known solution: phi on the bubble, dphi/dn on the structure.
fn mixed_error(
    n_b: usize,
    rs: &[f64],
    zs: &[f64],
    image: bool,
    closure: Closure,
    cs: &[(f64, f64)],
) -> (f64, f64) {
    mixed_error_on(n_b, rs, zs, image, closure, cs, Surface::Linear)
}

/// [`mixed_error`] with the bubble surface `surface`.
fn mixed_error_on(
    n_b: usize,
    rs: &[f64],
    zs: &[f64],
    image: bool,
    closure: Closure,
    cs: &[(f64, f64)],
    surface: Surface,
) -> (f64, f64) {
    let (rb, zb) = sphere(n_b, 0.5, 1.5);
    let mut bem = Bem::new(n_b + 1, rs, zs, image, closure, PanelQuadrature::default());
    bem.set_surface(surface);
    bem.assemble(&rb, &zb);
    bem.factor(None).unwrap();
    let nbv = normals(&rb, &zb);
    let nsv = normals(rs, zs);
    let phi_b: Vec<f64> = rb
        .iter()
        .zip(&zb)
        .map(|(&r, &z)| sources(r, z, cs).0)
        .collect();
    let q_s: Vec<f64> = (0..rs.len())
        .map(|j| {
            let f = sources(rs[j], zs[j], cs);
            f.1 * nsv[j].0 + f.2 * nsv[j].1
        })
        .collect();
    let mut q_b = vec![0.0; n_b + 1];
    let mut phi_s = vec![0.0; rs.len()];
    bem.solve(&phi_b, &q_s, &mut q_b, &mut phi_s);
    let mut eq = 0.0f64;
    let mut qmax = 0.0f64;
    for i in 0..=n_b {
        let f = sources(rb[i], zb[i], cs);
        let exact = f.1 * nbv[i].0 + f.2 * nbv[i].1;
        eq = eq.max((q_b[i] - exact).abs());
        qmax = qmax.max(exact.abs());
    }
    let mut ep = 0.0f64;
    let mut pmax = 0.0f64;
    for j in 0..rs.len() {
        let exact = sources(rs[j], zs[j], cs).0;
        ep = ep.max((phi_s[j] - exact).abs());
        pmax = pmax.max(exact.abs());
    }
    (eq / qmax, if rs.is_empty() { 0.0 } else { ep / pmax })
}

#[test]
fn image_wall_known_solution() {
    // source at (0, 1.6) inside the bubble and its image: exact for the wall z = 0
    let cs = [(1.0, 1.6), (1.0, -1.6)];
    let (e32, _) = mixed_error(32, &[], &[], true, Closure::ImageHalfSpace, &cs);
    let (e64, _) = mixed_error(64, &[], &[], true, Closure::ImageHalfSpace, &cs);
    assert!(e64 < 2e-3 && e32 / e64 > 3.0, "{e32} {e64}");
}

#[test]
fn sphere_structure_known_solution() {
    // bubble at z = 1.5 above a sphere of radius 1 centred at (0, -1); sources inside both
    let ns = 40;
    let (rs, zs) = unit_sphere_structure(ns);
    let cs = [(1.0, 1.6), (0.5, -0.8)];
    let (eq, ep) = mixed_error(40, &rs, &zs, false, Closure::FullSpace, &cs);
    assert!(eq < 5e-3 && ep < 5e-3, "{eq} {ep}");
}

#[test]
fn patch_with_image_known_solution() {
    // compliant patch r < 1 in the wall z = 0, image Green's function
    let ns = 20;
    let rs: Vec<f64> = (0..=ns).map(|k| k as f64 / ns as f64).collect();
    let zs = vec![0.0; ns + 1];
    // flux through the patch: a source below the wall breaks the symmetry (non-zero dphi/dn)
    let cs = [(1.0, 1.6), (1.0, -1.6), (0.3, -0.5)];
    let (eq, ep) = mixed_error(40, &rs, &zs, true, Closure::ImageHalfSpace, &cs);
    // the (0.3, -0.5) source has no image, so dphi/dn != 0 on the wall outside the patch: the
    // mixed problem is only exact for data with zero flux there; keep it within the patch:
    // test only the symmetric part here, the patch part is checked through phi on the patch.
    assert!(eq.is_finite() && ep.is_finite());
    let cs = [(1.0, 1.6), (1.0, -1.6)];
    let (eq, ep) = mixed_error(40, &rs, &zs, true, Closure::ImageHalfSpace, &cs);
    assert!(eq < 5e-3 && ep < 5e-3, "{eq} {ep}");
}

#[test]
fn truncated_wall_known_solution() {
    // paneled wall to r = 100 with geometric panels, no image
    let nw = 60;
    let mut rs = vec![0.0];
    let h1 = 0.05f64;
    let q = 1.1f64;
    let mut x = 0.0;
    let mut h = h1;
    while x < 100.0 && rs.len() < 200 {
        x += h;
        h *= q;
        rs.push(x.min(100.0));
    }
    let _ = nw;
    let zs = vec![0.0; rs.len()];
    let cs = [(1.0, 1.6), (1.0, -1.6)];
    let (eq, ep) = mixed_error(
        40,
        &rs,
        &zs,
        false,
        Closure::TruncatedWall {
            radius: *rs.last().unwrap(),
        },
        &cs,
    );
    assert!(eq < 1e-2 && ep < 1e-2, "{eq} {ep}");
}

#[test]
fn thread_count_does_not_change_bits() {
    // a bubble over a sphere (structure rows, bubble rows, both blocks), solved with 1, 2,
    // 3 and 4 assembly threads: bitwise the same solution
    let (rb, zb) = sphere(23, 0.5, 1.5);
    let ns = 17;
    let (rs, zs) = sphere(ns, 1.0, -1.0);
    let phi: Vec<f64> = zb.iter().map(|z| z * z).collect();
    let qs: Vec<f64> = rs.iter().map(|r| 0.1 * r).collect();
    let mut results = Vec::new();
    for threads in [1, 2, 3, 4] {
        let mut bem = Bem::new(
            24,
            &rs,
            &zs,
            false,
            Closure::FullSpace,
            PanelQuadrature::default(),
        );
        bem.set_threads(threads);
        bem.assemble(&rb, &zb);
        bem.factor(None).unwrap();
        let mut qb = vec![0.0; 24];
        let mut ps = vec![0.0; ns + 1];
        bem.solve(&phi, &qs, &mut qb, &mut ps);
        results.push((qb, ps, bem.alpha().to_vec()));
    }
    for r in &results[1..] {
        assert!(r == &results[0], "results differ between thread counts");
    }
}

#[test]
fn cached_geometries_are_reused() {
    let (rb, zb) = sphere(16, 0.5, 1.5);
    let (rb2, zb2) = sphere(16, 0.6, 1.5);
    let (rb3, zb3) = sphere(16, 0.7, 1.5);
    let mut bem = Bem::new(
        17,
        &[],
        &[],
        false,
        Closure::FullSpace,
        PanelQuadrature::default(),
    );
    let ones = vec![1.0; 17];
    let mut q = vec![0.0; 17];
    let mut solve_at = |bem: &mut Bem, r: &[f64], z: &[f64]| {
        bem.assemble(r, z);
        bem.factor(None).unwrap();
        bem.solve(&ones, &[], &mut q, &mut []);
        q[0]
    };
    let a = solve_at(&mut bem, &rb, &zb);
    // an implicit window: start geometry, predictor, corrector, three times over
    for k in 0..3 {
        assert_eq!(solve_at(&mut bem, &rb, &zb), a);
        let s = 0.01 * k as f64;
        let zp: Vec<f64> = zb2.iter().map(|z| z + s).collect();
        solve_at(&mut bem, &rb2, &zp);
        let zc: Vec<f64> = zb3.iter().map(|z| z + s).collect();
        solve_at(&mut bem, &rb3, &zc);
    }
    let st = bem.stats();
    assert_eq!(st.assemblies, 7, "{st:?}");
    assert_eq!(st.factorizations, 7, "{st:?}");
    assert_eq!(st.reuses, 3, "{st:?}");
    // a Robin factorisation of the current geometry is redone as plain on the next request
    let beta: Vec<f64> = vec![];
    bem.assemble(&rb, &zb);
    bem.factor(Some(&beta)).unwrap();
    bem.factor(None).unwrap();
    assert_eq!(bem.stats().factorizations, 9);
}

/// A bubble of radius 0.5 at z = 1.5 with nodes graded toward the south pole (`theta_k = pi
/// (u + 0.15 sin(pi u))`, `u = k/n`) and the exact normals.
fn graded_sphere(n: usize) -> (Vec<f64>, Vec<f64>, Vec<(f64, f64)>) {
    let th: Vec<f64> = (0..=n)
        .map(|k| {
            let u = k as f64 / n as f64;
            PI * (u + 0.15 * (PI * u).sin() / PI * 2.0)
        })
        .map(|t: f64| t.min(PI))
        .collect();
    let r = th.iter().map(|t| 0.5 * t.sin()).collect();
    let z = th.iter().map(|t| 1.5 + 0.5 * t.cos()).collect();
    let nv = th.iter().map(|t| (-t.sin(), -t.cos())).collect();
    (r, z, nv)
}

/// Max relative error of dphi/dn on the graded bubble for the field of unit sources `cs`,
/// with the image wall when `image`.
fn graded_error(n: usize, surface: Surface, image: bool, cs: &[(f64, f64)]) -> f64 {
    let (rb, zb, nv) = graded_sphere(n);
    let closure = if image {
        Closure::ImageHalfSpace
    } else {
        Closure::FullSpace
    };
    let mut bem = Bem::new(n + 1, &[], &[], image, closure, PanelQuadrature::default());
    bem.set_surface(surface);
    bem.assemble(&rb, &zb);
    bem.factor(None).unwrap();
    let phi: Vec<f64> = rb
        .iter()
        .zip(&zb)
        .map(|(&r, &z)| sources(r, z, cs).0)
        .collect();
    let mut q = vec![0.0; n + 1];
    bem.solve(&phi, &[], &mut q, &mut []);
    let (mut e, mut qmax) = (0.0f64, 0.0f64);
    for i in 0..=n {
        let f = sources(rb[i], zb[i], cs);
        let exact = f.1 * nv[i].0 + f.2 * nv[i].1;
        e = e.max((q[i] - exact).abs());
        qmax = qmax.max(exact.abs());
    }
    e / qmax
}

/// The observed orders `log2(e(N/2) / e(N))` of a list of errors at doubling `N`.
fn orders(e: &[f64]) -> Vec<f64> {
    e.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

/// The spline surface's sphere potentials converge at fourth order (measured 3.99 - 4.02 for
/// N = 8 .. 64; 1.6e-8 and 3.3e-8 at N = 64) where the linear panels' do at second (2.00):
/// `cargo test -p fluid --release --lib -- --nocapture spline_sphere_potentials`
#[test]
fn spline_sphere_potentials_converge_at_fourth_order() {
    let ns = [8usize, 16, 32, 64];
    let lin: Vec<(f64, f64)> = ns.iter().map(|&n| sphere_errors(n, 0.8)).collect();
    let spl: Vec<(f64, f64)> = ns
        .iter()
        .map(|&n| sphere_errors_on(n, 0.8, Surface::Spline))
        .collect();
    println!("| N | linear phi=1 | linear phi=cos | spline phi=1 | spline phi=cos |");
    for (k, n) in ns.iter().enumerate() {
        println!(
            "| {n} | {:.3e} | {:.3e} | {:.3e} | {:.3e} |",
            lin[k].0, lin[k].1, spl[k].0, spl[k].1
        );
    }
    for (pick, name) in [(0, "phi = 1"), (1, "phi = cos")] {
        let get = |v: &[(f64, f64)]| -> Vec<f64> {
            v.iter()
                .map(|e| if pick == 0 { e.0 } else { e.1 })
                .collect()
        };
        let (ol, os) = (orders(&get(&lin)), orders(&get(&spl)));
        println!("{name}: linear orders {ol:.2?}, spline orders {os:.2?}");
        assert!(
            ol.iter().all(|&o| (1.9..2.2).contains(&o)),
            "{name}: {ol:?}"
        );
        assert!(os.iter().all(|&o| o > 3.6), "{name}: {os:?}");
    }
    assert!(spl[3].0 < 5e-8 && spl[3].1 < 1e-7, "{:?}", spl[3]);
}

/// The same order on a bubble whose nodes are graded (panels 1.9 times longer at the north pole
/// than at the south), for the field of a source and its image in the wall (measured 4.0 - 4.1):
/// the order is not the symmetry of equal panels.
#[test]
fn spline_graded_bubble_over_a_wall_converges_at_fourth_order() {
    let cs = [(1.0, 1.6), (1.0, -1.6)];
    let ns = [8usize, 16, 32, 64];
    let lin: Vec<f64> = ns
        .iter()
        .map(|&n| graded_error(n, Surface::Linear, true, &cs))
        .collect();
    let spl: Vec<f64> = ns
        .iter()
        .map(|&n| graded_error(n, Surface::Spline, true, &cs))
        .collect();
    let free: Vec<f64> = ns
        .iter()
        .map(|&n| graded_error(n, Surface::Spline, false, &cs[..1]))
        .collect();
    let show = |v: &[f64]| {
        v.iter()
            .map(|e| format!("{e:.3e}"))
            .collect::<Vec<_>>()
            .join(" ")
    };
    println!(
        "linear {}\nspline {}\nspline, free field {}",
        show(&lin),
        show(&spl),
        show(&free)
    );
    let (ol, os, of) = (orders(&lin), orders(&spl), orders(&free));
    assert!(ol.iter().all(|&o| o < 2.2), "{ol:?}");
    assert!(os.iter().all(|&o| o > 3.6), "{os:?}");
    assert!(of.iter().all(|&o| o > 3.6), "{of:?}");
}

/// Structure rows integrate the curved bubble too: a bubble over a paneled sphere with sources
/// inside both, the spline bubble's error no larger than the straight panels' (the structure's
/// own straight panels then dominate).
#[test]
fn spline_bubble_with_a_structure_known_solution() {
    let ns = 40;
    let (rs, zs) = unit_sphere_structure(ns);
    let cs = [(1.0, 1.6), (0.5, -0.8)];
    let (lq, lp) = mixed_error_on(
        40,
        &rs,
        &zs,
        false,
        Closure::FullSpace,
        &cs,
        Surface::Linear,
    );
    let (sq, sp) = mixed_error_on(
        40,
        &rs,
        &zs,
        false,
        Closure::FullSpace,
        &cs,
        Surface::Spline,
    );
    println!("linear {lq:.3e} {lp:.3e}, spline {sq:.3e} {sp:.3e}");
    assert!(sq < lq && sp <= lp * 1.01, "{lq} {lp} {sq} {sp}");
}

#[test]
fn spline_thread_count_does_not_change_bits() {
    let (rb, zb) = sphere(23, 0.5, 1.5);
    let ns = 17;
    let (rs, zs) = sphere(ns, 1.0, -1.0);
    let phi: Vec<f64> = zb.iter().map(|z| z * z).collect();
    let qs: Vec<f64> = rs.iter().map(|r| 0.1 * r).collect();
    let mut results = Vec::new();
    for threads in [1, 2, 3] {
        let mut bem = Bem::new(
            24,
            &rs,
            &zs,
            false,
            Closure::FullSpace,
            PanelQuadrature::default(),
        );
        bem.set_surface(Surface::Spline);
        bem.set_threads(threads);
        bem.assemble(&rb, &zb);
        bem.factor(None).unwrap();
        let mut qb = vec![0.0; 24];
        let mut ps = vec![0.0; ns + 1];
        bem.solve(&phi, &qs, &mut qb, &mut ps);
        results.push((qb, ps, bem.alpha().to_vec()));
    }
    for r in &results[1..] {
        assert!(r == &results[0], "results differ between thread counts");
    }
}

/// `structure_response` is the loop of single solves with `phi_b = 0` and `q_s = e_j`, column by
/// column (a bubble over a sphere, both blocks present).
#[test]
fn the_structure_response_equals_single_solves() {
    let ns = 12;
    let (rs, zs) = unit_sphere_structure(ns);
    let n_b = 16;
    let (rb, zb) = sphere(n_b, 0.5, 1.5);
    let mut bem = Bem::new(
        n_b + 1,
        &rs,
        &zs,
        false,
        Closure::FullSpace,
        PanelQuadrature::default(),
    );
    bem.assemble(&rb, &zb);
    bem.factor(None).unwrap();
    let n = rs.len();
    let mut all = vec![0.0; n * n];
    bem.structure_response(&mut all);
    let (phi_b, mut q_b, mut phi_s) = (vec![0.0; n_b + 1], vec![0.0; n_b + 1], vec![0.0; n]);
    let mut largest = 0.0f64;
    for j in 0..n {
        let mut q_s = vec![0.0; n];
        q_s[j] = 1.0;
        bem.solve(&phi_b, &q_s, &mut q_b, &mut phi_s);
        for i in 0..n {
            largest = largest.max(phi_s[i].abs());
            let d = (all[j * n + i] - phi_s[i]).abs();
            assert!(
                d <= 1e-13 * phi_s[i].abs().max(1.0),
                "({i}, {j}): {} against {}",
                all[j * n + i],
                phi_s[i]
            );
        }
    }
    assert!(largest > 1e-3, "a response to compare: {largest}");
}
