//! Interface quasi-Newton on the participants' Jacobians (docs/COUPLING.md): Newton on the
//! interface residual R(z) = H(z) - z with the Jacobian J of H that the participants provide
//! (fmi2GetDirectionalDerivative), corrected by multi-secant least squares for what the
//! linearisation misses.
//!
//! The inverse Jacobian of R is modelled as `B = B0 + (W - B0 V)(V^T V)^-1 V^T` with
//! `B0 = (J - I)^-1` and the window's differences V of residuals and W of guesses z (the
//! multi-vector update of IQN-IMVJ, Lindner et al. 2015, started from a known Jacobian instead of
//! 0, as the "IQN with an approximate Jacobian" of Degroote et al. 2010 / Haelterman et al. 2016):
//! the secant condition `B V = W` holds exactly, and on directions the iterations have not seen
//! B is Newton's `B0`. The next guess `z - B r` is, with `c = argmin |V c + r|` (the filtered QR
//! of IQN-ILS),
//!
//! `z_new = z + W c - B0 (r + V c)`,
//!
//! so the first iteration of a window is a Newton step; on a linear pair with an exact Jacobian
//! it is the solution (two evaluations per window: the guess and the check). The participants
//! linearise every evaluation that does not end the window; a fresh Jacobian gives Newton's step
//! from it, the window's secants dropped (they describe the map between iterates farther apart
//! than the linearisation at the newest one: on the elastic tube, whose window is strongly
//! nonlinear, 5.68 evaluations per window against 9.79 keeping the first Jacobian with secants,
//! 7.84 with fresh Jacobians and secants). Secants are collected while no fresh Jacobian comes
//! (a step a participant cannot linearise). Only the window's
//! own columns are used (`reuse` is IQN-ILS's): the Jacobian already carries what past windows
//! would teach, and their secants, taken about other states, spoil the Newton step (compliant
//! sphere, M* = 226, t <= 0.3: 2.34 iterations per step without them, 3.30 reusing 2 windows,
//! 3.35 reusing 8). Without a Jacobian (a participant that provides none, or a
//! step it cannot linearise) `B0 = -relaxation I`: IQN-IMVJ's multi-secant update on relaxation.

use super::columns::Columns;
use super::iqn_ils::Qr;
use super::{relax, Acceleration, Rescaling};
use crate::scheme::Implicit;
use faer::linalg::solvers::{PartialPivLu, Solve};
use faer::Mat;

/// How far (in multiples of the last residual) the fixed-point estimate may lie from the
/// window's answer: Newton's correction of the answer is `-(J - I)^-1 J r`, about `|r|` where the
/// added mass dominates (J about -lambda I) and `|r| |J| / (1 - |J|)` on a contraction, 9 |r| at
/// |J| = 0.9.
const ESTIMATE_REACH: f64 = 10.0;

pub struct IqnJacobian {
    n: usize,
    initial: f64,
    reuse: usize,
    filter: f64,
    columns: Columns,
    r_old: Vec<f64>,
    z_old: Vec<f64>,
    qr: Qr,
    /// The LU factors of J - I of this window, if a Jacobian was given.
    lu: Option<PartialPivLu<f64>>,
    /// The newest factors of any window, for the estimate of the fixed point at acceptance.
    lu_last: Option<PartialPivLu<f64>>,
    /// r + V c, then B0 applied to it.
    rhs: Mat<f64>,
    /// The last update used a Jacobian and/or columns (relaxation 1) or neither.
    omega: f64,
    /// A Jacobian was given since the last update: the next is Newton's step from it.
    fresh: bool,
}

impl IqnJacobian {
    pub fn new(s: &Implicit, n: usize) -> IqnJacobian {
        let per_window = s.max_iterations.saturating_sub(1) as usize;
        let reuse = 0;
        IqnJacobian {
            n,
            initial: s.relaxation,
            reuse,
            filter: s.filter,
            columns: Columns::new(n, reuse, per_window),
            qr: Qr::new(n, (reuse + 1) * per_window),
            r_old: vec![0.0; n],
            z_old: vec![0.0; n],
            lu: None,
            lu_last: None,
            rhs: Mat::zeros(n, 1),
            omega: s.relaxation,
            fresh: false,
        }
    }
}

impl Acceleration for IqnJacobian {
    fn begin_window(&mut self) {
        self.columns.drop_current();
        if let Some(lu) = self.lu.take() {
            self.lu_last = Some(lu);
        }
        self.omega = self.initial;
        self.fresh = false;
    }

    fn wants_jacobian(&self) -> bool {
        true
    }

    /// `j` column-major n x n (dH/dz); None: no Jacobian for this window. A factorisation that
    /// is not finite (J - I singular) is dropped.
    fn set_jacobian(&mut self, j: Option<&[f64]>) {
        self.lu = j.and_then(|j| {
            let n = self.n;
            let a = Mat::from_fn(n, n, |r, c| j[c * n + r] - if r == c { 1.0 } else { 0.0 });
            let lu = a.partial_piv_lu();
            let mut probe = Mat::<f64>::from_fn(n, 1, |_, _| 1.0);
            lu.solve_in_place(probe.as_mut());
            (0..n).all(|i| probe[(i, 0)].is_finite()).then_some(lu)
        });
        self.fresh = self.lu.is_some();
    }

    fn update(&mut self, k: u32, z: &mut [f64], _zt: &[f64], r: &[f64]) {
        if self.fresh {
            // Newton from the Jacobian at z: the secants of earlier iterates describe the map
            // between points farther away than the linearisation at z does.
            self.columns.drop_current();
            self.fresh = false;
            self.r_old.copy_from_slice(r);
            self.z_old.copy_from_slice(z);
            self.rhs.col_as_slice_mut(0).copy_from_slice(r);
            let lu = self.lu.as_ref().expect("fresh");
            lu.solve_in_place(self.rhs.as_mut());
            for (z, u) in z.iter_mut().zip(self.rhs.col_as_slice(0)) {
                *z -= u;
            }
            self.omega = 1.0;
            return;
        }
        self.fresh = false;
        if k > 1 {
            let (dv, dw) = self.columns.push();
            for ((d, a), b) in dv.iter_mut().zip(r).zip(&self.r_old) {
                *d = a - b;
            }
            for ((d, a), b) in dw.iter_mut().zip(z.iter()).zip(&self.z_old) {
                *d = a - b;
            }
        }
        self.r_old.copy_from_slice(r);
        self.z_old.copy_from_slice(z);
        // z + W c (z itself when no column is kept), and r + V c into rhs.
        let secant = self
            .qr
            .update(&self.columns, r, &self.z_old, self.filter, z);
        let rhs = self.rhs.col_as_slice_mut(0);
        rhs.copy_from_slice(r);
        if secant {
            for (&c, &j) in self.qr.c.iter().zip(&self.qr.kept) {
                for (u, v) in rhs.iter_mut().zip(self.columns.get(j).0) {
                    *u += c * v;
                }
            }
        }
        match &self.lu {
            Some(lu) => {
                lu.solve_in_place(self.rhs.as_mut());
                for (z, u) in z.iter_mut().zip(self.rhs.col_as_slice(0)) {
                    *z -= u;
                }
                self.omega = 1.0;
            }
            None => {
                // B0 = -relaxation I
                self.omega = if secant { 1.0 } else { self.initial };
                let u = self.rhs.col_as_slice(0);
                relax(z, self.initial, u);
            }
        }
    }

    fn relaxation(&self) -> f64 {
        self.omega
    }

    fn end_window(&mut self) {
        self.columns.end_window(self.reuse);
    }

    /// Newton's estimate z - (J - I)^-1 r from the newest Jacobian (this window's, else the
    /// last window's that had one). A window accepted at its first evaluation answers
    /// H(z) = z + r, whose error is dH/dx times the guess's; linear extrapolation through such
    /// answers multiplies it by up to 1 + 2 |dH/dx| a window (compliant sphere, M* = 226,
    /// tolerance 1e-3: the residual grew 4e-4 -> 5e-4 -> 1e-3 over the windows between two
    /// Newton steps), the estimate by the Jacobian's change between windows only.
    /// The estimate is used only within `ESTIMATE_REACH |r|` of the answer z + r: with r within
    /// the tolerance it cannot carry the next first guess far (a Jacobian of another step size).
    fn fixed_point_estimate(&mut self, z: &[f64], r: &[f64], out: &mut [f64]) -> bool {
        let Some(lu) = self.lu.as_ref().or(self.lu_last.as_ref()) else {
            return false;
        };
        self.rhs.col_as_slice_mut(0).copy_from_slice(r);
        lu.solve_in_place(self.rhs.as_mut());
        let mut moved = 0.0;
        for (((o, z), u), r) in out.iter_mut().zip(z).zip(self.rhs.col_as_slice(0)).zip(r) {
            *o = z - u;
            moved += (*o - z - r) * (*o - z - r);
        }
        let reach = ESTIMATE_REACH * super::norm(r);
        moved.is_finite() && moved.sqrt() <= reach
    }

    fn forget(&mut self) -> bool {
        self.columns.clear();
        self.lu_last = None;
        true
    }

    fn rescale(&mut self, change: &Rescaling) {
        self.columns.rescale(change);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn settings(reuse: u32) -> Implicit {
        let c = scene::Coupling {
            scheme: scene::Scheme::SerialImplicit,
            acceleration: Some(scene::Acceleration::IqnJacobian),
            relaxation: 0.5,
            max_iterations: 30,
            reuse,
            filter: 1e-8,
            ..Default::default()
        };
        crate::scheme::Scheme::from_coupling(&c).implicit
    }

    /// z = H(z) = M z + f + eps g(z): solved by the acceleration with the Jacobian `jac` (of the
    /// affine part) given at the first iteration; returns the evaluations of H to |r| < 1e-12.
    fn solve(
        acc: &mut dyn Acceleration,
        m: [[f64; 3]; 3],
        f: [f64; 3],
        eps: f64,
        jac: Option<&[f64]>,
    ) -> u32 {
        let mut z = [0.0; 3];
        acc.begin_window();
        for k in 1..=30 {
            let mut zt = f;
            for (i, row) in m.iter().enumerate() {
                zt[i] += row.iter().zip(&z).map(|(a, b)| a * b).sum::<f64>() + eps * z[i] * z[i];
            }
            let r: Vec<f64> = zt.iter().zip(&z).map(|(a, b)| a - b).collect();
            if r.iter().map(|x| x * x).sum::<f64>().sqrt() < 1e-12 {
                return k;
            }
            if k == 1 && acc.wants_jacobian() {
                acc.set_jacobian(jac);
            }
            acc.update(k, &mut z, &zt, &r);
        }
        31
    }

    /// A fresh Jacobian at every iterate is Newton's method: on a strongly nonlinear map it
    /// converges quadratically, in fewer evaluations than the first Jacobian with secants.
    #[test]
    fn a_fresh_jacobian_at_every_iterate_is_newton() {
        // H(z) = M z + F + 0.1 g(z) componentwise, g = z^3 / (1 + z^2) (the solution near
        // z = (2.2, 0.3, 10.5), far from the first guess 0)
        let g = |z: f64| z * z * z / (1.0 + z * z);
        let dg = |z: f64| (3.0 * z * z + z.powi(4)) / (1.0 + z * z).powi(2);
        let h = |z: &[f64; 3]| -> [f64; 3] {
            let mut out = F;
            for (i, row) in M.iter().enumerate() {
                out[i] += row.iter().zip(z).map(|(a, b)| a * b).sum::<f64>() + 0.1 * g(z[i]);
            }
            out
        };
        let run = |fresh: bool| -> (u32, Vec<f64>) {
            let mut acc = IqnJacobian::new(&settings(0), 3);
            let mut z = [0.0; 3];
            let mut norms = vec![];
            acc.begin_window();
            for k in 1..=30 {
                let zt = h(&z);
                let r: Vec<f64> = zt.iter().zip(&z).map(|(a, b)| a - b).collect();
                let norm = r.iter().map(|x| x * x).sum::<f64>().sqrt();
                norms.push(norm);
                if norm < 1e-12 {
                    return (k, norms);
                }
                if k == 1 || fresh {
                    let mut j = column_major(M);
                    for i in 0..3 {
                        j[i * 3 + i] += 0.1 * dg(z[i]);
                    }
                    acc.set_jacobian(Some(&j));
                }
                acc.update(k, &mut z, &zt, &r);
            }
            (31, norms)
        };
        let (k_newton, norms) = run(true);
        let (k_chord, _) = run(false);
        // measured: 5 evaluations against 8 (the first Jacobian with the window's secants)
        assert!(
            k_newton <= 6 && k_newton < k_chord,
            "{k_newton} against {k_chord}"
        );
        // quadratic: each residual below the square of the last, once below 1
        for w in norms.windows(2).filter(|w| w[0] < 0.1) {
            assert!(w[1] < 10.0 * w[0] * w[0], "{norms:?}");
        }
    }

    const M: [[f64; 3]; 3] = [[-2.0, 1.0, 0.5], [0.3, -1.5, 0.2], [1.0, 0.0, 0.4]];
    const F: [f64; 3] = [1.0, -2.0, 3.0];

    fn column_major(m: [[f64; 3]; 3]) -> Vec<f64> {
        (0..9).map(|k| m[k % 3][k / 3]).collect()
    }

    /// With the exact Jacobian of an affine map, one Newton step: the solution at the second
    /// evaluation. Without one it is IQN-IMVJ from relaxation (size n + 2 on an affine map).
    #[test]
    fn an_exact_jacobian_solves_an_affine_map_in_one_step() {
        let j = column_major(M);
        let mut acc = IqnJacobian::new(&settings(0), 3);
        assert_eq!(solve(&mut acc, M, F, 0.0, Some(&j)), 2);
        let mut acc = IqnJacobian::new(&settings(0), 3);
        assert_eq!(solve(&mut acc, M, F, 0.0, None), 3 + 2);
    }

    /// The estimate at acceptance: none before any Jacobian; on an affine map with its exact
    /// Jacobian the fixed point itself, from any guess, also in the next window (the last
    /// window's factors kept); none after `forget`, and none farther than its reach.
    #[test]
    fn the_fixed_point_estimate_is_newtons() {
        let mut acc = IqnJacobian::new(&settings(0), 3);
        let mut out = [0.0; 3];
        acc.begin_window();
        assert!(!acc.fixed_point_estimate(&[0.0; 3], &[1.0; 3], &mut out));
        acc.set_jacobian(Some(&column_major(M)));
        // The fixed point z* = (I - M)^-1 F, from the guess z = (1, -2, 0.5).
        let z = [1.0, -2.0, 0.5];
        let r: Vec<f64> = (0..3)
            .map(|i| F[i] + (0..3).map(|j| M[i][j] * z[j]).sum::<f64>() - z[i])
            .collect();
        let residual_at = |x: &[f64; 3]| -> f64 {
            (0..3)
                .map(|i| (F[i] + (0..3).map(|j| M[i][j] * x[j]).sum::<f64>() - x[i]).abs())
                .fold(0.0, f64::max)
        };
        assert!(acc.fixed_point_estimate(&z, &r, &mut out));
        assert!(residual_at(&out) < 1e-12, "{out:?}");
        acc.end_window();
        acc.begin_window();
        out = [0.0; 3];
        assert!(
            acc.fixed_point_estimate(&z, &r, &mut out),
            "the last window's factors"
        );
        assert!(residual_at(&out) < 1e-12, "{out:?}");
        assert!(acc.forget());
        acc.begin_window();
        assert!(!acc.fixed_point_estimate(&z, &r, &mut out));
        // dH/dz = 0.99 I: Newton moves the answer by 99 |r|, beyond the reach of 10 |r|.
        let near_one: Vec<f64> = (0..9)
            .map(|k| if k % 4 == 0 { 0.99 } else { 0.0 })
            .collect();
        acc.set_jacobian(Some(&near_one));
        assert!(!acc.fixed_point_estimate(&z, &[1e-3; 3], &mut out));
    }

    /// A Jacobian that misses part of the map (20 % off, and a quadratic term it does not
    /// know): the secant corrections still converge, in fewer evaluations than IQN-ILS from
    /// relaxation, and the Jacobian of the affine part does at least as well as the wrong one.
    #[test]
    fn secant_corrections_fix_an_approximate_jacobian() {
        let exact = column_major(M);
        let approx: Vec<f64> = exact.iter().map(|x| 0.8 * x).collect();
        let k = solve(
            &mut IqnJacobian::new(&settings(0), 3),
            M,
            F,
            0.01,
            Some(&approx),
        );
        let k_affine = solve(
            &mut IqnJacobian::new(&settings(0), 3),
            M,
            F,
            0.01,
            Some(&exact),
        );
        let mut ils = super::super::IqnIls::new(&settings(0), 3);
        let k_ils = solve(&mut ils, M, F, 0.01, None);
        assert!(
            k <= 30 && k < k_ils,
            "{k} evaluations against IQN-ILS {k_ils}"
        );
        assert!(
            k_affine <= k,
            "{k_affine} with the affine part's Jacobian, {k} with 0.8 of it"
        );
    }
}
