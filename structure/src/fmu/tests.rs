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

#[test]
fn a_state_of_another_shape_is_refused_not_a_panic() {
    let (_, mut fe) = from_scene::<FeKind>(&scene("membrane_dz")).unwrap();
    fe.exit_initialization_mode(&NullLog).unwrap();
    fe.do_step(0.0, 1e-3, &NullLog).unwrap();
    let (_, mut mem) = from_scene::<MembraneKind>(&scene("membrane_dz")).unwrap();
    mem.exit_initialization_mode(&NullLog).unwrap();
    // The same state type, another model: other parameters and degrees of freedom.
    let e = mem.restore_state(&fe.get_state()).unwrap_err();
    assert!(e.message.contains("does not fit"), "{e}");
    mem.do_step(0.0, 1e-3, &NullLog).unwrap();
    let (_, mut sphere) = from_scene::<FeKind>(&scene("compliant_sphere")).unwrap();
    sphere.exit_initialization_mode(&NullLog).unwrap();
    let e = sphere.restore_state(&fe.get_state()).unwrap_err();
    assert!(e.message.contains("does not fit"), "{e}");
    // A fresh instance learns the degrees of freedom from its own preload before accepting.
    let (_, mut fresh) = from_scene::<FeKind>(&scene("compliant_sphere")).unwrap();
    assert!(fresh.restore_state(&fe.get_state()).is_err());
    let (_, mut fresh) = from_scene::<FeKind>(&scene("membrane_dz")).unwrap();
    fresh.restore_state(&fe.get_state()).unwrap();
    let (mut a, mut b) = (fe, fresh);
    a.do_step(1e-3, 1e-3, &NullLog).unwrap();
    b.do_step(1e-3, 1e-3, &NullLog).unwrap();
    let (sa, sb) = (a.get_state(), b.get_state());
    assert_eq!(
        FeStructureFmu::serialize_state(&sa),
        FeStructureFmu::serialize_state(&sb)
    );
}
