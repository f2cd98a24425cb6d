//! The output folder of a run, written so that results are never lost, mixed or written where
//! the user did not point.
//!
//! A run writes into a fresh staging folder `<out>.partial` beside the chosen folder `<out>`
//! (history.csv streams into it step by step, so a run killed by SIGKILL keeps its finished steps
//! there), and only a run that ended (at its end, at a named stop, interrupted) replaces `<out>`
//! with it ([`RunDir::commit`]). A run that fails or is refused removes its staging folder and
//! leaves the previous results as they were. `<out>` is replaced only if it is new, empty, or
//! holds nothing but what a run writes ([`is_run_output`]): a folder with other files is refused,
//! so no user file is ever deleted.

use std::path::{Component, Path, PathBuf};

/// Marks a folder as written by bubble-cosim (the staging folder, and the run folder it becomes).
pub const MARKER: &str = ".bubble-cosim-run";

/// The default output folder `out/<name>` of a case or pair, refused unless `name` is one plain
/// path component (no separator, no `..`, not absolute): whatever the name, the path stays inside
/// `out/`.
pub fn default_out(name: &str) -> Result<PathBuf, String> {
    plain_name(name).map(|n| Path::new("out").join(n))
}

/// `name` if it is one plain path component (a file or folder name that stays in the folder it
/// is joined to), else why not.
pub fn plain_name(name: &str) -> Result<&str, String> {
    let mut parts = Path::new(name).components();
    match (parts.next(), parts.next()) {
        (Some(Component::Normal(_)), None) if !name.contains(['/', '\\']) => Ok(name),
        _ => Err(format!(
            "\"{name}\" is not a plain file name (it would leave the output folder)"
        )),
    }
}

/// Whether an entry of an existing output folder is something a run writes (and may replace).
pub fn is_run_output(name: &str, is_dir: bool) -> bool {
    if is_dir {
        return name == "fmus" || name == "vtk";
    }
    matches!(
        name,
        MARKER
            | "summary.json"
            | "history.csv"
            | "profiles.csv"
            | "interface_loads.csv"
            | "element_stress.csv"
            | "frames.csv"
            | "animation.gif"
    ) || name.ends_with(".png")
        || name.ends_with(".tmp")
}

/// Why a run may not write into a folder.
#[derive(Debug, thiserror::Error)]
pub enum RunDirError {
    /// The folder holds files a run does not write (a user's folder): refused, nothing touched.
    #[error("{dir} holds {entry}, which a run does not write: choose a new or empty folder (--out), a run replaces its output folder whole")]
    Foreign { dir: String, entry: String },
    /// The path has no folder name (`/`, `..`).
    #[error("--out {0}: not a folder name")]
    NoName(String),
    #[error("{0}")]
    Io(String),
}

fn io(what: &str, p: &Path, e: std::io::Error) -> RunDirError {
    RunDirError::Io(format!("{what} {}: {e}", p.display()))
}

/// The first entry of `dir` that is not a run's output, if any (`None` for a missing folder).
fn foreign_entry(dir: &Path) -> Result<Option<String>, RunDirError> {
    let entries = match std::fs::read_dir(dir) {
        Ok(e) => e,
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(None),
        Err(e) if e.kind() == std::io::ErrorKind::NotADirectory => {
            return Ok(Some(dir.display().to_string()))
        }
        Err(e) => return Err(io("reading", dir, e)),
    };
    for e in entries {
        let e = e.map_err(|e| io("reading", dir, e))?;
        let name = e.file_name().to_string_lossy().into_owned();
        let is_dir = e.file_type().map(|t| t.is_dir()).unwrap_or(false);
        if !is_run_output(&name, is_dir) {
            return Ok(Some(name));
        }
    }
    Ok(None)
}

/// A run's staging folder; removed on drop unless [`commit`](Self::commit)ted.
#[derive(Debug)]
pub struct RunDir {
    out: PathBuf,
    staging: PathBuf,
    committed: bool,
}

impl RunDir {
    /// Check that `out` may be replaced by a run, and create the fresh staging folder beside it
    /// (a stale one left by a killed run, recognised by its [`MARKER`], is removed first).
    pub fn create(out: &Path) -> Result<RunDir, RunDirError> {
        let out = std::path::absolute(out).map_err(|e| io("resolving", out, e))?;
        let name = match out.components().next_back() {
            Some(Component::Normal(n)) => n.to_owned(),
            _ => return Err(RunDirError::NoName(out.display().to_string())),
        };
        if let Some(entry) = foreign_entry(&out)? {
            return Err(RunDirError::Foreign {
                dir: out.display().to_string(),
                entry,
            });
        }
        let mut staging_name = name;
        staging_name.push(".partial");
        let staging = out.with_file_name(staging_name);
        if staging.exists() {
            if !staging.join(MARKER).exists() {
                return Err(RunDirError::Foreign {
                    dir: staging.display().to_string(),
                    entry: "files not written by a run (the run's staging folder has this name)"
                        .into(),
                });
            }
            std::fs::remove_dir_all(&staging).map_err(|e| io("removing", &staging, e))?;
        }
        std::fs::create_dir_all(&staging).map_err(|e| io("creating", &staging, e))?;
        std::fs::write(staging.join(MARKER), b"bubble-cosim run folder\n")
            .map_err(|e| io("writing into", &staging, e))?;
        Ok(RunDir {
            out,
            staging,
            committed: false,
        })
    }

    /// Where the run writes (the staging folder).
    pub fn path(&self) -> &Path {
        &self.staging
    }

    /// The folder the results end up in.
    pub fn out(&self) -> &Path {
        &self.out
    }

    /// Replace the output folder by the staging folder (the run is complete). The old folder is
    /// checked again (a user may have put a file into it meanwhile: then the results stay in the
    /// staging folder and the error says where).
    pub fn commit(mut self) -> Result<PathBuf, RunDirError> {
        if let Some(entry) = foreign_entry(&self.out)? {
            self.committed = true; // keep the staging folder: it holds the results
            return Err(RunDirError::Foreign {
                dir: format!(
                    "{} (the results are in {})",
                    self.out.display(),
                    self.staging.display()
                ),
                entry,
            });
        }
        if self.out.exists() {
            std::fs::remove_dir_all(&self.out).map_err(|e| io("removing", &self.out, e))?;
        }
        std::fs::rename(&self.staging, &self.out).map_err(|e| io("renaming", &self.staging, e))?;
        self.committed = true;
        Ok(self.out.clone())
    }
}

impl Drop for RunDir {
    fn drop(&mut self) {
        if !self.committed {
            let _ = std::fs::remove_dir_all(&self.staging);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn tmp(name: &str) -> PathBuf {
        let d = std::env::temp_dir().join(format!("bcosim-rundir-{name}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&d);
        std::fs::create_dir_all(&d).unwrap();
        d
    }

    #[test]
    fn names_that_leave_out_are_refused() {
        for bad in ["../x", "../../x", "/abs", "a/b", "..", ".", "", "a\\b"] {
            assert!(default_out(bad).is_err(), "{bad:?}");
        }
        assert_eq!(
            default_out("rigid_wall").unwrap(),
            Path::new("out/rigid_wall")
        );
    }

    #[test]
    fn a_commit_replaces_a_previous_run_and_a_failed_run_leaves_it() {
        let root = tmp("commit");
        let out = root.join("case");
        std::fs::create_dir_all(out.join("fmus")).unwrap();
        std::fs::write(out.join("history.csv"), "old").unwrap();
        std::fs::write(out.join("poles.png"), "old").unwrap();
        // A failed run: the staging folder goes, the old results stay.
        {
            let d = RunDir::create(&out).unwrap();
            std::fs::write(d.path().join("history.csv"), "new").unwrap();
        }
        assert!(!root.join("case.partial").exists());
        assert_eq!(
            std::fs::read_to_string(out.join("history.csv")).unwrap(),
            "old"
        );
        // A complete run replaces the folder whole (no old plot survives).
        let d = RunDir::create(&out).unwrap();
        std::fs::write(d.path().join("history.csv"), "new").unwrap();
        d.commit().unwrap();
        assert_eq!(
            std::fs::read_to_string(out.join("history.csv")).unwrap(),
            "new"
        );
        assert!(!out.join("poles.png").exists());
        assert!(out.join(MARKER).exists());
    }

    #[test]
    fn a_folder_with_other_files_is_refused_and_untouched() {
        let root = tmp("foreign");
        std::fs::write(root.join("notes.txt"), "mine").unwrap();
        let e = RunDir::create(&root).unwrap_err();
        assert!(e.to_string().contains("notes.txt"), "{e}");
        assert_eq!(
            std::fs::read_to_string(root.join("notes.txt")).unwrap(),
            "mine"
        );
        // A stale staging folder without the marker is not ours either.
        let out = root.join("case");
        std::fs::create_dir_all(root.join("case.partial")).unwrap();
        assert!(RunDir::create(&out).is_err());
        assert!(root.join("case.partial").exists());
    }
}
