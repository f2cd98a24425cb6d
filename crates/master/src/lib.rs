//! The co-simulation master of bubble-cosim: participants (FMUs through the `fmi` crate, or the
//! same models in-process), the system built from a scene, interface mapping, coupling, outputs
//! and plots. The CLI is `src/main.rs`.
//!
//! The coupling schemes (explicit: the report's staggered scheme, fluid first, Jacobi; implicit:
//! serial and parallel with rollback, constant / Aitken / IQN-ILS acceleration) are in [`scheme`],
//! written once for any pair of participants; [`coupling`] runs them on the bubble system.

pub mod animate;
pub mod cleanup;
pub mod coupling;
pub mod error_estimate;
// FMU loading calls the FMI C functions of a loaded library: the master's only unsafe code.
#[allow(unsafe_code)]
pub mod fmu;
#[allow(unsafe_code)]
pub mod fmu3;
pub mod init_values;
pub mod loads;
pub mod mapping;
pub mod output;
pub mod pack;
pub mod pair;
pub mod participant;
pub mod plan;
pub mod plot;
pub mod run_dir;
pub mod scheme;
pub mod sweep;
pub mod system;
pub mod vtk;
pub mod xcheck;
