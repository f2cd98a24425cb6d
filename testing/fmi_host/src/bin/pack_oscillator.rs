//! `pack_oscillator DIR`: pack the oscillator test FMU into DIR (used by the fmpy checks).
fn main() {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "out/test_fmus".into());
    let dir = std::path::PathBuf::from(dir);
    std::fs::create_dir_all(&dir).expect("create the output folder");
    fmi_host::pack_oscillator(&dir);
    println!("{}", dir.join("oscillator.fmu").display());
}
