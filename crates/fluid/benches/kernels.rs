//! The innermost costs of the BEM, each before/after in one run:
//! `cargo bench -p fluid --bench kernels`.
//! - `elliptic/*`: ns per (K, E) pair, the polynomial forms against the AGM they replaced;
//! - `ring/parts`: ns per kernel pair (G and dG/dn share one (K, E) evaluation).
use criterion::{criterion_group, criterion_main, Criterion, Throughput};
use fluid::elliptic::{ellip_ke_agm, ellip_ke_from_m1};
use fluid::kernel::{ring_parts, ring_parts_batch, LANES};
use std::hint::black_box;

/// 1024 complementary parameters spread over [1e-12, 1] in log and linear measure, as the
/// kernels see them (most far-field pairs have m1 near 1, near pairs small m1).
fn parameters() -> Vec<f64> {
    (0..1024)
        .map(|i| {
            let u = (i as f64 + 0.5) / 1024.0;
            if i % 2 == 0 {
                10f64.powf(-12.0 * u)
            } else {
                u
            }
        })
        .collect()
}

fn elliptic(c: &mut Criterion) {
    let m1s = parameters();
    let mut g = c.benchmark_group("elliptic");
    g.throughput(Throughput::Elements(m1s.len() as u64));
    g.bench_function("polynomial", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for &m1 in black_box(&m1s) {
                let (k, e) = ellip_ke_from_m1(m1);
                s += k + e;
            }
            s
        })
    });
    g.bench_function("agm", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for &m1 in black_box(&m1s) {
                let (k, e) = ellip_ke_agm(1.0 - m1, m1);
                s += k + e;
            }
            s
        })
    });
    g.finish();
}

fn ring(c: &mut Criterion) {
    // source rings on a unit sphere seen from a field point on it
    let pts: Vec<(f64, f64)> = (0..1024)
        .map(|i| {
            let th = std::f64::consts::PI * (i as f64 + 0.5) / 1024.0;
            (th.sin(), th.cos())
        })
        .collect();
    let (rp, zp) = (0.6, 0.8);
    let mut g = c.benchmark_group("ring");
    g.throughput(Throughput::Elements(pts.len() as u64));
    g.bench_function("parts", |b| {
        b.iter(|| {
            let mut s = 0.0;
            for &(rq, zq) in black_box(&pts) {
                let (i1, i3, cc) = ring_parts(rp, rq, rp - rq, zp - zq);
                s += i1 + i3 + cc;
            }
            s
        })
    });
    g.bench_function("batch", |b| {
        b.iter(|| {
            let mut s = 0.0;
            let mut out = [[0.0; LANES]; 3];
            for chunk in black_box(&pts).chunks_exact(LANES) {
                let mut rq = [0.0; LANES];
                let mut dr = [0.0; LANES];
                let mut dz = [0.0; LANES];
                for (i, &(r, z)) in chunk.iter().enumerate() {
                    rq[i] = r;
                    dr[i] = rp - r;
                    dz[i] = zp - z;
                }
                ring_parts_batch(rp, &rq, &dr, &dz, &mut out);
                for o in &out {
                    s += o.iter().sum::<f64>();
                }
            }
            s
        })
    });
    g.finish();
}

criterion_group!(benches, elliptic, ring);
criterion_main!(benches);
