//! The CLI's own load path, counted: `bubble-cosim run`, `check` and `pack` each parse their
//! scene once, convert it once into each participant's configuration and generate the
//! structure's mesh once (the debug counters of `scene`, `fluid::fmu` and `structure::fmu`:
//! thread-local cells, incremented in every build, which this test reads on its one thread).

use super::run::{run, RunOptions};
use super::{check, pack, Failure};
use std::path::{Path, PathBuf};

use master::system::build_counts as counts;

/// What `command` adds to [`counts`]; the command must succeed.
fn made_by(what: &str, command: impl FnOnce() -> Result<(), Failure>) -> [usize; 6] {
    let before = counts();
    if let Err(e) = command() {
        let m = match e {
            Failure::Scene(m) | Failure::NotConverged(m) => m,
            Failure::Interrupted(s) => format!("signal {s}"),
            Failure::Run(e) => format!("{e:#}"),
        };
        panic!("{what}: {m}");
    }
    let after = counts();
    std::array::from_fn(|i| after[i] - before[i])
}

fn root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

fn options(out: PathBuf, in_process: bool) -> RunOptions {
    RunOptions {
        out: Some(out),
        in_process,
        fmus: None,
        no_plots: true,
        vtk: true,
        estimate_error: false,
        fmi_version: Default::default(),
    }
}

/// One parse, one fluid configuration, one structure configuration and one mesh per command,
/// for a finite-element scene (the VTK series and the element stresses draw on the plan's mesh).
/// The in-process run builds each model once besides; through the FMUs the models are the FMU
/// libraries' (their own counters: one configuration per instance, tested in `system::tests`).
#[test]
fn run_check_and_pack_parse_convert_and_mesh_their_scene_once() {
    let libs = fmi_host::build_cdylibs(&["fluid_fmu", "structure_fmu", "membrane_fmu"])
        .unwrap_or_else(|e| panic!("{e}"));
    std::env::set_var(master::pack::LIB_DIR_VAR, &libs);
    let tmp = std::env::temp_dir().join(format!("cli_once_{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&tmp);
    std::fs::create_dir_all(&tmp).unwrap();
    for (name, sets) in [
        ("compliant_sphere", vec!["time.t_end=0.01"]),
        ("membrane_dz", vec!["time.t_end=0.01", "bubble.panels=16"]),
    ] {
        let path = root().join(format!("scenes/{name}.toml"));
        let sets: Vec<String> = sets.into_iter().map(String::from).collect();
        let once = [1, 1, 1, 1, 0, 0];
        assert_eq!(
            made_by("check", || check(&path, &sets)),
            once,
            "{name}: check"
        );
        let fmus = tmp.join(format!("{name}_fmus"));
        std::fs::create_dir_all(&fmus).unwrap();
        // pack: the SSP's start values come from an in-process instance of the plan's configs
        let packed = made_by("pack", || pack(&path, &sets, &fmus, Default::default()));
        assert_eq!(packed[..4], once[..4], "{name}: pack");
        let out = tmp.join(format!("{name}_fmu"));
        let through_fmus = made_by("run", || run(&path, &sets, options(out, false)));
        assert_eq!(through_fmus[..4], once[..4], "{name}: run through the FMUs");
        let out = tmp.join(format!("{name}_in_process"));
        let in_process = made_by("run --in-process", || run(&path, &sets, options(out, true)));
        assert_eq!(in_process, [1, 1, 1, 1, 1, 1], "{name}: run --in-process");
    }
    std::fs::remove_dir_all(&tmp).unwrap();
}
