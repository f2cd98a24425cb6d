//! The seam to the numerics' parameter rules.
//!
//! The physical rules (positive densities, Poisson's ratio, the energy-integral start, panel
//! counts, Newmark coefficients ...) live once, in the numerics' parameter types
//! (`fluid::model::FluidParams::validate`, the structure's material, mesh, membrane and Newmark
//! parameters). This crate cannot call them (`fluid` and `structure` depend on `scene`), so the
//! caller that turns a scene into parameters passes them in as a [`Configure`] (or a
//! [`Check`], which keeps nothing): the adapters' `FluidConfig::new` and `StructureConfig::new`
//! (each with its table parameter field -> key path) or the master's `Plan`, which holds both.
//! A broken rule comes back as a [`Violation`] at a key path, and
//! [`from_str_checked`](crate::from_str_checked) turns it into a [`SceneError::Invalid`](crate::SceneError)
//! with the line of the key, the value the scene holds and the override that set it.

use crate::error::num;
use crate::overrides::{parse_path, Seg};
use crate::Scene;

/// A rule of a numerics parameter type broken by a value of the scene.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Violation {
    /// Dotted key path of the offending value, e.g. `structure.fe.layers[0].thickness`.
    pub key: String,
    /// What would be valid, completing `KEY = VALUE: ...` (e.g. `must be > 0 and finite`); other
    /// parameters are named by their key paths.
    pub valid: String,
}

impl Violation {
    /// A violation of the rule of parameter `field`, reported by a numerics type as `valid` in
    /// which other parameters are written in backticks (`` `r_max` ``): `key_of` maps a parameter
    /// name to its key path (the adapter's table), for `field` and for every backticked name.
    pub fn mapped(field: &str, valid: &str, key_of: impl Fn(&str) -> String) -> Self {
        let mut out = String::with_capacity(valid.len() + 16);
        let mut rest = valid;
        while let Some(open) = rest.find('`') {
            let Some(len) = rest[open + 1..].find('`') else {
                break;
            };
            out.push_str(&rest[..open]);
            out.push_str(&key_of(&rest[open + 1..open + 1 + len]));
            rest = &rest[open + len + 2..];
        }
        out.push_str(rest);
        Violation {
            key: key_of(field),
            valid: out,
        }
    }

    /// The one-line message: `KEY = VALUE: VALID`, with the value the scene holds at the key
    /// (defaults included), or `KEY: VALID` where the key holds no single value.
    pub(crate) fn message(&self, scene: &Scene) -> String {
        match value_at(scene, &self.key) {
            Some(v) => format!("{} = {v}: {}", self.key, self.valid),
            None => format!("{}: {}", self.key, self.valid),
        }
    }
}

/// A caller's rules over a deserialised scene (see the module docs).
pub type Check<'a> = &'a dyn Fn(&Scene) -> Result<(), Violation>;

/// A caller's conversion of a deserialised scene into its configuration `T` (the numerics'
/// parameters), which applies their rules on the way: a [`Check`] that keeps what it built.
pub type Configure<'a, T> = &'a dyn Fn(&Scene) -> Result<T, Violation>;

/// `KEY: VALID`, for a caller without the scene's lines (an in-process configuration error).
impl std::fmt::Display for Violation {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}: {}", self.key, self.valid)
    }
}

/// The value of the effective scene at a key path, as the scene file would spell it.
fn value_at(scene: &Scene, key: &str) -> Option<String> {
    let segs = parse_path(key).ok()?;
    let tree = toml::Value::try_from(scene).ok()?;
    let mut v = &tree;
    for seg in &segs {
        v = match seg {
            Seg::Key(k) => v.get(k.as_str())?,
            Seg::Index(i) => v.get(*i)?,
        };
    }
    Some(match v {
        toml::Value::Float(x) => num(*x),
        toml::Value::Integer(i) => i.to_string(),
        toml::Value::String(s) => format!("\"{s}\""),
        toml::Value::Boolean(b) => b.to_string(),
        toml::Value::Array(a) if a.is_empty() => "[]".into(),
        _ => return None,
    })
}
