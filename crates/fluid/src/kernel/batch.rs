//! The batched ring kernel: the regular rules' quadrature points of a whole row, gathered
//! across panels ([`Lanes`]) and evaluated [`LANES`] at a time as passes over lanes, so that the
//! arithmetic vectorises and the lanes' latency chains overlap (docs/PERFORMANCE.md).

use crate::elliptic::{d_series, KeSplit, D_SERIES_MAX_M};

/// Lanes of [`ring_parts_batch`]: the most points of one regular rule.
pub const LANES: usize = 8;

/// `ln(x)` for positive normal `x`, lane by lane, as arithmetic that vectorises (the library
/// logarithm is a call per lane): `x = 2^e m` with `m` in `[sqrt(1/2), sqrt(2))` from the bits,
/// `ln m = 2 atanh(s)`, `s = (m - 1)/(m + 1)`, `|s| <= 0.1716`, by its series to `s^21`
/// (truncation 2e-18), `e ln 2` in two parts. Within 2 ulp of `f64::ln` (test
/// `ln_lanes_matches_the_library`). Why by hand: no vectorisable logarithm in `std`.
#[inline(always)]
pub fn ln_lanes(x: &[f64; LANES], out: &mut [f64; LANES]) {
    // ln 2 split as in fdlibm: the high part has 21 trailing zero bits, so e * LN2_HI is exact
    const LN2_HI: f64 = 6.931_471_803_691_238e-1;
    const LN2_LO: f64 = 1.908_214_929_270_587_7e-10;
    const SQRT2: f64 = std::f64::consts::SQRT_2;
    // 2 / (2k + 1), k = 1 ..= 10, highest first
    const C: [f64; 10] = [
        2.0 / 21.0,
        2.0 / 19.0,
        2.0 / 17.0,
        2.0 / 15.0,
        2.0 / 13.0,
        2.0 / 11.0,
        2.0 / 9.0,
        2.0 / 7.0,
        2.0 / 5.0,
        2.0 / 3.0,
    ];
    for i in 0..LANES {
        let bits = x[i].to_bits();
        // the biased exponent as a double without an int-to-float conversion (2^52 trick)
        let e = f64::from_bits((bits >> 52) | 0x4330_0000_0000_0000)
            - (4_503_599_627_370_496.0 + 1023.0);
        let m = f64::from_bits((bits & 0x000f_ffff_ffff_ffff) | 0x3ff0_0000_0000_0000);
        let big = m > SQRT2;
        let m = if big { 0.5 * m } else { m };
        let e = if big { e + 1.0 } else { e };
        let s = (m - 1.0) / (m + 1.0);
        let s2 = s * s;
        let mut p = C[0];
        for &c in &C[1..] {
            p = p * s2 + c;
        }
        // ln m = 2 s + s s2 p
        out[i] = e * LN2_HI + ((e * LN2_LO + s * s2 * p) + 2.0 * s);
    }
}

/// [`ring_parts`](super::ring_parts) for [`LANES`] source rings at once, as passes over lanes so that the
/// arithmetic vectorises and the lanes' latency chains (a division, a logarithm, the
/// polynomials, a division) overlap; only the logarithm is a call per lane. Lanes the caller
/// does not need may hold any ring off the field point. Writes `(I1, I3, C)` per lane.
#[inline(always)]
pub fn ring_parts_batch(
    rp: f64,
    rq: &[f64; LANES],
    dr: &[f64; LANES],
    dz: &[f64; LANES],
    out: &mut [[f64; LANES]; 3],
) {
    let mut m = [0.0; LANES];
    let mut m1 = [0.0; LANES];
    let mut inv_a = [0.0; LANES];
    let mut inv_sa = [0.0; LANES];
    let mut inv_b = [0.0; LANES];
    for i in 0..LANES {
        let sp = rp + rq[i];
        let a = sp * sp + dz[i] * dz[i];
        let b = dr[i] * dr[i] + dz[i] * dz[i];
        // one division for both reciprocals
        let inv_ab = 1.0 / (a * b);
        inv_a[i] = b * inv_ab;
        inv_b[i] = a * inv_ab;
        m[i] = 4.0 * rp * rq[i] * inv_a[i];
        m1[i] = b * inv_a[i];
        inv_sa[i] = a.sqrt() * inv_a[i];
    }
    let mut l = [0.0; LANES];
    ln_lanes(&m1, &mut l);
    for v in &mut l {
        *v = -*v;
    }
    for i in 0..LANES {
        let (k, e) = KeSplit::new(m1[i]).ke(l[i]);
        let d = if m[i] < D_SERIES_MAX_M {
            d_series(m[i])
        } else {
            (k - e) / m[i]
        };
        out[0][i] = 4.0 * k * inv_sa[i];
        out[1][i] = 4.0 * e * inv_sa[i] * inv_b[i];
        out[2][i] = 8.0 * rp * d * inv_a[i] * inv_sa[i];
    }
}

/// On the axis (`r_p = 0`: `m = 0`, `K = E = pi / 2`) the ring integrals are elementary,
/// `I1 = 2 pi / rho` and `I3 = 2 pi / rho^3` with `rho = |p - q|` the same for the whole ring,
/// and `C = 0`: a square root and a division per lane instead of a logarithm and four
/// polynomials. Agrees with [`ring_parts_batch`] at `rp = 0` to rounding (its fits give
/// `K(0)` and `E(0)` within 2e-16; test `the_axis_kernel_agrees_with_the_general_one`).
#[inline(always)]
pub fn axis_parts_batch(dr: &[f64; LANES], dz: &[f64; LANES], out: &mut [[f64; LANES]; 3]) {
    use std::f64::consts::TAU;
    for i in 0..LANES {
        let b = dr[i] * dr[i] + dz[i] * dz[i];
        let i1 = TAU / b.sqrt();
        out[0][i] = i1;
        out[1][i] = i1 / b;
        out[2][i] = 0.0;
    }
}

/// Which ring kernel a batch evaluates.
#[derive(Debug, Default, Clone, Copy, PartialEq, Eq)]
pub(super) enum RingKernel {
    /// [`ring_parts_batch`]: any field point.
    #[default]
    General,
    /// [`axis_parts_batch`]: a field point on the axis (`r_p = 0`).
    Axis,
}

/// Regular-rule points of one field point gathered across panels, flushed through the batched
/// kernel when full (so no lane is wasted on a 3-point rule).
#[derive(Debug, Default)]
pub(super) struct Lanes {
    pub(super) kernel: RingKernel,
    pub(super) n: usize,
    pub(super) t: [f64; LANES],
    pub(super) rq: [f64; LANES],
    pub(super) dr: [f64; LANES],
    pub(super) dz: [f64; LANES],
    /// Gauss weight times the integration length (span times panel length).
    pub(super) w: [f64; LANES],
    /// In-plane normal offset of the field point from the panel.
    pub(super) delta: [f64; LANES],
    pub(super) nr: [f64; LANES],
    pub(super) col: [usize; LANES],
    /// With the axial derivative ([`Lanes::flush_with`]): the panel's axial normal component
    /// and the sign of the field point's height in `zp` (-1 for the image).
    pub(super) nz: [f64; LANES],
    pub(super) sgn: [f64; LANES],
}

/// The rows of `dG/dz_p`, `dH/dz_p` of an axis point `(0, z_p)`, beside its rows of `G`, `H`.
pub(super) struct AxialRows<'a> {
    pub(super) g: &'a mut [f64],
    pub(super) h: &'a mut [f64],
}

impl Lanes {
    pub(super) fn flush(&mut self, rp: f64, grow: &mut [f64], hrow: &mut [f64]) {
        self.flush_with(rp, grow, hrow, None);
    }

    /// [`Self::flush`], and with `d` (the axis kernel only) the points' axial derivatives from
    /// the same square roots: `d I1 / dz_p = -I3 dz`, `d I3 / dz_p = -3 I3 dz / rho^2`, `d delta
    /// / dz_p = n_z` (`C = 0` on the axis, and so is its derivative).
    pub(super) fn flush_with(
        &mut self,
        rp: f64,
        grow: &mut [f64],
        hrow: &mut [f64],
        d: Option<&mut AxialRows<'_>>,
    ) {
        let n = self.n;
        if n == 0 {
            return;
        }
        // unused lanes repeat the first point (a valid ring; results ignored)
        for i in n..LANES {
            self.rq[i] = self.rq[0];
            self.dr[i] = self.dr[0];
            self.dz[i] = self.dz[0];
        }
        let mut out = [[0.0; LANES]; 3];
        match self.kernel {
            RingKernel::General => ring_parts_batch(rp, &self.rq, &self.dr, &self.dz, &mut out),
            RingKernel::Axis => axis_parts_batch(&self.dr, &self.dz, &mut out),
        }
        for i in 0..n {
            let wt = self.w[i] * self.rq[i];
            let g = wt * out[0][i];
            let h = wt * (self.delta[i] * out[1][i] - self.nr[i] * out[2][i]);
            let (t, c) = (self.t[i], self.col[i]);
            grow[c] += (1.0 - t) * g;
            grow[c + 1] += t * g;
            hrow[c] += (1.0 - t) * h;
            hrow[c + 1] += t * h;
        }
        if let Some(d) = d {
            debug_assert!(self.kernel == RingKernel::Axis);
            for i in 0..n {
                let wt = self.sgn[i] * self.w[i] * self.rq[i];
                let (dz, i3) = (self.dz[i], out[1][i]);
                let b = self.dr[i] * self.dr[i] + dz * dz;
                let dg = -wt * i3 * dz;
                let dh = wt * i3 * (self.nz[i] - 3.0 * self.delta[i] * dz / b);
                let (t, c) = (self.t[i], self.col[i]);
                d.g[c] += (1.0 - t) * dg;
                d.g[c + 1] += t * dg;
                d.h[c] += (1.0 - t) * dh;
                d.h[c + 1] += t * dh;
            }
        }
        self.n = 0;
    }
}
