//! One BEM assembly + LU factorisation + solve for a spherical bubble in the free field, for
//! N = 50, 100, 200, 400 bubble nodes: `cargo bench -p fluid --bench assembly`.
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use fluid::bem::{Bem, Closure};
use fluid::kernel::PanelQuadrature;
use std::f64::consts::PI;
use std::hint::black_box;

fn assembly(c: &mut Criterion) {
    let mut group = c.benchmark_group("assembly_solve");
    group.sample_size(10);
    for nodes in [50usize, 100, 200, 400] {
        let n = nodes - 1;
        let r: Vec<f64> = (0..=n).map(|k| (PI * k as f64 / n as f64).sin()).collect();
        let z: Vec<f64> = (0..=n)
            .map(|k| 1.5 + (PI * k as f64 / n as f64).cos())
            .collect();
        let phi = vec![1.0; nodes];
        let mut q = vec![0.0; nodes];
        let mut bem = Bem::new(
            nodes,
            &[],
            &[],
            false,
            Closure::FullSpace,
            PanelQuadrature::default(),
        );
        group.bench_with_input(BenchmarkId::from_parameter(nodes), &nodes, |b, _| {
            b.iter(|| {
                bem.assemble(black_box(&r), black_box(&z));
                bem.factor(None).unwrap();
                bem.solve(&phi, &[], &mut q, &mut []);
                black_box(q[0])
            })
        });
    }
    group.finish();
}

criterion_group!(benches, assembly);
criterion_main!(benches);
