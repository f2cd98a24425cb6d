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
