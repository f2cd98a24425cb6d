//! One BEM assembly + LU factorisation + solve for a spherical bubble in the free field, for
//! N = 50, 100, 200, 400 bubble nodes, single-threaded and with the default assembly threads;
//! and the dense LU alone, the hand-written one against faer's, on the same matrices:
//! `cargo bench -p fluid --bench assembly`.
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use faer::dyn_stack::{MemBuffer, MemStack};
use faer::linalg::lu::partial_pivoting::factor as lu;
use faer::{MatMut, Par};
use fluid::bem::{default_threads, Bem, Closure};
use fluid::kernel::PanelQuadrature;
use fluid::linalg::lu_factor;
use std::f64::consts::PI;
use std::hint::black_box;

fn sphere(nodes: usize) -> (Vec<f64>, Vec<f64>) {
    let n = nodes - 1;
    let r = (0..=n).map(|k| (PI * k as f64 / n as f64).sin()).collect();
    let z = (0..=n)
        .map(|k| 1.5 + (PI * k as f64 / n as f64).cos())
        .collect();
    (r, z)
}

fn assembly(c: &mut Criterion) {
    let mut group = c.benchmark_group("assembly_solve");
    group.sample_size(10);
    let threads = default_threads();
    for nodes in [50usize, 100, 200, 400] {
        let (r, z) = sphere(nodes);
        let phi = vec![1.0; nodes];
        let mut q = vec![0.0; nodes];
        for t in [1, threads] {
            let mut bem = Bem::new(
                nodes,
                &[],
                &[],
                false,
                Closure::FullSpace,
                PanelQuadrature::default(),
            );
            bem.set_threads(t);
            // cycle through more geometries than the cache keeps, so every iteration assembles
            let zs: Vec<Vec<f64>> = (0..4)
                .map(|k| z.iter().map(|v| v + 1e-3 * k as f64).collect())
                .collect();
            let mut k = 0;
            let id = BenchmarkId::new(format!("{t}_threads"), nodes);
            group.bench_with_input(id, &nodes, |b, _| {
                b.iter(|| {
                    k = (k + 1) % zs.len();
                    bem.assemble(black_box(&r), black_box(&zs[k]));
                    bem.factor(None).unwrap();
                    bem.solve(&phi, &[], &mut q, &mut []);
                    black_box(q[0])
                })
            });
            if t == threads && threads == 1 {
                break;
            }
        }
    }
    group.finish();
}

/// A BEM matrix of `nodes` nodes (free-field sphere, Dirichlet data: the matrix is `G`),
/// row-major.
fn bem_matrix(nodes: usize) -> Vec<f64> {
    let (r, z) = sphere(nodes);
    let quad = PanelQuadrature::default();
    let mut g = vec![0.0; nodes * nodes];
    for i in 0..nodes {
        for k in 0..nodes - 1 {
            let c = quad.panel(r[i], z[i], (r[k], z[k]), (r[k + 1], z[k + 1]), false);
            g[i * nodes + k] += c[0];
            g[i * nodes + k + 1] += c[1];
        }
    }
    g
}

fn dense_lu(c: &mut Criterion) {
    let mut group = c.benchmark_group("lu");
    group.sample_size(20);
    for n in [50usize, 100, 200, 400] {
        let a0 = bem_matrix(n);
        let mut a = a0.clone();
        let mut piv = vec![0usize; n];
        group.bench_with_input(BenchmarkId::new("hand_written", n), &n, |b, _| {
            b.iter(|| {
                a.copy_from_slice(&a0);
                lu_factor(&mut a, n, &mut piv).unwrap();
                black_box(a[0])
            })
        });
        let mut perm = vec![0usize; n];
        let mut perm_inv = vec![0usize; n];
        let mut buf = MemBuffer::new(lu::lu_in_place_scratch::<usize, f64>(
            n,
            n,
            Par::Seq,
            Default::default(),
        ));
        group.bench_with_input(BenchmarkId::new("faer", n), &n, |b, _| {
            b.iter(|| {
                // the same matrix, read column-major (its transpose: the same work)
                a.copy_from_slice(&a0);
                lu::lu_in_place(
                    MatMut::from_column_major_slice_mut(&mut a, n, n),
                    &mut perm,
                    &mut perm_inv,
                    Par::Seq,
                    MemStack::new(&mut buf),
                    Default::default(),
                );
                black_box(a[0])
            })
        });
    }
    group.finish();
}

criterion_group!(benches, assembly, dense_lu);
criterion_main!(benches);
