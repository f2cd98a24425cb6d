//! Bubble contents and the dynamic boundary condition (Eq. 2 with the gravity sign corrected,
//! docs/PHYSICS.md, "Dynamic and kinematic conditions").

/// Bubble contents.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum GasModel {
    /// Polytropic gas `P_g = p_g0 (V0 / V)^gamma`.
    Polytropic {
        /// Initial gas pressure.
        p_g0: f64,
        /// Polytropic exponent (1.25 for explosion products).
        gamma: f64,
    },
    /// Constant vapour pressure.
    Vapour {
        /// Vapour pressure.
        p_v: f64,
    },
}

impl GasModel {
    /// Gas pressure at volume `v` with initial volume `v0`.
    pub fn pressure(&self, v: f64, v0: f64) -> f64 {
        match *self {
            GasModel::Polytropic { p_g0, gamma } => p_g0 * (v0 / v).powf(gamma),
            GasModel::Vapour { p_v } => p_v,
        }
    }

    /// Potential energy of the contents relative to an empty bubble, such that
    /// `KE + p_inf V + gas_energy` is conserved: `P_g V / (gamma - 1)` or `-p_v V`.
    pub fn energy(&self, v: f64, v0: f64) -> f64 {
        match *self {
            GasModel::Polytropic { gamma, .. } => self.pressure(v, v0) * v / (gamma - 1.0),
            GasModel::Vapour { p_v } => -p_v * v,
        }
    }

    /// Initial wall speed from the energy integral (Eq. 9, with the square root):
    /// `R0dot^2 = (2/(3 rho)) [p_g0 (1 - a^(3 gamma - 3))/(1 - gamma) - p_inf (1 - a^-3)]`,
    /// vapour `R0dot^2 = (2/3)((p_inf - p_v)/rho)(a^-3 - 1)`, `a = r0 / r_max`. Negative values
    /// (no real start) are returned as NaN.
    pub fn energy_start_speed(&self, rho: f64, p_inf: f64, r0: f64, r_max: f64) -> f64 {
        let v2 = self.energy_start_speed_squared(rho, p_inf, r0, r_max);
        if v2 < 0.0 {
            f64::NAN
        } else {
            v2.sqrt()
        }
    }

    /// `R0dot^2` of [`GasModel::energy_start_speed`], negative where the data allow no real
    /// start (the gas alone would drive the bubble past `r_max`).
    pub fn energy_start_speed_squared(&self, rho: f64, p_inf: f64, r0: f64, r_max: f64) -> f64 {
        let a = r0 / r_max;
        match *self {
            GasModel::Polytropic { p_g0, gamma } => {
                let gas = if (gamma - 1.0).abs() < 1e-12 {
                    // limit gamma -> 1: (1 - a^(3g-3))/(1 - g) -> 3 ln a
                    p_g0 * 3.0 * a.ln()
                } else {
                    p_g0 * (1.0 - a.powf(3.0 * gamma - 3.0)) / (1.0 - gamma)
                };
                2.0 / (3.0 * rho) * (gas - p_inf * (1.0 - a.powi(-3)))
            }
            GasModel::Vapour { p_v } => 2.0 / 3.0 * (p_inf - p_v) / rho * (a.powi(-3) - 1.0),
        }
    }
}

/// Material rate of the potential on the bubble (Eq. 2 corrected):
/// `Dphi/Dt = |grad phi|^2 / 2 + (p_inf - p_g)/rho - g (z - z0)`, gravity term only when `g` is
/// given (gravity acts in -z, so buoyancy lifts the bubble).
#[inline]
pub fn dphi_dt(
    speed2: f64,
    p_inf: f64,
    p_g: f64,
    rho: f64,
    gravity: Option<f64>,
    z: f64,
    z0: f64,
) -> f64 {
    let grav = gravity.map_or(0.0, |g| g * (z - z0));
    0.5 * speed2 + (p_inf - p_g) / rho - grav
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn energy_start_matches_report_case() {
        // free_field data: R0 = 0.4, P_g0 = 1.5, gamma = 1.25, P_inf = rho = 1
        let g = GasModel::Polytropic {
            p_g0: 1.5,
            gamma: 1.25,
        };
        let v = g.energy_start_speed(1.0, 1.0, 0.4, 1.0);
        let a: f64 = 0.4;
        let exact = (2.0 / 3.0 * (1.5 * (1.0 - a.powf(0.75)) / -0.25 - (1.0 - a.powi(-3)))).sqrt();
        assert!((v - exact).abs() < 1e-14);
        // vapour
        let vap = GasModel::Vapour { p_v: 0.0 };
        let v = vap.energy_start_speed(1.0, 1.0, 0.1, 1.0);
        assert!((v - (2.0f64 / 3.0 * 999.0).sqrt()).abs() < 1e-12);
    }

    /// The gamma -> 1 branch is the limit of the general formula, with its sign: the gas term
    /// `p_g0 (1 - a^(3 gamma - 3)) / (1 - gamma) -> 3 p_g0 ln a < 0` (the scene layer once had the
    /// opposite sign here; the rule now lives in this function alone).
    #[test]
    fn energy_start_is_continuous_through_the_gamma_1_branch() {
        let v2 = |gamma| {
            GasModel::Polytropic { p_g0: 1.5, gamma }.energy_start_speed_squared(1.0, 1.0, 0.4, 1.0)
        };
        let (branch, formula) = (v2(1.0 + 1e-13), v2(1.0 + 1e-7));
        assert!(
            (branch - formula).abs() < 1e-5 * formula.abs(),
            "{branch} {formula}"
        );
        let exact = 2.0 / 3.0 * (1.5 * 3.0 * 0.4f64.ln() - (1.0 - 0.4f64.powi(-3)));
        assert!((branch - exact).abs() < 1e-12, "{branch} {exact}");
    }

    #[test]
    fn gravity_sign_lifts_bubble() {
        // below the centre (z < z0) the potential grows faster than above: the flow goes up
        let lo = dphi_dt(0.0, 1.0, 1.0, 1.0, Some(0.1), 0.5, 1.0);
        let hi = dphi_dt(0.0, 1.0, 1.0, 1.0, Some(0.1), 1.5, 1.0);
        assert!(lo > hi);
        assert_eq!(dphi_dt(2.0, 1.0, 0.5, 1.0, None, 3.0, 1.0), 1.5);
    }
}
