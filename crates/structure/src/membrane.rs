//! Spring-backed membrane of Duncan & Zhang (report section "Model descriptions"):
//! `m w'' + K w - T (1/r) (r w')' = -(P - P_inf)` on `r < R_m`, `w(R_m) = 0`, `w` positive upward
//! (into the fluid, the same sign as `vn`, `un`).
//!
//! Finite differences on the interface nodes `r_i = i h`, `h = R_m / n`, `i = 0..=n` (node n fixed).
//! Each equation is multiplied by its per-radian cell area `a_0 = h^2 / 8`, `a_i = r_i h`, which makes
//! the system symmetric (a finite-volume form) and gives per-radian energies comparable to the FE
//! model; on the axis this reproduces the symmetric stencil `(1/r)(r w')' -> 4 (w_1 - w_0) / h^2`.
//! The preload is zero by construction (the equation is written for `P - P_inf`).

use crate::error::{invalid, StructureError};
use crate::fe::{check_finite, check_len};
use crate::newmark::{Integrator, IntegratorParams, IntegratorStats};
use crate::skyline::Skyline;
use crate::{StructureSolver, StructureState};

/// Parameters of [`MembraneModel`]. Defaults: the `membrane_dz` scene (M* = K* = 2, T* = 0,
/// R_m = 2.5, 20 intervals), Newmark average acceleration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MembraneParams {
    /// Membrane radius R_m (> 0), default 2.5.
    pub radius: f64,
    /// Number of intervals n (>= 1); the interface has n + 1 nodes. Default 20.
    pub n: usize,
    /// Mass per area m (> 0), default 2.
    pub mass_per_area: f64,
    /// Spring constant per area K (>= 0), default 2.
    pub stiffness_per_area: f64,
    /// Tension per length T (>= 0), default 0.
    pub tension: f64,
    /// Time integrator.
    pub integrator: IntegratorParams,
}

impl Default for MembraneParams {
    fn default() -> Self {
        Self {
            radius: 2.5,
            n: 20,
            mass_per_area: 2.0,
            stiffness_per_area: 2.0,
            tension: 0.0,
            integrator: IntegratorParams::default(),
        }
    }
}

/// The finite-difference spring-backed membrane.
#[derive(Debug, Clone)]
pub struct MembraneModel {
    params: MembraneParams,
    r: Vec<f64>,
    z: Vec<f64>,
    area: Vec<f64>,
    integ: Integrator,
    p_inf: f64,
    f0: Vec<f64>,
    f1: Vec<f64>,
}

impl MembraneParams {
    /// Check every field (the integrator's coefficients included); the error names the field.
    pub fn validate(&self) -> Result<(), StructureError> {
        let p = self;
        if !(p.radius.is_finite() && p.radius > 0.0) {
            return Err(invalid("radius", p.radius, "> 0 and finite"));
        }
        if p.n == 0 {
            return Err(invalid("n", 0.0, ">= 1"));
        }
        if !(p.mass_per_area.is_finite() && p.mass_per_area > 0.0) {
            return Err(invalid("mass_per_area", p.mass_per_area, "> 0 and finite"));
        }
        if !(p.stiffness_per_area.is_finite() && p.stiffness_per_area >= 0.0) {
            return Err(invalid(
                "stiffness_per_area",
                p.stiffness_per_area,
                ">= 0 and finite",
            ));
        }
        if !(p.tension.is_finite() && p.tension >= 0.0) {
            return Err(invalid("tension", p.tension, ">= 0 and finite"));
        }
        p.integrator.coefficients()?;
        Ok(())
    }
}

impl MembraneModel {
    /// Build and validate.
    pub fn new(params: MembraneParams) -> Result<Self, StructureError> {
        params.validate()?;
        let p = params;
        let n = p.n;
        let h = p.radius / n as f64;
        let r: Vec<f64> = (0..=n).map(|i| h * i as f64).collect();
        let area: Vec<f64> = (0..n)
            .map(|i| if i == 0 { h * h / 8.0 } else { r[i] * h })
            .collect();
        let pattern = (0..n).flat_map(|i| [(i, i), (i, (i + 1).min(n - 1))]);
        let mut k = Skyline::from_pattern(n, pattern);
        let mut m = k.clone();
        for i in 0..n {
            m.add(i, i, p.mass_per_area * area[i]);
            k.add(i, i, p.stiffness_per_area * area[i]);
            // tension between i and i+1: c (w_{i+1} - w_i)^2 / 2, c = T r_{i+1/2} / h
            let c = p.tension * (i as f64 + 0.5);
            k.add(i, i, c);
            if i + 1 < n {
                k.add(i + 1, i + 1, c);
                k.add(i, i + 1, -c);
            }
        }
        let integ = Integrator::new(k, m, &p.integrator)?;
        Ok(Self {
            params: p,
            z: vec![0.0; n + 1],
            r,
            area,
            integ,
            p_inf: 0.0,
            f0: vec![0.0; n],
            f1: vec![0.0; n],
        })
    }

    /// Parameters.
    pub fn params(&self) -> &MembraneParams {
        &self.params
    }

    /// Integrator counters.
    pub fn integrator_stats(&self) -> IntegratorStats {
        self.integ.stats()
    }

    /// Static deflection `w` (nodes 0..n-1) under absolute pressures `p` at the n + 1 interface
    /// nodes, relative to the preload: `K w = -(p - p_inf) a`. Needs K > 0 or T > 0.
    pub fn static_response(&self, p: &[f64]) -> Result<Vec<f64>, StructureError> {
        check_len("p", p.len(), self.r.len())?;
        let mut f = vec![0.0; self.params.n];
        Self::load(&self.area, self.p_inf, p, &mut f);
        let mut k = self.integ.k().clone();
        k.factor_ldlt(true, "membrane static stiffness")?;
        k.solve_in_place(&mut f);
        Ok(f)
    }

    fn load(area: &[f64], p_inf: f64, p: &[f64], out: &mut [f64]) {
        for i in 0..out.len() {
            out[i] = -(p[i] - p_inf) * area[i];
        }
    }
}

impl StructureSolver for MembraneModel {
    fn n_interface(&self) -> usize {
        self.r.len()
    }

    fn interface_nodes(&self) -> (&[f64], &[f64]) {
        (&self.r, &self.z)
    }

    fn interface_mass_per_area(&self) -> Vec<f64> {
        vec![self.params.mass_per_area; self.r.len()]
    }

    /// The membrane equation is written for `P - P_inf`, so the preloaded state is `w = 0`.
    fn initial_state(&mut self, p_inf: f64) -> Result<StructureState, StructureError> {
        if !p_inf.is_finite() {
            return Err(invalid("p_inf", p_inf, "finite"));
        }
        self.p_inf = p_inf;
        let n = self.params.n;
        Ok(StructureState {
            t: 0.0,
            u: vec![0.0; n],
            v: vec![0.0; n],
            a: vec![0.0; n],
        })
    }

    fn step(
        &mut self,
        state: &mut StructureState,
        dt: f64,
        p_start: &[f64],
        p_end: &[f64],
    ) -> Result<(), StructureError> {
        let nw = self.r.len();
        let n = self.params.n;
        check_len("p_start", p_start.len(), nw)?;
        check_len("p_end", p_end.len(), nw)?;
        check_len("state.u", state.u.len(), n)?;
        check_len("state.v", state.v.len(), n)?;
        check_len("state.a", state.a.len(), n)?;
        check_finite("p_start", p_start)?;
        check_finite("p_end", p_end)?;
        Self::load(&self.area, self.p_inf, p_start, &mut self.f0);
        Self::load(&self.area, self.p_inf, p_end, &mut self.f1);
        self.integ.step(
            &mut state.u,
            &mut state.v,
            &mut state.a,
            &self.f0,
            &self.f1,
            dt,
        )?;
        state.t += dt;
        Ok(())
    }

    fn velocity_response(
        &mut self,
        dt: f64,
        dp_end: &[f64],
        out: &mut [f64],
    ) -> Result<(), StructureError> {
        check_len("dp_end", dp_end.len(), self.r.len())?;
        check_finite("dp_end", dp_end)?;
        let n = self.params.n;
        // the load's linear part: -dp area
        let mut df: Vec<f64> = (0..n).map(|i| -dp_end[i] * self.area[i]).collect();
        self.integ.velocity_response(dt, &mut df)?;
        out[..n].copy_from_slice(&df);
        out[n] = 0.0;
        Ok(())
    }

    fn normal_velocity(&self, state: &StructureState, out: &mut [f64]) {
        out[..self.params.n].copy_from_slice(&state.v);
        out[self.params.n] = 0.0;
    }

    fn normal_displacement(&self, state: &StructureState, out: &mut [f64]) {
        out[..self.params.n].copy_from_slice(&state.u);
        out[self.params.n] = 0.0;
    }

    /// Per radian (cell-area weighted): `(w^T K w / 2, w'^T M w' / 2)`.
    fn energies(&self, state: &StructureState) -> (f64, f64) {
        (
            0.5 * self.integ.k().quad_form(&state.u),
            0.5 * self.integ.m().quad_form(&state.v),
        )
    }

    fn dt_next(&self, _state: &StructureState) -> Option<f64> {
        None
    }
}
