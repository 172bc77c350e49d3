//! The analysis crate's error type.

/// Errors raised by the integrators and solvers.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum AnalysisError {
    /// The step size fell below the resolution of the time variable: the solution is
    /// (near-)singular here, e.g. swimmers colliding without a collision event.
    #[error("step size underflow at t = {t}: h = {h:e} (the solution is near-singular)")]
    StepSizeUnderflow {
        /// Time reached.
        t: f64,
        /// The step size attempted.
        h: f64,
    },
    /// The maximum number of steps was taken before the end time.
    #[error("gave up after {steps} steps at t = {t}, before the end time (the step limit)")]
    TooManySteps {
        /// Time reached.
        t: f64,
        /// Steps taken.
        steps: usize,
    },
    /// The vector field returned a non-finite value.
    #[error("the vector field is not finite at t = {t} (component {component})")]
    NonFinite {
        /// Time of the evaluation.
        t: f64,
        /// First non-finite component.
        component: usize,
    },
    /// An option or argument is out of range.
    #[error("invalid {name}: {value} ({reason})")]
    BadOption {
        /// Which option.
        name: &'static str,
        /// Its value.
        value: f64,
        /// Why it is rejected.
        reason: &'static str,
    },
    /// Newton's method did not converge.
    #[error(
        "Newton's method failed ({reason}) after {iterations} iterations, residual {residual:e}, at ({})",
        list(x)
    )]
    NewtonFailed {
        /// Why it stopped.
        reason: String,
        /// Iterations taken.
        iterations: usize,
        /// Last residual norm.
        residual: f64,
        /// Last iterate.
        x: Vec<f64>,
    },
    /// An eigen-decomposition did not converge.
    #[error("eigen-decomposition did not converge")]
    EigenFailed,
    /// The caller asked the computation to stop ([`crate::cancel`]).
    #[error("stopped by the caller at t = {t}")]
    Cancelled {
        /// Time reached.
        t: f64,
    },
    /// A parameter interval that is empty or not finite.
    #[error("invalid {name} [{lo}, {hi}]: must be finite with lower < upper")]
    EmptyInterval {
        /// Which interval.
        name: &'static str,
        /// Its lower end.
        lo: f64,
        /// Its upper end.
        hi: f64,
    },
    /// A value outside its interval.
    #[error("{name} = {value} is outside [{lo}, {hi}]")]
    OutsideInterval {
        /// Which value.
        name: &'static str,
        /// The value.
        value: f64,
        /// The interval's lower end.
        lo: f64,
        /// The interval's upper end.
        hi: f64,
    },
    /// A state of the wrong length.
    #[error("state has length {got}, the vector field has dimension {expected}")]
    DimensionMismatch {
        /// Length given.
        got: usize,
        /// Dimension expected.
        expected: usize,
    },
}

/// `1.5, -2, 0.25`: a point for a message.
fn list(x: &[f64]) -> String {
    let parts: Vec<String> = x.iter().map(|v| format!("{v:.6}")).collect();
    parts.join(", ")
}

/// Checks that a length `got` is the dimension `expected`.
pub(crate) fn same_dimension(got: usize, expected: usize) -> Result<(), AnalysisError> {
    if got == expected {
        Ok(())
    } else {
        Err(AnalysisError::DimensionMismatch { got, expected })
    }
}

/// Checks that every component of `v` is finite.
pub(crate) fn check_finite(t: f64, v: &[f64]) -> Result<(), AnalysisError> {
    match v.iter().position(|x| !x.is_finite()) {
        Some(component) => Err(AnalysisError::NonFinite { t, component }),
        None => Ok(()),
    }
}

/// Checks that `value` is positive and finite.
pub(crate) fn positive(name: &'static str, value: f64) -> Result<f64, AnalysisError> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(AnalysisError::BadOption {
            name,
            value,
            reason: "must be positive and finite",
        })
    }
}
