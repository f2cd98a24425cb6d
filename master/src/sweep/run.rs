//! Running a sweep's cases: one `bubble-cosim run` child process per case and its record
//! `cases/<id>.json` beside the case's run folder.

use super::{Case, Plan};
use serde::{Deserialize, Serialize};
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::sync::atomic::{AtomicUsize, Ordering};
use std::sync::Mutex;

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

/// A run ended in a way worth keeping (not interrupted, not killed; a case stopped at its time
/// bound is kept: it would take as long again): its record is written and the case is not run
/// again.
pub fn is_final(exit_code: i32) -> bool {
    matches!(exit_code, 0..=3 | super::TIMED_OUT)
}

/// Run one case: `bubble-cosim run` as a child process into `out/cases/<id>/`, then its record.
pub fn run_case(exe: &Path, plan: &Plan, case: &Case, out: &Path, threads: usize) -> Record {
    let dir = out.join("cases").join(&case.id);
    let start = std::time::Instant::now();
    let child = Command::new(exe)
        .arg("run")
        .arg(&plan.scene)
        .args(&case.run_args)
        .arg("--out")
        .arg(&dir)
        .env("BUBBLE_COSIM_THREADS", threads.to_string())
        .stdin(Stdio::null())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn();
    let (exit_code, stderr) = match child {
        Ok(child) => wait_bounded(child, plan.timeout_s),
        Err(e) => (-1, format!("could not start {}: {e}", exe.display())),
    };
    let wall_s = start.elapsed().as_secs_f64();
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

/// Wait for a case's child, at most `timeout_s` (then it is killed: exit code
/// [`super::TIMED_OUT`]); its exit code and stderr. stderr is drained by a thread meanwhile, so a
/// talkative child never blocks on a full pipe.
fn wait_bounded(mut child: Child, timeout_s: Option<f64>) -> (i32, String) {
    use wait_timeout::ChildExt;
    let mut pipe = child.stderr.take();
    let reader = std::thread::spawn(move || {
        let mut text = String::new();
        if let Some(p) = pipe.as_mut() {
            let mut bytes = Vec::new();
            let _ = p.read_to_end(&mut bytes);
            text = String::from_utf8_lossy(&bytes).into_owned();
        }
        text
    });
    let status = match timeout_s {
        None => child.wait().ok(),
        Some(t) => match child.wait_timeout(std::time::Duration::from_secs_f64(t)) {
            Ok(Some(status)) => Some(status),
            Ok(None) | Err(_) => {
                let _ = child.kill();
                let _ = child.wait();
                let mut text = reader.join().unwrap_or_default();
                text.push_str(&format!(
                    "\nstopped: the case ran longer than sweep.timeout_s = {t} s"
                ));
                return (super::TIMED_OUT, text);
            }
        },
    };
    let text = reader.join().unwrap_or_default();
    (status.and_then(|s| s.code()).unwrap_or(-1), text)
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

/// The cases of `plan` without a record in `out` (not run yet, or interrupted), in plan order.
pub fn pending<'p>(plan: &'p Plan, out: &Path) -> Vec<&'p Case> {
    plan.cases
        .iter()
        .filter(|c| read_record(out, &c.id).is_none())
        .collect()
}

/// Counts reported while a sweep runs.
pub trait SweepProgress: Sync {
    fn case_done(&self, case: &Case, record: &Record);
    /// Checked before each case starts: `true` stops starting new ones.
    fn stop(&self) -> bool {
        false
    }
}

/// Run the cases `todo` (usually [`pending`]) with `jobs` at a time, each child process with
/// `threads` assembly threads; returns how many ran.
pub fn run_cases(
    exe: &Path,
    plan: &Plan,
    todo: &[&Case],
    out: &Path,
    jobs: usize,
    threads: usize,
    progress: &dyn SweepProgress,
) -> std::io::Result<usize> {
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
