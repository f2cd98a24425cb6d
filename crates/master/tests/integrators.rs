//! The error-controlled integrators of the bubble surface (`numerics.integrator`,
//! crates/fluid/src/model/rk.rs) coupled to a structure through the master: Dormand-Prince 5(4)
//! under the default implicit coupling on membrane_dz (a finite-element wall under a patch), with
//! linear panels and with the spline surface, against the report's Heun step on the same scene.
//! And on compliant_sphere to the collapse, where it once stalled (docs/ACCURACY.md, "Fourth
//! order in time").

mod common;
use common::{cosim, fresh_dir, History};

/// membrane_dz to t = 0.8 (the collapse toward the wall, before the jet; at the collapse itself
/// Dormand-Prince at the default tolerance ends with a node across the axis at t = 0.92652, Heun
/// with the poles meeting at 0.92466: a known gap) in-process, once with Heun and once with
/// Dormand-Prince on each surface: every run reaches t_end under the serial implicit coupling, and
/// the equivalent radius at t_end of Dormand-Prince on Heun's panels is Heun's within 3e-3
/// (measured 1.9e-3, 2026-12-24; the spline surface within 1e-2).
#[test]
fn dormand_prince_runs_coupled_under_the_implicit_coupling() {
    let dir = fresh_dir("integrators", "compliant");
    let run = |name: &str, set: &[&str]| {
        let out = dir.join(name);
        let mut args = vec![
            "run",
            "scenes/membrane_dz.toml",
            "--in-process",
            "--no-plots",
            "--set",
            "time.t_end=0.8",
            "--out",
            out.to_str().unwrap(),
        ];
        for s in set {
            args.extend(["--set", s]);
        }
        let o = cosim(&args);
        assert!(
            o.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let s = common::summary(&out);
        assert_eq!(s["end_reason"], "reached time.t_end", "{name}: {s}");
        let coupling = s["coupling"].as_str().unwrap().to_owned();
        assert!(
            coupling.starts_with("serial_implicit"),
            "{name}: {coupling}"
        );
        assert!(
            s["mean_iterations_per_step"].as_f64().unwrap() > 1.0,
            "{name}"
        );
        let h = History::of(&out);
        h.last()[h.col("r_eq")]
    };
    let heun = run("heun", &[]);
    let dp = run("dp", &["numerics.integrator=dormand_prince"]);
    let spline = run(
        "dp_spline",
        &[
            "numerics.integrator=dormand_prince",
            "numerics.surface=spline",
        ],
    );
    println!("r_eq at t_end: heun {heun}, dormand_prince {dp}, with the spline surface {spline}");
    assert!((dp - heun).abs() < 3e-3 * heun, "{dp} {heun}");
    assert!((spline - heun).abs() < 1e-2 * heun, "{spline} {heun}");
    assert!(spline != dp, "the spline surface was not used");
    let _ = std::fs::remove_dir_all(&dir);
}

/// compliant_sphere (the default implicit coupling, 61-node shell) to the poles' meeting under
/// Dormand-Prince, in-process: the run ends with the poles met within a step budget, its
/// collapse time within 1e-4 of Bogacki-Shampine's and its height within 1e-3 (measured
/// 2026-12-24: 197 steps against 220, t_c 1.897097 against 1.897099, z_c 0.97020 against
/// 0.97049; the heights differ by the coupling windows' error, both within 3e-4 of the run
/// with windows of 0.001, 0.97043 and 0.97046). Before, its steps stalled at t = 1.896.
#[test]
fn dormand_prince_reaches_the_collapse_on_the_compliant_sphere() {
    let dir = fresh_dir("integrators", "sphere");
    let run = |name: &str| {
        let out = dir.join(name);
        let o = cosim(&[
            "run",
            "scenes/compliant_sphere.toml",
            "--in-process",
            "--no-plots",
            "--set",
            &format!("numerics.integrator={name}"),
            "--out",
            out.to_str().unwrap(),
        ]);
        assert!(
            o.status.success(),
            "{name}: {}",
            String::from_utf8_lossy(&o.stderr)
        );
        let s = common::summary(&out);
        assert_eq!(s["end_reason"], "collapsed: the poles met", "{name}: {s}");
        let f = |k: &str| s[k].as_f64().unwrap();
        (f("collapse_time"), f("collapse_height"), f("steps"))
    };
    let (t_dp, z_dp, steps) = run("dormand_prince");
    let (t_bs, z_bs, _) = run("bogacki_shampine");
    println!(
        "dormand_prince t_c {t_dp} z_c {z_dp} in {steps} steps; bogacki_shampine {t_bs} {z_bs}"
    );
    assert!(steps < 400.0, "{steps}");
    assert!((t_dp - t_bs).abs() < 1e-4, "{t_dp} {t_bs}");
    assert!((z_dp - z_bs).abs() < 1e-3, "{z_dp} {z_bs}");
    let _ = std::fs::remove_dir_all(&dir);
}
