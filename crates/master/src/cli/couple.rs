//! `bubble-cosim couple`: any two FMUs by a pair file.

use super::signals::{self, signal_name, Interrupt, Second};
use super::Failure;
use anyhow::Context;
use master::run_dir::{self, RunDir};
use master::scheme::Scheme;
use std::io::Write;
use std::path::PathBuf;
use std::time::Instant;

/// history.csv of a pair run, a row per complete window handed to the operating system as it
/// comes (as a run's); the interrupt asked before each window.
struct Stream<'a> {
    path: PathBuf,
    file: Option<std::fs::File>,
    error: Option<std::io::Error>,
    interrupt: &'a Interrupt,
}

impl Stream<'_> {
    fn write(&mut self, columns: &[String], row: &[f64]) -> std::io::Result<()> {
        let f = match &mut self.file {
            Some(f) => f,
            None => {
                let mut f = std::fs::File::create(&self.path)?;
                f.write_all((columns.join(",") + "\n").as_bytes())?;
                self.file.insert(f)
            }
        };
        let line: Vec<String> = row.iter().map(|v| format!("{v:.12e}")).collect();
        f.write_all((line.join(",") + "\n").as_bytes())
    }
}

impl master::pair::PairObserver for Stream<'_> {
    fn row(&mut self, columns: &[String], row: &[f64]) {
        if self.error.is_none() {
            if let Err(e) = self.write(columns, row) {
                self.error = Some(e);
            }
        }
    }
    fn stop(&self) -> Option<String> {
        self.interrupt.received().map(signal_name)
    }
}

pub(crate) fn couple(
    path: &std::path::Path,
    set: &[String],
    out: Option<PathBuf>,
    fmus: Option<PathBuf>,
) -> Result<(), Failure> {
    let cfg = master::pair::PairConfig::load(path, set, fmus.as_deref()).map_err(Failure::Scene)?;
    let out = match out {
        Some(o) => o,
        None => {
            run_dir::default_out(&cfg.name).map_err(|e| Failure::Scene(format!("name: {e}")))?
        }
    };
    let interrupt =
        Interrupt::install(Second::Exit).context("installing the SIGINT / SIGTERM handlers")?;
    let dir = RunDir::create(&out, "bubble-cosim couple", signals::out_wait())?;
    let start = Instant::now();
    let mut stream = Stream {
        path: dir.path().join("history.csv"),
        file: None,
        error: None,
        interrupt: &interrupt,
    };
    // the FMUs (and their unpacked folders) are gone when this returns
    let res =
        master::pair::run_file_observed(&cfg, &mut stream).map_err(super::participant_failure)?;
    let wall = start.elapsed().as_secs_f64();
    if let Some(e) = stream.error.take() {
        return Err(Failure::Run(
            anyhow::Error::new(e).context("writing history.csv"),
        ));
    }
    if let Some(f) = stream.file.take() {
        f.sync_all().context("writing history.csv")?;
    }
    let scheme = Scheme::from_coupling(&cfg.coupling);
    let end_reason = match (&res.interrupted, &res.stopped) {
        (Some(_), _) => "interrupted".to_string(),
        (None, Some(m)) => m.clone(),
        (None, None) => "reached time.t_end".to_string(),
    };
    let summary = serde_json::json!({
        "pair": cfg.name,
        "coupling": scheme.name(),
        "dt": cfg.time.dt,
        "t_end": cfg.time.t_end,
        "windows": res.windows,
        "iterations_mean": res.mean_iterations(),
        "iterations_max": res.max_iterations,
        "iterations_total": res.total_iterations,
        "windows_not_converged": res.not_converged,
        "stopped": res.stopped,
        "end_reason": end_reason,
        "signal": res.interrupted,
        "wall_seconds": wall,
    });
    master::output::write_atomic(
        &dir.path().join("summary.json"),
        serde_json::to_string_pretty(&summary)
            .expect("json")
            .as_bytes(),
    )
    .context("writing summary.json")?;
    let out = dir.commit().map_err(|e| Failure::Run(e.into()))?;
    say!(
        "{}: {} windows, {:.2} iterations per window (max {}), {} not converged; {:.2} s; wrote {}/history.csv, summary.json",
        cfg.name,
        res.windows,
        res.mean_iterations(),
        res.max_iterations,
        res.not_converged,
        wall,
        out.display()
    );
    if let Some(sig) = &res.interrupted {
        eprintln!("interrupted by {sig}: the outputs hold every window before it");
        return Err(Failure::Interrupted(interrupt.received().unwrap_or(2)));
    }
    if let Some(m) = res.stopped {
        return Err(Failure::NotConverged(m));
    }
    Ok(())
}
