//! Assembly and one time step for the report's meshes and 10x / 100x more elements (radially).
//! Run: `cargo bench -p structure --bench step`

use criterion::{criterion_group, criterion_main, Criterion};
use std::hint::black_box;
use std::time::Duration;
use structure::*;

fn meshes() -> Vec<(String, Mesh, Vec<Material>)> {
    let mut out = Vec::new();
    for scale in [1usize, 10, 100] {
        let dz = DzWallParams {
            n_radial: 20 * scale,
            ..Default::default()
        };
        let (m, mats) = dz.mesh().unwrap();
        out.push((format!("membrane_dz_{}x3", 20 * scale), m, mats));
        let (m, mats) = shima_wall(1.0).unwrap();
        // same layers, more radial elements
        let layers = [
            Layer {
                thickness: 1.0,
                n_elems: 4,
                material: mats[0],
            },
            Layer {
                thickness: 5.714,
                n_elems: 8,
                material: mats[1],
            },
        ];
        drop(m);
        let (m, mats) = layered_wall(5.714, 40 * scale, &layers, EdgeCondition::Free).unwrap();
        out.push((format!("shima_{}x12", 40 * scale), m, mats));
        let m = spherical_shell(4.0, 0.075, 60 * scale, 1).unwrap();
        out.push((
            format!("sphere_{}x1", 60 * scale),
            m,
            vec![Material::new(7.8, 1e4, 0.3).unwrap()],
        ));
    }
    out
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("structure");
    g.sample_size(10)
        .warm_up_time(Duration::from_millis(500))
        .measurement_time(Duration::from_secs(2));
    for (name, mesh, mats) in meshes() {
        let params = FeParams {
            integration: Integration::BBar,
            ..Default::default()
        };
        let mut model = FeModel::new(mesh.clone(), mats.clone(), params).unwrap();
        eprintln!(
            "mesh {name}: nodes {}, elements {}, equations {}, half-bandwidth {}, profile {}",
            mesh.n_nodes(),
            mesh.elements.len(),
            model.n_eq(),
            model.stiffness().half_bandwidth(),
            model.stiffness().profile_len()
        );
        g.bench_function(format!("assemble/{name}"), |b| {
            b.iter(|| black_box(FeModel::new(mesh.clone(), mats.clone(), params).unwrap()))
        });
        let nw = model.n_interface();
        let p: Vec<f64> = (0..nw).map(|j| 1.0 + 0.01 * (j as f64).sin()).collect();
        let mut st = model.initial_state(1.0).unwrap();
        model.step(&mut st, 1e-3, &p, &p).unwrap();
        g.bench_function(format!("step_cached/{name}"), |b| {
            b.iter(|| model.step(black_box(&mut st), 1e-3, &p, &p).unwrap())
        });
        // every step with a new dt and a cache of one: numeric refactorisation each step
        let mut fresh = FeModel::new(
            mesh.clone(),
            mats.clone(),
            FeParams {
                integrator: IntegratorParams {
                    cache_size: 1,
                    ..Default::default()
                },
                ..params
            },
        )
        .unwrap();
        let mut st = fresh.initial_state(1.0).unwrap();
        let mut k = 0u64;
        g.bench_function(format!("step_refactor/{name}"), |b| {
            b.iter(|| {
                k += 1;
                let dt = if k.is_multiple_of(2) { 1e-3 } else { 1.1e-3 };
                fresh.step(black_box(&mut st), dt, &p, &p).unwrap()
            })
        });
    }
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
