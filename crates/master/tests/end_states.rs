//! The named ends of a run through the FMUs (docs/STABILITY.md, "How a run ends"): the canonical
//! collapses finish with exit 0 and measured values; a gas bubble runs through its rebound; a
//! bubble that reaches the wall stops with its own reason; a sweep case past its time bound is
//! stopped and recorded.

mod common;
use common::{cosim, fresh_dir, summary};
use std::path::Path;

fn run(name: &str, scene: &str, extra: &[&str]) -> (i32, serde_json::Value) {
    let out = fresh_dir("end_states", name);
    let o = out.to_str().unwrap();
    let args = [&["run", scene, "--no-plots", "--out", o], extra].concat();
    let r = cosim(&args);
    let code = r.status.code().unwrap_or(-1);
    assert!(
        out.join("summary.json").exists(),
        "{name}: no summary (exit {code})\n{}",
        String::from_utf8_lossy(&r.stderr)
    );
    (code, summary(&out))
}

/// The compliant sphere coarse enough for a test: 16 bubble panels, 24 sphere panels and shell
/// elements.
const COARSE_SPHERE: [&str; 6] = [
    "--set",
    "bubble.panels=16",
    "--set",
    "boundary.sphere_panels=24",
    "--set",
    "structure.fe.meridional_elements=24",
];

fn num(s: &serde_json::Value, key: &str) -> f64 {
    s[key]
        .as_f64()
        .unwrap_or_else(|| panic!("{key} missing: {s}"))
}

#[test]
fn the_rayleigh_collapse_ends_at_its_minimum_volume_measured() {
    let (code, s) = run("rayleigh", "scenes/rayleigh.toml", &[]);
    assert_eq!(code, 0, "{s}");
    assert_eq!(s["end_reason"], "collapsed: minimum volume reached");
    assert_eq!(s["collapse_projected"], false);
    assert!(s.get("collapse_extrapolated").is_none(), "{s}");
    // measured 0.914189 at N = 30 (R_eq = 0.00995): -0.054 % from Rayleigh's 0.914681
    let tc = num(&s, "collapse_time");
    assert!((tc / 0.914681 - 1.0).abs() < 1e-3, "t_c {tc}");
    assert!(num(&s, "r_eq_min") < 0.01);
    assert!(num(&s, "energy_drift") < 1e-2, "{s}");
}

#[test]
fn a_gas_bubble_runs_through_its_rebound_into_the_second_cycle() {
    let (code, s) = run("free_field", "scenes/free_field.toml", &[]);
    assert_eq!(code, 0, "{s}");
    assert_eq!(s["end_reason"], "reached time.t_end");
    assert_eq!(num(&s, "t_end"), 4.0);
    let minima = s["r_eq_minima"].as_array().expect("r_eq_minima").clone();
    assert_eq!(minima.len(), 2, "{minima:?}");
    let (t1, r1) = (
        minima[0][0].as_f64().unwrap(),
        minima[0][1].as_f64().unwrap(),
    );
    let (t2, r2) = (
        minima[1][0].as_f64().unwrap(),
        minima[1][1].as_f64().unwrap(),
    );
    // Rayleigh-Plesset with the same data: R_min 0.0883 at 1.8591, periodic (no damping);
    // measured at N = 30: 0.08807 at 1.85822 and 0.08805 at 3.77997
    assert!(
        (t1 / 1.8591 - 1.0).abs() < 5e-3 && (r1 / 0.0883 - 1.0).abs() < 5e-3,
        "{t1} {r1}"
    );
    assert!(
        (r2 / r1 - 1.0).abs() < 5e-3,
        "second minimum {r2} against {r1}"
    );
    assert!(t2 > 3.7 && t2 < 3.8, "second minimum at {t2}");
    // measured 1.3e-3
    assert!(num(&s, "energy_drift") < 5e-3, "{s}");
}

#[test]
fn a_bubble_that_reaches_the_wall_or_the_structure_stops_at_the_contact() {
    // 0.05 between the bubble (R0 = 0.4) and the wall: it reaches the wall while it grows (from
    // z0 = 0.6 on, the wall's stagnation flattens it and the jet forms first)
    let (code, s) = run(
        "contact",
        "scenes/rigid_wall.toml",
        &["--set", "bubble.z0=0.45"],
    );
    assert_eq!(code, 0, "{s}");
    assert_eq!(s["end_reason"], "contact: the bubble reached the wall");
    assert_eq!(s["poles_met"], false);
    assert!(s["collapse_time"].is_null(), "{s}");
    // measured: t = 1.7315, after the maximum, as the bubble spreads along the wall
    assert!(num(&s, "t_end") > 1.0 && num(&s, "t_end") < 2.0, "{s}");
    // the compliant sphere through both FMUs: its own reason (measured: t = 0.244, 96 steps)
    let (code, s) = run(
        "contact_structure",
        "scenes/compliant_sphere.toml",
        &[&["--set", "bubble.z0=0.45"][..], &COARSE_SPHERE].concat(),
    );
    assert_eq!(code, 0, "{s}");
    assert_eq!(s["end_reason"], "contact: the bubble reached the structure");
    assert!(s["collapse_time"].is_null(), "{s}");
}

#[test]
fn a_sweep_case_past_its_time_bound_is_stopped_and_recorded() {
    let dir = fresh_dir("end_states", "timeout");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("slow.toml");
    let scene = common::root().join("scenes/rigid_wall.toml");
    std::fs::write(
        &file,
        format!(
            "[sweep]\nname = \"slow\"\nscene = \"{}\"\ntimeout_s = 1.0\n\n[[axis]]\nkey = \"numerics.dphi_max\"\nvalues = [1e-5]\n",
            scene.display()
        ),
    )
    .unwrap();
    let out = dir.join("out");
    let started = std::time::Instant::now();
    let r = cosim(&[
        "sweep",
        file.to_str().unwrap(),
        "--out",
        out.to_str().unwrap(),
    ]);
    assert!(
        started.elapsed().as_secs_f64() < 30.0,
        "the bound did not stop the case"
    );
    let cases: Vec<_> = std::fs::read_dir(out.join("cases"))
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.path().extension().is_some_and(|x| x == "json"))
        .collect();
    assert_eq!(cases.len(), 1, "{}", String::from_utf8_lossy(&r.stderr));
    let rec: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(cases[0].path()).unwrap()).unwrap();
    assert_eq!(rec["exit_code"], 124, "{rec}");
    assert!(
        rec["stderr_tail"]
            .as_str()
            .unwrap()
            .contains("sweep.timeout_s"),
        "{rec}"
    );
}

/// Every value of a run's history.csv is finite (a NaN or inf never reaches an output).
fn history_is_finite(dir: &Path) -> bool {
    let text = std::fs::read_to_string(dir.join("history.csv")).expect("history.csv");
    text.lines().skip(1).all(|l| {
        l.split(',')
            .all(|x| x.trim().parse::<f64>().map_or(true, f64::is_finite))
    })
}

/// Representative rows of the stability matrix (docs/STABILITY.md; the whole matrix is
/// `scripts/stability_matrix.py`), coarse and in-process: each ends as measured there, with exit
/// 0 for a named end or t_end and 3 for a stop, finite outputs and no panic.
#[test]
fn representative_rows_of_the_stability_matrix() {
    let coarse_sphere = COARSE_SPHERE;
    let rows: [(&str, &str, Vec<&str>, i32, &str); 6] = [
        (
            "light_shell_explicit",
            "scenes/compliant_sphere.toml",
            [
                &coarse_sphere[..],
                &["--set", "structure.fe.mass_ratio=0.05"],
                &["--set", "coupling.scheme=serial_explicit"],
            ]
            .concat(),
            3,
            "coupling instability",
        ),
        (
            "heavy_shell_explicit",
            "scenes/compliant_sphere.toml",
            [
                &coarse_sphere[..],
                &["--set", "structure.fe.mass_ratio=10000"],
                &["--set", "coupling.scheme=serial_explicit"],
            ]
            .concat(),
            0,
            "collapsed: the poles met",
        ),
        (
            "eight_panels",
            "scenes/rigid_wall.toml",
            vec!["--set", "bubble.panels=8"],
            3,
            "bubble surface invalid",
        ),
        (
            "strong_stiff_gas",
            "scenes/explosion_eps100.toml",
            vec![
                "--set",
                "bubble.panels=16",
                "--set",
                "gas.p_g0=1000",
                "--set",
                "gas.gamma=3",
            ],
            0,
            "reached time.t_end",
        ),
        (
            "vapour_from_a_hundredth",
            "scenes/vapour_growth.toml",
            vec!["--set", "bubble.r0=0.01", "--set", "bubble.panels=16"],
            0,
            "collapsed: minimum volume reached",
        ),
        (
            "membrane_at_1_02",
            "scenes/membrane_dz.toml",
            vec!["--set", "bubble.z0=1.02"],
            0,
            "collapsed: the poles met",
        ),
    ];
    for (name, scene, extra, code, end) in rows {
        let out = fresh_dir("matrix", name);
        let o = out.to_str().unwrap();
        let args = [
            &["run", scene, "--in-process", "--no-plots", "--out", o][..],
            &extra,
        ]
        .concat();
        let r = cosim(&args);
        let err = String::from_utf8_lossy(&r.stderr);
        assert_eq!(r.status.code(), Some(code), "{name}: {err}");
        let s = summary(&out);
        let reason = s["end_reason"].as_str().unwrap();
        assert!(reason.contains(end), "{name}: {reason}");
        assert!(
            history_is_finite(&out),
            "{name}: a non-finite value in history.csv"
        );
    }
}
