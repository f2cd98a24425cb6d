//! The Kelvin impulse of the bubble (`Diagnostics::kelvin_impulse_z`, Blake's convention: it
//! points where the fluid's momentum and the jet go) and the jet speed over whole runs: zero in
//! the free field; over a rigid wall it points toward the wall, in growth and collapse, as the
//! image model's Bjerknes force says, and the jet goes that way.
//! Run: `cargo test -p fluid --release --test kelvin_impulse -- --nocapture`.

use fluid::*;

/// (t, r_eq, kelvin impulse, jet speed) of every state of a run of `p` until the poles meet,
/// the surface fails or `t_end`, and the final diagnostics.
fn trace(p: FluidParams, t_end: f64) -> (Vec<(f64, f64, f64, f64)>, Diagnostics) {
    let mut m = FluidModel::new(p).unwrap();
    let mut st = m.initial_state(None).unwrap();
    let mut rows = Vec::new();
    let push = |rows: &mut Vec<_>, d: &Diagnostics, t| {
        rows.push((t, d.r_eq, d.kelvin_impulse_z, d.jet_speed));
    };
    push(&mut rows, &m.diagnostics(&st), st.t);
    while st.t < t_end {
        let dt = m.dt_next(&st).min(t_end - st.t);
        match m.step(&mut st, dt, &[], &[]) {
            Ok(rep) if rep.collapsed => break,
            Ok(_) => push(&mut rows, &m.diagnostics(&st), st.t),
            Err(FluidError::InvalidSurface { .. }) => break,
            Err(e) => panic!("{e}"),
        }
    }
    let d = m.diagnostics(&st);
    (rows, d)
}

/// The scale of the impulse: rho R_max^3 times the speed scale sqrt(p_inf / rho) (all 1 here).
const SCALE: f64 = 1.0;

#[test]
fn kelvin_impulse_vanishes_in_the_free_field() {
    let p = FluidParams {
        bubble_panels: 24,
        ..FluidParams::default()
    };
    let (rows, _) = trace(p, 1.7);
    assert!(rows.len() > 50);
    let worst = rows.iter().map(|r| r.2.abs()).fold(0.0, f64::max);
    println!(
        "free field: {} states, largest |I_z| = {worst:.3e}",
        rows.len()
    );
    assert!(worst < 1e-12 * SCALE, "{worst}");
}

/// Over a rigid wall the Kelvin impulse points toward the wall throughout, in growth as in
/// collapse, and grows in magnitude: the wall's image source attracts the bubble with the
/// Bjerknes force `F = pi rho m^2 / h^2` (m = R^2 dR/dt, h the height of the bubble's centre),
/// whatever the sign of m, and `dI/dt = -F`. (The impulse does not point away from the wall
/// during growth, as first expected: that is the centroid's motion, not the impulse's.)
/// To first order in R / 2h the model gives the impulse at the maximum radius; the BEM must
/// agree with it within 10 %, and the jet must go where the impulse points.
#[test]
fn kelvin_impulse_points_toward_a_rigid_wall_in_growth_and_collapse() {
    let p = FluidParams {
        bubble_panels: 24,
        boundary: Boundary::RigidWall {
            model: WallModel::Image,
        },
        ..FluidParams::default()
    };
    let (rho, z0) = (p.rho, p.z0);
    let (rows, d) = trace(p, 3.0);
    assert!(d.collapsed, "the poles met");
    assert_eq!(d.jet, JetDirection::Down, "the jet goes toward the wall");
    let i_max = (0..rows.len())
        .max_by(|&a, &b| rows[a].1.total_cmp(&rows[b].1))
        .unwrap();
    let (t_rmax, r_max) = (rows[i_max].0, rows[i_max].1);
    // the image model's impulse up to R_max: -pi rho / h^2 integral m^2 dt, m by central
    // differences of R_eq between the recorded states, h = z0 during the growth
    let mut model = 0.0;
    for w in rows[..=i_max].windows(2) {
        let (dt, rm) = (w[1].0 - w[0].0, 0.5 * (w[0].1 + w[1].1));
        let m = rm * rm * (w[1].1 - w[0].1) / dt;
        model -= std::f64::consts::PI * rho * m * m / (z0 * z0) * dt;
    }
    let fmt = |k: usize| format!("t = {:.4}: I_z = {:+.5e}", rows[k].0, rows[k].2);
    println!(
        "rigid wall: R_max {r_max:.4} at t = {t_rmax:.4}; {}; {} (image model {model:+.5e}); {}; jet speed at impact {:.4}",
        fmt(i_max / 2),
        fmt(i_max),
        fmt(rows.len() - 1),
        d.jet_speed
    );
    assert!(rows[1..].iter().all(|r| r.2 < 0.0), "toward the wall");
    assert!(
        rows.windows(2).all(|w| w[1].2 <= w[0].2),
        "the magnitude grows monotonically"
    );
    let bem = rows[i_max].2;
    assert!(
        ((bem - model) / model).abs() < 0.1,
        "{bem} vs the model's {model}"
    );
    // the collapse adds more impulse than the growth (the bubble is nearer the wall)
    assert!(d.kelvin_impulse_z - bem < bem, "{}", d.kelvin_impulse_z);
    // the jet: the north pole leads, faster than the south pole moves toward it
    assert!(d.jet_speed > 0.0 && d.jet_speed == -d.w_north, "{d:?}");
    assert!(-d.w_north > d.w_south.abs(), "{d:?}");
}
