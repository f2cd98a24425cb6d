//! What a process removes when it has to end at once (a second SIGINT / SIGTERM / SIGHUP, the
//! sweep that started it gone): its staging folder, the FMUs' unpacked folders, its lock files.
//!
//! Each is registered while it exists ([`register`]; the value returned deregisters it when
//! dropped, when its owner removed it or moved it into place). [`remove_all`] removes what is
//! registered; a folder that moves into place ([`crate::run_dir::RunDir::commit`]) moves while it
//! holds [`hold`], so an abrupt end never removes a folder halfway through its move. This is the
//! master's one piece of process-wide state besides the FMU message log: it never changes a
//! result, it only says what is left behind.

use std::path::PathBuf;
use std::sync::atomic::{AtomicU64, Ordering};
use std::sync::{Mutex, MutexGuard};

static PATHS: Mutex<Vec<(u64, PathBuf)>> = Mutex::new(Vec::new());
static NEXT: AtomicU64 = AtomicU64::new(0);

fn paths() -> MutexGuard<'static, Vec<(u64, PathBuf)>> {
    PATHS.lock().unwrap_or_else(|e| e.into_inner())
}

/// A path removed by [`remove_all`] until this is dropped.
#[derive(Debug)]
pub struct Registered(u64);

/// Register `path` (a file or a folder) to be removed if the process ends at once.
pub fn register(path: PathBuf) -> Registered {
    let id = NEXT.fetch_add(1, Ordering::Relaxed);
    paths().push((id, path));
    Registered(id)
}

impl Drop for Registered {
    fn drop(&mut self) {
        paths().retain(|(id, _)| *id != self.0);
    }
}

/// Held while a registered folder moves into place: [`remove_all`] waits for it.
pub fn hold() -> MutexGuard<'static, Vec<(u64, PathBuf)>> {
    paths()
}

/// Remove every registered path (the process is about to end without running its destructors).
pub fn remove_all() {
    let held = paths();
    for (_, p) in held.iter().rev() {
        match std::fs::symlink_metadata(p) {
            Ok(m) if m.is_dir() => {
                // moved aside first: another thread still writing by the old path then creates
                // nothing in the folder being removed
                let name = p.file_name().unwrap_or_default().to_string_lossy();
                let aside = p.with_file_name(format!(".{name}.removing"));
                match std::fs::rename(p, &aside) {
                    Ok(()) => {
                        let _ = std::fs::remove_dir_all(&aside);
                    }
                    Err(_) => {
                        let _ = std::fs::remove_dir_all(p);
                    }
                }
            }
            Ok(_) => {
                let _ = std::fs::remove_file(p);
            }
            Err(_) => {}
        }
    }
    // kept locked: nothing registers or moves after this
    std::mem::forget(held);
}
