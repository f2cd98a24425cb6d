//! Coupling-scheme measurements on the two benchmark pairs of `testing/benchmarks`, run by the
//! master's own schemes ([`master::scheme`]) through [`master::pair`], with the models linked
//! in-process ([`master::participant::Local`], the very code the FMUs export; the FMU path is
//! checked against it in `tests/`).
//!
//! - [`two_mass_errors`]: the error of a scheme against the closed form at a step size, for the
//!   order table;
//! - [`two_mass_stable`] / [`explicit_limit`]: whether an explicit scheme stays bounded, and the
//!   largest stable step by bisection, against the mass ratio;
//! - [`tube`]: iterations per window on the preCICE elastic tube.
//!
//! `cargo run --release -p scheme_study` prints the tables of docs/COUPLING.md.

use benchmarks::two_mass::{self, Params};
use master::pair::{Member, Names, Pair, PairConfig, PairResult, SideConfig, TimeConfig};
use master::participant::Local;
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

/// A scheme by name with its settings, as a scene's `[coupling]` table.
#[derive(Debug, Clone)]
pub struct Case {
    pub label: &'static str,
    pub coupling: scene::Coupling,
}

fn coupling(scheme: scene::Scheme) -> scene::Coupling {
    scene::Coupling {
        scheme,
        ..Default::default()
    }
}

/// The schemes of the order table: every explicit variant and the implicit ones converged tight.
pub fn order_cases() -> Vec<Case> {
    use scene::Scheme::*;
    let implicit = |s, interpolation| scene::Coupling {
        scheme: s,
        acceleration: Some(scene::Acceleration::IqnIls),
        tolerance: Some(1e-13),
        field: Some(scene::ConvergenceField::Both),
        max_iterations: 100,
        reuse: 0,
        interpolation: Some(interpolation),
        ..Default::default()
    };
    vec![
        Case {
            label: "serial_explicit (B first; interpolation 1)",
            coupling: coupling(SerialExplicit),
        },
        Case {
            label: "serial_explicit, extrapolation 1",
            coupling: scene::Coupling {
                extrapolation: Some(1),
                ..coupling(SerialExplicit)
            },
        },
        Case {
            label: "serial_explicit_fluid_first (A first)",
            coupling: coupling(SerialExplicitFluidFirst),
        },
        Case {
            label: "serial_explicit_fluid_first, extrapolation 1",
            coupling: scene::Coupling {
                extrapolation: Some(1),
                ..coupling(SerialExplicitFluidFirst)
            },
        },
        Case {
            label: "parallel_explicit",
            coupling: coupling(ParallelExplicit),
        },
        Case {
            label: "parallel_explicit, extrapolation 1",
            coupling: scene::Coupling {
                extrapolation: Some(1),
                ..coupling(ParallelExplicit)
            },
        },
        Case {
            label: "serial_implicit, interpolation 0",
            coupling: implicit(SerialImplicit, 0),
        },
        Case {
            label: "serial_implicit, interpolation 1",
            coupling: implicit(SerialImplicit, 1),
        },
        Case {
            label: "parallel_implicit, interpolation 0",
            coupling: implicit(ParallelImplicit, 0),
        },
        Case {
            label: "parallel_implicit, interpolation 1",
            coupling: implicit(ParallelImplicit, 1),
        },
    ]
}

fn side(inputs: &str, outputs: &str, record: &[&str], params: BTreeMap<String, f64>) -> SideConfig {
    SideConfig {
        fmu: PathBuf::new(),
        inputs: Names::Base(inputs.into()),
        outputs: Names::Base(outputs.into()),
        record: record.iter().map(|s| s.to_string()).collect(),
        parameters: params,
    }
}

/// The pair file equivalent of a two-mass run.
pub fn two_mass_config(p: &Params, c: &scene::Coupling, h: f64, t_end: f64) -> PairConfig {
    let a: BTreeMap<String, f64> = [
        ("m1", p.m1),
        ("k1", p.k1),
        ("c1", p.c1),
        ("kc", p.kc),
        ("cc", p.cc),
        ("u1_0", p.u1_0),
        ("v1_0", p.v1_0),
    ]
    .iter()
    .map(|(k, v)| (k.to_string(), *v))
    .collect();
    let b: BTreeMap<String, f64> = [
        ("m2", p.m2),
        ("k2", p.k2),
        ("c2", p.c2),
        ("u2_0", p.u2_0),
        ("v2_0", p.v2_0),
    ]
    .iter()
    .map(|(k, v)| (k.to_string(), *v))
    .collect();
    PairConfig {
        name: "two_mass".into(),
        a: side("x", "y", &["u1", "v1"], a),
        b: side("y", "x", &["x[1]", "x[2]"], b),
        time: TimeConfig { dt: h, t_end },
        coupling: c.clone(),
    }
}

/// The two-mass pair in-process.
pub fn two_mass_pair(cfg: &PairConfig) -> Pair {
    let here = Path::new(".");
    let a = Local::<two_mass::TwoMassA>::from_resources("two_mass_a", here).expect("A");
    let b = Local::<two_mass::TwoMassB>::from_resources("two_mass_b", here).expect("B");
    Pair::new(
        Member::new(Box::new(a), &cfg.a).expect("connect A"),
        Member::new(Box::new(b), &cfg.b).expect("connect B"),
    )
    .expect("pair")
}

/// Largest errors of u1 and u2 against the closed form over the run, and the run.
pub fn two_mass_errors(p: &Params, c: &scene::Coupling, h: f64, t_end: f64) -> (f64, PairResult) {
    let cfg = two_mass_config(p, c, h, t_end);
    let res = master::pair::run(two_mass_pair(&cfg), &cfg).expect("run");
    let t = res.column("t").expect("t");
    let u1 = res.column("a.u1").expect("u1");
    let u2 = res.column("b.x[1]").expect("u2");
    let mut err: f64 = 0.0;
    for i in 0..t.len() {
        let (e1, _, e2, _) = two_mass::closed_form(p, t[i]);
        err = err.max((u1[i] - e1).abs()).max((u2[i] - e2).abs());
    }
    if res.stopped.is_some() || !err.is_finite() {
        err = f64::INFINITY;
    }
    (err, res)
}

/// The largest error against the monolithic trapezoidal solution with the same step.
pub fn two_mass_vs_monolithic(p: &Params, c: &scene::Coupling, h: f64, t_end: f64) -> f64 {
    let cfg = two_mass_config(p, c, h, t_end);
    let res = master::pair::run(two_mass_pair(&cfg), &cfg).expect("run");
    let mono = two_mass::monolithic(p, h, t_end);
    let u1 = res.column("a.u1").expect("u1");
    let u2 = res.column("b.x[1]").expect("u2");
    assert_eq!(mono.len(), u1.len(), "same windows");
    mono.iter()
        .zip(u1.iter().zip(&u2))
        .map(|((_, x), (a, b))| (a - x[0]).abs().max((b - x[2]).abs()))
        .fold(0.0, f64::max)
}

/// Total mechanical energy of the two-mass system.
pub fn energy(p: &Params, u1: f64, v1: f64, u2: f64, v2: f64) -> f64 {
    0.5 * (p.m1 * v1 * v1 + p.m2 * v2 * v2 + p.k1 * u1 * u1 + p.k2 * u2 * u2)
        + 0.5 * p.kc * (u1 - u2) * (u1 - u2)
}

/// Is a two-mass run stable: does it end below its initial energy after `steps` steps without
/// ever exceeding twice it? (For a damped system: the scheme does not beat the physical damping.)
pub fn two_mass_stable(p: &Params, c: &scene::Coupling, h: f64, steps: usize) -> bool {
    let cfg = two_mass_config(p, c, h, h * steps as f64);
    let res = master::pair::run(two_mass_pair(&cfg), &cfg).expect("run");
    if res.stopped.is_some() {
        return false;
    }
    let e0 = energy(p, p.u1_0, p.v1_0, p.u2_0, p.v2_0);
    let cols: Vec<Vec<f64>> = ["a.u1", "a.v1", "b.x[1]", "b.x[2]"]
        .iter()
        .map(|n| res.column(n).expect("column"))
        .collect();
    let e = |i: usize| energy(p, cols[0][i], cols[1][i], cols[2][i], cols[3][i]);
    let n = cols[0].len();
    (0..n).all(|i| e(i).is_finite() && e(i) <= 2.0 * e0) && e(n - 1) < e0
}

/// The parameters of the stability-limit table: the defaults with m2 = `ratio` m1 and wall
/// dampers c1 = c2 = 0.1 (damping ratio 0.011 in the high mode at m2 = 1).
pub fn limits_params(ratio: f64) -> Params {
    Params {
        m2: ratio,
        c1: 0.1,
        c2: 0.1,
        ..Params::default()
    }
}

/// The highest natural frequency of the undamped coupled system.
pub fn omega_max(p: &Params) -> f64 {
    // det(K - w^2 M) = 0 for K = [[k1+kc, -kc], [-kc, k2+kc]], M = diag(m1, m2).
    let (a, d) = ((p.k1 + p.kc) / p.m1, (p.k2 + p.kc) / p.m2);
    let off = p.kc * p.kc / (p.m1 * p.m2);
    let tr = a + d;
    let disc = ((a - d) * (a - d) + 4.0 * off).sqrt();
    (0.5 * (tr + disc)).sqrt()
}

/// The largest h * omega_max [`explicit_limit`] tries.
pub const LIMIT_CAP: f64 = 4.0;

/// The largest stable step of an explicit scheme (bisection in log h between `lo`, stable, and
/// `hi`, unstable, to 1 %), over `periods` periods of the highest mode; `LIMIT_CAP / omega_max`
/// if that is stable.
pub fn explicit_limit(p: &Params, c: &scene::Coupling, periods: f64) -> f64 {
    let w = omega_max(p);
    let steps_for = |h: f64| ((periods * 2.0 * std::f64::consts::PI / w) / h).ceil() as usize;
    let (mut lo, mut hi) = (1e-4 / w, LIMIT_CAP / w);
    if !two_mass_stable(p, c, lo, steps_for(lo).min(200_000)) {
        return 0.0;
    }
    if two_mass_stable(p, c, hi, steps_for(hi)) {
        return hi;
    }
    while hi / lo > 1.01 {
        let mid = (lo * hi).sqrt();
        if two_mass_stable(p, c, mid, steps_for(mid).min(200_000)) {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    lo
}

/// The elastic-tube pair file equivalent (scenes/pairs/elastic_tube.toml) with a coupling.
pub fn tube_config(c: &scene::Coupling) -> PairConfig {
    PairConfig {
        name: "elastic_tube".into(),
        a: side("x", "y", &["y[1]", "y[51]"], BTreeMap::new()),
        b: side("y", "x", &["x[1]", "x[51]"], BTreeMap::new()),
        time: TimeConfig {
            dt: 0.01,
            t_end: 1.0,
        },
        coupling: c.clone(),
    }
}

/// The tube's serial-implicit coupling as in the preCICE tutorial: relative 1e-5 on both fields,
/// initial relaxation 0.01.
pub fn tube_coupling(acc: scene::Acceleration, reuse: u32, filter: f64) -> scene::Coupling {
    scene::Coupling {
        scheme: scene::Scheme::SerialImplicit,
        acceleration: Some(acc),
        relaxation: 0.01,
        tolerance: Some(1e-5),
        // the held first guess of the tutorial (the bubble default of iqn_jacobian is 2)
        extrapolation: Some(0),
        field: Some(scene::ConvergenceField::Both),
        max_iterations: 100,
        reuse,
        filter,
        ..Default::default()
    }
}

/// Run the elastic tube in-process.
pub fn tube(c: &scene::Coupling) -> Result<PairResult, String> {
    let cfg = tube_config(c);
    let here = Path::new(".");
    let a = Local::<benchmarks::elastic_tube::TubeFluid>::from_resources("tube_fluid", here)
        .map_err(|e| e.to_string())?;
    let b = Local::<benchmarks::elastic_tube::TubeSolid>::from_resources("tube_solid", here)
        .map_err(|e| e.to_string())?;
    let pair = Pair::new(
        Member::new(Box::new(a), &cfg.a).map_err(|e| e.to_string())?,
        Member::new(Box::new(b), &cfg.b).map_err(|e| e.to_string())?,
    )
    .map_err(|e| e.to_string())?;
    master::pair::run(pair, &cfg).map_err(|e| e.to_string())
}

/// Observed order between successive step halvings.
pub fn orders(errors: &[f64]) -> Vec<f64> {
    errors.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}
