use super::*;
use fmi2_slave::{Model, NullLog};

fn scene(name: &str) -> scene::Scene {
    let path = format!("{}/../scenes/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    scene::load(path).unwrap()
}

#[test]
fn the_solver_is_built_once_unless_a_parameter_changes() {
    let sc = scene("shima_composite");
    let b0 = solver_builds();
    let (desc, mut m) = from_scene::<FeKind>(&sc).unwrap();
    assert_eq!(
        solver_builds() - b0,
        1,
        "describe and instantiate build once"
    );
    m.exit_initialization_mode(&NullLog).unwrap();
    m.do_step(0.0, 1e-3, &NullLog).unwrap();
    assert_eq!(solver_builds() - b0, 1, "initialisation reuses the solver");
    let dt_next = 1000 + StructureOutput::DtNext.index() as u32;
    assert_eq!(
        m.get_real(dt_next).unwrap(),
        0.0,
        "dt_next is documented as always 0"
    );
    let (_, mut m2) = from_scene::<FeKind>(&sc).unwrap();
    let vr = desc
        .variables
        .iter()
        .find(|v| v.name.ends_with(".density"))
        .unwrap()
        .vr;
    m2.set_real(vr, 2.0 * m2.get_real(vr).unwrap()).unwrap();
    m2.exit_initialization_mode(&NullLog).unwrap();
    assert_eq!(solver_builds() - b0, 3, "a changed parameter rebuilds");
}

#[test]
fn states_of_another_model_or_corrupted_ones_are_refused() {
    let (_, mut m) = from_scene::<MembraneKind>(&scene("membrane_dz")).unwrap();
    m.exit_initialization_mode(&NullLog).unwrap();
    m.do_step(0.0, 1e-3, &NullLog).unwrap();
    let b = MembraneFmu::serialize_state(&m.get_state());
    let back = MembraneFmu::deserialize_state(&b).unwrap();
    assert_eq!(MembraneFmu::serialize_state(&back), b);
    let e = FeStructureFmu::deserialize_state(&b).unwrap_err();
    assert!(e.message.contains("bubble_membrane"), "{e}");
    let mut bad = b.clone();
    *bad.last_mut().unwrap() ^= 4;
    assert!(MembraneFmu::deserialize_state(&bad).is_err());
}
