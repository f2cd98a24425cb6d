//! How an implicit step's next guess follows from the last: the fixed-point iteration on z with
//! H(z) = zt and residual r = zt - z, accelerated by relaxation or a quasi-Newton model. Each kind
//! is one [`Acceleration`]; the implicit schemes see only the trait, so a new method (IQN-IMVJ,
//! say) is a new file here and one arm in [`new`].
//!
//! An acceleration owns all its memory from construction: no update allocates.

mod aitken;
mod columns;
mod constant;
mod iqn_ils;
mod iqn_jacobian;

use super::preconditioner::Rescaling;
use super::Implicit;

pub use aitken::Aitken;
pub use constant::Constant;
pub use iqn_ils::IqnIls;
pub use iqn_jacobian::IqnJacobian;

/// One acceleration method of the implicit iterations.
pub trait Acceleration {
    /// A window begins, or begins again after a restart: the first update relaxes by the
    /// configured factor.
    fn begin_window(&mut self);
    /// Overwrite z with the next guess, from z, zt = H(z) and r = zt - z at iteration k (1 for
    /// the first of the window).
    fn update(&mut self, k: u32, z: &mut [f64], zt: &[f64], r: &[f64]);
    /// The relaxation factor of the last update (1 for a quasi-Newton one), for the statistics.
    fn relaxation(&self) -> f64;
    /// The window was accepted: keep what it taught for the next ones.
    fn end_window(&mut self) {}
    /// Forget everything learnt in earlier windows and this one, before the engine retries a
    /// failed step. False when there is nothing to forget, so a retry would only repeat it.
    fn forget(&mut self) -> bool {
        false
    }
    /// The space of z changed by a diagonal change of variables (the scheme's preconditioner
    /// reweighed its fields): vectors stored from earlier iterations must follow.
    fn rescale(&mut self, _change: &Rescaling) {}
    /// Does it use the Jacobian of H (column-major dH/dz at the current guess)?
    fn wants_jacobian(&self) -> bool {
        false
    }
    /// The Jacobian of H at the current guess, given before an update: at the window's first
    /// (None: the participants provide none this window) and at every later one where the
    /// participants could linearise their steps.
    fn set_jacobian(&mut self, _j: Option<&[f64]>) {}
    /// At the acceptance of a converged window, from its last guess z and residual r: the
    /// acceleration's estimate of the fixed point into `out` (what the next window's first guess
    /// is extrapolated from), or false to extrapolate from the answer H(z) itself.
    fn fixed_point_estimate(&mut self, _z: &[f64], _r: &[f64], _out: &mut [f64]) -> bool {
        false
    }
}

/// The acceleration a scheme's settings ask for, sized for an unknown of length n.
pub fn new(s: &Implicit, n: usize) -> Box<dyn Acceleration> {
    match s.acceleration {
        // Plain iteration is relaxation by 1 (it reports the configured factor until its first
        // update, as the engine always has).
        scene::Acceleration::None => Box::new(Constant::new(s.relaxation, 1.0)),
        scene::Acceleration::Constant => Box::new(Constant::new(s.relaxation, s.relaxation)),
        scene::Acceleration::Aitken => Box::new(Aitken::new(s.relaxation, n)),
        scene::Acceleration::IqnIls => Box::new(IqnIls::new(s, n)),
        scene::Acceleration::IqnJacobian => Box::new(IqnJacobian::new(s, n)),
    }
}

/// z += omega r: the relaxation step all methods fall back on.
fn relax(z: &mut [f64], omega: f64, r: &[f64]) {
    for (z, r) in z.iter_mut().zip(r) {
        *z += omega * r;
    }
}

/// The Euclidean norm.
fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Iterate z = H(z) for an affine H(z) = M z + f with the acceleration until |r| < 1e-12;
    /// returns the solution and the number of evaluations of H.
    pub(super) fn solve<const N: usize>(
        acc: &mut dyn Acceleration,
        m: [[f64; N]; N],
        f: [f64; N],
        max: u32,
    ) -> ([f64; N], u32) {
        let mut z = [0.0; N];
        acc.begin_window();
        for k in 1..=max {
            let mut zt = f;
            for (i, row) in m.iter().enumerate() {
                zt[i] += row.iter().zip(&z).map(|(a, b)| a * b).sum::<f64>();
            }
            let r: Vec<f64> = zt.iter().zip(&z).map(|(a, b)| a - b).collect();
            if norm(&r) < 1e-12 {
                return (z, k);
            }
            acc.update(k, &mut z, &zt, &r);
        }
        (z, max + 1)
    }

    #[test]
    fn constant_relaxation_is_damped_iteration() {
        let mut c = Constant::new(0.5, 0.25);
        c.begin_window();
        assert_eq!(
            c.relaxation(),
            0.5,
            "the configured factor until the first update"
        );
        let mut z = [1.0, 2.0];
        c.update(1, &mut z, &[5.0, 2.0], &[4.0, 0.0]);
        assert_eq!(z, [2.0, 2.0]);
        assert_eq!(c.relaxation(), 0.25);
        assert!(!c.forget());
        // The contraction z = -z / 2 + 3 (fixed point 2) converges for 0 < w < 4 / 3.
        let (z, k) = solve(&mut Constant::new(0.5, 0.5), [[-0.5]], [3.0], 200);
        assert!((z[0] - 2.0).abs() < 1e-12 && k < 60, "{z:?} after {k}");
    }
}
