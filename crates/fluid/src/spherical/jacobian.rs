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
//! `B` cancels in `dL/ds`, so the whole is `(rho / dt) B` and ten rank-one updates (`alpha`, `beta`
//! at three heights, the four columns of `J_y`), `11 n^2` multiplications for `n` nodes.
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

/// `L + B` at one state: `alpha dq^T + beta dD^T`, and the state's field.
struct LinearPart {
    resp: Response,
    dq: Vec<f64>,
    dd: Vec<f64>,
    alpha: Vec<f64>,
    beta: Vec<f64>,
}

/// `w v`.
fn scaled(v: &[f64], w: f64) -> Vec<f64> {
    v.iter().map(|x| w * x).collect()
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

    /// The part of `L = d phi_n / d vn = -B + alpha dq^T + beta dD^T` at the state `y` that is
    /// not `-B`.
    fn linear_part(&self, y: &[f64; 4], vn: &[f64]) -> LinearPart {
        let resp = self.response(y[2], vn);
        let (dq, dd) = self.source_response(y, &resp);
        let (alpha, beta) = unit_potentials(self, &resp.geo);
        LinearPart {
            resp,
            dq,
            dd,
            alpha,
            beta,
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
        let (end, plus, minus) = (
            self.linear_part(y, vn),
            self.linear_part(&yp, vn),
            self.linear_part(&ym, vn),
        );
        // J_y g_j: the rate's response g_j at the end state ...
        let (dq, dd) = (&end.dq, &end.dd);
        let r = y[0];
        let du: Vec<f64> = (0..n)
            .map(|j| end.resp.u[0] * dq[j] + end.resp.u[1] * dd[j] - end.resp.geo.wd[j])
            .collect();
        let g: [Vec<f64>; 4] = [
            dq.iter().map(|x| x / (r * r)).collect(),
            (0..n)
                .map(|j| m.rdot * dq[j] / (r * r) + 3.0 * m.u_e * du[j])
                .collect(),
            du.iter().map(|x| 3.0 * x).collect(),
            (0..n)
                .map(|j| -4.0 * PI * (m.u_e * dq[j] + m.q * du[j]))
                .collect(),
        ];
        // ... and the columns of J_y (phi_n = alpha q + beta D - B vn): R, Phi, J by central
        // differences of the 2 x 2 solve at the end height, z_b over the two difference heights
        // (B vn cancels; left out when U = 0, the heights the same)
        let mut cols = [vec![0.0; n], vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        let sc = self.scales();
        for k in [0, 1, 3] {
            let h = 1e-6 * (sc[k] + y[k].abs());
            let (mut a, mut b) = (*y, *y);
            a[k] += h;
            b[k] -= h;
            let (ma, mb) = (
                self.motion_with(&a, &end.resp),
                self.motion_with(&b, &end.resp),
            );
            let (cq, cd) = ((ma.q - mb.q) / (2.0 * h), (ma.d - mb.d) / (2.0 * h));
            for i in 0..n {
                cols[k][i] = end.alpha[i] * cq + end.beta[i] * cd;
            }
        }
        let dz = yp[2] - ym[2];
        if dz != 0.0 {
            let (mut a, mut b) = (*y, *y);
            a[2] = yp[2];
            b[2] = ym[2];
            let (ma, mb) = (
                self.motion_with(&a, &plus.resp),
                self.motion_with(&b, &minus.resp),
            );
            for i in 0..n {
                cols[2][i] = (plus.alpha[i] * ma.q + plus.beta[i] * ma.d
                    - minus.alpha[i] * mb.q
                    - minus.beta[i] * mb.d)
                    / dz;
            }
        }
        // dp/dvn = (rho / dt) B + the rank-one updates u v^T (u over i, v over j)
        let (wd, ws) = (-rho / dt, rho / (2.0 * eps));
        let mut terms: Vec<(Vec<f64>, &[f64])> = vec![
            (scaled(&end.alpha, wd), &end.dq),
            (scaled(&end.beta, wd), &end.dd),
            (scaled(&plus.alpha, -ws), &plus.dq),
            (scaled(&plus.beta, -ws), &plus.dd),
            (scaled(&minus.alpha, ws), &minus.dq),
            (scaled(&minus.beta, ws), &minus.dd),
        ];
        for (c, gk) in cols.iter().zip(&g) {
            terms.push((scaled(c, -rho), gk));
        }
        let b_scale = rho / dt;
        for j in 0..n {
            let col = &mut jac[j * n..(j + 1) * n];
            for (i, x) in col.iter_mut().enumerate() {
                *x = b_scale * self.b[i * n + j];
            }
            for (u, v) in &terms {
                let vj = v[j];
                for (x, ui) in col.iter_mut().zip(u) {
                    *x += ui * vj;
                }
            }
        }
        Ok(())
    }
}
