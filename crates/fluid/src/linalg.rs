//! Dense LU factorisation with partial pivoting, in place, allocation-free after setup.

/// Factor the row-major `n x n` matrix `a` in place (`L` unit lower, `U` upper); `piv[k]` is the
/// row swapped into position `k`. Returns `Err(k)` at an exactly zero pivot.
pub fn lu_factor(a: &mut [f64], n: usize, piv: &mut [usize]) -> Result<(), usize> {
    debug_assert_eq!(a.len(), n * n);
    for k in 0..n {
        let mut p = k;
        let mut vmax = a[k * n + k].abs();
        for i in (k + 1)..n {
            let v = a[i * n + k].abs();
            if v > vmax {
                vmax = v;
                p = i;
            }
        }
        piv[k] = p;
        if vmax == 0.0 || !vmax.is_finite() {
            return Err(k);
        }
        if p != k {
            for j in 0..n {
                a.swap(k * n + j, p * n + j);
            }
        }
        let inv = 1.0 / a[k * n + k];
        let (top, bottom) = a.split_at_mut((k + 1) * n);
        let row_k = &top[k * n..(k + 1) * n];
        for row in bottom.chunks_exact_mut(n) {
            let f = row[k] * inv;
            row[k] = f;
            if f != 0.0 {
                for (x, y) in row[k + 1..].iter_mut().zip(&row_k[k + 1..]) {
                    *x -= f * y;
                }
            }
        }
    }
    Ok(())
}

/// Solve `A x = b` in place (`b` becomes `x`) with the factors from [`lu_factor`].
pub fn lu_solve(a: &[f64], n: usize, piv: &[usize], b: &mut [f64]) {
    for k in 0..n {
        b.swap(k, piv[k]);
    }
    for i in 0..n {
        let row = &a[i * n..i * n + i];
        let s: f64 = row.iter().zip(&b[..i]).map(|(x, y)| x * y).sum();
        b[i] -= s;
    }
    for i in (0..n).rev() {
        let row = &a[i * n + i + 1..(i + 1) * n];
        let s: f64 = row.iter().zip(&b[i + 1..n]).map(|(x, y)| x * y).sum();
        b[i] = (b[i] - s) / a[i * n + i];
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn solves_random_system() {
        let n = 37;
        let mut seed = 12345u64;
        let mut rnd = || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((seed >> 11) as f64 / (1u64 << 53) as f64) - 0.5
        };
        let a0: Vec<f64> = (0..n * n).map(|_| rnd()).collect();
        let x0: Vec<f64> = (0..n).map(|_| rnd()).collect();
        let mut b: Vec<f64> = (0..n)
            .map(|i| (0..n).map(|j| a0[i * n + j] * x0[j]).sum())
            .collect();
        let mut a = a0.clone();
        let mut piv = vec![0; n];
        lu_factor(&mut a, n, &mut piv).unwrap();
        lu_solve(&a, n, &piv, &mut b);
        for i in 0..n {
            assert!((b[i] - x0[i]).abs() < 1e-11);
        }
    }
}
