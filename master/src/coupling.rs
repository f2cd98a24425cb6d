//! Coupling of the fluid and the structure (ARCHITECTURE.md sections 3-4).
//!
//! Explicit schemes, chosen by `coupling.scheme`:
//! - `serial_explicit` (the report's, default): structure step with the pressure of the last fluid
//!   state (lagged one step), then the fluid step with the new normal velocity;
//! - `serial_explicit_fluid_first`: fluid first with the last structure velocity, then the
//!   structure with the new pressure;
//! - `parallel_explicit` (Jacobi): both step from the same old interface data.
//!
//! The step size is the minimum of the participants' `dt_next` (structure `dt_next = 0` means no
//! preference), cut to land on `t_end`. The run ends when the bubble collapses, when the fluid
//! discards a step (invalid surface: the reason is in its log and the summary), or at `t_end`.
//! - `serial_implicit`: per step, fixed-point iterations on the interface velocity with rollback
//!   of both participants through their saved states (FMI get/set FMU state), accelerated by
//!   constant under-relaxation or Aitken's dynamic relaxation; convergence measured absolute,
//!   relative or relative to the step's first residual, within `[min_iterations, max_iterations]`.
//!
//! - IQN-ILS (interface quasi-Newton, inverse least squares) with reuse of the columns of the last
//!   `reuse` time windows and a QR filter (`filter`).
//!
//! Not built yet (refused with a message): `parallel_implicit`.

use crate::mapping::ArcLengthMap;
use crate::participant::{Participant, ParticipantError, SavedState, StepResult};
use crate::system::System;

/// Settings of the implicit (iterated) scheme.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Implicit {
    pub acceleration: scene::Acceleration,
    /// Initial (Aitken) or constant relaxation factor.
    pub relaxation: f64,
    pub tolerance: f64,
    pub measure: scene::Measure,
    pub min_iterations: u32,
    pub max_iterations: u32,
    /// IQN-ILS: time windows whose difference columns are reused, and the QR filter threshold.
    pub reuse: u32,
    pub filter: f64,
}

/// The coupling scheme.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Order {
    /// The report's: structure first with the lagged pressure, then the fluid.
    StructureFirst,
    FluidFirst,
    /// Jacobi: both from the old interface data.
    Parallel,
    /// Serial implicit: per step, fixed-point iterations on the interface velocity (fluid with the
    /// guess, structure with the fluid's end-of-step pressure), both rolled back through their
    /// saved states between iterations.
    SerialImplicit(Implicit),
}

impl Order {
    /// The scheme of a scene; what is not built yet is refused with a message.
    pub fn from_scene(s: scene::Scheme) -> Result<Order, String> {
        Self::from_coupling(&scene::Coupling {
            scheme: s,
            ..Default::default()
        })
    }

    /// The scheme and its settings from the scene's `[coupling]`.
    pub fn from_coupling(c: &scene::Coupling) -> Result<Order, String> {
        match c.scheme {
            scene::Scheme::SerialExplicit => Ok(Order::StructureFirst),
            scene::Scheme::SerialExplicitFluidFirst => Ok(Order::FluidFirst),
            scene::Scheme::ParallelExplicit => Ok(Order::Parallel),
            scene::Scheme::SerialImplicit => Ok(Order::SerialImplicit(Implicit {
                acceleration: c.acceleration,
                relaxation: c.relaxation,
                tolerance: c.tolerance,
                measure: c.measure,
                min_iterations: c.min_iterations,
                max_iterations: c.max_iterations,
                reuse: c.reuse,
                filter: c.filter,
            })),
            scene::Scheme::ParallelImplicit => Err(
                "coupling.scheme = parallel_implicit: not implemented yet; valid now: serial_explicit, serial_explicit_fluid_first, parallel_explicit, serial_implicit".into(),
            ),
        }
    }

    /// A short name for summaries.
    pub fn name(&self) -> String {
        match self {
            Order::StructureFirst => "serial_explicit (structure first)".into(),
            Order::FluidFirst => "serial_explicit_fluid_first".into(),
            Order::Parallel => "parallel_explicit".into(),
            Order::SerialImplicit(i) => format!(
                "serial_implicit ({:?}, tol {:e})",
                i.acceleration, i.tolerance
            ),
        }
    }
}

/// One row of history.csv.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Row {
    pub t: f64,
    pub dt: f64,
    /// Fluid diagnostics in [`crate::system::names::FLUID_DIAGNOSTICS`] order.
    pub fluid: Vec<f64>,
    /// Fluid interface pressure at the first and last interface node.
    pub p_first_last: Option<(f64, f64)>,
    /// Structure diagnostics in [`crate::system::names::STRUCTURE_DIAGNOSTICS`] order.
    pub structure: Vec<f64>,
    pub iterations: u32,
    /// Interface residual at the end of the step's iterations (0 for explicit schemes).
    pub residual: f64,
    /// Relaxation factor of the last iteration (1 for explicit schemes).
    pub relaxation: f64,
    /// Interface work so far, gauge pressure (p - p_inf) times normal velocity integrated over the
    /// interface and time, as each side saw it: by the fluid (its end-of-step pressure, the
    /// velocity it was given) and on the structure (the pressure it was given, its velocity).
    pub work_fluid: f64,
    pub work_structure: f64,
}

/// A bubble profile (node coordinates) at a time.
#[derive(Debug, Clone, PartialEq)]
pub struct Profile {
    pub t: f64,
    pub r: Vec<f64>,
    pub z: Vec<f64>,
}

/// Why the run ended.
#[derive(Debug, Clone, PartialEq)]
pub enum EndReason {
    Collapsed,
    EndTime,
    MaxSteps,
    Discarded {
        by: String,
        at: f64,
        reason: String,
    },
    /// The interface work of the two sides drifted apart by more than the work exchanged: the
    /// coupling creates energy (the added-mass instability of explicit schemes, typically).
    Unstable {
        at: f64,
        work_fluid: f64,
        work_structure: f64,
    },
}

impl EndReason {
    pub fn describe(&self) -> String {
        match self {
            EndReason::Collapsed => "collapsed: the poles met".into(),
            EndReason::EndTime => "reached time.t_end".into(),
            EndReason::MaxSteps => "reached time.max_steps".into(),
            EndReason::Discarded { by, at, reason } => {
                format!("{by} stopped at t = {at}: {reason}")
            }
            EndReason::Unstable {
                at,
                work_fluid,
                work_structure,
            } => format!(
                "coupling instability at t = {at}: interface work by the fluid {work_fluid:.4e}, on the structure {work_structure:.4e}; their difference exceeds the work exchanged (try coupling.scheme = \"serial_implicit\")"
            ),
        }
    }
}

/// Everything a run produced.
#[derive(Debug, Clone)]
pub struct RunResult {
    pub rows: Vec<Row>,
    pub profiles: Vec<Profile>,
    pub end: EndReason,
    pub initial: Row,
}

/// Progress reports from the loop.
pub trait Progress {
    fn step(&mut self, row: &Row);
}

impl Progress for () {
    fn step(&mut self, _row: &Row) {}
}

/// Initialise both participants: structure preload, mass per area handed to the fluid's
/// locally-reacting start (inside its Initialization Mode), fluid initial state and pressure.
pub fn initialise(sys: &mut System, t_end: f64) -> Result<(), ParticipantError> {
    sys.fluid.enter_initialization(0.0, t_end)?;
    let nf = sys.n_fluid_if;
    let (rf, zf) = interface_nodes(sys.fluid.as_mut(), nf)?;
    if let Some(s) = sys.structure.as_mut() {
        s.participant.enter_initialization(0.0, t_end)?;
        s.participant.exit_initialization()?;
        let (rs, zs) = interface_nodes(s.participant.as_mut(), s.n)?;
        s.fluid_to_structure = ArcLengthMap::new(&rf, &zf, &rs, &zs);
        s.structure_to_fluid = ArcLengthMap::new(&rs, &zs, &rf, &zf);
        let mut ms = vec![0.0; s.n];
        s.participant.get_real(&s.m_vr, &mut ms)?;
        let mut mf = vec![0.0; nf];
        s.structure_to_fluid.apply(&ms, &mut mf);
        sys.fluid.set_real(&sys.fluid_m_vr, &mf)?;
        sys.fluid_if_area = crate::system::nodal_areas(&rf, &zf);
        sys.structure_if_area = crate::system::nodal_areas(&rs, &zs);
        sys.interface_outline = (rs, zs);
    } else if nf > 0 {
        sys.interface_outline = (rf, zf);
    }
    sys.fluid.exit_initialization()
}

/// The interface node coordinates `r_if[i]`, `z_if[i]` a participant publishes (calculated
/// parameters, readable from Initialization Mode on).
fn interface_nodes(
    p: &mut dyn Participant,
    n: usize,
) -> Result<(Vec<f64>, Vec<f64>), ParticipantError> {
    let mut out = (vec![0.0; n], vec![0.0; n]);
    let r_vr = crate::participant::real_vrs(p, &crate::system::names::indexed("r_if", n))?;
    let z_vr = crate::participant::real_vrs(p, &crate::system::names::indexed("z_if", n))?;
    p.get_real(&r_vr, &mut out.0)?;
    p.get_real(&z_vr, &mut out.1)?;
    Ok(out)
}

fn record(sys: &mut System, t: f64, dt: f64, iterations: u32) -> Result<Row, ParticipantError> {
    let mut fluid = vec![0.0; sys.fluid_diag_vr.len()];
    sys.fluid.get_real(&sys.fluid_diag_vr, &mut fluid)?;
    let p_first_last = if sys.n_fluid_if > 0 {
        let ends = [sys.fluid_p_vr[0], sys.fluid_p_vr[sys.n_fluid_if - 1]];
        let mut v = [0.0; 2];
        sys.fluid.get_real(&ends, &mut v)?;
        Some((v[0], v[1]))
    } else {
        None
    };
    let structure = match sys.structure.as_mut() {
        Some(s) => {
            let mut v = vec![0.0; s.diag_vr.len()];
            s.participant.get_real(&s.diag_vr, &mut v)?;
            v
        }
        None => Vec::new(),
    };
    Ok(Row {
        t,
        dt,
        fluid,
        p_first_last,
        structure,
        iterations,
        residual: 0.0,
        relaxation: 1.0,
        work_fluid: 0.0,
        work_structure: 0.0,
    })
}

fn profile(sys: &mut System, t: f64) -> Result<Profile, ParticipantError> {
    let n = sys.fluid_rb_vr.len();
    let mut r = vec![0.0; n];
    let mut z = vec![0.0; n];
    sys.fluid.get_real(&sys.fluid_rb_vr, &mut r)?;
    sys.fluid.get_real(&sys.fluid_zb_vr, &mut z)?;
    Ok(Profile { t, r, z })
}

/// Structure step from `t` by `h` with the fluid's current pressure; leaves the structure's new
/// normal velocity, mapped to the fluid nodes, in `vn_f_new`.
#[allow(clippy::too_many_arguments)]
fn structure_step(
    sys: &mut System,
    t: f64,
    h: f64,
    p_f: &mut [f64],
    p_s: &mut [f64],
    vn_s: &mut [f64],
    vn_f_new: &mut [f64],
) -> Result<Option<EndReason>, ParticipantError> {
    let Some(s) = sys.structure.as_mut() else {
        return Ok(None);
    };
    sys.fluid.get_real(&sys.fluid_p_vr, p_f)?;
    s.fluid_to_structure.apply(p_f, p_s);
    s.participant.set_real(&s.p_vr, p_s)?;
    if let StepResult::Discard { last_time, reason } = s.participant.do_step(t, h)? {
        return Ok(Some(EndReason::Discarded {
            by: s.participant.name().into(),
            at: last_time,
            reason,
        }));
    }
    s.participant.get_real(&s.vn_vr, vn_s)?;
    s.structure_to_fluid.apply(vn_s, vn_f_new);
    Ok(None)
}

/// Hand the structure velocity to the fluid: with input derivatives, the value at t_i and the
/// slope to the new value at t_{i+1}; otherwise the new value (held over the step).
fn set_fluid_vn(
    sys: &mut System,
    interpolate: bool,
    h: f64,
    vn_old: &[f64],
    vn_new: &[f64],
    slope: &mut [f64],
) -> Result<(), ParticipantError> {
    if sys.structure.is_none() {
        return Ok(());
    }
    if interpolate {
        for ((s, a), b) in slope.iter_mut().zip(vn_old).zip(vn_new) {
            *s = (b - a) / h;
        }
        sys.fluid.set_real(&sys.fluid_vn_vr, vn_old)?;
        sys.fluid.set_input_derivatives(&sys.fluid_vn_vr, slope)
    } else {
        sys.fluid.set_real(&sys.fluid_vn_vr, vn_new)
    }
}

/// The IQN-ILS difference columns (V of residuals, W of H outputs) of one time window.
type Window = (Vec<Vec<f64>>, Vec<Vec<f64>>);

/// Buffers and saved states of the implicit scheme (the explicit schemes allocate nothing in the
/// step loop; IQN-ILS keeps its difference columns).
struct ImplicitWork {
    fluid_state: Option<SavedState>,
    structure_state: Option<SavedState>,
    x: Vec<f64>,
    x_new: Vec<f64>,
    r: Vec<f64>,
    r_old: Vec<f64>,
    /// IQN-ILS: H(x) of the previous iteration, the difference columns of this window (V of
    /// residuals, W of H outputs) and those of past windows, newest first.
    xt_old: Vec<f64>,
    iqn_v: Vec<Vec<f64>>,
    iqn_w: Vec<Vec<f64>>,
    iqn_past: std::collections::VecDeque<Window>,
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

fn norm(v: &[f64]) -> f64 {
    v.iter().map(|x| x * x).sum::<f64>().sqrt()
}

/// One serial-implicit step: iterate on the interface velocity x (on the fluid nodes) until the
/// structure's answer to the fluid's pressure reproduces it. Returns (iterations, residual,
/// relaxation, end).
#[allow(clippy::too_many_arguments)]
fn implicit_step(
    sys: &mut System,
    cfg: &Implicit,
    w: &mut ImplicitWork,
    t: f64,
    h: f64,
    p_f: &mut [f64],
    p_s: &mut [f64],
    vn_s: &mut [f64],
    vn_f_old: &[f64],
) -> Result<(u32, f64, f64, Option<EndReason>), ParticipantError> {
    let Some(_) = sys.structure.as_ref() else {
        return Ok((1, 0.0, 1.0, None));
    };
    // Save both states at t_i (overwriting last step's snapshots).
    match w.fluid_state {
        Some(s) => sys.fluid.update_state(s)?,
        None => w.fluid_state = Some(sys.fluid.save_state()?),
    }
    {
        let s = sys.structure.as_mut().expect("checked");
        match w.structure_state {
            Some(h) => s.participant.update_state(h)?,
            None => w.structure_state = Some(s.participant.save_state()?),
        }
    }
    // Initial guess: the velocity at t_i.
    w.x.copy_from_slice(vn_f_old);
    let mut omega = cfg.relaxation;
    let mut first_residual = 0.0;
    let mut k = 0u32;
    let mut retried = false;
    loop {
        k += 1;
        if k > 1 {
            sys.fluid.restore_state(w.fluid_state.expect("saved"))?;
            let s = sys.structure.as_mut().expect("checked");
            s.participant
                .restore_state(w.structure_state.expect("saved"))?;
        }
        // Fluid with the guess (held over the step), then the structure with the fluid's
        // end-of-step pressure.
        sys.fluid.set_real(&sys.fluid_vn_vr, &w.x)?;
        if let StepResult::Discard { last_time, reason } = sys.fluid.do_step(t, h)? {
            // A quasi-Newton guess built on reused columns can be wild enough to break the
            // bubble surface: once per step, forget the history and restart from the old velocity.
            if cfg.acceleration == scene::Acceleration::IqnIls && !retried && k > 1 {
                retried = true;
                log::warn!("serial_implicit: the fluid rejected iteration {k} at t = {t} ({reason}); restarting the step without reused IQN columns");
                w.iqn_past.clear();
                w.iqn_v.clear();
                w.iqn_w.clear();
                w.x.copy_from_slice(vn_f_old);
                sys.fluid.restore_state(w.fluid_state.expect("saved"))?;
                k = 0;
                omega = cfg.relaxation;
                continue;
            }
            return Ok((
                k,
                f64::NAN,
                omega,
                Some(EndReason::Discarded {
                    by: sys.fluid.name().into(),
                    at: last_time,
                    reason,
                }),
            ));
        }
        // The structure with the fluid's end-of-step pressure: its answer H(x) lands in x_new.
        if let Some(e) = structure_step(sys, t, h, p_f, p_s, vn_s, &mut w.x_new)? {
            return Ok((k, f64::NAN, omega, Some(e)));
        }
        for ((r, a), b) in w.r.iter_mut().zip(&w.x_new).zip(&w.x) {
            *r = a - b;
        }
        let rn = norm(&w.r);
        if k == 1 {
            first_residual = rn;
        }
        let scale = match cfg.measure {
            scene::Measure::Absolute => 1.0,
            scene::Measure::Relative => norm(&w.x_new).max(1e-300),
            scene::Measure::ResidualRelative => first_residual.max(1e-300),
        };
        let res = rn / scale;
        if !res.is_finite() {
            return Err(ParticipantError::Call {
                participant: "coupling".into(),
                call: "serial_implicit",
                message: format!(
                    "the interface residual became non-finite at t = {t} (iteration {k})"
                ),
            });
        }
        let converged = res <= cfg.tolerance && k >= cfg.min_iterations;
        if converged || k >= cfg.max_iterations {
            if !converged {
                log::warn!("serial_implicit: not converged at t = {t} after {k} iterations (residual {res:.3e})");
            }
            // Accept: both participants stepped with x; the structure's answer is x_new.
            if cfg.acceleration == scene::Acceleration::IqnIls {
                let v = std::mem::take(&mut w.iqn_v);
                let wc = std::mem::take(&mut w.iqn_w);
                if cfg.reuse > 0 && !v.is_empty() {
                    w.iqn_past.push_front((v, wc));
                    w.iqn_past.truncate(cfg.reuse as usize);
                }
            }
            return Ok((k, res, omega, None));
        }
        // Relaxation of the next guess.
        match cfg.acceleration {
            scene::Acceleration::None => omega = 1.0,
            scene::Acceleration::Constant => omega = cfg.relaxation,
            scene::Acceleration::Aitken => {
                if k > 1 {
                    let mut num = 0.0;
                    let mut den = 0.0;
                    for (a, b) in w.r.iter().zip(&w.r_old) {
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
                    let dv: Vec<f64> = w.r.iter().zip(&w.r_old).map(|(a, b)| a - b).collect();
                    let dw: Vec<f64> = w.x_new.iter().zip(&w.xt_old).map(|(a, b)| a - b).collect();
                    w.iqn_v.insert(0, dv);
                    w.iqn_w.insert(0, dw);
                }
                let v: Vec<&[f64]> = w
                    .iqn_v
                    .iter()
                    .chain(w.iqn_past.iter().flat_map(|(v, _)| v.iter()))
                    .map(|c| c.as_slice())
                    .collect();
                let wc: Vec<&[f64]> = w
                    .iqn_w
                    .iter()
                    .chain(w.iqn_past.iter().flat_map(|(_, w)| w.iter()))
                    .map(|c| c.as_slice())
                    .collect();
                let mut next = vec![0.0; w.x.len()];
                let updated = iqn_ils_update(&v, &wc, &w.r, &w.x_new, cfg.filter, &mut next);
                w.r_old.copy_from_slice(&w.r);
                w.xt_old.copy_from_slice(&w.x_new);
                if updated {
                    w.x.copy_from_slice(&next);
                    omega = 1.0;
                } else {
                    // First iteration without reusable columns: a relaxation step.
                    omega = cfg.relaxation;
                    for (x, r) in w.x.iter_mut().zip(&w.r) {
                        *x += omega * r;
                    }
                }
                continue;
            }
        }
        w.r_old.copy_from_slice(&w.r);
        for (x, r) in w.x.iter_mut().zip(&w.r) {
            *x += omega * r;
        }
    }
}

/// Run the coupled system (already initialised) to the end.
pub fn run(
    sys: &mut System,
    order: Order,
    t_end: f64,
    max_steps: u64,
    profile_times: &[f64],
    progress: &mut dyn Progress,
) -> Result<RunResult, ParticipantError> {
    use crate::system::names::FLUID_DIAGNOSTICS as FD;
    let dt_next_f = FD
        .iter()
        .position(|&n| n == "dt_next")
        .expect("dt_next is a fluid diagnostic");
    let initial = record(sys, 0.0, 0.0, 0)?;
    let mut rows = Vec::new();
    let mut profiles = vec![profile(sys, 0.0)?];
    let mut next_profile = profile_times
        .iter()
        .copied()
        .filter(|&x| x > 0.0)
        .collect::<Vec<_>>();
    next_profile.sort_by(f64::total_cmp);
    let mut np = 0;

    let nf = sys.n_fluid_if;
    let mut p_f = vec![0.0; nf];
    let mut vn_f_old = vec![0.0; nf];
    let mut vn_s_prev = match &sys.structure {
        Some(s) => vec![0.0; s.n],
        None => Vec::new(),
    };
    let (mut work_f, mut work_s, mut work_scale) = (0.0, 0.0, 0.0);
    let mut vn_f_new = vec![0.0; nf];
    let mut slope = vec![0.0; nf];
    let (mut p_s, mut vn_s) = match &sys.structure {
        Some(s) => (vec![0.0; s.n], vec![0.0; s.n]),
        None => (Vec::new(), Vec::new()),
    };
    let interpolate = sys.fluid.can_interpolate_inputs();
    let mut iw = ImplicitWork {
        fluid_state: None,
        structure_state: None,
        x: vec![0.0; nf],
        x_new: vec![0.0; nf],
        r: vec![0.0; nf],
        r_old: vec![0.0; nf],
        xt_old: vec![0.0; nf],
        iqn_v: Vec::new(),
        iqn_w: Vec::new(),
        iqn_past: std::collections::VecDeque::new(),
    };
    let (mut iterations, mut residual, mut relaxation) = (1u32, 0.0, 1.0);
    let mut t = 0.0;
    let mut last = initial.clone();
    let mut steps = 0u64;
    let end = loop {
        if t >= t_end * (1.0 - 1e-12) {
            break EndReason::EndTime;
        }
        if steps >= max_steps {
            break EndReason::MaxSteps;
        }
        let mut h = last.fluid[dt_next_f];
        if sys.structure.is_some() {
            let ds = last.structure[6];
            if ds > 0.0 {
                h = h.min(ds);
            }
        }
        if t + h > t_end || t + 1.5 * h > t_end {
            h = if t + h >= t_end {
                t_end - t
            } else {
                0.5 * (t_end - t)
            };
        }
        let mut ended = None;
        if let Order::SerialImplicit(cfg) = &order {
            let (k, r, w, e) = implicit_step(
                sys, cfg, &mut iw, t, h, &mut p_f, &mut p_s, &mut vn_s, &vn_f_old,
            )?;
            (iterations, residual, relaxation) = (k, r, w);
            if sys.structure.is_some() {
                vn_f_new.copy_from_slice(&iw.x_new);
            }
            if let Some(e) = e {
                break e;
            }
        }
        match order {
            Order::StructureFirst => {
                ended = structure_step(sys, t, h, &mut p_f, &mut p_s, &mut vn_s, &mut vn_f_new)?;
                if ended.is_none() {
                    set_fluid_vn(sys, interpolate, h, &vn_f_old, &vn_f_new, &mut slope)?;
                }
            }
            Order::Parallel => {
                // Jacobi: the fluid also uses the old structure velocity (zero-order hold).
                ended = structure_step(sys, t, h, &mut p_f, &mut p_s, &mut vn_s, &mut vn_f_new)?;
                if ended.is_none() && sys.structure.is_some() {
                    sys.fluid.set_real(&sys.fluid_vn_vr, &vn_f_old)?;
                }
            }
            Order::FluidFirst => {
                if sys.structure.is_some() {
                    sys.fluid.set_real(&sys.fluid_vn_vr, &vn_f_old)?;
                }
            }
            Order::SerialImplicit(_) => {}
        }
        if let Some(e) = ended {
            break e;
        }
        let fluid_result = if matches!(order, Order::SerialImplicit(_)) && sys.structure.is_some() {
            StepResult::Complete
        } else {
            sys.fluid.do_step(t, h)?
        };
        if let StepResult::Discard { last_time, reason } = fluid_result {
            // A host step longer than the fluid's own step may end in a collapse mid-step.
            let collapsed = match sys.fluid_collapsed_vr {
                Some(vr) => sys.fluid.get_boolean(vr)?,
                None => false,
            };
            if collapsed {
                let used = last_time - t;
                t = last_time;
                let row = record(sys, t, used, 1)?;
                rows.push(row);
                break EndReason::Collapsed;
            }
            break EndReason::Discarded {
                by: sys.fluid.name().into(),
                at: last_time,
                reason,
            };
        }
        if order == Order::FluidFirst {
            if let Some(e) =
                structure_step(sys, t, h, &mut p_f, &mut p_s, &mut vn_s, &mut vn_f_new)?
            {
                break e;
            }
        }
        vn_f_old.copy_from_slice(&vn_f_new);
        t += h;
        steps += 1;
        // Interface work of this step as each side saw it (gauge pressure).
        if sys.structure.is_some() {
            sys.fluid.get_real(&sys.fluid_p_vr, &mut p_f)?;
            let held = matches!(order, Order::Parallel | Order::FluidFirst);
            let mut dwf = 0.0;
            for i in 0..nf {
                let v = if held {
                    vn_f_old[i]
                } else {
                    0.5 * (vn_f_old[i] + vn_f_new[i])
                };
                dwf += sys.fluid_if_area[i] * (p_f[i] - sys.p_inf) * v;
            }
            let mut dws = 0.0;
            for j in 0..vn_s.len() {
                dws += sys.structure_if_area[j]
                    * (p_s[j] - sys.p_inf)
                    * 0.5
                    * (vn_s_prev[j] + vn_s[j]);
            }
            vn_s_prev.copy_from_slice(&vn_s);
            work_f += h * dwf;
            work_s += h * dws;
            work_scale += h * dwf.abs().max(dws.abs());
        }
        let mut row = record(sys, t, h, iterations)?;
        row.residual = residual;
        row.relaxation = relaxation;
        row.work_fluid = work_f;
        row.work_structure = work_s;
        progress.step(&row);
        while np < next_profile.len() && t >= next_profile[np] {
            profiles.push(profile(sys, t)?);
            np += 1;
        }
        let collapsed = match sys.fluid_collapsed_vr {
            Some(vr) => sys.fluid.get_boolean(vr)?,
            None => false,
        };
        last = row.clone();
        rows.push(row);
        if collapsed {
            break EndReason::Collapsed;
        }
        // Energy check: the two sides' work may differ by the step error, not by more than the
        // work exchanged.
        if (work_f - work_s).abs() > 0.5 * work_scale + sys.work_floor && steps > 5 {
            break EndReason::Unstable {
                at: t,
                work_fluid: work_f,
                work_structure: work_s,
            };
        }
    };
    profiles.push(profile(sys, t)?);
    Ok(RunResult {
        rows,
        profiles,
        end,
        initial,
    })
}
