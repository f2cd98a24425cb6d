//! The output folder of a run, written so that results are never lost, mixed or written where
//! the user did not point.
//!
//! A run writes into a fresh staging folder `<out>.partial` beside the chosen folder `<out>`
//! (history.csv streams into it step by step, so a run killed by SIGKILL keeps its finished steps
//! there), and only a run that ended (at its end, at a named stop, interrupted) replaces `<out>`
//! with it ([`RunDir::commit`]). A run that fails or is refused removes its staging folder and
//! leaves the previous results as they were. While a run lives, `<out>` is locked ([`OutLock`]):
//! a second process writing into it is refused naming the first. `<out>` is replaced only if it
//! is new, empty, or every entry in it is listed in the [`manifest`] the run that wrote it left
//! there: a folder with any other file, or without a manifest, is refused, so no user file is
//! ever deleted.

mod lock;
pub mod manifest;

pub use lock::{lock_path, OutLock};
use std::ffi::{OsStr, OsString};
use std::path::{Component, Path, PathBuf};
use std::time::Duration;

/// The manifest of a run folder ([`manifest`]; in a staging folder, the mark that a run made it).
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

/// Where a sweep writes the list of its table and plots ([`manifest`]).
pub const SWEEP_MANIFEST: &str = ".bubble-cosim-sweep";
/// Where `pack` writes the list of the FMUs and SSP files it wrote into its folder.
pub const PACK_MANIFEST: &str = ".bubble-cosim-pack";

/// The longest file name the common file systems take (`NAME_MAX`, in bytes).
const NAME_MAX: usize = 255;

/// `prefix + name + suffix` as one file name of at most `NAME_MAX` (255) bytes: a name too long for
/// that keeps its first bytes and gets a hash of the whole name, so a legal folder name of any
/// length has its own staging folder and lock file.
pub fn sibling_name(prefix: &str, name: &OsStr, suffix: &str) -> OsString {
    let bytes = name.as_encoded_bytes();
    if prefix.len() + bytes.len() + suffix.len() <= NAME_MAX {
        let mut s = OsString::from(prefix);
        s.push(name);
        s.push(suffix);
        return s;
    }
    use sha2::Digest;
    let hash: String = sha2::Sha256::digest(bytes)
        .iter()
        .take(8)
        .map(|b| format!("{b:02x}"))
        .collect();
    let lossy = name.to_string_lossy();
    let mut keep = NAME_MAX - prefix.len() - suffix.len() - hash.len() - 1;
    while !lossy.is_char_boundary(keep.min(lossy.len())) {
        keep -= 1;
    }
    let keep = &lossy[..keep.min(lossy.len())];
    OsString::from(format!("{prefix}{keep}-{hash}{suffix}"))
}

/// The staging folder of output folder `out`: `out.partial` beside it (hash-shortened for a long
/// name, [`sibling_name`]).
pub fn staging_path(out: &Path) -> PathBuf {
    match out.file_name() {
        Some(n) => out.with_file_name(sibling_name("", n, ".partial")),
        None => out.join(".partial"),
    }
}

/// Why a run may not write into a folder. Every variant but `Io` is the user's to change (exit 2).
#[derive(Debug, thiserror::Error)]
pub enum RunDirError {
    /// The folder holds files a run did not write (a user's folder): refused, nothing touched.
    #[error("{dir} holds {entry}, which bubble-cosim did not write there: move it away or choose another --out (a run replaces its output folder whole)")]
    Foreign { dir: String, entry: String },
    /// The folder has files but no manifest: an earlier version's folder, or not ours.
    #[error("{dir} holds {entry} and no list of the files bubble-cosim wrote there (a folder written by an earlier version, which kept none, or not by bubble-cosim): nothing in it is replaced; move away what you want to keep and remove the folder, or choose another --out")]
    Unrecorded { dir: String, entry: String },
    /// Another process writes into the folder.
    #[error("--out {dir} is in use by {holder}: wait for it to end, or choose another --out")]
    Busy { dir: String, holder: String },
    /// The path has no folder name (`/`, `..`).
    #[error("--out {0}: not a folder name")]
    NoName(String),
    #[error("--out {0}: not a folder")]
    NotAFolder(String),
    /// `--out` is a symbolic link to nothing.
    #[error("--out {link} is a symbolic link to {target}, which does not exist: create the folder it points to, or choose another --out")]
    Dangling { link: String, target: String },
    /// The folder (or its lock file, beside it) cannot be created or written.
    #[error("--out: cannot write {0}")]
    Unwritable(String),
    #[error("{0}")]
    Io(String),
}

fn io(what: &str, p: &Path, e: std::io::Error) -> RunDirError {
    RunDirError::Io(format!("{what} {}: {e}", p.display()))
}

/// The folder `--out` names, absolute and resolved, before anything is written into it: its
/// parent created and canonical (every spelling of one folder then has the same lock), a
/// symbolic link followed to the folder it points to (the run writes into the target, the link
/// stays); a dangling link, a file, or a path without a folder name is refused.
pub fn resolve_out(out: &Path) -> Result<PathBuf, RunDirError> {
    let abs = std::path::absolute(out).map_err(|e| io("resolving", out, e))?;
    match std::fs::symlink_metadata(&abs) {
        Ok(m) if m.file_type().is_symlink() => {
            return match std::fs::canonicalize(&abs) {
                Ok(t) if t.is_dir() => match t.file_name() {
                    Some(_) => Ok(t),
                    None => Err(RunDirError::NoName(t.display().to_string())),
                },
                Ok(t) => Err(RunDirError::NotAFolder(format!(
                    "{} (a link to {})",
                    abs.display(),
                    t.display()
                ))),
                Err(_) => Err(RunDirError::Dangling {
                    link: abs.display().to_string(),
                    target: std::fs::read_link(&abs)
                        .map(|t| t.display().to_string())
                        .unwrap_or_else(|_| "?".into()),
                }),
            };
        }
        Ok(m) if !m.is_dir() => return Err(RunDirError::NotAFolder(abs.display().to_string())),
        _ => {}
    }
    let (Some(Component::Normal(name)), Some(parent)) =
        (abs.components().next_back(), abs.parent())
    else {
        return Err(RunDirError::NoName(abs.display().to_string()));
    };
    std::fs::create_dir_all(parent)
        .map_err(|e| RunDirError::Unwritable(format!("{}: {e}", parent.display())))?;
    let parent = std::fs::canonicalize(parent).map_err(|e| io("resolving", parent, e))?;
    Ok(parent.join(name))
}

/// Whether `out` (resolved) may be replaced by a run: it is missing or empty, or every entry in
/// it is listed in its manifest. Else the first entry that is not, by name.
fn check_replaceable(out: &Path) -> Result<(), RunDirError> {
    let dir = || out.display().to_string();
    match manifest::read(out, MARKER)? {
        manifest::Read::Some(m) => {
            let foreign: Vec<String> = manifest::walk(out, MARKER)?
                .into_iter()
                .filter(|e| !m.files.contains(e))
                .collect();
            // name a file in a foreign folder rather than the folder
            let first = foreign.iter().find(|e| !e.ends_with('/')).cloned();
            match first.or_else(|| foreign.into_iter().next()) {
                None => Ok(()),
                Some(e) => Err(RunDirError::Foreign {
                    dir: dir(),
                    entry: e.trim_end_matches('/').to_string(),
                }),
            }
        }
        _ => {
            let entries = match std::fs::read_dir(out) {
                Ok(e) => e,
                Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(()),
                Err(e) if e.kind() == std::io::ErrorKind::NotADirectory => {
                    return Err(RunDirError::NotAFolder(dir()))
                }
                Err(e) => return Err(io("reading", out, e)),
            };
            for e in entries {
                let name = e.map_err(|e| io("reading", out, e))?.file_name();
                if name != MARKER {
                    return Err(RunDirError::Unrecorded {
                        dir: dir(),
                        entry: name.to_string_lossy().into_owned(),
                    });
                }
            }
            Ok(())
        }
    }
}

/// Whether `rel` (an entry of a staging folder, as [`manifest::walk`] names it) is something a
/// run writes there: the result files, plots, temporary files of its atomic writes, `fmus/`,
/// `vtk/` and the error estimate's level folders. A stale staging folder is removed only if
/// everything in it is.
fn is_staging_entry(rel: &str) -> bool {
    let is_dir = rel.ends_with('/');
    let parts: Vec<&str> = rel.trim_end_matches('/').split('/').collect();
    let is_level = |l: &str| matches!(l, "level1" | "level2" | "level1.partial" | "level2.partial");
    let hidden_tmp = |f: &str| f.starts_with('.') && f.ends_with(".tmp");
    let mut p = &parts[..];
    // error_estimate/levelK/ holds a run folder (or its staging folder) of its own
    while let ["error_estimate", rest @ ..] = p {
        match rest {
            [] => return is_dir,
            [l] if is_dir => return is_level(l),
            [l] => return matches!(*l, ".level1.lock" | ".level2.lock") || hidden_tmp(l),
            [l, inner @ ..] if is_level(l) => p = inner,
            _ => return false,
        }
    }
    let ext = |f: &str, exts: &[&str]| exts.iter().any(|x| f.ends_with(x)) || hidden_tmp(f);
    match p {
        [name] if is_dir => matches!(*name, "fmus" | "vtk"),
        [name] => {
            matches!(
                *name,
                MARKER
                    | "summary.json"
                    | "history.csv"
                    | "profiles.csv"
                    | "interface_loads.csv"
                    | "element_stress.csv"
                    | "frames.csv"
                    | "animation.gif"
            ) || ext(name, &[".png"])
        }
        ["fmus", f] => !is_dir && ext(f, &[".fmu", ".ssp"]),
        ["vtk", f] => !is_dir && ext(f, &[".vtp", ".vtu", ".pvd"]),
        _ => false,
    }
}

/// Remove the stale staging folder `staging` (its run is dead: the caller holds the lock) if
/// it is one: it carries the [`MARKER`] and holds nothing but what a run writes there, or it is
/// empty (its run was killed before it marked it). Anything else in it is refused by name and
/// nothing is removed.
fn remove_stale_staging(staging: &Path) -> Result<(), RunDirError> {
    if std::fs::symlink_metadata(staging).is_err() {
        return Ok(());
    }
    let foreign = |entry: String| RunDirError::Foreign {
        dir: format!(
            "{} (the staging folder of a run that ended)",
            staging.display()
        ),
        entry,
    };
    let marker_tmp = format!(".{MARKER}.tmp");
    if !staging.join(MARKER).exists() {
        // a run killed between making the folder and marking it leaves it empty
        if manifest::walk(staging, &marker_tmp)?.is_empty() {
            return std::fs::remove_dir_all(staging).map_err(|e| io("removing", staging, e));
        }
        return Err(foreign(
            "files not written by a run (a run's staging folder has this name)".into(),
        ));
    }
    if let Some(e) = manifest::walk(staging, MARKER)?
        .into_iter()
        .find(|e| !is_staging_entry(e))
    {
        return Err(foreign(e.trim_end_matches('/').to_string()));
    }
    std::fs::remove_dir_all(staging).map_err(|e| io("removing", staging, e))
}

/// Clear what a dead run left of output folder `out` (resolved): its stale staging folder (as
/// [`RunDir::create`] does) and its lock file; `out` itself stays. For a sweep whose case was
/// killed. Refused while another process holds the folder.
pub fn remove_stale(out: &Path) -> Result<(), RunDirError> {
    if !out.parent().is_some_and(Path::exists) {
        return Ok(()); // the case ended before it made its folder's parent
    }
    let _lock = OutLock::acquire(out, "bubble-cosim sweep (clearing a case)", Duration::ZERO)?;
    remove_stale_staging(&staging_path(out))
}

/// A run's staging folder; removed on drop unless [`commit`](Self::commit)ted. The output folder
/// is locked while this lives.
#[derive(Debug)]
pub struct RunDir {
    out: PathBuf,
    staging: PathBuf,
    committed: bool,
    _removed_on_exit: crate::cleanup::Registered,
    _lock: OutLock,
}

impl RunDir {
    /// Lock `out` for `what` (the command; another holder is waited for at most `wait`), check
    /// that it may be replaced by a run, and create the fresh staging folder beside it (a stale
    /// one left by a dead run, recognised by its [`MARKER`] and holding nothing but what a run
    /// writes, is removed first).
    pub fn create(out: &Path, what: &str, wait: Duration) -> Result<RunDir, RunDirError> {
        let out = resolve_out(out)?;
        let lock = OutLock::acquire(&out, what, wait)?;
        check_replaceable(&out)?;
        let staging = staging_path(&out);
        remove_stale_staging(&staging)?;
        let removed = crate::cleanup::register(staging.clone());
        std::fs::create_dir_all(&staging)
            .map_err(|e| RunDirError::Unwritable(format!("{}: {e}", staging.display())))?;
        manifest::write(&staging, MARKER, "staging", Default::default())?;
        Ok(RunDir {
            out,
            staging,
            committed: false,
            _removed_on_exit: removed,
            _lock: lock,
        })
    }

    /// Where the run writes (the staging folder).
    pub fn path(&self) -> &Path {
        &self.staging
    }

    /// The folder the results end up in (resolved: absolute, a symbolic link followed).
    pub fn out(&self) -> &Path {
        &self.out
    }

    /// Replace the output folder by the staging folder (the run is complete), with the manifest
    /// of everything in it. The old folder is checked again (a user may have put a file into it
    /// meanwhile: then the results stay in the staging folder and the error says where).
    pub fn commit(mut self) -> Result<PathBuf, RunDirError> {
        let files = manifest::walk(&self.staging, MARKER)?.into_iter().collect();
        manifest::write(&self.staging, MARKER, "run", files)?;
        if let Err(e) = check_replaceable(&self.out) {
            self.committed = true; // keep the staging folder: it holds the results
            return Err(match e {
                RunDirError::Foreign { dir, entry } | RunDirError::Unrecorded { dir, entry } => {
                    RunDirError::Foreign {
                        dir: format!("{dir} (the results are in {})", self.staging.display()),
                        entry,
                    }
                }
                e => e,
            });
        }
        let name = self.out.file_name().expect("a resolved folder has a name");
        let old = self.out.with_file_name(sibling_name(".", name, ".old"));
        let _old_removed = crate::cleanup::register(old.clone());
        let _ = std::fs::remove_dir_all(&old);
        {
            // an abrupt end waits for the move (cleanup::remove_all)
            let _held = crate::cleanup::hold();
            let had_old = std::fs::symlink_metadata(&self.out).is_ok();
            if had_old {
                std::fs::rename(&self.out, &old).map_err(|e| io("moving", &self.out, e))?;
            }
            if let Err(e) = std::fs::rename(&self.staging, &self.out) {
                if had_old {
                    let _ = std::fs::rename(&old, &self.out);
                }
                return Err(io("renaming", &self.staging, e));
            }
            self.committed = true;
        }
        let _ = std::fs::remove_dir_all(&old);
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

/// The folder of a sweep, locked while the sweep lives. It holds `cases/` (a record and a run
/// folder per case) and the table and plots the sweep writes, listed in its manifest
/// ([`SWEEP_MANIFEST`]): any other entry beside `cases/` that the manifest does not list (all of
/// them, in a folder without a manifest) is refused, so a sweep never overwrites a user's
/// `sweep.csv`.
#[derive(Debug)]
pub struct SweepDir {
    out: PathBuf,
    files: std::collections::BTreeSet<String>,
    _lock: OutLock,
}

impl SweepDir {
    /// Lock and check folder `out` (created if new) for a sweep.
    pub fn open(out: &Path) -> Result<SweepDir, RunDirError> {
        let out = resolve_out(out)?;
        let lock = OutLock::acquire(&out, "bubble-cosim sweep", Duration::ZERO)?;
        let (files, recorded) = match manifest::read(&out, SWEEP_MANIFEST)? {
            manifest::Read::Some(m) => (m.files, true),
            _ => (Default::default(), false),
        };
        let entries = match std::fs::read_dir(&out) {
            Ok(e) => e.collect::<Result<Vec<_>, _>>(),
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(Vec::new()),
            Err(e) => Err(e),
        }
        .map_err(|e| io("reading", &out, e))?;
        for e in entries {
            let name = e.file_name().to_string_lossy().into_owned();
            let is_dir = e.file_type().map(|t| t.is_dir()).unwrap_or(false);
            // cases/ is the records' folder (of an earlier sweep, or of the Dask runner, which
            // writes records before it calls `sweep --gather`); its run folders guard themselves
            if name == SWEEP_MANIFEST
                || (name == "cases" && is_dir)
                || (recorded && files.contains(&name))
            {
                continue;
            }
            let dir = out.display().to_string();
            return Err(if recorded {
                RunDirError::Foreign { dir, entry: name }
            } else {
                RunDirError::Unrecorded { dir, entry: name }
            });
        }
        std::fs::create_dir_all(&out)
            .map_err(|e| RunDirError::Unwritable(format!("{}: {e}", out.display())))?;
        if !recorded {
            manifest::write(&out, SWEEP_MANIFEST, "sweep", Default::default())?;
        }
        Ok(SweepDir {
            out,
            files,
            _lock: lock,
        })
    }

    /// The folder (resolved).
    pub fn path(&self) -> &Path {
        &self.out
    }

    /// List the table and plots the sweep wrote (every file beside `cases/`: the folder is
    /// locked, and held nothing else when it was opened).
    pub fn record(&mut self) -> Result<(), RunDirError> {
        for e in std::fs::read_dir(&self.out).map_err(|e| io("reading", &self.out, e))? {
            let e = e.map_err(|e| io("reading", &self.out, e))?;
            let name = e.file_name().to_string_lossy().into_owned();
            if name != SWEEP_MANIFEST && name != "cases" {
                self.files.insert(name);
            }
        }
        manifest::write(&self.out, SWEEP_MANIFEST, "sweep", self.files.clone())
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

    fn create(out: &Path) -> Result<RunDir, RunDirError> {
        RunDir::create(out, "test", Duration::ZERO)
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
        {
            let d = create(&out).unwrap();
            std::fs::create_dir_all(d.path().join("fmus")).unwrap();
            std::fs::write(d.path().join("history.csv"), "old").unwrap();
            std::fs::write(d.path().join("poles.png"), "old").unwrap();
            d.commit().unwrap();
        }
        // A failed run: the staging folder goes, the old results stay.
        {
            let d = create(&out).unwrap();
            std::fs::write(d.path().join("history.csv"), "new").unwrap();
        }
        assert!(!root.join("case.partial").exists());
        assert_eq!(
            std::fs::read_to_string(out.join("history.csv")).unwrap(),
            "old"
        );
        // A complete run replaces the folder whole (no old plot survives).
        let d = create(&out).unwrap();
        std::fs::write(d.path().join("history.csv"), "new").unwrap();
        d.commit().unwrap();
        assert_eq!(
            std::fs::read_to_string(out.join("history.csv")).unwrap(),
            "new"
        );
        assert!(!out.join("poles.png").exists());
        let manifest::Read::Some(m) = manifest::read(&out, MARKER).unwrap() else {
            panic!("no manifest")
        };
        assert_eq!(m.files.iter().collect::<Vec<_>>(), ["history.csv"]);
        // nothing left beside it: no staging folder, no lock file, no old folder
        let mut left: Vec<_> = std::fs::read_dir(&root)
            .unwrap()
            .map(|e| e.unwrap().file_name())
            .collect();
        left.sort();
        assert_eq!(left, ["case"]);
    }

    #[test]
    fn a_folder_with_other_files_is_refused_and_untouched() {
        let root = tmp("foreign");
        std::fs::write(root.join("notes.txt"), "mine").unwrap();
        let e = create(&root).unwrap_err();
        assert!(e.to_string().contains("notes.txt"), "{e}");
        assert_eq!(
            std::fs::read_to_string(root.join("notes.txt")).unwrap(),
            "mine"
        );
        // A stale staging folder without the marker is not ours either.
        let out = root.join("case");
        std::fs::create_dir_all(root.join("case.partial")).unwrap();
        std::fs::write(root.join("case.partial/mine.txt"), "mine").unwrap();
        assert!(create(&out).is_err());
        assert!(root.join("case.partial/mine.txt").exists());
        // an empty one (its run killed before it marked it) holds nothing to keep
        std::fs::remove_file(root.join("case.partial/mine.txt")).unwrap();
        drop(create(&out).unwrap());
        assert!(!root.join("case.partial").exists());
    }

    #[test]
    fn only_files_in_the_manifest_are_replaced() {
        let root = tmp("manifest");
        let out = root.join("case");
        let d = create(&out).unwrap();
        std::fs::create_dir_all(d.path().join("fmus")).unwrap();
        std::fs::create_dir_all(d.path().join("vtk")).unwrap();
        std::fs::write(d.path().join("history.csv"), "run").unwrap();
        std::fs::write(d.path().join("fmus/bubble_fluid.fmu"), "run").unwrap();
        d.commit().unwrap();
        // names a run could write, but this one did not
        for user in [
            "holiday.png",
            "draft.tmp",
            "fmus/my_own_model.fmu",
            "vtk/experiment_data.vtu",
        ] {
            std::fs::write(out.join(user), "mine").unwrap();
            let e = create(&out).unwrap_err();
            assert!(matches!(e, RunDirError::Foreign { .. }), "{user}: {e}");
            assert!(e.to_string().contains(user), "{user}: {e}");
            assert_eq!(std::fs::read_to_string(out.join(user)).unwrap(), "mine");
            std::fs::remove_file(out.join(user)).unwrap();
        }
        assert!(create(&out).is_ok());
        // a folder of an earlier version (its one-line marker, no manifest) is refused
        std::fs::write(out.join(MARKER), "bubble-cosim run folder\n").unwrap();
        let e = create(&out).unwrap_err();
        assert!(matches!(e, RunDirError::Unrecorded { .. }), "{e}");
        assert!(e.to_string().contains("earlier version"), "{e}");
    }

    #[test]
    fn a_stale_staging_folder_with_a_users_file_is_kept() {
        let root = tmp("stale");
        let out = root.join("case");
        let staging = root.join("case.partial");
        std::fs::create_dir_all(staging.join("fmus")).unwrap();
        std::fs::write(staging.join(MARKER), "bubble-cosim run folder\n").unwrap();
        std::fs::write(staging.join("history.csv"), "rows").unwrap();
        std::fs::write(staging.join("fmus/bubble_fluid.fmu"), "fmu").unwrap();
        std::fs::write(staging.join("thesis.tex"), "mine").unwrap();
        let e = create(&out).unwrap_err();
        assert!(e.to_string().contains("thesis.tex"), "{e}");
        assert_eq!(
            std::fs::read_to_string(staging.join("thesis.tex")).unwrap(),
            "mine"
        );
        std::fs::remove_file(staging.join("thesis.tex")).unwrap();
        // only a run's files: the dead run's staging folder is cleared
        drop(create(&out).unwrap());
        assert!(!staging.exists());
    }

    #[test]
    fn a_live_folder_is_refused_naming_its_process() {
        let root = tmp("lock");
        let out = root.join("case");
        let d = create(&out).unwrap();
        let e = create(&out).unwrap_err();
        let msg = e.to_string();
        assert!(matches!(e, RunDirError::Busy { .. }), "{msg}");
        assert!(
            msg.contains(&format!("process {}", std::process::id())),
            "{msg}"
        );
        // the other process's staging folder is left alone
        assert!(d.path().join(MARKER).exists());
        // another spelling of the same folder has the same lock
        let e = create(&root.join("x/../case")).map(|_| ()).unwrap_err();
        assert!(matches!(e, RunDirError::Busy { .. }), "{e}");
        drop(d);
        drop(create(&out).unwrap());
    }

    #[test]
    fn long_names_and_symbolic_links() {
        let root = tmp("names");
        // a legal 250-byte name: its staging folder and lock file fit in NAME_MAX
        let out = root.join("n".repeat(250));
        let d = create(&out).unwrap();
        assert!(d.path().file_name().unwrap().len() <= NAME_MAX);
        d.commit().unwrap();
        assert!(out.join(MARKER).exists());
        // a link to an empty folder: the run writes into the target, the link stays a link
        let target = root.join("target");
        std::fs::create_dir_all(&target).unwrap();
        let link = root.join("link");
        std::os::unix::fs::symlink(&target, &link).unwrap();
        let d = create(&link).unwrap();
        std::fs::write(d.path().join("history.csv"), "rows").unwrap();
        d.commit().unwrap();
        assert!(std::fs::symlink_metadata(&link)
            .unwrap()
            .file_type()
            .is_symlink());
        assert!(target.join("history.csv").exists());
        // a dangling link is refused before anything is written
        let dangling = root.join("dangling");
        std::os::unix::fs::symlink(root.join("nowhere"), &dangling).unwrap();
        let e = create(&dangling).unwrap_err();
        assert!(matches!(e, RunDirError::Dangling { .. }), "{e}");
        assert!(!root.join("nowhere").exists());
    }
}
