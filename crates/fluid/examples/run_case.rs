//! Run one uncoupled case and print the figures:
//! `cargo run --release -p fluid --example run_case -- CASE [N] [DPHI_MAX] [T_END]`.
mod common;

use fluid::*;

fn main() {
    let args: Vec<String> = std::env::args().collect();
    let case = args.get(1).map(String::as_str).unwrap_or("free_field");
    let n: usize = args.get(2).and_then(|s| s.parse().ok()).unwrap_or(24);
    let dphi: f64 = args.get(3).and_then(|s| s.parse().ok()).unwrap_or(0.01);
    let t_end: f64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(5.0);
    let mut p = FluidParams {
        bubble_panels: n,
        dphi_max: dphi,
        ..FluidParams::default()
    };
    match case {
        "free_field" => {}
        "rayleigh" => common::rayleigh(&mut p),
        "vapour_growth" => {
            p.gas = GasModel::Vapour { p_v: 0.0 };
            p.r0 = 0.1;
        }
        "explosion" => common::explosion(&mut p),
        "wall" => common::image_wall(&mut p),
        "wall_panels" => {
            p.boundary = Boundary::RigidWall {
                model: WallModel::Panels {
                    radius: 100.0,
                    panels: 40,
                },
            }
        }
        "sphere" => {
            p.boundary = Boundary::RigidSphere {
                radius: 4.0,
                panels: 60,
            }
        }
        "sphere120" => {
            p.boundary = Boundary::RigidSphere {
                radius: 4.0,
                panels: 120,
            };
        }
        "vwall3" | "vwall5" => {
            common::rayleigh(&mut p);
            p.z0 = if case == "vwall3" { 3.0 } else { 5.0 };
            common::image_wall(&mut p);
        }
        "free_field_smooth" => p.smoothing_interval = Some(5),
        "free_field_spline" => p.tangential = TangentialDerivative::Spline,
        "free_field_remesh" => p.remesh = true,
        _ => panic!("unknown case"),
    }
    // optional overrides after the positional arguments: key=value
    for kv in args.iter().skip(5) {
        let (k, v) = kv.split_once('=').expect("key=value");
        match k {
            "dt_min_ratio" => p.dt_min_ratio = v.parse().expect("number"),
            "dt_max" => p.dt_max = v.parse().expect("number"),
            "remesh" => p.remesh = v == "true",
            "sph" => p.sphere_smoothing = v.parse().ok().filter(|&x: &f64| x > 0.0),
            "r_eq_end" => p.r_eq_end = v.parse().expect("number"),
            "smooth" => p.smoothing_interval = v.parse().ok().filter(|&n: &usize| n > 0),
            "spline" => {
                if v == "true" {
                    p.tangential = TangentialDerivative::Spline
                }
            }
            "p_g0" => {
                if let GasModel::Polytropic { gamma, .. } = p.gas {
                    p.gas = GasModel::Polytropic {
                        p_g0: v.parse().expect("number"),
                        gamma,
                    }
                }
            }
            "gamma" => {
                if let GasModel::Polytropic { p_g0, .. } = p.gas {
                    p.gas = GasModel::Polytropic {
                        p_g0,
                        gamma: v.parse().expect("number"),
                    }
                }
            }
            _ => panic!("unknown override {k}"),
        }
    }
    let t0 = std::time::Instant::now();
    let res = run_uncoupled(p, t_end, 200000).expect("run");
    if std::env::var("DUMP").is_ok() {
        dump(&res);
    }
    let d = &res.diagnostics;
    println!(
        "{case} N={n} dphi={dphi}: end={} steps={} t={:.5} first_max=({:.5},{:.5}) min_after=({:.5},{:.5}) rmin=({:.5} at {:.5}) collapse={:?} drift={:.2e} at_dt_min={} wall={:.2}s",
        res.end, res.steps, res.state.t, res.first_max.0, res.first_max.1, res.first_min_after_max.0, res.first_min_after_max.1,
        d.r_eq_min.0, d.r_eq_min.1, res.collapse, res.energy_drift, res.steps_at_dt_min, t0.elapsed().as_secs_f64()
    );
}
// (history dump helper)
#[allow(dead_code)]
fn dump(res: &RunResult) {
    for (i, h) in res.history.iter().enumerate() {
        if i % 20 == 0 || i + 40 > res.history.len() {
            println!(
                "{:.5} dt={:.2e} zn={:.4} zs={:.4} req={:.5} E={:.5} q={:.3}",
                h.t, h.dt, h.z_north, h.z_south, h.r_eq, h.energy, h.speed_max
            );
        }
    }
}
