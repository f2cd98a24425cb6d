use super::*;
use fmi2_slave::{Model, NullLog};

fn scene(name: &str) -> scene::Scene {
    let path = format!("{}/../scenes/{name}.toml", env!("CARGO_MANIFEST_DIR"));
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
    let (p0, b0) = (scene::parse_count(), model_builds());
    let (desc, mut m) = FluidFmu::load(Some(&dir), "fluid").unwrap();
    assert_eq!(scene::parse_count() - p0, 1);
    assert_eq!(model_builds() - b0, 0, "no model before initialisation");
    assert!(desc.variables.iter().any(|v| v.name == "r_if[1]"));
    m.setup_experiment(0.0, None, None);
    m.exit_initialization_mode(&NullLog).unwrap();
    m.do_step(0.0, 1e-3, &NullLog).unwrap();
    assert_eq!(model_builds() - b0, 1);
    assert_eq!(scene::parse_count() - p0, 1);
    std::fs::remove_dir_all(&dir).unwrap();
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
    let mut body = fmi2_slave::bytes::open(MODEL_IDENTIFIER, 5, &sealed)
        .unwrap()
        .to_vec();
    let at = 8 + 8 * s.params.len();
    body[at..at + 8].copy_from_slice(&f64::INFINITY.to_le_bytes());
    let bad = fmi2_slave::bytes::seal(MODEL_IDENTIFIER, 5, &body);
    let back = FluidFmu::deserialize_state(&bad).unwrap();
    let e = a.restore_state(&back).unwrap_err();
    assert!(e.message.contains("not finite"), "{e}");
    a.do_step(1e-3, 1e-3, &NullLog).unwrap();
}
