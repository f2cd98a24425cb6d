use fluid::kernel::ring;
fn main() {
    let pa = (0.8f64, 0.6f64);
    let pb = (0.95f64, 0.31f64);
    let dr = pb.0 - pa.0; let dz = pb.1 - pa.1; let len = (dr*dr+dz*dz).sqrt();
    let (nr, nz) = (dz/len, -dr/len);
    for e in 1..12 {
        let t = 10f64.powi(-e);
        let k = ring(pa.0, pa.1, pa.0 + t*dr, pa.1 + t*dz);
        println!("t {t:e} g {:e} h {:e} hr {:e} hz {:e}", k.g, k.dn(nr,nz), k.hr, k.hz);
    }
}
