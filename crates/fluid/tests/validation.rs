//! Whole-case checks against docs/PHYSICS.md, "Validation cases" references (fast versions at the
//! report's panel counts), the refinement of the free-field minimum and the image against the
//! paneled wall. Run: `cargo test -p fluid --release --test validation -- --nocapture`.

use fluid::rayleigh_plesset;
use fluid::*;

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

/// `got` within the relative tolerance `tol` of `want` (the message names `what` and `got`).
fn assert_rel(what: &str, got: f64, want: f64, tol: f64) {
    assert!(rel(got, want) < tol, "{what} = {got}");
}

/// The first maximum of the radius at `t_max` with R = 1, each within 0.5 % (`t_what` and `r_what`
/// name them in the messages).
fn assert_first_max(res: &RunResult, t_max: f64, t_what: &str, r_what: &str) {
    assert_rel(t_what, res.first_max.0, t_max, 5e-3);
    assert_rel(r_what, res.first_max.1, 1.0, 5e-3);
}

/// The Rayleigh-Plesset solution with the default case's data (the free-field gas bubble, from
/// R = 0.4 at the energy-consistent speed), to t = 3.
fn free_field_rayleigh_plesset() -> rayleigh_plesset::RpResult {
    let g = FluidParams::default().gas;
    rayleigh_plesset::integrate(
        g,
        1.0,
        1.0,
        0.4,
        g.energy_start_speed(1.0, 1.0, 0.4, 1.0),
        3.0,
    )
}

/// The collapse of a run that must end in one.
fn collapse_of(res: &RunResult) -> Collapse {
    res.collapse
        .unwrap_or_else(|| panic!("no collapse: end {}", res.end))
}

/// The default case (the free-field gas bubble) at `n` bubble panels.
fn panels(n: usize) -> FluidParams {
    FluidParams {
        bubble_panels: n,
        ..FluidParams::default()
    }
}

/// `run_uncoupled` to `t_end`, at most 100 000 steps.
fn run_to(p: FluidParams, t_end: f64) -> RunResult {
    run_uncoupled(p, t_end, 100_000).unwrap()
}

/// The default case above a rigid wall (the image model) at `n` bubble panels.
fn image_wall(n: usize) -> FluidParams {
    FluidParams {
        boundary: Boundary::RigidWall {
            model: WallModel::Image,
        },
        ..panels(n)
    }
}

fn rayleigh_params(n: usize) -> FluidParams {
    FluidParams {
        gas: GasModel::Vapour { p_v: 0.0 },
        r0: 1.0,
        start: StartCondition::AtRest,
        bubble_panels: n,
        ..FluidParams::default()
    }
}

#[test]
fn rayleigh_collapse_time() {
    let res = run_to(rayleigh_params(24), 3.0);
    let c = collapse_of(&res);
    assert_rel("t_c", c.t_c, 0.914681, 5e-3);
    assert!((c.z_c - 1.5).abs() < 1e-6);
}

#[test]
fn vapour_growth_time_to_rmax() {
    let p = FluidParams {
        gas: GasModel::Vapour { p_v: 0.0 },
        r0: 0.1,
        ..panels(24)
    };
    let res = run_to(p, 1.2);
    assert_first_max(&res, 0.91313, "t_max", "r_max");
}

#[test]
fn free_field_gas_against_rayleigh_plesset() {
    let p = panels(24);
    // the reference from our own Rayleigh-Plesset integration with the same data
    let rp = free_field_rayleigh_plesset();
    assert!(
        rel(rp.t_max, 0.8978) < 2e-4
            && rel(rp.t_min, 1.8591) < 2e-4
            && rel(rp.r_min, 0.0883) < 2e-3
    );
    let res = run_to(p, 1.87);
    assert_first_max(&res, 0.8978, "t(R = max)", "R max");
    let (tm, rm) = res.first_min_after_max;
    assert!(rel(tm, 1.8591) < 5e-3, "t_min = {tm}");
    assert!(rel(rm, 0.0883) < 5e-3, "R min = {rm}");
}

#[test]
fn explosion_period() {
    let p = FluidParams {
        gas: GasModel::Polytropic {
            p_g0: 100.0,
            gamma: 1.25,
        },
        r0: 0.148509,
        start: StartCondition::AtRest,
        ..panels(24)
    };
    let res = run_to(p, 2.0);
    assert_rel("period", res.first_min_after_max.0, 1.98865, 5e-3);
    assert_rel("R max", res.first_max.1, 1.0, 5e-3);
}

#[test]
fn energy_conserved_until_the_minimum() {
    let res = run_to(panels(24), 1.85);
    assert!(res.energy_drift < 5e-3, "drift {}", res.energy_drift);
}

#[test]
fn rigid_wall_image_collapse() {
    let p = image_wall(24);
    let res = run_to(p, 3.0);
    let c = collapse_of(&res);
    assert_eq!(c.jet, JetDirection::Down);
    // report: z_c = 0.85, t_c = 2.024 (a priori tolerance 2% on z_c, 1% on t_c)
    assert_rel("z_c", c.z_c, 0.85, 0.02);
    assert_rel("t_c", c.t_c, 2.024, 0.01);
}

/// The pole meeting of a step whose predictor already carried the poles past each other is taken
/// from the predictor: a solve at that inverted surface gave the corrector poles at z = -14, and
/// the meeting interpolated towards them put z_c 1.7 % low (32 panels at dphi_max = dt_max =
/// 0.005: 0.8269 before, against 0.8415 at 0.01). At dphi_max 0.005 and 0.0025: z_c within 2e-4
/// of the same panels at 0.01 (measured 5e-6), t_c within 2e-5 (measured 1.6e-5 and 1.9e-5, the
/// step's own convergence).
#[test]
fn a_pole_meeting_in_the_predictor_is_recorded_from_it() {
    let run = |dphi: f64| {
        let p = FluidParams {
            dphi_max: dphi,
            dt_max: dphi,
            ..image_wall(32)
        };
        let res = run_to(p, 3.0);
        let c = collapse_of(&res);
        assert!(!c.projected);
        (c.z_c, c.t_c)
    };
    let (z_ref, t_ref) = run(0.01);
    for dphi in [0.005, 0.0025] {
        let (z, t) = run(dphi);
        assert!(
            (z - z_ref).abs() < 2e-4,
            "dphi {dphi}: z_c {z} against {z_ref}"
        );
        assert!(
            (t - t_ref).abs() < 2e-5,
            "dphi {dphi}: t_c {t} against {t_ref}"
        );
    }
}

/// Rigid sphere R_s = 4, free_field data (bubble centre 1.5 above the north pole, d = 5.5 from the
/// sphere's centre), against the first-order image model (`fluid::image_model`, docs/PHYSICS.md,
/// "Independent checks"), an independent reference. The report's t_c = 1.856 is not used: it lies
/// below the free-field time, which a rigid boundary cannot give (docs/VALIDATION.md section 2).
///
/// The model's `t_min` is the volume minimum of a bubble that stays spherical; the BEM collapse
/// ends earlier, when the jet meets the far pole. On the flat wall (same data, k = 1/3) the BEM
/// keeps a fraction f_wall = (t_c - t_free)/(t_model - t_free) = 0.68 of the model's shift
/// (N = 24). The sphere (k = 0.0925) must keep the same fraction within 0.1: 0.1 is five times the
/// 0.02 that the BEM's own free-field offset at N = 24 (1.8577 against 1.8591) contributes to f on
/// the sphere, and allows f_sphere from 0.58 to 0.78, i.e. t_c from 1.899 to 1.913.
#[test]
fn rigid_sphere_collapse() {
    use fluid::image_model::{energy_start_speed, integrate, k_flat_wall, k_rigid_sphere};
    let bem = |boundary| {
        let p = FluidParams {
            bubble_panels: 24,
            boundary,
            ..FluidParams::default()
        };
        let res = run_to(p, 3.0);
        collapse_of(&res)
    };
    let g = FluidParams::default().gas;
    let v0 = g.energy_start_speed(1.0, 1.0, 0.4, 1.0);
    let model = |k: f64| integrate(g, 1.0, 1.0, k, 0.4, energy_start_speed(v0, k, 0.4), 3.0).t_min;
    let t_free = model(0.0);
    let t_sphere = model(k_rigid_sphere(4.0, 5.5));
    let t_wall = model(k_flat_wall(1.5));
    let s = bem(Boundary::RigidSphere {
        radius: 4.0,
        panels: 60,
    });
    let w = bem(Boundary::RigidWall {
        model: WallModel::Image,
    });
    let f_sphere = (s.t_c - t_free) / (t_sphere - t_free);
    let f_wall = (w.t_c - t_free) / (t_wall - t_free);
    println!(
        "FIG rigid sphere: BEM z_c {:.5} t_c {:.5}; image model t_min free {t_free:.5}, sphere {t_sphere:.5}, wall {t_wall:.5}; BEM wall t_c {:.5}; fraction of the model's shift: sphere {f_sphere:.3}, wall {f_wall:.3}",
        s.z_c, s.t_c, w.t_c
    );
    assert_eq!(s.jet, JetDirection::Down);
    // the report's value is below the free field; a rigid boundary slows the collapse, a sphere
    // less than the flat wall at the same standoff
    assert!(1.856 < t_free);
    assert!(
        t_free < s.t_c && s.t_c < w.t_c && w.t_c < t_wall,
        "t_c = {}",
        s.t_c
    );
    assert!(
        s.t_c < t_sphere,
        "t_c = {} beyond the volume minimum",
        s.t_c
    );
    assert!((f_sphere - f_wall).abs() < 0.1, "f {f_sphere} vs {f_wall}");
    // the report's collapse height (a priori 2 %)
    assert_rel("z_c", s.z_c, 0.966, 0.02);
}

fn vapour_wall(standoff: f64, n: usize) -> (f64, f64) {
    let p = FluidParams {
        z0: standoff,
        boundary: Boundary::RigidWall {
            model: WallModel::Image,
        },
        ..rayleigh_params(n)
    };
    let res = run_to(p, 3.0);
    // a named end: the jet reaches the far side (the poles meet within 1e-3 of the elapsed time
    // after the last valid surface, where the rim's nodes cross first)
    assert_eq!(res.end, "collapse", "standoff {standoff}");
    assert_eq!(res.state.status, Status::Collapsed);
    let c = collapse_of(&res);
    let extrapolated = res.diagnostics.collapse_extrapolated;
    assert!(
        extrapolated <= 1e-3 * c.t_c,
        "extrapolated over {extrapolated}"
    );
    (c.t_c, 0.914681 * (1.0 + 0.2032 / standoff))
}

/// Measured at N = 24: t_c 0.974239 (standoff 3, -0.245 %) and 0.950371 (standoff 5, -0.156 %)
/// against the image model's second-order expansion; the jet impact extrapolated over
/// 1.6e-4 / 3.7e-5.
#[test]
fn vapour_near_wall_standoff_3_and_5() {
    for s in [3.0, 5.0] {
        let (tc, model) = vapour_wall(s, 24);
        assert!(rel(tc, model) < 0.01, "standoff {s}: t_c {tc} vs {model}");
    }
}

/// The vapour collapses end at their minimum volume (R_eq < 1 % of R_max), measured, and a gas
/// bubble runs through its rebound into the second cycle (docs/STABILITY.md, "How a run ends").
#[test]
fn collapses_end_in_named_states() {
    let res = run_to(rayleigh_params(24), 3.0);
    assert_eq!(res.end, "minimum volume");
    assert_eq!(res.state.status, Status::MinimumVolume);
    let c = res.collapse.unwrap();
    assert!(!c.projected);
    assert!(
        res.diagnostics.r_eq < 0.01 && rel(c.t_c, 0.914681) < 2e-3,
        "{c:?}"
    );
    // the gas bubble: through the minimum and the second cycle, energy kept
    let res = run_to(FluidParams::default(), 4.0);
    assert_eq!(res.end, "t_end");
    assert_eq!(res.state.status, Status::Running);
    assert!(res.state.history.smoothings > 0);
    // measured 2.0e-3 at N = 24 (without the smoothing the surface fails at t = 1.864)
    assert!(res.energy_drift < 5e-3, "drift {}", res.energy_drift);
    // the second minimum is as deep as the first (no damping in the model)
    let (t1, r1) = res.first_min_after_max;
    let (r2, t2) = res.state.history.r_eq_min;
    assert!(
        rel(t1, 1.8591) < 5e-3 && rel(r1, 0.0883) < 5e-3,
        "{t1} {r1}"
    );
    assert!(
        t2 > 3.7 && rel(r2, r1) < 5e-3,
        "second minimum {r2} at {t2}"
    );
    // without the smoothing it fails after the first minimum: the instability is real
    let p = FluidParams {
        sphere_smoothing: None,
        ..FluidParams::default()
    };
    let res = run_to(p, 4.0);
    assert!(matches!(res.state.status, Status::Failed(_)), "{}", res.end);
    assert!(res.state.t < 1.9, "failed at {}", res.state.t);
}

/// A bubble that grows into the wall ends in contact (a physical end, not a failure).
#[test]
fn a_bubble_growing_into_the_wall_ends_in_contact() {
    // 0.05 between the bubble and the wall at the start
    let p = FluidParams {
        z0: 0.45,
        boundary: Boundary::RigidWall {
            model: WallModel::Image,
        },
        ..FluidParams::default()
    };
    let model = FluidModel::new(p.clone()).unwrap();
    let res = run_to(p, 3.0);
    assert_eq!(res.end, "contact");
    assert_eq!(res.state.status, Status::Contact);
    assert_eq!(
        model.end_of(res.state.status).unwrap().text(),
        "contact: the bubble reached the wall"
    );
    assert!(res.state.z.iter().all(|&z| z > 0.0));
}

/// The Rayleigh bubble (24 panels) with gravity g = 0.2.
fn rayleigh_in_gravity() -> FluidParams {
    FluidParams {
        gravity: Some(0.2),
        ..rayleigh_params(24)
    }
}

#[test]
fn gravity_lifts_the_bubble_and_jets_up() {
    let res = run_to(rayleigh_in_gravity(), 3.0);
    let c = collapse_of(&res);
    assert_eq!(c.jet, JetDirection::Up);
    let first = res.history.first().unwrap().centroid_z;
    let last = res.history.last().unwrap().centroid_z;
    assert!(last > first + 0.01, "centroid {first} -> {last}");
}

#[test]
fn compliant_patch_at_rest_matches_rigid_wall() {
    let base = panels(16);
    let mut rigid = FluidModel::new(FluidParams {
        boundary: Boundary::RigidWall {
            model: WallModel::Image,
        },
        ..base.clone()
    })
    .unwrap();
    let mut patch = FluidModel::new(FluidParams {
        boundary: Boundary::CompliantPatch {
            radius: 2.0,
            panels: 16,
        },
        ..base
    })
    .unwrap();
    assert_eq!(patch.n_interface(), 17);
    let (r_if, z_if) = patch.interface_nodes();
    assert_eq!(r_if[0], 0.0);
    assert!(z_if.iter().all(|&z| z == 0.0));
    let b = at_rest_matches_rigid(&mut rigid, &mut patch, 40);
    let p = patch.interface_pressure(&b);
    assert!(p.iter().all(|v| v.is_finite()));
}

/// `steps` steps of `rigid` and of `compliant` with its interface held at rest (zero velocity), at
/// the rigid model's step: the two surfaces agree to 1e-10 after them. The compliant state.
fn at_rest_matches_rigid(
    rigid: &mut FluidModel,
    compliant: &mut FluidModel,
    steps: usize,
) -> FluidState {
    let mut a = rigid.initial_state(None).unwrap();
    let mut b = compliant.initial_state(None).unwrap();
    let zeros = vec![0.0; compliant.n_interface()];
    for _ in 0..steps {
        let dt = rigid.dt_next(&a);
        rigid.step(&mut a, dt, &[], &[]).unwrap();
        compliant.step(&mut b, dt, &zeros, &zeros).unwrap();
    }
    for i in 0..a.r.len() {
        assert!((a.r[i] - b.r[i]).abs() < 1e-10 && (a.z[i] - b.z[i]).abs() < 1e-10);
    }
    b
}

#[test]
fn initial_interface_pressure_limits() {
    let base = FluidParams {
        bubble_panels: 16,
        boundary: Boundary::CompliantPatch {
            radius: 2.0,
            panels: 16,
        },
        ..FluidParams::default()
    };
    let mut m = FluidModel::new(base).unwrap();
    let rigid = m.initial_state(None).unwrap();
    let heavy = m.initial_state(Some(&[1e12; 17])).unwrap();
    let light = m.initial_state(Some(&[0.0; 17])).unwrap();
    for j in 0..17 {
        assert!((heavy.p_if[j] - rigid.p_if[j]).abs() < 1e-8 * rigid.p_if[j].abs());
        assert!(
            (light.p_if[j] - 1.0).abs() < 1e-6,
            "m -> 0 gives P_inf: {}",
            light.p_if[j]
        );
    }
    // the growing bubble pushes on a rigid wall: P > P_inf at the axis
    assert!(rigid.p_if[0] > 1.0);
}

#[test]
fn dphidt_solve_agrees_with_finite_difference() {
    let mk = |pm| FluidParams {
        bubble_panels: 16,
        boundary: Boundary::CompliantPatch {
            radius: 2.0,
            panels: 12,
        },
        pressure: pm,
        dt_max: 0.002,
        dphi_max: 0.002,
        ..FluidParams::default()
    };
    let mut fd = FluidModel::new(mk(PressureMethod::FiniteDifference)).unwrap();
    let mut ds = FluidModel::new(mk(PressureMethod::DphiDtSolve)).unwrap();
    let mut a = fd.initial_state(None).unwrap();
    let mut b = ds.initial_state(None).unwrap();
    let z = vec![0.0; 13];
    for _ in 0..60 {
        let dt = fd.dt_next(&a);
        fd.step(&mut a, dt, &z, &z).unwrap();
        ds.step(&mut b, dt, &z, &z).unwrap();
    }
    // FD is the backward difference (first order, lagging half a step); compare loosely
    let (pa, pb) = (fd.interface_pressure(&a), ds.interface_pressure(&b));
    for j in 0..13 {
        assert!(
            (pa[j] - pb[j]).abs() < 0.02 * (pb[j] - 1.0).abs().max(0.05),
            "node {j}: {} vs {}",
            pa[j],
            pb[j]
        );
    }
}

#[test]
fn state_round_trip_and_errors() {
    let mut m = FluidModel::new(panels(12)).unwrap();
    let mut s = m.initial_state(None).unwrap();
    let dt = m.dt_next(&s);
    m.step(&mut s, dt, &[], &[]).unwrap();
    let b = fluid::fmu::state_bytes(&s);
    let s2 = fluid::fmu::state_from_bytes(&b).unwrap();
    assert_eq!(s, s2);
    assert!(fluid::fmu::state_from_bytes(&b[..b.len() - 3]).is_err());
    assert!(fluid::fmu::state_from_bytes(b"nope").is_err());
    let e = panels(2).validate().unwrap_err();
    let msg = e.to_string();
    assert!(
        msg.contains("bubble_panels") && msg.contains('2') && msg.contains(">= 4 and <= 2000"),
        "{msg}"
    );
    assert!(m.step(&mut s, -1.0, &[], &[]).is_err());
    assert!(m.step(&mut s, 0.01, &[1.0], &[0.0]).is_err());
}

#[test]
fn spline_tangential_derivative_runs() {
    let p = FluidParams {
        tangential: TangentialDerivative::Spline,
        ..rayleigh_params(24)
    };
    let res = run_to(p, 3.0);
    let c = collapse_of(&res);
    assert_rel("t_c", c.t_c, 0.914681, 5e-3);
}

#[test]
fn compliant_sphere_at_rest_matches_rigid_sphere() {
    let base = panels(16);
    let mut rigid = FluidModel::new(FluidParams {
        boundary: Boundary::RigidSphere {
            radius: 4.0,
            panels: 30,
        },
        ..base.clone()
    })
    .unwrap();
    let mut comp = FluidModel::new(FluidParams {
        boundary: Boundary::CompliantSphere {
            radius: 4.0,
            panels: 30,
        },
        ..base
    })
    .unwrap();
    assert_eq!(rigid.n_interface(), 0);
    assert_eq!(comp.n_interface(), 31);
    let (r_if, z_if) = comp.interface_nodes();
    assert_eq!((r_if[0], z_if[0]), (0.0, 0.0)); // north pole first
    at_rest_matches_rigid(&mut rigid, &mut comp, 30);
}

#[test]
fn accelerating_sphere_added_mass_pressure() {
    // a sphere of radius R accelerating outward (into the fluid) at a: P - P_inf = rho a R
    // (bubble far away, so its influence is small)
    let mk = || FluidParams {
        bubble_panels: 16,
        z0: 30.0,
        boundary: Boundary::CompliantSphere {
            radius: 4.0,
            panels: 40,
        },
        pressure: PressureMethod::DphiDtSolve,
        ..FluidParams::default()
    };
    let mut m0 = FluidModel::new(mk()).unwrap();
    let mut m1 = FluidModel::new(mk()).unwrap();
    let mut s0 = m0.initial_state(None).unwrap();
    let mut s1 = m1.initial_state(None).unwrap();
    let z = vec![0.0; 41];
    let one = vec![1.0; 41];
    let dt = 1e-4;
    m0.step(&mut s0, dt, &z, &z).unwrap();
    m1.step(&mut s1, dt, &z, &one).unwrap();
    let (p0, p1) = (m0.interface_pressure(&s0), m1.interface_pressure(&s1));
    for j in 0..41 {
        let dp = p1[j] - p0[j];
        assert!((dp - 4.0).abs() < 0.02 * 4.0, "node {j}: dP = {dp}");
    }
}

#[test]
fn smoothing_carries_the_gas_bubble_through_the_rebound() {
    let p = FluidParams {
        bubble_panels: 24,
        smoothing_interval: Some(5),
        ..FluidParams::default()
    };
    let res = run_to(p, 2.3);
    assert_eq!(res.end, "t_end");
    assert!(res.energy_drift < 1e-2, "drift {}", res.energy_drift);
    assert!(rel(res.first_min_after_max.1, 0.0883) < 5e-3);
}

/// Refinement of the free-field R_min against the Rayleigh-Plesset ODE with the same data:
/// straight panels with linear elements converge at second order (measured errors 8.40e-3,
/// 3.71e-3, 2.06e-3, 8.95e-4 at N = 16, 24, 32, 48: orders 2.02, 2.04, 2.06); asserted > 1.8 for
/// every refinement.
#[test]
fn refinement_free_field() {
    let rp = free_field_rayleigh_plesset();
    let mut prev: Option<(usize, f64)> = None;
    for n in [16usize, 24, 32, 48] {
        let res = run_uncoupled(panels(n), 1.87, 200_000).unwrap();
        let e = rel(res.first_min_after_max.1, rp.r_min);
        let order = prev.map(|(m, em)| (em / e).ln() / (n as f64 / m as f64).ln());
        println!(
            "FIG refinement N {n}: R_min {:.5} at {:.5}, error {e:.2e}{}",
            res.first_min_after_max.1,
            res.first_min_after_max.0,
            order.map_or(String::new(), |o| format!(", order {o:.2}"))
        );
        if let Some(order) = order {
            assert!(order > 1.8, "order {order} at N = {n}");
        }
        prev = Some((n, e));
    }
}

/// Image wall vs the report's paneled wall (40 graded panels to r = 100, closed by the missing
/// wall's solid angle): measured differences 5.5e-4 in z_c, 1.1e-4 in t_c (N = 24).
#[test]
fn image_vs_paneled_wall() {
    let run = |model| {
        let p = FluidParams {
            bubble_panels: 24,
            boundary: Boundary::RigidWall { model },
            ..FluidParams::default()
        };
        run_uncoupled(p, 3.0, 200_000).unwrap().collapse.unwrap()
    };
    let a = run(WallModel::Image);
    let b = run(WallModel::Panels {
        radius: 100.0,
        panels: 40,
    });
    println!(
        "FIG image z_c {:.5} t_c {:.5}; panels z_c {:.5} t_c {:.5}",
        a.z_c, a.t_c, b.z_c, b.t_c
    );
    assert!((a.z_c - b.z_c).abs() < 2e-3 && (a.t_c - b.t_c).abs() < 2e-3);
}

#[test]
fn energy_with_gravity_is_conserved() {
    // vapour bubble at rest with g = 0.2: KE + dP V - rho g V (z_c - z0) stays constant
    let res = run_to(rayleigh_in_gravity(), 0.85);
    println!(
        "energy drift with gravity (t = 0.85): {:.2e}",
        res.energy_drift
    );
    assert!(res.energy_drift < 1e-2, "drift {}", res.energy_drift);
    let free = run_to(rayleigh_params(24), 0.85);
    println!(
        "energy drift without gravity (t = 0.85): {:.2e}",
        free.energy_drift
    );
}

/// The Rayleigh collapse time on `n` panels of `surface` (with its own tangents), relative
/// error against 0.914681; `smoothing` keeps the default sphere smoothing.
fn rayleigh_error(n: usize, surface: Surface, smoothing: bool) -> f64 {
    let p = FluidParams {
        surface,
        tangential: match surface {
            Surface::Linear => TangentialDerivative::CentralDifference,
            Surface::Spline => TangentialDerivative::Spline,
        },
        sphere_smoothing: if smoothing {
            FluidParams::default().sphere_smoothing
        } else {
            None
        },
        ..rayleigh_params(n)
    };
    let res = run_to(p, 3.0);
    let c = res.collapse.expect("collapse");
    assert!(!c.projected, "N = {n} {surface:?}: {}", res.end);
    (c.t_c - 0.914681) / 0.914681
}

/// The spline surface's Rayleigh collapse converges faster in N. With the default sphere
/// smoothing (whose own error then dominates) the error of t_c falls as N^-4 from 8 to 16 panels
/// (measured -1.8e-3 -> -1.1e-4) and is -1.9e-6 at N = 32, where the linear panels' is -4.7e-4
/// (order 2.1 from 16). Without the smoothing the spline is within 2.4e-5 at N = 8 and 3.8e-6
/// at N = 16 (the step's error, dphi_max 0.01), and its self-convergence against N = 32 is of
/// order 4.1; the linear panels' error is the same with or without it (docs/PERFORMANCE.md
/// "Higher-order surfaces").
#[test]
fn spline_surface_rayleigh_collapse_converges_faster() {
    let s: Vec<f64> = [8, 16, 32]
        .iter()
        .map(|&n| rayleigh_error(n, Surface::Spline, true))
        .collect();
    let l: Vec<f64> = [16, 32]
        .iter()
        .map(|&n| rayleigh_error(n, Surface::Linear, true))
        .collect();
    println!("smoothed: spline N = 8, 16, 32: {s:?}; linear N = 16, 32: {l:?}");
    let order = (s[0] / s[1]).abs().log2();
    assert!(order > 3.5, "spline order {order} ({s:?})");
    assert!(s[2].abs() < 1e-5, "spline N = 32: {}", s[2]);
    let lin_order = (l[0] / l[1]).abs().log2();
    assert!(lin_order < 2.5 && l[1].abs() > 1e-4, "linear {l:?}");
    let u: Vec<f64> = [8, 16, 32]
        .iter()
        .map(|&n| rayleigh_error(n, Surface::Spline, false))
        .collect();
    println!("unsmoothed spline N = 8, 16, 32: {u:?}");
    assert!(u[0].abs() < 5e-5 && u[1].abs() < 1e-5, "{u:?}");
    let self_order = ((u[0] - u[2]) / (u[1] - u[2])).abs().log2();
    assert!(
        self_order > 3.5,
        "self-convergence order {self_order} ({u:?})"
    );
    let lin16 = rayleigh_error(16, Surface::Linear, false);
    assert!(
        lin16.abs() > 1e-3,
        "linear N = 16 without smoothing: {lin16}"
    );
}
