//! `bubble-cosim`: run, pack and check scenes (ARCHITECTURE.md section 5).
#![forbid(unsafe_code)]

use anyhow::Context;
use clap::{Parser, Subcommand};
use master::coupling::{self, Row};
use master::scheme::Scheme;
use master::system::{self, Backend};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::process::ExitCode;
use std::time::Instant;

#[derive(Parser)]
#[command(
    name = "bubble-cosim",
    version,
    about = "Coupled BEM bubble / FE structure co-simulation with FMI 2.0 FMUs"
)]
struct Cli {
    #[command(subcommand)]
    cmd: Cmd,
}

#[derive(Subcommand)]
enum Cmd {
    /// Run a scene: pack its FMUs, couple them, write summary.json, history.csv, profiles.csv and plots.
    Run {
        scene: PathBuf,
        /// Override any scene key: --set bubble.z0=2.0 (repeatable).
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Output folder (default `out/<case name>`).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Link the models in-process instead of loading the packed FMUs (same results to round-off).
        #[arg(long)]
        in_process: bool,
        /// Use FMUs already packed in this folder instead of packing them.
        #[arg(long, value_name = "DIR", conflicts_with = "in_process")]
        fmus: Option<PathBuf>,
        /// No plots.
        #[arg(long)]
        no_plots: bool,
    },
    /// Write the scene's FMUs (and an SSP file of the coupled system) into a folder.
    Pack {
        scene: PathBuf,
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        #[arg(long)]
        out: PathBuf,
    },
    /// Couple any two FMUs by a pair file (coupling-scheme experiments): write history.csv and
    /// summary.json.
    Couple {
        pair: PathBuf,
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
        /// Output folder (default `out/<pair name>`).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Resolve the pair file's relative FMU paths in this folder instead of the file's own.
        #[arg(long, value_name = "DIR")]
        fmus: Option<PathBuf>,
    },
    /// Validate a scene and print what a run would instantiate.
    Check {
        scene: PathBuf,
        #[arg(long = "set", value_name = "KEY=VALUE")]
        set: Vec<String>,
    },
    /// Write the FMI Cross-Check layout of our FMUs into `OUT/fmus/2.0/cs/linux64/bubble-cosim/VERSION/`.
    CrosscheckLayout { out: PathBuf },
}

/// Errors with the exit status of the user-facing contract: 2 for a bad scene, 3 for a run that
/// stopped before its end (a participant discarded a step: the outputs hold the last valid state,
/// with projected collapse values), 1 for anything else.
enum Failure {
    Scene(String),
    NotConverged(String),
    Run(anyhow::Error),
}

impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Self {
        Failure::Run(e)
    }
}

/// Parse and validate a scene: its own checks and the numerics' rules of the participants it
/// instantiates ([`system::check`]), before anything is written.
fn load(scene: &std::path::Path, set: &[String]) -> Result<scene::Scene, Failure> {
    scene::load_checked(scene, set, &system::check).map_err(|e| Failure::Scene(e.to_string()))
}

struct Bar {
    bar: Option<indicatif::ProgressBar>,
    t_end: f64,
    start: Instant,
    steps: u64,
}

impl coupling::Progress for Bar {
    fn step(&mut self, row: &Row) {
        self.steps += 1;
        if let Some(b) = &self.bar {
            if self.steps.is_multiple_of(10) || row.t >= self.t_end {
                let rate = self.steps as f64 / self.start.elapsed().as_secs_f64().max(1e-9);
                let vol = row.fluid_value(fluid::fmu::FluidOutput::Volume);
                b.set_position((row.t / self.t_end * 1000.0) as u64);
                b.set_message(format!(
                    "t = {:.4}  dt = {:.2e}  V = {:.4}  {:.0} steps/s",
                    row.t, row.dt, vol, rate
                ));
            }
        }
    }
}

fn run(
    scene_path: &std::path::Path,
    set: &[String],
    out: Option<PathBuf>,
    in_process: bool,
    fmus: Option<PathBuf>,
    no_plots: bool,
) -> Result<(), Failure> {
    let scene = load(scene_path, set)?;
    let out = out.unwrap_or_else(|| PathBuf::from("out").join(&scene.case.name));
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let order = Scheme::from_coupling(&scene.coupling);
    let (backend, label) = if in_process {
        (Backend::InProcess, "in-process")
    } else if let Some(d) = fmus {
        (Backend::Fmu(d), "fmu")
    } else {
        let dir = out.join("fmus");
        eprintln!(
            "packing the FMUs of {} into {}",
            scene.case.name,
            dir.display()
        );
        master::pack::pack(&scene, &dir)?;
        (Backend::Fmu(dir), "fmu")
    };
    let mut sys = system::build(&scene, &backend).map_err(|e| Failure::Run(e.into()))?;
    let t_end = scene.time.t_end;
    let start = Instant::now();
    coupling::initialise(&mut sys, t_end).map_err(|e| Failure::Run(e.into()))?;
    let bar = if std::io::stderr().is_terminal() {
        let b = indicatif::ProgressBar::new(1000);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:30} {msg}").expect("valid template"),
        );
        Some(b)
    } else {
        None
    };
    let mut progress = Bar {
        bar,
        t_end,
        start,
        steps: 0,
    };
    let res = coupling::run(
        &mut sys,
        order,
        t_end,
        scene.time.max_steps,
        &scene.output.profile_times,
        &mut progress,
    )
    .map_err(|e| Failure::Run(e.into()))?;
    let wall = start.elapsed().as_secs_f64();
    if let Some(b) = &progress.bar {
        b.finish_and_clear();
    }
    master::output::write_history(&out.join("history.csv"), &res).context("writing history.csv")?;
    master::output::write_profiles(&out.join("profiles.csv"), &res)
        .context("writing profiles.csv")?;
    let summary =
        master::output::Summary::from_run(&scene.case.name, label, &order.name(), &res, wall);
    summary
        .write(&out.join("summary.json"))
        .context("writing summary.json")?;
    if scene.output.plots && !no_plots {
        let (_, problems) =
            master::plot::write_all(&out, &scene.case.name, &res, &sys.interface_outline);
        for p in problems {
            eprintln!("warning: plot not written: {p}");
        }
    }
    println!(
        "{}: {} after {} steps ({:.2} s, {:.0} steps/s); collapse time {}, height {}, jet {}; R_eq max {:.5} at t = {:.5}, min {:.5} at t = {:.5}",
        scene.case.name,
        summary.end_reason,
        summary.steps,
        wall,
        summary.steps_per_second,
        summary.collapse_time.map(|x| format!("{x:.5}")).unwrap_or_else(|| "-".into()),
        summary.collapse_height.map(|x| format!("{x:.5}")).unwrap_or_else(|| "-".into()),
        summary.jet_direction,
        summary.r_eq_max,
        summary.t_r_eq_max,
        summary.r_eq_min,
        summary.t_r_eq_min,
    );
    println!(
        "wrote {}/summary.json, history.csv, profiles.csv and plots",
        out.display()
    );
    if let coupling::EndReason::Discarded { .. }
    | coupling::EndReason::Unstable { .. }
    | coupling::EndReason::Diverged { .. } = res.end
    {
        return Err(Failure::NotConverged(res.end.describe()));
    }
    Ok(())
}

fn couple(
    path: &std::path::Path,
    set: &[String],
    out: Option<PathBuf>,
    fmus: Option<PathBuf>,
) -> Result<(), Failure> {
    let cfg = master::pair::PairConfig::load(path, set, fmus.as_deref()).map_err(Failure::Scene)?;
    let out = out.unwrap_or_else(|| PathBuf::from("out").join(&cfg.name));
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let start = Instant::now();
    let res = master::pair::run_file(&cfg).map_err(|e| Failure::Run(e.into()))?;
    let wall = start.elapsed().as_secs_f64();
    std::fs::write(out.join("history.csv"), res.to_csv()).context("writing history.csv")?;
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
    std::fs::write(
        out.join("summary.json"),
        serde_json::to_string_pretty(&summary).expect("json"),
    )
    .context("writing summary.json")?;
    println!(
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

fn main() -> ExitCode {
    // FMU and model messages arrive through the `log` crate: warnings and errors to stderr.
    struct Stderr;
    impl log::Log for Stderr {
        fn enabled(&self, m: &log::Metadata) -> bool {
            m.level() <= log::Level::Warn
        }
        fn log(&self, r: &log::Record) {
            if self.enabled(r.metadata()) {
                eprintln!("{} [{}] {}", r.level(), r.target(), r.args());
            }
        }
        fn flush(&self) {}
    }
    static LOGGER: Stderr = Stderr;
    let _ = log::set_logger(&LOGGER).map(|()| log::set_max_level(log::LevelFilter::Warn));

    let cli = Cli::parse();
    let result = match cli.cmd {
        Cmd::Run {
            scene,
            set,
            out,
            in_process,
            fmus,
            no_plots,
        } => run(&scene, &set, out, in_process, fmus, no_plots),
        Cmd::Pack { scene, set, out } => load(&scene, &set).and_then(|s| {
            let files = master::pack::pack(&s, &out)?;
            for f in files {
                println!("{}", f.display());
            }
            Ok(())
        }),
        Cmd::Couple {
            pair,
            set,
            out,
            fmus,
        } => couple(&pair, &set, out, fmus),
        Cmd::Check { scene, set } => load(&scene, &set).map(|s| {
            println!("{}", s.summary());
        }),
        Cmd::CrosscheckLayout { out } => master::xcheck::write_layout(&out)
            .map(|dirs| dirs.iter().for_each(|d| println!("{}", d.display())))
            .map_err(Failure::Run),
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(Failure::Scene(m)) => {
            eprintln!("error: {m}");
            ExitCode::from(2)
        }
        Err(Failure::NotConverged(m)) => {
            eprintln!("not converged: {m}; the outputs hold the last valid state and the collapse values are projected");
            ExitCode::from(3)
        }
        Err(Failure::Run(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}
