#![allow(dead_code, clippy::too_many_arguments)]
//! Helpers shared by the validation tests.

use structure::*;

pub fn sphere_model(
    rho: f64,
    e: f64,
    nu: f64,
    ro: f64,
    t: f64,
    nm: usize,
    nt: usize,
    integ: Integration,
) -> FeModel {
    let mesh = spherical_shell(ro, t, nm, nt).unwrap();
    FeModel::new(
        mesh,
        vec![Material::new(rho, e, nu).unwrap()],
        FeParams {
            integration: integ,
            ..Default::default()
        },
    )
    .unwrap()
}

/// Lame: radial displacement at radius r of a thick sphere (inner a, outer b) under external
/// pressure p (negative = inward).
pub fn lame_sphere_u(a: f64, b: f64, p: f64, e: f64, nu: f64, r: f64) -> f64 {
    let d = b.powi(3) - a.powi(3);
    let aa = -p * (1.0 - 2.0 * nu) * b.powi(3) / (e * d);
    let bb = -p * (1.0 + nu) * a.powi(3) * b.powi(3) / (2.0 * e * d);
    aa * r + bb / (r * r)
}

/// Lame plane strain: radial displacement at r of a thick cylinder (a, b) with internal pressure p.
pub fn lame_cyl_u(a: f64, b: f64, p: f64, e: f64, nu: f64, r: f64) -> f64 {
    let lam = e * nu / ((1.0 + nu) * (1.0 - 2.0 * nu));
    let mu = e / (2.0 * (1.0 + nu));
    // sigma_rr = 2 (lam + mu) A - 2 mu B / r^2; sigma_rr(a) = -p, sigma_rr(b) = 0
    let bcoef = p / (2.0 * mu * (1.0 / (a * a) - 1.0 / (b * b)));
    let acoef = mu * bcoef / (b * b * (lam + mu));
    acoef * r + bcoef / r
}

/// Dense symmetric matrix from a skyline (tests only).
pub fn dense(s: &skyline::Skyline) -> Vec<Vec<f64>> {
    (0..s.n())
        .map(|i| (0..s.n()).map(|j| s.get(i, j)).collect())
        .collect()
}

/// Gaussian elimination with partial pivoting (tests only).
pub fn dense_solve(mut a: Vec<Vec<f64>>, mut b: Vec<f64>) -> Vec<f64> {
    let n = b.len();
    for c in 0..n {
        let p = (c..n)
            .max_by(|&i, &j| a[i][c].abs().total_cmp(&a[j][c].abs()))
            .unwrap();
        a.swap(c, p);
        b.swap(c, p);
        for r in c + 1..n {
            let f = a[r][c] / a[c][c];
            for k in c..n {
                a[r][k] -= f * a[c][k];
            }
            b[r] -= f * b[c];
        }
    }
    let mut x = vec![0.0; n];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|k| a[r][k] * x[k]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    x
}

/// Energy of an FE or membrane state (strain + kinetic, per radian).
pub fn total_energy<S: StructureSolver>(s: &S, st: &StructureState) -> f64 {
    let (a, b) = s.energies(st);
    a + b
}
