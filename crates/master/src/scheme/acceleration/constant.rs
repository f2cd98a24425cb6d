//! Constant relaxation (and plain iteration, by the factor 1).

use super::{relax, Acceleration};

/// z_next = z + factor r.
pub struct Constant {
    /// The factor reported before the window's first update.
    initial: f64,
    factor: f64,
    omega: f64,
}

impl Constant {
    pub fn new(initial: f64, factor: f64) -> Constant {
        Constant {
            initial,
            factor,
            omega: initial,
        }
    }
}

impl Acceleration for Constant {
    fn begin_window(&mut self) {
        self.omega = self.initial;
    }

    fn update(&mut self, _k: u32, z: &mut [f64], _zt: &[f64], r: &[f64]) {
        self.omega = self.factor;
        relax(z, self.omega, r);
    }

    fn relaxation(&self) -> f64 {
        self.omega
    }
}
