//! The manifest of a folder bubble-cosim writes: the list of every file and folder it wrote
//! there, so that only those are ever replaced. A run writes it into its folder when the folder
//! is complete ([`super::RunDir::commit`]); a sweep lists its table and plots, `pack` its FMUs and
//! SSP file. A folder without a manifest (written by an earlier version, which kept none, or not
//! by bubble-cosim) is never replaced: the user decides what happens to it.

use super::{io, RunDirError};
use serde::{Deserialize, Serialize};
use std::collections::BTreeSet;
use std::path::Path;

/// The version of the manifest format (an earlier version wrote a one-line marker instead).
const FORMAT: u32 = 2;

#[derive(Debug, Default, Serialize, Deserialize)]
pub struct Manifest {
    /// What wrote the folder: "run", "sweep", "pack" (or "staging": a run's staging folder).
    pub written_by: String,
    pub format: u32,
    /// Paths relative to the folder, `/`-separated; a folder ends with `/`.
    pub files: BTreeSet<String>,
}

/// What a folder's manifest file says.
#[derive(Debug)]
pub enum Read {
    /// No manifest file.
    None,
    /// A manifest file of another format (an earlier version's marker).
    Old,
    Some(Manifest),
}

/// The manifest file `name` of folder `dir`.
pub fn read(dir: &Path, name: &str) -> Result<Read, RunDirError> {
    let path = dir.join(name);
    match std::fs::read(&path) {
        Ok(bytes) => Ok(match serde_json::from_slice::<Manifest>(&bytes) {
            Ok(m) if m.format == FORMAT => Read::Some(m),
            _ => Read::Old,
        }),
        Err(e)
            if matches!(
                e.kind(),
                std::io::ErrorKind::NotFound | std::io::ErrorKind::NotADirectory
            ) =>
        {
            Ok(Read::None)
        }
        Err(e) => Err(io("reading", &path, e)),
    }
}

/// Write the manifest file `name` of `dir` (atomically).
pub fn write(
    dir: &Path,
    name: &str,
    written_by: &str,
    files: BTreeSet<String>,
) -> Result<(), RunDirError> {
    let m = Manifest {
        written_by: written_by.into(),
        format: FORMAT,
        files,
    };
    let text = serde_json::to_string_pretty(&m).expect("a manifest serialises");
    let path = dir.join(name);
    crate::output::write_atomic(&path, text.as_bytes()).map_err(|e| io("writing", &path, e))
}

/// Every entry under `dir` (recursively, symbolic links not followed), relative and
/// `/`-separated, folders ending with `/`, in a stable order; the top-level entry `skip` (the
/// manifest itself) left out. A missing folder has none.
pub fn walk(dir: &Path, skip: &str) -> Result<Vec<String>, RunDirError> {
    fn rec(dir: &Path, prefix: &str, out: &mut Vec<String>) -> Result<(), RunDirError> {
        let mut entries: Vec<_> = std::fs::read_dir(dir)
            .map_err(|e| io("reading", dir, e))?
            .collect::<Result<_, _>>()
            .map_err(|e| io("reading", dir, e))?;
        entries.sort_by_key(|e| e.file_name());
        for e in entries {
            let name = format!("{prefix}{}", e.file_name().to_string_lossy());
            let is_dir = e.file_type().map(|t| t.is_dir()).unwrap_or(false);
            if is_dir {
                out.push(format!("{name}/"));
                rec(&e.path(), &format!("{name}/"), out)?;
            } else {
                out.push(name);
            }
        }
        Ok(())
    }
    let mut out = Vec::new();
    match std::fs::symlink_metadata(dir) {
        Ok(m) if m.is_dir() => rec(dir, "", &mut out)?,
        Ok(_) => return Err(RunDirError::NotAFolder(dir.display().to_string())),
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(out),
        Err(e) => return Err(io("reading", dir, e)),
    }
    out.retain(|p| p != skip);
    Ok(out)
}
