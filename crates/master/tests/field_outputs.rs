//! The field outputs of a run (docs/OUTPUTS.md) end to end: through the FMUs and in-process the
//! same interface_loads.csv, element_stress.csv, frames.csv and VTK files, byte for byte; the
//! summary's jet and impulse keys; `bubble-cosim animate` redraws the GIF from frames.csv and
//! refuses a folder without one.

mod common;
use common::{cosim, fresh_dir};
use std::path::{Path, PathBuf};

/// A short, coarse coupled case: membrane_dz (FE), 12 bubble panels, 0.2 time units.
const COARSE: &[&str] = &[
    "--set",
    "bubble.panels=12",
    "--set",
    "time.t_end=0.2",
    "--set",
    "output.profile_times=[0.1]",
    "--set",
    "output.animation=true",
    "--vtk",
    "--no-plots",
];

fn run(out: &Path, extra: &[&str]) {
    let mut args = vec![
        "run",
        "scenes/membrane_dz.toml",
        "--out",
        out.to_str().unwrap(),
    ];
    args.extend_from_slice(COARSE);
    args.extend_from_slice(extra);
    let o = cosim(&args);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

fn files(dir: &Path) -> Vec<PathBuf> {
    let mut v: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    v.sort();
    v
}

#[test]
fn fmu_and_in_process_runs_write_the_same_field_outputs() {
    let base = fresh_dir("fields", "same");
    let (a, b) = (base.join("fmu"), base.join("local"));
    run(&a, &[]);
    run(&b, &["--in-process"]);
    for f in [
        "interface_loads.csv",
        "element_stress.csv",
        "frames.csv",
        "history.csv",
    ] {
        let (x, y) = (
            std::fs::read(a.join(f)).unwrap(),
            std::fs::read(b.join(f)).unwrap(),
        );
        assert!(x == y, "{f} differs between the FMU and the in-process run");
    }
    let names = |d: &Path| -> Vec<String> {
        files(d)
            .iter()
            .map(|p| p.file_name().unwrap().to_string_lossy().into_owned())
            .collect()
    };
    let (va, vb) = (a.join("vtk"), b.join("vtk"));
    assert_eq!(names(&va), names(&vb));
    // start, the profile time, the end: three frames of each series
    for series in ["bubble", "wetted", "structure"] {
        let pvd = std::fs::read_to_string(va.join(format!("{series}.pvd"))).unwrap();
        assert_eq!(pvd.matches("<DataSet").count(), 3, "{series}.pvd");
    }
    for p in files(&va) {
        let q = vb.join(p.file_name().unwrap());
        assert!(
            std::fs::read(&p).unwrap() == std::fs::read(&q).unwrap(),
            "{}",
            p.display()
        );
    }
    // one row per fluid interface node (membrane_dz: 20 patch panels)
    let loads = std::fs::read_to_string(a.join("interface_loads.csv")).unwrap();
    assert_eq!(loads.lines().count(), 1 + 21);
    // the summary's new keys: no collapse in 0.2, so no jet speed or impact
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(a.join("summary.json")).unwrap()).unwrap();
    assert!(s["jet_speed"].is_null() && s["impact_time"].is_null());
    // a collapse from rest: no impulse at the start; it builds up (here, over this soft wall,
    // pointing up, away from it) and stays within its recorded extremes
    let k = |key: &str| s[key].as_f64().unwrap();
    assert_eq!(k("t_kelvin_impulse_z_min"), 0.0);
    assert_eq!(k("kelvin_impulse_z_min"), 0.0);
    assert!(k("kelvin_impulse_z") > 0.0);
    assert!(k("kelvin_impulse_z_max") >= k("kelvin_impulse_z"));
}

#[test]
fn animate_redraws_the_gif_and_refuses_a_folder_without_frames() {
    let base = fresh_dir("fields", "animate");
    let out = base.join("run");
    run(&out, &["--in-process"]);
    let gif = out.join("animation.gif");
    std::fs::remove_file(&gif).unwrap();
    let o = cosim(&["animate", out.to_str().unwrap()]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stdout).contains("scaled by"));
    assert_eq!(&std::fs::read(&gif).unwrap()[..6], b"GIF89a");
    let o = cosim(&["animate", base.to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("output.animation = true"));
}
