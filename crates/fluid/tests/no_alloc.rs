// a counting global allocator (GlobalAlloc is an unsafe trait)
#![allow(unsafe_code)]
//! The step loop does not touch the heap: a counting global allocator (test-only; the library
//! itself forbids unsafe code) counts allocations made by this thread while stepping.
//!
//! With one assembly thread the count is exactly zero. With a parallel assembly the numerics
//! still allocate nothing, but handing a job to rayon's pool from outside it pushes onto the
//! pool's injector queue, which takes a new block of 63 slots every 63 jobs: at most one
//! allocation per 63 assemblies, bounded and amortised (docs/PERFORMANCE.md).

use fluid::*;
use std::alloc::{GlobalAlloc, Layout, System};
use std::cell::Cell;
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCS: AtomicUsize = AtomicUsize::new(0);

thread_local! {
    static COUNTING: Cell<bool> = const { Cell::new(false) };
}

fn note() {
    if COUNTING.with(|c| c.get()) {
        ALLOCS.fetch_add(1, Ordering::Relaxed);
    }
}

// SAFETY: every call is forwarded unchanged to the system allocator; the wrapper only counts.
unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        note();
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        // SAFETY: same contract as the caller's.
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn alloc_zeroed(&self, layout: Layout) -> *mut u8 {
        note();
        // SAFETY: same contract as the caller's.
        unsafe { System.alloc_zeroed(layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        note();
        // SAFETY: same contract as the caller's.
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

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
    ALLOCS.store(0, Ordering::Relaxed);
    COUNTING.with(|c| c.set(true));
    let bs = model.params().integrator.tableau().is_some();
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
    COUNTING.with(|c| c.set(false));
    let allocs = ALLOCS.load(Ordering::Relaxed);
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
