//! The bubble model, one concern per file (private modules; the public items are re-exported
//! here): `params` (parameters, defaults, validation), `state` (the integrated state, the run
//! history beside it, the FMU bytes), `stepper` (Heun time stepping, Eqs. 14-15, the step rule
//! and the workspace), `rk` (the error-controlled Bogacki-Shampine 3(2) step), `collapse` (surface checks, pole meeting, projection), `end` (the named ends
//! and their `end_state` codes), `diagnostics`,
//! `boundaries` (structure nodes); here the model itself: setup, the initial state and the
//! interface outputs.

mod boundaries;
mod collapse;
mod diagnostics;
mod end;
mod linearise;
mod params;
mod rk;
mod state;
mod stepper;

pub use boundaries::{graded_wall, interface_nodes};
pub use collapse::{Collapse, JetDirection, IMMINENT, JET_RATIO};
pub use diagnostics::{kelvin_impulse_z, Diagnostics};
pub use end::{Body, BubbleEnd};
pub use params::{
    Boundary, BubbleModel, FluidParams, Integrator, PressureMethod, StartCondition, Surface,
    TangentialDerivative, WallModel, DT_MIN_RATIO, LENGTH, MAX_GAMMA, MAX_GAS_RATIO, MAX_PANELS,
    MIN_FROUDE, ODE_TOL, ODE_TOL_RANGE, R_EQ_END, SPHERE_SMOOTHING, SPHERE_SMOOTHING_EVERY, STEP,
    TOLERANCE, TOLERANCE_RANGE,
};
pub use rk::{Tableau, BOGACKI_SHAMPINE, DORMAND_PRINCE, FAC_MAX, FAC_MIN, SAFETY};
pub use state::{FluidState, RunHistory, Status};
pub use stepper::{StepReport, DT_GROWTH};

use crate::bem::Bem;
use crate::error::{FluidError, SurfaceFailure};
use crate::gas::dphi_dt;
use crate::geometry::volume_on;
use crate::kernel::PanelQuadrature;
pub(crate) use boundaries::structure_nodes;
use std::f64::consts::PI;
use stepper::{solve_into, Workspace};

/// The fluid model: immutable setup, the cached structure block, and the workspace.
#[derive(Debug, Clone)]
pub struct FluidModel {
    params: FluidParams,
    nb: usize,
    rs: Vec<f64>,
    zs: Vec<f64>,
    interface: bool,
    bem: Bem,
    work: Workspace,
}

impl FluidModel {
    /// Validate the parameters, build the boundary and precompute the structure block.
    pub fn new(params: FluidParams) -> Result<Self, FluidError> {
        params.validate()?;
        let nb = params.bubble_panels + 1;
        let (rs, zs, interface, image, closure) = structure_nodes(&params.boundary, params.r_max);
        let quad = PanelQuadrature::new(params.quadrature_tol, 8, 2.0);
        let mut bem = Bem::new(nb, &rs, &zs, image, closure, quad);
        if let Some(t) = params.threads {
            bem.set_threads(t);
        }
        bem.set_surface(params.surface);
        let work = Workspace::new(nb, rs.len());
        Ok(FluidModel {
            params,
            nb,
            rs,
            zs,
            interface,
            bem,
            work,
        })
    }

    /// The parameters.
    pub fn params(&self) -> &FluidParams {
        &self.params
    }

    /// The boundary-element work so far (assemblies, factorisations, solves).
    pub fn bem_stats(&self) -> crate::bem::BemStats {
        self.bem.stats()
    }

    /// Number of interface nodes (0 for rigid boundaries and the free field).
    pub fn n_interface(&self) -> usize {
        if self.interface {
            self.rs.len()
        } else {
            0
        }
    }

    /// `(r, z)` of the interface nodes: from the axis outward (patch) or from the north pole
    /// (sphere). Empty without an interface.
    pub fn interface_nodes(&self) -> (&[f64], &[f64]) {
        if self.interface {
            (&self.rs, &self.zs)
        } else {
            (&[], &[])
        }
    }

    /// `(r, z)` of all structure nodes (rigid ones included).
    pub fn structure_nodes(&self) -> (&[f64], &[f64]) {
        (&self.rs, &self.zs)
    }

    /// Initial state: spherical bubble, the start potential, the first solve, and the initial
    /// interface pressure from the locally reacting condition `m d(phi_t)/dn = -rho phi_t`
    /// (`interface_mass_per_area[j]` = m at interface node j; `None` = rigid, m -> infinity).
    pub fn initial_state(
        &mut self,
        interface_mass_per_area: Option<&[f64]>,
    ) -> Result<FluidState, FluidError> {
        let p = self.params.clone();
        let n = p.bubble_panels;
        let nif = self.n_interface();
        if let Some(m) = interface_mass_per_area {
            if m.len() != nif {
                return Err(FluidError::InvalidInput(format!(
                    "interface_mass_per_area has {} values, expected {nif}",
                    m.len()
                )));
            }
            if let Some(v) = m.iter().find(|v| !(v.is_finite() && **v >= 0.0)) {
                return Err(FluidError::InvalidInput(format!(
                    "interface mass per area {v}: must be finite and >= 0"
                )));
            }
        }
        let r: Vec<f64> = (0..=n)
            .map(|k| {
                if k == 0 || k == n {
                    0.0
                } else {
                    p.r0 * (PI * k as f64 / n as f64).sin()
                }
            })
            .collect();
        let z: Vec<f64> = (0..=n)
            .map(|k| p.z0 + p.r0 * (PI * k as f64 / n as f64).cos())
            .collect();
        let phi0 = match p.start {
            StartCondition::AtRest => 0.0,
            StartCondition::EnergyIntegral => {
                -p.r0 * p.gas.energy_start_speed(p.rho, p.p_inf, p.r0, p.r_max)
            }
        };
        let phi = vec![phi0; n + 1];
        let v0 = volume_on(p.surface, &r, &z);
        let req0 = crate::geometry::equivalent_radius(v0);
        let ns = self.rs.len();
        let mut st = FluidState {
            t: 0.0,
            r,
            z,
            phi,
            dphidn: vec![0.0; n + 1],
            phi_struct: vec![0.0; ns],
            phi_if_prev: vec![0.0; nif],
            p_if: vec![p.p_inf; nif],
            vn: vec![0.0; nif],
            v0,
            steps: 0,
            // the step rule ramps up from the minimum step (a start at rest has zero speed but
            // the largest acceleration)
            dt_last: p.dt_min(),
            dt_proposal: p.dt_min(),
            status: Status::Running,
            history: RunHistory::new(req0, 0.0),
        };
        self.work.q_s.iter_mut().for_each(|v| *v = 0.0);
        solve_into(
            &mut self.bem,
            &st.r,
            &st.z,
            &st.phi,
            &self.work.q_s,
            &mut st.dphidn,
            &mut st.phi_struct,
        )
        .map_err(|reason| FluidError::InvalidSurface { reason, t: 0.0 })?;
        if p.integrator.tableau().is_some() {
            st.dt_proposal = self.first_step(&st);
        }
        if nif > 0 {
            st.phi_if_prev.copy_from_slice(&st.phi_struct);
            // phi_t on the bubble (Eq. 11 with gravity), Robin data on the interface
            self.work
                .rates
                .eval(&p, &st.r, &st.z, &st.phi, &st.dphidn, st.v0);
            let pg = p.gas.pressure(v0, v0);
            let mut phit_b = vec![0.0; n + 1];
            for i in 0..=n {
                let s2 = self.work.rates.speed2[i];
                phit_b[i] = dphi_dt(s2, p.p_inf, pg, p.rho, p.gravity, st.z[i], p.z0) - s2;
            }
            let beta: Vec<f64> = match interface_mass_per_area {
                None => vec![0.0; nif],
                Some(m) => m
                    .iter()
                    .map(|&mj| p.rho / mj.max(1e-12 * p.rho * p.r_max))
                    .collect(),
            };
            self.bem
                .factor(Some(&beta))
                .map_err(|_| FluidError::InvalidSurface {
                    reason: SurfaceFailure::SingularMatrix,
                    t: 0.0,
                })?;
            let mut qb = vec![0.0; n + 1];
            let mut phit_s = vec![0.0; ns];
            self.bem
                .solve(&phit_b, &vec![0.0; ns], &mut qb, &mut phit_s);
            for j in 0..nif {
                st.p_if[j] = p.p_inf - p.rho * phit_s[j];
            }
            // restore the Neumann factorisation for later use of the factors
            self.bem
                .factor(None)
                .map_err(|_| FluidError::InvalidSurface {
                    reason: SurfaceFailure::SingularMatrix,
                    t: 0.0,
                })?;
        }
        Ok(st)
    }

    /// Absolute pressure at the interface nodes.
    pub fn interface_pressure<'a>(&self, state: &'a FluidState) -> &'a [f64] {
        &state.p_if
    }

    /// Interface potential.
    pub fn interface_phi<'a>(&self, state: &'a FluidState) -> &'a [f64] {
        if self.interface {
            &state.phi_struct
        } else {
            &[]
        }
    }

    /// Copy of the bubble profile `(r, z)`, north to south pole.
    pub fn bubble_profile(&self, state: &FluidState) -> (Vec<f64>, Vec<f64>) {
        (state.r.clone(), state.z.clone())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A 12-panel bubble over a 6-panel compliant patch (also the linearisation's fixture).
    pub(super) fn patch_model() -> FluidModel {
        FluidModel::new(FluidParams {
            bubble_panels: 12,
            z0: 1.0,
            boundary: Boundary::CompliantPatch {
                radius: 1.0,
                panels: 6,
            },
            ..FluidParams::default()
        })
        .unwrap()
    }

    #[test]
    fn construction_validates_and_sizes_the_interface() {
        let e = FluidModel::new(FluidParams {
            rho: -1.0,
            ..FluidParams::default()
        });
        assert!(matches!(
            e,
            Err(FluidError::InvalidParameter { field: "rho", .. })
        ));
        let m = patch_model();
        assert_eq!(m.n_interface(), 7);
        assert_eq!(m.interface_nodes().0.len(), 7);
        assert_eq!(m.structure_nodes().0.len(), 7);
        let free = FluidModel::new(FluidParams::default()).unwrap();
        assert_eq!(free.n_interface(), 0);
        assert!(free.interface_nodes().0.is_empty());
    }

    #[test]
    fn initial_state_of_a_patch() {
        let mut m = patch_model();
        assert!(m.initial_state(Some(&[1.0; 3])).is_err());
        assert!(m.initial_state(Some(&[-1.0; 7])).is_err());
        let st = m.initial_state(Some(&[0.5; 7])).unwrap();
        assert_eq!((st.r.len(), st.phi_struct.len(), st.p_if.len()), (13, 7, 7));
        assert_eq!((st.t, st.steps, st.status), (0.0, 0, Status::Running));
        assert_eq!(st.history.collapse, None);
        assert_eq!(st.dt_last, m.params().dt_min());
        assert_eq!(m.interface_pressure(&st), &st.p_if[..]);
        assert_eq!(m.interface_phi(&st), &st.phi_struct[..]);
        let (r, z) = m.bubble_profile(&st);
        assert_eq!((r, z), (st.r.clone(), st.z.clone()));
        // the rigid start: interface pressure from the same state, different mass
        let rigid = m.initial_state(None).unwrap();
        assert_eq!(rigid.r, st.r);
        assert_ne!(rigid.p_if, st.p_if);
    }

    /// A degenerate bubble panel (two coincident nodes) is refused before assembly as a
    /// non-finite surface at the state's time (the error once said `t = NaN`, and the
    /// assembly of a zero-length panel could loop forever in the kernel).
    #[test]
    fn a_degenerate_panel_is_refused_at_the_state_time() {
        let mut m = patch_model();
        let mut st = m.initial_state(None).unwrap();
        st.t = 0.25;
        st.r[3] = st.r[2];
        st.z[3] = st.z[2];
        let vn = [1e-3; 7];
        let e = m.step(&mut st, 1e-3, &vn, &[0.0; 7]).unwrap_err();
        assert_eq!(
            e,
            FluidError::InvalidSurface {
                reason: SurfaceFailure::NonFinite,
                t: 0.25
            }
        );
        assert!(!e.to_string().contains("NaN"), "{e}");
        assert_eq!(crate::bem::degenerate_panel(&st.r, &st.z), Some(2));
        assert_eq!(crate::bem::degenerate_panel(&[0.0, 1.0], &[0.0, 0.0]), None);
        assert_eq!(
            crate::bem::degenerate_panel(&[0.0, 1e-300], &[0.0, 0.0]),
            Some(0)
        );
        assert_eq!(
            crate::bem::degenerate_panel(&[0.0, f64::NAN], &[0.0, 0.0]),
            Some(0)
        );
    }

    #[test]
    fn step_rejects_bad_input_and_ended_runs() {
        let mut m = patch_model();
        let mut st = m.initial_state(None).unwrap();
        let z = [0.0; 7];
        let inval =
            |r: Result<StepReport, FluidError>| matches!(r, Err(FluidError::InvalidInput(_)));
        assert!(inval(m.step(&mut st, 1e-3, &z[..3], &z)));
        assert!(inval(m.step(&mut st, 0.0, &z, &z)));
        assert!(inval(m.step(&mut st, f64::NAN, &z, &z)));
        assert!(inval(m.step(&mut st, 1e-3, &[f64::INFINITY; 7], &z)));
        let mut other = FluidModel::new(FluidParams::default())
            .unwrap()
            .initial_state(None)
            .unwrap();
        assert!(inval(m.step(&mut other, 1e-3, &z, &z)));
        // nothing was changed by the rejected calls
        assert_eq!(st, m.initial_state(None).unwrap());
        m.step(&mut st, 1e-3, &z, &z).unwrap();
        st.status = Status::Collapsed;
        assert!(matches!(
            m.step(&mut st, 1e-3, &z, &z),
            Err(FluidError::Terminated(_))
        ));
        st.status = Status::Failed(SurfaceFailure::WallCrossing);
        assert!(matches!(
            m.step(&mut st, 1e-3, &z, &z),
            Err(FluidError::Terminated(_))
        ));
    }
}
