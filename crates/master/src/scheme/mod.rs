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
//! of the prediction of an input not yet computed (lagged inputs, the implicit first guess; order
//! 2, the quadratic, for the serial implicit first guess only), `interpolation` that of an input
//! computed for the step. The first guess of x is extrapolated from the acceleration's estimates
//! of the past fixed points where it makes them (iqn_jacobian: Newton's, from its last Jacobian),
//! otherwise from the answers. [`deliver`] hands a polynomial to a
//! participant: the value at t_i and the slope through input derivatives where it accepts them,
//! otherwise the value at the step end held.
//!
//! Layout: this file holds the seam ([`Coupled`], [`Input`], [`deliver`]) and the [`Engine`] that
//! owns the interface data between steps; `interface.rs` that data (t_{i-1}, t_i, predictions,
//! answers, estimates) and the input polynomials built from it; `settings.rs` the scheme's
//! settings, `explicit.rs` and
//! `implicit.rs` the scheme kinds, `acceleration/` the accelerations of the implicit iterations
//! behind one trait, `convergence.rs` their stopping rule. The accelerations and the convergence
//! measures never see a participant, nor which scheme kind iterates them.

mod acceleration;
mod convergence;
mod explicit;
mod implicit;
mod interface;
mod preconditioner;
mod settings;

pub use settings::{Implicit, Kind, Scheme};

use interface::{computed, lagged, Interface};

use crate::participant::{Participant, ParticipantError, StepOutcome};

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
    fn step_a(&mut self, t: f64, h: f64, x: Input<'_>) -> Result<StepOutcome, ParticipantError>;
    /// Step B from t by h with input y over the step.
    fn step_b(&mut self, t: f64, h: f64, y: Input<'_>) -> Result<StepOutcome, ParticipantError>;
    /// Save both participants' states at t_i (overwriting the last snapshot).
    fn save(&mut self) -> Result<(), ParticipantError>;
    /// Restore both participants to the last snapshot.
    fn restore(&mut self) -> Result<(), ParticipantError>;
    /// dy/dx of A's last step (y = A(x) linearised, fmi2GetDirectionalDerivative), column-major
    /// ny x nx into `j`; false when A provides none.
    fn jacobian_a(&mut self, _j: &mut [f64]) -> Result<bool, ParticipantError> {
        Ok(false)
    }
    /// dx/dy of B's last step, column-major nx x ny into `j`; false when B provides none.
    fn jacobian_b(&mut self, _j: &mut [f64]) -> Result<bool, ParticipantError> {
        Ok(false)
    }
    /// dx/dy of B's last step applied to the k columns of `dy` (ny x k, column-major) into `dx`
    /// (nx x k): what Newton's matrix (dx/dy)(dy/dx) needs of B. A pair whose B has many more
    /// inputs than the interface unknowns (a fine structure mesh under a coarse fluid one)
    /// answers with k directional derivatives instead of ny. The default multiplies B's whole
    /// Jacobian, computed into `jb` (nx x ny); false when B provides none.
    fn jacobian_b_times(
        &mut self,
        dy: &[f64],
        dx: &mut [f64],
        jb: &mut [f64],
    ) -> Result<bool, ParticipantError> {
        if !self.jacobian_b(jb)? {
            return Ok(false);
        }
        let (nx, ny) = (self.nx(), self.ny());
        for (a, out) in dy.chunks_exact(ny).zip(dx.chunks_exact_mut(nx)) {
            out.fill(0.0);
            for (k, &ak) in a.iter().enumerate() {
                let b = &jb[k * nx..(k + 1) * nx];
                for (o, &bk) in out.iter_mut().zip(b) {
                    *o += bk * ak;
                }
            }
        }
        Ok(true)
    }
}

/// The full Jacobian `d unknowns / d knowns` of a participant's last step, column-major
/// (`unknowns.len()` rows) into `j`, one fmi2GetDirectionalDerivative per known.
pub fn jacobian_of(
    p: &mut dyn Participant,
    unknowns: &[u32],
    knowns: &[u32],
    j: &mut [f64],
) -> Result<(), ParticipantError> {
    let m = unknowns.len();
    for (c, &k) in knowns.iter().enumerate() {
        p.directional_derivative(unknowns, &[k], &[1.0], &mut j[c * m..(c + 1) * m])?;
    }
    Ok(())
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
/// length. Returns the input as the participant will see it, or, when the participant refused it
/// (fmi2Error from setting it: the fluid bounds `vn`), the step as one it could not take from
/// `t`. A refusal is the iterate's fault, not the participant's: an implicit scheme's guess can
/// be wild (reused IQN-ILS columns), and FMI 2.0 lets an instance go on after fmi2Error from a
/// restored state, so the schemes treat it as a discarded step (an implicit window restarts
/// from its saved state without the columns; otherwise the run ends with the reason, exit 3).
pub fn deliver<'a>(
    p: &mut dyn Participant,
    vrs: &[u32],
    input: Input<'a>,
    (t, h): (f64, f64),
    slope: &mut [f64],
) -> Result<Result<Input<'a>, StepOutcome>, ParticipantError> {
    match set_input(p, vrs, input, h, slope) {
        Ok(seen) => Ok(Ok(seen)),
        Err(ParticipantError::Call {
            participant,
            call,
            message,
        }) => Ok(Err(StepOutcome::Discard {
            last_time: t,
            reason: format!("{participant} refused its input ({call} {message})"),
        })),
        Err(e) => Err(e),
    }
}

fn set_input<'a>(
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
    /// The step was retried once, without the IQN-ILS columns, after a rejected or diverging
    /// iteration.
    pub restarted: bool,
}

/// How a step ended.
#[derive(Debug, Clone, PartialEq)]
pub enum Outcome {
    /// Both participants reached t_i + h; x and y are their answers.
    Complete(StepStats),
    /// The implicit iterations diverged (overflow, or no better than the first residual after
    /// max_iterations, once more after a restart without reused columns); both participants are
    /// back at t_i = `at`.
    Diverged { at: f64, stats: StepStats },
    /// A stop was requested between two iterations (a signal): both participants are back at
    /// t_i = `at`.
    Interrupted { at: f64, stats: StepStats },
    /// A participant could not complete the step (fmi2Discard); it stopped at `last_time`.
    Discard {
        side: Side,
        last_time: f64,
        reason: String,
        stats: StepStats,
    },
}

impl StepStats {
    /// A step done in one pass.
    const ONE: StepStats = StepStats {
        iterations: 1,
        residual: 0.0,
        relaxation: 1.0,
        restarted: false,
    };
}

/// A participant's step that it could not complete (fmi2Discard).
struct Discard {
    side: Side,
    last_time: f64,
    reason: String,
}

impl Discard {
    fn outcome(self, stats: StepStats) -> Outcome {
        Outcome::Discard {
            side: self.side,
            last_time: self.last_time,
            reason: self.reason,
            stats,
        }
    }
}

/// Why a scheme stops a step short.
enum Halt {
    Error(ParticipantError),
    /// A participant discarded; the outcome gets one pass's statistics.
    Discard(Discard),
    /// The implicit iterations ended the step, with their statistics.
    Ended(Outcome),
}

impl From<ParticipantError> for Halt {
    fn from(e: ParticipantError) -> Halt {
        Halt::Error(e)
    }
}

/// The pair over one time window from t by h: the calls of the schemes, a discard as a [`Halt`].
struct Window<'a> {
    c: &'a mut dyn Coupled,
    t: f64,
    h: f64,
    /// Asked between the iterations of an implicit window: true stops it (back at t).
    stop: &'a dyn Fn() -> bool,
}

impl Window<'_> {
    fn a(&mut self, x: Input<'_>) -> Result<(), Halt> {
        let r = self.c.step_a(self.t, self.h, x)?;
        Self::done(Side::A, r)
    }

    fn b(&mut self, y: Input<'_>) -> Result<(), Halt> {
        let r = self.c.step_b(self.t, self.h, y)?;
        Self::done(Side::B, r)
    }

    fn done(side: Side, r: StepOutcome) -> Result<(), Halt> {
        match r {
            StepOutcome::Complete => Ok(()),
            StepOutcome::Discard { last_time, reason } => Err(Halt::Discard(Discard {
                side,
                last_time,
                reason,
            })),
        }
    }
}

/// The Euclidean norm.
fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// The state of a scheme between steps: the interface data and, for an implicit scheme, the
/// iterations' work space (allocated once, with what the acceleration keeps across steps).
pub struct Engine {
    pub scheme: Scheme,
    io: Interface,
    implicit: Option<implicit::Iterations>,
    started: bool,
}

impl Engine {
    pub fn new(scheme: Scheme, nx: usize, ny: usize) -> Engine {
        Engine {
            scheme,
            io: Interface::new(nx, ny),
            implicit: scheme
                .is_implicit()
                .then(|| implicit::Iterations::new(&scheme, nx, ny)),
            started: false,
        }
    }

    /// x at t_i: B's answer of the last accepted step.
    pub fn x(&self) -> &[f64] {
        &self.io.x
    }

    /// y at t_i: A's answer of the last accepted step.
    pub fn y(&self) -> &[f64] {
        &self.io.y
    }

    /// Read the participants' initial outputs (after initialisation).
    pub fn start(&mut self, c: &mut dyn Coupled) -> Result<(), ParticipantError> {
        if c.has_b() {
            c.read_x(&mut self.io.x)?;
            c.read_y(&mut self.io.y)?;
            self.io.x_fit.copy_from_slice(&self.io.x);
        }
        self.started = true;
        Ok(())
    }

    /// Advance the pair from t by h.
    pub fn advance(
        &mut self,
        c: &mut dyn Coupled,
        t: f64,
        h: f64,
    ) -> Result<Outcome, ParticipantError> {
        self.advance_unless(c, t, h, &|| false)
    }

    /// [`Engine::advance`], asking `stop` before every iteration of an implicit window after
    /// the first: when it says true the window ends with [`Outcome::Interrupted`], the
    /// participants restored to t (one window may take many iterations, each a step of both).
    pub fn advance_unless(
        &mut self,
        c: &mut dyn Coupled,
        t: f64,
        h: f64,
        stop: &dyn Fn() -> bool,
    ) -> Result<Outcome, ParticipantError> {
        debug_assert!(self.started, "Engine::start first");
        let one = StepStats::ONE;
        let mut w = Window { c, t, h, stop };
        let coupled = w.c.has_b();
        let mut fitted = false;
        let stepped = if !coupled {
            w.a(Input::Held(&[])).map(|()| one)
        } else {
            self.io.predict(self.scheme.extrapolation, h);
            match &mut self.implicit {
                None => explicit::step(&self.scheme, &mut self.io, &mut w).map(|()| one),
                Some(it) => it.step(&mut self.io, &mut w).map(|(stats, fit)| {
                    fitted = fit;
                    stats
                }),
            }
        };
        match stepped {
            Ok(stats) => {
                if coupled {
                    self.io.accept(h, fitted);
                }
                Ok(Outcome::Complete(stats))
            }
            Err(Halt::Error(e)) => Err(e),
            Err(Halt::Discard(d)) => Ok(d.outcome(one)),
            Err(Halt::Ended(o)) => Ok(o),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::interface::predict;
    use super::*;

    /// A linear pair: A answers y = a x, B answers x = b y + f (a scalar fixed point
    /// x* = f / (1 - a b)), stateless so save/restore are no-ops. A discards its calls numbered
    /// in `reject` (from 1).
    pub(super) struct Linear {
        a: f64,
        b: f64,
        f: f64,
        x: f64,
        y: f64,
        calls: u32,
        pub reject: &'static [u32],
        /// Does it answer jacobian_a / jacobian_b?
        pub jacobians: bool,
    }

    impl Linear {
        pub fn new(a: f64, b: f64, f: f64) -> Linear {
            Linear {
                a,
                b,
                f,
                x: 0.0,
                y: 0.0,
                calls: 0,
                reject: &[],
                jacobians: true,
            }
        }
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
            _: f64,
            _: f64,
            x: Input<'_>,
        ) -> Result<StepOutcome, ParticipantError> {
            self.calls += 1;
            if self.reject.contains(&self.calls) {
                return Ok(StepOutcome::Discard {
                    last_time: 0.0,
                    reason: "rejected".into(),
                });
            }
            self.y = self.a * end(x);
            Ok(StepOutcome::Complete)
        }
        fn step_b(
            &mut self,
            _: f64,
            _: f64,
            y: Input<'_>,
        ) -> Result<StepOutcome, ParticipantError> {
            self.x = self.b * end(y) + self.f;
            Ok(StepOutcome::Complete)
        }
        fn save(&mut self) -> Result<(), ParticipantError> {
            Ok(())
        }
        fn restore(&mut self) -> Result<(), ParticipantError> {
            Ok(())
        }
        fn jacobian_a(&mut self, j: &mut [f64]) -> Result<bool, ParticipantError> {
            j[0] = self.a;
            Ok(self.jacobians)
        }
        fn jacobian_b(&mut self, j: &mut [f64]) -> Result<bool, ParticipantError> {
            j[0] = self.b;
            Ok(self.jacobians)
        }
    }

    /// The step-end value of a scalar input.
    fn end(u: Input<'_>) -> f64 {
        match u {
            Input::Held(v) => v[0],
            Input::Linear { end, .. } => end[0],
        }
    }

    pub(super) fn scheme(kind: Kind, acc: scene::Acceleration) -> Scheme {
        let mut c = scene::Coupling {
            acceleration: Some(acc),
            tolerance: Some(1e-12),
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
                let mut p = Linear::new(-3.0, 1.0, 2.0);
                let mut sch = scheme(kind, acc);
                sch.implicit.relaxation = 0.25;
                let mut e = Engine::new(sch, 1, 1);
                e.start(&mut p).unwrap();
                let Outcome::Complete(st) = e.advance(&mut p, 0.0, 0.1).unwrap() else {
                    panic!("discard")
                };
                let x_star = 2.0 / (1.0 + 3.0);
                assert!(
                    (e.x()[0] - x_star).abs() < 1e-10,
                    "{kind:?} {acc:?}: x = {} after {} iterations",
                    e.x()[0],
                    st.iterations
                );
                assert!((e.y()[0] + 3.0 * x_star).abs() < 1e-9);
                let limit = if acc == Constant { 260 } else { 20 }; // 0.866^k < 1e-12: k ~ 193
                assert!(st.iterations < limit, "{kind:?} {acc:?}: {}", st.iterations);
            }
        }
    }

    /// iqn_jacobian with the exact Jacobians of a linear pair: the Newton step lands on the
    /// fixed point, the second evaluation confirms it (two iterations, where IQN-ILS needs
    /// more); without Jacobians it still converges on its secants.
    #[test]
    fn iqn_jacobian_solves_a_linear_pair_in_two_iterations() {
        use scene::Acceleration::{IqnIls, IqnJacobian};
        let mut its = vec![];
        for (acc, jacobians) in [(IqnJacobian, true), (IqnJacobian, false), (IqnIls, false)] {
            let mut p = Linear::new(-3.0, 1.0, 2.0);
            p.jacobians = jacobians;
            let mut sch = scheme(Kind::SerialImplicit, acc);
            // (0.25 would land on the fixed point by relaxation alone here)
            sch.implicit.relaxation = 0.1;
            let mut e = Engine::new(sch, 1, 1);
            e.start(&mut p).unwrap();
            let Outcome::Complete(st) = e.advance(&mut p, 0.0, 0.1).unwrap() else {
                panic!("discard")
            };
            assert!((e.x()[0] - 0.5).abs() < 1e-10, "{acc:?}: x = {}", e.x()[0]);
            its.push(st.iterations);
        }
        assert_eq!(its[0], 2, "{its:?}");
        assert!(its[1] > 2 && its[2] > 2, "{its:?}");
    }

    /// Plain iteration on a contraction converges; on a divergent pair it stops at
    /// max_iterations, reporting the residual (no NaN).
    #[test]
    fn plain_iteration_contracts_or_reports() {
        let mut p = Linear::new(0.5, 0.5, 1.0);
        let mut e = Engine::new(
            scheme(Kind::SerialImplicit, scene::Acceleration::None),
            1,
            1,
        );
        e.start(&mut p).unwrap();
        let Outcome::Complete(st) = e.advance(&mut p, 0.0, 0.1).unwrap() else {
            panic!()
        };
        assert!((e.x()[0] - 1.0 / 0.75).abs() < 1e-11, "{}", e.x()[0]);
        assert!(st.iterations > 10);
        let mut q = Linear::new(-3.0, 1.0, 2.0);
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
        let mut p = Linear::new(0.5, 0.5, 1.0);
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

    /// Linear extrapolation predicts a linear signal exactly, the quadratic one a parabola on
    /// uneven steps; each falls back to what the history allows.
    #[test]
    fn predictions_are_exact_for_polynomials_of_their_order() {
        let mut out = [0.0];
        let hs = (0.2, 0.1, 0.0);
        predict(1, hs, [&[3.0], &[2.0], &[0.0]], &mut out);
        assert_eq!(out[0], 5.0);
        predict(0, hs, [&[3.0], &[2.0], &[0.0]], &mut out);
        assert_eq!(out[0], 3.0);
        predict(1, (0.2, 0.0, 0.0), [&[3.0], &[2.0], &[0.0]], &mut out);
        assert_eq!(out[0], 3.0, "no history yet: order 0");
        predict(2, hs, [&[3.0], &[2.0], &[0.0]], &mut out);
        assert_eq!(out[0], 5.0, "two values only: order 1");
        // f(t) = 1 + 2 t - 3 t^2 at t = -0.35, -0.1, 0 (steps 0.25 and 0.1), predicted at 0.2.
        let f = |t: f64| 1.0 + 2.0 * t - 3.0 * t * t;
        predict(
            2,
            (0.2, 0.1, 0.25),
            [&[f(0.0)], &[f(-0.1)], &[f(-0.35)]],
            &mut out,
        );
        assert!(
            (out[0] - f(0.2)).abs() < 1e-14,
            "{} against {}",
            out[0],
            f(0.2)
        );
    }

    /// x_{i+1} = b y + f(t) with y = a x (a serial pair whose fixed point moves along a
    /// parabola): the quadratic first guess from iqn_jacobian's fixed-point estimates lands on
    /// it, so after the start-up windows every window converges at its first evaluation; the
    /// linear first guess needs the Newton step in every window. IQN-ILS extrapolates its
    /// answers.
    #[test]
    fn the_quadratic_first_guess_from_estimates_tracks_a_moving_fixed_point() {
        let run = |order: u8| {
            let mut s = scheme(Kind::SerialImplicit, scene::Acceleration::IqnJacobian);
            s.extrapolation = order;
            s.implicit.tolerance = 1e-9;
            let mut e = Engine::new(s, 1, 1);
            let mut p = Linear::new(-0.8, 1.0, 1.0);
            e.start(&mut p).unwrap();
            let mut its = Vec::new();
            for i in 0..12 {
                let t = 0.1 * i as f64;
                p.f = 1.0 + 2.0 * (t + 0.1) - 3.0 * (t + 0.1) * (t + 0.1);
                let Outcome::Complete(st) = e.advance(&mut p, t, 0.1).unwrap() else {
                    panic!("completes")
                };
                its.push(st.iterations);
            }
            its
        };
        // IQN-ILS makes no estimate: its first guesses come from the answers, as before.
        let mut s = scheme(Kind::SerialImplicit, scene::Acceleration::IqnIls);
        s.extrapolation = 1;
        let mut e = Engine::new(s, 1, 1);
        let mut p = Linear::new(-0.8, 1.0, 1.0);
        e.start(&mut p).unwrap();
        for i in 0..5 {
            p.f = 1.0 + 0.3 * i as f64;
            e.advance(&mut p, 0.1 * i as f64, 0.1).unwrap();
            assert_eq!(e.io.x_fit, e.io.x, "step {i}");
            assert_eq!(e.io.x_fit_prev, e.io.x_prev, "step {i}");
        }
        let quadratic = run(2);
        assert!(quadratic[4..].iter().all(|&k| k == 1), "{quadratic:?}");
        let linear = run(1);
        assert!(linear[4..].iter().all(|&k| k == 2), "{linear:?}");
    }
}
