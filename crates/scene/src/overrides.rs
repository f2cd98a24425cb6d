//! `--set dotted.key=value` applied to the parsed TOML tree before typed deserialisation, so the schema
//! check (unknown keys, types, validation) covers overridden values exactly as written ones.

use crate::SceneError;

/// One segment of a key path: `a.b[2].c` is `Key(a) Key(b) Index(2) Key(c)`.
#[derive(Debug, Clone, PartialEq)]
pub(crate) enum Seg {
    Key(String),
    Index(usize),
}

/// An override as applied: its normalised key and the original text.
#[derive(Debug, Clone)]
pub(crate) struct Applied {
    pub key: String,
    pub spec: String,
}

/// Parses `a.b[0].c` (bare keys only: letters, digits, `_`, `-`).
pub(crate) fn parse_path(path: &str) -> Result<Vec<Seg>, String> {
    let mut segs = Vec::new();
    for part in path.split('.') {
        let (name, mut rest) = match part.find('[') {
            Some(i) => (&part[..i], &part[i..]),
            None => (part, ""),
        };
        if name.is_empty()
            || !name
                .chars()
                .all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '-')
        {
            return Err(format!(
                "`{path}` is not a dotted key path (like bubble.z0)"
            ));
        }
        segs.push(Seg::Key(name.to_string()));
        while !rest.is_empty() {
            let close = rest
                .find(']')
                .ok_or_else(|| format!("unclosed `[` in `{path}`"))?;
            let idx: usize = rest[1..close]
                .parse()
                .map_err(|_| format!("`{}` is not an array index in `{path}`", &rest[1..close]))?;
            segs.push(Seg::Index(idx));
            rest = &rest[close + 1..];
            if !rest.is_empty() && !rest.starts_with('[') {
                return Err(format!(
                    "`{path}` is not a dotted key path (like bubble.z0)"
                ));
            }
        }
    }
    Ok(segs)
}

fn render(segs: &[Seg]) -> String {
    let mut s = String::new();
    for seg in segs {
        match seg {
            Seg::Key(k) => {
                if !s.is_empty() {
                    s.push('.');
                }
                s.push_str(k);
            }
            Seg::Index(i) => s.push_str(&format!("[{i}]")),
        }
    }
    s
}

/// True when an error about `error_key` may come from an override of `set_key` (same key, one inside
/// the other).
pub(crate) fn related(set_key: &str, error_key: &str) -> bool {
    let inside = |a: &str, b: &str| {
        a == b || (a.starts_with(b) && matches!(a.as_bytes().get(b.len()), Some(b'.' | b'[')))
    };
    // A tag (`boundary.kind`, `gas.model`, `structure.fe.mesh`, `structure.model`) decides which keys
    // its section accepts, so it is related to every key of that section.
    let tag_of_section = error_key
        .rsplit_once('.')
        .and_then(|(parent, _)| set_key.strip_prefix(parent))
        .is_some_and(|rest| matches!(rest, ".kind" | ".model" | ".mesh"));
    inside(set_key, error_key) || inside(error_key, set_key) || tag_of_section
}

/// The value of an override: a TOML value if it parses as one, else the text as a string.
fn parse_value(text: &str) -> toml::Value {
    let doc = format!("v = {text}");
    match toml::from_str::<toml::Table>(&doc) {
        Ok(mut t) if t.len() == 1 => t.remove("v").expect("key v was just parsed"),
        _ => toml::Value::String(text.to_string()),
    }
}

/// Applies one `key=value` to `root`. Missing tables on the way are created (the schema check then
/// decides whether the key exists); a scalar on the way, or an array index past the end, is an error.
pub(crate) fn apply(
    root: &mut toml::Table,
    spec: &str,
    origin: &str,
) -> Result<Applied, SceneError> {
    let fail = |message: String| SceneError::Override {
        origin: origin.to_string(),
        spec: spec.to_string(),
        message,
    };
    let (key, value) = spec
        .split_once('=')
        .ok_or_else(|| fail("expected KEY=VALUE, e.g. bubble.z0=2.0".into()))?;
    let segs = parse_path(key.trim()).map_err(&fail)?;
    let value = parse_value(value.trim());
    let rendered = render(&segs);

    let mut slot: &mut toml::Value = {
        // Start from a table value wrapping the root, so that every step is uniform.
        let Seg::Key(first) = &segs[0] else {
            unreachable!("a path starts with a key")
        };
        if segs.len() == 1 {
            root.insert(first.clone(), value);
            return Ok(Applied {
                key: rendered,
                spec: spec.to_string(),
            });
        }
        root.entry(first.clone())
            .or_insert_with(|| toml::Value::Table(toml::Table::new()))
    };
    for (n, seg) in segs.iter().enumerate().skip(1) {
        let here = render(&segs[..n]);
        let last = n == segs.len() - 1;
        slot = match seg {
            Seg::Key(k) => {
                let toml::Value::Table(t) = slot else {
                    return Err(fail(format!(
                        "`{here}` is a {}, not a table, so it has no key `{k}`",
                        slot.type_str()
                    )));
                };
                if last {
                    t.insert(k.clone(), value);
                    return Ok(Applied {
                        key: rendered,
                        spec: spec.to_string(),
                    });
                }
                t.entry(k.clone())
                    .or_insert_with(|| toml::Value::Table(toml::Table::new()))
            }
            Seg::Index(i) => {
                let toml::Value::Array(a) = slot else {
                    return Err(fail(format!(
                        "`{here}` is {}, not an array, so it has no element [{i}]",
                        if matches!(slot, toml::Value::Table(t) if t.is_empty()) {
                            "not in the scene".to_string()
                        } else {
                            format!("a {}", slot.type_str())
                        }
                    )));
                };
                let len = a.len();
                let Some(elem) = a.get_mut(*i) else {
                    return Err(fail(format!(
                        "`{here}` has {len} elements (indices 0..{}), no [{i}]",
                        len.saturating_sub(1)
                    )));
                };
                if last {
                    *elem = value;
                    return Ok(Applied {
                        key: rendered,
                        spec: spec.to_string(),
                    });
                }
                elem
            }
        };
    }
    unreachable!("the loop returns at the last segment")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_parse() {
        assert_eq!(
            parse_path("structure.fe.layers[1].thickness").unwrap(),
            vec![
                Seg::Key("structure".into()),
                Seg::Key("fe".into()),
                Seg::Key("layers".into()),
                Seg::Index(1),
                Seg::Key("thickness".into())
            ]
        );
        assert!(parse_path("a..b").is_err());
        assert!(parse_path("a[x]").is_err());
        assert!(parse_path("a[1").is_err());
    }

    #[test]
    fn values_parse_as_toml_scalars() {
        assert_eq!(parse_value("2.0"), toml::Value::Float(2.0));
        assert_eq!(parse_value("3"), toml::Value::Integer(3));
        assert_eq!(parse_value("true"), toml::Value::Boolean(true));
        assert_eq!(
            parse_value("membrane"),
            toml::Value::String("membrane".into())
        );
        assert_eq!(parse_value("\"a b\""), toml::Value::String("a b".into()));
        assert!(matches!(parse_value("[0.5, 1.0]"), toml::Value::Array(_)));
    }

    #[test]
    fn related_keys() {
        assert!(related("bubble.r0", "bubble.r0"));
        assert!(related("structure.model", "structure"));
        assert!(related("structure", "structure.fe"));
        assert!(!related("bubble.r0", "bubble.r_max"));
        assert!(!related("bubble.r", "bubble.r0"));
        assert!(related("boundary.kind", "boundary.wall_model"));
        assert!(!related("boundary.wall_panels", "boundary.wall_model"));
    }
}
