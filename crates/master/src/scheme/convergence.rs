//! When an implicit step stops iterating: a [`ConvergenceMeasure`] turns one field's residual into
//! the number compared with the tolerance, and [`Criterion`] applies it to the selected field(s)
//! and also tells divergence apart from slow convergence.

/// The norms of one interface field at an iteration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Field {
    /// |new value - previous value|.
    pub residual: f64,
    /// |new value|.
    pub value: f64,
}

/// One way of measuring a field's residual. `first` is the field's residual at the first
/// iteration of the window.
pub trait ConvergenceMeasure {
    fn measure(&self, f: Field, first: f64) -> f64;
}

/// The residual as it is: the unit of the field.
pub struct Absolute;

/// The residual relative to the new value.
pub struct Relative;

/// The residual relative to the window's first one: how much the iterations have gained.
pub struct ResidualRelative;

/// Guards the quotients against a zero value or a zero first residual.
const TINY: f64 = 1e-300;

impl ConvergenceMeasure for Absolute {
    fn measure(&self, f: Field, _first: f64) -> f64 {
        f.residual
    }
}

impl ConvergenceMeasure for Relative {
    fn measure(&self, f: Field, _first: f64) -> f64 {
        f.residual / f.value.max(TINY)
    }
}

impl ConvergenceMeasure for ResidualRelative {
    fn measure(&self, f: Field, first: f64) -> f64 {
        f.residual / first.max(TINY)
    }
}

/// The measure a scene asks for.
pub fn measure(m: scene::Measure) -> Box<dyn ConvergenceMeasure> {
    match m {
        scene::Measure::Absolute => Box::new(Absolute),
        scene::Measure::Relative => Box::new(Relative),
        scene::Measure::ResidualRelative => Box::new(ResidualRelative),
    }
}

/// What the iterations of a window do next.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Verdict {
    /// Neither converged nor out of iterations.
    Iterate,
    /// Stop and accept the step; `converged` is false when max_iterations ran out first.
    Accept { converged: bool },
    /// The numbers overflowed, or the iterations ran out no better than they began (a residual
    /// not below the window's first: diverging, or stalled as with a vanishing relaxation).
    Diverged,
}

/// The stopping rule of an implicit step.
pub struct Criterion {
    measure: Box<dyn ConvergenceMeasure>,
    field: scene::ConvergenceField,
    tolerance: f64,
    min_iterations: u32,
    max_iterations: u32,
    /// The residuals (x, y) of the window's first iteration.
    first: (f64, f64),
}

impl Criterion {
    pub fn new(s: &super::Implicit) -> Criterion {
        Criterion {
            measure: measure(s.measure),
            field: s.field,
            tolerance: s.tolerance,
            min_iterations: s.min_iterations,
            max_iterations: s.max_iterations,
            first: (0.0, 0.0),
        }
    }

    /// The selected field's value of a pair (x, y): both take the worse.
    fn select(&self, x: f64, y: f64) -> f64 {
        match self.field {
            scene::ConvergenceField::Velocity => x,
            scene::ConvergenceField::Pressure => y,
            scene::ConvergenceField::Both => x.max(y),
        }
    }

    /// Judge iteration k (1 starts a window) by the norms of x and y; also returns the residual
    /// by the measure.
    pub fn judge(&mut self, k: u32, x: Field, y: Field) -> (Verdict, f64) {
        if k == 1 {
            self.first = (x.residual, y.residual);
        }
        let res = self.select(
            self.measure.measure(x, self.first.0),
            self.measure.measure(y, self.first.1),
        );
        let converged = res.is_finite() && res <= self.tolerance && k >= self.min_iterations;
        let growth = self.select(x.residual / self.first.0, y.residual / self.first.1);
        let out_of_iterations = k >= self.max_iterations;
        let verdict = if !res.is_finite()
            || (!converged && out_of_iterations && growth.is_finite() && growth >= 1.0)
        {
            Verdict::Diverged
        } else if converged || out_of_iterations {
            Verdict::Accept { converged }
        } else {
            Verdict::Iterate
        };
        (verdict, res)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const F: Field = Field {
        residual: 2.0,
        value: 8.0,
    };

    #[test]
    fn the_measures_formulas() {
        assert_eq!(Absolute.measure(F, 4.0), 2.0);
        assert_eq!(Relative.measure(F, 4.0), 0.25);
        assert_eq!(ResidualRelative.measure(F, 4.0), 0.5);
        let zero = Field {
            residual: 0.0,
            value: 0.0,
        };
        assert_eq!(Relative.measure(zero, 0.0), 0.0, "0 / 0 guarded");
        assert_eq!(ResidualRelative.measure(zero, 0.0), 0.0);
    }

    fn criterion(field: scene::ConvergenceField, measure: scene::Measure) -> Criterion {
        let c = scene::Coupling {
            scheme: scene::Scheme::SerialImplicit,
            measure,
            field: Some(field),
            tolerance: Some(0.1),
            min_iterations: 2,
            max_iterations: 4,
            ..Default::default()
        };
        Criterion::new(&super::super::Scheme::from_coupling(&c).implicit)
    }

    fn f(residual: f64) -> Field {
        Field {
            residual,
            value: 1.0,
        }
    }

    /// The field selection, min_iterations, running out with and without gain, and overflow.
    #[test]
    fn the_criterion_stops_accepts_and_diverges() {
        use scene::ConvergenceField::*;
        let mut c = criterion(Both, scene::Measure::Absolute);
        assert_eq!(c.judge(1, f(0.01), f(0.01)), (Verdict::Iterate, 0.01));
        assert_eq!(c.judge(2, f(0.01), f(0.5)).0, Verdict::Iterate);
        let (v, res) = c.judge(3, f(0.01), f(0.05));
        assert_eq!((v, res), (Verdict::Accept { converged: true }, 0.05));
        let mut c = criterion(Velocity, scene::Measure::Absolute);
        c.judge(1, f(1.0), f(0.0));
        assert_eq!(
            c.judge(2, f(0.01), f(9.0)).0,
            Verdict::Accept { converged: true }
        );
        let mut c = criterion(Pressure, scene::Measure::ResidualRelative);
        c.judge(1, f(0.0), f(10.0));
        assert_eq!(c.judge(2, f(0.0), f(2.0)), (Verdict::Iterate, 0.2));
        assert_eq!(
            c.judge(4, f(0.0), f(5.0)).0,
            Verdict::Accept { converged: false },
            "out of iterations, better than it began"
        );
        assert_eq!(c.judge(4, f(0.0), f(11.0)).0, Verdict::Diverged);
        assert_eq!(c.judge(2, f(0.0), f(f64::INFINITY)).0, Verdict::Diverged);
    }
}
