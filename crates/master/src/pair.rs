//! Any two Co-Simulation FMUs coupled by the schemes of [`crate::scheme`]: `bubble-cosim couple
//! PAIR.toml`. This is where coupling schemes are developed and measured on small systems (the
//! two-mass oscillator, the 1-D elastic tube) before they meet the bubble, and where a user swaps
//! either side for a model of their own.
//!
//! A pair file names the two FMUs, the variables each reads and writes, a fixed coupling step and
//! the scene's `[coupling]` table. `acceleration = "iqn_jacobian"` takes each side's Jacobian of
//! its outputs by its inputs through fmi2GetDirectionalDerivative where both declare
//! providesDirectionalDerivative (otherwise it iterates on secants):
//!
//! ```toml
//! name = "two_mass"
//! [a]                      # takes x, answers y (the fluid's role in the bubble problem)
//! fmu = "two_mass_a.fmu"   # relative to this file
//! inputs = "x"             # x[1], x[2], ... (or a scalar x, or a list of names)
//! outputs = "y"
//! record = ["u1", "v1"]    # written to history.csv (default none)
//! parameters = { kc = 10.0 }
//! [b]
//! fmu = "two_mass_b.fmu"
//! inputs = "y"
//! outputs = "x"
//! [time]
//! dt = 0.01
//! t_end = 10.0
//! [coupling]
//! scheme = "serial_implicit"
//! acceleration = "iqn_ils"
//! ```

use crate::participant::{real_vrs, save_into, Participant, ParticipantError, StepOutcome};
use crate::scheme::{deliver, Coupled, Engine, Input, Outcome, Scheme, Side};
use serde::Deserialize;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// Variable names: an indexed base (`x` for `x[1]`, `x[2]`, ...; a scalar `x` if there is no
/// `x[1]`) or an explicit list.
#[derive(Debug, Clone, Deserialize, PartialEq)]
#[serde(untagged)]
pub enum Names {
    Base(String),
    List(Vec<String>),
}

impl Names {
    /// The variable names of this set in participant `p`.
    pub fn resolve(&self, p: &dyn Participant) -> Vec<String> {
        match self {
            Names::List(v) => v.clone(),
            Names::Base(b) => {
                let n = crate::system::count_indexed(p, b);
                if n == 0 {
                    vec![b.clone()]
                } else {
                    crate::system::names::indexed(b, n)
                }
            }
        }
    }
}

/// Most time windows of a pair run (`time.t_end / time.dt`): the run keeps a history row per
/// window (8 bytes per recorded value and a few of the coupling, about 100 bytes for the
/// examples, 100 MB at this bound) and each window calls both FMUs at least once.
pub const MAX_WINDOWS: u64 = 1_000_000;

/// One side of a pair file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SideConfig {
    pub fmu: PathBuf,
    pub inputs: Names,
    pub outputs: Names,
    #[serde(default)]
    pub record: Vec<String>,
    /// Real parameters set inside Initialization Mode.
    #[serde(default)]
    pub parameters: BTreeMap<String, f64>,
}

/// `[time]` of a pair file.
#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct TimeConfig {
    pub dt: f64,
    pub t_end: f64,
}

/// A pair file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PairConfig {
    pub name: String,
    pub a: SideConfig,
    pub b: SideConfig,
    pub time: TimeConfig,
    #[serde(default)]
    pub coupling: scene::Coupling,
}

impl PairConfig {
    /// Read a pair file with `--set KEY=VALUE` overrides; relative FMU paths are taken in
    /// `fmu_dir`, or in the file's folder. Errors name the file and the key.
    pub fn load(path: &Path, set: &[String], fmu_dir: Option<&Path>) -> Result<PairConfig, String> {
        let origin = path.display().to_string();
        let bytes = scene::read_capped(path).map_err(|e| format!("{origin}: {e}"))?;
        let text = String::from_utf8(bytes).map_err(|e| {
            format!(
                "{origin}: invalid UTF-8 at byte offset {}: a pair file is UTF-8 text",
                e.utf8_error().valid_up_to()
            )
        })?;
        let mut table: toml::Table = toml::from_str(&text).map_err(|e| format!("{origin}: {e}"))?;
        scene::apply_overrides(&mut table, set, &origin).map_err(|e| e.to_string())?;
        let mut c: PairConfig = table
            .try_into()
            .map_err(|e: toml::de::Error| format!("{origin}: {e}"))?;
        let dir = fmu_dir.unwrap_or(path.parent().unwrap_or(Path::new(".")));
        for s in [&mut c.a, &mut c.b] {
            if s.fmu.is_relative() {
                s.fmu = dir.join(&s.fmu);
            }
        }
        c.check().map_err(|e| format!("{}: {e}", path.display()))?;
        Ok(c)
    }

    /// Value checks (the parse has checked the keys).
    pub fn check(&self) -> Result<(), String> {
        if !(self.time.dt > 0.0 && self.time.dt.is_finite()) {
            return Err(format!("time.dt = {}: must be > 0", self.time.dt));
        }
        if !(self.time.t_end > 0.0 && self.time.t_end.is_finite()) {
            return Err(format!("time.t_end = {}: must be > 0", self.time.t_end));
        }
        let windows = (self.time.t_end / self.time.dt).ceil();
        if windows > MAX_WINDOWS as f64 {
            return Err(format!(
                "time.dt = {:e}: time.t_end / time.dt = {windows:e} windows, must be at most \
                 {MAX_WINDOWS} (a row of the history is kept per window)",
                self.time.dt
            ));
        }
        for (side, c) in [("a", &self.a), ("b", &self.b)] {
            if let Some((name, v)) = c.parameters.iter().find(|(_, v)| !v.is_finite()) {
                return Err(format!(
                    "{side}.parameters.{name} = {v}: a parameter must be a finite number"
                ));
            }
        }
        // The same `[coupling]` checks as a scene's.
        match scene::coupling_problem(&self.coupling) {
            Some((_, message)) => Err(message),
            None => Ok(()),
        }
    }
}

/// One participant of a pair with its connections.
pub struct Member {
    pub p: Box<dyn Participant>,
    in_vr: Vec<u32>,
    out_vr: Vec<u32>,
    record_vr: Vec<u32>,
    pub record_names: Vec<String>,
    state: Option<crate::participant::StateHandle>,
    slope: Vec<f64>,
}

impl Member {
    /// Connect a participant by the names of a side.
    pub fn new(p: Box<dyn Participant>, side: &SideConfig) -> Result<Member, ParticipantError> {
        let ins = side.inputs.resolve(p.as_ref());
        let outs = side.outputs.resolve(p.as_ref());
        let in_vr = real_vrs(p.as_ref(), &ins)?;
        let out_vr = real_vrs(p.as_ref(), &outs)?;
        let record_vr = real_vrs(p.as_ref(), &side.record)?;
        for name in side.parameters.keys() {
            real_vrs(p.as_ref(), std::slice::from_ref(name))?;
            if let Some(c) = p.real_causality(name).filter(|c| c != "parameter") {
                return Err(ParticipantError::PairFile {
                    message: format!(
                        "{}.parameters: {name} has causality = \"{c}\": only variables of \
                         causality = \"parameter\" are set by parameters = {{...}} (inputs are \
                         the coupling's to set)",
                        p.name()
                    ),
                });
            }
        }
        Ok(Member {
            slope: vec![0.0; in_vr.len()],
            p,
            in_vr,
            out_vr,
            record_vr,
            record_names: side.record.clone(),
            state: None,
        })
    }
}

/// The pair as a [`Coupled`] system (identity mapping: A's outputs are B's inputs in order).
pub struct Pair {
    pub a: Member,
    pub b: Member,
}

impl Pair {
    /// Connect two members; the lengths must agree.
    pub fn new(a: Member, b: Member) -> Result<Pair, ParticipantError> {
        // a count that differs is the pair file's to fix (exit 2)
        let bad = |what: String| ParticipantError::PairFile {
            message: format!(
                "{what}: A's outputs are B's inputs in order and B's outputs A's, so the counts \
                 must agree (change inputs / outputs in the pair file)"
            ),
        };
        if a.in_vr.len() != b.out_vr.len() {
            return Err(bad(format!(
                "{} has {} inputs but {} has {} outputs",
                a.p.name(),
                a.in_vr.len(),
                b.p.name(),
                b.out_vr.len()
            )));
        }
        if b.in_vr.len() != a.out_vr.len() {
            return Err(bad(format!(
                "{} has {} inputs but {} has {} outputs",
                b.p.name(),
                b.in_vr.len(),
                a.p.name(),
                a.out_vr.len()
            )));
        }
        Ok(Pair { a, b })
    }
}

fn step(m: &mut Member, t: f64, h: f64, u: Input<'_>) -> Result<StepOutcome, ParticipantError> {
    if let Err(refused) = deliver(m.p.as_mut(), &m.in_vr, u, (t, h), &mut m.slope)? {
        return Ok(refused);
    }
    m.p.do_step(t, h)
}

/// d outputs / d inputs of a member's last step, column-major, if it provides derivatives.
fn jacobian(m: &mut Member, j: &mut [f64]) -> Result<bool, ParticipantError> {
    if !m.p.provides_directional_derivative() {
        return Ok(false);
    }
    crate::scheme::jacobian_of(m.p.as_mut(), &m.out_vr, &m.in_vr, j)?;
    Ok(true)
}

impl Coupled for Pair {
    fn nx(&self) -> usize {
        self.a.in_vr.len()
    }
    fn ny(&self) -> usize {
        self.b.in_vr.len()
    }
    fn has_b(&self) -> bool {
        true
    }
    fn read_y(&mut self, y: &mut [f64]) -> Result<(), ParticipantError> {
        self.a.p.get_real(&self.a.out_vr, y)
    }
    fn read_x(&mut self, x: &mut [f64]) -> Result<(), ParticipantError> {
        self.b.p.get_real(&self.b.out_vr, x)
    }
    fn step_a(&mut self, t: f64, h: f64, x: Input<'_>) -> Result<StepOutcome, ParticipantError> {
        step(&mut self.a, t, h, x)
    }
    fn step_b(&mut self, t: f64, h: f64, y: Input<'_>) -> Result<StepOutcome, ParticipantError> {
        step(&mut self.b, t, h, y)
    }
    fn save(&mut self) -> Result<(), ParticipantError> {
        save_into(self.a.p.as_mut(), &mut self.a.state)?;
        save_into(self.b.p.as_mut(), &mut self.b.state)
    }
    /// dy/dx of A's last step through fmi2GetDirectionalDerivative (identity mapping), when A
    /// declares providesDirectionalDerivative.
    fn jacobian_a(&mut self, j: &mut [f64]) -> Result<bool, ParticipantError> {
        jacobian(&mut self.a, j)
    }
    /// dx/dy of B's last step, likewise.
    fn jacobian_b(&mut self, j: &mut [f64]) -> Result<bool, ParticipantError> {
        jacobian(&mut self.b, j)
    }
    fn restore(&mut self) -> Result<(), ParticipantError> {
        for m in [&mut self.a, &mut self.b] {
            if let Some(s) = m.state {
                m.p.restore_state(s)?;
            }
        }
        Ok(())
    }
}

/// What a pair run produced: one row per window (t, iterations, residual, relaxation, then the
/// recorded variables of A and of B).
#[derive(Debug, Clone)]
pub struct PairResult {
    pub columns: Vec<String>,
    pub rows: Vec<Vec<f64>>,
    /// `None` when the run reached t_end; otherwise who stopped it and why.
    pub stopped: Option<String>,
    pub windows: u64,
    pub total_iterations: u64,
    pub max_iterations: u32,
    /// Windows that hit coupling.max_iterations without converging.
    pub not_converged: u64,
    /// `Some(signal)` when the observer asked the run to stop ([`PairObserver::stop`]): the
    /// rows end at the last complete window.
    pub interrupted: Option<String>,
}

/// What a pair run reports to, window by window: each row as soon as its window is complete
/// (history.csv streams them), and whether to stop before the next window.
pub trait PairObserver {
    /// The row of the initial state, then one per complete window.
    fn row(&mut self, _columns: &[String], _row: &[f64]) {}
    /// Asked before each window: `Some(reason)` stops the run there.
    fn stop(&self) -> Option<String> {
        None
    }
}

/// An observer that keeps nothing and never stops the run.
pub struct NoObserver;
impl PairObserver for NoObserver {}

impl PairResult {
    pub fn mean_iterations(&self) -> f64 {
        self.total_iterations as f64 / (self.windows.max(1)) as f64
    }

    /// Column of a recorded variable (`a.u1`, `b.u2`, `t`, `iterations`, ...).
    pub fn column(&self, name: &str) -> Option<Vec<f64>> {
        let j = self.columns.iter().position(|c| c == name)?;
        Some(self.rows.iter().map(|r| r[j]).collect())
    }

    /// history.csv text.
    pub fn to_csv(&self) -> String {
        let mut s = self.columns.join(",");
        s.push('\n');
        for r in &self.rows {
            let line: Vec<String> = r.iter().map(|v| format!("{v:.12e}")).collect();
            s.push_str(&line.join(","));
            s.push('\n');
        }
        s
    }
}

fn record(
    pair: &mut Pair,
    t: f64,
    st: &crate::scheme::StepStats,
) -> Result<Vec<f64>, ParticipantError> {
    let mut row = vec![t, st.iterations as f64, st.residual, st.relaxation];
    for m in [&mut pair.a, &mut pair.b] {
        let mut v = vec![0.0; m.record_vr.len()];
        m.p.get_real(&m.record_vr, &mut v)?;
        row.extend(v);
    }
    Ok(row)
}

/// Initialise both participants (parameters inside Initialization Mode), then run the scheme
/// with the fixed step to t_end.
pub fn run(pair: Pair, cfg: &PairConfig) -> Result<PairResult, ParticipantError> {
    run_observed(pair, cfg, &mut NoObserver)
}

/// [`run`], reporting each window to `obs` and stopping before a window when it asks.
pub fn run_observed(
    mut pair: Pair,
    cfg: &PairConfig,
    obs: &mut dyn PairObserver,
) -> Result<PairResult, ParticipantError> {
    let t_end = cfg.time.t_end;
    let step_jacobians = cfg.coupling.acceleration_in_effect() == scene::Acceleration::IqnJacobian;
    for (m, side) in [(&mut pair.a, &cfg.a), (&mut pair.b, &cfg.b)] {
        // a foreign FMU answers by its own declaration (or not at all: secants)
        if step_jacobians {
            crate::system::use_step_jacobian(m.p.as_mut())?;
        }
        m.p.enter_initialization(0.0, t_end)?;
        for (name, v) in &side.parameters {
            let vr = real_vrs(m.p.as_ref(), std::slice::from_ref(name))?;
            m.p.set_real(&vr, &[*v])?;
        }
        m.p.exit_initialization()?;
    }
    let scheme = Scheme::from_coupling(&cfg.coupling);
    let mut columns: Vec<String> = ["t", "iterations", "residual", "relaxation"]
        .iter()
        .map(|s| s.to_string())
        .collect();
    columns.extend(pair.a.record_names.iter().map(|n| format!("a.{n}")));
    columns.extend(pair.b.record_names.iter().map(|n| format!("b.{n}")));
    let mut engine = Engine::new(scheme, pair.nx(), pair.ny());
    engine.start(&mut pair)?;
    let zero = crate::scheme::StepStats {
        iterations: 0,
        residual: 0.0,
        relaxation: 1.0,
        restarted: false,
    };
    let mut rows = vec![record(&mut pair, 0.0, &zero)?];
    obs.row(&columns, &rows[0]);
    let n = (t_end / cfg.time.dt - 1e-9).ceil().max(1.0) as u64;
    let mut res = PairResult {
        columns,
        rows: Vec::new(),
        stopped: None,
        windows: 0,
        total_iterations: 0,
        max_iterations: 0,
        not_converged: 0,
        interrupted: None,
    };
    let mut t = 0.0;
    for i in 0..n {
        if let Some(why) = obs.stop() {
            res.interrupted = Some(why);
            break;
        }
        let t_next = ((i + 1) as f64 * cfg.time.dt).min(t_end);
        let h = t_next - t;
        match engine.advance(&mut pair, t, h)? {
            Outcome::Complete(st) => {
                res.windows += 1;
                res.total_iterations += st.iterations as u64;
                res.max_iterations = res.max_iterations.max(st.iterations);
                if scheme.is_implicit()
                    && st.iterations >= cfg.coupling.max_iterations
                    && st.residual > cfg.coupling.tolerance_in_effect()
                {
                    res.not_converged += 1;
                }
                t = t_next;
                rows.push(record(&mut pair, t, &st)?);
                obs.row(&res.columns, rows.last().expect("a row"));
            }
            Outcome::Interrupted { at, .. } => {
                res.stopped = Some(format!("interrupted at t = {at}"));
                break;
            }
            Outcome::Diverged { at, stats } => {
                res.stopped = Some(format!(
                    "implicit coupling diverged at t = {at} after {} iterations (residual {:.3e})",
                    stats.iterations, stats.residual
                ));
                break;
            }
            Outcome::Discard {
                side,
                last_time,
                reason,
                ..
            } => {
                let who = match side {
                    Side::A => pair.a.p.name().to_owned(),
                    Side::B => pair.b.p.name().to_owned(),
                };
                res.stopped = Some(format!("{who} stopped at t = {last_time}: {reason}"));
                break;
            }
        }
        let last = rows.last().expect("a row");
        if last.iter().any(|v| !v.is_finite()) {
            res.stopped = Some(format!("non-finite values at t = {t}: the scheme diverged"));
            break;
        }
    }
    pair.a.p.terminate()?;
    pair.b.p.terminate()?;
    res.rows = rows;
    Ok(res)
}

/// Load the FMUs of a pair file and run it.
pub fn run_file(cfg: &PairConfig) -> Result<PairResult, ParticipantError> {
    run_file_observed(cfg, &mut NoObserver)
}

/// [`run_file`] with an observer ([`run_observed`]).
pub fn run_file_observed(
    cfg: &PairConfig,
    obs: &mut dyn PairObserver,
) -> Result<PairResult, ParticipantError> {
    // either FMU in the version it declares (FMI 2.0 or 3.0, mixed)
    let a = crate::fmu::load("a", &cfg.a.fmu, false)?;
    let b = crate::fmu::load("b", &cfg.b.fmu, false)?;
    let pair = Pair::new(Member::new(a, &cfg.a)?, Member::new(b, &cfg.b)?)?;
    run_observed(pair, cfg, obs)
}
