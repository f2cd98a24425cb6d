//! The implicit schemes: fixed-point iterations z = H(z) within a step, both participants rolled
//! back to t_i between iterations. A [`Form`] says what z is and how the participants compute
//! H(z) (serial: z = x through B(A(x)); parallel: z = (x, y) weighted by a preconditioner, through (B(y), A(x))); the
//! loop around it, with the acceleration, the stopping rule and the one restart, is the same.

use super::acceleration::{self, Acceleration};
use super::convergence::{Criterion, Field, Verdict};
use super::preconditioner::Preconditioner;
use super::{computed, norm, Discard, Halt, Interface, Kind, Outcome, Scheme, StepStats, Window};

/// What an implicit scheme iterates on.
trait Form {
    /// The window's first guess z, from the predicted inputs.
    fn first_guess(&mut self, io: &Interface, z: &mut [f64]);
    /// Step both participants from guess z; their answers in io.x_new, io.y_new.
    fn evaluate(&mut self, w: &mut Window<'_>, io: &mut Interface, z: &[f64]) -> Result<(), Halt>;
    /// zt = H(z) from the answers. The first evaluation of a window may reweigh z (the parallel
    /// form's preconditioner), and with it the acceleration's stored vectors.
    fn image(&mut self, io: &Interface, z: &mut [f64], zt: &mut [f64], acc: &mut dyn Acceleration);
    /// The norms of x and y at this iteration, r = zt - z.
    fn norms(&mut self, io: &Interface, r: &[f64]) -> (Field, Field);
    /// dH/dz of the evaluation just made, column-major into `j` (n x n), or why there is none.
    fn jacobian(&mut self, w: &mut Window<'_>, j: &mut [f64]) -> Result<Linearised, Halt>;
    /// Whether z is x itself (unscaled), so an estimate of the fixed point in z is one of x.
    fn z_is_x(&self) -> bool {
        false
    }
}

/// Whether the evaluation just made came with its Jacobian.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Linearised {
    Yes,
    /// A participant (or the form) provides no Jacobians at all.
    NotProvided,
    /// The participants could not linearise this step (the fluid's collapse step, whose end
    /// state is not a step of the model): an expected event, not the user's to fix.
    NotThisStep,
}

/// Gauss-Seidel: z = x; y is A's answer, its change tracked for the pressure measure.
struct Serial {
    interpolation: u8,
    y_iter_old: Vec<f64>,
    /// dy/dx of A (ny x nx) and dx/dy of B (nx x ny), column-major, for `jacobian`.
    ja: Vec<f64>,
    jb: Vec<f64>,
}

impl Form for Serial {
    fn first_guess(&mut self, io: &Interface, z: &mut [f64]) {
        z.copy_from_slice(&io.x_pred);
        self.y_iter_old.copy_from_slice(&io.y);
    }

    fn z_is_x(&self) -> bool {
        true
    }

    fn evaluate(&mut self, w: &mut Window<'_>, io: &mut Interface, z: &[f64]) -> Result<(), Halt> {
        w.a(computed(self.interpolation, &io.x, z))?;
        w.c.read_y(&mut io.y_new)?;
        w.b(computed(self.interpolation, &io.y, &io.y_new))?;
        w.c.read_x(&mut io.x_new)?;
        Ok(())
    }

    fn image(&mut self, io: &Interface, _: &mut [f64], zt: &mut [f64], _: &mut dyn Acceleration) {
        zt.copy_from_slice(&io.x_new);
    }

    fn norms(&mut self, io: &Interface, r: &[f64]) -> (Field, Field) {
        let ry = io
            .y_new
            .iter()
            .zip(&self.y_iter_old)
            .map(|(a, b)| (a - b) * (a - b))
            .sum::<f64>()
            .sqrt();
        self.y_iter_old.copy_from_slice(&io.y_new);
        fields(norm(r), ry, io)
    }

    /// H = B(A(x)): dH/dx = (dx/dy) (dy/dx), both of the steps just taken, B's factor applied
    /// to the columns of A's (`Coupled::jacobian_b_times`). A participant that
    /// cannot linearise this step (the fluid's collapse step) leaves the window without one.
    fn jacobian(&mut self, w: &mut Window<'_>, j: &mut [f64]) -> Result<Linearised, Halt> {
        let got =
            w.c.jacobian_a(&mut self.ja)
                .and_then(|a| Ok(a && w.c.jacobian_b_times(&self.ja, j, &mut self.jb)?));
        Ok(match got {
            Ok(true) => Linearised::Yes,
            Ok(false) => Linearised::NotProvided,
            Err(e) => {
                log::info!(
                    "implicit coupling: no interface Jacobian at t = {} ({e}); the step iterates on secants",
                    w.t
                );
                Linearised::NotThisStep
            }
        })
    }
}

fn fields(rx: f64, ry: f64, io: &Interface) -> (Field, Field) {
    let field = |residual, v: &[f64]| Field {
        residual,
        value: norm(v),
    };
    (field(rx, &io.x_new), field(ry, &io.y_new))
}

/// Jacobi: z = (w_x x, w_y y), both participants stepping from the same guess; the weights are
/// the [`Preconditioner`]'s.
struct Parallel {
    interpolation: u8,
    /// The unweighted guesses.
    x_guess: Vec<f64>,
    y_guess: Vec<f64>,
    pre: Preconditioner,
}

impl Form for Parallel {
    /// Unweighted: the first evaluation sets the weights.
    fn first_guess(&mut self, io: &Interface, z: &mut [f64]) {
        self.pre.begin_window();
        let nx = io.x_pred.len();
        z[..nx].copy_from_slice(&io.x_pred);
        z[nx..].copy_from_slice(&io.y_pred);
    }

    fn evaluate(&mut self, w: &mut Window<'_>, io: &mut Interface, z: &[f64]) -> Result<(), Halt> {
        self.pre.revert(z, &mut self.x_guess, &mut self.y_guess);
        w.b(computed(self.interpolation, &io.y, &self.y_guess))?;
        w.a(computed(self.interpolation, &io.x, &self.x_guess))?;
        w.c.read_x(&mut io.x_new)?;
        w.c.read_y(&mut io.y_new)?;
        Ok(())
    }

    fn image(&mut self, io: &Interface, z: &mut [f64], zt: &mut [f64], acc: &mut dyn Acceleration) {
        if let Some(change) = self.pre.weigh(&io.x_new, &io.y_new) {
            if !change.is_identity() {
                acc.rescale(&change);
            }
            self.pre.apply(&self.x_guess, &self.y_guess, z);
        }
        self.pre.apply(&io.x_new, &io.y_new, zt);
    }

    /// Not provided for the stacked unknown (the scene rules keep iqn_jacobian serial).
    fn jacobian(&mut self, _: &mut Window<'_>, _: &mut [f64]) -> Result<Linearised, Halt> {
        Ok(Linearised::NotProvided)
    }

    fn norms(&mut self, io: &Interface, r: &[f64]) -> (Field, Field) {
        let (rx, ry) = self.pre.field_norms(r);
        fields(rx, ry, io)
    }
}

/// What follows an iteration.
enum Next {
    Iterate,
    /// With whether the acceleration estimated the fixed point into `io.x_fit_new`.
    Accepted(StepStats, bool),
    Failed(Failure),
}

/// Why a window's iterations stopped short.
enum Failure {
    Rejected(Discard),
    Diverged { residual: f64 },
}

/// The work space of the implicit iterations, allocated once.
pub(super) struct Iterations {
    form: Box<dyn Form>,
    acc: Box<dyn Acceleration>,
    criterion: Criterion,
    z: Vec<f64>,
    zt: Vec<f64>,
    r: Vec<f64>,
    /// dH/dz of the last evaluation (empty unless the acceleration uses it).
    jac: Vec<f64>,
    /// A missing Jacobian was reported once.
    warned: bool,
}

impl Iterations {
    pub fn new(s: &Scheme, nx: usize, ny: usize) -> Iterations {
        let interpolation = s.interpolation;
        let (form, n): (Box<dyn Form>, usize) = match s.kind {
            Kind::ParallelImplicit => (
                Box::new(Parallel {
                    interpolation,
                    x_guess: vec![0.0; nx],
                    y_guess: vec![0.0; ny],
                    pre: Preconditioner::new(nx),
                }),
                nx + ny,
            ),
            _ => (
                Box::new(Serial {
                    interpolation,
                    y_iter_old: vec![0.0; ny],
                    ja: vec![0.0; nx * ny],
                    jb: vec![0.0; nx * ny],
                }),
                nx,
            ),
        };
        let mut it = Iterations {
            form,
            acc: acceleration::new(&s.implicit, n),
            criterion: Criterion::new(&s.implicit),
            z: vec![0.0; n],
            zt: vec![0.0; n],
            r: vec![0.0; n],
            jac: Vec::new(),
            warned: false,
        };
        if it.acc.wants_jacobian() {
            it.jac = vec![0.0; n * n];
        }
        it
    }

    fn begin(&mut self, io: &Interface) {
        self.form.first_guess(io, &mut self.z);
        self.acc.begin_window();
    }

    fn stats(&self, iterations: u32, residual: f64, restarted: bool) -> StepStats {
        StepStats {
            iterations,
            residual,
            relaxation: self.acc.relaxation(),
            restarted,
        }
    }

    /// One iteration k: evaluate, judge, and accelerate.
    fn iteration(
        &mut self,
        w: &mut Window<'_>,
        io: &mut Interface,
        k: u32,
        restarted: bool,
    ) -> Result<Next, Halt> {
        match self.form.evaluate(w, io, &self.z) {
            Ok(()) => {}
            Err(Halt::Discard(d)) => return Ok(Next::Failed(Failure::Rejected(d))),
            Err(e) => return Err(e),
        }
        self.form
            .image(io, &mut self.z, &mut self.zt, self.acc.as_mut());
        for ((r, a), b) in self.r.iter_mut().zip(&self.zt).zip(&self.z) {
            *r = a - b;
        }
        let (fx, fy) = self.form.norms(io, &self.r);
        let (verdict, res) = self.criterion.judge(k, fx, fy);
        Ok(match verdict {
            Verdict::Iterate => {
                // The Jacobian of every evaluation that does not end the window: Newton's own
                // (a window's first only is a chord method, linear where the pair is nonlinear).
                if self.acc.wants_jacobian() {
                    let lin = self.form.jacobian(w, &mut self.jac)?;
                    let got = lin == Linearised::Yes;
                    if lin == Linearised::NotProvided && k == 1 && !self.warned {
                        self.warned = true;
                        log::warn!("implicit coupling: no interface Jacobian at t = {} (a participant provides no directional derivatives); iqn_jacobian iterates on secants from relaxation", w.t);
                    }
                    if got || k == 1 {
                        self.acc.set_jacobian(got.then_some(self.jac.as_slice()));
                    }
                }
                self.acc.update(k, &mut self.z, &self.zt, &self.r);
                Next::Iterate
            }
            Verdict::Accept { converged } => {
                if !converged {
                    let t = w.t;
                    log::warn!("implicit coupling: not converged at t = {t} after {k} iterations (residual {res:.3e})");
                }
                let fitted = converged
                    && self.form.z_is_x()
                    && self
                        .acc
                        .fixed_point_estimate(&self.z, &self.r, &mut io.x_fit_new);
                self.acc.end_window();
                Next::Accepted(self.stats(k, res, restarted), fitted)
            }
            Verdict::Diverged => Next::Failed(Failure::Diverged { residual: res }),
        })
    }

    /// The iterations of one step. A step whose iterations fail is retried once from the
    /// prediction, everything the acceleration learnt forgotten, if it learns at all (IQN-ILS); a
    /// rejected first guess of the step is not retried (it would fail again). Also returns
    /// whether the acceleration left its estimate of the fixed point in `io.x_fit_new`.
    pub fn step(
        &mut self,
        io: &mut Interface,
        w: &mut Window<'_>,
    ) -> Result<(StepStats, bool), Halt> {
        w.c.save()?;
        self.begin(io);
        let t = w.t;
        let mut k = 0u32;
        let mut restarted = false;
        loop {
            k += 1;
            if k > 1 {
                w.c.restore()?;
                if (w.stop)() {
                    return Err(Halt::Ended(Outcome::Interrupted {
                        at: t,
                        stats: self.stats(k - 1, f64::NAN, restarted),
                    }));
                }
            }
            let failure = match self.iteration(w, io, k, restarted)? {
                Next::Iterate => continue,
                Next::Accepted(stats, fitted) => return Ok((stats, fitted)),
                Next::Failed(failure) => failure,
            };
            let retry = !restarted
                && !matches!(failure, Failure::Rejected(_) if k == 1)
                && self.acc.forget();
            if retry {
                restarted = true;
                match &failure {
                    Failure::Rejected(d) => log::warn!("implicit coupling: {:?} rejected iteration {k} at t = {t} ({}); restarting the step without reused IQN columns", d.side, d.reason),
                    Failure::Diverged { residual } => log::warn!("implicit coupling: the iterations diverged at t = {t} (iteration {k}, residual {residual:.3e}); restarting the step without reused IQN columns"),
                }
                self.begin(io);
                w.c.restore()?;
                k = 0;
                continue;
            }
            return Err(Halt::Ended(match failure {
                Failure::Rejected(d) => d.outcome(self.stats(k, f64::NAN, restarted)),
                Failure::Diverged { residual } => {
                    // Back to t_i: the outputs then hold the last accepted state.
                    w.c.restore()?;
                    Outcome::Diverged {
                        at: t,
                        stats: self.stats(k, residual, restarted),
                    }
                }
            }));
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{scheme, Linear};
    use super::super::Engine;
    use super::*;
    use scene::Acceleration::{Aitken, IqnIls};

    fn engine(acc: scene::Acceleration, relaxation: f64, max_iterations: u32) -> Engine {
        let mut s = scheme(Kind::SerialImplicit, acc);
        s.implicit.relaxation = relaxation;
        s.implicit.max_iterations = max_iterations;
        Engine::new(s, 1, 1)
    }

    fn advance(e: &mut Engine, p: &mut Linear) -> Outcome {
        e.start(p).unwrap();
        e.advance(p, 0.0, 0.1).unwrap()
    }

    /// IQN-ILS retries a step once after a rejected iteration (A's second call), then completes
    /// or, rejected again, gives up; a rejected first guess and Aitken are not retried.
    #[test]
    fn a_rejected_iteration_restarts_once() {
        let mut p = Linear::new(-3.0, 1.0, 2.0);
        p.reject = &[2];
        let Outcome::Complete(st) = advance(&mut engine(IqnIls, 0.25, 50), &mut p) else {
            panic!("completes after the restart")
        };
        assert!(st.restarted);
        let mut p = Linear::new(-3.0, 1.0, 2.0);
        p.reject = &[2, 4];
        let out = advance(&mut engine(IqnIls, 0.25, 50), &mut p);
        let Outcome::Discard { stats, .. } = out else {
            panic!("{out:?}")
        };
        assert!(stats.restarted && stats.iterations == 2, "{stats:?}");
        for (acc, reject) in [(IqnIls, &[1][..]), (Aitken, &[2])] {
            let mut p = Linear::new(-3.0, 1.0, 2.0);
            p.reject = reject;
            let out = advance(&mut engine(acc, 0.25, 50), &mut p);
            let Outcome::Discard { stats, .. } = out else {
                panic!("{out:?}")
            };
            assert!(!stats.restarted, "{acc:?} {reject:?}");
        }
    }

    /// With relaxation 1 and two iterations, x = -3 x + 2 ends worse than it began: IQN-ILS
    /// tries once more and reports the divergence, Aitken reports it at once.
    #[test]
    fn a_diverging_step_restarts_once_then_reports() {
        for (acc, restarted) in [(IqnIls, true), (Aitken, false)] {
            let mut p = Linear::new(-3.0, 1.0, 2.0);
            let out = advance(&mut engine(acc, 1.0, 2), &mut p);
            let Outcome::Diverged { stats, .. } = out else {
                panic!("{out:?}")
            };
            assert_eq!((stats.iterations, stats.restarted), (2, restarted));
            assert!(stats.residual > 1.0);
        }
    }
}
