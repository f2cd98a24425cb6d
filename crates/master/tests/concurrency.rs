//! Concurrent commands and what is left behind (docs/RELIABILITY.md, section 2): runs and sweeps
//! started together into one folder end with one consistent result or clean refusals naming the
//! other process; a killed sweep leaves no live case process and its resume records no valid
//! case as a failure; killed cases, a second signal and SIGHUP leave no staging folder and no
//! unpacked FMU; user files are never replaced; `couple` keeps the signal contract; the odd
//! `--out` paths (a dangling link, a link to a folder, a 250-character name).

mod common;
use common::{
    cli, cosim_command, exited_saying, fresh_dir, root, run, send_signal, spawn_cosim, Cli,
};
use std::path::{Path, PathBuf};
use std::process::{Child, Output};
use std::time::{Duration, Instant};

fn tmp(name: &str) -> PathBuf {
    fresh_dir("bcosim-conc", name)
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

fn text(o: &Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// The entries of a folder, by name, sorted.
fn names(dir: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(dir)
        .map(|d| {
            d.map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
                .collect()
        })
        .unwrap_or_default();
    v.sort();
    v
}

fn json(path: &Path) -> serde_json::Value {
    serde_json::from_str(&std::fs::read_to_string(path).unwrap()).unwrap()
}

/// A short in-process rigid-wall run into `out` (`z0`, `steps` steps).
fn short_run(out: &Path, z0: f64, steps: u32) -> Cli {
    run("scenes/rigid_wall.toml")
        .in_process()
        .no_plots()
        .sets(&[
            "bubble.panels=16",
            &format!("bubble.z0={z0}"),
            &format!("time.max_steps={steps}"),
        ])
        .out(out)
}

/// A long run into `out`: rigid wall with small steps (in-process or through the FMUs).
fn long_run(out: &Path, in_process: bool) -> Cli {
    run("scenes/rigid_wall.toml")
        .no_plots()
        .sets(&["bubble.panels=16", "numerics.dt_max=1e-4"])
        .out(out)
        .in_process_if(in_process)
}

/// Wait until `path` exists (the run started writing), at most 120 s.
fn wait_for(path: &Path, child: &mut Child) {
    let t0 = Instant::now();
    while !path.exists() {
        if let Ok(Some(st)) = child.try_wait() {
            panic!("ended ({st}) before {} appeared", path.display());
        }
        assert!(
            t0.elapsed() < Duration::from_secs(120),
            "{}",
            path.display()
        );
        std::thread::sleep(Duration::from_millis(10));
    }
}

/// Lines of a CSV file after its header.
fn data_rows(path: &Path) -> Vec<Vec<f64>> {
    std::fs::read_to_string(path)
        .unwrap()
        .lines()
        .skip(1)
        .map(|l| l.split(',').map(|x| x.parse().unwrap()).collect())
        .collect()
}

/// The values of column `name` of a CSV file.
fn column(path: &Path, name: &str) -> Vec<f64> {
    let text = std::fs::read_to_string(path).unwrap();
    let head: Vec<&str> = text.lines().next().unwrap().split(',').collect();
    let j = head.iter().position(|h| *h == name).expect(name);
    data_rows(path).iter().map(|r| r[j]).collect()
}

/// The z0 and step count a run folder's files say it ran with, each file on its own: the first
/// z_centroid of history.csv, the highest z of the first profile in profiles.csv (the north pole,
/// z0 + r0), and summary.json's steps.
fn identity(out: &Path) -> (f64, f64, u64, usize) {
    let z = column(&out.join("history.csv"), "z_centroid");
    let prof = data_rows(&out.join("profiles.csv"));
    let t0 = prof[0][0];
    let north = prof
        .iter()
        .filter(|r| r[0] == t0)
        .map(|r| r[3])
        .fold(f64::MIN, f64::max);
    let steps = json(&out.join("summary.json"))["steps"].as_u64().unwrap();
    (z[0], north - 0.4, steps, z.len() - 1)
}

/// No staging folder, lock file, old folder or private temporary folder in `dir`.
fn no_leftovers(dir: &Path) {
    let left: Vec<String> = names(dir)
        .into_iter()
        .filter(|n| {
            [".partial", ".lock", ".old", ".tmpdir"]
                .iter()
                .any(|x| n.ends_with(x))
        })
        .collect();
    assert!(left.is_empty(), "left in {}: {left:?}", dir.display());
}

/// Nothing but `keep` in `dir`: no staging folder, no lock file, no old folder beside it.
fn only(dir: &Path, keep: &[&str]) {
    assert_eq!(names(dir), keep, "left in {}", dir.display());
}

fn refused_as_busy(o: &Output) {
    exited_saying(o, 2, &["is in use by process "], "refused as busy");
}

#[test]
fn four_runs_into_one_folder_end_with_one_result_or_refusals() {
    let root = tmp("four");
    let out = root.join("case");
    let z0 = [1.5, 1.6, 1.7, 1.8];
    let children: Vec<Child> = (0..4)
        .map(|k| spawn_cosim(&short_run(&out, z0[k], 200 + k as u32).words(), &root))
        .collect();
    let outs: Vec<Output> = children
        .into_iter()
        .map(|c| c.wait_with_output().unwrap())
        .collect();
    let mut ok = Vec::new();
    for (k, o) in outs.iter().enumerate() {
        match o.status.code() {
            Some(0) => ok.push(k),
            _ => refused_as_busy(o),
        }
    }
    assert!(!ok.is_empty(), "no run completed");
    // one run's files, all of them: history, profiles and summary agree
    let (z_hist, z_prof, steps, rows) = identity(&out);
    let k = (steps - 200) as usize;
    assert!(ok.contains(&k), "the summary is of a refused run");
    assert!(
        (z_hist - z0[k]).abs() < 1e-6,
        "history of z0 {z_hist}, summary of {}",
        z0[k]
    );
    assert!(
        (z_prof - z0[k]).abs() < 1e-6,
        "profiles of z0 {z_prof}, summary of {}",
        z0[k]
    );
    assert_eq!(rows as u64, steps);
    only(&root, &["case"]);
    eprintln!("{} of 4 completed, {} refused", ok.len(), 4 - ok.len());
}

/// A sweep file of `n` short rigid-wall cases (in-process, or through the FMUs) with a time
/// bound per case.
fn sweep_file(dir: &Path, n: usize, steps: u32, backend: &str, timeout: Option<f64>) -> PathBuf {
    let scene = root().join("scenes/rigid_wall.toml");
    let z: Vec<String> = (0..n)
        .map(|i| format!("{:.2}", 1.5 + 0.1 * i as f64))
        .collect();
    let timeout = timeout
        .map(|t| format!("timeout_s = {t}\n"))
        .unwrap_or_default();
    // many steps: small ones, so that the case runs long (time.t_end would end it first)
    let slow = if steps > 1000 {
        "\"numerics.dt_max\" = 1e-5\n"
    } else {
        ""
    };
    let text = format!(
        "[sweep]\nname = \"t\"\nscene = \"{}\"\nbackend = \"{backend}\"\n{timeout}[set]\n\"bubble.panels\" = 16\n\
         \"time.max_steps\" = {steps}\n{slow}[[axis]]\nkey = \"bubble.z0\"\nvalues = [{}]\n",
        scene.display(),
        z.join(", ")
    );
    let p = dir.join("sweep.toml");
    std::fs::write(&p, text).unwrap();
    p
}

/// `sweep {file} --out {out}`.
fn sweep_into(file: &Path, out: &Path) -> Cli {
    cli("sweep").arg(s(file)).out(out)
}

/// `sweep {file} --out {out} --jobs {jobs}`.
fn sweep_args(file: &Path, out: &Path, jobs: usize) -> Cli {
    sweep_into(file, out).args(&["--jobs", &jobs.to_string()])
}

/// The exit codes of sweep.csv, case by case.
fn table_exit_codes(out: &Path) -> Vec<String> {
    let t = std::fs::read_to_string(out.join("sweep.csv")).unwrap();
    let mut lines = t.lines();
    let head: Vec<&str> = lines.next().unwrap().split(',').collect();
    let j = head.iter().position(|h| *h == "exit_code").unwrap();
    lines
        .map(|l| l.split(',').nth(j).unwrap().to_string())
        .collect()
}

/// Case records (`cases/*.json`) and their exit codes.
fn record_codes(out: &Path) -> Vec<i64> {
    names(&out.join("cases"))
        .iter()
        .filter(|n| n.ends_with(".json"))
        .map(|n| {
            json(&out.join("cases").join(n))["exit_code"]
                .as_i64()
                .unwrap()
        })
        .collect()
}

#[test]
fn two_sweeps_into_one_folder_end_with_one_table_or_a_refusal() {
    let root = tmp("sweeps");
    let f = sweep_file(&root, 4, 150, "in-process", None);
    let out = root.join("out");
    let a = spawn_cosim(&sweep_args(&f, &out, 2).words(), &root);
    let b = spawn_cosim(&sweep_args(&f, &out, 2).words(), &root);
    let (oa, ob) = (a.wait_with_output().unwrap(), b.wait_with_output().unwrap());
    let codes = [oa.status.code(), ob.status.code()];
    assert!(codes.contains(&Some(0)), "{}\n{}", text(&oa), text(&ob));
    for o in [&oa, &ob] {
        if o.status.code() != Some(0) {
            refused_as_busy(o);
        }
    }
    // every case ran once and valid: no case recorded as a failure
    assert_eq!(table_exit_codes(&out), ["0"; 4]);
    assert_eq!(record_codes(&out), [0; 4]);
    no_leftovers(&out.join("cases"));
    no_leftovers(&root);
}

/// Processes whose command line mentions `needle` (found through /proc).
fn processes_with(needle: &str) -> Vec<u32> {
    let mut v = Vec::new();
    for e in std::fs::read_dir("/proc").unwrap().flatten() {
        let Ok(pid) = e.file_name().to_string_lossy().parse::<u32>() else {
            continue;
        };
        if let Ok(cmd) = std::fs::read(e.path().join("cmdline")) {
            if String::from_utf8_lossy(&cmd).contains(needle) {
                // a zombie is dead already
                let stat = std::fs::read_to_string(e.path().join("stat")).unwrap_or_default();
                if !stat.contains(") Z ") {
                    v.push(pid);
                }
            }
        }
    }
    v
}

#[test]
fn a_killed_sweep_leaves_no_live_case_and_its_resume_records_no_failure() {
    let root = tmp("killed");
    let f = sweep_file(&root, 2, 100_000, "in-process", None);
    let out = root.join("out");
    let cases = out.join("cases");
    let mut sweep = spawn_cosim(&sweep_args(&f, &out, 2).words(), &root);
    // both cases are writing
    let t0 = Instant::now();
    while names(&cases)
        .iter()
        .filter(|n| n.ends_with(".partial"))
        .count()
        < 2
    {
        assert!(t0.elapsed() < Duration::from_secs(120), "no case started");
        assert!(sweep.try_wait().unwrap().is_none(), "the sweep ended early");
        std::thread::sleep(Duration::from_millis(10));
    }
    let orphans = processes_with(s(&cases));
    assert_eq!(orphans.len(), 2);
    sweep.kill().unwrap(); // SIGKILL: no handler of the sweep runs
    sweep.wait().unwrap();
    // resumed at once, the same cases (a time bound is not part of a case's id): its cases
    // meet the folders of the dying ones
    let f = sweep_file(&root, 2, 100_000, "in-process", Some(3.0));
    let resume = spawn_cosim(&sweep_args(&f, &out, 2).words(), &root);
    let t0 = Instant::now();
    let alive = || {
        orphans
            .iter()
            .filter(|p| {
                std::fs::read_to_string(format!("/proc/{p}/stat"))
                    .is_ok_and(|st| !st.contains(") Z "))
            })
            .count()
    };
    while alive() > 0 {
        assert!(
            t0.elapsed() < Duration::from_secs(5),
            "case processes outlived their sweep"
        );
        std::thread::sleep(Duration::from_millis(5));
    }
    eprintln!("the cases ended {:?} after their sweep", t0.elapsed());
    let o = resume.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    // each case ran to its bound: none recorded as a failure of the folder
    assert_eq!(table_exit_codes(&out), ["124"; 2], "{}", text(&o));
    assert_eq!(record_codes(&out), [124; 2]);
    no_leftovers(&cases);
}

#[test]
fn killed_cases_and_second_signals_leave_nothing_behind() {
    // a case through the FMUs past its time bound (SIGKILL): no unpacked FMU, no staging folder
    let root = tmp("left");
    let sweep_tmp = root.join("tmp");
    std::fs::create_dir_all(&sweep_tmp).unwrap();
    let f = sweep_file(&root, 1, 100_000, "fmu", Some(4.0));
    let out = root.join("out");
    let o = cosim_command()
        .current_dir(root.clone())
        .env("TMPDIR", &sweep_tmp)
        .args(sweep_args(&f, &out, 1).words())
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert_eq!(record_codes(&out), [124]);
    let cases = names(&out.join("cases"));
    assert_eq!(cases.len(), 1, "left in cases/: {cases:?}");
    assert!(names(&sweep_tmp).is_empty(), "{:?}", names(&sweep_tmp));

    // a run through the FMUs: two SIGTERMs 5 ms apart (the second ends it at once), SIGHUP
    for (signals, code) in [(&["TERM", "TERM"][..], 143), (&["HUP"][..], 129)] {
        let dir = tmp(&format!("sig{code}"));
        let private = dir.join("tmp");
        std::fs::create_dir_all(&private).unwrap();
        let out = dir.join("case");
        let mut child = spawn_cosim(&long_run(&out, false).words(), &private);
        wait_for(&dir.join("case.partial/history.csv"), &mut child);
        for (i, sig) in signals.iter().enumerate() {
            if i > 0 {
                std::thread::sleep(Duration::from_millis(5));
            }
            send_signal(child.id(), sig);
        }
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(code), "{signals:?}: {}", text(&o));
        assert!(
            names(&private).is_empty(),
            "{signals:?}: {:?}",
            names(&private)
        );
        if signals.len() == 1 {
            // the first signal: stopped at a step, everything written
            assert_eq!(json(&out.join("summary.json"))["signal"], "SIGHUP");
            only(&dir, &["case", "tmp"]);
        } else if out.exists() {
            // the run finished writing within the 5 ms: its results, complete
            assert_eq!(json(&out.join("summary.json"))["end_reason"], "interrupted");
        }
        no_leftovers(&dir);
    }

    // a sweep through the FMUs: two SIGTERMs 5 ms apart kill its cases and clear their folders
    let dir = tmp("sweep-twice");
    let private = dir.join("tmp");
    std::fs::create_dir_all(&private).unwrap();
    let f = sweep_file(&dir, 2, 100_000, "fmu", None);
    let out = dir.join("out");
    let sweep = spawn_cosim(&sweep_args(&f, &out, 2).words(), &private);
    let t0 = Instant::now();
    while names(&out.join("cases"))
        .iter()
        .filter(|n| n.ends_with(".partial"))
        .count()
        < 2
    {
        assert!(t0.elapsed() < Duration::from_secs(120), "no case started");
        std::thread::sleep(Duration::from_millis(10));
    }
    send_signal(sweep.id(), "TERM");
    std::thread::sleep(Duration::from_millis(5));
    send_signal(sweep.id(), "TERM");
    let o = sweep.wait_with_output().unwrap();
    assert_eq!(o.status.code(), Some(143), "{}", text(&o));
    assert!(processes_with(s(&out.join("cases"))).is_empty());
    no_leftovers(&out.join("cases"));
    assert!(record_codes(&out).is_empty(), "a killed case was recorded");
    assert!(names(&private).is_empty(), "{:?}", names(&private));
}

#[test]
fn user_files_are_never_replaced() {
    let root = tmp("user");
    let out = root.join("case");
    let run = |extra: &[&str]| short_run(&out, 1.5, 3).args(extra).output();
    assert_eq!(run(&["--vtk"]).status.code(), Some(0));
    assert!(out.join("vtk").is_dir());
    for user in [
        "holiday.png",
        "draft.tmp",
        "fmus/my_own_model.fmu",
        "vtk/experiment_data.vtu",
    ] {
        let p = out.join(user);
        std::fs::create_dir_all(p.parent().unwrap()).unwrap();
        std::fs::write(&p, "mine").unwrap();
        let o = run(&[]);
        assert_eq!(o.status.code(), Some(2), "{user}: {}", text(&o));
        assert!(text(&o).contains(user), "{user}: {}", text(&o));
        assert_eq!(std::fs::read_to_string(&p).unwrap(), "mine", "{user}");
        std::fs::remove_file(&p).unwrap();
    }
    // a folder written by an earlier version (a one-line marker, no manifest)
    std::fs::write(out.join(".bubble-cosim-run"), "bubble-cosim run folder\n").unwrap();
    let o = run(&[]);
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("earlier version"), "{}", text(&o));
    assert!(out.join("history.csv").exists());
    // a stale staging folder with a user's file is kept, the run refused naming the file
    let other = root.join("other");
    let staging = root.join("other.partial");
    std::fs::create_dir_all(&staging).unwrap();
    std::fs::write(
        staging.join(".bubble-cosim-run"),
        "bubble-cosim run folder\n",
    )
    .unwrap();
    std::fs::write(staging.join("thesis.tex"), "mine").unwrap();
    let o = short_run(&other, 1.5, 3).output();
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("thesis.tex"), "{}", text(&o));
    assert!(staging.join("thesis.tex").exists());

    // sweep --out: a user's sweep.csv stays
    let sw = root.join("sweep");
    std::fs::create_dir_all(&sw).unwrap();
    std::fs::write(sw.join("sweep.csv"), "mine").unwrap();
    let f = sweep_file(&root, 1, 3, "in-process", None);
    let o = sweep_args(&f, &sw, 1).output();
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("sweep.csv"), "{}", text(&o));
    assert_eq!(
        std::fs::read_to_string(sw.join("sweep.csv")).unwrap(),
        "mine"
    );
    // a folder holding only records (the Dask runner writes them, then calls --gather)
    let dask = root.join("dask");
    std::fs::create_dir_all(dask.join("cases")).unwrap();
    let o = sweep_into(&f, &dask).arg("--gather").output();
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    // ... and a sweep's own table is replaced by its rerun
    let sw2 = root.join("sweep2");
    for _ in 0..2 {
        let o = sweep_args(&f, &sw2, 1).output();
        assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    }

    // pack --out: a user's FMU of the same name stays; a pack's own FMU is replaced
    let pk = root.join("pack");
    std::fs::create_dir_all(&pk).unwrap();
    std::fs::write(pk.join("bubble_fluid.fmu"), "mine").unwrap();
    let o = cli("pack").arg("scenes/rigid_wall.toml").out(&pk).output();
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("bubble_fluid.fmu"), "{}", text(&o));
    assert_eq!(
        std::fs::read_to_string(pk.join("bubble_fluid.fmu")).unwrap(),
        "mine"
    );
    only(&pk, &["bubble_fluid.fmu"]);
    let pk2 = root.join("pack2");
    for _ in 0..2 {
        let o = cli("pack").arg("scenes/rigid_wall.toml").out(&pk2).output();
        assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    }
    only(&pk2, &[".bubble-cosim-pack", "bubble_fluid.fmu"]);
}

#[test]
fn odd_out_paths_are_refused_or_followed() {
    let root = tmp("odd");
    // a dangling link: refused before the run, nothing created
    let dangling = root.join("dangling");
    std::os::unix::fs::symlink(root.join("nowhere"), &dangling).unwrap();
    let o = short_run(&dangling, 1.5, 3).output();
    assert_eq!(o.status.code(), Some(2), "{}", text(&o));
    assert!(text(&o).contains("does not exist"), "{}", text(&o));
    only(&root, &["dangling"]);
    // a link to an empty folder: the run writes into the target, the link stays
    let target = root.join("target");
    std::fs::create_dir_all(&target).unwrap();
    let link = root.join("link");
    std::os::unix::fs::symlink(&target, &link).unwrap();
    let o = short_run(&link, 1.5, 3).output();
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(std::fs::symlink_metadata(&link)
        .unwrap()
        .file_type()
        .is_symlink());
    assert!(target.join("summary.json").exists());
    // a legal 250-character folder name
    let long = root.join("x".repeat(250));
    let o = short_run(&long, 1.5, 3).output();
    assert_eq!(o.status.code(), Some(0), "{}", text(&o));
    assert!(long.join("summary.json").exists());
    only(&root, &["dangling", "link", "target", &"x".repeat(250)]);
}

#[test]
fn couple_stops_at_a_window_and_writes_everything() {
    let root = tmp("couple");
    let fmus = root.join("fmus");
    std::fs::create_dir_all(&fmus).unwrap();
    fmi_host::pack_benchmarks(&fmus);
    for (sig, code, name) in [("INT", 130, "SIGINT"), ("TERM", 143, "SIGTERM")] {
        let dir = root.join(name);
        let private = dir.join("tmp");
        std::fs::create_dir_all(&private).unwrap();
        let out = dir.join("pair");
        let pair = cli("couple")
            .args(&["scenes/pairs/two_mass.toml", "--fmus", s(&fmus)])
            .sets(&["time.dt=1e-3", "time.t_end=1e3"])
            .out(&out);
        let mut child = spawn_cosim(&pair.words(), &private);
        // history.csv streams while the pair runs
        let staged = dir.join("pair.partial/history.csv");
        let t0 = Instant::now();
        while std::fs::read_to_string(&staged)
            .map(|t| t.lines().count())
            .unwrap_or(0)
            < 100
        {
            assert!(t0.elapsed() < Duration::from_secs(60), "no window streamed");
            assert!(child.try_wait().unwrap().is_none(), "the pair ended early");
            std::thread::sleep(Duration::from_millis(10));
        }
        send_signal(child.id(), sig);
        let o = child.wait_with_output().unwrap();
        assert_eq!(o.status.code(), Some(code), "{name}: {}", text(&o));
        let sm = json(&out.join("summary.json"));
        assert_eq!(sm["end_reason"], "interrupted", "{sm}");
        assert_eq!(sm["signal"], name);
        let rows = data_rows(&out.join("history.csv"));
        assert_eq!(rows.len() as u64, sm["windows"].as_u64().unwrap() + 1);
        assert!(rows.len() > 100);
        assert!(names(&private).is_empty(), "{name}: {:?}", names(&private));
        only(&dir, &["pair", "tmp"]);
    }
}
