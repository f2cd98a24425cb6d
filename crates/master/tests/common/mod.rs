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
    exited_saying(&cosim(args), code, says, &format!("{args:?}"))
}

/// Assert that `o` exited with `code` and that its stderr says every one of `says` (`what` in
/// the messages); its stderr.
pub fn exited_saying(o: &std::process::Output, code: i32, says: &[&str], what: &str) -> String {
    let err = stderr(o);
    assert_eq!(o.status.code(), Some(code), "{what}: {err}");
    for s in says {
        assert!(err.contains(s), "{what}: no {s:?} in: {err}");
    }
    err
}

/// A finished process's stderr as text.
pub fn stderr(o: &std::process::Output) -> String {
    String::from_utf8_lossy(&o.stderr).into_owned()
}

/// A `bubble-cosim` command line built up word by word, the way the tests vary a scene:
/// `run("scenes/rigid_wall.toml").in_process().no_plots().set("time.max_steps=4").out(&dir)`.
/// The words are what the process gets, in the order they were added.
#[derive(Clone, Debug)]
pub struct Cli {
    words: Vec<String>,
}

/// `bubble-cosim {command}` and nothing else yet.
pub fn cli(command: &str) -> Cli {
    Cli {
        words: vec![command.to_owned()],
    }
}

/// `bubble-cosim run {scene}` (through the FMUs, with plots, until `in_process` / `no_plots`).
pub fn run(scene: &str) -> Cli {
    cli("run").arg(scene)
}

impl Cli {
    /// One more word.
    pub fn arg(mut self, word: &str) -> Self {
        self.words.push(word.to_owned());
        self
    }

    /// More words, in order.
    pub fn args(mut self, words: &[&str]) -> Self {
        self.words.extend(words.iter().map(|w| (*w).to_owned()));
        self
    }

    /// `--set {key_value}`.
    pub fn set(self, key_value: &str) -> Self {
        self.args(&["--set", key_value])
    }

    /// `--set` each of `key_values`, in order.
    pub fn sets(self, key_values: &[&str]) -> Self {
        key_values.iter().fold(self, |c, kv| c.set(kv))
    }

    /// `--in-process`.
    pub fn in_process(self) -> Self {
        self.arg("--in-process")
    }

    /// `--in-process` if `yes`, else through the FMUs.
    pub fn in_process_if(self, yes: bool) -> Self {
        if yes {
            self.in_process()
        } else {
            self
        }
    }

    /// `--no-plots`.
    pub fn no_plots(self) -> Self {
        self.arg("--no-plots")
    }

    /// `--out {dir}`.
    pub fn out(self, dir: &Path) -> Self {
        self.args(&["--out", dir.to_str().expect("a UTF-8 path")])
    }

    /// The words, for a caller that starts the process itself.
    pub fn words(&self) -> Vec<&str> {
        self.words.iter().map(String::as_str).collect()
    }

    /// Run it in the workspace root ([`cosim`]).
    pub fn output(&self) -> std::process::Output {
        cosim(&self.words())
    }

    /// Run it and assert that it exits with `code` (the command line and its stderr in the
    /// message); its output.
    pub fn expect_exit(&self, code: i32) -> std::process::Output {
        let o = self.output();
        assert_eq!(
            o.status.code(),
            Some(code),
            "{:?}: {}",
            self.words,
            stderr(&o)
        );
        o
    }
}

/// A history.csv: its header and its rows as numbers.
pub struct History {
    pub header: Vec<String>,
    pub rows: Vec<Vec<f64>>,
}

impl History {
    /// The history.csv of the run in `dir`.
    pub fn of(dir: &Path) -> History {
        let text = std::fs::read_to_string(dir.join("history.csv")).expect("history.csv");
        let mut lines = text.lines();
        let header = lines
            .next()
            .expect("a header")
            .split(',')
            .map(String::from)
            .collect();
        let rows = lines
            .map(|l| l.split(',').map(|x| x.parse().expect("a number")).collect())
            .collect();
        History { header, rows }
    }

    /// The index of the column `name`.
    pub fn col(&self, name: &str) -> usize {
        self.header
            .iter()
            .position(|h| h == name)
            .unwrap_or_else(|| panic!("no column {name} in {:?}", self.header))
    }

    /// The last row.
    pub fn last(&self) -> &[f64] {
        self.rows.last().expect("a row")
    }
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

/// `kill -{signal} {target}` with the shell's builtin `kill` (no procps needed on a minimal
/// machine): a process id, or a negative one for a process group.
fn shell_kill(target: &str, signal: &str) {
    let st = Command::new("sh")
        .args(["-c", &format!("kill -{signal} {target}")])
        .status()
        .expect("run sh");
    assert!(st.success(), "kill -{signal} {target}");
}

/// Send `signal` ("TERM", "INT") to process `pid`.
pub fn send_signal(pid: u32, signal: &str) {
    shell_kill(&pid.to_string(), signal);
}

/// Send `signal` to every process of the group `pgid` (as a terminal's Ctrl-C does).
pub fn send_signal_to_group(pgid: u32, signal: &str) {
    shell_kill(&format!("-{pgid}"), signal);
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
