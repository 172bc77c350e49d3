//! The studies crate's error type: one enum, data-carrying variants that name the
//! option (the field of an options struct, as spelled in Rust and in serde) or the
//! value at fault. Front ends map option names to their own spelling (the CLI to
//! its flags in its own flag map).

use cohesion_analysis::AnalysisError;
use cohesion_model::ModelError;

/// Errors raised by the studies.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum StudyError {
    /// An option outside its range.
    #[error("{option} must be {expected}, got {value}")]
    InvalidOption {
        /// The option (field name of the options struct).
        option: &'static str,
        /// Its value, as given.
        value: String,
        /// What it must be.
        expected: String,
    },
    /// Two options that exclude each other.
    #[error("{option} conflicts with {other}: {reason}")]
    Conflict {
        /// The option given.
        option: &'static str,
        /// The option it conflicts with.
        other: &'static str,
        /// Why.
        reason: String,
    },
    /// A request whose size exceeds a limit of the study.
    #[error("{option} = {value} asks for {requested} {unit}, above the limit of {limit}")]
    TooLarge {
        /// The option that sets the size.
        option: &'static str,
        /// Its value.
        value: String,
        /// What it asks for.
        requested: u128,
        /// The unit of `requested` and `limit` (points, swimmers, samples, bytes).
        unit: &'static str,
        /// The limit.
        limit: u128,
    },
    /// A computation of the study did not succeed (no convergence, no orbit found):
    /// `what` names the step, `reason` says why.
    #[error("{what}: {reason}")]
    Failed {
        /// The step that failed.
        what: &'static str,
        /// Why.
        reason: String,
    },
    /// The caller's observer asked the study to stop.
    #[error("stopped by the caller after {done} of {total} items")]
    Cancelled {
        /// Items finished.
        done: usize,
        /// Items asked for.
        total: usize,
    },
    /// A sink supplied by the caller failed (a file could not be written, say).
    #[error("{0}")]
    Sink(String),
    /// An invalid configuration or model choice.
    #[error(transparent)]
    Model(#[from] ModelError),
    /// An integrator or solver failed.
    #[error(transparent)]
    Analysis(#[from] AnalysisError),
}

/// The studies' result type.
pub type Result<T, E = StudyError> = std::result::Result<T, E>;

impl StudyError {
    /// An [`StudyError::InvalidOption`].
    pub fn invalid(
        option: &'static str,
        value: impl ToString,
        expected: impl Into<String>,
    ) -> Self {
        StudyError::InvalidOption {
            option,
            value: value.to_string(),
            expected: expected.into(),
        }
    }

    /// A [`StudyError::Failed`].
    pub fn failed(what: &'static str, reason: impl ToString) -> Self {
        StudyError::Failed {
            what,
            reason: reason.to_string(),
        }
    }

    /// A refusal of memory ([`StudyError::TooLarge`] in bytes of memory, from a
    /// [`crate::Budget`]): the option, its value, the bytes asked for and the budget.
    pub fn memory_refusal(&self) -> Option<(&'static str, &str, u128, u128)> {
        match self {
            StudyError::TooLarge {
                option,
                value,
                requested,
                unit: "bytes of memory",
                limit,
            } => Some((option, value, *requested, *limit)),
            _ => None,
        }
    }

    /// The option at fault, if the error names one.
    pub fn option(&self) -> Option<&'static str> {
        match self {
            StudyError::InvalidOption { option, .. }
            | StudyError::Conflict { option, .. }
            | StudyError::TooLarge { option, .. } => Some(option),
            _ => None,
        }
    }
}

/// `value`, if it is positive and finite; otherwise an error naming `option`.
pub fn positive(option: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() && value > 0.0 {
        Ok(value)
    } else {
        Err(StudyError::invalid(option, value, "positive and finite"))
    }
}

/// `value`, if it is finite; otherwise an error naming `option`.
pub fn finite(option: &'static str, value: f64) -> Result<f64> {
    if value.is_finite() {
        Ok(value)
    } else {
        Err(StudyError::invalid(option, value, "finite"))
    }
}

/// `value`, if it is at least `min`; otherwise an error naming `option`.
pub fn at_least(option: &'static str, value: usize, min: usize) -> Result<usize> {
    if value >= min {
        Ok(value)
    } else {
        Err(StudyError::invalid(
            option,
            value,
            format!("at least {min}"),
        ))
    }
}

/// `value`, if it is at most `max`; otherwise [`StudyError::TooLarge`] naming
/// `option`, counting `unit` (a documented hard limit of a study).
pub fn at_most(
    option: &'static str,
    value: usize,
    max: usize,
    unit: &'static str,
) -> Result<usize> {
    if value <= max {
        Ok(value)
    } else {
        Err(StudyError::TooLarge {
            option,
            value: value.to_string(),
            requested: value as u128,
            unit,
            limit: max as u128,
        })
    }
}
