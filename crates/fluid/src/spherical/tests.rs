use super::*;
use crate::gas::GasModel;
use crate::image_model::k_rigid_sphere;
use crate::rayleigh_plesset;

fn run_to(m: &SphericalModel, s: &mut SphericalState, t: f64) {
    let n = m.n_interface();
    while s.t < t && s.status == Status::Running {
        let dt = m.dt_next(s).min(t - s.t);
        m.step(s, dt, &vec![0.0; n], &vec![0.0; n]).unwrap();
    }
}

/// docs/PHYSICS.md, "Validation cases", free_field: the spherical model in the free field is the
/// Rayleigh-Plesset equation; R at the reference's own sample times within 1e-6.
#[test]
fn free_field_is_rayleigh_plesset_to_1e_6() {
    let p = FluidParams {
        model: crate::BubbleModel::Spherical,
        ..FluidParams::default()
    };
    let m = SphericalModel::new(p.clone()).unwrap();
    let mut s = m.initial_state(None).unwrap();
    let v0 = p.gas.energy_start_speed(1.0, 1.0, 0.4, 1.0);
    let rp = rayleigh_plesset::integrate(p.gas, 1.0, 1.0, 0.4, v0, 5.0);
    let mut worst = 0.0f64;
    for &(t, r_ref, _) in rp.samples.iter().step_by(50) {
        if t <= s.t || t > rp.t_min - 1e-3 {
            continue;
        }
        run_to(&m, &mut s, t);
        assert_eq!(s.status, Status::Running, "at t = {t}");
        worst = worst.max((s.y[0] - r_ref).abs());
    }
    assert!(worst < 1e-6, "largest |R - R_RP| = {worst:e}");
    run_to(&m, &mut s, 5.0);
    assert_eq!(s.status, Status::MinimumVolume);
    let c = s.history.collapse.unwrap();
    assert!((c.t_c - rp.t_min).abs() < 1e-6, "{} {}", c.t_c, rp.t_min);
    assert!((s.y[0] - rp.r_min).abs() < 1e-6, "{} {}", s.y[0], rp.r_min);
    // the reference's maximum is its largest sample (steps of <= 5e-4 around it)
    assert!(
        (s.history.r_eq_max.0 - rp.r_max).abs() < 1e-6,
        "{:?} {}",
        s.history.r_eq_max,
        rp.r_max
    );
    assert!(
        (s.history.r_eq_max.1 - rp.t_max).abs() < 1e-5,
        "{:?} {}",
        s.history.r_eq_max,
        rp.t_max
    );
    // docs/PHYSICS.md's figures to their digits
    assert!((c.t_c - 1.8591).abs() < 5e-5, "t_min {}", c.t_c);
    assert!((s.y[0] - 0.0883).abs() < 5e-5, "R_min {}", s.y[0]);
    assert!((s.history.r_eq_max.0 - 1.0).abs() < 5e-4);
    assert!((s.history.r_eq_max.1 - 0.8978).abs() < 5e-4);
    assert!((c.z_c - 1.5).abs() < 1e-12, "z_c = {}", c.z_c);
}

/// Rayleigh's collapse time 0.914681 (vapour from rest), ended at R = 1e-3.
#[test]
fn rayleigh_collapse_time() {
    let p = FluidParams {
        gas: GasModel::Vapour { p_v: 0.0 },
        r0: 1.0,
        start: StartCondition::AtRest,
        r_eq_end: 1e-3,
        model: crate::BubbleModel::Spherical,
        ..FluidParams::default()
    };
    let m = SphericalModel::new(p).unwrap();
    let mut s = m.initial_state(None).unwrap();
    run_to(&m, &mut s, 2.0);
    assert_eq!(s.status, Status::MinimumVolume);
    let t_c = s.history.collapse.unwrap().t_c;
    assert!((s.y[0] - 1e-3).abs() < 1e-9, "R at the end {}", s.y[0]);
    // the rest of the collapse from R = 1e-3: (2/5) R / |R'| = 1.5e-8
    assert!((t_c - 0.914_681).abs() < 2e-6, "t_c = {t_c}");
}

/// With gravity the bubble rises and the energy KE + p_inf V + gas - rho g V (z - z0) is
/// conserved (docs/SPHERICAL.md, eq. S7).
#[test]
fn gravity_lifts_and_energy_is_conserved() {
    let p = FluidParams {
        gravity: Some(0.1),
        model: crate::BubbleModel::Spherical,
        ..FluidParams::default()
    };
    let m = SphericalModel::new(p).unwrap();
    let mut s = m.initial_state(None).unwrap();
    let e0 = m.diagnostics(&s).energy;
    let mut worst = 0.0f64;
    while s.status == Status::Running {
        let dt = m.dt_next(&s);
        m.step(&mut s, dt, &[], &[]).unwrap();
        worst = worst.max((m.diagnostics(&s).energy - e0).abs());
    }
    assert!(worst < 1e-7 * e0.abs(), "energy drift {worst:e} of {e0}");
    let c = s.history.collapse.unwrap();
    assert!(c.z_c > 1.5 + 0.05, "z_c = {}", c.z_c);
    assert!(m.diagnostics(&s).kelvin_impulse_z > 0.0);
}

fn sphere_model(panels: usize, compliant: bool) -> SphericalModel {
    let boundary = if compliant {
        Boundary::CompliantSphere {
            radius: 4.0,
            panels,
        }
    } else {
        Boundary::RigidSphere {
            radius: 4.0,
            panels,
        }
    };
    SphericalModel::new(FluidParams {
        boundary,
        model: crate::BubbleModel::Spherical,
        ..FluidParams::default()
    })
    .unwrap()
}

/// The panels' response to the bubble's source against the exact Neumann image of a sphere
/// (docs/PHYSICS.md, "Independent checks": source a/d at a^2/d plus a line sink): its potential and
/// its axial velocity at the bubble centre, converging with the panel count.
#[test]
fn rigid_sphere_response_is_the_exact_image() {
    let (a, d) = (4.0f64, 5.5f64);
    let k_exact = k_rigid_sphere(a, d);
    let xs = a * a / d;
    // d/ds of the image potential on the axis at s = d (s from the sphere centre)
    let dk_exact = -(a / d) / (d - xs).powi(2) - (1.0 / d - 1.0 / (d - xs)) / a;
    let mut errs = vec![];
    for n in [30, 60, 120] {
        let m = sphere_model(n, false);
        let r = m.response(1.5, &[]);
        // source -q/r: the image potential is -k q, its velocity -q dk/ds (up = +s)
        let (ek, eu) = (
            (r.k[0] + k_exact).abs() / k_exact,
            (r.u[0] + dk_exact).abs() / dk_exact.abs(),
        );
        errs.push((ek, eu));
    }
    // measured: 2.5e-3 and 5.4e-4 at 60 panels, second order
    assert!(errs[1].0 < 3e-3 && errs[1].1 < 1e-3, "{errs:?}");
    assert!(
        errs[2].0 < errs[1].0 / 3.0 && errs[2].1 < errs[1].1 / 3.0,
        "{errs:?}"
    );
}

/// The flat wall's image: k = 1/(2h); the bubble is drawn to the wall (Bjerknes) and its
/// period is longer than the free field's.
#[test]
fn rigid_wall_image_attracts_and_slows() {
    let m = SphericalModel::new(FluidParams {
        boundary: Boundary::RigidWall {
            model: crate::WallModel::Image,
        },
        model: crate::BubbleModel::Spherical,
        ..FluidParams::default()
    })
    .unwrap();
    let r = m.response(1.5, &[]);
    assert!((r.k[0] + 1.0 / 3.0).abs() < 1e-15);
    let mut s = m.initial_state(None).unwrap();
    run_to(&m, &mut s, 5.0);
    let c = s.history.collapse.unwrap();
    assert!(c.z_c < 1.4, "z_c = {}", c.z_c);
    assert!(c.t_c > 1.9 && c.t_c < 2.2, "t_c = {}", c.t_c);
}

/// A compliant sphere held still is the rigid sphere (same path, bit for bit), the rigid start
/// is the limit of a heavy structure, and a light structure lowers the start pressure's
/// deviation from p_inf (m -> 0 gives p = p_inf).
#[test]
fn compliant_sphere_at_rest_is_the_rigid_sphere() {
    let (mr, mc) = (sphere_model(30, false), sphere_model(30, true));
    let (mut sr, mut sc) = (
        mr.initial_state(None).unwrap(),
        mc.initial_state(None).unwrap(),
    );
    let z = vec![0.0; 31];
    for _ in 0..20 {
        let dt = mr.dt_next(&sr);
        mr.step(&mut sr, dt, &[], &[]).unwrap();
        mc.step(&mut sc, dt, &z, &z).unwrap();
    }
    assert_eq!(sr.y, sc.y);
    let rigid = mc.initial_state(None).unwrap();
    let heavy = mc.initial_state(Some(&[1e12; 31])).unwrap();
    let light = mc.initial_state(Some(&[1e-3; 31])).unwrap();
    for j in 0..31 {
        assert!((heavy.p_if[j] - rigid.p_if[j]).abs() < 1e-9);
        assert!((light.p_if[j] - 1.0).abs() < (rigid.p_if[j] - 1.0).abs());
    }
    assert!(mc.initial_state(Some(&[1.0; 3])).is_err());
}

/// The interface pressure p = p_inf - rho dphi/dt against a difference of the node potential
/// over steps (the analytic rate is the limit of the BEM's Eq. 18 corrected).
#[test]
fn interface_pressure_is_the_rate_of_the_node_potential() {
    let m = sphere_model(30, true);
    let mut s = m.initial_state(None).unwrap();
    // continuous from the start's vn = 0
    let vn = vec![0.0; 31];
    let slope = vec![2e-2; 31];
    m.step(&mut s, 0.05, &vn, &slope).unwrap();
    let before = s.clone();
    let h = 1e-5;
    let vn1: Vec<f64> = vn.iter().zip(&slope).map(|(a, b)| a + b * 0.05).collect();
    let mut a = before.clone();
    m.step(&mut a, h, &vn1, &slope).unwrap();
    for j in [0, 10, 30] {
        let fd = (a.phi_struct[j] - before.phi_struct[j]) / h;
        let p_mid = 0.5 * (a.p_if[j] + before.p_if[j]);
        assert!(
            (p_mid - (1.0 - fd)).abs() < 1e-6 * (1.0 - fd).abs().max(1e-3),
            "node {j}: {p_mid} vs {}",
            1.0 - fd
        );
    }
}

#[test]
fn bad_input_and_ended_runs_are_refused() {
    let m = sphere_model(12, true);
    let mut s = m.initial_state(None).unwrap();
    let z = [0.0; 13];
    assert!(m.step(&mut s, 1e-3, &z[..3], &z).is_err());
    assert!(m.step(&mut s, 0.0, &z, &z).is_err());
    assert!(m.step(&mut s, 1e-3, &[f64::NAN; 13], &z).is_err());
    assert_eq!(s, m.initial_state(None).unwrap());
    s.status = Status::MinimumVolume;
    assert!(matches!(
        m.step(&mut s, 1e-3, &z, &z),
        Err(FluidError::Terminated(_))
    ));
}

/// A held input (the implicit schemes' interpolation 0) acts through its jump from the velocity
/// the state last saw, spread over the step as the BEM's Eq. 18 does: the same pressure as the
/// linear input between the same end values, to the step's difference in the bubble's motion.
/// (Before, a held input's acceleration was taken as 0 and a light structure lost its added
/// mass: at M* = 10 the peak displacement was 2.7 times the BEM's.)
#[test]
fn a_held_input_acts_through_its_jump() {
    let m = sphere_model(30, true);
    let s0 = m.initial_state(None).unwrap();
    let dt = 1e-3;
    let v1 = vec![0.02; 31];
    let (mut held, mut linear) = (s0.clone(), s0.clone());
    m.step(&mut held, dt, &v1, &[0.0; 31]).unwrap();
    let slope: Vec<f64> = v1.iter().map(|v| v / dt).collect();
    m.step(&mut linear, dt, &[0.0; 31], &slope).unwrap();
    let mut rigid = s0.clone();
    m.step(&mut rigid, dt, &[0.0; 31], &[0.0; 31]).unwrap();
    for j in [0, 15, 30] {
        let added = held.p_if[j] - rigid.p_if[j];
        assert!(added.abs() > 1.0, "node {j}: the jump's pressure {added}");
        assert!(
            (held.p_if[j] - linear.p_if[j]).abs() < 2e-2 * added.abs(),
            "node {j}: held {} linear {}",
            held.p_if[j],
            linear.p_if[j]
        );
    }
}

/// A held input's jump at a step's start that turns R' from negative to positive passes the
/// volume minimum at once: the run ends there (not in a rebound), and the pressure spreads the
/// jump over the step asked for, not over the sliver before the event (which once made the
/// implicit coupling at M* = 56 diverge).
#[test]
fn a_minimum_passed_in_a_held_inputs_jump_is_caught() {
    let m = sphere_model(30, true);
    let z = vec![0.0; 31];
    let mut s = m.initial_state(None).unwrap();
    loop {
        let mut next = s.clone();
        m.step(&mut next, m.dt_next(&s), &z, &z).unwrap();
        if next.status != Status::Running {
            break;
        }
        s = next;
    }
    let r0 = m.motion(&s.y, &z).rdot;
    assert!(r0 < 0.0);
    // R' is affine in vn: the uniform inward jump that turns it to +|R'|
    let r1 = m.motion(&s.y, &vec![-1.0; 31]).rdot;
    let jump = vec![-2.0 * r0.abs() / (r1 - r0); 31];
    assert!(m.motion(&s.y, &jump).rdot > 0.0);
    let (t0, dt) = (s.t, 1e-3);
    m.step(&mut s, dt, &jump, &z).unwrap();
    assert_eq!(s.status, Status::MinimumVolume);
    let c = s.history.collapse.unwrap();
    assert!(c.t_c - t0 < 1e-9 * dt, "t_c - t0 = {:e}", c.t_c - t0);
    // the jump over dt: p - p_inf of the order rho |B| jump / dt, not jump / (t_c - t0)
    let scale = 10.0 * jump[0].abs() / dt;
    assert!(
        s.p_if.iter().all(|p| (p - 1.0).abs() < scale),
        "{:?}",
        &s.p_if[..3]
    );
}

/// A step computes the panel rows of each centre height once: the six stages, the step's end
/// and the pressure's two difference heights; its start and the reads of the motion at its end
/// reuse them. A reused geometry gives the results of a recomputed one to the bit: a model
/// whose cache holds only other heights takes the same steps.
#[test]
fn a_step_computes_each_height_once_and_reuse_is_exact() {
    let m = sphere_model(30, true);
    let cold = sphere_model(30, true);
    let mut s = m.initial_state(None).unwrap();
    let slope = vec![1e-2; 31];
    for k in 0..6 {
        let mut other = s.clone();
        let (dt, vn) = (m.dt_next(&s), s.vn.clone());
        let before = geometry_evaluations();
        m.step(&mut s, dt, &vn, &slope).unwrap();
        let _ = (m.motion_of(&s), m.diagnostics(&s));
        let used = geometry_evaluations() - before;
        // the first step also computes its start
        assert!(used <= if k == 0 { 10 } else { 9 }, "step {k}: {used}");
        for j in 0..GEOMETRY_CACHE {
            let _ = cold.motion(&[0.4, 0.0, 2.0 + 0.01 * j as f64, 0.0], &vn);
        }
        cold.step(&mut other, dt, &vn, &slope).unwrap();
        assert_eq!(other, s, "step {k}");
    }
}

/// The worst difference between the step Jacobian and central differences of whole steps
/// (held inputs `vn +- eps e_j`, `eps` = 1e-3: the step is affine in `vn` to far below the
/// bound, and smaller differences meet the error controller's decisions, 1e-4 of the largest
/// entry at `eps` = 1e-6) relative to the largest entry, for the step of `dt_scale dt_next` from
/// the first state at or after `t_dev` (a held input, 1.1 times the one before: a jump).
fn jacobian_error(m: &SphericalModel, t_dev: f64, dt_scale: f64) -> (f64, f64) {
    let n = m.n_interface();
    let mut s = m.initial_state(Some(&vec![2.0; n])).unwrap();
    let vn: Vec<f64> = (0..n).map(|i| 0.02 * (1.0 - i as f64 / n as f64)).collect();
    let zero = vec![0.0; n];
    while s.t < t_dev || s.steps < 3 {
        let dt = m.dt_next(&s);
        m.step(&mut s, dt, &vn, &zero).unwrap();
    }
    let start = s.clone();
    let dt = m.dt_next(&s) * dt_scale;
    let vn2: Vec<f64> = vn.iter().map(|v| 1.1 * v).collect();
    m.step(&mut s, dt, &vn2, &zero).unwrap();
    let mut jac = vec![0.0; n * n];
    let before = geometry_evaluations();
    m.pressure_jacobian(&s, &mut jac).unwrap();
    assert_eq!(
        geometry_evaluations(),
        before,
        "the Jacobian computed panel integrals"
    );
    let eps = 1e-3;
    let (mut worst, mut largest) = (0.0f64, 0.0f64);
    for j in 0..n {
        let mut ends = [vec![], vec![]];
        for (k, sign) in [1.0, -1.0].into_iter().enumerate() {
            let mut st = start.clone();
            let mut v = vn2.clone();
            v[j] += sign * eps;
            m.step(&mut st, dt, &v, &zero).unwrap();
            ends[k] = st.p_if.clone();
        }
        for i in 0..n {
            let fd = (ends[0][i] - ends[1][i]) / (2.0 * eps);
            worst = worst.max((fd - jac[j * n + i]).abs());
            largest = largest.max(fd.abs());
        }
    }
    (worst / largest, dt)
}

/// The step Jacobian (jacobian.rs) against central differences of whole steps on the compliant
/// sphere: every pressure's response to every velocity, near the start, growing, at the maximum
/// and collapsing. What it leaves out (the end state's response) is second order in the step:
/// halving the step quarters the relative difference (the direct term `L / dt` alone leaves a
/// first-order part: 5.6e-3 at the first developed state). Measured at dt_next (dt_max = 1e-2 after the start)
/// from t = 5e-4, 0.063 (the gas still stiff), 0.50, 1.50: 1.6e-6, 4.2e-4, 8.2e-5, 1.2e-4; from
/// 0.063 at dt / 2 and dt / 4: 1.2e-4, 3.4e-5. The bound is the worst with a margin of 2.4.
#[test]
fn the_step_jacobian_matches_differences_of_whole_steps() {
    let m = sphere_model(30, true);
    for t_dev in [0.0, 0.06, 0.5, 1.5] {
        let (e, dt) = jacobian_error(&m, t_dev, 1.0);
        assert!(
            e < 1e-3,
            "t = {t_dev}, dt = {dt:e}: {e:e} of the largest entry"
        );
    }
    let errs: Vec<f64> = [1.0, 0.5, 0.25]
        .iter()
        .map(|&f| jacobian_error(&m, 0.06, f).0)
        .collect();
    assert!(
        errs[1] < errs[0] / 3.0 && errs[2] < errs[1] / 3.0,
        "not second order in the step: {errs:?}"
    );
}

/// The Jacobian is refused before a step, after a step that ended the run, and for the wrong
/// size; a rigid boundary has an empty one.
#[test]
fn the_step_jacobian_needs_a_step() {
    let m = sphere_model(12, true);
    let mut s = m.initial_state(None).unwrap();
    let mut jac = vec![0.0; 13 * 13];
    assert!(m.pressure_jacobian(&s, &mut jac).is_err());
    let z = [0.0; 13];
    m.step(&mut s, 1e-4, &z, &z).unwrap();
    m.pressure_jacobian(&s, &mut jac).unwrap();
    assert!(jac.iter().all(|x| x.is_finite()) && jac[0] != 0.0);
    assert!(m.pressure_jacobian(&s, &mut jac[..3]).is_err());
    s.status = Status::MinimumVolume;
    assert!(m.pressure_jacobian(&s, &mut jac).is_err());
    let rigid = sphere_model(12, false);
    let mut s = rigid.initial_state(None).unwrap();
    rigid.step(&mut s, 1e-4, &[], &[]).unwrap();
    rigid.pressure_jacobian(&s, &mut []).unwrap();
}

/// The weights' derivative in the centre height, taken in the same pass as the weights, against
/// central differences of the weights (the model's former way, over `z +- 1e-4 z`): within 1e-8
/// of the largest entry at heights far from and near the compliant sphere, with a patch in a
/// wall (the image) too; the weights are those of `weights` to the bit. Measured 5.2e-9, 3.4e-10,
/// 3.1e-11 (sphere) and 5.0e-9, 4.4e-9, 1.2e-9 (patch): the difference quotient's truncation,
/// `(delta / d)^2` for a distance `d` to the panels, largest far away where `delta` is largest.
#[test]
fn the_weights_derivative_matches_differences_of_the_weights() {
    let patch = SphericalModel::new(FluidParams {
        boundary: Boundary::CompliantPatch {
            radius: 1.5,
            panels: 12,
        },
        model: crate::BubbleModel::Spherical,
        ..FluidParams::default()
    })
    .unwrap();
    for (m, heights) in [
        (sphere_model(30, true), [1.5, 0.4, 0.12]),
        (patch, [1.5, 0.6, 0.2]),
    ] {
        let ns = m.rs.len();
        let row = || vec![0.0; ns];
        for z in heights {
            let delta = 1e-4 * z;
            let (mut w, mut wd, mut gx, mut hx, mut dgx, mut dhx) =
                (row(), row(), row(), row(), row(), row());
            m.weights_and_derivative(
                z,
                delta,
                (&mut w, &mut wd),
                (&mut gx, &mut hx),
                (&mut dgx, &mut dhx),
            );
            let (mut w0, mut wp, mut wm) = (row(), row(), row());
            m.weights(z, &mut w0, &mut gx, &mut hx);
            assert_eq!(w, w0, "z = {z}");
            m.weights(z + delta, &mut wp, &mut gx, &mut hx);
            m.weights(z - delta, &mut wm, &mut gx, &mut hx);
            let scale = wd.iter().fold(0.0f64, |a, x| a.max(x.abs()));
            let worst = (0..ns)
                .map(|j| ((wp[j] - wm[j]) / (2.0 * delta) - wd[j]).abs())
                .fold(0.0f64, f64::max);
            assert!(worst <= 1e-8 * scale, "z = {z}: {worst:e} of {scale:e}");
        }
    }
}
