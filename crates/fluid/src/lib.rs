// Index loops over several parallel node arrays read better than zipped iterators here.
//! Axisymmetric boundary-element model of a gas or vapour bubble near rigid or compliant
//! boundaries (Duncan & Zhang 1991; Milligan & Ziliacus), a plain numerics library. Only
//! [`fmu`], the adapter to the FMI export layer's model trait (used by `fluid_fmu` and the
//! master's in-process path), knows about FMI and scenes; the numerics modules never import it.
//!
//! # Conventions (one place; referenced by the modules)
//! - Cylindrical `(r, z)`, axisymmetric about z; **z points up**, gravity acts in **-z**.
//! - The bubble surface is a chain of nodes from the **north pole** (on the axis, top) to the
//!   **south pole**; straight panels between nodes; `phi` and `dphi/dn` linear on each panel
//!   (or, with [`Surface::Spline`], cubic splines through the nodes for all three; the
//!   structure and wall panels are always straight).
//! - The normal `n` points **out of the fluid** everywhere: into the bubble, into a sphere, down
//!   into a wall. For a chain ordered as above, `n = (dz/ds, -dr/ds)`.
//! - Structure normal velocity `vn` is **positive into the fluid**, so `dphi/dn = -vn` on the
//!   structure. Pressures are absolute.
//! - Elliptic integrals take the **parameter** `m = k^2`.
//! - Kernel and panel integrals are full ring integrals over `theta in [0, 2 pi)` (not per radian).
//! - Sphere boundaries are centred at `(0, -R_s)` (north pole at the origin); walls are `z = 0` with
//!   the fluid in `z > 0`.
//! - Integral equation: `alpha phi + int dG/dn phi dS = int G dphi/dn dS`, `alpha` from the rigid
//!   mode (see [`bem`]).
//! - Dynamic condition (gravity sign corrected): `Dphi/Dt = |grad phi|^2/2 + (P_inf - P_g)/rho - g (z - Z0)`.
//!   With gravity on, the hydrostatic variation along a structure is **not** applied: the interface
//!   pressure is `P_inf - rho dphi/dt` (the report's uniform preload assumption).
//!
//! # Supported
//! - Free field; rigid flat wall by image source or by panels to a finite radius (graded panels,
//!   closed with the analytic solid angle of the missing wall); rigid sphere; compliant patch in a
//!   rigid wall (image + patch panels); compliant sphere (dphi/dn = -vn from the caller).
//! - Polytropic gas or constant vapour pressure; energy-integral start or start at rest.
//! - Straight panels (the report) or cubic-spline bubble surfaces (fourth order; `kernel::spline`).
//! - Heun predictor-corrector with the report's step rule (the default), or Bogacki-Shampine
//!   3(2) with local error control ([`Integrator`], model/rk.rs); central-difference or periodic-spline
//!   tangential derivatives; optional 5-point smoothing and arc-length remeshing (off by default).
//! - Interface pressure by the corrected finite difference or by a `dphi/dt` solve (same LU).
//! - Initial interface pressure from the locally reacting condition `m d(phi_t)/dn = -rho phi_t`.
//! - Collapse detection (poles meet, interpolated `z_c`, `t_c`, jet direction), surface validity
//!   checks that keep the last valid state.
//! - A second model, [`spherical`] (`fluid.model = "spherical"`, docs/SPHERICAL.md): a spherical
//!   bubble with translation, the wall by its image, a structure by its panels alone, behind the
//!   same FMU interface.
//!
//! # Stepping contract
//! - [`FluidModel::step`] takes any `dt > 0`; [`FluidModel::dt_next`] proposes the report's rule
//!   plus two safeguards (`dt <= dPhi_max / max|Dphi/Dt|`, growth <= [`model::DT_GROWTH`] per
//!   step), see docs/validation/fluid.md sec. 9.
//! - Each step solves at the predicted and at the corrected state (plus one solve at the start
//!   when the interface input `vn` changed since the last solve, and one back-substitution for the
//!   `dphi/dt` pressure option). Bogacki-Shampine: three solves per attempt (two stages and the
//!   new surface, whose `dphi/dn` is the next step's first stage), attempts rejected by the
//!   error controller retried shorter within the call, which ends at `t + dt`; `dt_next` is
//!   the controller's proposal. The step loop does not allocate (tested with a counting allocator).
//! - When the poles meet, the state stays at the last pre-collapse state with
//!   [`Collapse`] (`t_c`, `z_c` interpolated in the step, jet direction); on an invalid surface the
//!   step returns [`FluidError::InvalidSurface`], the state stays at the last valid one and a
//!   projected collapse is recorded (`Collapse::projected`). Further steps return
//!   [`FluidError::Terminated`]. Outputs never contain NaN.
//!
//! # Not yet
//! - Jet impact / toroidal bubbles (the run ends when the poles meet).
//! - Moving (non-linearised) structure geometry: the structure block is computed once at the
//!   undisturbed position.
//! - Parallel assembly.

pub mod bem;
pub mod elliptic;
pub mod error;
pub mod fmu;
pub mod gas;
pub mod geometry;
pub mod image_model;
pub mod kernel;
pub mod landing;
pub mod linalg;
pub mod model;
pub mod quadrature;
pub mod rayleigh_plesset;
pub mod run;
pub mod spherical;

pub use error::{FluidError, SurfaceFailure};
pub use gas::GasModel;
pub use model::{
    interface_nodes, Body, Boundary, BubbleEnd, BubbleModel, Collapse, Diagnostics, FluidModel,
    FluidParams, FluidState, Integrator, JetDirection, PressureMethod, RunHistory, StartCondition,
    Status, StepReport, Surface, TangentialDerivative, WallModel,
};
pub use run::{run_uncoupled, HistoryRow, RunResult};
pub use spherical::{SphericalModel, SphericalState};
