//! The resource location of fmi2Instantiate: a `file:` URI, percent-encoded.

use std::path::PathBuf;

/// Decode `file:///p`, `file:/p`, `file://localhost/p` and `file:////p` (with or without a trailing
/// slash, percent-encoded) into a path. Other schemes and hosts are rejected with a message.
pub fn resource_path_from_uri(uri: &str) -> Result<PathBuf, String> {
    let rest = uri
        .strip_prefix("file:")
        .ok_or_else(|| format!("resource location \"{uri}\" is not a file: URI"))?;
    let path = if let Some(after) = rest.strip_prefix("//") {
        // Authority form: file://host/path. Empty host or localhost only; file:////p is a path
        // with an empty authority followed by "//p".
        let (host, path) = after.split_at(after.find('/').unwrap_or(after.len()));
        let host_decoded = percent_decode(host)
            .ok_or_else(|| format!("resource location \"{uri}\" has bad percent-encoding"))?;
        if host.is_empty() || host.eq_ignore_ascii_case("localhost") {
            path.to_owned()
        } else if host_decoded.starts_with('/') {
            // A percent-encoded path right after "file://" (`file://%2Ftmp%2Fx`): the host
            // encoded its slashes; "%2F" cannot start a host name, so it is the path.
            after.to_owned()
        } else {
            return Err(format!(
                "resource location \"{uri}\" names the remote host \"{host_decoded}\"; only local files (file:///path or file://localhost/path) are supported"
            ));
        }
    } else {
        rest.to_owned()
    };
    let decoded = percent_decode(&path)
        .ok_or_else(|| format!("resource location \"{uri}\" has bad percent-encoding"))?;
    // Collapse a leading "//" (file:////p) to "/".
    let mut s = decoded.as_str();
    while s.starts_with("//") {
        s = &s[1..];
    }
    let s = if s.len() > 1 {
        s.trim_end_matches('/')
    } else {
        s
    };
    if !s.starts_with('/') {
        return Err(format!(
            "resource location \"{uri}\" is not an absolute path"
        ));
    }
    Ok(PathBuf::from(s))
}

fn percent_decode(s: &str) -> Option<String> {
    let b = s.as_bytes();
    let mut out = Vec::with_capacity(b.len());
    let mut i = 0;
    while i < b.len() {
        if b[i] == b'%' {
            let hex = std::str::from_utf8(b.get(i + 1..i + 3)?).ok()?;
            out.push(u8::from_str_radix(hex, 16).ok()?);
            i += 3;
        } else {
            out.push(b[i]);
            i += 1;
        }
    }
    String::from_utf8(out).ok()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_legal_form() {
        for u in [
            "file:///tmp/a%20b/resources",
            "file:///tmp/a%20b/resources/",
            "file:/tmp/a%20b/resources",
            "file://localhost/tmp/a%20b/resources/",
            "file:////tmp/a%20b/resources",
            // percent-encoded slashes (docs/RELIABILITY.md section 8): a path, not a host named
            // "/tmp/a b/..."
            "file://%2Ftmp%2Fa%20b%2Fresources",
            "file://%2ftmp/a%20b/resources/",
            "file:%2Ftmp%2Fa%20b%2Fresources",
            "file:///tmp%2Fa%20b%2Fresources",
            "file://LOCALHOST/tmp/a%20b/resources",
        ] {
            assert_eq!(
                resource_path_from_uri(u).unwrap(),
                PathBuf::from("/tmp/a b/resources"),
                "{u}"
            );
        }
    }

    #[test]
    fn a_remote_host_is_named() {
        let e = resource_path_from_uri("file://server/share").unwrap_err();
        assert!(e.contains("remote host \"server\""), "{e}");
    }

    #[test]
    fn rejects_others() {
        assert!(resource_path_from_uri("http://x/y").is_err());
        assert!(resource_path_from_uri("file://server/share").is_err());
        assert!(resource_path_from_uri("file:///bad%zz").is_err());
        assert!(resource_path_from_uri("file:relative/path").is_err());
    }
}
