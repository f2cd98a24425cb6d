//! Diagnostics of a state: volume, energy, speeds, collapse outputs.

use super::collapse::JetDirection;
use super::state::{FluidState, Status};
use super::FluidModel;
use crate::gas::dphi_dt;
use crate::geometry::{centroid_z, volume};
use std::f64::consts::PI;

/// Diagnostics of a state.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Diagnostics {
    /// Height of the north pole.
    pub z_north: f64,
    /// Height of the south pole.
    pub z_south: f64,
    /// Bubble volume (polygonal body of revolution).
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
    /// Run status.
    pub status: Status,
}

impl FluidModel {
    /// Diagnostics of `state`.
    pub fn diagnostics(&self, state: &FluidState) -> Diagnostics {
        let n = state.r.len();
        let v = volume(&state.r, &state.z);
        let p = &self.params;
        let pg = p.gas.pressure(v, state.v0);
        let cz = centroid_z(&state.r, &state.z);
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
        let (collapsed, ch, ct, jet) = match state.history.collapse {
            Some(c) => (state.status.is_end(), c.z_c, c.t_c, c.jet),
            // no NaN in outputs: before a collapse, the pole mid-point and the current time
            None => (
                state.status.is_end(),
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
            r_eq: (3.0 * v / (4.0 * PI)).cbrt(),
            r_eq_max: state.history.r_eq_max,
            r_eq_min: state.history.r_eq_min,
            kinetic_energy: ke,
            energy: ke + p.p_inf * v + p.gas.energy(v, state.v0)
                - p.gravity.map_or(0.0, |g| p.rho * g * v * (cz - p.z0)),
            collapsed,
            collapse_height: ch,
            collapse_time: ct,
            collapse_extrapolated: match state.history.collapse {
                Some(c) if c.projected => (c.t_c - state.t).max(0.0),
                _ => 0.0,
            },
            volume_min: 4.0 / 3.0 * PI * state.history.r_eq_min.0.powi(3),
            jet,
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
        let pg = p.gas.pressure(volume(&st.r, &st.z), st.v0);
        let mut qmax = 0.0f64;
        let mut rmax = 0.0f64;
        for i in 0..n {
            let pn = st.dphidn[i];
            let mut ps = 0.0;
            if i > 0 && i < n - 1 {
                let hm = (st.r[i] - st.r[i - 1]).hypot(st.z[i] - st.z[i - 1]);
                let hp = (st.r[i + 1] - st.r[i]).hypot(st.z[i + 1] - st.z[i]);
                ps = (hm * hm * st.phi[i + 1] - hp * hp * st.phi[i - 1]
                    + (hp * hp - hm * hm) * st.phi[i])
                    / (hm * hp * (hm + hp));
            }
            let s2 = ps * ps + pn * pn;
            qmax = qmax.max(s2.sqrt());
            rmax = rmax.max(dphi_dt(s2, p.p_inf, pg, p.rho, p.gravity, st.z[i], p.z0).abs());
        }
        (qmax, rmax)
    }
}

#[cfg(test)]
mod tests {
    use crate::model::{FluidModel, FluidParams, JetDirection, Status};
    use std::f64::consts::PI;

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
