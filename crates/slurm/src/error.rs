//! The crate's error type: each variant names the option or the file at fault.

/// Errors of the job-array layer.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
pub enum SlurmError {
    /// An option outside its range or syntax.
    #[error("{option} must be {expected}, got {value:?}")]
    Invalid {
        /// The option (field name: `tasks`, `time`, `mem`, `only`, …).
        option: &'static str,
        /// Its value, as given.
        value: String,
        /// What it must be.
        expected: String,
    },
    /// More tasks than units of work.
    #[error("tasks = {tasks} is more than the {work} {unit} to share: at most {work} tasks")]
    TooManyTasks {
        /// Tasks asked for.
        tasks: usize,
        /// Units of work (configurations, members).
        work: usize,
        /// Their name.
        unit: String,
    },
    /// The directory holds the scripts of another job.
    #[error(
        "{dir} holds the scripts of another job ({what} differ): use another directory, or delete it"
    )]
    OtherJob {
        /// The job directory.
        dir: String,
        /// What differs.
        what: String,
    },
    /// A file could not be read or written.
    #[error("cannot {action} {path}: {reason}")]
    Io {
        /// `read`, `write`, `create`.
        action: &'static str,
        /// The file.
        path: String,
        /// The system's message.
        reason: String,
    },
    /// Submission is not possible or failed.
    #[error("cannot submit: {0}")]
    Submit(String),
}

impl SlurmError {
    /// An [`SlurmError::Invalid`].
    pub fn invalid(option: &'static str, value: impl ToString, expected: impl ToString) -> Self {
        SlurmError::Invalid {
            option,
            value: value.to_string(),
            expected: expected.to_string(),
        }
    }

    /// An [`SlurmError::Io`] of `path`.
    pub fn io(action: &'static str, path: &std::path::Path, e: impl std::fmt::Display) -> Self {
        SlurmError::Io {
            action,
            path: path.display().to_string(),
            reason: e.to_string(),
        }
    }
}

/// The crate's result type.
pub type Result<T> = std::result::Result<T, SlurmError>;
