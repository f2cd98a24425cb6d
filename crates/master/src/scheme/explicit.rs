//! The explicit schemes: each participant steps once per step, from lagged (predicted) or
//! just computed inputs, in the order of the kind.

use super::{computed, lagged, Halt, Interface, Kind, Scheme, Window};

/// One explicit step.
pub(super) fn step(s: &Scheme, io: &mut Interface, w: &mut Window<'_>) -> Result<(), Halt> {
    let (e, i, h_prev) = (s.extrapolation, s.interpolation, io.h_prev);
    match s.kind {
        Kind::SerialExplicitBFirst => {
            w.b(lagged(e, h_prev, &io.y, &io.y_pred))?;
            w.c.read_x(&mut io.x_new)?;
            w.a(computed(i, &io.x, &io.x_new))?;
            w.c.read_y(&mut io.y_new)?;
        }
        Kind::SerialExplicitAFirst => {
            w.a(lagged(e, h_prev, &io.x, &io.x_pred))?;
            w.c.read_y(&mut io.y_new)?;
            w.b(computed(i, &io.y, &io.y_new))?;
            w.c.read_x(&mut io.x_new)?;
        }
        Kind::ParallelExplicit => {
            w.b(lagged(e, h_prev, &io.y, &io.y_pred))?;
            w.a(lagged(e, h_prev, &io.x, &io.x_pred))?;
            w.c.read_x(&mut io.x_new)?;
            w.c.read_y(&mut io.y_new)?;
        }
        Kind::SerialImplicit | Kind::ParallelImplicit => unreachable!("an implicit kind"),
    }
    Ok(())
}
