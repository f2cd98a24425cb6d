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
//! in step.rs (four unknowns and an input that varies inside the step; the events are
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
    structure_nodes, Boundary, BubbleEnd, Collapse, Diagnostics, FluidParams, JetDirection,
    RunHistory, StartCondition, Status, DT_GROWTH,
};
use std::cell::RefCell;
use std::f64::consts::PI;
use std::sync::Arc;

mod jacobian;
mod outputs;
mod step;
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
    /// The length of the last call of [`SphericalModel::step`] (the interval over which the
    /// pressure spreads the input's change; 0 before the first step).
    pub dt_last: f64,
    /// The integrator's last step within it (it sets the pressure's difference step).
    pub h_last: f64,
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
/// height's [`Geometry`].
struct Response {
    k: [f64; 3],
    u: [f64; 3],
    geo: Arc<Geometry>,
}

/// What the external field at a centre height `z` needs that does not depend on `vn`: the
/// weights `w(z)` ([`SphericalModel::weights`]) and their derivative in `z`, the panels'
/// Neumann data of the unit source and dipole, and the field per unit source and dipole
/// (`k[0..2]`, `u[0..2]` of [`Response`]).
#[derive(Debug)]
struct Geometry {
    z: f64,
    k: [f64; 2],
    u: [f64; 2],
    w0: Vec<f64>,
    wd: Vec<f64>,
    sigma_q: Vec<f64>,
    sigma_d: Vec<f64>,
}

/// Heights whose [`Geometry`] is kept: a step asks for the same height several times (its start
/// for the rates and the event check, its end for the rates, the node potential, the pressure's
/// difference quotient and the outputs), the last step's end and difference heights among them.
const GEOMETRY_CACHE: usize = 4;

thread_local! {
    static GEOMETRIES: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// Debug counter: how many centre-height geometries (three rows of panel integrals each) the
/// spherical models of this thread have computed (a test bounds them per step).
pub fn geometry_evaluations() -> usize {
    GEOMETRIES.with(std::cell::Cell::get)
}

/// The last [`GEOMETRY_CACHE`] geometries, most recent first. A geometry is a function of the
/// height alone (to the bit), so a reused one gives the results of a recomputed one exactly.
#[derive(Debug, Default)]
struct GeometryCache(RefCell<Vec<Arc<Geometry>>>);

impl Clone for GeometryCache {
    fn clone(&self) -> Self {
        GeometryCache(RefCell::new(self.0.borrow().clone()))
    }
}

/// `a . b`, summed in order.
fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>()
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
    /// The geometries of the last heights asked for.
    cache: GeometryCache,
}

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
            cache: GeometryCache::default(),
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

    /// The named end of `status` (as the BEM's [`FluidModel::end_of`](crate::FluidModel::end_of)).
    pub fn end_of(&self, status: Status) -> Option<BubbleEnd> {
        BubbleEnd::of(&self.params.boundary, status)
    }

    fn gravity(&self) -> f64 {
        self.params.gravity.unwrap_or(0.0)
    }

    /// `w(x)` with `phi_S(x) = w . sigma` at the axis point `(0, z)`: the representation
    /// formula `4 pi phi(x) = sum G_j sigma_j - sum H_j phi_j` with `phi = B sigma` (`gx`, `hx`:
    /// room for the row of `G` and `H`). The model takes them with their derivative,
    /// [`Self::weights_and_derivative`]; this is their definition for the tests.
    #[cfg(test)]
    fn weights(&self, z: f64, w: &mut [f64], gx: &mut [f64], hx: &mut [f64]) {
        let ns = self.rs.len();
        gx.fill(0.0);
        hx.fill(0.0);
        // the elementary kernel of the axis, the regular points batched across panels
        self.quad
            .add_chain_on_axis(&self.panels, z, self.image, (gx, hx));
        // (B^T hx)_j row by row of B: the terms of each j in the order of i, from -0.0 as a
        // sum over i would (the same bits), along rows of B (contiguous, vectorised)
        w.fill(-0.0);
        for (i, &h) in hx.iter().enumerate() {
            for (wj, bij) in w.iter_mut().zip(&self.b[i * ns..(i + 1) * ns]) {
                *wj += h * bij;
            }
        }
        for (wj, g) in w.iter_mut().zip(gx.iter()) {
            *wj = (g - *wj) / (4.0 * PI);
        }
    }

    /// [`Self::weights`] and their derivative in `z`, `wd = dw/dz`, in one pass over the panels
    /// (the kernel's axial derivative; near panels by the difference of their integrals over
    /// `z +- delta`). `w` is that of [`Self::weights`] to the bit.
    fn weights_and_derivative(
        &self,
        z: f64,
        delta: f64,
        (w, wd): (&mut [f64], &mut [f64]),
        (gx, hx): (&mut [f64], &mut [f64]),
        (dgx, dhx): (&mut [f64], &mut [f64]),
    ) {
        let ns = self.rs.len();
        for row in [&mut *gx, &mut *hx, &mut *dgx, &mut *dhx] {
            row.fill(0.0);
        }
        self.quad.add_chain_on_axis_with_derivative(
            &self.panels,
            z,
            self.image,
            delta,
            (gx, hx),
            (dgx, dhx),
        );
        // (B^T hx)_j and (B^T dhx)_j row by row of B, as in `weights`
        w.fill(-0.0);
        wd.fill(-0.0);
        for i in 0..ns {
            let (h, dh) = (hx[i], dhx[i]);
            let row = &self.b[i * ns..(i + 1) * ns];
            for ((wj, dj), bij) in w.iter_mut().zip(wd.iter_mut()).zip(row) {
                *wj += h * bij;
                *dj += dh * bij;
            }
        }
        for (wj, g) in w.iter_mut().zip(gx.iter()) {
            *wj = (g - *wj) / (4.0 * PI);
        }
        for (dj, g) in wd.iter_mut().zip(dgx.iter()) {
            *dj = (g - *dj) / (4.0 * PI);
        }
    }

    /// The geometry of the centre height `z`, from the cache when `z` was asked for lately.
    fn geometry(&self, z: f64) -> Arc<Geometry> {
        if let Some(g) = self
            .cache
            .0
            .borrow()
            .iter()
            .find(|g| g.z.to_bits() == z.to_bits())
        {
            return g.clone();
        }
        let g = Arc::new(self.compute_geometry(z));
        let mut c = self.cache.0.borrow_mut();
        c.insert(0, g.clone());
        c.truncate(GEOMETRY_CACHE);
        g
    }

    fn compute_geometry(&self, z: f64) -> Geometry {
        GEOMETRIES.with(|c| c.set(c.get() + 1));
        let ns = self.rs.len();
        let mut k = [0.0; 2];
        let mut u = [0.0; 2];
        if self.image {
            // mirror source -q at -z and dipole -D there (the wall z = 0)
            let h = z;
            k[0] -= 1.0 / (2.0 * h);
            k[1] -= 1.0 / (4.0 * h * h);
            u[0] += 1.0 / (4.0 * h * h);
            u[1] += 1.0 / (4.0 * h * h * h);
        }
        let (mut sigma_q, mut sigma_d) = (vec![0.0; ns], vec![0.0; ns]);
        let (mut w0, mut wd) = (vec![0.0; ns], vec![0.0; ns]);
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
            // the difference step of the near panels' derivative
            let delta = 1e-4 * z.abs().max(1e-3 * self.params.r_max);
            let (mut gx, mut hx) = (vec![0.0; ns], vec![0.0; ns]);
            let (mut dgx, mut dhx) = (vec![0.0; ns], vec![0.0; ns]);
            self.weights_and_derivative(
                z,
                delta,
                (&mut w0, &mut wd),
                (&mut gx, &mut hx),
                (&mut dgx, &mut dhx),
            );
            k[0] += dot(&w0, &sigma_q);
            k[1] += dot(&w0, &sigma_d);
            u[0] += dot(&wd, &sigma_q);
            u[1] += dot(&wd, &sigma_d);
        }
        Geometry {
            z,
            k,
            u,
            w0,
            wd,
            sigma_q,
            sigma_d,
        }
    }

    /// The external field at the centre height `z` per unit source, unit dipole and for `vn`.
    fn response(&self, z: f64, vn: &[f64]) -> Response {
        let geo = self.geometry(z);
        let k = [geo.k[0], geo.k[1], 0.0];
        let u = [geo.u[0], geo.u[1], 0.0];
        let mut resp = Response { k, u, geo };
        if self.interface && !self.rs.is_empty() {
            resp.k[2] -= dot(&resp.geo.w0, vn);
            resp.u[2] -= dot(&resp.geo.wd, vn);
        }
        resp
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
            sigma[j] = resp.geo.sigma_q[j] * m.q + resp.geo.sigma_d[j] * m.d;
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
            dt_last: 0.0,
            h_last: 0.0,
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
}
