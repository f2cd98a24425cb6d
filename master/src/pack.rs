//! `bubble-cosim pack`: the FMUs a scene needs (the fluid always, the structure or membrane when
//! the boundary is compliant), each with the effective scene in `resources/scene.toml`, and an SSP
//! file (`<case>.ssp`: SystemStructure.ssd plus the FMUs) of the coupled system.

use fmi2_slave::ModelDescription;
use std::path::{Path, PathBuf};

/// One FMU of a scene: its identifier, the cdylib crate that exports it, its description.
pub struct FmuPlan {
    pub model_identifier: String,
    pub krate: &'static str,
    pub description: ModelDescription,
    pub documentation: String,
}

/// What the scene requires, described from the scene itself (the variable tables are those the
/// FMUs will report at instantiation: same code, same scene).
pub fn plan(scene: &scene::Scene) -> Result<Vec<FmuPlan>, fmi2_slave::ModelError> {
    let mut v = vec![FmuPlan {
        model_identifier: "bubble_fluid".into(),
        krate: "fluid_fmu",
        description: fluid::fmu::describe_scene(scene)?,
        documentation: fluid::fmu::DOCUMENTATION.into(),
    }];
    if let Some(st) = &scene.structure {
        let (kind, krate) = match st.model {
            scene::StructureModel::Fe => (structure::fmu::Kind::Fe, "structure_fmu"),
            scene::StructureModel::Membrane => (structure::fmu::Kind::Membrane, "membrane_fmu"),
        };
        v.push(FmuPlan {
            model_identifier: kind.model_identifier().into(),
            krate,
            description: structure::fmu::describe_scene(kind, scene)?,
            documentation: structure::fmu::documentation(kind).into(),
        });
    }
    Ok(v)
}

/// The modelDescription.xml of each FMU of a scene: (identifier, xml).
pub fn model_descriptions(
    scene: &scene::Scene,
) -> Result<Vec<(String, String)>, fmi2_slave::ModelError> {
    Ok(plan(scene)?
        .into_iter()
        .map(|p| {
            (
                p.model_identifier,
                fmi2_slave::description::to_xml(&p.description),
            )
        })
        .collect())
}

/// Build and write the FMUs of `scene` into `out`; returns the paths written.
pub fn pack(scene: &scene::Scene, out: &Path) -> anyhow::Result<Vec<PathBuf>> {
    let plans = plan(scene).map_err(|e| anyhow::anyhow!("{e}"))?;
    let scene_text = scene.to_toml_string();
    let mut written = Vec::new();
    for p in &plans {
        let path = out.join(format!("{}.fmu", p.model_identifier));
        write_one(p, &scene_text, &path)?;
        written.push(path);
    }
    if plans.len() > 1 {
        let ssp = out.join(format!("{}.ssp", scene.case.name));
        write_ssp(&ssp, scene, &plans, &written)?;
        written.push(ssp);
    }
    Ok(written)
}

/// Build and write the one FMU of `scene` whose modelIdentifier is `model_identifier` to `path`
/// (the same file [`pack`] writes for it).
pub fn pack_one(scene: &scene::Scene, model_identifier: &str, path: &Path) -> anyhow::Result<()> {
    let plans = plan(scene).map_err(|e| anyhow::anyhow!("{e}"))?;
    let p = plans
        .iter()
        .find(|p| p.model_identifier == model_identifier)
        .ok_or_else(|| {
            anyhow::anyhow!("scene {} has no FMU {model_identifier}", scene.case.name)
        })?;
    write_one(p, &scene.to_toml_string(), path)
}

fn write_one(p: &FmuPlan, scene_text: &str, path: &Path) -> anyhow::Result<()> {
    let lib = locate_or_build(p.krate)?;
    let xml = fmi2_slave::description::to_xml(&p.description);
    fmu_pack::write_fmu(
        &fmu_pack::FmuSpec {
            model_identifier: &p.model_identifier,
            library: &lib,
            model_description_xml: &xml,
            resources: vec![("scene.toml".into(), scene_text.as_bytes().to_vec())],
            documentation_html: fmu_pack::documentation_page(&p.model_identifier, &p.documentation),
        },
        path,
    )?;
    Ok(())
}

/// The FMU library: next to the running executable (a release build of the workspace puts
/// `lib<crate>.so` there), else built with cargo from the workspace.
fn locate_or_build(krate: &str) -> anyhow::Result<PathBuf> {
    if let Ok(exe) = std::env::current_exe() {
        if let Some(dir) = exe.parent() {
            let cand = dir.join(format!("lib{krate}.so"));
            let fresh = exe
                .metadata()
                .and_then(|m| m.modified())
                .ok()
                .zip(cand.metadata().and_then(|m| m.modified()).ok())
                .map(|(e, l)| l >= e)
                .unwrap_or(false);
            if cand.exists() && fresh {
                return Ok(cand);
            }
        }
    }
    Ok(fmu_pack::build_cdylib(krate)?)
}

fn write_ssp(
    path: &Path,
    scene: &scene::Scene,
    plans: &[FmuPlan],
    fmus: &[PathBuf],
) -> anyhow::Result<()> {
    use std::fmt::Write as _;
    let n = |p: &FmuPlan, base: &str| {
        p.description
            .variables
            .iter()
            .filter(|v| v.name.starts_with(&format!("{base}[")))
            .count()
    };
    let (f, s) = (&plans[0], &plans[1]);
    let nf = n(f, "vn");
    let ns = n(s, "vn");
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="{}">"#,
        scene.case.name
    );
    let _ = writeln!(x, r#"  <ssd:System name="coupled">"#);
    let _ = writeln!(x, "    <ssd:Elements>");
    for p in [f, s] {
        let id = &p.model_identifier;
        let _ = writeln!(
            x,
            r#"      <ssd:Component name="{id}" type="application/x-fmu-sharedlibrary" source="resources/{id}.fmu">"#
        );
        let _ = writeln!(x, "        <ssd:Connectors>");
        let (ins, outs) = if std::ptr::eq(p, f) {
            ("vn", "p")
        } else {
            ("p", "vn")
        };
        for i in 1..=n(p, ins) {
            let _ = writeln!(
                x,
                r#"          <ssd:Connector name="{ins}[{i}]" kind="input"><ssc:Real/></ssd:Connector>"#
            );
        }
        for i in 1..=n(p, outs) {
            let _ = writeln!(
                x,
                r#"          <ssd:Connector name="{outs}[{i}]" kind="output"><ssc:Real/></ssd:Connector>"#
            );
        }
        let _ = writeln!(x, "        </ssd:Connectors>");
        let _ = writeln!(x, "      </ssd:Component>");
    }
    let _ = writeln!(x, "    </ssd:Elements>");
    let _ = writeln!(x, "    <ssd:Connections>");
    if nf == ns {
        for i in 1..=nf {
            let _ = writeln!(
                x,
                r#"      <ssd:Connection startElement="{}" startConnector="p[{i}]" endElement="{}" endConnector="p[{i}]"/>"#,
                f.model_identifier, s.model_identifier
            );
            let _ = writeln!(
                x,
                r#"      <ssd:Connection startElement="{}" startConnector="vn[{i}]" endElement="{}" endConnector="vn[{i}]"/>"#,
                s.model_identifier, f.model_identifier
            );
        }
    }
    let _ = writeln!(x, "    </ssd:Connections>");
    let _ = writeln!(x, "  </ssd:System>");
    let _ = writeln!(x, "</ssd:SystemStructureDescription>");
    if nf != ns {
        anyhow::bail!("SSP connections need matching interface node counts (fluid {nf}, structure {ns}); SSP has no arc-length mapping");
    }
    let file = std::fs::File::create(path)?;
    let mut z = zip::ZipWriter::new(file);
    let o = zip::write::SimpleFileOptions::default();
    // the FMUs are zip files already: stored, not deflated a second time
    let stored = o.compression_method(zip::CompressionMethod::Stored);
    use std::io::Write;
    z.start_file("SystemStructure.ssd", o)?;
    z.write_all(x.as_bytes())?;
    for p in fmus {
        let name = p.file_name().expect("fmu file name").to_string_lossy();
        z.start_file(format!("resources/{name}"), stored)?;
        z.write_all(&std::fs::read(p)?)?;
    }
    z.finish()?;
    Ok(())
}
