//! Boundary geometry: the structure nodes of each boundary and the graded wall.

use super::params::{Boundary, WallModel};
use crate::bem::Closure;
use std::f64::consts::PI;

/// The interface nodes of a compliant boundary (empty for the others), from its geometry alone:
/// the node placement the BEM uses, without building it (the FMU publishes them before the
/// model exists).
pub fn interface_nodes(b: &Boundary, r_max: f64) -> (Vec<f64>, Vec<f64>) {
    let (r, z, interface, _, _) = structure_nodes(b, r_max);
    if interface {
        (r, z)
    } else {
        (Vec::new(), Vec::new())
    }
}

/// Structure nodes for a boundary: `(r, z, is_interface, image, closure)`.
pub(crate) fn structure_nodes(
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
    // q = 2^k reaches any finite radius within ~1100 doublings (then `total` overflows)
    for _ in 0..1100 {
        if total(hi).partial_cmp(&radius) != Some(std::cmp::Ordering::Less) {
            break;
        }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn unpaneled_boundaries_have_no_nodes() {
        let (r, z, interface, image, closure) = structure_nodes(&Boundary::FreeField, 1.0);
        assert!(r.is_empty() && z.is_empty() && !interface && !image);
        assert_eq!(closure, Closure::FullSpace);
        let b = Boundary::RigidWall {
            model: WallModel::Image,
        };
        let (r, z, interface, image, closure) = structure_nodes(&b, 1.0);
        assert!(r.is_empty() && z.is_empty() && !interface && image);
        assert_eq!(closure, Closure::ImageHalfSpace);
    }

    #[test]
    fn sphere_nodes_pole_to_pole() {
        for (b, compliant) in [
            (
                Boundary::RigidSphere {
                    radius: 2.0,
                    panels: 16,
                },
                false,
            ),
            (
                Boundary::CompliantSphere {
                    radius: 2.0,
                    panels: 16,
                },
                true,
            ),
        ] {
            let (r, z, interface, image, closure) = structure_nodes(&b, 1.0);
            assert_eq!((r.len(), z.len()), (17, 17));
            assert_eq!(
                (interface, image, closure),
                (compliant, false, Closure::FullSpace)
            );
            // north pole at the origin, south pole at z = -2 radius, on the axis
            assert_eq!((r[0], z[0]), (0.0, 0.0));
            assert_eq!(r[16], 0.0);
            assert!((z[16] + 4.0).abs() < 1e-15);
            for k in 0..17 {
                assert!((r[k].hypot(z[k] + 2.0) - 2.0).abs() < 1e-14, "node {k}");
            }
            // equal panels
            let h0 = (r[1] - r[0]).hypot(z[1] - z[0]);
            for k in 0..16 {
                let h = (r[k + 1] - r[k]).hypot(z[k + 1] - z[k]);
                assert!((h - h0).abs() < 1e-14, "panel {k}");
            }
        }
    }

    #[test]
    fn patch_and_paneled_wall() {
        let b = Boundary::CompliantPatch {
            radius: 1.5,
            panels: 10,
        };
        let (r, z, interface, image, closure) = structure_nodes(&b, 1.0);
        assert_eq!(r.len(), 11);
        assert!(z.iter().all(|&v| v == 0.0));
        assert_eq!(
            (interface, image, closure),
            (true, true, Closure::ImageHalfSpace)
        );
        assert_eq!((r[0], r[10]), (0.0, 1.5));
        assert!((r[3] - 0.45).abs() < 1e-15);
        let b = Boundary::RigidWall {
            model: WallModel::Panels {
                radius: 20.0,
                panels: 30,
            },
        };
        let (r, z, interface, image, closure) = structure_nodes(&b, 2.0);
        assert_eq!((r.len(), z.len()), (31, 31));
        assert!(z.iter().all(|&v| v == 0.0));
        assert_eq!(
            (interface, image, closure),
            (false, false, Closure::TruncatedWall { radius: 20.0 })
        );
        // graded from a first panel of 0.1 r_max
        assert_eq!(r, graded_wall(20.0, 30, 0.2));
    }

    #[test]
    fn graded_wall_equal_when_short_enough() {
        let r = graded_wall(2.0, 20, 0.1);
        assert_eq!(r.len(), 21);
        for (k, &v) in r.iter().enumerate() {
            assert_eq!(v, 2.0 * k as f64 / 20.0);
        }
    }

    #[test]
    fn graded_wall_geometric_progression() {
        let (radius, n, h1) = (50.0, 40, 0.1);
        let r = graded_wall(radius, n, h1);
        assert_eq!(r.len(), n + 1);
        assert_eq!((r[0], r[n]), (0.0, radius));
        assert!((r[1] - h1).abs() < 1e-15);
        // constant ratio q > 1 of consecutive panels
        let h: Vec<f64> = r.windows(2).map(|w| w[1] - w[0]).collect();
        let q = h[1] / h[0];
        assert!(q > 1.0);
        for k in 1..n {
            assert!(
                (h[k] / h[k - 1] - q).abs() < 1e-9,
                "panel {k}: {}",
                h[k] / h[k - 1]
            );
        }
        // and the sum of the progression is the radius
        let total = h1 * (q.powi(n as i32) - 1.0) / (q - 1.0);
        assert!((total - radius).abs() < 1e-9 * radius, "{total}");
    }
}
