//! The per-field scaling of the parallel schemes' stacked unknown z = (w_x x, w_y y). The two
//! fields (pressures and normal velocities on the bubble; forces and displacements elsewhere)
//! differ by orders of magnitude and change with the collapse, so an unscaled least squares of
//! IQN-ILS would fit the larger field only. The weights are the inverse rms of each field's
//! first answers of a window, preCICE's "value" preconditioner updated once per window.
//!
//! The scheme owns the preconditioner; the accelerations only ever see vectors of z, and when
//! the weights change, a [`Rescaling`] of the space their stored vectors live in (a diagonal
//! change of variables, with no notion of fields).

use super::norm;

/// A diagonal change of variables of z: every stored vector v of the old space is `v * d` in
/// the new one, d = `ratio.0` on `[..split]` and `ratio.1` on `[split..]`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Rescaling {
    split: usize,
    ratio: (f64, f64),
}

impl Rescaling {
    /// Re-express `v` (a vector of the old space, or a difference of two) in the new space.
    pub fn apply(&self, v: &mut [f64]) {
        let (a, b) = self.ratio;
        v[..self.split].iter_mut().for_each(|x| *x *= a);
        v[self.split..].iter_mut().for_each(|x| *x *= b);
    }

    /// No change: the stored vectors stay as they are.
    pub fn is_identity(&self) -> bool {
        self.ratio == (1.0, 1.0)
    }

    #[cfg(test)]
    pub fn new(split: usize, ratio: (f64, f64)) -> Rescaling {
        Rescaling { split, ratio }
    }
}

/// The weights of the two fields of z, set at a window's first answers.
pub(super) struct Preconditioner {
    /// Length of the first field (x).
    split: usize,
    /// The weights of this window's iterations ((1, 1) until its first answers).
    weights: (f64, f64),
    /// The weights the accelerations' stored vectors are in (the last window that set them).
    stored: (f64, f64),
    /// The next answers set the weights.
    pending: bool,
}

impl Preconditioner {
    pub fn new(split: usize) -> Preconditioner {
        Preconditioner {
            split,
            weights: (1.0, 1.0),
            stored: (1.0, 1.0),
            pending: false,
        }
    }

    /// A window begins: z is unweighted until its first answers set the weights.
    pub fn begin_window(&mut self) {
        self.weights = (1.0, 1.0);
        self.pending = true;
    }

    /// At every evaluation, from the answers x, y: at the window's first, set the weights by
    /// them and return the change from the weights the stored vectors are in (None at later
    /// evaluations, which keep the weights).
    pub fn weigh(&mut self, x: &[f64], y: &[f64]) -> Option<Rescaling> {
        if !self.pending {
            return None;
        }
        // By the first answers: the values at t_i may be all zero (a structure at rest).
        let inverse_rms = |v: &[f64]| {
            let n = norm(v) / (v.len().max(1) as f64).sqrt();
            if n > 0.0 && n.is_finite() {
                1.0 / n
            } else {
                1.0
            }
        };
        let old = self.stored;
        self.weights = (inverse_rms(x), inverse_rms(y));
        self.stored = self.weights;
        self.pending = false;
        Some(Rescaling {
            split: self.split,
            ratio: (self.weights.0 / old.0, self.weights.1 / old.1),
        })
    }

    /// z = (w_x x, w_y y).
    pub fn apply(&self, x: &[f64], y: &[f64], z: &mut [f64]) {
        let (zx, zy) = z.split_at_mut(self.split);
        for (o, v) in zx.iter_mut().zip(x) {
            *o = v * self.weights.0;
        }
        for (o, v) in zy.iter_mut().zip(y) {
            *o = v * self.weights.1;
        }
    }

    /// (x, y) = (z_x / w_x, z_y / w_y).
    pub fn revert(&self, z: &[f64], x: &mut [f64], y: &mut [f64]) {
        for (p, z) in x.iter_mut().zip(&z[..self.split]) {
            *p = z / self.weights.0;
        }
        for (p, z) in y.iter_mut().zip(&z[self.split..]) {
            *p = z / self.weights.1;
        }
    }

    /// The unweighted norms of the two fields of a vector of z (a residual).
    pub fn field_norms(&self, r: &[f64]) -> (f64, f64) {
        (
            norm(&r[..self.split]) / self.weights.0,
            norm(&r[self.split..]) / self.weights.1,
        )
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The weights make each field's first answers of unit rms, apply and revert are inverse,
    /// and a field at rest (all zero) keeps weight 1 instead of an infinite one.
    #[test]
    fn weights_are_inverse_rms_of_the_first_answers_and_revert_undoes_apply() {
        let mut p = Preconditioner::new(2);
        p.begin_window();
        let change = p
            .weigh(&[3.0, 4.0], &[0.0])
            .expect("the first answers set weights");
        // rms(3, 4) = 5 / sqrt(2); the field at rest keeps 1.
        let w = 2f64.sqrt() / 5.0;
        assert_eq!(change.split, 2);
        assert!(
            (change.ratio.0 - w).abs() < 1e-16 && change.ratio.1 == 1.0,
            "{change:?}"
        );
        assert!(
            p.weigh(&[30.0, 40.0], &[1.0]).is_none(),
            "kept until the next window"
        );
        let mut z = [0.0; 3];
        p.apply(&[3.0, 4.0], &[7.0], &mut z);
        let rms = (z[0] * z[0] + z[1] * z[1]).sqrt() / 2f64.sqrt();
        assert!((rms - 1.0).abs() < 1e-15, "{z:?}");
        assert_eq!(z[2], 7.0);
        let (mut x, mut y) = ([0.0; 2], [0.0; 1]);
        p.revert(&z, &mut x, &mut y);
        assert!((x[0] - 3.0).abs() < 1e-15 && (x[1] - 4.0).abs() < 1e-15 && y[0] == 7.0);
        let (nx, ny) = p.field_norms(&z);
        assert!((nx - 5.0).abs() < 1e-14 && ny == 7.0);
    }

    /// The next window's rescaling is the ratio of its weights to the stored ones, so vectors
    /// stored under the old weights become those the new weights would have given.
    #[test]
    fn a_new_window_rescales_stored_vectors_into_its_weights() {
        let mut p = Preconditioner::new(1);
        p.begin_window();
        p.weigh(&[2.0], &[10.0]);
        let mut stored = [0.0; 2];
        p.apply(&[1.0], &[1.0], &mut stored);
        p.begin_window();
        let change = p.weigh(&[8.0], &[10.0]).unwrap();
        assert!(!change.is_identity());
        change.apply(&mut stored);
        let mut fresh = [0.0; 2];
        p.apply(&[1.0], &[1.0], &mut fresh);
        assert_eq!(stored, fresh);
        p.begin_window();
        assert!(p.weigh(&[8.0], &[10.0]).unwrap().is_identity());
    }
}
