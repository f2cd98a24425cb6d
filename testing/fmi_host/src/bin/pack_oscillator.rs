//! `pack_oscillator DIR`: pack the oscillator test FMU into DIR (used by the fmpy checks).
fn main() {
    let dir = fmi_host::out_dir_from_args();
    fmi_host::pack_oscillator(&dir);
    println!("{}", dir.join("oscillator.fmu").display());
}
