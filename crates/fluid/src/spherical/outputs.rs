//! What the spherical model reports: its motion, profile, node fields and diagnostics.

use super::*;

impl SphericalModel {
    /// The motion at the state (with its stored `vn`).
    pub fn motion_of(&self, s: &SphericalState) -> Motion {
        self.motion(&s.y, &s.vn)
    }

    /// Bubble profile nodes `(r, z)`, north to south pole (`bubble_panels + 1` nodes).
    pub fn bubble_profile(&self, s: &SphericalState) -> (Vec<f64>, Vec<f64>) {
        let n = self.nb - 1;
        let [r, _, z, _] = s.y;
        let th = |k: usize| PI * k as f64 / n as f64;
        let rr = (0..=n)
            .map(|k| {
                if k == 0 || k == n {
                    0.0
                } else {
                    r * th(k).sin()
                }
            })
            .collect();
        let zz = (0..=n).map(|k| z + r * th(k).cos()).collect();
        (rr, zz)
    }

    /// Potential, outward normal velocity and speed at profile node `k`.
    pub fn node_fields(&self, s: &SphericalState, m: &Motion, k: usize) -> (f64, f64, f64) {
        let th = PI * k as f64 / (self.nb - 1) as f64;
        let c = 1.5 * m.u_e - 0.5 * m.u;
        let phi = s.y[1] + c * s.y[0] * th.cos();
        let vn = m.rdot + m.u * th.cos();
        let vt = c * th.sin();
        (phi, vn, vn.hypot(vt))
    }

    /// Fluid speed at interface node `i`: `dphi/ds` by differences along the nodes (0 on the
    /// axis) and `vn`.
    pub fn interface_speed(&self, s: &SphericalState, i: usize) -> f64 {
        let n = self.n_interface();
        if i >= n || n < 2 {
            return 0.0;
        }
        let (r, z, f) = (&self.rs, &self.zs, &s.phi_struct);
        let ds = |a: usize, b: usize| (r[b] - r[a]).hypot(z[b] - z[a]);
        let ps = if i > 0 && i < n - 1 {
            (f[i + 1] - f[i - 1]) / (ds(i - 1, i) + ds(i, i + 1))
        } else if r[i] == 0.0 {
            0.0
        } else if i == 0 {
            (f[1] - f[0]) / ds(0, 1)
        } else {
            (f[i] - f[i - 1]) / ds(i - 1, i)
        };
        ps.hypot(s.vn[i])
    }

    /// Diagnostics in the BEM's terms (the sphere's poles, volume, energy, impulse).
    pub fn diagnostics(&self, s: &SphericalState) -> Diagnostics {
        let p = &self.params;
        let m = self.motion_of(s);
        let [r, phi_m, z, j] = s.y;
        let v = 4.0 / 3.0 * PI * r * r * r;
        let c = 1.5 * m.u_e - 0.5 * m.u;
        let mut ke = -0.5 * p.rho * 4.0 * PI * r * r * (phi_m * m.rdot + c * r * m.u / 3.0);
        if self.interface {
            // (rho/2) int phi dphi/dn over the structure, dphi/dn = -vn, two-point Gauss
            let g = 0.5 / 3f64.sqrt();
            let mut acc = 0.0;
            for k in 0..self.rs.len().saturating_sub(1) {
                let l = (self.rs[k + 1] - self.rs[k]).hypot(self.zs[k + 1] - self.zs[k]);
                for t in [0.5 - g, 0.5 + g] {
                    let lerp = |a: f64, b: f64| a + t * (b - a);
                    let rr = lerp(self.rs[k], self.rs[k + 1]);
                    let ff = lerp(s.phi_struct[k], s.phi_struct[k + 1]);
                    let qq = -lerp(s.vn[k], s.vn[k + 1]);
                    acc += 0.5 * l * 2.0 * PI * rr * ff * qq;
                }
            }
            ke += 0.5 * p.rho * acc;
        }
        let n = self.nb - 1;
        let speed_max = (0..=n)
            .map(|k| self.node_fields(s, &m, k).2)
            .fold(0.0, f64::max);
        let (ch, ct) = match s.history.collapse {
            Some(col) => (col.z_c, col.t_c),
            None => (z, s.t),
        };
        let (w_n, w_s) = (m.u + m.rdot, m.u - m.rdot);
        Diagnostics {
            z_north: z + r,
            z_south: z - r,
            volume: v,
            centroid_z: z,
            p_gas: p.gas.pressure(v, s.v0),
            speed_max,
            r_eq: r,
            r_eq_max: s.history.r_eq_max,
            r_eq_min: s.history.r_eq_min,
            kinetic_energy: ke,
            energy: ke + p.p_inf * v + p.gas.energy(v, s.v0)
                - p.gravity.map_or(0.0, |g| p.rho * g * v * (z - p.z0)),
            collapsed: s.status.is_end(),
            collapse_height: ch,
            collapse_time: ct,
            collapse_extrapolated: 0.0,
            volume_min: 4.0 / 3.0 * PI * s.history.r_eq_min.0.powi(3),
            jet: JetDirection::None,
            w_north: w_n,
            w_south: w_s,
            jet_speed: (-w_n).max(w_s).max(0.0),
            kelvin_impulse_z: p.rho * j,
            status: s.status,
        }
    }
}
