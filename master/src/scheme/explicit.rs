//! The explicit schemes: each participant steps once per step, from lagged (predicted) or
//! just computed inputs, in the order of the kind.

use super::{computed, discarded, lagged, Coupled, Interface, Kind, Outcome, Scheme, Side};
use super::{ParticipantError, StepStats};

/// One explicit step; `Err(outcome)` when a participant discarded.
pub(super) fn step(
    s: &Scheme,
    io: &mut Interface,
    c: &mut dyn Coupled,
    t: f64,
    h: f64,
) -> Result<Result<StepStats, Outcome>, ParticipantError> {
    let (e, i, h_prev) = (s.extrapolation, s.interpolation, io.h_prev);
    let one = StepStats::ONE;
    // Step a side; a discard ends the step.
    macro_rules! on {
        ($side:expr, $result:expr) => {
            if let Some(o) = discarded($side, $result?, one) {
                return Ok(Err(o));
            }
        };
    }
    match s.kind {
        Kind::SerialExplicitBFirst => {
            on!(
                Side::B,
                c.step_b(t, h, lagged(e, h_prev, &io.y, &io.y_pred))
            );
            c.read_x(&mut io.x_new)?;
            on!(Side::A, c.step_a(t, h, computed(i, &io.x, &io.x_new)));
            c.read_y(&mut io.y_new)?;
        }
        Kind::SerialExplicitAFirst => {
            on!(
                Side::A,
                c.step_a(t, h, lagged(e, h_prev, &io.x, &io.x_pred))
            );
            c.read_y(&mut io.y_new)?;
            on!(Side::B, c.step_b(t, h, computed(i, &io.y, &io.y_new)));
            c.read_x(&mut io.x_new)?;
        }
        Kind::ParallelExplicit => {
            on!(
                Side::B,
                c.step_b(t, h, lagged(e, h_prev, &io.y, &io.y_pred))
            );
            on!(
                Side::A,
                c.step_a(t, h, lagged(e, h_prev, &io.x, &io.x_pred))
            );
            c.read_x(&mut io.x_new)?;
            c.read_y(&mut io.y_new)?;
        }
        Kind::SerialImplicit | Kind::ParallelImplicit => unreachable!("an implicit kind"),
    }
    Ok(Ok(one))
}
