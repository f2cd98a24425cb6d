//! The coupling schemes on the benchmark pairs: order of accuracy on the two-mass oscillator
//! against its closed form, the implicit schemes against the monolithic solution, the explicit
//! stability limit, the elastic tube's iterations per window (preCICE: about 8.6 with IQN-ILS
//! reusing 8 windows), and the FMU path against the in-process one.

use benchmarks::two_mass::Params;
use scheme_study::*;

const HS: [f64; 3] = [0.01, 0.005, 0.0025];

/// Every scheme converges at its expected order: 1 with zero-order inputs (lagged or held),
/// 2 with first-order extrapolation (explicit) or interpolation (implicit).
#[test]
fn every_scheme_converges_at_its_order_on_the_two_mass_oscillator() {
    let p = Params::default();
    for case in order_cases() {
        let errs: Vec<f64> = HS
            .iter()
            .map(|&h| two_mass_errors(&p, &case.coupling, h, 10.0).0)
            .collect();
        let o = orders(&errs);
        let c = &case.coupling;
        let expected = if c.scheme.is_implicit() {
            c.interpolation_order() as f64 + 1.0
        } else {
            c.extrapolation_order() as f64 + 1.0
        };
        for oi in &o {
            assert!(
                (oi - expected).abs() < 0.25,
                "{}: errors {errs:?}, orders {o:?}, expected {expected}",
                case.label
            );
        }
    }
}

/// Converged to 1e-13 with linear interpolation, both implicit schemes reproduce the monolithic
/// trapezoidal solution of the whole system (each side integrates with the trapezoidal rule).
#[test]
fn converged_implicit_schemes_reproduce_the_monolithic_solution() {
    let p = Params::default();
    for case in order_cases()
        .into_iter()
        .filter(|c| c.coupling.scheme.is_implicit() && c.coupling.interpolation_order() == 1)
    {
        let d = two_mass_vs_monolithic(&p, &case.coupling, 0.005, 10.0);
        assert!(d < 1e-10, "{}: {d:e}", case.label);
    }
}

/// The report's explicit scheme is stable below its limit and not above it (measured limit
/// h omega_max = 0.092 at m2 = m1 with wall dampers 0.1), where the implicit scheme stays stable
/// at ten times the step.
#[test]
fn explicit_scheme_has_a_step_limit_the_implicit_one_does_not() {
    let p = limits_params(1.0);
    let w = omega_max(&p);
    let explicit = &order_cases()[0].coupling;
    let steps = |h: f64| (200.0 * 2.0 * std::f64::consts::PI / w / h).ceil() as usize;
    let (below, above) = (0.05 / w, 0.2 / w);
    assert!(two_mass_stable(&p, explicit, below, steps(below)));
    assert!(!two_mass_stable(&p, explicit, above, steps(above)));
    let implicit = &order_cases()[7].coupling;
    assert!(implicit.scheme.is_implicit());
    assert!(two_mass_stable(&p, implicit, 2.0 / w, steps(2.0 / w)));
}

/// preCICE's elastic tube: serial implicit IQN-ILS reusing 8 windows needs at most 10
/// iterations per window on average (preCICE: about 8.6; measured here 8.68), and clearly more
/// without reuse (preCICE: about 21).
#[test]
fn elastic_tube_iqn_ils_needs_at_most_ten_iterations_per_window() {
    let with = tube(&tube_coupling(scene::Acceleration::IqnIls, 8, 1e-3)).unwrap();
    assert!(with.stopped.is_none(), "{:?}", with.stopped);
    assert_eq!(with.windows, 100);
    assert_eq!(with.not_converged, 0);
    assert!(
        with.mean_iterations() <= 10.0,
        "{} iterations per window",
        with.mean_iterations()
    );
    let without = tube(&tube_coupling(scene::Acceleration::IqnIls, 0, 1e-3)).unwrap();
    assert_eq!(without.not_converged, 0);
    assert!(
        without.mean_iterations() > 1.5 * with.mean_iterations(),
        "{} vs {}",
        without.mean_iterations(),
        with.mean_iterations()
    );
}

/// iqn_jacobian on the tube takes both FMUs' Jacobians (fmi2GetDirectionalDerivative: the
/// fluid's exact linearisation of its window, the tube law's slope), refreshed at every
/// iteration: Newton, 5.68 iterations per window (measured) against IQN-ILS's 8.68 and 28.66
/// from relaxation without derivatives, to the same solution within the tolerance.
#[test]
fn elastic_tube_iqn_jacobian_is_newton_on_the_tube_derivatives() {
    let jac = tube(&tube_coupling(scene::Acceleration::IqnJacobian, 0, 1e-3)).unwrap();
    let ils = tube(&tube_coupling(scene::Acceleration::IqnIls, 8, 1e-3)).unwrap();
    for r in [&jac, &ils] {
        assert!(r.stopped.is_none(), "{:?}", r.stopped);
        assert_eq!((r.windows, r.not_converged), (100, 0));
    }
    assert!(
        jac.mean_iterations() <= 6.0 && jac.max_iterations <= 7,
        "{} / {} iterations per window",
        jac.mean_iterations(),
        jac.max_iterations
    );
    assert!(jac.mean_iterations() < ils.mean_iterations());
    for name in ["a.y[1]", "a.y[51]", "b.x[1]", "b.x[51]"] {
        let (a, b) = (jac.column(name).unwrap(), ils.column(name).unwrap());
        let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
        let worst = a
            .iter()
            .zip(&b)
            .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()));
        // measured 1.1e-5 of the largest value: the tolerance's level (relative 1e-5)
        assert!(worst < 3e-5 * scale, "{name}: {worst:.3e} of {scale:.3e}");
    }
}

/// The benchmark pairs through their packed FMUs (the fmi crate import the master uses) give
/// the in-process histories bit for bit.
#[test]
fn fmu_pairs_equal_the_in_process_pairs() {
    let dir = std::env::temp_dir().join(format!("scheme-study-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let fmus = fmi_host::pack_benchmarks(&dir);
    let name = |p: &std::path::PathBuf| p.file_name().unwrap().to_str().unwrap().to_owned();
    let find = |n: &str| fmus.iter().find(|p| name(p) == n).unwrap().clone();

    let mut c = tube_coupling(scene::Acceleration::IqnIls, 8, 1e-3);
    c.max_iterations = 100;
    let mut cfg = tube_config(&c);
    cfg.a.fmu = find("tube_fluid.fmu");
    cfg.b.fmu = find("tube_solid.fmu");
    let fmu = master::pair::run_file(&cfg).unwrap();
    let local = tube(&c).unwrap();
    assert_eq!(fmu.to_csv(), local.to_csv(), "elastic tube");
    // the Jacobians through fmi2GetDirectionalDerivative too
    cfg.coupling.acceleration = Some(scene::Acceleration::IqnJacobian);
    let fmu = master::pair::run_file(&cfg).unwrap();
    let local = tube(&cfg.coupling).unwrap();
    assert_eq!(fmu.to_csv(), local.to_csv(), "elastic tube, iqn_jacobian");

    let p = Params::default();
    let c = order_cases()[7].coupling.clone();
    let mut cfg = two_mass_config(&p, &c, 0.01, 2.0);
    cfg.a.fmu = find("two_mass_a.fmu");
    cfg.b.fmu = find("two_mass_b.fmu");
    let fmu = master::pair::run_file(&cfg).unwrap();
    let local = master::pair::run(two_mass_pair(&cfg), &cfg).unwrap();
    assert_eq!(fmu.to_csv(), local.to_csv(), "two-mass");
    let _ = std::fs::remove_dir_all(&dir);
}
