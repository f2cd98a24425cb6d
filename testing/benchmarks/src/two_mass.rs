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

use crate::{finite, non_negative, positive, scalar_input};
use fmi2_slave::bytes::{Decode, Encode, Reader, Writer};
use fmi2_slave::{
    Adapter, AdapterState, Config, DefaultExperiment, Fmu, Log, LogLevel, ModelDescription,
    ModelError, StepOutcome, Table, ValueRef, VarType,
};
use std::marker::PhantomData;
use std::path::Path;
use std::sync::Arc;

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

/// The parameters of [`Params`], each declared once: its field ([`Param::field`]) and its FMI
/// name, rule, description and unit ([`Param::row`]), from which the participants' variable
/// tables, the checks of `fmi2SetReal` and [`Params::validate`] derive.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Param {
    M1,
    M2,
    K1,
    K2,
    Kc,
    C1,
    C2,
    Cc,
    U1Start,
    V1Start,
    U2Start,
    V2Start,
}

/// A parameter's declaration.
pub struct Row {
    /// The FMI name.
    pub name: &'static str,
    /// The rule a value must satisfy (finite and > 0, >= 0, or finite).
    rule: fn(&str, f64) -> Result<f64, ModelError>,
    pub description: &'static str,
    pub unit: &'static str,
}

impl Param {
    /// Every parameter, in the order [`Params::validate`] checks them.
    pub const ALL: &'static [Param] = &[
        Param::M1,
        Param::M2,
        Param::K1,
        Param::K2,
        Param::Kc,
        Param::C1,
        Param::C2,
        Param::Cc,
        Param::U1Start,
        Param::V1Start,
        Param::U2Start,
        Param::V2Start,
    ];

    /// Its field of [`Params`].
    pub fn field(self, p: &mut Params) -> &mut f64 {
        use Param::*;
        match self {
            M1 => &mut p.m1,
            M2 => &mut p.m2,
            K1 => &mut p.k1,
            K2 => &mut p.k2,
            Kc => &mut p.kc,
            C1 => &mut p.c1,
            C2 => &mut p.c2,
            Cc => &mut p.cc,
            U1Start => &mut p.u1_0,
            V1Start => &mut p.v1_0,
            U2Start => &mut p.u2_0,
            V2Start => &mut p.v2_0,
        }
    }

    /// Its value in `p`.
    pub fn get(self, p: &Params) -> f64 {
        *self.field(&mut { *p })
    }

    /// `x` if it satisfies the parameter's rule, else the error naming the parameter.
    pub fn check(self, x: f64) -> Result<f64, ModelError> {
        let r = self.row();
        (r.rule)(r.name, x)
    }

    /// Its declaration.
    pub fn row(self) -> Row {
        use Param::*;
        type Rule = fn(&str, f64) -> Result<f64, ModelError>;
        let (name, rule, description, unit): (_, Rule, _, _) = match self {
            M1 => ("m1", positive, "mass 1", "kg"),
            M2 => ("m2", positive, "mass 2", "kg"),
            K1 => (
                "k1",
                non_negative,
                "stiffness of the spring from mass 1 to the left wall",
                "N/m",
            ),
            K2 => (
                "k2",
                non_negative,
                "stiffness of the spring from mass 2 to the right wall",
                "N/m",
            ),
            Kc => ("kc", non_negative, "coupling spring stiffness", "N/m"),
            C1 => (
                "c1",
                non_negative,
                "damping of the damper from mass 1 to the left wall",
                "N.s/m",
            ),
            C2 => (
                "c2",
                non_negative,
                "damping of the damper from mass 2 to the right wall",
                "N.s/m",
            ),
            Cc => ("cc", non_negative, "coupling damper", "N.s/m"),
            U1Start => ("u1_0", finite, "initial displacement of mass 1", "m"),
            V1Start => ("v1_0", finite, "initial velocity of mass 1", "m/s"),
            U2Start => ("u2_0", finite, "initial displacement of mass 2", "m"),
            V2Start => ("v2_0", finite, "initial velocity of mass 2", "m/s"),
        };
        Row {
            name,
            rule,
            description,
            unit,
        }
    }
}

impl Params {
    /// Masses > 0, stiffnesses and dampings >= 0, finite initial values.
    pub fn validate(&self) -> Result<(), ModelError> {
        for &q in Param::ALL {
            q.check(q.get(self))?;
        }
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

fn experiment() -> DefaultExperiment {
    DefaultExperiment {
        start_time: 0.0,
        stop_time: 20.0,
        step_size: 0.01,
        tolerance: None,
    }
}

/// Keys of a participant's variable table.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Key {
    /// A parameter.
    Param(Param),
    /// Input `k` (0-based) of the participant's input array (A's `x[k + 1]`, B's `y[k + 1]`).
    In(usize),
    /// A's `y[1]`: the coupling force on mass 2.
    Force,
    /// The displacement of the participant's own mass (A's `u1`, B's `x[1]`).
    U,
    /// Its velocity (A's `v1`, B's `x[2]`).
    V,
}

/// What tells the two participants apart; [`Mass`] is the rest, the same for both: one mass
/// integrated by [`trapezoidal_step`] under a load that is linear in its inputs.
pub trait Side: Send + Sync + 'static {
    /// The model identifier.
    const ID: &'static str;
    /// The modelDescription's description.
    const DESCRIPTION: &'static str;
    /// Its parameters, with the value references 1, 2, ... in this order.
    const PARAMS: &'static [Param];
    /// The parameters of its mass's initial displacement and velocity.
    const INITIAL: [Param; 2];
    /// Its inputs: the base name, the first value reference and the count.
    const INPUTS: (&'static str, ValueRef, usize);
    /// The names of its displacement and velocity (in the step log).
    const DOF: [&'static str; 2];
    /// The error text of an input derivative it does not use.
    const DERIVATIVES: &'static str;
    /// The start values of its inputs.
    fn input_start(p: &Params) -> Vec<f64>;
    /// Declare its inputs and outputs (after the parameters).
    fn declare_io(t: &mut Table<Key>, p: &Params);
    /// Mass, damping and stiffness on its own dof.
    fn dof(p: &Params) -> (f64, f64, f64);
    /// The load on its dof `dt` into the step, from its inputs.
    fn load(p: &Params, x: &[LinearInput], dt: f64) -> f64;
}

/// Participant A: mass 1 with its wall spring/damper and the coupling spring/damper.
pub struct SideA;

impl Side for SideA {
    const ID: &'static str = "two_mass_a";
    const DESCRIPTION: &'static str = "Two-mass benchmark, participant A: mass 1 and the coupling spring/damper (trapezoidal rule; test model)";
    const PARAMS: &'static [Param] = &[
        Param::M1,
        Param::K1,
        Param::C1,
        Param::Kc,
        Param::Cc,
        Param::U1Start,
        Param::V1Start,
    ];
    const INITIAL: [Param; 2] = [Param::U1Start, Param::V1Start];
    const INPUTS: (&'static str, ValueRef, usize) = ("x", vr_a::X, 2);
    const DOF: [&'static str; 2] = ["u1", "v1"];
    const DERIVATIVES: &'static str = "only first derivatives of x[1], x[2] are used";

    fn input_start(p: &Params) -> Vec<f64> {
        vec![p.u2_0, p.v2_0]
    }

    fn declare_io(t: &mut Table<Key>, p: &Params) {
        use vr_a::*;
        let x = Self::input_start(p);
        let u2 = "u2, displacement of mass 2 (linear over the step with its derivative)";
        scalar_input(t, Key::In(0), "x[1]", X, x[0], u2).unit("m");
        let v2 = "v2, velocity of mass 2 (linear over the step with its derivative)";
        scalar_input(t, Key::In(1), "x[2]", X + 1, x[1], v2).unit("m/s");
        let force = "coupling force on mass 2, kc (u1 - u2) + cc (v1 - v2), from the current state and inputs";
        t.output(Key::Force, "y[1]", Y, VarType::Real, force)
            .unit("N")
            .var
            .dependencies = Some(vec![X, X + 1]);
        let u1 = t.output(Key::U, "u1", U1, VarType::Real, "displacement of mass 1");
        u1.unit("m");
        let v1 = t.output(Key::V, "v1", V1, VarType::Real, "velocity of mass 1");
        v1.unit("m/s");
    }

    fn dof(p: &Params) -> (f64, f64, f64) {
        (p.m1, p.c1 + p.cc, p.k1 + p.kc)
    }

    /// Mass 1 sees k1 + kc and c1 + cc on its own dof and kc u2(t) + cc v2(t) as the load.
    fn load(p: &Params, x: &[LinearInput], dt: f64) -> f64 {
        p.kc * x[0].at(dt) + p.cc * x[1].at(dt)
    }
}

/// Participant B: mass 2 with its wall spring/damper, loaded by the coupling force.
pub struct SideB;

impl Side for SideB {
    const ID: &'static str = "two_mass_b";
    const DESCRIPTION: &'static str =
        "Two-mass benchmark, participant B: mass 2 (trapezoidal rule; test model)";
    const PARAMS: &'static [Param] = &[
        Param::M2,
        Param::K2,
        Param::C2,
        Param::U2Start,
        Param::V2Start,
    ];
    const INITIAL: [Param; 2] = [Param::U2Start, Param::V2Start];
    const INPUTS: (&'static str, ValueRef, usize) = ("y", vr_b::Y, 1);
    const DOF: [&'static str; 2] = ["u2", "v2"];
    const DERIVATIVES: &'static str = "only the first derivative of y[1] is used";

    fn input_start(_: &Params) -> Vec<f64> {
        vec![0.0]
    }

    fn declare_io(t: &mut Table<Key>, _: &Params) {
        use vr_b::*;
        let force = "coupling force on mass 2 (linear over the step with its derivative)";
        scalar_input(t, Key::In(0), "y[1]", Y, 0.0, force).unit("N");
        let u2 = "u2, displacement of mass 2";
        t.output(Key::U, "x[1]", X, VarType::Real, u2).unit("m");
        let v2 = "v2, velocity of mass 2";
        t.output(Key::V, "x[2]", X + 1, VarType::Real, v2)
            .unit("m/s");
    }

    fn dof(p: &Params) -> (f64, f64, f64) {
        (p.m2, p.c2, p.k2)
    }

    fn load(_: &Params, x: &[LinearInput], dt: f64) -> f64 {
        x[0].at(dt)
    }
}

/// The variable table and modelDescription of a participant (no resources: built in
/// [`Adapter::configure`]).
pub struct MassConfig {
    table: Table<Key>,
    description: ModelDescription,
}

impl Config for MassConfig {
    type Key = Key;
    fn declared(&self) -> (&Table<Key>, &ModelDescription) {
        (&self.table, &self.description)
    }
}

/// The time-varying part of a participant.
#[derive(Debug, Clone, PartialEq)]
pub struct MassState {
    pub t: f64,
    /// Displacement and velocity of the participant's mass (A: u1, v1; B: u2, v2).
    pub u: f64,
    pub v: f64,
    /// The inputs (A: `x[1]` = u2 and `x[2]` = v2; B: `y[1]`, the force on mass 2).
    pub x: Vec<LinearInput>,
}

impl AdapterState for MassState {
    fn time(&self) -> f64 {
        self.t
    }
}

impl Encode for MassState {
    fn encode(&self, w: &mut Writer) {
        let x: Vec<f64> = self.x.iter().flat_map(|i| [i.value, i.slope]).collect();
        w.f64(self.t).f64(self.u).f64(self.v).f64s(&x);
    }
}

impl Decode for MassState {
    fn decode(r: &mut Reader<'_>) -> Result<Self, String> {
        let (t, u, v, x) = (r.f64()?, r.f64()?, r.f64()?, r.f64s()?);
        if x.len() % 2 != 0 {
            return Err(format!("{} input numbers, not value-slope pairs", x.len()));
        }
        let x = x
            .chunks_exact(2)
            .map(|c| LinearInput {
                value: c[0],
                slope: c[1],
            })
            .collect();
        Ok(MassState { t, u, v, x })
    }
}

/// One participant of the split, on the export layer's [`Adapter`]: [`Fmu`] does the value
/// lookups, reset and state serialisation.
pub struct Mass<S> {
    params: Params,
    state: MassState,
    cfg: Arc<MassConfig>,
    side: PhantomData<fn() -> S>,
}

/// Participant A (mass 1 and the coupling spring/damper), model identifier `two_mass_a`.
pub type TwoMassA = Fmu<Mass<SideA>>;
/// Participant B (mass 2), model identifier `two_mass_b`.
pub type TwoMassB = Fmu<Mass<SideB>>;

impl<S: Side> Mass<S> {
    /// The value reference of `key` at array position `i` (for messages).
    fn vr(&self, key: Key, i: usize) -> ValueRef {
        let decls = self.cfg.table.decls();
        decls
            .iter()
            .find(|d| d.key == key)
            .map_or(0, |d| d.var.vr + i as ValueRef)
    }
}

impl<S: Side> Adapter for Mass<S> {
    type Config = MassConfig;
    type State = MassState;
    const IDENTIFIER: &'static str = S::ID;
    // 2: inside the export layer's WithParameters, sealed (1: the state's fields alone).
    const STATE_FORMAT_VERSION: u32 = 2;

    fn configure(_resources: Option<&Path>) -> Result<MassConfig, ModelError> {
        let p = Params::default();
        let mut table = Table::new(None);
        for (k, &q) in S::PARAMS.iter().enumerate() {
            let r = q.row();
            let vr = k as ValueRef + 1;
            table
                .parameter(Key::Param(q), r.name, vr, q.get(&p), r.description)
                .unit(r.unit);
        }
        S::declare_io(&mut table, &p);
        let variables = table.variables();
        let description =
            crate::description(S::ID, S::DESCRIPTION, true, false, experiment(), variables)?;
        Ok(MassConfig { table, description })
    }

    /// The parameters at their defaults, the state at t = 0.
    fn new(cfg: &Arc<MassConfig>) -> Result<Self, ModelError> {
        let p = Params::default();
        let [u, v] = S::INITIAL.map(|q| q.get(&p));
        let x = S::input_start(&p)
            .into_iter()
            .map(|value| LinearInput { value, slope: 0.0 })
            .collect();
        Ok(Mass {
            params: p,
            state: MassState { t: 0.0, u, v, x },
            cfg: cfg.clone(),
            side: PhantomData,
        })
    }

    /// A's `y[1]` is evaluated from the current state and input values.
    fn real(&self, key: Key, _: usize) -> Option<f64> {
        let s = &self.state;
        Some(match key {
            Key::Param(q) => q.get(&self.params),
            Key::In(k) => s.x.get(k)?.value,
            Key::Force => {
                let (u2, v2) = (s.x.first()?.value, s.x.get(1)?.value);
                self.params.coupling_force(s.u, s.v, u2, v2)
            }
            Key::U => s.u,
            Key::V => s.v,
        })
    }

    /// Setting an input clears its derivative.
    fn set_real(&mut self, key: Key, _: usize, x: f64) -> Result<bool, ModelError> {
        match key {
            Key::Param(q) => *q.field(&mut self.params) = q.check(x)?,
            Key::In(k) => {
                let name = format!("{}[{}]", S::INPUTS.0, k + 1);
                self.state.x[k] = LinearInput {
                    value: finite(&name, x)?,
                    slope: 0.0,
                };
            }
            Key::Force | Key::U | Key::V => return Ok(false),
        }
        Ok(true)
    }

    fn set_input_derivative(
        &mut self,
        key: Key,
        i: usize,
        order: i32,
        x: f64,
    ) -> Result<(), ModelError> {
        match (key, order) {
            (Key::In(k), 1) => {
                self.state.x[k].slope = finite("input derivative", x)?;
                Ok(())
            }
            _ => Err(ModelError::new(format!(
                "{} (vr {}, order {order})",
                S::DERIVATIVES,
                self.vr(key, i)
            ))),
        }
    }

    fn start_at(&mut self, t: f64) {
        self.state.t = t;
    }

    fn initialise(&mut self, _log: &dyn Log) -> Result<(), ModelError> {
        self.params.validate()?;
        [self.state.u, self.state.v] = S::INITIAL.map(|q| q.get(&self.params));
        Ok(())
    }

    fn step(&mut self, t: f64, h: f64, log: &dyn Log) -> Result<StepOutcome, ModelError> {
        let p = self.params;
        let s = &mut self.state;
        let (m, c, k) = S::dof(&p);
        let (f0, f1) = (S::load(&p, &s.x, 0.0), S::load(&p, &s.x, h));
        let (u, v) = trapezoidal_step(m, c, k, s.u, s.v, f0, f1, h);
        s.u = u;
        s.v = v;
        for x in s.x.iter_mut() {
            x.advance(h);
        }
        s.t = t + h;
        if log.enabled("logStep") {
            let [nu, nv] = S::DOF;
            let msg = format!("t = {}: {nu} = {u}, {nv} = {v}", t + h);
            log.log(LogLevel::Info, "logStep", &msg);
        }
        Ok(StepOutcome::Complete)
    }

    fn state(&self) -> &MassState {
        &self.state
    }

    fn check_state(&self, s: &MassState) -> Result<(), String> {
        let n = S::INPUTS.2;
        if s.x.len() == n {
            Ok(())
        } else {
            Err(format!("{} inputs, this participant has {n}", s.x.len()))
        }
    }

    fn restore(&mut self, s: &MassState) -> Result<(), ModelError> {
        self.state = s.clone();
        Ok(())
    }

    /// None: the displacement and velocity are outputs, which the runtime checks itself, and
    /// the inputs are checked as they are set.
    fn non_finite(&self) -> Option<String> {
        None
    }
}

#[cfg(test)]
mod tests;
