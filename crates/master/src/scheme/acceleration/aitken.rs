//! Aitken's dynamic relaxation: the factor follows the secant of the last two residuals, which
//! finds the optimal relaxation when the iteration map has one dominant real eigenvalue.

use super::{relax, Acceleration};

pub struct Aitken {
    /// The factor of each window's first update.
    initial: f64,
    omega: f64,
    /// The residual of the previous iteration.
    r_old: Vec<f64>,
}

impl Aitken {
    pub fn new(initial: f64, n: usize) -> Aitken {
        Aitken {
            initial,
            omega: initial,
            r_old: vec![0.0; n],
        }
    }
}

impl Acceleration for Aitken {
    fn begin_window(&mut self) {
        self.omega = self.initial;
    }

    /// omega_k = -omega_{k-1} r_{k-1} . (r_k - r_{k-1}) / |r_k - r_{k-1}|^2.
    fn update(&mut self, k: u32, z: &mut [f64], _zt: &[f64], r: &[f64]) {
        if k > 1 {
            let mut num = 0.0;
            let mut den = 0.0;
            for (a, b) in r.iter().zip(&self.r_old) {
                num += b * (a - b);
                den += (a - b) * (a - b);
            }
            if den > 0.0 {
                self.omega = -self.omega * num / den;
            }
        }
        self.r_old.copy_from_slice(r);
        relax(z, self.omega, r);
    }

    fn relaxation(&self) -> f64 {
        self.omega
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::solve;
    use super::*;

    /// On a linear map with one eigenvalue (M = lambda I) the secant is exact: the second
    /// update's factor is 1 / (1 - lambda), which lands on the fixed point. Plain iteration
    /// would diverge (lambda = -3).
    #[test]
    fn aitken_finds_the_relaxation_of_a_linear_2x2_fixed_point() {
        let mut a = Aitken::new(0.1, 2);
        let (z, k) = solve(&mut a, [[-3.0, 0.0], [0.0, -3.0]], [4.0, 8.0], 10);
        assert!(
            (z[0] - 1.0).abs() < 1e-12 && (z[1] - 2.0).abs() < 1e-12,
            "{z:?}"
        );
        assert_eq!(k, 3, "two updates");
        assert!((a.relaxation() - 0.25).abs() < 1e-14, "{}", a.relaxation());
        a.begin_window();
        assert_eq!(a.relaxation(), 0.1);
        // A coupled 2x2 map with real eigenvalues -2 and -0.5: Aitken still converges.
        let (z, k) = solve(&mut a, [[-1.25, 0.75], [0.75, -1.25]], [1.0, 2.0], 200);
        let x = [
            (1.0 * 2.25 + 2.0 * 0.75) / 4.5,
            (2.0 * 2.25 + 1.0 * 0.75) / 4.5,
        ];
        assert!(
            (z[0] - x[0]).abs() < 1e-11 && (z[1] - x[1]).abs() < 1e-11,
            "{z:?} {x:?}"
        );
        assert!(k < 100, "{k}");
    }
}
