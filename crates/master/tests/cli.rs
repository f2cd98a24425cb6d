//! End-to-end tests of `bubble-cosim`: bad scenes are refused with exit status 2 and nothing is
//! written; the FMU path and the in-process path give the same history to the last bit; the
//! golden modelDescription files match what the code generates.

mod common;
use common::{cli, cosim, root, run, stderr, summary, Cli, History};
use std::path::{Path, PathBuf};

fn tmp(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!("bcosim-{name}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&d);
    d
}

#[test]
fn bad_scenes_exit_2_and_write_nothing() {
    let cases: &[(&[&str], &str)] = &[
        (&["bubble.r0=1.5"], "bubble.r0"),
        (&["bubble.z0=0.2"], "bubble"),
        (&["fluid.rho=-1"], "fluid.rho"),
        (&["fluid.p_inf=0"], "fluid.p_inf"),
        (&["bubble.panels=0"], "bubble.panels"),
        (&["numerics.dt_max=-0.01"], "numerics.dt_max"),
        (&["bubble.colour=3"], "colour"),
        (&["bubble.r0=true"], "bubble.r0"),
        (&["gas.gamma=0"], "gas.gamma"),
        (&["coupling.scheme=magic"], "coupling.scheme"),
        (&["coupling.interpolation=2"], "coupling.interpolation"),
        (
            &["boundary.wall_panels=0", "boundary.wall_model=panels"],
            "boundary.wall_panels",
        ),
        (&["time.t_end=-1"], "time.t_end"),
        (&["fluid.model=magic"], "fluid.model"),
        (&["numerics.ode_tol=1"], "numerics.ode_tol"),
        (
            &[
                "coupling.scheme=parallel_implicit",
                "coupling.acceleration=iqn_jacobian",
            ],
            "coupling.acceleration",
        ),
    ];
    for (extra, key) in cases {
        let out = tmp("bad");
        let o = run("scenes/rigid_wall.toml")
            .in_process()
            .out(&out)
            .sets(extra)
            .output();
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
        assert!(
            err.contains(key),
            "{extra:?}: message should name {key}: {err}"
        );
        assert!(!out.exists(), "{extra:?}: nothing may be written");
    }
    // A scene file that does not exist, and one with a structure for a rigid boundary.
    let o = cosim(&["check", "scenes/no_such_scene.toml"]);
    assert_eq!(o.status.code(), Some(2));
    cli("check")
        .arg("scenes/membrane_dz.toml")
        .set("boundary.kind=rigid_wall")
        .expect_exit(2);
}

#[test]
fn check_prints_the_participants() {
    let o = cosim(&["check", "scenes/rigid_wall.toml"]);
    assert!(o.status.success());
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(s.contains("fluid"), "{s}");
    let o = cosim(&["check", "scenes/compliant_sphere.toml"]);
    let s = String::from_utf8_lossy(&o.stdout);
    assert!(s.contains("structure"), "{s}");
}

/// A short, coarse coupled case so the test stays fast: the membrane_dz wall, 12 bubble panels.
const COARSE: &[&str] = &[
    "--set",
    "bubble.panels=12",
    "--set",
    "time.t_end=0.2",
    "--no-plots",
];

#[test]
fn fmu_and_in_process_paths_agree_bit_for_bit() {
    for (scene, extra) in [
        ("scenes/membrane_dz.toml", &[][..]),
        (
            "scenes/membrane_dz.toml",
            &["--set", "structure.model=membrane"][..],
        ),
        ("scenes/rigid_wall.toml", &[][..]),
        // the spherical fluid model behind the same FMU (docs/SPHERICAL.md)
        (
            "scenes/compliant_sphere.toml",
            &["--set", "fluid.model=spherical"][..],
        ),
        // the headline preset: 30 sphere panels against the shell's 60 elements, node sets
        // that differ, which the master maps (no SSP can, so none is written)
        ("scenes/compliant_sphere.toml", &["--preset", "draft"][..]),
        (
            "scenes/membrane_dz.toml",
            &["--set", "boundary.patch_panels=13"][..],
        ),
        // the Jacobians through fmi2GetDirectionalDerivative and in-process alike
        (
            "scenes/membrane_dz.toml",
            &[
                "--set",
                "coupling.scheme=serial_implicit",
                "--set",
                "coupling.acceleration=iqn_jacobian",
            ][..],
        ),
    ] {
        let a = tmp("fmu");
        let b = tmp("local");
        run(scene).out(&a).args(COARSE).args(extra).expect_exit(0);
        run(scene)
            .in_process()
            .out(&b)
            .args(COARSE)
            .args(extra)
            .expect_exit(0);
        let ha = std::fs::read_to_string(a.join("history.csv")).unwrap();
        let hb = std::fs::read_to_string(b.join("history.csv")).unwrap();
        assert!(
            ha.lines().count() > 10,
            "a real run: {} rows",
            ha.lines().count()
        );
        assert_eq!(
            ha, hb,
            "{scene} {extra:?}: FMU and in-process histories differ"
        );
        for f in ["summary.json", "profiles.csv"] {
            assert!(a.join(f).exists(), "{f}");
        }
        assert!(a.join("fmus/bubble_fluid.fmu").exists());
    }
}

#[test]
fn golden_model_descriptions_match() {
    // BLESS=1 rewrites the golden files (after an intended change of an FMU's variables).
    let bless = std::env::var_os("BLESS").is_some();
    let dir = root().join("crates/master/tests/golden/modelDescription");
    let mut seen = 0;
    for case in [
        "rigid_wall",
        "compliant_sphere",
        "membrane_dz",
        "shima_composite",
    ] {
        let mut scenes = vec![(case.to_string(), Vec::<String>::new())];
        if case == "membrane_dz" {
            scenes.push((
                "membrane_dz".into(),
                vec!["structure.model=membrane".into()],
            ));
        }
        for (name, sets) in scenes {
            let plan = master::plan::Plan::load(&root().join(format!("scenes/{name}.toml")), &sets)
                .unwrap();
            for (id, xml) in master::pack::model_descriptions(&plan) {
                if !sets.is_empty() && id == "bubble_fluid" {
                    // the membrane variant's fluid: the FE variant's but for its GUID (another
                    // embedded scene); one golden file per FMU identifier and case
                    continue;
                }
                let path = dir.join(case).join(format!("{id}.xml"));
                if bless {
                    std::fs::create_dir_all(path.parent().unwrap()).unwrap();
                    std::fs::write(&path, &xml).unwrap();
                }
                let golden = std::fs::read_to_string(&path)
                    .unwrap_or_else(|_| panic!("{} missing: run with BLESS=1", path.display()));
                assert_eq!(
                    golden,
                    xml,
                    "{} differs from the generated file",
                    path.display()
                );
                seen += 1;
            }
        }
    }
    assert_eq!(seen, 8);
}

/// The GUID identifies an FMU: two FMUs of one identifier share it exactly when their
/// modelDescription.xml (but for the guid attribute) and their embedded scene are equal. Every
/// shipped scene, the membrane and spherical variants, and overrides that change only the
/// DefaultExperiment or only the embedded scene (a master table) give distinct GUIDs; the same
/// scene packed twice gives the same GUID.
#[test]
fn guids_differ_whenever_the_model_description_or_the_scene_differs() {
    let mut cases: Vec<(String, Vec<String>)> = std::fs::read_dir(root().join("scenes"))
        .unwrap()
        .filter_map(|e| {
            let p = e.unwrap().path();
            (p.extension()? == "toml").then(|| {
                (
                    p.file_stem().unwrap().to_string_lossy().into_owned(),
                    vec![],
                )
            })
        })
        .collect();
    cases.sort();
    let with = |name: &str, set: &str| (name.to_string(), vec![set.to_string()]);
    cases.extend([
        with("membrane_dz", "structure.model=membrane"),
        with("compliant_sphere", "fluid.model=spherical"),
        // DefaultExperiment only (stopTime)
        with("rigid_wall", "time.t_end=1.0"),
        // the embedded scene only: a table the models do not read
        with("rigid_wall", "output.profile_times=[0.5]"),
        with("compliant_sphere", "coupling.scheme=parallel_explicit"),
    ]);
    // (identifier, GUID) -> (modelDescription without its GUID, embedded scene, case)
    let mut seen: std::collections::HashMap<(String, String), (String, String, String)> =
        Default::default();
    let mut n = 0;
    for (name, sets) in &cases {
        let plan =
            master::plan::Plan::load(&root().join(format!("scenes/{name}.toml")), sets).unwrap();
        let sc = &plan.scene;
        for p in master::pack::plan(&plan) {
            let g = p.description.guid();
            let xml = fmi2_slave::description::to_xml(&p.description).replace(&g, "");
            let what = (xml, sc.to_toml_string(), format!("{name} {sets:?}"));
            let again = master::pack::plan(&plan);
            let twin = again
                .iter()
                .find(|q| q.model_identifier == p.model_identifier)
                .unwrap();
            assert_eq!(twin.description.guid(), g, "{}: not deterministic", what.2);
            let key = (p.model_identifier.clone(), g.clone());
            if let Some(other) = seen.insert(key, what.clone()) {
                if (&other.0, &other.1) == (&what.0, &what.1) {
                    continue; // the same FMU twice
                }
                panic!(
                    "{} of {} and of {} share the GUID {g}",
                    p.model_identifier, other.2, what.2
                );
            }
            n += 1;
        }
    }
    assert!(n >= 20, "{n} FMUs compared");
}

/// The SSD of a coupled scene binds, as the fluid component's inline parameter set, exactly the
/// values the master sets through the packed FMUs in Initialization Mode, bit for bit (the
/// structure FMU's m_if, computed at pack time by the same code linked in-process).
#[test]
fn the_ssp_binds_the_values_the_master_sets_through_the_fmus() {
    let plan = master::plan::Plan::load(
        &root().join("scenes/membrane_dz.toml"),
        &["bubble.panels=16".to_string()],
    )
    .unwrap();
    let sc = &plan.scene;
    let dir = tmp("ssp_bindings");
    std::fs::create_dir_all(&dir).unwrap();
    common::fmu_libs();
    master::pack::pack(&plan, &dir, Default::default()).unwrap();
    let ssp = std::fs::File::open(dir.join("membrane_dz.ssp")).unwrap();
    let mut z = zip::ZipArchive::new(ssp).unwrap();
    let mut ssd = String::new();
    std::io::Read::read_to_string(&mut z.by_name("SystemStructure.ssd").unwrap(), &mut ssd)
        .unwrap();
    // (name, value) of every ssv:Parameter, in order
    let bound: Vec<(String, f64)> = ssd
        .split("<ssv:Parameter name=\"")
        .skip(1)
        .map(|p| {
            let name = p.split('"').next().unwrap().to_string();
            let v = p
                .split("value=\"")
                .nth(1)
                .unwrap()
                .split('"')
                .next()
                .unwrap();
            (name, v.parse().unwrap())
        })
        .collect();
    let sys = master::system::build(&plan, &master::system::Backend::Fmu(dir.clone())).unwrap();
    let d = plan.descriptions();
    let set = master::init_values::recorded(sys, &d, sc.time.t_end).unwrap();
    assert_eq!(set[0].len(), 21);
    assert!(set[1].is_empty());
    assert_eq!(bound.len(), set[0].len());
    for ((a, x), (b, y)) in bound.iter().zip(&set[0]) {
        assert_eq!(a, b);
        assert_eq!(
            x.to_bits(),
            y.to_bits(),
            "{a}: bound {x}, the master sets {y}"
        );
    }
    assert!(ssd.contains(r#"<ssv:ParameterSet version="1.0" name="bubble_fluid initialization">"#));
    assert!(ssd.contains(r#"<ssd:DefaultExperiment startTime="0.0" stopTime="1.5"/>"#));
}

#[test]
fn serial_implicit_converges_and_agrees_with_explicit_at_high_mass() {
    // Coarse membrane_dz: the implicit scheme converges every step, and its history stays within
    // the step error of the explicit one.
    let a = tmp("impl");
    let b = tmp("expl");
    let coarse = |out: &Path| {
        run("scenes/membrane_dz.toml")
            .in_process()
            .out(out)
            .args(COARSE)
    };
    coarse(&a)
        .sets(&[
            "coupling.scheme=serial_implicit",
            "coupling.acceleration=aitken",
            "coupling.tolerance=1e-8",
        ])
        .expect_exit(0);
    coarse(&b).expect_exit(0);
    let (implicit, explicit) = (History::of(&a), History::of(&b));
    let hi = &implicit.rows;
    let (it, res, zn) = (
        implicit.col("iterations"),
        implicit.col("residual"),
        implicit.col("z_north"),
    );
    for row in &hi[1..] {
        assert!(row[res] <= 1e-8, "residual {} at t = {}", row[res], row[0]);
        assert!(row[it] >= 1.0);
    }
    assert!(
        hi[1..].iter().any(|r| r[it] > 1.0),
        "the interface really iterates"
    );
    let (li, le) = (implicit.last(), explicit.last());
    assert!(
        (li[0] - le[0]).abs() < 1e-12,
        "same steps: {} vs {}",
        li[0],
        le[0]
    );
    assert!(
        (li[zn] - le[zn]).abs() < 1e-3,
        "z_north {} vs {}",
        li[zn],
        le[zn]
    );
}

#[test]
fn rollback_is_exact_on_both_fmus() {
    let dir = tmp("rollback");
    let plan = master::plan::Plan::load(
        &root().join("scenes/membrane_dz.toml"),
        &["bubble.panels=12".into()],
    )
    .unwrap();
    common::fmu_libs();
    master::pack::pack(&plan, &dir, Default::default()).unwrap();
    let mut sys = master::system::build(&plan, &master::system::Backend::Fmu(dir.clone())).unwrap();
    master::coupling::initialise(&mut sys, 1.0).unwrap();
    let h = 1e-3;
    let fluid_out = sys.fluid_diag_vr.clone();
    let s = sys.structure.as_mut().unwrap();
    let (svn, sp) = (s.vn_vr.clone(), s.p_vr.clone());
    let p = vec![1.3; sp.len()];
    // structure: save, step, read; restore, step again, read: identical bits.
    let st = s.participant.save_state().unwrap();
    s.participant.set_real(&sp, &p).unwrap();
    s.participant.do_step(0.0, h).unwrap();
    let mut a = vec![0.0; svn.len()];
    s.participant.get_real(&svn, &mut a).unwrap();
    s.participant.restore_state(st).unwrap();
    s.participant.set_real(&sp, &p).unwrap();
    s.participant.do_step(0.0, h).unwrap();
    let mut b = vec![0.0; svn.len()];
    s.participant.get_real(&svn, &mut b).unwrap();
    assert!(a.iter().any(|x| *x != 0.0));
    assert_eq!(
        a.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        b.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
    // fluid likewise
    let fs = sys.fluid.save_state().unwrap();
    sys.fluid.do_step(0.0, h).unwrap();
    let mut fa = vec![0.0; fluid_out.len()];
    sys.fluid.get_real(&fluid_out, &mut fa).unwrap();
    sys.fluid.restore_state(fs).unwrap();
    sys.fluid.do_step(0.0, h).unwrap();
    let mut fb = vec![0.0; fluid_out.len()];
    sys.fluid.get_real(&fluid_out, &mut fb).unwrap();
    assert_eq!(
        fa.iter().map(|x| x.to_bits()).collect::<Vec<_>>(),
        fb.iter().map(|x| x.to_bits()).collect::<Vec<_>>()
    );
}

#[test]
fn non_matching_interface_meshes_are_mapped() {
    // 60 fluid panels on the sphere against 40 meridional elements: the maps interpolate in arc
    // length; the run must stay as close to the matching-mesh run as the mesh difference allows.
    let last_row = |extra: &[&str]| -> Vec<f64> {
        let out = tmp("nonmatch");
        run("scenes/compliant_sphere.toml")
            .in_process()
            .no_plots()
            .out(&out)
            .sets(&["bubble.panels=12", "time.t_end=0.1"])
            .args(extra)
            .expect_exit(0);
        History::of(&out).last().to_vec()
    };
    let matching = last_row(&[]);
    let coarse = last_row(&["--set", "structure.fe.meridional_elements=40"]);
    // columns 2, 3: z_north, z_south
    for k in [2, 3] {
        assert!(
            (matching[k] - coarse[k]).abs() < 1e-3,
            "column {k}: {} vs {}",
            matching[k],
            coarse[k]
        );
    }
}

#[test]
fn an_unstable_explicit_run_stops_with_the_instability_message() {
    // M* = 92 is below the explicit scheme's limit here: the energy check stops the run early,
    // with exit status 3, the message, the partial history and no NaN. At M* = 5 the explicit
    // run blows up within two steps into a spurious "poles met" unless the check comes first.
    for m in ["92", "5"] {
        let out = tmp(&format!("unstable-{m}"));
        let o = serial_explicit_at(m, &out).output();
        check_unstable(&o, &out);
    }
}

/// compliant_sphere, 20 panels, coupled serial-explicit at `structure.fe.mass_ratio` = `mass_ratio`,
/// in-process, into `out`.
fn serial_explicit_at(mass_ratio: &str, out: &Path) -> Cli {
    run("scenes/compliant_sphere.toml")
        .in_process()
        .no_plots()
        .out(out)
        .sets(&[
            &format!("structure.fe.mass_ratio={mass_ratio}"),
            "bubble.panels=20",
            "coupling.scheme=serial_explicit",
        ])
}

/// The energy check is on by default: the unstable run above stops (exit 3). Switched off
/// (`coupling.energy_check = false`, the report's scheme as the report ran it), the same run goes
/// on past the time the check would have stopped it, and its summary says when that was.
#[test]
fn the_energy_check_is_on_by_default_and_switching_it_off_is_reported() {
    assert!(scene::Coupling::default().energy_check);
    let explicit = |name: &str, extra: &[&str]| {
        let out = tmp(name);
        let o = serial_explicit_at("92", &out).args(extra).output();
        (o, summary(&out))
    };
    let (checked, on) = explicit("energy-check-on", &[]);
    assert_eq!(checked.status.code(), Some(3));
    let (unchecked, off) = explicit(
        "energy-check-off",
        &["--set", "coupling.energy_check=false"],
    );
    let err = String::from_utf8_lossy(&unchecked.stderr);
    assert!(!err.contains("coupling instability"), "{err}");
    let warnings = off["warnings"].to_string();
    let said = "coupling.energy_check = false: the interface energy check would have stopped this run at t = ";
    assert!(warnings.contains(said), "{warnings}");
    assert!(!on["warnings"].to_string().contains("energy_check"));
    // it went on past the stop: the stop time named is the checked run's end, and later steps exist
    let t_stop = on["t_end"].as_f64().unwrap();
    assert!(
        warnings.contains(&format!("at t = {t_stop} ")),
        "{t_stop}: {warnings}"
    );
    assert!(off["steps"].as_u64().unwrap() > on["steps"].as_u64().unwrap());
}

fn check_unstable(o: &std::process::Output, out: &Path) {
    {
        let err = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(3), "{err}");
        assert!(err.contains("coupling instability"), "{err}");
        let h = std::fs::read_to_string(out.join("history.csv")).unwrap();
        assert!(h.lines().count() >= 3, "the partial history is kept");
        assert!(
            !h.contains("NaN") && !h.contains("inf"),
            "no NaN in the history"
        );
        let s = std::fs::read_to_string(out.join("summary.json")).unwrap();
        assert!(
            s.contains("coupling instability") && !s.contains("NaN"),
            "{s}"
        );
        assert!(s.contains("\"poles_met\": false"), "{s}");
    }
}

#[test]
fn iqn_ils_converges_in_fewer_iterations_than_aitken() {
    let mean_iterations = |acc: &str| -> f64 {
        let out = tmp(&format!("acc-{acc}"));
        run("scenes/compliant_sphere.toml")
            .in_process()
            .no_plots()
            .out(&out)
            .sets(&[
                "bubble.panels=12",
                "time.t_end=0.2",
                "coupling.scheme=serial_implicit",
                &format!("coupling.acceleration={acc}"),
                "coupling.tolerance=1e-7",
            ])
            .expect_exit(0);
        summary(&out)["mean_iterations_per_step"].as_f64().unwrap()
    };
    let (aitken, iqn) = (mean_iterations("aitken"), mean_iterations("iqn_ils"));
    assert!(aitken > 1.0 && iqn > 1.0);
    assert!(
        iqn < aitken,
        "IQN-ILS {iqn} vs Aitken {aitken} iterations per step"
    );
}

/// A bad pair file (unknown key, bad value, bad override) exits 2 with the file and the key
/// named, before any FMU is loaded.
#[test]
fn bad_pair_files_exit_2() {
    let cases: &[(&[&str], &str)] = &[
        (&["coupling.colour=3"], "colour"),
        (&["time.dt=-1"], "time.dt"),
        (&["coupling.interpolation=3"], "interpolation"),
        (
            &[
                "coupling.acceleration=aitken",
                "coupling.scheme=parallel_explicit",
            ],
            "acceleration",
        ),
        (&["a.inputs"], "KEY=VALUE"),
    ];
    for (extra, needle) in cases {
        let out = tmp("badpair");
        let o = cli("couple")
            .arg("scenes/pairs/two_mass.toml")
            .out(&out)
            .sets(extra)
            .output();
        let err = stderr(&o);
        assert_eq!(o.status.code(), Some(2), "{extra:?}: {err}");
        assert!(err.contains(needle), "{extra:?}: {err}");
        assert!(err.contains("two_mass.toml"), "{extra:?}: {err}");
        assert!(!out.exists(), "{extra:?} wrote output");
    }
}

/// A reader that closes the pipe early (`bubble-cosim sweep --plan | head`) is no panic.
#[test]
fn a_closed_stdout_is_not_a_panic() {
    use std::process::Stdio;
    let mut child = common::cosim_command()
        .current_dir(common::root())
        .args(["sweep", "studies/accuracy/rayleigh.sweep.toml", "--plan"])
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    drop(child.stdout.take()); // the reader is gone before the plan is printed
    let out = child.wait_with_output().unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(!err.contains("panicked"), "{err}");
    assert!(out.status.success(), "{:?} {err}", out.status);
}

/// Every preset loads and validates on every shipped scene (the numerics' rules included), and
/// says what it set.
#[test]
fn every_preset_validates_on_every_scene() {
    let scenes: Vec<_> = std::fs::read_dir(common::root().join("scenes"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    assert!(scenes.len() >= 10);
    for scene in &scenes {
        for preset in ["draft", "standard", "fine"] {
            let s = scene.to_str().unwrap();
            cli("check").args(&[s, "--preset", preset]).expect_exit(0);
        }
    }
    let r = common::cosim(&["check", "scenes/rigid_wall.toml", "--preset", "rough"]);
    assert_eq!(r.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&r.stderr).contains("numerics.preset"));
}

/// The `<Outputs>` of a modelDescription as (output name, the names of the inputs it depends on),
/// read as a loop-aware host reads `<ModelStructure>` (FMI 2.0 section 2.2.8): an `<Unknown>`
/// without a `dependencies` attribute depends on every input.
fn output_dependencies(xml: &str) -> Vec<(String, Vec<String>)> {
    let attr = |tag: &str, name: &str| -> Option<String> {
        let key = format!(" {name}=\"");
        let at = tag.find(&key)? + key.len();
        Some(tag[at..at + tag[at..].find('"')?].to_owned())
    };
    // ScalarVariables in order: index k (1-based) is the k-th.
    let vars: Vec<(String, String)> = xml
        .split("<ScalarVariable ")
        .skip(1)
        .map(|t| {
            let t = &t[..t.find('>').unwrap()];
            let t = format!(" {t}");
            (attr(&t, "name").unwrap(), attr(&t, "causality").unwrap())
        })
        .collect();
    let inputs: Vec<String> = vars
        .iter()
        .filter(|v| v.1 == "input")
        .map(|v| v.0.clone())
        .collect();
    let ms = &xml[xml.find("<ModelStructure>").unwrap()..];
    let Some(start) = ms.find("<Outputs>") else {
        return Vec::new();
    };
    let outs = &ms[start..ms.find("</Outputs>").unwrap()];
    outs.split("<Unknown ")
        .skip(1)
        .map(|t| {
            let t = format!(" {}", &t[..t.find("/>").unwrap()]);
            let index: usize = attr(&t, "index").unwrap().parse().unwrap();
            let deps = match attr(&t, "dependencies") {
                None => inputs.clone(),
                Some(d) => d
                    .split_whitespace()
                    .map(|k| vars[k.parse::<usize>().unwrap() - 1].0.clone())
                    .filter(|n| inputs.contains(n))
                    .collect(),
            };
            (vars[index - 1].0.clone(), deps)
        })
        .collect()
}

/// A coupled scene whose fluid and structure exchange on different node sets (here the draft
/// preset: 31 fluid nodes, 61 shell nodes) packs its two FMUs and, instead of the SSP an SSP
/// connection cannot express, a warning that names both counts and the key that would match
/// them; exit 0. (`run` through these FMUs is in `fmu_and_in_process_paths_agree_bit_for_bit`.)
#[test]
fn pack_of_different_interface_grids_writes_the_fmus_and_says_why_no_ssp() {
    let out = tmp("pack-draft");
    let o = cli("pack")
        .args(&["scenes/compliant_sphere.toml", "--preset", "draft"])
        .out(&out)
        .expect_exit(0);
    let err = stderr(&o);
    assert!(out.join("bubble_fluid.fmu").is_file());
    assert!(out.join("bubble_structure.fmu").is_file());
    assert!(!out.join("compliant_sphere.ssp").exists());
    assert!(
        err.contains("no SSP written")
            && err.contains("31 interface nodes")
            && err.contains("structure on 61")
            && err.contains("boundary.sphere_panels"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(&out);
}

/// FMI 2.0 Co-Simulation: an output's dependency on an input means a dependency at the same
/// communication point, and setting inputs changes no output of these FMUs until the next step.
/// Read as a loop-aware host reads it, no packed FMU of any scene declares one, so the two FMUs
/// of a coupled scene form no algebraic loop (no cycle fluid p <- vn <- structure vn <- p).
#[test]
fn packed_model_descriptions_declare_no_feedthrough() {
    let mut scenes: Vec<PathBuf> = std::fs::read_dir(root().join("scenes"))
        .unwrap()
        .map(|e| e.unwrap().path())
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .collect();
    scenes.sort();
    let mut coupled = 0;
    for path in scenes {
        let out = tmp(&format!(
            "pack-{}",
            path.file_stem().unwrap().to_string_lossy()
        ));
        cli("pack")
            .arg(path.to_str().unwrap())
            .out(&out)
            .expect_exit(0);
        let mut fmus = 0;
        for e in std::fs::read_dir(&out).unwrap() {
            let fmu = e.unwrap().path();
            if fmu.extension().is_none_or(|x| x != "fmu") {
                continue;
            }
            let mut z = zip::ZipArchive::new(std::fs::File::open(&fmu).unwrap()).unwrap();
            let mut xml = String::new();
            std::io::Read::read_to_string(
                &mut z.by_name("modelDescription.xml").unwrap(),
                &mut xml,
            )
            .unwrap();
            let deps = output_dependencies(&xml);
            assert!(!deps.is_empty(), "{}: outputs", fmu.display());
            for (output, on) in deps {
                assert!(
                    on.is_empty(),
                    "{}: output {output} is declared dependent on the inputs {on:?}",
                    fmu.display()
                );
            }
            fmus += 1;
        }
        coupled += usize::from(fmus > 1);
        let _ = std::fs::remove_dir_all(&out);
    }
    assert!(coupled >= 3, "{coupled} coupled scenes");
}

/// iqn_jacobian couples with the participants' step Jacobians, which the FMUs answer only with
/// their parameter `step_jacobian` set (the master sets it; without it fmi2GetDirectionalDerivative
/// is the communication point's, zero). The iterations and the history are those recorded with
/// the master before the switch existed (same coarse cases; total iterations exactly, the last
/// row's z_north, z_south and volume to 1e-10: history.csv's 13 digits, and CPUs of other SIMD
/// levels differ by up to 1e-12, docs/VALIDATION.md section 5).
#[test]
fn iqn_jacobian_is_unchanged_by_the_step_jacobian_switch() {
    type Case<'a> = (&'a str, &'a [&'a str], bool, u32, [f64; 3]);
    let cases: [Case<'_>; 4] = [
        (
            "scenes/membrane_dz.toml",
            &["time.t_end=0.2"],
            false,
            95,
            [2.480057870002e0, 5.201980366880e-1, 3.872062274756e0],
        ),
        (
            "scenes/membrane_dz.toml",
            &["time.t_end=0.2"],
            true,
            95,
            [2.480057870002e0, 5.201980366880e-1, 3.872062274756e0],
        ),
        (
            "scenes/membrane_dz.toml",
            &["time.t_end=0.2", "structure.model=membrane"],
            true,
            89,
            [2.480078825684e0, 5.201196179835e-1, 3.872612803840e0],
        ),
        (
            "scenes/compliant_sphere.toml",
            &["time.t_end=0.3"],
            true,
            233,
            [2.305250113228e0, 7.262320387865e-1, 2.089763664421e0],
        ),
    ];
    for (k, (scene, extra, in_process, iterations, last)) in cases.into_iter().enumerate() {
        let out = tmp(&format!("iqnj{k}"));
        run(scene)
            .out(&out)
            .no_plots()
            .in_process_if(in_process)
            .sets(&[
                "bubble.panels=12",
                "coupling.scheme=serial_implicit",
                "coupling.acceleration=iqn_jacobian",
                // the settings the counts were recorded at (the default is 1e-4 from the quadratic guess)
                "coupling.tolerance=1e-6",
                "coupling.extrapolation=0",
            ])
            .sets(extra)
            .expect_exit(0);
        let h = History::of(&out);
        let total: f64 = h.rows.iter().map(|r| r[h.col("iterations")]).sum();
        assert_eq!(total as u32, iterations, "{scene} {extra:?}: iterations");
        let end = h.last();
        for (name, want) in ["z_north", "z_south", "volume"].into_iter().zip(last) {
            let got = end[h.col(name)];
            assert!(
                (got - want).abs() <= 1e-10 * want.abs(),
                "{scene} {extra:?}: {name} {got} against {want}"
            );
        }
        let _ = std::fs::remove_dir_all(&out);
    }
}

/// A directional derivative that the fluid FMU does not provide for one step (a step of several
/// fluid steps under an error-controlled pair, or the step that ended the run) is the implicit
/// coupling's to handle: that step iterates on secants, and the FMU's reason is not printed as
/// an error. Measured before, at the draft preset through the FMUs: 2 `ERROR [fluid]
/// fmi2GetDirectionalDerivative` lines with Heun (the collapse step), 30 with Bogacki-Shampine.
#[test]
fn a_step_jacobian_the_fluid_fmu_refuses_prints_no_error() {
    for extra in [
        &[][..],
        &["--set", "numerics.integrator=bogacki_shampine"][..],
    ] {
        let out = tmp("refused-jacobian");
        let o = run("scenes/compliant_sphere.toml")
            .args(&["--preset", "draft", "--no-plots"])
            .args(extra)
            .out(&out)
            .expect_exit(0);
        let err = stderr(&o);
        assert!(!err.contains("ERROR"), "{extra:?}: {err}");
        let summary = std::fs::read_to_string(out.join("summary.json")).unwrap();
        assert!(summary.contains("the poles met"), "{summary}");
        let _ = std::fs::remove_dir_all(&out);
    }
}
