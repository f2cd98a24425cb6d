//! The element routines alone: stiffness (full, selective reduced, B-bar), consistent mass and the
//! strain at a point, on one distorted quadrilateral away from the axis.
//! Run: `cargo bench -p structure --bench element`

use criterion::{criterion_group, criterion_main, Criterion};
use nalgebra::Vector2;
use std::hint::black_box;
use std::time::Duration;
use structure::element::{mass, stiffness, strain_at, Integration, Vec8};
use structure::Material;

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("element");
    g.warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    let x = [[0.3, -0.2], [1.4, 0.1], [1.2, 1.3], [0.1, 0.9]].map(Vector2::from);
    let mat = Material::new(2.0, 3.0, 0.3).unwrap();
    for (name, integ) in [
        ("full", Integration::Full),
        ("selective_reduced", Integration::SelectiveReduced),
        ("bbar", Integration::BBar),
    ] {
        g.bench_function(format!("stiffness/{name}"), |b| {
            b.iter(|| stiffness(black_box(&x), black_box(&mat), integ))
        });
    }
    g.bench_function("mass", |b| b.iter(|| mass(black_box(&x), black_box(2.0))));
    let u = Vec8::from([0.01, -0.02, 0.03, 0.0, -0.01, 0.02, 0.005, -0.015]);
    g.bench_function("strain_at", |b| {
        b.iter(|| {
            strain_at(
                black_box(&x),
                black_box(&u),
                black_box(0.1),
                black_box(-0.3),
            )
        })
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
