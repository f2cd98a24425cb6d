//! The step loop does not touch the heap: a counting global allocator (`testing/alloc_count`; the library
//! itself forbids unsafe code) counts allocations made by this thread while stepping.
//!
//! With one assembly thread the count is exactly zero. With a parallel assembly the numerics
//! still allocate nothing, but handing a job to rayon's pool from outside it pushes onto the
//! pool's injector queue, which takes a new block of 63 slots every 63 jobs: at most one
//! allocation per 63 assemblies, bounded and amortised (docs/PERFORMANCE.md).

use fluid::*;

#[global_allocator]
static GLOBAL: alloc_count::Counting = alloc_count::Counting;

/// Allocations and assemblies of `steps` steps after a warm-up step.
fn count_steps(params: FluidParams, steps: usize) -> (usize, u64) {
    let mut model = FluidModel::new(params).unwrap();
    let mut st = model.initial_state(None).unwrap();
    let n = model.n_interface();
    let vn = vec![0.0; n];
    let slope = vec![0.0; n];
    // one warm-up step outside the count
    let dt = model.dt_next(&st);
    model.step(&mut st, dt, &vn, &slope).unwrap();
    let a0 = model.bem_stats().assemblies;
    let bs = model.params().integrator.tableau().is_some();
    let (allocs, ()) = alloc_count::allocations_during(|| {
        for k in 0..steps {
            if bs && k % 3 == 0 {
                // an optimistic proposal: the step rejects it and retries shorter
                st.dt_proposal *= 50.0;
            }
            let dt = model.dt_next(&st);
            // a changing input forces the extra start-of-step solve as well
            let v = if k % 2 == 0 { &vn } else { &slope };
            model.step(&mut st, dt, v, &slope).unwrap();
            let d = model.diagnostics(&st);
            std::hint::black_box(d);
        }
    });
    (allocs, model.bem_stats().assemblies - a0)
}

#[test]
fn step_loop_does_not_allocate() {
    // one test function for both thread counts: the variable is read by each new model
    std::env::set_var("BUBBLE_COSIM_THREADS", "1");
    for p in cases() {
        let b = p.boundary;
        assert_eq!(
            count_steps(p, 10).0,
            0,
            "allocations in the step loop for {b:?}"
        );
    }
    std::env::set_var("BUBBLE_COSIM_THREADS", "2");
    for p in cases() {
        let b = p.boundary;
        // rayon's queue blocks only: one per 63 assemblies (10 Heun steps: at most 30)
        let (n, assemblies) = count_steps(p, 10);
        let bound = assemblies.div_ceil(63) as usize;
        assert!(
            n <= bound,
            "{n} allocations in 10 parallel steps ({assemblies} assemblies) for {b:?}"
        );
    }
}

fn cases() -> Vec<FluidParams> {
    let base = FluidParams {
        bubble_panels: 16,
        ..FluidParams::default()
    };
    let heun = vec![
        base.clone(),
        FluidParams {
            boundary: Boundary::RigidWall {
                model: WallModel::Image,
            },
            ..base.clone()
        },
        FluidParams {
            boundary: Boundary::RigidSphere {
                radius: 4.0,
                panels: 20,
            },
            ..base.clone()
        },
        FluidParams {
            boundary: Boundary::CompliantPatch {
                radius: 2.0,
                panels: 10,
            },
            ..base.clone()
        },
        FluidParams {
            boundary: Boundary::CompliantPatch {
                radius: 2.0,
                panels: 10,
            },
            surface: Surface::Spline,
            tangential: TangentialDerivative::Spline,
            ..base.clone()
        },
        FluidParams {
            boundary: Boundary::CompliantSphere {
                radius: 4.0,
                panels: 20,
            },
            pressure: PressureMethod::DphiDtSolve,
            tangential: TangentialDerivative::Spline,
            smoothing_interval: Some(2),
            remesh: true,
            ..base
        },
    ];
    // each case under the error-controlled integrator too
    let pairs: Vec<FluidParams> = [Integrator::BogackiShampine, Integrator::DormandPrince]
        .into_iter()
        .flat_map(|integrator| {
            heun.iter().map(move |p| FluidParams {
                integrator,
                ..p.clone()
            })
        })
        .collect();
    heun.into_iter().chain(pairs).collect()
}
