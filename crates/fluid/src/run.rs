//! A simple driver for uncoupled (rigid / free-field) runs.

use crate::error::FluidError;
use crate::model::{Collapse, Diagnostics, FluidModel, FluidParams, FluidState, Status};

/// One history row.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HistoryRow {
    /// Time.
    pub t: f64,
    /// Step that led here.
    pub dt: f64,
    /// North pole height.
    pub z_north: f64,
    /// South pole height.
    pub z_south: f64,
    /// Equivalent radius.
    pub r_eq: f64,
    /// Volume centroid height.
    pub centroid_z: f64,
    /// Total energy (KE + p_inf V + gas energy).
    pub energy: f64,
    /// Largest speed on the bubble.
    pub speed_max: f64,
}

/// Result of [`run_uncoupled`].
#[derive(Debug, Clone)]
pub struct RunResult {
    /// History, one row per step (row 0: initial state).
    pub history: Vec<HistoryRow>,
    /// Final state (the last valid one).
    pub state: FluidState,
    /// Final diagnostics.
    pub diagnostics: Diagnostics,
    /// Pole meeting, if it happened (or its projection when the surface failed first).
    pub collapse: Option<Collapse>,
    /// Why the run ended: "collapse", "t_end", "max_steps" or a surface failure.
    pub end: String,
    /// Steps taken.
    pub steps: usize,
    /// Time of the first maximum of the equivalent radius and that radius.
    pub first_max: (f64, f64),
    /// Time of the first minimum of the equivalent radius after the first maximum, and that
    /// radius (NaN if none).
    pub first_min_after_max: (f64, f64),
    /// Largest relative energy change `|E - E0| / |E0|` over the run.
    pub energy_drift: f64,
    /// Steps at which the step rule hit its lower clamp.
    pub steps_at_dt_min: usize,
    /// The boundary-element work of the run (its solves are the cost of a step).
    pub bem: crate::bem::BemStats,
}

/// Step until the poles meet, the surface fails, `t_end` or `max_steps`. A surface failure ends
/// the run with `end` naming the reason and the last valid state (not an `Err`).
pub fn run_uncoupled(
    params: FluidParams,
    t_end: f64,
    max_steps: usize,
) -> Result<RunResult, FluidError> {
    let dt_min = params.dt_max / params.dt_min_ratio;
    let mut model = FluidModel::new(params)?;
    if model.n_interface() != 0 {
        return Err(FluidError::InvalidInput(
            "run_uncoupled drives rigid boundaries and the free field only; compliant boundaries need vn input".into(),
        ));
    }
    let mut st = model.initial_state(None)?;
    let d0 = model.diagnostics(&st);
    let row = |d: &Diagnostics, t: f64, dt: f64| HistoryRow {
        t,
        dt,
        z_north: d.z_north,
        z_south: d.z_south,
        r_eq: d.r_eq,
        centroid_z: d.centroid_z,
        energy: d.energy,
        speed_max: d.speed_max,
    };
    let mut history = vec![row(&d0, 0.0, 0.0)];
    let e0 = d0.energy;
    let mut drift = 0.0f64;
    let mut end = String::from("max_steps");
    let mut at_min = 0;
    let mut steps = 0;
    while steps < max_steps {
        if crate::landing::arrived(st.t, t_end) {
            end = "t_end".into();
            break;
        }
        let mut dt = model.dt_next(&st);
        if dt <= dt_min * (1.0 + 1e-12) {
            at_min += 1;
        }
        dt = crate::landing::step_toward(t_end - st.t, dt);
        match model.step(&mut st, dt, &[], &[]) {
            Ok(rep) if rep.collapsed => {
                end = match st.status {
                    Status::MinimumVolume => "minimum volume",
                    Status::Contact => "contact",
                    _ => "collapse",
                }
                .into();
                let d = model.diagnostics(&st);
                drift = drift.max(((d.energy - e0) / e0).abs());
                if st.status == Status::MinimumVolume {
                    history.push(row(&d, st.t, rep.dt));
                }
                break;
            }
            Ok(rep) => {
                let d = model.diagnostics(&st);
                drift = drift.max(((d.energy - e0) / e0).abs());
                history.push(row(&d, st.t, rep.dt));
            }
            Err(FluidError::InvalidSurface { reason, .. }) => {
                end = reason.name().to_string();
                break;
            }
            Err(e) => return Err(e),
        }
        steps += 1;
    }
    debug_assert!(matches!(
        st.status,
        Status::Running
            | Status::Collapsed
            | Status::MinimumVolume
            | Status::Contact
            | Status::Failed(_)
    ));
    // Extrema of the equivalent radius from the history: the first maximum is the largest radius
    // before the radius first falls 0.1 % below the largest so far, the first minimum after it
    // the smallest before the radius first rises 0.1 % above the smallest so far; the slight
    // volume change of a smoothing step (2e-5 relative) is not an extremum.
    let req: Vec<f64> = history.iter().map(|h| h.r_eq).collect();
    let mut first_max = (f64::NAN, f64::NAN);
    let mut first_min = (f64::NAN, f64::NAN);
    if let Some(imax) = phase_extremum(
        &req,
        0,
        |v, best| v > best,
        |v, best| v < (1.0 - 1e-3) * best,
    ) {
        first_max = parabola_peak_at(&history, imax);
        if let Some(imin) = phase_extremum(
            &req,
            imax,
            |v, best| v < best,
            |v, best| v > (1.0 + 1e-3) * best,
        ) {
            first_min = parabola_peak_at(&history, imin);
        }
    }
    let diagnostics = model.diagnostics(&st);
    Ok(RunResult {
        history,
        collapse: st.history.collapse,
        state: st,
        diagnostics,
        end,
        steps,
        first_max,
        first_min_after_max: first_min,
        energy_drift: drift,
        steps_at_dt_min: at_min,
        bem: model.bem_stats(),
    })
}

/// Vertex of the parabola through three samples `(t, r_eq)`.
fn parabola_peak(a: &HistoryRow, b: &HistoryRow, c: &HistoryRow) -> (f64, f64) {
    let (x0, x1, x2) = (a.t, b.t, c.t);
    let (y0, y1, y2) = (a.r_eq, b.r_eq, c.r_eq);
    let d01 = (y1 - y0) / (x1 - x0);
    let d12 = (y2 - y1) / (x2 - x1);
    let a2 = (d12 - d01) / (x2 - x0);
    if a2 == 0.0 {
        return (x1, y1);
    }
    let b1 = d01 - a2 * (x0 + x1);
    let tv = -b1 / (2.0 * a2);
    if !(x0..=x2).contains(&tv) {
        return (x1, y1);
    }
    let yv = y0 + d01 * (tv - x0) + a2 * (tv - x0) * (tv - x1);
    (tv, yv)
}

/// The index of the extremum of `v[from..]` in one phase: the best value by `better`, up to the
/// first value for which `ended(value, best so far)` holds; `None` when the phase does not end
/// within the history (the extremum is not yet known).
fn phase_extremum(
    v: &[f64],
    from: usize,
    better: impl Fn(f64, f64) -> bool,
    ended: impl Fn(f64, f64) -> bool,
) -> Option<usize> {
    let mut best = from;
    for (i, &x) in v.iter().enumerate().skip(from) {
        if ended(x, v[best]) {
            return Some(best);
        }
        if better(x, v[best]) {
            best = i;
        }
    }
    None
}

/// [`parabola_peak`] through the rows around `i` (the row itself at either end).
fn parabola_peak_at(h: &[HistoryRow], i: usize) -> (f64, f64) {
    if i == 0 || i + 1 >= h.len() {
        return (h[i].t, h[i].r_eq);
    }
    parabola_peak(&h[i - 1], &h[i], &h[i + 1])
}
