//! Boundary geometry: the structure nodes of each boundary and the graded wall.

use super::params::{Boundary, WallModel};
use crate::bem::Closure;
use std::f64::consts::PI;

/// Structure nodes for a boundary: `(r, z, is_interface, image, closure)`.
pub(super) fn structure_nodes(
    b: &Boundary,
    r_max: f64,
) -> (Vec<f64>, Vec<f64>, bool, bool, Closure) {
    let sphere = |radius: f64, n: usize| -> (Vec<f64>, Vec<f64>) {
        let r = (0..=n)
            .map(|k| {
                if k == 0 || k == n {
                    0.0
                } else {
                    radius * (PI * k as f64 / n as f64).sin()
                }
            })
            .collect();
        let z = (0..=n)
            .map(|k| -radius + radius * (PI * k as f64 / n as f64).cos())
            .collect();
        (r, z)
    };
    match *b {
        Boundary::FreeField => (vec![], vec![], false, false, Closure::FullSpace),
        Boundary::RigidWall {
            model: WallModel::Image,
        } => (vec![], vec![], false, true, Closure::ImageHalfSpace),
        Boundary::RigidWall {
            model: WallModel::Panels { radius, panels },
        } => {
            let r = graded_wall(radius, panels, 0.1 * r_max);
            let z = vec![0.0; r.len()];
            (r, z, false, false, Closure::TruncatedWall { radius })
        }
        Boundary::RigidSphere { radius, panels } => {
            let (r, z) = sphere(radius, panels);
            (r, z, false, false, Closure::FullSpace)
        }
        Boundary::CompliantSphere { radius, panels } => {
            let (r, z) = sphere(radius, panels);
            (r, z, true, false, Closure::FullSpace)
        }
        Boundary::CompliantPatch { radius, panels } => {
            let r = (0..=panels)
                .map(|k| radius * k as f64 / panels as f64)
                .collect();
            (
                r,
                vec![0.0; panels + 1],
                true,
                true,
                Closure::ImageHalfSpace,
            )
        }
    }
}

/// Wall node radii from 0 to `radius`: equal panels if they are no longer than `h1`, otherwise a
/// geometric progression whose first panel is `h1`.
pub fn graded_wall(radius: f64, panels: usize, h1: f64) -> Vec<f64> {
    if radius / panels as f64 <= h1 {
        return (0..=panels)
            .map(|k| radius * k as f64 / panels as f64)
            .collect();
    }
    // h1 (q^n - 1)/(q - 1) = radius, solve for q > 1 by bisection
    let n = panels as i32;
    let total = |q: f64| h1 * (q.powi(n) - 1.0) / (q - 1.0);
    let (mut lo, mut hi) = (1.0 + 1e-12, 2.0);
    while total(hi) < radius {
        hi *= 2.0;
    }
    for _ in 0..200 {
        let mid = 0.5 * (lo + hi);
        if total(mid) < radius {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    let q = 0.5 * (lo + hi);
    let mut r = vec![0.0; panels + 1];
    let mut h = h1;
    for k in 1..=panels {
        r[k] = r[k - 1] + h;
        h *= q;
    }
    r[panels] = radius;
    r
}
