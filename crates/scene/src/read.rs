//! Reading scene, sweep and pair files: bounded in size, UTF-8 checked as they are read, and a
//! TOML parse error turned into a scene error that names the key.

use super::{line_of_offset, SceneError};
use std::path::Path;

/// Longest scene, sweep or pair file read: 16 MiB, thousands of times any file of this project
/// (the largest holds 1000 profile times in a few kB); a longer file, or a device such as
/// /dev/zero, is refused instead of read until memory runs out.
pub const MAX_FILE_BYTES: u64 = 16 << 20;

/// The bytes of a text input file, at most [`MAX_FILE_BYTES`] (an error of kind `InvalidData`
/// beyond). Read in chunks and validated as UTF-8 on the way: at the first invalid byte the
/// bytes read so far are returned at once (the caller's UTF-8 check reports its offset), so
/// `/dev/urandom` or a binary file is refused after one chunk, not after 16 MiB.
pub fn read_capped(path: &Path) -> std::io::Result<Vec<u8>> {
    use std::io::Read;
    const CHUNK: usize = 64 << 10;
    let mut file = std::fs::File::open(path)?.take(MAX_FILE_BYTES + 1);
    let mut bytes = Vec::new();
    // bytes before this offset are valid UTF-8
    let mut valid = 0;
    loop {
        let start = bytes.len();
        bytes.resize(start + CHUNK, 0);
        let read = file.read(&mut bytes[start..]);
        bytes.truncate(start + *read.as_ref().unwrap_or(&0));
        match read {
            Ok(0) => break,
            Ok(_) => {}
            Err(e) if e.kind() == std::io::ErrorKind::Interrupted => continue,
            Err(e) => return Err(e),
        }
        match std::str::from_utf8(&bytes[valid..]) {
            Ok(_) => valid = bytes.len(),
            // an invalid byte (not a sequence cut by the chunk's end): stop reading
            Err(e) if e.error_len().is_some() => return Ok(bytes),
            Err(e) => valid += e.valid_up_to(),
        }
        if bytes.len() as u64 > MAX_FILE_BYTES {
            return Err(std::io::Error::new(
                std::io::ErrorKind::InvalidData,
                format!(
                    "longer than {} MiB: not a file of this project",
                    MAX_FILE_BYTES >> 20
                ),
            ));
        }
    }
    Ok(bytes)
}

/// The text of a scene file and its name for messages.
pub(crate) fn read_scene(path: &Path) -> Result<(String, String), SceneError> {
    let origin = path.display().to_string();
    let bytes = read_capped(path).map_err(|source| SceneError::Io {
        origin: origin.clone(),
        source,
    })?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let at = e.utf8_error().valid_up_to();
        let before = &e.as_bytes()[..at];
        let line = before.iter().filter(|&&b| b == b'\n').count() + 1;
        let column = at
            - before
                .iter()
                .rposition(|&b| b == b'\n')
                .map_or(0, |i| i + 1)
            + 1;
        SceneError::Syntax {
            origin: origin.clone(),
            line: Some(line),
            message: format!(
                "invalid UTF-8 at byte offset {at} (line {line}, byte {column} of the line): a \
                 scene file is UTF-8 text"
            ),
        }
    })?;
    Ok((text, origin))
}

/// A TOML parse error as a scene error: a duplicate key names its full key path (the parser's
/// message does not), any other keeps the parser's message with its line.
pub(crate) fn syntax_error(
    text: &str,
    origin: &str,
    message: &str,
    span: Option<std::ops::Range<usize>>,
) -> SceneError {
    let line = span.as_ref().map(|s| line_of_offset(text, s.start));
    let message = message.trim();
    if message.contains("duplicate key") {
        if let Some(key) = span.and_then(|s| duplicate_key(text, s.start)) {
            return SceneError::Invalid {
                origin: origin.to_string(),
                line,
                message: format!("{key}: given twice; give each key (and each [section]) once"),
                key,
                via: None,
            };
        }
    }
    SceneError::Syntax {
        origin: origin.to_string(),
        line,
        message: message.to_string(),
    }
}

/// The dotted key path of the key (or `[table]` header) on the line holding byte `at`, inside
/// the table of the last header above it.
fn duplicate_key(text: &str, at: usize) -> Option<String> {
    let at = at.min(text.len());
    let start = text[..at].rfind('\n').map_or(0, |i| i + 1);
    let this = text[start..].lines().next()?.trim();
    let header = |l: &str| -> Option<String> {
        let inner = l.strip_prefix('[')?.trim_start_matches('[');
        Some(dotted(inner.split(']').next()?))
    };
    if this.starts_with('[') {
        return header(this);
    }
    let key = dotted(this.split('=').next()?);
    if key.is_empty() {
        return None;
    }
    let table = text[..start]
        .lines()
        .rev()
        .map(str::trim)
        .find(|l| l.starts_with('['))
        .and_then(header);
    Some(match table {
        Some(t) if !t.is_empty() => format!("{t}.{key}"),
        _ => key,
    })
}

/// `a . "b" . c` as `a.b.c`.
fn dotted(raw: &str) -> String {
    raw.split('.')
        .map(|k| k.trim().trim_matches('"').trim_matches('\''))
        .collect::<Vec<_>>()
        .join(".")
}
