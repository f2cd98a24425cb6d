use super::*;
use fmi2_slave::{Model, NullLog};

fn scene(name: &str) -> scene::Scene {
    let path = format!("{}/../../scenes/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let sets = ["bubble.panels=16".to_owned()];
    scene::load_with_overrides(path, &sets).unwrap()
}

#[test]
fn interface_nodes_from_the_geometry_are_the_models() {
    for name in ["membrane_dz", "compliant_sphere", "rigid_wall"] {
        let cfg = FluidConfig::new(&scene(name)).unwrap();
        let m = FluidModel::new(cfg.start.model_params()).unwrap();
        let (r, z) = m.interface_nodes();
        assert_eq!((r, z), (cfg.r_if.as_slice(), cfg.z_if.as_slice()), "{name}");
    }
}

#[test]
fn resources_are_read_once_and_the_model_built_once() {
    let dir = std::env::temp_dir().join(format!("fluid_fmu_once_{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let text = scene("membrane_dz").to_toml_string();
    std::fs::write(dir.join(scene::RESOURCE_FILE), text).unwrap();
    let (p0, b0, c0) = (scene::parse_count(), model_builds(), config_builds());
    let (desc, mut m) = FluidFmu::load(Some(&dir), "fluid").unwrap();
    assert_eq!(scene::parse_count() - p0, 1);
    assert_eq!(
        config_builds() - c0,
        1,
        "one conversion of the scene per instance"
    );
    assert_eq!(model_builds() - b0, 0, "no model before initialisation");
    assert!(desc.variables.iter().any(|v| v.name == "r_if[1]"));
    m.setup_experiment(0.0, None, None);
    m.exit_initialization_mode(&NullLog).unwrap();
    m.do_step(0.0, 1e-3, &NullLog).unwrap();
    assert_eq!(model_builds() - b0, 1);
    assert_eq!(scene::parse_count() - p0, 1);
    assert_eq!(config_builds() - c0, 1);
    std::fs::remove_dir_all(&dir).unwrap();
}

/// Every field the fluid's rules can name ([`FluidParams::validate`]'s and the adapter's Froude
/// number, read from their source) has a scene key on every boundary kind, so that no
/// violation falls back to the `fluid` table; every [`Param`] row's field maps to its own key.
#[test]
fn every_field_the_rules_name_has_a_scene_key() {
    let src = include_str!("../model/params.rs");
    let mut fields = std::collections::BTreeSet::new();
    for open in ["bad(", "positive(", "count(", "scale(", "length(", "field:"] {
        for (i, _) in src.match_indices(open) {
            let Some(rest) = src[i + open.len()..].trim_start().strip_prefix('"') else {
                continue;
            };
            let name = &rest[..rest.find('"').unwrap()];
            let plain = |c: char| c.is_ascii_lowercase() || "_.0123456789".contains(c);
            if !name.is_empty() && name.chars().all(plain) {
                fields.insert(name.to_owned());
            }
        }
    }
    assert!(fields.len() >= 20, "{fields:?}");
    fields.insert("froude".into());
    for name in [
        "free_field",
        "rigid_wall",
        "rigid_sphere",
        "membrane_dz",
        "compliant_sphere",
    ] {
        let sc = scene(name);
        for f in &fields {
            assert!(
                scene_key(f, &sc.boundary).is_some(),
                "{name}: `{f}` has no scene key"
            );
        }
    }
    let b = scene("free_field").boundary;
    for &p in Param::ALL {
        assert_eq!(scene_key(p.field(), &b), Some(p.scene_key()), "{p:?}");
    }
    assert_eq!(scene_key("no_such_field", &b), None);
}

/// The variable rows of the parameters come from the `params!` table: names, descriptions and
/// value references 1, 2, ... of the parameters the scene uses (a vapour bubble has no gas
/// pressure or polytropic exponent, gravity off no Froude number).
#[test]
fn the_parameter_rows_are_the_params_table() {
    use fmi2_slave::Causality;
    for name in ["rayleigh", "free_field", "sphere_gravity"] {
        let cfg = FluidConfig::new(&scene(name)).unwrap();
        let declared: Vec<_> = cfg
            .description()
            .variables
            .iter()
            .filter(|v| v.causality == Causality::Parameter && v.vr < 1000)
            .map(|v| (v.vr, v.name.clone(), v.description.clone()))
            .collect();
        let expected: Vec<_> = Param::ALL
            .iter()
            .filter(|&&p| cfg.start.get(p).is_some())
            .enumerate()
            .map(|(k, p)| {
                (
                    k as u32 + 1,
                    p.name().to_owned(),
                    p.description().to_owned(),
                )
            })
            .collect();
        assert_eq!(declared, expected, "{name}");
    }
}

#[test]
fn serialised_states_carry_identity_and_checksum() {
    let (_, mut m) = from_scene(&scene("rigid_wall")).unwrap();
    m.exit_initialization_mode(&NullLog).unwrap();
    m.do_step(0.0, 1e-3, &NullLog).unwrap();
    let b = FluidFmu::serialize_state(&m.get_state());
    let back = FluidFmu::deserialize_state(&b).unwrap();
    assert_eq!(FluidFmu::serialize_state(&back), b);
    let mut bad = b.clone();
    let k = bad.len() / 2;
    bad[k] ^= 1;
    let e = FluidFmu::deserialize_state(&bad).unwrap_err();
    assert!(e.message.contains("checksum"), "{e}");
    let other = fmi2_slave::bytes::seal("bubble_structure", 2, &b);
    let e = FluidFmu::deserialize_state(&other).unwrap_err();
    assert!(e.message.contains("bubble_structure"), "{e}");
}

#[test]
fn documented_diagnostics_before_the_collapse() {
    let (_, mut m) = from_scene(&scene("rigid_wall")).unwrap();
    m.exit_initialization_mode(&NullLog).unwrap();
    m.do_step(0.0, 1e-3, &NullLog).unwrap();
    let out = |o: FluidOutput| m.get_real(1000 + o.index() as u32).unwrap();
    let mid = 0.5 * (out(FluidOutput::ZNorth) + out(FluidOutput::ZSouth));
    assert!((out(FluidOutput::CollapseHeight) - mid).abs() < 1e-12);
    assert_eq!(out(FluidOutput::CollapseTime), m.time());
    let d = FluidOutput::CollapseHeight.description();
    assert!(d.contains("mid-point"), "{d}");
    // The documented default step rule is the scene's default.
    assert_eq!(scene::StepRule::default(), scene::StepRule::Limited);
    assert!(DOCUMENTATION.contains("by default\n(step_rule = limited)"));
}

#[test]
fn a_state_of_another_shape_is_refused_not_a_panic() {
    let (_, mut a) = from_scene(&scene("rigid_wall")).unwrap();
    a.exit_initialization_mode(&NullLog).unwrap();
    a.do_step(0.0, 1e-3, &NullLog).unwrap();
    let s = a.get_state();
    // Another scene: other bubble and interface node counts.
    let (_, mut b) = from_scene(&scene("membrane_dz")).unwrap();
    b.exit_initialization_mode(&NullLog).unwrap();
    let e = b.restore_state(&s).unwrap_err();
    assert!(e.message.contains("does not fit"), "{e}");
    b.do_step(0.0, 1e-3, &NullLog).unwrap();
    // A non-finite value in an otherwise fitting state.
    // (the body: the parameters as a length-prefixed array, then the snapshot's time)
    let sealed = FluidFmu::serialize_state(&s);
    let version = <FluidAdapter as fmi2_slave::Adapter>::STATE_FORMAT_VERSION;
    let mut body = fmi2_slave::bytes::open(MODEL_IDENTIFIER, version, &sealed)
        .unwrap()
        .to_vec();
    let at = 8 + 8 * s.params.len();
    body[at..at + 8].copy_from_slice(&f64::INFINITY.to_le_bytes());
    let bad = fmi2_slave::bytes::seal(MODEL_IDENTIFIER, version, &body);
    let back = FluidFmu::deserialize_state(&bad).unwrap();
    let e = a.restore_state(&back).unwrap_err();
    assert!(e.message.contains("not finite"), "{e}");
    a.do_step(1e-3, 1e-3, &NullLog).unwrap();
}

/// The value reference of the variable `name`.
fn vr_named(desc: &fmi2_slave::ModelDescription, name: &str) -> u32 {
    desc.variables.iter().find(|v| v.name == name).unwrap().vr
}

/// The value references of the interface array `base` (`vn`, `p`: `base[1]`, `base[2]`, ...).
fn interface_vrs(desc: &fmi2_slave::ModelDescription, base: &str) -> Vec<u32> {
    desc.variables
        .iter()
        .filter(|v| v.name.starts_with(&format!("{base}[")))
        .map(|v| v.vr)
        .collect()
}

/// A fluid FMU of a scene with `step_jacobian` set, out of Initialization Mode at t = 0, with
/// the value references of its interface and the derivative tests' seed and inputs.
struct JacobianProbe {
    desc: fmi2_slave::ModelDescription,
    m: FluidFmu,
    vn: Vec<u32>,
    p: Vec<u32>,
    dt_next: u32,
    /// The direction of the derivatives.
    seed: Vec<f64>,
    /// The inputs of every step: `vn[i] = 0.01 i / n`.
    v0: Vec<f64>,
}

impl JacobianProbe {
    fn new(sc: &scene::Scene) -> JacobianProbe {
        let (desc, mut m) = from_scene(sc).unwrap();
        m.set_boolean(fmi2_slave::STEP_JACOBIAN_VR, true).unwrap();
        let (vn, p) = (interface_vrs(&desc, "vn"), interface_vrs(&desc, "p"));
        let n = vn.len();
        let dt_next = 1000 + FluidOutput::DtNext.index() as u32;
        m.setup_experiment(0.0, None, None);
        m.exit_initialization_mode(&NullLog).unwrap();
        let seed: Vec<f64> = (0..n).map(|i| ((i * 7 % 5) as f64 - 2.0) * 0.1).collect();
        let v0: Vec<f64> = (0..n).map(|i| 0.01 * (i as f64 / n as f64)).collect();
        JacobianProbe {
            desc,
            m,
            vn,
            p,
            dt_next,
            seed,
            v0,
        }
    }

    /// Set the inputs `v0 + extra`.
    fn set(&mut self, extra: &[f64]) {
        for (i, &r) in self.vn.iter().enumerate() {
            self.m.set_real(r, self.v0[i] + extra[i]).unwrap();
        }
    }

    /// One communication step of dt_next from `t` with the inputs `v0`: its length.
    fn step(&mut self, t: f64) -> f64 {
        let h = self.m.get_real(self.dt_next).unwrap();
        self.set(&vec![0.0; self.vn.len()]);
        self.m.do_step(t, h, &NullLog).unwrap();
        h
    }

    /// From `t`: one step of dt_next, dp/dvn along the seed into `dz`, and central differences of
    /// the same step (`eps` along the seed) from the state before it: that state, the step, the
    /// worst difference and the largest entry of `dz`. The model is left after the last
    /// difference step.
    fn against_differences(
        &mut self,
        t: f64,
        eps: f64,
        dz: &mut [f64],
    ) -> (<FluidFmu as Model>::State, f64, f64, f64) {
        let n = self.vn.len();
        let start = self.m.get_state();
        let h = self.step(t);
        self.m
            .directional_derivative(&self.p, &self.vn, &self.seed, dz)
            .unwrap();
        let mut ends = [vec![0.0; n], vec![0.0; n]];
        for (k, sign) in [1.0, -1.0].into_iter().enumerate() {
            self.m.restore_state(&start).unwrap();
            let extra: Vec<f64> = self.seed.iter().map(|s| sign * eps * s).collect();
            self.set(&extra);
            self.m.do_step(t, h, &NullLog).unwrap();
            for (i, &r) in self.p.iter().enumerate() {
                ends[k][i] = self.m.get_real(r).unwrap();
            }
        }
        let largest = dz.iter().fold(0.0f64, |a, x| a.max(x.abs()));
        let worst = (0..n)
            .map(|i| ((ends[0][i] - ends[1][i]) / (2.0 * eps) - dz[i]).abs())
            .fold(0.0f64, f64::max);
        (start, h, worst, largest)
    }
}

/// dp/dvn through the model interface (fmi2GetDirectionalDerivative's body) against central
/// differences of the same communication step from the saved start state (compliant sphere, 16
/// bubble panels), and the refusals: before a step, after a restore, of a step of several fluid
/// steps, of another variable.
#[test]
fn the_directional_derivative_of_p_matches_differences_of_a_step() {
    let mut pr = JacobianProbe::new(&scene("compliant_sphere"));
    assert!(pr.desc.provides_directional_derivative);
    let n = pr.vn.len();
    let mut dz = vec![0.0; n];
    let (p, vn, seed) = (pr.p.clone(), pr.vn.clone(), pr.seed.clone());
    assert!(pr
        .m
        .directional_derivative(&p, &vn, &seed, &mut dz)
        .is_err());
    let mut t = 0.0;
    for _ in 0..3 {
        t += pr.step(t);
    }
    let (start, h, worst, largest) = pr.against_differences(t, 1e-6, &mut dz);
    // the linearisation leaves out the bubble's own O(dt) response (fluid::model::linearise)
    assert!(
        largest > 1.0 && worst < 1e-5 * largest,
        "{worst:e} of {largest:e}"
    );
    let m = &mut pr.m;
    m.restore_state(&start).unwrap();
    assert!(m.directional_derivative(&p, &vn, &seed, &mut dz).is_err());
    // one communication step of several fluid steps is not linearised
    pr.set(&vec![0.0; n]);
    let m = &mut pr.m;
    m.do_step(t, 4.0 * h, &NullLog).unwrap();
    let e = m
        .directional_derivative(&p, &vn, &seed, &mut dz)
        .unwrap_err();
    assert!(e.message.contains("fluid steps"), "{e}");
    m.restore_state(&start).unwrap();
    m.do_step(t, h, &NullLog).unwrap();
    assert!(m.directional_derivative(&vn, &vn, &seed, &mut dz).is_err());
    assert!(m.directional_derivative(&p, &p, &seed, &mut dz).is_err());
}

#[test]
fn the_surface_key_reaches_the_model_and_the_tangential_follows_it() {
    let path = format!(
        "{}/../../scenes/rigid_wall.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let with = |sets: &[&str]| {
        let sets: Vec<String> = sets.iter().map(|s| s.to_string()).collect();
        let sc = scene::load_with_overrides(&path, &sets).unwrap();
        let p = FluidConfig::new(&sc).unwrap().start.model_params();
        (p.surface, p.tangential)
    };
    use TangentialDerivative::{CentralDifference, Spline};
    assert_eq!(with(&[]), (Surface::Linear, CentralDifference));
    assert_eq!(
        with(&["numerics.surface=\"spline\""]),
        (Surface::Spline, Spline)
    );
    assert_eq!(
        with(&[
            "numerics.surface=\"spline\"",
            "numerics.tangential=\"central\""
        ]),
        (Surface::Spline, CentralDifference)
    );
    assert_eq!(
        with(&["numerics.tangential=\"spline\""]),
        (Surface::Linear, Spline)
    );
}

/// Under the error-controlled integrator the controller's proposal and the last stage (the
/// state's dphi/dn) travel in the FMU state: a run continued from a serialised state in a fresh
/// instance repeats the original bit for bit (compliant sphere, 16 bubble panels, a changing vn).
#[test]
fn an_error_controlled_run_continues_bit_for_bit_from_its_fmu_state() {
    let path = format!(
        "{}/../../scenes/compliant_sphere.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let sets = [
        "bubble.panels=16".to_owned(),
        "numerics.integrator=bogacki_shampine".to_owned(),
        "numerics.tolerance=1e-5".to_owned(),
    ];
    let sc = scene::load_with_overrides(path, &sets).unwrap();
    let (desc, mut m) = from_scene(&sc).unwrap();
    let (vn, p) = (interface_vrs(&desc, "vn"), interface_vrs(&desc, "p"));
    let dt_next = 1000 + FluidOutput::DtNext.index() as u32;
    m.setup_experiment(0.0, None, None);
    m.exit_initialization_mode(&NullLog).unwrap();
    // k steps from t with vn ramping in time; returns the new t and every dt_next and p read
    let run = |m: &mut FluidFmu, mut t: f64, k: usize| -> (f64, Vec<u64>) {
        let mut seen = vec![];
        for _ in 0..k {
            let h = m.get_real(dt_next).unwrap();
            for (i, &r) in vn.iter().enumerate() {
                m.set_real(r, 1e-3 * (1.0 + i as f64) * t).unwrap();
            }
            m.do_step(t, h, &NullLog).unwrap();
            t += h;
            seen.push(h.to_bits());
            seen.extend(p.iter().map(|&r| m.get_real(r).unwrap().to_bits()));
        }
        (t, seen)
    };
    let (t, _) = run(&mut m, 0.0, 6);
    let bytes = FluidFmu::serialize_state(&m.get_state());
    let (_, a) = run(&mut m, t, 6);
    let (_, mut fresh) = from_scene(&sc).unwrap();
    fresh.setup_experiment(0.0, None, None);
    let back = FluidFmu::deserialize_state(&bytes).unwrap();
    fresh.restore_state(&back).unwrap();
    let (_, b) = run(&mut fresh, t, 6);
    assert_eq!(a, b);
}

fn spherical_scene(name: &str) -> scene::Scene {
    let path = format!("{}/../../scenes/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let sets = [
        "bubble.panels=16".to_owned(),
        "fluid.model=spherical".to_owned(),
    ];
    scene::load_with_overrides(path, &sets).unwrap()
}

/// `fluid.model = "spherical"` behind the same interface: the same interface nodes and
/// variables, the same directional derivatives (dp/dvn behind `step_jacobian`), poles at z_b +- R, a state restored into a fresh
/// instance continues bit for bit, and a state of the other model is refused.
#[test]
fn the_spherical_model_behind_the_same_interface() {
    let bem = FluidConfig::new(&scene("compliant_sphere")).unwrap();
    let sph = FluidConfig::new(&spherical_scene("compliant_sphere")).unwrap();
    assert_eq!((&bem.r_if, &bem.z_if), (&sph.r_if, &sph.z_if));
    let names = |c: &FluidConfig| -> Vec<String> {
        c.description
            .variables
            .iter()
            .map(|v| v.name.clone())
            .collect()
    };
    // the same variables, the switch of the derivatives among them
    assert_eq!(names(&bem), names(&sph));
    assert!(names(&sph).iter().any(|n| n == fmi2_slave::STEP_JACOBIAN));
    assert!(sph.description.provides_directional_derivative);
    let (desc, mut a) = from_scene(&spherical_scene("compliant_sphere")).unwrap();
    let vr = |name: &str| desc.variables.iter().find(|v| v.name == name).unwrap().vr;
    a.exit_initialization_mode(&NullLog).unwrap();
    for k in 0..5 {
        let h = a.get_real(vr("dt_next")).unwrap();
        assert!(h > 0.0);
        a.do_step(f64::from(k) * 1e-3, 1e-3, &NullLog).unwrap();
    }
    let g = |m: &FluidFmu, n: &str| m.get_real(vr(n)).unwrap();
    let (zn, zs, req) = (g(&a, "z_north"), g(&a, "z_south"), g(&a, "r_eq"));
    assert!((0.5 * (zn - zs) - req).abs() < 1e-15 && req > 0.4);
    assert!(g(&a, "p[1]") != 1.0);
    let s = a.get_state();
    let (_, mut b) = from_scene(&spherical_scene("compliant_sphere")).unwrap();
    b.restore_state(&s).unwrap();
    for m in [&mut a, &mut b] {
        m.do_step(5e-3, 2e-3, &NullLog).unwrap();
    }
    for n in ["z_north", "r_eq", "p[1]", "p[61]", "energy", "speed_b[3]"] {
        assert_eq!(g(&a, n).to_bits(), g(&b, n).to_bits(), "{n}");
    }
    let (_, mut other) = from_scene(&scene("compliant_sphere")).unwrap();
    other.exit_initialization_mode(&NullLog).unwrap();
    let e = other.restore_state(&s).unwrap_err();
    assert!(e.message.contains("spherical"), "{e}");
}

/// The worst difference between dp/dvn (the step Jacobian, `step_jacobian` true) and central
/// differences of one communication step of dt_next from the first state at or after `t_dev`
/// (following dt_next from t = 0 with the inputs `0.01 i / n`), and the largest entry of the
/// derivative along the test's seed.
fn derivative_error_at(sc: &scene::Scene, t_dev: f64, eps: f64) -> (f64, f64, f64) {
    let mut pr = JacobianProbe::new(sc);
    let mut t = 0.0;
    while t < t_dev {
        t += pr.step(t);
    }
    let mut dz = vec![0.0; pr.vn.len()];
    let (_, _, worst, largest) = pr.against_differences(t, eps, &mut dz);
    (worst, largest, t)
}

/// The step Jacobian at a developed state (t = 0.057, the bubble grown and its own response to
/// the interface no longer negligible) of the compliant sphere at its own resolution: the
/// linearisation leaves out the bubble's O(dt) response, measured here against central
/// differences of the step (fluid::model::linearise).
#[test]
fn the_directional_derivative_of_p_at_a_developed_state() {
    let path = format!(
        "{}/../../scenes/compliant_sphere.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let sc = scene::load(path).unwrap();
    // measured: 8.9e-6 at t = 0.058 (the same for eps 1e-6, 1e-5, 1e-4), 1.1e-5 at 0.15, 1.2e-5
    // at 0.31, 1.3e-5 at 0.61 of the largest entry (at the start, 1.0e-6: the test above)
    for (t_dev, eps) in [(0.057, 1e-6), (0.057, 1e-4), (0.3, 1e-6)] {
        let (worst, largest, t) = derivative_error_at(&sc, t_dev, eps);
        assert!(
            largest > 1.0 && worst < DEVELOPED_BOUND * largest,
            "t = {t}, eps {eps:e}: {worst:e} of {largest:e}"
        );
    }
}

/// The spherical model's dp/dvn through the model interface against central differences of
/// the same communication step from the saved start state (compliant sphere at its own
/// resolution, 61 interface nodes): after three steps and at developed states (growing, near the
/// maximum, collapsing); and the refusals the boundary elements' have (after a restore, of a step
/// of several fluid steps). The differences along the seed with `eps` = 1e-4 (the step is affine
/// in vn far below the bound; smaller ones meet the error controller's decisions). What the
/// Jacobian leaves out is second order in the step
/// (spherical::tests::the_step_jacobian_matches_differences_of_whole_steps). Measured: 9.9e-7 of
/// the largest entry at t = 4.7e-4, 9.0e-5 at 0.063, 2.2e-5 at 0.30, 1.4e-5 at 0.90, 1.9e-5 at
/// 1.50.
#[test]
fn the_spherical_directional_derivative_of_p_matches_differences_of_a_step() {
    let sc = spherical_scene("compliant_sphere");
    let mut pr = JacobianProbe::new(&sc);
    assert!(pr.desc.provides_directional_derivative);
    let n = pr.vn.len();
    let mut dz = vec![0.0; n];
    let (p, vn, seed) = (pr.p.clone(), pr.vn.clone(), pr.seed.clone());
    assert!(pr
        .m
        .directional_derivative(&p, &vn, &seed, &mut dz)
        .is_err());
    let mut t = 0.0;
    for _ in 0..3 {
        t += pr.step(t);
    }
    let (start, h, worst, largest) = pr.against_differences(t, 1e-4, &mut dz);
    assert!(
        largest > 1.0 && worst < SPHERICAL_BOUND * largest,
        "{worst:e} of {largest:e}"
    );
    let m = &mut pr.m;
    m.restore_state(&start).unwrap();
    assert!(m.directional_derivative(&p, &vn, &seed, &mut dz).is_err());
    pr.set(&vec![0.0; n]);
    let m = &mut pr.m;
    m.do_step(t, 4.0 * h, &NullLog).unwrap();
    let e = m
        .directional_derivative(&p, &vn, &seed, &mut dz)
        .unwrap_err();
    assert!(e.message.contains("fluid steps"), "{e}");
    // the step that ends the run (the volume minimum) is refused, naming the end
    let mut pr = JacobianProbe::new(&sc);
    let collapsed = vr_named(&pr.desc, "collapsed");
    let mut t = 0.0;
    while !pr.m.get_boolean(collapsed).unwrap() {
        t += pr.step(t);
    }
    let e =
        pr.m.directional_derivative(&p, &vn, &seed, &mut dz)
            .unwrap_err();
    assert!(e.message.contains("the run has ended"), "{e}");
    for t_dev in [0.057, 0.3, 0.9, 1.5] {
        let mut pr = JacobianProbe::new(&sc);
        let mut t = 0.0;
        while t < t_dev {
            t += pr.step(t);
        }
        let (_, _, worst, largest) = pr.against_differences(t, 1e-4, &mut dz);
        assert!(
            largest > 1.0 && worst < SPHERICAL_BOUND * largest,
            "t = {t}: {worst:e} of {largest:e}"
        );
    }
}

/// The bound of [`the_spherical_directional_derivative_of_p_matches_differences_of_a_step`]: the
/// measured 9.0e-5 (the growth at dt_max, the gas still stiff) with a margin of 2.2.
const SPHERICAL_BOUND: f64 = 2e-4;

/// The bound of [`the_directional_derivative_of_p_at_a_developed_state`] (docs/COUPLING.md): the
/// measured 1.3e-5 here and up to 3.0e-5 reported with other inputs, with a margin.
const DEVELOPED_BOUND: f64 = 5e-5;

/// A host that is not our master can set any finite input: `vn[i]` is bounded by the model's
/// scale ([`VN_LIMIT`] times sqrt(p_inf / rho)), refused with fmi2Error and the range named instead
/// of a false "collapse" behind fmi2OK; a derivative that carries vn past the bound within a step
/// makes that step discard (the value over the step is checked at both ends, where a linear input
/// is largest).
#[test]
fn inputs_outside_the_physical_range_are_refused() {
    let sc = scene("compliant_sphere");
    let (desc, mut m) = from_scene(&sc).unwrap();
    let vn1 = vr_named(&desc, "vn[1]");
    let dt_next = 1000 + FluidOutput::DtNext.index() as u32;
    m.setup_experiment(0.0, None, None);
    m.exit_initialization_mode(&NullLog).unwrap();
    let c = (sc.fluid.p_inf / sc.fluid.rho).sqrt();
    let limit = VN_LIMIT * c;
    for x in [1e7, 1e10, 1e150, -1e10, 1.01 * limit] {
        let e = m.set_real(vn1, x).unwrap_err();
        assert!(
            e.message.contains(&format!("vn[1] = {x:e}"))
                && e.message.contains(&format!("[-{limit:e}, {limit:e}]")),
            "{e}"
        );
    }
    m.set_real(vn1, 0.5 * limit).unwrap();
    // a derivative that is not finite is refused when set
    for x in [f64::NAN, f64::INFINITY] {
        let e = m.set_real_input_derivative(vn1, 1, x).unwrap_err();
        assert!(e.message.contains("derivative of vn[1]"), "{e}");
    }
    // within the bounds the step is taken
    m.set_real(vn1, 0.01).unwrap();
    let h = m.get_real(dt_next).unwrap();
    let before = m.get_state();
    // a finite derivative that carries vn past the bound within the step: fmi2Discard naming
    // the input, its derivative and the range, the state left where it was
    m.set_real_input_derivative(vn1, 1, 1e300).unwrap();
    match m.do_step(0.0, h, &NullLog).unwrap() {
        fmi2_slave::StepOutcome::Discard { last_time, reason } => {
            assert_eq!(last_time, 0.0);
            assert!(
                reason.contains("d(vn[1])/dt = 1e300")
                    && reason.contains(&format!("[-{limit:e}, {limit:e}]")),
                "{reason}"
            );
        }
        other => panic!("expected a discard, got {other:?}"),
    }
    m.restore_state(&before).unwrap();
    m.set_real(vn1, 0.01).unwrap();
    assert_eq!(
        m.do_step(0.0, h, &NullLog).unwrap(),
        fmi2_slave::StepOutcome::Complete
    );
}

/// The state seal proves the bytes intact, not physical (anyone can reseal edited bytes): a
/// restored state is checked as a step checks its surface, here a rigid-wall state with its
/// lowest node moved below the wall, resealed; refused naming the node, and the instance keeps
/// its state.
#[test]
fn a_resealed_unphysical_state_is_refused() {
    let (_, mut m) = from_scene(&scene("rigid_wall")).unwrap();
    m.setup_experiment(0.0, None, None);
    m.exit_initialization_mode(&NullLog).unwrap();
    m.do_step(0.0, 1e-3, &NullLog).unwrap();
    let good = m.get_state();
    let forge = |edit: &dyn Fn(&mut crate::FluidState)| {
        let mut s = good.clone();
        match s.model.model_state_mut() {
            Some(BubbleState::Boundary(f)) => edit(f),
            _ => unreachable!("a boundary-element state"),
        }
        FluidFmu::deserialize_state(&FluidFmu::serialize_state(&s)).unwrap()
    };
    let below = forge(&|f| {
        let n = f.z.len();
        f.z[n - 1] = -0.05;
    });
    let n = match good.model.clone().model_state_mut() {
        Some(BubbleState::Boundary(f)) => f.z.len(),
        _ => unreachable!(),
    };
    let e = m.restore_state(&below).unwrap_err();
    assert!(
        e.message
            .contains(&format!("z_b[{n}] = -0.05 is not above the wall")),
        "{e}"
    );
    let off_axis = forge(&|f| f.r[0] = 0.1);
    let e = m.restore_state(&off_axis).unwrap_err();
    assert!(e.message.contains("r_b[1] = 0.1"), "{e}");
    let inside_out = forge(&|f| f.z.reverse());
    assert!(m.restore_state(&inside_out).is_err());
    let no_volume = forge(&|f| f.v0 = -1.0);
    let e = m.restore_state(&no_volume).unwrap_err();
    assert!(e.message.contains("v0 = -1"), "{e}");
    // the instance is unchanged, and a fresh one refuses the same
    let (_, mut fresh) = from_scene(&scene("rigid_wall")).unwrap();
    assert!(fresh.restore_state(&below).is_err());
    m.restore_state(&good).unwrap();
    m.do_step(1e-3, 1e-3, &NullLog).unwrap();
}

/// The outputs are computed once per state, not once per value: reading every Real output
/// after a step (as the export layer's check after each fmi2DoStep does) computes no panel
/// integrals of the spherical model, twice gives the same bits, the values are those a fresh
/// instance restored to the same state computes, and the next step's are new (none kept stale).
#[test]
fn outputs_are_computed_once_per_step_and_follow_the_state() {
    let sc = spherical_scene("compliant_sphere");
    let (desc, mut a) = from_scene(&sc).unwrap();
    let outputs: Vec<u32> = desc
        .variables
        .iter()
        .filter(|v| v.ty == VarType::Real && v.causality == fmi2_slave::Causality::Output)
        .map(|v| v.vr)
        .collect();
    let dt_next = vr_named(&desc, "dt_next");
    let read = |m: &FluidFmu| -> Vec<u64> {
        outputs
            .iter()
            .map(|&vr| m.get_real(vr).unwrap().to_bits())
            .collect()
    };
    a.exit_initialization_mode(&NullLog).unwrap();
    let mut last = read(&a);
    let mut t = 0.0;
    for _ in 0..3 {
        let h = a.get_real(dt_next).unwrap();
        a.do_step(t, h, &NullLog).unwrap();
        t += h;
        let before = crate::spherical::geometry_evaluations();
        let first = read(&a);
        assert_eq!(read(&a), first);
        assert_eq!(
            crate::spherical::geometry_evaluations(),
            before,
            "reading the outputs computed panel integrals"
        );
        let (_, mut b) = from_scene(&sc).unwrap();
        b.restore_state(&a.get_state()).unwrap();
        assert_eq!(read(&b), first);
        let changed = first.iter().zip(&last).filter(|(x, y)| x != y).count();
        assert!(changed > outputs.len() / 2, "{changed} outputs changed");
        last = first;
    }
}
