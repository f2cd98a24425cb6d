//! FMI 3.0 FMUs through the master (docs/FMI_HOSTS.md, "FMI 3.0"): a run of FMI 3.0 FMUs, and of
//! an FMI 3.0 FMU coupled with an FMI 2.0 one, equals the FMI 2.0 run in every history column;
//! `pack --fmi-version 3` writes FMI 3.0 FMUs and says why there is no SSP.

mod common;
use common::*;
use std::path::Path;

/// The largest difference of two runs' histories, over every column, relative to the column's
/// largest magnitude (the same rows expected).
fn worst_difference(a: &Path, b: &Path) -> (f64, String) {
    let (ha, hb) = (History::of(a), History::of(b));
    assert_eq!(ha.header, hb.header, "the same columns");
    assert_eq!(ha.rows.len(), hb.rows.len(), "the same number of rows");
    let mut worst = (0.0, String::new());
    for (c, name) in ha.header.iter().enumerate() {
        let scale = ha
            .rows
            .iter()
            .map(|r| r[c].abs())
            .fold(0.0_f64, f64::max)
            .max(f64::MIN_POSITIVE);
        for (ra, rb) in ha.rows.iter().zip(&hb.rows) {
            let d = (ra[c] - rb[c]).abs() / scale;
            if d > worst.0 {
                worst = (d, name.clone());
            }
        }
    }
    worst
}

/// The `fmiVersion` of a packed FMU.
fn version_of(fmu: &Path) -> String {
    master::fmu::fmi_version_of(fmu).unwrap_or_else(|| panic!("{}: no fmiVersion", fmu.display()))
}

fn pack(scene: &str, version: &str, out: &Path) -> String {
    let o = cli("pack")
        .arg(scene)
        .args(&["--fmi-version", version])
        .out(out)
        .expect_exit(0);
    stderr(&o)
}

/// compliant_sphere through FMI 3.0 FMUs (array interface variables, the step Jacobian through
/// fmi3GetDirectionalDerivative, the default implicit coupling) equals the FMI 2.0 run to 1e-12
/// of every column.
#[test]
fn compliant_sphere_through_fmi3_fmus_equals_the_fmi2_run() {
    let tmp = tempfile::tempdir().unwrap();
    let (two, three) = (tmp.path().join("fmi2"), tmp.path().join("fmi3"));
    run("scenes/compliant_sphere.toml")
        .no_plots()
        .out(&two)
        .expect_exit(0);
    run("scenes/compliant_sphere.toml")
        .args(&["--fmi-version", "3"])
        .no_plots()
        .out(&three)
        .expect_exit(0);
    for id in ["bubble_fluid", "bubble_structure"] {
        assert_eq!(version_of(&three.join(format!("fmus/{id}.fmu"))), "3.0");
        assert_eq!(version_of(&two.join(format!("fmus/{id}.fmu"))), "2.0");
    }
    let (d, col) = worst_difference(&two, &three);
    assert!(
        d <= 1e-12,
        "column {col} differs by {d:.3e} of its largest value"
    );
    for key in [
        "collapse_time",
        "collapse_height",
        "steps",
        "mean_iterations_per_step",
    ] {
        assert_eq!(summary(&two)[key], summary(&three)[key], "{key}");
    }
}

/// Either side may be swapped for an FMU of the other version: an FMI 3.0 fluid with an FMI 2.0
/// structure, and the reverse, equal the FMI 2.0 run.
#[test]
fn a_mixed_fmi3_and_fmi2_pair_equals_the_fmi2_run() {
    let tmp = tempfile::tempdir().unwrap();
    let scene = "scenes/compliant_sphere.toml";
    let (p2, p3) = (tmp.path().join("p2"), tmp.path().join("p3"));
    pack(scene, "2", &p2);
    pack(scene, "3", &p3);
    let reference = tmp.path().join("ref");
    run(scene)
        .args(&["--fmus", p2.to_str().unwrap()])
        .no_plots()
        .out(&reference)
        .expect_exit(0);
    for (fluid, structure) in [(&p3, &p2), (&p2, &p3)] {
        let mixed = tmp.path().join(format!(
            "mixed_{}",
            version_of(&fluid.join("bubble_fluid.fmu"))
        ));
        std::fs::create_dir_all(&mixed).unwrap();
        for (from, id) in [(fluid, "bubble_fluid"), (structure, "bubble_structure")] {
            std::fs::copy(
                from.join(format!("{id}.fmu")),
                mixed.join(format!("{id}.fmu")),
            )
            .unwrap();
        }
        let out = mixed.join("out");
        run(scene)
            .args(&["--fmus", mixed.to_str().unwrap()])
            .no_plots()
            .out(&out)
            .expect_exit(0);
        let (d, col) = worst_difference(&reference, &out);
        assert!(
            d <= 1e-12,
            "{}: column {col} differs by {d:.3e}",
            mixed.display()
        );
    }
}

/// The membrane FMU through FMI 3.0 equals its FMI 2.0 run (a short run of membrane_dz).
#[test]
fn the_membrane_through_fmi3_equals_the_fmi2_run() {
    let tmp = tempfile::tempdir().unwrap();
    let (two, three) = (tmp.path().join("fmi2"), tmp.path().join("fmi3"));
    let base = run("scenes/membrane_dz.toml")
        .sets(&["structure.model=membrane", "time.max_steps=60"])
        .no_plots();
    base.clone().out(&two).expect_exit(0);
    base.args(&["--fmi-version", "3"])
        .out(&three)
        .expect_exit(0);
    assert_eq!(version_of(&three.join("fmus/bubble_membrane.fmu")), "3.0");
    let (d, col) = worst_difference(&two, &three);
    assert!(d <= 1e-12, "column {col} differs by {d:.3e}");
}

/// `pack --fmi-version 3`: FMI 3.0 FMUs with their binary under `binaries/x86_64-linux/`, and
/// no SSP, with the reason (an SSP 1.0 connector is a scalar).
#[test]
fn pack_fmi3_writes_fmi3_fmus_and_says_why_no_ssp() {
    let tmp = tempfile::tempdir().unwrap();
    let err = pack("scenes/compliant_sphere.toml", "3", tmp.path());
    assert!(err.contains("no SSP written for FMI 3.0 FMUs"), "{err}");
    assert!(!tmp.path().join("compliant_sphere.ssp").exists());
    let fmu = tmp.path().join("bubble_fluid.fmu");
    assert_eq!(version_of(&fmu), "3.0");
    let zip = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
    assert!(zip
        .file_names()
        .any(|n| n == "binaries/x86_64-linux/bubble_fluid.so"));
    exits_with(
        2,
        &[
            "pack",
            "scenes/rigid_wall.toml",
            "--fmi-version",
            "4",
            "--out",
            "x",
        ],
        &["the FMI version is 2 or 3"],
    );
}

/// Every coupling scheme drives FMI 3.0 FMUs as FMI 2.0 ones. FMI 3.0 has no input derivatives,
/// so a scheme that interpolates the fluid's input (serial_explicit: interpolation 1 by default)
/// holds it at the step's end value: the FMI 3.0 run equals the FMI 2.0 run with
/// `coupling.interpolation=0`, and says so in a warning.
#[test]
fn every_coupling_scheme_drives_fmi3_fmus_as_fmi2_ones() {
    let tmp = tempfile::tempdir().unwrap();
    for scheme in [
        "serial_explicit",
        "serial_explicit_fluid_first",
        "serial_implicit",
        "parallel_implicit",
    ] {
        let base = run("scenes/compliant_sphere.toml")
            .sets(&[&format!("coupling.scheme={scheme}"), "time.max_steps=150"])
            .no_plots();
        let (two, three) = (
            tmp.path().join(format!("{scheme}2")),
            tmp.path().join(format!("{scheme}3")),
        );
        base.clone()
            .set("coupling.interpolation=0")
            .out(&two)
            .expect_exit(0);
        base.args(&["--fmi-version", "3"])
            .out(&three)
            .expect_exit(0);
        let (d, col) = worst_difference(&two, &three);
        assert!(d <= 1e-12, "{scheme}: column {col} differs by {d:.3e}");
        let warned = summary(&three)["warnings"]
            .as_array()
            .unwrap()
            .iter()
            .any(|w| w.as_str().unwrap().contains("takes no input derivatives"));
        assert_eq!(warned, scheme.starts_with("serial_explicit"), "{scheme}");
    }
}

/// `couple` (any two FMUs by a pair file) with one side swapped for its FMI 3.0 build: the
/// two-mass benchmark with an FMI 3.0 `two_mass_a` and an FMI 2.0 `two_mass_b` equals the pair of
/// FMI 2.0 FMUs, under the explicit and an implicit scheme.
#[test]
fn couple_mixes_an_fmi3_and_an_fmi2_fmu() {
    use fmi2_slave::Model;
    let tmp = tempfile::tempdir().unwrap();
    let (v2, mixed) = (tmp.path().join("v2"), tmp.path().join("mixed"));
    fmi_host::pack_benchmarks(&v2);
    std::fs::create_dir_all(&mixed).unwrap();
    let lib = fmi_host::build_cdylib("two_mass_a_fmu").unwrap();
    let desc = benchmarks::two_mass::TwoMassA::describe(None).unwrap();
    let v3 = fmi2_slave::description::FmiVersion::V3;
    fmu_pack::write_fmu(
        &fmu_pack::FmuSpec {
            model_identifier: "two_mass_a",
            library: &lib,
            model_description_xml: &v3.model_description(&desc).unwrap(),
            platform: v3.linux_binaries(),
            resources: Vec::new(),
            documentation_html: fmu_pack::documentation_page("two_mass_a", "test"),
        },
        &mixed.join("two_mass_a.fmu"),
    )
    .unwrap();
    std::fs::copy(v2.join("two_mass_b.fmu"), mixed.join("two_mass_b.fmu")).unwrap();
    assert_eq!(version_of(&mixed.join("two_mass_a.fmu")), "3.0");
    for sets in [
        &["coupling.interpolation=0"][..],
        &[
            "coupling.scheme=serial_implicit",
            "coupling.acceleration=iqn_ils",
        ][..],
    ] {
        let outs: Vec<_> = [&v2, &mixed]
            .iter()
            .map(|dir| {
                let out = dir.join(format!("out{}", sets.len()));
                cli("couple")
                    .arg("scenes/pairs/two_mass.toml")
                    .args(&["--fmus", dir.to_str().unwrap()])
                    .sets(sets)
                    .out(&out)
                    .expect_exit(0);
                out
            })
            .collect();
        let (d, col) = worst_difference(&outs[0], &outs[1]);
        assert!(d <= 1e-12, "{sets:?}: column {col} differs by {d:.3e}");
    }
}
