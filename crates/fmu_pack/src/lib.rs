//! Packing of FMUs: lay out `modelDescription.xml`, `binaries/<platform>/<modelIdentifier>.so`
//! (`linux64` for FMI 2.0, `x86_64-linux` for FMI 3.0),
//! `resources/` and `documentation/` in a zip around an already built shared library
//! (docs/ARCHITECTURE.md, "The FMU contract"). Used by `bubble-cosim pack` and by the tests that
//! load FMUs. It never builds anything: an installed `bubble-cosim` has no source tree to build
//! from (the tests build their libraries with `fmi_host::build_cdylib`).

use std::io::Write;
use std::path::{Path, PathBuf};

#[derive(Debug, thiserror::Error)]
pub enum PackError {
    #[error("{path}: {source}")]
    Io {
        path: PathBuf,
        #[source]
        source: std::io::Error,
    },
    #[error("writing the zip {path}: {source}")]
    Zip {
        path: PathBuf,
        #[source]
        source: zip::result::ZipError,
    },
}

fn io(path: &Path) -> impl FnOnce(std::io::Error) -> PackError + '_ {
    move |source| PackError::Io {
        path: path.to_owned(),
        source,
    }
}

/// What goes into one FMU.
pub struct FmuSpec<'a> {
    pub model_identifier: &'a str,
    /// The built shared library (renamed to `<modelIdentifier>.so` inside the FMU).
    pub library: &'a Path,
    pub model_description_xml: &'a str,
    /// The folder under `binaries/` (`linux64` for FMI 2.0, `x86_64-linux` for FMI 3.0).
    pub platform: &'a str,
    /// Files under `resources/`: (relative path, contents).
    pub resources: Vec<(String, Vec<u8>)>,
    /// `documentation/index.html`.
    pub documentation_html: String,
}

/// Write the FMU to `out` (the parent folder is created).
pub fn write_fmu(spec: &FmuSpec<'_>, out: &Path) -> Result<(), PackError> {
    if let Some(dir) = out.parent() {
        std::fs::create_dir_all(dir).map_err(io(dir))?;
    }
    let file = std::fs::File::create(out).map_err(io(out))?;
    let mut zip = zip::ZipWriter::new(file);
    // deflate level 1: a run packs its FMUs every time, and level 1 is several times faster than
    // the default for a few percent more bytes on a shared library
    let opts = zip::write::SimpleFileOptions::default()
        .compression_method(zip::CompressionMethod::Deflated)
        .compression_level(Some(1))
        .unix_permissions(0o644);
    let zerr = |source| PackError::Zip {
        path: out.to_owned(),
        source,
    };
    let lib = std::fs::read(spec.library).map_err(io(spec.library))?;
    let mut entries: Vec<(String, &[u8])> = vec![
        (
            "modelDescription.xml".into(),
            spec.model_description_xml.as_bytes(),
        ),
        (
            format!("binaries/{}/{}.so", spec.platform, spec.model_identifier),
            lib.as_slice(),
        ),
        (
            "documentation/index.html".into(),
            spec.documentation_html.as_bytes(),
        ),
    ];
    for (p, data) in &spec.resources {
        entries.push((format!("resources/{p}"), data.as_slice()));
    }
    for (name, data) in entries {
        zip.start_file(name, opts).map_err(zerr)?;
        zip.write_all(data).map_err(io(out))?;
    }
    zip.finish().map_err(zerr)?;
    Ok(())
}

/// A minimal HTML page around a plain-text description (equations, variables).
pub fn documentation_page(title: &str, body_text: &str) -> String {
    let esc = body_text
        .replace('&', "&amp;")
        .replace('<', "&lt;")
        .replace('>', "&gt;");
    format!(
        "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>{title}</title></head>\n<body><h1>{title}</h1>\n<pre>{esc}</pre>\n</body></html>\n"
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn documentation_escapes() {
        let p = documentation_page("t", "a < b & c");
        assert!(p.contains("a &lt; b &amp; c"));
    }
}
