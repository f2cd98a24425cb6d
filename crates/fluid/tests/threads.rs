//! The assembly's thread count never changes a result: whole runs with 1, 2 and 4 threads give
//! bitwise identical states at every step (a row is computed by one thread in a fixed order).
use fluid::*;

fn run(threads: usize, boundary: Boundary) -> Vec<Vec<u8>> {
    let mut model = FluidModel::new(FluidParams {
        bubble_panels: 20,
        boundary,
        threads: Some(threads),
        ..FluidParams::default()
    })
    .unwrap();
    let mut st = model.initial_state(None).unwrap();
    let n = model.n_interface();
    let mut states = Vec::new();
    for k in 0..25 {
        let dt = model.dt_next(&st);
        // a non-trivial interface motion
        let vn: Vec<f64> = (0..n).map(|j| 1e-3 * ((j + k) as f64).sin()).collect();
        let slope = vec![1e-2; n];
        model.step(&mut st, dt, &vn, &slope).unwrap();
        states.push(fluid::fmu::state_bytes(&st));
    }
    states
}

#[test]
fn one_two_and_four_threads_give_identical_histories() {
    for boundary in [
        Boundary::FreeField,
        Boundary::RigidWall {
            model: WallModel::Image,
        },
        Boundary::CompliantSphere {
            radius: 4.0,
            panels: 30,
        },
        Boundary::CompliantPatch {
            radius: 2.0,
            panels: 12,
        },
    ] {
        let one = run(1, boundary);
        for t in [2, 4] {
            assert!(
                run(t, boundary) == one,
                "{t} threads differ from 1 on {boundary:?}"
            );
        }
    }
}
