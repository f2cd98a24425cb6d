//! Axisymmetric 4-node isoparametric quadrilateral (docs/PHYSICS.md, "The structure").
//!
//! Dofs per node: (u_r, u_z); element vectors are ordered `[u_r0, u_z0, u_r1, u_z1, ...]`.
//! Strains `[e_r, e_z, e_theta = u_r / r, g_rz]`. All integrals are per radian (`r dr dz`).
//! Nodes are counter-clockwise in the (r, z) plane: parametric corners (-1,-1), (1,-1), (1,1), (-1,1).

use crate::error::StructureError;
use crate::material::Material;
use nalgebra::{Matrix2, Matrix2x4, Matrix4, Matrix4x2, SMatrix, SVector, Vector2, Vector4};

/// Integration of the element stiffness.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Integration {
    /// 2x2 Gauss for everything (locks for nearly incompressible material).
    #[default]
    Full,
    /// Deviatoric part 2x2 Gauss, volumetric part 1-point at the element centre. In axisymmetry the
    /// centre rule does not integrate the r-weighted dilatation exactly on distorted elements, so it
    /// fails the patch test (error 6e-5 on the test patch) and is less accurate than B-bar.
    SelectiveReduced,
    /// B-bar (mean dilatation): the volumetric strain is replaced by its `r dA`-weighted element
    /// mean, everything else 2x2 Gauss. Passes the patch test exactly. Since the deviatoric part of D
    /// annihilates the correction, this equals selective integration with the volumetric term taken
    /// from the element-mean dilatation (Nagtegaal) instead of the centre point.
    BBar,
}

/// Element stiffness / mass matrix (8 x 8, fixed-size and on the stack), indexed `k[(i, j)]`.
pub type Mat8 = SMatrix<f64, 8, 8>;
/// Element displacement vector `[u_r0, u_z0, u_r1, u_z1, ...]`.
pub type Vec8 = SVector<f64, 8>;
/// Node coordinates of an element, `(r, z)` per node, counter-clockwise.
pub type Coords = [Vector2<f64>; 4];
/// Strain-displacement matrix (4 x 8): rows `e_r, e_z, e_theta, g_rz`.
type BMat = SMatrix<f64, 4, 8>;

const G2: [f64; 2] = [-0.577_350_269_189_625_8, 0.577_350_269_189_625_8];
const G3: [(f64, f64); 3] = [
    (-0.774_596_669_241_483_4, 5.0 / 9.0),
    (0.0, 8.0 / 9.0),
    (0.774_596_669_241_483_4, 5.0 / 9.0),
];
const CORNERS: [(f64, f64); 4] = [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)];

/// Shape functions N and their parametric derivatives (rows d/dxi, d/deta) at (xi, eta).
fn shape(xi: f64, eta: f64) -> (Vector4<f64>, Matrix2x4<f64>) {
    let n = Vector4::from_fn(|a, _| {
        let (xa, ea) = CORNERS[a];
        0.25 * (1.0 + xa * xi) * (1.0 + ea * eta)
    });
    let dn = Matrix2x4::from_fn(|i, a| {
        let (xa, ea) = CORNERS[a];
        if i == 0 {
            0.25 * xa * (1.0 + ea * eta)
        } else {
            0.25 * ea * (1.0 + xa * xi)
        }
    });
    (n, dn)
}

/// Geometry at a point: N, its gradient (rows dN/dr, dN/dz), r, det J.
struct Point {
    n: Vector4<f64>,
    grad: Matrix2x4<f64>,
    r: f64,
    det: f64,
}

fn point(x: &Coords, xi: f64, eta: f64) -> Point {
    let (n, dn) = shape(xi, eta);
    let xm = Matrix4x2::from_fn(|a, c| x[a][c]);
    // J = [[r_xi, z_xi], [r_eta, z_eta]]; grad = J^-1 dN = adj(J) dN / det J
    let j = dn * xm;
    let det = j.determinant();
    let adj = Matrix2::new(j[(1, 1)], -j[(0, 1)], -j[(1, 0)], j[(0, 0)]);
    Point {
        n,
        grad: adj * dn / det,
        r: n.dot(&xm.column(0)),
        det,
    }
}

/// Check that the element is not inverted or degenerate: det J > 1e-12 d^2 at the four corners
/// (d the sum of its diagonals' lengths: a smaller det J is zero to rounding), r >= 0.
pub fn check_geometry(x: &Coords, elem: usize) -> Result<(), StructureError> {
    let size = (x[2] - x[0]).norm() + (x[3] - x[1]).norm();
    for (c, &(xi, eta)) in CORNERS.iter().enumerate() {
        let p = point(x, xi, eta);
        let floor = 1e-12 * size * size;
        if !(p.det > floor) {
            return Err(StructureError::InvalidMesh(format!(
                "element {elem} is inverted or degenerate: det J = {:.3e} at its corner {c}; it \
                 must be > 1e-12 d^2 = {floor:.3e}, d = {size:.3e} the sum of the element's \
                 diagonals (nodes counter-clockwise in (r, z), the element not flat to rounding)",
                p.det
            )));
        }
    }
    for (a, xa) in x.iter().enumerate() {
        if !(xa[0] >= 0.0) || !xa[0].is_finite() || !xa[1].is_finite() {
            return Err(StructureError::InvalidMesh(format!(
                "element {elem} node {a} at r = {}, z = {}: r must be finite and >= 0",
                xa[0], xa[1]
            )));
        }
    }
    Ok(())
}

/// Strain-displacement matrix (4 x 8) at a point.
fn bmat(p: &Point) -> BMat {
    let mut b = BMat::zeros();
    for a in 0..4 {
        let (dr, dz) = (p.grad[(0, a)], p.grad[(1, a)]);
        b[(0, 2 * a)] = dr;
        b[(1, 2 * a + 1)] = dz;
        b[(2, 2 * a)] = p.n[a] / p.r;
        b[(3, 2 * a)] = dz;
        b[(3, 2 * a + 1)] = dr;
    }
    b
}

fn dmat(m: &Material) -> Matrix4<f64> {
    let (l, mu) = (m.lambda(), m.mu());
    let d = l + 2.0 * mu;
    #[rustfmt::skip]
    let dm = Matrix4::new(
        d, l, l, 0.0,
        l, d, l, 0.0,
        l, l, d, 0.0,
        0.0, 0.0, 0.0, mu,
    );
    dm
}

/// `k += w B^T D B`, without an 8 x 8 temporary.
fn add_btdb(k: &mut Mat8, b: &BMat, d: &Matrix4<f64>, w: f64) {
    k.gemm_tr(w, b, &(d * b), 1.0);
}

/// Element stiffness (per radian). The geometry is assumed checked by [`check_geometry`].
pub fn stiffness(x: &Coords, mat: &Material, integ: Integration) -> Mat8 {
    let mut k = Mat8::zeros();
    let d = dmat(mat);
    match integ {
        Integration::Full => {
            for &xi in &G2 {
                for &eta in &G2 {
                    let p = point(x, xi, eta);
                    add_btdb(&mut k, &bmat(&p), &d, p.r * p.det);
                }
            }
        }
        Integration::SelectiveReduced => {
            let mut dvol = Matrix4::zeros();
            dvol.fixed_view_mut::<3, 3>(0, 0).fill(mat.bulk());
            let ddev = d - dvol;
            for &xi in &G2 {
                for &eta in &G2 {
                    let p = point(x, xi, eta);
                    add_btdb(&mut k, &bmat(&p), &ddev, p.r * p.det);
                }
            }
            let p = point(x, 0.0, 0.0);
            add_btdb(&mut k, &bmat(&p), &dvol, 4.0 * p.r * p.det);
        }
        Integration::BBar => {
            // mean volumetric row over the element, weight r detJ
            let mut pts = [(BMat::zeros(), 0.0); 4];
            let mut bvol_mean = SMatrix::<f64, 1, 8>::zeros();
            let mut vol = 0.0;
            for (q, (xi, eta)) in G2
                .iter()
                .flat_map(|&xi| G2.map(|eta| (xi, eta)))
                .enumerate()
            {
                let p = point(x, xi, eta);
                let b = bmat(&p);
                let w = p.r * p.det;
                bvol_mean += (b.row(0) + b.row(1) + b.row(2)) * w;
                vol += w;
                pts[q] = (b, w);
            }
            bvol_mean /= vol;
            for (mut b, w) in pts {
                let corr = (bvol_mean - (b.row(0) + b.row(1) + b.row(2))) / 3.0;
                for i in 0..3 {
                    let row = b.row(i) + corr;
                    b.set_row(i, &row);
                }
                add_btdb(&mut k, &b, &d, w);
            }
        }
    }
    k
}

/// Consistent element mass (per radian), 3x3 Gauss (exact for the bilinear geometry).
pub fn mass(x: &Coords, rho: f64) -> Mat8 {
    // the scalar mass N N^T, the same for u_r and u_z
    let mut m = Matrix4::zeros();
    for &(xi, wx) in &G3 {
        for &(eta, we) in &G3 {
            let p = point(x, xi, eta);
            let w = wx * we * rho * p.r * p.det;
            m += (p.n * w) * p.n.transpose();
        }
    }
    m.kronecker(&Matrix2::identity())
}

/// Per-radian volume `integral r dr dz` of the element.
pub fn volume_per_radian(x: &Coords) -> f64 {
    let mut v = 0.0;
    for &xi in &G2 {
        for &eta in &G2 {
            let p = point(x, xi, eta);
            v += p.r * p.det;
        }
    }
    v
}

/// Strains `[e_r, e_z, e_theta, g_rz]` at parametric point (xi, eta) for element displacements `u`.
pub fn strain_at(x: &Coords, u: &Vec8, xi: f64, eta: f64) -> Vector4<f64> {
    bmat(&point(x, xi, eta)) * u
}

#[cfg(test)]
mod tests {
    use super::*;

    fn coords(x: [[f64; 2]; 4]) -> Coords {
        x.map(Vector2::from)
    }

    fn distorted() -> Coords {
        coords([[0.3, -0.2], [1.4, 0.1], [1.2, 1.3], [0.1, 0.9]])
    }

    fn mat() -> Material {
        Material::new(2.0, 3.0, 0.3).unwrap()
    }

    #[test]
    fn symmetric_matrices() {
        let x = distorted();
        for integ in [
            Integration::Full,
            Integration::SelectiveReduced,
            Integration::BBar,
        ] {
            let k = stiffness(&x, &mat(), integ);
            let m = mass(&x, 2.0);
            for i in 0..8 {
                for j in 0..8 {
                    assert!(
                        (k[(i, j)] - k[(j, i)]).abs() <= 1e-13 * k[(i, i)].abs().max(1.0),
                        "{integ:?}"
                    );
                    assert!((m[(i, j)] - m[(j, i)]).abs() <= 1e-15);
                }
            }
        }
    }

    #[test]
    fn rigid_vertical_translation_has_zero_energy() {
        let x = distorted();
        let u = Vec8::from_fn(|c, _| (c % 2) as f64);
        for integ in [
            Integration::Full,
            Integration::SelectiveReduced,
            Integration::BBar,
        ] {
            let k = stiffness(&x, &mat(), integ);
            let scale = k[(0, 0)].abs();
            for f in (k * u).iter() {
                assert!(f.abs() < 1e-13 * scale, "{integ:?}: {f}");
            }
        }
    }

    #[test]
    fn linear_field_reproduces_constant_strain_including_hoop() {
        // u_r = c r, u_z = d z + g r + h  ->  e_r = c, e_z = d, e_theta = c, g_rz = g
        let x = distorted();
        let (c, d, g, h) = (0.01, -0.02, 0.005, 0.3);
        let mut u = Vec8::zeros();
        for a in 0..4 {
            u[2 * a] = c * x[a][0];
            u[2 * a + 1] = d * x[a][1] + g * x[a][0] + h;
        }
        for &(xi, eta) in &[(0.1, -0.7), (0.9, 0.9), (-0.5, 0.2), (0.0, 0.0)] {
            let e = strain_at(&x, &u, xi, eta);
            let want = [c, d, c, g];
            for i in 0..4 {
                assert!(
                    (e[i] - want[i]).abs() < 1e-15,
                    "{i}: {} vs {}",
                    e[i],
                    want[i]
                );
            }
        }
    }

    #[test]
    fn mass_sums_to_rho_volume() {
        let x = distorted();
        let m = mass(&x, 2.5);
        let tot: f64 = (0..4)
            .flat_map(|a| (0..4).map(move |b| (a, b)))
            .map(|(a, b)| m[(2 * a, 2 * b)])
            .sum();
        assert!((tot - 2.5 * volume_per_radian(&x)).abs() < 1e-14);
    }

    /// Random convex quadrilaterals (fixed-seed LCG): symmetry, zero heave energy, positive
    /// semi-definiteness on random vectors, constant-strain reproduction.
    #[test]
    fn random_elements_properties() {
        let mut seed: u64 = 0x2545_f491_4f6c_dd1d;
        let mut rnd = move || {
            seed = seed
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (seed >> 11) as f64 / (1u64 << 53) as f64
        };
        let mut checked = 0;
        while checked < 300 {
            let r0 = 2.0 * rnd();
            let z0 = rnd() - 0.5;
            let (w, h) = (0.2 + rnd(), 0.2 + rnd());
            let mut j = |s: f64| 0.3 * s * (rnd() - 0.5);
            let x = coords([
                [r0 + j(w), z0 + j(h)],
                [r0 + w + j(w), z0 + j(h)],
                [r0 + w + j(w), z0 + h + j(h)],
                [r0 + j(w), z0 + h + j(h)],
            ]);
            if x.iter().any(|p| p[0] < 0.0) || check_geometry(&x, 0).is_err() {
                continue;
            }
            checked += 1;
            let mat = Material::new(1.0, 1.0 + rnd(), 0.45 * rnd()).unwrap();
            let (c, d, g) = (rnd() - 0.5, rnd() - 0.5, rnd() - 0.5);
            let mut ul = Vec8::zeros();
            for a in 0..4 {
                ul[2 * a] = c * x[a][0];
                ul[2 * a + 1] = d * x[a][1] + g * x[a][0];
            }
            let e = strain_at(&x, &ul, 2.0 * rnd() - 1.0, 2.0 * rnd() - 1.0);
            for (k, want) in [c, d, c, g].iter().enumerate() {
                assert!((e[k] - want).abs() < 1e-12, "strain {k}");
            }
            for integ in [
                Integration::Full,
                Integration::SelectiveReduced,
                Integration::BBar,
            ] {
                let k = stiffness(&x, &mat, integ);
                let scale = k.diagonal().max();
                for i in 0..8 {
                    for jj in 0..8 {
                        assert!((k[(i, jj)] - k[(jj, i)]).abs() < 1e-12 * scale);
                    }
                    let f: f64 = (0..4).map(|a| k[(i, 2 * a + 1)]).sum();
                    assert!(f.abs() < 1e-12 * scale, "heave");
                }
                let v = Vec8::from_fn(|_, _| rnd() - 0.5);
                let q = v.dot(&(k * v));
                assert!(q > -1e-12 * scale, "{integ:?}: x^T K x = {q}");
            }
        }
    }

    #[test]
    fn inverted_element_is_rejected() {
        let mut x = distorted();
        x.swap(1, 3);
        let e = check_geometry(&x, 7).unwrap_err().to_string();
        assert!(e.contains("element 7") && e.contains("inverted"), "{e}");
        assert!(check_geometry(&distorted(), 0).is_ok());
    }

    /// An element with det J > 0 but below the floor 1e-12 d^2 is refused with the rule the
    /// check applies and its value (the message said "must be > 0" of a positive det J).
    #[test]
    fn a_flat_element_is_refused_with_the_rule_applied() {
        // a 1 x 1e-13 rectangle: det J = 0.25 * 1e-13 > 0, floor 1e-12 * (2 * ~1)^2 = 4e-12
        let x = coords([[1.0, 0.0], [2.0, 0.0], [2.0, 1e-13], [1.0, 1e-13]]);
        let e = check_geometry(&x, 3).unwrap_err().to_string();
        assert!(e.contains("det J = 2.500e-14"), "{e}");
        assert!(e.contains("must be > 1e-12 d^2 = 4.000e-12"), "{e}");
        assert!(!e.contains("must be > 0"), "{e}");
    }
}
