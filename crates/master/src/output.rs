//! What a run writes: `history.csv` (one row per step), `profiles.csv` (bubble node coordinates at
//! the profile times), `summary.json`.

use crate::coupling::{EndReason, Row, RunResult};
use fluid::fmu::FluidOutput;
use serde::Serialize;
use std::io::Write;
use std::path::Path;
use structure::fmu::StructureOutput;

/// The fluid diagnostics that are columns of history.csv (the step has its own column `dt`).
fn fluid_columns() -> impl Iterator<Item = FluidOutput> {
    FluidOutput::ALL
        .iter()
        .copied()
        .filter(|&o| o != FluidOutput::DtNext)
}

/// The structure diagnostics that are columns of history.csv (the preload is the first row's
/// displacement).
fn structure_columns() -> impl Iterator<Item = StructureOutput> {
    StructureOutput::ALL
        .iter()
        .copied()
        .filter(|&o| !matches!(o, StructureOutput::DtNext | StructureOutput::UnPreloadNorth))
}

/// Header of history.csv for a run with or without a structure / interface.
pub fn header(has_interface: bool, has_structure: bool) -> Vec<String> {
    let mut h = vec!["t".to_string(), "dt".to_string()];
    h.extend(fluid_columns().map(|o| o.name()));
    if has_interface {
        h.push("p_if_first".into());
        h.push("p_if_last".into());
    }
    if has_structure {
        h.extend(structure_columns().map(|o| format!("structure_{}", o.name())));
    }
    h.push("iterations".into());
    h.push("residual".into());
    h.push("relaxation".into());
    h.push("work_fluid".into());
    h.push("work_structure".into());
    h.push("work_difference".into());
    h
}

fn row_values(r: &Row) -> Vec<f64> {
    let mut v = vec![r.t, r.dt];
    v.extend(fluid_columns().map(|o| r.fluid_value(o)));
    if let Some((a, b)) = r.p_first_last {
        v.push(a);
        v.push(b);
    }
    v.extend(structure_columns().filter_map(|o| r.structure_value(o)));
    v.push(r.iterations as f64);
    v.push(r.residual);
    v.push(r.relaxation);
    v.push(r.work_fluid);
    v.push(r.work_structure);
    v.push(r.work_fluid - r.work_structure);
    v
}

/// One line of history.csv.
fn history_line(r: &Row) -> String {
    let line: Vec<String> = row_values(r).iter().map(|x| format!("{x:.12e}")).collect();
    line.join(",") + "\n"
}

/// history.csv streamed row by row as the steps finish: each row reaches the file (is written
/// to the operating system) before the next step starts, so a run that is killed keeps every
/// finished step; [`finish`](Self::finish) syncs the file to disk.
pub struct HistoryWriter {
    file: std::fs::File,
    line: String,
}

impl HistoryWriter {
    /// Create (truncate) `path` and write the header and the initial state.
    pub fn create(path: &Path, initial: &Row) -> std::io::Result<Self> {
        let file = std::fs::File::create(path)?;
        let mut w = HistoryWriter {
            file,
            line: String::new(),
        };
        let has_if = initial.p_first_last.is_some();
        let has_s = !initial.structure.is_empty();
        let head = header(has_if, has_s).join(",") + "\n";
        w.file.write_all(head.as_bytes())?;
        w.append(initial)?;
        Ok(w)
    }

    /// Append one row and hand it to the operating system.
    pub fn append(&mut self, r: &Row) -> std::io::Result<()> {
        self.line = history_line(r);
        self.file.write_all(self.line.as_bytes())
    }

    /// Sync the file to disk.
    pub fn finish(self) -> std::io::Result<()> {
        self.file.sync_all()
    }
}

/// Write `bytes` to `path` through a temporary file in the same folder and a rename: a reader (or
/// a run killed midway) sees the old file or the whole new one, never a truncated one.
pub fn write_atomic(path: &Path, bytes: &[u8]) -> std::io::Result<()> {
    let name = path
        .file_name()
        .ok_or_else(|| std::io::Error::other(format!("{} is not a file path", path.display())))?;
    let mut tmp_name = std::ffi::OsString::from(".");
    tmp_name.push(name);
    tmp_name.push(".tmp");
    let tmp = path.with_file_name(tmp_name);
    {
        let mut f = std::fs::File::create(&tmp)?;
        f.write_all(bytes)?;
        f.sync_all()?;
    }
    std::fs::rename(&tmp, path)
}

/// Write profiles.csv: columns t, node, r, z.
pub fn write_profiles(path: &Path, res: &RunResult) -> std::io::Result<()> {
    let mut f = Vec::new();
    writeln!(f, "t,node,r,z")?;
    for p in &res.profiles {
        for (i, (r, z)) in p.r.iter().zip(&p.z).enumerate() {
            writeln!(f, "{:.9e},{},{:.12e},{:.12e}", p.t, i + 1, r, z)?;
        }
    }
    write_atomic(path, &f)
}

/// The fields of summary.json (of [`Summary`], in its order), the names a sweep may `collect`;
/// a test checks the list against the serialised summary.
pub const SUMMARY_FIELDS: &[&str] = &[
    "case",
    "backend",
    "coupling",
    "end_reason",
    "poles_met",
    "collapse_projected",
    "collapse_time",
    "collapse_height",
    "jet_direction",
    "jet_speed",
    "impact_time",
    "impact_height",
    "kelvin_impulse_z",
    "kelvin_impulse_z_max",
    "t_kelvin_impulse_z_max",
    "kelvin_impulse_z_min",
    "t_kelvin_impulse_z_min",
    "r_eq_max",
    "t_r_eq_max",
    "r_eq_min",
    "t_r_eq_min",
    "volume_min",
    "r_eq_minima",
    "collapse_extrapolated",
    "energy_drift",
    "steps",
    "t_end",
    "wall_time_s",
    "steps_per_second",
    "structure_peak_vn_north",
    "structure_peak_un_north",
    "mean_iterations_per_step",
    "max_iterations_per_step",
    "work_fluid",
    "work_structure",
    "max_work_difference",
    "max_residual",
    "signal",
    "warnings",
    "collapse_time_error_estimate",
    "collapse_height_error_estimate",
    "r_eq_max_error_estimate",
    "r_eq_min_error_estimate",
    "first_minimum_time_error_estimate",
    "first_minimum_radius_error_estimate",
    "error_estimate",
];

/// summary.json.
#[derive(Debug, Clone, Serialize)]
pub struct Summary {
    pub case: String,
    pub backend: String,
    pub coupling: String,
    pub end_reason: String,
    pub poles_met: bool,
    /// The fluid stopped on an invalid surface (or another participant stopped): the collapse
    /// values below are then projected from the last valid state, not measured.
    pub collapse_projected: bool,
    pub collapse_time: Option<f64>,
    pub collapse_height: Option<f64>,
    /// "up", "down" or "none" (spherical).
    pub jet_direction: String,
    /// Speed of the pole leading the collapse in the last state before the poles met (the jet
    /// speed at impact; `FluidOutput::JetSpeed`); with `collapse_projected`, in the last valid
    /// state.
    pub jet_speed: Option<f64>,
    /// Time and height at which the jet hit the far side of the bubble (the poles met): only
    /// when measured (`poles_met`), never projected.
    pub impact_time: Option<f64>,
    pub impact_height: Option<f64>,
    /// Axial Kelvin impulse of the bubble, `rho * integral(phi n_z dS)` with n out of the
    /// fluid (into the bubble): positive up, the direction the bubble's fluid momentum and its
    /// jet take. At the end of the run (at impact when the poles met), and its largest and
    /// smallest values over the run with their times.
    pub kelvin_impulse_z: f64,
    pub kelvin_impulse_z_max: f64,
    pub t_kelvin_impulse_z_max: f64,
    pub kelvin_impulse_z_min: f64,
    pub t_kelvin_impulse_z_min: f64,
    pub r_eq_max: f64,
    pub t_r_eq_max: f64,
    pub r_eq_min: f64,
    pub t_r_eq_min: f64,
    pub volume_min: f64,
    /// Local minima `[t, r_eq]` of the equivalent radius, in time order (a gas bubble's
    /// rebounds: the second is the second cycle's minimum).
    pub r_eq_minima: Vec<[f64; 2]>,
    /// When the poles met just after the surface's last valid state (the jet reaching the far
    /// side, where rim nodes cross first): the time over which the meeting was extrapolated from
    /// that state's pole velocities (at most 1e-3 of the elapsed time).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub collapse_extrapolated: Option<f64>,
    /// Largest relative change of the fluid's energy, `max |E - E0| / |E0|`; only without a
    /// structure (with one, work crosses the interface).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub energy_drift: Option<f64>,
    pub steps: usize,
    pub t_end: f64,
    pub wall_time_s: f64,
    pub steps_per_second: f64,
    /// Peak |vn| and |un - preload| of the structure's first interface node (north pole / axis).
    pub structure_peak_vn_north: Option<f64>,
    pub structure_peak_un_north: Option<f64>,
    pub mean_iterations_per_step: f64,
    pub max_iterations_per_step: u32,
    /// Interface work by the fluid and on the structure at the end (gauge pressure).
    pub work_fluid: f64,
    pub work_structure: f64,
    /// Largest |work_fluid - work_structure| over the run (the instability indicator) and the
    /// largest final residual of an implicit step.
    pub max_work_difference: f64,
    pub max_residual: f64,
    /// The signal that interrupted the run ("SIGINT", "SIGTERM"), when `end_reason` is
    /// "interrupted".
    #[serde(skip_serializing_if = "Option::is_none")]
    pub signal: Option<String>,
    /// What the user should know about the results (a step limit that decided most steps).
    pub warnings: Vec<String>,
    /// `--estimate-error`: the estimated |error| of the headline figures (Richardson over two
    /// coarser runs, `crate::error_estimate`), and the levels they came from.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub collapse_time_error_estimate: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub collapse_height_error_estimate: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub r_eq_max_error_estimate: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub r_eq_min_error_estimate: Option<f64>,
    /// Of `r_eq_minima[0]`, the first minimum's time and radius.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub first_minimum_time_error_estimate: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub first_minimum_radius_error_estimate: Option<f64>,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub error_estimate: Option<crate::error_estimate::Report>,
}

impl Summary {
    pub fn from_run(
        case: &str,
        backend: &str,
        coupling: &str,
        res: &RunResult,
        wall: f64,
    ) -> Summary {
        let all: Vec<&Row> = std::iter::once(&res.initial).chain(&res.rows).collect();
        let (mut rmax, mut tmax, mut rmin, mut tmin) = (f64::MIN, 0.0, f64::MAX, 0.0);
        let mut vmin = f64::MAX;
        for r in &all {
            let re = r.fluid_value(FluidOutput::REq);
            if re > rmax {
                rmax = re;
                tmax = r.t;
            }
            if re < rmin {
                rmin = re;
                tmin = r.t;
            }
            vmin = vmin.min(r.fluid_value(FluidOutput::Volume));
        }
        let last = all.last().expect("at least the initial row");
        let ki = |r: &&Row| r.fluid_value(FluidOutput::KelvinImpulseZ);
        let ki_max = all.iter().max_by(|a, b| ki(a).total_cmp(&ki(b)));
        let ki_min = all.iter().min_by(|a, b| ki(a).total_cmp(&ki(b)));
        let (ki_max, ki_min) = (
            ki_max.expect("at least the initial row"),
            ki_min.expect("at least the initial row"),
        );
        let met = res.end == EndReason::Collapsed(crate::coupling::BubbleEnd::PolesMet);
        let projected = matches!(
            res.end,
            EndReason::Discarded { .. } | EndReason::Unstable { .. } | EndReason::Diverged { .. }
        );
        // a collapse's end: its time and height (a contact has neither)
        let ended = matches!(
            res.end,
            EndReason::Collapsed(
                crate::coupling::BubbleEnd::PolesMet | crate::coupling::BubbleEnd::MinimumVolume
            )
        );
        let jet = last.fluid_value(FluidOutput::JetDirection);
        // local minima of the equivalent radius (the rebounds of a gas bubble) and, without a
        // structure (where no work crosses the boundary), the fluid's energy drift
        let req: Vec<(f64, f64)> = all
            .iter()
            .map(|r| (r.t, r.fluid_value(FluidOutput::REq)))
            .collect();
        let r_eq_minima: Vec<[f64; 2]> = req
            .windows(3)
            .filter(|w| w[1].1 < w[0].1 && w[1].1 < w[2].1)
            .map(|w| [w[1].0, w[1].1])
            .collect();
        let e0 = res.initial.fluid_value(FluidOutput::Energy);
        let energy_drift = res
            .initial
            .structure_value(StructureOutput::UnNorth)
            .is_none()
            .then(|| {
                all.iter()
                    .map(|r| ((r.fluid_value(FluidOutput::Energy) - e0) / e0).abs())
                    .fold(0.0, f64::max)
            });
        let jet_direction = if jet > 0.5 {
            "up"
        } else if jet < -0.5 {
            "down"
        } else {
            "none"
        };
        let (pv, pu) = match res.initial.structure_value(StructureOutput::UnNorth) {
            None => (None, None),
            Some(u0) => {
                let (vn, un) = (StructureOutput::VnNorth, StructureOutput::UnNorth);
                let max = |f: &dyn Fn(&Row) -> f64| all.iter().map(|r| f(r)).fold(0.0, f64::max);
                (
                    Some(max(&|r| r.structure[vn.index()].abs())),
                    Some(max(&|r| (r.structure[un.index()] - u0).abs())),
                )
            }
        };
        let steps = res.rows.len();
        Summary {
            case: case.into(),
            backend: backend.into(),
            coupling: coupling.into(),
            end_reason: res.end.describe(),
            poles_met: met,
            collapse_projected: projected,
            collapse_time: (ended || projected)
                .then_some(last.fluid_value(FluidOutput::CollapseTime)),
            collapse_height: (ended || projected)
                .then_some(last.fluid_value(FluidOutput::CollapseHeight)),
            jet_direction: jet_direction.into(),
            jet_speed: (met || projected).then_some(last.fluid_value(FluidOutput::JetSpeed)),
            impact_time: met.then_some(last.fluid_value(FluidOutput::CollapseTime)),
            impact_height: met.then_some(last.fluid_value(FluidOutput::CollapseHeight)),
            kelvin_impulse_z: ki(last),
            kelvin_impulse_z_max: ki(ki_max),
            t_kelvin_impulse_z_max: ki_max.t,
            kelvin_impulse_z_min: ki(ki_min),
            t_kelvin_impulse_z_min: ki_min.t,
            r_eq_max: rmax,
            t_r_eq_max: tmax,
            r_eq_min: rmin,
            t_r_eq_min: tmin,
            volume_min: vmin,
            r_eq_minima,
            energy_drift,
            collapse_extrapolated: (ended
                && last.fluid_value(FluidOutput::CollapseExtrapolated) > 0.0)
                .then(|| last.fluid_value(FluidOutput::CollapseExtrapolated)),
            steps,
            t_end: last.t,
            wall_time_s: wall,
            max_iterations_per_step: res.rows.iter().map(|r| r.iterations).max().unwrap_or(0),
            work_fluid: last.work_fluid,
            work_structure: last.work_structure,
            max_work_difference: res
                .rows
                .iter()
                .map(|r| (r.work_fluid - r.work_structure).abs())
                .fold(0.0, f64::max),
            max_residual: res
                .rows
                .iter()
                .map(|r| r.residual)
                .filter(|r| r.is_finite())
                .fold(0.0, f64::max),
            steps_per_second: if wall > 0.0 { steps as f64 / wall } else { 0.0 },
            signal: match &res.end {
                EndReason::Interrupted { signal, .. } => Some(signal.clone()),
                _ => None,
            },
            warnings: Vec::new(),
            collapse_time_error_estimate: None,
            collapse_height_error_estimate: None,
            r_eq_max_error_estimate: None,
            r_eq_min_error_estimate: None,
            first_minimum_time_error_estimate: None,
            first_minimum_radius_error_estimate: None,
            error_estimate: None,
            structure_peak_vn_north: pv,
            structure_peak_un_north: pu,
            mean_iterations_per_step: if steps > 0 {
                res.rows.iter().map(|r| r.iterations as f64).sum::<f64>() / steps as f64
            } else {
                0.0
            },
        }
    }

    pub fn write(&self, path: &Path) -> std::io::Result<()> {
        let s = serde_json::to_string_pretty(self).expect("summary serialises");
        write_atomic(path, (s + "\n").as_bytes())
    }
}

/// Steps decided by a step limit rather than the step rule, as warnings: `dt_min` forcing
/// steps longer than the rule asks for (that part of the run is under-resolved), and `dt_max`
/// deciding most steps (the results then depend on it).
pub fn step_limit_warnings(scene: &scene::Scene, res: &RunResult) -> Vec<String> {
    let n = res.rows.len();
    let (dt_max, dt_min) = (scene.numerics.dt_max, scene.numerics.dt_min());
    let near = |dt: f64, limit: f64| (dt - limit).abs() <= 1e-9 * limit;
    let at_max = res
        .rows
        .iter()
        .filter(|r| r.dt >= dt_max * (1.0 - 1e-9))
        .count();
    let at_min: Vec<f64> = res
        .rows
        .iter()
        .filter(|r| near(r.dt, dt_min) && dt_min < dt_max)
        .map(|r| r.t)
        .collect();
    let mut w = Vec::new();
    if let (Some(first), Some(last)) = (at_min.first(), at_min.last()) {
        w.push(format!(
            "numerics.dt_min = {dt_min} (dt_max / dt_min_ratio) set {} of {n} steps, between t = {first:.6} and {last:.6}: the step rule asked for shorter ones there, so that part is under-resolved (raise numerics.dt_min_ratio)",
            at_min.len()
        ));
    }
    if n >= 10 && 2 * at_max > n {
        w.push(format!(
            "numerics.dt_max = {dt_max} decided {at_max} of {n} steps (the step rule asked for longer ones): the results depend on dt_max"
        ));
    }
    w
}

/// Implicit coupling windows accepted at `coupling.max_iterations` without reaching the
/// tolerance (docs/COUPLING.md: accepted while still improving), as one warning with their count,
/// the first time and the largest residual: such steps do not hold the coupled solution to the
/// tolerance the scene asks for.
pub fn coupling_warnings(scene: &scene::Scene, res: &RunResult) -> Vec<String> {
    let c = &scene.coupling;
    if !scene.has_structure() || !c.scheme.is_implicit() {
        return Vec::new();
    }
    let tolerance = c.tolerance_in_effect();
    let open: Vec<&Row> = res
        .rows
        .iter()
        .filter(|r| r.iterations >= c.max_iterations && r.residual > tolerance)
        .collect();
    let Some(first) = open.first() else {
        return Vec::new();
    };
    let worst = open.iter().map(|r| r.residual).fold(0.0, f64::max);
    vec![format!(
        "implicit coupling: {} of {} steps not converged (accepted at coupling.max_iterations = {} \
         with the residual above coupling.tolerance = {}; the first at t = {:.6}, the largest \
         residual {worst:.3e}): those steps do not meet the coupling tolerance",
        open.len(),
        res.rows.len(),
        c.max_iterations,
        tolerance,
        first.t
    )]
}

/// A run with `coupling.energy_check = false` says so in its summary, with the time the check
/// would have stopped it: its results past that time are those of an unstable scheme.
pub fn energy_check_warnings(scene: &scene::Scene, res: &RunResult) -> Vec<String> {
    if scene.coupling.energy_check || !scene.has_structure() {
        return Vec::new();
    }
    vec![match &res.unchecked_instability {
        Some(EndReason::Unstable {
            at,
            work_fluid,
            work_structure,
        }) => format!(
            "coupling.energy_check = false: the interface energy check would have stopped this \
             run at t = {at} (interface work by the fluid {work_fluid:.4e}, on the structure \
             {work_structure:.4e}); the results after it are those of an unstable coupling"
        ),
        _ => "coupling.energy_check = false: the interface energy check was off; it would not \
              have stopped this run"
            .to_string(),
    }]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every key of a serialised summary is in [`SUMMARY_FIELDS`] (so a field added to
    /// [`Summary`] without the list fails here), and the list has no name twice.
    #[test]
    fn the_summary_field_list_names_every_serialised_field() {
        let row = Row {
            fluid: vec![1.0; FluidOutput::ALL.len()],
            ..Row::default()
        };
        let res = RunResult {
            initial: row.clone(),
            rows: vec![row],
            profiles: Vec::new(),
            end: EndReason::EndTime,
            unchecked_instability: None,
        };
        let s = Summary::from_run("c", "in-process", "none", &res, 1.0);
        let v = serde_json::to_value(&s).unwrap();
        let keys: Vec<&String> = v.as_object().unwrap().keys().collect();
        assert!(keys.len() >= 35, "{keys:?}");
        for k in keys {
            assert!(
                SUMMARY_FIELDS.contains(&k.as_str()),
                "{k} missing from SUMMARY_FIELDS"
            );
        }
        let unique: std::collections::BTreeSet<_> = SUMMARY_FIELDS.iter().collect();
        assert_eq!(unique.len(), SUMMARY_FIELDS.len());
    }
}
