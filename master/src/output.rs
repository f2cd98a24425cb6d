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

/// Write history.csv (the initial state is the first row).
pub fn write_history(path: &Path, res: &RunResult) -> std::io::Result<()> {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    let has_if = res.initial.p_first_last.is_some();
    let has_s = !res.initial.structure.is_empty();
    writeln!(f, "{}", header(has_if, has_s).join(","))?;
    for r in std::iter::once(&res.initial).chain(&res.rows) {
        let line: Vec<String> = row_values(r).iter().map(|x| format!("{x:.12e}")).collect();
        writeln!(f, "{}", line.join(","))?;
    }
    f.flush()
}

/// Write profiles.csv: columns t, node, r, z.
pub fn write_profiles(path: &Path, res: &RunResult) -> std::io::Result<()> {
    let mut f = std::io::BufWriter::new(std::fs::File::create(path)?);
    writeln!(f, "t,node,r,z")?;
    for p in &res.profiles {
        for (i, (r, z)) in p.r.iter().zip(&p.z).enumerate() {
            writeln!(f, "{:.9e},{},{:.12e},{:.12e}", p.t, i + 1, r, z)?;
        }
    }
    f.flush()
}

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
    pub r_eq_max: f64,
    pub t_r_eq_max: f64,
    pub r_eq_min: f64,
    pub t_r_eq_min: f64,
    pub volume_min: f64,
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
        let met = res.end == EndReason::Collapsed;
        let projected = matches!(
            res.end,
            EndReason::Discarded { .. } | EndReason::Unstable { .. } | EndReason::Diverged { .. }
        );
        let jet = last.fluid_value(FluidOutput::JetDirection);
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
            collapse_time: (met || projected)
                .then_some(last.fluid_value(FluidOutput::CollapseTime)),
            collapse_height: (met || projected)
                .then_some(last.fluid_value(FluidOutput::CollapseHeight)),
            jet_direction: jet_direction.into(),
            r_eq_max: rmax,
            t_r_eq_max: tmax,
            r_eq_min: rmin,
            t_r_eq_min: tmin,
            volume_min: vmin,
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
        std::fs::write(path, s + "\n")
    }
}
