//! The implicit schemes: fixed-point iterations z = H(z) within a step, both participants rolled
//! back to t_i between iterations. A [`Form`] says what z is and how the participants compute
//! H(z) (serial: z = x through B(A(x)); parallel: z = (x, y) scaled, through (B(y), A(x))); the
//! loop around it, with the acceleration, the stopping rule and the one restart, is the same.

use super::acceleration::{self, Acceleration};
use super::convergence::{Criterion, Field, Verdict};
use super::{computed, norm, Coupled, Interface, Kind, Outcome, Scheme, Side, StepStats};
use crate::participant::{ParticipantError, StepResult};

/// What an implicit scheme iterates on.
trait Form {
    /// The window's first guess z, from the predicted inputs.
    fn first_guess(&mut self, io: &Interface, z: &mut [f64]);
    /// zt = H(z) through the participants, their unscaled answers left in io.x_new, io.y_new.
    /// The side that discarded, if one did.
    #[allow(clippy::too_many_arguments)]
    fn evaluate(
        &mut self,
        c: &mut dyn Coupled,
        t: f64,
        h: f64,
        io: &mut Interface,
        z: &mut [f64],
        zt: &mut [f64],
        acc: &mut dyn Acceleration,
    ) -> Result<Option<(Side, StepResult)>, ParticipantError>;
    /// The norms of x and y at this iteration, r = zt - z.
    fn norms(&mut self, io: &Interface, r: &[f64]) -> (Field, Field);
}

/// Gauss-Seidel: z = x; y is A's answer, its change tracked for the pressure measure.
struct Serial {
    interpolation: u8,
    y_iter_old: Vec<f64>,
}

impl Form for Serial {
    fn first_guess(&mut self, io: &Interface, z: &mut [f64]) {
        z.copy_from_slice(&io.x_pred);
        self.y_iter_old.copy_from_slice(&io.y);
    }

    fn evaluate(
        &mut self,
        c: &mut dyn Coupled,
        t: f64,
        h: f64,
        io: &mut Interface,
        z: &mut [f64],
        zt: &mut [f64],
        _acc: &mut dyn Acceleration,
    ) -> Result<Option<(Side, StepResult)>, ParticipantError> {
        let ra = c.step_a(t, h, computed(self.interpolation, &io.x, z))?;
        if ra != StepResult::Complete {
            return Ok(Some((Side::A, ra)));
        }
        c.read_y(&mut io.y_new)?;
        let rb = c.step_b(t, h, computed(self.interpolation, &io.y, &io.y_new))?;
        if rb != StepResult::Complete {
            return Ok(Some((Side::B, rb)));
        }
        c.read_x(&mut io.x_new)?;
        zt.copy_from_slice(&io.x_new);
        Ok(None)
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
}

fn fields(rx: f64, ry: f64, io: &Interface) -> (Field, Field) {
    let field = |residual, v: &[f64]| Field {
        residual,
        value: norm(v),
    };
    (field(rx, &io.x_new), field(ry, &io.y_new))
}

/// Jacobi: z = (sx x, sy y), both participants stepping from the same guess. The scales, the
/// inverse rms of each field's first answers of the window, keep one field from dominating the
/// least squares of IQN-ILS.
struct Parallel {
    interpolation: u8,
    nx: usize,
    /// The unscaled guesses.
    x_guess: Vec<f64>,
    y_guess: Vec<f64>,
    scale: (f64, f64),
    /// The scaling of the last window, which the acceleration's stored data are in.
    scale_used: (f64, f64),
    /// The first evaluation of a window sets the scales.
    rescale: bool,
}

impl Form for Parallel {
    /// Unscaled: the first evaluation sets the scaling.
    fn first_guess(&mut self, io: &Interface, z: &mut [f64]) {
        self.scale = (1.0, 1.0);
        self.rescale = true;
        z[..self.nx].copy_from_slice(&io.x_pred);
        z[self.nx..].copy_from_slice(&io.y_pred);
    }

    fn evaluate(
        &mut self,
        c: &mut dyn Coupled,
        t: f64,
        h: f64,
        io: &mut Interface,
        z: &mut [f64],
        zt: &mut [f64],
        acc: &mut dyn Acceleration,
    ) -> Result<Option<(Side, StepResult)>, ParticipantError> {
        let nx = self.nx;
        let (sx, sy) = self.scale;
        for (p, z) in self.x_guess.iter_mut().zip(&z[..nx]) {
            *p = z / sx;
        }
        for (p, z) in self.y_guess.iter_mut().zip(&z[nx..]) {
            *p = z / sy;
        }
        let rb = c.step_b(t, h, computed(self.interpolation, &io.y, &self.y_guess))?;
        if rb != StepResult::Complete {
            return Ok(Some((Side::B, rb)));
        }
        let ra = c.step_a(t, h, computed(self.interpolation, &io.x, &self.x_guess))?;
        if ra != StepResult::Complete {
            return Ok(Some((Side::A, ra)));
        }
        c.read_x(&mut io.x_new)?;
        c.read_y(&mut io.y_new)?;
        if self.rescale {
            // By the first answers: the values at t_i may be all zero (a structure at rest).
            let rms = |v: &[f64]| {
                let n = norm(v) / (v.len().max(1) as f64).sqrt();
                if n > 0.0 && n.is_finite() {
                    1.0 / n
                } else {
                    1.0
                }
            };
            let old = self.scale_used;
            self.scale = (rms(&io.x_new), rms(&io.y_new));
            self.scale_used = self.scale;
            self.rescale = false;
            let ratio = (self.scale.0 / old.0, self.scale.1 / old.1);
            if ratio != (1.0, 1.0) {
                acc.rescale(nx, ratio);
            }
            scale_into(&mut z[..nx], &self.x_guess, self.scale.0);
            scale_into(&mut z[nx..], &self.y_guess, self.scale.1);
        }
        scale_into(&mut zt[..nx], &io.x_new, self.scale.0);
        scale_into(&mut zt[nx..], &io.y_new, self.scale.1);
        Ok(None)
    }

    fn norms(&mut self, io: &Interface, r: &[f64]) -> (Field, Field) {
        let rx = norm(&r[..self.nx]) / self.scale.0;
        let ry = norm(&r[self.nx..]) / self.scale.1;
        fields(rx, ry, io)
    }
}

/// out = v s.
fn scale_into(out: &mut [f64], v: &[f64], s: f64) {
    for (o, v) in out.iter_mut().zip(v) {
        *o = v * s;
    }
}

/// Why a window's iterations stopped short.
enum Failure {
    Discard {
        side: Side,
        last_time: f64,
        reason: String,
    },
    Diverged {
        residual: f64,
    },
}

/// The work space of the implicit iterations, allocated once.
pub(super) struct Iterations {
    form: Box<dyn Form>,
    acc: Box<dyn Acceleration>,
    criterion: Criterion,
    z: Vec<f64>,
    zt: Vec<f64>,
    r: Vec<f64>,
}

impl Iterations {
    pub fn new(s: &Scheme, nx: usize, ny: usize) -> Iterations {
        let interpolation = s.interpolation;
        let (form, n): (Box<dyn Form>, usize) = match s.kind {
            Kind::ParallelImplicit => (
                Box::new(Parallel {
                    interpolation,
                    nx,
                    x_guess: vec![0.0; nx],
                    y_guess: vec![0.0; ny],
                    scale: (1.0, 1.0),
                    scale_used: (1.0, 1.0),
                    rescale: false,
                }),
                nx + ny,
            ),
            _ => (
                Box::new(Serial {
                    interpolation,
                    y_iter_old: vec![0.0; ny],
                }),
                nx,
            ),
        };
        Iterations {
            form,
            acc: acceleration::new(&s.implicit, n),
            criterion: Criterion::new(&s.implicit),
            z: vec![0.0; n],
            zt: vec![0.0; n],
            r: vec![0.0; n],
        }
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

    /// The iterations of one step from t by h. `Err(outcome)` when a participant discarded or
    /// the iterations diverged, also after the one restart from the prediction with what the
    /// acceleration learnt forgotten.
    pub fn step(
        &mut self,
        io: &mut Interface,
        c: &mut dyn Coupled,
        t: f64,
        h: f64,
    ) -> Result<Result<StepStats, Outcome>, ParticipantError> {
        c.save()?;
        self.begin(io);
        let mut k = 0u32;
        let mut restarted = false;
        loop {
            k += 1;
            if k > 1 {
                c.restore()?;
            }
            let discard =
                self.form
                    .evaluate(c, t, h, io, &mut self.z, &mut self.zt, self.acc.as_mut())?;
            let failure = if let Some((side, res)) = discard {
                let StepResult::Discard { last_time, reason } = res else {
                    unreachable!("evaluate returns discards only")
                };
                Failure::Discard {
                    side,
                    last_time,
                    reason,
                }
            } else {
                for ((r, a), b) in self.r.iter_mut().zip(&self.zt).zip(&self.z) {
                    *r = a - b;
                }
                let (fx, fy) = self.form.norms(io, &self.r);
                match self.criterion.judge(k, fx, fy) {
                    (Verdict::Iterate, _) => {
                        self.acc.update(k, &mut self.z, &self.zt, &self.r);
                        continue;
                    }
                    (Verdict::Accept { converged }, res) => {
                        if !converged {
                            log::warn!("implicit coupling: not converged at t = {t} after {k} iterations (residual {res:.3e})");
                        }
                        self.acc.end_window();
                        return Ok(Ok(self.stats(k, res, restarted)));
                    }
                    (Verdict::Diverged, residual) => Failure::Diverged { residual },
                }
            };
            // A first guess of the model rejected by a participant is retried, the first guess
            // of the step is not (it would fail again).
            let retry = !restarted
                && !matches!(failure, Failure::Discard { .. } if k == 1)
                && self.acc.forget();
            if retry {
                restarted = true;
                match &failure {
                    Failure::Discard { side, reason, .. } => log::warn!("implicit coupling: {side:?} rejected iteration {k} at t = {t} ({reason}); restarting the step without reused IQN columns"),
                    Failure::Diverged { residual } => log::warn!("implicit coupling: the iterations diverged at t = {t} (iteration {k}, residual {residual:.3e}); restarting the step without reused IQN columns"),
                }
                self.begin(io);
                c.restore()?;
                k = 0;
                continue;
            }
            return Ok(Err(match failure {
                Failure::Discard {
                    side,
                    last_time,
                    reason,
                } => Outcome::Discard {
                    side,
                    last_time,
                    reason,
                    stats: self.stats(k, f64::NAN, restarted),
                },
                Failure::Diverged { residual } => {
                    // Back to t_i: the outputs then hold the last accepted state.
                    c.restore()?;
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
