//! `bubble-cosim run --estimate-error`: the error of a run's headline figures from two coarser
//! runs and Richardson extrapolation with the observed order.
//!
//! The run itself is level 0. Level k (k = 1, 2) divides every fluid panel count by
//! `RATIO^k` (rounded, at least [`MIN_PANELS`]) and multiplies the step control (`dphi_max`,
//! `dt_max`) by the same factor, so that space and time are refined together: the linear panels
//! and Heun's step are both second order, and one mesh-size parameter `h ~ 1 / bubble.panels`
//! describes the discretisation. With `f_k = f + C h_k^p`, the three levels give the observed
//! order `p` (solved from `(f_1 - f_0) / (f_2 - f_1)`, which allows the unequal ratios that
//! rounding leaves) and Richardson's estimate `|f_1 - f_0| / ((h_1 / h_0)^p - 1)` of the error of
//! `f_0`. The reported estimate is that times the safety factor [`SAFETY`] = 1.25: Roache's grid
//! convergence index for three levels with an observed order, a band that is meant to hold the
//! true error (measured in docs/ACCURACY.md: Richardson alone was within 0.93 - 1.07 of the true
//! error on the reference cases, so without the factor it falls just short half the time).
//! Outside the asymptotic range (differences of opposite sign, or `p` outside
//! [`ORDER_RANGE`]) no order is reported and the estimate is the larger of the two differences,
//! which is conservative for any convergent sequence.
//!
//! A finite-element structure's elements along the interface (a shell's meridional elements, a
//! layered wall's radial ones) are divided as the panels are: its bilinear elements are second
//! order too, and a structure mesh held fixed under refined panels left its error out of the
//! estimate and the levels outside the asymptotic range (compliant_sphere's reference: order 1.83
//! in the collapse height with the 120 shell elements fixed, 2.21 with them refined). The elements
//! through the thickness stay the scene's (a layer's count is an array entry, and a thin shell
//! has one), so the estimate leaves that error out.

use serde::Serialize;

/// Refinement ratio between levels (sqrt 2: the coarsest level costs about an eighth of the run).
pub const RATIO: f64 = std::f64::consts::SQRT_2;

/// Safety factor on Richardson's estimate (Roache's grid convergence index, three levels).
pub const SAFETY: f64 = 1.25;

/// Smallest panel count of a coarse level.
pub const MIN_PANELS: usize = 8;

/// Orders accepted as observed: outside, the levels are not in the asymptotic range.
pub const ORDER_RANGE: (f64, f64) = (0.5, 6.0);

/// The figures whose error is estimated: summary.json's own, and the time and radius of the
/// first minimum of the equivalent radius (`r_eq_minima[0]`: a gas bubble's first collapse,
/// whose references docs/PHYSICS.md gives; `r_eq_min` may be a later cycle's).
pub const FIGURES: [&str; 6] = [
    "collapse_time",
    "collapse_height",
    "r_eq_max",
    "r_eq_min",
    "first_minimum_time",
    "first_minimum_radius",
];

/// The values of [`FIGURES`] in a summary.json (None where the run has none).
pub fn figures(summary: &serde_json::Value) -> Vec<Option<f64>> {
    let first = summary
        .get("r_eq_minima")
        .and_then(|m| m.get(0))
        .and_then(|p| p.as_array());
    let at = |i: usize| first.and_then(|p| p.get(i)).and_then(|v| v.as_f64());
    FIGURES
        .iter()
        .map(|f| match *f {
            "first_minimum_time" => at(0),
            "first_minimum_radius" => at(1),
            key => summary.get(key).and_then(|v| v.as_f64()),
        })
        .collect()
}

/// A step value for `--set`, to 12 significant digits (0.02, not 0.020000000000000004).
fn short(x: f64) -> String {
    let s = format!("{x:.11e}");
    s.parse::<f64>().map_or(s, |v| v.to_string())
}

/// The element counts a coarse level divides: (scene key, value) of the bubble's panels, of the
/// boundary's panels where it has some, and of a finite-element structure's elements along its
/// interface.
fn panel_counts(scene: &scene::Scene) -> Vec<(&'static str, usize)> {
    let mut v = vec![("bubble.panels", scene.bubble.panels)];
    match &scene.boundary {
        scene::Boundary::RigidWall {
            wall_model: scene::WallModel::Panels,
            wall_panels,
            ..
        } => v.push(("boundary.wall_panels", *wall_panels)),
        scene::Boundary::RigidSphere { sphere_panels, .. }
        | scene::Boundary::CompliantSphere { sphere_panels, .. } => {
            v.push(("boundary.sphere_panels", *sphere_panels))
        }
        scene::Boundary::CompliantPatch { patch_panels, .. } => {
            v.push(("boundary.patch_panels", *patch_panels))
        }
        _ => {}
    }
    let fe = scene
        .structure
        .as_ref()
        .filter(|s| s.model == scene::StructureModel::Fe)
        .and_then(|s| s.fe.as_ref());
    match fe {
        Some(scene::Fe::SphericalShell {
            meridional_elements,
            ..
        }) => v.push(("structure.fe.meridional_elements", *meridional_elements)),
        Some(scene::Fe::LayeredWall {
            radial_elements, ..
        }) => v.push(("structure.fe.radial_elements", *radial_elements)),
        None => {}
    }
    v
}

/// The smallest panel count whose coarsest level is not raised to [`MIN_PANELS`]
/// (`round(n / RATIO^2) >= MIN_PANELS`).
pub fn min_panels() -> usize {
    (MIN_PANELS..)
        .find(|&n| (n as f64 / (RATIO * RATIO)).round() as usize >= MIN_PANELS)
        .expect("a finite bound")
}

/// Refuse a scene whose coarse levels would be raised to [`MIN_PANELS`]: the levels would then
/// not refine by [`RATIO`] (or would coincide: 12 panels gives 8 and 8) and Richardson's
/// estimate would be meaningless. The message names the key, its coarse counts and the bound.
pub fn check_levels(scene: &scene::Scene) -> Result<(), String> {
    let least = min_panels();
    for (key, n) in panel_counts(scene) {
        if n < least {
            let level = |k: i32| ((n as f64 / RATIO.powi(k)).round() as usize).max(MIN_PANELS);
            return Err(format!(
                "--estimate-error: {key} = {n} gives coarse levels of {} and {} (each at least \
                 {MIN_PANELS}, so they no longer refine by sqrt 2): use {key} >= {least}",
                level(1),
                level(2)
            ));
        }
    }
    Ok(())
}

/// The `--set` overrides of coarse level `k` of `scene`, and the level's bubble panel count.
pub fn level_overrides(scene: &scene::Scene, k: u32) -> (Vec<String>, usize) {
    let f = RATIO.powi(k as i32);
    let coarse = |n: usize| ((n as f64 / f).round() as usize).max(MIN_PANELS);
    let nb = coarse(scene.bubble.panels);
    let mut set: Vec<String> = panel_counts(scene)
        .into_iter()
        .map(|(key, n)| format!("{key}={}", coarse(n)))
        .collect();
    let n = &scene.numerics;
    set.push(format!("numerics.dphi_max={}", short(n.dphi_max * f)));
    set.push(format!("numerics.dt_max={}", short(n.dt_max * f)));
    (set, nb)
}

/// The error estimate of one figure.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct Estimate {
    /// Estimated |error| of the finest level's value: [`SAFETY`] times `richardson`, or the
    /// larger difference without an observed order.
    pub error: f64,
    /// Richardson's estimate itself (without the safety factor), with an observed order.
    pub richardson: Option<f64>,
    /// Observed order, when the levels are in the asymptotic range.
    pub order: Option<f64>,
}

/// Richardson's estimate from values `f` at mesh sizes `h` (finest first, `h` increasing).
pub fn richardson(h: [f64; 3], f: [f64; 3]) -> Option<Estimate> {
    if f.iter().chain(&h).any(|v| !v.is_finite()) || !(h[0] < h[1] && h[1] < h[2]) {
        return None;
    }
    let (d1, d2) = (f[1] - f[0], f[2] - f[1]);
    let fallback = Estimate {
        error: d1.abs().max(d2.abs()),
        richardson: None,
        order: None,
    };
    if d1 == 0.0 {
        // the two finest agree to the last bit: the difference is the estimate
        return Some(Estimate {
            error: 0.0,
            richardson: None,
            order: None,
        });
    }
    if d2 == 0.0 || d1.signum() != d2.signum() {
        return Some(fallback);
    }
    // (h1^p - h0^p) / (h2^p - h1^p) = d1 / d2, monotone in p: bisection in the range
    let q = d1 / d2;
    let g = |p: f64| (h[1].powf(p) - h[0].powf(p)) / (h[2].powf(p) - h[1].powf(p)) - q;
    let (mut lo, mut hi) = ORDER_RANGE;
    if g(lo).signum() == g(hi).signum() {
        return Some(fallback);
    }
    for _ in 0..100 {
        let mid = 0.5 * (lo + hi);
        if g(mid).signum() == g(lo).signum() {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let p = 0.5 * (lo + hi);
    let e = d1.abs() / ((h[1] / h[0]).powf(p) - 1.0);
    Some(Estimate {
        error: SAFETY * e,
        richardson: Some(e),
        order: Some(p),
    })
}

/// One level's run as recorded in summary.json's `error_estimate`.
#[derive(Debug, Clone, Serialize)]
pub struct Level {
    pub bubble_panels: usize,
    pub overrides: Vec<String>,
    pub end_reason: String,
    pub exit_code: i32,
    pub wall_time_s: f64,
    /// The figures of [`FIGURES`] (None where the run has none, e.g. no collapse).
    pub values: Vec<Option<f64>>,
}

/// summary.json's `error_estimate`: the levels and, per figure, the estimate.
#[derive(Debug, Clone, Serialize)]
pub struct Report {
    pub method: &'static str,
    pub ratio: f64,
    pub levels: Vec<Level>,
    /// Per figure of [`FIGURES`]: the estimate (None where a level lacks the figure or failed).
    pub estimates: Vec<(String, Option<Estimate>)>,
}

impl Report {
    /// Why figure `i` of [`FIGURES`] has no estimate: the first level that did not end cleanly
    /// (its exit status and reason), or the first that lacks the figure, or values that give no
    /// estimate.
    pub fn why_none(&self, i: usize) -> String {
        if self.levels.len() < 3 {
            return format!(
                "only {} of the 3 levels ran (interrupted)",
                self.levels.len()
            );
        }
        if let Some((k, l)) = self
            .levels
            .iter()
            .enumerate()
            .find(|(_, l)| l.exit_code != 0)
        {
            return format!("level {k} exited with {}: {}", l.exit_code, l.end_reason);
        }
        match self.levels.iter().position(|l| l.values[i].is_none()) {
            Some(k) => format!(
                "level {k} has no {} ({})",
                FIGURES[i], self.levels[k].end_reason
            ),
            None => "the three values give no estimate (not finite)".into(),
        }
    }

    /// The estimates from level 0 (the run) and the coarse levels.
    pub fn new(levels: Vec<Level>) -> Report {
        let estimates = FIGURES
            .iter()
            .enumerate()
            .map(|(i, name)| {
                let est = (levels.len() == 3 && levels.iter().all(|l| l.exit_code == 0))
                    .then(|| {
                        let f: Option<Vec<f64>> = levels.iter().map(|l| l.values[i]).collect();
                        let f = f?;
                        let h = [0, 1, 2].map(|k| 1.0 / levels[k].bubble_panels as f64);
                        richardson(h, [f[0], f[1], f[2]])
                    })
                    .flatten();
                (name.to_string(), est)
            })
            .collect();
        Report {
            method: "Richardson extrapolation with the observed order over three levels \
                     (panels / sqrt 2 and step x sqrt 2 per level), times the safety factor 1.25 \
                     (grid convergence index)",
            ratio: RATIO,
            levels,
            estimates,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_second_order_sequence_gives_order_two_and_the_true_error() {
        let h = [1.0 / 32.0, 1.0 / 23.0, 1.0 / 16.0];
        let f = h.map(|h| 0.9 + 3.0 * h * h);
        let e = richardson(h, f).unwrap();
        assert!((e.order.unwrap() - 2.0).abs() < 1e-9, "{e:?}");
        assert!(
            (e.richardson.unwrap() - 3.0 * h[0] * h[0]).abs() < 1e-12,
            "{e:?}"
        );
        assert_eq!(e.error, SAFETY * e.richardson.unwrap());
    }

    #[test]
    fn an_oscillating_sequence_gives_no_order_and_the_larger_difference() {
        let e = richardson([1.0, 2.0, 3.0], [1.0, 1.1, 1.05]).unwrap();
        assert_eq!(e.order, None);
        assert!((e.error - 0.1).abs() < 1e-15);
    }

    #[test]
    fn missing_or_unordered_levels_give_nothing() {
        assert!(richardson([1.0, 2.0, 3.0], [1.0, f64::NAN, 1.0]).is_none());
        assert!(richardson([2.0, 1.0, 3.0], [1.0, 1.1, 1.2]).is_none());
    }

    /// 12 panels gave two coarse levels of 8 (the floor), the same mesh, and estimates that were
    /// all null for a wrong reason: such a scene is refused, naming the key and the bound.
    #[test]
    fn coarse_levels_at_the_floor_are_refused_naming_the_bound() {
        // 15 / RATIO^2 = 7.4999... (RATIO^2 rounds above 2): 16 is the least
        assert_eq!(min_panels(), 16);
        let mut s = scene::load("../../scenes/rigid_wall.toml").unwrap();
        s.bubble.panels = 12;
        let e = check_levels(&s).unwrap_err();
        assert!(
            e.contains("bubble.panels = 12")
                && e.contains("coarse levels of 8 and 8")
                && e.contains(">= 16"),
            "{e}"
        );
        s.bubble.panels = 15;
        assert!(check_levels(&s).is_err());
        s.bubble.panels = 16;
        check_levels(&s).unwrap();
        let (_, nb) = level_overrides(&s, 2);
        assert_eq!(nb, 8, "16 / 2 is the floor exactly");
        let mut c = scene::load("../../scenes/compliant_sphere.toml").unwrap();
        if let scene::Boundary::CompliantSphere { sphere_panels, .. } = &mut c.boundary {
            *sphere_panels = 10;
        }
        let e = check_levels(&c).unwrap_err();
        assert!(e.contains("boundary.sphere_panels = 10"), "{e}");
    }

    #[test]
    fn coarse_levels_scale_panels_and_steps_together() {
        let s = scene::load("../../scenes/compliant_sphere.toml").unwrap();
        let (set, nb) = level_overrides(&s, 2);
        assert_eq!(nb, 15);
        assert!(
            set.contains(&"boundary.sphere_panels=30".to_string()),
            "{set:?}"
        );
        assert!(set.iter().any(|k| k == "numerics.dphi_max=0.02"), "{set:?}");
    }

    /// A finite-element structure's elements along the interface are refined with the panels
    /// (the shell's meridional, the layered wall's radial elements); a membrane has none, and the
    /// elements through the thickness stay.
    #[test]
    fn coarse_levels_divide_the_structure_elements_along_the_interface() {
        let s = scene::load("../../scenes/compliant_sphere.toml").unwrap();
        let (set, _) = level_overrides(&s, 1);
        assert!(
            set.contains(&"structure.fe.meridional_elements=42".to_string()),
            "60 / sqrt 2 = 42.4: {set:?}"
        );
        assert!(!set.iter().any(|k| k.contains("thickness")), "{set:?}");
        let mut w = scene::load("../../scenes/membrane_dz.toml").unwrap();
        let (set, _) = level_overrides(&w, 2);
        assert!(
            set.contains(&"structure.fe.radial_elements=10".to_string()),
            "{set:?}"
        );
        if let Some(st) = w.structure.as_mut() {
            st.model = scene::StructureModel::Membrane;
        }
        let (set, _) = level_overrides(&w, 2);
        assert!(!set.iter().any(|k| k.starts_with("structure.")), "{set:?}");
        if let Some(scene::Fe::LayeredWall {
            radial_elements, ..
        }) = w.structure.as_mut().and_then(|s| s.fe.as_mut())
        {
            *radial_elements = 12;
        }
        if let Some(st) = w.structure.as_mut() {
            st.model = scene::StructureModel::Fe;
        }
        let e = check_levels(&w).unwrap_err();
        assert!(e.contains("structure.fe.radial_elements = 12"), "{e}");
    }
}
