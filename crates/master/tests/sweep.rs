//! `bubble-cosim sweep`: a 4-case sweep runs, an interrupted sweep resumes without rerunning
//! finished cases, an extended grid runs only its new cases, a bad case refuses the whole sweep.

mod common;
use common::{cli, exits_with, fresh_dir, root, send_signal, stderr, Cli};
use std::path::{Path, PathBuf};
use std::process::Stdio;
use std::time::{Duration, Instant};

fn tmp(name: &str) -> PathBuf {
    fresh_dir("bcosim-sweep", name)
}

/// A sweep file over rigid_wall (coarse, short) with the given z0 values.
fn sweep_file(dir: &Path, z0: &[&str], r0: &[&str], steps: u32) -> PathBuf {
    let scene = root().join("scenes/rigid_wall.toml");
    let text = format!(
        "[sweep]\nname = \"t\"\nscene = \"{}\"\n[set]\n\"bubble.panels\" = 12\n\"time.max_steps\" = {steps}\n\
         [[axis]]\nkey = \"bubble.z0\"\nvalues = [{}]\n[[axis]]\nkey = \"bubble.r0\"\nvalues = [{}]\n",
        scene.display(),
        z0.join(", "),
        r0.join(", ")
    );
    let p = dir.join("sweep.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// `sweep {file} --out {out}`.
fn sweep(file: &Path, out: &Path) -> Cli {
    cli("sweep").arg(file.to_str().unwrap()).out(out)
}

fn rows(out: &Path) -> Vec<Vec<String>> {
    std::fs::read_to_string(out.join("sweep.csv"))
        .unwrap()
        .lines()
        .map(|l| l.split(',').map(str::to_owned).collect())
        .collect()
}

fn records(out: &Path) -> usize {
    std::fs::read_dir(out.join("cases"))
        .map(|d| {
            d.filter(|e| {
                e.as_ref()
                    .map(|e| e.path().extension().is_some_and(|x| x == "json"))
                    .unwrap_or(false)
            })
            .count()
        })
        .unwrap_or(0)
}

#[test]
fn a_four_case_sweep_writes_its_table_and_plots() {
    let d = tmp("four");
    let f = sweep_file(&d, &["1.5", "2.0"], &["0.3", "0.4"], 40);
    let out = d.join("out");
    sweep(&f, &out).args(&["--jobs", "2"]).expect_exit(0);
    let t = rows(&out);
    assert_eq!(t.len(), 5);
    assert_eq!(
        &t[0][..5],
        ["case", "bubble.z0", "bubble.r0", "exit_code", "end_reason"]
    );
    // product order: the first axis varies slowest
    let axes: Vec<(&str, &str)> = t[1..].iter().map(|r| (&r[1][..], &r[2][..])).collect();
    assert_eq!(
        axes,
        [
            ("1.5", "0.3"),
            ("1.5", "0.4"),
            ("2.0", "0.3"),
            ("2.0", "0.4")
        ]
    );
    for r in &t[1..] {
        assert_eq!(r[3], "0", "{r:?}");
        assert_eq!(r[4], "reached time.max_steps");
    }
    // each case ran into its own folder with its own summary
    for r in &t[1..] {
        assert!(out.join("cases").join(&r[0]).join("summary.json").exists());
    }
    assert!(out.join("r_eq_max_vs_bubble_z0.png").exists());
    // the r_eq_max of a case is its run's
    let sm: serde_json::Value = serde_json::from_str(
        &std::fs::read_to_string(out.join("cases").join(&t[1][0]).join("summary.json")).unwrap(),
    )
    .unwrap();
    let col = t[0].iter().position(|h| h == "r_eq_max").unwrap();
    assert_eq!(
        t[1][col].parse::<f64>().unwrap(),
        sm["r_eq_max"].as_f64().unwrap()
    );
}

#[test]
fn an_interrupted_sweep_resumes_and_an_extended_grid_runs_only_new_cases() {
    let d = tmp("resume");
    let f = sweep_file(&d, &["1.5", "1.75", "2.0"], &["0.3", "0.4"], 400);
    let out = d.join("out");
    let mut child = common::cosim_command()
        .current_dir(root())
        .args(sweep(&f, &out).args(&["--jobs", "1"]).words())
        .stderr(Stdio::piped())
        .stdout(Stdio::null())
        .spawn()
        .unwrap();
    let t0 = Instant::now();
    while records(&out) < 1 {
        assert!(t0.elapsed() < Duration::from_secs(120), "no case finished");
        assert!(child.try_wait().unwrap().is_none(), "the sweep ended early");
        std::thread::sleep(Duration::from_millis(20));
    }
    send_signal(child.id(), "TERM");
    let o = child.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(143), "{}", stderr(&o));
    let done = records(&out);
    assert!((1..6).contains(&done), "{done} cases recorded");
    let t = rows(&out);
    assert_eq!(t.len(), 7, "every case has a row, run or not");
    assert_eq!(t.iter().filter(|r| r[4] == "not run").count(), 6 - done);
    // resume: only the missing cases run
    let before: Vec<_> = std::fs::read_dir(out.join("cases"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "json"))
        .map(|p| (p.clone(), std::fs::read(&p).unwrap()))
        .collect();
    let err = stderr(&sweep(&f, &out).expect_exit(0));
    assert!(
        err.contains(&format!("{done} already run, {} to run", 6 - done)),
        "{err}"
    );
    for (p, bytes) in before {
        assert_eq!(
            std::fs::read(&p).unwrap(),
            bytes,
            "{} was rerun",
            p.display()
        );
    }
    assert_eq!(records(&out), 6);
    // extended grid: one more z0 value, two new cases
    let f = sweep_file(&d, &["1.5", "1.75", "2.0", "2.5"], &["0.3", "0.4"], 400);
    let err = stderr(&sweep(&f, &out).output());
    assert!(err.contains("6 already run, 2 to run"), "{err}");
    assert_eq!(rows(&out).len(), 9);
}

#[test]
fn one_bad_case_refuses_the_sweep_and_runs_nothing() {
    let d = tmp("bad");
    let f = sweep_file(&d, &["1.5", "0.2"], &["0.3"], 10);
    let out = d.join("out");
    let err = exits_with(2, &sweep(&f, &out).words(), &[]);
    assert!(err.contains("case 2") && err.contains("bubble"), "{err}");
    assert!(!out.exists());
}
