//! Print the coupling-scheme tables of docs/COUPLING.md (two-mass order table, explicit stability
//! limits against the mass ratio, elastic-tube iterations per window):
//! `cargo run --release -p scheme_study [order|limits|tube|jacobian [RUNS]]`.
use benchmarks::two_mass::Params;
use scheme_study::*;

fn order_table() {
    let p = Params::default();
    let hs = [0.01, 0.005, 0.0025];
    let t_end = 10.0;
    println!("Two-mass oscillator (defaults: m1 = m2 = 1, k1 = k2 = 1, kc = 10, u1(0) = 1), max |u - exact| over t <= {t_end}:\n");
    println!("| scheme | h = {} | h = {} | h = {} | order | vs monolithic (h = {}) | iterations per window (h = {}) |", hs[0], hs[1], hs[2], hs[2], hs[2]);
    println!("|---|---|---|---|---|---|---|");
    for case in order_cases() {
        let errs: Vec<f64> = hs
            .iter()
            .map(|&h| two_mass_errors(&p, &case.coupling, h, t_end).0)
            .collect();
        let o = orders(&errs);
        let (_, res) = two_mass_errors(&p, &case.coupling, hs[2], t_end);
        let mono = two_mass_vs_monolithic(&p, &case.coupling, hs[2], t_end);
        println!(
            "| {} | {:.3e} | {:.3e} | {:.3e} | {:.2}, {:.2} | {:.1e} | {:.2} |",
            case.label,
            errs[0],
            errs[1],
            errs[2],
            o[0],
            o[1],
            mono,
            res.mean_iterations()
        );
    }
}

fn limits_table() {
    let ratios = [0.01, 0.1, 1.0, 10.0, 100.0];
    println!("Largest stable step h_max * omega_max of the explicit schemes (m1 = 1, k1 = k2 = 1, kc = 10, wall dampers c1 = c2 = 0.1; stable: the energy never exceeds twice its start and ends below it after 200 periods of the highest mode):\n");
    print!("| scheme |");
    for r in ratios {
        print!(" m2/m1 = {r} |");
    }
    println!();
    print!("|---|");
    for _ in ratios {
        print!("---|");
    }
    println!();
    for case in order_cases()
        .into_iter()
        .filter(|c| !c.coupling.scheme.is_implicit())
    {
        print!("| {} |", case.label);
        for r in ratios {
            let p = limits_params(r);
            let hw = explicit_limit(&p, &case.coupling, 200.0) * omega_max(&p);
            if hw >= LIMIT_CAP {
                print!(" >= {LIMIT_CAP} |");
            } else {
                print!(" {hw:.3} |");
            }
        }
        println!();
    }
}

fn tube_table() {
    use scene::Acceleration::*;
    println!("Elastic tube (preCICE elastic-tube-1d: N = 100, dt = 0.01, 100 windows), serial implicit, relative 1e-5 on both fields, initial relaxation 0.01:\n");
    println!("| acceleration | reuse | filter | iterations per window (mean / max) | windows not converged |");
    println!("|---|---|---|---|---|");
    for (acc, reuse, filter) in [
        (Aitken, 0, 0.0),
        (IqnIls, 0, 1e-8),
        (IqnIls, 0, 1e-3),
        (IqnIls, 2, 1e-3),
        (IqnIls, 8, 1e-3),
        (IqnIls, 8, 1e-2),
        (IqnIls, 8, 1e-4),
        (IqnIls, 8, 1e-6),
        (IqnIls, 16, 1e-3),
    ] {
        let c = tube_coupling(acc, reuse, filter);
        let (reuse, filter) = if acc == IqnIls {
            (reuse.to_string(), format!("{filter:e}"))
        } else {
            ("-".into(), "-".into())
        };
        match tube(&c) {
            Ok(r) if r.stopped.is_none() => println!(
                "| {acc:?} | {reuse} | {filter} | {:.2} / {} | {} |",
                r.mean_iterations(),
                r.max_iterations,
                r.not_converged
            ),
            Ok(r) => println!(
                "| {acc:?} | {reuse} | {filter} | stopped: {} | |",
                r.stopped.unwrap()
            ),
            Err(e) => println!("| {acc:?} | {reuse} | {filter} | failed: {e} | |"),
        }
    }
    let mut c = tube_coupling(None, 0, 0.0);
    c.scheme = scene::Scheme::SerialExplicit;
    match tube(&c) {
        Ok(r) => println!(
            "| serial_explicit (no iterations) | - | - | {} |  |",
            r.stopped
                .map(|s| format!("stopped after {} windows: {s}", r.windows))
                .unwrap_or_else(|| "completed".into())
        ),
        Err(e) => println!("| serial_explicit (no iterations) | - | - | failed: {e} | |"),
    }
    let mut c = tube_coupling(IqnIls, 8, 1e-3);
    c.scheme = scene::Scheme::ParallelImplicit;
    match tube(&c) {
        Ok(r) => println!(
            "| IqnIls, parallel_implicit | 8 | 1e-3 | {:.2} / {} | {} |",
            r.mean_iterations(),
            r.max_iterations,
            r.not_converged
        ),
        Err(e) => println!("| IqnIls, parallel_implicit | 8 | 1e-3 | failed: {e} | |"),
    }
}

/// iqn_jacobian (the tube FMUs' derivatives) against IQN-ILS and Aitken on the elastic tube:
/// iterations, wall time (median of `runs` alternating in-process runs) and the largest
/// difference of the recorded pressure and cross section from the IQN-ILS run.
fn jacobian_table(runs: usize) {
    use scene::Acceleration::*;
    let cases = [
        (IqnJacobian, 0, 0),
        (IqnIls, 8, 0),
        (IqnIls, 0, 0),
        (Aitken, 0, 0),
        (IqnJacobian, 0, 1),
        (IqnIls, 8, 1),
        (Aitken, 0, 1),
        (IqnJacobian, 0, 2),
        (IqnIls, 8, 2),
    ];
    let mut times = vec![Vec::new(); cases.len()];
    let mut results = Vec::new();
    for round in 0..runs {
        for (k, &(acc, reuse, extrapolation)) in cases.iter().enumerate() {
            let mut c = tube_coupling(acc, reuse, 1e-3);
            c.extrapolation = Some(extrapolation);
            let t0 = std::time::Instant::now();
            let r = tube(&c);
            times[k].push(t0.elapsed().as_secs_f64());
            if round == 0 {
                results.push(r);
            }
        }
    }
    let reference = results[1].as_ref().ok().cloned();
    println!("Elastic tube, serial implicit, relative 1e-5 on both fields, initial relaxation 0.01, filter 1e-3; wall time the median of {runs} alternating in-process runs:\n");
    println!("| acceleration | reuse | extrapolation | iterations per window (mean / max) | windows not converged | wall s | largest difference from IQN-ILS reuse 8, extrapolation 0 (y[1], y[51], x[1], x[51]), relative |");
    println!("|---|---|---|---|---|---|---|");
    for (k, &(acc, reuse, e)) in cases.iter().enumerate() {
        let mut t = times[k].clone();
        t.sort_by(f64::total_cmp);
        let wall = t[t.len() / 2];
        let reuse = if matches!(acc, IqnIls) {
            reuse.to_string()
        } else {
            "-".into()
        };
        match &results[k] {
            Ok(r) if r.stopped.is_none() => {
                let diff = reference.as_ref().map_or(f64::NAN, |q| {
                    ["a.y[1]", "a.y[51]", "b.x[1]", "b.x[51]"]
                        .iter()
                        .map(|n| {
                            let (a, b) = (r.column(n).unwrap(), q.column(n).unwrap());
                            let scale = b.iter().fold(0.0f64, |m, v| m.max(v.abs()));
                            a.iter()
                                .zip(&b)
                                .fold(0.0f64, |m, (x, y)| m.max((x - y).abs()))
                                / scale
                        })
                        .fold(0.0, f64::max)
                });
                println!(
                    "| {acc:?} | {reuse} | {e} | {:.2} / {} | {} | {wall:.3} | {diff:.1e} |",
                    r.mean_iterations(),
                    r.max_iterations,
                    r.not_converged
                )
            }
            Ok(r) => println!(
                "| {acc:?} | {reuse} | {e} | stopped: {} | | {wall:.3} | |",
                r.stopped.clone().unwrap()
            ),
            Err(err) => println!("| {acc:?} | {reuse} | {e} | failed: {err} | | | |"),
        }
    }
}

fn main() {
    let what = std::env::args().nth(1).unwrap_or_default();
    if what == "jacobian" {
        let runs = std::env::args()
            .nth(2)
            .and_then(|r| r.parse().ok())
            .unwrap_or(5);
        jacobian_table(runs);
        return;
    }
    if what.is_empty() || what == "order" {
        order_table();
        println!();
    }
    if what.is_empty() || what == "limits" {
        limits_table();
        println!();
    }
    if what.is_empty() || what == "tube" {
        tube_table();
    }
}
