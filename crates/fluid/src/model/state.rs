//! The integrated state ([`FluidState`]: geometry, potentials, time), the run's bookkeeping
//! beside it ([`RunHistory`]: extrema of the equivalent radius, the collapse record), the run
//! status and the byte serialisation of both (FMU states).

use super::collapse::Collapse;
use crate::error::SurfaceFailure;

/// Run status.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Status {
    /// Steps can continue.
    Running,
    /// The poles met (see [`Collapse`]).
    Collapsed,
    /// The equivalent radius fell below `r_eq_end * r_max`: the collapse reached its minimum
    /// volume (a vapour bubble, or a gas bubble compressed that far); measured, not projected.
    MinimumVolume,
    /// A node of the bubble reached the wall, the sphere or the structure (which one:
    /// the boundary); the state is the last one before the contact.
    Contact,
    /// The surface became invalid; the state is the last valid one.
    Failed(SurfaceFailure),
}

impl Status {
    /// A named end of the run (the poles met, minimum volume, contact): further steps are
    /// refused, the outputs are measured values.
    pub fn is_end(self) -> bool {
        matches!(
            self,
            Status::Collapsed | Status::MinimumVolume | Status::Contact
        )
    }
}

/// What a run has seen so far, beside the integrated state: the extrema of the equivalent radius
/// and the collapse record. The stepper only appends to it; nothing in it feeds back into the
/// time integration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RunHistory {
    /// Collapse, once the poles met (or projected after a surface failure).
    pub collapse: Option<Collapse>,
    /// Largest equivalent radius so far and its time.
    pub r_eq_max: (f64, f64),
    /// Smallest equivalent radius so far (the start included) and its time.
    pub r_eq_min: (f64, f64),
    /// Steps after which the surface was smoothed (scheduled or for a saw-tooth).
    pub smoothings: u64,
    /// Steps the error controller rejected and retried shorter (Bogacki-Shampine).
    pub rejected: u64,
}

impl RunHistory {
    /// The history of a run starting at time `t0` with equivalent radius `r_eq0`.
    pub fn new(r_eq0: f64, t0: f64) -> Self {
        RunHistory {
            collapse: None,
            r_eq_max: (r_eq0, t0),
            r_eq_min: (r_eq0, t0),
            smoothings: 0,
            rejected: 0,
        }
    }

    /// Note the equivalent radius `r_eq` at time `t` (a new extremum replaces the old one only
    /// when strictly beyond it).
    pub fn record_r_eq(&mut self, r_eq: f64, t: f64) {
        if r_eq > self.r_eq_max.0 {
            self.r_eq_max = (r_eq, t);
        }
        if r_eq < self.r_eq_min.0 {
            self.r_eq_min = (r_eq, t);
        }
    }
}

/// The evolving state: what the time integration reads and writes, plus the run's
/// [`RunHistory`] and status; cheap to clone (a few vectors of node values).
#[derive(Debug, Clone, PartialEq)]
pub struct FluidState {
    /// Time.
    pub t: f64,
    /// Bubble node radii, north to south pole.
    pub r: Vec<f64>,
    /// Bubble node heights.
    pub z: Vec<f64>,
    /// Potential on the bubble nodes.
    pub phi: Vec<f64>,
    /// `dphi/dn` on the bubble nodes (n into the bubble), consistent with `r, z, phi`.
    pub dphidn: Vec<f64>,
    /// Potential on all structure nodes (rigid or compliant).
    pub phi_struct: Vec<f64>,
    /// Interface potential at the previous step (finite-difference pressure).
    pub phi_if_prev: Vec<f64>,
    /// Interface absolute pressure.
    pub p_if: Vec<f64>,
    /// Interface normal velocity used in the last solve (positive into the fluid).
    pub vn: Vec<f64>,
    /// Initial bubble volume (gas law).
    pub v0: f64,
    /// Steps taken.
    pub steps: u64,
    /// Last step size.
    pub dt_last: f64,
    /// The error controller's next step (Bogacki-Shampine; the start's `dt_min` under Heun).
    pub dt_proposal: f64,
    /// Status.
    pub status: Status,
    /// The run's bookkeeping (not integrated).
    pub history: RunHistory,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn history_keeps_strict_extrema() {
        let mut h = RunHistory::new(0.4, 0.0);
        assert_eq!(h.collapse, None);
        assert_eq!((h.r_eq_max, h.r_eq_min), ((0.4, 0.0), (0.4, 0.0)));
        h.record_r_eq(0.5, 1.0);
        h.record_r_eq(0.5, 2.0); // equal: the first time stays
        h.record_r_eq(0.45, 3.0);
        assert_eq!(h.r_eq_max, (0.5, 1.0));
        assert_eq!(h.r_eq_min, (0.4, 0.0));
        h.record_r_eq(0.1, 4.0);
        h.record_r_eq(0.2, 5.0);
        assert_eq!(h.r_eq_min, (0.1, 4.0));
        assert_eq!(h.r_eq_max, (0.5, 1.0));
    }
}
