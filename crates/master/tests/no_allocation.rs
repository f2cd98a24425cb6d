//! The coupling schemes allocate nothing once constructed: every work vector, the IQN-ILS columns
//! and its QR work space included, is sized by `Engine::new`. Counted by the shared counting
//! allocator (`testing/alloc_count`: `alloc`, `alloc_zeroed` and `realloc`; its own test binary,
//! so the count sees only this thread's steps).

use master::participant::{ParticipantError, StepOutcome};
use master::scheme::{Coupled, Engine, Input, Outcome, Scheme};

#[global_allocator]
static GLOBAL: alloc_count::Counting = alloc_count::Counting;

/// A: y = A x; B: x = B y + (1 + t) f. Stateless, so save and restore are no-ops.
struct Linear {
    a: [[f64; 3]; 3],
    b: [[f64; 3]; 3],
    f: [f64; 3],
    x: [f64; 3],
    y: [f64; 3],
}

fn apply(m: &[[f64; 3]; 3], u: Input<'_>, out: &mut [f64; 3]) {
    let v = match u {
        Input::Held(v) => v,
        Input::Linear { end, .. } => end,
    };
    for (o, row) in out.iter_mut().zip(m) {
        *o = row.iter().zip(v).map(|(a, b)| a * b).sum();
    }
}

impl Coupled for Linear {
    fn nx(&self) -> usize {
        3
    }
    fn ny(&self) -> usize {
        3
    }
    fn has_b(&self) -> bool {
        true
    }
    fn read_y(&mut self, y: &mut [f64]) -> Result<(), ParticipantError> {
        y.copy_from_slice(&self.y);
        Ok(())
    }
    fn read_x(&mut self, x: &mut [f64]) -> Result<(), ParticipantError> {
        x.copy_from_slice(&self.x);
        Ok(())
    }
    fn step_a(&mut self, _: f64, _: f64, x: Input<'_>) -> Result<StepOutcome, ParticipantError> {
        apply(&self.a, x, &mut self.y);
        Ok(StepOutcome::Complete)
    }
    fn step_b(&mut self, t: f64, h: f64, y: Input<'_>) -> Result<StepOutcome, ParticipantError> {
        apply(&self.b, y, &mut self.x);
        for (x, f) in self.x.iter_mut().zip(&self.f) {
            *x += (1.0 + t + h) * f;
        }
        Ok(StepOutcome::Complete)
    }
    fn save(&mut self) -> Result<(), ParticipantError> {
        Ok(())
    }
    fn restore(&mut self) -> Result<(), ParticipantError> {
        Ok(())
    }
}

#[test]
fn steps_allocate_nothing() {
    use scene::Acceleration::*;
    use scene::Scheme::*;
    for scheme in [
        SerialExplicit,
        SerialExplicitFluidFirst,
        ParallelExplicit,
        SerialImplicit,
        ParallelImplicit,
    ] {
        let accelerations: &[_] = if scheme.is_implicit() {
            &[None, Constant, Aitken, IqnIls]
        } else {
            &[None]
        };
        for &acceleration in accelerations {
            let c = scene::Coupling {
                scheme,
                acceleration: Some(acceleration),
                relaxation: 0.3,
                tolerance: Some(1e-10),
                max_iterations: 200,
                extrapolation: Some(1),
                ..Default::default()
            };
            let mut pair = Linear {
                a: [[-0.8, 0.1, 0.0], [0.2, -0.9, 0.1], [0.0, 0.3, -0.7]],
                b: [[1.0, 0.2, 0.0], [0.0, 1.1, 0.3], [0.1, 0.0, 0.9]],
                f: [1.0, 2.0, 3.0],
                x: [0.0; 3],
                y: [0.0; 3],
            };
            let mut e = Engine::new(Scheme::from_coupling(&c), 3, 3);
            e.start(&mut pair).unwrap();
            let (n, iterations) = alloc_count::allocations_during(|| {
                let mut iterations = 0;
                for i in 0..30 {
                    let Outcome::Complete(st) =
                        e.advance(&mut pair, 0.01 * i as f64, 0.01).unwrap()
                    else {
                        panic!("{scheme:?} {acceleration:?}: not complete")
                    };
                    iterations += st.iterations;
                }
                iterations
            });
            assert_eq!(n, 0, "{scheme:?} {acceleration:?}: {n} allocations");
            assert!(
                iterations > 30 || !scheme.is_implicit(),
                "{scheme:?} {acceleration:?} iterated"
            );
        }
    }
}
