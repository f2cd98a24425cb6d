//! Complete elliptic integrals of the first and second kind.
//!
//! Convention: the argument is the **parameter** `m = k^2` (not the modulus `k`), as in
//! Abramowitz & Stegun 17.2. `K(m) = int_0^{pi/2} (1 - m sin^2 t)^{-1/2} dt`,
//! `E(m) = int_0^{pi/2} (1 - m sin^2 t)^{1/2} dt`, valid for `0 <= m < 1`.
//!
//! Method: the Hastings-type forms of A&S 17.3.34 / 17.3.36 in the complementary parameter
//! `m1 = 1 - m`, `K = A_K(m1) + L B_K(m1)`, `E = A_E(m1) + L B_E(m1)` with `L = ln(1 / m1)` and
//! polynomials of degree 10 whose coefficients are the Cephes `ellpk` / `ellpe` minimax fits
//! (S. L. Moshier). One logarithm and four Horner chains give both integrals with no branch and no
//! iteration (Estrin's scheme for the polynomials). The constant terms (`ln 4` and `1/2` for `K`, `1` for `E`) are added last, which
//! keeps the result within 1.94e-16 (`K`) and 1.25e-16 (`E`) relative of 50-digit values over
//! `m1 in [1e-16, 1]` (test `against_fifty_digit_table` and `scripts/reference/`).
//!
//! The split form ([`KeSplit`]) exposes `A` and `B` separately: near a panel node the BEM
//! integrates `L B` with a logarithmically weighted Gauss rule (`kernel.rs`).
//!
//! The arithmetic-geometric mean of A&S 17.6 ([`ellip_ke_agm`]) is kept as an independent
//! reference for tests and for the benchmark of the two methods.

use std::f64::consts::FRAC_PI_2;

/// `ln 4`, the constant of `K ~ ln(4 / sqrt(m1))`.
const LN4: f64 = 1.386_294_361_119_890_6;

/// `A_K(x) = ln 4 + x PK(x)`: Cephes `ellpk` P without its constant term, highest power first.
const PK: [f64; 10] = [
    0.00013798286460627325,
    0.002280257240058756,
    0.007974040132204152,
    0.00985821379021226,
    0.006874896874499499,
    0.006189010336376876,
    0.008790782739527438,
    0.014938044891680526,
    0.0308851465246712,
    0.09657359028116902,
];
/// `B_K(x) = 1/2 + x QK(x)`.
const QK: [f64; 10] = [
    2.940789550485985e-05,
    0.0009141847238659173,
    0.005940583037531678,
    0.01548505166497624,
    0.023908960271592488,
    0.030120471522760404,
    0.037377431417382326,
    0.04882803475709983,
    0.07031249969639575,
    0.12499999999987083,
];
/// `A_E(x) = 1 + x PE(x)`.
const PE: [f64; 10] = [
    0.0001535525773010133,
    0.0025088849216360204,
    0.008687868165658896,
    0.010735094905607619,
    0.007773954925167871,
    0.007583952894135147,
    0.011568843681057412,
    0.021831799601555724,
    0.05680519456178606,
    0.44314718056099084,
];
/// `B_E(x) = x QE(x)`.
const QE: [f64; 10] = [
    3.2795489857648585e-05,
    0.0010096279267935672,
    0.006506094899769275,
    0.016886216399331133,
    0.026176974245449364,
    0.03348339048882249,
    0.04271809265189315,
    0.0585936634471101,
    0.09374999971976443,
    0.2499999999998883,
];

/// `sum c[9 - i] x^i` (coefficients highest power first) by Estrin's scheme: four levels of
/// independent multiply-adds instead of Horner's chain of nine, which is what bounds the latency
/// of the kernel's inner loop (no FMA on the baseline x86-64 target).
#[inline(always)]
fn poly9(x: f64, c: &[f64; 10]) -> f64 {
    let x2 = x * x;
    let x4 = x2 * x2;
    let q0 = c[9] + c[8] * x;
    let q1 = c[7] + c[6] * x;
    let q2 = c[5] + c[4] * x;
    let q3 = c[3] + c[2] * x;
    let q4 = c[1] + c[0] * x;
    let r0 = q0 + q1 * x2;
    let r1 = q2 + q3 * x2;
    (r0 + r1 * x4) + q4 * (x4 * x4)
}

/// `K = A_K + L B_K` and `E = A_E + L B_E` with `L = ln(1/m1)`: the regular and logarithmic
/// parts of both integrals at one complementary parameter `m1`. They are polynomials in `m1`
/// (entire functions), so a quadrature can treat `L` analytically.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct KeSplit {
    /// The complementary parameter.
    pub m1: f64,
    /// `PK(m1)`: `A_K = ln 4 + m1 PK`.
    pub pk: f64,
    /// `QK(m1)`: `B_K = 1/2 + m1 QK`.
    pub qk: f64,
    /// `PE(m1)`: `A_E = 1 + m1 PE`.
    pub pe: f64,
    /// `QE(m1)`: `B_E = m1 QE`.
    pub qe: f64,
}

impl KeSplit {
    /// The polynomial parts at `m1` in `[0, 1]`.
    #[inline(always)]
    pub fn new(m1: f64) -> Self {
        KeSplit {
            m1,
            pk: poly9(m1, &PK),
            qk: poly9(m1, &QK),
            pe: poly9(m1, &PE),
            qe: poly9(m1, &QE),
        }
    }

    /// `A_K`, the regular part of `K`.
    #[inline(always)]
    pub fn ak(&self) -> f64 {
        LN4 + self.m1 * self.pk
    }

    /// `B_K`, the coefficient of `L` in `K`.
    #[inline(always)]
    pub fn bk(&self) -> f64 {
        0.5 + self.m1 * self.qk
    }

    /// `A_E`, the regular part of `E`.
    #[inline(always)]
    pub fn ae(&self) -> f64 {
        1.0 + self.m1 * self.pe
    }

    /// `B_E`, the coefficient of `L` in `E`.
    #[inline(always)]
    pub fn be(&self) -> f64 {
        self.m1 * self.qe
    }

    /// `(K, E)` for `L = ln(1 / m1)`, the constant terms added last (this order is what keeps
    /// the error near half an ulp).
    #[inline(always)]
    pub fn ke(&self, l: f64) -> (f64, f64) {
        let k = LN4 + (0.5 * l + self.m1 * (self.pk + l * self.qk));
        let e = 1.0 + self.m1 * (self.pe + l * self.qe);
        (k, e)
    }
}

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

/// `(K, E)` from the complementary parameter `m1 = 1 - m` in `[0, 1]` alone (the BEM kernels
/// form `m1 = b / a` from distances, without the cancellation of `1 - m`). `m1 = 0` gives
/// `K = +inf`, `E = 1`.
#[inline]
pub fn ellip_ke_from_m1(m1: f64) -> (f64, f64) {
    let split = KeSplit::new(m1);
    if m1 > 0.0 {
        split.ke(-m1.ln())
    } else {
        (f64::INFINITY, 1.0)
    }
}

/// `(K, E)` with the parameter `m` and its complement `m1 = 1 - m` given separately (both in
/// `[0, 1]`, `m + m1 = 1` up to rounding); only `m1` is used.
pub fn ellip_ke_m1(_m: f64, m1: f64) -> (f64, f64) {
    ellip_ke_from_m1(m1)
}

/// Below this `m`, `D = (K - E) / m` is summed from its power series instead (the difference
/// would lose `log10(1/m)` digits).
pub(crate) const D_SERIES_MAX_M: f64 = 0.05;

/// `D(m) = (K - E) / m = (pi/2) sum_{n >= 1} c_n^2 (2n / (2n - 1)) m^(n-1)`,
/// `c_n = (1/2)_n / n!`, for `m < 0.05` (12 terms: truncation below 1e-17 relative).
#[inline(always)]
pub(crate) fn d_series(m: f64) -> f64 {
    // coefficients (2/pi) D_n, highest power first, from c_n^2 2n / (2n - 1)
    const C: [f64; 12] = {
        let mut c = [0.0; 12];
        let mut cn = 1.0; // c_n = (1/2)_n / n!
        let mut n = 1;
        while n <= 12 {
            cn *= (n as f64 - 0.5) / n as f64;
            c[12 - n] = cn * cn * (2.0 * n as f64) / (2.0 * n as f64 - 1.0);
            n += 1;
        }
        c
    };
    let mut s = C[0];
    for &ci in &C[1..] {
        s = s * m + ci;
    }
    FRAC_PI_2 * s
}

/// `(K(m), E(m), D(m))` with `D = (K - E) / m`; `D(0) = pi/4`. `D` is within 1e-14 relative
/// (worst just above `m = 0.05`, where `(K - E) / m` starts), its absolute error in a BEM kernel
/// at round-off level (the kernel weights it by `r_p`, which vanishes with `m`).
#[inline]
pub fn ellip_ked_m1(m: f64, m1: f64) -> (f64, f64, f64) {
    let (k, e) = ellip_ke_from_m1(m1);
    let d = if m < D_SERIES_MAX_M {
        d_series(m)
    } else {
        (k - e) / m
    };
    (k, e, d)
}

/// `(K, K - E)` by the arithmetic-geometric mean (A&S 17.6), the independent reference: `E = K
/// (1 - sum 2^(n-1) c_n^2)`, the difference formed without cancellation for small `m`.
pub fn ellip_k_kme(m: f64, m1: f64) -> (f64, f64) {
    if m1 <= 0.0 {
        return (f64::INFINITY, f64::INFINITY);
    }
    if m <= 0.0 {
        return (FRAC_PI_2, 0.0);
    }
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

/// `(K, E)` by the AGM (the method before the polynomial forms), with Legendre's relation near
/// `m = 1` where `E = K - (K - E)` would cancel.
pub fn ellip_ke_agm(m: f64, m1: f64) -> (f64, f64) {
    let (k, kme) = ellip_k_kme(m, m1);
    if m <= 0.5 || m1 <= 0.0 {
        return (k, k - kme);
    }
    let (kp, kpmep) = ellip_k_kme(m1, m);
    (k, (FRAC_PI_2 + k * kpmep) / kp)
}

#[cfg(test)]
mod tests;
