//! `bubble-cosim pack`: the FMUs a scene needs (the fluid always, the structure or membrane when
//! the boundary is compliant), each with the effective scene in `resources/scene.toml`, and an SSP
//! file (`<case>.ssp`: SystemStructure.ssd plus the FMUs) of the coupled system. The SSD binds
//! every value the master sets before the first step ([`crate::init_values`]) as an inline
//! parameter set of the component, and its DefaultExperiment is the run's (0 to `time.t_end`).

use crate::plan::Plan;
use fmi2_slave::description::FmiVersion;
use fmi2_slave::ModelDescription;
use std::path::{Path, PathBuf};

/// One FMU of a scene: its identifier, the cdylib crate that exports it, its description.
pub struct FmuPlan {
    pub model_identifier: String,
    pub krate: &'static str,
    pub description: ModelDescription,
    pub documentation: String,
}

/// What the plan's scene requires, described by the plan's configurations (the variable tables
/// are those the FMUs will report at instantiation: same code, same scene).
pub fn plan(plan: &Plan) -> Vec<FmuPlan> {
    let mut v = vec![FmuPlan {
        model_identifier: "bubble_fluid".into(),
        krate: "fluid_fmu",
        description: plan.fluid.description().clone(),
        documentation: fluid::fmu::DOCUMENTATION.into(),
    }];
    if let Some(st) = &plan.structure {
        let kind = st.kind();
        let krate = match kind {
            structure::fmu::Kind::Fe => "structure_fmu",
            structure::fmu::Kind::Membrane => "membrane_fmu",
        };
        v.push(FmuPlan {
            model_identifier: kind.model_identifier().into(),
            krate,
            description: st.description().clone(),
            documentation: structure::fmu::documentation(kind).into(),
        });
    }
    v
}

/// The modelDescription.xml of each FMU of a plan: (identifier, xml).
pub fn model_descriptions(p: &Plan) -> Vec<(String, String)> {
    plan(p)
        .into_iter()
        .map(|f| {
            (
                f.model_identifier,
                fmi2_slave::description::to_xml(&f.description),
            )
        })
        .collect()
}

/// What [`pack`] wrote: the FMUs (and the SSP of a coupled scene), and why no SSP was written
/// when the scene's coupling is one an SSP cannot express.
#[derive(Debug, Clone, PartialEq)]
pub struct Packed {
    /// The files written, FMUs first.
    pub files: Vec<PathBuf>,
    /// Set when a coupled scene got no SSP: the reason and what to do instead.
    pub no_ssp: Option<String>,
}

/// Build and write the FMUs of the plan's scene into `out`, and the SSP of a coupled scene whose
/// two interfaces have the same nodes (an SSP connection joins one variable to one: it cannot
/// express the arc-length mapping the master applies between node sets that differ; the FMUs
/// then run coupled by `bubble-cosim run --fmus` or `couple`, which map).
///
/// FMI 3.0 FMUs (`version`) get no SSP: an SSP 1.0 connector is a scalar of an FMI 2.0 type, so
/// it has no means for the array variables that FMI 3.0 FMUs exchange (docs/FMI_HOSTS.md).
pub fn pack(p: &Plan, out: &Path, version: FmiVersion) -> anyhow::Result<Packed> {
    let scene = &p.scene;
    let plans = plan(p);
    let scene_text = scene.to_toml_string();
    let mut written = Vec::new();
    for f in &plans {
        let path = out.join(format!("{}.fmu", f.model_identifier));
        write_one(f, &scene_text, &path, version)?;
        written.push(path);
    }
    let mut no_ssp = None;
    if plans.len() > 1 && version == FmiVersion::V3 {
        no_ssp = Some(
            "no SSP written for FMI 3.0 FMUs: an SSP 1.0 connector is a scalar of an FMI 2.0 \
             type and cannot connect their array variables (p, vn); `bubble-cosim run --fmus \
             DIR` and `couple` connect them, or pack with --fmi-version 2 for an SSP"
                .into(),
        );
    } else if plans.len() > 1 {
        let file = format!("{}.ssp", scene.case.name);
        crate::run_dir::plain_name(&file).map_err(|e| anyhow::anyhow!("case.name: {e}"))?;
        match ssp_mismatch(&plans) {
            Some(why) => no_ssp = Some(why),
            None => {
                let ssp = out.join(file);
                let xml = ssd_xml(p, &plans)?;
                write_ssp(&ssp, &xml, &written)?;
                written.push(ssp);
            }
        }
    }
    Ok(Packed {
        files: written,
        no_ssp,
    })
}

/// The number of interface nodes (`vn[i]` variables) of a planned FMU.
fn interface_count(p: &FmuPlan) -> usize {
    p.description
        .variables
        .iter()
        .filter(|v| v.name.starts_with("vn["))
        .count()
}

/// Why the two FMUs of a coupled plan cannot be connected by an SSP (node counts that differ),
/// with the scene key that makes them equal; `None` when they can.
fn ssp_mismatch(plans: &[FmuPlan]) -> Option<String> {
    let (nf, ns) = (interface_count(&plans[0]), interface_count(&plans[1]));
    (nf != ns).then(|| {
        format!(
            "no SSP written: the fluid exchanges on {nf} interface nodes and the structure on {ns}, \
             and an SSP connection joins one variable to one (it cannot express the arc-length \
             mapping between node sets); `bubble-cosim run --fmus DIR` and `couple` map between \
             them. For an SSP, give the fluid boundary {} panels (boundary.sphere_panels or \
             boundary.patch_panels), the structure's interface element count",
            ns.saturating_sub(1)
        )
    })
}

/// Build and write the one FMU of the plan whose modelIdentifier is `model_identifier` to
/// `path` (the same file [`pack`] writes for it).
pub fn pack_one(
    p: &Plan,
    model_identifier: &str,
    path: &Path,
    version: FmiVersion,
) -> anyhow::Result<()> {
    let plans = plan(p);
    let f = plans
        .iter()
        .find(|f| f.model_identifier == model_identifier)
        .ok_or_else(|| {
            anyhow::anyhow!("scene {} has no FMU {model_identifier}", p.scene.case.name)
        })?;
    write_one(f, &p.scene.to_toml_string(), path, version)
}

/// The tables of a scene that only the master reads: FMUs packed for a scene run another scene
/// if every other table (what the models read) is equal.
const MASTER_TABLES: [&str; 4] = ["case", "time", "output", "coupling"];

/// Why FMUs in `dir` cannot run the plan's scene (`--fmus`): a FMU the scene needs is missing, or the
/// scene embedded in one of them differs from `scene` in a table its model reads; the message
/// names the first differing key. An FMU without an embedded scene cannot instantiate and is
/// refused too.
pub fn check_packed(run: &Plan, dir: &Path) -> Result<(), String> {
    let scene = &run.scene;
    let plans = plan(run);
    let mut ours: toml::Value =
        toml::from_str(&scene.to_toml_string()).map_err(|e| e.to_string())?;
    not_compared(&mut ours);
    let path_of = |p: &FmuPlan| dir.join(format!("{}.fmu", p.model_identifier));
    if let Some(p) = plans.iter().find(|p| !path_of(p).is_file()) {
        return Err(format!(
            "--fmus {}: no {}.fmu, which the scene needs",
            dir.display(),
            p.model_identifier
        ));
    }
    for p in &plans {
        let path = path_of(p);
        let Some(text) = embedded_scene(&path).map_err(|e| format!("{}: {e}", path.display()))?
        else {
            // the bubble-cosim FMUs read their scene from there: without it the FMU cannot
            // instantiate, so it is refused here (exit 2) rather than run with a warning
            return Err(format!(
                "--fmus {}: {}.fmu has no resources/{}: the FMU reads its scene from it (pack \
                 the FMUs of this scene, or run without --fmus)",
                dir.display(),
                p.model_identifier,
                scene::RESOURCE_FILE
            ));
        };
        let mut theirs: toml::Value = toml::from_str(&text)
            .map_err(|e| format!("{}: resources/scene.toml: {e}", path.display()))?;
        not_compared(&mut theirs);
        let tables: std::collections::BTreeSet<&String> = [&ours, &theirs]
            .into_iter()
            .filter_map(|v| v.as_table())
            .flat_map(|t| t.keys())
            .filter(|k| !MASTER_TABLES.contains(&k.as_str()))
            .collect();
        for table in tables {
            let (a, b) = (ours.get(table), theirs.get(table));
            if let Some((key, va, vb)) = first_difference(table, a, b) {
                let show = |v: Option<&toml::Value>| match v {
                    Some(toml::Value::Table(_)) => "a table".to_string(),
                    Some(v) => v.to_string(),
                    None => "absent".to_string(),
                };
                return Err(format!(
                    "--fmus {}: {}.fmu was packed for another scene: {key} is {} there and {} in this scene (pack the FMUs of this scene, or run without --fmus)",
                    dir.display(),
                    p.model_identifier,
                    show(vb),
                    show(va),
                ));
            }
        }
    }
    Ok(())
}

/// Remove what says how a scene was given, not what it computes, before two are compared:
/// `numerics.preset` (the effective scene has the values it filled in written out, so a preset
/// and the same keys given one by one are equal) and `numerics.threads` (results do not depend
/// on it: crates/fluid/tests/threads.rs).
fn not_compared(scene: &mut toml::Value) {
    if let Some(n) = scene.get_mut("numerics").and_then(|n| n.as_table_mut()) {
        n.remove("preset");
        n.remove("threads");
    }
}

/// The `resources/scene.toml` of an FMU file, if it has one.
fn embedded_scene(fmu: &Path) -> Result<Option<String>, String> {
    let f = std::fs::File::open(fmu).map_err(|e| e.to_string())?;
    let mut z = zip::ZipArchive::new(f).map_err(|e| e.to_string())?;
    let name = format!("resources/{}", scene::RESOURCE_FILE);
    let mut entry = match z.by_name(&name) {
        Ok(e) => e,
        Err(zip::result::ZipError::FileNotFound) => return Ok(None),
        Err(e) => return Err(e.to_string()),
    };
    let mut text = String::new();
    std::io::Read::read_to_string(&mut entry, &mut text).map_err(|e| e.to_string())?;
    Ok(Some(text))
}

/// The first difference between two TOML values (tables by sorted key, arrays by index): its
/// dotted key path and the two values there (`None`: absent), or `None` when they are equal.
type Difference<'v> = (String, Option<&'v toml::Value>, Option<&'v toml::Value>);

fn first_difference<'v>(
    path: &str,
    a: Option<&'v toml::Value>,
    b: Option<&'v toml::Value>,
) -> Option<Difference<'v>> {
    use toml::Value::{Array, Table};
    match (a, b) {
        (Some(Table(x)), Some(Table(y))) => {
            let keys: std::collections::BTreeSet<&String> = x.keys().chain(y.keys()).collect();
            keys.into_iter()
                .find_map(|k| first_difference(&format!("{path}.{k}"), x.get(k), y.get(k)))
        }
        (Some(Array(x)), Some(Array(y))) if x.len() == y.len() => x
            .iter()
            .zip(y)
            .enumerate()
            .find_map(|(i, (u, v))| first_difference(&format!("{path}[{i}]"), Some(u), Some(v))),
        (x, y) if x == y => None,
        (x, y) => Some((path.to_owned(), x, y)),
    }
}

fn write_one(
    p: &FmuPlan,
    scene_text: &str,
    path: &Path,
    version: FmiVersion,
) -> anyhow::Result<()> {
    let lib = locate_library(p.krate)?;
    let xml = version
        .model_description(&p.description)
        .map_err(|e| anyhow::anyhow!("{}: {e}", p.model_identifier))?;
    fmu_pack::write_fmu(
        &fmu_pack::FmuSpec {
            model_identifier: &p.model_identifier,
            library: &lib,
            model_description_xml: &xml,
            platform: version.linux_binaries(),
            resources: vec![("scene.toml".into(), scene_text.as_bytes().to_vec())],
            documentation_html: fmu_pack::documentation_page(&p.model_identifier, &p.documentation),
        },
        path,
    )?;
    Ok(())
}

/// The environment variable that names the folder holding the FMU libraries; when set, it is
/// the only place [`locate_library`] looks.
pub const LIB_DIR_VAR: &str = "BUBBLE_COSIM_LIB_DIR";

/// An FMU library that is nowhere in the search order: the user's to provide (exit 2).
#[derive(Debug, thiserror::Error)]
#[error("the FMU library {file} was not found (looked in {looked}); build it in the source tree with `cargo build --release -p {krate}` (it lands beside target/release/bubble-cosim), or set {var} to the folder that holds it", looked = .looked.iter().map(|p| p.display().to_string()).collect::<Vec<_>>().join(", "), var = LIB_DIR_VAR)]
pub struct MissingLibrary {
    pub file: String,
    pub krate: String,
    pub looked: Vec<PathBuf>,
}

/// The folders searched for the FMU libraries, in order: `$BUBBLE_COSIM_LIB_DIR` alone when it
/// is set; else the executable's own folder (where `cargo build --release` puts them beside
/// `bubble-cosim`), then `<prefix>/lib/bubble-cosim/` for an executable in `<prefix>/bin/` (the
/// release bundle's and a Python wheel's layout). The master never builds a library: a copied or
/// installed binary must not depend on a source tree.
pub fn library_search_path() -> Vec<PathBuf> {
    if let Some(dir) = std::env::var_os(LIB_DIR_VAR).filter(|d| !d.is_empty()) {
        return vec![PathBuf::from(dir)];
    }
    let mut dirs = Vec::new();
    if let Some(bin) = std::env::current_exe()
        .ok()
        .and_then(|e| e.parent().map(Path::to_owned))
    {
        if let Some(prefix) = bin.parent() {
            dirs.push(bin.clone());
            dirs.push(prefix.join("lib").join("bubble-cosim"));
        } else {
            dirs.push(bin);
        }
    }
    dirs
}

/// The shared library `lib<krate>.so` of an FMU crate, from [`library_search_path`].
pub fn locate_library(krate: &str) -> Result<PathBuf, MissingLibrary> {
    let file = format!("lib{krate}.so");
    let looked = library_search_path();
    looked
        .iter()
        .map(|d| d.join(&file))
        .find(|p| p.is_file())
        .ok_or_else(|| MissingLibrary {
            file: file.clone(),
            krate: krate.into(),
            looked,
        })
}

/// SystemStructure.ssd of a coupled scene (SSP 1.0): the two FMU components with their interface
/// connectors, the connections `p[i]` fluid -> structure and `vn[i]` structure -> fluid, and on
/// each component the values the master sets before the first step, as an
/// `ssd:ParameterBinding` with an inline, named `ssv:ParameterSet` whose parameter names are the
/// FMU's variable names (SSP 1.0: a component's bindings are applied before
/// fmi2EnterInitializationMode, which these parameters of variability fixed allow); the bound
/// variables are also declared as connectors of kind parameter.
pub fn ssd_xml(plan: &Plan, plans: &[FmuPlan]) -> anyhow::Result<String> {
    let scene = &plan.scene;
    use std::fmt::Write as _;
    let n = |p: &FmuPlan, base: &str| {
        p.description
            .variables
            .iter()
            .filter(|v| v.name.starts_with(&format!("{base}[")))
            .count()
    };
    let (f, s) = (&plans[0], &plans[1]);
    if let Some(why) = ssp_mismatch(plans) {
        anyhow::bail!("{why}");
    }
    let descriptions: Vec<&ModelDescription> = plans.iter().map(|p| &p.description).collect();
    let settings = crate::init_values::initial_settings(plan, &descriptions)
        .map_err(|e| anyhow::anyhow!("the values the master sets in Initialization Mode: {e}"))?;
    let mut x = String::new();
    let _ = writeln!(x, r#"<?xml version="1.0" encoding="UTF-8"?>"#);
    let _ = writeln!(
        x,
        r#"<ssd:SystemStructureDescription xmlns:ssc="http://ssp-standard.org/SSP1/SystemStructureCommon" xmlns:ssd="http://ssp-standard.org/SSP1/SystemStructureDescription" xmlns:ssv="http://ssp-standard.org/SSP1/SystemStructureParameterValues" version="1.0" name="{}">"#,
        scene.case.name
    );
    let _ = writeln!(x, r#"  <ssd:System name="coupled">"#);
    let _ = writeln!(x, "    <ssd:Elements>");
    for (p, set) in [f, s].into_iter().zip(&settings) {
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
        for (name, _) in set {
            let _ = writeln!(
                x,
                r#"          <ssd:Connector name="{name}" kind="parameter"><ssc:Real/></ssd:Connector>"#
            );
        }
        let _ = writeln!(x, "        </ssd:Connectors>");
        if !set.is_empty() {
            let _ = writeln!(x, "        <ssd:ParameterBindings>");
            let _ = writeln!(
                x,
                r#"          <ssd:ParameterBinding type="application/x-ssp-parameter-set">"#
            );
            let _ = writeln!(x, "            <ssd:ParameterValues>");
            let _ = writeln!(
                x,
                r#"              <ssv:ParameterSet version="1.0" name="{id} initialization">"#
            );
            let _ = writeln!(x, "                <ssv:Parameters>");
            for (name, v) in set {
                let _ = writeln!(
                    x,
                    r#"                  <ssv:Parameter name="{name}"><ssv:Real value="{}"/></ssv:Parameter>"#,
                    fmi2_slave::description::fmt_real(*v)
                );
            }
            let _ = writeln!(x, "                </ssv:Parameters>");
            let _ = writeln!(x, "              </ssv:ParameterSet>");
            let _ = writeln!(x, "            </ssd:ParameterValues>");
            let _ = writeln!(x, "          </ssd:ParameterBinding>");
            let _ = writeln!(x, "        </ssd:ParameterBindings>");
        }
        let _ = writeln!(x, "      </ssd:Component>");
    }
    let _ = writeln!(x, "    </ssd:Elements>");
    let _ = writeln!(x, "    <ssd:Connections>");
    for i in 1..=interface_count(f) {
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
    let _ = writeln!(x, "    </ssd:Connections>");
    let _ = writeln!(x, "  </ssd:System>");
    let _ = writeln!(
        x,
        r#"  <ssd:DefaultExperiment startTime="0.0" stopTime="{}"/>"#,
        fmi2_slave::description::fmt_real(scene.time.t_end)
    );
    let _ = writeln!(x, "</ssd:SystemStructureDescription>");
    Ok(x)
}

fn write_ssp(path: &Path, ssd: &str, fmus: &[PathBuf]) -> anyhow::Result<()> {
    let file = std::fs::File::create(path)?;
    let mut z = zip::ZipWriter::new(file);
    let o = zip::write::SimpleFileOptions::default();
    // the FMUs are zip files already: stored, not deflated a second time
    let stored = o.compression_method(zip::CompressionMethod::Stored);
    use std::io::Write;
    z.start_file("SystemStructure.ssd", o)?;
    z.write_all(ssd.as_bytes())?;
    for p in fmus {
        let name = p.file_name().expect("fmu file name").to_string_lossy();
        z.start_file(format!("resources/{name}"), stored)?;
        z.write_all(&std::fs::read(p)?)?;
    }
    z.finish()?;
    Ok(())
}
