use super::*;

/// The field named by the validation error of `p`.
fn failing_field(p: &FluidParams) -> &'static str {
    match p.validate() {
        Err(FluidError::InvalidParameter { field, .. }) => field,
        other => panic!("expected InvalidParameter, got {other:?}"),
    }
}

#[test]
fn default_is_the_free_field_case_and_valid() {
    let p = FluidParams::default();
    p.validate().unwrap();
    assert_eq!(
        (p.rho, p.p_inf, p.r0, p.z0, p.r_max),
        (1.0, 1.0, 0.4, 1.5, 1.0)
    );
    assert_eq!(
        p.gas,
        GasModel::Polytropic {
            p_g0: 1.5,
            gamma: 1.25
        }
    );
    assert_eq!(p.bubble_panels, 24);
    assert_eq!(p.boundary, Boundary::FreeField);
    assert_eq!(p.dt_min(), 0.01 / 1e5);
}

#[test]
fn every_valid_boundary_passes() {
    let wall = |model| Boundary::RigidWall { model };
    for boundary in [
        wall(WallModel::Image),
        wall(WallModel::Panels {
            radius: 5.0,
            panels: 40,
        }),
        Boundary::CompliantPatch {
            radius: 1.0,
            panels: 10,
        },
        Boundary::RigidSphere {
            radius: 1.0,
            panels: 20,
        },
        Boundary::CompliantSphere {
            radius: 1.0,
            panels: 20,
        },
    ] {
        let p = FluidParams {
            boundary,
            ..FluidParams::default()
        };
        p.validate().unwrap_or_else(|e| panic!("{boundary:?}: {e}"));
    }
}

#[test]
fn a_bad_value_names_its_field() {
    let d = FluidParams::default;
    let wall_panels = |radius, panels| Boundary::RigidWall {
        model: WallModel::Panels { radius, panels },
    };
    let cases: Vec<(FluidParams, &str)> = vec![
        (FluidParams { rho: 0.0, ..d() }, "rho"),
        (
            FluidParams {
                rho: f64::NAN,
                ..d()
            },
            "rho",
        ),
        (FluidParams { p_inf: -1.0, ..d() }, "p_inf"),
        (
            FluidParams {
                gas: GasModel::Polytropic {
                    p_g0: 0.0,
                    gamma: 1.4,
                },
                ..d()
            },
            "gas.p_g0",
        ),
        (
            FluidParams {
                gas: GasModel::Polytropic {
                    p_g0: 1.0,
                    gamma: 1.0,
                },
                ..d()
            },
            "gas.gamma",
        ),
        (
            FluidParams {
                gas: GasModel::Vapour { p_v: 1.0 },
                ..d()
            },
            "gas.p_v",
        ),
        (
            FluidParams {
                gravity: Some(-9.81),
                ..d()
            },
            "gravity",
        ),
        (FluidParams { r0: 0.0, ..d() }, "r0"),
        // the energy-integral start needs r0 <= r_max
        (FluidParams { r0: 1.2, ..d() }, "r0"),
        (FluidParams { r_max: -1.0, ..d() }, "r_max"),
        // gas too strong to stop at r_max = 0.41 from r0 = 0.4: no real start speed, a rule
        // of the start condition with these data
        (FluidParams { r_max: 0.41, ..d() }, "start"),
        // r_max is the maximum radius whatever the start
        (
            FluidParams {
                r0: 1.2,
                start: StartCondition::AtRest,
                ..d()
            },
            "r0",
        ),
        // gamma > 1 (docs/PHYSICS.md, "Gas pressure": the gas energy P V / (gamma - 1))
        (
            FluidParams {
                gas: GasModel::Polytropic {
                    p_g0: 1.0,
                    gamma: 0.5,
                },
                ..d()
            },
            "gas.gamma",
        ),
        // a paneled wall inside the bubble's reach
        (
            FluidParams {
                boundary: wall_panels(0.9, 20),
                ..d()
            },
            "boundary.radius",
        ),
        (
            FluidParams {
                z0: f64::INFINITY,
                ..d()
            },
            "z0",
        ),
        (
            FluidParams {
                bubble_panels: 3,
                ..d()
            },
            "bubble_panels",
        ),
        (
            FluidParams {
                bubble_panels: 2001,
                ..d()
            },
            "bubble_panels",
        ),
        (
            FluidParams {
                dphi_max: 0.0,
                ..d()
            },
            "dphi_max",
        ),
        (
            FluidParams {
                dt_max: f64::INFINITY,
                ..d()
            },
            "dt_max",
        ),
        (
            FluidParams {
                tolerance: 0.2,
                ..d()
            },
            "tolerance",
        ),
        (
            FluidParams {
                tolerance: 1e-9,
                integrator: Integrator::BogackiShampine,
                ..d()
            },
            "tolerance",
        ),
        (
            FluidParams {
                tolerance: f64::NAN,
                ..d()
            },
            "tolerance",
        ),
        (
            FluidParams {
                dt_min_ratio: 0.5,
                ..d()
            },
            "dt_min_ratio",
        ),
        (
            FluidParams {
                smoothing_interval: Some(0),
                ..d()
            },
            "smoothing_interval",
        ),
        (
            FluidParams {
                boundary: wall_panels(0.3, 20),
                ..d()
            },
            "boundary.radius",
        ),
        (
            FluidParams {
                boundary: wall_panels(5.0, 0),
                ..d()
            },
            "boundary.panels",
        ),
        (
            FluidParams {
                boundary: Boundary::RigidWall {
                    model: WallModel::Image,
                },
                z0: 0.4,
                ..d()
            },
            "z0",
        ),
        (
            FluidParams {
                boundary: Boundary::CompliantPatch {
                    radius: -1.0,
                    panels: 10,
                },
                ..d()
            },
            "boundary.radius",
        ),
        (
            FluidParams {
                boundary: Boundary::CompliantPatch {
                    radius: 1.0,
                    panels: 3000,
                },
                ..d()
            },
            "boundary.panels",
        ),
        (
            FluidParams {
                boundary: Boundary::RigidSphere {
                    radius: 1.0,
                    panels: 1,
                },
                ..d()
            },
            "boundary.panels",
        ),
        (
            FluidParams {
                boundary: Boundary::CompliantSphere {
                    radius: 1.0,
                    panels: 10,
                },
                z0: 0.3,
                ..d()
            },
            "z0",
        ),
    ];
    for (p, field) in &cases {
        assert_eq!(failing_field(p), *field, "{p:?}");
        // the message names the field as well
        let msg = p.validate().unwrap_err().to_string();
        assert!(msg.contains(&format!("`{field}`")), "{msg}");
    }
}

/// The physical ranges (docs/RELIABILITY.md section 5): values that once passed validation and
/// then hung in the kernel (`r0 = 1e-300`, `r0 = r_max = 1e300`), failed in the first solve
/// (`z0 = 1e300`) or stepped wrongly (`dt_max = 1e300` in one giant step, `dt_max = 10` with
/// steps >= 0.05 from dt_min) are refused with the field and the reason.
#[test]
fn physical_ranges_refuse_what_the_numerics_cannot_do() {
    let d = FluidParams::default;
    let gas = |p_g0, gamma| GasModel::Polytropic { p_g0, gamma };
    let cases: Vec<(FluidParams, &str, &str)> = vec![
        (FluidParams { r0: 1e-300, ..d() }, "r0", "r_max"),
        (FluidParams { r0: 1e-320, ..d() }, "r0", "r_max"),
        (FluidParams { r0: 9e-4, ..d() }, "r0", "length scale"),
        (
            FluidParams {
                r0: 1e300,
                r_max: 1e300,
                ..d()
            },
            "r_max",
            "double precision",
        ),
        (
            FluidParams { rho: 1e-300, ..d() },
            "rho",
            "double precision",
        ),
        (
            FluidParams { p_inf: 1e40, ..d() },
            "p_inf",
            "double precision",
        ),
        (FluidParams { z0: 1e300, ..d() }, "z0", "rounding"),
        (FluidParams { z0: -2e4, ..d() }, "z0", "rounding"),
        (
            FluidParams {
                dt_max: 1e300,
                ..d()
            },
            "dt_max",
            "T0",
        ),
        (
            FluidParams {
                dt_max: 10.0,
                ..d()
            },
            "dt_max",
            "T0",
        ),
        (
            FluidParams {
                dt_max: 0.1,
                dt_min_ratio: 1.0,
                ..d()
            },
            "dt_min_ratio",
            "dt_min",
        ),
        (
            FluidParams {
                dt_max: 1e-300,
                ..d()
            },
            "dt_min_ratio",
            "rounding of t",
        ),
        (
            FluidParams {
                gas: gas(1.5, 1e300),
                ..d()
            },
            "gas.gamma",
            "<= 3",
        ),
        (
            FluidParams {
                gas: gas(1e300, 1.25),
                start: StartCondition::AtRest,
                ..d()
            },
            "gas.p_g0",
            "p_inf",
        ),
        (
            FluidParams {
                gravity: Some(2.0),
                ..d()
            },
            "gravity",
            "Froude",
        ),
        (
            FluidParams {
                boundary: Boundary::RigidSphere {
                    radius: 1e300,
                    panels: 20,
                },
                ..d()
            },
            "boundary.radius",
            "sphere radius",
        ),
        (
            FluidParams {
                boundary: Boundary::CompliantPatch {
                    radius: 1e-9,
                    panels: 20,
                },
                ..d()
            },
            "boundary.radius",
            "patch radius",
        ),
        (
            FluidParams {
                boundary: Boundary::RigidWall {
                    model: WallModel::Panels {
                        radius: 1e300,
                        panels: 20,
                    },
                },
                ..d()
            },
            "boundary.radius",
            "wall radius",
        ),
        (
            FluidParams {
                bubble_panels: 99999,
                ..d()
            },
            "bubble_panels",
            "square of the panel count",
        ),
    ];
    for (p, field, reason) in &cases {
        assert_eq!(failing_field(p), *field, "{p:?}");
        let msg = p.validate().unwrap_err().to_string();
        assert!(msg.contains(reason), "{field}: {msg}");
        // a computed bound prints as a number a person writes (no 300-digit integers)
        assert!(msg.len() < 600, "{msg}");
    }
    // the edges stay valid: r0 = 1e-3 r_max, |z0| = 1e4 r_max, Fr = 1, gamma = 3, dt_min
    // = 1e-3 T0, and dimensional data (water, SI units)
    for p in [
        FluidParams {
            r0: 1e-3,
            start: StartCondition::AtRest,
            ..d()
        },
        FluidParams { z0: 1e4, ..d() },
        FluidParams {
            gravity: Some(1.0),
            ..d()
        },
        FluidParams {
            gas: gas(1.5, 3.0),
            ..d()
        },
        FluidParams {
            dt_max: 1e-3,
            dt_min_ratio: 1.0,
            ..d()
        },
        FluidParams {
            rho: 1000.0,
            p_inf: 1e5,
            gas: gas(1.5e5, 1.25),
            r0: 0.004,
            z0: 0.015,
            r_max: 0.01,
            dt_max: 1e-7,
            ..d()
        },
    ] {
        p.validate().unwrap_or_else(|e| panic!("{p:?}: {e}"));
    }
}
