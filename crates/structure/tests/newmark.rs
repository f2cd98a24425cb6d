//! Time integration: energy conservation, order of accuracy, generalised-alpha dissipation, the
//! factor cache and state serialisation.
//! Run: `cargo test -p structure --test newmark -- --nocapture`

mod common;
use common::*;
use structure::*;

fn shima(integrator: IntegratorParams) -> FeModel {
    let (m, mats) = shima_wall(1.0).unwrap();
    FeModel::new(
        m,
        mats,
        FeParams {
            integration: Integration::BBar,
            integrator,
        },
    )
    .unwrap()
}

/// Consistent initial acceleration for zero load: a = -M^{-1} K u.
fn accel_for(model: &FeModel, u: &[f64]) -> Vec<f64> {
    let mut a = vec![0.0; u.len()];
    model.stiffness().matvec(u, &mut a);
    a.iter_mut().for_each(|x| *x = -*x);
    let mut mf = model.mass().clone();
    mf.factor_ldlt(true, "mass").unwrap();
    mf.solve_in_place(&mut a);
    a
}

/// An FE model of `mesh` with the time scheme `scheme` (a cache of 4 factors), full integration.
fn fe_with(mesh: Mesh, mats: Vec<Material>, scheme: TimeScheme) -> FeModel {
    FeModel::new(
        mesh,
        mats,
        FeParams {
            integrator: IntegratorParams {
                scheme,
                cache_size: 4,
            },
            ..Default::default()
        },
    )
    .unwrap()
}

/// The state at t = 0 displaced by `u0`, at rest, with its consistent acceleration (zero load).
fn released_from(model: &FeModel, u0: Vec<f64>) -> StructureState {
    let a0 = accel_for(model, &u0);
    let n = u0.len();
    StructureState {
        t: 0.0,
        u: u0,
        v: vec![0.0; n],
        a: a0,
    }
}

/// The observed orders between successive errors of a halving step, and the errors and the
/// orders as text for the FIG lines.
fn observed_orders(errs: &[f64]) -> (Vec<f64>, String, String) {
    let orders: Vec<f64> = errs.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
    let es: Vec<String> = errs.iter().map(|e| format!("{e:.3e}")).collect();
    let os: Vec<String> = orders.iter().map(|o| format!("{o:.3}")).collect();
    (orders, es.join(", "), os.join(", "))
}

#[test]
fn average_acceleration_conserves_energy_with_variable_step() {
    let mut model = shima(IntegratorParams::default());
    let nw = model.n_interface();
    let (r, _) = model.interface_nodes();
    let p: Vec<f64> = r.iter().map(|r| (-r * r).exp()).collect();
    let u0 = model.static_response(&p).unwrap();
    let mut st = released_from(&model, u0);
    let zero = vec![0.0; nw];
    let e0 = total_energy(&model, &st);
    let mut worst_step: f64 = 0.0;
    let mut prev = e0;
    let dts = [0.05, 0.013, 0.2, 0.05, 0.7];
    for k in 0..500 {
        model
            .step(&mut st, dts[k % dts.len()], &zero, &zero)
            .unwrap();
        let e = total_energy(&model, &st);
        worst_step = worst_step.max(((e - prev) / e0).abs());
        prev = e;
    }
    let drift = (prev - e0) / e0;
    println!("FIG energy avg-accel Shima wall, 500 variable steps: worst per-step relative change {worst_step:.3e}, total drift {drift:.3e}");
    assert!(worst_step < 1e-12 && drift.abs() < 1e-11);
}

/// w(r = 0) at t = 2 of the DZ wall under p - p_inf = sin(3t) exp(-r^2), from rest.
fn dz_response(scheme: TimeScheme, dt: f64) -> f64 {
    let steps = (2.0 / dt).round() as usize;
    dz_response_steps(scheme, &vec![dt; steps])
}

/// Same with an explicit step sequence.
fn dz_response_steps(scheme: TimeScheme, dts: &[f64]) -> f64 {
    let (mesh, mats) = DzWallParams::default().mesh().unwrap();
    let mut m = fe_with(mesh, mats, scheme);
    let nw = m.n_interface();
    let (r, _) = m.interface_nodes();
    let shape: Vec<f64> = r.iter().map(|r| (-r * r).exp()).collect();
    let mut st = m.initial_state(1.0).unwrap();
    let mut un0 = vec![0.0; nw];
    m.normal_displacement(&st, &mut un0);
    let mut p0 = vec![1.0; nw];
    let mut p1 = vec![1.0; nw];
    let mut t1 = 0.0;
    for &dt in dts {
        t1 += dt;
        for j in 0..nw {
            p1[j] = 1.0 + (3.0 * t1).sin() * shape[j];
        }
        m.step(&mut st, dt, &p0, &p1).unwrap();
        p0.copy_from_slice(&p1);
    }
    let mut un = vec![0.0; nw];
    m.normal_displacement(&st, &mut un);
    un[0] - un0[0]
}

#[test]
fn second_order_convergence_in_time() {
    for (name, scheme) in [
        ("Newmark avg", TimeScheme::default()),
        (
            "gen-alpha rho 0.8",
            TimeScheme::GeneralizedAlpha { rho_inf: 0.8 },
        ),
    ] {
        let reference = dz_response(scheme, 0.1 / 128.0);
        let dts = [0.1, 0.05, 0.025, 0.0125];
        let errs: Vec<f64> = dts
            .iter()
            .map(|&dt| (dz_response(scheme, dt) - reference).abs())
            .collect();
        let (orders, es, os) = observed_orders(&errs);
        println!(
            "FIG convergence {name}: w(0, t=2) errors for dt = {dts:?}: [{es}]; observed orders [{os}]"
        );
        for o in &orders {
            assert!((o - 2.0).abs() < 0.2, "{name}: {o}");
        }
    }
}

/// Spectral radius of a 3 x 3 matrix: lim ||A^k||^(1/k) by repeated squaring (k = 2^20).
fn spectral_radius(a: [[f64; 3]; 3]) -> f64 {
    let mul = |x: &[[f64; 3]; 3], y: &[[f64; 3]; 3]| {
        let mut z = [[0.0; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                z[i][j] = (0..3).map(|k| x[i][k] * y[k][j]).sum();
            }
        }
        z
    };
    let norm = |x: &[[f64; 3]; 3]| x.iter().flatten().fold(0.0_f64, |m, v| m.max(v.abs()));
    let mut m = a;
    let mut log = 0.0;
    let mut k = 1.0;
    for _ in 0..20 {
        m = mul(&m, &m);
        k *= 2.0;
        log *= 2.0;
        let n = norm(&m);
        if n == 0.0 {
            return 0.0;
        }
        m.iter_mut().flatten().for_each(|v| *v /= n);
        log += n.ln();
    }
    (log / k).exp()
}

#[test]
fn second_order_convergence_with_variable_steps() {
    // repeating pattern h * (1, 0.5, 1.5), 3 distinct step sizes (all served from the cache)
    let scheme = TimeScheme::default();
    let reference = dz_response(scheme, 0.1 / 128.0);
    let mut errs = Vec::new();
    for n in [10usize, 20, 40, 80] {
        let h = 2.0 / (3.0 * n as f64);
        let dts: Vec<f64> = (0..3 * n).map(|k| h * [1.0, 0.5, 1.5][k % 3]).collect();
        errs.push((dz_response_steps(scheme, &dts) - reference).abs());
    }
    let (orders, es, os) = observed_orders(&errs);
    println!("FIG convergence Newmark avg, variable steps h (1, 0.5, 1.5), h = 2/(3n), n = 10, 20, 40, 80: errors [{es}]; orders [{os}]");
    for o in &orders {
        assert!((o - 2.0).abs() < 0.2, "{o}");
    }
}

#[test]
fn generalized_alpha_spectral_radius_on_oscillators() {
    // membrane with T = 0: independent oscillators with omega = sqrt(K/m) = 1
    println!("FIG spectral radius | scheme | omega dt = 0.1 | omega dt = 1 | omega dt = 100 | omega dt = 1e4 |");
    // (name, scheme, the spectral radius it must reach at infinite frequency)
    let gen_alpha = [1.0, 0.8, 0.5, 0.0].map(|rho_inf| {
        (
            format!("gen-alpha rho_inf {rho_inf}"),
            TimeScheme::GeneralizedAlpha { rho_inf },
            rho_inf,
        )
    });
    let newmark = ("Newmark avg".to_string(), TimeScheme::default(), 1.0);
    for (name, scheme, rho) in std::iter::once(newmark).chain(gen_alpha) {
        let mut radii = Vec::new();
        for wdt in [0.1, 1.0, 100.0, 1e4] {
            // amplification matrix of one step on (u, v, a): the T = 0 membrane's nodes are
            // independent oscillators, so node k carries unit vector k as its initial state
            let mut m = MembraneModel::new(MembraneParams {
                integrator: IntegratorParams {
                    scheme,
                    cache_size: 4,
                },
                ..Default::default()
            })
            .unwrap();
            let mut st = m.initial_state(0.0).unwrap();
            st.u[0] = 1.0;
            st.v[1] = 1.0;
            st.a[2] = 1.0;
            let p = vec![0.0; m.n_interface()];
            m.step(&mut st, wdt, &p, &p).unwrap();
            let amp = [
                [st.u[0], st.u[1], st.u[2]],
                [st.v[0], st.v[1], st.v[2]],
                [st.a[0], st.a[1], st.a[2]],
            ];
            radii.push(spectral_radius(amp));
        }
        println!(
            "FIG spectral radius | {name} | {:.6} | {:.6} | {:.6} | {:.6} |",
            radii[0], radii[1], radii[2], radii[3]
        );
        // omega dt = 1e4 stands for the infinite-frequency limit
        assert!((radii[3] - rho).abs() < 0.02, "{name}: {}", radii[3]);
        assert!(
            radii[0] > 0.999,
            "{name} low-frequency damping too large: {}",
            radii[0]
        );
    }
}

#[test]
fn generalized_alpha_damps_high_modes_of_the_sphere() {
    // sphere: high-mode start (node-to-node zigzag) vs the breathing shape, 50 steps of T_breathing / 20
    let dt = 1.0 / (2.43 * 20.0);
    let mut out = Vec::new();
    for scheme in [
        TimeScheme::default(),
        TimeScheme::GeneralizedAlpha { rho_inf: 0.5 },
    ] {
        for zigzag in [true, false] {
            let mesh = spherical_shell(4.0, 0.075, 60, 1).unwrap();
            let mats = vec![Material::new(7.8, 1e4, 0.3).unwrap()];
            let mut m = fe_with(mesh, mats, scheme);
            let u0 = if zigzag {
                let mut u = vec![0.0; m.n_eq()];
                for v in 0..m.mesh().n_nodes() {
                    if let Some(e) = m.eq_of(v, 1) {
                        u[e] = if (v % 2) == 0 { 1e-3 } else { -1e-3 };
                    }
                }
                u
            } else {
                m.initial_state(1.0).unwrap().u
            };
            let mut st = released_from(&m, u0);
            let p = vec![0.0; m.n_interface()];
            let e0 = total_energy(&m, &st);
            for _ in 0..50 {
                m.step(&mut st, dt, &p, &p).unwrap();
            }
            out.push(total_energy(&m, &st) / e0);
        }
    }
    println!(
        "FIG sphere energy after 50 steps (dt = T_breathing/20): Newmark avg zigzag {:.6} breathing {:.6}; gen-alpha 0.5 zigzag {:.3e} breathing {:.6}",
        out[0], out[1], out[2], out[3]
    );
    assert!((out[0] - 1.0).abs() < 1e-10 && (out[1] - 1.0).abs() < 1e-10);
    assert!(out[2] < 1e-3);
    assert!(out[3] > 0.9);
}

#[test]
fn factor_cache_reuses_recent_steps_and_is_exact() {
    let mut cached = shima(IntegratorParams::default());
    let mut single = shima(IntegratorParams {
        cache_size: 1,
        ..Default::default()
    });
    let nw = cached.n_interface();
    let mut s1 = cached.initial_state(1.0).unwrap();
    let mut s2 = single.initial_state(1.0).unwrap();
    let p: Vec<f64> = (0..nw)
        .map(|j| 1.0 + 0.1 * (j as f64 * 0.3).cos())
        .collect();
    let seq = [0.1, 0.2, 0.1, 0.2, 0.3, 0.4, 0.5, 0.1, 0.5];
    for &dt in &seq {
        cached.step(&mut s1, dt, &p, &p).unwrap();
        single.step(&mut s2, dt, &p, &p).unwrap();
    }
    // LRU of 4: 0.1 0.2 (hits) 0.3 0.4 -> full; 0.5 evicts 0.1; 0.1 evicts 0.2; 0.5 hit
    assert_eq!(cached.integrator_stats().factorisations, 6);
    assert_eq!(single.integrator_stats().factorisations, 9);
    assert_eq!(
        s1, s2,
        "cached and refactored results must be bit-identical"
    );
}

#[test]
fn state_bytes_roundtrip_continues_identically() {
    let mut a = shima(IntegratorParams::default());
    let nw = a.n_interface();
    let p = vec![1.05; nw];
    let mut s = a.initial_state(1.0).unwrap();
    for _ in 0..5 {
        a.step(&mut s, 0.1, &p, &p).unwrap();
    }
    let mut s2 = StructureState::from_bytes(&s.to_bytes()).unwrap();
    for _ in 0..5 {
        a.step(&mut s, 0.1, &p, &p).unwrap();
    }
    for _ in 0..5 {
        a.step(&mut s2, 0.1, &p, &p).unwrap();
    }
    assert_eq!(s, s2);
}
