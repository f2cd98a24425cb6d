//! Newmark-beta / generalised-alpha time integration of `M a + K u = f` with variable step.
//!
//! Generalised-alpha (Chung & Hulbert 1993):
//! `M [(1-am) a1 + am a0] + K [(1-af) u1 + af u0] = (1-af) f1 + af f0`,
//! `u1 = u0 + dt v0 + dt^2 [(1/2 - beta) a0 + beta a1]`, `v1 = v0 + dt [(1-gamma) a0 + gamma a1]`.
//! Plain Newmark is `am = af = 0`. The effective matrix `(1-am) M + (1-af) beta dt^2 K` is SPD
//! even when K has a rigid-body null space (free sphere), so no constraint is needed in dynamics.
//! It is factorised on first use of a step size and kept in a small LRU cache keyed on the exact
//! bits of dt; all buffers are allocated up front, so [`Integrator::step`] does not allocate.

use crate::error::{invalid, StructureError};
use crate::skyline::Skyline;

/// Time-integration scheme.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum TimeScheme {
    /// Newmark-beta. Average acceleration (beta = 1/4, gamma = 1/2) is energy conserving.
    Newmark {
        /// beta in (0, 1/2]
        beta: f64,
        /// gamma in [1/2, 1]
        gamma: f64,
    },
    /// Chung-Hulbert generalised-alpha with spectral radius at infinite frequency `rho_inf` in [0, 1]
    /// (1: no dissipation, equals average acceleration; 0: asymptotic annihilation).
    GeneralizedAlpha {
        /// High-frequency spectral radius.
        rho_inf: f64,
    },
}

impl Default for TimeScheme {
    fn default() -> Self {
        TimeScheme::Newmark {
            beta: 0.25,
            gamma: 0.5,
        }
    }
}

/// Integrator parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct IntegratorParams {
    /// Scheme (default: Newmark average acceleration).
    pub scheme: TimeScheme,
    /// Number of factorised effective matrices kept for recent step sizes (default 4, >= 1).
    pub cache_size: usize,
}

impl Default for IntegratorParams {
    fn default() -> Self {
        Self {
            scheme: TimeScheme::default(),
            cache_size: 4,
        }
    }
}

impl IntegratorParams {
    /// (am, af, beta, gamma) after validation.
    pub fn coefficients(&self) -> Result<(f64, f64, f64, f64), StructureError> {
        if self.cache_size == 0 {
            return Err(invalid("cache_size", 0.0, ">= 1"));
        }
        match self.scheme {
            TimeScheme::Newmark { beta, gamma } => {
                if !(beta > 0.0 && beta <= 0.5) {
                    return Err(invalid("beta", beta, "in (0, 0.5]"));
                }
                if !(0.5..=1.0).contains(&gamma) {
                    return Err(invalid("gamma", gamma, "in [0.5, 1]"));
                }
                Ok((0.0, 0.0, beta, gamma))
            }
            TimeScheme::GeneralizedAlpha { rho_inf } => {
                if !(0.0..=1.0).contains(&rho_inf) {
                    return Err(invalid("rho_inf", rho_inf, "in [0, 1]"));
                }
                let am = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
                let af = rho_inf / (rho_inf + 1.0);
                let gamma = 0.5 - am + af;
                let beta = 0.25 * (1.0 - am + af).powi(2);
                Ok((am, af, beta, gamma))
            }
        }
    }
}

#[derive(Debug, Clone)]
struct Slot {
    dt_bits: u64,
    valid: bool,
    last_used: u64,
    lu: Skyline,
}

/// Counters for tests and benchmarks.
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct IntegratorStats {
    /// Steps taken.
    pub steps: u64,
    /// Numeric factorisations of the effective matrix.
    pub factorisations: u64,
}

/// The time integrator owning K, M and the factor cache.
#[derive(Debug, Clone)]
pub struct Integrator {
    am: f64,
    af: f64,
    beta: f64,
    gamma: f64,
    k: Skyline,
    m: Skyline,
    slots: Vec<Slot>,
    clock: u64,
    u_pred: Vec<f64>,
    rhs: Vec<f64>,
    stats: IntegratorStats,
}

impl Integrator {
    /// Take ownership of K and M (same profile) and preallocate the cache.
    pub fn new(k: Skyline, m: Skyline, params: &IntegratorParams) -> Result<Self, StructureError> {
        let (am, af, beta, gamma) = params.coefficients()?;
        let n = k.n();
        let slots = (0..params.cache_size)
            .map(|_| Slot {
                dt_bits: 0,
                valid: false,
                last_used: 0,
                lu: m.clone(),
            })
            .collect();
        Ok(Self {
            am,
            af,
            beta,
            gamma,
            k,
            m,
            slots,
            clock: 0,
            u_pred: vec![0.0; n],
            rhs: vec![0.0; n],
            stats: IntegratorStats::default(),
        })
    }

    /// Stiffness matrix.
    pub fn k(&self) -> &Skyline {
        &self.k
    }

    /// Mass matrix.
    pub fn m(&self) -> &Skyline {
        &self.m
    }

    /// Counters.
    pub fn stats(&self) -> IntegratorStats {
        self.stats
    }

    /// (am, af, beta, gamma).
    pub fn coefficients(&self) -> (f64, f64, f64, f64) {
        (self.am, self.af, self.beta, self.gamma)
    }

    /// The cache slot of the effective matrix for `dt` (> 0 and finite, else an error), factored
    /// on a miss, marked as the most recently used (LRU).
    fn slot_for(&mut self, dt: f64) -> Result<usize, StructureError> {
        if !(dt.is_finite() && dt > 0.0) {
            return Err(invalid("dt", dt, "> 0 and finite"));
        }
        self.clock += 1;
        let bits = dt.to_bits();
        let slot = match self.slots.iter().position(|s| s.valid && s.dt_bits == bits) {
            Some(s) => s,
            None => {
                let s = self
                    .slots
                    .iter()
                    .enumerate()
                    .min_by_key(|(_, s)| if s.valid { s.last_used } else { 0 })
                    .map(|(i, _)| i)
                    .unwrap();
                let ck = (1.0 - self.af) * self.beta * dt * dt;
                let cm = 1.0 - self.am;
                let sl = &mut self.slots[s];
                sl.valid = false;
                sl.lu.set_lin_comb(cm, &self.m, ck, &self.k);
                sl.lu.factor_ldlt(true, "Newmark effective matrix")?;
                sl.valid = true;
                sl.dt_bits = bits;
                self.stats.factorisations += 1;
                s
            }
        };
        self.slots[slot].last_used = self.clock;
        Ok(slot)
    }

    /// The response of the last step's velocity to a change `df1` of its end load, the start
    /// held: `dv = gamma dt Keff^-1 (1 - af) df1` (the step is linear in its load: exact), one
    /// solve with the factors of `dt`. `df1` is overwritten with `dv`.
    pub fn velocity_response(&mut self, dt: f64, df1: &mut [f64]) -> Result<(), StructureError> {
        let slot = self.slot_for(dt)?;
        let (af, gamma) = (self.af, self.gamma);
        for x in df1.iter_mut() {
            *x *= 1.0 - af;
        }
        self.slots[slot].lu.solve_in_place(df1);
        for x in df1.iter_mut() {
            *x *= gamma * dt;
        }
        Ok(())
    }

    /// [`Integrator::velocity_response`] of `k` loads at once, `df1` row-major `n x k` (row `i`
    /// the `k` loads of equation `i`): each column the same bits as its own call
    /// ([`Skyline::solve_many_in_place`]).
    pub fn velocity_responses(
        &mut self,
        dt: f64,
        df1: &mut [f64],
        k: usize,
    ) -> Result<(), StructureError> {
        let slot = self.slot_for(dt)?;
        let (af, gamma) = (self.af, self.gamma);
        for x in df1.iter_mut() {
            *x *= 1.0 - af;
        }
        self.slots[slot].lu.solve_many_in_place(df1, k);
        for x in df1.iter_mut() {
            *x *= gamma * dt;
        }
        Ok(())
    }

    /// Advance (u, v, a) by dt with loads f0 (start) and f1 (end). No allocation.
    #[allow(clippy::too_many_arguments)]
    pub fn step(
        &mut self,
        u: &mut [f64],
        v: &mut [f64],
        a: &mut [f64],
        f0: &[f64],
        f1: &[f64],
        dt: f64,
    ) -> Result<(), StructureError> {
        let slot = self.slot_for(dt)?;
        let (am, af, beta, gamma) = (self.am, self.af, self.beta, self.gamma);
        let h = dt * dt * (0.5 - beta);
        for i in 0..u.len() {
            let up = u[i] + dt * v[i] + h * a[i];
            // K is applied to (1-af) u_pred + af u
            self.rhs[i] = (1.0 - af) * up + af * u[i];
            u[i] = up; // u holds the predictor from here on
        }
        self.k.matvec(&self.rhs, &mut self.u_pred);
        for i in 0..u.len() {
            self.rhs[i] = (1.0 - af) * f1[i] + af * f0[i] - self.u_pred[i];
        }
        if am != 0.0 {
            self.m.matvec_add(-am, a, &mut self.rhs);
        }
        self.slots[slot].lu.solve_in_place(&mut self.rhs);
        for i in 0..u.len() {
            let a1 = self.rhs[i];
            u[i] += beta * dt * dt * a1;
            v[i] += dt * ((1.0 - gamma) * a[i] + gamma * a1);
            a[i] = a1;
        }
        self.stats.steps += 1;
        Ok(())
    }
}
