//! The coupling schemes, written once for any two participants (docs/COUPLING.md).
//!
//! A coupled pair is seen through [`Coupled`]: participant A (the fluid of the bubble problem)
//! takes `x` (the structure's normal velocity on the fluid nodes) and answers `y`; participant B
//! (the structure) takes `y` (the interface pressure on the structure nodes) and answers `x`. Any
//! mapping between node sets lives behind the trait. The bubble system ([`crate::coupling`]) and
//! the generic FMU pair of `bubble-cosim couple` ([`crate::pair`]) are two implementations; the
//! schemes below are the same for both.
//!
//! Per step from t_i by h:
//! - serial explicit, B first (the report's): B with y predicted from t_i (lagged), then A with
//!   the new x (interpolated over the step);
//! - serial explicit, A first: A with x predicted, then B with the new y;
//! - parallel explicit (Jacobi): both with predicted inputs;
//! - serial implicit: fixed-point iterations x = B(A(x)) with both rolled back between
//!   iterations, accelerated by constant relaxation, Aitken or IQN-ILS;
//! - parallel implicit: fixed-point iterations on (x, y) = (B(y), A(x)), both participants stepping
//!   from the same data (they could run concurrently), the stacked vector scaled per field and
//!   accelerated the same ways.
//!
//! Inputs over a step are polynomials of order 0 or 1 ([`Input`]): `extrapolation` sets the order
//! of the prediction of an input not yet computed (lagged inputs, the implicit first guess),
//! `interpolation` that of an input computed for the step. [`deliver`] hands a polynomial to a
//! participant: the value at t_i and the slope through input derivatives where it accepts them,
//! otherwise the value at the step end held.

use crate::participant::{Participant, ParticipantError, StepResult};

/// The interface view of a coupled pair that the schemes need.
pub trait Coupled {
    /// Length of x (B's answer, A's input).
    fn nx(&self) -> usize;
    /// Length of y (A's answer, B's input).
    fn ny(&self) -> usize;
    /// Is there a B at all? (A rigid boundary or free field has none: only A steps.)
    fn has_b(&self) -> bool;
    /// A's current output y (end of its last step).
    fn read_y(&mut self, y: &mut [f64]) -> Result<(), ParticipantError>;
    /// B's current output x.
    fn read_x(&mut self, x: &mut [f64]) -> Result<(), ParticipantError>;
    /// Step A from t by h with input x over the step.
    fn step_a(&mut self, t: f64, h: f64, x: Input<'_>) -> Result<StepResult, ParticipantError>;
    /// Step B from t by h with input y over the step.
    fn step_b(&mut self, t: f64, h: f64, y: Input<'_>) -> Result<StepResult, ParticipantError>;
    /// Save both participants' states at t_i (overwriting the last snapshot).
    fn save(&mut self) -> Result<(), ParticipantError>;
    /// Restore both participants to the last snapshot.
    fn restore(&mut self) -> Result<(), ParticipantError>;
}

/// An input over one step.
#[derive(Debug, Clone, Copy)]
pub enum Input<'a> {
    /// Constant over the step.
    Held(&'a [f64]),
    /// Linear from `start` at t_i to `end` at t_i + h.
    Linear { start: &'a [f64], end: &'a [f64] },
}

impl Input<'_> {
    /// The mean of the input over the step at index i (for the interface work).
    pub fn mean(&self, i: usize) -> f64 {
        match self {
            Input::Held(v) => v[i],
            Input::Linear { start, end } => 0.5 * (start[i] + end[i]),
        }
    }
}

/// Hand an input polynomial to a participant: a linear input as the value at t_i and its slope
/// when the participant accepts input derivatives, otherwise (and for a held input) one value
/// held over the step, the step-end value of a linear input. `slope` is scratch of the input's
/// length. Returns the input as the participant will see it.
pub fn deliver<'a>(
    p: &mut dyn Participant,
    vrs: &[u32],
    input: Input<'a>,
    h: f64,
    slope: &mut [f64],
) -> Result<Input<'a>, ParticipantError> {
    match input {
        Input::Held(v) => {
            p.set_real(vrs, v)?;
            Ok(input)
        }
        Input::Linear { start, end } if p.can_interpolate_inputs() => {
            for ((s, a), b) in slope.iter_mut().zip(start).zip(end) {
                *s = (b - a) / h;
            }
            p.set_real(vrs, start)?;
            p.set_input_derivatives(vrs, slope)?;
            Ok(input)
        }
        Input::Linear { end, .. } => {
            p.set_real(vrs, end)?;
            Ok(Input::Held(end))
        }
    }
}

/// Which scheme.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// The report's: B (structure) first with the lagged y, then A.
    SerialExplicitBFirst,
    /// A (fluid) first with the lagged x, then B.
    SerialExplicitAFirst,
    /// Jacobi: both from predicted data.
    ParallelExplicit,
    SerialImplicit,
    ParallelImplicit,
}

/// Settings of the iterated schemes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Implicit {
    pub acceleration: scene::Acceleration,
    /// Initial (Aitken, IQN-ILS first iteration) or constant relaxation factor.
    pub relaxation: f64,
    pub tolerance: f64,
    pub measure: scene::Measure,
    pub field: scene::ConvergenceField,
    pub min_iterations: u32,
    pub max_iterations: u32,
    /// IQN-ILS: time windows whose difference columns are reused, and the QR filter threshold.
    pub reuse: u32,
    pub filter: f64,
}

/// A scheme with all its settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scheme {
    pub kind: Kind,
    pub implicit: Implicit,
    /// Order (0, 1) of the prediction of inputs not yet computed for the step.
    pub extrapolation: u8,
    /// Order (0, 1) of the interpolation of inputs computed for the step.
    pub interpolation: u8,
}

impl Scheme {
    /// The scheme and its settings from a scene's `[coupling]`.
    pub fn from_coupling(c: &scene::Coupling) -> Scheme {
        let kind = match c.scheme {
            scene::Scheme::SerialExplicit => Kind::SerialExplicitBFirst,
            scene::Scheme::SerialExplicitFluidFirst => Kind::SerialExplicitAFirst,
            scene::Scheme::ParallelExplicit => Kind::ParallelExplicit,
            scene::Scheme::SerialImplicit => Kind::SerialImplicit,
            scene::Scheme::ParallelImplicit => Kind::ParallelImplicit,
        };
        Scheme {
            kind,
            implicit: Implicit {
                acceleration: c.acceleration_in_effect(),
                relaxation: c.relaxation,
                tolerance: c.tolerance,
                measure: c.measure,
                field: c.convergence_field(),
                min_iterations: c.min_iterations,
                max_iterations: c.max_iterations,
                reuse: c.reuse,
                filter: c.filter,
            },
            extrapolation: c.extrapolation,
            interpolation: c.interpolation_order(),
        }
    }

    pub fn is_implicit(&self) -> bool {
        matches!(self.kind, Kind::SerialImplicit | Kind::ParallelImplicit)
    }

    /// A short name for summaries.
    pub fn name(&self) -> String {
        let base = match self.kind {
            Kind::SerialExplicitBFirst => "serial_explicit (structure first)".to_string(),
            Kind::SerialExplicitAFirst => "serial_explicit_fluid_first".to_string(),
            Kind::ParallelExplicit => "parallel_explicit".to_string(),
            Kind::SerialImplicit | Kind::ParallelImplicit => format!(
                "{} ({:?}, tol {:e})",
                if self.kind == Kind::SerialImplicit {
                    "serial_implicit"
                } else {
                    "parallel_implicit"
                },
                self.implicit.acceleration,
                self.implicit.tolerance
            ),
        };
        format!(
            "{base}, extrapolation {}, interpolation {}",
            self.extrapolation, self.interpolation
        )
    }
}

/// Which participant.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Side {
    A,
    B,
}

/// Statistics of one step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct StepStats {
    pub iterations: u32,
    /// Final residual by the convergence measure (0 for explicit schemes).
    pub residual: f64,
    /// Relaxation factor of the last iteration (1 for explicit schemes and quasi-Newton updates).
    pub relaxation: f64,
    /// Steps restarted without reused IQN-ILS columns after a guess was rejected.
    pub restarted: bool,
}

/// How a step ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// Both participants reached t_i + h; x and y are their answers.
    Complete(StepStats),
    /// The implicit iterations diverged (overflow, or worse than the first residual after
    /// max_iterations, once more after a restart without reused columns); both participants are
    /// back at t_i = `at`.
    Diverged { at: f64, stats: StepStats },
    /// A participant could not complete the step (fmi2Discard); it stopped at `last_time`.
    Discard {
        side: Side,
        last_time: f64,
        reason: String,
        stats: StepStats,
    },
}

/// The IQN-ILS difference columns (V of residuals, W of H outputs) of one time window.
type Window = (Vec<Vec<f64>>, Vec<Vec<f64>>);

/// The state of a scheme between steps: interface data at t_{i-1}, t_i and t_{i+1}, and the
/// work space of the iterations (allocated once; IQN-ILS keeps its difference columns).
pub struct Engine {
    pub scheme: Scheme,
    /// x and y at t_i (after [`Engine::start`] or an accepted step: the participants' answers).
    pub x: Vec<f64>,
    pub y: Vec<f64>,
    x_prev: Vec<f64>,
    y_prev: Vec<f64>,
    /// Size of the previous step (0 before the first: no extrapolation yet).
    h_prev: f64,
    x_pred: Vec<f64>,
    y_pred: Vec<f64>,
    x_new: Vec<f64>,
    y_new: Vec<f64>,
    /// The unscaled guesses of an iteration of the parallel scheme.
    x_guess: Vec<f64>,
    y_guess: Vec<f64>,
    // Iterations on z (z = x for the serial scheme, z = (x, y) scaled for the parallel one).
    z: Vec<f64>,
    zt: Vec<f64>,
    r: Vec<f64>,
    r_old: Vec<f64>,
    zt_old: Vec<f64>,
    y_iter_old: Vec<f64>,
    /// Scaling of the x and y blocks of z (parallel implicit).
    scale: (f64, f64),
    /// The scaling the stored IQN-ILS columns are in.
    scale_used: (f64, f64),
    rescale: bool,
    iqn_v: Vec<Vec<f64>>,
    iqn_w: Vec<Vec<f64>>,
    iqn_past: std::collections::VecDeque<Window>,
    started: bool,
}

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

impl Engine {
    pub fn new(scheme: Scheme, nx: usize, ny: usize) -> Engine {
        let nz = match scheme.kind {
            Kind::ParallelImplicit => nx + ny,
            _ => nx,
        };
        Engine {
            scheme,
            x: vec![0.0; nx],
            y: vec![0.0; ny],
            x_prev: vec![0.0; nx],
            y_prev: vec![0.0; ny],
            h_prev: 0.0,
            x_pred: vec![0.0; nx],
            y_pred: vec![0.0; ny],
            x_new: vec![0.0; nx],
            y_new: vec![0.0; ny],
            x_guess: vec![0.0; nx],
            y_guess: vec![0.0; ny],
            z: vec![0.0; nz],
            zt: vec![0.0; nz],
            r: vec![0.0; nz],
            r_old: vec![0.0; nz],
            zt_old: vec![0.0; nz],
            y_iter_old: vec![0.0; ny],
            scale: (1.0, 1.0),
            scale_used: (1.0, 1.0),
            rescale: false,
            iqn_v: Vec::new(),
            iqn_w: Vec::new(),
            iqn_past: std::collections::VecDeque::new(),
            started: false,
        }
    }

    /// Read the participants' initial outputs (after initialisation).
    pub fn start(&mut self, c: &mut dyn Coupled) -> Result<(), ParticipantError> {
        if c.has_b() {
            c.read_x(&mut self.x)?;
            c.read_y(&mut self.y)?;
        }
        self.started = true;
        Ok(())
    }

    /// Predict the step-end value of a lagged input (order 0: the value at t_i; order 1: linear
    /// extrapolation through t_{i-1} and t_i).
    fn predict(order: u8, h: f64, h_prev: f64, now: &[f64], prev: &[f64], out: &mut [f64]) {
        if order == 1 && h_prev > 0.0 {
            for ((o, a), b) in out.iter_mut().zip(now).zip(prev) {
                *o = a + h * (a - b) / h_prev;
            }
        } else {
            out.copy_from_slice(now);
        }
    }

    /// The input polynomial of an input predicted (lagged).
    fn lagged<'a>(order: u8, h_prev: f64, now: &'a [f64], pred: &'a [f64]) -> Input<'a> {
        if order == 1 && h_prev > 0.0 {
            Input::Linear {
                start: now,
                end: pred,
            }
        } else {
            Input::Held(now)
        }
    }

    /// The input polynomial of an input computed for the step.
    fn computed<'a>(order: u8, now: &'a [f64], new: &'a [f64]) -> Input<'a> {
        if order == 1 {
            Input::Linear {
                start: now,
                end: new,
            }
        } else {
            Input::Held(new)
        }
    }

    /// Advance the pair from t by h.
    pub fn advance(
        &mut self,
        c: &mut dyn Coupled,
        t: f64,
        h: f64,
    ) -> Result<Outcome, ParticipantError> {
        debug_assert!(self.started, "Engine::start first");
        let one = StepStats {
            iterations: 1,
            residual: 0.0,
            relaxation: 1.0,
            restarted: false,
        };
        if !c.has_b() {
            return Ok(match c.step_a(t, h, Input::Held(&[]))? {
                StepResult::Complete => Outcome::Complete(one),
                StepResult::Discard { last_time, reason } => Outcome::Discard {
                    side: Side::A,
                    last_time,
                    reason,
                    stats: one,
                },
            });
        }
        let s = self.scheme;
        let discard = |side, r: StepResult, stats| match r {
            StepResult::Complete => None,
            StepResult::Discard { last_time, reason } => Some(Outcome::Discard {
                side,
                last_time,
                reason,
                stats,
            }),
        };
        Self::predict(
            s.extrapolation,
            h,
            self.h_prev,
            &self.x,
            &self.x_prev,
            &mut self.x_pred,
        );
        Self::predict(
            s.extrapolation,
            h,
            self.h_prev,
            &self.y,
            &self.y_prev,
            &mut self.y_pred,
        );
        let stats = match s.kind {
            Kind::SerialExplicitBFirst => {
                let yin = Self::lagged(s.extrapolation, self.h_prev, &self.y, &self.y_pred);
                if let Some(o) = discard(Side::B, c.step_b(t, h, yin)?, one) {
                    return Ok(o);
                }
                c.read_x(&mut self.x_new)?;
                let xin = Self::computed(s.interpolation, &self.x, &self.x_new);
                if let Some(o) = discard(Side::A, c.step_a(t, h, xin)?, one) {
                    return Ok(o);
                }
                c.read_y(&mut self.y_new)?;
                one
            }
            Kind::SerialExplicitAFirst => {
                let xin = Self::lagged(s.extrapolation, self.h_prev, &self.x, &self.x_pred);
                if let Some(o) = discard(Side::A, c.step_a(t, h, xin)?, one) {
                    return Ok(o);
                }
                c.read_y(&mut self.y_new)?;
                let yin = Self::computed(s.interpolation, &self.y, &self.y_new);
                if let Some(o) = discard(Side::B, c.step_b(t, h, yin)?, one) {
                    return Ok(o);
                }
                c.read_x(&mut self.x_new)?;
                one
            }
            Kind::ParallelExplicit => {
                let yin = Self::lagged(s.extrapolation, self.h_prev, &self.y, &self.y_pred);
                if let Some(o) = discard(Side::B, c.step_b(t, h, yin)?, one) {
                    return Ok(o);
                }
                let xin = Self::lagged(s.extrapolation, self.h_prev, &self.x, &self.x_pred);
                if let Some(o) = discard(Side::A, c.step_a(t, h, xin)?, one) {
                    return Ok(o);
                }
                c.read_x(&mut self.x_new)?;
                c.read_y(&mut self.y_new)?;
                one
            }
            Kind::SerialImplicit | Kind::ParallelImplicit => match self.iterate(c, t, h)? {
                Ok(stats) => stats,
                Err(o) => return Ok(o),
            },
        };
        // Accept: shift t_i -> t_{i-1}, t_{i+1} -> t_i.
        std::mem::swap(&mut self.x_prev, &mut self.x);
        std::mem::swap(&mut self.x, &mut self.x_new);
        std::mem::swap(&mut self.y_prev, &mut self.y);
        std::mem::swap(&mut self.y, &mut self.y_new);
        self.h_prev = h;
        Ok(Outcome::Complete(stats))
    }

    /// Write the participants' answers for guess z into zt: serial zt = B(A(z)); parallel
    /// zt = (B(y), A(x)) scaled. Leaves the unscaled answers in x_new, y_new.
    fn evaluate(
        &mut self,
        c: &mut dyn Coupled,
        t: f64,
        h: f64,
    ) -> Result<Option<(Side, StepResult)>, ParticipantError> {
        let s = self.scheme;
        let nx = self.x.len();
        if s.kind == Kind::SerialImplicit {
            let xin = Self::computed(s.interpolation, &self.x, &self.z);
            let ra = c.step_a(t, h, xin)?;
            if ra != StepResult::Complete {
                return Ok(Some((Side::A, ra)));
            }
            c.read_y(&mut self.y_new)?;
            let yin = Self::computed(s.interpolation, &self.y, &self.y_new);
            let rb = c.step_b(t, h, yin)?;
            if rb != StepResult::Complete {
                return Ok(Some((Side::B, rb)));
            }
            c.read_x(&mut self.x_new)?;
            self.zt.copy_from_slice(&self.x_new);
        } else {
            // Unscale the guess, step both from it.
            let (sx, sy) = self.scale;
            for (p, z) in self.x_guess.iter_mut().zip(&self.z[..nx]) {
                *p = z / sx;
            }
            for (p, z) in self.y_guess.iter_mut().zip(&self.z[nx..]) {
                *p = z / sy;
            }
            let yin = Self::computed(s.interpolation, &self.y, &self.y_guess);
            let rb = c.step_b(t, h, yin)?;
            if rb != StepResult::Complete {
                return Ok(Some((Side::B, rb)));
            }
            let xin = Self::computed(s.interpolation, &self.x, &self.x_guess);
            let ra = c.step_a(t, h, xin)?;
            if ra != StepResult::Complete {
                return Ok(Some((Side::A, ra)));
            }
            c.read_x(&mut self.x_new)?;
            c.read_y(&mut self.y_new)?;
            if self.rescale {
                // First iteration of the window: scale each field by the rms of its first
                // answers (the values at t_i may be all zero, e.g. a structure at rest), and the
                // guess with it.
                let rms = |v: &[f64]| {
                    let n = norm(v) / (v.len().max(1) as f64).sqrt();
                    if n > 0.0 && n.is_finite() {
                        1.0 / n
                    } else {
                        1.0
                    }
                };
                let old = self.scale_used;
                self.scale = (rms(&self.x_new), rms(&self.y_new));
                self.scale_used = self.scale;
                self.rescale = false;
                // Reused IQN-ILS columns were stored in the last window's scaling.
                let ratio = (self.scale.0 / old.0, self.scale.1 / old.1);
                if ratio != (1.0, 1.0) {
                    for (v, w) in self.iqn_past.iter_mut() {
                        for col in v.iter_mut().chain(w.iter_mut()) {
                            col[..nx].iter_mut().for_each(|a| *a *= ratio.0);
                            col[nx..].iter_mut().for_each(|a| *a *= ratio.1);
                        }
                    }
                }
                let (sx, sy) = self.scale;
                for (z, g) in self.z[..nx].iter_mut().zip(&self.x_guess) {
                    *z = g * sx;
                }
                for (z, g) in self.z[nx..].iter_mut().zip(&self.y_guess) {
                    *z = g * sy;
                }
            }
            let (sx, sy) = self.scale;
            for (o, v) in self.zt[..nx].iter_mut().zip(&self.x_new) {
                *o = v * sx;
            }
            for (o, v) in self.zt[nx..].iter_mut().zip(&self.y_new) {
                *o = v * sy;
            }
        }
        Ok(None)
    }

    /// The residuals of the convergence field(s) for the current iteration: (velocity, pressure)
    /// as (|r|, |new value|).
    fn field_norms(&self) -> ((f64, f64), (f64, f64)) {
        let nx = self.x.len();
        let rx = if self.scheme.kind == Kind::SerialImplicit {
            norm(&self.r)
        } else {
            norm(&self.r[..nx]) / self.scale.0
        };
        let ry = if self.scheme.kind == Kind::SerialImplicit {
            self.y_new
                .iter()
                .zip(&self.y_iter_old)
                .map(|(a, b)| (a - b) * (a - b))
                .sum::<f64>()
                .sqrt()
        } else {
            norm(&self.r[nx..]) / self.scale.1
        };
        ((rx, norm(&self.x_new)), (ry, norm(&self.y_new)))
    }

    /// The iterations of an implicit step. `Err(outcome)` when a participant discarded.
    fn iterate(
        &mut self,
        c: &mut dyn Coupled,
        t: f64,
        h: f64,
    ) -> Result<Result<StepStats, Outcome>, ParticipantError> {
        let cfg = self.scheme.implicit;
        let nx = self.x.len();
        let parallel = self.scheme.kind == Kind::ParallelImplicit;
        c.save()?;
        let first_guess = |e: &mut Engine| {
            if parallel {
                // Unscaled: the field scaling of the stacked vector is set by the first
                // iteration.
                e.scale = (1.0, 1.0);
                e.rescale = true;
                e.z[..nx].copy_from_slice(&e.x_pred);
                e.z[nx..].copy_from_slice(&e.y_pred);
            } else {
                e.z.copy_from_slice(&e.x_pred);
            }
            e.y_iter_old.copy_from_slice(&e.y);
        };
        first_guess(self);
        let mut omega = cfg.relaxation;
        let mut first = (0.0, 0.0);
        let mut k = 0u32;
        let mut restarted = false;
        loop {
            k += 1;
            if k > 1 {
                c.restore()?;
            }
            if let Some((side, res)) = self.evaluate(c, t, h)? {
                let StepResult::Discard { last_time, reason } = res else {
                    unreachable!("evaluate returns discards only")
                };
                // A quasi-Newton guess built on reused columns can be wild enough to break the
                // bubble surface: once per step, forget the history and restart from the
                // prediction.
                if cfg.acceleration == scene::Acceleration::IqnIls && !restarted && k > 1 {
                    restarted = true;
                    log::warn!("implicit coupling: {side:?} rejected iteration {k} at t = {t} ({reason}); restarting the step without reused IQN columns");
                    self.iqn_past.clear();
                    self.iqn_v.clear();
                    self.iqn_w.clear();
                    first_guess(self);
                    c.restore()?;
                    k = 0;
                    omega = cfg.relaxation;
                    continue;
                }
                return Ok(Err(Outcome::Discard {
                    side,
                    last_time,
                    reason,
                    stats: StepStats {
                        iterations: k,
                        residual: f64::NAN,
                        relaxation: omega,
                        restarted,
                    },
                }));
            }
            for ((r, a), b) in self.r.iter_mut().zip(&self.zt).zip(&self.z) {
                *r = a - b;
            }
            let ((rx, vx), (ry, vy)) = self.field_norms();
            self.y_iter_old.copy_from_slice(&self.y_new);
            if k == 1 {
                first = (rx, ry);
            }
            let measure = |r: f64, value: f64, first: f64| match cfg.measure {
                scene::Measure::Absolute => r,
                scene::Measure::Relative => r / value.max(1e-300),
                scene::Measure::ResidualRelative => r / first.max(1e-300),
            };
            let res_x = measure(rx, vx, first.0);
            let res_y = measure(ry, vy, first.1);
            let res = match cfg.field {
                scene::ConvergenceField::Velocity => res_x,
                scene::ConvergenceField::Pressure => res_y,
                scene::ConvergenceField::Both => res_x.max(res_y),
            };
            let converged = res.is_finite() && res <= cfg.tolerance && k >= cfg.min_iterations;
            // Diverged: the numbers overflowed, or the iterations ended worse than they began.
            let growth = match cfg.field {
                scene::ConvergenceField::Velocity => rx / first.0,
                scene::ConvergenceField::Pressure => ry / first.1,
                scene::ConvergenceField::Both => (rx / first.0).max(ry / first.1),
            };
            let diverged = !res.is_finite()
                || (!converged && k >= cfg.max_iterations && growth.is_finite() && growth > 1.0);
            if diverged {
                if cfg.acceleration == scene::Acceleration::IqnIls && !restarted {
                    restarted = true;
                    log::warn!("implicit coupling: the iterations diverged at t = {t} (iteration {k}, residual {res:.3e}); restarting the step without reused IQN columns");
                    self.iqn_past.clear();
                    self.iqn_v.clear();
                    self.iqn_w.clear();
                    first_guess(self);
                    c.restore()?;
                    k = 0;
                    omega = cfg.relaxation;
                    continue;
                }
                // Back to t_i: the outputs then hold the last accepted state.
                c.restore()?;
                return Ok(Err(Outcome::Diverged {
                    at: t,
                    stats: StepStats {
                        iterations: k,
                        residual: res,
                        relaxation: omega,
                        restarted,
                    },
                }));
            }
            let converged = res <= cfg.tolerance && k >= cfg.min_iterations;
            if converged || k >= cfg.max_iterations {
                if !converged {
                    log::warn!("implicit coupling: not converged at t = {t} after {k} iterations (residual {res:.3e})");
                }
                if cfg.acceleration == scene::Acceleration::IqnIls {
                    let v = std::mem::take(&mut self.iqn_v);
                    let w = std::mem::take(&mut self.iqn_w);
                    if cfg.reuse > 0 && !v.is_empty() {
                        self.iqn_past.push_front((v, w));
                        self.iqn_past.truncate(cfg.reuse as usize);
                    }
                }
                return Ok(Ok(StepStats {
                    iterations: k,
                    residual: res,
                    relaxation: omega,
                    restarted,
                }));
            }
            match cfg.acceleration {
                scene::Acceleration::None => omega = 1.0,
                scene::Acceleration::Constant => omega = cfg.relaxation,
                scene::Acceleration::Aitken => {
                    if k > 1 {
                        let mut num = 0.0;
                        let mut den = 0.0;
                        for (a, b) in self.r.iter().zip(&self.r_old) {
                            num += b * (a - b);
                            den += (a - b) * (a - b);
                        }
                        if den > 0.0 {
                            omega = -omega * num / den;
                        }
                    }
                }
                scene::Acceleration::IqnIls => {
                    if k > 1 {
                        let dv = self.r.iter().zip(&self.r_old).map(|(a, b)| a - b).collect();
                        let dw = self
                            .zt
                            .iter()
                            .zip(&self.zt_old)
                            .map(|(a, b)| a - b)
                            .collect();
                        self.iqn_v.insert(0, dv);
                        self.iqn_w.insert(0, dw);
                    }
                    let v: Vec<&[f64]> = self
                        .iqn_v
                        .iter()
                        .chain(self.iqn_past.iter().flat_map(|(v, _)| v.iter()))
                        .map(|c| c.as_slice())
                        .collect();
                    let w: Vec<&[f64]> = self
                        .iqn_w
                        .iter()
                        .chain(self.iqn_past.iter().flat_map(|(_, w)| w.iter()))
                        .map(|c| c.as_slice())
                        .collect();
                    let mut next = vec![0.0; self.z.len()];
                    let updated = iqn_ils_update(&v, &w, &self.r, &self.zt, cfg.filter, &mut next);
                    self.r_old.copy_from_slice(&self.r);
                    self.zt_old.copy_from_slice(&self.zt);
                    if updated {
                        self.z.copy_from_slice(&next);
                        omega = 1.0;
                    } else {
                        // No reusable columns yet: a relaxation step.
                        omega = cfg.relaxation;
                        for (z, r) in self.z.iter_mut().zip(&self.r) {
                            *z += omega * r;
                        }
                    }
                    continue;
                }
            }
            self.r_old.copy_from_slice(&self.r);
            for (z, r) in self.z.iter_mut().zip(&self.r) {
                *z += omega * r;
            }
        }
    }
}

/// IQN-ILS update: with V, W the difference columns (newest first), c = argmin |V c + r| by a
/// modified Gram-Schmidt QR whose filter drops columns that are (nearly) dependent on newer ones,
/// and x_next = H(x) + W c. Returns false when no column survives (the caller relaxes instead).
fn iqn_ils_update(
    v: &[&[f64]],
    w: &[&[f64]],
    r: &[f64],
    xt: &[f64],
    filter: f64,
    x_next: &mut [f64],
) -> bool {
    let n = r.len();
    let mut q: Vec<Vec<f64>> = Vec::new();
    let mut rr: Vec<Vec<f64>> = Vec::new(); // R columns (upper triangular, by kept column)
    let mut kept: Vec<usize> = Vec::new();
    for (j, col) in v.iter().enumerate() {
        let mut u = col.to_vec();
        let norm0 = norm(&u);
        if norm0 == 0.0 {
            continue;
        }
        let mut rcol = vec![0.0; q.len() + 1];
        for (i, qi) in q.iter().enumerate() {
            let d: f64 = qi.iter().zip(&u).map(|(a, b)| a * b).sum();
            rcol[i] = d;
            for (uk, qk) in u.iter_mut().zip(qi) {
                *uk -= d * qk;
            }
        }
        let nu = norm(&u);
        if nu < filter * norm0 {
            continue; // filtered: dependent on newer columns
        }
        rcol[q.len()] = nu;
        u.iter_mut().for_each(|x| *x /= nu);
        q.push(u);
        rr.push(rcol);
        kept.push(j);
    }
    if kept.is_empty() {
        return false;
    }
    // R c = -Q^T r
    let m = kept.len();
    let mut b: Vec<f64> = q
        .iter()
        .map(|qi| -qi.iter().zip(r).map(|(a, b)| a * b).sum::<f64>())
        .collect();
    let mut c = vec![0.0; m];
    for i in (0..m).rev() {
        let mut acc = b[i];
        for (j, cj) in c.iter().enumerate().skip(i + 1) {
            acc -= rr[j][i] * cj;
        }
        c[i] = acc / rr[i][i];
        b[i] = acc;
    }
    x_next.copy_from_slice(xt);
    for (ci, &j) in c.iter().zip(&kept) {
        for k in 0..n {
            x_next[k] += ci * w[j][k];
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A linear pair: A answers y = a x, B answers x = b y + f (a scalar fixed point
    /// x* = f / (1 - a b)), stateless so save/restore are no-ops.
    struct Linear {
        a: f64,
        b: f64,
        f: f64,
        x: f64,
        y: f64,
    }

    impl Coupled for Linear {
        fn nx(&self) -> usize {
            1
        }
        fn ny(&self) -> usize {
            1
        }
        fn has_b(&self) -> bool {
            true
        }
        fn read_y(&mut self, y: &mut [f64]) -> Result<(), ParticipantError> {
            y[0] = self.y;
            Ok(())
        }
        fn read_x(&mut self, x: &mut [f64]) -> Result<(), ParticipantError> {
            x[0] = self.x;
            Ok(())
        }
        fn step_a(
            &mut self,
            _t: f64,
            _h: f64,
            x: Input<'_>,
        ) -> Result<StepResult, ParticipantError> {
            let v = match x {
                Input::Held(v) => v[0],
                Input::Linear { end, .. } => end[0],
            };
            self.y = self.a * v;
            Ok(StepResult::Complete)
        }
        fn step_b(
            &mut self,
            _t: f64,
            _h: f64,
            y: Input<'_>,
        ) -> Result<StepResult, ParticipantError> {
            let v = match y {
                Input::Held(v) => v[0],
                Input::Linear { end, .. } => end[0],
            };
            self.x = self.b * v + self.f;
            Ok(StepResult::Complete)
        }
        fn save(&mut self) -> Result<(), ParticipantError> {
            Ok(())
        }
        fn restore(&mut self) -> Result<(), ParticipantError> {
            Ok(())
        }
    }

    fn scheme(kind: Kind, acc: scene::Acceleration) -> Scheme {
        let mut c = scene::Coupling {
            acceleration: Some(acc),
            tolerance: 1e-12,
            max_iterations: 400,
            ..Default::default()
        };
        c.scheme = match kind {
            Kind::ParallelImplicit => scene::Scheme::ParallelImplicit,
            _ => scene::Scheme::SerialImplicit,
        };
        let s = Scheme::from_coupling(&c);
        assert_eq!(s.kind, kind);
        s
    }

    /// Both implicit schemes find the fixed point of a strongly coupled linear pair (a b = -3,
    /// where plain iteration diverges) with each acceleration that can: the serial iteration
    /// map has the real eigenvalue a b (Aitken finds the relaxation), the parallel one the
    /// complex pair +-i sqrt(3), which no real scalar relaxation of Aitken's kind tracks (a
    /// constant 0.25 contracts, by |1 - w + w i sqrt 3|^2 = 0.75), and IQN-ILS solves either.
    #[test]
    fn implicit_schemes_find_the_fixed_point() {
        use scene::Acceleration::*;
        for (kind, accs) in [
            (Kind::SerialImplicit, [Aitken, IqnIls]),
            (Kind::ParallelImplicit, [Constant, IqnIls]),
        ] {
            for acc in accs {
                let mut p = Linear {
                    a: -3.0,
                    b: 1.0,
                    f: 2.0,
                    x: 0.0,
                    y: 0.0,
                };
                let mut sch = scheme(kind, acc);
                sch.implicit.relaxation = 0.25;
                let mut e = Engine::new(sch, 1, 1);
                e.start(&mut p).unwrap();
                let Outcome::Complete(st) = e.advance(&mut p, 0.0, 0.1).unwrap() else {
                    panic!("discard")
                };
                let x_star = 2.0 / (1.0 + 3.0);
                assert!(
                    (e.x[0] - x_star).abs() < 1e-10,
                    "{kind:?} {acc:?}: x = {} after {} iterations",
                    e.x[0],
                    st.iterations
                );
                assert!((e.y[0] + 3.0 * x_star).abs() < 1e-9);
                let limit = if acc == Constant { 260 } else { 20 }; // 0.866^k < 1e-12: k ~ 193
                assert!(st.iterations < limit, "{kind:?} {acc:?}: {}", st.iterations);
            }
        }
    }

    /// Plain iteration on a contraction converges; on a divergent pair it stops at
    /// max_iterations, reporting the residual (no NaN).
    #[test]
    fn plain_iteration_contracts_or_reports() {
        let mut p = Linear {
            a: 0.5,
            b: 0.5,
            f: 1.0,
            x: 0.0,
            y: 0.0,
        };
        let mut e = Engine::new(
            scheme(Kind::SerialImplicit, scene::Acceleration::None),
            1,
            1,
        );
        e.start(&mut p).unwrap();
        let Outcome::Complete(st) = e.advance(&mut p, 0.0, 0.1).unwrap() else {
            panic!()
        };
        assert!((e.x[0] - 1.0 / 0.75).abs() < 1e-11, "{}", e.x[0]);
        assert!(st.iterations > 10);
        let mut q = Linear {
            a: -3.0,
            b: 1.0,
            f: 2.0,
            x: 0.0,
            y: 0.0,
        };
        let mut sch = scheme(Kind::SerialImplicit, scene::Acceleration::None);
        sch.implicit.max_iterations = 50;
        let mut e = Engine::new(sch, 1, 1);
        e.start(&mut q).unwrap();
        let Outcome::Diverged { stats: st, .. } = e.advance(&mut q, 0.0, 0.1).unwrap() else {
            panic!("a divergent iteration is reported")
        };
        assert_eq!(st.iterations, 50);
        assert!(st.residual.is_finite() && st.residual > 1.0);
        // Stopped early on a contraction: accepted, not converged, the residual reported.
        let mut p = Linear {
            a: 0.5,
            b: 0.5,
            f: 1.0,
            x: 0.0,
            y: 0.0,
        };
        let mut sch = scheme(Kind::SerialImplicit, scene::Acceleration::None);
        sch.implicit.max_iterations = 3;
        let mut e = Engine::new(sch, 1, 1);
        e.start(&mut p).unwrap();
        let Outcome::Complete(st) = e.advance(&mut p, 0.0, 0.1).unwrap() else {
            panic!("a slow iteration is accepted")
        };
        assert_eq!(st.iterations, 3);
        assert!(st.residual > 1e-12 && st.residual < 1.0);
        // Left to run until the numbers overflow, it reports divergence, not a NaN.
        sch.implicit.max_iterations = 1000;
        let mut e = Engine::new(sch, 1, 1);
        e.start(&mut q).unwrap();
        let out = e.advance(&mut q, 0.0, 0.1).unwrap();
        assert!(matches!(out, Outcome::Diverged { .. }), "{out:?}");
    }

    /// Linear extrapolation predicts a linear signal exactly.
    #[test]
    fn first_order_prediction_is_exact_for_lines() {
        let mut out = [0.0];
        Engine::predict(1, 0.2, 0.1, &[3.0], &[2.0], &mut out);
        assert_eq!(out[0], 5.0);
        Engine::predict(0, 0.2, 0.1, &[3.0], &[2.0], &mut out);
        assert_eq!(out[0], 3.0);
        Engine::predict(1, 0.2, 0.0, &[3.0], &[2.0], &mut out);
        assert_eq!(out[0], 3.0, "no history yet: order 0");
    }
}
