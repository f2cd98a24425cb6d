//! The interface Jacobian of one step: how the end-of-step interface pressure responds to the
//! interface normal velocity of the step (for the Jacobian coupling), from the system the step
//! factorised last.
//!
//! The step ends with a solve at the corrected bubble geometry, `phi_s = S_b phi_b + S_q q_s`
//! with `q_s = -vn` on the interface, and the pressure by the finite difference in time
//! (`PressureMethod::FiniteDifference`, Eq. 18 corrected):
//! `p = p_inf - rho (phi_s - phi_s,prev) / dt`. The potential of the last step `phi_s,prev` does
//! not depend on this step's input, so the direct response is
//!
//! `dp_i / dvn_j = (rho / dt) (S_q e_j)_i`,
//!
//! column j the solution for `phi_b = 0`, `q_s = e_j` with the LU factors the step already has,
//! all columns in one multi-column substitution ([`crate::bem::Bem::structure_response`]). The bubble's own response (its potential and nodes move by `O(dt)` through the
//! predictor's `dphi/dn`) is left out: relative to the direct term it is of the order of the
//! bubble's displacement in one step over its distance to the interface, which the tests measure
//! against finite differences of whole steps. This is the added-mass operator of
//! `crates/master/examples/added_mass.rs` (`p = A a_n` with `a_n = vn / dt`) at the step's geometry.

use super::params::PressureMethod;
use super::state::{FluidState, Status};
use super::FluidModel;
use crate::error::{FluidError, SurfaceFailure};

impl FluidModel {
    /// `jac[j * n + i] = dp_i / dvn_j` (column-major, `n = n_interface()`) for the step that
    /// ended at `state` (of length `state.dt_last`), the input held over the step. Refused for
    /// the `DphiDtSolve` pressure (its pressure responds to the slope of vn, not to its value)
    /// and before the first step.
    pub fn pressure_jacobian(
        &mut self,
        state: &FluidState,
        jac: &mut [f64],
    ) -> Result<(), FluidError> {
        let n = self.n_interface();
        if jac.len() != n * n {
            return Err(FluidError::InvalidInput(format!(
                "the Jacobian has {} entries, expected {n} x {n}",
                jac.len()
            )));
        }
        if self.params.pressure != PressureMethod::FiniteDifference {
            return Err(FluidError::InvalidInput(
                "the interface Jacobian is provided for pressure = \"difference\" (the default) only"
                    .into(),
            ));
        }
        if state.steps == 0 || state.status != Status::Running {
            return Err(FluidError::InvalidInput(
                "the interface Jacobian is that of the last step: there is none".into(),
            ));
        }
        if state.r.len() != self.nb || state.phi_struct.len() != self.rs.len() {
            return Err(FluidError::InvalidInput(
                "state does not belong to this model".into(),
            ));
        }
        let dt = state.dt_last;
        // The geometry of the step's last solve (cached: no new assembly, the factors kept).
        if crate::bem::degenerate_panel(&state.r, &state.z).is_some() {
            return Err(FluidError::InvalidSurface {
                reason: SurfaceFailure::NonFinite,
                t: state.t,
            });
        }
        self.bem.assemble(&state.r, &state.z);
        self.bem
            .factor(None)
            .map_err(|_| FluidError::InvalidSurface {
                reason: SurfaceFailure::SingularMatrix,
                t: state.t,
            })?;
        let ns = self.rs.len();
        let mut phi_s = vec![0.0; ns * ns];
        self.bem.structure_response(&mut phi_s);
        let scale = self.params.rho / dt;
        for j in 0..n {
            for i in 0..n {
                jac[j * n + i] = scale * phi_s[j * ns + i];
            }
        }
        Ok(())
    }
}

#[cfg(test)]
mod tests {
    use crate::model::{Boundary, FluidModel, FluidParams};

    /// The Jacobian against central differences of whole steps from the same state, on a
    /// compliant patch below a bubble: the response of every pressure to every velocity.
    #[test]
    fn the_pressure_jacobian_matches_finite_differences_of_a_step() {
        let mut m = FluidModel::new(FluidParams {
            bubble_panels: 16,
            z0: 1.5,
            boundary: Boundary::CompliantPatch {
                radius: 1.5,
                panels: 8,
            },
            ..FluidParams::default()
        })
        .unwrap();
        let n = m.n_interface();
        let mut st = m.initial_state(Some(&vec![2.0; n])).unwrap();
        let vn: Vec<f64> = (0..n).map(|i| 0.02 * (1.0 - i as f64 / n as f64)).collect();
        let zero = vec![0.0; n];
        for _ in 0..5 {
            let dt = m.dt_next(&st);
            m.step(&mut st, dt, &vn, &zero).unwrap();
        }
        let start = st.clone();
        let dt = m.dt_next(&st);
        m.step(&mut st, dt, &vn, &zero).unwrap();
        let mut jac = vec![0.0; n * n];
        m.pressure_jacobian(&st, &mut jac).unwrap();
        let eps = 1e-6;
        let (mut worst, mut largest) = (0.0f64, 0.0f64);
        for j in 0..n {
            let mut ends = [vec![], vec![]];
            for (k, sign) in [1.0, -1.0].into_iter().enumerate() {
                let mut s = start.clone();
                let mut v = vn.clone();
                v[j] += sign * eps;
                m.step(&mut s, dt, &v, &zero).unwrap();
                ends[k] = s.p_if.clone();
            }
            for i in 0..n {
                let fd = (ends[0][i] - ends[1][i]) / (2.0 * eps);
                worst = worst.max((fd - jac[j * n + i]).abs());
                largest = largest.max(fd.abs());
            }
        }
        // measured: largest 1.494e3, worst difference 1.5e-3 (1.0e-6 of it): the bubble's own
        // response left out is that small
        assert!(
            worst < 1e-5 * largest,
            "largest |dp/dvn| {largest:.4e}, worst difference {worst:.3e}"
        );
        assert!(largest > 1.0, "the response is the added mass over dt");
    }

    /// What an implicit window's iteration costs the fluid (docs/COUPLING.md, the wall time at
    /// M* = 226): repeated from the same start, a step whose input changes only in its slope (a
    /// linearly interpolated iterate) reassembles only at the corrector, the predictor's
    /// geometry depending on the start value alone; a changed start value (a held iterate)
    /// moves the predictor too: two assemblies. The Jacobian's columns are back-substitutions.
    #[test]
    fn an_iterate_costs_one_assembly_with_a_linear_input_and_two_with_a_held_one() {
        let mut m = crate::model::tests::patch_model();
        let n = m.n_interface();
        let mut st = m.initial_state(Some(&vec![2.0; n])).unwrap();
        let vn = vec![0.01; n];
        let zero = vec![0.0; n];
        for _ in 0..3 {
            let dt = m.dt_next(&st);
            m.step(&mut st, dt, &vn, &zero).unwrap();
        }
        let start = st.clone();
        let dt = m.dt_next(&start);
        let assemblies = |m: &mut FluidModel, value: f64, slope: f64| {
            let before = m.bem.stats();
            let mut s = start.clone();
            m.step(&mut s, dt, &vec![value; n], &vec![slope; n])
                .unwrap();
            let after = m.bem.stats();
            (
                after.assemblies - before.assemblies,
                after.solves - before.solves,
            )
        };
        // the window's first evaluation: the start value changed, predictor and corrector
        assert_eq!(assemblies(&mut m, 0.02, 0.0).0, 2);
        // later iterates with a linear input: the same start value, another slope
        for slope in [0.5, 0.7, 0.8] {
            assert_eq!(assemblies(&mut m, 0.02, slope).0, 1, "slope {slope}");
        }
        // held iterates: the start value is the iterate
        for value in [0.03, 0.035] {
            assert_eq!(assemblies(&mut m, value, 0.0).0, 2, "value {value}");
        }
        let mut s = start.clone();
        m.step(&mut s, dt, &vn, &zero).unwrap();
        let before = m.bem.stats();
        let mut jac = vec![0.0; n * n];
        m.pressure_jacobian(&s, &mut jac).unwrap();
        let after = m.bem.stats();
        assert_eq!(after.assemblies, before.assemblies);
        assert_eq!(after.factorizations, before.factorizations);
        assert_eq!(after.solves - before.solves, n as u64);
    }

    #[test]
    fn the_pressure_jacobian_needs_a_step() {
        let mut m = crate::model::tests::patch_model();
        let st = m.initial_state(None).unwrap();
        let mut jac = vec![0.0; 49];
        assert!(m.pressure_jacobian(&st, &mut jac).is_err());
        assert!(m.pressure_jacobian(&st, &mut [0.0; 3]).is_err());
    }
}
