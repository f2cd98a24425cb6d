//! The 1-D elastic tube of the preCICE tutorials (`elastic-tube-1d`), split into a fluid and a
//! solid participant.
//!
//! # Sources
//! Everything below is transcribed from the repository `precice/tutorials`, folder
//! `elastic-tube-1d/`:
//! - `fluid-python/FluidSolver.py`: the constants r0 = 1/sqrt(pi), a0 = pi r0^2, E = 10000,
//!   u0 = 10, ampl = 3, frequency = 10, t_shift = 0, p0 = 0, L = 10, N = 100, kappa = 100,
//!   dx = L/kappa; the inflow velocity u0 + ampl sin(frequency (t + t_shift) pi) evaluated at the
//!   end of the window (`velocity_in(t + precice_dt)`); the initial state (pressure p0, area a0,
//!   velocity "such that mass conservation is fulfilled": u_in(0) a(0)/a(x)); N + 1 nodes at
//!   x_i = i L/N (`np.linspace(0, L, N + 1)`); the time-window size 0.01.
//! - `fluid-python/thetaScheme.py` (`perform_partitioned_theta_scheme_step`, called through
//!   `perform_partitioned_implicit_euler_step`, i.e. theta = 1 and the new cross section in every
//!   term) and `fluid-cpp/src/FluidComputeSolution.cpp` (the same scheme in C++): the residuals
//!   and the Newton Jacobian, written out below, with c_mk^2 = E/2 sqrt(pi) and the
//!   pressure-stabilisation intensity alpha = 0 (its formula is commented out in both files).
//! - `solid-python/SolidSolver.py`: the tube law a = a0 (p0 - 2 c_mk^2)^2 / (p - 2 c_mk^2)^2 with
//!   c_mk = sqrt(E / 2 / r0) (the same c_mk^2 as the fluid's, since 1/r0 = sqrt(pi)).
//! - `precice-config.xml`: serial-implicit coupling, fluid first, time window 0.01, max-time 1.0
//!   (100 windows), IQN-ILS on the cross section, relative convergence 1e-5 on both fields.
//!
//! # Discretisation (fluid, implicit Euler, density 1)
//! Unknowns v_i, p_i at the N + 1 nodes, cross sections a_i (new, the input) and a_i^o, v_i^o,
//! p_i^o (at the start of the window); tau is the window size. For i = 1 .. N-1:
//! ```text
//! momentum:   (v°_i a°_i - v_i a_i) dx/tau
//!   + 1/4 (-a_{i+1} v_i v_{i+1} - a_i v_i v_{i+1})
//!   + 1/4 (-a_{i+1} v_i^2 - a_i v_i^2 + a_i v_{i-1} v_i + a_{i-1} v_{i-1} v_i)
//!   + 1/4 (+a_{i-1} v_{i-1}^2 + a_i v_{i-1}^2)
//!   + 1/4 (a_{i-1} p_{i-1} + a_i p_{i-1} - a_{i-1} p_i + a_{i+1} p_i - a_i p_{i+1} - a_{i+1} p_{i+1}) = 0
//! continuity: (a°_i - a_i) dx/tau
//!   + 1/4 (a_{i-1} v_{i-1} + a_i v_{i-1} + a_{i-1} v_i - a_{i+1} v_i - a_i v_{i+1} - a_{i+1} v_{i+1})
//!   + alpha (p_{i-1} - 2 p_i + p_{i+1}) = 0
//! ```
//! Boundaries: v_0 = u_in(t + tau); p_0 - 2 p_1 + p_2 = 0 (linear extrapolation);
//! v_N - 2 v_{N-1} + v_{N-2} = 0; non-reflecting outlet
//! p_N = 2 (c_mk^2 - (sqrt(c_mk^2 - p°_N/2) - (v_N - v°_N)/4)^2).
//! The nonlinear system is solved by Newton's method with the exact Jacobian, stopping like the
//! Python solver when ||residual|| / ||(p, v)|| < tol after at least one update (the Python
//! solver uses tol = 1e-10 and at most 1000 iterations, the C++ one 1e-15 and 50; here tol is
//! the parameter `newton_tol`, default 1e-12, at most 100 iterations). The linear systems are
//! banded once the unknowns are interleaved (v_0, p_0, v_1, p_1, ...): bandwidth 4 + 4, solved by
//! banded Gaussian elimination with partial pivoting (the continuity rows have no diagonal entry
//! when alpha = 0, so pivoting is needed).
//!
//! # Deviations, and why
//! - dx = L/N (the tutorial writes L/kappa with kappa = 100 = N; the grid itself is L/N).
//! - c_mk^2 = E/(2 r0) on both sides (the fluid's hard-coded sqrt(pi) is 1/r0 for the tutorial's
//!   r0), so that a changed r0 keeps fluid and solid consistent.
//! - The fluid's old cross section a° is the input it used in its last completed step. In a
//!   converged implicit coupling that is the converged area of the previous window, exactly as in
//!   the tutorial; in an explicit scheme it is the lagged area of the previous step (the tutorial
//!   re-reads the newest area after `advance` and uses it for both a° and a, so its continuity
//!   term vanishes in explicit runs).
//!
//! # Split
//! Participant A = fluid ([`TubeFluid`], `tube_fluid`): inputs `x[1..=N+1]` = cross sections at
//! the nodes, outputs `y[1..=N+1]` = pressures (and `v[1..=N+1]` = velocities, for recording).
//! Participant B = solid ([`TubeSolid`], `tube_solid`): inputs `y[1..=N+1]` = pressures, outputs
//! `x[1..=N+1]` = the tube law of the current inputs (direct feedthrough; the solid has no
//! dynamics). N = [`N_CELLS`] = 100, so both arrays have 101 entries. Neither interpolates inputs.
//! [`monolithic`] solves fluid and tube law together per window (a joint Newton: a = a(p)
//! substituted, the chain rule in the Jacobian), the converged reference of partitioned runs.

use crate::{finite, positive};
use fmi2_slave::bytes::{Reader, Writer};
use fmi2_slave::{
    array_index, DefaultExperiment, InstantiateContext, Log, LogLevel, Model, ModelDescription,
    ModelError, StepOutcome, Value, ValueRef, VarType, Variability, Variable,
};
use std::f64::consts::PI;
use std::path::Path;

/// Number of cells of the tutorial (the FMUs have N + 1 = 101 interface nodes).
pub const N_CELLS: usize = 100;

/// Value references (shared by fluid and solid where the meaning is the same).
pub mod vr {
    pub const E: u32 = 1;
    pub const L: u32 = 2;
    pub const R0: u32 = 3;
    pub const U0: u32 = 4;
    pub const AMPL: u32 = 5;
    pub const FREQUENCY: u32 = 6;
    pub const T_SHIFT: u32 = 7;
    pub const P0: u32 = 8;
    pub const ALPHA: u32 = 9;
    pub const NEWTON_TOL: u32 = 10;
    /// `x[1..=N+1]`: cross sections (fluid input, solid output).
    pub const X: u32 = 1000;
    /// `y[1..=N+1]`: pressures (fluid output, solid input).
    pub const Y: u32 = 2000;
    /// `v[1..=N+1]`: velocities (fluid output).
    pub const V: u32 = 3000;
}

/// Parameters of the tube (tutorial values by default, see the module doc).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TubeParams {
    /// Number of cells N (N + 1 nodes).
    pub n: usize,
    pub length: f64,
    /// Elasticity modulus E.
    pub e: f64,
    /// Reference radius r0; a0 = pi r0^2.
    pub r0: f64,
    /// Mean inflow velocity.
    pub u0: f64,
    pub ampl: f64,
    pub frequency: f64,
    pub t_shift: f64,
    /// Outlet / reference pressure (initial pressure, and the tube law's reference).
    pub p0: f64,
    /// Pressure-stabilisation intensity (0 in the tutorial).
    pub alpha: f64,
    pub newton_tol: f64,
    pub max_newton: usize,
}

impl Default for TubeParams {
    fn default() -> Self {
        TubeParams {
            n: N_CELLS,
            length: 10.0,
            e: 10000.0,
            r0: 1.0 / PI.sqrt(),
            u0: 10.0,
            ampl: 3.0,
            frequency: 10.0,
            t_shift: 0.0,
            p0: 0.0,
            alpha: 0.0,
            newton_tol: 1e-12,
            max_newton: 100,
        }
    }
}

impl TubeParams {
    /// N + 1.
    pub fn nodes(&self) -> usize {
        self.n + 1
    }

    /// Reference cross section pi r0^2 (= 1 for the tutorial's r0).
    pub fn a0(&self) -> f64 {
        self.r0 * self.r0 * PI
    }

    /// Squared Moens-Korteweg wave speed c_mk^2 = E / (2 r0).
    pub fn c_mk2(&self) -> f64 {
        self.e / 2.0 / self.r0
    }

    pub fn dx(&self) -> f64 {
        self.length / self.n as f64
    }

    /// Inflow velocity u0 + ampl sin(frequency (t + t_shift) pi).
    pub fn velocity_in(&self, t: f64) -> f64 {
        self.u0 + self.ampl * (self.frequency * (t + self.t_shift) * PI).sin()
    }

    /// The tube law of `SolidSolver.py`: a0 (p0 - 2 c^2)^2 / (p - 2 c^2)^2 (valid for p below
    /// the pole 2 c^2).
    pub fn tube_law(&self, p: f64) -> f64 {
        let c2 = 2.0 * self.c_mk2();
        self.a0() * ((self.p0 - c2).powi(2) / (p - c2).powi(2))
    }

    /// da/dp = 2 a / (2 c^2 - p).
    pub fn tube_law_dp(&self, p: f64) -> f64 {
        2.0 * self.tube_law(p) / (2.0 * self.c_mk2() - p)
    }

    /// The velocity that makes u a constant along the tube at t (the tutorial's initial state).
    pub fn initial_velocity(&self, area: &[f64], t: f64) -> Vec<f64> {
        let q = self.velocity_in(t) * area[0];
        area.iter().map(|a| q / a).collect()
    }

    pub fn validate(&self) -> Result<(), ModelError> {
        if self.n < 2 {
            return Err(ModelError::new(format!(
                "N = {}: the stencils need at least 2 cells",
                self.n
            )));
        }
        positive("L", self.length)?;
        positive("E", self.e)?;
        positive("r0", self.r0)?;
        finite("u0", self.u0)?;
        finite("ampl", self.ampl)?;
        finite("frequency", self.frequency)?;
        finite("t_shift", self.t_shift)?;
        finite("p0", self.p0)?;
        finite("alpha", self.alpha)?;
        positive("newton_tol", self.newton_tol)?;
        if self.p0 >= 2.0 * self.c_mk2() {
            return Err(ModelError::new(format!(
                "p0 = {} is at or beyond the tube law's pole 2 c_mk^2 = {}",
                self.p0,
                2.0 * self.c_mk2()
            )));
        }
        Ok(())
    }
}

/// Dense storage, banded elimination: rows and columns outside |i - j| <= kl (below) / ku (above)
/// are zero and never touched, so a solve costs O(n kl (kl + ku)).
struct Band {
    n: usize,
    kl: usize,
    ku: usize,
    a: Vec<f64>,
}

impl Band {
    fn new(n: usize, kl: usize, ku: usize) -> Self {
        Band {
            n,
            kl,
            ku,
            a: vec![0.0; n * n],
        }
    }
    fn clear(&mut self) {
        self.a.fill(0.0);
    }
    fn add(&mut self, i: usize, j: usize, x: f64) {
        debug_assert!(
            j + self.kl >= i && j <= i + self.ku,
            "({i}, {j}) outside the band"
        );
        self.a[i * self.n + j] += x;
    }
    #[cfg(test)]
    fn get(&self, i: usize, j: usize) -> f64 {
        self.a[i * self.n + j]
    }
    /// Solve in place (the matrix is destroyed): partial pivoting within the kl rows below the
    /// diagonal, so the upper factor has bandwidth kl + ku.
    fn solve(&mut self, b: &mut [f64]) -> Result<(), String> {
        self.solve_many(b)
    }

    /// [`Band::solve`] for several right-hand sides at once, `b` holding them one after the
    /// other (`b.len()` a multiple of n): one elimination for all.
    fn solve_many(&mut self, b: &mut [f64]) -> Result<(), String> {
        let (n, kl, ku) = (self.n, self.kl, self.ku);
        let a = &mut self.a;
        // Factor, keeping each multiplier where it eliminated and the pivot rows, then the
        // same operations on each right-hand side in turn (contiguous).
        let mut pivots = vec![0usize; n];
        for k in 0..n {
            let last = (k + kl).min(n - 1);
            let mut piv = k;
            for i in k + 1..=last {
                if a[i * n + k].abs() > a[piv * n + k].abs() {
                    piv = i;
                }
            }
            if a[piv * n + k] == 0.0 || !a[piv * n + k].is_finite() {
                return Err(format!("singular Newton matrix (column {k})"));
            }
            pivots[k] = piv;
            let right = (k + kl + ku).min(n - 1);
            if piv != k {
                for j in k..=right {
                    a.swap(k * n + j, piv * n + j);
                }
            }
            let d = a[k * n + k];
            for i in k + 1..=last {
                let l = a[i * n + k] / d;
                if l != 0.0 {
                    for j in k + 1..=right {
                        a[i * n + j] -= l * a[k * n + j];
                    }
                }
                a[i * n + k] = l;
            }
        }
        for b in b.chunks_exact_mut(n) {
            // Above its first non-zero entry (less the pivots' reach) a right-hand side stays 0.
            let first = b.iter().position(|&x| x != 0.0).unwrap_or(n);
            for k in first.saturating_sub(kl)..n {
                b.swap(k, pivots[k]);
                for i in k + 1..=(k + kl).min(n - 1) {
                    let l = a[i * n + k];
                    if l != 0.0 {
                        b[i] -= l * b[k];
                    }
                }
            }
            for i in (0..n).rev() {
                let right = (i + kl + ku).min(n - 1);
                let mut s = b[i];
                for j in i + 1..=right {
                    s -= a[i * n + j] * b[j];
                }
                b[i] = s / a[i * n + i];
            }
        }
        Ok(())
    }
}

/// Where the new cross section comes from.
#[derive(Clone, Copy)]
enum Area<'a> {
    /// The input of the partitioned fluid.
    Given(&'a [f64]),
    /// a = tube_law(p), for the monolithic reference.
    TubeLaw,
}

/// One window's data for the residual.
struct Window<'a> {
    par: &'a TubeParams,
    v_old: &'a [f64],
    p_old: &'a [f64],
    a_old: &'a [f64],
    area: Area<'a>,
    u_in: f64,
    tau: f64,
}

const fn vc(i: usize) -> usize {
    2 * i
}
const fn pc(i: usize) -> usize {
    2 * i + 1
}

impl Window<'_> {
    /// Residual rows in the interleaved order (momentum i -> 2i, continuity i -> 2i + 1, inlet
    /// velocity -> 0, inlet pressure -> 1, outlet velocity -> 2N, outlet pressure -> 2N + 1) and,
    /// if asked, the Jacobian d(residual)/d(v, p) with the same layout.
    fn residual(
        &self,
        v: &[f64],
        p: &[f64],
        res: &mut [f64],
        mut jac: Option<&mut Band>,
    ) -> Result<(), String> {
        let par = self.par;
        let n = par.n;
        let (dx, tau, alpha) = (par.dx(), self.tau, par.alpha);
        let c2 = par.c_mk2();
        let law;
        let a: &[f64] = match self.area {
            Area::Given(a) => a,
            Area::TubeLaw => {
                law = p.iter().map(|&p| par.tube_law(p)).collect::<Vec<f64>>();
                if let Some(j) = law.iter().position(|a| !(a.is_finite() && *a > 0.0)) {
                    return Err(format!("tube law undefined at node {j} (p = {})", p[j]));
                }
                &law
            }
        };
        let (vo, ao) = (self.v_old, self.a_old);
        if let Some(j) = jac.as_deref_mut() {
            j.clear();
        }
        for i in 1..n {
            let (am, a0, ap) = (a[i - 1], a[i], a[i + 1]);
            let (vm, v0, vp) = (v[i - 1], v[i], v[i + 1]);
            let (pm, p0, pp) = (p[i - 1], p[i], p[i + 1]);
            res[2 * i] = (vo[i] * ao[i] - v0 * a0) * dx / tau
                + 0.25 * (-ap * v0 * vp - a0 * v0 * vp)
                + 0.25 * (-ap * v0 * v0 - a0 * v0 * v0 + a0 * vm * v0 + am * vm * v0)
                + 0.25 * (am * vm * vm + a0 * vm * vm)
                + 0.25 * (am * pm + a0 * pm - am * p0 + ap * p0 - a0 * pp - ap * pp);
            res[2 * i + 1] = (ao[i] - a0) * dx / tau
                + 0.25 * (am * vm + a0 * vm + am * v0 - ap * v0 - a0 * vp - ap * vp)
                + alpha * (pm - 2.0 * p0 + pp);
            let Some(j) = jac.as_deref_mut() else {
                continue;
            };
            let (rm, rc) = (2 * i, 2 * i + 1);
            // Momentum, velocity and pressure (FluidComputeSolution.cpp, with the sign of dR).
            j.add(
                rm,
                vc(i - 1),
                0.25 * (a0 * v0 + am * v0 + 2.0 * am * vm + 2.0 * a0 * vm),
            );
            j.add(
                rm,
                vc(i),
                -a0 * dx / tau
                    + 0.25
                        * (-ap * vp - a0 * vp - 2.0 * ap * v0 - 2.0 * a0 * v0 + a0 * vm + am * vm),
            );
            j.add(rm, vc(i + 1), 0.25 * (-ap * v0 - a0 * v0));
            j.add(rm, pc(i - 1), 0.25 * (am + a0));
            j.add(rm, pc(i), 0.25 * (-am + ap));
            j.add(rm, pc(i + 1), 0.25 * (-a0 - ap));
            // Continuity.
            j.add(rc, vc(i - 1), 0.25 * (am + a0));
            j.add(rc, vc(i), 0.25 * (am - ap));
            j.add(rc, vc(i + 1), 0.25 * (-a0 - ap));
            j.add(rc, pc(i - 1), alpha);
            j.add(rc, pc(i), -2.0 * alpha);
            j.add(rc, pc(i + 1), alpha);
            if let Area::TubeLaw = self.area {
                // d(residual)/da_k times da_k/dp_k lands in the pressure columns.
                let da = [
                    par.tube_law_dp(pm),
                    par.tube_law_dp(p0),
                    par.tube_law_dp(pp),
                ];
                let (dm, dc) = self.area_rows(i, v, p);
                for k in 0..3 {
                    j.add(rm, pc(i + k - 1), dm[k] * da[k]);
                    j.add(rc, pc(i + k - 1), dc[k] * da[k]);
                }
            }
        }
        res[0] = self.u_in - v[0];
        res[1] = -p[0] + 2.0 * p[1] - p[2];
        res[2 * n] = -v[n] + 2.0 * v[n - 1] - v[n - 2];
        let s = c2 - self.p_old[n] / 2.0;
        // Written so that a NaN also fails.
        if s.is_nan() || s <= 0.0 {
            return Err(format!(
                "outlet pressure {} beyond 2 c_mk^2: the non-reflecting condition is undefined",
                self.p_old[n]
            ));
        }
        let tmp2 = s.sqrt() - (v[n] - vo[n]) / 4.0;
        res[2 * n + 1] = -p[n] + 2.0 * (c2 - tmp2 * tmp2);
        if let Some(j) = jac {
            j.add(0, vc(0), -1.0);
            j.add(1, pc(0), -1.0);
            j.add(1, pc(1), 2.0);
            j.add(1, pc(2), -1.0);
            j.add(2 * n, vc(n), -1.0);
            j.add(2 * n, vc(n - 1), 2.0);
            j.add(2 * n, vc(n - 2), -1.0);
            j.add(2 * n + 1, pc(n), -1.0);
            j.add(2 * n + 1, vc(n), tmp2);
        }
        Ok(())
    }

    /// d(momentum_i)/da_k and d(continuity_i)/da_k for k = i - 1, i, i + 1 (interior rows; no
    /// other row depends on the cross section).
    fn area_rows(&self, i: usize, v: &[f64], p: &[f64]) -> ([f64; 3], [f64; 3]) {
        let (dx, tau) = (self.par.dx(), self.tau);
        let (vm, v0, vp) = (v[i - 1], v[i], v[i + 1]);
        let (pm, p0, pp) = (p[i - 1], p[i], p[i + 1]);
        let dm = [
            0.25 * (vm * v0 + vm * vm + pm - p0),
            -v0 * dx / tau + 0.25 * (-v0 * vp - v0 * v0 + vm * v0 + vm * vm + pm - pp),
            0.25 * (-v0 * vp - v0 * v0 + p0 - pp),
        ];
        let dc = [
            0.25 * (vm + v0),
            -dx / tau + 0.25 * (vm - vp),
            0.25 * (-v0 - vp),
        ];
        (dm, dc)
    }

    /// The response of the converged window `(v, p)` to the given cross section: by the
    /// implicit function theorem on R(v, p; a) = 0, `d(v, p)/da = -(dR/d(v, p))^-1 dR/da`, with
    /// the Newton matrix at the solution (exact: the residual is the whole step). Returns
    /// `(dv/da, dp/da)`, each (N + 1) x (N + 1) column-major (column k: d/da_k).
    fn area_response(&self, v: &[f64], p: &[f64]) -> Result<(Vec<f64>, Vec<f64>), String> {
        let n1 = self.par.nodes();
        let m = 2 * n1;
        let mut res = vec![0.0; m];
        let mut jac = Band::new(m, 4, 4);
        self.residual(v, p, &mut res, Some(&mut jac))?;
        // right-hand sides -dR/da_k, one after the other
        let mut b = vec![0.0; m * n1];
        for i in 1..n1 - 1 {
            let (dm, dc) = self.area_rows(i, v, p);
            for k in 0..3 {
                let col = &mut b[(i + k - 1) * m..(i + k) * m];
                col[2 * i] = -dm[k];
                col[2 * i + 1] = -dc[k];
            }
        }
        jac.solve_many(&mut b)?;
        let (mut dv, mut dp) = (vec![0.0; n1 * n1], vec![0.0; n1 * n1]);
        for k in 0..n1 {
            let col = &b[k * m..(k + 1) * m];
            for i in 0..n1 {
                dv[k * n1 + i] = col[vc(i)];
                dp[k * n1 + i] = col[pc(i)];
            }
        }
        Ok((dv, dp))
    }

    /// Newton's method from (v_old, p_old), stopping as the tutorial does.
    fn solve(&self) -> Result<FluidSolution, String> {
        let par = self.par;
        let m = 2 * par.n + 2;
        let mut v = self.v_old.to_vec();
        let mut p = self.p_old.to_vec();
        let mut res = vec![0.0; m];
        let mut jac = Band::new(m, 4, 4);
        for k in 1.. {
            self.residual(&v, &p, &mut res, Some(&mut jac))?;
            let norm_1 = res.iter().map(|r| r * r).sum::<f64>().sqrt();
            let norm_2 = p.iter().chain(&v).map(|x| x * x).sum::<f64>().sqrt();
            let norm = if norm_2 > 0.0 {
                norm_1 / norm_2
            } else {
                norm_1
            };
            if !norm.is_finite() {
                return Err(format!("Newton iteration {k}: residual {norm}"));
            }
            if norm < par.newton_tol && k > 1 {
                return Ok(FluidSolution {
                    velocity: v,
                    pressure: p,
                    iterations: k - 1,
                    residual: norm,
                });
            }
            if k > par.max_newton {
                return Err(format!(
                    "Newton did not converge in {} iterations (relative residual {norm:e})",
                    par.max_newton
                ));
            }
            for r in res.iter_mut() {
                *r = -*r;
            }
            jac.solve(&mut res)?;
            for i in 0..=par.n {
                v[i] += res[vc(i)];
                p[i] += res[pc(i)];
            }
        }
        unreachable!("the loop returns")
    }
}

/// The fluid's answer for one window.
#[derive(Debug, Clone, PartialEq)]
pub struct FluidSolution {
    pub velocity: Vec<f64>,
    pub pressure: Vec<f64>,
    /// Newton updates made.
    pub iterations: usize,
    /// Final relative residual.
    pub residual: f64,
}

fn check_len(name: &str, x: &[f64], n: usize) -> Result<(), String> {
    if x.len() == n {
        Ok(())
    } else {
        Err(format!("{name} has {} entries, expected {n}", x.len()))
    }
}

/// One implicit-Euler fluid window of length `tau` ending at `t_new`, with the cross section
/// `a_new` given (the partitioned fluid). All slices have N + 1 entries.
pub fn fluid_step(
    par: &TubeParams,
    v_old: &[f64],
    p_old: &[f64],
    a_old: &[f64],
    a_new: &[f64],
    t_new: f64,
    tau: f64,
) -> Result<FluidSolution, String> {
    let n1 = par.nodes();
    for (name, x) in [
        ("v_old", v_old),
        ("p_old", p_old),
        ("a_old", a_old),
        ("a_new", a_new),
    ] {
        check_len(name, x, n1)?;
    }
    Window {
        par,
        v_old,
        p_old,
        a_old,
        area: Area::Given(a_new),
        u_in: par.velocity_in(t_new),
        tau,
    }
    .solve()
}

/// The derivatives `(dv/da, dp/da)` of the window [`fluid_step`] solved (same arguments, its
/// converged `velocity` and `pressure`) with respect to the new cross section `a_new`, each
/// (N + 1) x (N + 1) column-major: one factorisation of the Newton matrix at the solution, N + 1
/// right-hand sides. Exact up to the Newton tolerance of the solution.
#[allow(clippy::too_many_arguments)]
pub fn fluid_step_jacobian(
    par: &TubeParams,
    v_old: &[f64],
    p_old: &[f64],
    a_old: &[f64],
    a_new: &[f64],
    t_new: f64,
    tau: f64,
    velocity: &[f64],
    pressure: &[f64],
) -> Result<(Vec<f64>, Vec<f64>), String> {
    let n1 = par.nodes();
    for (name, x) in [
        ("v_old", v_old),
        ("p_old", p_old),
        ("a_old", a_old),
        ("a_new", a_new),
        ("velocity", velocity),
        ("pressure", pressure),
    ] {
        check_len(name, x, n1)?;
    }
    Window {
        par,
        v_old,
        p_old,
        a_old,
        area: Area::Given(a_new),
        u_in: par.velocity_in(t_new),
        tau,
    }
    .area_response(velocity, pressure)
}

/// One window of fluid and tube law solved together (joint Newton); returns the fluid solution
/// and the cross section a = tube_law(p).
pub fn monolithic_step(
    par: &TubeParams,
    v_old: &[f64],
    p_old: &[f64],
    a_old: &[f64],
    t_new: f64,
    tau: f64,
) -> Result<(FluidSolution, Vec<f64>), String> {
    let n1 = par.nodes();
    for (name, x) in [("v_old", v_old), ("p_old", p_old), ("a_old", a_old)] {
        check_len(name, x, n1)?;
    }
    let s = Window {
        par,
        v_old,
        p_old,
        a_old,
        area: Area::TubeLaw,
        u_in: par.velocity_in(t_new),
        tau,
    }
    .solve()?;
    let a = s.pressure.iter().map(|&p| par.tube_law(p)).collect();
    Ok((s, a))
}

/// A run: entry k is the state at `t[k]` (k = 0 is the initial state).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct TubeHistory {
    pub t: Vec<f64>,
    pub velocity: Vec<Vec<f64>>,
    pub pressure: Vec<Vec<f64>>,
    pub area: Vec<Vec<f64>>,
    /// Newton updates per window (0 for the initial state).
    pub iterations: Vec<usize>,
}

/// The monolithic reference with the tutorial's parameters: `windows` windows of `dt`.
pub fn monolithic(dt: f64, windows: usize) -> Result<TubeHistory, ModelError> {
    monolithic_with(&TubeParams::default(), dt, windows)
}

/// The monolithic reference: from the tutorial's initial state (p = p0, a = tube_law(p0) = a0,
/// mass-conserving velocity), each window solved by the joint Newton of [`monolithic_step`].
/// Window k ends at t = k dt (computed as a product, as a master with a fixed step does).
pub fn monolithic_with(
    par: &TubeParams,
    dt: f64,
    windows: usize,
) -> Result<TubeHistory, ModelError> {
    par.validate()?;
    positive("dt", dt)?;
    let n1 = par.nodes();
    let a = vec![par.tube_law(par.p0); n1];
    let mut h = TubeHistory {
        t: vec![0.0],
        velocity: vec![par.initial_velocity(&a, 0.0)],
        pressure: vec![vec![par.p0; n1]],
        area: vec![a],
        iterations: vec![0],
    };
    for k in 0..windows {
        let (t_new, last) = ((k + 1) as f64 * dt, k);
        let (s, a) = monolithic_step(
            par,
            &h.velocity[last],
            &h.pressure[last],
            &h.area[last],
            t_new,
            dt,
        )
        .map_err(|e| ModelError::new(format!("window {} (t = {t_new}): {e}", k + 1)))?;
        h.t.push(t_new);
        h.velocity.push(s.velocity);
        h.pressure.push(s.pressure);
        h.area.push(a);
        h.iterations.push(s.iterations);
    }
    Ok(h)
}

fn experiment() -> DefaultExperiment {
    DefaultExperiment {
        start_time: 0.0,
        stop_time: 1.0,
        step_size: 0.01,
        tolerance: None,
    }
}

fn par_var(name: &str, r: ValueRef, x: f64, d: &str) -> Variable {
    Variable::parameter(name, r, Value::Real(x), Variability::Fixed).with_description(d)
}

fn array_vars(
    name: &str,
    base: ValueRef,
    n: usize,
    make: impl Fn(&str, ValueRef) -> Variable,
) -> Vec<Variable> {
    (0..n)
        .map(|i| make(&format!("{name}[{}]", i + 1), base + i as u32))
        .collect()
}

/// The positions in the array `name` (value references `base ..`, `n1` entries) of the knowns
/// of a directional derivative: each tube participant's derivative is with respect to its input
/// array only.
fn columns(
    knowns: &[ValueRef],
    base: ValueRef,
    n1: usize,
    name: &str,
) -> Result<Vec<usize>, ModelError> {
    knowns
        .iter()
        .map(|&k| {
            array_index(k, base, n1).ok_or_else(|| {
                ModelError::new(format!(
                    "only derivatives with respect to {name}[..] are provided, not to vr {k}"
                ))
            })
        })
        .collect()
}

/// Both tube FMUs provide directional derivatives (the fluid's of its last window, the solid's
/// of its tube law).
fn model_description(
    id: &str,
    description: &str,
    variables: Vec<Variable>,
) -> Result<ModelDescription, ModelError> {
    crate::description(id, description, false, true, experiment(), variables)
}

/// The time-varying part of the fluid.
#[derive(Debug, Clone, PartialEq)]
pub struct FluidState {
    pub t: f64,
    pub velocity: Vec<f64>,
    pub pressure: Vec<f64>,
    /// Cross section at the start of the next step (the input of the last completed step).
    pub area_old: Vec<f64>,
    /// The current input `x[..]`.
    pub area_in: Vec<f64>,
    /// Newton updates of the last step.
    pub iterations: u64,
}

/// The last completed window of the fluid, for its derivative: the start it stepped from, the
/// input, the end time and the size.
#[derive(Debug, Clone)]
struct LastWindow {
    v_old: Vec<f64>,
    p_old: Vec<f64>,
    a_old: Vec<f64>,
    a_new: Vec<f64>,
    t_new: f64,
    tau: f64,
}

/// Participant A of the tube: the fluid.
pub struct TubeFluid {
    params: TubeParams,
    state: FluidState,
    /// `None` after initialisation, a restore or a failed step: nothing to linearise.
    last: Option<LastWindow>,
    /// `(dv/da, dp/da)` of `last`, computed at the first derivative asked for.
    jacobian: Option<(Vec<f64>, Vec<f64>)>,
}

impl TubeFluid {
    /// A fresh instance with the tutorial's parameters and initial state.
    pub fn new() -> Self {
        let p = TubeParams::default();
        let a = vec![p.a0(); p.nodes()];
        TubeFluid {
            state: FluidState {
                t: 0.0,
                velocity: p.initial_velocity(&a, 0.0),
                pressure: vec![p.p0; p.nodes()],
                area_old: a.clone(),
                area_in: a,
                iterations: 0,
            },
            params: p,
            last: None,
            jacobian: None,
        }
    }

    pub fn params(&self) -> &TubeParams {
        &self.params
    }

    pub fn state(&self) -> &FluidState {
        &self.state
    }
}

impl Default for TubeFluid {
    fn default() -> Self {
        Self::new()
    }
}

impl Model for TubeFluid {
    type State = FluidState;
    const STATE_FORMAT_VERSION: u32 = 1;

    fn describe(_resources: Option<&Path>) -> Result<ModelDescription, ModelError> {
        let p = TubeParams::default();
        let n1 = p.nodes();
        let mut variables = vec![
            par_var("E", vr::E, p.e, "elasticity modulus of the tube wall"),
            par_var("L", vr::L, p.length, "tube length"),
            par_var("r0", vr::R0, p.r0, "reference radius, a0 = pi r0^2"),
            par_var("u0", vr::U0, p.u0, "mean inflow velocity"),
            par_var(
                "ampl",
                vr::AMPL,
                p.ampl,
                "amplitude of the inflow variation",
            ),
            par_var(
                "frequency",
                vr::FREQUENCY,
                p.frequency,
                "inflow u0 + ampl sin(frequency (t + t_shift) pi)",
            ),
            par_var(
                "t_shift",
                vr::T_SHIFT,
                p.t_shift,
                "time shift of the inflow",
            ),
            par_var("p0", vr::P0, p.p0, "initial and outlet reference pressure"),
            par_var(
                "alpha",
                vr::ALPHA,
                p.alpha,
                "pressure stabilisation in the continuity equation (0 in the tutorial)",
            ),
            par_var(
                "newton_tol",
                vr::NEWTON_TOL,
                p.newton_tol,
                "Newton stops when |residual| / |(p, v)| is below this",
            ),
        ];
        variables.extend(array_vars("x", vr::X, n1, |n, r| {
            Variable::input(n, r, Value::Real(p.a0()))
                .with_description("cross section at the node (held over the step)")
        }));
        // every node's pressure and velocity respond to every cross section of the window
        let all_x: Vec<ValueRef> = (0..n1 as u32).map(|i| vr::X + i).collect();
        variables.extend(array_vars("y", vr::Y, n1, |n, r| {
            Variable::output(n, r, VarType::Real)
                .with_description("pressure at the node")
                .with_dependencies(Some(all_x.clone()))
        }));
        variables.extend(array_vars("v", vr::V, n1, |n, r| {
            Variable::output(n, r, VarType::Real)
                .with_description("velocity at the node")
                .with_dependencies(Some(all_x.clone()))
        }));
        model_description(
            "tube_fluid",
            "preCICE elastic-tube-1d, participant A: the quasi-1-D incompressible fluid (implicit Euler, Newton; test model)",
            variables,
        )
    }

    fn instantiate(_ctx: InstantiateContext<'_>) -> Result<Self, ModelError> {
        Ok(TubeFluid::new())
    }

    fn get_real(&self, r: ValueRef) -> Result<f64, ModelError> {
        let p = &self.params;
        let s = &self.state;
        let n1 = p.nodes();
        if let Some(i) = array_index(r, vr::X, n1) {
            return Ok(s.area_in[i]);
        }
        if let Some(i) = array_index(r, vr::Y, n1) {
            return Ok(s.pressure[i]);
        }
        if let Some(i) = array_index(r, vr::V, n1) {
            return Ok(s.velocity[i]);
        }
        Ok(match r {
            vr::E => p.e,
            vr::L => p.length,
            vr::R0 => p.r0,
            vr::U0 => p.u0,
            vr::AMPL => p.ampl,
            vr::FREQUENCY => p.frequency,
            vr::T_SHIFT => p.t_shift,
            vr::P0 => p.p0,
            vr::ALPHA => p.alpha,
            vr::NEWTON_TOL => p.newton_tol,
            _ => return Err(ModelError::new(format!("no Real {r}"))),
        })
    }

    fn set_real(&mut self, r: ValueRef, x: f64) -> Result<(), ModelError> {
        let p = &mut self.params;
        if let Some(i) = array_index(r, vr::X, p.nodes()) {
            self.state.area_in[i] = positive("cross section x[..]", x)?;
            return Ok(());
        }
        match r {
            vr::E => p.e = positive("E", x)?,
            vr::L => p.length = positive("L", x)?,
            vr::R0 => p.r0 = positive("r0", x)?,
            vr::U0 => p.u0 = finite("u0", x)?,
            vr::AMPL => p.ampl = finite("ampl", x)?,
            vr::FREQUENCY => p.frequency = finite("frequency", x)?,
            vr::T_SHIFT => p.t_shift = finite("t_shift", x)?,
            vr::P0 => p.p0 = finite("p0", x)?,
            vr::ALPHA => p.alpha = finite("alpha", x)?,
            vr::NEWTON_TOL => p.newton_tol = positive("newton_tol", x)?,
            _ => return Err(ModelError::new(format!("no settable Real {r}"))),
        }
        Ok(())
    }

    fn setup_experiment(&mut self, start: f64, _stop: Option<f64>, _tol: Option<f64>) {
        self.state.t = start;
    }

    fn exit_initialization_mode(&mut self, _log: &dyn Log) -> Result<(), ModelError> {
        self.params.validate()?;
        let p = &self.params;
        let s = &mut self.state;
        s.area_old = s.area_in.clone();
        s.velocity = p.initial_velocity(&s.area_old, s.t);
        s.pressure = vec![p.p0; p.nodes()];
        s.iterations = 0;
        self.last = None;
        self.jacobian = None;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &dyn Log) -> Result<StepOutcome, ModelError> {
        let s = &mut self.state;
        self.jacobian = None;
        self.last = Some(LastWindow {
            v_old: s.velocity.clone(),
            p_old: s.pressure.clone(),
            a_old: s.area_old.clone(),
            a_new: s.area_in.clone(),
            t_new: t + h,
            tau: h,
        });
        match fluid_step(
            &self.params,
            &s.velocity,
            &s.pressure,
            &s.area_old,
            &s.area_in,
            t + h,
            h,
        ) {
            Ok(sol) => {
                s.velocity = sol.velocity;
                s.pressure = sol.pressure;
                s.area_old.clone_from(&s.area_in);
                s.iterations = sol.iterations as u64;
                s.t = t + h;
                if log.enabled("logStep") {
                    log.log(
                        LogLevel::Info,
                        "logStep",
                        &format!(
                            "t = {}: {} Newton updates, relative residual {:e}",
                            t + h,
                            sol.iterations,
                            sol.residual
                        ),
                    );
                }
                Ok(StepOutcome::Complete)
            }
            Err(reason) => {
                self.last = None;
                Ok(StepOutcome::Discard {
                    last_time: t,
                    reason,
                })
            }
        }
    }

    /// `dy/dx` and `dv/dx` of the last window ([`fluid_step_jacobian`]: exact, the window's
    /// start held).
    fn directional_derivative(
        &mut self,
        unknowns: &[ValueRef],
        knowns: &[ValueRef],
        dv: &[f64],
        dz: &mut [f64],
    ) -> Result<(), ModelError> {
        let n1 = self.params.nodes();
        let cols = columns(knowns, vr::X, n1, "x")?;
        let Some(w) = &self.last else {
            return Err(ModelError::new(
                "no completed step since initialisation or the last fmi2SetFMUstate: nothing to linearise",
            ));
        };
        if self.jacobian.is_none() {
            let s = &self.state;
            let j = fluid_step_jacobian(
                &self.params,
                &w.v_old,
                &w.p_old,
                &w.a_old,
                &w.a_new,
                w.t_new,
                w.tau,
                &s.velocity,
                &s.pressure,
            )
            .map_err(ModelError::new)?;
            self.jacobian = Some(j);
        }
        let (jv, jp) = self.jacobian.as_ref().expect("computed above");
        for (z, &u) in dz.iter_mut().zip(unknowns) {
            let (m, i) = match (array_index(u, vr::Y, n1), array_index(u, vr::V, n1)) {
                (Some(i), _) => (jp, i),
                (_, Some(i)) => (jv, i),
                _ => {
                    return Err(ModelError::new(format!(
                        "only the derivatives of y[..] and v[..] are provided, not of vr {u}"
                    )))
                }
            };
            *z = cols.iter().zip(dv).map(|(&k, &d)| m[k * n1 + i] * d).sum();
        }
        Ok(())
    }

    fn reset(&mut self) -> Result<(), ModelError> {
        *self = TubeFluid::new();
        Ok(())
    }

    fn time(&self) -> f64 {
        self.state.t
    }

    fn get_state(&self) -> FluidState {
        self.state.clone()
    }

    fn set_state(&mut self, s: &FluidState) {
        self.state = s.clone();
        self.last = None;
        self.jacobian = None;
    }

    fn serialize_state(s: &FluidState) -> Vec<u8> {
        let mut w = Writer::new();
        w.f64(s.t)
            .f64s(&s.velocity)
            .f64s(&s.pressure)
            .f64s(&s.area_old)
            .f64s(&s.area_in)
            .u64(s.iterations);
        w.finish()
    }

    fn deserialize_state(b: &[u8]) -> Result<FluidState, ModelError> {
        let mut r = Reader::new(b);
        let n1 = N_CELLS + 1;
        (|| -> Result<FluidState, String> {
            let s = FluidState {
                t: r.f64()?,
                velocity: r.f64s()?,
                pressure: r.f64s()?,
                area_old: r.f64s()?,
                area_in: r.f64s()?,
                iterations: r.u64()?,
            };
            r.finish()?;
            for (name, x) in [
                ("velocity", &s.velocity),
                ("pressure", &s.pressure),
                ("area_old", &s.area_old),
                ("area_in", &s.area_in),
            ] {
                check_len(name, x, n1)?;
            }
            Ok(s)
        })()
        .map_err(ModelError::new)
    }
}

/// The time-varying part of the solid: only its inputs (the tube law has no memory).
#[derive(Debug, Clone, PartialEq)]
pub struct SolidState {
    pub t: f64,
    /// The current input `y[..]`.
    pub pressure_in: Vec<f64>,
}

/// Participant B of the tube: the algebraic tube law.
pub struct TubeSolid {
    params: TubeParams,
    state: SolidState,
}

impl TubeSolid {
    pub fn new() -> Self {
        let p = TubeParams::default();
        TubeSolid {
            state: SolidState {
                t: 0.0,
                pressure_in: vec![p.p0; p.nodes()],
            },
            params: p,
        }
    }

    /// The cross section at node `i` from the current input, refused beyond the law's pole.
    fn area(&self, i: usize) -> Result<f64, ModelError> {
        let p = self.state.pressure_in[i];
        let a = self.params.tube_law(p);
        if p < 2.0 * self.params.c_mk2() && a.is_finite() && a > 0.0 {
            Ok(a)
        } else {
            Err(ModelError::new(format!(
                "y[{}] = {p}: at or beyond the tube law's pole 2 c_mk^2 = {}",
                i + 1,
                2.0 * self.params.c_mk2()
            )))
        }
    }
}

impl Default for TubeSolid {
    fn default() -> Self {
        Self::new()
    }
}

impl Model for TubeSolid {
    type State = SolidState;
    const STATE_FORMAT_VERSION: u32 = 1;

    fn describe(_resources: Option<&Path>) -> Result<ModelDescription, ModelError> {
        let p = TubeParams::default();
        let n1 = p.nodes();
        let mut variables = vec![
            par_var("E", vr::E, p.e, "elasticity modulus of the tube wall"),
            par_var("r0", vr::R0, p.r0, "reference radius, a0 = pi r0^2"),
            par_var("p0", vr::P0, p.p0, "reference pressure of the tube law"),
        ];
        variables.extend(array_vars("y", vr::Y, n1, |n, r| {
            Variable::input(n, r, Value::Real(p.p0)).with_description("pressure at the node")
        }));
        variables.extend(array_vars("x", vr::X, n1, |n, r| {
            Variable::output(n, r, VarType::Real)
                .with_description(
                    "cross section a0 (p0 - 2 c^2)^2 / (p - 2 c^2)^2 of the current pressure",
                )
                .with_dependencies(Some(vec![r - vr::X + vr::Y]))
        }));
        model_description(
            "tube_solid",
            "preCICE elastic-tube-1d, participant B: the algebraic tube law (test model)",
            variables,
        )
    }

    fn instantiate(_ctx: InstantiateContext<'_>) -> Result<Self, ModelError> {
        Ok(TubeSolid::new())
    }

    fn get_real(&self, r: ValueRef) -> Result<f64, ModelError> {
        let n1 = self.params.nodes();
        if let Some(i) = array_index(r, vr::Y, n1) {
            return Ok(self.state.pressure_in[i]);
        }
        if let Some(i) = array_index(r, vr::X, n1) {
            return self.area(i);
        }
        let p = &self.params;
        Ok(match r {
            vr::E => p.e,
            vr::R0 => p.r0,
            vr::P0 => p.p0,
            _ => return Err(ModelError::new(format!("no Real {r}"))),
        })
    }

    fn set_real(&mut self, r: ValueRef, x: f64) -> Result<(), ModelError> {
        let p = &mut self.params;
        if let Some(i) = array_index(r, vr::Y, p.nodes()) {
            self.state.pressure_in[i] = finite("pressure y[..]", x)?;
            return Ok(());
        }
        match r {
            vr::E => p.e = positive("E", x)?,
            vr::R0 => p.r0 = positive("r0", x)?,
            vr::P0 => p.p0 = finite("p0", x)?,
            _ => return Err(ModelError::new(format!("no settable Real {r}"))),
        }
        Ok(())
    }

    fn setup_experiment(&mut self, start: f64, _stop: Option<f64>, _tol: Option<f64>) {
        self.state.t = start;
    }

    fn exit_initialization_mode(&mut self, _log: &dyn Log) -> Result<(), ModelError> {
        self.params.validate()
    }

    fn do_step(&mut self, t: f64, h: f64, _log: &dyn Log) -> Result<StepOutcome, ModelError> {
        // Nothing evolves; a pressure beyond the pole is a step the tube cannot take.
        for i in 0..self.params.nodes() {
            if let Err(e) = self.area(i) {
                return Ok(StepOutcome::Discard {
                    last_time: t,
                    reason: e.message,
                });
            }
        }
        self.state.t = t + h;
        Ok(StepOutcome::Complete)
    }

    /// `dx/dy` of the tube law at the current input (diagonal, exact: the solid has no state).
    fn directional_derivative(
        &mut self,
        unknowns: &[ValueRef],
        knowns: &[ValueRef],
        dv: &[f64],
        dz: &mut [f64],
    ) -> Result<(), ModelError> {
        let n1 = self.params.nodes();
        let cols = columns(knowns, vr::Y, n1, "y")?;
        for (z, &u) in dz.iter_mut().zip(unknowns) {
            let Some(i) = array_index(u, vr::X, n1) else {
                return Err(ModelError::new(format!(
                    "only the derivatives of x[..] are provided, not of vr {u}"
                )));
            };
            self.area(i)?;
            let slope = self.params.tube_law_dp(self.state.pressure_in[i]);
            *z = cols
                .iter()
                .zip(dv)
                .filter(|(&k, _)| k == i)
                .map(|(_, &d)| slope * d)
                .sum();
        }
        Ok(())
    }

    fn reset(&mut self) -> Result<(), ModelError> {
        *self = TubeSolid::new();
        Ok(())
    }

    fn time(&self) -> f64 {
        self.state.t
    }

    fn get_state(&self) -> SolidState {
        self.state.clone()
    }

    fn set_state(&mut self, s: &SolidState) {
        self.state = s.clone();
    }

    fn serialize_state(s: &SolidState) -> Vec<u8> {
        let mut w = Writer::new();
        w.f64(s.t).f64s(&s.pressure_in);
        w.finish()
    }

    fn deserialize_state(b: &[u8]) -> Result<SolidState, ModelError> {
        let mut r = Reader::new(b);
        (|| -> Result<SolidState, String> {
            let s = SolidState {
                t: r.f64()?,
                pressure_in: r.f64s()?,
            };
            r.finish()?;
            check_len("pressure", &s.pressure_in, N_CELLS + 1)?;
            Ok(s)
        })()
        .map_err(ModelError::new)
    }
}

#[cfg(test)]
mod tests;
