//! The commands of `bubble-cosim`, one file each, and the failure type whose variants are the
//! exit statuses of the CLI contract.

/// `println!` that does not panic when stdout is closed (`bubble-cosim sweep --plan | head`): a
/// message the reader no longer wants is dropped, the command's files are what it reports on.
macro_rules! say {
    ($($t:tt)*) => {{
        use std::io::Write as _;
        let _ = writeln!(std::io::stdout(), $($t)*);
    }};
}
pub(crate) use say;

pub(crate) mod couple;
pub(crate) mod pack;
pub(crate) mod run;
mod signals;
pub(crate) mod sweep;
#[cfg(test)]
mod tests;

use master::plan::Plan;
use master::run_dir;

/// Errors with the exit status of the user-facing contract: 2 for a bad scene, 3 for a run that
/// stopped before its end (a participant discarded a step: the outputs hold the last valid state,
/// with projected collapse values), 1 for anything else.
pub(crate) enum Failure {
    Scene(String),
    NotConverged(String),
    /// Stopped by this signal (SIGINT, SIGTERM): exit status 128 + signal, after writing.
    Interrupted(i32),
    Run(anyhow::Error),
}

/// An output folder that may not be used is the user's to change (exit 2); an I/O failure is not.
impl From<run_dir::RunDirError> for Failure {
    fn from(e: run_dir::RunDirError) -> Self {
        match e {
            run_dir::RunDirError::Io(_) => Failure::Run(e.into()),
            _ => Failure::Scene(e.to_string()),
        }
    }
}

/// A missing FMU library is the user's to provide (exit 2, naming the file and where it was
/// looked for); every other error is a failure of the run (exit 1).
impl From<anyhow::Error> for Failure {
    fn from(e: anyhow::Error) -> Self {
        match e.downcast_ref::<master::pack::MissingLibrary>() {
            Some(m) => Failure::Scene(m.to_string()),
            None => Failure::Run(e),
        }
    }
}

/// A file that cannot be used as an FMU, or a variable name the FMU does not have (from a pair
/// file), is the user's to fix (exit 2); every other participant error is a failure of the run
/// (exit 1).
pub(crate) fn participant_failure(e: master::participant::ParticipantError) -> Failure {
    use master::participant::ParticipantError as E;
    match e {
        E::NotUsable { .. } | E::UnknownVariable { .. } | E::PairFile { .. } => {
            Failure::Scene(e.to_string())
        }
        e => Failure::Run(e.into()),
    }
}

/// Parse, validate and convert a scene once: its own checks and the numerics' rules of the
/// participants it instantiates, applied by their configurations ([`Plan::load`]), before
/// anything is written. The load path of `run`, `check` and `pack`.
pub(crate) fn load(scene: &std::path::Path, set: &[String]) -> Result<Plan, Failure> {
    let plan = Plan::load(scene, set).map_err(|e| Failure::Scene(e.to_string()))?;
    for w in unused_keys(&plan.scene) {
        eprintln!("warning: {}: {w}", scene.display());
    }
    Ok(plan)
}

/// `bubble-cosim check`: what a run of the scene would instantiate.
pub(crate) fn check(scene: &std::path::Path, set: &[String]) -> Result<(), Failure> {
    let plan = load(scene, set)?;
    say!("{}", plan.scene.summary());
    Ok(())
}

/// `--fmi-version`: 2 or 3.
pub(crate) fn parse_fmi_version(s: &str) -> Result<fmi2_slave::description::FmiVersion, String> {
    use fmi2_slave::description::FmiVersion;
    match s {
        "2" | "2.0" => Ok(FmiVersion::V2),
        "3" | "3.0" => Ok(FmiVersion::V3),
        _ => Err(format!("{s}: the FMI version is 2 or 3")),
    }
}

/// `bubble-cosim pack`: the scene's FMUs (and SSP file) into `out`, one path a line.
pub(crate) fn pack(
    scene: &std::path::Path,
    set: &[String],
    out: &std::path::Path,
    version: fmi2_slave::description::FmiVersion,
) -> Result<(), Failure> {
    let plan = load(scene, set)?;
    let packed = pack::pack(&plan, out, version)?;
    for f in &packed.files {
        say!("{}", f.display());
    }
    if let Some(why) = &packed.no_ssp {
        eprintln!("warning: {why}");
    }
    Ok(())
}

/// Keys the scene sets that its models do not read: a warning, not a refusal (a preset sets
/// them for every scene, `--preset fine` the spline surface).
pub(crate) fn unused_keys(s: &scene::Scene) -> Vec<String> {
    let mut w = Vec::new();
    if s.fluid.model == scene::FluidKind::Spherical && !s.numerics.surface.is_linear() {
        w.push(
            "numerics.surface = \"spline\" does not apply to fluid.model = \"spherical\" (the \
             spherical bubble has no panels; only fluid.model = \"boundary_element\" reads it): \
             it is ignored"
                .to_string(),
        );
    }
    w
}

/// `--preset NAME` as the first override (`numerics.preset=NAME`), so that a `--set` of the same
/// key, given explicitly, still wins.
pub(crate) fn with_preset(set: &mut Vec<String>, preset: Option<String>) -> &[String] {
    if let Some(p) = preset {
        set.insert(0, format!("numerics.preset={p}"));
    }
    set
}

/// `bubble-cosim presets`: what each preset fills in, per boundary kind.
pub(crate) fn print_presets(json: bool) {
    const KINDS: [&str; 5] = [
        "free_field",
        "rigid_wall",
        "rigid_sphere",
        "compliant_sphere",
        "compliant_patch",
    ];
    if json {
        let v: serde_json::Map<String, serde_json::Value> = scene::Preset::ALL
            .iter()
            .map(|p| {
                let kinds: serde_json::Map<String, serde_json::Value> = KINDS
                    .iter()
                    .map(|k| (k.to_string(), serde_json::json!(p.values(k))))
                    .collect();
                (p.name().to_string(), kinds.into())
            })
            .collect();
        say!("{}", serde_json::Value::Object(v));
        return;
    }
    for p in scene::Preset::ALL {
        say!("{}:", p.name());
        for k in KINDS {
            let vals: Vec<String> = p
                .values(k)
                .into_iter()
                .map(|(key, v)| format!("{key}={v}"))
                .collect();
            say!("  {k:<17} {}", vals.join(" "));
        }
    }
}
