//! [`SceneError`]: one clear message per problem, naming the key, the value and what would be valid.

use std::fmt;

/// Why a scene was rejected. Every variant's `Display` is one message of the form
/// `ORIGIN[:LINE]: MESSAGE`, where `ORIGIN` is the file (or the origin passed to [`crate::from_str`]).
#[derive(Debug, thiserror::Error)]
#[non_exhaustive]
pub enum SceneError {
    /// The file could not be read.
    #[error("{origin}: cannot read the scene file: {source}")]
    Io {
        /// File path.
        origin: String,
        /// Underlying error.
        source: std::io::Error,
    },
    /// The text is not valid TOML.
    #[error("{}: TOML syntax error: {message}", Loc(origin, *line))]
    Syntax {
        /// File path or origin.
        origin: String,
        /// 1-based line, where known.
        line: Option<usize>,
        /// Parser's message.
        message: String,
    },
    /// A `--set KEY=VALUE` override is malformed or cannot be applied.
    #[error("{origin}: --set {spec}: {message}")]
    Override {
        /// File path or origin.
        origin: String,
        /// The override as given.
        spec: String,
        /// What is wrong.
        message: String,
    },
    /// The scene is well-formed TOML but not a valid scene: unknown key, wrong type, missing key,
    /// unknown variant, or a physically invalid value.
    #[error("{}: {message}{}", Loc(origin, *line), via.as_deref().map(|s| format!(" (set by --set {s})")).unwrap_or_default())]
    Invalid {
        /// File path or origin.
        origin: String,
        /// 1-based line of the key (or of its section when the key is missing), where known.
        line: Option<usize>,
        /// Dotted key path the problem is about, e.g. `structure.fe.layers[0].thickness`.
        key: String,
        /// The full message (it names the key itself).
        message: String,
        /// The override that produced the offending value, if any.
        via: Option<String>,
    },
}

struct Loc<'a>(&'a str, Option<usize>);

impl fmt::Display for Loc<'_> {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self.1 {
            Some(line) => write!(f, "{}:{}", self.0, line),
            None => f.write_str(self.0),
        }
    }
}

impl SceneError {
    /// Process exit status for the CLI: 2 for every scene error (a usage/input error, as opposed to a
    /// failed run).
    pub fn exit_code(&self) -> i32 {
        2
    }

    /// The dotted key path the error is about, where there is one.
    pub fn key(&self) -> Option<&str> {
        match self {
            SceneError::Invalid { key, .. } => Some(key),
            _ => None,
        }
    }

    /// The 1-based line in the scene file, where known.
    pub fn line(&self) -> Option<usize> {
        match self {
            SceneError::Invalid { line, .. } | SceneError::Syntax { line, .. } => *line,
            _ => None,
        }
    }
}

/// A number as a person would write it: `-4`, `0.4`, `-0.1` (rounded to 12 significant digits so that
/// `1.4 - 1.5` prints as `-0.1`), `1e-8`.
pub(crate) fn num(x: f64) -> String {
    sig(x, 12)
}

/// [`num`] with 6 significant digits, for summaries.
pub(crate) fn short(x: f64) -> String {
    sig(x, 6)
}

fn sig(x: f64, digits: usize) -> String {
    if !x.is_finite() {
        return format!("{x}");
    }
    if x == 0.0 {
        return "0".into();
    }
    let rounded: f64 = format!("{x:.*e}", digits - 1).parse().unwrap_or(x);
    let a = rounded.abs();
    if (1e-4..1e12).contains(&a) {
        format!("{rounded}")
    } else {
        format!("{rounded:e}")
    }
}
