//! Heun + dPhi rule against Bogacki-Shampine 3(2) + tolerance (docs/PERFORMANCE.md, "Error-
//! controlled time stepping"): steps, rejected steps, integral-equation solves, wall time and
//! error of each uncoupled reference case, over two decades of each step control.
//!
//! `cargo run --release -p fluid --example integrators [CASE ...] [N] [dt_max=X] [smoothing=off]`
//! (N = 24, dt_max = 0.01 and the default sphere smoothing unless given; `smoothing=off` shows
//! the time stepping alone: the sphere smoothing acts every 5 steps, so its effect depends on
//! the step count)
//! CASE: rayleigh, free_field, explosion, vwall3, vwall5, rigid_wall (default: all). The error is
//! against the case's independent reference and, in the last column, against a fine run in time
//! at the same panel count (Bogacki-Shampine at tolerance 1e-7: the time-stepping error alone).
mod common;

use fluid::*;
use std::time::Instant;

fn params(case: &str, n: usize) -> FluidParams {
    let mut p = FluidParams {
        bubble_panels: n,
        ..FluidParams::default()
    };
    match case {
        "rayleigh" => common::rayleigh(&mut p),
        "free_field" | "free_field_rmin" => {}
        "explosion" => common::explosion(&mut p),
        "vwall3" | "vwall5" => {
            common::rayleigh(&mut p);
            p.z0 = if case == "vwall3" { 3.0 } else { 5.0 };
            common::image_wall(&mut p);
        }
        "rigid_wall" | "rigid_wall_zc" => common::image_wall(&mut p),
        _ => panic!("unknown case {case}"),
    }
    p
}

/// (reference, t_end) of a case; NaN where the reference is a converged fine run.
fn reference(case: &str) -> (f64, f64) {
    let wall = |g: f64| image_model::vapour_collapse_time(image_model::k_flat_wall(g));
    match case {
        "rayleigh" => (0.914_681, 1.2),
        "free_field" => (1.859_109, 2.2),
        "free_field_rmin" => (0.088_29, 2.2),
        "explosion" => (1.988_65, 2.2),
        "vwall3" => (wall(3.0), 1.2),
        "vwall5" => (wall(5.0), 1.2),
        _ => (f64::NAN, 2.5),
    }
}

/// The measured value of a case.
fn value(case: &str, r: &RunResult) -> f64 {
    match case {
        "free_field" | "explosion" => r.first_min_after_max.0,
        "free_field_rmin" => r.first_min_after_max.1,
        "rigid_wall_zc" => r.collapse.map_or(f64::NAN, |c| c.z_c),
        _ => r.collapse.map_or(f64::NAN, |c| c.t_c),
    }
}

struct Row {
    steps: u64,
    rejected: u64,
    solves: u64,
    wall: f64,
    value: f64,
    end: String,
}

fn run(case: &str, n: usize, dt_max: f64, smooth: bool, integ: Integrator, control: f64) -> Row {
    let mut p = params(case, n);
    p.dt_max = dt_max;
    if !smooth {
        p.sphere_smoothing = None;
    }
    p.integrator = integ;
    match integ {
        Integrator::Heun => p.dphi_max = control,
        Integrator::BogackiShampine | Integrator::DormandPrince => p.tolerance = control,
    }
    let t_end = reference(case).1;
    let t0 = Instant::now();
    let res = run_uncoupled(p, t_end, 2_000_000).expect("run");
    let wall = t0.elapsed().as_secs_f64();
    Row {
        steps: res.state.steps,
        rejected: res.state.history.rejected,
        solves: res.bem.solves,
        wall,
        value: value(case, &res),
        end: res.end,
    }
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let n: usize = args.iter().find_map(|a| a.parse().ok()).unwrap_or(24);
    let dt_max: f64 = args
        .iter()
        .find_map(|a| a.strip_prefix("dt_max=")?.parse().ok())
        .unwrap_or(0.01);
    let smooth = !args.iter().any(|a| a == "smoothing=off");
    let all = [
        "rayleigh",
        "free_field",
        "free_field_rmin",
        "explosion",
        "vwall3",
        "vwall5",
        "rigid_wall",
        "rigid_wall_zc",
    ];
    let chosen: Vec<&str> = args
        .iter()
        .map(String::as_str)
        .filter(|a| all.contains(a))
        .collect();
    let cases = if chosen.is_empty() {
        all.to_vec()
    } else {
        chosen
    };
    for case in cases {
        let (refv, _) = reference(case);
        let fine = run(case, n, dt_max, smooth, Integrator::BogackiShampine, 1e-7).value;
        println!("\n{case}, N = {n}, dt_max = {dt_max}, sphere smoothing {} (reference {refv:.6}; fine in time {fine:.7}):", if smooth { "on" } else { "off" });
        println!("| integrator | control | steps | rejected | solves | wall (s) | value | error vs reference | error vs fine in time | end |");
        println!("|---|---|---|---|---|---|---|---|---|---|");
        let controls: [(Integrator, &[f64]); 3] = [
            (Integrator::Heun, &[0.04, 0.02, 0.01, 0.005, 0.0025, 0.001]),
            (Integrator::BogackiShampine, &[1e-2, 1e-3, 1e-4, 1e-5, 1e-6]),
            (Integrator::DormandPrince, &[1e-4, 1e-5, 1e-6, 1e-7, 1e-8]),
        ];
        for (integ, list) in controls {
            for &c in list {
                let r = run(case, n, dt_max, smooth, integ, c);
                let name = match integ {
                    Integrator::Heun => "heun dphi_max",
                    Integrator::BogackiShampine => "bs tolerance",
                    Integrator::DormandPrince => "dp tolerance",
                };
                println!(
                    "| {name} | {c:e} | {} | {} | {} | {:.2} | {:.6} | {:+.2e} | {:+.2e} | {} |",
                    r.steps,
                    r.rejected,
                    r.solves,
                    r.wall,
                    r.value,
                    if refv.is_nan() {
                        f64::NAN
                    } else {
                        (r.value - refv) / refv
                    },
                    (r.value - fine) / fine,
                    r.end
                );
            }
        }
    }
}
