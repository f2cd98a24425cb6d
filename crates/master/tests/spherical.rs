//! The spherical fluid model (`fluid.model = "spherical"`, docs/SPHERICAL.md) against the
//! boundary-element model, coupled to the compliant sphere through the master (docs/VALIDATION.md
//! section 9).

mod common;
use common::{cosim, fresh_dir};
use std::collections::HashMap;
use std::path::Path;

fn history(dir: &Path) -> HashMap<String, Vec<f64>> {
    let text = std::fs::read_to_string(dir.join("history.csv")).unwrap();
    let mut lines = text.lines();
    let names: Vec<String> = lines
        .next()
        .unwrap()
        .split(',')
        .map(str::to_owned)
        .collect();
    let mut cols: HashMap<String, Vec<f64>> = names.iter().map(|n| (n.clone(), vec![])).collect();
    for line in lines {
        for (n, v) in names.iter().zip(line.split(',')) {
            cols.get_mut(n).unwrap().push(v.parse().unwrap_or(f64::NAN));
        }
    }
    cols
}

/// Linear interpolation of `(t, x)` at `at`.
fn interp(t: &[f64], x: &[f64], at: f64) -> f64 {
    let k = t.partition_point(|&s| s < at).clamp(1, t.len() - 1);
    let f = (at - t[k - 1]) / (t[k] - t[k - 1]);
    x[k - 1] + f * (x[k] - x[k - 1])
}

/// The time of the first minimum of R_eq in a history.
fn first_minimum(h: &HashMap<String, Vec<f64>>) -> f64 {
    let (t, r) = (&h["t"], &h["r_eq"]);
    let k = (1..r.len() - 1)
        .find(|&k| r[k] <= r[k - 1] && r[k] <= r[k + 1] && t[k] > 1.0)
        .unwrap_or(r.len() - 1);
    t[k]
}

/// Z0 = 4 over the compliant sphere (M* = 226, serial explicit, the scene's generalised-alpha):
/// the structure's north and south pole velocity and displacement histories of the two fluid
/// models agree within 3 % of their peaks up to t = 1.8 (before the final collapse, where the
/// BEM bubble jets and the spherical one cannot), the peaks within 1 %, the volume minimum's time
/// within 0.3 % and R_eq max within 0.5 %.
///
/// Tolerances: measured 1.2 % (vn north), 0.4 % (un north), 0.4 % (vn south), 0.6 % (un south),
/// peaks <= 0.6 %, t_min 0.18 %, R_eq max 0.30 % (docs/VALIDATION.md section 9). What the
/// comparison can resolve: the BEM's own change from dt_max = 0.01 to 0.0025 moves these
/// histories by 1.4 - 3.6 %, from 16 to 30 bubble panels by 0.15 - 1.3 % and its t_min by 0.12 %;
/// the spherical model's first neglected term at this standoff is of relative order
/// (R_max / d)^3 = 1/64 = 1.6 % (the quadrupole of the bubble's reflection, docs/SPHERICAL.md).
#[test]
fn the_coupled_response_at_z0_4_matches_the_bem() {
    let sets = [
        "bubble.z0=4",
        "bubble.panels=16",
        "boundary.sphere_panels=30",
        "structure.fe.meridional_elements=30",
        "numerics.dt_max=0.0025",
    ];
    let mut runs = vec![];
    for model in ["boundary_element", "spherical"] {
        let out = fresh_dir("bcosim-sph", model);
        let mut args = vec![
            "run",
            "scenes/compliant_sphere.toml",
            "--in-process",
            "--no-plots",
            "--out",
            out.to_str().unwrap(),
        ];
        let model_set = format!("fluid.model={model}");
        for s in sets.iter().copied().chain([model_set.as_str()]) {
            args.extend(["--set", s]);
        }
        let o = cosim(&args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        runs.push(history(&out));
    }
    let (bem, sph) = (&runs[0], &runs[1]);
    for name in [
        "structure_vn_north",
        "structure_un_north",
        "structure_vn_south",
        "structure_un_south",
    ] {
        let base = |h: &HashMap<String, Vec<f64>>| {
            if name.contains("_un_") {
                h[name][0]
            } else {
                0.0
            }
        };
        let (b0, s0) = (base(bem), base(sph));
        let (mut peak_b, mut peak_s, mut worst) = (0.0f64, 0.0f64, 0.0f64);
        for (k, &t) in bem["t"].iter().enumerate() {
            if t > 1.8 {
                break;
            }
            let b = bem[name][k] - b0;
            let s = interp(&sph["t"], &sph[name], t) - s0;
            peak_b = peak_b.max(b.abs());
            worst = worst.max((b - s).abs());
        }
        for (k, &t) in sph["t"].iter().enumerate() {
            if t <= 1.8 {
                peak_s = peak_s.max((sph[name][k] - s0).abs());
            }
        }
        assert!(
            worst <= 0.03 * peak_b,
            "{name}: {worst:e} of the peak {peak_b:e}"
        );
        assert!(
            (peak_s - peak_b).abs() <= 0.01 * peak_b,
            "{name}: peaks {peak_b:e} (BEM) {peak_s:e}"
        );
    }
    let (tb, ts) = (first_minimum(bem), first_minimum(sph));
    assert!((ts - tb).abs() <= 3e-3 * tb, "t_min {tb} (BEM) {ts}");
    let rmax = |h: &HashMap<String, Vec<f64>>| h["r_eq"].iter().copied().fold(0.0, f64::max);
    let (rb, rs) = (rmax(bem), rmax(sph));
    assert!((rs - rb).abs() <= 5e-3 * rb, "R_eq max {rb} (BEM) {rs}");
}
