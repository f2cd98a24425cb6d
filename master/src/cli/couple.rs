//! `bubble-cosim couple`: any two FMUs by a pair file.

use super::Failure;
use anyhow::Context;
use master::run_dir::{self, RunDir};
use master::scheme::Scheme;
use std::path::PathBuf;
use std::time::Instant;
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
    let dir = RunDir::create(&out)?;
    let start = Instant::now();
    let res = master::pair::run_file(&cfg).map_err(super::participant_failure)?;
    let wall = start.elapsed().as_secs_f64();
    master::output::write_atomic(&dir.path().join("history.csv"), res.to_csv().as_bytes())
        .context("writing history.csv")?;
    let scheme = Scheme::from_coupling(&cfg.coupling);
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
    if let Some(m) = res.stopped {
        return Err(Failure::NotConverged(m));
    }
    Ok(())
}
