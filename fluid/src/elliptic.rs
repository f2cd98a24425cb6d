//! Complete elliptic integrals of the first and second kind.
//!
//! Convention: the argument is the **parameter** `m = k^2` (not the modulus `k`), as in
//! Abramowitz & Stegun 17.2. `K(m) = int_0^{pi/2} (1 - m sin^2 t)^{-1/2} dt`,
//! `E(m) = int_0^{pi/2} (1 - m sin^2 t)^{1/2} dt`, valid for `0 <= m < 1`.
//!
//! Method: arithmetic-geometric mean (A&S 17.6), which converges quadratically and is accurate to a
//! few ulp over the whole range. The complementary parameter `m1 = 1 - m` can be passed separately
//! ([`ellip_ke_m1`]) so that the logarithmic growth of `K` near `m -> 1`
//! (`K ~ ln(4 / sqrt(m1))`) is resolved without the cancellation in `1 - m`; the BEM kernels use
//! this with `m1 = b / a` computed from distances.

use std::f64::consts::FRAC_PI_2;

/// `(K(m), E(m))` for `0 <= m < 1` (parameter `m = k^2`).
pub fn ellip_ke(m: f64) -> (f64, f64) {
    ellip_ke_m1(m, 1.0 - m)
}

/// `K(m)` (parameter `m = k^2`).
pub fn ellip_k(m: f64) -> f64 {
    ellip_ke(m).0
}

/// `E(m)` (parameter `m = k^2`).
pub fn ellip_e(m: f64) -> f64 {
    ellip_ke(m).1
}

/// `(K, E)` with the parameter `m` and its complement `m1 = 1 - m` given separately (both in
/// `[0, 1]`, `m + m1 = 1` up to rounding). `m1 = 0` returns `K = +inf`, `E = 1`.
pub fn ellip_ke_m1(m: f64, m1: f64) -> (f64, f64) {
    let (k, kme) = ellip_k_kme(m, m1);
    if m <= 0.5 || m1 <= 0.0 {
        return (k, k - kme);
    }
    // Near m = 1, E = K (1 - S) cancels; Legendre's relation E K' + E' K - K K' = pi/2 gives
    // E = (pi/2 + K (K' - E')) / K' with only positive terms.
    let (kp, kpmep) = ellip_k_kme(m1, m);
    (k, (FRAC_PI_2 + k * kpmep) / kp)
}

/// `(K(m), E(m), D(m))` with `D = (K - E) / m` (A&S 17.3 notation of Carlson/Bulirsch), all
/// three without cancellation; `D(0) = pi/4`.
pub fn ellip_ked_m1(m: f64, m1: f64) -> (f64, f64, f64) {
    if m <= 0.0 {
        return (FRAC_PI_2, FRAC_PI_2, 0.25 * std::f64::consts::PI);
    }
    if m <= 0.5 {
        let (k, kme) = ellip_k_kme(m, m1);
        return (k, k - kme, kme / m);
    }
    let (k, e) = ellip_ke_m1(m, m1);
    (k, e, (k - e) / m)
}

/// `(K, K - E)`: the difference is computed without cancellation for small `m`.
pub fn ellip_k_kme(m: f64, m1: f64) -> (f64, f64) {
    if m1 <= 0.0 {
        return (f64::INFINITY, f64::INFINITY);
    }
    if m <= 0.0 {
        return (FRAC_PI_2, 0.0);
    }
    // AGM: a0 = 1, b0 = sqrt(m1), c0 = sqrt(m); E = K (1 - sum 2^(n-1) c_n^2).
    let mut a = 1.0_f64;
    let mut b = m1.sqrt();
    let mut c = m.sqrt();
    let mut pow2 = 0.5_f64;
    let mut sum = pow2 * c * c;
    for _ in 0..40 {
        let a_next = 0.5 * (a + b);
        let b_next = (a * b).sqrt();
        // c_{n+1} = (a_n - b_n)/2 = c_n^2 / (4 a_{n+1}): no cancellation.
        c = c * c / (4.0 * a_next);
        a = a_next;
        b = b_next;
        pow2 *= 2.0;
        let term = pow2 * c * c;
        sum += term;
        if term <= 1e-17 * sum && (a - b).abs() <= 1e-16 * a {
            break;
        }
    }
    let k = FRAC_PI_2 / a;
    (k, k * sum)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    #[test]
    fn reference_values() {
        let (k, e) = ellip_ke(0.5);
        assert!(rel(k, 1.854_074_677_301_372) < 2e-15, "K(0.5) = {k}");
        assert!(rel(e, 1.350_643_881_047_675_5) < 2e-15, "E(0.5) = {e}");
        let (k0, e0) = ellip_ke(0.0);
        assert_eq!(k0, FRAC_PI_2);
        assert_eq!(e0, FRAC_PI_2);
        // A&S table 17.1 / DLMF: K(0.9) = 2.578092113348173, E(0.9) = 1.104774732704073
        let (k, e) = ellip_ke(0.9);
        assert!(rel(k, 2.578_092_113_348_173) < 2e-15, "K(0.9) = {k}");
        assert!(rel(e, 1.104_774_732_704_073) < 2e-15, "E(0.9) = {e}");
        // small m series: K = pi/2 (1 + m/4 + 9 m^2/64), E = pi/2 (1 - m/4 - 3 m^2/64)
        let m = 1e-6;
        let (k, e) = ellip_ke(m);
        assert!(rel(k, FRAC_PI_2 * (1.0 + m / 4.0 + 9.0 * m * m / 64.0)) < 1e-15);
        assert!(rel(e, FRAC_PI_2 * (1.0 - m / 4.0 - 3.0 * m * m / 64.0)) < 1e-15);
    }

    #[test]
    fn near_one_log_asymptote() {
        // A&S 17.3.26/17.3.36 to first order in m1: K = L + (L - 1) m1/4, E = 1 + (L - 1/2) m1/2,
        // L = ln(4/sqrt(m1)); the neglected terms are O(m1^2 L).
        for &m1 in &[1e-14, 1e-12, 1e-10] {
            let l = (4.0 / f64::sqrt(m1)).ln();
            let (k, e) = ellip_ke_m1(1.0 - m1, m1);
            assert!(
                rel(k, l + (l - 1.0) * m1 / 4.0) < 1e-15,
                "K at m1 {m1}: {k}"
            );
            assert!(
                rel(e, 1.0 + (l - 0.5) * m1 / 2.0) < 1e-15,
                "E at m1 {m1}: {e}"
            );
        }
        // and through the plain m interface
        let m = 1.0 - 1e-14;
        let (k, _) = ellip_ke(m);
        let m1 = 1.0 - m; // the representable complement
        let l = (4.0 / m1.sqrt()).ln();
        assert!(rel(k, l + (l - 1.0) * m1 / 4.0) < 1e-15);
    }

    #[test]
    fn against_quadrature() {
        // Gauss-Chebyshev-free check: midpoint rule on the smooth periodic integrand is spectral.
        for &m in &[0.1, 0.3, 0.7, 0.95, 0.99] {
            let n = 4000;
            let (mut ks, mut es) = (0.0, 0.0);
            for i in 0..n {
                let t = (i as f64 + 0.5) * FRAC_PI_2 / n as f64;
                let s = t.sin();
                let w = 1.0 - m * s * s;
                ks += 1.0 / w.sqrt();
                es += w.sqrt();
            }
            ks *= FRAC_PI_2 / n as f64;
            es *= FRAC_PI_2 / n as f64;
            let (k, e) = ellip_ke(m);
            assert!(rel(k, ks) < 1e-13, "m {m}: {k} vs {ks}");
            assert!(rel(e, es) < 1e-13, "m {m}: {e} vs {es}");
        }
    }
}
