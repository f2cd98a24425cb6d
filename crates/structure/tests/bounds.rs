//! The scene's estimate of a finite-element matrix's size (`scene::fe_profile`, the bound
//! `scene::MAX_FE_PROFILE` that `check` applies before a mesh is built) against the matrices
//! the model assembles.

use structure::*;

/// Both meshes, from thin to square to thick, with a layered wall of one and of two layers: the
/// estimate is never below the stored entries of the stiffness matrix (nor of the mass matrix,
/// which shares its profile).
#[test]
fn the_scenes_profile_estimate_bounds_the_assembled_matrices() {
    let mat = Material::new(7.8, 1e4, 0.3).unwrap();
    let mut checked = 0;
    for (along, through) in [
        (2, 1),
        (10, 1),
        (60, 1),
        (60, 4),
        (20, 20),
        (8, 40),
        (3, 60),
        (200, 3),
    ] {
        let shell = spherical_shell(4.0, 0.5, along, through).unwrap();
        let layers = |n: usize| Layer {
            thickness: 1.0,
            n_elems: n,
            material: mat,
        };
        let (wall, wall_mats) = layered_wall(
            5.0,
            along,
            &[layers(through.div_ceil(2)), layers(through / 2 + 1)],
            EdgeCondition::Free,
        )
        .unwrap();
        let wall_through = through.div_ceil(2) + through / 2 + 1;
        for (mesh, mats, t) in [(shell, vec![mat], through), (wall, wall_mats, wall_through)] {
            let model = FeModel::new(mesh, mats, FeParams::default()).unwrap();
            let stored = model.stiffness().profile_len() as u64;
            let estimate = scene::fe_profile(along as u64, t as u64);
            assert!(
                stored <= estimate,
                "{along} x {t}: {stored} entries stored, estimate {estimate}"
            );
            assert_eq!(model.mass().profile_len() as u64, stored);
            checked += 1;
        }
    }
    assert_eq!(checked, 16);
}
