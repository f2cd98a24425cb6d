//! `bubble-cosim`: run, pack and check scenes (ARCHITECTURE.md section 5).
#![forbid(unsafe_code)]

use anyhow::Context;
use clap::{Parser, Subcommand};
use master::coupling::{self, Row};
use master::run_dir::{self, RunDir};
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
        /// Write the ParaView time series into OUT/vtk/ (as `output.vtk = true`).
        #[arg(long)]
        vtk: bool,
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
    /// Run a sweep file: every case (a base scene with --set overrides) validated first, then run
    /// in parallel child processes; writes sweep.csv and plots of each field against each axis.
    /// Cases already run (same effective scene) are not run again.
    Sweep {
        file: PathBuf,
        /// Output folder (default `out/<sweep name>`).
        #[arg(long)]
        out: Option<PathBuf>,
        /// Cases run at once (default: the number of cores); each gets cores / jobs assembly
        /// threads.
        #[arg(long)]
        jobs: Option<usize>,
        /// Print the validated plan (cases, ids, run arguments) as JSON and run nothing.
        #[arg(long, conflicts_with = "gather")]
        plan: bool,
        /// Only write sweep.csv and the plots from the cases run so far.
        #[arg(long)]
        gather: bool,
    },
    /// Draw OUTDIR/animation.gif (bubble profiles and the deformed structure over time) from
    /// the OUTDIR/frames.csv of a run with `output.animation = true`.
    Animate { dir: PathBuf },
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
    /// Stopped by this signal (SIGINT, SIGTERM): exit status 128 + signal, after writing.
    Interrupted(i32),
    Run(anyhow::Error),
}

/// An output folder that may not be used is the user's to change (exit 2); an I/O failure is not.
impl From<run_dir::RunDirError> for Failure {
    fn from(e: run_dir::RunDirError) -> Self {
        match e {
            run_dir::RunDirError::Io(_) => Failure::Run(e.into()),
            _ => Failure::Scene(e.to_string()),
        }
    }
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

/// SIGINT and SIGTERM: the first one asks the run to stop at the next step boundary (and write
/// everything up to there), a second one ends the process at once.
struct Interrupt {
    signal: std::sync::Arc<std::sync::atomic::AtomicUsize>,
}

impl Interrupt {
    fn install() -> std::io::Result<Interrupt> {
        use signal_hook::consts::{SIGINT, SIGTERM};
        use std::sync::atomic::AtomicBool;
        use std::sync::Arc;
        let signal = Arc::new(std::sync::atomic::AtomicUsize::new(0));
        let again = Arc::new(AtomicBool::new(false));
        for sig in [SIGINT, SIGTERM] {
            // Registered first, so it sees the flag of an earlier signal only.
            signal_hook::flag::register_conditional_shutdown(sig, 128 + sig, Arc::clone(&again))?;
            signal_hook::flag::register(sig, Arc::clone(&again))?;
            signal_hook::flag::register_usize(sig, Arc::clone(&signal), sig as usize)?;
        }
        Ok(Interrupt { signal })
    }

    /// The signal received, if any.
    fn received(&self) -> Option<i32> {
        match self.signal.load(std::sync::atomic::Ordering::Relaxed) {
            0 => None,
            s => Some(s as i32),
        }
    }
}

fn signal_name(sig: i32) -> String {
    match sig {
        signal_hook::consts::SIGINT => "SIGINT".into(),
        signal_hook::consts::SIGTERM => "SIGTERM".into(),
        s => format!("signal {s}"),
    }
}

/// What a run's loop reports to: the progress bar, history.csv streamed row by row, and the
/// interrupt flag it is asked about before every step.
struct Observer<'a> {
    bar: Option<indicatif::ProgressBar>,
    t_end: f64,
    start: Instant,
    steps: u64,
    history_path: PathBuf,
    history: Option<master::output::HistoryWriter>,
    history_error: Option<std::io::Error>,
    interrupt: &'a Interrupt,
    /// The VTK series (`output.vtk`) and its first error.
    vtk: Option<master::vtk::VtkSeries>,
    /// The animation's recorder (`output.animation`); its error goes to `vtk_error` too.
    frames: Option<master::animate::Recorder>,
    /// Peak von Mises stress per element (finite-element structures); its error too.
    stress: Option<master::loads::StressPeaks>,
    vtk_error: Option<anyhow::Error>,
}

impl Observer<'_> {
    fn keep(&mut self, r: std::io::Result<()>) {
        if let Err(e) = r {
            self.history = None;
            self.history_error.get_or_insert(e);
        }
    }
}

impl coupling::Progress for Observer<'_> {
    fn start(&mut self, initial: &Row) {
        match master::output::HistoryWriter::create(&self.history_path, initial) {
            Ok(w) => self.history = Some(w),
            Err(e) => self.keep(Err(e)),
        }
    }

    fn step(&mut self, row: &Row) {
        if let Some(w) = self.history.as_mut() {
            let r = w.append(row);
            self.keep(r);
        }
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

    fn interrupted(&self) -> Option<String> {
        self.interrupt.received().map(signal_name)
    }

    fn fields(&mut self, sys: &mut system::System, t: f64, output_time: bool) {
        if let Some(p) = self.stress.as_mut() {
            if let Err(e) = p.record(sys, t) {
                self.stress = None;
                self.vtk_error
                    .get_or_insert(anyhow::Error::new(e).context("reading the element stresses"));
            }
        }
        if let Some(a) = self.frames.as_mut() {
            if let Err(e) = a.record(sys, t) {
                self.frames = None;
                self.vtk_error
                    .get_or_insert(anyhow::Error::new(e).context("recording the animation"));
            }
        }
        if !output_time {
            return;
        }
        if let Some(v) = self.vtk.as_mut() {
            if let Err(e) = v.frame(sys, t) {
                self.vtk = None;
                self.vtk_error
                    .get_or_insert(e.context(format!("writing the VTK frame of t = {t}")));
            }
        }
    }
}

/// The FMUs of a run: packed into the run folder, or `--fmus DIR` (checked against the scene
/// first). FMUs inside the output folder that the run replaces are copied into the new one.
fn backend_for(
    scene: &scene::Scene,
    in_process: bool,
    fmus: Option<PathBuf>,
    dir: &RunDir,
) -> Result<(Backend, &'static str), Failure> {
    let into = dir.path().join("fmus");
    match fmus {
        _ if in_process => Ok((Backend::InProcess, "in-process")),
        Some(d) => {
            let inside_old = std::path::absolute(&d)
                .map(|a| a.starts_with(dir.out()))
                .unwrap_or(false);
            if !inside_old {
                return Ok((Backend::Fmu(d), "fmu"));
            }
            std::fs::create_dir_all(&into)
                .with_context(|| format!("creating {}", into.display()))?;
            for p in master::pack::plan(scene).map_err(|e| Failure::Run(e.into()))? {
                let file = format!("{}.fmu", p.model_identifier);
                std::fs::copy(d.join(&file), into.join(&file))
                    .with_context(|| format!("copying {}", d.join(&file).display()))?;
            }
            Ok((Backend::Fmu(into), "fmu"))
        }
        None => {
            eprintln!(
                "packing the FMUs of {} into {}",
                scene.case.name,
                dir.out().join("fmus").display()
            );
            master::pack::pack(scene, &into)?;
            Ok((Backend::Fmu(into), "fmu"))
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
    vtk: bool,
) -> Result<(), Failure> {
    let scene = load(scene_path, set)?;
    let out = match out {
        Some(o) => o,
        None => run_dir::default_out(&scene.case.name)
            .map_err(|e| Failure::Scene(format!("case.name: {e}")))?,
    };
    if let Some(d) = &fmus {
        let unchecked = master::pack::check_packed(&scene, d).map_err(Failure::Scene)?;
        for u in unchecked {
            eprintln!("warning: {u} carries no scene: it cannot be checked against this one");
        }
    }
    let interrupt = Interrupt::install().context("installing the SIGINT / SIGTERM handlers")?;
    let dir = RunDir::create(&out)?;
    let order = Scheme::from_coupling(&scene.coupling);
    let (backend, label) = backend_for(&scene, in_process, fmus, &dir)?;
    let mut sys = system::build(&scene, &backend).map_err(|e| Failure::Run(e.into()))?;
    let t_end = scene.time.t_end;
    let start = Instant::now();
    coupling::initialise(&mut sys, t_end).map_err(|e| Failure::Run(e.into()))?;
    let vtk = if vtk || scene.output.vtk {
        Some(master::vtk::VtkSeries::new(
            &dir.path().join("vtk"),
            &scene,
            &mut sys,
        )?)
    } else {
        None
    };
    let bar = if std::io::stderr().is_terminal() {
        let b = indicatif::ProgressBar::new(1000);
        b.set_style(
            indicatif::ProgressStyle::with_template("{bar:30} {msg}").expect("valid template"),
        );
        Some(b)
    } else {
        None
    };
    let mut observer = Observer {
        bar,
        t_end,
        start,
        steps: 0,
        history_path: dir.path().join("history.csv"),
        history: None,
        history_error: None,
        interrupt: &interrupt,
        vtk,
        frames: scene
            .output
            .animation
            .then(|| master::animate::Recorder::new(&sys)),
        stress: master::loads::StressPeaks::new(&scene, &sys)?,
        vtk_error: None,
    };
    let res = coupling::run(
        &mut sys,
        order,
        t_end,
        scene.time.max_steps,
        &scene.output.profile_times,
        &mut observer,
    )
    .map_err(|e| Failure::Run(e.into()))?;
    let wall = start.elapsed().as_secs_f64();
    if let Some(b) = &observer.bar {
        b.finish_and_clear();
    }
    if let Some(e) = observer.history_error.take() {
        return Err(Failure::Run(
            anyhow::Error::new(e).context("writing history.csv"),
        ));
    }
    if let Some(w) = observer.history.take() {
        w.finish().context("writing history.csv")?;
    }
    if let Some(e) = observer.vtk_error.take() {
        return Err(Failure::Run(e));
    }
    if let Some(v) = observer.vtk.take() {
        v.finish().context("writing the VTK collections")?;
    }
    if let Some(p) = observer.stress.take() {
        p.write_csv(&dir.path().join("element_stress.csv"))
            .context("writing element_stress.csv")?;
    }
    if let Some(a) = observer.frames.take() {
        let frames = a.finish();
        master::animate::write_frames(&dir.path().join("frames.csv"), &frames)
            .context("writing frames.csv")?;
        let scale =
            master::animate::render(&dir.path().join("animation.gif"), &scene.case.name, &frames)
                .map_err(|e| anyhow::anyhow!("writing animation.gif: {e}"))?;
        eprintln!(
            "animation.gif: {} frames, structure displacement scaled by {scale:.4e}",
            frames.len()
        );
    }
    let staging = dir.path();
    master::output::write_profiles(&staging.join("profiles.csv"), &res)
        .context("writing profiles.csv")?;
    let mut summary =
        master::output::Summary::from_run(&scene.case.name, label, &order.name(), &res, wall);
    summary.warnings = master::output::step_limit_warnings(&scene, &res);
    for w in &summary.warnings {
        eprintln!("warning: {w}");
    }
    summary
        .write(&staging.join("summary.json"))
        .context("writing summary.json")?;
    let want_plots = scene.output.plots && !no_plots;
    if want_plots {
        let (_, problems) =
            master::plot::write_all(staging, &scene.case.name, &res, &sys.interface_outline);
        for p in problems {
            eprintln!("warning: plot not written: {p}");
        }
    }
    let (loads, problem) =
        master::loads::write_all(staging, &scene.case.name, &res, &mut sys, want_plots)?;
    if let Some(p) = problem {
        eprintln!("warning: plot not written: {p}");
    }
    drop(sys); // the FMU instances and their unpacked folders go before the folder moves
    let out = dir.commit().map_err(|e| Failure::Run(e.into()))?;
    println!(
        "{}: {} after {} steps ({:.2} s, {:.0} steps/s); collapse time {}, height {}, jet {} at speed {}; R_eq max {:.5} at t = {:.5}, min {:.5} at t = {:.5}",
        scene.case.name,
        summary.end_reason,
        summary.steps,
        wall,
        summary.steps_per_second,
        summary.collapse_time.map(|x| format!("{x:.5}")).unwrap_or_else(|| "-".into()),
        summary.collapse_height.map(|x| format!("{x:.5}")).unwrap_or_else(|| "-".into()),
        summary.jet_direction,
        summary.jet_speed.map(|x| format!("{x:.4}")).unwrap_or_else(|| "-".into()),
        summary.r_eq_max,
        summary.t_r_eq_max,
        summary.r_eq_min,
        summary.t_r_eq_min,
    );
    let plots = if want_plots { " and plots" } else { "" };
    let loads = if loads.is_empty() {
        ""
    } else {
        ", interface_loads.csv, element_stress.csv"
    };
    println!(
        "wrote {}/summary.json, history.csv, profiles.csv{loads}{plots}",
        out.display()
    );
    match &res.end {
        coupling::EndReason::Discarded { .. }
        | coupling::EndReason::Unstable { .. }
        | coupling::EndReason::Diverged { .. } => Err(Failure::NotConverged(res.end.describe())),
        coupling::EndReason::Interrupted { at, signal } => {
            eprintln!("interrupted by {signal} at t = {at}: the outputs hold every step before it");
            Err(Failure::Interrupted(interrupt.received().unwrap_or(2)))
        }
        _ => Ok(()),
    }
}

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
}

fn sweep(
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
        println!(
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
    std::fs::create_dir_all(&out).with_context(|| format!("creating {}", out.display()))?;
    let mut interrupted = None;
    if !gather_only {
        let cores = std::thread::available_parallelism().map_or(1, |n| n.get());
        let jobs = jobs.unwrap_or(cores).max(1);
        let threads = (cores / jobs).max(1);
        let interrupt = Interrupt::install().context("installing the SIGINT / SIGTERM handlers")?;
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
    }
    let gathered = sweep::gather(&plan, &out).context("writing sweep.csv")?;
    for p in gathered.problems {
        eprintln!("warning: plot not written: {p}");
    }
    println!(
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

fn couple(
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
    let res = master::pair::run_file(&cfg).map_err(|e| Failure::Run(e.into()))?;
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
    static LOGGER: master::fmu::CapturingLogger<Stderr> =
        master::fmu::CapturingLogger { inner: Stderr };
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
            vtk,
        } => run(&scene, &set, out, in_process, fmus, no_plots, vtk),
        Cmd::Animate { dir } => match master::animate::animate_dir(&dir) {
            Ok((n, scale)) => {
                println!(
                    "wrote {}: {n} frames, structure displacement scaled by {scale:.4e}",
                    dir.join("animation.gif").display()
                );
                Ok(())
            }
            Err(e) => Err(Failure::Scene(e)),
        },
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
        Cmd::Sweep {
            file,
            out,
            jobs,
            plan,
            gather,
        } => sweep(&file, out, jobs, plan, gather),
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
        Err(Failure::Interrupted(sig)) => ExitCode::from((128 + sig) as u8),
        Err(Failure::Run(e)) => {
            eprintln!("error: {e:#}");
            ExitCode::from(1)
        }
    }
}
