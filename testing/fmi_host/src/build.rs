//! Building the workspace's FMU libraries for tests. Only test code builds: the product
//! (`bubble-cosim`, `fmu_pack`) finds libraries that were built before it ran.

use std::path::{Path, PathBuf};
use std::process::Command;

/// The workspace root (this crate lives two levels below it).
pub fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .expect("fmi_host sits two levels inside the workspace")
        .to_owned()
}

/// The cargo target directory: `CARGO_TARGET_DIR` or `<workspace>/target`.
pub fn target_dir() -> PathBuf {
    std::env::var_os("CARGO_TARGET_DIR")
        .map(PathBuf::from)
        .unwrap_or_else(|| workspace_root().join("target"))
}

/// Build the workspace in release mode (a no-op for cargo when nothing changed, as after
/// scripts/test.sh's build) and return the folder that holds the `lib<crate>.so` of the cdylib
/// crates `krates`. The whole workspace, not `-p` each crate: a build of some packages alone
/// unifies the dependencies' features differently, so it would rebuild them, and the next
/// workspace build would rebuild them again.
pub fn build_cdylibs(krates: &[&str]) -> Result<PathBuf, String> {
    let cargo = std::env::var("CARGO").unwrap_or_else(|_| "cargo".into());
    let mut cmd = Command::new(cargo);
    cmd.current_dir(workspace_root())
        .args(["build", "--release", "--quiet", "--workspace"])
        .env("CARGO_TARGET_DIR", target_dir());
    let out = cmd
        .output()
        .map_err(|e| format!("running cargo for {krates:?}: {e}"))?;
    if !out.status.success() {
        return Err(format!(
            "building {krates:?} failed: {}",
            String::from_utf8_lossy(&out.stderr)
        ));
    }
    let dir = target_dir().join("release");
    for k in krates {
        let lib = dir.join(format!("lib{k}.so"));
        if !lib.is_file() {
            return Err(format!("{} was not produced", lib.display()));
        }
    }
    Ok(dir)
}

/// Build one cdylib crate (see [`build_cdylibs`]) and return the path of its `lib<crate>.so`.
pub fn build_cdylib(krate: &str) -> Result<PathBuf, String> {
    Ok(build_cdylibs(&[krate])?.join(format!("lib{krate}.so")))
}
