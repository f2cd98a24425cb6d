use super::*;
use crate::StructureSolver;
use adapter::Responses;
use fmi2_slave::{Model, NullLog};

fn scene(name: &str) -> scene::Scene {
    let path = format!("{}/../../scenes/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    scene::load(path).unwrap()
}

#[test]
fn the_solver_is_built_once_unless_a_parameter_changes() {
    let sc = scene("shima_composite");
    let b0 = solver_builds();
    let (desc, mut m) = from_scene::<FeKind>(&sc).unwrap();
    assert_eq!(
        solver_builds() - b0,
        1,
        "describe and instantiate build once"
    );
    m.exit_initialization_mode(&NullLog).unwrap();
    m.do_step(0.0, 1e-3, &NullLog).unwrap();
    assert_eq!(solver_builds() - b0, 1, "initialisation reuses the solver");
    let dt_next = 1000 + StructureOutput::DtNext.index() as u32;
    assert_eq!(
        m.get_real(dt_next).unwrap(),
        0.0,
        "dt_next is documented as always 0"
    );
    let (_, mut m2) = from_scene::<FeKind>(&sc).unwrap();
    let vr = desc
        .variables
        .iter()
        .find(|v| v.name.ends_with(".density"))
        .unwrap()
        .vr;
    m2.set_real(vr, 2.0 * m2.get_real(vr).unwrap()).unwrap();
    m2.exit_initialization_mode(&NullLog).unwrap();
    assert_eq!(solver_builds() - b0, 3, "a changed parameter rebuilds");
}

#[test]
fn states_of_another_model_or_corrupted_ones_are_refused() {
    let (_, mut m) = from_scene::<MembraneKind>(&scene("membrane_dz")).unwrap();
    m.exit_initialization_mode(&NullLog).unwrap();
    m.do_step(0.0, 1e-3, &NullLog).unwrap();
    let b = MembraneFmu::serialize_state(&m.get_state());
    let back = MembraneFmu::deserialize_state(&b).unwrap();
    assert_eq!(MembraneFmu::serialize_state(&back), b);
    let e = FeStructureFmu::deserialize_state(&b).unwrap_err();
    assert!(e.message.contains("bubble_membrane"), "{e}");
    let mut bad = b.clone();
    *bad.last_mut().unwrap() ^= 4;
    assert!(MembraneFmu::deserialize_state(&bad).is_err());
}

#[test]
fn a_state_of_another_shape_is_refused_not_a_panic() {
    let (_, mut fe) = from_scene::<FeKind>(&scene("membrane_dz")).unwrap();
    fe.exit_initialization_mode(&NullLog).unwrap();
    fe.do_step(0.0, 1e-3, &NullLog).unwrap();
    let (_, mut mem) = from_scene::<MembraneKind>(&scene("membrane_dz")).unwrap();
    mem.exit_initialization_mode(&NullLog).unwrap();
    // The same state type, another model: other parameters and degrees of freedom.
    let e = mem.restore_state(&fe.get_state()).unwrap_err();
    assert!(e.message.contains("does not fit"), "{e}");
    mem.do_step(0.0, 1e-3, &NullLog).unwrap();
    let (_, mut sphere) = from_scene::<FeKind>(&scene("compliant_sphere")).unwrap();
    sphere.exit_initialization_mode(&NullLog).unwrap();
    let e = sphere.restore_state(&fe.get_state()).unwrap_err();
    assert!(e.message.contains("does not fit"), "{e}");
    // A fresh instance learns the degrees of freedom from its own preload before accepting.
    let (_, mut fresh) = from_scene::<FeKind>(&scene("compliant_sphere")).unwrap();
    assert!(fresh.restore_state(&fe.get_state()).is_err());
    let (_, mut fresh) = from_scene::<FeKind>(&scene("membrane_dz")).unwrap();
    fresh.restore_state(&fe.get_state()).unwrap();
    let (mut a, mut b) = (fe, fresh);
    a.do_step(1e-3, 1e-3, &NullLog).unwrap();
    b.do_step(1e-3, 1e-3, &NullLog).unwrap();
    let (sa, sb) = (a.get_state(), b.get_state());
    assert_eq!(
        FeStructureFmu::serialize_state(&sa),
        FeStructureFmu::serialize_state(&sb)
    );
}

/// The whole-field outputs of the FE structure: `u_r`, `u_z` of every node agree with the
/// normal displacement `un` on the wetted nodes, and after the static preload `von_mises[e]`
/// of the thin sphere (R = 4, t = 0.075, p_inf = 1) is Lame's `|s_theta - s_r| =
/// (3/2) p b^3 a^3 / (r^3 (b^3 - a^3))` at the mid-surface in every element, within 3 %.
#[test]
fn displacement_and_von_mises_outputs_of_the_preloaded_sphere() {
    let sc = scene("compliant_sphere");
    let (desc, mut m) = from_scene::<FeKind>(&sc).unwrap();
    m.exit_initialization_mode(&NullLog).unwrap();
    let vr = |name: &str| desc.variables.iter().find(|v| v.name == name).unwrap().vr;
    let cfg = StructureConfig::<FeKind>::new(&sc).unwrap();
    let mesh = cfg.mesh().unwrap();
    let (n, ne) = (mesh.n_nodes(), mesh.elements.len());
    assert!(desc
        .variables
        .iter()
        .all(|v| v.name != format!("u_r[{}]", n + 1)));
    let (b, t) = (4.0f64, 0.075);
    let a = b - t;
    let rm = b - 0.5 * t;
    let lame = 1.5 * b.powi(3) * a.powi(3) / (rm.powi(3) * (b.powi(3) - a.powi(3)));
    for e in 1..=ne {
        let s = m.get_real(vr(&format!("von_mises[{e}]"))).unwrap();
        assert!(
            (s - lame).abs() < 0.03 * lame,
            "element {e}: {s} vs Lame {lame}"
        );
    }
    for (i, &v) in mesh.wetted.iter().enumerate() {
        let ur = m.get_real(vr(&format!("u_r[{}]", v + 1))).unwrap();
        let uz = m.get_real(vr(&format!("u_z[{}]", v + 1))).unwrap();
        let un = m.get_real(vr(&format!("un[{}]", i + 1))).unwrap();
        // the outward normal of the sphere about (0, -4)
        let (nr, nz) = (mesh.r[v] / b, (mesh.z[v] + b) / b);
        assert!((ur * nr + uz * nz - un).abs() < 1e-9 * un.abs(), "node {i}");
    }
    // the membrane has none of them
    let (desc, _) = from_scene::<MembraneKind>(&scene("membrane_dz")).unwrap();
    assert!(desc
        .variables
        .iter()
        .all(|v| !v.name.starts_with("von_mises")));
    let membrane = StructureConfig::<MembraneKind>::new(&scene("membrane_dz")).unwrap();
    assert_eq!(membrane.mesh(), None);
    assert!(StructureConfig::<FeKind>::new(&scene("rigid_wall")).is_err());
}

/// dvn/dp through the model interface (fmi2GetDirectionalDerivative's body) against central
/// differences of the same step from the saved start state, for both structure kinds, and the
/// refusals: before any step, after a restore, of another variable.
#[test]
fn the_directional_derivative_of_vn_matches_differences_of_a_step() {
    fn check<M: Model>(desc: &fmi2_slave::ModelDescription, mut m: M) {
        assert!(desc.provides_directional_derivative);
        m.set_boolean(fmi2_slave::STEP_JACOBIAN_VR, true).unwrap();
        let vrs = |base: &str| -> Vec<u32> {
            desc.variables
                .iter()
                .filter(|v| v.name.starts_with(&format!("{base}[")))
                .map(|v| v.vr)
                .collect()
        };
        let (p, vn) = (vrs("p"), vrs("vn"));
        let n = p.len();
        m.exit_initialization_mode(&NullLog).unwrap();
        let mut dz = vec![0.0; n];
        let seed = vec![1.0; n];
        assert!(m.directional_derivative(&vn, &p, &seed, &mut dz).is_err());
        let p0 = m.get_real(p[0]).unwrap();
        let h = 1e-3;
        let load = |m: &mut M, extra: &[f64]| {
            for (i, &r) in p.iter().enumerate() {
                let x = p0 * (1.0 + 0.3 * (i as f64 / n as f64)) + extra[i];
                m.set_real(r, x).unwrap();
            }
        };
        load(&mut m, &vec![0.0; n]);
        m.do_step(0.0, h, &NullLog).unwrap();
        let start = m.get_state();
        load(&mut m, &vec![0.0; n]);
        m.do_step(h, h, &NullLog).unwrap();
        let seed: Vec<f64> = (0..n).map(|i| ((i * 7 % 5) as f64 - 2.0) * 0.1).collect();
        m.directional_derivative(&vn, &p, &seed, &mut dz).unwrap();
        let eps = 1e-3 * p0;
        let mut ends = [vec![0.0; n], vec![0.0; n]];
        for (k, sign) in [1.0, -1.0].into_iter().enumerate() {
            m.restore_state(&start).unwrap();
            let extra: Vec<f64> = seed.iter().map(|s| sign * eps * s).collect();
            load(&mut m, &extra);
            m.do_step(h, h, &NullLog).unwrap();
            for (i, &r) in vn.iter().enumerate() {
                ends[k][i] = m.get_real(r).unwrap();
            }
        }
        let largest = dz.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        assert!(largest > 0.0);
        for i in 0..n {
            let fd = (ends[0][i] - ends[1][i]) / (2.0 * eps);
            // linear: differences agree to round-off of the state over eps
            assert!(
                (fd - dz[i]).abs() <= 1e-7 * largest,
                "vn[{i}]: {fd:e} against {:e}",
                dz[i]
            );
        }
        // after a restore there is no step to linearise; p has no derivative here
        m.restore_state(&start).unwrap();
        assert!(m.directional_derivative(&vn, &p, &seed, &mut dz).is_err());
        m.do_step(h, h, &NullLog).unwrap();
        assert!(m
            .directional_derivative(&p[..1], &p, &seed, &mut dz[..1])
            .is_err());
        assert!(m.directional_derivative(&vn, &vn, &seed, &mut dz).is_err());
    }
    let (desc, fe) = from_scene::<FeKind>(&scene("compliant_sphere")).unwrap();
    check(&desc, fe);
    let (desc, mem) = from_scene::<MembraneKind>(&scene("membrane_dz")).unwrap();
    check(&desc, mem);
}

/// The response matrix of a step size (`Responses` in adapter.rs): made at the request after
/// the first `Responses::SOLVES` at one size, each column the bits of its own solve, then answering every request at that size as its solve does (a unit
/// seed to the bit, a seed of several knowns to round-off, any subset and order of unknowns);
/// another size is solved; a rebuilt solver (a state with other parameters) drops the matrices.
#[test]
fn the_response_matrix_of_a_step_size_answers_as_its_solves() {
    fn column<M: Model>(m: &mut M, vn: &[u32], p: &[u32], j: usize) -> Vec<f64> {
        let mut dz = vec![0.0; vn.len()];
        m.directional_derivative(vn, &p[j..j + 1], &[1.0], &mut dz)
            .unwrap();
        dz
    }
    let sc = scene("compliant_sphere");
    let (desc, mut m) = from_scene::<FeKind>(&sc).unwrap();
    let vrs = |base: &str| -> Vec<u32> {
        desc.variables
            .iter()
            .filter(|v| v.name.starts_with(&format!("{base}[")))
            .map(|v| v.vr)
            .collect()
    };
    let (p, vn) = (vrs("p"), vrs("vn"));
    let n = p.len();
    let density = desc
        .variables
        .iter()
        .find(|v| v.name.ends_with(".density"))
        .unwrap()
        .vr;
    let (_, mut m2) = from_scene::<FeKind>(&sc).unwrap();
    m2.set_real(density, 2.0 * m2.get_real(density).unwrap())
        .unwrap();
    let (_, mut fresh) = from_scene::<FeKind>(&sc).unwrap();
    for m in [&mut m, &mut m2, &mut fresh] {
        m.set_boolean(fmi2_slave::STEP_JACOBIAN_VR, true).unwrap();
        m.exit_initialization_mode(&NullLog).unwrap();
    }
    let (h, h2) = (1e-2, 3.7e-3);
    // the solver's matrix of all unit loads at once: each column the bits of its own solve
    let cfg = StructureConfig::<FeKind>::new(&sc).unwrap();
    let Solver::Fe(mut fe) = cfg.build(&cfg.start).unwrap() else {
        panic!("a finite-element structure")
    };
    fe.initial_state(cfg.start.p_inf).unwrap();
    let mut all = vec![0.0; n * n];
    fe.velocity_response_matrix(h, &mut all).unwrap();
    let mut solved = vec![vec![0.0; n]; n];
    let mut e = vec![0.0; n];
    for (j, s) in solved.iter_mut().enumerate() {
        e[j] = 1.0;
        fe.velocity_response(h, &e, s).unwrap();
        e[j] = 0.0;
        assert_eq!(s[..], all[j * n..(j + 1) * n], "column {j} of the matrix");
    }
    let start = m.get_state();
    m.do_step(0.0, h, &NullLog).unwrap();
    let c0 = response_counts();
    for (j, s) in solved.iter().enumerate().take(Responses::SOLVES) {
        assert_eq!(&column(&mut m, &vn, &p, j), s, "column {j} solved");
    }
    assert_eq!(
        response_counts(),
        c0,
        "the first requests: solved, no matrix"
    );
    for (j, s) in solved.iter().enumerate() {
        assert_eq!(&column(&mut m, &vn, &p, j), s, "column {j} from the matrix");
    }
    assert_eq!(
        response_counts(),
        (c0.0 + 1, c0.1 + n),
        "one matrix, n answers"
    );
    // a seed of several knowns, a subset of the unknowns in another order: the sum of the
    // columns, as the solve of the summed load (a fresh instance, which solves) to round-off
    let seed: Vec<f64> = (0..n).map(|i| ((i * 7 % 5) as f64 - 2.0) * 0.1).collect();
    let mut dz = vec![0.0; n];
    m.directional_derivative(&vn, &p, &seed, &mut dz).unwrap();
    let picked = [40, 3, 17, 3];
    let unknowns: Vec<u32> = picked.iter().map(|&i| vn[i]).collect();
    let mut dz_some = [0.0; 4];
    m.directional_derivative(&unknowns, &p, &seed, &mut dz_some)
        .unwrap();
    assert_eq!(response_counts(), (c0.0 + 1, c0.1 + n + 2));
    fresh.do_step(0.0, h, &NullLog).unwrap();
    let mut once = vec![0.0; n];
    fresh
        .directional_derivative(&vn, &p, &seed, &mut once)
        .unwrap();
    let largest = once.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    assert!(largest > 0.0);
    for i in 0..n {
        assert!(
            (dz[i] - once[i]).abs() <= 1e-13 * largest,
            "vn[{i}]: {:e} from the matrix, {:e} solved",
            dz[i],
            once[i]
        );
    }
    for (k, &i) in picked.iter().enumerate() {
        assert_eq!(dz_some[k], dz[i], "unknown {k} (vn[{i}])");
    }
    // another step size is solved (n more requests at it would make its own matrix) ...
    m.restore_state(&start).unwrap();
    m.do_step(0.0, h2, &NullLog).unwrap();
    let other = column(&mut m, &vn, &p, 5);
    assert_eq!(response_counts(), (c0.0 + 1, c0.1 + n + 2));
    assert_ne!(other, solved[5], "the response depends on the step size");
    // ... and the first size's matrix is kept across the restore (the response does not
    // depend on the state)
    m.restore_state(&start).unwrap();
    m.do_step(0.0, h, &NullLog).unwrap();
    assert_eq!(column(&mut m, &vn, &p, 5), solved[5]);
    assert_eq!(response_counts(), (c0.0 + 1, c0.1 + n + 3));
    // a state with other parameters rebuilds the solver: its responses, not the old matrix
    let doubled = m2.get_state();
    m.restore_state(&doubled).unwrap();
    m.do_step(0.0, h, &NullLog).unwrap();
    m2.do_step(0.0, h, &NullLog).unwrap();
    let rebuilt = column(&mut m, &vn, &p, 5);
    assert_eq!(
        response_counts(),
        (c0.0 + 1, c0.1 + n + 3),
        "solved, not from the matrix"
    );
    assert_eq!(
        rebuilt,
        column(&mut m2, &vn, &p, 5),
        "the doubled density's response"
    );
    assert_ne!(rebuilt, solved[5]);
}

/// A host that is not our master skips the scene's checks: parameters set through fmi2SetReal
/// pass the same rules as the scene's (the numerics' validate functions and the ranges relative to
/// rho_f and p_inf), at fmi2ExitInitializationMode, with the parameter and its range named.
#[test]
fn parameters_outside_the_scene_rules_are_refused_at_initialisation() {
    let sc = scene("compliant_sphere");
    let (desc, _) = from_scene::<FeKind>(&sc).unwrap();
    let vr = |name: &str| desc.variables.iter().find(|v| v.name == name).unwrap().vr;
    let density = desc
        .variables
        .iter()
        .find(|v| v.name.ends_with(".density"))
        .unwrap()
        .name
        .clone();
    let material = density.trim_end_matches(".density").to_owned();
    for (name, x, says) in [
        (density.clone(), 1e300, "[1e-6, 1e6] `rho_f`"),
        (density.clone(), 1e-9, "[1e-6, 1e6] `rho_f`"),
        (
            format!("{material}.youngs_modulus"),
            1e30,
            "[1e-6, 1e10] `p_inf`",
        ),
        (format!("{material}.poisson_ratio"), 0.7, "(-1, 0.5)"),
        ("newmark.rho_inf".into(), 2.0, "[0, 1]"),
    ] {
        let (_, mut m) = from_scene::<FeKind>(&sc).unwrap();
        m.set_real(vr(&name), x).unwrap();
        let e = m.exit_initialization_mode(&NullLog).unwrap_err();
        assert!(
            e.message.contains(&format!("{name} = {x:e}")) && e.message.contains(says),
            "{name}: {e}"
        );
    }
    let (desc, _) = from_scene::<MembraneKind>(&scene("membrane_dz")).unwrap();
    let vr = desc
        .variables
        .iter()
        .find(|v| v.name == "mass_per_area")
        .unwrap()
        .vr;
    let (_, mut m) = from_scene::<MembraneKind>(&scene("membrane_dz")).unwrap();
    m.set_real(vr, -1.0).unwrap();
    let e = m.exit_initialization_mode(&NullLog).unwrap_err();
    assert!(e.message.contains("mass_per_area = -1e0"), "{e}");
    // the scene's own values pass
    let (_, mut m) = from_scene::<FeKind>(&sc).unwrap();
    m.exit_initialization_mode(&NullLog).unwrap();
}
