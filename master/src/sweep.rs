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

use serde::{Deserialize, Serialize};
use std::path::{Path, PathBuf};
use std::process::Command;
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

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
}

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
    pub scene: PathBuf,
    pub fields: Vec<String>,
    /// Every axis key (the columns of sweep.csv).
    pub axis_keys: Vec<String>,
    /// The keys of each axis, in order (an axis may set several).
    pub axis_groups: Vec<Vec<String>>,
    pub cases: Vec<Case>,
}

/// Read a sweep file (a bad file is an `Err` with the message for exit 2).
pub fn load(path: &Path) -> Result<SweepFile, String> {
    let text = std::fs::read_to_string(path).map_err(|e| format!("{}: {e}", path.display()))?;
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
    let fixed: Vec<String> = flatten("", &file.set)
        .into_iter()
        .map(|(k, v)| format!("{k}={v}"))
        .collect();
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
        scene: base,
        fields: file
            .sweep
            .collect
            .clone()
            .unwrap_or_else(|| DEFAULT_FIELDS.iter().map(|s| s.to_string()).collect()),
        axis_keys: file.axes.iter().flat_map(Axis::keys).collect(),
        axis_groups: file.axes.iter().map(Axis::keys).collect(),
        cases,
    })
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

/// What is kept of one finished case: `cases/<id>.json` beside its run folder.
#[derive(Debug, Clone, Serialize, Deserialize)]
pub struct Record {
    pub id: String,
    pub exit_code: i32,
    pub wall_s: f64,
    /// The run's summary.json, when it wrote one.
    pub summary: Option<serde_json::Value>,
    /// The last lines of the run's stderr (the reason of a failure).
    pub stderr_tail: String,
}

/// The record file of case `id`.
pub fn record_path(out: &Path, id: &str) -> PathBuf {
    out.join("cases").join(format!("{id}.json"))
}

/// A run ended in a way worth keeping (not interrupted, not killed): its record is written and
/// the case is not run again.
pub fn is_final(exit_code: i32) -> bool {
    matches!(exit_code, 0..=3)
}

/// Run one case: `bubble-cosim run` as a child process into `out/cases/<id>/`, then its record.
pub fn run_case(exe: &Path, plan: &Plan, case: &Case, out: &Path, threads: usize) -> Record {
    let dir = out.join("cases").join(&case.id);
    let start = std::time::Instant::now();
    let o = Command::new(exe)
        .arg("run")
        .arg(&plan.scene)
        .args(&case.run_args)
        .arg("--out")
        .arg(&dir)
        .env("BUBBLE_COSIM_THREADS", threads.to_string())
        .stdin(std::process::Stdio::null())
        .output();
    let wall_s = start.elapsed().as_secs_f64();
    let (exit_code, stderr) = match o {
        Ok(o) => (
            o.status.code().unwrap_or(-1),
            String::from_utf8_lossy(&o.stderr).into_owned(),
        ),
        Err(e) => (-1, format!("could not start {}: {e}", exe.display())),
    };
    let summary = std::fs::read_to_string(dir.join("summary.json"))
        .ok()
        .and_then(|t| serde_json::from_str(&t).ok());
    let lines: Vec<&str> = stderr.lines().filter(|l| !l.trim().is_empty()).collect();
    Record {
        id: case.id.clone(),
        exit_code,
        wall_s,
        summary,
        stderr_tail: lines[lines.len().saturating_sub(5)..].join("\n"),
    }
}

/// Write a record (atomically: a record exists only for a case that ended).
pub fn write_record(out: &Path, r: &Record) -> std::io::Result<()> {
    let text = serde_json::to_string_pretty(r).expect("record serialises");
    std::fs::create_dir_all(out.join("cases"))?;
    crate::output::write_atomic(&record_path(out, &r.id), text.as_bytes())
}

/// The record of a case, if it finished earlier.
pub fn read_record(out: &Path, id: &str) -> Option<Record> {
    let text = std::fs::read_to_string(record_path(out, id)).ok()?;
    serde_json::from_str(&text).ok()
}

/// Counts reported while a sweep runs.
pub trait SweepProgress: Sync {
    fn case_done(&self, case: &Case, record: &Record);
    /// Checked before each case starts: `true` stops starting new ones.
    fn stop(&self) -> bool {
        false
    }
}

/// Run the cases without a record with `jobs` at a time, each child process with `threads`
/// assembly threads; returns how many ran.
pub fn run_cases(
    exe: &Path,
    plan: &Plan,
    out: &Path,
    jobs: usize,
    threads: usize,
    progress: &dyn SweepProgress,
) -> std::io::Result<usize> {
    let todo: Vec<&Case> = plan
        .cases
        .iter()
        .filter(|c| read_record(out, &c.id).is_none())
        .collect();
    let next = AtomicUsize::new(0);
    let error: Mutex<Option<std::io::Error>> = Mutex::new(None);
    let ran = AtomicUsize::new(0);
    std::thread::scope(|s| {
        for _ in 0..jobs.max(1).min(todo.len().max(1)) {
            s.spawn(|| loop {
                if progress.stop() {
                    return;
                }
                let i = next.fetch_add(1, Ordering::Relaxed);
                let Some(case) = todo.get(i) else { return };
                let rec = run_case(exe, plan, case, out, threads);
                if is_final(rec.exit_code) {
                    if let Err(e) = write_record(out, &rec) {
                        error.lock().unwrap().get_or_insert(e);
                        return;
                    }
                }
                ran.fetch_add(1, Ordering::Relaxed);
                progress.case_done(case, &rec);
            });
        }
    });
    match error.into_inner().unwrap() {
        Some(e) => Err(e),
        None => Ok(ran.into_inner()),
    }
}

/// One cell of sweep.csv from a summary value (numbers as Rust prints an f64: shortest
/// round-trip text; null and absent as empty).
fn cell(v: Option<&serde_json::Value>) -> String {
    match v {
        None | Some(serde_json::Value::Null) => String::new(),
        Some(serde_json::Value::Number(n)) => match n.as_i64() {
            Some(i) => i.to_string(),
            None => n.as_f64().map(|x| x.to_string()).unwrap_or_default(),
        },
        Some(serde_json::Value::String(s)) => csv_text(s),
        Some(serde_json::Value::Bool(b)) => b.to_string(),
        Some(v) => csv_text(&v.to_string()),
    }
}

fn csv_text(s: &str) -> String {
    if s.contains([',', '"', '\n']) {
        format!("\"{}\"", s.replace('"', "\"\""))
    } else {
        s.to_string()
    }
}

/// The text of sweep.csv: one row per case of the plan (in plan order): id, the axis values, exit
/// code, end reason, the collected fields. A case without a record has an empty exit code.
pub fn table(plan: &Plan, out: &Path) -> String {
    let mut head = vec!["case".to_string()];
    head.extend(plan.axis_keys.iter().cloned());
    head.push("exit_code".into());
    head.push("end_reason".into());
    head.extend(plan.fields.iter().cloned());
    let mut text = head.join(",") + "\n";
    for c in &plan.cases {
        let rec = read_record(out, &c.id);
        let mut row = vec![c.id.clone()];
        row.extend(c.axes.iter().map(|(_, v)| csv_text(v)));
        let sm = rec.as_ref().and_then(|r| r.summary.as_ref());
        row.push(
            rec.as_ref()
                .map(|r| r.exit_code.to_string())
                .unwrap_or_default(),
        );
        row.push(match (sm, &rec) {
            (Some(s), _) => cell(s.get("end_reason")),
            (None, Some(r)) => csv_text(r.stderr_tail.lines().last().unwrap_or("")),
            (None, None) => "not run".into(),
        });
        row.extend(plan.fields.iter().map(|f| cell(sm.and_then(|s| s.get(f)))));
        text += &(row.join(",") + "\n");
    }
    text
}

/// Write sweep.csv and, for every numeric field and every axis, a PNG of the field against the
/// axis (the next axis as separate lines; a collapse value that was projected, not measured, as a
/// hollow marker). Returns the plot problems (not fatal).
pub fn gather(plan: &Plan, out: &Path) -> std::io::Result<Vec<String>> {
    crate::output::write_atomic(&out.join("sweep.csv"), table(plan, out).as_bytes())?;
    let mut problems = Vec::new();
    let num = |s: &str| s.trim_matches('"').parse::<f64>().ok();
    let recs: Vec<Option<Record>> = plan.cases.iter().map(|c| read_record(out, &c.id)).collect();
    for field in &plan.fields {
        if field == "wall_time_s" && plan.cases.len() < 2 {
            continue;
        }
        // where each axis's keys start among a case's (key, value) pairs
        let offsets: Vec<usize> = plan
            .axis_groups
            .iter()
            .scan(0, |o, g| {
                let start = *o;
                *o += g.len();
                Some(start)
            })
            .collect();
        let naxes = plan.axis_groups.len();
        for (ai, group) in plan.axis_groups.iter().enumerate() {
            if group.len() != 1 {
                continue; // a variant axis has no numeric x
            }
            let axis = &group[0];
            // series by the value of the next axis (if any)
            let other = (ai + 1) % naxes.max(1);
            let mut series: Vec<crate::plot::MarkedSeries> = Vec::new();
            for (c, r) in plan.cases.iter().zip(&recs) {
                let sm = r.as_ref().and_then(|r| r.summary.as_ref());
                let (Some(x), Some(y)) = (
                    num(&c.axes[offsets[ai]].1),
                    sm.and_then(|s| s.get(field)).and_then(|v| v.as_f64()),
                ) else {
                    continue;
                };
                let projected = field.starts_with("collapse_")
                    && sm.and_then(|s| s.get("collapse_projected")) == Some(&true.into());
                let label = if other != ai {
                    let o = offsets[other];
                    c.axes[o..o + plan.axis_groups[other].len()]
                        .iter()
                        .map(|(k, v)| format!("{k} = {v}"))
                        .collect::<Vec<_>>()
                        .join(", ")
                } else {
                    field.clone()
                };
                match series.iter_mut().find(|s| s.0 == label) {
                    Some(s) => s.1.push((x, y, !projected)),
                    None => series.push((label, vec![(x, y, !projected)])),
                }
            }
            if series.iter().all(|s| s.1.len() < 2) {
                continue;
            }
            for s in &mut series {
                s.1.sort_by(|a, b| a.0.total_cmp(&b.0));
            }
            let file = format!("{field}_vs_{}.png", axis.replace(['.', '[', ']'], "_"));
            if let Err(e) = crate::plot::sweep_plot(
                &out.join(&file),
                &format!("{}: {field} against {axis} (hollow: projected)", plan.name),
                axis,
                field,
                &series,
            ) {
                problems.push(format!("{file}: {e}"));
            }
        }
    }
    Ok(problems)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn file(text: &str) -> SweepFile {
        toml::from_str(text).unwrap()
    }

    #[test]
    fn axes_expand_as_product_or_zip_with_exact_ends() {
        let a = Axis {
            key: AxisKeys::One("k".into()),
            values: None,
            range: None,
            geomspace: Some(Span {
                start: 0.1,
                stop: 1000.0,
                num: 5,
            }),
        };
        let v: Vec<String> = a.values().unwrap().into_iter().flatten().collect();
        assert_eq!(v, ["0.1", "1.0", "10.0", "100.0", "1000.0"]);
        let f = file(
            r#"
            [sweep]
            name = "s"
            scene = "../scenes/rigid_wall.toml"
            [set]
            "time.max_steps" = 2
            [[axis]]
            key = "bubble.z0"
            range = { start = 1.5, stop = 2.5, num = 3 }
            [[axis]]
            key = "bubble.panels"
            values = [16, 20]
            "#,
        );
        let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("sweep.toml");
        let p = plan(&here, &f, &crate::system::check).unwrap();
        assert_eq!(p.cases.len(), 6);
        assert_eq!(p.cases[1].axes[0].1, "1.5");
        assert_eq!(p.cases[1].axes[1].1, "20");
        let ids: std::collections::BTreeSet<_> = p.cases.iter().map(|c| &c.id).collect();
        assert_eq!(ids.len(), 6);
        let mut z = f.clone();
        z.sweep.combine = Combine::Zip;
        assert!(plan(&here, &z, &crate::system::check)
            .unwrap_err()
            .contains("zip"));
    }

    #[test]
    fn a_variant_axis_sets_several_keys_together_inside_a_product() {
        let f = file(
            r#"
            [sweep]
            name = "s"
            scene = "../scenes/compliant_sphere.toml"
            [[axis]]
            key = ["coupling.scheme", "coupling.acceleration"]
            values = [["serial_implicit", "aitken"], ["parallel_implicit", "iqn_ils"]]
            [[axis]]
            key = "structure.fe.mass_ratio"
            values = [226.0, 56.0, 10.0]
            "#,
        );
        let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("sweep.toml");
        let p = plan(&here, &f, &crate::system::check).unwrap();
        assert_eq!(p.cases.len(), 6);
        assert_eq!(p.axis_keys.len(), 3);
        assert_eq!(p.axis_groups[0].len(), 2);
        let c = &p.cases[4];
        assert_eq!(
            c.axes[0],
            ("coupling.scheme".into(), "\"parallel_implicit\"".into())
        );
        assert_eq!(
            c.axes[1],
            ("coupling.acceleration".into(), "\"iqn_ils\"".into())
        );
        assert_eq!(c.axes[2], ("structure.fe.mass_ratio".into(), "56.0".into()));
        // a value that is not one entry per key is refused
        let mut bad = f.clone();
        bad.axes[0].values = Some(vec![toml::Value::String("serial_implicit".into())]);
        let e = plan(&here, &bad, &crate::system::check).unwrap_err();
        assert!(e.contains("one per key"), "{e}");
    }

    #[test]
    fn one_bad_case_refuses_the_sweep_naming_case_and_key() {
        let f = file(
            r#"
            [sweep]
            name = "s"
            scene = "../scenes/rigid_wall.toml"
            [[axis]]
            key = "bubble.r0"
            values = [0.4, 5.0]
            "#,
        );
        let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("sweep.toml");
        let e = plan(&here, &f, &crate::system::check).unwrap_err();
        assert!(e.contains("case 2") && e.contains("bubble.r0"), "{e}");
    }

    #[test]
    fn the_id_is_the_effective_scene() {
        // the same scene written twice (a fixed key equal to its default) has one id
        let here = Path::new(env!("CARGO_MANIFEST_DIR")).join("sweep.toml");
        let f = |extra: &str| {
            file(&format!(
                "[sweep]\nname = \"s\"\nscene = \"../scenes/rigid_wall.toml\"\n{extra}[[axis]]\nkey = \"bubble.z0\"\nvalues = [1.5]\n"
            ))
        };
        let a = plan(&here, &f(""), &crate::system::check).unwrap();
        let b = plan(
            &here,
            &f("[set]\n\"bubble.panels\" = 30\n"),
            &crate::system::check,
        )
        .unwrap();
        assert_eq!(a.cases[0].id, b.cases[0].id);
    }
}
