//! Stress recovery: the axisymmetric stress `[s_r, s_z, s_theta, t_rz]` and the von Mises
//! equivalent stress of each element at its centroid (`xi = eta = 0`), from the nodal
//! displacements (the Gauss point of the one-point volumetric rule of the selective and B-bar
//! integrations, and the superconvergent point of the full 2x2 rule for the bilinear element).
//!
//! The stress is of the total displacement, the static preload under `p_inf` included (the
//! stress the material carries), linear elastic: `s = D e` with `e = [e_r, e_z, e_theta, g_rz]`
//! ([`crate::element::strain_at`]), `t_rz = mu g_rz`.

use crate::fe::FeModel;
use crate::material::Material;

/// Stress `[s_r, s_z, s_theta, t_rz]` of strain `e = [e_r, e_z, e_theta, g_rz]` in material `m`.
pub fn stress(m: &Material, e: &[f64; 4]) -> [f64; 4] {
    let (l, mu) = (m.lambda(), m.mu());
    let tr = e[0] + e[1] + e[2];
    [
        l * tr + 2.0 * mu * e[0],
        l * tr + 2.0 * mu * e[1],
        l * tr + 2.0 * mu * e[2],
        mu * e[3],
    ]
}

/// Von Mises equivalent stress of `s = [s_r, s_z, s_theta, t_rz]`:
/// `sqrt(((s_r - s_z)^2 + (s_z - s_t)^2 + (s_t - s_r)^2) / 2 + 3 t_rz^2)`.
pub fn von_mises(s: &[f64; 4]) -> f64 {
    let [a, b, c, t] = *s;
    (0.5 * ((a - b).powi(2) + (b - c).powi(2) + (c - a).powi(2)) + 3.0 * t * t).sqrt()
}

impl FeModel {
    /// Von Mises stress at the centroid of every element for the equation-space displacement
    /// `u` (a state's `u`), into `out` (one value per element).
    pub fn von_mises_into(&self, u: &[f64], out: &mut [f64]) {
        let mesh = self.mesh();
        let nodal = |v: usize, c: usize| self.eq_of(v, c).map_or(0.0, |e| u[e]);
        for (e, conn) in mesh.elements.iter().enumerate() {
            let x = mesh.element_coords(e);
            let mut ue = crate::element::Vec8::zeros();
            for (a, &v) in conn.iter().enumerate() {
                ue[2 * a] = nodal(v, 0);
                ue[2 * a + 1] = nodal(v, 1);
            }
            let eps = crate::element::strain_at(&x, &ue, 0.0, 0.0);
            out[e] = von_mises(&stress(&self.materials()[mesh.group[e]], &eps.into()));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::{layered_wall, EdgeCondition, FeParams, Layer, StructureSolver};

    #[test]
    fn von_mises_of_simple_states() {
        // uniaxial: the stress itself; hydrostatic: zero; pure shear: sqrt(3) tau
        assert_eq!(von_mises(&[2.0, 0.0, 0.0, 0.0]), 2.0);
        assert_eq!(von_mises(&[-3.0, -3.0, -3.0, 0.0]), 0.0);
        assert!((von_mises(&[0.0, 0.0, 0.0, 1.5]) - 1.5 * 3f64.sqrt()).abs() < 1e-15);
        // a uniaxial strain state of the material law
        let m = Material::new(1.0, 10.0, 0.25).unwrap();
        let s = stress(&m, &[1e-3, 0.0, 0.0, 0.0]);
        let (l, mu) = (m.lambda(), m.mu());
        assert_eq!(s, [(l + 2.0 * mu) * 1e-3, l * 1e-3, l * 1e-3, 0.0]);
        assert!((von_mises(&s) - 2.0 * mu * 1e-3).abs() < 1e-15);
    }

    /// A layered wall under a uniform pressure with the edge held radially and free vertically
    /// (a laterally confined column, rollers on the edge): uniaxial strain, `s_z = -p`, `s_r = s_theta = -p nu/(1-nu)`,
    /// so the von Mises stress is `p (1 - 2 nu)/(1 - nu)` in every element.
    #[test]
    fn confined_column_under_pressure() {
        let (e_mod, nu, p) = (20.0, 0.3, 1.5);
        let layers = [Layer {
            thickness: 0.5,
            n_elems: 3,
            material: Material::new(1.0, e_mod, nu).unwrap(),
        }];
        let (mut mesh, mats) = layered_wall(2.0, 6, &layers, EdgeCondition::Free).unwrap();
        for v in 0..mesh.n_nodes() {
            if mesh.r[v] == 2.0 {
                mesh.fix_r[v] = true;
            }
        }
        let mut m = FeModel::new(mesh, mats, FeParams::default()).unwrap();
        let st = m.initial_state(p).unwrap();
        let mut vm = vec![0.0; m.mesh().elements.len()];
        m.von_mises_into(&st.u, &mut vm);
        let exact = p * (1.0 - 2.0 * nu) / (1.0 - nu);
        for (e, v) in vm.iter().enumerate() {
            assert!(
                (v - exact).abs() < 1e-9 * exact,
                "element {e}: {v} vs {exact}"
            );
        }
    }
}
