//! Two-mass spring-damper oscillator split at the coupling spring.
//!
//! ```text
//!  wall |--k1,c1--[m1]--kc,cc--[m2]--k2,c2--| wall
//!              u1 ->          u2 ->
//! m1 u1'' + c1 u1' + k1 u1 + kc (u1 - u2) + cc (u1' - u2') = 0
//! m2 u2'' + c2 u2' + k2 u2 + kc (u2 - u1) + cc (u2' - u1') = 0
//! ```
//!
//! **Split.** Participant A ([`TwoMassA`], model identifier `two_mass_a`) is mass 1 together with
//! the coupling spring and damper: inputs `x[1]` = u2 and `x[2]` = v2, output `y[1]` = the
//! coupling force on mass 2, kc (u1 - u2) + cc (v1 - v2). Participant B ([`TwoMassB`],
//! `two_mass_b`) is mass 2: input `y[1]` (the force), outputs `x[1]` = u2, `x[2]` = v2. A also
//! outputs `u1`, `v1` for recording.
//!
//! **Time integration.** Each side integrates its own single dof with the trapezoidal rule on
//! the first-order form (identical to Newmark's average-acceleration rule, order 2, A-stable),
//! implicit in its own dof and solved exactly ([`trapezoidal_step`]). The input enters as a
//! linear function over the step: `input(t) = value + derivative (t - t_i)` when the host set a
//! first derivative with `fmi2SetRealInputDerivatives`, the value held constant otherwise (which
//! makes the coupled scheme first order only: the tests show both). Setting a value with
//! `fmi2SetReal` clears its derivative (as in the oscillator test model), so a host sets the value
//! first and the derivative after it. After a step the held value is advanced to the end of the
//! step along its derivative.
//!
//! **Outputs.** A's `y[1]` is evaluated from A's current u1, v1 and the current input values; right
//! after a step those are the end-of-step values, right after `fmi2ExitInitializationMode` they
//! are the initial ones (with whatever inputs the host set), so the output is valid before the
//! first step. It depends directly on `x[1]`, `x[2]` (declared in ModelStructure). B's outputs
//! depend on its state only.
//!
//! **Reference solutions.** [`closed_form`] is the exact solution of the linear 2-dof system
//! (undamped: modal superposition from the 2x2 generalised eigenproblem; damped: the matrix
//! exponential of the 4x4 first-order system by scaling and squaring). [`monolithic`] applies the
//! same trapezoidal rule to the full coupled system: that is the solution a converged implicit
//! coupling with linear interpolation of both interface quantities reproduces, because the
//! trapezoidal rule only samples the interface at the window ends, where both sides then agree.
//!
//! **Defaults.** m1 = m2 = 1, k1 = k2 = 1, kc = 10, no damping, u1_0 = 1, all other initial values
//! 0. The eigenfrequencies are then omega_1 = sqrt(k/m) = 1 (in phase) and omega_2 =
//! sqrt((k + 2 kc)/m) = sqrt(21) = 4.58 (anti-phase); the response mixes both with equal
//! amplitude, and the stiff coupling spring (kc = 10 k) makes the coupling strong enough that
//! explicit schemes lose stability at moderate steps.

use crate::{finite, non_negative, positive};
use fmi2_slave::bytes::{Reader, Writer};
use fmi2_slave::{
    DefaultExperiment, InstantiateContext, Log, LogLevel, Model, ModelDescription, ModelError,
    StepOutcome, Value, ValueRef, VarType, Variability, Variable,
};
use std::path::Path;

/// Value references of participant A (mass 1 and the coupling spring/damper).
pub mod vr_a {
    pub const M1: u32 = 1;
    pub const K1: u32 = 2;
    pub const C1: u32 = 3;
    pub const KC: u32 = 4;
    pub const CC: u32 = 5;
    pub const U1_0: u32 = 6;
    pub const V1_0: u32 = 7;
    /// `x[1]` (u2) at `X`, `x[2]` (v2) at `X + 1`: inputs.
    pub const X: u32 = 10;
    /// `y[1]`: the coupling force on mass 2 (output).
    pub const Y: u32 = 20;
    pub const U1: u32 = 30;
    pub const V1: u32 = 31;
}

/// Value references of participant B (mass 2).
pub mod vr_b {
    pub const M2: u32 = 1;
    pub const K2: u32 = 2;
    pub const C2: u32 = 3;
    pub const U2_0: u32 = 4;
    pub const V2_0: u32 = 5;
    /// `x[1]` (u2) at `X`, `x[2]` (v2) at `X + 1`: outputs.
    pub const X: u32 = 10;
    /// `y[1]`: the coupling force on mass 2 (input).
    pub const Y: u32 = 20;
}

/// Parameters of the whole system; each participant uses and exposes its own part.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Params {
    pub m1: f64,
    pub m2: f64,
    pub k1: f64,
    pub k2: f64,
    pub kc: f64,
    pub c1: f64,
    pub c2: f64,
    pub cc: f64,
    pub u1_0: f64,
    pub v1_0: f64,
    pub u2_0: f64,
    pub v2_0: f64,
}

impl Default for Params {
    /// The two-frequency case of the module doc (omega = 1 and sqrt(21), undamped).
    fn default() -> Self {
        Params {
            m1: 1.0,
            m2: 1.0,
            k1: 1.0,
            k2: 1.0,
            kc: 10.0,
            c1: 0.0,
            c2: 0.0,
            cc: 0.0,
            u1_0: 1.0,
            v1_0: 0.0,
            u2_0: 0.0,
            v2_0: 0.0,
        }
    }
}

impl Params {
    /// Masses > 0, stiffnesses and dampings >= 0, finite initial values.
    pub fn validate(&self) -> Result<(), ModelError> {
        positive("m1", self.m1)?;
        positive("m2", self.m2)?;
        non_negative("k1", self.k1)?;
        non_negative("k2", self.k2)?;
        non_negative("kc", self.kc)?;
        non_negative("c1", self.c1)?;
        non_negative("c2", self.c2)?;
        non_negative("cc", self.cc)?;
        finite("u1_0", self.u1_0)?;
        finite("v1_0", self.v1_0)?;
        finite("u2_0", self.u2_0)?;
        finite("v2_0", self.v2_0)?;
        Ok(())
    }

    /// The first-order system x' = A x for x = (u1, v1, u2, v2).
    pub fn system_matrix(&self) -> Mat4 {
        let p = self;
        [
            [0.0, 1.0, 0.0, 0.0],
            [
                -(p.k1 + p.kc) / p.m1,
                -(p.c1 + p.cc) / p.m1,
                p.kc / p.m1,
                p.cc / p.m1,
            ],
            [0.0, 0.0, 0.0, 1.0],
            [
                p.kc / p.m2,
                p.cc / p.m2,
                -(p.k2 + p.kc) / p.m2,
                -(p.c2 + p.cc) / p.m2,
            ],
        ]
    }

    /// (u1, v1, u2, v2) at t = 0.
    pub fn initial_state(&self) -> [f64; 4] {
        [self.u1_0, self.v1_0, self.u2_0, self.v2_0]
    }

    /// The coupling force on mass 2.
    pub fn coupling_force(&self, u1: f64, v1: f64, u2: f64, v2: f64) -> f64 {
        self.kc * (u1 - u2) + self.cc * (v1 - v2)
    }
}

/// A 4x4 matrix, row-major.
pub type Mat4 = [[f64; 4]; 4];

fn mat_mul(a: &Mat4, b: &Mat4) -> Mat4 {
    let mut c = [[0.0; 4]; 4];
    for i in 0..4 {
        for j in 0..4 {
            c[i][j] = (0..4).map(|k| a[i][k] * b[k][j]).sum();
        }
    }
    c
}

fn mat_vec(a: &Mat4, x: &[f64; 4]) -> [f64; 4] {
    let mut y = [0.0; 4];
    for (yi, row) in y.iter_mut().zip(a) {
        *yi = row.iter().zip(x).map(|(r, x)| r * x).sum();
    }
    y
}

const IDENTITY: Mat4 = [
    [1.0, 0.0, 0.0, 0.0],
    [0.0, 1.0, 0.0, 0.0],
    [0.0, 0.0, 1.0, 0.0],
    [0.0, 0.0, 0.0, 1.0],
];

/// exp(A) by scaling and squaring: A is scaled by 2^-s until its 1-norm is <= 1/4, the
/// exponential of the scaled matrix is the Taylor series to degree 20 (truncation error
/// (1/4)^21 / 21! ~ 1e-32, far below rounding), then squared s times. For the oscillatory
/// matrices here the squarings lose about s bits relative to the solution size, which stays far
/// below the 1e-10 the tests ask for (s is about 10 at t = 10).
pub fn expm4(a: &Mat4) -> Mat4 {
    let norm = (0..4)
        .map(|j| (0..4).map(|i| a[i][j].abs()).sum::<f64>())
        .fold(0.0, f64::max);
    let s = if norm > 0.25 {
        (norm / 0.25).log2().ceil() as i32
    } else {
        0
    };
    let scale = 0.5f64.powi(s);
    let mut b = *a;
    for row in b.iter_mut() {
        for x in row.iter_mut() {
            *x *= scale;
        }
    }
    // Horner: I + B (I + B/2 (I + B/3 (... (I + B/20))))
    let mut e = IDENTITY;
    for k in (1..=20).rev() {
        let be = mat_mul(&b, &e);
        for i in 0..4 {
            for j in 0..4 {
                e[i][j] = IDENTITY[i][j] + be[i][j] / k as f64;
            }
        }
    }
    for _ in 0..s {
        e = mat_mul(&e, &e);
    }
    e
}

/// Exact solution (u1, v1, u2, v2) at time t of the free response from the initial values in
/// `p` (which must satisfy [`Params::validate`]). Undamped systems use modal superposition
/// (exact up to rounding at any t); damped ones the matrix exponential [`expm4`].
pub fn closed_form(p: &Params, t: f64) -> (f64, f64, f64, f64) {
    let x = if p.c1 == 0.0 && p.c2 == 0.0 && p.cc == 0.0 {
        modal_solution(p, t)
    } else {
        expm_solution(p, t)
    };
    (x[0], x[1], x[2], x[3])
}

fn expm_solution(p: &Params, t: f64) -> [f64; 4] {
    let mut at = p.system_matrix();
    for row in at.iter_mut() {
        for x in row.iter_mut() {
            *x *= t;
        }
    }
    mat_vec(&expm4(&at), &p.initial_state())
}

/// Undamped free response by modes: with y = M^(1/2) u the system is y'' + S y = 0 with S =
/// M^(-1/2) K M^(-1/2) symmetric; its eigenvectors come from one Jacobi rotation (angle
/// atan2(2 s12, s11 - s22) / 2, well conditioned even for nearly equal frequencies) and the
/// eigenvalues from the Rayleigh quotients.
fn modal_solution(p: &Params, t: f64) -> [f64; 4] {
    let (r1, r2) = (p.m1.sqrt(), p.m2.sqrt());
    let s11 = (p.k1 + p.kc) / p.m1;
    let s22 = (p.k2 + p.kc) / p.m2;
    let s12 = -p.kc / (r1 * r2);
    let theta = 0.5 * (2.0 * s12).atan2(s11 - s22);
    let (sn, cs) = theta.sin_cos();
    let modes = [[cs, sn], [-sn, cs]];
    let y0 = [r1 * p.u1_0, r2 * p.u2_0];
    let w0 = [r1 * p.v1_0, r2 * p.v2_0];
    let mut y = [0.0; 2];
    let mut w = [0.0; 2];
    for q in &modes {
        let lambda = q[0] * q[0] * s11 + 2.0 * q[0] * q[1] * s12 + q[1] * q[1] * s22;
        let omega = lambda.max(0.0).sqrt();
        let eta0 = q[0] * y0[0] + q[1] * y0[1];
        let deta0 = q[0] * w0[0] + q[1] * w0[1];
        let (so, co) = (omega * t).sin_cos();
        // sin(omega t) / omega, with its limit t for a rigid-body mode (k1 = k2 = 0).
        let sinc = if omega == 0.0 { t } else { so / omega };
        let eta = eta0 * co + deta0 * sinc;
        let deta = -eta0 * omega * so + deta0 * co;
        for k in 0..2 {
            y[k] += q[k] * eta;
            w[k] += q[k] * deta;
        }
    }
    [y[0] / r1, w[0] / r1, y[1] / r2, w[1] / r2]
}

/// One trapezoidal step (= Newmark average acceleration) of the single dof
/// m u'' + c u' + k u = f(t), with f linear from `f0` at the start to `f1` at the end of the step:
///
/// ```text
/// u1 = u0 + h/2 (v0 + v1)
/// m (v1 - v0) = h/2 (f0 + f1 - c (v0 + v1) - k (u0 + u1))
/// ```
///
/// Eliminating u1 gives one linear equation for s = v0 + v1, solved exactly:
/// s (m + h c/2 + h^2 k/4) = 2 m v0 + h (f0 + f1)/2 - h k u0.
#[allow(clippy::too_many_arguments)]
pub fn trapezoidal_step(
    m: f64,
    c: f64,
    k: f64,
    u0: f64,
    v0: f64,
    f0: f64,
    f1: f64,
    h: f64,
) -> (f64, f64) {
    let s =
        (2.0 * m * v0 + 0.5 * h * (f0 + f1) - h * k * u0) / (m + 0.5 * h * c + 0.25 * h * h * k);
    (u0 + 0.5 * h * s, s - v0)
}

/// Solve the 4x4 system a x = b by Gaussian elimination with partial pivoting (the matrices are
/// I - h/2 A, non-singular for every h > 0 since A has no eigenvalue with positive real part).
fn solve4(mut a: Mat4, mut b: [f64; 4]) -> [f64; 4] {
    for k in 0..4 {
        let piv = (k..4)
            .max_by(|&i, &j| a[i][k].abs().total_cmp(&a[j][k].abs()))
            .unwrap_or(k);
        a.swap(k, piv);
        b.swap(k, piv);
        for i in k + 1..4 {
            let l = a[i][k] / a[k][k];
            for j in k..4 {
                a[i][j] -= l * a[k][j];
            }
            b[i] -= l * b[k];
        }
    }
    let mut x = [0.0; 4];
    for i in (0..4).rev() {
        let s: f64 = (i + 1..4).map(|j| a[i][j] * x[j]).sum();
        x[i] = (b[i] - s) / a[i][i];
    }
    x
}

/// One trapezoidal step of the full system: (I - h/2 A) x1 = (I + h/2 A) x0.
pub fn monolithic_step(p: &Params, x: &[f64; 4], h: f64) -> [f64; 4] {
    let a = p.system_matrix();
    let mut lhs = IDENTITY;
    let mut rhs_m = IDENTITY;
    for i in 0..4 {
        for j in 0..4 {
            lhs[i][j] -= 0.5 * h * a[i][j];
            rhs_m[i][j] += 0.5 * h * a[i][j];
        }
    }
    solve4(lhs, mat_vec(&rhs_m, x))
}

/// The trapezoidal rule on the full coupled system from t = 0 to `t_end` with step `h` (a last
/// shorter step lands on `t_end` if it is not a multiple of `h`). Returns (t, [u1, v1, u2, v2])
/// including t = 0.
pub fn monolithic(p: &Params, h: f64, t_end: f64) -> Vec<(f64, [f64; 4])> {
    let mut x = p.initial_state();
    let mut out = vec![(0.0, x)];
    let n_full = ((t_end / h) * (1.0 + 1e-12)).floor() as usize;
    for k in 0..n_full {
        x = monolithic_step(p, &x, h);
        out.push(((k + 1) as f64 * h, x));
    }
    let rest = t_end - n_full as f64 * h;
    if rest > 1e-12 * h {
        x = monolithic_step(p, &x, rest);
        out.push((t_end, x));
    }
    out
}

/// A Real input that is linear over a step: `value` at the model's current time, `slope` its
/// first derivative (0 unless the host set one).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct LinearInput {
    pub value: f64,
    pub slope: f64,
}

impl LinearInput {
    fn at(&self, dt: f64) -> f64 {
        self.value + self.slope * dt
    }
    /// Move to the end of a step of length `h` (the value stays current, the slope is kept).
    fn advance(&mut self, h: f64) {
        self.value = self.at(h);
    }
}

fn write_input(w: &mut Writer, i: &LinearInput) {
    w.f64(i.value).f64(i.slope);
}

fn read_input(r: &mut Reader<'_>) -> Result<LinearInput, String> {
    Ok(LinearInput {
        value: r.f64()?,
        slope: r.f64()?,
    })
}

fn experiment() -> DefaultExperiment {
    DefaultExperiment {
        start_time: 0.0,
        stop_time: 20.0,
        step_size: 0.01,
        tolerance: None,
    }
}

fn par(name: &str, r: ValueRef, x: f64, d: &str, unit: &str) -> Variable {
    Variable::parameter(name, r, Value::Real(x), Variability::Fixed)
        .with_description(d)
        .with_unit(unit)
}

fn log_step(log: &dyn Log, msg: impl FnOnce() -> String) {
    if log.enabled("logStep") {
        log.log(LogLevel::Info, "logStep", &msg());
    }
}

/// The time-varying part of participant A.
#[derive(Debug, Clone, PartialEq)]
pub struct StateA {
    pub t: f64,
    pub u1: f64,
    pub v1: f64,
    /// `x[1]` = u2 and `x[2]` = v2.
    pub x: [LinearInput; 2],
}

/// Participant A: mass 1 with its wall spring/damper and the coupling spring/damper.
pub struct TwoMassA {
    params: Params,
    state: StateA,
}

impl TwoMassA {
    /// A fresh instance (parameters at their defaults, state at t = 0).
    pub fn new() -> Self {
        let p = Params::default();
        TwoMassA {
            params: p,
            state: StateA {
                t: 0.0,
                u1: p.u1_0,
                v1: p.v1_0,
                x: [
                    LinearInput {
                        value: p.u2_0,
                        slope: 0.0,
                    },
                    LinearInput {
                        value: p.v2_0,
                        slope: 0.0,
                    },
                ],
            },
        }
    }

    pub fn params(&self) -> &Params {
        &self.params
    }

    /// `y[1]` from the current state and input values.
    pub fn force(&self) -> f64 {
        let s = &self.state;
        self.params
            .coupling_force(s.u1, s.v1, s.x[0].value, s.x[1].value)
    }
}

impl Default for TwoMassA {
    fn default() -> Self {
        Self::new()
    }
}

impl Model for TwoMassA {
    type State = StateA;
    const STATE_FORMAT_VERSION: u32 = 1;

    fn describe(_resources: Option<&Path>) -> Result<ModelDescription, ModelError> {
        use vr_a::*;
        let p = Params::default();
        let variables = vec![
            par("m1", M1, p.m1, "mass 1", "kg"),
            par("k1", K1, p.k1, "stiffness of the spring from mass 1 to the left wall", "N/m"),
            par("c1", C1, p.c1, "damping of the damper from mass 1 to the left wall", "N.s/m"),
            par("kc", KC, p.kc, "coupling spring stiffness", "N/m"),
            par("cc", CC, p.cc, "coupling damper", "N.s/m"),
            par("u1_0", U1_0, p.u1_0, "initial displacement of mass 1", "m"),
            par("v1_0", V1_0, p.v1_0, "initial velocity of mass 1", "m/s"),
            Variable::input("x[1]", X, Value::Real(p.u2_0))
                .with_description("u2, displacement of mass 2 (linear over the step with its derivative)")
                .with_unit("m"),
            Variable::input("x[2]", X + 1, Value::Real(p.v2_0))
                .with_description("v2, velocity of mass 2 (linear over the step with its derivative)")
                .with_unit("m/s"),
            Variable::output("y[1]", Y, VarType::Real)
                .with_description("coupling force on mass 2, kc (u1 - u2) + cc (v1 - v2), from the current state and inputs")
                .with_unit("N")
                .with_dependencies(Some(vec![X, X + 1])),
            Variable::output("u1", U1, VarType::Real)
                .with_description("displacement of mass 1")
                .with_unit("m"),
            Variable::output("v1", V1, VarType::Real)
                .with_description("velocity of mass 1")
                .with_unit("m/s"),
        ];
        let d = ModelDescription {
            model_name: "two_mass_a".into(),
            model_identifier: "two_mass_a".into(),
            description: "Two-mass benchmark, participant A: mass 1 and the coupling spring/damper (trapezoidal rule; test model)".into(),
            generation_tool: "bubble-cosim fmi2_slave".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            can_interpolate_inputs: true,
            provides_directional_derivative: false,
            log_categories: vec![("logStep".into(), "Per-step messages".into())],
            default_experiment: experiment(),
            variables,
            resources_identity: String::new(),
        };
        d.check()?;
        Ok(d)
    }

    fn instantiate(_ctx: InstantiateContext<'_>) -> Result<Self, ModelError> {
        Ok(TwoMassA::new())
    }

    fn get_real(&self, r: ValueRef) -> Result<f64, ModelError> {
        use vr_a::*;
        let p = &self.params;
        let s = &self.state;
        Ok(match r {
            M1 => p.m1,
            K1 => p.k1,
            C1 => p.c1,
            KC => p.kc,
            CC => p.cc,
            U1_0 => p.u1_0,
            V1_0 => p.v1_0,
            X => s.x[0].value,
            r if r == X + 1 => s.x[1].value,
            Y => self.force(),
            U1 => s.u1,
            V1 => s.v1,
            _ => return Err(ModelError::new(format!("no Real {r}"))),
        })
    }

    fn set_real(&mut self, r: ValueRef, x: f64) -> Result<(), ModelError> {
        use vr_a::*;
        let p = &mut self.params;
        match r {
            M1 => p.m1 = positive("m1", x)?,
            K1 => p.k1 = non_negative("k1", x)?,
            C1 => p.c1 = non_negative("c1", x)?,
            KC => p.kc = non_negative("kc", x)?,
            CC => p.cc = non_negative("cc", x)?,
            U1_0 => p.u1_0 = finite("u1_0", x)?,
            V1_0 => p.v1_0 = finite("v1_0", x)?,
            r if r == X || r == X + 1 => {
                let name = if r == X { "x[1]" } else { "x[2]" };
                self.state.x[(r - X) as usize] = LinearInput {
                    value: finite(name, x)?,
                    slope: 0.0,
                };
            }
            _ => return Err(ModelError::new(format!("no settable Real {r}"))),
        }
        Ok(())
    }

    fn set_real_input_derivative(
        &mut self,
        r: ValueRef,
        order: i32,
        x: f64,
    ) -> Result<(), ModelError> {
        use vr_a::X;
        match (r, order) {
            (r, 1) if r == X || r == X + 1 => {
                self.state.x[(r - X) as usize].slope = finite("input derivative", x)?;
                Ok(())
            }
            _ => Err(ModelError::new(format!(
                "only first derivatives of x[1], x[2] are used (vr {r}, order {order})"
            ))),
        }
    }

    fn setup_experiment(&mut self, start: f64, _stop: Option<f64>, _tol: Option<f64>) {
        self.state.t = start;
    }

    fn exit_initialization_mode(&mut self, _log: &dyn Log) -> Result<(), ModelError> {
        self.params.validate()?;
        self.state.u1 = self.params.u1_0;
        self.state.v1 = self.params.v1_0;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &dyn Log) -> Result<StepOutcome, ModelError> {
        let p = self.params;
        let s = &mut self.state;
        // Mass 1 sees k1 + kc and c1 + cc on its own dof and kc u2(t) + cc v2(t) as the load.
        let load = |dt: f64| p.kc * s.x[0].at(dt) + p.cc * s.x[1].at(dt);
        let (f0, f1) = (load(0.0), load(h));
        let (u1, v1) = trapezoidal_step(p.m1, p.c1 + p.cc, p.k1 + p.kc, s.u1, s.v1, f0, f1, h);
        s.u1 = u1;
        s.v1 = v1;
        for x in s.x.iter_mut() {
            x.advance(h);
        }
        s.t = t + h;
        log_step(log, || format!("t = {}: u1 = {u1}, v1 = {v1}", t + h));
        Ok(StepOutcome::Complete)
    }

    fn reset(&mut self) -> Result<(), ModelError> {
        *self = TwoMassA::new();
        Ok(())
    }

    fn time(&self) -> f64 {
        self.state.t
    }

    fn get_state(&self) -> StateA {
        self.state.clone()
    }

    fn set_state(&mut self, s: &StateA) {
        self.state = s.clone();
    }

    fn serialize_state(s: &StateA) -> Vec<u8> {
        let mut w = Writer::new();
        w.f64(s.t).f64(s.u1).f64(s.v1);
        for x in &s.x {
            write_input(&mut w, x);
        }
        w.finish()
    }

    fn deserialize_state(b: &[u8]) -> Result<StateA, ModelError> {
        let mut r = Reader::new(b);
        (|| -> Result<StateA, String> {
            let s = StateA {
                t: r.f64()?,
                u1: r.f64()?,
                v1: r.f64()?,
                x: [read_input(&mut r)?, read_input(&mut r)?],
            };
            r.finish()?;
            Ok(s)
        })()
        .map_err(ModelError::new)
    }
}

/// The time-varying part of participant B.
#[derive(Debug, Clone, PartialEq)]
pub struct StateB {
    pub t: f64,
    pub u2: f64,
    pub v2: f64,
    /// `y[1]`, the force on mass 2.
    pub y: LinearInput,
}

/// Participant B: mass 2 with its wall spring/damper, loaded by the coupling force.
pub struct TwoMassB {
    params: Params,
    state: StateB,
}

impl TwoMassB {
    /// A fresh instance (parameters at their defaults, state at t = 0).
    pub fn new() -> Self {
        let p = Params::default();
        TwoMassB {
            params: p,
            state: StateB {
                t: 0.0,
                u2: p.u2_0,
                v2: p.v2_0,
                y: LinearInput::default(),
            },
        }
    }

    pub fn params(&self) -> &Params {
        &self.params
    }
}

impl Default for TwoMassB {
    fn default() -> Self {
        Self::new()
    }
}

impl Model for TwoMassB {
    type State = StateB;
    const STATE_FORMAT_VERSION: u32 = 1;

    fn describe(_resources: Option<&Path>) -> Result<ModelDescription, ModelError> {
        use vr_b::*;
        let p = Params::default();
        let variables = vec![
            par("m2", M2, p.m2, "mass 2", "kg"),
            par(
                "k2",
                K2,
                p.k2,
                "stiffness of the spring from mass 2 to the right wall",
                "N/m",
            ),
            par(
                "c2",
                C2,
                p.c2,
                "damping of the damper from mass 2 to the right wall",
                "N.s/m",
            ),
            par("u2_0", U2_0, p.u2_0, "initial displacement of mass 2", "m"),
            par("v2_0", V2_0, p.v2_0, "initial velocity of mass 2", "m/s"),
            Variable::input("y[1]", Y, Value::Real(0.0))
                .with_description(
                    "coupling force on mass 2 (linear over the step with its derivative)",
                )
                .with_unit("N"),
            Variable::output("x[1]", X, VarType::Real)
                .with_description("u2, displacement of mass 2")
                .with_unit("m"),
            Variable::output("x[2]", X + 1, VarType::Real)
                .with_description("v2, velocity of mass 2")
                .with_unit("m/s"),
        ];
        let d = ModelDescription {
            model_name: "two_mass_b".into(),
            model_identifier: "two_mass_b".into(),
            description: "Two-mass benchmark, participant B: mass 2 (trapezoidal rule; test model)"
                .into(),
            generation_tool: "bubble-cosim fmi2_slave".into(),
            version: env!("CARGO_PKG_VERSION").into(),
            can_interpolate_inputs: true,
            provides_directional_derivative: false,
            log_categories: vec![("logStep".into(), "Per-step messages".into())],
            default_experiment: experiment(),
            variables,
            resources_identity: String::new(),
        };
        d.check()?;
        Ok(d)
    }

    fn instantiate(_ctx: InstantiateContext<'_>) -> Result<Self, ModelError> {
        Ok(TwoMassB::new())
    }

    fn get_real(&self, r: ValueRef) -> Result<f64, ModelError> {
        use vr_b::*;
        let p = &self.params;
        let s = &self.state;
        Ok(match r {
            M2 => p.m2,
            K2 => p.k2,
            C2 => p.c2,
            U2_0 => p.u2_0,
            V2_0 => p.v2_0,
            Y => s.y.value,
            X => s.u2,
            r if r == X + 1 => s.v2,
            _ => return Err(ModelError::new(format!("no Real {r}"))),
        })
    }

    fn set_real(&mut self, r: ValueRef, x: f64) -> Result<(), ModelError> {
        use vr_b::*;
        let p = &mut self.params;
        match r {
            M2 => p.m2 = positive("m2", x)?,
            K2 => p.k2 = non_negative("k2", x)?,
            C2 => p.c2 = non_negative("c2", x)?,
            U2_0 => p.u2_0 = finite("u2_0", x)?,
            V2_0 => p.v2_0 = finite("v2_0", x)?,
            Y => {
                self.state.y = LinearInput {
                    value: finite("y[1]", x)?,
                    slope: 0.0,
                }
            }
            _ => return Err(ModelError::new(format!("no settable Real {r}"))),
        }
        Ok(())
    }

    fn set_real_input_derivative(
        &mut self,
        r: ValueRef,
        order: i32,
        x: f64,
    ) -> Result<(), ModelError> {
        match (r, order) {
            (vr_b::Y, 1) => {
                self.state.y.slope = finite("input derivative", x)?;
                Ok(())
            }
            _ => Err(ModelError::new(format!(
                "only the first derivative of y[1] is used (vr {r}, order {order})"
            ))),
        }
    }

    fn setup_experiment(&mut self, start: f64, _stop: Option<f64>, _tol: Option<f64>) {
        self.state.t = start;
    }

    fn exit_initialization_mode(&mut self, _log: &dyn Log) -> Result<(), ModelError> {
        self.params.validate()?;
        self.state.u2 = self.params.u2_0;
        self.state.v2 = self.params.v2_0;
        Ok(())
    }

    fn do_step(&mut self, t: f64, h: f64, log: &dyn Log) -> Result<StepOutcome, ModelError> {
        let p = self.params;
        let s = &mut self.state;
        let (f0, f1) = (s.y.at(0.0), s.y.at(h));
        let (u2, v2) = trapezoidal_step(p.m2, p.c2, p.k2, s.u2, s.v2, f0, f1, h);
        s.u2 = u2;
        s.v2 = v2;
        s.y.advance(h);
        s.t = t + h;
        log_step(log, || format!("t = {}: u2 = {u2}, v2 = {v2}", t + h));
        Ok(StepOutcome::Complete)
    }

    fn reset(&mut self) -> Result<(), ModelError> {
        *self = TwoMassB::new();
        Ok(())
    }

    fn time(&self) -> f64 {
        self.state.t
    }

    fn get_state(&self) -> StateB {
        self.state.clone()
    }

    fn set_state(&mut self, s: &StateB) {
        self.state = s.clone();
    }

    fn serialize_state(s: &StateB) -> Vec<u8> {
        let mut w = Writer::new();
        w.f64(s.t).f64(s.u2).f64(s.v2);
        write_input(&mut w, &s.y);
        w.finish()
    }

    fn deserialize_state(b: &[u8]) -> Result<StateB, ModelError> {
        let mut r = Reader::new(b);
        (|| -> Result<StateB, String> {
            let s = StateB {
                t: r.f64()?,
                u2: r.f64()?,
                v2: r.f64()?,
                y: read_input(&mut r)?,
            };
            r.finish()?;
            Ok(s)
        })()
        .map_err(ModelError::new)
    }
}

#[cfg(test)]
mod tests;
