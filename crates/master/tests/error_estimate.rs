//! `bubble-cosim run --estimate-error` (docs/OUTPUTS.md, "The error of a run"): the estimate
//! holds the true error of figures with independent references, and is not wildly larger.

mod common;
use common::{fresh_dir, run, stderr, summary, Cli};

/// `run {scene} --in-process --estimate-error`.
fn estimating(scene: &str) -> Cli {
    run(scene).in_process().arg("--estimate-error")
}

/// Run `scene` in-process with the estimate; summary.json.
fn estimated(name: &str, scene: &str, extra: &[&str]) -> serde_json::Value {
    let out = fresh_dir("error_estimate", name);
    estimating(scene)
        .no_plots()
        .out(&out)
        .args(extra)
        .expect_exit(0);
    for level in ["level1", "level2"] {
        assert!(out
            .join("error_estimate")
            .join(level)
            .join("summary.json")
            .exists());
    }
    summary(&out)
}

/// The true error of `value` against `reference` lies within the estimate, and the estimate is
/// at most twice the true error (so the band is not vacuous), with an observed order near 2.
fn holds(s: &serde_json::Value, figure: &str, value: f64, reference: f64) {
    let est = s[format!("{figure}_error_estimate")]
        .as_f64()
        .unwrap_or_else(|| panic!("no estimate of {figure}: {s}"));
    let row = s["error_estimate"]["estimates"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e[0] == figure)
        .unwrap()[1]
        .clone();
    let order = row["order"].as_f64().expect("an observed order");
    let truth = (value - reference).abs();
    assert!(
        truth <= est && est <= 2.0 * truth,
        "{figure}: true error {truth:.3e}, estimate {est:.3e}"
    );
    assert!((1.5..3.0).contains(&order), "{figure}: order {order}");
}

#[test]
fn the_estimate_holds_the_rayleigh_collapse_time_error() {
    let s = estimated("rayleigh", "scenes/rayleigh.toml", &[]);
    // measured: t_c 0.914189 (-4.92e-4), Richardson 4.93e-4 at order 2.01
    holds(
        &s,
        "collapse_time",
        s["collapse_time"].as_f64().unwrap(),
        0.914681,
    );
}

#[test]
fn the_estimate_holds_the_free_field_minimum() {
    let s = estimated(
        "free_field",
        "scenes/free_field.toml",
        &["--set", "time.t_end=2.3"],
    );
    let first = &s["r_eq_minima"][0];
    // measured: t_min 1.858218 (-8.9e-4, Richardson 9.6e-4), R_min 0.088072 (-2.18e-4,
    // Richardson 2.05e-4: the safety factor 1.25 is what makes the band hold it)
    holds(
        &s,
        "first_minimum_time",
        first[0].as_f64().unwrap(),
        1.859109,
    );
    holds(
        &s,
        "first_minimum_radius",
        first[1].as_f64().unwrap(),
        0.08829,
    );
}

#[test]
fn the_estimate_holds_the_explosion_period() {
    let s = estimated(
        "explosion",
        "scenes/explosion_eps100.toml",
        &["--set", "time.t_end=2.3"],
    );
    // measured: period 1.987159 (-1.49e-3), Richardson 1.46e-3 at order 2.04
    holds(
        &s,
        "first_minimum_time",
        s["r_eq_minima"][0][0].as_f64().unwrap(),
        1.98865,
    );
}

/// A scene whose coarse levels would be raised to the 8-panel floor (12 panels gave two coarse
/// levels of 8: the same mesh, and every estimate null for a wrong reason) is refused before
/// anything runs: exit 2, the key, its levels and the bound named, nothing written.
#[test]
fn too_few_panels_for_three_levels_are_refused_before_the_run() {
    let out = fresh_dir("error_estimate", "floor");
    let _ = std::fs::remove_dir_all(&out);
    let r = estimating("scenes/rigid_wall.toml")
        .set("bubble.panels=12")
        .out(&out)
        .expect_exit(2);
    let err = stderr(&r);
    assert!(
        err.contains("bubble.panels = 12") && err.contains("8 and 8") && err.contains(">= 16"),
        "{err}"
    );
    assert!(!out.exists(), "nothing written");
}

/// A run that itself ends with exit 3 (an unstable explicit coupling at M* = 5) runs no coarse
/// levels (an estimate needs three clean levels) and says so in summary.json's warnings, with its
/// own exit status 3 (it was recorded as 0 in the levels before).
#[test]
fn a_failed_run_runs_no_levels_and_says_why() {
    let out = fresh_dir("error_estimate", "failed");
    estimating("scenes/compliant_sphere.toml")
        .no_plots()
        .sets(&[
            "structure.fe.mass_ratio=5",
            "bubble.panels=20",
            "coupling.scheme=serial_explicit",
        ])
        .out(&out)
        .expect_exit(3);
    let s = summary(&out);
    let warnings = s["warnings"].to_string();
    assert!(
        warnings.contains("no error estimate") && warnings.contains("exit status 3"),
        "{warnings}"
    );
    assert!(!out.join("error_estimate").join("level1").exists());
    assert!(s["collapse_time_error_estimate"].is_null());
}

/// Ctrl-C during a coarse level (SIGINT to the whole process group, as a terminal sends it), or
/// SIGINT to the run alone (which passes it on to the level), stops the level and the estimate,
/// and the run exits 130 (it exited 0 with "reached time.t_end" before); the run's own outputs
/// are complete and summary.json says the estimate was interrupted.
#[test]
fn an_interrupted_estimate_exits_130_and_keeps_the_run() {
    use std::io::BufRead;
    use std::os::unix::process::CommandExt;
    for to_group in [true, false] {
        let out = fresh_dir("error_estimate", &format!("sigint-{to_group}"));
        let c = estimating("scenes/rigid_wall.toml")
            .no_plots()
            .set("bubble.panels=40")
            .out(&out);
        let mut child = common::cosim_command()
            .current_dir(common::root())
            .args(c.words())
            .stdout(std::process::Stdio::null())
            .stderr(std::process::Stdio::piped())
            .process_group(0)
            .spawn()
            .unwrap();
        let pid = child.id();
        let mut lines = std::io::BufReader::new(child.stderr.take().unwrap()).lines();
        let mut seen = Vec::new();
        for l in lines.by_ref() {
            let l = l.unwrap();
            let started = l.starts_with("error estimate: level 1");
            seen.push(l);
            if started {
                break;
            }
        }
        assert!(
            seen.iter()
                .any(|l| l.starts_with("error estimate: level 1")),
            "{seen:?}"
        );
        std::thread::sleep(std::time::Duration::from_millis(300));
        if to_group {
            common::send_signal_to_group(pid, "INT");
        } else {
            common::send_signal(pid, "INT");
        }
        let rest: Vec<String> = lines.map_while(Result::ok).collect();
        let status = child.wait().unwrap();
        let err = format!("{}\n{}", seen.join("\n"), rest.join("\n"));
        assert_eq!(status.code(), Some(130), "group {to_group}: {err}");
        let s = summary(&out);
        assert!(
            s["warnings"]
                .to_string()
                .contains("the error estimate was interrupted"),
            "{s}"
        );
        assert!(out.join("history.csv").is_file());
        assert!(s["collapse_time_error_estimate"].is_null());
        let levels = s["error_estimate"]["levels"].as_array().unwrap();
        assert!(
            levels.len() < 3 || levels.iter().any(|l| l["exit_code"] != 0),
            "{s}"
        );
    }
}

/// The folder of an estimated run can be rerun into: its `error_estimate/` levels are among the
/// files the run wrote (its manifest), so the second run replaces the folder instead of refusing
/// it as foreign.
#[test]
fn an_estimated_run_can_be_rerun_into_its_folder() {
    let out = fresh_dir("error_estimate", "rerun");
    let _ = std::fs::remove_dir_all(&out);
    for attempt in 0..2 {
        let r = estimating("scenes/rigid_wall.toml")
            .no_plots()
            .sets(&["bubble.panels=16", "time.t_end=0.3"])
            .out(&out)
            .output();
        assert!(
            r.status.success(),
            "run {attempt}: exit {:?}\n{}",
            r.status.code(),
            stderr(&r)
        );
        assert!(out.join("error_estimate/level2/summary.json").is_file());
    }
}
