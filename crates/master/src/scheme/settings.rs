//! What a scene's `[coupling]` asks of the schemes, in the engine's terms.

/// Which scheme.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Kind {
    /// The report's: B (structure) first with the lagged y, then A.
    SerialExplicitBFirst,
    /// A (fluid) first with the lagged x, then B.
    SerialExplicitAFirst,
    /// Jacobi: both from predicted data.
    ParallelExplicit,
    SerialImplicit,
    ParallelImplicit,
}

/// Settings of the iterated schemes.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Implicit {
    pub acceleration: scene::Acceleration,
    /// Initial (Aitken, IQN-ILS first iteration) or constant relaxation factor.
    pub relaxation: f64,
    pub tolerance: f64,
    pub measure: scene::Measure,
    pub field: scene::ConvergenceField,
    pub min_iterations: u32,
    pub max_iterations: u32,
    /// IQN-ILS: time windows whose difference columns are reused, and the QR filter threshold.
    pub reuse: u32,
    pub filter: f64,
}

/// A scheme with all its settings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scheme {
    pub kind: Kind,
    pub implicit: Implicit,
    /// Order (0, 1; 2 for the serial implicit first guess) of the prediction of inputs not yet
    /// computed for the step.
    pub extrapolation: u8,
    /// Order (0, 1) of the interpolation of inputs computed for the step.
    pub interpolation: u8,
    /// Stop at the interface-energy instability (`coupling.energy_check`).
    pub energy_check: bool,
}

impl Scheme {
    /// The scheme and its settings from a scene's `[coupling]`.
    pub fn from_coupling(c: &scene::Coupling) -> Scheme {
        let kind = match c.scheme {
            scene::Scheme::SerialExplicit => Kind::SerialExplicitBFirst,
            scene::Scheme::SerialExplicitFluidFirst => Kind::SerialExplicitAFirst,
            scene::Scheme::ParallelExplicit => Kind::ParallelExplicit,
            scene::Scheme::SerialImplicit => Kind::SerialImplicit,
            scene::Scheme::ParallelImplicit => Kind::ParallelImplicit,
        };
        Scheme {
            kind,
            implicit: Implicit {
                acceleration: c.acceleration_in_effect(),
                relaxation: c.relaxation,
                tolerance: c.tolerance_in_effect(),
                measure: c.measure,
                field: c.convergence_field(),
                min_iterations: c.min_iterations,
                max_iterations: c.max_iterations,
                reuse: c.reuse,
                filter: c.filter,
            },
            extrapolation: c.extrapolation_order(),
            interpolation: c.interpolation_order(),
            energy_check: c.energy_check,
        }
    }

    pub fn is_implicit(&self) -> bool {
        matches!(self.kind, Kind::SerialImplicit | Kind::ParallelImplicit)
    }

    /// A short name for summaries.
    pub fn name(&self) -> String {
        let base = match self.kind {
            Kind::SerialExplicitBFirst => "serial_explicit (structure first)".to_string(),
            Kind::SerialExplicitAFirst => "serial_explicit_fluid_first".to_string(),
            Kind::ParallelExplicit => "parallel_explicit".to_string(),
            Kind::SerialImplicit | Kind::ParallelImplicit => format!(
                "{} ({:?}, tol {:e})",
                if self.kind == Kind::SerialImplicit {
                    "serial_implicit"
                } else {
                    "parallel_implicit"
                },
                self.implicit.acceleration,
                self.implicit.tolerance
            ),
        };
        format!(
            "{base}, extrapolation {}, interpolation {}",
            self.extrapolation, self.interpolation
        )
    }
}
