//! Reported studies (figures without a reference to test against, so an example rather than a
//! test): the Shima composite wall under uniform and local pressure with full integration vs
//! B-bar, and what makes the FE Duncan-Zhang wall differ from the finite-difference membrane
//! under a non-uniform load (docs/validation/structure.md sections 3 and 4).
//! Run: `cargo run --release -p structure --example studies`

use structure::*;

fn w_axis_static(mesh: Mesh, mats: Vec<Material>, integ: Integration) -> f64 {
    w_axis_static_p(mesh, mats, integ, |_| 1.0)
}

fn w_axis_static_p(
    mesh: Mesh,
    mats: Vec<Material>,
    integ: Integration,
    p: impl Fn(f64) -> f64,
) -> f64 {
    let m = FeModel::new(
        mesh,
        mats,
        FeParams {
            integration: integ,
            ..Default::default()
        },
    )
    .unwrap();
    let (r, _) = m.interface_nodes();
    let pv: Vec<f64> = r.iter().map(|&r| p(r)).collect();
    let u = m.static_response(&pv).unwrap();
    -m.nodal_displacement(&u)[0][1]
}

fn shima_wall_local_load_full_vs_bbar() {
    println!(
        "FIG shima local | t_r | w(0) Full | w(0) BBar | BBar/Full | (static, p = exp(-r^2)) |"
    );
    for t_r in [0.086, 0.286, 1.0, 1.43] {
        let (mesh, mats) = shima_wall(t_r).unwrap();
        let g = |r: f64| (-r * r).exp();
        let wf = w_axis_static_p(mesh.clone(), mats.clone(), Integration::Full, g);
        let wb = w_axis_static_p(mesh, mats, Integration::BBar, g);
        println!(
            "FIG shima local | {t_r} | {wf:.5} | {wb:.5} | {:.4} |",
            wb / wf
        );
    }
}

fn shima_wall_static_compliance_full_vs_bbar() {
    println!("FIG shima | t_r | w(0) Full | w(0) BBar | BBar/Full | uniaxial series sum t/E | constrained series sum t/M |");
    for t_r in [0.086, 0.286, 1.0, 1.43] {
        let (mesh, mats) = shima_wall(t_r).unwrap();
        let wf = w_axis_static(mesh.clone(), mats.clone(), Integration::Full);
        let wb = w_axis_static(mesh, mats.clone(), Integration::BBar);
        let ts = [t_r, 5.714];
        let uni: f64 = (0..2).map(|k| ts[k] / mats[k].e).sum();
        let con: f64 = (0..2)
            .map(|k| ts[k] / (mats[k].lambda() + 2.0 * mats[k].mu()))
            .sum();
        println!(
            "FIG shima | {t_r} | {wf:.5} | {wb:.5} | {:.4} | {uni:.5} | {con:.5} |",
            wb / wf
        );
        // B-bar removes locking, so it is never stiffer than full integration
        assert!(wb >= wf * 0.999, "t_r {t_r}: B-bar {wb} vs Full {wf}");
    }
}

fn dz_gaussian_difference(ratio: f64, nu_b: f64, edge: EdgeCondition) -> f64 {
    let par = DzWallParams {
        membrane_stiffness_ratio: ratio,
        ..Default::default()
    };
    let mut layers = par.layers().unwrap();
    layers[1].material.nu = nu_b;
    let (mesh, mats) = layered_wall(par.radius, par.n_radial, &layers, edge).unwrap();
    let mut fe = FeModel::new(mesh, mats, FeParams::default()).unwrap();
    let mut mem = MembraneModel::new(MembraneParams {
        stiffness_per_area: par.series_stiffness().unwrap(),
        ..Default::default()
    })
    .unwrap();
    let mut sf = fe.initial_state(1.0).unwrap();
    let mut sm = mem.initial_state(1.0).unwrap();
    let nw = fe.n_interface();
    let (r, _) = fe.interface_nodes();
    let p: Vec<f64> = r.iter().map(|&r| 1.0 + (-r * r).exp()).collect();
    let mut a0 = vec![0.0; nw];
    fe.normal_displacement(&sf, &mut a0);
    let (mut a, mut b) = (vec![0.0; nw], vec![0.0; nw]);
    let (mut diff, mut peak): (f64, f64) = (0.0, 0.0);
    for _ in 0..1257 {
        fe.step(&mut sf, 0.01, &p, &p).unwrap();
        mem.step(&mut sm, 0.01, &p, &p).unwrap();
        fe.normal_displacement(&sf, &mut a);
        mem.normal_displacement(&sm, &mut b);
        diff = diff.max((a[0] - a0[0] - b[0]).abs());
        peak = peak.max(b[0].abs());
    }
    diff / peak
}

fn dz_wall_lateral_coupling_study() {
    println!("FIG dz coupling | E_m ratio | backing nu | edge | max |w_FE - w_mem| / peak at r=0, load exp(-r^2), t in [0, 4 pi] |");
    for (ratio, nu_b, edge) in [
        (1000.0, 0.0, EdgeCondition::VerticalFixed),
        (100.0, 0.0, EdgeCondition::VerticalFixed),
        (10.0, 0.0, EdgeCondition::VerticalFixed),
        (1000.0, 0.0, EdgeCondition::Free),
        (10.0, 0.0, EdgeCondition::Free),
    ] {
        let d = dz_gaussian_difference(ratio, nu_b, edge);
        println!(
            "FIG dz coupling | {ratio} | {nu_b} | {edge:?} | {:.3}% |",
            100.0 * d
        );
    }
}

fn main() {
    shima_wall_static_compliance_full_vs_bbar();
    shima_wall_local_load_full_vs_bbar();
    dz_wall_lateral_coupling_study();
}
