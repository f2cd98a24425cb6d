//! The scene files in `scenes/`, round trips, overrides, rejected scenes, defaults.

use std::path::PathBuf;

use scene::{Boundary, Fe, Gas, Scene, SceneError, Start, StructureModel};

fn scenes_dir() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("../../scenes")
}

fn scene_files() -> Vec<PathBuf> {
    let mut files: Vec<PathBuf> = std::fs::read_dir(scenes_dir())
        .expect("scenes/ exists")
        .map(|e| e.expect("readable entry").path())
        .filter(|p| p.extension().is_some_and(|e| e == "toml"))
        .collect();
    files.sort();
    files
}

/// The numerics' rules, as the master applies them (`master::plan::configure`): each adapter's
/// configuration converts the scene and maps its parameter fields to key paths.
fn rules(s: &Scene) -> Result<(), scene::Violation> {
    fluid::fmu::FluidConfig::new(s)?;
    structure_rules(s)
}

/// The structure's configuration of the kind the scene names (nothing without a structure).
fn structure_rules(s: &Scene) -> Result<(), scene::Violation> {
    use structure::fmu::{FeKind, MembraneKind, StructureConfig};
    match s.structure.as_ref().map(|st| st.model) {
        None => Ok(()),
        Some(scene::StructureModel::Fe) => StructureConfig::<FeKind>::new(s).map(drop),
        Some(scene::StructureModel::Membrane) => StructureConfig::<MembraneKind>::new(s).map(drop),
    }
}

fn load(name: &str) -> Scene {
    scene::load_checked(scenes_dir().join(format!("{name}.toml")), &[], &rules)
        .unwrap_or_else(|e| panic!("{e}"))
}

const MINIMAL: &str = r#"
[case]
name = "minimal"

[fluid]
rho = 1.0
p_inf = 1.0

[bubble]
r0 = 0.4
z0 = 1.5
r_max = 1.0
start = "energy"

[gas]
model = "polytropic"
p_g0 = 1.5
gamma = 1.25

[boundary]
kind = "rigid_wall"
"#;

/// A scene with a compliant patch and both structure models (the membrane_dz shape, small).
const PATCH: &str = r#"
[case]
name = "patch"
[fluid]
rho = 1.0
p_inf = 1.0
[bubble]
r0 = 1.0
z0 = 1.5
r_max = 1.0
start = "rest"
[gas]
model = "vapour"
p_v = 0.0
[boundary]
kind = "compliant_patch"
patch_radius = 2.5
[structure]
model = "fe"
[structure.fe]
mesh = "layered_wall"
radial_elements = 20
edge = "vertical_fixed"
[[structure.fe.layers]]
thickness = 0.03125
elements = 1
material = "membrane"
[[structure.fe.layers]]
thickness = 0.25
elements = 2
material = "backing"
[structure.materials.membrane]
density = 64.0
youngs_modulus = 100.0
poisson_ratio = 0.0
[structure.materials.backing]
density = 0.01
youngs_modulus = 0.5
poisson_ratio = 0.0
[structure.membrane]
mass_per_area = 2.0
stiffness_per_area = 2.0
"#;

fn err(text: &str, overrides: &[&str]) -> SceneError {
    let o: Vec<String> = overrides.iter().map(|s| s.to_string()).collect();
    match scene::from_str_checked(text, "test.toml", &o, &rules) {
        Ok(s) => panic!("expected an error, got {s:?}"),
        Err(e) => e,
    }
}

#[test]
fn every_scene_file_loads_round_trips_and_summarises() {
    let files = scene_files();
    let names: Vec<String> = files
        .iter()
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    for case in [
        "rayleigh",
        "vapour_growth",
        "free_field",
        "explosion_eps100",
        "rigid_wall",
        "rigid_sphere",
        "membrane_dz",
        "compliant_sphere",
        "sphere_gravity",
        "shima_composite",
    ] {
        assert!(
            names.iter().any(|n| n == case),
            "scenes/{case}.toml missing"
        );
    }
    for path in files {
        let text = std::fs::read_to_string(&path).unwrap();
        assert!(
            text.starts_with('#'),
            "{} must start with a comment saying what it reproduces",
            path.display()
        );
        let s = scene::load_checked(&path, &[], &rules).unwrap_or_else(|e| panic!("{e}"));
        assert_eq!(
            s.case.name,
            path.file_stem().unwrap().to_string_lossy(),
            "case.name matches the file name"
        );
        assert!(!s.case.description.is_empty());
        let again = scene::from_str(&s.to_toml_string(), "round trip")
            .unwrap_or_else(|e| panic!("{}: {e}\n{}", path.display(), s.to_toml_string()));
        assert_eq!(s, again, "{} round trip", path.display());
        let summary = s.summary();
        assert!(summary.contains(&s.case.name));
        assert!(summary.contains("panels"));
    }
}

#[test]
fn case_data_as_physics_md() {
    let s = load("compliant_sphere");
    assert_eq!(s.bubble.panels, 30);
    assert_eq!(s.boundary.panels(), 60);
    let st = s.structure.as_ref().unwrap();
    let Some(Fe::SphericalShell {
        meridional_elements,
        thickness_elements,
        material,
        ..
    }) = &st.fe
    else {
        panic!("shell")
    };
    assert_eq!((*meridional_elements, *thickness_elements), (60, 1));
    // density = M* rho_f r_max^3 / (R_s^3 - R_i^3) with M* = 226, R_s = 4, R_i = 3.925.
    let rho_s = s.material_density(material).unwrap();
    assert!((rho_s - 226.0 / (64.0 - 3.925f64.powi(3))).abs() < 1e-12);
    assert!((rho_s - 63.9697).abs() < 1e-3);
    let m = &st.materials[material];
    // Static preload P R^2 (1 - nu) / (2 E t) = 0.00747.
    let w = s.fluid.p_inf * 16.0 * (1.0 - m.poisson_ratio) / (2.0 * m.youngs_modulus * 0.075);
    assert!((w - 0.00747).abs() < 1e-5);
    assert!(s.summary().contains("60 x 1 elements"));

    let g = load("sphere_gravity");
    assert_eq!(g.froude(), Some(206.0));
    assert!((g.g() - 1.0 / 206.0).abs() < 1e-15);
    assert_eq!(g.structure, s.structure);
    assert_eq!(s.froude(), None);
    assert_eq!(s.g(), 0.0);

    let dz = load("membrane_dz");
    assert_eq!(dz.bubble.panels, 20);
    assert_eq!(dz.boundary.panels(), 20);
    let mem = dz.structure.as_ref().unwrap().membrane.as_ref().unwrap();
    assert_eq!(
        (mem.mass_per_area, mem.stiffness_per_area, mem.tension),
        (2.0, 2.0, 0.0)
    );
    let st = dz.structure.as_ref().unwrap();
    let Some(Fe::LayeredWall { layers, .. }) = &st.fe else {
        panic!("layered")
    };
    // rho_m t_m = M* = 2; E_b = K* t_b.
    let rho_m = st.materials[&layers[0].material].density.unwrap();
    assert_eq!(rho_m * layers[0].thickness, 2.0);
    assert_eq!(st.materials[&layers[1].material].youngs_modulus, 2.0 * 0.25);

    let shima = load("shima_composite");
    assert_eq!(shima.bubble.z0, 1.43);
    assert_eq!(shima.bubble.panels, 26);
    let st = shima.structure.as_ref().unwrap();
    let Some(Fe::LayeredWall {
        layers,
        radial_elements,
        ..
    }) = &st.fe
    else {
        panic!("layered")
    };
    assert_eq!(*radial_elements, 40);
    assert_eq!((layers[0].elements, layers[1].elements), (4, 8));
    assert_eq!(layers[0].thickness, 1.0);

    let r = load("rayleigh");
    assert_eq!(r.gas, Gas::Vapour { p_v: 0.0 });
    assert_eq!(r.bubble.start, Start::Rest);
    assert_eq!(r.pressure_scale(), 1.0);
}

#[test]
fn defaults_are_applied() {
    let s = scene::from_str(MINIMAL, "minimal").unwrap();
    assert_eq!(s.bubble.panels, 30);
    assert_eq!(
        s.boundary,
        Boundary::RigidWall {
            wall_model: scene::WallModel::Image,
            wall_radius: 100.0,
            wall_panels: 40
        }
    );
    assert_eq!(s.gravity, None);
    assert_eq!(s.structure, None);
    assert_eq!(s.numerics, scene::Numerics::default());
    assert_eq!(s.numerics.dphi_max, 0.01);
    assert_eq!(s.numerics.dt_max, 0.01);
    assert_eq!(s.numerics.integrator, scene::Integrator::Heun);
    assert_eq!(s.numerics.tolerance, 1e-4);
    assert_eq!(s.numerics.dt_min_ratio, 1e5);
    assert_eq!(s.numerics.dt_min(), 0.01 / 1e5);
    assert_eq!(s.numerics.tangential(), scene::Tangential::Central);
    assert_eq!(s.numerics.surface, scene::SurfaceKind::Linear);
    assert_eq!(s.numerics.smoothing_interval, 0);
    assert!(!s.numerics.remesh);
    assert_eq!(s.numerics.pressure, scene::Pressure::Difference);
    assert_eq!(s.numerics.threads, 0);
    assert_eq!(s.numerics.quadrature_tol, 1e-10);
    assert_eq!((s.time.t_end, s.time.max_steps), (3.0, 100_000));
    let c = &s.coupling;
    // accurate by default: Newton's iterations at 1e-4 from the quadratic guess
    assert_eq!(c.scheme, scene::Scheme::SerialImplicit);
    assert_eq!(c.acceleration_in_effect(), scene::Acceleration::IqnJacobian);
    assert_eq!(c.relaxation, 0.5);
    assert_eq!(c.tolerance_in_effect(), 1e-4);
    assert_eq!(c.measure, scene::Measure::Relative);
    assert_eq!((c.min_iterations, c.max_iterations), (1, 50));
    assert_eq!((c.reuse, c.filter, c.extrapolation_order()), (8, 1e-3, 2));
    assert_eq!(c.interpolation_order(), 0);
    // the report's scheme one key away, with its own defaults
    let report = scene::Coupling {
        scheme: scene::Scheme::SerialExplicit,
        ..Default::default()
    };
    assert_eq!(report.acceleration_in_effect(), scene::Acceleration::None);
    assert_eq!(
        (report.extrapolation_order(), report.interpolation_order()),
        (0, 1)
    );
    let ils = scene::Coupling {
        acceleration: Some(scene::Acceleration::IqnIls),
        ..Default::default()
    };
    assert_eq!(
        (ils.tolerance_in_effect(), ils.extrapolation_order()),
        (1e-6, 0)
    );
    assert_eq!(s.output, scene::Output::default());
    assert!(s.output.plots);
    assert_eq!(s.output.every, 1);
    assert!(s.output.profile_times.is_empty());
    assert_eq!(s.case.description, "");

    let p = scene::from_str(PATCH, "patch").unwrap();
    assert_eq!(p.boundary.panels(), 20);
    let st = p.structure.unwrap();
    assert_eq!(
        st.fe.as_ref().unwrap().integration(),
        scene::Integration::Full
    );
    assert_eq!(st.membrane.as_ref().unwrap().tension, 0.0);
    assert_eq!((st.newmark.beta(), st.newmark.gamma()), (0.25, 0.5));
    assert_eq!(st.newmark.rho_inf, None);
    // The generalised-alpha coefficients are the structure's alone (IntegratorParams): rho_inf = 1
    // is the trapezoidal rule, alpha_m = alpha_f = 0.5, beta = 1/4, gamma = 1/2.
    let ga = structure::IntegratorParams {
        scheme: structure::TimeScheme::GeneralizedAlpha { rho_inf: 1.0 },
        ..Default::default()
    };
    assert_eq!(ga.coefficients().unwrap(), (0.5, 0.5, 0.25, 0.5));

    // A [gravity] section without `enabled` means on.
    let s = scene::from_str(&format!("{MINIMAL}\n[gravity]\nfroude = 100\n"), "g").unwrap();
    assert_eq!(s.froude(), Some(100.0));
    let s = scene::from_str(
        &format!("{MINIMAL}\n[gravity]\nenabled = false\nfroude = 100\n"),
        "g",
    )
    .unwrap();
    assert_eq!(s.froude(), None);
}

#[test]
fn round_trip_of_a_scene_with_every_section() {
    let text = format!(
        "{PATCH}\n[structure.newmark]\nrho_inf = 0.8\n[gravity]\nfroude = 50.0\n[numerics]\ntangential = \"spline\"\n\
         smoothing_interval = 5\nremesh = true\npressure = \"dphidt_solve\"\n[coupling]\nscheme = \"serial_implicit\"\n\
         acceleration = \"iqn_ils\"\nextrapolation = 1\n[output]\nprofile_times = [0.5, 1.0]\nplots = false\nevery = 10\n"
    );
    let s = scene::from_str(&text, "all").unwrap();
    let out = s.to_toml_string();
    let again = scene::from_str(&out, "again").unwrap_or_else(|e| panic!("{e}\n{out}"));
    assert_eq!(s, again);
    // Defaults are written out: the text is the effective scene.
    assert!(out.contains("dt_min_ratio = 100000.0"), "{out}");
    assert!(out.contains("panels = 30"), "{out}");
    // And the written text is stable.
    assert_eq!(again.to_toml_string(), out);
}

#[test]
fn overrides_apply_to_nested_keys_with_toml_types() {
    let dz = scenes_dir().join("membrane_dz.toml");
    let set = |o: &[&str]| {
        let o: Vec<String> = o.iter().map(|s| s.to_string()).collect();
        scene::load_with_overrides(&dz, &o).unwrap_or_else(|e| panic!("{e}"))
    };
    let s = set(&[
        "structure.model=membrane",
        "bubble.z0=2.0",
        "bubble.panels=24",
        "numerics.remesh=true",
        "structure.fe.layers[1].thickness=0.5",
        "structure.materials.backing.youngs_modulus=1",
        "case.name=\"dz_sweep.2\"",
        "output.profile_times=[0.5, 1.0]",
        "coupling.scheme=parallel_explicit",
    ]);
    let st = s.structure.as_ref().unwrap();
    assert_eq!(st.model, StructureModel::Membrane);
    assert_eq!(s.bubble.z0, 2.0);
    assert_eq!(s.bubble.panels, 24);
    assert!(s.numerics.remesh);
    let Some(Fe::LayeredWall { layers, .. }) = &st.fe else {
        panic!()
    };
    assert_eq!(layers[1].thickness, 0.5);
    // An integer override into a float key.
    assert_eq!(st.materials["backing"].youngs_modulus, 1.0);
    assert_eq!(s.case.name, "dz_sweep.2");
    assert_eq!(s.output.profile_times, vec![0.5, 1.0]);
    assert_eq!(s.coupling.scheme, scene::Scheme::ParallelExplicit);
    assert!(s.summary().contains("membrane"));

    // A new section created by an override.
    let s = scene::from_str_with_overrides(MINIMAL, "m", &["gravity.froude=10".into()]).unwrap();
    assert_eq!(s.froude(), Some(10.0));
    // The last override wins.
    let s =
        scene::from_str_with_overrides(MINIMAL, "m", &["bubble.z0=2".into(), "bubble.z0=3".into()])
            .unwrap();
    assert_eq!(s.bubble.z0, 3.0);
    // Switching the boundary kind drops nothing silently: the old kind's keys are rejected.
    let wall = std::fs::read_to_string(scenes_dir().join("rigid_wall.toml")).unwrap();
    let e = err(&wall, &["boundary.kind=free_field"]);
    assert_eq!(e.key(), Some("boundary.wall_model"), "{e}");
    assert!(
        e.to_string()
            .contains("set by --set boundary.kind=free_field"),
        "{e}"
    );
}

#[test]
fn overrides_reject_unknown_and_malformed_paths() {
    let cases: &[(&str, &str)] = &[
        ("bubble.radius=2", "bubble.radius"),
        ("nonsense.key=1", "nonsense"),
        ("structure.fe.mesh=layered_wall", "structure"),
        ("numerics.dt_max.x=1", "numerics.dt_max"),
        ("output.profile_times[3]=1", "output.profile_times"),
        ("bubble.z0", "KEY=VALUE"),
        ("bubble..z0=1", "bubble..z0"),
        ("bubble.z0=-1", "bubble intersects the wall"),
        ("bubble.start=sideways", "bubble.start"),
        ("numerics.dt_max=0", "numerics.dt_max"),
    ];
    for (o, want) in cases {
        let e = err(MINIMAL, &[o]);
        let msg = e.to_string();
        assert!(msg.contains(want), "--set {o}: {msg}");
        assert_eq!(e.exit_code(), 2);
    }
    // A value set by --set is reported as such, without a (misleading) line.
    let e = err(MINIMAL, &["bubble.r0=1.5"]);
    assert_eq!(e.key(), Some("bubble.r0"));
    assert_eq!(e.line(), None);
    assert!(e.to_string().contains("set by --set bubble.r0=1.5"), "{e}");
}

/// Each bad scene: (what, the modified text, the key path the message must name, a phrase it must hold).
#[test]
fn bad_scenes_are_rejected_with_key_path_value_and_remedy() {
    let m = |from: &str, to: &str| {
        assert!(MINIMAL.contains(from), "{from}");
        MINIMAL.replacen(from, to, 1)
    };
    let p = |from: &str, to: &str| {
        assert!(PATCH.contains(from), "{from}");
        PATCH.replacen(from, to, 1)
    };
    let sphere = m(
        "kind = \"rigid_wall\"",
        "kind = \"rigid_sphere\"\nsphere_radius = -4.0",
    );
    let shell = load("compliant_sphere").to_toml_string();
    let cases: Vec<(&str, String, &str, &str)> = vec![
        (
            "unknown key",
            m("r0 = 0.4", "r0 = 0.4\nradius = 3"),
            "bubble.radius",
            "unknown key",
        ),
        (
            "quadrature tolerance below what the rules deliver",
            format!("{MINIMAL}\n[numerics]\nquadrature_tol = 1e-12\n"),
            "numerics.quadrature_tol",
            "within [1e-10, 1e-4]",
        ),
        (
            "negative thread count",
            format!("{MINIMAL}\n[numerics]\nthreads = -1\n"),
            "numerics.threads",
            "expected a non-negative integer",
        ),
        (
            "unknown section",
            format!("{MINIMAL}\n[solver]\nx = 1\n"),
            "solver",
            "valid keys at the top level",
        ),
        (
            "wrong type",
            m("r0 = 0.4", "r0 = \"big\""),
            "bubble.r0",
            "wrong type",
        ),
        (
            "wrong type of a count",
            m("start = \"energy\"", "start = \"energy\"\npanels = 30.5"),
            "bubble.panels",
            "wrong type",
        ),
        (
            "missing required key",
            m("p_inf = 1.0\n", ""),
            "fluid.p_inf",
            "required key is missing",
        ),
        (
            "missing section",
            m("[case]\nname = \"minimal\"\n", ""),
            "case",
            "missing",
        ),
        (
            "wrong type inside a tagged section",
            m("p_g0 = 1.5", "p_g0 = \"high\""),
            "gas.p_g0",
            "wrong type: string \"high\", expected a number",
        ),
        (
            "wrong type in an array of tables",
            p("thickness = 0.25", "thickness = true"),
            "structure.fe.layers[1].thickness",
            "wrong type",
        ),
        (
            "unknown variant",
            m("start = \"energy\"", "start = \"explode\""),
            "bubble.start",
            "`energy`",
        ),
        (
            "unknown gas model",
            m("model = \"polytropic\"", "model = \"ideal\""),
            "gas.model",
            "`vapour`",
        ),
        (
            "unknown boundary kind",
            m("kind = \"rigid_wall\"", "kind = \"soft_wall\""),
            "boundary.kind",
            "`compliant_sphere`",
        ),
        (
            "key of another boundary kind",
            m(
                "kind = \"rigid_wall\"",
                "kind = \"rigid_wall\"\nsphere_radius = 4.0",
            ),
            "boundary.sphere_radius",
            "unknown key",
        ),
        (
            "r0 above r_max",
            m("r0 = 0.4", "r0 = 1.5"),
            "bubble.r0",
            "bubble.r0 = 1.5: must not exceed bubble.r_max = 1",
        ),
        (
            "negative sphere radius",
            sphere,
            "boundary.sphere_radius",
            "boundary.sphere_radius = -4: must be > 0",
        ),
        (
            "bubble through the wall",
            m("z0 = 1.5", "z0 = 0.3"),
            "bubble.z0",
            "bubble intersects the wall: bubble.z0 - bubble.r0 = -0.1 must be > 0",
        ),
        (
            "bubble through the sphere",
            m(
                "kind = \"rigid_wall\"",
                "kind = \"rigid_sphere\"\nsphere_radius = 4.0",
            )
            .replace("z0 = 1.5", "z0 = 0.2"),
            "bubble.z0",
            "bubble intersects the sphere",
        ),
        (
            "zero density",
            m("rho = 1.0", "rho = 0.0"),
            "fluid.rho",
            "must be > 0",
        ),
        (
            "zero panels",
            m(
                "kind = \"rigid_wall\"",
                "kind = \"rigid_wall\"\nwall_panels = 0",
            ),
            "boundary.wall_panels",
            "must be >= 1",
        ),
        (
            "too few bubble panels",
            m("start = \"energy\"", "start = \"energy\"\npanels = 0"),
            "bubble.panels",
            "must be >= 4",
        ),
        (
            "dt_max <= 0",
            format!("{MINIMAL}\n[numerics]\ndt_max = -0.01\n"),
            "numerics.dt_max",
            "must be > 0",
        ),
        (
            "structure for a rigid boundary",
            format!("{MINIMAL}\n[structure]\nmodel = \"membrane\"\n"),
            "structure",
            "is rigid",
        ),
        (
            "no structure for a compliant boundary",
            PATCH.split("[structure]").next().unwrap().to_string(),
            "structure",
            "needs a [structure] section",
        ),
        (
            "Poisson ratio 0.5",
            p("poisson_ratio = 0.0", "poisson_ratio = 0.5"),
            "structure.materials.membrane.poisson_ratio",
            "(-1, 0.5)",
        ),
        (
            "negative modulus",
            p("youngs_modulus = 0.5", "youngs_modulus = -0.5"),
            "structure.materials.backing.youngs_modulus",
            "must be > 0",
        ),
        (
            "zero layer thickness",
            p("thickness = 0.25", "thickness = 0.0"),
            "structure.fe.layers[1].thickness",
            "must be > 0",
        ),
        (
            "undefined material",
            p("material = \"backing\"", "material = \"rubber\""),
            "structure.fe.layers[1].material",
            "defined: backing, membrane",
        ),
        (
            "zero membrane mass",
            p("mass_per_area = 2.0", "mass_per_area = 0.0"),
            "structure.membrane.mass_per_area",
            "must be > 0",
        ),
        (
            "membrane model without its section",
            p("model = \"fe\"", "model = \"membrane\"").replace(
                "[structure.membrane]\nmass_per_area = 2.0\nstiffness_per_area = 2.0\n",
                "",
            ),
            "structure.membrane",
            "needs a [structure.membrane]",
        ),
        (
            "shell mesh on a patch",
            p("mesh = \"layered_wall\"", "mesh = \"spherical_shell\""),
            "structure.fe",
            "for mesh = \"spherical_shell\"",
        ),
        (
            "shell with density and mass ratio",
            shell.replacen("youngs_modulus", "density = 7.8\nyoungs_modulus", 1),
            "structure.fe.mass_ratio",
            "exactly one",
        ),
        (
            "shell with neither density nor mass ratio",
            shell
                .lines()
                .filter(|l| !l.starts_with("mass_ratio"))
                .collect::<Vec<_>>()
                .join("\n"),
            "structure.fe.mass_ratio",
            "either",
        ),
        (
            "vapour pressure above p_inf",
            m(
                "model = \"polytropic\"\np_g0 = 1.5\ngamma = 1.25",
                "model = \"vapour\"\np_v = 1.2",
            ),
            "gas.p_v",
            "must be < fluid.p_inf = 1",
        ),
        (
            "gas key under vapour",
            m("model = \"polytropic\"", "model = \"vapour\"\np_v = 0.0"),
            "gas.",
            "unknown key; valid keys in [gas] for model = \"vapour\": model, p_v",
        ),
        (
            "gravity on without Froude number",
            format!("{MINIMAL}\n[gravity]\nenabled = true\n"),
            "gravity.froude",
            "required",
        ),
        (
            "acceleration with an explicit scheme",
            format!(
                "{MINIMAL}\n[coupling]\nscheme = \"serial_explicit\"\nacceleration = \"aitken\"\n"
            ),
            "coupling.acceleration",
            "implicit scheme",
        ),
        (
            "max below min iterations",
            format!("{MINIMAL}\n[coupling]\nmin_iterations = 5\nmax_iterations = 2\n"),
            "coupling.max_iterations",
            "must be >=",
        ),
        (
            "quadratic first guess with an explicit scheme",
            format!("{MINIMAL}\n[coupling]\nscheme = \"serial_explicit\"\nextrapolation = 2\n"),
            "coupling.extrapolation",
            "serial_implicit only",
        ),
        (
            "extrapolation of order 3",
            format!("{MINIMAL}\n[coupling]\nscheme = \"serial_implicit\"\nextrapolation = 3\n"),
            "coupling.extrapolation",
            "must be 0, 1 or 2",
        ),
        (
            "Newmark beta with rho_inf",
            format!("{PATCH}\n[structure.newmark]\nbeta = 0.3\nrho_inf = 0.5\n"),
            "structure.newmark.beta",
            "rho_inf",
        ),
        (
            "energy start that cannot grow",
            m("p_g0 = 1.5", "p_g0 = 100.0"),
            "bubble.start",
            "R0dot^2 = -",
        ),
        (
            "descending profile times",
            format!("{MINIMAL}\n[output]\nprofile_times = [1.0, 0.5]\n"),
            "output.profile_times[1]",
            "ascending",
        ),
        (
            "negative step count",
            format!("{MINIMAL}\n[time]\nmax_steps = -1\n"),
            "time.max_steps",
            "expected a non-negative integer",
        ),
        // Where the scene's rules and the numerics' disagreed: the numerics' rule now holds
        // (docs/PHYSICS.md), reported at the key path.
        (
            "isothermal gamma (the scene allowed gamma > 0, the model needs > 1)",
            m("gamma = 1.25", "gamma = 1.0"),
            "gas.gamma",
            "gas.gamma = 1: must be > 1",
        ),
        (
            "gamma below 1",
            m("gamma = 1.25", "gamma = 0.5"),
            "gas.gamma",
            "must be > 1",
        ),
        (
            "energy start near gamma = 1 (the scene's limit had the opposite sign and accepted it)",
            m("gamma = 1.25", "gamma = 1.0000000000001").replace("p_g0 = 1.5", "p_g0 = 10.0"),
            "bubble.start",
            "R0dot^2 = -",
        ),
        (
            "one sphere panel (on the axis: the scene allowed >= 1)",
            m(
                "kind = \"rigid_wall\"",
                "kind = \"rigid_sphere\"\nsphere_radius = 4.0\nsphere_panels = 1",
            ),
            "boundary.sphere_panels",
            "boundary.sphere_panels = 1: must be >= 2",
        ),
        (
            "too many bubble panels (the scene had no upper bound)",
            m("start = \"energy\"", "start = \"energy\"\npanels = 3000"),
            "bubble.panels",
            "must be >= 4 and <= 2000",
        ),
        (
            "too many patch panels",
            p(
                "patch_radius = 2.5",
                "patch_radius = 2.5\npatch_panels = 2001",
            ),
            "boundary.patch_panels",
            "<= 2000",
        ),
        (
            "paneled wall inside the bubble's reach (the model allowed any radius > r0)",
            m(
                "kind = \"rigid_wall\"",
                "kind = \"rigid_wall\"\nwall_model = \"panels\"\nwall_radius = 0.8",
            ),
            "boundary.wall_radius",
            "must exceed bubble.r_max = 1",
        ),
        (
            "r0 above r_max at rest (the model checked it for the energy start only)",
            p("r0 = 1.0", "r0 = 1.2"),
            "bubble.r0",
            "bubble.r0 = 1.2: must not exceed bubble.r_max = 1",
        ),
        (
            "one meridional element of a shell (the scene allowed >= 1)",
            shell.replacen("meridional_elements = 60", "meridional_elements = 1", 1),
            "structure.fe.meridional_elements",
            "must be >= 2",
        ),
        (
            "negative mass ratio (held by the shell density's formula)",
            shell.replacen("mass_ratio = ", "mass_ratio = -", 1),
            "structure.fe.mass_ratio",
            "must be > 0",
        ),
        (
            "shell thicker than the sphere",
            shell.replacen("thickness = 0.075", "thickness = 5.0", 1),
            "structure.fe.thickness",
            "must be < boundary.sphere_radius = 4",
        ),
        (
            "no layers",
            {
                let head = PATCH.split("[[structure.fe.layers]]").next().unwrap();
                let tail = PATCH
                    .split("[structure.materials.membrane]")
                    .nth(1)
                    .unwrap();
                format!("{head}layers = []\n[structure.materials.membrane]{tail}")
            },
            "structure.fe.layers",
            "at least one layer",
        ),
        (
            "zero radial elements",
            p("radial_elements = 20", "radial_elements = 0"),
            "structure.fe.radial_elements",
            "must be >= 1",
        ),
        (
            "rho_inf above 1",
            format!("{PATCH}\n[structure.newmark]\nrho_inf = 1.5\n"),
            "structure.newmark.rho_inf",
            "[0, 1]",
        ),
        (
            "Newmark beta above 1/2",
            format!("{PATCH}\n[structure.newmark]\nbeta = 0.6\n"),
            "structure.newmark.beta",
            "(0, 0.5]",
        ),
        (
            "negative membrane tension",
            p(
                "stiffness_per_area = 2.0",
                "stiffness_per_area = 2.0\ntension = -1.0",
            ),
            "structure.membrane.tension",
            "must be >= 0",
        ),
        (
            "negative Froude number with gravity off (a value in the file is checked)",
            format!("{MINIMAL}\n[gravity]\nenabled = false\nfroude = -5.0\n"),
            "gravity.froude",
            "must be > 0",
        ),
        (
            "zero paneled-wall radius under the image model (checked as before)",
            m(
                "kind = \"rigid_wall\"",
                "kind = \"rigid_wall\"\nwall_radius = 0.0",
            ),
            "boundary.wall_radius",
            "must be > 0",
        ),
    ];
    assert!(cases.len() >= 12);
    for (what, text, key, phrase) in cases {
        let result = scene::from_str_checked(&text, "bad.toml", &[], &rules);
        if key.is_empty() {
            // Cases that may or may not be errors are only required not to panic.
            let _ = result;
            continue;
        }
        let e = match result {
            Ok(_) => panic!("{what}: accepted\n{text}"),
            Err(e) => e,
        };
        let msg = e.to_string();
        println!("{what}: {msg}");
        assert_eq!(e.exit_code(), 2);
        assert!(
            e.key().is_some_and(|k| k.starts_with(key)),
            "{what}: key {:?}, wanted {key}: {msg}",
            e.key()
        );
        assert!(msg.contains(key), "{what}: message lacks {key}: {msg}");
        assert!(
            msg.contains(phrase),
            "{what}: message lacks {phrase:?}: {msg}"
        );
        assert!(
            msg.starts_with("bad.toml"),
            "{what}: message lacks origin: {msg}"
        );
        assert!(!msg.contains('\n'), "{what}: one line: {msg:?}");
    }
}

/// `load` and `from_str` apply the scene's own checks only; a rule of the numerics' parameter
/// types needs the caller's check (the master passes `master::system::check`).
#[test]
fn the_numerics_rules_come_from_the_check() {
    let text = MINIMAL.replacen("gamma = 1.25", "gamma = 0.5", 1);
    assert!(scene::from_str(&text, "scene only").is_ok());
    let e = scene::from_str_checked(&text, "checked", &[], &rules).unwrap_err();
    assert_eq!(e.key(), Some("gas.gamma"));
    let line = text.lines().position(|l| l == "gamma = 0.5").unwrap() + 1;
    assert_eq!(e.line(), Some(line), "{e}");
    let e = scene::from_str_checked(MINIMAL, "set", &["gas.gamma=0.5".into()], &rules).unwrap_err();
    assert!(
        e.to_string().contains("(set by --set gas.gamma=0.5)"),
        "{e}"
    );
    // The structure's rules only for a scene with a structure; the fluid's for every scene.
    assert!(structure_rules(&scene::from_str(&text, "x").unwrap()).is_ok());
}

#[test]
fn errors_carry_line_numbers() {
    let text = MINIMAL.replacen("r0 = 0.4", "r0 = 1.5", 1);
    let e = scene::from_str_checked(&text, "lines.toml", &[], &rules).unwrap_err();
    let line = text.lines().position(|l| l == "r0 = 1.5").unwrap() + 1;
    assert_eq!(e.line(), Some(line));
    assert!(
        e.to_string()
            .starts_with(&format!("lines.toml:{line}: bubble.r0 = 1.5")),
        "{e}"
    );

    // Unknown key: its own line.
    let text = MINIMAL.replacen("z0 = 1.5", "z0 = 1.5\nzz = 2", 1);
    let e = scene::from_str(&text, "lines.toml").unwrap_err();
    let line = text.lines().position(|l| l == "zz = 2").unwrap() + 1;
    assert_eq!(e.line(), Some(line), "{e}");

    // Missing key: the line of its section header.
    let text = MINIMAL.replacen("r_max = 1.0\n", "", 1);
    let e = scene::from_str(&text, "lines.toml").unwrap_err();
    let line = text.lines().position(|l| l == "[bubble]").unwrap() + 1;
    assert_eq!(e.line(), Some(line), "{e}");

    // Syntax error.
    let e = scene::from_str("[case]\nname = \n", "syntax.toml").unwrap_err();
    assert!(
        matches!(e, SceneError::Syntax { line: Some(2), .. }),
        "{e:?}"
    );
    assert!(
        e.to_string()
            .starts_with("syntax.toml:2: TOML syntax error"),
        "{e}"
    );

    // Missing file.
    let e = scene::load("/nonexistent/scene.toml").unwrap_err();
    assert!(matches!(e, SceneError::Io { .. }));
    assert_eq!(e.exit_code(), 2);
}

#[test]
fn summary_names_participants_and_sizes() {
    use scene::Participant;
    assert_eq!(load("rigid_wall").participants(), vec![Participant::Fluid]);
    assert_eq!(
        load("membrane_dz").participants(),
        vec![Participant::Fluid, Participant::FeStructure]
    );
    let membrane = scene::load_with_overrides(
        scenes_dir().join("membrane_dz.toml"),
        &["structure.model=membrane".into()],
    )
    .unwrap();
    assert_eq!(
        membrane.participants(),
        vec![Participant::Fluid, Participant::Membrane]
    );
    assert!(membrane
        .summary()
        .contains("participants: fluid + membrane"));
    let s = load("membrane_dz").summary();
    assert!(s.contains("participants: fluid + structure"), "{s}");
    assert!(s.contains("bubble: 20 panels"), "{s}");
    assert!(s.contains("compliant patch"), "{s}");
    // 20 radial x (1 + 2) elements, 21 x 4 nodes.
    assert!(s.contains("60 elements, 84 nodes"), "{s}");
    assert!(
        s.contains("21 fluid nodes, 21 structure nodes (matching)"),
        "{s}"
    );
    assert!(
        s.contains("coupling: serial_implicit, acceleration iqn_jacobian, relaxation 0.5, tolerance 0.0001"),
        "{s}"
    );
    assert!(
        s.contains("extrapolation order 2, interpolation order 0"),
        "{s}"
    );
    let s = load("rigid_wall").summary();
    assert!(s.contains("image source"), "{s}");
    assert!(s.contains("structure: none"), "{s}");
    let s = load("sphere_gravity").summary();
    assert!(s.contains("gravity on (Fr = 206"), "{s}");
    assert!(s.contains("60 elements, 122 nodes"), "{s}");
    assert!(s.contains("density 63.9697)"), "{s}");
}

#[test]
fn the_commented_schema_example_loads() {
    let path = PathBuf::from(env!("CARGO_MANIFEST_DIR")).join("schema.toml");
    let s = scene::load(&path).unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(s.case.name, "schema_example");
    assert_eq!(s.froude(), None);
    let again = scene::from_str(&s.to_toml_string(), "again").unwrap();
    assert_eq!(s, again);
    // The commented-out alternatives are valid too.
    let text = std::fs::read_to_string(&path).unwrap();
    let s = scene::from_str_with_overrides(
        &text,
        "schema.toml",
        &["gas={model=\"polytropic\", p_g0=1.5, gamma=1.25}".into()],
    )
    .unwrap_or_else(|e| panic!("{e}"));
    assert_eq!(
        s.gas,
        Gas::Polytropic {
            p_g0: 1.5,
            gamma: 1.25
        }
    );
}

/// Every key of every scene can be addressed by `--set` (docs/ARCHITECTURE.md, "The command-line
/// contract"): setting each leaf of the effective scene to its own value gives the same scene back.
#[test]
fn every_key_of_every_scene_is_reachable_by_set() {
    fn leaves(v: &toml::Value, at: &str, out: &mut Vec<String>) {
        match v {
            toml::Value::Table(t) => {
                for (k, x) in t {
                    let p = if at.is_empty() {
                        k.clone()
                    } else {
                        format!("{at}.{k}")
                    };
                    leaves(x, &p, out);
                }
            }
            toml::Value::Array(a) if a.iter().all(|x| x.is_table()) && !a.is_empty() => {
                for (i, x) in a.iter().enumerate() {
                    leaves(x, &format!("{at}[{i}]"), out);
                }
            }
            scalar_or_array => out.push(format!("{at}={scalar_or_array}")),
        }
    }
    for path in scene_files() {
        let s = scene::load(&path).unwrap();
        let tree: toml::Value = toml::from_str(&s.to_toml_string()).unwrap();
        let mut sets = Vec::new();
        leaves(&tree, "", &mut sets);
        assert!(sets.len() > 30, "{}: {sets:?}", path.display());
        for set in &sets {
            let again = scene::load_with_overrides(&path, std::slice::from_ref(set))
                .unwrap_or_else(|e| panic!("--set {set}: {e}"));
            assert_eq!(again, s, "--set {set}");
        }
    }
}

/// A case name becomes a path (`out/<name>`, `<pack dir>/<name>.ssp`): only `[A-Za-z0-9_.-]`,
/// not starting with `.`, 1 to 64 characters, through the file and through `--set`
/// (the case name becomes a file name).
#[test]
fn case_names_are_safe_file_names() {
    let named = |name: &str| MINIMAL.replacen("name = \"minimal\"", &format!("name = {name:?}"), 1);
    for bad in [
        "../../x",
        "/tmp/x",
        "a/b",
        "a\\b",
        ".hidden",
        "..",
        "",
        "dz sweep",
        "x\u{e9}",
        "a\tb",
        &"x".repeat(65),
    ] {
        for e in [
            err(&named(bad), &[]),
            err(MINIMAL, &[&format!("case.name={bad:?}")]),
        ] {
            assert_eq!(e.key(), Some("case.name"), "{bad:?}: {e}");
            assert_eq!(e.exit_code(), 2);
            assert!(e.to_string().contains("A-Z a-z 0-9 _ . -"), "{e}");
        }
    }
    for good in ["rigid_wall", "dz-sweep.2", "A1", &"x".repeat(64)] {
        let s = scene::from_str(&named(good), "t").unwrap_or_else(|e| panic!("{good}: {e}"));
        assert_eq!(s.case.name, good);
    }
}

/// Duplicate keys name their key path (the parser's message alone says "duplicate key"), and a
/// file that is not UTF-8 says where (its byte offset and line).
#[test]
fn duplicate_keys_and_invalid_utf8_say_where() {
    let e = err(&MINIMAL.replacen("r0 = 0.4", "r0 = 0.4\nr0 = 0.5", 1), &[]);
    assert_eq!(e.key(), Some("bubble.r0"), "{e}");
    assert_eq!(e.line(), Some(11), "{e}");
    assert!(e.to_string().contains("bubble.r0: given twice"), "{e}");
    let e = err(&MINIMAL.replacen("[gas]", "[gas]\n[gas]", 1), &[]);
    assert_eq!(e.key(), Some("gas"), "{e}");
    let e = err(
        &MINIMAL.replacen("name = \"minimal\"", "name = \"a\"\nname = \"b\"", 1),
        &[],
    );
    assert_eq!(e.key(), Some("case.name"), "{e}");
    assert_eq!(e.exit_code(), 2);

    let dir = std::env::temp_dir().join(format!("scene_utf8_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("bad.toml");
    let mut bytes = MINIMAL.as_bytes().to_vec();
    let at = MINIMAL.find("minimal\"").unwrap() + 2;
    bytes[at] = 0xff;
    std::fs::write(&path, &bytes).unwrap();
    let e = scene::load(&path).unwrap_err();
    std::fs::remove_dir_all(&dir).unwrap();
    let msg = e.to_string();
    assert!(msg.contains(&format!("byte offset {at}")), "{msg}");
    assert_eq!(e.line(), Some(3), "{msg}");
    assert_eq!(e.exit_code(), 2);
}

/// A scene whose bytes stop being UTF-8 is refused at the first invalid byte, not after reading
/// to the 16 MiB bound: a pipe that gives a few text bytes and one invalid byte and then stays
/// open (as /dev/urandom never ends) is refused at once (it was read until its writer closed).
#[test]
fn invalid_utf8_is_refused_before_the_read_bound() {
    use std::io::Write;
    let dir = std::env::temp_dir().join(format!("scene_fifo_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let fifo = dir.join("endless.toml");
    let st = std::process::Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .unwrap();
    assert!(st.success());
    let (tx, rx) = std::sync::mpsc::channel::<()>();
    let writer = {
        let fifo = fifo.clone();
        std::thread::spawn(move || {
            let mut f = std::fs::OpenOptions::new().write(true).open(&fifo).unwrap();
            f.write_all(b"[case]\nname = \"x\xff").unwrap();
            f.flush().unwrap();
            // hold the pipe open until the reader has answered (or 20 s)
            let _ = rx.recv_timeout(std::time::Duration::from_secs(20));
        })
    };
    let start = std::time::Instant::now();
    let e = scene::load(&fifo).unwrap_err();
    let took = start.elapsed();
    tx.send(()).unwrap();
    writer.join().unwrap();
    std::fs::remove_dir_all(&dir).unwrap();
    let msg = e.to_string();
    assert!(msg.contains("byte offset 16"), "{msg}");
    assert_eq!(e.exit_code(), 2);
    assert!(took < std::time::Duration::from_secs(5), "{took:?}: {msg}");
}

/// The physical ranges (docs/RELIABILITY.md section 5): values that `check` once accepted and `run`
/// then failed on (exit 1 after writing files), hung on, or stepped wrongly with, are refused by
/// the check at their key, with the reason, through the same rules the models apply.
#[test]
fn values_the_models_cannot_run_are_refused_at_their_key() {
    let shell = load("compliant_sphere").to_toml_string();
    let dz = load("membrane_dz").to_toml_string();
    let cases: &[(&str, &str, &str, &str)] = &[
        (MINIMAL, "bubble.r0=1e-300", "bubble.r0", "bubble.r_max"),
        (MINIMAL, "bubble.r0=1e-320", "bubble.r0", "bubble.r_max"),
        (MINIMAL, "bubble.z0=1e300", "bubble.z0", "rounding"),
        (
            MINIMAL,
            "bubble.r_max=1e300",
            "bubble.r_max",
            "double precision",
        ),
        (MINIMAL, "bubble.panels=99999", "bubble.panels", "<= 2000"),
        (MINIMAL, "gas.gamma=1.0", "gas.gamma", "> 1"),
        (MINIMAL, "gas.gamma=0.5", "gas.gamma", "> 1"),
        (MINIMAL, "numerics.dt_max=1e300", "numerics.dt_max", "T0"),
        (MINIMAL, "numerics.dt_max=10", "numerics.dt_max", "T0"),
        (
            MINIMAL,
            "numerics.dt_min_ratio=1",
            "numerics.dt_min_ratio",
            "dt_min",
        ),
        (MINIMAL, "gravity.froude=0.5", "gravity.froude", "Froude"),
        (
            &shell,
            "structure.fe.mass_ratio=1e-300",
            "structure.fe.mass_ratio",
            "fluid.rho",
        ),
        (
            &shell,
            "structure.materials.steel.youngs_modulus=1e300",
            "structure.materials.steel.youngs_modulus",
            "fluid.p_inf",
        ),
        (
            &dz,
            "structure.materials.membrane.density=1e300",
            "structure.materials.membrane.density",
            "fluid.rho",
        ),
        (
            &dz,
            "structure.materials.backing.youngs_modulus=1e-300",
            "structure.materials.backing.youngs_modulus",
            "fluid.p_inf",
        ),
        (
            &dz,
            "structure.materials.membrane.youngs_modulus=1e10",
            "structure.materials.membrane.youngs_modulus",
            "softest layer",
        ),
    ];
    for (text, set, key, reason) in cases {
        let e = err(text, &[set]);
        assert_eq!(e.key(), Some(*key), "{set}: {e}");
        assert!(e.to_string().contains(reason), "{set}: {e}");
        assert!(e.to_string().len() < 700, "{e}");
    }
}

#[test]
fn the_surface_key_and_the_tangential_that_follows_it_round_trip() {
    let path = format!(
        "{}/../../scenes/rigid_wall.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let plain = scene::load(&path).unwrap();
    let text = plain.to_toml_string();
    // a linear scene's effective text is what it was before the key existed
    assert!(!text.contains("surface"), "{text}");
    assert!(text.contains("tangential = \"central\""), "{text}");
    let sets = ["numerics.surface=\"spline\"".to_owned()];
    let spline = scene::load_with_overrides(&path, &sets).unwrap();
    assert_eq!(spline.numerics.surface, scene::SurfaceKind::Spline);
    assert_eq!(spline.numerics.tangential(), scene::Tangential::Spline);
    let again = scene::from_str(&spline.to_toml_string(), "effective").unwrap();
    assert_eq!(again, spline);
    let bad = ["numerics.surface=\"cubic\"".to_owned()];
    let e = scene::load_with_overrides(&path, &bad)
        .unwrap_err()
        .to_string();
    assert!(e.contains("numerics.surface"), "{e}");
}

/// `structure.preload`: static by default and then absent from the effective text (the scenes and
/// FMU GUIDs of static runs stay as they were); sudden is written, reads back, and is refused for
/// the membrane model, which is written about its preloaded state.
#[test]
fn the_preload_key_round_trips_and_the_membrane_refuses_a_sudden_one() {
    let dir = format!("{}/../../scenes", env!("CARGO_MANIFEST_DIR"));
    let sphere = format!("{dir}/compliant_sphere.toml");
    let plain = scene::load(&sphere).unwrap();
    let st = plain.structure.as_ref().unwrap();
    assert_eq!(st.preload, scene::Preload::Static);
    assert!(!plain.to_toml_string().contains("preload ="));
    let sets = ["structure.preload=\"sudden\"".to_owned()];
    let sudden = scene::load_with_overrides(&sphere, &sets).unwrap();
    let text = sudden.to_toml_string();
    assert!(text.contains("preload = \"sudden\""), "{text}");
    assert_eq!(scene::from_str(&text, "effective").unwrap(), sudden);
    let membrane = [
        "structure.model=\"membrane\"".to_owned(),
        "structure.preload=\"sudden\"".to_owned(),
    ];
    let e = scene::load_with_overrides(format!("{dir}/membrane_dz.toml"), &membrane).unwrap_err();
    assert_eq!(e.key(), Some("structure.preload"));
    assert!(e.to_string().contains("preloaded state"), "{e}");
}

/// Dormand-Prince is accepted on every boundary: on the spheres it once stalled at the collapse
/// and was refused (the stage-meeting retry that never shortened its step, docs/ACCURACY.md,
/// "Fourth order in time"); the fluid's test that it reaches the collapse is
/// `model::rk::tests::dormand_prince_reaches_the_collapse_on_a_rigid_sphere`.
#[test]
fn dormand_prince_is_accepted_on_every_boundary() {
    for kind in [
        "rigid_sphere",
        "compliant_sphere",
        "rigid_wall",
        "membrane_dz",
    ] {
        let text = load(kind).to_toml_string();
        let o = vec!["numerics.integrator=dormand_prince".to_string()];
        let s = scene::from_str_checked(&text, "test.toml", &o, &rules)
            .unwrap_or_else(|e| panic!("{kind}: {e}"));
        assert_eq!(
            s.numerics.integrator,
            scene::Integrator::DormandPrince,
            "{kind}"
        );
    }
}
