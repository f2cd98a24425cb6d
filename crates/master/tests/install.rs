//! `bubble-cosim` outside its source tree: a copied or installed binary finds the FMU libraries
//! in its documented search order and never runs cargo; a missing library is the user's to
//! provide (exit 2, naming the file, the folders searched and how to build it).

mod common;
use common::{cli, fmu_libs, root, stderr};
use std::path::{Path, PathBuf};
use std::process::Command;

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("bcosim-install-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// A copy of the test build of `bubble-cosim` at `dir/bin/bubble-cosim`.
fn copied_binary(dir: &Path) -> PathBuf {
    let bin = dir.join("bin");
    std::fs::create_dir_all(&bin).unwrap();
    let exe = bin.join("bubble-cosim");
    std::fs::copy(env!("CARGO_BIN_EXE_bubble-cosim"), &exe).unwrap();
    exe
}

/// `pack {scene} --out {out}` by the copied binary, run in the workspace root with no search
/// variable and a PATH on which no cargo can be found: if it tried to build, it could not.
fn pack_with_copied(exe: &Path, scene: &str, out: &Path) -> std::process::Output {
    Command::new(exe)
        .current_dir(root())
        .args(cli("pack").arg(scene).out(out).words())
        .env_remove(master::pack::LIB_DIR_VAR)
        .env_remove("CARGO")
        .env("PATH", "/nonexistent")
        .output()
        .unwrap()
}

#[test]
fn a_binary_without_its_libraries_exits_2_naming_the_file_and_the_build() {
    let d = tmp("missing");
    let exe = copied_binary(&d);
    let out = d.join("fmus");
    let o = pack_with_copied(&exe, "scenes/rigid_wall.toml", &out);
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "stderr: {err}");
    assert!(err.contains("libfluid_fmu.so"), "{err}");
    assert!(err.contains("cargo build --release -p fluid_fmu"), "{err}");
    assert!(err.contains(&d.join("bin").display().to_string()), "{err}");
    assert!(
        err.contains(&d.join("lib/bubble-cosim").display().to_string()),
        "{err}"
    );
    assert!(err.contains(master::pack::LIB_DIR_VAR), "{err}");
    assert!(!out.join("bubble_fluid.fmu").exists());

    // a search variable that names a folder without the library: that folder alone is named
    let empty = tmp("empty-libs");
    let o = Command::new(&exe)
        .current_dir(root())
        .args(["run", "scenes/rigid_wall.toml", "--no-plots", "--out"])
        .arg(d.join("run"))
        .env(master::pack::LIB_DIR_VAR, &empty)
        .env("PATH", "/nonexistent")
        .output()
        .unwrap();
    let err = stderr(&o);
    assert_eq!(o.status.code(), Some(2), "stderr: {err}");
    assert!(
        err.contains(&format!("looked in {}", empty.display())),
        "{err}"
    );
}

#[test]
fn an_installed_layout_finds_the_libraries_in_prefix_lib() {
    let d = tmp("prefix");
    let exe = copied_binary(&d);
    let lib = d.join("lib/bubble-cosim");
    std::fs::create_dir_all(&lib).unwrap();
    for k in ["fluid_fmu", "structure_fmu", "membrane_fmu"] {
        let f = format!("lib{k}.so");
        std::fs::copy(fmu_libs().join(&f), lib.join(&f)).unwrap();
    }
    let out = d.join("fmus");
    let o = pack_with_copied(&exe, "scenes/membrane_dz.toml", &out);
    assert!(o.status.success(), "stderr: {}", stderr(&o));
    for f in [
        "bubble_fluid.fmu",
        "bubble_structure.fmu",
        "membrane_dz.ssp",
    ] {
        assert!(out.join(f).is_file(), "{f} missing");
    }
}

#[test]
fn version_is_the_crate_version() {
    let o = common::cosim(&["--version"]);
    assert!(o.status.success());
    assert_eq!(
        String::from_utf8_lossy(&o.stdout).trim(),
        format!("bubble-cosim {}", env!("CARGO_PKG_VERSION"))
    );
}
