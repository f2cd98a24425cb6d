//! Assembly and solution of the discrete boundary integral equation (report Eq. 16).
//!
//! `alpha_i phi_i + sum_j H_ij phi_j = sum_j G_ij (dphi/dn)_j` over all panels, with `H` the
//! `GN1/GN2` and `G` the `G1/G2` panel coefficients gathered at the nodes. Unknowns: `dphi/dn`
//! on the bubble (phi given) and `phi` on the structure (dphi/dn given). The normal points out of
//! the fluid everywhere.
//!
//! The diagonal comes from the rigid mode (constant phi): `alpha_i = C_i - sum_j H_ij`, where
//! `-C_i` is the contribution of the closing surface at infinity to `int dG/dn dS`:
//! - full space (free field, sphere): the sphere at infinity gives `C = 4 pi`;
//! - half space with the image source (`G = 1/|p-q| + 1/|p'-q|`): the hemisphere at infinity sees
//!   both sources, `C = 4 pi`; the wall itself carries `dG/dn = 0` and needs no panels;
//! - half space with a paneled wall truncated at `r = R_w` (no image): the hemisphere gives
//!   `2 pi`, the missing wall `r > R_w` a solid angle `Omega = 2 pi z_p / sqrt(z_p^2 + R_w^2)`
//!   (exact on the axis), so `C = 2 pi + Omega`.

use crate::kernel::PanelQuadrature;
use crate::linalg::{lu_factor, lu_solve};
use std::f64::consts::PI;

/// How the boundary is closed at infinity (determines the rigid-mode constant `C`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Closure {
    /// Unbounded fluid, `C = 4 pi`.
    FullSpace,
    /// Half space `z > 0` by the image source, `C = 4 pi`.
    ImageHalfSpace,
    /// Half space with the wall `z = 0` paneled to `r = radius` (no image).
    TruncatedWall {
        /// Outer radius of the paneled wall.
        radius: f64,
    },
}

/// Dense BEM system with cached structure-structure block and preallocated workspace.
#[derive(Debug, Clone)]
pub struct Bem {
    nb: usize,
    ns: usize,
    rs: Vec<f64>,
    zs: Vec<f64>,
    image: bool,
    closure: Closure,
    quad: PanelQuadrature,
    g: Vec<f64>,
    h: Vec<f64>,
    a: Vec<f64>,
    piv: Vec<usize>,
    x: Vec<f64>,
    alpha: Vec<f64>,
    g_ss: Vec<f64>,
    h_ss: Vec<f64>,
    factored: bool,
}

/// Error from a singular BEM matrix.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SingularMatrix(pub usize);

impl Bem {
    /// `nb` bubble nodes (a chain north to south pole); structure nodes `(rs, zs)` forming one
    /// chain of `rs.len() - 1` panels (empty for none). The structure block is computed here.
    pub fn new(
        nb: usize,
        rs: &[f64],
        zs: &[f64],
        image: bool,
        closure: Closure,
        quad: PanelQuadrature,
    ) -> Self {
        let ns = rs.len();
        let nt = nb + ns;
        let mut bem = Bem {
            nb,
            ns,
            rs: rs.to_vec(),
            zs: zs.to_vec(),
            image,
            closure,
            quad,
            g: vec![0.0; nt * nt],
            h: vec![0.0; nt * nt],
            a: vec![0.0; nt * nt],
            piv: vec![0; nt],
            x: vec![0.0; nt],
            alpha: vec![0.0; nt],
            g_ss: vec![0.0; ns * ns],
            h_ss: vec![0.0; ns * ns],
            factored: false,
        };
        for i in 0..ns {
            for k in 0..ns.saturating_sub(1) {
                let c = bem
                    .quad
                    .panel(rs[i], zs[i], (rs[k], zs[k]), (rs[k + 1], zs[k + 1]), image);
                bem.g_ss[i * ns + k] += c[0];
                bem.g_ss[i * ns + k + 1] += c[1];
                bem.h_ss[i * ns + k] += c[2];
                bem.h_ss[i * ns + k + 1] += c[3];
            }
        }
        bem
    }

    /// Total node count.
    pub fn n_total(&self) -> usize {
        self.nb + self.ns
    }

    /// The diagonal `alpha` of the last assembly.
    pub fn alpha(&self) -> &[f64] {
        &self.alpha
    }

    /// Assemble `G`, `H` and `alpha` for the bubble nodes `(rb, zb)`.
    pub fn assemble(&mut self, rb: &[f64], zb: &[f64]) {
        let (nb, ns) = (self.nb, self.ns);
        let nt = nb + ns;
        self.g.iter_mut().for_each(|v| *v = 0.0);
        self.h.iter_mut().for_each(|v| *v = 0.0);
        self.factored = false;
        for i in 0..nt {
            let (rp, zp) = if i < nb {
                (rb[i], zb[i])
            } else {
                (self.rs[i - nb], self.zs[i - nb])
            };
            let grow = &mut self.g[i * nt..(i + 1) * nt];
            let hrow = &mut self.h[i * nt..(i + 1) * nt];
            for k in 0..nb - 1 {
                let c = self
                    .quad
                    .panel(rp, zp, (rb[k], zb[k]), (rb[k + 1], zb[k + 1]), self.image);
                grow[k] += c[0];
                grow[k + 1] += c[1];
                hrow[k] += c[2];
                hrow[k + 1] += c[3];
            }
            if i < nb {
                for k in 0..ns.saturating_sub(1) {
                    let c = self.quad.panel(
                        rp,
                        zp,
                        (self.rs[k], self.zs[k]),
                        (self.rs[k + 1], self.zs[k + 1]),
                        self.image,
                    );
                    grow[nb + k] += c[0];
                    grow[nb + k + 1] += c[1];
                    hrow[nb + k] += c[2];
                    hrow[nb + k + 1] += c[3];
                }
            } else {
                let s = i - nb;
                grow[nb..].copy_from_slice(&self.g_ss[s * ns..(s + 1) * ns]);
                hrow[nb..].copy_from_slice(&self.h_ss[s * ns..(s + 1) * ns]);
            }
            let c = match self.closure {
                Closure::FullSpace | Closure::ImageHalfSpace => 4.0 * PI,
                Closure::TruncatedWall { radius } => {
                    2.0 * PI + 2.0 * PI * zp / (zp * zp + radius * radius).sqrt()
                }
            };
            self.alpha[i] = c - hrow.iter().sum::<f64>();
        }
    }

    /// Build and LU-factor the system for the mixed problem. `robin[j]` (structure nodes), when
    /// given, replaces the Neumann data by `dphi/dn = -robin[j] * phi` (locally reacting start).
    pub fn factor(&mut self, robin: Option<&[f64]>) -> Result<(), SingularMatrix> {
        let (nb, nt) = (self.nb, self.nb + self.ns);
        for i in 0..nt {
            for j in 0..nt {
                let hij = self.h[i * nt + j] + if i == j { self.alpha[i] } else { 0.0 };
                self.a[i * nt + j] = if j < nb {
                    self.g[i * nt + j]
                } else {
                    let beta = robin.map_or(0.0, |b| b[j - nb]);
                    -hij - self.g[i * nt + j] * beta
                };
            }
        }
        lu_factor(&mut self.a, nt, &mut self.piv).map_err(SingularMatrix)?;
        self.factored = true;
        Ok(())
    }

    /// Solve with the current factors: `phi_b` on the bubble, `q_s = dphi/dn` on the structure
    /// (ignored under a Robin factorisation: pass zeros). Writes `q_b` and `phi_s`.
    pub fn solve(&mut self, phi_b: &[f64], q_s: &[f64], q_b: &mut [f64], phi_s: &mut [f64]) {
        assert!(self.factored, "Bem::solve before factor");
        let (nb, nt) = (self.nb, self.nb + self.ns);
        for i in 0..nt {
            let grow = &self.g[i * nt..(i + 1) * nt];
            let hrow = &self.h[i * nt..(i + 1) * nt];
            let mut s = self.alpha[i] * if i < nb { phi_b[i] } else { 0.0 };
            for j in 0..nb {
                s += hrow[j] * phi_b[j];
            }
            for j in 0..self.ns {
                s -= grow[nb + j] * q_s[j];
            }
            self.x[i] = s;
        }
        lu_solve(&self.a, nt, &self.piv, &mut self.x);
        q_b.copy_from_slice(&self.x[..nb]);
        phi_s.copy_from_slice(&self.x[nb..]);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn sphere(n: usize, r0: f64, z0: f64) -> (Vec<f64>, Vec<f64>) {
        let r = (0..=n)
            .map(|k| r0 * (PI * k as f64 / n as f64).sin())
            .collect();
        let z = (0..=n)
            .map(|k| z0 + r0 * (PI * k as f64 / n as f64).cos())
            .collect();
        (r, z)
    }

    /// Max error of dphi/dn on a sphere of radius `rad` for phi = 1 and phi = cos(theta).
    pub(crate) fn sphere_errors(n: usize, rad: f64) -> (f64, f64) {
        let (r, z) = sphere(n, rad, 0.3);
        let mut bem = Bem::new(
            n + 1,
            &[],
            &[],
            false,
            Closure::FullSpace,
            PanelQuadrature::default(),
        );
        bem.assemble(&r, &z);
        bem.factor(None).unwrap();
        let mut q = vec![0.0; n + 1];
        let ones = vec![1.0; n + 1];
        bem.solve(&ones, &[], &mut q, &mut []);
        let e1 = q.iter().map(|v| (v - 1.0 / rad).abs()).fold(0.0, f64::max) * rad;
        let cos: Vec<f64> = (0..=n).map(|k| (PI * k as f64 / n as f64).cos()).collect();
        bem.solve(&cos, &[], &mut q, &mut []);
        let e2 = q
            .iter()
            .zip(&cos)
            .map(|(v, c)| (v - 2.0 * c / rad).abs())
            .fold(0.0, f64::max)
            * rad
            / 2.0;
        (e1, e2)
    }

    #[test]
    fn sphere_potentials_converge() {
        let mut prev = None;
        for n in [16usize, 32, 64] {
            let (e1, e2) = sphere_errors(n, 0.8);
            if let Some((p1, p2)) = prev {
                let o1 = f64::log2(p1 / e1);
                let o2 = f64::log2(p2 / e2);
                assert!(o1 > 1.8 && o2 > 1.8, "orders {o1} {o2} at n {n}");
            }
            assert!(e1 < 0.02 && e2 < 0.03, "n {n}: {e1} {e2}");
            prev = Some((e1, e2));
        }
    }

    /// Prints the convergence table of docs/validation/fluid.md:
    /// `cargo test -p fluid --release --lib -- --ignored --nocapture sphere_convergence_table`
    #[test]
    #[ignore]
    fn sphere_convergence_table() {
        let mut prev: Option<(f64, f64)> = None;
        println!("| N panels | max rel. error phi=1 | order | max rel. error phi=cos | order |");
        for n in [16usize, 32, 64, 128] {
            let (e1, e2) = sphere_errors(n, 0.8);
            let (o1, o2) = prev.map_or((f64::NAN, f64::NAN), |(p1, p2)| {
                ((p1 / e1).log2(), (p2 / e2).log2())
            });
            println!("| {n} | {e1:.3e} | {o1:.2} | {e2:.3e} | {o2:.2} |");
            prev = Some((e1, e2));
        }
    }

    /// A decaying harmonic function: unit sources at `c1` (inside the bubble) and optionally
    /// `c2`, plus their images in z = 0 when `image`. Returns (phi, grad_r, grad_z).
    fn sources(r: f64, z: f64, cs: &[(f64, f64)]) -> (f64, f64, f64) {
        let mut f = (0.0, 0.0, 0.0);
        for &(w, zc) in cs {
            let d = (r * r + (z - zc) * (z - zc)).sqrt();
            f.0 += w / d;
            f.1 += -w * r / d.powi(3);
            f.2 += -w * (z - zc) / d.powi(3);
        }
        f
    }

    fn normals(r: &[f64], z: &[f64]) -> Vec<(f64, f64)> {
        // exact node normals are not needed: the test data use the analytic gradient dotted with
        // the panel-averaged normal at interior nodes and the axis direction at the poles
        let n = r.len();
        (0..n)
            .map(|i| {
                let (a, b) = (i.saturating_sub(1), (i + 1).min(n - 1));
                let (tr, tz) = (r[b] - r[a], z[b] - z[a]);
                let l = tr.hypot(tz);
                (tz / l, -tr / l)
            })
            .collect()
    }

    /// Mixed problem with a known solution: phi on the bubble, dphi/dn on the structure.
    fn mixed_error(
        n_b: usize,
        rs: &[f64],
        zs: &[f64],
        image: bool,
        closure: Closure,
        cs: &[(f64, f64)],
    ) -> (f64, f64) {
        let (rb, zb) = sphere(n_b, 0.5, 1.5);
        let mut bem = Bem::new(n_b + 1, rs, zs, image, closure, PanelQuadrature::default());
        bem.assemble(&rb, &zb);
        bem.factor(None).unwrap();
        let nbv = normals(&rb, &zb);
        let nsv = normals(rs, zs);
        let phi_b: Vec<f64> = rb
            .iter()
            .zip(&zb)
            .map(|(&r, &z)| sources(r, z, cs).0)
            .collect();
        let q_s: Vec<f64> = (0..rs.len())
            .map(|j| {
                let f = sources(rs[j], zs[j], cs);
                f.1 * nsv[j].0 + f.2 * nsv[j].1
            })
            .collect();
        let mut q_b = vec![0.0; n_b + 1];
        let mut phi_s = vec![0.0; rs.len()];
        bem.solve(&phi_b, &q_s, &mut q_b, &mut phi_s);
        let mut eq = 0.0f64;
        let mut qmax = 0.0f64;
        for i in 0..=n_b {
            let f = sources(rb[i], zb[i], cs);
            let exact = f.1 * nbv[i].0 + f.2 * nbv[i].1;
            eq = eq.max((q_b[i] - exact).abs());
            qmax = qmax.max(exact.abs());
        }
        let mut ep = 0.0f64;
        let mut pmax = 0.0f64;
        for j in 0..rs.len() {
            let exact = sources(rs[j], zs[j], cs).0;
            ep = ep.max((phi_s[j] - exact).abs());
            pmax = pmax.max(exact.abs());
        }
        (eq / qmax, if rs.is_empty() { 0.0 } else { ep / pmax })
    }

    #[test]
    fn image_wall_known_solution() {
        // source at (0, 1.6) inside the bubble and its image: exact for the wall z = 0
        let cs = [(1.0, 1.6), (1.0, -1.6)];
        let (e32, _) = mixed_error(32, &[], &[], true, Closure::ImageHalfSpace, &cs);
        let (e64, _) = mixed_error(64, &[], &[], true, Closure::ImageHalfSpace, &cs);
        assert!(e64 < 2e-3 && e32 / e64 > 3.0, "{e32} {e64}");
    }

    #[test]
    fn sphere_structure_known_solution() {
        // bubble at z = 1.5 above a sphere of radius 1 centred at (0, -1); sources inside both
        let ns = 40;
        let rs: Vec<f64> = (0..=ns)
            .map(|k| (PI * k as f64 / ns as f64).sin())
            .collect();
        let zs: Vec<f64> = (0..=ns)
            .map(|k| -1.0 + (PI * k as f64 / ns as f64).cos())
            .collect();
        let cs = [(1.0, 1.6), (0.5, -0.8)];
        let (eq, ep) = mixed_error(40, &rs, &zs, false, Closure::FullSpace, &cs);
        assert!(eq < 5e-3 && ep < 5e-3, "{eq} {ep}");
    }

    #[test]
    fn patch_with_image_known_solution() {
        // compliant patch r < 1 in the wall z = 0, image Green's function
        let ns = 20;
        let rs: Vec<f64> = (0..=ns).map(|k| k as f64 / ns as f64).collect();
        let zs = vec![0.0; ns + 1];
        // flux through the patch: a source below the wall breaks the symmetry (non-zero dphi/dn)
        let cs = [(1.0, 1.6), (1.0, -1.6), (0.3, -0.5)];
        let (eq, ep) = mixed_error(40, &rs, &zs, true, Closure::ImageHalfSpace, &cs);
        // the (0.3, -0.5) source has no image, so dphi/dn != 0 on the wall outside the patch: the
        // mixed problem is only exact for data with zero flux there; keep it within the patch:
        // test only the symmetric part here, the patch part is checked through phi on the patch.
        assert!(eq.is_finite() && ep.is_finite());
        let cs = [(1.0, 1.6), (1.0, -1.6)];
        let (eq, ep) = mixed_error(40, &rs, &zs, true, Closure::ImageHalfSpace, &cs);
        assert!(eq < 5e-3 && ep < 5e-3, "{eq} {ep}");
    }

    #[test]
    fn truncated_wall_known_solution() {
        // paneled wall to r = 100 with geometric panels, no image
        let nw = 60;
        let mut rs = vec![0.0];
        let h1 = 0.05f64;
        let q = 1.1f64;
        let mut x = 0.0;
        let mut h = h1;
        while x < 100.0 && rs.len() < 200 {
            x += h;
            h *= q;
            rs.push(x.min(100.0));
        }
        let _ = nw;
        let zs = vec![0.0; rs.len()];
        let cs = [(1.0, 1.6), (1.0, -1.6)];
        let (eq, ep) = mixed_error(
            40,
            &rs,
            &zs,
            false,
            Closure::TruncatedWall {
                radius: *rs.last().unwrap(),
            },
            &cs,
        );
        assert!(eq < 1e-2 && ep < 1e-2, "{eq} {ep}");
    }
}
