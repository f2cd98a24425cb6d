//! Helpers shared by the end-to-end tests of `bubble-cosim` (each test file includes this module).
#![allow(dead_code)]

use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace root (the scenes are under it).
pub fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .expect("the master crate sits two levels inside the workspace")
        .to_owned()
}

/// Build the FMU libraries in release mode (cargo's no-op when they are fresh) and point
/// `bubble-cosim` at them through its search variable, for this process and the runs it starts:
/// the product never builds them itself. Once per test process.
pub fn fmu_libs() -> &'static Path {
    static DIR: std::sync::OnceLock<PathBuf> = std::sync::OnceLock::new();
    DIR.get_or_init(|| {
        let dir = fmi_host::build_cdylibs(&["fluid_fmu", "structure_fmu", "membrane_fmu"])
            .unwrap_or_else(|e| panic!("{e}"));
        std::env::set_var(master::pack::LIB_DIR_VAR, &dir);
        dir
    })
}

/// `bubble-cosim` as a command with the FMU libraries found ([`fmu_libs`]).
pub fn cosim_command() -> Command {
    fmu_libs();
    Command::new(env!("CARGO_BIN_EXE_bubble-cosim"))
}

/// Run `bubble-cosim` in the workspace root.
pub fn cosim(args: &[&str]) -> std::process::Output {
    cosim_command()
        .current_dir(root())
        .args(args)
        .output()
        .expect("run bubble-cosim")
}

/// Run `bubble-cosim args` in the workspace root, assert that it exits with `code` and that its
/// stderr says every one of `says`; its stderr.
pub fn exits_with(code: i32, args: &[&str], says: &[&str]) -> String {
    let o = cosim(args);
    let err = String::from_utf8_lossy(&o.stderr).into_owned();
    assert_eq!(o.status.code(), Some(code), "{args:?}: {err}");
    for s in says {
        assert!(err.contains(s), "{args:?}: no {s:?} in: {err}");
    }
    err
}

/// The summary.json of the run in `dir`, parsed.
pub fn summary(dir: &Path) -> serde_json::Value {
    let text = std::fs::read_to_string(dir.join("summary.json")).expect("summary.json");
    serde_json::from_str(&text).expect("summary.json is JSON")
}

/// A fresh, empty folder under the temporary folder, named after the test and the process.
pub fn fresh_dir(prefix: &str, name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("{prefix}-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// Send `signal` ("TERM", "INT") to process `pid` with the shell's builtin `kill` (no procps
/// needed on a minimal machine).
pub fn send_signal(pid: u32, signal: &str) {
    let st = Command::new("sh")
        .args(["-c", &format!("kill -{signal} {pid}")])
        .status()
        .expect("run sh");
    assert!(st.success(), "kill -{signal} {pid}");
}

/// Send `signal` to every process of the group `pgid` (as a terminal's Ctrl-C does).
pub fn send_signal_to_group(pgid: u32, signal: &str) {
    let st = Command::new("sh")
        .args(["-c", &format!("kill -{signal} -{pgid}")])
        .status()
        .expect("run sh");
    assert!(st.success(), "kill -{signal} -{pgid}");
}

/// Start `bubble-cosim` in the workspace root with its own `TMPDIR` (where the FMUs unpack),
/// stdout discarded and stderr piped, for tests that signal or race running processes.
pub fn spawn_cosim<S: AsRef<std::ffi::OsStr>>(args: &[S], tmpdir: &Path) -> std::process::Child {
    cosim_command()
        .current_dir(root())
        .env("TMPDIR", tmpdir)
        .args(args)
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("spawn bubble-cosim")
}
