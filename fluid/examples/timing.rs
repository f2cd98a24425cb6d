//! Wall time of one assembly + factor + solve (free field sphere) vs node count, and the
//! fitted cost exponent: `cargo run --release -p fluid --example timing`.
use fluid::bem::{Bem, Closure};
use fluid::kernel::PanelQuadrature;
use std::f64::consts::PI;
use std::time::Instant;

fn main() {
    let mut prev: Option<(f64, f64)> = None;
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
        let reps = (4000 / nodes).max(3);
        let (mut ta, mut tf) = (0.0, 0.0);
        for _ in 0..reps {
            let t0 = Instant::now();
            bem.assemble(&r, &z);
            let t1 = Instant::now();
            bem.factor(None).unwrap();
            bem.solve(&phi, &[], &mut q, &mut []);
            ta += (t1 - t0).as_secs_f64();
            tf += t1.elapsed().as_secs_f64();
        }
        let (ta, tf) = (ta / reps as f64, tf / reps as f64);
        let t = ta + tf;
        let expo = prev.map_or(f64::NAN, |(n0, t0)| {
            (t / t0).ln() / (nodes as f64 / n0).ln()
        });
        println!("nodes {nodes:4}: assembly {:8.3} ms, factor+solve {:8.3} ms, total {:8.3} ms, exponent vs previous {:.2}", ta * 1e3, tf * 1e3, t * 1e3, expo);
        prev = Some((nodes as f64, t));
    }
}
