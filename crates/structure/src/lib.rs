//! Structure models of the coupled FE-BE bubble project: an axisymmetric finite-element model
//! ([`FeModel`]) and the Duncan & Zhang spring-backed membrane ([`MembraneModel`]), swappable behind
//! [`StructureSolver`]. No FMI types in the numerics; [`fmu`] holds the adapters to the FMI export
//! layer's model trait (used by `structure_fmu`, `membrane_fmu` and the master's in-process path).
//!
//! # Conventions (docs/PHYSICS.md, "Conventions" and "The structure")
//! - z up, axisymmetric about z; meridian plane (r, z), r >= 0. FE integrals are **per radian**
//!   (`r dr dz`): K, M, loads and energies are per radian (multiply by 2 pi for the full body).
//! - Wetted (interface) nodes are ordered from the axis outward (flat walls) or from the north pole
//!   to the south pole (sphere), at the undisturbed position.
//! - The absolute fluid pressure `P` acts on the wetted surface along the structure's **inward**
//!   normal. `vn`, `un` are positive along the **outward** normal (into the fluid).
//! - The structure is statically preloaded by `P_inf` in [`StructureSolver::initial_state`]
//!   (`K u0 = f(P_inf)`); the FE model then takes the full absolute pressure, so `P = P_inf` keeps
//!   it at rest. The membrane model is written for `P - P_inf` and its preloaded state is `w = 0`.
//!
//! # Example
//! ```
//! use structure::*;
//! // the Duncan-Zhang wall as FE or as the FD membrane, behind one trait
//! let (mesh, mats) = DzWallParams::default().mesh()?;
//! let use_fe = true;
//! let mut model: Box<dyn StructureSolver> = if use_fe {
//!     Box::new(FeModel::new(mesh, mats, FeParams { integration: Integration::BBar, ..Default::default() })?)
//! } else {
//!     Box::new(MembraneModel::new(MembraneParams::default())?)
//! };
//! let p_inf = 1.0;
//! let mut state = model.initial_state(p_inf)?;
//! let p = vec![p_inf + 0.1; model.n_interface()];
//! model.step(&mut state, 0.01, &p, &p)?;
//! let mut vn = vec![0.0; model.n_interface()];
//! model.normal_velocity(&state, &mut vn);
//! assert!(vn[0] < 0.0); // overpressure pushes the wall away from the fluid
//! # Ok::<(), StructureError>(())
//! ```
//!
//! # Current state
//! Supported: 4-node axisymmetric quadrilaterals (full 2x2, selective reduced, B-bar), consistent
//! mass, skyline LDL^T with reverse Cuthill-McKee ordering, Newmark-beta and generalised-alpha with
//! variable step and a cache of factorised effective matrices, static preload with the temporary
//! constraint of the free sphere's heave mode, layered-wall and spherical-shell generators, the FD
//! membrane. Not supported: damping matrices, nonlinear material or geometry, prescribed non-zero
//! displacements, hydrostatic variation of the preload.

// `!(x > 0.0)` is deliberate: it also rejects NaN. Index loops mirror the equations.
#![warn(missing_docs)]

pub mod element;
pub mod error;
pub mod fe;
pub mod fmu;
pub mod material;
pub mod membrane;
pub mod mesh;
pub mod newmark;
pub mod skyline;
pub mod stress;

pub use element::Integration;
pub use error::StructureError;
pub use fe::{FeModel, FeParams};
pub use material::Material;
pub use membrane::{MembraneModel, MembraneParams};
pub use mesh::{
    layered_wall, shima_wall, sphere_density_for_m_star, spherical_shell, DzWallParams,
    EdgeCondition, Layer, Mesh,
};
pub use newmark::{IntegratorParams, IntegratorStats, TimeScheme};

/// A structural model as seen by the coupling: interface nodes, preload, stepping, outputs.
pub trait StructureSolver {
    /// Number of wetted (interface) nodes.
    fn n_interface(&self) -> usize;
    /// r, z of the wetted nodes at the undisturbed position, in interface order.
    fn interface_nodes(&self) -> (&[f64], &[f64]);
    /// Mass per unit area behind each wetted node (for the fluid's locally reacting start condition).
    fn interface_mass_per_area(&self) -> Vec<f64>;
    /// Static preload under the uniform ambient pressure `p_inf`; the returned state is at rest.
    fn initial_state(&mut self, p_inf: f64) -> Result<StructureState, StructureError>;
    /// The ambient pressure applied suddenly at t = 0: undeformed and at rest, with the
    /// acceleration the load gives the mass (M a = R(p_inf)), so that the structure oscillates
    /// about its static preload (`structure.preload = "sudden"`, one reading of the report's start).
    /// A model written about its preloaded state (the membrane) has no such start.
    fn suddenly_loaded_state(&mut self, p_inf: f64) -> Result<StructureState, StructureError> {
        let _ = p_inf;
        Err(StructureError::Unsupported(
            "structure.preload = \"sudden\": this model is written about its preloaded state; use \"static\"",
        ))
    }
    /// Advance by `dt` with the absolute pressure at the wetted nodes at the start (`p_start`) and end
    /// (`p_end`) of the step. Newmark uses the load at the end of the step; generalised-alpha also
    /// uses the start. Pass the lagged pressure as `p_end` for a staggered scheme.
    fn step(
        &mut self,
        state: &mut StructureState,
        dt: f64,
        p_start: &[f64],
        p_end: &[f64],
    ) -> Result<(), StructureError>;
    /// The response of the wetted nodes' normal velocity at the end of a step of `dt` to a change
    /// `dp_end` of its end pressure, the step's start held (the step is linear in its load, so
    /// this is exact and the same for any start); `out.len() == n_interface()`.
    fn velocity_response(
        &mut self,
        dt: f64,
        dp_end: &[f64],
        out: &mut [f64],
    ) -> Result<(), StructureError>;
    /// [`StructureSolver::velocity_response`] of every unit pressure, column-major `n x n` into
    /// `out` (`n = n_interface()`, column `j` the response to `dp_end[j] = 1`), the same bits as
    /// `n` calls (which the default makes).
    fn velocity_response_matrix(&mut self, dt: f64, out: &mut [f64]) -> Result<(), StructureError> {
        let n = self.n_interface();
        fe::check_len("out", out.len(), n * n)?;
        let mut e = vec![0.0; n];
        for (j, column) in out.chunks_exact_mut(n).enumerate() {
            e[j] = 1.0;
            self.velocity_response(dt, &e, column)?;
            e[j] = 0.0;
        }
        Ok(())
    }
    /// Normal velocity of the wetted nodes (positive into the fluid); `out.len() == n_interface()`.
    fn normal_velocity(&self, state: &StructureState, out: &mut [f64]);
    /// Total normal displacement of the wetted nodes, preload included (positive into the fluid).
    fn normal_displacement(&self, state: &StructureState, out: &mut [f64]);
    /// `(strain, kinetic)` energy **per radian**, strain energy of the total displacement.
    fn energies(&self, state: &StructureState) -> (f64, f64);
    /// Preferred next step; `None` = no preference (implicit Newmark is unconditionally stable).
    fn dt_next(&self, state: &StructureState) -> Option<f64>;
}

/// Dynamic state: time and displacement, velocity, acceleration in the model's equation numbering.
#[derive(Debug, Clone, PartialEq)]
pub struct StructureState {
    /// Time.
    pub t: f64,
    /// Displacement (total, preload included).
    pub u: Vec<f64>,
    /// Velocity.
    pub v: Vec<f64>,
    /// Acceleration (the algorithmic acceleration for generalised-alpha).
    pub a: Vec<f64>,
}

const STATE_MAGIC: &[u8; 4] = b"SSTA";
const STATE_VERSION: u32 = 1;

impl StructureState {
    /// Serialise: magic `SSTA`, version u32, t, n u64, then u, v, a (little endian).
    pub fn to_bytes(&self) -> Vec<u8> {
        let n = self.u.len();
        let mut b = Vec::with_capacity(24 + 24 * n);
        b.extend_from_slice(STATE_MAGIC);
        b.extend_from_slice(&STATE_VERSION.to_le_bytes());
        b.extend_from_slice(&self.t.to_le_bytes());
        b.extend_from_slice(&(n as u64).to_le_bytes());
        for x in self.u.iter().chain(&self.v).chain(&self.a) {
            b.extend_from_slice(&x.to_le_bytes());
        }
        b
    }

    /// Inverse of [`StructureState::to_bytes`]; rejects wrong magic, version or length.
    pub fn from_bytes(b: &[u8]) -> Result<Self, StructureError> {
        if b.len() < 24 || &b[0..4] != STATE_MAGIC {
            return Err(StructureError::BadState("missing SSTA header".into()));
        }
        let version = u32::from_le_bytes(b[4..8].try_into().unwrap());
        if version != STATE_VERSION {
            return Err(StructureError::BadState(format!(
                "version {version}, this build reads version {STATE_VERSION}"
            )));
        }
        let t = f64::from_le_bytes(b[8..16].try_into().unwrap());
        let n = u64::from_le_bytes(b[16..24].try_into().unwrap()) as usize;
        let need = n.checked_mul(24).and_then(|x| x.checked_add(24));
        if need != Some(b.len()) {
            return Err(StructureError::BadState(format!(
                "length {} bytes does not match {n} unknowns",
                b.len()
            )));
        }
        let vals: Vec<f64> = b[24..]
            .chunks_exact(8)
            .map(|c| f64::from_le_bytes(c.try_into().unwrap()))
            .collect();
        Ok(Self {
            t,
            u: vals[..n].to_vec(),
            v: vals[n..2 * n].to_vec(),
            a: vals[2 * n..].to_vec(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn state_roundtrip_and_rejects() {
        let s = StructureState {
            t: 1.5,
            u: vec![1.0, -2.0],
            v: vec![3.0, 4.0],
            a: vec![5.0, 6.5],
        };
        let b = s.to_bytes();
        assert_eq!(StructureState::from_bytes(&b).unwrap(), s);
        let mut bad = b.clone();
        bad[4] = 9;
        assert!(StructureState::from_bytes(&bad)
            .unwrap_err()
            .to_string()
            .contains("version 9"));
        assert!(StructureState::from_bytes(&b[..b.len() - 1]).is_err());
        assert!(StructureState::from_bytes(b"nope").is_err());
    }
}
