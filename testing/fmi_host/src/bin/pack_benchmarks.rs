//! `pack_benchmarks DIR`: pack the four benchmark FMUs (two_mass_a, two_mass_b, tube_fluid,
//! tube_solid) into DIR, for the master's pair runner and external hosts.
fn main() {
    let dir = std::env::args()
        .nth(1)
        .unwrap_or_else(|| "out/test_fmus".into());
    let dir = std::path::PathBuf::from(dir);
    std::fs::create_dir_all(&dir).expect("create the output folder");
    for fmu in fmi_host::pack_benchmarks(&dir) {
        println!("{}", fmu.display());
    }
}
