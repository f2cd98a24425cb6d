//! `bubble-cosim sweep`: the plan, the child runs and the gathered table.

use super::signals::{signal_name, Interrupt, Second};
use super::Failure;
use anyhow::Context;
use master::run_dir;
use master::system;
use std::io::IsTerminal;
use std::path::PathBuf;
/// The sweep's progress bar (or a line per case without a terminal) and the interrupt flag.
struct SweepBar<'a> {
    bar: Option<indicatif::ProgressBar>,
    total: usize,
    done: std::sync::atomic::AtomicUsize,
    failed: std::sync::atomic::AtomicUsize,
    interrupt: &'a Interrupt,
}

impl master::sweep::SweepProgress for SweepBar<'_> {
    fn case_done(&self, case: &master::sweep::Case, rec: &master::sweep::Record) {
        use std::sync::atomic::Ordering::Relaxed;
        let d = self.done.fetch_add(1, Relaxed) + 1;
        let f = if rec.exit_code != 0 {
            self.failed.fetch_add(1, Relaxed) + 1
        } else {
            self.failed.load(Relaxed)
        };
        let axes: Vec<String> = case.axes.iter().map(|(k, v)| format!("{k}={v}")).collect();
        let line = format!(
            "case {} [{}] exit {} in {:.1} s",
            case.id,
            axes.join(" "),
            rec.exit_code,
            rec.wall_s
        );
        match &self.bar {
            Some(b) => {
                b.set_position(d as u64);
                b.set_message(format!("{d}/{} done, {f} not exit 0", self.total));
                b.println(line);
            }
            None => eprintln!("[{d}/{}] {line}", self.total),
        }
    }
    fn stop(&self) -> bool {
        self.interrupt.received().is_some()
    }
    fn kill(&self) -> bool {
        self.interrupt.hard()
    }
}

pub(crate) fn sweep(
    file: &std::path::Path,
    out: Option<PathBuf>,
    jobs: Option<usize>,
    plan_only: bool,
    gather_only: bool,
) -> Result<(), Failure> {
    use master::sweep;
    let sf = sweep::load(file).map_err(Failure::Scene)?;
    let plan = sweep::plan(file, &sf, &system::check).map_err(Failure::Scene)?;
    if plan_only {
        say!(
            "{}",
            serde_json::to_string_pretty(&plan).expect("plan serialises")
        );
        return Ok(());
    }
    let out = match out {
        Some(o) => o,
        None => run_dir::default_out(&plan.name)
            .map_err(|e| Failure::Scene(format!("sweep.name: {e}")))?,
    };
    let mut dir = run_dir::SweepDir::open(&out)?;
    let out = dir.path().to_owned();
    let mut interrupted = None;
    if !gather_only {
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        let jobs = jobs.unwrap_or(cores).max(1);
        let threads = (cores / jobs).max(1);
        let interrupt =
            Interrupt::install(Second::Flag).context("installing the SIGINT / SIGTERM handlers")?;
        let todo = sweep::pending(&plan, &out);
        eprintln!(
            "{}: {} cases, {} already run, {} to run with {jobs} jobs ({threads} assembly threads each) into {}",
            plan.name,
            plan.cases.len(),
            plan.cases.len() - todo.len(),
            todo.len(),
            out.display()
        );
        let bar = std::io::stderr().is_terminal().then(|| {
            let b = indicatif::ProgressBar::new(todo.len() as u64);
            b.set_style(
                indicatif::ProgressStyle::with_template("{bar:30} {pos}/{len} {msg} (eta {eta})")
                    .expect("valid template"),
            );
            b
        });
        let progress = SweepBar {
            bar,
            total: todo.len(),
            done: Default::default(),
            failed: Default::default(),
            interrupt: &interrupt,
        };
        let exe = std::env::current_exe().context("locating bubble-cosim")?;
        sweep::run_cases(&exe, &plan, &todo, &out, jobs, threads, &progress)
            .context("writing a case record")?;
        if let Some(b) = &progress.bar {
            b.finish_and_clear();
        }
        interrupted = interrupt.received();
        if interrupt.hard() {
            // a second signal: the cases are killed and cleared, the table is not written
            eprintln!(
                "interrupted twice: the running cases were stopped; run the same command again to resume"
            );
            return Err(Failure::Interrupted(interrupted.unwrap_or(15)));
        }
    }
    let gathered = sweep::gather(&plan, &out);
    dir.record()?;
    let gathered = gathered.context("writing sweep.csv")?;
    for p in gathered.problems {
        eprintln!("warning: plot not written: {p}");
    }
    say!(
        "{}: wrote {}/sweep.csv ({} cases, {} not run yet) and plots",
        plan.name,
        out.display(),
        plan.cases.len(),
        gathered.missing
    );
    match interrupted {
        Some(sig) => {
            eprintln!(
                "interrupted by {}: run the same command again to resume",
                signal_name(sig)
            );
            Err(Failure::Interrupted(sig))
        }
        None => Ok(()),
    }
}
