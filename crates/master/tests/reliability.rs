//! Reliability of `bubble-cosim run` (docs/RELIABILITY.md): outputs stay inside the chosen
//! folder, a run replaces its folder only when it is complete, history.csv survives a kill,
//! SIGINT / SIGTERM stop at a step boundary with everything written, `--fmus` refuses FMUs
//! packed for another scene, and a discard through the FMUs carries the FMU's reason.

mod common;
use common::{
    cli, cosim, cosim_command, fresh_dir, root, run, send_signal, spawn_cosim, stderr, summary, Cli,
};
use std::path::{Path, PathBuf};
use std::process::Child;
use std::time::{Duration, Instant};

/// Run with a private temporary folder (where the FMUs are unpacked), to check it is emptied.
fn cosim_tmp(args: &[&str], tmpdir: &Path) -> std::process::Output {
    common::cosim_command()
        .current_dir(root())
        .env("TMPDIR", tmpdir)
        .args(args)
        .output()
        .expect("run bubble-cosim")
}

fn empty(dir: &Path) -> bool {
    std::fs::read_dir(dir).unwrap().next().is_none()
}

fn tmp(name: &str) -> PathBuf {
    fresh_dir("bcosim-rel", name)
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// Rows of a history.csv after its header, each checked to be complete (as many fields as the
/// header, every field a number).
fn complete_rows(path: &Path) -> usize {
    let text = std::fs::read_to_string(path).unwrap();
    let mut lines = text.lines();
    let n = lines.next().expect("header").split(',').count();
    let mut rows = 0;
    for l in lines {
        let fields: Vec<&str> = l.split(',').collect();
        assert_eq!(fields.len(), n, "incomplete row {l:?}");
        assert!(fields.iter().all(|f| f.parse::<f64>().is_ok()), "{l:?}");
        rows += 1;
    }
    rows
}

/// Wait until the staging folder's streamed history has at least `rows` rows.
fn wait_for_rows(history: &Path, rows: usize, child: &mut Child) {
    let t0 = Instant::now();
    loop {
        let n = std::fs::read_to_string(history)
            .map(|t| t.lines().count())
            .unwrap_or(0);
        if n > rows {
            return;
        }
        if let Ok(Some(st)) = child.try_wait() {
            panic!("the run ended ({st}) before {rows} rows were written");
        }
        assert!(t0.elapsed() < Duration::from_secs(120), "no rows streamed");
        std::thread::sleep(Duration::from_millis(20));
    }
}

/// A long enough run: the compliant sphere with small steps (in-process or through the FMUs).
fn long_run(out: &Path, in_process: bool) -> Cli {
    run("scenes/compliant_sphere.toml")
        .no_plots()
        .sets(&["numerics.dphi_max=0.001", "numerics.dt_max=0.001"])
        .out(out)
        .in_process_if(in_process)
}

/// rigid_wall in-process for `steps` steps into `out`, without plots.
fn short_run(steps: u32, out: &Path) -> Cli {
    run("scenes/rigid_wall.toml")
        .in_process()
        .no_plots()
        .set(&format!("time.max_steps={steps}"))
        .out(out)
}

fn signal(child: &Child, sig: &str) {
    send_signal(child.id(), sig.trim_start_matches('-'));
}

#[test]
fn sigint_and_sigterm_stop_at_a_step_and_write_everything() {
    // SIGTERM through the FMUs: their unpacked folders are removed too.
    for (sig, code, name, in_process) in [
        ("-INT", 130, "SIGINT", true),
        ("-TERM", 143, "SIGTERM", false),
    ] {
        let root = tmp(&format!("sig{code}"));
        let out = root.join("case");
        let tmpdir = root.join("tmp");
        std::fs::create_dir_all(&tmpdir).unwrap();
        let mut child = spawn_cosim(&long_run(&out, in_process).words(), &tmpdir);
        wait_for_rows(&root.join("case.partial/history.csv"), 5, &mut child);
        signal(&child, sig);
        let o = child.wait_with_output().unwrap();
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(code), "{name}: {err}");
        let sm = summary(&out);
        assert_eq!(sm["end_reason"], "interrupted", "{sm}");
        assert_eq!(sm["signal"], name);
        let steps = sm["steps"].as_u64().unwrap() as usize;
        // 5 rows were written before the signal: the initial state and 4 steps. The (implicit,
        // default) coupling honours the signal between the iterations of a window and rolls that
        // window back, so those 4 are what is certain.
        assert!(steps >= 4, "{steps}");
        // every finished step is in history.csv, with the initial state as the first row
        assert_eq!(complete_rows(&out.join("history.csv")), steps + 1);
        assert!(out.join("profiles.csv").exists());
        assert!(!root.join("case.partial").exists());
        assert!(empty(&tmpdir), "{name}: unpacked FMU folders left behind");
    }
}

/// A signal that arrives inside one long step (here the first step of a 2000-panel bubble,
/// seconds long) is not left waiting for the next step boundary: after the grace
/// (`BUBBLE_COSIM_SIGNAL_GRACE`, 0.5 s here) the run ends at once with 128 + signal, says why,
/// and leaves no staging folder (a stalled step would otherwise ignore SIGTERM).
#[test]
fn a_signal_inside_a_long_step_ends_the_run_after_the_grace() {
    let dir = tmp("grace");
    let out = dir.join("case");
    let run = run("scenes/rigid_wall.toml")
        .sets(&["bubble.panels=2000", "time.max_steps=3"])
        .in_process()
        .no_plots()
        .out(&out);
    let mut child = cosim_command()
        .current_dir(root())
        .env("TMPDIR", &dir)
        .env("BUBBLE_COSIM_SIGNAL_GRACE", "0.5")
        .args(run.words())
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .unwrap();
    // the initial state's row is written: the first step (seconds) has begun
    wait_for_rows(&dir.join("case.partial/history.csv"), 1, &mut child);
    std::thread::sleep(std::time::Duration::from_millis(100));
    let sent = std::time::Instant::now();
    signal(&child, "-TERM");
    let o = child.wait_with_output().unwrap();
    let after = sent.elapsed().as_secs_f64();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(143), "{err}");
    assert!(err.contains("did not end within"), "{err}");
    // the run's own end (3 steps of about 2.5 s each here) is far later than the grace
    assert!(after < 3.0, "ended {after:.2} s after the signal");
    assert!(!dir.join("case.partial").exists());
    assert!(!out.exists());
}

#[test]
fn a_killed_run_keeps_its_rows_and_leaves_the_previous_results() {
    let root = tmp("kill");
    let out = root.join("case");
    // a previous complete run
    short_run(20, &out).expect_exit(0);
    let before = std::fs::read(out.join("history.csv")).unwrap();
    let mut child = spawn_cosim(&long_run(&out, true).words(), &root);
    let staged = root.join("case.partial/history.csv");
    wait_for_rows(&staged, 5, &mut child);
    child.kill().unwrap(); // SIGKILL: no handler runs
    child.wait().unwrap();
    assert!(complete_rows(&staged) >= 5);
    assert_eq!(std::fs::read(out.join("history.csv")).unwrap(), before);
    assert!(out.join("summary.json").exists());
    // the next run clears the stale staging folder and replaces the old results whole
    short_run(10, &out).expect_exit(0);
    assert_eq!(complete_rows(&out.join("history.csv")), 11);
    assert!(!root.join("case.partial").exists());
}

#[test]
fn a_rerun_replaces_the_folder_whole_and_a_refused_run_touches_nothing() {
    let root = tmp("rerun");
    let out = root.join("case");
    let base = run("scenes/rigid_wall.toml")
        .in_process()
        .set("time.max_steps=10")
        .out(&out);
    assert_eq!(base.output().status.code(), Some(0));
    assert!(out.join("poles.png").exists());
    assert_eq!(base.clone().no_plots().output().status.code(), Some(0));
    assert!(
        !out.join("poles.png").exists(),
        "old plots must not survive a rerun"
    );
    // a refused scene writes nothing and leaves the previous results
    let before = std::fs::read(out.join("history.csv")).unwrap();
    let bad = base.clone().set("bubble.r0=5");
    assert_eq!(bad.output().status.code(), Some(2));
    assert_eq!(std::fs::read(out.join("history.csv")).unwrap(), before);
    assert!(!root.join("case.partial").exists());
    // a folder with a user's file is refused (exit 2), the file untouched
    std::fs::write(out.join("notes.txt"), "mine").unwrap();
    let o = base.output();
    assert_eq!(o.status.code(), Some(2));
    assert!(stderr(&o).contains("notes.txt"));
    assert_eq!(
        std::fs::read_to_string(out.join("notes.txt")).unwrap(),
        "mine"
    );
    assert_eq!(std::fs::read(out.join("history.csv")).unwrap(), before);
}

#[test]
fn outputs_never_leave_the_chosen_folder() {
    let root = tmp("escape");
    for name in ["../../escaped", "/tmp/escaped-abs", "a/b"] {
        let set = format!("case.name={name}");
        // default output folder out/<case.name>
        let o = cosim(&["check", "scenes/rigid_wall.toml", "--set", &set]);
        assert_eq!(o.status.code(), Some(2), "check {name}");
        let o = run("scenes/rigid_wall.toml")
            .in_process()
            .sets(&[&set, "time.max_steps=2"])
            .output();
        assert_eq!(o.status.code(), Some(2), "run {name}");
        assert!(stderr(&o).contains("case.name"));
        // the SSP file of `pack` is named after the case
        let pack = root.join("pack");
        let o = cli("pack")
            .arg("scenes/compliant_sphere.toml")
            .set(&set)
            .out(&pack)
            .output();
        assert_eq!(o.status.code(), Some(2), "pack {name}");
    }
    assert!(!root.parent().unwrap().join("escaped.ssp").exists());
    assert!(!Path::new("/tmp/escaped-abs").exists());
}

#[test]
fn fmus_of_another_scene_are_refused_naming_the_key() {
    let root = tmp("fmus");
    let (fmus, ff, out) = (root.join("fmus"), root.join("ff"), root.join("run"));
    for (scene, dir) in [
        ("scenes/rigid_wall.toml", &fmus),
        ("scenes/free_field.toml", &ff),
    ] {
        assert_eq!(
            cosim(&["pack", scene, "--out", s(dir)]).status.code(),
            Some(0)
        );
    }
    // `run SCENE --fmus DIR --out OUT EXTRA...`: its status and stderr
    let run_on = |scene: &str, dir: &Path, extra: &[&str]| {
        let o = run(scene)
            .args(&["--fmus", s(dir)])
            .out(&out)
            .args(extra)
            .output();
        (o.status.code(), stderr(&o))
    };
    let cases: [(&str, &Path, &[&str], &str); 4] = [
        (
            "scenes/rigid_wall.toml",
            &fmus,
            &["--set", "bubble.z0=2.0"],
            "bubble.z0",
        ),
        (
            "scenes/rigid_wall.toml",
            &fmus,
            &["--set", "bubble.panels=24"],
            "bubble.panels",
        ),
        // free-field FMUs for a rigid-wall scene
        ("scenes/rigid_wall.toml", &ff, &[], "boundary"),
        // a missing FMU the scene needs
        (
            "scenes/compliant_sphere.toml",
            &fmus,
            &[],
            "bubble_structure.fmu",
        ),
    ];
    for (scene, dir, extra, key) in cases {
        let (code, err) = run_on(scene, dir, extra);
        assert_eq!(code, Some(2), "{extra:?}: {err}");
        assert!(err.contains(key), "{extra:?}: {err}");
        assert!(!out.exists(), "nothing may be written");
    }
    // master-only keys may differ: the same FMUs run a shorter run
    let (code, err) = run_on(
        "scenes/rigid_wall.toml",
        &fmus,
        &["--no-plots", "--set", "time.max_steps=3"],
    );
    assert_eq!(code, Some(0), "{err}");
}

#[test]
fn a_discard_through_the_fmus_names_the_fmus_reason() {
    // The Rayleigh collapse with the report's numerics (dt_min = dt_max / 200, no smoothing, no
    // minimum-volume end) stops on an invalid surface ("node crossed the axis" at R_eq = 0.022);
    // through the FMUs the reason must be the model's, as in-process.
    let root = tmp("reason");
    let (a, b, tmpdir) = (root.join("fmu"), root.join("inproc"), root.join("tmp"));
    std::fs::create_dir_all(&tmpdir).unwrap();
    let report = [
        "--set",
        "numerics.dt_min_ratio=200",
        "--set",
        "numerics.r_eq_end=0",
        "--set",
        "numerics.sphere_smoothing=0",
    ];
    let rayleigh = |out: &Path| {
        run("scenes/rayleigh.toml")
            .no_plots()
            .out(out)
            .args(&report)
    };
    let oa = cosim_tmp(&rayleigh(&a).words(), &tmpdir);
    assert!(
        empty(&tmpdir),
        "unpacked FMU folders left behind after exit 3"
    );
    let ob = rayleigh(&b).in_process().output();
    assert_eq!(ob.status.code(), Some(3), "the case must discard");
    assert_eq!(oa.status.code(), Some(3));
    let (ra, rb) = (
        summary(&a)["end_reason"].clone(),
        summary(&b)["end_reason"].clone(),
    );
    let (ra, rb) = (ra.as_str().unwrap(), rb.as_str().unwrap());
    let model_reason = rb.split_once(": ").unwrap().1;
    assert!(ra.ends_with(model_reason), "FMU: {ra}\nin-process: {rb}");
    assert!(!ra.contains("the FMU's log says why"));
    // its last steps sit at dt_min, longer than the step rule asks for: a warning says so
    let w = summary(&b)["warnings"].to_string();
    assert!(w.contains("numerics.dt_min"), "{w}");
    assert!(stderr(&oa).contains(model_reason));
}

#[test]
fn a_step_limit_that_decides_most_steps_is_a_warning() {
    let root = tmp("dtmax");
    let run_at = |dt_max: &str, out: &Path| {
        let o = short_run(300, out)
            .set(&format!("numerics.dt_max={dt_max}"))
            .expect_exit(0);
        (summary(out), stderr(&o))
    };
    let (sm, err) = run_at("1e-5", &root.join("small"));
    let w = sm["warnings"].as_array().unwrap();
    assert_eq!(w.len(), 1, "{sm}");
    assert!(w[0].as_str().unwrap().contains("numerics.dt_max"));
    assert!(err.contains("warning: numerics.dt_max"));
    let (sm, _) = run_at("0.01", &root.join("default"));
    assert!(sm["warnings"].as_array().unwrap().is_empty(), "{sm}");
}

/// An input a participant refuses (the fluid bounds `vn` at 1e3 sqrt(p_inf / rho)) is a step it
/// could not take, not an internal error: IQN-ILS with the QR filter 1e-8 keeps nearly dependent
/// reused columns, its guess at t = 0.014 sets vn[1] = -3.6e4, and the window restarts from its
/// saved state without the columns and converges (before: exit 1 on the fluid's fmi2Error).
/// Through the FMUs, so the restore after fmi2Error is the standard's fmi2SetFMUstate.
#[test]
fn a_refused_input_restarts_the_window_without_reused_columns() {
    let out = tmp("refused-input");
    let o = run("scenes/compliant_sphere.toml")
        .out(&out)
        .sets(&[
            "time.t_end=0.05",
            "coupling.acceleration=iqn_ils",
            "coupling.filter=1e-8",
            "coupling.tolerance=1e-6",
            "coupling.extrapolation=0",
        ])
        .expect_exit(0);
    let err = stderr(&o);
    assert!(
        err.contains("fluid refused its input")
            && err.contains("restarting the step without reused IQN columns"),
        "{err}"
    );
    let t_end = summary(&out)["t_end"].as_f64().expect("t_end");
    assert!((t_end - 0.05).abs() < 1e-9, "the run stopped at {t_end}");
}
