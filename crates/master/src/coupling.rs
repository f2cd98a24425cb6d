//! Coupling of the fluid and the structure (docs/ARCHITECTURE.md, "The coupling seam" and "One
//! coupled step, hop by hop").
//!
//! Explicit schemes, chosen by `coupling.scheme`:
//! - `serial_explicit` (the report's): structure step with the pressure of the last fluid
//!   state (lagged one step), then the fluid step with the new normal velocity;
//! - `serial_explicit_fluid_first`: fluid first with the last structure velocity, then the
//!   structure with the new pressure;
//! - `parallel_explicit` (Jacobi): both step from the same old interface data.
//!
//! The step size is the minimum of the participants' `dt_next` (structure `dt_next = 0` means no
//! preference), cut to land on `t_end` by the rule every loop shares ([`fluid::landing`]). The run ends when the bubble collapses, when the fluid
//! discards a step (invalid surface: the reason is in its log and the summary), or at `t_end`.
//! - `serial_implicit` (the default, with `iqn_jacobian`): per step, fixed-point iterations on the interface velocity with rollback
//!   of both participants through their saved states (FMI get/set FMU state), accelerated by
//!   constant under-relaxation, Aitken's dynamic relaxation or IQN-ILS (interface quasi-Newton,
//!   inverse least squares, reusing the columns of the last `reuse` time windows, QR `filter`);
//!   convergence measured absolute, relative or relative to the step's first residual, on the
//!   velocity, the pressure or both, within `[min_iterations, max_iterations]`;
//! - `parallel_implicit`: the same iterations on velocity and pressure together, both
//!   participants stepping from the same data.
//!
//! The schemes themselves are in [`crate::scheme`], written once for any pair; this module is the
//! bubble system's side of it ([`BubblePair`]): the interface maps, the interface work and the
//! bubble's diagnostics, profiles and end conditions.

use crate::mapping::ArcLengthMap;
use crate::participant::{save_into, Participant, ParticipantError, StateHandle, StepOutcome};
use crate::scheme::{deliver, Coupled, Engine, Input, Outcome, Scheme, Side};
use crate::system::System;
use fluid::fmu::FluidOutput;
use fluid::landing;
pub use fluid::BubbleEnd;
use structure::fmu::StructureOutput;

/// One row of history.csv.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Row {
    pub t: f64,
    pub dt: f64,
    /// Fluid diagnostics in [`FluidOutput::ALL`] order (read them with [`Row::fluid_value`]).
    pub fluid: Vec<f64>,
    /// Fluid interface pressure at the first and last interface node.
    pub p_first_last: Option<(f64, f64)>,
    /// Structure diagnostics in [`StructureOutput::ALL`] order, empty without a structure (read
    /// them with [`Row::structure_value`]).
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
    /// The interface fields (pressure, structure displacement and velocity on the fluid's
    /// interface nodes) for interface_loads.csv; `None` without a structure.
    pub interface: Option<crate::loads::InterfaceSample>,
}

impl Row {
    /// A fluid diagnostic.
    pub fn fluid_value(&self, o: FluidOutput) -> f64 {
        self.fluid[o.index()]
    }

    /// A structure diagnostic (`None` without a structure).
    pub fn structure_value(&self, o: StructureOutput) -> Option<f64> {
        self.structure.get(o.index()).copied()
    }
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
    /// The bubble reached a named end (the fluid's `collapsed` flag, its kind from `end_state`).
    Collapsed(BubbleEnd),
    EndTime,
    MaxSteps,
    Discarded {
        by: String,
        at: f64,
        reason: String,
    },
    /// The implicit iterations diverged at t = `at`.
    Diverged {
        at: f64,
        iterations: u32,
        residual: f64,
    },
    /// The interface work of the two sides drifted apart by more than the work exchanged: the
    /// coupling creates energy (the added-mass instability of explicit schemes, typically).
    Unstable {
        at: f64,
        work_fluid: f64,
        work_structure: f64,
    },
    /// [`Progress::interrupted`] asked the run to stop (SIGINT / SIGTERM): it stopped at the step
    /// boundary `at`, every step before it complete.
    Interrupted {
        at: f64,
        signal: String,
    },
}

impl EndReason {
    pub fn describe(&self) -> String {
        match self {
            EndReason::Collapsed(end) => end.text().into(),
            EndReason::EndTime => "reached time.t_end".into(),
            EndReason::MaxSteps => "reached time.max_steps".into(),
            EndReason::Interrupted { .. } => "interrupted".into(),
            EndReason::Discarded { by, at, reason } => {
                format!("{by} stopped at t = {at}: {reason}")
            }
            EndReason::Diverged {
                at,
                iterations,
                residual,
            } => format!(
                "implicit coupling diverged at t = {at} after {iterations} iterations (residual {residual:.3e}, not below the step's first); try a smaller numerics.dt_max, another coupling.relaxation or another coupling.acceleration"
            ),
            EndReason::Unstable {
                at,
                work_fluid,
                work_structure,
            } => format!(
                "coupling instability at t = {at}: interface work by the fluid {work_fluid:.4e}, on the structure {work_structure:.4e}; their difference exceeds the work exchanged (under an explicit coupling.scheme try \"serial_implicit\"; under an implicit one a smaller numerics.dt_max or coupling.tolerance)"
            ),
        }
    }
}

/// The named end the fluid reports in `row` (its `end_state` output); a collapsed fluid that
/// names no end (an FMU without `end_state`) ended as a collapse does, with the poles met.
fn bubble_end(row: &Row) -> BubbleEnd {
    BubbleEnd::from_code(row.fluid_value(FluidOutput::EndState)).unwrap_or(BubbleEnd::PolesMet)
}

/// Everything a run produced.
#[derive(Debug, Clone)]
pub struct RunResult {
    pub rows: Vec<Row>,
    pub profiles: Vec<Profile>,
    pub end: EndReason,
    pub initial: Row,
    /// With `coupling.energy_check = false`: the first step at which the check would have
    /// stopped the run ([`EndReason::Unstable`] with its figures), `None` if it never would.
    pub unchecked_instability: Option<EndReason>,
}

/// What the loop reports as it goes, and how it is asked to stop.
pub trait Progress {
    /// The initial state, before the first step.
    fn start(&mut self, _initial: &Row) {}
    /// One finished step (every row of [`RunResult::rows`], in order, as soon as it exists:
    /// a writer streams them so that a killed run keeps its history).
    fn step(&mut self, row: &Row);
    /// Asked before every step: `Some(signal name)` stops the run at this step boundary with
    /// [`EndReason::Interrupted`].
    fn interrupted(&self) -> Option<String> {
        None
    }
    /// The participants hold the state of time `t` (the start, after every step, the end), for
    /// readers of whole fields; `output_time` at the start, the profile times and the end
    /// (VTK frames), every call for an animation's frames.
    fn fields(&mut self, _sys: &mut System, _t: f64, _output_time: bool) {}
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
    let interface = crate::loads::sample(sys)?;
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
        interface,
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

/// The bubble system as a [`Coupled`] pair: A = fluid (input vn on the fluid's interface nodes,
/// answer p mapped to the structure's nodes), B = structure. Records the interface work of the
/// last call on each side (the accepted one, after iterations).
pub struct BubblePair<'s> {
    pub sys: &'s mut System,
    p_f: Vec<f64>,
    vn_s: Vec<f64>,
    vn_s_start: Vec<f64>,
    slope_f: Vec<f64>,
    slope_s: Vec<f64>,
    fluid_state: Option<StateHandle>,
    structure_state: Option<StateHandle>,
    /// Interface work rate (integral of (p - p_inf) vn over the interface, mean over the step) of
    /// the last fluid step and the last structure step.
    pub power_fluid: f64,
    pub power_structure: f64,
    /// The structure's answer to one seed of `jacobian_b_times`.
    dvn_s: Vec<f64>,
}

impl<'s> BubblePair<'s> {
    pub fn new(sys: &'s mut System) -> Self {
        let nf = sys.n_fluid_if;
        let ns = sys.structure.as_ref().map_or(0, |s| s.n);
        BubblePair {
            sys,
            p_f: vec![0.0; nf],
            vn_s: vec![0.0; ns],
            vn_s_start: vec![0.0; ns],
            slope_f: vec![0.0; nf],
            slope_s: vec![0.0; ns],
            fluid_state: None,
            structure_state: None,
            power_fluid: 0.0,
            power_structure: 0.0,
            dvn_s: vec![0.0; ns],
        }
    }
}

impl Coupled for BubblePair<'_> {
    fn nx(&self) -> usize {
        self.sys.n_fluid_if
    }
    fn ny(&self) -> usize {
        self.vn_s.len()
    }
    fn has_b(&self) -> bool {
        self.sys.structure.is_some()
    }
    fn read_y(&mut self, y: &mut [f64]) -> Result<(), ParticipantError> {
        let sys = &mut *self.sys;
        sys.fluid.get_real(&sys.fluid_p_vr, &mut self.p_f)?;
        if let Some(s) = sys.structure.as_ref() {
            s.fluid_to_structure.apply(&self.p_f, y);
        }
        Ok(())
    }
    fn read_x(&mut self, x: &mut [f64]) -> Result<(), ParticipantError> {
        if let Some(s) = self.sys.structure.as_mut() {
            s.participant.get_real(&s.vn_vr, &mut self.vn_s)?;
            s.structure_to_fluid.apply(&self.vn_s, x);
        }
        Ok(())
    }
    fn step_a(&mut self, t: f64, h: f64, x: Input<'_>) -> Result<StepOutcome, ParticipantError> {
        let sys = &mut *self.sys;
        if sys.structure.is_none() {
            return sys.fluid.do_step(t, h);
        }
        let seen = match deliver(
            sys.fluid.as_mut(),
            &sys.fluid_vn_vr,
            x,
            (t, h),
            &mut self.slope_f,
        )? {
            Ok(seen) => seen,
            Err(refused) => return Ok(refused),
        };
        let r = sys.fluid.do_step(t, h)?;
        if r == StepOutcome::Complete {
            sys.fluid.get_real(&sys.fluid_p_vr, &mut self.p_f)?;
            let mut dw = 0.0;
            for i in 0..self.p_f.len() {
                dw += sys.fluid_if_area[i] * (self.p_f[i] - sys.p_inf) * seen.mean(i);
            }
            self.power_fluid = dw;
        }
        Ok(r)
    }
    fn step_b(&mut self, t: f64, h: f64, y: Input<'_>) -> Result<StepOutcome, ParticipantError> {
        let sys = &mut *self.sys;
        let Some(s) = sys.structure.as_mut() else {
            return Ok(StepOutcome::Complete);
        };
        s.participant.get_real(&s.vn_vr, &mut self.vn_s_start)?;
        let seen = match deliver(
            s.participant.as_mut(),
            &s.p_vr,
            y,
            (t, h),
            &mut self.slope_s,
        )? {
            Ok(seen) => seen,
            Err(refused) => return Ok(refused),
        };
        let r = s.participant.do_step(t, h)?;
        if r == StepOutcome::Complete {
            s.participant.get_real(&s.vn_vr, &mut self.vn_s)?;
            let mut dw = 0.0;
            for j in 0..self.vn_s.len() {
                dw += sys.structure_if_area[j]
                    * (seen.mean(j) - sys.p_inf)
                    * 0.5
                    * (self.vn_s_start[j] + self.vn_s[j]);
            }
            self.power_structure = dw;
        }
        Ok(r)
    }
    fn save(&mut self) -> Result<(), ParticipantError> {
        save_into(self.sys.fluid.as_mut(), &mut self.fluid_state)?;
        if let Some(s) = self.sys.structure.as_mut() {
            save_into(s.participant.as_mut(), &mut self.structure_state)?;
        }
        Ok(())
    }
    /// dy/dx = M_fs (dp/dvn): the fluid's Jacobian mapped to the structure's nodes.
    fn jacobian_a(&mut self, j: &mut [f64]) -> Result<bool, ParticipantError> {
        let sys = &mut *self.sys;
        let Some(s) = sys.structure.as_ref() else {
            return Ok(false);
        };
        if !sys.fluid.provides_directional_derivative() {
            return Ok(false);
        }
        let nf = sys.n_fluid_if;
        let mut jf = vec![0.0; nf * nf];
        crate::scheme::jacobian_of(
            sys.fluid.as_mut(),
            &sys.fluid_p_vr,
            &sys.fluid_vn_vr,
            &mut jf,
        )?;
        let ns = self.vn_s.len();
        for c in 0..nf {
            s.fluid_to_structure
                .apply(&jf[c * nf..(c + 1) * nf], &mut j[c * ns..(c + 1) * ns]);
        }
        Ok(true)
    }
    /// dx/dy applied to the columns of dy (the fluid's dp/dvn mapped to the structure's nodes),
    /// with min(ns, nf) directional derivatives of the structure. Structure nodes no more than
    /// the fluid's: B's whole Jacobian, one unit seed per structure node (a structure that keeps
    /// its response per step size answers each from its matrix, docs/PERFORMANCE.md), mapped to
    /// the fluid's nodes into `jb` (nf x ns), then one dense product `jb dy`. A structure mesh
    /// finer than the fluid's: one derivative per fluid node, each seeded with a whole column.
    fn jacobian_b_times(
        &mut self,
        dy: &[f64],
        dx: &mut [f64],
        jb: &mut [f64],
    ) -> Result<bool, ParticipantError> {
        let Some(s) = self.sys.structure.as_mut() else {
            return Ok(false);
        };
        if !s.participant.provides_directional_derivative() {
            return Ok(false);
        }
        let (ns, nf) = (s.n, self.sys.n_fluid_if);
        if ns <= nf {
            let jb = &mut jb[..nf * ns];
            for (&k, column) in s.p_vr.iter().zip(jb.chunks_exact_mut(nf)) {
                s.participant
                    .directional_derivative(&s.vn_vr, &[k], &[1.0], &mut self.dvn_s)?;
                s.structure_to_fluid.apply(&self.dvn_s, column);
            }
            let k = dy.len() / ns;
            faer::linalg::matmul::matmul(
                faer::MatMut::from_column_major_slice_mut(&mut dx[..nf * k], nf, k),
                faer::Accum::Replace,
                faer::MatRef::from_column_major_slice(jb, nf, ns),
                faer::MatRef::from_column_major_slice(&dy[..ns * k], ns, k),
                1.0,
                faer::Par::Seq,
            );
            return Ok(true);
        }
        for (seed, out) in dy.chunks_exact(ns).zip(dx.chunks_exact_mut(nf)) {
            s.participant
                .directional_derivative(&s.vn_vr, &s.p_vr, seed, &mut self.dvn_s)?;
            s.structure_to_fluid.apply(&self.dvn_s, out);
        }
        Ok(true)
    }
    fn restore(&mut self) -> Result<(), ParticipantError> {
        if let Some(st) = self.fluid_state {
            self.sys.fluid.restore_state(st)?;
        }
        if let (Some(s), Some(st)) = (self.sys.structure.as_mut(), self.structure_state) {
            s.participant.restore_state(st)?;
        }
        Ok(())
    }
}

/// Run the coupled system (already initialised) to the end.
pub fn run(
    sys: &mut System,
    scheme: Scheme,
    t_end: f64,
    max_steps: u64,
    profile_times: &[f64],
    progress: &mut dyn Progress,
) -> Result<RunResult, ParticipantError> {
    let initial = record(sys, 0.0, 0.0, 0)?;
    progress.start(&initial);
    let mut rows = Vec::new();
    let mut profiles = vec![profile(sys, 0.0)?];
    progress.fields(sys, 0.0, true);
    let mut next_profile = profile_times
        .iter()
        .copied()
        .filter(|&x| x > 0.0)
        .collect::<Vec<_>>();
    next_profile.sort_by(f64::total_cmp);
    let mut np = 0;

    let coupled = sys.structure.is_some();
    let work_floor = sys.work_floor;
    let mut pair = BubblePair::new(sys);
    let mut engine = Engine::new(scheme, pair.nx(), pair.ny());
    engine.start(&mut pair)?;
    // The largest net interface work so far (either side's view): the scale of the energy check.
    let (mut work_f, mut work_s, mut work_peak) = (0.0, 0.0, 0.0f64);
    let mut unchecked = None;
    let mut t = 0.0;
    let mut last = initial.clone();
    let mut steps = 0u64;
    let end = loop {
        if landing::arrived(t, t_end) {
            break EndReason::EndTime;
        }
        if steps >= max_steps {
            break EndReason::MaxSteps;
        }
        if let Some(signal) = progress.interrupted() {
            break EndReason::Interrupted { at: t, signal };
        }
        let mut h = last.fluid_value(FluidOutput::DtNext);
        if let Some(ds) = last.structure_value(StructureOutput::DtNext) {
            if ds > 0.0 {
                h = h.min(ds);
            }
        }
        h = landing::step_toward(t_end - t, h);
        let stop = || progress.interrupted().is_some();
        let stats = match engine.advance_unless(&mut pair, t, h, &stop)? {
            Outcome::Complete(s) => s,
            Outcome::Interrupted { at, .. } => {
                break EndReason::Interrupted {
                    at,
                    signal: progress.interrupted().unwrap_or_default(),
                }
            }
            Outcome::Diverged { at, stats } => {
                break EndReason::Diverged {
                    at,
                    iterations: stats.iterations,
                    residual: stats.residual,
                }
            }
            Outcome::Discard {
                side: Side::A,
                last_time,
                reason,
                ..
            } => {
                // A host step longer than the fluid's own step may end in a collapse mid-step.
                let sys = &mut *pair.sys;
                let collapsed = match sys.fluid_collapsed_vr {
                    Some(vr) => sys.fluid.get_boolean(vr)?,
                    None => false,
                };
                if collapsed {
                    let used = last_time - t;
                    t = last_time;
                    let row = record(sys, t, used, 1)?;
                    progress.step(&row);
                    let end = bubble_end(&row);
                    rows.push(row);
                    break EndReason::Collapsed(end);
                }
                break EndReason::Discarded {
                    by: sys.fluid.name().into(),
                    at: last_time,
                    reason,
                };
            }
            Outcome::Discard {
                side: Side::B,
                last_time,
                reason,
                ..
            } => {
                let by = pair.sys.structure.as_ref().expect("B").participant.name();
                break EndReason::Discarded {
                    by: by.into(),
                    at: last_time,
                    reason,
                };
            }
        };
        t += h;
        steps += 1;
        if coupled {
            work_f += h * pair.power_fluid;
            work_s += h * pair.power_structure;
            work_peak = work_peak.max(work_f.abs()).max(work_s.abs());
        }
        let sys = &mut *pair.sys;
        let mut row = record(sys, t, h, stats.iterations)?;
        row.residual = stats.residual;
        row.relaxation = stats.relaxation;
        row.work_fluid = work_f;
        row.work_structure = work_s;
        progress.step(&row);
        progress.fields(sys, t, np < next_profile.len() && t >= next_profile[np]);
        // one block per step: the profile times this step passed share its state (two blocks
        // of one state would be identical), written once at the step's time
        if np < next_profile.len() && t >= next_profile[np] {
            profiles.push(profile(sys, t)?);
            while np < next_profile.len() && t >= next_profile[np] {
                np += 1;
            }
        }
        let collapsed = match sys.fluid_collapsed_vr {
            Some(vr) => sys.fluid.get_boolean(vr)?,
            None => false,
        };
        last = row.clone();
        rows.push(row);
        // Energy check (before the collapse test: a blow-up can end in a spurious "poles met"):
        // the two sides' views of the interface work may differ by the step error, not by half
        // the largest net work exchanged so far. A diverging explicit scheme pumps energy in
        // with alternating pressures, so its difference grows faster than the net work (a
        // scale of the work's absolute increments would grow with the blow-up itself). From the
        // third step: in the first, a lagged input is the start value (the fluid of the Jacobi
        // scheme sees the structure at rest while it starts to move), a one-step mismatch that
        // the growing net work then dilutes.
        if steps >= 3 && (work_f - work_s).abs() > 0.5 * work_peak + work_floor {
            let unstable = EndReason::Unstable {
                at: t,
                work_fluid: work_f,
                work_structure: work_s,
            };
            if scheme.energy_check {
                break unstable;
            }
            unchecked.get_or_insert(unstable);
        }
        if collapsed {
            break EndReason::Collapsed(bubble_end(&last));
        }
    };
    profiles.push(profile(pair.sys, t)?);
    progress.fields(pair.sys, t, true);
    Ok(RunResult {
        rows,
        profiles,
        end,
        initial,
        unchecked_instability: unchecked,
    })
}
