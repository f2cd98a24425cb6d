//! The spherical bubble model (`fluid.model = "spherical"`, docs/SPHERICAL.md): a sphere of
//! radius `R(t)` whose centre `z_b(t)` moves on the axis, in the same potential flow, gas law,
//! gravity and start conditions as the boundary-element bubble ([`crate::FluidModel`]).
//!
//! The bubble is a point source `q = R^2 R'` (potential `-q/|x - x_b|`) plus an axial dipole
//! `D = (R^3/2)(u_e - U)`; everything else is the external field `phi_e` at the centre (its
//! value `phi_e0` and axial velocity `u_e`): the image of a flat wall (exact source and dipole
//! images) and the response of the structure panels alone (the structure-only block of the
//! BEM, [`crate::bem::structure_block`], factored once: `phi_S = B sigma` on the panels with
//! `sigma = dphi_S/dn = -vn - dphi_B/dn`), read at the centre by the representation formula.
//! The state integrated is `y = (R, Phi, z_b, J)`: `Phi = -R R' + phi_e0` the mean potential
//! on the bubble, `J = V (U/2 - 3 u_e/2)` its Kelvin impulse over `rho`:
//!
//! - `dPhi/dt = R'^2/2 + (p_inf(z_b) - p_g)/rho - u_e^2/2 - (U - u_e)^2/4 + U u_e`
//! - `dz_b/dt = U`, `dJ/dt = V g - V' u_e`
//!
//! (docs/SPHERICAL.md eqs. S1-S6). Given `y` and `vn`, `q` and `D` follow from a 2 x 2 linear
//! system. Time stepping: Dormand-Prince 5(4) with error control ([`FluidParams::ode_tol`]),
//! written here (four unknowns and an input that varies inside the step; the events are
//! located on the cubic Hermite interpolant). The run ends at the first volume minimum
//! ([`Status::MinimumVolume`], the collapse record at the minimum), at `R < r_eq_end r_max`,
//! or when the sphere touches the boundary ([`Status::Contact`]).
//!
//! Interface pressure `p = p_inf - rho dphi/dt` at the fixed nodes (linearised, as the BEM),
//! `dphi/dt` by a central difference of the node potential along the state's rate and the
//! structure's acceleration over the step, `(vn(t + dt) - vn(t)) / dt` from the velocity the
//! state last saw (the node potential is affine in `vn`): for a linear input its slope, for a
//! held input the jump spread over the step, as the BEM's Eq. 18 does.

use crate::bem::{chain_panels, structure_block};
use crate::error::{FluidError, SurfaceFailure};
use crate::kernel::{Panel, PanelQuadrature};
use crate::linalg::{lu_factor, lu_solve};
use crate::model::{
    end_of, structure_nodes, Boundary, Collapse, Diagnostics, FluidParams, JetDirection,
    RunHistory, StartCondition, Status, DT_GROWTH,
};
use std::f64::consts::PI;

#[cfg(test)]
mod tests;

/// The integrated state and the run's bookkeeping (cheap to clone).
#[derive(Debug, Clone, PartialEq)]
pub struct SphericalState {
    /// Time.
    pub t: f64,
    /// `(R, Phi, z_b, J)`: radius, mean surface potential, centre height, Kelvin impulse / rho.
    pub y: [f64; 4],
    /// Initial volume (gas law).
    pub v0: f64,
    /// Accepted integrator steps.
    pub steps: u64,
    /// The integrator's proposal for the next step.
    pub dt_next: f64,
    /// Status.
    pub status: Status,
    /// Extrema of R and the collapse record (the first volume minimum).
    pub history: RunHistory,
    /// Potential at all structure nodes.
    pub phi_struct: Vec<f64>,
    /// Absolute pressure at the interface nodes.
    pub p_if: Vec<f64>,
    /// Interface normal velocity at `t` (positive into the fluid).
    pub vn: Vec<f64>,
}

/// What follows from a state and `vn`: the source, dipole and external field at the centre.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Motion {
    /// `R'`.
    pub rdot: f64,
    /// Centre velocity `U` (positive up).
    pub u: f64,
    /// Source strength `q = R^2 R'`.
    pub q: f64,
    /// Axial dipole `D = (R^3/2)(u_e - U)`.
    pub d: f64,
    /// External potential at the centre.
    pub phi_e: f64,
    /// External axial velocity at the centre.
    pub u_e: f64,
}

/// The external field at the centre per unit source, unit dipole and the given `vn`, and the
/// panels' Neumann data of the unit source and dipole.
struct Response {
    k: [f64; 3],
    u: [f64; 3],
    sigma_q: Vec<f64>,
    sigma_d: Vec<f64>,
}

/// The spherical bubble model: immutable setup and the structure block.
#[derive(Debug, Clone)]
pub struct SphericalModel {
    params: FluidParams,
    nb: usize,
    rs: Vec<f64>,
    zs: Vec<f64>,
    interface: bool,
    /// The Green's function has the wall image (rigid wall, compliant patch).
    image: bool,
    panels: Vec<Panel>,
    quad: PanelQuadrature,
    /// `phi_S = B sigma` on the structure nodes, row-major.
    b: Vec<f64>,
    /// Node normals out of the fluid.
    normals: Vec<(f64, f64)>,
}

/// Dormand-Prince 5(4) tableau.
const C: [f64; 7] = [0.0, 0.2, 0.3, 0.8, 8.0 / 9.0, 1.0, 1.0];
const A: [[f64; 6]; 7] = [
    [0.0; 6],
    [0.2, 0.0, 0.0, 0.0, 0.0, 0.0],
    [3.0 / 40.0, 9.0 / 40.0, 0.0, 0.0, 0.0, 0.0],
    [44.0 / 45.0, -56.0 / 15.0, 32.0 / 9.0, 0.0, 0.0, 0.0],
    [
        19372.0 / 6561.0,
        -25360.0 / 2187.0,
        64448.0 / 6561.0,
        -212.0 / 729.0,
        0.0,
        0.0,
    ],
    [
        9017.0 / 3168.0,
        -355.0 / 33.0,
        46732.0 / 5247.0,
        49.0 / 176.0,
        -5103.0 / 18656.0,
        0.0,
    ],
    [
        35.0 / 384.0,
        0.0,
        500.0 / 1113.0,
        125.0 / 192.0,
        -2187.0 / 6784.0,
        11.0 / 84.0,
    ],
];
/// Fifth-order minus embedded fourth-order weights.
const E: [f64; 7] = [
    71.0 / 57600.0,
    0.0,
    -71.0 / 16695.0,
    71.0 / 1920.0,
    -17253.0 / 339200.0,
    22.0 / 525.0,
    -1.0 / 40.0,
];

/// Most integrator attempts of one call of [`SphericalModel::step`].
const MAX_ATTEMPTS: usize = 1_000_000;

impl SphericalModel {
    /// Validate the parameters, place the structure nodes as the BEM does and factor the
    /// structure-only block.
    pub fn new(params: FluidParams) -> Result<Self, FluidError> {
        params.validate()?;
        let nb = params.bubble_panels + 1;
        let (rs, zs, interface, image, _) = match params.boundary {
            // the wall is taken exactly by its image, whatever the BEM's wall model
            Boundary::RigidWall { .. } => (vec![], vec![], false, true, ()),
            b => {
                let (r, z, i, img, _) = structure_nodes(&b, params.r_max);
                (r, z, i, img, ())
            }
        };
        let quad = PanelQuadrature::new(params.quadrature_tol, 8, 2.0);
        let ns = rs.len();
        let panels = chain_panels(&rs, &zs);
        let (g, h) = structure_block(&rs, &zs, image, &quad);
        // (alpha + H) phi = G sigma, alpha from the rigid mode (both closures: 4 pi)
        let mut a = h.clone();
        for i in 0..ns {
            let row: f64 = h[i * ns..(i + 1) * ns].iter().sum();
            a[i * ns + i] += 4.0 * PI - row;
        }
        let mut piv = vec![0; ns];
        lu_factor(&mut a, ns, &mut piv).map_err(|_| FluidError::InvalidSurface {
            reason: SurfaceFailure::SingularMatrix,
            t: 0.0,
        })?;
        let mut b = vec![0.0; ns * ns];
        let mut col = vec![0.0; ns];
        for j in 0..ns {
            for i in 0..ns {
                col[i] = g[i * ns + j];
            }
            lu_solve(&a, ns, &piv, &mut col);
            for i in 0..ns {
                b[i * ns + j] = col[i];
            }
        }
        let normals = match params.boundary {
            Boundary::RigidSphere { radius, .. } | Boundary::CompliantSphere { radius, .. } => rs
                .iter()
                .zip(&zs)
                .map(|(&r, &z)| (-r / radius, -(z + radius) / radius))
                .collect(),
            _ => vec![(0.0, -1.0); ns],
        };
        Ok(SphericalModel {
            params,
            nb,
            rs,
            zs,
            interface,
            image,
            panels,
            quad,
            b,
            normals,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &FluidParams {
        &self.params
    }

    /// Number of interface nodes (0 for rigid boundaries and the free field).
    pub fn n_interface(&self) -> usize {
        if self.interface {
            self.rs.len()
        } else {
            0
        }
    }

    /// `(r, z)` of all structure nodes (the same placement as the BEM's).
    pub fn structure_nodes(&self) -> (&[f64], &[f64]) {
        (&self.rs, &self.zs)
    }

    /// The named end of `status` and its `end_state` code (the BEM's table).
    pub fn end_of(&self, status: Status) -> Option<(u8, &'static str)> {
        end_of(&self.params.boundary, status)
    }

    fn gravity(&self) -> f64 {
        self.params.gravity.unwrap_or(0.0)
    }

    /// `w(x)` with `phi_S(x) = w . sigma` at the axis point `(0, z)`: the representation
    /// formula `4 pi phi(x) = sum G_j sigma_j - sum H_j phi_j` with `phi = B sigma`.
    fn weights(&self, z: f64, w: &mut [f64]) {
        let ns = self.rs.len();
        let (mut gx, mut hx) = (vec![0.0; ns], vec![0.0; ns]);
        for (k, pan) in self.panels.iter().enumerate() {
            let c = self.quad.panel_on(pan, 0.0, z, self.image);
            gx[k] += c[0];
            gx[k + 1] += c[1];
            hx[k] += c[2];
            hx[k + 1] += c[3];
        }
        for j in 0..ns {
            let bh: f64 = (0..ns).map(|i| hx[i] * self.b[i * ns + j]).sum();
            w[j] = (gx[j] - bh) / (4.0 * PI);
        }
    }

    /// The external field at the centre height `z` per unit source, unit dipole and for `vn`.
    fn response(&self, z: f64, vn: &[f64]) -> Response {
        let ns = self.rs.len();
        let mut k = [0.0; 3];
        let mut u = [0.0; 3];
        if self.image {
            // mirror source -q at -z and dipole -D there (the wall z = 0)
            let h = z;
            k[0] -= 1.0 / (2.0 * h);
            k[1] -= 1.0 / (4.0 * h * h);
            u[0] += 1.0 / (4.0 * h * h);
            u[1] += 1.0 / (4.0 * h * h * h);
        }
        let (mut sigma_q, mut sigma_d) = (vec![0.0; ns], vec![0.0; ns]);
        if ns > 0 {
            if !self.image {
                for j in 0..ns {
                    let (dr, dz) = (self.rs[j], self.zs[j] - z);
                    let d2 = dr * dr + dz * dz;
                    let d = d2.sqrt();
                    let (nr, nz) = self.normals[j];
                    // grad(-1/|x - x_b|) and grad((z - z_b)/|x - x_b|^3)
                    let gq = (dr / (d2 * d), dz / (d2 * d));
                    let d5 = d2 * d2 * d;
                    let gd = (-3.0 * dz * dr / d5, 1.0 / (d2 * d) - 3.0 * dz * dz / d5);
                    sigma_q[j] = -(nr * gq.0 + nz * gq.1);
                    sigma_d[j] = -(nr * gd.0 + nz * gd.1);
                }
            }
            let delta = 1e-4 * z.abs().max(1e-3 * self.params.r_max);
            let (mut w0, mut wp, mut wm) = (vec![0.0; ns], vec![0.0; ns], vec![0.0; ns]);
            self.weights(z, &mut w0);
            self.weights(z + delta, &mut wp);
            self.weights(z - delta, &mut wm);
            let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
            let wd: Vec<f64> = wp
                .iter()
                .zip(&wm)
                .map(|(a, b)| (a - b) / (2.0 * delta))
                .collect();
            k[0] += dot(&w0, &sigma_q);
            k[1] += dot(&w0, &sigma_d);
            u[0] += dot(&wd, &sigma_q);
            u[1] += dot(&wd, &sigma_d);
            if self.interface {
                k[2] -= dot(&w0, vn);
                u[2] -= dot(&wd, vn);
            }
        }
        Response {
            k,
            u,
            sigma_q,
            sigma_d,
        }
    }

    fn motion_with(&self, y: &[f64; 4], resp: &Response) -> Motion {
        let [r, phi, _, j] = *y;
        let v = 4.0 / 3.0 * PI * r * r * r;
        let r3 = r * r * r;
        // -q/R + k_q q + k_D D = Phi - k_v ; R^3 u_q q + (1 + R^3 u_D) D = -R^3 (u_v + J/V)
        let (a11, a12, b1) = (resp.k[0] - 1.0 / r, resp.k[1], phi - resp.k[2]);
        let (a21, a22, b2) = (
            r3 * resp.u[0],
            1.0 + r3 * resp.u[1],
            -r3 * (resp.u[2] + j / v),
        );
        let det = a11 * a22 - a12 * a21;
        let q = (b1 * a22 - a12 * b2) / det;
        let d = (a11 * b2 - a21 * b1) / det;
        let phi_e = resp.k[0] * q + resp.k[1] * d + resp.k[2];
        let u_e = resp.u[0] * q + resp.u[1] * d + resp.u[2];
        Motion {
            rdot: q / (r * r),
            u: 2.0 * j / v + 3.0 * u_e,
            q,
            d,
            phi_e,
            u_e,
        }
    }

    /// The motion of the state `y` with the interface velocity `vn`.
    pub fn motion(&self, y: &[f64; 4], vn: &[f64]) -> Motion {
        self.motion_with(y, &self.response(y[2], vn))
    }

    /// `dy/dt` (eqs. S3-S6 of docs/SPHERICAL.md).
    fn rates(&self, y: &[f64; 4], v0: f64, vn: &[f64]) -> ([f64; 4], Motion) {
        let p = &self.params;
        let m = self.motion(y, vn);
        let [r, _, z, _] = *y;
        let v = 4.0 / 3.0 * PI * r * r * r;
        let g = self.gravity();
        let p_amb = p.p_inf - p.rho * g * (z - p.z0);
        let pg = p.gas.pressure(v, v0);
        let w = m.u - m.u_e;
        let dphi =
            0.5 * m.rdot * m.rdot + (p_amb - pg) / p.rho - 0.5 * m.u_e * m.u_e - 0.25 * w * w
                + m.u * m.u_e;
        let dj = v * g - 4.0 * PI * m.q * m.u_e;
        ([m.rdot, dphi, m.u, dj], m)
    }

    /// Potential at all structure nodes for the motion `m` (source, dipole, their images, and
    /// the panels' response `B sigma`).
    fn node_potential(&self, z: f64, m: &Motion, resp: &Response, vn: &[f64], out: &mut [f64]) {
        let ns = self.rs.len();
        let mut sigma = vec![0.0; ns];
        for j in 0..ns {
            sigma[j] = resp.sigma_q[j] * m.q + resp.sigma_d[j] * m.d;
            if self.interface {
                sigma[j] -= vn[j];
            }
        }
        for i in 0..ns {
            let (dr, dz) = (self.rs[i], self.zs[i] - z);
            let d = dr.hypot(dz);
            let mut phi_b = -m.q / d + m.d * dz / (d * d * d);
            if self.image {
                // the node is on z = 0: the image doubles the singular field
                phi_b *= 2.0;
            }
            let bs: f64 = (0..ns).map(|j| self.b[i * ns + j] * sigma[j]).sum();
            out[i] = phi_b + bs;
        }
    }

    /// Node potential of the state `y` with `vn`.
    fn phi_nodes(&self, y: &[f64; 4], vn: &[f64], out: &mut [f64]) {
        let resp = self.response(y[2], vn);
        let m = self.motion_with(y, &resp);
        self.node_potential(y[2], &m, &resp, vn, out);
    }

    /// `dphi/dt` at the structure nodes: central difference along `(dy/dt, dvn/dt)` over
    /// `+-eps`.
    fn phi_rate(&self, y: &[f64; 4], v0: f64, vn: &[f64], an: &[f64], eps: f64, out: &mut [f64]) {
        let ns = self.rs.len();
        let (f, _) = self.rates(y, v0, vn);
        let (mut plus, mut minus) = (vec![0.0; ns], vec![0.0; ns]);
        let shift = |s: f64| -> ([f64; 4], Vec<f64>) {
            let mut ys = *y;
            for k in 0..4 {
                ys[k] += s * f[k];
            }
            let v: Vec<f64> = vn.iter().zip(an).map(|(a, b)| a + s * b).collect();
            (ys, v)
        };
        let (yp, vp) = shift(eps);
        let (ym, vm) = shift(-eps);
        self.phi_nodes(&yp, &vp, &mut plus);
        self.phi_nodes(&ym, &vm, &mut minus);
        for i in 0..ns {
            out[i] = (plus[i] - minus[i]) / (2.0 * eps);
        }
    }

    /// The difference step of [`Self::phi_rate`]: small against the state's time scale.
    fn rate_eps(&self, y: &[f64; 4], m: &Motion, dt: f64) -> f64 {
        let tau = y[0] / (m.rdot.abs() + m.u.abs() + 1e-300);
        1e-4 * tau.min(dt).min(self.params.time_scale())
    }

    /// Initial state: sphere of radius `r0` at `z0`, the start potential of the BEM (`Phi =
    /// -R0 R0dot` of the free-field energy integral, or 0 at rest), no impulse; the interface
    /// pressure from the locally reacting condition `m a_n = rho phi_t` (`None`: rigid).
    pub fn initial_state(
        &self,
        interface_mass_per_area: Option<&[f64]>,
    ) -> Result<SphericalState, FluidError> {
        let p = &self.params;
        let nif = self.n_interface();
        let ns = self.rs.len();
        if let Some(m) = interface_mass_per_area {
            if m.len() != nif {
                return Err(FluidError::InvalidInput(format!(
                    "interface_mass_per_area has {} values, expected {nif}",
                    m.len()
                )));
            }
            if let Some(v) = m.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
                return Err(FluidError::InvalidInput(format!(
                    "interface mass per area {v}: must be finite and >= 0"
                )));
            }
        }
        let phi0 = match p.start {
            StartCondition::AtRest => 0.0,
            StartCondition::EnergyIntegral => {
                -p.r0 * p.gas.energy_start_speed(p.rho, p.p_inf, p.r0, p.r_max)
            }
        };
        let y = [p.r0, phi0, p.z0, 0.0];
        let v0 = 4.0 / 3.0 * PI * p.r0.powi(3);
        let vn = vec![0.0; nif];
        let mut st = SphericalState {
            t: 0.0,
            y,
            v0,
            steps: 0,
            dt_next: p.dt_min(),
            status: Status::Running,
            history: RunHistory::new(p.r0, 0.0),
            phi_struct: vec![0.0; ns],
            p_if: vec![p.p_inf; nif],
            vn: vn.clone(),
        };
        self.phi_nodes(&y, &vn, &mut st.phi_struct);
        st.dt_next = self.first_step(&y, v0, &vn);
        if nif > 0 {
            let (_, m) = self.rates(&y, v0, &vn);
            let eps = self.rate_eps(&y, &m, p.dt_max);
            let mut phit0 = vec![0.0; ns];
            self.phi_rate(&y, v0, &vn, &vn, eps, &mut phit0);
            // phi_t = phit0 + L a_n, a_n = rho phi_t / m, L = d phi_nodes / d vn (affine)
            let mut lmat = vec![0.0; ns * ns];
            let (mut base, mut col) = (vec![0.0; ns], vec![0.0; ns]);
            self.phi_nodes(&y, &vn, &mut base);
            let mut e = vec![0.0; ns];
            for j in 0..ns {
                e[j] = 1.0;
                self.phi_nodes(&y, &e, &mut col);
                e[j] = 0.0;
                for i in 0..ns {
                    lmat[i * ns + j] = col[i] - base[i];
                }
            }
            let beta: Vec<f64> = match interface_mass_per_area {
                None => vec![0.0; ns],
                Some(m) => m
                    .iter()
                    .map(|&mj| p.rho / mj.max(1e-12 * p.rho * p.r_max))
                    .collect(),
            };
            let mut sys = vec![0.0; ns * ns];
            for i in 0..ns {
                for j in 0..ns {
                    sys[i * ns + j] = f64::from(u8::from(i == j)) - lmat[i * ns + j] * beta[j];
                }
            }
            let mut piv = vec![0; ns];
            lu_factor(&mut sys, ns, &mut piv).map_err(|_| FluidError::InvalidSurface {
                reason: SurfaceFailure::SingularMatrix,
                t: 0.0,
            })?;
            lu_solve(&sys, ns, &piv, &mut phit0);
            for j in 0..nif {
                st.p_if[j] = p.p_inf - p.rho * phit0[j];
            }
        }
        Ok(st)
    }

    /// The first step: 1e-3 of the start's shortest time scale (`R/|R'|`, `sqrt(R/|R''|)`,
    /// `T0`); the error control takes over from there.
    fn first_step(&self, y: &[f64; 4], v0: f64, vn: &[f64]) -> f64 {
        let (f, m) = self.rates(y, v0, vn);
        let r = y[0];
        // dPhi/dt = -R R'' - R'^2 + (terms of the external field)
        let acc = ((f[1] + m.rdot * m.rdot) / r).abs();
        let tau = (r / (m.rdot.abs() + 1e-300))
            .min((r / (acc + 1e-300)).sqrt())
            .min(self.params.time_scale());
        (1e-3 * tau).clamp(self.params.dt_min(), self.params.dt_max)
    }

    /// The step the integrator proposes, within `[dt_min, dt_max]`.
    pub fn dt_next(&self, s: &SphericalState) -> f64 {
        s.dt_next.clamp(self.params.dt_min(), self.params.dt_max)
    }

    fn scales(&self) -> [f64; 4] {
        let p = &self.params;
        let c = (p.pressure_scale() / p.rho).sqrt();
        let l = p.r_max;
        [l, l * c, l, l.powi(4) * c]
    }

    /// The event functions at `y`: `R'` (a minimum where it turns positive), `R - r_eq_end
    /// r_max` and the gap to the boundary `z_b - R` (walls and spheres alike: their nearest
    /// point is at z = 0 on the axis).
    fn events(&self, y: &[f64; 4], m: &Motion) -> [f64; 3] {
        let gap = match self.params.boundary {
            Boundary::FreeField => f64::INFINITY,
            _ => y[2] - y[0],
        };
        [m.rdot, y[0] - self.params.r_eq_end * self.params.r_max, gap]
    }

    /// Advance by `dt` with `vn(t') = vn + slope (t' - t)`; ends at the first volume minimum, at
    /// `R < r_eq_end r_max` or at contact, located within the step (the state is then at that
    /// time).
    pub fn step(
        &self,
        s: &mut SphericalState,
        dt: f64,
        vn: &[f64],
        slope: &[f64],
    ) -> Result<(), FluidError> {
        match s.status {
            Status::Running => {}
            Status::Failed(r) => return Err(FluidError::Terminated(r.name())),
            ended => {
                let name = self.end_of(ended).map_or("ended", |(_, n)| n);
                return Err(FluidError::Terminated(name));
            }
        }
        let nif = self.n_interface();
        if vn.len() != nif || slope.len() != nif {
            return Err(FluidError::InvalidInput(format!(
                "vn has {} values and its slope {}, expected {nif}",
                vn.len(),
                slope.len()
            )));
        }
        if !(dt.is_finite() && dt > 0.0) {
            return Err(FluidError::InvalidInput(format!(
                "step {dt}: must be > 0 and finite"
            )));
        }
        if vn.iter().chain(slope).any(|v| !v.is_finite()) {
            return Err(FluidError::InvalidInput("non-finite vn".into()));
        }
        let p = &self.params;
        let (t0, t_end) = (s.t, s.t + dt);
        // the structure's acceleration over the step for the pressure: from the velocity the
        // state last saw, so that a held input's jump at t0 acts as in the BEM's Eq. 18
        // (over the whole step asked for, also when an event ends it early: an event right after
        // a held input's jump must not divide the jump by a sliver)
        let accel: Vec<f64> = vn
            .iter()
            .zip(slope)
            .zip(&s.vn)
            .map(|((v, sl), a)| (v + sl * dt - a) / dt)
            .collect();
        let vn_at = |t: f64| -> Vec<f64> {
            vn.iter()
                .zip(slope)
                .map(|(a, b)| a + b * (t - t0))
                .collect()
        };
        let tol = p.ode_tol;
        let sc = self.scales();
        let (mut t, mut y) = (s.t, s.y);
        let (mut f, m0) = self.rates(&y, s.v0, &vn_at(t));
        let mut ev = self.events(&y, &m0);
        // a held input's jump at t0 changes R' at once: a minimum passed in that jump (R' < 0
        // with the velocity the state last saw, >= 0 with the new one) is found in the first step
        let before = self.events(&y, &self.motion(&y, &s.vn))[0];
        if before < 0.0 && ev[0] >= 0.0 {
            ev[0] = before;
        }
        let mut h = s.dt_next.min(p.dt_max);
        let mut h_taken = h;
        let mut attempts = 0;
        while t < t_end {
            attempts += 1;
            if attempts > MAX_ATTEMPTS {
                return Err(FluidError::InvalidSurface {
                    reason: SurfaceFailure::NonFinite,
                    t,
                });
            }
            // the last attempt lands on t_end (a host that follows dt_next asks for one step)
            let last = t + h * (1.0 + 1e-12) >= t_end;
            let hh = if last { t_end - t } else { h };
            let mut k = [[0.0; 4]; 7];
            k[0] = f;
            let mut ok = true;
            for st in 1..7 {
                let mut ys = y;
                for (j, kj) in k.iter().enumerate().take(st) {
                    for c in 0..4 {
                        ys[c] += hh * A[st][j] * kj[c];
                    }
                }
                if ys[0] <= 0.0 || ys.iter().any(|v| !v.is_finite()) {
                    ok = false;
                    break;
                }
                k[st] = self.rates(&ys, s.v0, &vn_at(t + C[st] * hh)).0;
            }
            let mut y1 = y;
            let mut err2 = 0.0;
            if ok {
                for c in 0..4 {
                    let mut inc = 0.0;
                    let mut e = 0.0;
                    for st in 0..7 {
                        let b = if st < 6 { A[6][st] } else { 0.0 };
                        inc += b * k[st][c];
                        e += E[st] * k[st][c];
                    }
                    y1[c] += hh * inc;
                    let scale = tol * (sc[c] + y[c].abs().max(y1[c].abs()));
                    err2 += (hh * e / scale).powi(2);
                }
                ok = y1[0] > 0.0 && y1.iter().all(|v| v.is_finite());
            }
            let err = if ok {
                (err2 / 4.0).sqrt()
            } else {
                f64::INFINITY
            };
            if err.is_nan() || err > 1.0 {
                h = hh
                    * if err.is_finite() {
                        (0.9 * err.powf(-0.2)).clamp(0.2, 1.0)
                    } else {
                        0.25
                    };
                if h < 1e-14 * (t.abs() + p.time_scale()) {
                    return Err(FluidError::InvalidSurface {
                        reason: SurfaceFailure::NonFinite,
                        t,
                    });
                }
                continue;
            }
            let t1 = if last { t_end } else { t + hh };
            let (f1, m1) = self.rates(&y1, s.v0, &vn_at(t1));
            let ev1 = self.events(&y1, &m1);
            s.steps += 1;
            h_taken = hh;
            // the limited step rule's growth bound (as the BEM's): an explicit coupling with a
            // light structure is unstable after a few fivefold steps (membrane_dz, docs/SPHERICAL.md)
            let most = if p.step_limits { DT_GROWTH } else { 5.0 };
            let growth = if err > 0.0 {
                (0.9 * err.powf(-0.2)).clamp(0.2, most)
            } else {
                most
            };
            // a step shortened to land on t_end says nothing against the longer one
            let h_prop = (hh * growth).max(if last { h.min(hh * most) } else { 0.0 });
            let h_prop = h_prop.min(p.dt_max);
            // events: a volume minimum (R' from < 0 to >= 0), R below r_eq_end r_max, contact
            let which = if ev[0] < 0.0 && ev1[0] >= 0.0 {
                Some((0, Status::MinimumVolume))
            } else if p.r_eq_end > 0.0 && ev1[1] < 0.0 {
                Some((1, Status::MinimumVolume))
            } else if ev1[2] <= 0.0 {
                Some((2, Status::Contact))
            } else {
                None
            };
            // the root of event e in (t, t1) on the Hermite interpolant, by bisection
            let locate = |e: usize| -> (f64, [f64; 4]) {
                let herm = |tt: f64| hermite(t, t1, &y, &f, &y1, &f1, tt);
                let (mut lo, mut hi) = (t, t1);
                let g_lo = ev[e];
                for _ in 0..200 {
                    let mid = 0.5 * (lo + hi);
                    if mid <= lo || mid >= hi {
                        break;
                    }
                    let ym = herm(mid);
                    let gm = self.events(&ym, &self.motion(&ym, &vn_at(mid)))[e];
                    if (gm < 0.0) == (g_lo < 0.0) && (e != 2 || gm > 0.0) {
                        lo = mid;
                    } else {
                        hi = mid;
                    }
                }
                (hi, herm(hi))
            };
            if ev[0] > 0.0 && ev1[0] <= 0.0 {
                // a maximum of R: recorded where it is, not at the step's end
                let (tm, ym) = locate(0);
                s.history.record_r_eq(ym[0], tm);
            }
            if let Some((e, status)) = which {
                let (hi, ye) = locate(e);
                s.t = hi;
                s.y = ye;
                s.status = status;
                s.history.collapse = Some(Collapse {
                    t_c: hi,
                    z_c: ye[2],
                    jet: JetDirection::None,
                    projected: false,
                });
                s.history.record_r_eq(ye[0], hi);
                s.dt_next = h_prop;
                self.finish(s, &vn_at(hi), &accel, h_taken);
                return Ok(());
            }
            t = t1;
            y = y1;
            f = f1;
            ev = ev1;
            s.history.record_r_eq(y[0], t);
            h = h_prop;
            s.dt_next = h_prop;
        }
        s.t = t_end;
        s.y = y;
        self.finish(s, &vn_at(t_end), &accel, h_taken);
        Ok(())
    }

    /// The node potential and interface pressure at the state's end (`an`: the structure's
    /// acceleration).
    fn finish(&self, s: &mut SphericalState, vn: &[f64], an: &[f64], dt: f64) {
        s.vn.copy_from_slice(vn);
        self.phi_nodes(&s.y, vn, &mut s.phi_struct);
        let nif = self.n_interface();
        if nif > 0 {
            let (_, m) = self.rates(&s.y, s.v0, vn);
            let eps = self.rate_eps(&s.y, &m, dt);
            let mut rate = vec![0.0; self.rs.len()];
            self.phi_rate(&s.y, s.v0, vn, an, eps, &mut rate);
            for j in 0..nif {
                s.p_if[j] = self.params.p_inf - self.params.rho * rate[j];
            }
        }
    }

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

/// Cubic Hermite interpolation of `y` between `(ta, ya, fa)` and `(tb, yb, fb)`.
fn hermite(
    ta: f64,
    tb: f64,
    ya: &[f64; 4],
    fa: &[f64; 4],
    yb: &[f64; 4],
    fb: &[f64; 4],
    t: f64,
) -> [f64; 4] {
    let h = tb - ta;
    let s = (t - ta) / h;
    let (h00, h10) = ((1.0 + 2.0 * s) * (1.0 - s).powi(2), s * (1.0 - s).powi(2));
    let (h01, h11) = (s * s * (3.0 - 2.0 * s), s * s * (s - 1.0));
    let mut out = [0.0; 4];
    for c in 0..4 {
        out[c] = h00 * ya[c] + h10 * h * fa[c] + h01 * yb[c] + h11 * h * fb[c];
    }
    out
}
