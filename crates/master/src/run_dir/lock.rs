//! The lock of a live output folder: one process at a time writes into `DIR` (and its staging
//! folder), every other `run`, `couple`, `sweep` or `pack` into it is refused naming the process
//! that holds it.
//!
//! The lock is an advisory lock (`flock`, [`std::fs::File::try_lock`]) on the hidden file
//! `.DIR.lock` beside `DIR`: not inside it, since a run replaces `DIR` (and its staging folder)
//! by a rename, and a lock on a file inside would not follow the folder's name. The kernel
//! releases the lock when its holder dies, whatever kills it, so a lock is never stale; the file
//! holds the holder's pid and command, for the message of the process refused. The holder
//! removes the file while it still holds the lock; a process that locked a file that was removed
//! meanwhile (it opened it before the removal) sees that the path no longer names the file it
//! locked, and tries again with the path's new file, so two processes never both hold the lock.

use super::{io, sibling_name, RunDirError};
use std::fs::{File, OpenOptions, TryLockError};
use std::io::{Read, Write};
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

/// The lock of one output folder, held until dropped (the lock file is removed then).
#[derive(Debug)]
pub struct OutLock {
    path: PathBuf,
    /// Open (and locked) until dropped, after its removal in `drop`.
    _file: File,
    _removed_on_exit: crate::cleanup::Registered,
}

/// The lock file of folder `dir` (absolute, resolved): `.NAME.lock` beside it (hash-shortened
/// for a long name), or `.bubble-cosim.lock` inside a folder without a name (`/`).
pub fn lock_path(dir: &Path) -> PathBuf {
    match (dir.parent(), dir.file_name()) {
        (Some(parent), Some(name)) => parent.join(sibling_name(".", name, ".lock")),
        _ => dir.join(".bubble-cosim.lock"),
    }
}

/// Whether `path` still names the file `file` is open on.
fn same_file(file: &File, path: &Path) -> bool {
    #[cfg(unix)]
    {
        use std::os::unix::fs::MetadataExt;
        match (file.metadata(), std::fs::metadata(path)) {
            (Ok(a), Ok(b)) => a.dev() == b.dev() && a.ino() == b.ino(),
            _ => false,
        }
    }
    #[cfg(not(unix))]
    {
        let _ = (file, path);
        true
    }
}

/// Who holds the lock of `path`: "process PID (COMMAND)", as its holder wrote it.
fn holder(path: &Path) -> String {
    // The holder writes its pid right after it locks: a reader in between sees an empty file.
    for _ in 0..20 {
        let mut text = String::new();
        if let Ok(mut f) = File::open(path) {
            let _ = f.read_to_string(&mut text);
        }
        let mut lines = text.lines();
        if let (Some(pid), what) = (lines.next().filter(|p| !p.is_empty()), lines.next()) {
            return format!("process {pid} ({})", what.unwrap_or("bubble-cosim"));
        }
        std::thread::sleep(Duration::from_millis(10));
    }
    "another process".into()
}

impl OutLock {
    /// Lock folder `dir` (absolute and resolved, [`super::resolve_out`]) for `what` (the command,
    /// "bubble-cosim run"), waiting at most `wait` for another holder to end; the parent folder
    /// must exist. Held by another process after `wait`: [`RunDirError::Busy`] naming it.
    pub fn acquire(dir: &Path, what: &str, wait: Duration) -> Result<OutLock, RunDirError> {
        let path = lock_path(dir);
        let deadline = Instant::now() + wait;
        loop {
            let file = OpenOptions::new()
                .read(true)
                .write(true)
                .create(true)
                .truncate(false)
                .open(&path)
                .map_err(|e| RunDirError::Unwritable(format!("{}: {e}", path.display())))?;
            match file.try_lock() {
                Ok(()) if same_file(&file, &path) => {
                    let removed = crate::cleanup::register(path.clone());
                    let mut f = &file;
                    let id = format!("{}\n{what}\n", std::process::id());
                    file.set_len(0)
                        .and_then(|()| f.write_all(id.as_bytes()))
                        .map_err(|e| io("writing", &path, e))?;
                    return Ok(OutLock {
                        path,
                        _file: file,
                        _removed_on_exit: removed,
                    });
                }
                // its holder removed it meanwhile: lock the path's new file
                Ok(()) => continue,
                Err(TryLockError::WouldBlock) if Instant::now() < deadline => {
                    std::thread::sleep(Duration::from_millis(50));
                }
                Err(TryLockError::WouldBlock) => {
                    return Err(RunDirError::Busy {
                        dir: dir.display().to_string(),
                        holder: holder(&path),
                    })
                }
                Err(TryLockError::Error(e)) => return Err(io("locking", &path, e)),
            }
        }
    }

    /// The lock file.
    pub fn path(&self) -> &Path {
        &self.path
    }
}

impl Drop for OutLock {
    fn drop(&mut self) {
        // removed while still locked (the file closes after this): see the module comment
        let _ = std::fs::remove_file(&self.path);
    }
}
