//! `bubble-cosim sweep`: a base scene, axes of `--set` overrides, a table of summary fields.
//!
//! A sweep file ([`SweepFile`]) expands into cases ([`plan`]), each the base scene with the fixed
//! overrides and one combination of axis values; every case is validated before the first one
//! runs. A case's id is a hash of its effective scene (and backend), so a case already run (its
//! record `cases/<id>.json` exists) is never run again: an interrupted sweep resumes, an extended
//! grid runs only its new cases. Cases run as `bubble-cosim run` child processes ([`run_cases`]),
//! each into its own run folder `cases/<id>/`; [`gather`] writes `sweep.csv` and the plots from the
//! records. The Dask runner (`python/bubble_cosim`) uses the same plan (`sweep --plan`), writes the
//! same records and calls the same gather (`sweep --gather`), so both tables come from one writer.

mod run;
mod table;
#[cfg(test)]
mod tests;

pub use run::{
    case_tmpdir, is_final, pending, read_record, record_path, run_cases, Record, SweepProgress,
    CASE_ENV, KILLED,
};
pub use table::{gather, records, table, Gathered};

use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};

/// A sweep file.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepFile {
    pub sweep: SweepHead,
    /// Overrides applied to every case (`key = value`, as `--set key=value`).
    #[serde(default)]
    pub set: toml::Table,
    /// The axes, in order (the first axis varies slowest in a product).
    #[serde(default, rename = "axis")]
    pub axes: Vec<Axis>,
}

/// `[sweep]`.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SweepHead {
    /// Name of the sweep (default output folder `out/<name>`).
    pub name: String,
    /// The base scene, relative to the sweep file.
    pub scene: PathBuf,
    /// `"product"` (default: every combination) or `"zip"` (the i-th value of every axis).
    #[serde(default)]
    pub combine: Combine,
    /// Summary fields collected into sweep.csv (default [`DEFAULT_FIELDS`]).
    #[serde(default)]
    pub collect: Option<Vec<String>>,
    /// `"in-process"` (default) or `"fmu"` (every case packs and runs its FMUs).
    #[serde(default)]
    pub backend: SweepBackend,
    /// Longest wall time of one case in seconds (default: none): a case still running then is
    /// stopped and recorded with exit code [`TIMED_OUT`] (the bound of a stability matrix).
    #[serde(default)]
    pub timeout_s: Option<f64>,
}

/// The exit code recorded for a case stopped at `[sweep] timeout_s` (as `timeout(1)`).
pub const TIMED_OUT: i32 = 124;

/// Most cases of a sweep (and values of one axis). The plan holds every case (its overrides, a
/// few hundred bytes) and validates each one before the first runs (a scene parse each, about a
/// millisecond), and every case is a whole run with its own folder: 10000 runs of a second are
/// three hours on one core.
pub const MAX_CASES: u64 = 10_000;

/// Longest `[sweep] timeout_s`: 30 days, far beyond any case of this project and well inside
/// what a timer can represent.
pub const MAX_TIMEOUT_S: f64 = 30.0 * 86_400.0;

#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Combine {
    #[default]
    Product,
    Zip,
}

#[derive(Debug, Clone, Copy, Default, PartialEq, Deserialize, Serialize)]
pub enum SweepBackend {
    #[default]
    #[serde(rename = "in-process")]
    InProcess,
    #[serde(rename = "fmu")]
    Fmu,
}

/// One axis: a scene key and its values, given as a list, a linear or a geometric range; or
/// several keys that vary together (`key = ["coupling.scheme", "coupling.acceleration"]`,
/// `values = [["serial_implicit", "aitken"], ...]`: a variant axis inside a product).
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Axis {
    pub key: AxisKeys,
    #[serde(default)]
    pub values: Option<Vec<toml::Value>>,
    /// `{ start, stop, num }`: `num` values evenly spaced, both ends included (interior values
    /// rounded to 15 significant digits).
    #[serde(default)]
    pub range: Option<Span>,
    /// `{ start, stop, num }`: `num` values evenly spaced in the logarithm, both ends included
    /// (interior values rounded to 15 significant digits).
    #[serde(default)]
    pub geomspace: Option<Span>,
}

/// The key (or keys) of an axis.
#[derive(Debug, Clone, Deserialize)]
#[serde(untagged)]
pub enum AxisKeys {
    One(String),
    Many(Vec<String>),
}

#[derive(Debug, Clone, Copy, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Span {
    pub start: f64,
    pub stop: f64,
    pub num: usize,
}

/// The summary fields sweep.csv collects unless `collect` says otherwise.
pub const DEFAULT_FIELDS: [&str; 12] = [
    "collapse_time",
    "collapse_height",
    "collapse_projected",
    "jet_direction",
    "r_eq_max",
    "r_eq_min",
    "structure_peak_vn_north",
    "structure_peak_un_north",
    "mean_iterations_per_step",
    "max_iterations_per_step",
    "steps",
    "wall_time_s",
];

impl Axis {
    /// How many values the axis gives (without expanding them).
    fn len(&self) -> u64 {
        match (&self.values, &self.range, &self.geomspace) {
            (Some(v), _, _) => v.len() as u64,
            (_, Some(s), _) | (_, _, Some(s)) => s.num as u64,
            _ => 0,
        }
    }

    /// The keys the axis sets.
    pub fn keys(&self) -> Vec<String> {
        match &self.key {
            AxisKeys::One(k) => vec![k.clone()],
            AxisKeys::Many(k) => k.clone(),
        }
    }

    /// The axis values, each as the TOML text of a `--set` value per key.
    fn values(&self) -> Result<Vec<Vec<String>>, String> {
        let keys = self.keys();
        let name = keys.join(" + ");
        if keys.is_empty() {
            return Err("an axis needs a key".into());
        }
        if keys.len() == 1 {
            return Ok(self
                .values_of(&name)?
                .into_iter()
                .map(|v| vec![v])
                .collect());
        }
        let (None, None, Some(v)) = (&self.range, &self.geomspace, &self.values) else {
            return Err(format!(
                "axis {name}: several keys take values = [[...], ...]"
            ));
        };
        v.iter()
            .map(|x| match x {
                toml::Value::Array(a) if a.len() == keys.len() => {
                    Ok(a.iter().map(|e| e.to_string()).collect())
                }
                _ => Err(format!(
                    "axis {name}: each value is an array of {} values, one per key (found {x})",
                    keys.len()
                )),
            })
            .collect()
    }

    /// The values of a one-key axis.
    fn values_of(&self, key: &str) -> Result<Vec<String>, String> {
        let given = [
            self.values.is_some(),
            self.range.is_some(),
            self.geomspace.is_some(),
        ];
        if given.iter().filter(|&&g| g).count() != 1 {
            return Err(format!(
                "axis {}: give exactly one of values, range, geomspace",
                key
            ));
        }
        let span = |s: &Span, geometric: bool| -> Result<Vec<String>, String> {
            if s.num == 0 || !s.start.is_finite() || !s.stop.is_finite() {
                return Err(format!("axis {}: num >= 1 and finite start, stop", key));
            }
            if geometric && (s.start <= 0.0 || s.stop <= 0.0) {
                return Err(format!("axis {}: geomspace needs start, stop > 0", key));
            }
            let f = |i: usize| {
                let u = if s.num == 1 {
                    0.0
                } else {
                    i as f64 / (s.num - 1) as f64
                };
                let x = if geometric {
                    10f64.powf(s.start.log10() + u * (s.stop.log10() - s.start.log10()))
                } else {
                    s.start + u * (s.stop - s.start)
                };
                // 15 significant digits: round-off does not show in case names (10, not
                // 9.999999999999998)
                format!("{x:.14e}").parse::<f64>().unwrap_or(x)
            };
            // the ends exactly as written
            Ok((0..s.num)
                .map(|i| match i {
                    0 => s.start,
                    i if i + 1 == s.num => s.stop,
                    i => f(i),
                })
                .map(|x| toml::Value::Float(x).to_string())
                .collect())
        };
        match (&self.values, &self.range, &self.geomspace) {
            (Some(v), _, _) if v.is_empty() => Err(format!("axis {}: no values", key)),
            (Some(v), _, _) => Ok(v.iter().map(|x| x.to_string()).collect()),
            (_, Some(s), _) => span(s, false),
            (_, _, Some(s)) => span(s, true),
            _ => unreachable!("exactly one is given"),
        }
    }
}

/// One case of a sweep.
#[derive(Debug, Clone, Serialize)]
pub struct Case {
    /// Position in the plan (the row of sweep.csv).
    pub index: usize,
    /// Hash of the effective scene and the backend: the name of its record and run folder.
    pub id: String,
    /// `(key, value)` of each axis key, the value as TOML text.
    pub axes: Vec<(String, String)>,
    /// The arguments of `bubble-cosim run` after the scene path (overrides, backend), without
    /// `--out`.
    pub run_args: Vec<String>,
}

/// A validated sweep: the base scene path and every case.
#[derive(Debug, Clone, Serialize)]
pub struct Plan {
    pub name: String,
    /// `[sweep] timeout_s`.
    pub timeout_s: Option<f64>,
    pub scene: PathBuf,
    pub fields: Vec<String>,
    /// The keys of each axis, in order (an axis may set several).
    pub axis_groups: Vec<Vec<String>>,
    pub cases: Vec<Case>,
}

impl Plan {
    /// Every axis key, in order (the axis columns of sweep.csv, the keys of [`Case::axes`]).
    pub fn axis_keys(&self) -> impl Iterator<Item = &String> {
        self.axis_groups.iter().flatten()
    }
}

/// Read a sweep file (a bad file is an `Err` with the message for exit 2).
pub fn load(path: &Path) -> Result<SweepFile, String> {
    let bytes = scene::read_capped(path).map_err(|e| format!("{}: {e}", path.display()))?;
    let text = String::from_utf8(bytes).map_err(|e| {
        format!(
            "{}: invalid UTF-8 at byte offset {}: a sweep file is UTF-8 text",
            path.display(),
            e.utf8_error().valid_up_to()
        )
    })?;
    toml::from_str(&text).map_err(|e| format!("{}: {e}", path.display()))
}

fn hex_hash(text: &str) -> String {
    use sha2::Digest;
    sha2::Sha256::digest(text.as_bytes())
        .iter()
        .take(8)
        .map(|b| format!("{b:02x}"))
        .collect()
}

/// Expand and validate every case (`check` are the numerics' rules, [`crate::system::check`]);
/// the first invalid case is an `Err` naming the case, its axis values and the key.
pub fn plan(path: &Path, file: &SweepFile, check: scene::Check<'_>) -> Result<Plan, String> {
    let base = path
        .parent()
        .unwrap_or(Path::new("."))
        .join(&file.sweep.scene);
    let at = |m: String| format!("{}: {m}", path.display());
    if let Some(t) = file.sweep.timeout_s {
        if !(t.is_finite() && t > 0.0 && t <= MAX_TIMEOUT_S) {
            return Err(at(format!(
                "sweep.timeout_s = {t:e}: must be > 0 seconds and at most {MAX_TIMEOUT_S} (30 days)"
            )));
        }
    }
    let fields = match &file.sweep.collect {
        Some(f) => {
            check_fields(f).map_err(at)?;
            f.clone()
        }
        None => DEFAULT_FIELDS.iter().map(|s| s.to_string()).collect(),
    };
    let flat = flatten("", &file.set);
    let mut set_keys = std::collections::BTreeSet::new();
    for (k, _) in &flat {
        if !set_keys.insert(k.as_str()) {
            return Err(at(format!(
                "set: {k} is given twice (as a dotted key and in a [set.*] table, or twice); \
                 give each key once"
            )));
        }
    }
    let mut axis_keys = std::collections::BTreeMap::new();
    let mut cases_total: u64 = 1;
    for (i, a) in file.axes.iter().enumerate() {
        for k in a.keys() {
            if let Some(j) = axis_keys.insert(k.clone(), i) {
                return Err(at(format!(
                    "axis {} and axis {}: both set {k}; a key may vary on one axis only (the \
                     table would show a value the case did not run)",
                    j + 1,
                    i + 1
                )));
            }
        }
        let n = a.len();
        if n > MAX_CASES {
            return Err(at(format!(
                "axis {}: {n} values, must be at most {MAX_CASES} (the cases of a sweep)",
                a.keys().join(" + ")
            )));
        }
        cases_total = match file.sweep.combine {
            Combine::Product => cases_total.saturating_mul(n),
            Combine::Zip => n,
        };
        if cases_total > MAX_CASES {
            return Err(at(format!(
                "{cases_total} cases or more: a sweep has at most {MAX_CASES} (each case is a \
                 whole run with its own folder); use fewer axis values"
            )));
        }
    }
    let fixed: Vec<String> = flat.into_iter().map(|(k, v)| format!("{k}={v}")).collect();
    let values: Vec<Vec<Vec<String>>> = file
        .axes
        .iter()
        .map(Axis::values)
        .collect::<Result<_, _>>()?;
    let combos: Vec<Vec<usize>> = match file.sweep.combine {
        Combine::Zip => {
            let n = values.first().map_or(1, Vec::len);
            if let Some(a) = file.axes.iter().zip(&values).find(|(_, v)| v.len() != n) {
                return Err(format!(
                    "combine = \"zip\": axis {} has {} values, the first axis {n}",
                    a.0.keys().join(" + "),
                    a.1.len()
                ));
            }
            (0..n).map(|i| vec![i; values.len()]).collect()
        }
        Combine::Product => values.iter().fold(vec![vec![]], |acc, v| {
            acc.into_iter()
                .flat_map(|c| {
                    (0..v.len()).map(move |i| {
                        let mut c = c.clone();
                        c.push(i);
                        c
                    })
                })
                .collect()
        }),
    };
    let fmu = file.sweep.backend == SweepBackend::Fmu;
    let mut cases = Vec::with_capacity(combos.len());
    let mut seen = std::collections::BTreeSet::new();
    for combo in combos {
        let axes: Vec<(String, String)> = file
            .axes
            .iter()
            .zip(&combo)
            .zip(&values)
            .flat_map(|((a, &i), v)| a.keys().into_iter().zip(v[i].clone()))
            .collect();
        let mut overrides = fixed.clone();
        overrides.extend(axes.iter().map(|(k, v)| format!("{k}={v}")));
        let shown = || {
            let a: Vec<String> = axes.iter().map(|(k, v)| format!("{k} = {v}")).collect();
            format!("case {} ({})", cases.len() + 1, a.join(", "))
        };
        let sc = scene::load_checked(&base, &overrides, check)
            .map_err(|e| format!("{}: {e}", shown()))?;
        let id = hex_hash(&format!("{}\nbackend = {fmu}\n", sc.to_toml_string()));
        if !seen.insert(id.clone()) {
            continue; // the same effective scene as an earlier case
        }
        let mut run_args: Vec<String> = overrides
            .iter()
            .flat_map(|o| ["--set".to_string(), o.clone()])
            .collect();
        run_args.push("--no-plots".into());
        if !fmu {
            run_args.push("--in-process".into());
        }
        cases.push(Case {
            index: cases.len(),
            id,
            axes,
            run_args,
        });
    }
    Ok(Plan {
        name: file.sweep.name.clone(),
        timeout_s: file.sweep.timeout_s,
        scene: base,
        fields,
        axis_groups: file.axes.iter().map(Axis::keys).collect(),
        cases,
    })
}

/// `[sweep] collect`: each name a field of summary.json ([`crate::output::SUMMARY_FIELDS`]),
/// each once (a name with a comma, quote or line break would also break sweep.csv's header).
fn check_fields(fields: &[String]) -> Result<(), String> {
    let mut seen = std::collections::BTreeSet::new();
    for f in fields {
        if !crate::output::SUMMARY_FIELDS.contains(&f.as_str()) {
            return Err(format!(
                "sweep.collect: {f:?} is not a field of summary.json; the fields are {}",
                crate::output::SUMMARY_FIELDS.join(", ")
            ));
        }
        if !seen.insert(f) {
            return Err(format!("sweep.collect: {f:?} is given twice"));
        }
    }
    Ok(())
}

/// `[set]` as dotted keys: `[set.bubble] z0 = 2` and `"bubble.z0" = 2` are the same override.
fn flatten(prefix: &str, t: &toml::Table) -> Vec<(String, String)> {
    let mut v = Vec::new();
    for (k, x) in t {
        let key = if prefix.is_empty() {
            k.clone()
        } else {
            format!("{prefix}.{k}")
        };
        match x {
            toml::Value::Table(t) => v.extend(flatten(&key, t)),
            x => v.push((key, x.to_string())),
        }
    }
    v
}
