//! Thin sphere (R_s = 4, t_s = 0.075, E = 10000, nu = 0.3, 60 x 1 elements): static deflection under
//! P_inf = 1 and the breathing frequency in vacuum (docs/PHYSICS.md, "Validation cases" and
//! "Independent checks"). Run: `cargo test -p structure --test sphere -- --nocapture`

mod common;
use common::*;
use structure::*;

const RO: f64 = 4.0;
const T: f64 = 0.075;
const E: f64 = 1e4;
const NU: f64 = 0.3;
const RHO: f64 = 7.8;

fn static_un(nm: usize, nt: usize, integ: Integration) -> Vec<f64> {
    let mut m = sphere_model(RHO, E, NU, RO, T, nm, nt, integ);
    let st = m.initial_state(1.0).unwrap();
    let mut un = vec![0.0; m.n_interface()];
    m.normal_displacement(&st, &mut un);
    un.iter().map(|v| -v).collect()
}

#[test]
fn static_preload_deflection_vs_lame() {
    let thin = RO * RO * (1.0 - NU) / (2.0 * E * T);
    let thin_mid = (RO - T / 2.0).powi(2) * (1.0 - NU) / (2.0 * E * T);
    let lame = -lame_sphere_u(RO - T, RO, 1.0, E, NU, RO);
    println!("FIG thin-shell P R^2 (1-nu)/(2 E t): R = 4: {thin:.6}, R = mid-surface: {thin_mid:.6}; Lame (outer surface) = {lame:.6}");
    for (nm, nt) in [(60, 1), (60, 2), (120, 1), (240, 1), (480, 1)] {
        for integ in [Integration::Full, Integration::BBar] {
            let d = static_un(nm, nt, integ);
            let eq = d[nm / 2];
            let worst = d.iter().map(|v| v / lame - 1.0).fold(0.0_f64, |m, e| {
                if e.abs() > m.abs() {
                    e
                } else {
                    m
                }
            });
            println!(
                "FIG sphere {nm}x{nt} {integ:?}: inward deflection equator {eq:.6} pole {:.6}; equator vs Lame {:+.3}%, vs thin(R=4) {:+.3}%, vs thin(mid) {:+.3}%; worst node vs Lame {:+.3}%",
                d[0],
                100.0 * (eq / lame - 1.0),
                100.0 * (eq / thin - 1.0),
                100.0 * (eq / thin_mid - 1.0),
                100.0 * worst
            );
            if (nm, nt, integ) == (60, 1, Integration::Full) {
                assert!((eq / lame - 1.0).abs() < 0.01);
                assert!((eq / thin_mid - 1.0).abs() < 0.01);
            }
            if (nm, nt, integ) == (240, 1, Integration::Full) {
                assert!(worst.abs() < 0.01);
            }
        }
    }
}

/// Known gap (ratchet): the target, every node within 1% of the thin-shell formula
/// P R^2 (1-nu)/(2 E t) = 0.00747 with R = outer radius, is missed (-1.618% at the equator, 1.675% at
/// the worst node), because the formula is itself 1.6% above the exact Lame solution for R/t = 53;
/// the FE matches Lame (-0.035% at the equator, test above). The worst node is asserted at
/// today's level (+2%).
#[test]
fn static_preload_deflection_vs_thin_formula_outer_radius_ratchet() {
    let thin = RO * RO * (1.0 - NU) / (2.0 * E * T);
    let d = static_un(60, 1, Integration::Full);
    let worst = d.iter().map(|v| (v / thin - 1.0).abs()).fold(0.0, f64::max);
    println!(
        "FIG sphere 60x1 Full: worst node vs thin(R=4) {:.3}% (target 1%)",
        100.0 * worst
    );
    assert!(worst < 1.02 * 0.01675, "{worst} above the ratchet");
}

fn breathing_targets() -> (f64, f64) {
    let f = |r: f64| (2.0 * E / (RHO * (1.0 - NU))).sqrt() / (2.0 * std::f64::consts::PI * r);
    (f(RO), f(RO - T / 2.0))
}

#[test]
fn breathing_frequency_eigen_estimate() {
    let mut m = sphere_model(RHO, E, NU, RO, T, 60, 1, Integration::Full);
    let st = m.initial_state(1.0).unwrap();
    let (k, mm) = (m.stiffness(), m.mass());
    let mut x = st.u.clone();
    let rq = |x: &[f64]| k.quad_form(x) / mm.quad_form(x);
    let lam0 = rq(&x);
    // shifted inverse iteration from the static shape
    let mut a = k.clone();
    let sigma = 0.98 * lam0;
    a.set_lin_comb(1.0, k, -sigma, mm);
    a.factor_ldlt(false, "shifted").unwrap();
    let mut y = vec![0.0; x.len()];
    let mut lam = lam0;
    for _ in 0..30 {
        mm.matvec(&x, &mut y);
        a.solve_in_place(&mut y);
        let nrm = mm.quad_form(&y).sqrt();
        x.iter_mut().zip(&y).for_each(|(xi, yi)| *xi = yi / nrm);
        lam = rq(&x);
    }
    let f_rq = lam0.sqrt() / (2.0 * std::f64::consts::PI);
    let f_ii = lam.sqrt() / (2.0 * std::f64::consts::PI);
    let (f_out, f_mid) = breathing_targets();
    println!(
        "FIG breathing: Rayleigh quotient of static shape f = {f_rq:.5}, inverse iteration f = {f_ii:.5}; formula R=4: {f_out:.5} ({:+.3}%), R=mid-surface 3.9625: {f_mid:.5} ({:+.3}%)",
        100.0 * (f_ii / f_out - 1.0),
        100.0 * (f_ii / f_mid - 1.0)
    );
    assert!((f_ii / f_out - 1.0).abs() < 0.01);
    assert!((f_rq / f_ii - 1.0).abs() < 1e-3);
}

#[test]
fn breathing_frequency_free_vibration() {
    let mut m = sphere_model(RHO, E, NU, RO, T, 60, 1, Integration::Full);
    let mut st = m.initial_state(1.0).unwrap();
    let (f_out, f_mid) = breathing_targets();
    let nper = 200.0;
    let dt = 1.0 / (f_out * nper);
    let p = vec![0.0; m.n_interface()];
    let mut un = vec![0.0; m.n_interface()];
    let mut prev = {
        m.normal_displacement(&st, &mut un);
        un[30]
    };
    let mut crossings = Vec::new();
    for _ in 0..(6.0 * nper) as usize {
        let t0 = st.t;
        m.step(&mut st, dt, &p, &p).unwrap();
        m.normal_displacement(&st, &mut un);
        let cur = un[30];
        if prev.signum() != cur.signum() {
            crossings.push(t0 + dt * prev / (prev - cur));
        }
        prev = cur;
    }
    let n = crossings.len();
    let period = 2.0 * (crossings[n - 1] - crossings[0]) / (n - 1) as f64;
    let f = 1.0 / period;
    // average-acceleration period elongation (w dt)^2 / 12 is removed for the comparison
    let wdt = 2.0 * std::f64::consts::PI / nper;
    let f_corr = f * (1.0 + wdt * wdt / 12.0);
    println!(
        "FIG breathing free vibration (dt = T/200, {n} zero crossings): f = {f:.5}, corrected for Newmark period error {f_corr:.5}; vs R=4 {:+.3}%, vs mid-surface {:+.3}%",
        100.0 * (f_corr / f_out - 1.0),
        100.0 * (f_corr / f_mid - 1.0)
    );
    assert!((f_corr / f_out - 1.0).abs() < 0.01);
}

/// `structure.preload = "sudden"`: the ambient pressure applied at t = 0 to the undeformed sphere
/// in vacuum. A load stepped on an undamped linear oscillator swings it between rest and twice its
/// static deflection about the static one, with the start's acceleration M^-1 R(p) (average
/// acceleration conserves the energy, so the swing does not decay).
#[test]
fn a_sudden_preload_swings_between_rest_and_twice_the_static_deflection() {
    let mut m = sphere_model(RHO, E, NU, RO, T, 60, 1, Integration::Full);
    let n = m.n_interface();
    let mut un = vec![0.0; n];
    let st0 = m.initial_state(1.0).unwrap();
    m.normal_displacement(&st0, &mut un);
    let u_static = un[30];
    let mut st = m.suddenly_loaded_state(1.0).unwrap();
    m.normal_displacement(&st, &mut un);
    assert_eq!(
        (un[30], st.v.iter().map(|v| v.abs()).sum::<f64>()),
        (0.0, 0.0)
    );
    let (f_out, _) = breathing_targets();
    let nper = 400.0;
    let dt = 1.0 / (f_out * nper);
    let p = vec![1.0; n];
    let (mut lo, mut hi, mut sum) = (f64::INFINITY, f64::NEG_INFINITY, 0.0);
    let steps = (3.0 * nper) as usize;
    for _ in 0..steps {
        m.step(&mut st, dt, &p, &p).unwrap();
        m.normal_displacement(&st, &mut un);
        lo = lo.min(un[30] / u_static);
        hi = hi.max(un[30] / u_static);
        sum += un[30] / u_static;
    }
    let mean = sum / steps as f64;
    println!("FIG sudden preload: equator swing {lo:.5} .. {hi:.5} of the static deflection, mean {mean:.5}");
    assert!(
        (hi - 2.0).abs() < 0.01,
        "peak {hi} of the static deflection"
    );
    assert!(lo.abs() < 0.01, "trough {lo}");
    assert!((mean - 1.0).abs() < 0.01, "mean {mean}");
}

/// The membrane model is written about its preloaded state: it has no sudden start, and says so.
#[test]
fn the_membrane_has_no_sudden_preload() {
    let mut m = MembraneModel::new(MembraneParams::default()).unwrap();
    let e = m.suddenly_loaded_state(1.0).unwrap_err().to_string();
    assert!(
        e.contains("structure.preload") && e.contains("static"),
        "{e}"
    );
}
