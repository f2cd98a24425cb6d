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

/// A run ended in a way worth keeping (not interrupted, not killed, not refused; a case stopped
/// at its time bound is kept: it would take as long again): its record is written and the case is
/// not run again. A case refused with exit 2 is not kept: every case's scene was checked before
/// the sweep started, so a refusal is of its folder (held by a case process of an earlier sweep
/// that is still ending) or of a missing FMU library, both gone on the next run.
pub fn is_final(exit_code: i32) -> bool {
    matches!(exit_code, 0 | 1 | 3 | super::TIMED_OUT)
}

/// The exit code of a case killed because the sweep was interrupted twice (as a shell reports
/// SIGKILL): not kept, the case runs again on the next sweep.
pub const KILLED: i32 = 137;

/// The environment variable that makes `bubble-cosim run` a sweep's case: its stdin is the
/// sweep's control pipe (`T`: stop at the next step as SIGTERM does; end of file, the sweep is
/// gone: end at once, removing the staging folder and the unpacked FMUs), and it waits for its
/// output folder instead of refusing it at once.
pub const CASE_ENV: &str = "BUBBLE_COSIM_SWEEP_CASE";

/// The private temporary folder of case `id` (`TMPDIR` of its process, where its FMUs are
/// unpacked): removed when the case ends, however it ends.
pub fn case_tmpdir(out: &Path, id: &str) -> PathBuf {
    out.join("cases").join(format!("{id}.tmpdir"))
}

/// Run one case: `bubble-cosim run` as a child process into `out/cases/<id>/` (`out` resolved,
/// [`crate::run_dir::resolve_out`]), then its record. A case killed (at its time bound, or by a
/// second interrupt of the sweep) leaves nothing: its staging folder is cleared; the private
/// temporary folder goes after every case.
pub fn run_case(
    exe: &Path,
    plan: &Plan,
    case: &Case,
    out: &Path,
    threads: usize,
    progress: &dyn SweepProgress,
) -> Record {
    let dir = out.join("cases").join(&case.id);
    let tmpdir = case_tmpdir(out, &case.id);
    let _ = std::fs::remove_dir_all(&tmpdir);
    let start = std::time::Instant::now();
    let child = std::fs::create_dir_all(&tmpdir).and_then(|()| {
        Command::new(exe)
            .arg("run")
            .arg(&plan.scene)
            .args(&case.run_args)
            .arg("--out")
            .arg(&dir)
            .env("BUBBLE_COSIM_THREADS", threads.to_string())
            .env("TMPDIR", &tmpdir)
            .env(CASE_ENV, "1")
            .stdin(Stdio::piped())
            .stdout(Stdio::null())
            .stderr(Stdio::piped())
            .spawn()
    });
    let (exit_code, mut stderr, killed) = match child {
        Ok(child) => wait_case(child, plan.timeout_s, progress),
        Err(e) => (-1, format!("could not start {}: {e}", exe.display()), false),
    };
    if killed {
        if let Err(e) = crate::run_dir::remove_stale(&dir) {
            let m = format!("the killed case's staging folder stays: {e}");
            eprintln!("warning: case {}: {m}", case.id);
            stderr.push_str(&format!("\n{m}"));
        }
    }
    let _ = std::fs::remove_dir_all(&tmpdir);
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

/// Wait for a case's child: its exit code, its stderr, and whether it was killed. It is killed
/// (SIGKILL) after `timeout_s` (exit code [`super::TIMED_OUT`]) or when `progress` says so
/// ([`KILLED`]); asked through its control pipe to stop when `progress` stops the sweep. stderr
/// is drained by a thread meanwhile, so a talkative child never blocks on a full pipe.
fn wait_case(
    mut child: Child,
    timeout_s: Option<f64>,
    progress: &dyn SweepProgress,
) -> (i32, String, bool) {
    use std::io::Write;
    let mut control = child.stdin.take();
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
    let limit = timeout_s.and_then(|t| std::time::Duration::try_from_secs_f64(t).ok());
    let start = std::time::Instant::now();
    let mut asked = false;
    fn kill(child: &mut Child) {
        let _ = child.kill();
        let _ = child.wait();
    }
    let (code, note, killed) = loop {
        match child.try_wait() {
            Ok(Some(status)) => break (status.code().unwrap_or(-1), String::new(), false),
            Ok(None) => {}
            Err(e) => {
                kill(&mut child);
                break (-1, format!("\nwaiting for the case: {e}"), true);
            }
        }
        if progress.kill() {
            kill(&mut child);
            break (
                KILLED,
                "\nstopped: the sweep was interrupted a second time".into(),
                true,
            );
        }
        if limit.is_some_and(|l| start.elapsed() >= l) {
            kill(&mut child);
            let t = timeout_s.unwrap_or_default();
            break (
                super::TIMED_OUT,
                format!("\nstopped: the case ran longer than sweep.timeout_s = {t} s"),
                true,
            );
        }
        if !asked && progress.stop() {
            asked = true;
            if let Some(c) = control.as_mut() {
                let _ = c.write_all(b"T");
            }
        }
        std::thread::sleep(std::time::Duration::from_millis(10));
    };
    drop(control);
    let mut text = reader.join().unwrap_or_default();
    text.push_str(&note);
    (code, text, killed)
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
    /// Checked before each case starts and while cases run: `true` stops starting new ones and
    /// asks the running ones to stop at their next step.
    fn stop(&self) -> bool {
        false
    }
    /// Checked while cases run: `true` kills them (and clears their folders).
    fn kill(&self) -> bool {
        false
    }
}

/// Run the cases `todo` (usually [`pending`]) with `jobs` at a time, each child process with
/// `threads` assembly threads, into `out` (resolved, [`crate::run_dir::resolve_out`]); returns
/// how many ran.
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
                let rec = run_case(exe, plan, case, out, threads, progress);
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
