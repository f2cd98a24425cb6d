use super::*;
use crate::test_util::{find, instance};
use fmi2_slave::NullLog;

fn steady_params() -> TubeParams {
    TubeParams {
        ampl: 0.0,
        ..TubeParams::default()
    }
}

#[test]
fn tutorial_constants() {
    let p = TubeParams::default();
    assert_eq!(p.nodes(), 101);
    assert!((p.a0() - 1.0).abs() < 1e-15);
    assert!((p.dx() - 0.1).abs() < 1e-15);
    // The fluid's c_mk^2 = E/2 sqrt(pi) and the solid's E/2/r0 agree for r0 = 1/sqrt(pi).
    assert!((p.c_mk2() - 10000.0 / 2.0 * PI.sqrt()).abs() < 1e-11);
    assert_eq!(p.velocity_in(0.0), 10.0);
    assert!((p.velocity_in(0.05) - 13.0).abs() < 1e-14);
    assert_eq!(p.tube_law(p.p0), p.a0());
    assert!(p.tube_law(100.0) > p.a0() && p.tube_law(-100.0) < p.a0());
}

/// Constant inflow into a rigid tube already flowing at that speed: nothing changes.
#[test]
fn rigid_tube_constant_inflow_is_steady() {
    let p = steady_params();
    let n1 = p.nodes();
    let a = vec![p.a0(); n1];
    let v = vec![10.0; n1];
    let pr = vec![0.0; n1];
    let s = fluid_step(&p, &v, &pr, &a, &a, 0.01, 0.01).unwrap();
    for i in 0..n1 {
        assert!(
            (s.velocity[i] - 10.0).abs() < 1e-12,
            "v[{i}] = {}",
            s.velocity[i]
        );
        assert!(s.pressure[i].abs() < 1e-9, "p[{i}] = {}", s.pressure[i]);
    }
}

/// The inflow jumps from 10 to 13 in one step of a rigid tube: continuity forces the whole column
/// to 13 at once, the momentum equation then asks for the uniform gradient dp/dx = -(13 - 10)/tau
/// that accelerates it, and the non-reflecting outlet fixes the level:
/// p_N = 2 (c^2 - (c - 3/4)^2) = 3 c - 9/8, so p_i = 3 c - 9/8 + 3 (L - x_i) / tau.
#[test]
fn rigid_tube_inflow_jump_gives_the_hand_computed_pressure_field() {
    let p = TubeParams {
        u0: 13.0,
        ..steady_params()
    };
    let n1 = p.nodes();
    let tau = 0.01;
    let a = vec![p.a0(); n1];
    let s = fluid_step(&p, &vec![10.0; n1], &vec![0.0; n1], &a, &a, tau, tau).unwrap();
    let c = p.c_mk2().sqrt();
    for i in 0..n1 {
        let x = i as f64 * p.dx();
        let expected = 3.0 * c - 9.0 / 8.0 + 3.0 * (p.length - x) / tau;
        assert!(
            (s.velocity[i] - 13.0).abs() < 1e-11,
            "v[{i}] = {}",
            s.velocity[i]
        );
        assert!(
            (s.pressure[i] - expected).abs() < 1e-9 * expected,
            "p[{i}] = {} vs {expected}",
            s.pressure[i]
        );
    }
}

/// The assembled Jacobian against central differences of the residual, for the partitioned
/// fluid and for the joint (tube-law) system, at a non-trivial state.
#[test]
fn jacobian_matches_finite_differences() {
    let par = TubeParams {
        n: 6,
        alpha: 0.3,
        ..TubeParams::default()
    };
    let n1 = par.nodes();
    let wave = |k: f64, s: f64| -> Vec<f64> {
        (0..n1)
            .map(|i| s * (1.0 + 0.1 * (k * i as f64).sin()))
            .collect()
    };
    let (v_old, p_old, a_old) = (wave(0.7, 10.0), wave(1.3, 200.0), wave(0.4, 1.0));
    let a_new = wave(0.9, 1.05);
    let (v, p) = (wave(1.1, 11.0), wave(0.5, 300.0));
    for area in [Area::Given(&a_new), Area::TubeLaw] {
        let w = Window {
            par: &par,
            v_old: &v_old,
            p_old: &p_old,
            a_old: &a_old,
            area,
            u_in: 12.0,
            tau: 0.01,
        };
        let m = 2 * n1;
        let mut res = vec![0.0; m];
        let mut jac = Band::new(m, 4, 4);
        w.residual(&v, &p, &mut res, Some(&mut jac)).unwrap();
        for col in 0..m {
            let (node, is_p) = (col / 2, col % 2 == 1);
            let x0 = if is_p { p[node] } else { v[node] };
            let h = 1e-6 * x0.abs().max(1.0);
            let eval = |d: f64| {
                let (mut v2, mut p2) = (v.clone(), p.clone());
                if is_p {
                    p2[node] += d;
                } else {
                    v2[node] += d;
                }
                let mut r = vec![0.0; m];
                w.residual(&v2, &p2, &mut r, None).unwrap();
                r
            };
            let (rp, rm) = (eval(h), eval(-h));
            for row in 0..m {
                let fd = (rp[row] - rm[row]) / (2.0 * h);
                let an = jac.get(row, col);
                assert!(
                    (fd - an).abs() < 1e-6 * (1.0 + an.abs()),
                    "row {row}, col {col}: analytic {an}, finite difference {fd}"
                );
            }
        }
    }
}

#[test]
fn banded_solver_matches_a_known_solution() {
    let n = 12;
    let mut band = Band::new(n, 2, 3);
    let x: Vec<f64> = (0..n).map(|i| 1.0 + i as f64 * 0.5).collect();
    let entry = |i: usize, j: usize| {
        if i == j {
            // A zero diagonal every third row forces pivoting.
            if i % 3 == 1 {
                0.0
            } else {
                4.0
            }
        } else {
            1.0 / (1.0 + i as f64 + 2.0 * j as f64)
        }
    };
    let mut b = vec![0.0; n];
    for i in 0..n {
        for j in i.saturating_sub(2)..=(i + 3).min(n - 1) {
            band.add(i, j, entry(i, j));
            b[i] += entry(i, j) * x[j];
        }
    }
    band.solve(&mut b).unwrap();
    for i in 0..n {
        assert!((b[i] - x[i]).abs() < 1e-10, "{i}: {} vs {}", b[i], x[i]);
    }
}

#[test]
fn monolithic_run_is_finite_positive_and_plausible() {
    let par = TubeParams::default();
    let h = monolithic(0.01, 100).unwrap();
    assert_eq!(h.t.len(), 101);
    assert!((h.t[100] - 1.0).abs() < 1e-12);
    let pole = 2.0 * par.c_mk2();
    let (mut p_min, mut p_max, mut a_min, mut a_max) = (f64::MAX, f64::MIN, f64::MAX, f64::MIN);
    for k in 0..h.t.len() {
        for i in 0..par.nodes() {
            let (v, p, a) = (h.velocity[k][i], h.pressure[k][i], h.area[k][i]);
            assert!(v.is_finite() && p.is_finite() && a.is_finite());
            assert!(v > 0.0 && v < 30.0, "window {k}, node {i}: v = {v}");
            assert!(p.abs() < 0.1 * pole, "window {k}, node {i}: p = {p}");
            assert!(a > 0.8 * par.a0() && a < 1.25 * par.a0(), "a = {a}");
            p_min = p_min.min(p);
            p_max = p_max.max(p);
            a_min = a_min.min(a);
            a_max = a_max.max(a);
        }
        // The inlet follows the prescribed velocity.
        assert!((h.velocity[k][0] - par.velocity_in(h.t[k])).abs() < 1e-12);
        assert!(
            h.iterations[k] <= 10,
            "window {k}: {} Newton updates",
            h.iterations[k]
        );
    }
    // The pulse pressurises and dilates the tube: pressure positive somewhere, area above a0.
    assert!(
        p_max > 10.0 && a_max > par.a0(),
        "p in [{p_min}, {p_max}], a in [{a_min}, {a_max}]"
    );
}

/// A monolithic window is a fixed point of the partitioned map: the fluid given the converged
/// area returns the converged pressure, and the tube law of that pressure is the area.
#[test]
fn monolithic_windows_are_fixed_points_of_the_partitioned_problem() {
    let par = TubeParams::default();
    let h = monolithic(0.01, 10).unwrap();
    for k in 1..h.t.len() {
        let s = fluid_step(
            &par,
            &h.velocity[k - 1],
            &h.pressure[k - 1],
            &h.area[k - 1],
            &h.area[k],
            h.t[k],
            0.01,
        )
        .unwrap();
        let scale = h.pressure[k].iter().fold(1.0f64, |m, p| m.max(p.abs()));
        for i in 0..par.nodes() {
            assert!(
                (s.pressure[i] - h.pressure[k][i]).abs() < 1e-9 * scale,
                "window {k}, node {i}: {} vs {}",
                s.pressure[i],
                h.pressure[k][i]
            );
            assert_eq!(par.tube_law(h.pressure[k][i]), h.area[k][i]);
        }
    }
}

/// Serial-implicit coupling of the two Models in-process, fluid first as in the tutorial, each
/// window iterated to 1e-13 by Newton's method on the interface residual law(F(a)) - a with a
/// finite-difference Jacobian (one perturbed fluid step per node; a plain fixed point diverges
/// here, which is why the tutorial needs IQN-ILS). Restoring the fluid's state between
/// iterations, it lands on the monolithic solution.
#[test]
fn converged_implicit_coupling_of_the_models_reproduces_the_monolithic_solution() {
    let par = TubeParams::default();
    let n1 = par.nodes();
    let mut fluid: TubeFluid = instance();
    let mut solid: TubeSolid = instance();
    solid.exit_initialization_mode(&NullLog).unwrap();
    let area = |s: &TubeSolid| -> Vec<f64> {
        (0..n1)
            .map(|i| s.get_real(vr::X + i as u32).unwrap())
            .collect()
    };
    for (i, a) in area(&solid).iter().enumerate() {
        fluid.set_real(vr::X + i as u32, *a).unwrap();
    }
    fluid.exit_initialization_mode(&NullLog).unwrap();
    let windows = 3;
    let dt = 0.01;
    let reference = monolithic(dt, windows).unwrap();
    for k in 0..windows {
        let t = k as f64 * dt;
        let saved = fluid.get_state();
        let mut a = area(&solid);
        // One coupled evaluation: fluid step from the saved state with area `a`, then the solid.
        let mut eval = |a: &[f64]| -> Vec<f64> {
            fluid.set_state(&saved);
            for (i, x) in a.iter().enumerate() {
                fluid.set_real(vr::X + i as u32, *x).unwrap();
            }
            assert_eq!(
                fluid.do_step(t, dt, &NullLog).unwrap(),
                StepOutcome::Complete
            );
            for i in 0..n1 {
                let p = fluid.get_real(vr::Y + i as u32).unwrap();
                solid.set_real(vr::Y + i as u32, p).unwrap();
            }
            area(&solid).iter().zip(a).map(|(s, a)| s - a).collect()
        };
        let mut converged = false;
        for _ in 0..10 {
            let r = eval(&a);
            let norm = r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            if norm < 1e-13 {
                converged = true;
                break;
            }
            let mut jac = Band::new(n1, n1 - 1, n1 - 1);
            for j in 0..n1 {
                let mut a2 = a.clone();
                a2[j] += 1e-7;
                let r2 = eval(&a2);
                for i in 0..n1 {
                    jac.add(i, j, (r2[i] - r[i]) / 1e-7);
                }
            }
            let mut delta: Vec<f64> = r.iter().map(|x| -x).collect();
            jac.solve(&mut delta).unwrap();
            for (x, d) in a.iter_mut().zip(&delta) {
                *x += d;
            }
        }
        assert!(converged, "window {k} did not converge");
        assert_eq!(
            solid.do_step(t, dt, &NullLog).unwrap(),
            StepOutcome::Complete
        );
        let p_ref = &reference.pressure[k + 1];
        let scale = p_ref.iter().fold(1.0f64, |m, p| m.max(p.abs()));
        for i in 0..n1 {
            let p = fluid.get_real(vr::Y + i as u32).unwrap();
            assert!(
                (p - p_ref[i]).abs() < 1e-8 * scale,
                "window {k}, node {i}: {p} vs {}",
                p_ref[i]
            );
        }
    }
}

#[test]
fn fluid_state_restore_makes_a_repeated_step_bit_identical() {
    let mut fluid: TubeFluid = instance();
    fluid.exit_initialization_mode(&NullLog).unwrap();
    let n1 = N_CELLS + 1;
    let dt = 0.01;
    // Two steps with a bulging area so that area_old differs from the next input.
    for k in 0..2 {
        for i in 0..n1 {
            let a = 1.0 + 0.01 * (k + 1) as f64 * (0.1 * i as f64).sin();
            fluid.set_real(vr::X + i as u32, a).unwrap();
        }
        fluid.do_step(k as f64 * dt, dt, &NullLog).unwrap();
    }
    let saved = fluid.get_state();
    let outputs = |f: &TubeFluid| -> Vec<u64> {
        (0..n1 as u32)
            .flat_map(|i| [vr::Y + i, vr::V + i])
            .map(|r| f.get_real(r).unwrap().to_bits())
            .collect()
    };
    let step = |f: &mut TubeFluid| {
        for i in 0..n1 {
            f.set_real(vr::X + i as u32, 1.02).unwrap();
        }
        f.do_step(2.0 * dt, dt, &NullLog).unwrap();
        outputs(f)
    };
    let first = step(&mut fluid);
    fluid.set_state(&saved);
    assert_eq!(step(&mut fluid), first);
    let bytes = TubeFluid::serialize_state(&saved);
    let back = TubeFluid::deserialize_state(&bytes).unwrap();
    assert_eq!(back, saved);
    fluid.set_state(&back);
    assert_eq!(step(&mut fluid), first);
    assert!(TubeFluid::deserialize_state(&bytes[..bytes.len() - 1]).is_err());
    let solid_state = TubeSolid::new().get_state();
    let sb = TubeSolid::serialize_state(&solid_state);
    assert_eq!(TubeSolid::deserialize_state(&sb).unwrap(), solid_state);
}

#[test]
fn initial_outputs_are_the_tutorials_initial_state() {
    let mut fluid: TubeFluid = instance();
    let mut solid: TubeSolid = instance();
    fluid.exit_initialization_mode(&NullLog).unwrap();
    solid.exit_initialization_mode(&NullLog).unwrap();
    for i in 0..=N_CELLS as u32 {
        assert_eq!(fluid.get_real(vr::Y + i).unwrap(), 0.0);
        assert_eq!(fluid.get_real(vr::V + i).unwrap(), 10.0);
        assert_eq!(
            solid.get_real(vr::X + i).unwrap(),
            TubeParams::default().a0()
        );
    }
}

#[test]
fn bad_parameters_and_inputs_are_model_errors() {
    for p in [
        TubeParams {
            n: 1,
            ..TubeParams::default()
        },
        TubeParams {
            e: 0.0,
            ..TubeParams::default()
        },
        TubeParams {
            r0: -1.0,
            ..TubeParams::default()
        },
        TubeParams {
            newton_tol: f64::NAN,
            ..TubeParams::default()
        },
    ] {
        assert!(p.validate().is_err(), "{p:?}");
        assert!(monolithic_with(&p, 0.01, 1).is_err());
    }
    let mut fluid: TubeFluid = instance();
    assert!(fluid.set_real(vr::E, -1.0).is_err());
    assert!(fluid.set_real(vr::X, 0.0).is_err());
    assert!(fluid.set_real(vr::X + 100, f64::NAN).is_err());
    assert!(fluid.set_real(vr::X + 101, 1.0).is_err());
    let mut solid: TubeSolid = instance();
    solid.exit_initialization_mode(&NullLog).unwrap();
    let pole = 2.0 * TubeParams::default().c_mk2();
    solid.set_real(vr::Y + 3, pole).unwrap();
    assert!(solid.get_real(vr::X + 3).is_err());
    assert!(matches!(
        solid.do_step(0.0, 0.01, &NullLog).unwrap(),
        StepOutcome::Discard { .. }
    ));
    // Wrong lengths are errors, not panics.
    let par = TubeParams::default();
    assert!(fluid_step(&par, &[1.0; 3], &[0.0; 3], &[1.0; 3], &[1.0; 3], 0.01, 0.01).is_err());
}

#[test]
fn descriptions_follow_the_naming_contract() {
    use fmi2_slave::Causality::{Input, Output};
    let df = TubeFluid::describe(None).unwrap();
    let ds = TubeSolid::describe(None).unwrap();
    for i in 1..=101u32 {
        assert_eq!(find(&df, &format!("x[{i}]")), (vr::X + i - 1, Input));
        assert_eq!(find(&df, &format!("y[{i}]")), (vr::Y + i - 1, Output));
        assert_eq!(find(&ds, &format!("y[{i}]")), (vr::Y + i - 1, Input));
        assert_eq!(find(&ds, &format!("x[{i}]")), (vr::X + i - 1, Output));
    }
    assert!(!df.variables.iter().any(|v| v.name == "x[102]"));
    assert!(!df.can_interpolate_inputs && !ds.can_interpolate_inputs);
}

/// fmi2GetDirectionalDerivative of the fluid (dy/dx, dv/dx of the last window) against central
/// differences of whole windows restored to the same start, at a state two windows in; and the
/// solid's dx/dy against differences of the tube law.
#[test]
fn directional_derivatives_match_differences_of_a_window() {
    let n1 = N_CELLS + 1;
    let dt = 0.01;
    let mut fluid: TubeFluid = instance();
    fluid.exit_initialization_mode(&NullLog).unwrap();
    let wave = |i: usize, k: f64| 1.0 + 0.02 * (k * i as f64).sin();
    let set_area = |f: &mut TubeFluid, k: f64, j: Option<(usize, f64)>| {
        for i in 0..n1 {
            let d = j.map_or(0.0, |(jj, d)| if jj == i { d } else { 0.0 });
            f.set_real(vr::X + i as u32, wave(i, k) + d).unwrap();
        }
    };
    for w in 0..2 {
        set_area(&mut fluid, 0.3 + w as f64, None);
        fluid.do_step(w as f64 * dt, dt, &NullLog).unwrap();
    }
    let (t, k) = (2.0 * dt, 0.7);
    let start = fluid.get_state();
    fluid.set_state(&start);
    let no_step = fluid.directional_derivative(&[vr::Y], &[vr::X], &[1.0], &mut [0.0]);
    assert!(no_step.is_err(), "nothing to linearise after a restore");
    let read = |f: &TubeFluid, base: u32| -> Vec<f64> {
        (0..n1)
            .map(|i| f.get_real(base + i as u32).unwrap())
            .collect()
    };
    let (mut worst, mut largest) = ([0.0f64; 2], [0.0f64; 2]);
    for j in [0, 1, 17, 50, 99, 100] {
        let mut ends = vec![];
        for d in [1e-6, -1e-6] {
            fluid.set_state(&start);
            set_area(&mut fluid, k, Some((j, d)));
            fluid.do_step(t, dt, &NullLog).unwrap();
            ends.push((read(&fluid, vr::Y), read(&fluid, vr::V)));
        }
        fluid.set_state(&start);
        set_area(&mut fluid, k, None);
        fluid.do_step(t, dt, &NullLog).unwrap();
        let unknowns: Vec<u32> = (0..n1 as u32)
            .map(|i| vr::Y + i)
            .chain((0..n1 as u32).map(|i| vr::V + i))
            .collect();
        let mut dz = vec![0.0; 2 * n1];
        fluid
            .directional_derivative(&unknowns, &[vr::X + j as u32], &[1.0], &mut dz)
            .unwrap();
        for i in 0..n1 {
            for (f, (fd_p, fd_m)) in [(&ends[0].0, &ends[1].0), (&ends[0].1, &ends[1].1)]
                .into_iter()
                .enumerate()
            {
                let fd = (fd_p[i] - fd_m[i]) / 2e-6;
                worst[f] = worst[f].max((fd - dz[f * n1 + i]).abs());
                largest[f] = largest[f].max(fd.abs());
            }
        }
    }
    // measured: largest |dp/da| 3.7e4, |dv/da| 33; worst differences 5.9e-5 and 2.6e-8 (1.6e-9
    // and 8e-10 of them: Newton's tolerance and the differences' round-off)
    for f in 0..2 {
        assert!(
            worst[f] < 1e-7 * largest[f] && largest[f] > 1.0,
            "field {f}: largest {:.3e}, worst difference {:.3e}",
            largest[f],
            worst[f]
        );
    }
    assert!(fluid
        .directional_derivative(&[vr::X], &[vr::X], &[1.0], &mut [0.0])
        .is_err());

    let mut solid: TubeSolid = instance();
    solid.exit_initialization_mode(&NullLog).unwrap();
    let p = 900.0;
    solid.set_real(vr::Y + 3, p).unwrap();
    let mut dz = [0.0; 2];
    solid
        .directional_derivative(&[vr::X + 3, vr::X + 4], &[vr::Y + 3], &[2.0], &mut dz)
        .unwrap();
    let par = TubeParams::default();
    let fd = (par.tube_law(p + 1e-3) - par.tube_law(p - 1e-3)) / 2e-3;
    assert!((dz[0] - 2.0 * fd).abs() < 1e-8 * fd.abs(), "{dz:?} vs {fd}");
    assert_eq!(dz[1], 0.0, "the tube law is local");
}
