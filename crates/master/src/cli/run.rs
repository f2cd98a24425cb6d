//! `bubble-cosim run`: one scene, its FMUs (or in-process models), every output file.

use super::signals::{self, signal_name, Interrupt, Second};
use super::{load, Failure};
use anyhow::Context;
use master::coupling::{self, Row};
use master::plan::Plan;
use master::run_dir::{self, RunDir};
use master::system::{self, Backend};
use std::io::IsTerminal;
use std::path::PathBuf;
use std::time::Instant;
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
    plan: &Plan,
    in_process: bool,
    fmus: Option<PathBuf>,
    dir: &RunDir,
    fmi_version: fmi2_slave::description::FmiVersion,
) -> Result<(Backend, &'static str), Failure> {
    let into = dir.path().join("fmus");
    match fmus {
        _ if in_process => Ok((Backend::InProcess, "in-process")),
        Some(d) => {
            let inside_old = std::fs::canonicalize(&d)
                .map(|a| a.starts_with(dir.out()))
                .unwrap_or(false);
            if !inside_old {
                return Ok((Backend::Fmu(d), "fmu"));
            }
            std::fs::create_dir_all(&into)
                .with_context(|| format!("creating {}", into.display()))?;
            for p in master::pack::plan(plan) {
                let file = format!("{}.fmu", p.model_identifier);
                std::fs::copy(d.join(&file), into.join(&file))
                    .with_context(|| format!("copying {}", d.join(&file).display()))?;
            }
            Ok((Backend::Fmu(into), "fmu"))
        }
        None => {
            eprintln!(
                "packing the FMUs of {} into {}",
                plan.scene.case.name,
                dir.out().join("fmus").display()
            );
            if let Some(why) = master::pack::pack(plan, &into, fmi_version)?.no_ssp {
                eprintln!("note: {why}");
            }
            Ok((Backend::Fmu(into), "fmu"))
        }
    }
}

/// How `bubble-cosim run` runs a scene (its flags).
pub(crate) struct RunOptions {
    pub out: Option<PathBuf>,
    pub in_process: bool,
    pub fmus: Option<PathBuf>,
    pub no_plots: bool,
    pub vtk: bool,
    pub estimate_error: bool,
    /// The FMI version of the FMUs the run packs.
    pub fmi_version: fmi2_slave::description::FmiVersion,
}

pub(crate) fn run(
    scene_path: &std::path::Path,
    set: &[String],
    opts: RunOptions,
) -> Result<(), Failure> {
    let RunOptions {
        out,
        in_process,
        fmus,
        no_plots,
        vtk,
        estimate_error,
        fmi_version,
    } = opts;
    let plan = load(scene_path, set)?;
    let scene = &plan.scene;
    if estimate_error {
        master::error_estimate::check_levels(scene).map_err(Failure::Scene)?;
    }
    let out = match out {
        Some(o) => o,
        None => run_dir::default_out(&scene.case.name)
            .map_err(|e| Failure::Scene(format!("case.name: {e}")))?,
    };
    if let Some(d) = &fmus {
        master::pack::check_packed(&plan, d).map_err(Failure::Scene)?;
    }
    let interrupt =
        Interrupt::install(Second::Exit).context("installing the SIGINT / SIGTERM handlers")?;
    let dir = RunDir::create(&out, "bubble-cosim run", signals::out_wait())?;
    let order = plan.scheme;
    let (backend, label) = backend_for(&plan, in_process, fmus, &dir, fmi_version)?;
    let mut sys = system::build(&plan, &backend).map_err(super::participant_failure)?;
    let interpolation_warning = system::interpolation_warning(scene, &sys);
    let t_end = scene.time.t_end;
    let start = Instant::now();
    coupling::initialise(&mut sys, t_end).map_err(|e| Failure::Run(e.into()))?;
    let vtk = if vtk || scene.output.vtk {
        Some(master::vtk::VtkSeries::new(
            &dir.path().join("vtk"),
            &plan,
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
        stress: master::loads::StressPeaks::new(&plan, &sys)?,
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
    summary.warnings = master::output::step_limit_warnings(scene, &res);
    summary
        .warnings
        .extend(master::output::coupling_warnings(scene, &res));
    summary
        .warnings
        .extend(master::output::energy_check_warnings(scene, &res));
    summary.warnings.extend(interpolation_warning);
    for w in &summary.warnings {
        eprintln!("warning: {w}");
    }
    // the run's own exit status: what it ends with below, before the estimate's levels
    let own_status = match &res.end {
        coupling::EndReason::Discarded { .. }
        | coupling::EndReason::Unstable { .. }
        | coupling::EndReason::Diverged { .. } => 3,
        coupling::EndReason::Interrupted { .. } => 128 + interrupt.received().unwrap_or(2),
        _ => 0,
    };
    let mut estimate_interrupted = None;
    if estimate_error && own_status != 0 {
        let w = format!(
            "no error estimate: the run itself ends with exit status {own_status} ({}), so its coarse levels were not run",
            summary.end_reason
        );
        eprintln!("warning: {w}");
        summary.warnings.push(w);
    } else if estimate_error {
        let report = estimate(
            scene_path,
            set,
            scene,
            in_process,
            &summary,
            &staging.join("error_estimate"),
            &interrupt,
        )?;
        if let Some(sig) = interrupt.received() {
            let w = format!(
                "the error estimate was interrupted (signal {sig}) after {} of its 3 levels: no estimates; the run's own outputs are complete",
                report.levels.len()
            );
            eprintln!("warning: {w}");
            summary.warnings.push(w);
            estimate_interrupted = Some(sig);
        }
        let est = |name: &str| {
            report
                .estimates
                .iter()
                .find(|(n, _)| n == name)
                .and_then(|(_, e)| e.map(|e| e.error))
        };
        summary.collapse_time_error_estimate = est("collapse_time");
        summary.collapse_height_error_estimate = est("collapse_height");
        summary.r_eq_max_error_estimate = est("r_eq_max");
        summary.r_eq_min_error_estimate = est("r_eq_min");
        summary.first_minimum_time_error_estimate = est("first_minimum_time");
        summary.first_minimum_radius_error_estimate = est("first_minimum_radius");
        summary.error_estimate = Some(report);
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
    say!(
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
    say!(
        "wrote {}/summary.json, history.csv, profiles.csv{loads}{plots}",
        out.display()
    );
    if let Some(sig) = estimate_interrupted {
        return Err(Failure::Interrupted(sig));
    }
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

/// `--estimate-error`: the two coarse levels of [`master::error_estimate`] as child runs of this
/// executable into `dir/level1`, `dir/level2` (same backend; FMUs packed for each level's scene),
/// and the report over the three levels. A coarse level that fails is recorded with its exit
/// code: the figures it lacks get no estimate.
fn estimate(
    scene_path: &std::path::Path,
    set: &[String],
    scene: &scene::Scene,
    in_process: bool,
    summary: &master::output::Summary,
    dir: &std::path::Path,
    interrupt: &Interrupt,
) -> Result<master::error_estimate::Report, Failure> {
    use master::error_estimate::{figures, level_overrides, Level};
    let own = serde_json::to_value(summary).expect("summary serialises");
    let mut levels = vec![Level {
        bubble_panels: scene.bubble.panels,
        overrides: Vec::new(),
        end_reason: summary.end_reason.clone(),
        // the estimate runs only after a run that ended cleanly (see `run`)
        exit_code: 0,
        wall_time_s: summary.wall_time_s,
        values: figures(&own),
    }];
    let exe = std::env::current_exe().context("locating bubble-cosim")?;
    for k in 1..=2 {
        if interrupt.received().is_some() {
            break;
        }
        let (extra, nb) = level_overrides(scene, k);
        let out = dir.join(format!("level{k}"));
        eprintln!(
            "error estimate: level {k} ({nb} bubble panels, {}) into {}",
            extra[1..].join(" "),
            out.display()
        );
        let mut cmd = std::process::Command::new(&exe);
        // the control pipe of a sweep's case: the level ends (and clears its folder) as soon
        // as this process ends, however it ends
        cmd.env(signals::SWEEP_CASE_VAR, "1")
            .stdin(std::process::Stdio::piped())
            .arg("run")
            .arg(scene_path)
            .arg("--no-plots")
            .arg("--out")
            .arg(&out);
        if in_process {
            cmd.arg("--in-process");
        }
        for s in set.iter().chain(&extra) {
            cmd.arg("--set").arg(s);
        }
        let status = cmd
            .stdout(std::process::Stdio::null())
            .spawn()
            .and_then(|mut child| {
                // held open until the level ends; a signal to this process alone (not to its
                // process group, as a terminal's Ctrl-C) is passed on through it
                let mut control = child.stdin.take();
                let mut passed_on = false;
                loop {
                    if let Some(st) = child.try_wait()? {
                        drop(control);
                        break Ok(st);
                    }
                    if !passed_on && interrupt.received().is_some() {
                        // "stop like SIGTERM"; the pipe stays open so the level writes its outputs
                        if let Some(c) = control.as_mut() {
                            let _ = std::io::Write::write_all(c, b"T");
                        }
                        passed_on = true;
                    }
                    std::thread::sleep(std::time::Duration::from_millis(20));
                }
            })
            .context("starting a coarse level of the error estimate")?;
        // a level killed by a signal is recorded as the shell does: 128 + the signal
        let exit_code = status.code().unwrap_or_else(|| {
            128 + std::os::unix::process::ExitStatusExt::signal(&status).unwrap_or(0)
        });
        let sj: serde_json::Value = std::fs::read(out.join("summary.json"))
            .ok()
            .and_then(|b| serde_json::from_slice(&b).ok())
            .unwrap_or(serde_json::Value::Null);
        levels.push(Level {
            bubble_panels: nb,
            overrides: extra,
            end_reason: sj
                .get("end_reason")
                .and_then(|v| v.as_str())
                .unwrap_or("no summary")
                .to_string(),
            exit_code,
            wall_time_s: sj
                .get("wall_time_s")
                .and_then(|v| v.as_f64())
                .unwrap_or(0.0),
            values: figures(&sj),
        });
    }
    let report = master::error_estimate::Report::new(levels);
    for (i, (name, e)) in report.estimates.iter().enumerate() {
        match e {
            Some(e) => eprintln!(
                "error estimate: {name} +- {:.2e}{}",
                e.error,
                e.order
                    .map(|p| format!(" (observed order {p:.2})"))
                    .unwrap_or_else(|| " (no observed order: the larger difference)".into())
            ),
            None => eprintln!("error estimate: {name}: none ({})", report.why_none(i)),
        }
    }
    Ok(report)
}
