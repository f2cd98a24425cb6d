//! The two fluid models behind the one adapter (`fluid.model`): [`Bubble`] dispatches what
//! [`FluidAdapter`] asks of a model to the boundary-element [`FluidModel`] or the
//! [`SphericalModel`]; [`BubbleState`] is the state of either.

use super::*;
use crate::error::FluidError;
use crate::spherical::{SphericalModel, SphericalState};
use crate::Status;
use fmi2_slave::adapter::check_array;

/// The model of one instance (boxed: the models differ in size, the enum is held once).
#[derive(Debug, Clone)]
pub(super) enum Bubble {
    Boundary(Box<FluidModel>),
    Spherical(Box<SphericalModel>),
}

/// The state of either model (inside the FMU state, tag 1 or 2: `adapter.rs`).
#[derive(Debug, Clone, PartialEq)]
pub enum BubbleState {
    /// Of the boundary-element model.
    Boundary(FluidState),
    /// Of the spherical model.
    Spherical(SphericalState),
}

fn mismatch() -> FluidError {
    FluidError::InvalidInput("the state belongs to the other fluid model".into())
}

impl BubbleState {
    /// Time of the state.
    pub fn t(&self) -> f64 {
        match self {
            BubbleState::Boundary(s) => s.t,
            BubbleState::Spherical(s) => s.t,
        }
    }

    pub(super) fn set_t(&mut self, t: f64) {
        match self {
            BubbleState::Boundary(s) => s.t = t,
            BubbleState::Spherical(s) => s.t = t,
        }
    }

    /// Run status.
    pub fn status(&self) -> Status {
        match self {
            BubbleState::Boundary(s) => s.status,
            BubbleState::Spherical(s) => s.status,
        }
    }

    /// The structure potential (all structure nodes).
    pub fn phi_struct(&self) -> &[f64] {
        match self {
            BubbleState::Boundary(s) => &s.phi_struct,
            BubbleState::Spherical(s) => &s.phi_struct,
        }
    }

    /// The model's name, for messages.
    fn model_name(&self) -> &'static str {
        match self {
            BubbleState::Boundary(_) => "boundary_element",
            BubbleState::Spherical(_) => "spherical",
        }
    }
}

impl Bubble {
    /// Build the model `p.model` selects.
    pub(super) fn new(p: FluidParams) -> Result<Self, FluidError> {
        Ok(match p.model {
            BubbleModel::BoundaryElement => Bubble::Boundary(Box::new(FluidModel::new(p)?)),
            BubbleModel::Spherical => Bubble::Spherical(Box::new(SphericalModel::new(p)?)),
        })
    }

    fn model_name(&self) -> &'static str {
        match self {
            Bubble::Boundary(_) => "boundary_element",
            Bubble::Spherical(_) => "spherical",
        }
    }

    pub(super) fn initial_state(
        &mut self,
        mass: Option<&[f64]>,
    ) -> Result<BubbleState, FluidError> {
        Ok(match self {
            Bubble::Boundary(m) => BubbleState::Boundary(m.initial_state(mass)?),
            Bubble::Spherical(m) => BubbleState::Spherical(m.initial_state(mass)?),
        })
    }

    pub(super) fn n_structure(&self) -> usize {
        match self {
            Bubble::Boundary(m) => m.structure_nodes().0.len(),
            Bubble::Spherical(m) => m.structure_nodes().0.len(),
        }
    }

    pub(super) fn diagnostics(&self, s: &BubbleState) -> Option<Diagnostics> {
        match (self, s) {
            (Bubble::Boundary(m), BubbleState::Boundary(s)) => Some(m.diagnostics(s)),
            (Bubble::Spherical(m), BubbleState::Spherical(s)) => Some(m.diagnostics(s)),
            _ => None,
        }
    }

    pub(super) fn bubble_profile(&self, s: &BubbleState) -> Option<(Vec<f64>, Vec<f64>)> {
        match (self, s) {
            (Bubble::Boundary(m), BubbleState::Boundary(s)) => Some(m.bubble_profile(s)),
            (Bubble::Spherical(m), BubbleState::Spherical(s)) => Some(m.bubble_profile(s)),
            _ => None,
        }
    }

    pub(super) fn interface_pressure<'a>(&self, s: &'a BubbleState) -> &'a [f64] {
        match s {
            BubbleState::Boundary(s) => &s.p_if,
            BubbleState::Spherical(s) => &s.p_if,
        }
    }

    pub(super) fn dt_next(&self, s: &BubbleState) -> f64 {
        match (self, s) {
            (Bubble::Boundary(m), BubbleState::Boundary(s)) => m.dt_next(s),
            (Bubble::Spherical(m), BubbleState::Spherical(s)) => m.dt_next(s),
            _ => 0.0,
        }
    }

    pub(super) fn end_of(&self, status: Status) -> Option<BubbleEnd> {
        match self {
            Bubble::Boundary(m) => m.end_of(status),
            Bubble::Spherical(m) => m.end_of(status),
        }
    }

    /// One step; the sub-steps it took (more than one after the error controller's retries).
    pub(super) fn step(
        &mut self,
        s: &mut BubbleState,
        dt: f64,
        vn: &[f64],
        slope: &[f64],
    ) -> Result<u32, FluidError> {
        match (self, s) {
            // the error controller's retries are sub-steps too (for the Jacobian's refusal)
            (Bubble::Boundary(m), BubbleState::Boundary(s)) => {
                m.step(s, dt, vn, slope).map(|rep| rep.substeps)
            }
            (Bubble::Spherical(m), BubbleState::Spherical(s)) => {
                m.step(s, dt, vn, slope).map(|()| 1)
            }
            _ => Err(mismatch()),
        }
    }

    /// `dp/dvn` of the last step: the boundary-element model's linearised step
    /// (`fluid::model::linearise`) or the spherical model's (`fluid::spherical::jacobian`).
    pub(super) fn pressure_jacobian(
        &mut self,
        s: &BubbleState,
        jac: &mut [f64],
    ) -> Result<(), FluidError> {
        match (self, s) {
            (Bubble::Boundary(m), BubbleState::Boundary(s)) => m.pressure_jacobian(s, jac),
            (Bubble::Spherical(m), BubbleState::Spherical(s)) => m.pressure_jacobian(s, jac),
            _ => Err(mismatch()),
        }
    }

    /// Every node field of the state at once (`phi_b`, `vn_b`, `speed_b` of `n_b` bubble nodes,
    /// `phi_if`, `speed_if` of `n_if` interface nodes): the spherical model's motion is solved
    /// once for all of them, not once per value.
    pub(super) fn fields(&self, s: &BubbleState, n_b: usize, n_if: usize) -> NodeFields {
        let mut f = NodeFields::zeros(n_b, n_if);
        match (self, s) {
            (Bubble::Boundary(m), BubbleState::Boundary(s)) => {
                for k in 0..n_b {
                    f.phi_b[k] = s.phi[k];
                    f.vn_b[k] = -s.dphidn[k];
                    f.speed_b[k] = m.bubble_speed(s, k);
                }
                let phi_if = m.interface_phi(s);
                for i in 0..n_if {
                    f.phi_if[i] = phi_if.get(i).copied().unwrap_or(0.0);
                    f.speed_if[i] = m.interface_speed(s, i);
                }
            }
            (Bubble::Spherical(m), BubbleState::Spherical(s)) => {
                let motion = m.motion_of(s);
                for k in 0..n_b {
                    (f.phi_b[k], f.vn_b[k], f.speed_b[k]) = m.node_fields(s, &motion, k);
                }
                for i in 0..n_if {
                    if i < m.n_interface() {
                        f.phi_if[i] = s.phi_struct[i];
                    }
                    f.speed_if[i] = m.interface_speed(s, i);
                }
            }
            _ => {}
        }
        f
    }

    /// The state's sizes and values against this model (a restored state).
    pub(super) fn check(&self, s: &BubbleState, n_b: usize, n_if: usize) -> Result<(), String> {
        if self.model_name() != s.model_name() {
            return Err(format!(
                "the state is of the {} fluid model, this FMU runs the {} model",
                s.model_name(),
                self.model_name()
            ));
        }
        check_state_values(s, n_b, n_if, self.n_structure())?;
        match (self, s) {
            (Bubble::Boundary(m), BubbleState::Boundary(f)) => m.check_physical(f),
            _ => Ok(()),
        }
    }
}

/// The node fields of one state (the outputs `phi_b`, `vn_b`, `speed_b`, `phi_if`, `speed_if`).
#[derive(Debug, Clone, PartialEq)]
pub(super) struct NodeFields {
    phi_b: Vec<f64>,
    vn_b: Vec<f64>,
    speed_b: Vec<f64>,
    phi_if: Vec<f64>,
    speed_if: Vec<f64>,
}

impl NodeFields {
    /// All zero (the fields before initialisation).
    pub(super) fn zeros(n_b: usize, n_if: usize) -> Self {
        NodeFields {
            phi_b: vec![0.0; n_b],
            vn_b: vec![0.0; n_b],
            speed_b: vec![0.0; n_b],
            phi_if: vec![0.0; n_if],
            speed_if: vec![0.0; n_if],
        }
    }

    /// The value of field `key` at node `i` (0 for a key that is no node field).
    pub(super) fn get(&self, key: Var, i: usize) -> f64 {
        match key {
            Var::PhiB => self.phi_b[i],
            Var::VnB => self.vn_b[i],
            Var::SpeedB => self.speed_b[i],
            Var::PhiIf => self.phi_if[i],
            Var::SpeedIf => self.speed_if[i],
            _ => 0.0,
        }
    }
}

/// Lengths and finite values of a state (`n_s` structure nodes).
pub(super) fn check_state_values(
    s: &BubbleState,
    n_b: usize,
    n_if: usize,
    n_s: usize,
) -> Result<(), String> {
    match s {
        BubbleState::Boundary(f) => {
            let h = &f.history;
            let scalars = [
                f.t,
                f.v0,
                f.dt_last,
                f.dt_proposal,
                h.r_eq_max.0,
                h.r_eq_max.1,
                h.r_eq_min.0,
                h.r_eq_min.1,
            ];
            check_array("the fluid state's scalars", &scalars, scalars.len())?;
            if let Some(c) = &h.collapse {
                check_array("the collapse time and height", &[c.t_c, c.z_c], 2)?;
            }
            for (name, xs, n) in [
                ("r_b", &f.r, n_b),
                ("z_b", &f.z, n_b),
                ("phi", &f.phi, n_b),
                ("dphi/dn", &f.dphidn, n_b),
                ("the interface potential", &f.phi_if_prev, n_if),
                ("p", &f.p_if, n_if),
                ("the interface velocity", &f.vn, n_if),
            ] {
                check_array(name, xs, n)?;
            }
            check_array("the structure potential", &f.phi_struct, n_s)
        }
        BubbleState::Spherical(f) => {
            let h = &f.history;
            let scalars = [
                f.t,
                f.y[0],
                f.y[1],
                f.y[2],
                f.y[3],
                f.v0,
                f.dt_next,
                f.dt_last,
                f.h_last,
                h.r_eq_max.0,
                h.r_eq_max.1,
                h.r_eq_min.0,
                h.r_eq_min.1,
            ];
            check_array("the spherical state's scalars", &scalars, scalars.len())?;
            if !(f.y[0] > 0.0 && f.v0 > 0.0) {
                return Err("the spherical state's radius and volume must be > 0".into());
            }
            if let Some(c) = &h.collapse {
                check_array("the collapse time and height", &[c.t_c, c.z_c], 2)?;
            }
            check_array("p", &f.p_if, n_if)?;
            check_array("the interface velocity", &f.vn, n_if)?;
            check_array("the structure potential", &f.phi_struct, n_s)
        }
    }
}
