//! `numerics.preset`: three named resolutions of the fluid, chosen from the measured
//! speed/accuracy front (docs/ACCURACY.md, "Presets"). A preset fills in keys the scene leaves
//! out, before the scene is deserialised: every key written in the file or given by `--set` wins
//! over the preset, and a scene read back from its effective text (an FMU's resources) carries the
//! values themselves, so the FMUs never need to know presets.
//!
//! A preset sets only the fluid's resolution and step control (bubble panels, the panels of a
//! paneled sphere or patch, the integrator and its step control): the structure's mesh is the
//! scene's own.

use serde::{Deserialize, Serialize};

/// A named resolution (`numerics.preset`, also `bubble-cosim run --preset`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Preset {
    /// About ten times cheaper than `standard`, collapse times within 1 % (measured).
    Draft,
    /// The defaults (what a scene without a preset runs).
    Standard,
    /// Refined in space and time toward 1e-4 on the collapse time where the references allow.
    Fine,
}

/// One key a preset fills in: its path inside `[section]` and, for a tagged section, the tags
/// (`boundary.kind`) under which the key exists.
struct Setting {
    section: &'static str,
    key: &'static str,
    tags: &'static [&'static str],
    value: Value,
}

#[derive(Clone, Copy)]
enum Value {
    Int(i64),
    Float(f64),
    Str(&'static str),
}

const SPHERES: &[&str] = &["rigid_sphere", "compliant_sphere"];
const PATCHES: &[&str] = &["compliant_patch"];
/// The boundaries without a structure participant (no coupling).
const RIGID: &[&str] = &["free_field", "rigid_wall", "rigid_sphere"];
const COMPLIANT: &[&str] = &["compliant_sphere", "compliant_patch"];
/// Where `fine` runs Dormand-Prince 5(4) (measured cheaper at its accuracy), and where Heun.
const DP_FINE: &[&str] = &["rigid_wall"];
const HEUN_FINE: &[&str] = &[
    "free_field",
    "rigid_sphere",
    "compliant_sphere",
    "compliant_patch",
];

impl Preset {
    /// Every preset's name, for messages and documentation.
    pub const ALL: [Preset; 3] = [Preset::Draft, Preset::Standard, Preset::Fine];

    /// The name as written in a scene.
    pub fn name(self) -> &'static str {
        match self {
            Preset::Draft => "draft",
            Preset::Standard => "standard",
            Preset::Fine => "fine",
        }
    }

    fn settings(self) -> &'static [Setting] {
        use Value::{Float, Int, Str};
        const fn s(
            section: &'static str,
            key: &'static str,
            tags: &'static [&'static str],
            value: Value,
        ) -> Setting {
            Setting {
                section,
                key,
                tags,
                value,
            }
        }
        // Draft: 16 panels; without a structure the error-controlled Bogacki-Shampine steps at a
        // loose tolerance (57 steps for rigid_wall against Heun's 184 at dphi_max 0.05), with one
        // Heun's dPhi rule, whose shorter steps the explicit coupling needs (Bogacki-Shampine's
        // long steps made compliant_sphere's explicit coupling unstable, measured).
        const DRAFT: &[Setting] = &[
            s("bubble", "panels", &[], Int(16)),
            s("boundary", "sphere_panels", SPHERES, Int(30)),
            s("boundary", "patch_panels", PATCHES, Int(12)),
            s("numerics", "integrator", RIGID, Str("bogacki_shampine")),
            s("numerics", "tolerance", RIGID, Float(1e-3)),
            s("numerics", "dphi_max", COMPLIANT, Float(0.05)),
            s("numerics", "dt_max", &[], Float(0.05)),
        ];
        const STANDARD: &[Setting] = &[
            s("bubble", "panels", &[], Int(30)),
            s("boundary", "sphere_panels", SPHERES, Int(60)),
            s("boundary", "patch_panels", PATCHES, Int(20)),
            s("numerics", "dphi_max", &[], Float(0.01)),
            s("numerics", "dt_max", &[], Float(0.01)),
        ];
        // Fine: the fourth-order spline surface (at N = 48 its spatial error is below the step's
        // on the reference cases) and a quarter of the standard step; on rigid_wall instead the
        // error-controlled Dormand-Prince 5(4) at tolerance 1e-6 (8.2e-7 from the reference at
        // about a tenth of the Heun steps' cost, measured: docs/ACCURACY.md, "Fourth order in
        // time"). The other cases keep Heun until measured.
        const FINE: &[Setting] = &[
            s("numerics", "surface", &[], Str("spline")),
            s("bubble", "panels", &[], Int(48)),
            s("boundary", "sphere_panels", SPHERES, Int(120)),
            s("boundary", "patch_panels", PATCHES, Int(40)),
            s("numerics", "integrator", DP_FINE, Str("dormand_prince")),
            s("numerics", "tolerance", DP_FINE, Float(1e-6)),
            s("numerics", "dt_max", DP_FINE, Float(0.05)),
            s("numerics", "dphi_max", HEUN_FINE, Float(0.0025)),
            s("numerics", "dt_max", HEUN_FINE, Float(0.0025)),
        ];
        match self {
            Preset::Draft => DRAFT,
            Preset::Standard => STANDARD,
            Preset::Fine => FINE,
        }
    }

    /// `(key path, value)` of every key this preset sets on a scene with this `boundary.kind`.
    pub fn values(self, boundary_kind: &str) -> Vec<(String, String)> {
        self.settings()
            .iter()
            .filter(|s| s.tags.is_empty() || s.tags.contains(&boundary_kind))
            .map(|s| {
                let v = match s.value {
                    Value::Int(i) => i.to_string(),
                    Value::Float(x) => x.to_string(),
                    Value::Str(t) => t.to_string(),
                };
                (format!("{}.{}", s.section, s.key), v)
            })
            .collect()
    }
}

/// Fill in the keys of the tree's `numerics.preset` that the tree does not hold. A preset name
/// that is not one of [`Preset::ALL`] is left for the schema to refuse at its key path.
pub(crate) fn apply(tree: &mut toml::Table) {
    let Some(name) = tree
        .get("numerics")
        .and_then(|n| n.get("preset"))
        .and_then(|p| p.as_str())
    else {
        return;
    };
    let Some(preset) = Preset::ALL.into_iter().find(|p| p.name() == name) else {
        return;
    };
    let kind = tree
        .get("boundary")
        .and_then(|b| b.get("kind"))
        .and_then(|k| k.as_str())
        .unwrap_or("")
        .to_string();
    for s in preset.settings() {
        if !(s.tags.is_empty() || s.tags.contains(&kind.as_str())) {
            continue;
        }
        let Some(section) = tree
            .entry(s.section)
            .or_insert_with(|| toml::Value::Table(toml::Table::new()))
            .as_table_mut()
        else {
            continue; // not a table: the schema names it
        };
        section.entry(s.key).or_insert(match s.value {
            Value::Int(i) => toml::Value::Integer(i),
            Value::Float(x) => toml::Value::Float(x),
            Value::Str(t) => toml::Value::String(t.into()),
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const WALL: &str = r#"
[case]
name = "p"
[fluid]
rho = 1.0
p_inf = 1.0
[bubble]
r0 = 0.4
z0 = 1.5
r_max = 1.0
start = "energy"
[gas]
model = "polytropic"
p_g0 = 1.5
gamma = 1.25
[boundary]
kind = "rigid_wall"
"#;

    fn with(extra: &str, set: &[&str]) -> crate::Scene {
        let set: Vec<String> = set.iter().map(|s| s.to_string()).collect();
        crate::from_str_with_overrides(&format!("{WALL}{extra}"), "p.toml", &set).unwrap()
    }

    #[test]
    fn standard_is_the_defaults() {
        let plain = with("", &[]);
        let std = with("[numerics]\npreset = \"standard\"\n", &[]);
        assert_eq!(std.numerics.preset, Some(Preset::Standard));
        let mut a = std.clone();
        a.numerics.preset = None;
        assert_eq!(a, plain);
    }

    #[test]
    fn a_preset_fills_in_only_what_the_scene_leaves_out() {
        let d = with("", &["numerics.preset=draft"]);
        assert_eq!(d.bubble.panels, 16);
        assert_eq!(d.numerics.integrator, crate::Integrator::BogackiShampine);
        assert_eq!((d.numerics.tolerance, d.numerics.dt_max), (1e-3, 0.05));
        // a key in the file wins (fine on a rigid wall: Dormand-Prince at 1e-6, dt_max 0.05)
        let d = with("[numerics]\npreset = \"fine\"\ntolerance = 1e-7\n", &[]);
        assert_eq!((d.bubble.panels, d.numerics.tolerance), (48, 1e-7));
        assert_eq!(d.numerics.integrator, crate::Integrator::DormandPrince);
        assert_eq!(d.numerics.dt_max, 0.05);
        let d = with("", &["numerics.preset=fine", "numerics.integrator=heun"]);
        assert_eq!(d.numerics.integrator, crate::Integrator::Heun);
        // and so does --set
        let d = with("", &["numerics.preset=fine", "bubble.panels=40"]);
        assert_eq!(d.bubble.panels, 40);
    }

    #[test]
    fn the_effective_scene_carries_the_values() {
        for p in Preset::ALL {
            let d = with("", &[&format!("numerics.preset={}", p.name())]);
            let again = crate::from_str(&d.to_toml_string(), "again").unwrap();
            assert_eq!(again, d, "{}", p.name());
        }
    }

    #[test]
    fn keys_of_other_boundaries_are_not_set() {
        // a rigid wall has no sphere_panels: the preset must not add it (it would be refused)
        let d = with("", &["numerics.preset=fine"]);
        assert!(matches!(d.boundary, crate::Boundary::RigidWall { .. }));
        assert!(Preset::Fine
            .values("rigid_wall")
            .iter()
            .all(|(k, _)| !k.contains("sphere_panels")));
        assert!(Preset::Fine
            .values("compliant_sphere")
            .iter()
            .any(|(k, v)| k == "boundary.sphere_panels" && v == "120"));
        // fine runs Dormand-Prince on the rigid wall only, Heun at dphi_max 0.0025 elsewhere
        for kind in [
            "free_field",
            "rigid_sphere",
            "compliant_sphere",
            "compliant_patch",
        ] {
            let v = Preset::Fine.values(kind);
            assert!(v.iter().all(|(k, _)| k != "numerics.integrator"), "{kind}");
            assert!(v
                .iter()
                .any(|(k, x)| k == "numerics.dt_max" && x == "0.0025"));
        }
        let wall = Preset::Fine.values("rigid_wall");
        assert!(wall
            .iter()
            .any(|(k, v)| k == "numerics.integrator" && v == "dormand_prince"));
        assert!(wall.iter().all(|(k, _)| k != "numerics.dphi_max"));
        // a coupled draft keeps Heun (the explicit coupling needs its shorter steps)
        let draft = Preset::Draft.values("compliant_sphere");
        assert!(draft.iter().all(|(k, _)| k != "numerics.integrator"));
        assert!(draft
            .iter()
            .any(|(k, v)| k == "numerics.dphi_max" && v == "0.05"));
    }

    #[test]
    fn an_unknown_preset_is_refused_at_its_key() {
        let e = crate::from_str_with_overrides(WALL, "p.toml", &["numerics.preset=rough".into()])
            .unwrap_err();
        assert_eq!(e.key(), Some("numerics.preset"));
    }
}
