// Link the FMU's shared library with the export layer's version script
// (`crates/fmi2_slave/exports.map`: only the fmi2* functions are dynamic symbols) and, in release
// builds, without its symbol table (`--strip-all`; the dynamic fmi2* symbols stay).
// `CARGO_PROFILE_RELEASE_STRIP=none` keeps the symbol table for profiles with `perf`
// (Cargo.toml's release profile). Every FMU crate's build.rs is this file, `include!`d.
use std::path::PathBuf;

fn main() {
    let dir = PathBuf::from(std::env::var_os("CARGO_MANIFEST_DIR").expect("set by cargo"));
    let map = dir
        .ancestors()
        .flat_map(|d| [d.join("fmi2_slave"), d.join("crates/fmi2_slave")])
        .map(|d| d.join("exports.map"))
        .find(|m| m.is_file())
        .expect("crates/fmi2_slave/exports.map in the workspace");
    println!("cargo:rerun-if-changed={}", map.display());
    println!("cargo:rerun-if-env-changed=CARGO_PROFILE_RELEASE_STRIP");
    println!(
        "cargo:rustc-cdylib-link-arg=-Wl,--version-script={}",
        map.display()
    );
    let release = std::env::var("PROFILE").as_deref() == Ok("release");
    let keep = std::env::var("CARGO_PROFILE_RELEASE_STRIP").as_deref() == Ok("none");
    if release && !keep {
        println!("cargo:rustc-cdylib-link-arg=-Wl,--strip-all");
    }
}
