//! Bounded resources and no panics (docs/RELIABILITY.md, "Bounded sizes" and "No panic, no
//! hang"): every size a scene, sweep or pair file sets is refused past its bound by `check`
//! before anything is allocated; SIGINT stops inside a coupling window; a coupling that never
//! converges is no clean end; a non-finite frames.csv, a timeout no timer holds, an FMU without
//! its functions and a full stderr are refusals, not panics or hangs.

mod common;
use common::{
    cli, cosim, exited_saying, exits_with, fresh_dir, root, run, send_signal, stderr, summary, Cli,
};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::time::{Duration, Instant};

fn tmp(name: &str) -> PathBuf {
    fresh_dir("bcosim-bounds", name)
}

fn s(p: &Path) -> &str {
    p.to_str().unwrap()
}

/// `bubble-cosim` with its address space limited to 4 GiB (`ulimit -v`): an allocation past it
/// fails (an abort), so a refusal with exit 2 shows nothing near that much was asked for.
fn cosim_in_4_gib(args: &[&str]) -> std::process::Output {
    common::fmu_libs();
    Command::new("sh")
        .current_dir(root())
        .arg("-c")
        .arg("ulimit -v 4194304 && exec \"$0\" \"$@\"")
        .arg(env!("CARGO_BIN_EXE_bubble-cosim"))
        .args(args)
        .output()
        .expect("run bubble-cosim under ulimit")
}

/// Run `args` inside 4 GiB ([`cosim_in_4_gib`]) and assert that it exits with `code`; its stderr.
fn in_4_gib_exits(args: &[&str], code: i32) -> String {
    let o = cosim_in_4_gib(args);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(code), "{args:?}: {err}");
    err
}

/// Wait for `child` to end, failing (and killing it) if it runs longer than `limit`: its exit
/// status, the time it took to end, and its stderr.
fn end_within(child: &mut Child, limit: Duration, what: &str) -> (ExitStatus, Duration, String) {
    let start = Instant::now();
    let status = loop {
        if let Some(st) = child.try_wait().unwrap() {
            break st;
        }
        if start.elapsed() > limit {
            let _ = child.kill();
            panic!("{what}: still running after {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    };
    let took = start.elapsed();
    let mut err = String::new();
    use std::io::Read;
    child
        .stderr
        .take()
        .unwrap()
        .read_to_string(&mut err)
        .unwrap();
    (status, took, err)
}

/// `pack {scene} --out {dir}`, which must succeed.
fn pack(scene: &str, dir: &Path) {
    cli("pack").arg(scene).out(dir).expect_exit(0);
}

/// `scene`'s FMUs packed into `work/packed`: its fluid FMU.
fn packed_fluid(scene: &str, work: &Path) -> PathBuf {
    let packed = work.join("packed");
    pack(scene, &packed);
    packed.join("bubble_fluid.fmu")
}

/// `couple {pair} --out {out}` exits 2 saying every one of `needles`; its stderr.
fn couple_refused(pair: &Path, out: &Path, needles: &[&str]) -> String {
    let o = cli("couple").arg(s(pair)).out(out).output();
    exited_saying(&o, 2, needles, &format!("couple {}", pair.display()))
}

/// The sizes that exhausted memory (OOM kill, or an abort in an allocation) are refused by
/// `check` and `run` with exit 2 naming the key, the value and the bound, inside 4 GiB, and a
/// refused run writes nothing.
#[test]
fn sizes_past_their_bounds_exit_2_before_anything_is_allocated() {
    // IQN-ILS keeps (reuse + 1) x max_iterations columns (the default iqn_jacobian keeps none)
    let implicit = [
        "coupling.scheme=serial_implicit",
        "coupling.acceleration=iqn_ils",
    ];
    let cases: &[(&str, &[&str], &str, &str)] = &[
        (
            "scenes/compliant_sphere.toml",
            &["structure.fe.meridional_elements=1000000"],
            "structure.fe.meridional_elements = 1000000",
            "10000",
        ),
        (
            "scenes/shima_composite.toml",
            &["structure.fe.radial_elements=100000"],
            "structure.fe.radial_elements = 100000",
            "10000",
        ),
        (
            "scenes/compliant_sphere.toml",
            &["structure.fe.thickness_elements=100000"],
            "structure.fe.thickness_elements",
            "1000",
        ),
        (
            "scenes/compliant_sphere.toml",
            &["coupling.max_iterations=10000000"],
            "coupling.max_iterations = 10000000",
            "1000",
        ),
        (
            "scenes/compliant_sphere.toml",
            &["coupling.max_iterations=1000000000"],
            "coupling.max_iterations = 1000000000",
            "1000",
        ),
        (
            "scenes/compliant_sphere.toml",
            &["coupling.reuse=1000000000"],
            "coupling.reuse = 1000000000",
            "100",
        ),
        (
            "scenes/compliant_sphere.toml",
            &["coupling.max_iterations=1000", "coupling.reuse=50"],
            "coupling.reuse = 50 with coupling.max_iterations = 1000",
            "10000",
        ),
        (
            "scenes/rigid_wall.toml",
            &["time.max_steps=1000000000000"],
            "time.max_steps = 1000000000000",
            "10000000",
        ),
        (
            "scenes/compliant_sphere.toml",
            &["time.max_steps=9000000", "boundary.sphere_panels=2000"],
            "time.max_steps = 9000000",
            "2048 MiB",
        ),
    ];
    let many_times = format!(
        "output.profile_times=[{}]",
        (1..=1001)
            .map(|i| format!("{}.0", i))
            .collect::<Vec<_>>()
            .join(",")
    );
    let times: &[&str] = &[&many_times];
    let mut all: Vec<(&str, Vec<&str>, &str, &str)> = cases
        .iter()
        .map(|(scene, set, key, bound)| {
            let mut v = implicit.to_vec();
            v.extend_from_slice(set);
            (*scene, v, *key, *bound)
        })
        .collect();
    all.push((
        "scenes/rigid_wall.toml",
        times.to_vec(),
        "output.profile_times: 1001 times",
        "1000",
    ));
    for (scene, set, key, bound) in &all {
        for cmd in ["check", "run"] {
            let out = tmp("sizes");
            let dir = out.join("o");
            let mut c = cli(cmd).arg(scene);
            if cmd == "run" {
                c = c.in_process().no_plots().out(&dir);
            }
            let err = in_4_gib_exits(&c.sets(set).words(), 2);
            assert!(err.contains(key), "{cmd} {set:?}: no {key:?} in {err}");
            assert!(
                err.contains(bound),
                "{cmd} {set:?}: no bound {bound} in {err}"
            );
            assert!(!dir.exists(), "{cmd} {set:?} wrote {}", dir.display());
        }
    }
}

/// The largest structure mesh `check` accepts along a shell, with ten elements through it,
/// runs a step inside 4 GiB (measured 0.56 GB peak).
#[test]
fn the_largest_accepted_shell_runs_inside_4_gib() {
    let out = tmp("largest").join("o");
    let c = run("scenes/compliant_sphere.toml")
        .in_process()
        .no_plots()
        .out(&out)
        .sets(&[
            "time.max_steps=1",
            "structure.fe.meridional_elements=10000",
            "structure.fe.thickness_elements=10",
        ]);
    in_4_gib_exits(&c.words(), 0);
    assert_eq!(summary(&out)["steps"], 1);
}

/// A sweep axis of a billion values or of i64::MAX, and a timeout of 1e300 s (past what a
/// Duration holds), are refused with exit 2 by `sweep --plan`, inside 4 GiB.
#[test]
fn sweep_sizes_and_timeouts_past_their_bounds_exit_2() {
    let dir = tmp("sweep");
    let scene = root().join("scenes/rigid_wall.toml");
    let head = format!(
        "[sweep]\nname = \"s\"\nscene = {:?}\n",
        scene.to_str().unwrap()
    );
    let cases = [
        (
            format!("{head}[[axis]]\nkey = \"bubble.z0\"\nrange = {{ start = 1.5, stop = 2.5, num = 1000000000 }}\n"),
            "1000000000 values",
        ),
        (
            format!("{head}[[axis]]\nkey = \"bubble.z0\"\nrange = {{ start = 1.5, stop = 2.5, num = 9223372036854775807 }}\n"),
            "9223372036854775807 values",
        ),
        (format!("{head}timeout_s = 1e300\n"), "sweep.timeout_s = 1e300"),
    ];
    for (i, (text, needle)) in cases.iter().enumerate() {
        let file = dir.join(format!("s{i}.toml"));
        std::fs::write(&file, text).unwrap();
        let err = in_4_gib_exits(&["sweep", s(&file), "--plan"], 2);
        assert!(err.contains(needle), "{needle}: {err}");
    }
}

/// SIGINT is honoured between the iterations of one coupling window: a window of 1000
/// iterations (17.5 s here, at 300 panels; before, the run went on to its end) stops within a
/// second of the signal, exit 130, the state of the last accepted step written.
#[test]
fn sigint_stops_inside_a_coupling_window() {
    let out = tmp("sigint-window").join("o");
    common::fmu_libs();
    let c = run("scenes/compliant_sphere.toml")
        .in_process()
        .no_plots()
        .out(&out)
        .sets(&[
            "bubble.panels=300",
            "boundary.sphere_panels=300",
            "structure.fe.meridional_elements=300",
            "coupling.scheme=serial_implicit",
            "coupling.acceleration=constant",
            "coupling.min_iterations=1000",
            "coupling.max_iterations=1000",
        ]);
    let mut child = common::cosim_command()
        .current_dir(root())
        .args(c.words())
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    // inside the first window (its history row is not written before it ends)
    std::thread::sleep(Duration::from_secs(3));
    assert!(
        child.try_wait().unwrap().is_none(),
        "ended before the signal"
    );
    send_signal(child.id(), "INT");
    let (status, took, err) = end_within(&mut child, Duration::from_secs(30), "after SIGINT");
    assert_eq!(status.code(), Some(130), "{err}");
    assert!(
        took < Duration::from_secs(1),
        "{took:?} after SIGINT: {err}"
    );
    let sm = summary(&out);
    assert_eq!(sm["end_reason"], "interrupted", "{sm}");
    assert_eq!(sm["signal"], "SIGINT");
}

/// A coupling that never converges does not end clean: with a vanishing relaxation the
/// iterations make no progress and the run stops with exit 3 naming the stalled window; a
/// run whose windows are accepted at max_iterations while improving ends with exit 0 and a
/// warning with their count in stderr and summary.json.
#[test]
fn a_coupling_that_does_not_converge_is_exit_3_or_a_counted_warning() {
    // serial-implicit with constant relaxation
    let constant = |out: &Path| {
        run("scenes/compliant_sphere.toml")
            .in_process()
            .no_plots()
            .out(out)
            .sets(&[
                "coupling.scheme=serial_implicit",
                "coupling.acceleration=constant",
            ])
    };
    let out = tmp("noconv").join("o");
    let o = constant(&out)
        .set("coupling.relaxation=1e-300")
        .expect_exit(3);
    let err = stderr(&o);
    assert!(
        err.contains("implicit coupling diverged at t = 0 after 50 iterations"),
        "{err}"
    );
    assert!(err.contains("not below the step's first"), "{err}");
    assert_eq!(summary(&out)["steps"], 0);

    let out = tmp("noconv-warn").join("o");
    let o = constant(&out)
        .sets(&[
            "time.max_steps=4",
            "coupling.relaxation=0.5",
            "coupling.max_iterations=2",
        ])
        .expect_exit(0);
    let err = stderr(&o);
    let w = summary(&out)["warnings"].clone();
    let w = w.as_array().unwrap();
    let text = w
        .iter()
        .find_map(|x| x.as_str().filter(|x| x.contains("not converged")))
        .unwrap_or_else(|| panic!("no coupling warning in {w:?}"));
    assert!(text.contains("4 of 4 steps not converged"), "{text}");
    assert!(err.contains("4 of 4 steps not converged"), "{err}");
}

/// One `inf` in frames.csv is refused (exit 2 naming the line) instead of drawing forever, and
/// an animation.gif already there is left as it was.
#[test]
fn a_non_finite_frame_is_refused_and_the_old_gif_stays() {
    let dir = tmp("animate-inf");
    std::fs::write(
        dir.join("frames.csv"),
        "frame,t,part,node,r,z,un\n0,0,bubble,1,0,1.5,0\n0,0,bubble,2,0.4,inf,0\n0,0,bubble,3,0,1.1,0\n",
    )
    .unwrap();
    std::fs::write(dir.join("animation.gif"), b"old").unwrap();
    let mut child = common::cosim_command()
        .args(["animate", s(&dir)])
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let (status, _, err) = end_within(&mut child, Duration::from_secs(30), "animate");
    assert_eq!(status.code(), Some(2), "{err}");
    assert!(
        err.contains("frames.csv:3") && err.contains("finite"),
        "{err}"
    );
    assert_eq!(std::fs::read(dir.join("animation.gif")).unwrap(), b"old");
    let names: Vec<_> = std::fs::read_dir(&dir)
        .unwrap()
        .map(|e| e.unwrap().file_name())
        .collect();
    assert_eq!(names.len(), 2, "{names:?}");
}

/// `couple` refuses a window count past its bound (dt = 5e-324) with exit 2, before any FMU is
/// loaded.
#[test]
fn a_pair_with_too_many_windows_exits_2() {
    let out = tmp("windows").join("o");
    let c = cli("couple")
        .arg("scenes/pairs/two_mass.toml")
        .out(&out)
        .set("time.dt=5e-324");
    let err = in_4_gib_exits(&c.words(), 2);
    assert!(
        err.contains("time.dt = 5e-324") && err.contains("1000000"),
        "{err}"
    );
    assert!(!out.exists());
}

/// A copy of `fmu` with each entry's bytes passed through `edit(name, bytes)`.
fn rewrite_fmu(fmu: &Path, dest: &Path, edit: impl Fn(&str, Vec<u8>) -> Vec<u8>) {
    use std::io::{Read, Write};
    let mut zin = zip::ZipArchive::new(std::fs::File::open(fmu).unwrap()).unwrap();
    let mut zout = zip::ZipWriter::new(std::fs::File::create(dest).unwrap());
    for i in 0..zin.len() {
        let mut e = zin.by_index(i).unwrap();
        let name = e.name().to_string();
        let opts = zip::write::SimpleFileOptions::default();
        if e.is_dir() {
            zout.add_directory(name, opts).unwrap();
            continue;
        }
        let mut bytes = Vec::new();
        e.read_to_end(&mut bytes).unwrap();
        let bytes = edit(&name, bytes);
        zout.start_file(name, opts).unwrap();
        zout.write_all(&bytes).unwrap();
    }
    zout.finish().unwrap();
}

/// A copy of `fmu` whose shared libraries are replaced by one that exports no FMI function.
fn fmu_without_symbols(fmu: &Path, dest: &Path, work: &Path) {
    let c = work.join("stub.c");
    std::fs::write(&c, "int not_fmi(void) { return 0; }\n").unwrap();
    let so = work.join("stub.so");
    let st = Command::new("cc")
        .args(["-shared", "-fPIC", "-o", s(&so), s(&c)])
        .status()
        .expect("run cc");
    assert!(st.success());
    let stub = std::fs::read(&so).unwrap();
    let replaced = std::cell::Cell::new(0);
    rewrite_fmu(fmu, dest, |name, bytes| {
        if name.starts_with("binaries/") && name.ends_with(".so") {
            replaced.set(replaced.get() + 1);
            stub.clone()
        } else {
            bytes
        }
    });
    assert!(replaced.get() >= 1);
}

/// The rigid-wall scene's FMUs packed under `work` and copied into `work/fmus`, each FMU
/// through `edit(packed, copy)` and the other files as they are: a folder for `--fmus`.
fn packed_rigid_wall_with(work: &Path, edit: impl Fn(&Path, &Path)) -> PathBuf {
    let packed = work.join("packed");
    pack("scenes/rigid_wall.toml", &packed);
    let fmus = work.join("fmus");
    std::fs::create_dir_all(&fmus).unwrap();
    for e in std::fs::read_dir(&packed).unwrap() {
        let p = e.unwrap().path();
        let dest = fmus.join(p.file_name().unwrap());
        if p.extension().is_some_and(|x| x == "fmu") {
            edit(&p, &dest);
        } else {
            std::fs::copy(&p, &dest).unwrap();
        }
    }
    fmus
}

/// `run scenes/rigid_wall.toml --fmus fmus` refused with exit 2 saying `says`, writing nothing.
fn rigid_wall_with_fmus_is_refused(fmus: &Path, work: &Path, says: &str) {
    let out = work.join("o");
    let c = run("scenes/rigid_wall.toml")
        .args(&["--fmus", s(fmus)])
        .no_plots()
        .out(&out);
    exits_with(2, &c.words(), &[says]);
    assert!(!out.exists());
}

/// A pair file for `couple` with both sides `fmu` and the given input names.
fn pair_file(path: &Path, fmu: &Path, inputs: &str) {
    pair_of(
        path,
        fmu,
        &format!("inputs = {inputs:?}\noutputs = \"y\""),
        "inputs = \"y\"\noutputs = \"x\"",
    );
}

/// Files a pair file names that are not Co-Simulation FMUs (text, empty, a folder, an FMI 2.0
/// description that says fmiVersion 3.0) and variable names an FMU does not have are the user's
/// to fix: `couple` exits 2 naming the file or the name (it exited 1, or ran a 3.0 FMU as 2.0).
#[test]
fn files_that_are_not_fmi2_fmus_and_unknown_names_exit_2() {
    let work = tmp("notfmu");
    let good = packed_fluid("scenes/rigid_wall.toml", &work);
    let text = work.join("text.fmu");
    std::fs::write(&text, "not a zip").unwrap();
    let empty = work.join("empty.fmu");
    std::fs::write(&empty, "").unwrap();
    let folder = work.join("folder.fmu");
    std::fs::create_dir_all(&folder).unwrap();
    let v3 = work.join("v3.fmu");
    rewrite_fmu(&good, &v3, |name, bytes| {
        if name == "modelDescription.xml" {
            String::from_utf8(bytes)
                .unwrap()
                .replace("fmiVersion=\"2.0\"", "fmiVersion=\"3.0\"")
                .into_bytes()
        } else {
            bytes
        }
    });
    let cases: [(&Path, &str, &str); 5] = [
        (&text, "x", "text.fmu"),
        (&empty, "x", "empty.fmu"),
        (&folder, "x", "folder.fmu"),
        (
            &v3,
            "x",
            "fmiVersion = \"3.0\", but its variables are FMI 2.0",
        ),
        (&good, "no_such_input", "no_such_input"),
    ];
    for (i, (fmu, inputs, needle)) in cases.iter().enumerate() {
        let pair = work.join(format!("pair{i}.toml"));
        pair_file(&pair, fmu, inputs);
        couple_refused(&pair, &work.join(format!("c{i}")), &[needle]);
    }
}

/// An FMU whose binary lacks the FMI 2.0 functions is refused with exit 2 naming them, by
/// `run --fmus` and by `couple` (the binding panicked at the first call before).
#[test]
fn an_fmu_without_its_functions_exits_2_naming_them() {
    let work = tmp("nosym");
    let fmus = packed_rigid_wall_with(&work, |p, dest| fmu_without_symbols(p, dest, &work));
    rigid_wall_with_fmus_is_refused(
        &fmus,
        &work,
        "does not export the FMI 2.0 functions fmi2Instantiate",
    );

    let pair = work.join("pair.toml");
    pair_file(&pair, &fmus.join("bubble_fluid.fmu"), "x");
    couple_refused(&pair, &work.join("c"), &["fmi2DoStep"]);
}

/// stderr on a full device is no panic: a refused scene still exits 2, a run still exits 0.
#[test]
fn a_full_stderr_is_no_panic() {
    let full = || {
        Stdio::from(
            std::fs::OpenOptions::new()
                .write(true)
                .open("/dev/full")
                .expect("/dev/full"),
        )
    };
    let code_with_full_stderr = |c: Cli| {
        common::cosim_command()
            .current_dir(root())
            .args(c.words())
            .stdout(Stdio::null())
            .stderr(full())
            .status()
            .unwrap()
            .code()
    };
    let refused = cli("check")
        .arg("scenes/rigid_wall.toml")
        .set("bubble.panels=1");
    assert_eq!(code_with_full_stderr(refused), Some(2));
    let out = tmp("devfull").join("o");
    let ran = run("scenes/rigid_wall.toml")
        .in_process()
        .no_plots()
        .out(&out)
        .set("time.max_steps=3");
    assert_eq!(code_with_full_stderr(ran), Some(0));
    assert_eq!(summary(&out)["steps"], 3);
}

/// /dev/zero as a scene, a sweep file or a pair file is refused at the read bound (16 MiB)
/// instead of read until memory runs out; /dev/urandom as a scene is refused as not UTF-8.
#[test]
fn endless_files_are_refused_at_the_read_bound() {
    for args in [
        &["check", "/dev/zero"][..],
        &["sweep", "/dev/zero", "--plan"],
        &["couple", "/dev/zero"],
    ] {
        let err = in_4_gib_exits(args, 2);
        assert!(err.contains("longer than 16 MiB"), "{args:?}: {err}");
    }
    let err = in_4_gib_exits(&["check", "/dev/urandom"], 2);
    assert!(
        err.contains("longer than 16 MiB") || err.contains("invalid UTF-8"),
        "{err}"
    );
}

/// A pair file of two sides on `fmu` with the given extra lines for each side.
fn pair_of(path: &Path, fmu: &Path, a: &str, b: &str) {
    std::fs::write(
        path,
        format!(
            "name = \"p\"\n[a]\nfmu = {f:?}\n{a}\n[b]\nfmu = {f:?}\n{b}\n[time]\ndt = 0.1\nt_end = 1.0\n",
            f = s(fmu)
        ),
    )
    .unwrap();
}

/// Pair files that connect or set what the FMUs cannot take are the user's to fix: interface
/// counts that differ, a NaN or unknown parameter, and an input given as a parameter exit 2
/// naming the side, the variable and what is valid (the counts and the input exited 1, the
/// input was set).
#[test]
fn pair_file_mistakes_exit_2_naming_the_key() {
    let work = tmp("pairkeys");
    let fluid = packed_fluid("scenes/compliant_sphere.toml", &work);
    let none = "inputs = []\noutputs = []";
    let cases: [(&str, &str, &str); 4] = [
        (
            "inputs = []\noutputs = [\"z_north\", \"z_south\"]",
            "inputs = [\"vn[1]\"]\noutputs = []",
            "b has 1 inputs but a has 2 outputs",
        ),
        (
            "inputs = []\noutputs = []\nparameters = { z0 = nan }",
            none,
            "a.parameters.z0 = NaN: a parameter must be a finite number",
        ),
        (
            "inputs = []\noutputs = []\nparameters = { nope = 1.0 }",
            none,
            "no variable named nope",
        ),
        (
            "inputs = []\noutputs = []\nparameters = { \"vn[1]\" = 1.0 }",
            none,
            "a.parameters: vn[1] has causality = \"input\": only variables of causality = \"parameter\"",
        ),
    ];
    for (i, (a, b, needle)) in cases.iter().enumerate() {
        let pair = work.join(format!("pair{i}.toml"));
        pair_of(&pair, &fluid, a, b);
        let out = work.join(format!("c{i}"));
        couple_refused(&pair, &out, &[needle]);
        assert!(!out.exists(), "{needle}: wrote {}", out.display());
    }
}

/// FMU files that are zip archives but no usable FMU say what they lack (exit 2): no
/// modelDescription.xml (was "No such file"), Model Exchange only, a guid attribute that is not
/// the binary's (was exit 1), an embedded scene edited after packing (was blamed on "different
/// builds"; now named as the scene, at the variable it changes).
#[test]
fn fmus_that_are_not_whole_say_what_they_lack() {
    let work = tmp("notwhole");
    let good = packed_fluid("scenes/rigid_wall.toml", &work);
    let no_md = work.join("no_md.fmu");
    {
        use std::io::Write;
        let mut z = zip::ZipWriter::new(std::fs::File::create(&no_md).unwrap());
        z.start_file(
            "resources/scene.toml",
            zip::write::SimpleFileOptions::default(),
        )
        .unwrap();
        z.write_all(b"x = 1\n").unwrap();
        z.finish().unwrap();
    }
    let edit_md = |dest: &Path, f: &dyn Fn(String) -> String| {
        rewrite_fmu(&good, dest, |name, bytes| {
            if name == "modelDescription.xml" {
                f(String::from_utf8(bytes).unwrap()).into_bytes()
            } else {
                bytes
            }
        })
    };
    let me = work.join("me.fmu");
    edit_md(&me, &|x| {
        let i = x.find("<CoSimulation").unwrap();
        let j = i + x[i..].find("/>").unwrap() + 2;
        format!(
            "{}<ModelExchange modelIdentifier=\"bubble_fluid\"/>{}",
            &x[..i],
            &x[j..]
        )
    });
    let guid = work.join("guid.fmu");
    edit_md(&guid, &|x| {
        let i = x.find("guid=\"{").unwrap() + 7;
        let other = if &x[i..i + 1] == "0" { "1" } else { "0" };
        format!("{}{other}{}", &x[..i], &x[i + 1..])
    });
    let scene = work.join("scene.fmu");
    rewrite_fmu(&good, &scene, |name, bytes| {
        if name == "resources/scene.toml" {
            let mut t: toml::Table = toml::from_str(std::str::from_utf8(&bytes).unwrap()).unwrap();
            let z0 = t["bubble"]["z0"].as_float().unwrap();
            t["bubble"].as_table_mut().unwrap()["z0"] = toml::Value::Float(z0 * 1.5);
            toml::to_string(&t).unwrap().into_bytes()
        } else {
            bytes
        }
    });
    let cases: [(&Path, &[&str]); 4] = [
        (&no_md, &["no_md.fmu", "has no modelDescription.xml"]),
        (
            &me,
            &["has no Co-Simulation interface", "Model Exchange only"],
        ),
        (&guid, &["fmi2Instantiate refused", "guid attribute"]),
        (
            &scene,
            &[
                "the embedded scene (resources/scene.toml) is not the one this FMU was packed with",
                "at variable z0",
            ],
        ),
    ];
    for (i, (fmu, needles)) in cases.iter().enumerate() {
        let pair = work.join(format!("pair{i}.toml"));
        pair_of(
            &pair,
            fmu,
            "inputs = []\noutputs = []",
            "inputs = []\noutputs = []",
        );
        let err = couple_refused(&pair, &work.join(format!("c{i}")), needles);
        assert!(!err.contains("different builds"), "{err}");
    }
}

/// `crosscheck-layout FILE` (a file where the layout's folder goes), `--fmus` holding an FMU
/// without resources/scene.toml (which cannot instantiate): exit 2 naming the file (both
/// exited 1); `animate` names the path it cannot write.
#[test]
fn a_file_for_a_folder_and_an_fmu_without_its_scene_exit_2_naming_them() {
    let work = tmp("filefolder");
    let file = work.join("a_file");
    std::fs::write(&file, "x").unwrap();
    exits_with(
        2,
        &["crosscheck-layout", s(&file)],
        &["a_file: is a file, not a folder"],
    );
    assert_eq!(std::fs::read(&file).unwrap(), b"x");
    // `--out` that cannot be created (under a file), `sweep --out FILE`: exit 2 as well
    let under = file.join("sub");
    let c = run("scenes/rigid_wall.toml").in_process().out(&under);
    exits_with(2, &c.words(), &["a_file"]);
    exits_with(
        2,
        &[
            "sweep",
            "studies/accuracy/rayleigh.sweep.toml",
            "--out",
            s(&file),
        ],
        &["a_file"],
    );
    assert_eq!(std::fs::read(&file).unwrap(), b"x");

    // the FMUs without their embedded scene
    let fmus = packed_rigid_wall_with(&work, |p, dest| {
        let mut zin = zip::ZipArchive::new(std::fs::File::open(p).unwrap()).unwrap();
        let mut zout = zip::ZipWriter::new(std::fs::File::create(dest).unwrap());
        for i in 0..zin.len() {
            let e = zin.by_index(i).unwrap();
            if e.name() != "resources/scene.toml" {
                zout.raw_copy_file(e).unwrap();
            }
        }
        zout.finish().unwrap();
    });
    rigid_wall_with_fmus_is_refused(&fmus, &work, "bubble_fluid.fmu has no resources/scene.toml");

    let anim = work.join("anim");
    std::fs::create_dir_all(anim.join(".animation.gif.partial")).unwrap();
    std::fs::write(
        anim.join("frames.csv"),
        "frame,t,part,node,r,z,un\n0,0,bubble,1,0,1.5,0\n0,0,bubble,2,0.4,1.3,0\n0,0,bubble,3,0,1.1,0\n",
    )
    .unwrap();
    let o = cosim(&["animate", s(&anim)]);
    let err = stderr(&o);
    assert_ne!(o.status.code(), Some(0), "{err}");
    assert!(err.contains(".animation.gif.partial"), "{err}");
}

/// Two profile times inside one step give one block of that step's state (they gave two
/// identical blocks); a time in a later step gives its own block.
#[test]
fn two_profile_times_in_one_step_write_one_block() {
    let dir = tmp("profiles");
    let out = dir.join("o");
    run("scenes/rigid_wall.toml")
        .in_process()
        .no_plots()
        .sets(&[
            "time.max_steps=4",
            "output.profile_times=[1e-12, 2e-12, 1e3]",
        ])
        .out(&out)
        .expect_exit(0);
    let text = std::fs::read_to_string(out.join("profiles.csv")).unwrap();
    let mut times: Vec<&str> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    times.dedup();
    // the start, the first step (1e-12 and 2e-12 both inside it) and the last state; 1e3 is
    // never reached
    assert_eq!(times.len(), 3, "{times:?}");
    let block = |t: &str| {
        text.lines()
            .filter(|l| l.starts_with(&format!("{t},")))
            .count()
    };
    let nodes = block(times[0]);
    assert!(nodes > 2);
    for t in &times {
        assert_eq!(block(t), nodes, "one block at t = {t}");
    }
}

/// `numerics.surface = "spline"` (as `--preset fine` sets it) with `fluid.model = "spherical"`
/// is accepted with a warning that the key does not apply (it was accepted without a word); the
/// boundary-element model reads it and gets no warning.
#[test]
fn a_surface_key_the_spherical_model_ignores_is_a_warning() {
    let o = cli("check")
        .arg("scenes/rigid_wall.toml")
        .sets(&["fluid.model=\"spherical\"", "numerics.surface=\"spline\""])
        .expect_exit(0);
    let err = stderr(&o);
    assert!(
        err.contains("warning: scenes/rigid_wall.toml: numerics.surface = \"spline\" does not apply to fluid.model = \"spherical\""),
        "{err}"
    );
    let o = cli("check")
        .args(&["scenes/rigid_wall.toml", "--preset", "fine"])
        .expect_exit(0);
    let err = stderr(&o);
    assert!(!err.contains("does not apply"), "{err}");
}

/// `--fmus` compares effective values, not how they were given: FMUs packed with `--preset
/// draft` run a scene that writes the draft's keys out one by one, and FMUs packed with another
/// `numerics.threads` run (results do not depend on the thread count); both were refused at
/// `numerics.preset` / `numerics.threads`. Another value is still refused.
#[test]
fn fmus_of_the_same_effective_scene_are_accepted_however_it_was_given() {
    let work = tmp("fmus-effective");
    let o = cosim(&["presets", "--json"]);
    assert!(o.status.success());
    let presets: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    // [[key, value], ...], a string value unquoted
    let draft: Vec<String> = presets["draft"]["rigid_wall"]
        .as_array()
        .unwrap()
        .iter()
        .map(|kv| {
            let (k, v) = (kv[0].as_str().unwrap(), kv[1].as_str().unwrap());
            match v.parse::<f64>() {
                Ok(_) => format!("{k}={v}"),
                Err(_) => format!("{k}=\"{v}\""),
            }
        })
        .collect();
    assert!(draft.len() >= 3, "{draft:?}");
    let pack_with = |dir: &Path, extra: &[&str]| {
        cli("pack")
            .args(&["scenes/rigid_wall.toml", "--out", s(dir)])
            .args(extra)
            .expect_exit(0);
    };
    let run_on = |fmus: &Path, sets: &[String], out: &str| {
        let sets: Vec<&str> = sets.iter().map(String::as_str).collect();
        run("scenes/rigid_wall.toml")
            .args(&["--fmus", s(fmus)])
            .no_plots()
            .set("time.max_steps=2")
            .out(&work.join(out))
            .sets(&sets)
    };
    let drafted = work.join("draft");
    pack_with(&drafted, &["--preset", "draft"]);
    run_on(&drafted, &draft, "o1").expect_exit(0);
    let threads = work.join("threads");
    pack_with(&threads, &["--set", "numerics.threads=3"]);
    run_on(&threads, &[], "o2").expect_exit(0);
    // another effective value is still another scene
    let mut other = draft.clone();
    other.push("bubble.panels=18".into());
    let o = run_on(&drafted, &other, "o3").expect_exit(2);
    let err = stderr(&o);
    assert!(err.contains("bubble.panels"), "{err}");
}

/// A shell too thin for its mass ratio is refused at `structure.fe.thickness`, naming the mass
/// ratio and the derived density that fails (it was blamed on `mass_ratio = 226`); a Poisson's
/// ratio the element integration cannot hold is refused by `check` at its key with the bound
/// (it passed and failed in the run with "matrix not positive definite" naming no key).
#[test]
fn a_thin_shell_and_a_nearly_incompressible_material_name_their_keys() {
    exits_with(
        2,
        &[
            "check",
            "scenes/compliant_sphere.toml",
            "--set",
            "structure.fe.thickness=1e-12",
        ],
        &[
            "structure.fe.thickness = 1e-12: with structure.fe.mass_ratio = 226",
            "density",
        ],
    );
    exits_with(
        2,
        &[
            "check",
            "scenes/compliant_sphere.toml",
            "--set",
            "structure.materials.steel.poisson_ratio=0.4999999999",
        ],
        &["structure.materials.steel.poisson_ratio = 0.4999999999: must be at most 0.4999999995"],
    );
}
