//! `[numerics]`, `[time]`, `[coupling]`, `[output]`: how a run steps, couples and writes.

use super::*;

/// Tangential derivative on the bubble (docs/PHYSICS.md, "Tangential derivative").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Tangential {
    /// Central differences in arc length, as in the report (default).
    #[default]
    Central,
    /// Cubic spline in arc length.
    Spline,
}

/// The bubble surface between its nodes (fluid::geometry::Surface).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SurfaceKind {
    /// Straight panels, phi and dphi/dn linear on each, as in the report (default).
    #[default]
    Linear,
    /// Cubic splines through the nodes for position, phi and dphi/dn (docs/PERFORMANCE.md).
    Spline,
}

impl SurfaceKind {
    /// True for the default, straight panels.
    pub fn is_linear(&self) -> bool {
        *self == SurfaceKind::Linear
    }
}

/// Structure pressure from the fluid (docs/PHYSICS.md, "Interface pressure").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Pressure {
    /// Eq. 18 corrected: backward difference of phi in time (default).
    #[default]
    Difference,
    /// Solve the integral equation for dphi/dt each step.
    DphidtSolve,
}

/// The fluid's time integrator.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Integrator {
    /// Heun predictor-corrector with the step rule of `dphi_max` (the report; default).
    #[default]
    Heun,
    /// Bogacki-Shampine 3(2) with the local error below `tolerance`.
    BogackiShampine,
    /// Dormand-Prince 5(4) with the local error below `tolerance`.
    DormandPrince,
}

impl Integrator {
    fn is_heun(&self) -> bool {
        *self == Integrator::Heun
    }
}

/// `[numerics]`: all defaulted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Numerics {
    /// A named resolution, `"draft"`, `"standard"` or `"fine"` (default none: the defaults, as
    /// `"standard"`). It fills in the fluid's resolution and step keys the scene leaves out
    /// (`scene::Preset`, docs/ACCURACY.md); keys written in the scene or set by `--set` win.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub preset: Option<crate::Preset>,
    /// `dPhi_max` of the step rule `dt = dPhi_max / (1 + q_max^2/2)` (default 0.01, > 0).
    #[serde(default = "d_001")]
    pub dphi_max: f64,
    /// Largest step (default 0.01, > 0).
    #[serde(default = "d_001")]
    pub dt_max: f64,
    /// Default `"heun"` (with `dphi_max`); `"bogacki_shampine"` or `"dormand_prince"` (with
    /// `tolerance`). Written
    /// into the effective scene only when not the default, so that the scenes (and sweep case
    /// ids) of Heun runs are those from before the key existed.
    #[serde(default, skip_serializing_if = "Integrator::is_heun")]
    pub integrator: Integrator,
    /// Local error tolerance of `"bogacki_shampine"` and `"dormand_prince"`, relative to the bubble's equivalent radius
    /// and its largest potential (default 1e-4, within [1e-8, 0.1]; written out when not the
    /// default).
    #[serde(default = "d_tolerance", skip_serializing_if = "is_default_tolerance")]
    pub tolerance: f64,
    /// Smallest step is `dt_max / dt_min_ratio` (default 1e5, >= 1; the report's 200 clamps the
    /// last steps of a collapse far above what the step rule asks).
    #[serde(default = "d_dt_min_ratio")]
    pub dt_min_ratio: f64,
    /// Left out: the surface's own, `"central"` for linear panels and `"spline"` for splines
    /// ([`Numerics::tangential`]; a loaded scene has it resolved, so its effective TOML names it).
    #[serde(
        default,
        rename = "tangential",
        skip_serializing_if = "Option::is_none"
    )]
    pub tangential_key: Option<Tangential>,
    /// Default `"linear"` (not written out when linear, so that the effective scenes of linear
    /// runs, and the sweep case ids hashed from them, are those from before the key).
    #[serde(default, skip_serializing_if = "SurfaceKind::is_linear")]
    pub surface: SurfaceKind,
    /// Five-point smoothing every this many steps, 0 = off (default 0).
    #[serde(default)]
    pub smoothing_interval: u32,
    /// Arc-length remeshing of the bubble each step (default false).
    #[serde(default)]
    pub remesh: bool,
    /// Smoothing where it is needed: five-point smoothing every 5 steps while the bubble is within
    /// this relative deviation of a sphere and below half its largest radius (default 0.01;
    /// 0 = never).
    #[serde(default = "d_sphere_smoothing")]
    pub sphere_smoothing: f64,
    /// The collapse ends, "minimum volume reached", when the equivalent radius falls below this
    /// fraction of `bubble.r_max` (default 0.01; 0 = never).
    #[serde(default = "d_r_eq_end")]
    pub r_eq_end: f64,
    /// Default `"difference"`.
    #[serde(default)]
    pub pressure: Pressure,
    /// `"limited"` (default): the report's rule plus the fluid model's two extra limits (rate of
    /// Dphi/Dt, growth by 1.25 per step from dt_min); `"report"`: the report's rule alone.
    #[serde(default)]
    pub step_rule: StepRule,
    /// Threads of one boundary-element assembly, 0 = the process's pool size (the cores, or
    /// `BUBBLE_COSIM_THREADS`; default 0). Results do not depend on it (docs/FMI_HOSTS.md).
    #[serde(default)]
    pub threads: u32,
    /// Target error of the regular panel rules, relative (default 1e-10, within [1e-10, 1e-4]):
    /// the rule's order falls with the distance to the panel so that its error model stays below
    /// this (fluid::kernel).
    #[serde(default = "d_quadrature_tol")]
    pub quadrature_tol: f64,
    /// Relative error per step of the spherical fluid model's adaptive ODE integrator (default
    /// 1e-9, within [1e-12, 1e-3]; the boundary-element model does not use it).
    #[serde(default = "d_ode_tol", skip_serializing_if = "is_default_ode_tol")]
    pub ode_tol: f64,
}

fn is_on(b: &bool) -> bool {
    *b
}

fn is_default_tolerance(t: &f64) -> bool {
    *t == d_tolerance()
}

fn d_tolerance() -> f64 {
    1e-4
}

fn d_sphere_smoothing() -> f64 {
    0.01
}

fn d_dt_min_ratio() -> f64 {
    1e5
}

fn d_r_eq_end() -> f64 {
    0.01
}

fn d_quadrature_tol() -> f64 {
    1e-10
}

/// Written out only when not the default (the effective scenes of other runs stay as before).
fn is_default_ode_tol(t: &f64) -> bool {
    *t == d_ode_tol()
}

fn d_ode_tol() -> f64 {
    1e-9
}

/// The fluid's step rule.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum StepRule {
    /// The report's rule with the extra limits of the fluid model.
    #[default]
    Limited,
    /// `dt = dPhi_max / (1 + q_max^2/2)` clamped to `[dt_min, dt_max]`, as in the report.
    Report,
}

impl Default for Numerics {
    fn default() -> Self {
        Numerics {
            preset: None,
            dphi_max: d_001(),
            dt_max: d_001(),
            integrator: Integrator::default(),
            tolerance: d_tolerance(),
            dt_min_ratio: d_dt_min_ratio(),
            tangential_key: Some(Tangential::Central),
            surface: SurfaceKind::default(),
            smoothing_interval: 0,
            remesh: false,
            sphere_smoothing: d_sphere_smoothing(),
            r_eq_end: d_r_eq_end(),
            pressure: Pressure::default(),
            step_rule: StepRule::default(),
            threads: 0,
            quadrature_tol: d_quadrature_tol(),
            ode_tol: d_ode_tol(),
        }
    }
}

impl Numerics {
    /// The tangential derivative: the key's, or the surface's own (central differences beside
    /// straight panels, the spline beside splines: the node velocities then have the surface's
    /// order).
    pub fn tangential(&self) -> Tangential {
        self.tangential_key.unwrap_or(match self.surface {
            SurfaceKind::Linear => Tangential::Central,
            SurfaceKind::Spline => Tangential::Spline,
        })
    }

    /// Smallest step `dt_max / dt_min_ratio`.
    pub fn dt_min(&self) -> f64 {
        self.dt_max / self.dt_min_ratio
    }
}

/// `[time]`: all defaulted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Time {
    /// End time if the collapse has not ended the run before (default 3.0, > 0).
    #[serde(default = "d_t_end")]
    pub t_end: f64,
    /// Step limit (default 100000, >= 1).
    #[serde(default = "d_max_steps")]
    pub max_steps: u64,
}

impl Default for Time {
    fn default() -> Self {
        Time {
            t_end: d_t_end(),
            max_steps: d_max_steps(),
        }
    }
}

/// Coupling scheme of the master (docs/ARCHITECTURE.md, "The coupling seam").
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Scheme {
    /// Staggered Gauss-Seidel, structure first with the pressure lagged one step: the report's
    /// scheme (docs/ARCHITECTURE.md, "One coupled step, hop by hop"). First order in the step
    /// and unstable past an added-mass ratio of about 1 (docs/COUPLING.md), so not the default.
    SerialExplicit,
    /// Staggered Gauss-Seidel, fluid first with the structure velocity of the last step.
    SerialExplicitFluidFirst,
    /// Jacobi: both participants step from the same old interface data.
    ParallelExplicit,
    /// Iterated Gauss-Seidel with rollback: the default, with Newton's iterations on the
    /// participants' Jacobians (`iqn_jacobian`), tolerance 1e-4 and the quadratic first guess,
    /// whose coupling error is below every preset's discretisation error (docs/COUPLING.md,
    /// "The default coupling").
    #[default]
    SerialImplicit,
    /// Iterated Jacobi with rollback.
    ParallelImplicit,
}

impl Scheme {
    /// True for the iterated schemes.
    pub fn is_implicit(self) -> bool {
        matches!(self, Scheme::SerialImplicit | Scheme::ParallelImplicit)
    }
}

/// Acceleration of implicit coupling iterations.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Acceleration {
    /// Plain fixed-point iteration (default).
    #[default]
    None,
    /// Constant under-relaxation by `relaxation`.
    Constant,
    /// Aitken dynamic relaxation, starting from `relaxation`.
    Aitken,
    /// Interface quasi-Newton, inverse least squares (`reuse`, `filter`).
    IqnIls,
    /// Interface quasi-Newton on the participants' Jacobians (fmi2GetDirectionalDerivative):
    /// Newton with the linearised interface, multi-secant corrections from the window's
    /// iterations (`reuse`, `filter`) for what the linearisation misses.
    IqnJacobian,
}

/// Convergence measure of implicit coupling.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Measure {
    /// `|x_k+1 - x_k| / |x_k+1|` (default).
    #[default]
    Relative,
    /// `|x_k+1 - x_k|`.
    Absolute,
    /// Residual relative to the first residual of the step.
    ResidualRelative,
}

/// `[coupling]`: all defaulted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Coupling {
    /// Default `"serial_implicit"`.
    #[serde(default)]
    pub scheme: Scheme,
    /// Default `"none"` for the explicit schemes (anything else needs an implicit scheme),
    /// `"iqn_jacobian"` for serial_implicit and `"iqn_ils"` for parallel_implicit (plain
    /// iteration diverges on the strongly coupled cases, measured).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub acceleration: Option<Acceleration>,
    /// Relaxation factor (constant) or first factor (Aitken, IQN-ILS first iteration), in (0, 1]
    /// (default 0.5).
    #[serde(default = "d_half")]
    pub relaxation: f64,
    /// Convergence tolerance (> 0). Default 1e-4 for iqn_jacobian, whose Newton iterations
    /// leave an error far below the residual's (measured: z_c within 3e-7 of the 1e-8 run),
    /// 1e-6 for the other accelerations.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub tolerance: Option<f64>,
    /// Default `"relative"`.
    #[serde(default)]
    pub measure: Measure,
    /// Default 1, >= 1.
    #[serde(default = "d_one_u32")]
    pub min_iterations: u32,
    /// Default 50, >= `min_iterations`.
    #[serde(default = "d_max_it")]
    pub max_iterations: u32,
    /// IQN-ILS: previous time steps whose columns are reused (default 8).
    #[serde(default = "d_reuse")]
    pub reuse: u32,
    /// IQN-ILS: QR filter threshold, relative (default 1e-3, >= 0): a column whose part orthogonal
    /// to the newer ones is below `filter` times its norm is dropped. 1e-8 let nearly dependent
    /// reused columns blow up the elastic-tube benchmark (docs/COUPLING.md).
    #[serde(default = "d_filter")]
    pub filter: f64,
    /// Order of the prediction of an input not yet computed for the step (the lagged input of the
    /// explicit schemes, the first guess of the implicit ones): 0 = the value at t_i, 1 = linear
    /// extrapolation from t_{i-1} and t_i, 2 (serial_implicit only) = the quadratic through
    /// t_{i-2}, t_{i-1}, t_i where it predicted the last step better than the linear one, else the
    /// linear. Default 2 for serial_implicit with iqn_jacobian (Newton's estimate of each
    /// window's fixed point makes the quadratic guess good: 1.23 iterations per step against
    /// 2.00 held), 0 otherwise (the report's lagged input).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub extrapolation: Option<u8>,
    /// Order of the interpolation over the step of an input computed for it (the second
    /// participant of a serial scheme, the iterates of the implicit ones): 0 = the new value held,
    /// 1 = linear from the value at t_i to the new value. A participant with input derivatives
    /// gets the value at t_i and the slope; one without gets the value at t_{i+1} of the polynomial
    /// (both structure integrators sample their load at the step end). Default: 1 for the serial
    /// explicit schemes (the report's), 0 for the implicit ones.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub interpolation: Option<u8>,
    /// Interface field whose residual decides convergence of the implicit schemes: `"velocity"`,
    /// `"pressure"` or `"both"`. Default: velocity for serial_implicit (the iterated unknown),
    /// both for parallel_implicit (each field is iterated; one alone can pass by coincidence).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub field: Option<ConvergenceField>,
    /// Stop a run whose two sides' views of the interface work drift apart by more than half the
    /// largest net work exchanged (the added-mass instability of an explicit scheme past its
    /// limit: exit 3). Default true. `false` lets such a run go on, to see what a scheme past its
    /// limit computes; the summary then carries a warning with the time the check would have
    /// stopped it. Written into the effective scene only when off, so that the scenes (the FMUs'
    /// GUIDs, the sweep case ids) of checked runs are those from before the key existed.
    #[serde(default = "super::d_true", skip_serializing_if = "is_on")]
    pub energy_check: bool,
}

/// The interface field(s) an implicit scheme's convergence measure looks at.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum ConvergenceField {
    /// The structure's normal velocity on the fluid nodes (the iterated unknown of the serial
    /// scheme).
    #[default]
    Velocity,
    /// The fluid's interface pressure.
    Pressure,
    /// Both, each by the measure.
    Both,
}

impl Coupling {
    /// The acceleration in effect (the scheme's default unless set).
    pub fn acceleration_in_effect(&self) -> Acceleration {
        self.acceleration.unwrap_or(match self.scheme {
            Scheme::SerialImplicit => Acceleration::IqnJacobian,
            Scheme::ParallelImplicit => Acceleration::IqnIls,
            _ => Acceleration::None,
        })
    }

    /// The convergence tolerance in effect (the acceleration's default unless set).
    pub fn tolerance_in_effect(&self) -> f64 {
        self.tolerance
            .unwrap_or(match self.acceleration_in_effect() {
                Acceleration::IqnJacobian => 1e-4,
                _ => 1e-6,
            })
    }

    /// The extrapolation order in effect (the scheme's default unless set).
    pub fn extrapolation_order(&self) -> u8 {
        self.extrapolation
            .unwrap_or(match (self.scheme, self.acceleration_in_effect()) {
                (Scheme::SerialImplicit, Acceleration::IqnJacobian) => 2,
                _ => 0,
            })
    }

    /// The convergence field in effect (the scheme's default unless set).
    pub fn convergence_field(&self) -> ConvergenceField {
        self.field.unwrap_or(match self.scheme {
            Scheme::ParallelImplicit => ConvergenceField::Both,
            _ => ConvergenceField::Velocity,
        })
    }

    /// The interpolation order in effect (the scheme's default unless set).
    pub fn interpolation_order(&self) -> u8 {
        self.interpolation.unwrap_or(match self.scheme {
            Scheme::SerialExplicit | Scheme::SerialExplicitFluidFirst => 1,
            _ => 0,
        })
    }
}

impl Default for Coupling {
    fn default() -> Self {
        Coupling {
            scheme: Scheme::default(),
            acceleration: None,
            relaxation: d_half(),
            tolerance: None,
            measure: Measure::default(),
            min_iterations: 1,
            max_iterations: d_max_it(),
            reuse: d_reuse(),
            filter: d_filter(),
            extrapolation: None,
            interpolation: None,
            field: None,
            energy_check: true,
        }
    }
}

/// `[output]`: all defaulted.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Output {
    /// Times at which bubble profiles are written, ascending, >= 0 (default none).
    #[serde(default)]
    pub profile_times: Vec<f64>,
    /// Write plots (default true).
    #[serde(default = "d_true")]
    pub plots: bool,
    /// Write every n-th step to the history (default 1, >= 1).
    #[serde(default = "d_one_u32")]
    pub every: u32,
    /// Write VTK files (ParaView) at the profile times: the bubble and the wetted boundary as
    /// surfaces of revolution, the structure's mesh, one .pvd collection each (default false).
    #[serde(default)]
    pub vtk: bool,
    /// Azimuthal segments of the VTK surfaces of revolution (default 48, 3 to 720).
    #[serde(default = "d_vtk_segments")]
    pub vtk_segments: u32,
    /// Also write the structure revolved into a solid (hexahedra) beside its section (default
    /// false).
    #[serde(default)]
    pub vtk_revolve: bool,
    /// Write animation.gif of the bubble profiles and the deformed structure (default false).
    #[serde(default)]
    pub animation: bool,
}

fn d_vtk_segments() -> u32 {
    48
}

impl Default for Output {
    fn default() -> Self {
        Output {
            profile_times: Vec::new(),
            plots: true,
            every: 1,
            vtk: false,
            vtk_segments: d_vtk_segments(),
            vtk_revolve: false,
            animation: false,
        }
    }
}
