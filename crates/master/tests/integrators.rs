//! The error-controlled integrators of the bubble surface (`numerics.integrator`,
//! crates/fluid/src/model/rk.rs) coupled to a structure through the master: Dormand-Prince 5(4)
//! under the default implicit coupling on compliant_sphere, with linear panels and with the spline
//! surface, against the report's Heun step on the same scene.

mod common;
use common::{cosim, fresh_dir, summary};

/// compliant_sphere to t = 1.2 (the growth and the start of the collapse; the collapse itself
/// under Dormand-Prince's error control stalls near the sphere, coupled or not, docs/ACCURACY.md,
/// "Fourth order in time") in-process, once with Heun and once with Dormand-Prince at the default
/// tolerance on each surface: every run reaches t_end under the serial implicit coupling, and the
/// largest equivalent radius of Dormand-Prince on the Heun run's panels is Heun's within 1e-4
/// (measured 2.1e-5, Heun's own time error), on the spline surface within 1.5e-3 (measured 8.2e-4:
/// the linear panels' spatial error at N = 30).
#[test]
fn dormand_prince_runs_coupled_under_the_implicit_coupling() {
    let dir = fresh_dir("integrators", "compliant");
    let run = |name: &str, set: &[&str]| {
        let out = dir.join(name);
        let mut args = vec![
            "run",
            "scenes/compliant_sphere.toml",
            "--in-process",
            "--no-plots",
            "--set",
            "time.t_end=1.2",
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
        let s = summary(&out);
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
        s["r_eq_max"].as_f64().unwrap()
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
    assert!((dp - heun).abs() < 1e-4, "{dp} {heun}");
    assert!((spline - heun).abs() < 1.5e-3, "{spline} {heun}");
    assert!(spline != dp, "the spline surface was not used");
    let _ = std::fs::remove_dir_all(&dir);
}
