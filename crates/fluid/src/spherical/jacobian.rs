//! The spherical model's step Jacobian: how the interface pressure at the end of a step responds
//! to the interface normal velocity held over the step (for the Jacobian coupling, as
//! [`crate::FluidModel::pressure_jacobian`] for the boundary elements).
//!
//! The step ends at the state `y = (R, Phi, z_b, J)` with the velocity `vn` (the value held over
//! the step) and the pressure `p = p_inf - rho phi'`, `phi'` the rate of the node potential
//! along the state's rate `f(y, vn)` and the structure's acceleration `a = (vn - vn_prev) / dt`
//! over the step (step.rs, `finish`):
//!
//! `phi'(y, vn) = d/ds phi_n(y + s f(y, vn), vn + s a)` at `s = 0`,
//!
//! `phi_n(y, vn) = P(y) + L(y) vn` the node potential (affine in `vn`: the source `q` and the
//! dipole `D` solve a 2 x 2 system whose right-hand side is affine in `vn`, and the panels'
//! response `B sigma` is linear in `sigma = sigma_q q + sigma_D D - vn`). With
//! `L = -B + alpha dq^T + beta dD^T` (`dq_j`, `dD_j`: the source's and the dipole's response to
//! `vn_j`; `alpha`, `beta`: the node potential per unit source and dipole, their images and
//! panel responses included), the derivative at the end state is
//!
//! `dp_i / dvn_j = -rho [ L_ij / dt + (dL/ds)_ij + (J_y g_j)_i ]`
//!
//! - `L / dt`: the added mass of the step, the structure's own `B` with the bubble's
//!   instantaneous source and dipole response (the BEM's direct term, `(rho / dt) S_q`);
//! - `dL/ds`: `L` changing along the state's rate, the difference of `L` at the two states
//!   `y +- eps f` the pressure's difference already evaluated (their geometries cached);
//! - `J_y g_j`: the node potential's derivative in the state, `J_y = d phi_n / dy`, along
//!   `g_j = df/dvn_j`, the rate's response to `vn_j` at the fixed state (`dR'/dvn_j = dq_j / R^2`,
//!   `d(dPhi/dt)/dvn_j = R' dR'/dvn_j + 3 u_e du_e/dvn_j`, `dU/dvn_j = 3 du_e/dvn_j`,
//!   `d(dJ/dt)/dvn_j = -4 pi (u_e dq_j + q du_e/dvn_j)`); its `R`, `Phi`, `J` columns by central
//!   differences of the 2 x 2 solve at the end height, its `z_b` column from the same two
//!   difference heights `z_b +- eps U` (no new panel integrals).
//!
//! Left out is the end state's own response, `d phi' / dy . dy/dvn_j` with
//! `dy/dvn_j = O(dt g_j)` from the integration over the step: of order `(dt / tau)^2` of the
//! bubble's part of the response relative to the direct term (`tau` the bubble's time scale),
//! against the first-order `dt / tau` the boundary elements leave out. The tests measure it
//! against central differences of whole steps (`tests.rs`, fmu/tests.rs).

use super::*;

/// The node potential per unit source and per unit dipole at the centre height of `geo` (the
/// singular fields, their wall images and the panels' response `B sigma_q`, `B sigma_D`).
fn unit_potentials(m: &SphericalModel, geo: &Geometry) -> (Vec<f64>, Vec<f64>) {
    let ns = m.rs.len();
    let z = geo.z;
    let (mut alpha, mut beta) = (vec![0.0; ns], vec![0.0; ns]);
    for i in 0..ns {
        let (dr, dz) = (m.rs[i], m.zs[i] - z);
        let d = dr.hypot(dz);
        let c = if m.image { 2.0 } else { 1.0 };
        let row = &m.b[i * ns..(i + 1) * ns];
        alpha[i] = -c / d + dot(row, &geo.sigma_q);
        beta[i] = c * dz / (d * d * d) + dot(row, &geo.sigma_d);
    }
    (alpha, beta)
}

/// The 2 x 2 system of the source and dipole at `y` (`motion_with`): `(a11, a12, a21, a22)`.
fn system(y: &[f64; 4], resp: &Response) -> [f64; 4] {
    let r = y[0];
    let r3 = r * r * r;
    [
        resp.k[0] - 1.0 / r,
        resp.k[1],
        r3 * resp.u[0],
        1.0 + r3 * resp.u[1],
    ]
}

impl SphericalModel {
    /// `dq/dvn_j`, `dD/dvn_j` at the state `y` (height of `resp`): the response of the source
    /// and the dipole to the interface velocity, the state held.
    fn source_response(&self, y: &[f64; 4], resp: &Response) -> (Vec<f64>, Vec<f64>) {
        let ns = self.rs.len();
        let [a11, a12, a21, a22] = system(y, resp);
        let det = a11 * a22 - a12 * a21;
        let r3 = y[0] * y[0] * y[0];
        let (mut dq, mut dd) = (vec![0.0; ns], vec![0.0; ns]);
        for j in 0..ns {
            // b1 = Phi + w0 . vn, b2 = R^3 (wd . vn - J / V)
            let (db1, db2) = (resp.geo.w0[j], r3 * resp.geo.wd[j]);
            dq[j] = (db1 * a22 - a12 * db2) / det;
            dd[j] = (a11 * db2 - a21 * db1) / det;
        }
        (dq, dd)
    }

    /// `L = d phi_n / d vn` at the state `y` (column-major, `ns x ns`): `-B` and the bubble's
    /// source and dipole response.
    fn potential_jacobian(&self, y: &[f64; 4], vn: &[f64], out: &mut [f64]) {
        let ns = self.rs.len();
        let resp = self.response(y[2], vn);
        let (dq, dd) = self.source_response(y, &resp);
        let (alpha, beta) = unit_potentials(self, &resp.geo);
        for j in 0..ns {
            let col = &mut out[j * ns..(j + 1) * ns];
            for i in 0..ns {
                col[i] = alpha[i] * dq[j] + beta[i] * dd[j] - self.b[i * ns + j];
            }
        }
    }

    /// `jac[j * n + i] = dp_i / dvn_j` (column-major, `n = n_interface()`) for the step that
    /// ended at `s` (of length `s.dt_last`), the input held over the step (module docs). Refused
    /// before the first step and after a step that ended the run (its end is an event's time,
    /// not the step's).
    pub fn pressure_jacobian(&self, s: &SphericalState, jac: &mut [f64]) -> Result<(), FluidError> {
        let n = self.n_interface();
        if jac.len() != n * n {
            return Err(FluidError::InvalidInput(format!(
                "the Jacobian has {} entries, expected {n} x {n}",
                jac.len()
            )));
        }
        if s.dt_last <= 0.0 || s.status != Status::Running {
            return Err(FluidError::InvalidInput(
                "the interface Jacobian is that of the last step: there is none".into(),
            ));
        }
        if s.vn.len() != n || s.phi_struct.len() != self.rs.len() {
            return Err(FluidError::InvalidInput(
                "state does not belong to this model".into(),
            ));
        }
        if n == 0 {
            return Ok(());
        }
        let (y, vn, dt) = (&s.y, s.vn.as_slice(), s.dt_last);
        let rho = self.params.rho;
        // the direct term at the end state
        self.potential_jacobian(y, vn, jac);
        for x in jac.iter_mut() {
            *x *= -rho / dt;
        }
        // the shifts of the pressure's difference (step.rs, `finish`): the same states, the
        // same geometries
        let (f, m) = self.rates(y, s.v0, vn);
        let eps = self.rate_eps(y, &m, s.h_last);
        let shifted = |sg: f64| -> [f64; 4] {
            let mut ys = *y;
            for k in 0..4 {
                ys[k] += sg * eps * f[k];
            }
            ys
        };
        let (yp, ym) = (shifted(1.0), shifted(-1.0));
        // dL/ds
        let (mut lp, mut lm) = (vec![0.0; n * n], vec![0.0; n * n]);
        self.potential_jacobian(&yp, vn, &mut lp);
        self.potential_jacobian(&ym, vn, &mut lm);
        for ((x, a), b) in jac.iter_mut().zip(&lp).zip(&lm) {
            *x -= rho * (a - b) / (2.0 * eps);
        }
        // J_y g_j: the rate's response g_j at the end state
        let resp = self.response(y[2], vn);
        let (dq, dd) = self.source_response(y, &resp);
        let r = y[0];
        let du: Vec<f64> = (0..n)
            .map(|j| resp.u[0] * dq[j] + resp.u[1] * dd[j] - resp.geo.wd[j])
            .collect();
        // the columns of J_y: R, Phi, J by central differences of the solve at the end height,
        // z_b over the two difference heights
        let mut cols = [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let sc = self.scales();
        for k in [0, 1, 3] {
            let h = 1e-6 * (sc[k] + y[k].abs());
            let (mut a, mut b) = (y.to_owned(), y.to_owned());
            a[k] += h;
            b[k] -= h;
            let (mut pa, mut pb) = (vec![0.0; n], vec![0.0; n]);
            self.phi_nodes(&a, vn, &mut pa);
            self.phi_nodes(&b, vn, &mut pb);
            for i in 0..n {
                cols[k][i] = (pa[i] - pb[i]) / (2.0 * h);
            }
        }
        let dz = yp[2] - ym[2];
        if dz != 0.0 {
            let (mut a, mut b) = (*y, *y);
            a[2] = yp[2];
            b[2] = ym[2];
            let (mut pa, mut pb) = (vec![0.0; n], vec![0.0; n]);
            self.phi_nodes(&a, vn, &mut pa);
            self.phi_nodes(&b, vn, &mut pb);
            for i in 0..n {
                cols[2][i] = (pa[i] - pb[i]) / dz;
            }
        }
        for j in 0..n {
            let drdot = dq[j] / (r * r);
            let g = [
                drdot,
                m.rdot * drdot + 3.0 * m.u_e * du[j],
                3.0 * du[j],
                -4.0 * PI * (m.u_e * dq[j] + m.q * du[j]),
            ];
            let col = &mut jac[j * n..(j + 1) * n];
            for (k, c) in cols.iter().enumerate() {
                for i in 0..n {
                    col[i] -= rho * c[i] * g[k];
                }
            }
        }
        Ok(())
    }
}
