//! The co-simulation master of bubble-cosim: participants (FMUs through the `fmi` crate, or the
//! same models in-process), the system built from a scene, interface mapping, coupling, outputs
//! and plots. The CLI is `src/main.rs`.
//!
//! Current state: the explicit schemes (the report's staggered scheme, fluid-first, Jacobi) and
//! serial implicit coupling with rollback (constant, Aitken or IQN-ILS acceleration); parallel
//! implicit coupling is not implemented yet and is refused with a message.

pub mod coupling;
pub mod fmu;
pub mod mapping;
pub mod output;
pub mod pack;
pub mod participant;
pub mod plot;
pub mod system;
pub mod xcheck;
