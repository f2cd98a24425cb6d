//! Linear panels against cubic splines (docs/PERFORMANCE.md "Higher-order surfaces"): error and
//! wall time under refinement on the free-field cases with independent references and on the
//! rigid-wall collapse.
//!
//! `cargo run --release -p fluid --example surfaces -- CASE [linear|spline|both] [N ...]
//! [dphi=X] [tangential=central|spline] [sphere_smoothing=X] [t_end=X]`, CASE one of rayleigh (t_c against 0.914681),
//! explosion (period against 1.98865), free_field (t_min and R_min against 1.859109 and
//! 0.08829), rigid_wall (t_c and z_c, printed; the reference is a fine run); or
//! `-- assembly [N ...]`: one assembly + LU + solve, one thread, both surfaces alternating.
mod common;

use fluid::*;
use std::time::Instant;

fn params(case: &str, n: usize, surface: Surface) -> FluidParams {
    let mut p = FluidParams {
        bubble_panels: n,
        surface,
        tangential: match surface {
            Surface::Linear => TangentialDerivative::CentralDifference,
            Surface::Spline => TangentialDerivative::Spline,
        },
        ..FluidParams::default()
    };
    match case {
        "rayleigh" => common::rayleigh(&mut p),
        "explosion" => common::explosion(&mut p),
        "free_field" => {}
        "rigid_wall" => common::image_wall(&mut p),
        _ => panic!("case: rayleigh, explosion, free_field or rigid_wall"),
    }
    p
}

/// Wall time of one assembly + LU + solve on a sphere of `n` panels, one thread, linear and
/// spline alternating (`reps` rounds; the median per surface).
fn assembly_cost(ns: &[usize], reps: usize) {
    use fluid::bem::{Bem, Closure};
    use fluid::kernel::PanelQuadrature;
    use std::f64::consts::PI;
    println!("| N | linear (ms) | spline (ms) | ratio |");
    println!("|---|---|---|---|");
    for &n in ns {
        let r: Vec<f64> = (0..=n)
            .map(|k| 0.8 * (PI * k as f64 / n as f64).sin())
            .collect();
        let z0: Vec<f64> = (0..=n)
            .map(|k| 1.5 + 0.8 * (PI * k as f64 / n as f64).cos())
            .collect();
        let mut times = [Vec::new(), Vec::new()];
        let mut bems: Vec<Bem> = [Surface::Linear, Surface::Spline]
            .iter()
            .map(|&s| {
                let mut b = Bem::new(
                    n + 1,
                    &[],
                    &[],
                    false,
                    Closure::FullSpace,
                    PanelQuadrature::default(),
                );
                b.set_threads(1);
                b.set_surface(s);
                b
            })
            .collect();
        let phi = vec![1.0; n + 1];
        let mut q = vec![0.0; n + 1];
        for k in 0..reps {
            // a new geometry every time: no cached system
            let z: Vec<f64> = z0.iter().map(|v| v + 1e-3 * k as f64).collect();
            for (i, bem) in bems.iter_mut().enumerate() {
                let t0 = Instant::now();
                bem.assemble(&r, &z);
                bem.factor(None).unwrap();
                bem.solve(&phi, &[], &mut q, &mut []);
                times[i].push(t0.elapsed().as_secs_f64() * 1e3);
            }
        }
        let med = |v: &mut Vec<f64>| {
            v.sort_by(f64::total_cmp);
            v[v.len() / 2]
        };
        let (a, b) = (med(&mut times[0]), med(&mut times[1]));
        println!("| {n} | {a:.3} | {b:.3} | {:.2} |", b / a);
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let case = args.first().map(String::as_str).unwrap_or("rayleigh");
    if case == "assembly" {
        let ns: Vec<usize> = args.iter().filter_map(|a| a.parse().ok()).collect();
        let ns = if ns.is_empty() {
            vec![16, 32, 64, 128]
        } else {
            ns
        };
        assembly_cost(&ns, 21);
        return;
    }
    let surfaces: Vec<Surface> = match args.get(1).map(String::as_str) {
        Some("linear") => vec![Surface::Linear],
        Some("spline") => vec![Surface::Spline],
        _ => vec![Surface::Linear, Surface::Spline],
    };
    let ns: Vec<usize> = args.iter().filter_map(|a| a.parse().ok()).collect();
    let ns = if ns.is_empty() {
        vec![8, 16, 24, 32, 48, 64]
    } else {
        ns
    };
    let opt = |key: &str| {
        args.iter()
            .find_map(|a| a.strip_prefix(&format!("{key}=")).map(str::to_owned))
    };
    let dphi: Option<f64> = opt("dphi").map(|v| v.parse().expect("dphi=number"));
    let tangential = opt("tangential");
    // sphere_smoothing=0 switches the default smoothing near a spherical minimum off
    let sphere_smoothing: Option<f64> = opt("sphere_smoothing").map(|v| v.parse().expect("number"));
    let t_end_key: Option<f64> = opt("t_end").map(|v| v.parse().expect("number"));
    let (t_end, reference): (f64, &[f64]) = match case {
        "rayleigh" => (1.2, &[0.914_681]),
        "explosion" => (2.2, &[1.988_65]),
        "free_field" => (2.2, &[1.859_109, 0.088_29]),
        _ => (2.4, &[]),
    };
    let t_end = t_end_key.unwrap_or(t_end);
    println!(
        "{case} (references {reference:?}; dphi_max {}, assembly threads {})",
        dphi.unwrap_or(0.01),
        fluid::bem::default_threads()
    );
    println!("| surface | N | steps | wall (s) | ms/step | values | rel. errors | end |");
    println!("|---|---|---|---|---|---|---|---|");
    for &surface in &surfaces {
        for &n in &ns {
            let mut p = params(case, n, surface);
            if let Some(d) = dphi {
                p.dphi_max = d;
            }
            if let Some(v) = sphere_smoothing {
                p.sphere_smoothing = (v > 0.0).then_some(v);
            }
            match tangential.as_deref() {
                Some("central") => p.tangential = TangentialDerivative::CentralDifference,
                Some("spline") => p.tangential = TangentialDerivative::Spline,
                _ => {}
            }
            let t0 = Instant::now();
            let res = run_uncoupled(p, t_end, 1_000_000).expect("run");
            let wall = t0.elapsed().as_secs_f64();
            let c = res.collapse;
            let values: Vec<f64> = match case {
                "rayleigh" => vec![c.map_or(f64::NAN, |c| c.t_c)],
                "explosion" => vec![res.first_min_after_max.0],
                "free_field" => vec![res.first_min_after_max.0, res.first_min_after_max.1],
                _ => vec![c.map_or(f64::NAN, |c| c.t_c), c.map_or(f64::NAN, |c| c.z_c)],
            };
            let errors: Vec<String> = values
                .iter()
                .zip(reference)
                .map(|(v, r)| format!("{:+.2e}", (v - r) / r))
                .collect();
            let shown: Vec<String> = values.iter().map(|v| format!("{v:.7}")).collect();
            let projected = c.is_some_and(|c| c.projected);
            println!(
                "| {surface:?} | {n} | {} | {wall:.3} | {:.2} | {}{} | {} | {} |",
                res.steps,
                1e3 * wall / res.steps as f64,
                shown.join(", "),
                if projected { " (projected)" } else { "" },
                errors.join(", "),
                res.end
            );
        }
    }
}
