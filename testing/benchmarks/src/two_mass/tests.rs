use super::*;
use crate::test_util::{find, instance};
use fmi2_slave::{Model, NullLog};

fn damped() -> Params {
    Params {
        m1: 1.0,
        m2: 2.0,
        k1: 1.0,
        k2: 3.0,
        kc: 10.0,
        c1: 0.1,
        c2: 0.2,
        cc: 0.3,
        u1_0: 1.0,
        v1_0: 0.3,
        u2_0: -0.5,
        v2_0: 0.0,
    }
}

/// Classical RK4 on x' = A x: the independent reference for the closed form.
fn rk4(p: &Params, t_end: f64, h: f64) -> [f64; 4] {
    let a = p.system_matrix();
    let mut x = p.initial_state();
    let n = (t_end / h).round() as usize;
    let axpy = |x: &[f64; 4], k: &[f64; 4], s: f64| {
        let mut y = *x;
        for i in 0..4 {
            y[i] += s * k[i];
        }
        y
    };
    for _ in 0..n {
        let k1 = mat_vec(&a, &x);
        let k2 = mat_vec(&a, &axpy(&x, &k1, 0.5 * h));
        let k3 = mat_vec(&a, &axpy(&x, &k2, 0.5 * h));
        let k4 = mat_vec(&a, &axpy(&x, &k3, h));
        for i in 0..4 {
            x[i] += h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
    }
    x
}

fn max_diff(a: &[f64; 4], b: &[f64; 4]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(a, b)| (a - b).abs())
        .fold(0.0, f64::max)
}

fn tuple(x: (f64, f64, f64, f64)) -> [f64; 4] {
    [x.0, x.1, x.2, x.3]
}

#[test]
fn closed_form_matches_fine_rk4() {
    for p in [Params::default(), damped()] {
        for t in [0.7, 5.0] {
            let exact = tuple(closed_form(&p, t));
            let reference = rk4(&p, t, 5e-4);
            let e = max_diff(&exact, &reference);
            assert!(e < 1e-10, "t = {t}, {p:?}: |closed form - RK4| = {e:e}");
        }
    }
}

#[test]
fn modal_solution_and_matrix_exponential_agree() {
    let mut p = Params::default();
    for (u2_0, v1_0, m2) in [(0.0, 0.0, 1.0), (0.4, -1.0, 3.0)] {
        p.u2_0 = u2_0;
        p.v1_0 = v1_0;
        p.m2 = m2;
        for t in [0.0, 0.3, 2.0, 10.0] {
            let e = max_diff(&modal_solution(&p, t), &expm_solution(&p, t));
            assert!(e < 1e-11, "t = {t}: {e:e}");
        }
    }
    // A rigid-body mode (no wall springs): the limit sin(omega t)/omega -> t.
    p.k1 = 0.0;
    p.k2 = 0.0;
    let e = max_diff(&modal_solution(&p, 3.0), &expm_solution(&p, 3.0));
    assert!(e < 1e-11, "rigid-body mode: {e:e}");
}

/// u(t) of m u'' + k u = F sin(w t) from (u0, v0) (undamped, k != m w^2).
fn forced_exact(m: f64, k: f64, f: f64, w: f64, u0: f64, v0: f64, t: f64) -> f64 {
    let om = (k / m).sqrt();
    let a = f / (k - m * w * w);
    let d = (v0 - w * a) / om;
    u0 * (om * t).cos() + d * (om * t).sin() + a * (w * t).sin()
}

/// Largest error over [0, 5] of participant A driven by u2(t) = sin(w t), v2 = w cos(w t)
/// (cc = 0, so only u2 matters): with `interpolate`, the input derivative is the chord slope over
/// the step.
fn error_a(h: f64, interpolate: bool) -> f64 {
    let w = 2.0;
    let t_end = 5.0;
    let mut a: TwoMassA = instance();
    a.exit_initialization_mode(&NullLog).unwrap();
    let n = (t_end / h).round() as usize;
    let p = Params::default();
    let mut err = 0.0f64;
    for i in 0..n {
        let t = i as f64 * h;
        let (x0, x1) = ((w * t).sin(), (w * (t + h)).sin());
        a.set_real(vr_a::X, x0).unwrap();
        a.set_real(vr_a::X + 1, w * (w * t).cos()).unwrap();
        if interpolate {
            a.set_real_input_derivative(vr_a::X, 1, (x1 - x0) / h)
                .unwrap();
        }
        a.do_step(t, h, &NullLog).unwrap();
        let exact = forced_exact(p.m1, p.k1 + p.kc, p.kc, w, p.u1_0, p.v1_0, t + h);
        err = err.max((a.get_real(vr_a::U1).unwrap() - exact).abs());
    }
    err
}

/// Largest error over [0, 5] of participant B driven by y(t) = sin(w t).
fn error_b(h: f64, interpolate: bool) -> f64 {
    let w = 2.0;
    let t_end = 5.0;
    let mut b: TwoMassB = instance();
    b.set_real(vr_b::U2_0, 0.5).unwrap();
    b.exit_initialization_mode(&NullLog).unwrap();
    let n = (t_end / h).round() as usize;
    let mut err = 0.0f64;
    for i in 0..n {
        let t = i as f64 * h;
        let (y0, y1) = ((w * t).sin(), (w * (t + h)).sin());
        b.set_real(vr_b::Y, y0).unwrap();
        if interpolate {
            b.set_real_input_derivative(vr_b::Y, 1, (y1 - y0) / h)
                .unwrap();
        }
        b.do_step(t, h, &NullLog).unwrap();
        let exact = forced_exact(1.0, 1.0, 1.0, w, 0.5, 0.0, t + h);
        err = err.max((b.get_real(vr_b::X).unwrap() - exact).abs());
    }
    err
}

fn observed_orders(err: impl Fn(f64) -> f64) -> Vec<f64> {
    let e: Vec<f64> = [0.02, 0.01, 0.005].iter().map(|&h| err(h)).collect();
    e.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

#[test]
fn each_side_is_second_order_with_interpolated_input_and_first_order_with_held_input() {
    for (name, orders) in [
        ("A interpolated", observed_orders(|h| error_a(h, true))),
        ("B interpolated", observed_orders(|h| error_b(h, true))),
    ] {
        for q in orders {
            assert!((q - 2.0).abs() < 0.1, "{name}: observed order {q}");
        }
    }
    for (name, orders) in [
        ("A held", observed_orders(|h| error_a(h, false))),
        ("B held", observed_orders(|h| error_b(h, false))),
    ] {
        for q in orders {
            assert!((q - 1.0).abs() < 0.15, "{name}: observed order {q}");
        }
    }
}

#[test]
fn monolithic_is_second_order_against_the_closed_form() {
    for p in [Params::default(), damped()] {
        let t_end = 5.0;
        let errs: Vec<f64> = [0.02, 0.01, 0.005]
            .iter()
            .map(|&h| {
                let traj = monolithic(&p, h, t_end);
                let (t, x) = *traj.last().unwrap();
                assert!((t - t_end).abs() < 1e-12);
                max_diff(&x, &tuple(closed_form(&p, t_end)))
            })
            .collect();
        for w in errs.windows(2) {
            let q = (w[0] / w[1]).log2();
            assert!((q - 2.0).abs() < 0.1, "{errs:?}: order {q}");
        }
    }
}

#[test]
fn monolithic_lands_on_t_end_with_a_shorter_last_step() {
    let traj = monolithic(&Params::default(), 0.3, 1.0);
    let t: Vec<f64> = traj.iter().map(|s| s.0).collect();
    assert_eq!(t.len(), 5);
    assert!((t[3] - 0.9).abs() < 1e-15 && t[4] == 1.0);
}

/// Serial implicit coupling with linear interpolation of both inputs, iterated to convergence in
/// every window (restoring both states between iterations): it must reproduce the monolithic
/// trapezoidal rule, which is what makes [`monolithic`] the reference of implicit schemes.
#[test]
fn converged_implicit_coupling_reproduces_the_monolithic_solution() {
    for p in [Params::default(), damped()] {
        let mut a: TwoMassA = instance();
        let mut b: TwoMassB = instance();
        for (r, x) in [
            (vr_a::M1, p.m1),
            (vr_a::K1, p.k1),
            (vr_a::C1, p.c1),
            (vr_a::KC, p.kc),
            (vr_a::CC, p.cc),
            (vr_a::U1_0, p.u1_0),
            (vr_a::V1_0, p.v1_0),
        ] {
            a.set_real(r, x).unwrap();
        }
        for (r, x) in [
            (vr_b::M2, p.m2),
            (vr_b::K2, p.k2),
            (vr_b::C2, p.c2),
            (vr_b::U2_0, p.u2_0),
            (vr_b::V2_0, p.v2_0),
        ] {
            b.set_real(r, x).unwrap();
        }
        a.exit_initialization_mode(&NullLog).unwrap();
        b.exit_initialization_mode(&NullLog).unwrap();
        let h = 0.01;
        let reference = monolithic(&p, h, 2.0);
        let bx = |b: &TwoMassB| {
            [
                b.get_real(vr_b::X).unwrap(),
                b.get_real(vr_b::X + 1).unwrap(),
            ]
        };
        for (i, (_, x_ref)) in reference.iter().enumerate().skip(1) {
            let t = (i - 1) as f64 * h;
            let x_i = bx(&b);
            a.set_real(vr_a::X, x_i[0]).unwrap();
            a.set_real(vr_a::X + 1, x_i[1]).unwrap();
            let y_i = a.get_real(vr_a::Y).unwrap();
            let (sa, sb) = (a.get_state(), b.get_state());
            let mut guess = x_i;
            let mut converged = false;
            for _ in 0..60 {
                a.set_state(&sa);
                b.set_state(&sb);
                for k in 0..2 {
                    a.set_real(vr_a::X + k, x_i[k as usize]).unwrap();
                    let slope = (guess[k as usize] - x_i[k as usize]) / h;
                    a.set_real_input_derivative(vr_a::X + k, 1, slope).unwrap();
                }
                a.do_step(t, h, &NullLog).unwrap();
                let y_end = a.get_real(vr_a::Y).unwrap();
                b.set_real(vr_b::Y, y_i).unwrap();
                b.set_real_input_derivative(vr_b::Y, 1, (y_end - y_i) / h)
                    .unwrap();
                b.do_step(t, h, &NullLog).unwrap();
                let x_new = bx(&b);
                let change = (x_new[0] - guess[0]).abs().max((x_new[1] - guess[1]).abs());
                guess = x_new;
                if change < 1e-15 {
                    converged = true;
                    break;
                }
            }
            assert!(converged, "window {i} did not converge");
            let x = [
                a.get_real(vr_a::U1).unwrap(),
                a.get_real(vr_a::V1).unwrap(),
                guess[0],
                guess[1],
            ];
            let e = max_diff(&x, x_ref);
            assert!(e < 1e-12, "window {i}: |coupled - monolithic| = {e:e}");
        }
    }
}

#[test]
fn a_repeated_step_after_state_restore_is_bit_identical() {
    let mut a: TwoMassA = instance();
    let mut b: TwoMassB = instance();
    a.exit_initialization_mode(&NullLog).unwrap();
    b.exit_initialization_mode(&NullLog).unwrap();
    let h = 0.01;
    for i in 0..5 {
        let t = i as f64 * h;
        a.set_real(vr_a::X, 0.1 * i as f64).unwrap();
        a.set_real_input_derivative(vr_a::X, 1, 0.3).unwrap();
        a.do_step(t, h, &NullLog).unwrap();
        b.set_real(vr_b::Y, a.get_real(vr_a::Y).unwrap()).unwrap();
        b.set_real_input_derivative(vr_b::Y, 1, -2.0).unwrap();
        b.do_step(t, h, &NullLog).unwrap();
    }
    let (sa, sb) = (a.get_state(), b.get_state());
    let run = |a: &mut TwoMassA, b: &mut TwoMassB| {
        a.do_step(0.05, h, &NullLog).unwrap();
        b.do_step(0.05, h, &NullLog).unwrap();
        [vr_a::Y, vr_a::U1, vr_a::V1]
            .iter()
            .map(|&r| a.get_real(r).unwrap().to_bits())
            .chain(
                [vr_b::X, vr_b::X + 1]
                    .iter()
                    .map(|&r| b.get_real(r).unwrap().to_bits()),
            )
            .collect::<Vec<u64>>()
    };
    let first = run(&mut a, &mut b);
    a.set_state(&sa);
    b.set_state(&sb);
    assert_eq!(run(&mut a, &mut b), first);
    // And through the serialised form.
    let sa2 = TwoMassA::deserialize_state(&TwoMassA::serialize_state(&sa)).unwrap();
    let sb2 = TwoMassB::deserialize_state(&TwoMassB::serialize_state(&sb)).unwrap();
    assert_eq!((&sa2.params, &sa2.model), (&sa.params, &sa.model));
    assert_eq!((&sb2.params, &sb2.model), (&sb.params, &sb.model));
    a.set_state(&sa2);
    b.set_state(&sb2);
    assert_eq!(run(&mut a, &mut b), first);
    assert!(TwoMassA::deserialize_state(&[0u8; 7]).is_err());
}

#[test]
fn initial_outputs_are_valid_after_exit_initialization() {
    let mut a: TwoMassA = instance();
    let mut b: TwoMassB = instance();
    b.set_real(vr_b::U2_0, 0.25).unwrap();
    a.exit_initialization_mode(&NullLog).unwrap();
    b.exit_initialization_mode(&NullLog).unwrap();
    assert_eq!(b.get_real(vr_b::X).unwrap(), 0.25);
    // The host hands B's initial u2 to A after initialisation: y[1] follows.
    a.set_real(vr_a::X, b.get_real(vr_b::X).unwrap()).unwrap();
    assert_eq!(a.get_real(vr_a::Y).unwrap(), 10.0 * (1.0 - 0.25));
}

#[test]
fn bad_parameters_are_model_errors() {
    let mut a: TwoMassA = instance();
    assert!(a.set_real(vr_a::M1, 0.0).is_err());
    assert!(a.set_real(vr_a::M1, f64::NAN).is_err());
    assert!(a.set_real(vr_a::KC, -1.0).is_err());
    assert!(a.set_real(vr_a::X, f64::INFINITY).is_err());
    let mut b: TwoMassB = instance();
    assert!(b.set_real(vr_b::M2, -2.0).is_err());
    assert!(b.set_real(vr_b::C2, -0.1).is_err());
    assert!(b.set_real_input_derivative(vr_b::Y, 2, 1.0).is_err());
    let p = Params {
        m2: 0.0,
        ..Params::default()
    };
    assert!(p.validate().is_err());
}

#[test]
fn descriptions_follow_the_naming_contract() {
    let da = TwoMassA::describe(None).unwrap();
    let db = TwoMassB::describe(None).unwrap();
    use fmi2_slave::Causality::{Input, Output};
    assert_eq!(find(&da, "x[1]"), (vr_a::X, Input));
    assert_eq!(find(&da, "x[2]"), (vr_a::X + 1, Input));
    assert_eq!(find(&da, "y[1]"), (vr_a::Y, Output));
    assert_eq!(find(&db, "y[1]"), (vr_b::Y, Input));
    assert_eq!(find(&db, "x[1]"), (vr_b::X, Output));
    assert_eq!(find(&db, "x[2]"), (vr_b::X + 1, Output));
    assert!(da.can_interpolate_inputs && db.can_interpolate_inputs);
}

/// The parameters' value references follow from their order in `Side::PARAMS`: they are the
/// published constants of `vr_a` and `vr_b`, and each participant has only its own.
#[test]
fn parameter_value_references_are_the_published_constants() {
    use fmi2_slave::Causality::Parameter;
    let da = TwoMassA::describe(None).unwrap();
    let db = TwoMassB::describe(None).unwrap();
    let a = [
        ("m1", vr_a::M1),
        ("k1", vr_a::K1),
        ("c1", vr_a::C1),
        ("kc", vr_a::KC),
        ("cc", vr_a::CC),
        ("u1_0", vr_a::U1_0),
        ("v1_0", vr_a::V1_0),
    ];
    let b = [
        ("m2", vr_b::M2),
        ("k2", vr_b::K2),
        ("c2", vr_b::C2),
        ("u2_0", vr_b::U2_0),
        ("v2_0", vr_b::V2_0),
    ];
    for (d, expected) in [(&da, &a[..]), (&db, &b[..])] {
        for &(name, vr) in expected {
            assert_eq!(find(d, name), (vr, Parameter), "{name}");
        }
        let n = d.variables.iter().filter(|v| v.causality == Parameter);
        assert_eq!(n.count(), expected.len());
    }
}
