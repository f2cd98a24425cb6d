//! `bubble-cosim run --estimate-error` (docs/OUTPUTS.md, "The error of a run"): the estimate
//! holds the true error of figures with independent references, and is not wildly larger.

mod common;
use common::{cosim, fresh_dir};

/// Run `scene` in-process with the estimate; summary.json.
fn estimated(name: &str, scene: &str, extra: &[&str]) -> serde_json::Value {
    let out = fresh_dir("error_estimate", name);
    let o = out.to_str().unwrap();
    let args = [
        &[
            "run",
            scene,
            "--in-process",
            "--no-plots",
            "--estimate-error",
            "--out",
            o,
        ],
        extra,
    ]
    .concat();
    let r = cosim(&args);
    assert!(
        r.status.success(),
        "{name}: exit {:?}\n{}",
        r.status.code(),
        String::from_utf8_lossy(&r.stderr)
    );
    for level in ["level1", "level2"] {
        assert!(out
            .join("error_estimate")
            .join(level)
            .join("summary.json")
            .exists());
    }
    let text = std::fs::read_to_string(out.join("summary.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

/// The true error of `value` against `reference` lies within the estimate, and the estimate is
/// at most twice the true error (so the band is not vacuous), with an observed order near 2.
fn holds(s: &serde_json::Value, figure: &str, value: f64, reference: f64) {
    let est = s[format!("{figure}_error_estimate")]
        .as_f64()
        .unwrap_or_else(|| panic!("no estimate of {figure}: {s}"));
    let row = s["error_estimate"]["estimates"]
        .as_array()
        .unwrap()
        .iter()
        .find(|e| e[0] == figure)
        .unwrap()[1]
        .clone();
    let order = row["order"].as_f64().expect("an observed order");
    let truth = (value - reference).abs();
    assert!(
        truth <= est && est <= 2.0 * truth,
        "{figure}: true error {truth:.3e}, estimate {est:.3e}"
    );
    assert!((1.5..3.0).contains(&order), "{figure}: order {order}");
}

#[test]
fn the_estimate_holds_the_rayleigh_collapse_time_error() {
    let s = estimated("rayleigh", "scenes/rayleigh.toml", &[]);
    // measured: t_c 0.914189 (-4.92e-4), Richardson 4.93e-4 at order 2.01
    holds(
        &s,
        "collapse_time",
        s["collapse_time"].as_f64().unwrap(),
        0.914681,
    );
}

#[test]
fn the_estimate_holds_the_free_field_minimum() {
    let s = estimated(
        "free_field",
        "scenes/free_field.toml",
        &["--set", "time.t_end=2.3"],
    );
    let first = &s["r_eq_minima"][0];
    // measured: t_min 1.858218 (-8.9e-4, Richardson 9.6e-4), R_min 0.088072 (-2.18e-4,
    // Richardson 2.05e-4: the safety factor 1.25 is what makes the band hold it)
    holds(
        &s,
        "first_minimum_time",
        first[0].as_f64().unwrap(),
        1.859109,
    );
    holds(
        &s,
        "first_minimum_radius",
        first[1].as_f64().unwrap(),
        0.08829,
    );
}

#[test]
fn the_estimate_holds_the_explosion_period() {
    let s = estimated(
        "explosion",
        "scenes/explosion_eps100.toml",
        &["--set", "time.t_end=2.3"],
    );
    // measured: period 1.987159 (-1.49e-3), Richardson 1.46e-3 at order 2.04
    holds(
        &s,
        "first_minimum_time",
        s["r_eq_minima"][0][0].as_f64().unwrap(),
        1.98865,
    );
}
