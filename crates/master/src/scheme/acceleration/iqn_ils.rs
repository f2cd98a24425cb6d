//! Interface quasi-Newton with an inverse Jacobian from least squares (IQN-ILS, Degroote et al.
//! 2009): from the differences V of residuals and W of H over this window and `reuse` past ones,
//! the next guess is H(z) + W c with c = argmin |V c + r|. A QR decomposition that drops nearly
//! dependent columns keeps the least-squares problem well posed.

use super::columns::Columns;
use super::{norm, relax, Acceleration, Rescaling};
use crate::scheme::Implicit;

pub struct IqnIls {
    /// The relaxation of an update without columns.
    initial: f64,
    omega: f64,
    reuse: usize,
    filter: f64,
    columns: Columns,
    r_old: Vec<f64>,
    zt_old: Vec<f64>,
    qr: Qr,
}

impl IqnIls {
    /// A window adds a column at each iteration from the second to the last but one, hence at
    /// most max_iterations - 2 of them.
    pub fn new(s: &Implicit, n: usize) -> IqnIls {
        let per_window = s.max_iterations.saturating_sub(2) as usize;
        let reuse = s.reuse as usize;
        IqnIls {
            initial: s.relaxation,
            omega: s.relaxation,
            reuse,
            filter: s.filter,
            columns: Columns::new(n, reuse, per_window),
            qr: Qr::new(n, (reuse + 1) * per_window),
            r_old: vec![0.0; n],
            zt_old: vec![0.0; n],
        }
    }
}

impl Acceleration for IqnIls {
    fn begin_window(&mut self) {
        self.omega = self.initial;
        self.columns.drop_current();
    }

    fn update(&mut self, k: u32, z: &mut [f64], zt: &[f64], r: &[f64]) {
        if k > 1 {
            let (dv, dw) = self.columns.push();
            for ((d, a), b) in dv.iter_mut().zip(r).zip(&self.r_old) {
                *d = a - b;
            }
            for ((d, a), b) in dw.iter_mut().zip(zt).zip(&self.zt_old) {
                *d = a - b;
            }
        }
        let updated = self.qr.update(&self.columns, r, zt, self.filter, z);
        self.r_old.copy_from_slice(r);
        self.zt_old.copy_from_slice(zt);
        if updated {
            self.omega = 1.0;
        } else {
            // No usable column yet: a relaxation step.
            self.omega = self.initial;
            relax(z, self.omega, r);
        }
    }

    fn relaxation(&self) -> f64 {
        self.omega
    }

    fn end_window(&mut self) {
        self.columns.end_window(self.reuse);
    }

    /// A guess built on reused columns can be wild enough to break a participant (the bubble
    /// surface): forgetting them is worth one retry.
    fn forget(&mut self) -> bool {
        self.columns.clear();
        true
    }

    fn rescale(&mut self, change: &Rescaling) {
        self.columns.rescale(change);
    }
}

/// The work space of the filtered QR decomposition of V, sized for the columns of the settings:
/// at most n of them are independent, so n are kept and an (n + 1)-th tried in practice; the
/// vectors would grow once if round-off kept more (a filter near 0).
pub(super) struct Qr {
    n: usize,
    /// The kept orthonormal columns, flat.
    q: Vec<f64>,
    /// R packed by columns: column m (of the kept) has m + 1 entries from m (m + 1) / 2.
    r: Vec<f64>,
    /// The index in V of each kept column.
    pub(super) kept: Vec<usize>,
    /// The least-squares coefficients of the kept columns, c = argmin |V c + r|.
    pub(super) c: Vec<f64>,
}

impl Qr {
    pub(super) fn new(n: usize, columns: usize) -> Qr {
        let m = columns.min(n + 1);
        Qr {
            n,
            q: vec![0.0; m * n],
            r: Vec::with_capacity(m * (m + 1) / 2),
            kept: Vec::with_capacity(m),
            c: Vec::with_capacity(m),
        }
    }

    /// Modified Gram-Schmidt over V newest first, dropping a column whose part orthogonal to the
    /// kept newer ones is below `filter` times its norm; then c from R c = -Q^T r and
    /// z = zt + W c. Returns false, leaving z alone, when no column is kept.
    pub(super) fn update(
        &mut self,
        cols: &Columns,
        res: &[f64],
        zt: &[f64],
        filter: f64,
        z: &mut [f64],
    ) -> bool {
        let n = self.n;
        self.r.clear();
        self.kept.clear();
        for j in 0..cols.len() {
            let m = self.kept.len();
            if self.q.len() < (m + 1) * n {
                self.q.resize((m + 1) * n, 0.0);
            }
            let (q, u) = self.q.split_at_mut(m * n);
            let u = &mut u[..n];
            u.copy_from_slice(cols.get(j).0);
            let norm0 = norm(u);
            if norm0 == 0.0 {
                continue;
            }
            let column = self.r.len();
            for qi in q.chunks_exact(n) {
                let d: f64 = qi.iter().zip(u.iter()).map(|(a, b)| a * b).sum();
                self.r.push(d);
                for (uk, qk) in u.iter_mut().zip(qi) {
                    *uk -= d * qk;
                }
            }
            let nu = norm(u);
            if nu < filter * norm0 {
                self.r.truncate(column);
                continue;
            }
            self.r.push(nu);
            u.iter_mut().for_each(|x| *x /= nu);
            self.kept.push(j);
        }
        let m = self.kept.len();
        if m == 0 {
            return false;
        }
        // Back substitution, R c = -Q^T r.
        let packed = |j: usize, i: usize| j * (j + 1) / 2 + i;
        self.c.clear();
        self.c.resize(m, 0.0);
        for i in (0..m).rev() {
            let qi = &self.q[i * n..(i + 1) * n];
            let mut acc = -qi.iter().zip(res).map(|(a, b)| a * b).sum::<f64>();
            for j in i + 1..m {
                acc -= self.r[packed(j, i)] * self.c[j];
            }
            self.c[i] = acc / self.r[packed(i, i)];
        }
        z.copy_from_slice(zt);
        for (ci, &j) in self.c.iter().zip(&self.kept) {
            let w = cols.get(j).1;
            for k in 0..n {
                z[k] += ci * w[k];
            }
        }
        true
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::solve;
    use super::*;

    fn settings(reuse: u32, filter: f64) -> Implicit {
        let c = scene::Coupling {
            scheme: scene::Scheme::SerialImplicit,
            acceleration: Some(scene::Acceleration::IqnIls),
            relaxation: 0.5,
            max_iterations: 30,
            reuse,
            filter,
            ..Default::default()
        };
        crate::scheme::Scheme::from_coupling(&c).implicit
    }

    /// On an affine map of size n the secant model is exact once it has n independent columns:
    /// one relaxation step, then n quasi-Newton steps, the solution at evaluation n + 2 (n + 1
    /// updates).
    #[test]
    fn iqn_ils_solves_a_linear_problem_of_size_n_in_n_plus_1_updates() {
        let m = [[-2.0, 1.0, 0.5], [0.3, -1.5, 0.2], [1.0, 0.0, 0.4]];
        let f = [1.0, -2.0, 3.0];
        let mut acc = IqnIls::new(&settings(0, 1e-8), 3);
        let (z, k) = solve(&mut acc, m, f, 30);
        assert_eq!(k, 3 + 2, "{z:?}");
        for (i, row) in m.iter().enumerate() {
            let hz: f64 = row.iter().zip(&z).map(|(a, b)| a * b).sum::<f64>() + f[i];
            assert!((hz - z[i]).abs() < 1e-12);
        }
        assert_eq!(acc.relaxation(), 1.0);
    }

    /// Columns reused from an earlier window of the same map make the next window converge at
    /// once; rescaled with the unknown, they stay valid; forgotten, the window starts over.
    #[test]
    fn reused_columns_carry_over_and_can_be_forgotten() {
        let m = [[-2.0, 1.0], [0.3, -1.5]];
        let mut acc = IqnIls::new(&settings(2, 1e-8), 2);
        let (_, k1) = solve(&mut acc, m, [1.0, 2.0], 30);
        acc.end_window();
        let (z, k2) = solve(&mut acc, m, [3.0, -1.0], 30);
        assert!(k2 < k1, "{k2} < {k1}");
        assert_eq!(k2, 2, "one update from the reused model: {z:?}");
        // In units of z' = (2 z0, z1), the map is M' = S M S^-1, f' = S f.
        acc.end_window();
        acc.rescale(&Rescaling::new(1, (2.0, 1.0)));
        let ms = [[-2.0, 2.0], [0.15, -1.5]];
        let (_, k3) = solve(&mut acc, ms, [2.0, 0.5], 30);
        assert_eq!(k3, 2);
        assert!(acc.forget());
        assert_eq!(solve(&mut acc, m, [1.0, 2.0], 30).1, k1);
    }

    /// The filter drops a column nearly parallel to a newer one, so the least-squares problem
    /// uses the newer only (the same columns dropped in the same order as before the ring).
    #[test]
    fn the_filter_drops_the_older_of_two_parallel_columns() {
        let mut cols = Columns::new(2, 0, 3);
        for (v, w) in [([1.0, 1e-6], [1.0, 0.0]), ([1.0, 0.0], [2.0, 0.0])] {
            let (cv, cw) = cols.push();
            cv.copy_from_slice(&v);
            cw.copy_from_slice(&w);
        }
        let mut qr = Qr::new(2, 3);
        let mut z = [0.0; 2];
        assert!(qr.update(&cols, &[-1.0, 0.0], &[0.0, 0.0], 1e-3, &mut z));
        assert_eq!(qr.kept, [0], "the newest kept, the older dropped");
        assert_eq!(z, [2.0, 0.0]);
        assert!(qr.update(&cols, &[-1.0, 0.0], &[0.0, 0.0], 1e-8, &mut z));
        assert_eq!(qr.kept, [0, 1]);
    }
}
