//! `bubble-cosim pack`: the scene's FMUs (and SSP file) into a folder, replacing only files an
//! earlier `pack` wrote there.

use super::Failure;
use anyhow::Context;
use master::run_dir::{self, manifest, OutLock, RunDirError, PACK_MANIFEST};
use std::path::Path;
use std::time::Duration;

/// The staging folder inside the pack folder (hidden; the lock keeps it to one process).
const STAGING: &str = ".bubble-cosim-pack.partial";

/// Remove the staging folder left by a pack that was killed, if it holds only what pack writes.
fn remove_stale(staging: &Path) -> Result<(), Failure> {
    let entries = manifest::walk(staging, "")?;
    if let Some(e) = entries
        .iter()
        .find(|e| ![".fmu", ".ssp", ".tmp"].iter().any(|x| e.ends_with(x)))
    {
        return Err(Failure::Scene(format!(
            "{} holds {e}, which pack does not write: move it away",
            staging.display()
        )));
    }
    if !entries.is_empty() || staging.exists() {
        std::fs::remove_dir_all(staging)
            .with_context(|| format!("removing {}", staging.display()))?;
    }
    Ok(())
}

/// Pack the planned scene into `out` (locked meanwhile): into a staging folder first, then each file
/// moved into `out`. A file of the same name that no earlier pack listed in `out`'s manifest
/// ([`PACK_MANIFEST`]; a folder packed by an earlier version has none) is refused with exit 2
/// before any file moves, so a user's FMU is never overwritten.
pub(crate) fn pack(
    plan: &master::plan::Plan,
    out: &Path,
    version: fmi2_slave::description::FmiVersion,
) -> Result<master::pack::Packed, Failure> {
    let out = run_dir::resolve_out(out)?;
    let _lock = OutLock::acquire(&out, "bubble-cosim pack", Duration::ZERO)?;
    std::fs::create_dir_all(&out)
        .map_err(|e| RunDirError::Unwritable(format!("{}: {e}", out.display())))?;
    let mut files = match manifest::read(&out, PACK_MANIFEST)? {
        manifest::Read::Some(m) => m.files,
        _ => Default::default(),
    };
    let staging = out.join(STAGING);
    remove_stale(&staging)?;
    let removed = master::cleanup::register(staging.clone());
    let result = (|| {
        let staged = master::pack::pack(plan, &staging, version)?;
        let mut moves = Vec::new();
        for f in &staged.files {
            let name = f
                .file_name()
                .expect("pack writes files")
                .to_string_lossy()
                .into_owned();
            let target = out.join(&name);
            if std::fs::symlink_metadata(&target).is_ok() && !files.contains(&name) {
                return Err(Failure::Scene(format!(
                    "{} exists and was not written by bubble-cosim pack (it is not in {}): \
                     move it away or choose another --out",
                    target.display(),
                    out.join(PACK_MANIFEST).display()
                )));
            }
            moves.push((f.clone(), target, name));
        }
        let mut written = Vec::new();
        for (from, to, name) in moves {
            std::fs::rename(&from, &to).with_context(|| format!("moving {}", to.display()))?;
            files.insert(name);
            written.push(to);
        }
        manifest::write(&out, PACK_MANIFEST, "pack", files.clone())?;
        Ok(master::pack::Packed {
            files: written,
            no_ssp: staged.no_ssp,
        })
    })();
    let _ = std::fs::remove_dir_all(&staging);
    drop(removed);
    result
}
