//! Finite-difference membrane against closed forms.
//! Run: `cargo test -p structure --test membrane -- --nocapture`

use structure::*;

/// Modified Bessel I0 by its power series (fine for the arguments used here, < 20).
fn i0(x: f64) -> f64 {
    let mut term = 1.0;
    let mut sum = 1.0;
    for k in 1..200 {
        term *= (x / 2.0) * (x / 2.0) / (k as f64 * k as f64);
        sum += term;
        if term < 1e-17 * sum {
            break;
        }
    }
    sum
}

#[test]
fn tension_only_static_is_exact_for_the_quadratic() {
    let par = MembraneParams {
        stiffness_per_area: 0.0,
        tension: 0.7,
        ..Default::default()
    };
    let mut m = MembraneModel::new(par).unwrap();
    m.initial_state(1.0).unwrap();
    let nw = m.n_interface();
    let w = m.static_response(&vec![1.5; nw]).unwrap();
    let (r, _) = m.interface_nodes();
    let rm = par.radius;
    let worst = (0..nw - 1)
        .map(|i| (w[i] + 0.5 * (rm * rm - r[i] * r[i]) / (4.0 * 0.7)).abs())
        .fold(0.0, f64::max);
    println!("FIG membrane T only, uniform dp: max error vs -dp (R^2 - r^2)/(4T) = {worst:.3e} (w(0) = {:.6})", w[0]);
    assert!(worst < 1e-12);
}

#[test]
fn spring_and_tension_static_converges_second_order() {
    // w = -(dp/K) (1 - I0(l r)/I0(l R)), l = sqrt(K/T)
    let (k, t, dp): (f64, f64, f64) = (2.0, 0.5, 1.0);
    let l = (k / t).sqrt();
    let mut errs = Vec::new();
    for n in [10, 20, 40, 80] {
        let par = MembraneParams {
            n,
            stiffness_per_area: k,
            tension: t,
            ..Default::default()
        };
        let mut m = MembraneModel::new(par).unwrap();
        m.initial_state(0.0).unwrap();
        let nw = m.n_interface();
        let w = m.static_response(&vec![dp; nw]).unwrap();
        let (r, _) = m.interface_nodes();
        let exact = |r: f64| -(dp / k) * (1.0 - i0(l * r) / i0(l * 2.5));
        errs.push(
            (0..nw - 1)
                .map(|i| (w[i] - exact(r[i])).abs())
                .fold(0.0, f64::max),
        );
    }
    let orders: Vec<f64> = errs.windows(2).map(|e| (e[0] / e[1]).log2()).collect();
    println!(
        "FIG membrane K = 2, T = 0.5: max errors n = 10, 20, 40, 80: {errs:?}; orders {orders:?}"
    );
    for o in orders {
        assert!((o - 2.0).abs() < 0.2);
    }
}

#[test]
fn swappable_through_the_trait() {
    let (mesh, mats) = DzWallParams::default().mesh().unwrap();
    let models: Vec<Box<dyn StructureSolver>> = vec![
        Box::new(FeModel::new(mesh, mats, FeParams::default()).unwrap()),
        Box::new(MembraneModel::new(MembraneParams::default()).unwrap()),
    ];
    for mut m in models {
        let n = m.n_interface();
        assert_eq!(n, 21);
        let mut st = m.initial_state(1.0).unwrap();
        let p = vec![1.1; n];
        m.step(&mut st, 0.01, &p, &p).unwrap();
        let mut vn = vec![0.0; n];
        m.normal_velocity(&st, &mut vn);
        // pressure above ambient pushes the wall down: vn < 0 on the axis
        assert!(vn[0] < 0.0);
        assert!(m.dt_next(&st).is_none());
        assert!(m
            .interface_mass_per_area()
            .iter()
            .all(|&x| x > 1.99 && x < 2.01));
    }
}
