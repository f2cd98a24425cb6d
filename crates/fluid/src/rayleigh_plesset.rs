//! Rayleigh-Plesset reference for a spherical bubble in an unbounded fluid, same gas law:
//! `R R'' + 3/2 R'^2 = (P_g(R) - p_inf) / rho`, `P_g = p_g0 (R0/R)^(3 gamma)` or `p_v`.
//!
//! Classical RK4 with a step limited by the local time scales `R/|R'|` and `sqrt(R/|R''|)`, so the
//! fast minimum of a gas bubble and the singular end of a vapour collapse are resolved. A vapour
//! collapse is followed to `R = 1e-4 R0` and the remaining time added from the asymptote
//! `R' ~ R^{-3/2}` (`t_rest = (2/5) R / |R'|`).

use crate::gas::GasModel;

/// Most steps of one integration (the reference cases take 1e4 to 1e6).
pub const MAX_STEPS: usize = 20_000_000;

/// Result of a Rayleigh-Plesset integration.
#[derive(Debug, Clone, PartialEq)]
pub struct RpResult {
    /// Time of the first maximum of R (NaN if none before the end).
    pub t_max: f64,
    /// First maximum radius.
    pub r_max: f64,
    /// Time of the first minimum after the maximum (the period for a start at rest at the
    /// minimum), or the collapse time of a vapour bubble.
    pub t_min: f64,
    /// That minimum radius (0 for a vapour collapse).
    pub r_min: f64,
    /// Samples `(t, R, R')`.
    pub samples: Vec<(f64, f64, f64)>,
}

/// Integrate from `(r0, rdot0)` until the first minimum after a maximum (gas), the collapse
/// (vapour), or `t_end`.
pub fn integrate(gas: GasModel, rho: f64, p_inf: f64, r0: f64, rdot0: f64, t_end: f64) -> RpResult {
    let acc = |r: f64, v: f64| -> f64 {
        let pg = gas_pressure(gas, r0, r);
        ((pg - p_inf) / rho - 1.5 * v * v) / r
    };
    integrate_with(gas, acc, r0, rdot0, t_end)
}

/// Pressure of the contents at radius `r` (initial radius `r0`).
pub(crate) fn gas_pressure(gas: GasModel, r0: f64, r: f64) -> f64 {
    match gas {
        GasModel::Polytropic { p_g0, gamma } => p_g0 * (r0 / r).powf(3.0 * gamma),
        GasModel::Vapour { p_v } => p_v,
    }
}

/// The integrator of [`integrate`] for any radial equation `R'' = acc(R, R')` whose vapour
/// collapse keeps the asymptote `R' ~ R^{-3/2}` (the image model of [`crate::image_model`]).
pub(crate) fn integrate_with(
    gas: GasModel,
    acc: impl Fn(f64, f64) -> f64,
    r0: f64,
    rdot0: f64,
    t_end: f64,
) -> RpResult {
    let (mut t, mut r, mut v) = (0.0f64, r0, rdot0);
    let mut samples = vec![(t, r, v)];
    let (mut t_max, mut r_max) = (f64::NAN, f64::NAN);
    let (mut t_min, mut r_min) = (f64::NAN, f64::NAN);
    let base = 1e-4 * t_end.max(1e-12);
    let mut passed_max = false;
    // Bounded: at most MAX_STEPS steps, and a step that no longer advances `t` (or a NaN
    // state) ends the integration with what it has.
    for _ in 0..MAX_STEPS {
        if t.partial_cmp(&t_end) != Some(std::cmp::Ordering::Less) {
            break;
        }
        let a = acc(r, v);
        let mut h = base;
        if v.abs() > 0.0 {
            h = h.min(2e-3 * r / v.abs());
        }
        if a.abs() > 0.0 {
            h = h.min(2e-3 * (r / a.abs()).sqrt());
        }
        h = h.min(t_end - t).max(1e-300);
        if t + h == t || !(r.is_finite() && v.is_finite()) {
            break;
        }
        let (k1r, k1v) = (v, a);
        let (k2r, k2v) = (v + 0.5 * h * k1v, acc(r + 0.5 * h * k1r, v + 0.5 * h * k1v));
        let (k3r, k3v) = (v + 0.5 * h * k2v, acc(r + 0.5 * h * k2r, v + 0.5 * h * k2v));
        let (k4r, k4v) = (v + h * k3v, acc(r + h * k3r, v + h * k3v));
        let rn = r + h / 6.0 * (k1r + 2.0 * k2r + 2.0 * k3r + k4r);
        let vn = v + h / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
        // extrema by the sign change of R', located linearly (the step is small there)
        if v > 0.0 && vn <= 0.0 && !passed_max {
            let f = v / (v - vn);
            t_max = t + f * h;
            r_max = r.max(rn);
            passed_max = true;
        }
        if v < 0.0 && vn >= 0.0 && (passed_max || rdot0 < 0.0) {
            let f = -v / (vn - v);
            t_min = t + f * h;
            r_min = r.min(rn);
            samples.push((t + h, rn, vn));
            break;
        }
        if let GasModel::Vapour { .. } = gas {
            if rn < 1e-4 * r0 && vn < 0.0 {
                t_min = t + h + 0.4 * rn / vn.abs();
                r_min = 0.0;
                samples.push((t + h, rn, vn));
                break;
            }
        }
        t += h;
        r = rn;
        v = vn;
        samples.push((t, r, v));
    }
    RpResult {
        t_max,
        r_max,
        t_min,
        r_min,
        samples,
    }
}

/// Interpolated radius at time `t` from the samples (linear).
pub fn radius_at(res: &RpResult, t: f64) -> f64 {
    let s = &res.samples;
    match s.iter().position(|x| x.0 >= t) {
        Some(0) => s[0].1,
        Some(i) => {
            let (a, b) = (s[i - 1], s[i]);
            a.1 + (b.1 - a.1) * (t - a.0) / (b.0 - a.0)
        }
        None => s.last().map_or(f64::NAN, |x| x.1),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn rayleigh_collapse_time() {
        let res = integrate(GasModel::Vapour { p_v: 0.0 }, 1.0, 1.0, 1.0, 0.0, 5.0);
        assert!((res.t_min - 0.914_681).abs() < 2e-5, "t_c = {}", res.t_min);
    }

    #[test]
    fn reference_cases() {
        // vapour growth from R0 = 0.1 with the energy-integral start
        let vap = GasModel::Vapour { p_v: 0.0 };
        let v0 = vap.energy_start_speed(1.0, 1.0, 0.1, 1.0);
        let res = integrate(vap, 1.0, 1.0, 0.1, v0, 5.0);
        assert!((res.t_max - 0.91313).abs() < 2e-4, "t_max {}", res.t_max);
        assert!((res.r_max - 1.0).abs() < 1e-4, "r_max {}", res.r_max);
        // free_field gas
        let g = GasModel::Polytropic {
            p_g0: 1.5,
            gamma: 1.25,
        };
        let v0 = g.energy_start_speed(1.0, 1.0, 0.4, 1.0);
        let res = integrate(g, 1.0, 1.0, 0.4, v0, 5.0);
        assert!((res.t_max - 0.8978).abs() < 2e-4, "t_max {}", res.t_max);
        assert!((res.r_max - 1.0).abs() < 1e-4, "r_max {}", res.r_max);
        assert!((res.t_min - 1.8591).abs() < 2e-4, "t_min {}", res.t_min);
        assert!((res.r_min - 0.0883).abs() < 1e-4, "r_min {}", res.r_min);
        // explosion: gas at rest at R0 = 0.148509, P_g0 = 100
        let g = GasModel::Polytropic {
            p_g0: 100.0,
            gamma: 1.25,
        };
        let res = integrate(g, 1.0, 1.0, 0.148509, 0.0, 5.0);
        assert!((res.t_min - 1.98865).abs() < 2e-4, "period {}", res.t_min);
        assert!((res.r_max - 1.0).abs() < 1e-3, "r_max {}", res.r_max);
    }
}
