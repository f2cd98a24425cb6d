//! Diagnostics of a state: volume, energy, speeds, collapse outputs.

use super::collapse::JetDirection;
use super::state::{FluidState, Status};
use super::FluidModel;
use crate::gas::dphi_dt;
use crate::geometry::{centroid_z_on, volume_on};
use std::f64::consts::PI;

/// Diagnostics of a state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Diagnostics {
    /// Height of the north pole.
    pub z_north: f64,
    /// Height of the south pole.
    pub z_south: f64,
    /// Bubble volume (the polygon's, or the local cubics' with the spline surface).
    pub volume: f64,
    /// Axial centroid of the bubble.
    pub centroid_z: f64,
    /// Gas pressure.
    pub p_gas: f64,
    /// Largest fluid speed on the bubble.
    pub speed_max: f64,
    /// Equivalent radius `(3V/(4 pi))^(1/3)`.
    pub r_eq: f64,
    /// Largest / smallest equivalent radius so far `(value, time)`.
    pub r_eq_max: (f64, f64),
    /// Smallest equivalent radius so far `(value, time)`.
    pub r_eq_min: (f64, f64),
    /// Kinetic energy of the fluid `(rho/2) int phi dphi/dn dS`.
    pub kinetic_energy: f64,
    /// `KE + p_inf V + gas energy - rho g V (z_centroid - z0)`; the last term (work against the
    /// hydrostatic ambient pressure `p_inf - rho g (z - z0)`) only with gravity on.
    pub energy: f64,
    /// The run reached a named end ([`Status::is_end`]: the poles met, the minimum volume, a
    /// contact); further steps are refused.
    pub collapsed: bool,
    /// Meeting height (projected after a surface failure; before any collapse the mid-point of
    /// the poles, so that the output is never NaN).
    pub collapse_height: f64,
    /// Meeting time (projected after a surface failure; before any collapse the current time).
    pub collapse_time: f64,
    /// Time over which the collapse record was extrapolated from the last valid state's pole
    /// velocities (0 for a measured meeting; see [`super::collapse::IMMINENT`]).
    pub collapse_extrapolated: f64,
    /// Smallest volume so far, `4/3 pi r_eq_min^3`.
    pub volume_min: f64,
    /// Jet direction at collapse.
    pub jet: JetDirection,
    /// Axial velocity of the north pole, `-dphi/dn` there (positive up).
    pub w_north: f64,
    /// Axial velocity of the south pole, `+dphi/dn` there (positive up).
    pub w_south: f64,
    /// Speed of the pole that leads the collapse: the larger of the two poles' speeds toward
    /// each other, `max(-w_north, w_south, 0)`; at the last state before the poles meet, the
    /// jet speed at impact.
    pub jet_speed: f64,
    /// Axial Kelvin impulse of the bubble, [`kelvin_impulse_z`]: positive when it points up
    /// (+z). The radial component vanishes by symmetry.
    pub kelvin_impulse_z: f64,
    /// Run status.
    pub status: Status,
}

/// Axial Kelvin impulse of the bubble surface with node radii `r` (north to south pole) and
/// potential `phi`: `I = rho * integral(phi n dS)` over the bubble, n pointing out of the fluid (into the
/// bubble, the normal of the integral equation), Blake's convention: a bubble translating with
/// velocity U (no volume change) has `I = (2/3) pi rho a^3 U` (its added mass times U), so `I`
/// points where the fluid's momentum, the bubble's migration and its jet go. On the meridian
/// `n_z dS = -2 pi r dr` (going from north to south), hence `I_z = -2 pi rho integral(phi r dr)`,
/// exact for phi and the panel linear between nodes; a uniform phi gives exactly 0.
pub fn kelvin_impulse_z(rho: f64, r: &[f64], phi: &[f64]) -> f64 {
    debug_assert_eq!(r.len(), phi.len());
    let mut s = 0.0;
    for k in 0..r.len().saturating_sub(1) {
        let (ra, dr) = (r[k], r[k + 1] - r[k]);
        let (fa, df) = (phi[k], phi[k + 1] - phi[k]);
        // integral over t in [0, 1] of (fa + t df)(ra + t dr) dr
        s += dr * (fa * ra + 0.5 * (fa * dr + ra * df) + df * dr / 3.0);
    }
    -2.0 * PI * rho * s
}

impl FluidModel {
    /// Diagnostics of `state`.
    pub fn diagnostics(&self, state: &FluidState) -> Diagnostics {
        let n = state.r.len();
        let v = volume_on(self.params.surface, &state.r, &state.z);
        let p = &self.params;
        let pg = p.gas.pressure(v, state.v0);
        let cz = centroid_z_on(self.params.surface, &state.r, &state.z);
        let mut ke = 0.0;
        let g = 0.5 / 3f64.sqrt();
        let mut panel_ke =
            |ra: f64, za: f64, rb: f64, zb: f64, fa: f64, fb: f64, qa: f64, qb: f64| {
                let l = (rb - ra).hypot(zb - za);
                for t in [0.5 - g, 0.5 + g] {
                    let rr = ra + t * (rb - ra);
                    let ff = fa + t * (fb - fa);
                    let qq = qa + t * (qb - qa);
                    ke += 0.5 * l * 2.0 * PI * rr * ff * qq;
                }
            };
        for k in 0..n - 1 {
            panel_ke(
                state.r[k],
                state.z[k],
                state.r[k + 1],
                state.z[k + 1],
                state.phi[k],
                state.phi[k + 1],
                state.dphidn[k],
                state.dphidn[k + 1],
            );
        }
        if self.interface {
            for k in 0..self.rs.len().saturating_sub(1) {
                panel_ke(
                    self.rs[k],
                    self.zs[k],
                    self.rs[k + 1],
                    self.zs[k + 1],
                    state.phi_struct[k],
                    state.phi_struct[k + 1],
                    -state.vn[k],
                    -state.vn[k + 1],
                );
            }
        }
        ke *= 0.5 * p.rho;
        let (ch, ct, jet) = match state.history.collapse {
            Some(c) => (c.z_c, c.t_c, c.jet),
            // no NaN in outputs: before a collapse, the pole mid-point and the current time
            None => (
                0.5 * (state.z[0] + state.z[n - 1]),
                state.t,
                JetDirection::None,
            ),
        };
        Diagnostics {
            z_north: state.z[0],
            z_south: state.z[n - 1],
            volume: v,
            centroid_z: cz,
            p_gas: pg,
            speed_max: self.speed_max_of(state),
            r_eq: crate::geometry::equivalent_radius(v),
            r_eq_max: state.history.r_eq_max,
            r_eq_min: state.history.r_eq_min,
            kinetic_energy: ke,
            energy: ke + p.p_inf * v + p.gas.energy(v, state.v0)
                - p.gravity.map_or(0.0, |g| p.rho * g * v * (cz - p.z0)),
            collapsed: state.status.is_end(),
            collapse_height: ch,
            collapse_time: ct,
            collapse_extrapolated: match state.history.collapse {
                Some(c) if c.projected => (c.t_c - state.t).max(0.0),
                _ => 0.0,
            },
            volume_min: 4.0 / 3.0 * PI * state.history.r_eq_min.0.powi(3),
            jet,
            w_north: -state.dphidn[0],
            w_south: state.dphidn[n - 1],
            jet_speed: state.dphidn[0].max(state.dphidn[n - 1]).max(0.0),
            kelvin_impulse_z: kelvin_impulse_z(p.rho, &state.r, &state.phi),
            status: state.status,
        }
    }

    pub(super) fn speed_max_of(&self, st: &FluidState) -> f64 {
        self.speed_and_rate_max(st).0
    }

    /// Largest speed and largest `|Dphi/Dt|` on the bubble (central differences; read only).
    pub(super) fn speed_and_rate_max(&self, st: &FluidState) -> (f64, f64) {
        let p = &self.params;
        let n = st.r.len();
        let pg = p.gas.pressure(volume_on(p.surface, &st.r, &st.z), st.v0);
        let mut qmax = 0.0f64;
        let mut rmax = 0.0f64;
        for i in 0..n {
            let pn = st.dphidn[i];
            let ps = if i > 0 && i < n - 1 {
                central_dfds(&st.r, &st.z, &st.phi, i)
            } else {
                0.0
            };
            let s2 = ps * ps + pn * pn;
            qmax = qmax.max(s2.sqrt());
            rmax = rmax.max(dphi_dt(s2, p.p_inf, pg, p.rho, p.gravity, st.z[i], p.z0).abs());
        }
        (qmax, rmax)
    }

    /// Fluid speed `|grad phi|` at bubble node `i`: `dphi/ds` by central differences in arc
    /// length (0 at the poles, by symmetry) and `dphi/dn`, as the step rule sees it.
    pub fn bubble_speed(&self, st: &FluidState, i: usize) -> f64 {
        let n = st.r.len();
        let ps = if i > 0 && i < n - 1 {
            central_dfds(&st.r, &st.z, &st.phi, i)
        } else {
            0.0
        };
        ps.hypot(st.dphidn[i])
    }

    /// Fluid speed `|grad phi|` at interface node `i` (0 without an interface): `dphi/ds` along
    /// the undisturbed interface (central differences; on the axis 0 by symmetry, at an outer
    /// edge one-sided) and the normal velocity `vn` of the last solve.
    pub fn interface_speed(&self, st: &FluidState, i: usize) -> f64 {
        let n = self.n_interface();
        if i >= n {
            return 0.0;
        }
        let (r, z, f) = (&self.rs, &self.zs, &st.phi_struct);
        let ps = if i > 0 && i < n - 1 {
            central_dfds(r, z, f, i)
        } else if r[i] == 0.0 || n < 2 {
            0.0
        } else {
            let j = if i == 0 { 1 } else { i - 1 };
            (f[j] - f[i]) / (r[j] - r[i]).hypot(z[j] - z[i]) * if j > i { 1.0 } else { -1.0 }
        };
        ps.hypot(st.vn[i])
    }
}

/// `df/ds` at interior node `i` of the polyline `(r, z)` by the three-point formula on the
/// unequal arc-length spacings (second order).
fn central_dfds(r: &[f64], z: &[f64], f: &[f64], i: usize) -> f64 {
    let hm = (r[i] - r[i - 1]).hypot(z[i] - z[i - 1]);
    let hp = (r[i + 1] - r[i]).hypot(z[i + 1] - z[i]);
    (hm * hm * f[i + 1] - hp * hp * f[i - 1] + (hp * hp - hm * hm) * f[i]) / (hm * hp * (hm + hp))
}

#[cfg(test)]
mod tests {
    use super::kelvin_impulse_z;
    use crate::model::{FluidModel, FluidParams, JetDirection, Status};
    use std::f64::consts::PI;

    /// Nodes of a circle of radius `a` about `(0, zc)`, north to south, and their polar angles.
    fn circle(a: f64, zc: f64, n: usize) -> (Vec<f64>, Vec<f64>, Vec<f64>) {
        let th: Vec<f64> = (0..=n).map(|k| PI * k as f64 / n as f64).collect();
        let r = th
            .iter()
            .enumerate()
            .map(|(k, t)| if k == 0 || k == n { 0.0 } else { a * t.sin() })
            .collect();
        let z = th.iter().map(|t| zc + a * t.cos()).collect();
        (r, z, th)
    }

    #[test]
    fn kelvin_impulse_of_a_uniform_potential_vanishes() {
        for n in [4, 17, 64] {
            let (r, _, _) = circle(0.7, 1.5, n);
            let i = kelvin_impulse_z(1.3, &r, &vec![-0.25; n + 1]);
            assert!(i.abs() < 1e-15, "n = {n}: {i}");
        }
    }

    /// A sphere translating with velocity U along +z: phi = -U a cos(theta) / 2 on its surface,
    /// I = (2/3) pi rho a^3 U (the added mass times U), to second order in the panel size.
    #[test]
    fn kelvin_impulse_of_a_translating_sphere_is_its_added_momentum() {
        let (rho, a, u) = (1.3, 0.7f64, 2.0);
        let exact = 2.0 / 3.0 * PI * rho * a.powi(3) * u;
        let mut errs = Vec::new();
        for n in [16, 32, 64] {
            let (r, _, th) = circle(a, 1.5, n);
            let phi: Vec<f64> = th.iter().map(|t| -u * a * t.cos() / 2.0).collect();
            let i = kelvin_impulse_z(rho, &r, &phi);
            assert!(i > 0.0, "points along the motion: {i}");
            errs.push((i - exact).abs() / exact);
            // moving down: the opposite impulse
            let neg: Vec<f64> = phi.iter().map(|f| -f).collect();
            assert_eq!(kelvin_impulse_z(rho, &r, &neg), -i);
        }
        assert!(errs[0] < 1e-2, "{errs:?}");
        assert!(
            errs[0] / errs[1] > 3.9 && errs[1] / errs[2] > 3.9,
            "{errs:?}"
        );
    }

    #[test]
    fn spherical_start_state() {
        let p = FluidParams {
            bubble_panels: 48,
            ..FluidParams::default()
        };
        let mut m = FluidModel::new(p.clone()).unwrap();
        let st = m.initial_state(None).unwrap();
        let d = m.diagnostics(&st);
        let rdot = p.gas.energy_start_speed(p.rho, p.p_inf, p.r0, p.r_max);
        let v = 4.0 / 3.0 * PI * p.r0.powi(3);
        // the polygon of revolution inscribed in the sphere
        assert!(d.volume < v && d.volume > 0.995 * v, "{} vs {v}", d.volume);
        assert!((d.r_eq - p.r0).abs() < 2e-3 * p.r0);
        assert!((d.centroid_z - p.z0).abs() < 1e-12);
        assert_eq!((d.z_north, d.z_south), (p.z0 + p.r0, p.z0 - p.r0));
        assert_eq!(d.p_gas, 1.5);
        // KE of the radial flow 2 pi rho R^3 Rdot^2
        let ke = 2.0 * PI * p.rho * p.r0.powi(3) * rdot * rdot;
        assert!(
            (d.kinetic_energy - ke).abs() < 1e-2 * ke,
            "{} vs {ke}",
            d.kinetic_energy
        );
        assert!(
            (d.speed_max - rdot).abs() < 1e-2 * rdot,
            "{} vs {rdot}",
            d.speed_max
        );
        assert_eq!(d.r_eq_max, (d.r_eq, 0.0));
        assert_eq!(d.r_eq_min, (d.r_eq, 0.0));
        assert!((d.volume_min - d.volume).abs() < 1e-14);
        let e = d.kinetic_energy + p.p_inf * d.volume + p.gas.energy(d.volume, st.v0);
        assert_eq!(d.energy, e);
        // before any collapse: no NaN, the pole mid-point and the current time
        assert!(!d.collapsed);
        assert_eq!(d.collapse_height, p.z0);
        assert_eq!(d.collapse_time, 0.0);
        assert_eq!(d.jet, JetDirection::None);
        assert_eq!(d.status, Status::Running);
        // a spherical start: the poles move apart at the start speed, no impulse
        assert!((d.w_north - rdot).abs() < 1e-2 * rdot, "{}", d.w_north);
        assert!((d.w_south + rdot).abs() < 1e-2 * rdot, "{}", d.w_south);
        assert_eq!(d.jet_speed, 0.0);
        assert!(d.kelvin_impulse_z.abs() < 1e-15, "{}", d.kelvin_impulse_z);
        // the node speeds: the start speed everywhere, their largest the diagnostic's
        let q: Vec<f64> = (0..st.r.len()).map(|i| m.bubble_speed(&st, i)).collect();
        assert!(q.iter().all(|v| (v - rdot).abs() < 1e-2 * rdot), "{q:?}");
        assert_eq!(q.iter().copied().fold(0.0, f64::max), d.speed_max);
        // no interface
        assert_eq!(m.interface_speed(&st, 0), 0.0);
    }

    /// The interface speed of a patch: the tangential derivative of the interface potential
    /// (zero on the axis, one-sided at the edge) with the normal velocity.
    #[test]
    fn interface_speed_of_a_patch() {
        let p = FluidParams {
            bubble_panels: 12,
            z0: 1.0,
            boundary: crate::model::Boundary::CompliantPatch {
                radius: 1.0,
                panels: 4,
            },
            ..FluidParams::default()
        };
        let mut m = FluidModel::new(p).unwrap();
        let mut st = m.initial_state(None).unwrap();
        st.vn = vec![0.3; 5];
        let (r, f) = (m.interface_nodes().0.to_vec(), st.phi_struct.clone());
        assert_eq!(r, [0.0, 0.25, 0.5, 0.75, 1.0]);
        // equal spacing: the central difference is (f[i+1] - f[i-1]) / (2 h)
        let ps = (f[3] - f[1]) / 0.5;
        assert!((m.interface_speed(&st, 2) - ps.hypot(0.3)).abs() < 1e-12);
        assert_eq!(m.interface_speed(&st, 0), 0.3);
        let edge = (f[4] - f[3]) / 0.25;
        assert!((m.interface_speed(&st, 4) - edge.hypot(0.3)).abs() < 1e-12);
        assert!(
            ps.abs() > 1e-3,
            "the potential varies along the patch: {f:?}"
        );
        assert_eq!(m.interface_speed(&st, 5), 0.0);
    }

    #[test]
    fn energy_with_gravity_counts_the_hydrostatic_work() {
        let p = FluidParams {
            bubble_panels: 16,
            gravity: Some(0.3),
            ..FluidParams::default()
        };
        let mut m = FluidModel::new(p.clone()).unwrap();
        let mut st = m.initial_state(None).unwrap();
        st.z.iter_mut().for_each(|z| *z += 0.1);
        let d = m.diagnostics(&st);
        let e = d.kinetic_energy + p.p_inf * d.volume + p.gas.energy(d.volume, st.v0)
            - p.rho * 0.3 * d.volume * (d.centroid_z - p.z0);
        assert_eq!(d.energy, e);
        assert!((d.centroid_z - p.z0 - 0.1).abs() < 1e-12);
    }
}
