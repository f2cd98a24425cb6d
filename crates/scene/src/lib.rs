//! Scene files of the bubble / structure co-simulation: the TOML schema, validation, `--set` overrides,
//! the effective scene written into an FMU's resources, and a summary for `bubble-cosim check`.
//!
//! ```
//! let text = r#"
//! [case]
//! name = "rigid_wall"
//! [fluid]
//! rho = 1.0
//! p_inf = 1.0
//! [bubble]
//! r0 = 0.4
//! z0 = 1.5
//! r_max = 1.0
//! start = "energy"
//! [gas]
//! model = "polytropic"
//! p_g0 = 1.5
//! gamma = 1.25
//! [boundary]
//! kind = "rigid_wall"
//! "#;
//! let scene = scene::from_str(text, "example.toml").unwrap();
//! assert_eq!(scene.bubble.panels, 30); // default
//! let again = scene::from_str(&scene.to_toml_string(), "again").unwrap();
//! assert_eq!(scene, again);
//! let err = scene::from_str_with_overrides(text, "example.toml", &["bubble.radius=1.5".into()]).unwrap_err();
//! assert_eq!(err.key(), Some("bubble.radius"));
//! ```
//!
//! # Current state
//! - Schema and every check listed in [`validate`](crate#validation) are implemented; every case of
//!   docs/PHYSICS.md, "Validation cases" has a file in `scenes/`.
//! - Line numbers come from the spans of the original text; a value set by `--set` has no line and the
//!   message names the override instead.
//! - Inside the tagged sections (`[gas]`, `[boundary]`, `[structure.fe]`) serde buffers the section and
//!   reports a wrong *type* at the section; the key is then found as the one key holding the offending
//!   value (if two keys hold the same wrong value, the section is named).
//! - `crates/scene/schema.toml` is the whole schema as one commented example (loaded by a test).
//!
//! # Validation
//! Two sets of checks, each rule in one place:
//! - the scene's own (this crate): serde's unknown key / wrong type / missing key / unknown variant;
//!   a case name; `gravity.froude` when gravity is on; `[structure]` present exactly for compliant
//!   boundaries, with the section its `model` names and the mesh that fits the boundary; materials
//!   defined, a density for every layer's material, density or `mass_ratio` (exactly one) for a shell;
//!   `beta`/`gamma` not given with `rho_inf`; the run length, coupling and output settings.
//! - the numerics' (densities, pressures, radii, thicknesses, moduli, Poisson's ratio, `r0 <= r_max`,
//!   the bubble clear of the boundary, panel and element counts, the energy-integral start, gamma,
//!   step sizes, Newmark coefficients): held by the numerics' parameter types and applied by the
//!   caller's [`Configure`] ([`load_configured`], [`from_str_configured`]; a [`Check`] for
//!   [`load_checked`]): the fluid and structure adapters' `FluidConfig::new` and
//!   `StructureConfig::new` and the master's `Plan`, which map each parameter field to its key path.
//!   [`load`] and [`from_str`] apply the scene's own checks only.

mod error;
mod overrides;
mod presets;
mod read;
mod rules;
mod schema;
mod summary;
mod validate;

pub use read::{read_capped, MAX_FILE_BYTES};
use read::{read_scene, syntax_error};
pub use rules::{Check, Configure, Violation};
pub use validate::{
    case_name_problem, coupling_problem, fe_profile, MAX_FE_ALONG, MAX_FE_ELEMENTS, MAX_FE_PROFILE,
    MAX_FE_THROUGH, MAX_HISTORY_BYTES, MAX_IQN_COLUMNS, MAX_ITERATIONS, MAX_NAME,
    MAX_PROFILE_TIMES, MAX_REUSE, MAX_STEPS, ROW_BYTES,
};

use std::path::Path;

pub use error::SceneError;
pub use presets::Preset;
pub use schema::*;

/// The scene file inside an FMU's `resources/` folder (written by `bubble-cosim pack`).
pub const RESOURCE_FILE: &str = "scene.toml";

/// Loads the scene an FMU carries in its resources folder, for the FMU adapters; the error is
/// the message to log (no resource location, or the scene's own error).
/// An adapter passes its own [`Check`] (the numerics' rules of its model).
pub fn load_resources(resources: Option<&Path>, check: Check<'_>) -> Result<Scene, String> {
    load_resources_configured(resources, check).map(|(scene, ())| scene)
}

/// [`load_resources`] with a [`Configure`]: the adapter's one conversion of the scene into its
/// configuration, which is also the check of its rules (an FMU reads and converts its embedded
/// scene once per instance).
pub fn load_resources_configured<T>(
    resources: Option<&Path>,
    configure: Configure<'_, T>,
) -> Result<(Scene, T), String> {
    let dir = resources
        .ok_or_else(|| format!("no resource location: the FMU needs resources/{RESOURCE_FILE}"))?;
    load_configured(dir.join(RESOURCE_FILE), &[], configure).map_err(|e| e.to_string())
}

/// Reads, parses and validates a scene file (the scene's own rules only: see [`load_checked`]).
pub fn load(path: impl AsRef<Path>) -> Result<Scene, SceneError> {
    load_with_overrides(path, &[])
}

/// Parses and validates scene text; `origin` names it in error messages (usually the file path).
pub fn from_str(text: &str, origin: &str) -> Result<Scene, SceneError> {
    from_str_with_overrides(text, origin, &[])
}

/// [`load`], with `--set` overrides applied (in order) to the parsed TOML before typed deserialisation.
/// Each override is `dotted.key=value`; the value is a TOML value (number, bool, string, array; a bare
/// word that is not TOML becomes a string). Array elements are addressed as `layers[0]`. A key that the
/// schema does not have is rejected by name.
pub fn load_with_overrides(
    path: impl AsRef<Path>,
    overrides: &[String],
) -> Result<Scene, SceneError> {
    let (text, origin) = read_scene(path.as_ref())?;
    from_str_with_overrides(&text, &origin, overrides)
}

/// [`load_with_overrides`], then the caller's rules (the numerics' parameter rules, [`Check`]):
/// a broken rule is reported at its key path like the scene's own errors.
pub fn load_checked(
    path: impl AsRef<Path>,
    overrides: &[String],
    check: Check<'_>,
) -> Result<Scene, SceneError> {
    load_configured(path, overrides, check).map(|(scene, ())| scene)
}

/// [`load_with_overrides`], then the caller's [`Configure`] (the numerics' one conversion of the
/// scene, which applies their rules): the scene and what it was converted into, or the broken
/// rule at its key path like the scene's own errors.
pub fn load_configured<T>(
    path: impl AsRef<Path>,
    overrides: &[String],
    configure: Configure<'_, T>,
) -> Result<(Scene, T), SceneError> {
    let (text, origin) = read_scene(path.as_ref())?;
    from_str_configured(&text, &origin, overrides, configure)
}

thread_local! {
    static PARSES: std::cell::Cell<usize> = const { std::cell::Cell::new(0) };
}

/// Debug counter: how many scene texts this thread has parsed and validated (every entry point
/// ends in [`from_str_with_overrides`]); a test checks that a run reads its scene once.
pub fn parse_count() -> usize {
    PARSES.with(std::cell::Cell::get)
}

/// [`from_str`] with overrides, as [`load_with_overrides`].
pub fn from_str_with_overrides(
    text: &str,
    origin: &str,
    overrides: &[String],
) -> Result<Scene, SceneError> {
    from_str_checked(text, origin, overrides, &|_| Ok(()))
}

/// [`from_str_with_overrides`], then the caller's rules, as [`load_checked`].
pub fn from_str_checked(
    text: &str,
    origin: &str,
    overrides: &[String],
    check: Check<'_>,
) -> Result<Scene, SceneError> {
    from_str_configured(text, origin, overrides, check).map(|(scene, ())| scene)
}

/// [`from_str_with_overrides`], then the caller's [`Configure`], as [`load_configured`].
pub fn from_str_configured<T>(
    text: &str,
    origin: &str,
    overrides: &[String],
    configure: Configure<'_, T>,
) -> Result<(Scene, T), SceneError> {
    PARSES.with(|c| c.set(c.get() + 1));
    let doc = toml::de::DeTable::parse(text)
        .map_err(|e| syntax_error(text, origin, e.message(), e.span()))?;
    let mut table: toml::Table =
        toml::from_str(text).map_err(|e| syntax_error(text, origin, e.message(), e.span()))?;
    let mut applied = Vec::with_capacity(overrides.len());
    for spec in overrides {
        applied.push(overrides::apply(&mut table, spec, origin)?);
    }
    presets::apply(&mut table);
    let ctx = Ctx {
        origin,
        text,
        doc: doc.get_ref(),
        overrides: &applied,
    };
    let tree = toml::Value::Table(table);
    let mut scene: Scene =
        serde_path_to_error::deserialize(tree.clone()).map_err(|e| ctx.serde_error(&e, &tree))?;
    // the tangential derivative left out follows the surface: written out from here on
    scene.numerics.tangential_key = Some(scene.numerics.tangential());
    validate::validate(&scene, &ctx)?;
    let configured = configure(&scene).map_err(|v| ctx.invalid(&v.key, v.message(&scene)))?;
    Ok((scene, configured))
}

impl Scene {
    /// The scene as TOML; [`from_str`] of it gives back an equal `Scene` (defaults are written out, so the
    /// text is the effective scene, e.g. for an FMU's `resources/`).
    pub fn to_toml_string(&self) -> String {
        let body = toml::to_string_pretty(self).expect("a Scene always serialises to TOML");
        format!(
            "# Effective scene `{}` (defaults written out), generated by the scene crate.\n{body}",
            self.case.name
        )
    }

    /// What a run would instantiate: participants, panel counts, mesh sizes, coupling, step limits.
    pub fn summary(&self) -> String {
        summary::summary(self)
    }

    /// What a run instantiates: the fluid, and the structure model the scene selects (none for rigid
    /// boundaries).
    pub fn participants(&self) -> Vec<Participant> {
        let mut p = vec![Participant::Fluid];
        match self.structure.as_ref().map(|s| s.model) {
            Some(StructureModel::Fe) => p.push(Participant::FeStructure),
            Some(StructureModel::Membrane) => p.push(Participant::Membrane),
            None => {}
        }
        p
    }

    /// True when the boundary is compliant (a structure participant exists).
    pub fn has_structure(&self) -> bool {
        self.boundary.is_compliant()
    }

    /// Froude number when gravity is on, `None` when off.
    pub fn froude(&self) -> Option<f64> {
        match &self.gravity {
            Some(Gravity {
                enabled: true,
                froude,
            }) => *froude,
            _ => None,
        }
    }

    /// Gravitational acceleration `g = p_inf / (rho Fr r_max)` (0 when gravity is off).
    pub fn g(&self) -> f64 {
        self.froude()
            .map(|fr| self.fluid.p_inf / (self.fluid.rho * fr * self.bubble.r_max))
            .unwrap_or(0.0)
    }

    /// Pressure scale of the collapse: `p_inf - p_v` for vapour, `p_inf` for gas (docs/PHYSICS.md,
    /// "Units and scales").
    pub fn pressure_scale(&self) -> f64 {
        match self.gas {
            Gas::Vapour { p_v } => self.fluid.p_inf - p_v,
            Gas::Polytropic { .. } => self.fluid.p_inf,
        }
    }

    /// Density of material `name`: its `density`, or for the spherical shell's material with
    /// `mass_ratio` `M* rho_f r_max^3 / (R_s^3 - R_i^3)`, `R_i = R_s - thickness`. `None` for an unknown
    /// name (cannot happen for a name the validated scene references). For display (the summary):
    /// the structure model takes its density from `structure::sphere_density_for_m_star`, which
    /// also holds the rules of `mass_ratio` (the same arithmetic).
    pub fn material_density(&self, name: &str) -> Option<f64> {
        let s = self.structure.as_ref()?;
        let m = s.materials.get(name)?;
        if let Some(d) = m.density {
            return Some(d);
        }
        match (&s.fe, &self.boundary) {
            (
                Some(Fe::SphericalShell {
                    material,
                    mass_ratio: Some(mr),
                    thickness,
                    ..
                }),
                Boundary::CompliantSphere { sphere_radius, .. },
            ) if material == name => {
                let ri = sphere_radius - thickness;
                Some(
                    mr * self.fluid.rho * self.bubble.r_max.powi(3)
                        / (sphere_radius.powi(3) - ri.powi(3)),
                )
            }
            _ => None,
        }
    }
}

impl Boundary {
    /// The `kind` string of the section.
    pub fn kind(&self) -> &'static str {
        match self {
            Boundary::FreeField {} => "free_field",
            Boundary::RigidWall { .. } => "rigid_wall",
            Boundary::RigidSphere { .. } => "rigid_sphere",
            Boundary::CompliantPatch { .. } => "compliant_patch",
            Boundary::CompliantSphere { .. } => "compliant_sphere",
        }
    }

    /// True for `compliant_patch` and `compliant_sphere`.
    pub fn is_compliant(&self) -> bool {
        matches!(
            self,
            Boundary::CompliantPatch { .. } | Boundary::CompliantSphere { .. }
        )
    }

    /// Fluid panels on the boundary (0 for free field and the image wall).
    pub fn panels(&self) -> usize {
        match *self {
            Boundary::FreeField {} => 0,
            Boundary::RigidWall {
                wall_model,
                wall_panels,
                ..
            } => match wall_model {
                WallModel::Image => 0,
                WallModel::Panels => wall_panels,
            },
            Boundary::RigidSphere { sphere_panels, .. }
            | Boundary::CompliantSphere { sphere_panels, .. } => sphere_panels,
            Boundary::CompliantPatch { patch_panels, .. } => patch_panels,
        }
    }
}

impl Fe {
    /// Integration rule of either mesh.
    pub fn integration(&self) -> Integration {
        match self {
            Fe::LayeredWall { integration, .. } | Fe::SphericalShell { integration, .. } => {
                *integration
            }
        }
    }

    /// `(elements, nodes)` of the mesh.
    pub fn size(&self) -> (usize, usize) {
        let (a, b) = match self {
            Fe::LayeredWall {
                radial_elements,
                layers,
                ..
            } => (*radial_elements, layers.iter().map(|l| l.elements).sum()),
            Fe::SphericalShell {
                meridional_elements,
                thickness_elements,
                ..
            } => (*meridional_elements, *thickness_elements),
        };
        (a * b, (a + 1) * (b + 1))
    }
}

/// What error mapping and validation need to know about the source.
pub(crate) struct Ctx<'a> {
    origin: &'a str,
    text: &'a str,
    doc: &'a toml::de::DeTable<'a>,
    overrides: &'a [overrides::Applied],
}

impl Ctx<'_> {
    /// An [`SceneError::Invalid`] about `key` with the full `message`.
    pub(crate) fn invalid(&self, key: &str, message: String) -> SceneError {
        let via = self
            .overrides
            .iter()
            .rev()
            .find(|o| overrides::related(&o.key, key))
            .map(|o| o.spec.clone());
        // A value that came from --set has no line in the file; point at the override instead.
        let line = if self.overrides.iter().any(|o| o.key == key) {
            None
        } else {
            self.line_of_key(key)
        };
        SceneError::Invalid {
            origin: self.origin.to_string(),
            line,
            key: key.to_string(),
            message,
            via,
        }
    }

    /// Line of `key` in the original text, or of its nearest existing parent.
    fn line_of_key(&self, key: &str) -> Option<usize> {
        let segs = overrides::parse_path(key).ok()?;
        let mut table = Some(self.doc);
        let mut value: Option<&toml::de::DeValue<'_>> = None;
        let mut best = None;
        for seg in &segs {
            let next = match (seg, value, table) {
                (overrides::Seg::Key(k), _, Some(t)) => t
                    .iter()
                    .find(|(name, _)| name.get_ref().as_ref() == k.as_str())
                    .map(|(name, v)| (name.span().start, v)),
                (overrides::Seg::Index(i), Some(toml::de::DeValue::Array(a)), _) => {
                    a.get(*i).map(|v| (v.span().start, v))
                }
                _ => None,
            };
            let Some((at, v)) = next else { break };
            best = Some(at);
            value = Some(v.get_ref());
            table = match v.get_ref() {
                toml::de::DeValue::Table(t) => Some(t),
                _ => None,
            };
        }
        best.map(|at| line_of_offset(self.text, at))
    }

    /// Turns a serde error (with its path) into a message that names the full key.
    fn serde_error(
        &self,
        e: &serde_path_to_error::Error<toml::de::Error>,
        tree: &toml::Value,
    ) -> SceneError {
        let path = e.path().to_string();
        let mut path = if path == "." { String::new() } else { path };
        let msg = e.inner().message().trim().to_string();
        let join = |k: &str| {
            if path.is_empty() {
                k.to_string()
            } else {
                format!("{path}.{k}")
            }
        };
        let quoted = |s: &str| s.split('`').nth(1).map(str::to_string);
        if let Some(rest) = msg.strip_prefix("unknown field ") {
            let field = quoted(rest).unwrap_or_default();
            let key = if path.ends_with(&field) && !field.is_empty() {
                path.clone()
            } else {
                join(&field)
            };
            let parent = key.rsplit_once('.').map(|(p, _)| p).unwrap_or("");
            let mut valid: Vec<String> = rest
                .split_once(", expected ")
                .map(|(_, v)| v.replace('`', "").replace("one of ", ""))
                .into_iter()
                .flat_map(|v| {
                    v.split(", ")
                        .flat_map(|s| s.split(" or "))
                        .map(str::to_string)
                        .collect::<Vec<_>>()
                })
                .collect();
            // Serde leaves the tag of a tagged section out of the list.
            if let Some(tag) = tag_key(parent) {
                valid.insert(0, tag.to_string());
            }
            let valid = if valid.is_empty() {
                "none".to_string()
            } else {
                valid.join(", ")
            };
            let variant = tag_key(parent).and_then(|tag| {
                let v = lookup(tree, &format!("{parent}.{tag}"))?.as_str()?;
                Some(format!(" for {tag} = \"{v}\""))
            });
            let here = if parent.is_empty() {
                "at the top level".to_string()
            } else {
                format!("in [{parent}]{}", variant.unwrap_or_default())
            };
            return self.invalid(
                &key,
                format!("{key}: unknown key; valid keys {here}: {valid}"),
            );
        }
        if let Some(rest) = msg.strip_prefix("missing field ") {
            let key = join(&quoted(rest).unwrap_or_default());
            if path.is_empty() {
                return self.invalid(&key, format!("{key}: required section [{key}] is missing"));
            }
            return self.invalid(&key, format!("{key}: required key is missing"));
        }
        if let Some(rest) = msg.strip_prefix("unknown variant ") {
            let given = quoted(rest).unwrap_or_default();
            let key = match tag_key(&path) {
                Some(tag) => format!("{path}.{tag}"),
                None => path.clone(),
            };
            let valid = rest
                .split_once(", expected ")
                .map(|(_, v)| v.replace("one of ", ""))
                .unwrap_or_default();
            return self.invalid(
                &key,
                format!("{key} = \"{given}\": unknown variant; valid: {valid}"),
            );
        }
        if let Some(rest) = msg.strip_prefix("invalid type: ") {
            // Inside a tagged section serde reports the section only: find the one key in it that
            // holds the offending value.
            if tag_key(&path).is_some() {
                let found = rest.split_once(", expected ").map_or(rest, |(f, _)| f);
                let mut hits = Vec::new();
                if let Some(section) = lookup(tree, &path) {
                    find_value(section, found, &path, &mut hits);
                }
                if let [only] = hits.as_slice() {
                    path = only.clone();
                }
            }
            let key = if path.is_empty() {
                "(top level)".into()
            } else {
                path
            };
            return self.invalid(&key, format!("{key}: wrong type: {}", plain(rest)));
        }
        let key = if path.is_empty() {
            "(top level)".into()
        } else {
            path
        };
        self.invalid(&key, format!("{key}: {}", plain(&msg)))
    }
}

/// Serde's Rust type names in words.
fn plain(msg: &str) -> String {
    let mut out = msg.to_string();
    for (rust, words) in [
        ("expected usize", "expected a non-negative integer"),
        ("expected u64", "expected a non-negative integer"),
        ("expected u32", "expected a non-negative integer"),
        ("expected u8", "expected a small non-negative integer"),
        ("expected f64", "expected a number"),
        ("expected a boolean", "expected true or false"),
    ] {
        if let Some(head) = out.strip_suffix(rust) {
            out = format!("{head}{words}");
        }
    }
    out
}

/// The value at a dotted path without indices.
fn lookup<'v>(tree: &'v toml::Value, path: &str) -> Option<&'v toml::Value> {
    path.split('.').try_fold(tree, |v, k| v.get(k))
}

/// Paths below `at` whose value serde would describe as `found` (`string "x"`, `integer `5``, ...).
fn find_value(v: &toml::Value, found: &str, at: &str, hits: &mut Vec<String>) {
    let described = match v {
        toml::Value::String(s) => format!("string {s:?}"),
        toml::Value::Integer(i) => format!("integer `{i}`"),
        toml::Value::Float(f) if f.is_finite() && f.fract() == 0.0 => {
            format!("floating point `{f}.0`")
        }
        toml::Value::Float(f) => format!("floating point `{f}`"),
        toml::Value::Boolean(b) => format!("boolean `{b}`"),
        toml::Value::Datetime(_) => String::new(),
        toml::Value::Array(a) => {
            for (i, x) in a.iter().enumerate() {
                find_value(x, found, &format!("{at}[{i}]"), hits);
            }
            "sequence".into()
        }
        toml::Value::Table(t) => {
            for (k, x) in t {
                find_value(x, found, &format!("{at}.{k}"), hits);
            }
            "map".into()
        }
    };
    if described == found {
        hits.push(at.to_string());
    }
}

/// The tag key of the sections that are tagged enums.
fn tag_key(section: &str) -> Option<&'static str> {
    match section {
        "gas" => Some("model"),
        "boundary" => Some("kind"),
        "structure.fe" => Some("mesh"),
        _ => None,
    }
}

fn line_of_offset(text: &str, offset: usize) -> usize {
    text.as_bytes()[..offset.min(text.len())]
        .iter()
        .filter(|&&b| b == b'\n')
        .count()
        + 1
}

/// Apply `KEY=VALUE` overrides (the `--set` syntax) to any TOML table: the pair files of
/// `bubble-cosim couple` take the same overrides as scenes.
pub fn apply_overrides(
    root: &mut toml::Table,
    set: &[String],
    origin: &str,
) -> Result<(), SceneError> {
    for s in set {
        overrides::apply(root, s, origin)?;
    }
    Ok(())
}
