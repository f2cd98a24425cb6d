//! Symmetric skyline (variable-band, profile) storage with an in-place LDL^T factorisation,
//! plus reverse Cuthill-McKee node ordering.
//!
//! Why not `faer` sparse: the meshes of this project are long and thin (20-40 elements along, 1-12
//! through), so after RCM the profile is a narrow band with little fill for a general sparse
//! Cholesky to save; its "symbolic factorisation" is just the profile computed once, and a numeric
//! refactorisation writes into a preallocated buffer with no allocation at all. It also factorises the
//! indefinite shifted matrices used for eigenvalue estimates. The faer sparse API changed substantially
//! across versions (0.17 `faer-sparse` -> 0.24), which made a small self-contained solver the
//! lower-risk choice.

use crate::error::StructureError;

/// Symmetric matrix in skyline storage: column `j` holds rows `first[j]..=j` contiguously,
/// diagonal last.
#[derive(Debug, Clone, PartialEq)]
pub struct Skyline {
    n: usize,
    first: Vec<usize>,
    colptr: Vec<usize>,
    val: Vec<f64>,
}

impl Skyline {
    /// Build the profile of an `n x n` symmetric matrix from the nonzero positions `(i, j)` (any order).
    pub fn from_pattern(n: usize, pattern: impl IntoIterator<Item = (usize, usize)>) -> Self {
        let mut first: Vec<usize> = (0..n).collect();
        for (i, j) in pattern {
            let (lo, hi) = if i < j { (i, j) } else { (j, i) };
            if lo < first[hi] {
                first[hi] = lo;
            }
        }
        let mut colptr = Vec::with_capacity(n + 1);
        colptr.push(0);
        for j in 0..n {
            let len = j - first[j] + 1;
            let last = colptr[j];
            colptr.push(last + len);
        }
        let nnz = colptr[n];
        Self {
            n,
            first,
            colptr,
            val: vec![0.0; nnz],
        }
    }

    /// Matrix dimension.
    pub fn n(&self) -> usize {
        self.n
    }

    /// Number of stored entries (profile size).
    pub fn profile_len(&self) -> usize {
        self.val.len()
    }

    /// Largest distance from a diagonal to the first stored entry of its column.
    pub fn half_bandwidth(&self) -> usize {
        (0..self.n).map(|j| j - self.first[j]).max().unwrap_or(0)
    }

    #[inline]
    fn idx(&self, i: usize, j: usize) -> Option<usize> {
        let (lo, hi) = if i < j { (i, j) } else { (j, i) };
        if lo < self.first[hi] {
            None
        } else {
            Some(self.colptr[hi] + lo - self.first[hi])
        }
    }

    /// Add `v` to entry (i, j) (and by symmetry (j, i)). Panics if outside the profile (a bug).
    #[inline]
    pub fn add(&mut self, i: usize, j: usize, v: f64) {
        let k = self.idx(i, j).expect("entry outside skyline profile");
        self.val[k] += v;
    }

    /// Entry (i, j), zero outside the profile. Meaningful only before factorisation.
    pub fn get(&self, i: usize, j: usize) -> f64 {
        self.idx(i, j).map_or(0.0, |k| self.val[k])
    }

    /// Set all stored values to zero.
    pub fn set_zero(&mut self) {
        self.val.iter_mut().for_each(|x| *x = 0.0);
    }

    /// `self = a * x + b * y`; all three must share one profile.
    pub fn set_lin_comb(&mut self, a: f64, x: &Skyline, b: f64, y: &Skyline) {
        debug_assert_eq!(self.colptr, x.colptr);
        debug_assert_eq!(self.colptr, y.colptr);
        for ((s, xv), yv) in self.val.iter_mut().zip(&x.val).zip(&y.val) {
            *s = a * xv + b * yv;
        }
    }

    /// `y = A x` (unfactorised matrix).
    pub fn matvec(&self, x: &[f64], y: &mut [f64]) {
        y.iter_mut().for_each(|v| *v = 0.0);
        for j in 0..self.n {
            let f = self.first[j];
            let col = &self.val[self.colptr[j]..self.colptr[j + 1]];
            let xj = x[j];
            let mut acc = 0.0;
            for (k, &a) in col[..col.len() - 1].iter().enumerate() {
                let i = f + k;
                acc += a * x[i];
                y[i] += a * xj;
            }
            y[j] += acc + col[col.len() - 1] * xj;
        }
    }

    /// `y += s * A x` (unfactorised matrix).
    pub fn matvec_add(&self, s: f64, x: &[f64], y: &mut [f64]) {
        for j in 0..self.n {
            let f = self.first[j];
            let col = &self.val[self.colptr[j]..self.colptr[j + 1]];
            let xj = s * x[j];
            let mut acc = 0.0;
            for (k, &a) in col[..col.len() - 1].iter().enumerate() {
                let i = f + k;
                acc += a * x[i];
                y[i] += a * xj;
            }
            y[j] += s * acc + col[col.len() - 1] * xj;
        }
    }

    /// `x^T A x` without a work vector.
    pub fn quad_form(&self, x: &[f64]) -> f64 {
        let mut s = 0.0;
        for j in 0..self.n {
            let f = self.first[j];
            let col = &self.val[self.colptr[j]..self.colptr[j + 1]];
            let mut acc = 0.0;
            for (k, &a) in col[..col.len() - 1].iter().enumerate() {
                acc += a * x[f + k];
            }
            s += x[j] * (2.0 * acc + col[col.len() - 1] * x[j]);
        }
        s
    }

    /// Replace equation `q` by `x_q = 0` (zero row and column, unit diagonal). Used for temporary
    /// constraints on a copy of the stiffness.
    pub fn constrain(&mut self, q: usize) {
        for j in q..self.n {
            if let Some(k) = self.idx(q, j) {
                self.val[k] = 0.0;
            }
        }
        for i in self.first[q]..q {
            let k = self.idx(i, q).unwrap();
            self.val[k] = 0.0;
        }
        let k = self.idx(q, q).unwrap();
        self.val[k] = 1.0;
    }

    /// In-place LDL^T factorisation (no pivoting, no allocation). With `require_positive` a
    /// non-positive pivot is an error; otherwise only a zero pivot is.
    pub fn factor_ldlt(
        &mut self,
        require_positive: bool,
        context: &'static str,
    ) -> Result<(), StructureError> {
        // Scale for the relative pivot test.
        let mut dmax = 0.0_f64;
        for j in 0..self.n {
            dmax = dmax.max(self.val[self.colptr[j + 1] - 1].abs());
        }
        let tiny = dmax * 1e-14;
        for j in 0..self.n {
            let mj = self.first[j];
            let (head, tail) = self.val.split_at_mut(self.colptr[j]);
            let colj = &mut tail[..j - mj + 1];
            // g_ij = a_ij - sum_k l_ki g_kj for i in mj..j
            for i in mj..j {
                let fi = self.first[i];
                let k0 = fi.max(mj);
                if k0 < i {
                    let ci = &head[self.colptr[i] + (k0 - fi)..self.colptr[i] + (i - fi)];
                    let cj = &colj[k0 - mj..i - mj];
                    let mut dot = 0.0;
                    for (a, b) in ci.iter().zip(cj) {
                        dot += a * b;
                    }
                    colj[i - mj] -= dot;
                }
            }
            // l_ij = g_ij / d_i; d_j = a_jj - sum l_ij g_ij
            let mut dj = colj[j - mj];
            for i in mj..j {
                let di = head[self.colptr[i + 1] - 1];
                let g = colj[i - mj];
                let l = g / di;
                dj -= l * g;
                colj[i - mj] = l;
            }
            let bad = if require_positive {
                !(dj > tiny)
            } else {
                !(dj.abs() > tiny)
            };
            if bad {
                return Err(StructureError::NotPositiveDefinite {
                    equation: j,
                    pivot: dj,
                    context,
                });
            }
            colj[j - mj] = dj;
        }
        Ok(())
    }

    /// Solve `A x = b` in place with a matrix factorised by [`Skyline::factor_ldlt`]. Each
    /// column's products over slices (no index check per entry): the columns are short (the
    /// profile of a shell is a few entries a column), so the checks and the loop set-up were
    /// most of a solve. The sums in the order of the row, the same bits as a loop over indices.
    pub fn solve_in_place(&self, b: &mut [f64]) {
        let b = &mut b[..self.n];
        // L y = b
        for j in 0..self.n {
            let col = &self.val[self.colptr[j]..self.colptr[j + 1] - 1];
            let (above, rest) = b.split_at_mut(j);
            let s = col
                .iter()
                .zip(&above[self.first[j]..])
                .fold(0.0, |s, (&l, &x)| s + l * x);
            rest[0] -= s;
        }
        for (x, &p) in b.iter_mut().zip(&self.colptr[1..]) {
            *x /= self.val[p - 1];
        }
        // L^T x = y
        for j in (0..self.n).rev() {
            let col = &self.val[self.colptr[j]..self.colptr[j + 1] - 1];
            let (above, rest) = b.split_at_mut(j);
            let xj = rest[0];
            for (x, &l) in above[self.first[j]..].iter_mut().zip(col) {
                *x -= l * xj;
            }
        }
    }

    /// [`Skyline::solve_in_place`] of `k` right-hand sides at once, `b` row-major `n x k` (row
    /// `i` the `k` values of unknown `i`): each of the `k` columns ends as `solve_in_place` would
    /// leave it, to the bit (the same operations in the same order, each across the `k` values
    /// of a row, contiguous, four at a time), for the cost of the loops over the profile once
    /// instead of `k` times.
    pub fn solve_many_in_place(&self, b: &mut [f64], k: usize) {
        let b = &mut b[..self.n * k];
        let mut s = vec![0.0; k];
        // L y = b
        for j in 0..self.n {
            let col = &self.val[self.colptr[j]..self.colptr[j + 1] - 1];
            let f = self.first[j];
            s.fill(0.0);
            let (above, rest) = b.split_at_mut(j * k);
            for (i, &l) in col.iter().enumerate() {
                add_scaled(&mut s, l, &above[(f + i) * k..(f + i + 1) * k]);
            }
            for (x, &a) in rest[..k].iter_mut().zip(&s) {
                *x -= a;
            }
        }
        for (row, &p) in b.chunks_exact_mut(k).zip(&self.colptr[1..]) {
            let d = self.val[p - 1];
            for x in row {
                *x /= d;
            }
        }
        // L^T x = y
        for j in (0..self.n).rev() {
            let col = &self.val[self.colptr[j]..self.colptr[j + 1] - 1];
            let f = self.first[j];
            let (above, rest) = b.split_at_mut(j * k);
            let xj = &rest[..k];
            for (i, &l) in col.iter().enumerate() {
                sub_scaled(&mut above[(f + i) * k..(f + i + 1) * k], l, xj);
            }
        }
    }
}

/// `s[i] += l * x[i]`, four at a time (each element as its own loop would).
fn add_scaled(s: &mut [f64], l: f64, x: &[f64]) {
    let (mut sc, mut xc) = (s.chunks_exact_mut(4), x.chunks_exact(4));
    for (a, y) in (&mut sc).zip(&mut xc) {
        a[0] += l * y[0];
        a[1] += l * y[1];
        a[2] += l * y[2];
        a[3] += l * y[3];
    }
    for (a, &y) in sc.into_remainder().iter_mut().zip(xc.remainder()) {
        *a += l * y;
    }
}

/// `s[i] -= l * x[i]`, four at a time.
fn sub_scaled(s: &mut [f64], l: f64, x: &[f64]) {
    let (mut sc, mut xc) = (s.chunks_exact_mut(4), x.chunks_exact(4));
    for (a, y) in (&mut sc).zip(&mut xc) {
        a[0] -= l * y[0];
        a[1] -= l * y[1];
        a[2] -= l * y[2];
        a[3] -= l * y[3];
    }
    for (a, &y) in sc.into_remainder().iter_mut().zip(xc.remainder()) {
        *a -= l * y;
    }
}

/// Reverse Cuthill-McKee ordering of a graph given by adjacency lists. Returns `order` with
/// `order[new] = old`. Each connected component starts from a pseudo-peripheral node.
pub fn reverse_cuthill_mckee(adj: &[Vec<usize>]) -> Vec<usize> {
    let n = adj.len();
    let mut visited = vec![false; n];
    let mut order = Vec::with_capacity(n);
    let deg = |v: usize| adj[v].len();
    let bfs_levels = |start: usize, mask: &[bool]| -> (usize, usize) {
        // returns (eccentricity, a node of min degree in the last level)
        let mut level = vec![usize::MAX; n];
        level[start] = 0;
        let mut queue = std::collections::VecDeque::from([start]);
        let mut last = start;
        let mut ecc = 0;
        while let Some(v) = queue.pop_front() {
            for &w in &adj[v] {
                if !mask[w] && level[w] == usize::MAX {
                    level[w] = level[v] + 1;
                    queue.push_back(w);
                    if level[w] > ecc || (level[w] == ecc && deg(w) < deg(last)) {
                        ecc = level[w];
                        last = w;
                    }
                }
            }
        }
        (ecc, last)
    };
    for seed in 0..n {
        if visited[seed] {
            continue;
        }
        // pseudo-peripheral node (George-Liu)
        let mut start = seed;
        let (mut ecc, mut cand) = bfs_levels(start, &visited);
        for _ in 0..8 {
            let (e2, c2) = bfs_levels(cand, &visited);
            if e2 > ecc {
                start = cand;
                ecc = e2;
                cand = c2;
            } else {
                start = cand;
                break;
            }
        }
        let comp_begin = order.len();
        visited[start] = true;
        order.push(start);
        let mut head = comp_begin;
        while head < order.len() {
            let v = order[head];
            head += 1;
            let mut nb: Vec<usize> = adj[v].iter().copied().filter(|&w| !visited[w]).collect();
            nb.sort_by_key(|&w| (deg(w), w));
            nb.dedup();
            for w in nb {
                if !visited[w] {
                    visited[w] = true;
                    order.push(w);
                }
            }
        }
    }
    order.reverse();
    order
}

#[cfg(test)]
mod tests {
    use super::*;

    fn dense_from(s: &Skyline) -> Vec<Vec<f64>> {
        (0..s.n())
            .map(|i| (0..s.n()).map(|j| s.get(i, j)).collect())
            .collect()
    }

    #[test]
    fn factor_and_solve_match_dense() {
        // banded SPD matrix with a ragged profile
        let n: usize = 9;
        let pat: Vec<(usize, usize)> = (0..n)
            .flat_map(|j: usize| (j.saturating_sub(1 + j % 3)..=j).map(move |i| (i, j)))
            .collect();
        let mut a = Skyline::from_pattern(n, pat.iter().copied());
        for &(i, j) in &pat {
            let v = if i == j {
                10.0 + i as f64
            } else {
                -1.0 - 0.1 * (i + j) as f64
            };
            a.add(i, j, v);
        }
        let dense = dense_from(&a);
        let x_true: Vec<f64> = (0..n).map(|i| (i as f64).sin() + 0.5).collect();
        let mut b = vec![0.0; n];
        a.matvec(&x_true, &mut b);
        for i in 0..n {
            let bi: f64 = (0..n).map(|j| dense[i][j] * x_true[j]).sum();
            assert!((bi - b[i]).abs() < 1e-12);
        }
        let q = a.quad_form(&x_true);
        let q2: f64 = (0..n).map(|i| x_true[i] * b[i]).sum();
        assert!((q - q2).abs() < 1e-10);
        let mut f = a.clone();
        f.factor_ldlt(true, "test").unwrap();
        f.solve_in_place(&mut b);
        for i in 0..n {
            assert!((b[i] - x_true[i]).abs() < 1e-12, "{} {}", b[i], x_true[i]);
        }
    }

    #[test]
    fn rcm_reduces_bandwidth_of_a_strip() {
        // 3 x 30 grid numbered along the long side first (bad ordering)
        let (nx, ny) = (30, 3);
        let id = |i: usize, j: usize| j * nx + i;
        let mut adj = vec![Vec::new(); nx * ny];
        for j in 0..ny {
            for i in 0..nx {
                if i + 1 < nx {
                    adj[id(i, j)].push(id(i + 1, j));
                    adj[id(i + 1, j)].push(id(i, j));
                }
                if j + 1 < ny {
                    adj[id(i, j)].push(id(i, j + 1));
                    adj[id(i, j + 1)].push(id(i, j));
                }
            }
        }
        let order = reverse_cuthill_mckee(&adj);
        let mut pos = vec![0; order.len()];
        for (k, &v) in order.iter().enumerate() {
            pos[v] = k;
        }
        let bw = (0..adj.len())
            .flat_map(|v| adj[v].iter().map(move |&w| (v, w)))
            .map(|(v, w)| pos[v].abs_diff(pos[w]))
            .max()
            .unwrap();
        assert!(bw <= 4, "bandwidth {bw}");
    }
}
