//! Speed at equal accuracy (docs/PERFORMANCE.md): the Rayleigh collapse time (against 0.914681)
//! and the explosion_eps100 period (against 1.98865) under panel refinement, with wall time per
//! whole run and per step, beside the published figures of an open axisymmetric spline-panel
//! BEM code measured on this kind of machine (the table).
//!
//! `cargo run --release -p fluid --example speed_accuracy [rayleigh|explosion] [spline] [N ...]`
//! (`spline`: the cubic-spline surface with its spline tangents, docs/PERFORMANCE.md
//! "Higher-order surfaces").
mod common;

use fluid::*;
use std::time::Instant;

/// (error, whole-run seconds or NaN, ms per step) of the peer code.
const PEER_RAYLEIGH: [(f64, f64, f64); 2] = [(-3.7e-4, 29.5, 80.0), (-5.8e-5, 69.0, 186.0)];
const PEER_EXPLOSION: [(f64, f64, f64); 2] =
    [(-4.0e-4, f64::NAN, 82.0), (-8.4e-5, f64::NAN, 172.0)];

fn params(case: &str, n: usize, spline: bool) -> FluidParams {
    let mut p = FluidParams {
        bubble_panels: n,
        ..FluidParams::default()
    };
    if spline {
        p.surface = Surface::Spline;
        p.tangential = TangentialDerivative::Spline;
    }
    match case {
        "rayleigh" => common::rayleigh(&mut p),
        "explosion" => common::explosion(&mut p),
        _ => panic!("case: rayleigh or explosion"),
    }
    p
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let cases: Vec<&str> = match args.first().map(String::as_str) {
        Some(c @ ("rayleigh" | "explosion")) => vec![c],
        _ => vec!["rayleigh", "explosion"],
    };
    let spline = args.iter().any(|a| a == "spline");
    let ns: Vec<usize> = args.iter().filter_map(|a| a.parse().ok()).collect();
    let ns = if !ns.is_empty() {
        ns
    } else if spline {
        vec![8, 12, 16, 20, 24, 32, 48]
    } else {
        vec![16, 24, 32, 48, 64, 96, 112, 120, 128]
    };
    for case in cases {
        let (reference, t_end, peer) = match case {
            "rayleigh" => (0.914_681, 1.2, PEER_RAYLEIGH),
            _ => (1.988_65, 2.2, PEER_EXPLOSION),
        };
        println!(
            "{case} (reference {reference}; {} surface, dphi_max 0.01, assembly threads {}):",
            if spline { "spline" } else { "linear" },
            fluid::bem::default_threads()
        );
        println!("| N | steps | wall (s) | ms/step | value | rel. error | end |");
        println!("|---|---|---|---|---|---|---|");
        let mut rows = Vec::new();
        for &n in &ns {
            let t0 = Instant::now();
            let res = run_uncoupled(params(case, n, spline), t_end, 1_000_000).expect("run");
            let wall = t0.elapsed().as_secs_f64();
            let value = match case {
                "rayleigh" => res.collapse.map_or(f64::NAN, |c| c.t_c),
                _ => res.first_min_after_max.0,
            };
            let err = (value - reference) / reference;
            let projected = res.collapse.is_some_and(|c| c.projected) && case == "rayleigh";
            println!(
                "| {n} | {} | {wall:.3} | {:.2} | {value:.6}{} | {err:+.2e} | {} |",
                res.steps,
                1e3 * wall / res.steps as f64,
                if projected { " (projected)" } else { "" },
                res.end
            );
            rows.push((n, err, wall, 1e3 * wall / res.steps as f64, projected));
        }
        for (perr, pwall, pms) in peer {
            // a projected collapse time (the run ended on an invalid surface) does not count
            match rows.iter().find(|r| r.1.abs() <= perr.abs() && !r.4) {
                Some(&(n, err, wall, ms, _)) => {
                    let whole = if pwall.is_nan() {
                        "whole run not published".to_string()
                    } else {
                        format!("whole run {pwall} s / {wall:.3} s = {:.0}x", pwall / wall)
                    };
                    println!(
                        "peer {perr:+.1e}: ours N = {n} ({err:+.2e}); per step {pms} / {ms:.2} ms = {:.0}x; {whole}",
                        pms / ms
                    );
                }
                None => println!(
                    "peer {perr:+.1e}: not reached by N <= {}",
                    ns.last().unwrap()
                ),
            }
        }
        println!();
    }
}
