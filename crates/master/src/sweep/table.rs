//! sweep.csv and the sweep's plots, from the cases' records.

use super::{Plan, Record};
use std::path::Path;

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

/// The record of every case of `plan` in `out`, in plan order (`None`: not run yet).
pub fn records(plan: &Plan, out: &Path) -> Vec<Option<Record>> {
    plan.cases
        .iter()
        .map(|c| super::read_record(out, &c.id))
        .collect()
}

/// The text of sweep.csv: one row per case of the plan (in plan order, `recs` from [`records`]):
/// id, the axis values, exit code, end reason, the collected fields. A case without a record has
/// an empty exit code.
pub fn table(plan: &Plan, recs: &[Option<Record>]) -> String {
    let mut head = vec!["case".to_string()];
    head.extend(plan.axis_keys().cloned());
    head.push("exit_code".into());
    head.push("end_reason".into());
    head.extend(plan.fields.iter().cloned());
    let mut text = head.join(",") + "\n";
    for (c, rec) in plan.cases.iter().zip(recs) {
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

/// What [`gather`] found.
pub struct Gathered {
    /// Cases of the plan without a record (not run yet).
    pub missing: usize,
    /// Plots that could not be drawn (not fatal: sweep.csv holds the data).
    pub problems: Vec<String>,
}

/// Write sweep.csv and, for every numeric field and every axis, a PNG of the field against the
/// axis (the next axis as separate lines; a collapse value that was projected, not measured, as a
/// hollow marker). Each record is read once.
pub fn gather(plan: &Plan, out: &Path) -> std::io::Result<Gathered> {
    let recs = records(plan, out);
    crate::output::write_atomic(&out.join("sweep.csv"), table(plan, &recs).as_bytes())?;
    let mut problems = Vec::new();
    let num = |s: &str| s.trim_matches('"').parse::<f64>().ok();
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
    for field in &plan.fields {
        if field == "wall_time_s" && plan.cases.len() < 2 {
            continue;
        }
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
    Ok(Gathered {
        missing: recs.iter().filter(|r| r.is_none()).count(),
        problems,
    })
}
