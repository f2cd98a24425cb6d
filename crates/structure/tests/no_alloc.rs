//! The step loop does not touch the heap: a counting global allocator (`testing/alloc_count`; the library
//! itself forbids unsafe code) counts allocations made by this thread while stepping.

use structure::*;

#[global_allocator]
static GLOBAL: alloc_count::Counting = alloc_count::Counting;

/// Allocations made by this thread during `steps` steps with a fixed step (after one warm-up step,
/// which factorises the effective matrix) and with alternating steps inside the factor cache.
fn count_steps(solver: &mut dyn StructureSolver, steps: usize) -> usize {
    let mut st = solver.initial_state(1.0).unwrap();
    let n = solver.n_interface();
    let p0 = vec![1.0; n];
    let p1: Vec<f64> = (0..n).map(|i| 1.0 + 0.1 * (i as f64 / n as f64)).collect();
    let mut out = vec![0.0; n];
    for dt in [1e-3, 5e-4] {
        solver.step(&mut st, dt, &p0, &p1).unwrap(); // warm-up: factorisations for both steps
    }
    alloc_count::allocations_during(|| {
        for k in 0..steps {
            let dt = if k % 2 == 0 { 1e-3 } else { 5e-4 };
            solver.step(&mut st, dt, &p0, &p1).unwrap();
            solver.normal_velocity(&st, &mut out);
            solver.normal_displacement(&st, &mut out);
            let _ = solver.energies(&st);
        }
    })
    .0
}

#[test]
fn newmark_steps_do_not_allocate() {
    let shell = spherical_shell(4.0, 0.075, 60, 1).unwrap();
    let steel = Material::new(64.0, 10000.0, 0.3).unwrap();
    let mut fe = FeModel::new(shell, vec![steel], FeParams::default()).unwrap();
    assert_eq!(count_steps(&mut fe, 20), 0, "FE sphere, Newmark");
    let (mesh, mats) = DzWallParams::default().mesh().unwrap();
    let ga = FeParams {
        integrator: IntegratorParams {
            scheme: TimeScheme::GeneralizedAlpha { rho_inf: 0.5 },
            ..IntegratorParams::default()
        },
        ..FeParams::default()
    };
    let mut wall = FeModel::new(mesh, mats, ga).unwrap();
    assert_eq!(
        count_steps(&mut wall, 20),
        0,
        "FE Duncan-Zhang wall, generalised-alpha"
    );
    let mut membrane = MembraneModel::new(MembraneParams::default()).unwrap();
    assert_eq!(count_steps(&mut membrane, 20), 0, "membrane");
}
