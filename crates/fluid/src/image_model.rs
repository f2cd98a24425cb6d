//! First-order image model of a spherical bubble near a rigid boundary (docs/PHYSICS.md,
//! "Independent checks"), an independent reference for the BEM near a flat wall and near a rigid
//! sphere:
//!
//! `R R'' + 3/2 R'^2 + k d/dt(R^2 R') = (P_g(R) - p_inf) / rho`,
//!
//! with `k` the potential of the boundary's image system at the bubble centre per unit source
//! (the potential of a unit source being `1/|x - x_b|`).
//!
//! # Derivation
//! A spherical bubble of radius `R(t)` centred at `x_b` is, seen from the fluid, a source: the
//! potential `-q / |x - x_b|` with `q = R^2 R'` gives the radial speed `R'` on `|x - x_b| = R`.
//! A rigid boundary needs `dphi/dn = 0` on it, which the image system of the source provides,
//! with potential `-q Phi_img(x)`; `k = Phi_img(x_b)`. To first order in `R / d` (`d` the
//! distance to the boundary) the image potential is uniform over the bubble, so on the bubble
//! surface
//!
//! `phi = -R R' - k R^2 R'`,
//!
//! and the image velocity (uniform across the bubble to the same order) adds to `|grad phi|^2`
//! only a term `2 R' u_img . n` whose average over the sphere vanishes. The unsteady Bernoulli
//! equation on the surface, `phi_t + |grad phi|^2 / 2 + P_g / rho = p_inf / rho`, then reads
//!
//! `-(R R'' + R'^2) - k d/dt(R^2 R') + R'^2 / 2 + (P_g - p_inf) / rho = 0`,
//!
//! which is the equation above. Its energy integral follows from the kinetic energy
//! `KE = (rho / 2) int phi dphi/dn dS = 2 pi rho R^3 R'^2 (1 + k R)`: multiplying the equation
//! by `4 pi rho R^2 R'` gives `d/dt KE = 4 pi R^2 R' (P_g - p_inf)`, so
//! `KE + p_inf V + P_g V / (gamma - 1)` is conserved (vapour: `KE + (p_inf - p_v) V`), and the
//! energy-integral start of the free field (Eq. 9) becomes its speed divided by
//! `sqrt(1 + k R0)` ([`energy_start_speed`]), with the same maximum radius.
//!
//! # Image systems
//! - Flat wall at distance `h`: a unit source at the mirror point, `k = 1 / (2 h)`
//!   ([`k_flat_wall`]).
//! - Rigid sphere of radius `a`, bubble centre at distance `d > a` from its centre: the Neumann
//!   image (Hicks; Weiss's sphere theorem) is a source of strength `a / d` at the inverse point
//!   `a^2 / d` plus a uniform line sink of density `-1 / a` from the centre to the inverse
//!   point, so `k = (a/d) / (d - a^2/d) - ln(d^2 / (d^2 - a^2)) / a` ([`k_rigid_sphere`];
//!   checked against `dphi/dn = 0` on the sphere in the tests).
//!
//! The model holds the bubble centre fixed (no migration, no jet): for a gas bubble its
//! `t_min` is the time of the volume minimum, which a jetting BEM collapse does not reach
//! (the poles meet earlier).

use crate::gas::GasModel;
use crate::rayleigh_plesset::{gas_pressure, integrate_with, RpResult};

/// Image potential at the bubble centre per unit source for a flat rigid wall at distance `h`
/// from the centre: `1 / (2 h)`.
pub fn k_flat_wall(h: f64) -> f64 {
    1.0 / (2.0 * h)
}

/// Image potential at the bubble centre per unit source for a rigid sphere of radius `a` whose
/// centre is at distance `d > a` from the bubble centre:
/// `(a/d) / (d - a^2/d) - ln(d^2 / (d^2 - a^2)) / a`.
pub fn k_rigid_sphere(a: f64, d: f64) -> f64 {
    assert!(
        d > a && a > 0.0,
        "bubble centre outside the sphere: a = {a}, d = {d}"
    );
    // (a/d) / (d - a^2/d) = a / (d^2 - a^2), with d^2 - a^2 = (d - a)(d + a) (no cancellation)
    let gap = (d - a) * (d + a);
    a / gap - (d * d / gap).ln() / a
}

/// Energy-integral start speed with the image: the free-field speed `free_speed` (from
/// [`GasModel::energy_start_speed`]) divided by `sqrt(1 + k r0)`.
pub fn energy_start_speed(free_speed: f64, k: f64, r0: f64) -> f64 {
    free_speed / (1.0 + k * r0).sqrt()
}

/// Integrate the image model from `(r0, rdot0)` with the integrator and stopping rules of
/// [`crate::rayleigh_plesset::integrate`] (first minimum after the maximum, or the vapour
/// collapse). `k = 0` is the free Rayleigh-Plesset equation.
pub fn integrate(
    gas: GasModel,
    rho: f64,
    p_inf: f64,
    k: f64,
    r0: f64,
    rdot0: f64,
    t_end: f64,
) -> RpResult {
    // R'' (R + k R^2) = (P_g - p_inf)/rho - (3/2 + 2 k R) R'^2
    let acc = |r: f64, v: f64| -> f64 {
        let pg = gas_pressure(gas, r0, r);
        ((pg - p_inf) / rho - (1.5 + 2.0 * k * r) * v * v) / (r * (1.0 + k * r))
    };
    integrate_with(gas, acc, r0, rdot0, t_end)
}

/// Collapse time of a vapour bubble from rest at `R0 = 1` with `(p_inf - p_v)/rho = 1`, by
/// quadrature of the energy integral `R^3 R'^2 (1 + k R) = (2/3)(1 - R^3)`:
/// `t_c = int_0^1 sqrt(3 R^3 (1 + k R) / (2 (1 - R^3))) dR` (tanh-sinh rule, which takes the
/// end-point singularity; `k = 0` gives Rayleigh's 0.914681). Other units scale as
/// `t_c = R0 sqrt(rho / dP) vapour_collapse_time(k R0)`.
pub fn vapour_collapse_time(k: f64) -> f64 {
    // R = (1 + x)/2 with x = tanh(pi/2 sinh t); 1 - R computed without cancellation
    let h = 1.0 / 64.0;
    let mut sum = 0.0;
    for j in -256i32..=256 {
        let t = f64::from(j) * h;
        let u = std::f64::consts::FRAC_PI_2 * t.sinh();
        let w = std::f64::consts::FRAC_PI_2 * t.cosh() / u.cosh().powi(2);
        let r = 1.0 / (1.0 + (-2.0 * u).exp());
        let one_minus_r = 1.0 / (1.0 + (2.0 * u).exp());
        if r <= 0.0 || one_minus_r <= 0.0 || w == 0.0 {
            continue;
        }
        let f = (3.0 * r.powi(3) * (1.0 + k * r) / (2.0 * one_minus_r * (1.0 + r + r * r))).sqrt();
        sum += 0.5 * w * f; // dR = dx / 2
    }
    sum * h
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::rayleigh_plesset;

    const VAP: GasModel = GasModel::Vapour { p_v: 0.0 };
    const FREE_FIELD_GAS: GasModel = GasModel::Polytropic {
        p_g0: 1.5,
        gamma: 1.25,
    };

    /// free_field data (docs/PHYSICS.md, "Validation cases"): R0 = 0.4, energy start to R_max = 1,
    /// to the volume minimum.
    fn free_field(k: f64) -> RpResult {
        let v0 = energy_start_speed(
            FREE_FIELD_GAS.energy_start_speed(1.0, 1.0, 0.4, 1.0),
            k,
            0.4,
        );
        integrate(FREE_FIELD_GAS, 1.0, 1.0, k, 0.4, v0, 5.0)
    }

    #[test]
    fn k_zero_is_the_free_rayleigh_plesset_solution() {
        let a = integrate(VAP, 1.0, 1.0, 0.0, 1.0, 0.0, 5.0);
        let b = rayleigh_plesset::integrate(VAP, 1.0, 1.0, 1.0, 0.0, 5.0);
        // (a vapour collapse from rest has no maximum: t_max is NaN in both)
        assert_eq!((a.t_min, &a.samples), (b.t_min, &b.samples));
        let v0 = FREE_FIELD_GAS.energy_start_speed(1.0, 1.0, 0.4, 1.0);
        assert_eq!(energy_start_speed(v0, 0.0, 0.4), v0);
        let a = free_field(0.0);
        let b = rayleigh_plesset::integrate(FREE_FIELD_GAS, 1.0, 1.0, 0.4, v0, 5.0);
        assert_eq!(a, b);
        // and continuously: k = 1e-6 moves t_min by O(k)
        let c = free_field(1e-6);
        assert!(
            (c.t_min - b.t_min).abs() < 1e-5,
            "{} vs {}",
            c.t_min,
            b.t_min
        );
        assert!(c.t_min > b.t_min);
    }

    #[test]
    fn vapour_collapse_ode_matches_the_energy_quadrature() {
        // the quadrature at k = 0 is Rayleigh's collapse time
        let t0 = vapour_collapse_time(0.0);
        assert!((t0 - 0.914_681).abs() < 1e-6, "t0 = {t0}");
        for k in [0.0, 0.0925, 1.0 / 3.0, 1.0] {
            let ode = integrate(VAP, 1.0, 1.0, k, 1.0, 0.0, 5.0).t_min;
            let quad = vapour_collapse_time(k);
            println!("FIG image vapour k {k:.4}: ODE t_c {ode:.8}, quadrature {quad:.8}");
            assert!(
                (ode - quad).abs() < 2e-5,
                "k {k}: ODE {ode} vs quadrature {quad}"
            );
        }
    }

    #[test]
    fn flat_wall_reproduces_the_large_standoff_asymptote() {
        // t_c ~ 0.914681 (1 + 0.2032 / gamma): the expansion of the quadrature in k = 1/(2 gamma)
        // is t_c / t0 = 1 + a k + b k^2 + ..., a = B(7/6, 1/2) / (2 B(5/6, 1/2)) = 0.40648
        // (0.2032 per 1/gamma), b = -(1/8) (pi/2) sqrt(3/2) / (3 t0) = -0.0876: the model differs
        // from the first-order formula by b / (4 gamma^2) = -0.0219 / gamma^2.
        let t0 = vapour_collapse_time(0.0);
        for gamma in [5.0, 10.0, 20.0, 40.0, 80.0] {
            let k = k_flat_wall(gamma);
            let quad = vapour_collapse_time(k);
            let ode = integrate(VAP, 1.0, 1.0, k, 1.0, 0.0, 5.0).t_min;
            let formula = 0.914_681 * (1.0 + 0.2032 / gamma);
            let err = quad / formula - 1.0;
            let first = (quad / t0 - 1.0) * gamma;
            println!(
                "FIG image wall gamma {gamma}: quadrature {quad:.8}, ODE {ode:.8}, formula {formula:.8}, rel. diff {err:.3e}, gamma^2 diff {:.4}, first-order coefficient {first:.5}",
                err * gamma * gamma
            );
            assert!(
                (ode - quad).abs() < 1e-7,
                "gamma {gamma}: ODE {ode} vs {quad}"
            );
            // second-order agreement: |diff| = 0.0219 / gamma^2 (within 30 %)
            assert!(
                err * gamma * gamma < -0.015 && err * gamma * gamma > -0.03,
                "gamma {gamma}: {err}"
            );
            // the first-order coefficient tends to 0.2032 (to its four digits)
            assert!(
                (first - 0.2032).abs() < 0.03 / gamma + 1e-4,
                "gamma {gamma}: {first}"
            );
        }
    }

    #[test]
    fn sphere_image_strength() {
        let k = k_rigid_sphere(4.0, 5.5);
        println!(
            "FIG image k: sphere a = 4, d = 5.5: {k:.6}; wall h = 1.5: {:.6}",
            k_flat_wall(1.5)
        );
        assert!((k - 0.0925).abs() < 5e-5, "k = {k}");
        assert!((k_flat_wall(1.5) - 1.0 / 3.0).abs() < 1e-15);
        // a large sphere at the same gap is a flat wall
        // (the line sink adds a relative -2 h ln(a / 2h) / a)
        for h in [0.5, 1.5, 3.0] {
            let ks = k_rigid_sphere(1e6, 1e6 + h);
            assert!((ks / k_flat_wall(h) - 1.0).abs() < 1e-4, "h {h}: {ks}");
        }
    }

    /// The image system of `k_rigid_sphere` makes `dPhi/dn = 0` on the sphere: the unit source at
    /// distance d plus a source a/d at a^2/d and a line sink -1/a from the centre to a^2/d.
    #[test]
    fn sphere_image_satisfies_the_neumann_condition() {
        let (a, d) = (4.0f64, 5.5f64);
        let c = a * a / d;
        // d/dn of 1/|x - s e_z| at x on the sphere, n = x / a (outward of the sphere)
        let dn = |x: [f64; 2], s: f64| {
            let (dr, dz) = (x[0], x[1] - s);
            let rho3 = (dr * dr + dz * dz).powf(1.5);
            -(dr * x[0] + dz * x[1]) / (a * rho3)
        };
        for i in 0..=20 {
            let th = std::f64::consts::PI * f64::from(i) / 20.0;
            let x = [a * th.sin(), a * th.cos()];
            let source = dn(x, d);
            let image = a / d * dn(x, c);
            // line sink by Simpson's rule (the segment stays 1.09 inside the sphere)
            let n = 2000;
            let hs = c / n as f64;
            let line: f64 = (0..=n)
                .map(|j| {
                    let wj = if j == 0 || j == n {
                        1.0
                    } else if j % 2 == 1 {
                        4.0
                    } else {
                        2.0
                    };
                    wj * dn(x, j as f64 * hs)
                })
                .sum::<f64>()
                * hs
                / 3.0
                * (-1.0 / a);
            let total = source + image + line;
            assert!(
                total.abs() < 1e-9 * source.abs().max(1.0 / (d * d)),
                "theta {th}: source {source}, total {total}"
            );
        }
        // and the image potential at the bubble centre is k
        let line_at_b = -(d / (d - c)).ln() / a;
        let k = (a / d) / (d - c) + line_at_b;
        assert!((k - k_rigid_sphere(a, d)).abs() < 1e-15);
    }

    #[test]
    fn energy_is_conserved_with_the_image() {
        // KE + p_inf V + P_g V/(gamma - 1), KE = 2 pi R^3 R'^2 (1 + k R), along the samples
        let k = k_rigid_sphere(4.0, 5.5);
        let res = free_field(k);
        let (p_g0, gamma, r0) = (1.5f64, 1.25f64, 0.4f64);
        let e = |r: f64, v: f64| {
            let vol = 4.0 / 3.0 * std::f64::consts::PI * r.powi(3);
            let pg = p_g0 * (r0 / r).powf(3.0 * gamma);
            2.0 * std::f64::consts::PI * r.powi(3) * v * v * (1.0 + k * r)
                + vol
                + pg * vol / (gamma - 1.0)
        };
        let e0 = e(res.samples[0].1, res.samples[0].2);
        let drift = res
            .samples
            .iter()
            .map(|s| (e(s.1, s.2) / e0 - 1.0).abs())
            .fold(0.0, f64::max);
        println!("FIG image energy drift (sphere k, free_field data) {drift:.2e}");
        assert!(drift < 1e-8, "drift {drift}");
        // the energy start reaches R_max = 1, as in the free field
        assert!((res.r_max - 1.0).abs() < 1e-4, "R_max {}", res.r_max);
    }

    #[test]
    fn free_field_data_near_the_sphere_and_the_wall() {
        // docs/PHYSICS.md, "Independent checks": the volume minimum of the free_field data, free /
        // sphere / wall
        let free = free_field(0.0).t_min;
        let sphere = free_field(k_rigid_sphere(4.0, 5.5)).t_min;
        let wall = free_field(k_flat_wall(1.5)).t_min;
        println!("FIG image free_field t_min: free {free:.5}, sphere (a = 4, d = 5.5) {sphere:.5}, wall (h = 1.5) {wall:.5}");
        assert!(free < sphere && sphere < wall);
        assert!((free - 1.8591).abs() < 2e-4);
    }
}
