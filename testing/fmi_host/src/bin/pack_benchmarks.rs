//! `pack_benchmarks DIR`: pack the four benchmark FMUs (two_mass_a, two_mass_b, tube_fluid,
//! tube_solid) into DIR, for the master's pair runner and external hosts.
fn main() {
    let dir = fmi_host::out_dir_from_args();
    for fmu in fmi_host::pack_benchmarks(&dir) {
        println!("{}", fmu.display());
    }
}
