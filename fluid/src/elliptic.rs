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
mod tests {
    use super::*;

    fn rel(a: f64, b: f64) -> f64 {
        ((a - b) / b).abs()
    }

    /// `(m1, K hi, K lo, E hi, E lo)`: double-double values of `K(1 - m1)`, `E(1 - m1)` from
    /// `scripts/reference/ellip_reference.py` (mpmath, 60 digits).
    const REFERENCE: &[(f64, f64, f64, f64, f64)] = &[
        (
            1e-16,
            19.806975105072258,
            -1.4316431630891158e-15,
            1.0000000000000009,
            7.717033555348758e-17,
        ),
        (
            3.1622776601683793e-16,
            19.231328831823745,
            6.965277288163127e-16,
            1.0000000000000029,
            7.510327148179799e-17,
        ),
        (
            1e-15,
            18.655682558575236,
            1.2390694739705004e-15,
            1.000000000000009,
            -2.5987522638663027e-17,
        ),
        (
            3.1622776601683794e-15,
            18.080036285326734,
            8.607068394110079e-16,
            1.0000000000000278,
            4.090238939021554e-17,
        ),
        (
            1e-14,
            17.50439001207825,
            1.374700303397411e-15,
            1.000000000000085,
            -2.1133625895631166e-17,
        ),
        (
            3.1622776601683796e-14,
            16.928743738829827,
            -1.6499847681277455e-15,
            1.0000000000002598,
            -3.094121262217781e-17,
        ),
        (
            1e-13,
            16.35309746558157,
            1.6411417114191266e-15,
            1.0000000000007927,
            -4.436630327373749e-17,
        ),
        (
            3.162277660168379e-13,
            15.777451192333844,
            3.4972299170410334e-16,
            1.0000000000024156,
            -4.612648782058605e-17,
        ),
        (
            1e-12,
            15.201804919087715,
            -1.7779607517770807e-16,
            1.000000000007351,
            -1.0623110335705338e-16,
        ),
        (
            3.1622776601683794e-12,
            14.626158645846425,
            2.731639654268655e-16,
            1.0000000000223355,
            -4.885452326025649e-17,
        ),
        (
            1e-11,
            14.050512372619767,
            8.159803577326001e-16,
            1.0000000000677525,
            9.156240403702778e-17,
        ),
        (
            3.1622776601683794e-11,
            13.474866099437254,
            -6.263777634979285e-16,
            1.0000000002051506,
            8.284648114596793e-17,
        ),
        (
            1e-10,
            12.899219826387599,
            7.301222902480657e-16,
            1.000000000619961,
            1.987809754687144e-17,
        ),
        (
            3.1622776601683795e-10,
            12.323573553736814,
            3.900153367317661e-16,
            1.000000001869471,
            1.0325523172830586e-16,
        ),
        (
            1e-09,
            11.747927282280077,
            6.658860913728047e-16,
            1.0000000056239637,
            -9.735803209938939e-17,
        ),
        (
            3.1622776601683795e-09,
            11.17228101438648,
            -4.648666939058762e-16,
            1.000000016874358,
            1.2639485144109904e-17,
        ),
        (
            1e-08,
            10.59663475708766,
            3.038578467040901e-16,
            1.0000000504831739,
            -1.961446273082242e-17,
        ),
        (
            3.162277660168379e-08,
            10.02098853116474,
            -8.549849976009826e-16,
            1.0000001505400473,
            -9.444361194728105e-17,
        ),
        (
            1e-07,
            9.445342397732617,
            9.639008175983004e-17,
            1.0000004472671251,
            -1.0561667724176358e-16,
        ),
        (
            3.162277660168379e-07,
            8.869696535504737,
            1.1500511367411115e-16,
            1.0000013233652665,
            -2.7370540686384142e-17,
        ),
        (
            1e-06,
            8.29405146361544,
            -7.588886471760146e-16,
            1.000003897026172,
            7.719978818358931e-17,
        ),
        (
            3.162277660168379e-06,
            7.718408678226949,
            -4.316127469924423e-18,
            1.0000114133102953,
            1.7889194819563638e-17,
        ),
        (
            1e-05,
            7.142772450581778,
            1.39368296585235e-16,
            1.0000332138990828,
            7.6838802785005e-17,
        ),
        (
            3.1622776601683795e-05,
            6.5671548329913945,
            8.099422868557075e-17,
            1.000095930473273,
            1.0919566170647907e-17,
        ),
        (
            0.0001,
            5.991589340506996,
            1.6985172479488416e-16,
            1.000274582430663,
            4.776720839086633e-17,
        ),
        (
            0.00031622776601683794,
            5.416167434713054,
            3.2106513889131743e-16,
            1.0007773403651627,
            6.479800774726113e-17,
        ),
        (
            0.001,
            4.841132560550297,
            1.8272748097769278e-16,
            1.0021707908344453,
            -1.027469830214431e-16,
        ),
        (
            0.0031622776601683794,
            4.267110927304689,
            3.988641923859021e-17,
            1.0059582139224363,
            4.658200590492989e-18,
        ),
        (
            0.01,
            3.6956373629898747,
            3.962169442181278e-18,
            1.015993545025224,
            -5.154460694411894e-17,
        ),
        (
            0.025000000000000022,
            3.2448606946604013,
            -5.728413366975994e-17,
            1.0343896103962897,
            4.620826581667512e-17,
        ),
        (
            0.03162277660168379,
            3.1302194388828,
            6.631073528477086e-17,
            1.0417067039272705,
            1.018641705698851e-16,
        ),
        (
            0.050000000000000044,
            2.9083372484445515,
            1.241082931563886e-16,
            1.0604737277662784,
            -6.532064276995205e-17,
        ),
        (
            0.07499999999999996,
            2.71421613166542,
            5.5414934542462803e-17,
            1.0835663830762703,
            8.586606402181691e-17,
        ),
        (
            0.09999999999999998,
            2.5780921133481733,
            -4.9364080809104914e-17,
            1.1047747327040733,
            -2.880399641779199e-17,
        ),
        (
            0.1,
            2.5780921133481733,
            -1.799641673212991e-16,
            1.1047747327040733,
            -6.085789770965524e-18,
        ),
        (
            0.125,
            2.473596173751344,
            -1.952411199918014e-16,
            1.1246173251197522,
            3.997052678680857e-18,
        ),
        (
            0.15000000000000002,
            2.38901648632558,
            -6.432612668575424e-17,
            1.1433957918831659,
            -9.311402241766382e-18,
        ),
        (
            0.17500000000000004,
            2.3181226217125106,
            -1.2723781514561127e-16,
            1.1613071521962828,
            9.007555011285423e-17,
        ),
        (
            0.19999999999999996,
            2.257205326820854,
            -8.525937861403251e-17,
            1.1784899243278384,
            1.0345419764193529e-16,
        ),
        (
            0.22499999999999998,
            2.203878143283961,
            -2.2049551352523324e-16,
            1.1950466186998059,
            -9.426170098688568e-17,
        ),
        (
            0.25,
            2.1565156474996434,
            -1.8227847726179283e-16,
            1.2110560275684594,
            9.92228359703654e-17,
        ),
        (
            0.275,
            2.1139612906234606,
            1.171024604036337e-16,
            1.2265805075681304,
            -1.0779626370023908e-16,
        ),
        (
            0.30000000000000004,
            2.075363135292469,
            3.896756640734117e-18,
            1.2416705679458229,
            -8.99561212037142e-17,
        ),
        (
            0.31622776601683794,
            2.0521145343828286,
            -1.8611977813355818e-16,
            1.2512531771091207,
            8.456696747556139e-17,
        ),
        (
            0.32499999999999996,
            2.0400757055044774,
            1.4675643442206435e-16,
            1.2563679036477207,
            -3.514230187348426e-17,
        ),
        (
            0.35,
            2.0075983984243764,
            -4.416321986781039e-17,
            1.2707074796501496,
            1.0196112138508533e-16,
        ),
        (
            0.375,
            1.9775352502356114,
            4.229300629921064e-17,
            1.2847190098660632,
            -4.739862340744478e-17,
        ),
        (
            0.4,
            1.9495677498060258,
            9.603388497346483e-17,
            1.2984280350469133,
            -1.0732994121526708e-16,
        ),
        (
            0.42500000000000004,
            1.9234359336463598,
            6.478395556428728e-17,
            1.3118567265988093,
            -9.706639803425805e-17,
        ),
        (
            0.44999999999999996,
            1.8989249102715535,
            4.4539314618378786e-17,
            1.32502449795823,
            9.551184945178395e-17,
        ),
        (
            0.475,
            1.875855045475176,
            1.3626489384635798e-18,
            1.3379484776717092,
            -7.771411652862474e-17,
        ),
        (
            0.5,
            1.8540746773013719,
            4.2208106329620787e-17,
            1.3506438810476755,
            -1.8269933103936427e-17,
        ),
        (
            0.525,
            1.8334546172017125,
            6.442310957607567e-17,
            1.3631243060732152,
            6.182537680318104e-17,
        ),
        (
            0.55,
            1.8138839368169826,
            4.261024979627338e-17,
            1.3754019718711163,
            -3.420883097096819e-17,
        ),
        (
            0.575,
            1.7952666961103758,
            5.2999525076260654e-17,
            1.3874879129359283,
            -4.742398432856487e-17,
        ),
        (
            0.6,
            1.7775193714912534,
            -4.7095503648570156e-17,
            1.3993921388974322,
            4.799935569554539e-17,
        ),
        (
            0.625,
            1.7605688117719545,
            3.9696153067701704e-17,
            1.4111237670965147,
            9.409839213963508e-17,
        ),
        (
            0.65,
            1.7443505972256133,
            -2.4243664878211185e-17,
            1.4226911334908792,
            1.4001465522003002e-17,
        ),
        (
            0.675,
            1.728807710077484,
            3.177519754227626e-17,
            1.4341018861205754,
            1.0488678734686905e-16,
        ),
        (
            0.7,
            1.7138894481787912,
            -9.808296988256979e-17,
            1.4453630644126652,
            8.714700484355717e-17,
        ),
        (
            0.725,
            1.6995505304356084,
            5.83845332490062e-17,
            1.4564811668935007,
            9.273127592807334e-17,
        ),
        (
            0.75,
            1.685750354812596,
            -9.540573578758024e-18,
            1.4674622093394272,
            -1.5002704549503613e-17,
        ),
        (
            0.775,
            1.672452378756527,
            3.5104117286395145e-17,
            1.4783117749856727,
            -8.76024242431968e-17,
        ),
        (
            0.8,
            1.6596235986105279,
            9.478249936427168e-17,
            1.489035058095853,
            4.473284878988923e-17,
        ),
        (
            0.825,
            1.6472341096551903,
            4.668599844743107e-17,
            1.4996369019472606,
            1.8120363627480212e-17,
        ),
        (
            0.85,
            1.63525673226458,
            9.866461267699198e-17,
            1.5101218320928198,
            -8.6327951851445e-17,
        ),
        (
            0.875,
            1.6236666926210273,
            7.133466496588702e-17,
            1.5204940856066973,
            -9.395269773243923e-17,
        ),
        (
            0.9,
            1.6124413487202194,
            7.763040692868052e-18,
            1.5307576368977631,
            9.282706926682865e-17,
        ),
        (
            0.925,
            1.601559954182731,
            -2.9893527602080065e-17,
            1.5409162205764153,
            -5.429357571205919e-17,
        ),
        (
            0.95,
            1.5910034537907922,
            -2.2828233899598343e-17,
            1.5509733517804722,
            6.747532872037904e-17,
        ),
        (
            0.975,
            1.5807543057793239,
            -4.995135763238468e-17,
            1.560932344300892,
            8.040254973602475e-17,
        ),
        (
            0.99,
            1.574745561517356,
            -5.1089588517502626e-17,
            1.5668619420216683,
            1.901207968786477e-18,
        ),
        (
            0.999,
            1.5711892469233444,
            3.3916792374222226e-17,
            1.5704035540514236,
            4.952723546414922e-17,
        ),
        (
            0.9999,
            1.5708355989121523,
            -6.60559985025223e-17,
            1.5707570561503852,
            1.0252058120624923e-16,
        ),
        (
            0.99999,
            1.570800253807803,
            9.450547972555217e-17,
            1.5707923997967166,
            -7.604559990768874e-17,
        ),
        (
            0.999999,
            1.5707967194941992,
            3.310838148191863e-17,
            1.5707959340957414,
            -8.598300773346253e-17,
        ),
        (
            0.9999999,
            1.570796366064807,
            -1.5202215212635403e-17,
            1.5707962875249877,
            5.597633819059411e-17,
        ),
        (
            0.99999999,
            1.5707963307218875,
            -3.459802031893227e-17,
            1.5707963228679058,
            -5.0255688856951723e-17,
        ),
        (
            0.999999999,
            1.5707963271875958,
            -7.444054455128984e-17,
            1.5707963264021976,
            -2.4992118311576125e-17,
        ),
        (
            0.9999999999,
            1.5707963268341665,
            5.200500673960151e-17,
            1.5707963267556266,
            7.046114579693399e-17,
        ),
    ];

    #[test]
    fn against_fifty_digit_table() {
        let (mut ek, mut ee) = (0.0f64, 0.0f64);
        for &(m1, kh, kl, eh, el) in REFERENCE {
            let (kc, ec) = ellip_ke_from_m1(m1);
            // kc - kh is exact (Sterbenz), so the error is resolved below half an ulp
            ek = ek.max(((kc - kh) - kl).abs() / kh);
            ee = ee.max(((ec - eh) - el).abs() / eh);
        }
        println!("max rel error over the table: K {ek:.3e}, E {ee:.3e}");
        assert!(ek <= 2e-16, "K max rel error {ek:e}");
        assert!(ee <= 2e-16, "E max rel error {ee:e}");
    }

    #[test]
    fn polynomial_agrees_with_agm() {
        // dense sweep in m and in log(m1): the two independent methods within a few ulp
        let mut worst = (0.0f64, 0.0f64);
        for i in 0..=2000 {
            let m1 = 10f64.powf(-16.0 * i as f64 / 2000.0);
            for (m, m1) in [(1.0 - m1, m1), (m1, 1.0 - m1)] {
                let (k, e) = ellip_ke_m1(m, m1);
                let (ka, ea) = ellip_ke_agm(m, m1);
                worst.0 = worst.0.max(rel(k, ka));
                worst.1 = worst.1.max(rel(e, ea));
            }
        }
        assert!(worst.0 < 6e-16 && worst.1 < 6e-16, "{worst:?}");
    }

    #[test]
    fn reference_values() {
        let (k, e) = ellip_ke(0.5);
        assert!(rel(k, 1.854_074_677_301_372) < 2e-16, "K(0.5) = {k}");
        assert!(rel(e, 1.350_643_881_047_675_5) < 2e-16, "E(0.5) = {e}");
        let (k0, e0) = ellip_ke(0.0);
        assert!(rel(k0, FRAC_PI_2) < 2e-16 && rel(e0, FRAC_PI_2) < 2e-16);
        // A&S table 17.1 / DLMF: K(0.9) = 2.578092113348173, E(0.9) = 1.104774732704073
        let (k, e) = ellip_ke(0.9);
        assert!(rel(k, 2.578_092_113_348_173) < 1e-15, "K(0.9) = {k}");
        assert!(rel(e, 1.104_774_732_704_073) < 1e-15, "E(0.9) = {e}");
        assert_eq!(ellip_ke_from_m1(0.0), (f64::INFINITY, 1.0));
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
    }

    #[test]
    fn d_is_continuous_and_accurate() {
        // D from the AGM's cancellation-free K - E, across the series switch
        let mut worst = 0.0f64;
        for i in 0..=400 {
            let m = 10f64.powf(-12.0 + 12.0 * i as f64 / 400.0) * 0.999;
            let (_, _, d) = ellip_ked_m1(m, 1.0 - m);
            let (_, kme) = ellip_k_kme(m, 1.0 - m);
            worst = worst.max(rel(d, kme / m));
        }
        assert!(worst < 1e-14, "D max rel error {worst:e}");
        let (_, _, d0) = ellip_ked_m1(0.0, 1.0);
        assert!(rel(d0, std::f64::consts::FRAC_PI_4) < 1e-16);
    }

    #[test]
    fn split_recombines() {
        for &m1 in &[1e-9, 0.01, 0.3, 0.9] {
            let s = KeSplit::new(m1);
            let l = -f64::ln(m1);
            let (k, e) = s.ke(l);
            assert!(rel(s.ak() + l * s.bk(), k) < 4e-16);
            assert!(rel(s.ae() + l * s.be(), e) < 4e-16);
        }
    }

    #[test]
    fn against_quadrature() {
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
