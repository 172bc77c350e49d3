//! Errors of the studies as Python exceptions: a bad value is a `ValueError`, a
//! computation that failed a `RuntimeError`, each with the library's one-line
//! message (the CLI's, with the option named as the keyword argument).

use cohesion_studies::StudyError;
use cohesion_studies::budget::human;
use pyo3::PyErr;
use pyo3::exceptions::{PyKeyboardInterrupt, PyRuntimeError, PyValueError};

/// The exception of a study's error.
pub fn to_py(e: StudyError) -> PyErr {
    if let Some((option, value, requested, limit)) = e.memory_refusal() {
        return PyValueError::new_err(format!(
            "{option} = {value} needs about {} of memory, above the budget of {} (80 % of the available memory, or of the room under ulimit -v)",
            human(requested),
            human(limit)
        ));
    }
    match e {
        StudyError::InvalidOption { .. }
        | StudyError::Conflict { .. }
        | StudyError::TooLarge { .. }
        | StudyError::Model(_) => PyValueError::new_err(e.to_string()),
        StudyError::Cancelled { .. } => PyKeyboardInterrupt::new_err(e.to_string()),
        StudyError::Failed { .. } | StudyError::Analysis(_) | StudyError::Sink(_) => {
            PyRuntimeError::new_err(e.to_string())
        }
    }
}

/// A `ValueError` with `message`.
pub fn value(message: impl Into<String>) -> PyErr {
    PyValueError::new_err(message.into())
}

/// `Ok` of a study's result, or its exception.
pub fn study<T>(r: cohesion_studies::Result<T>) -> pyo3::PyResult<T> {
    r.map_err(to_py)
}

/// `e` with the option it names spelt `to` if it is one of `from` (a front end's
/// argument that sets several fields).
pub fn renamed(e: StudyError, from: &[&str], to: &'static str) -> StudyError {
    match e {
        StudyError::InvalidOption {
            option,
            value,
            expected,
        } if from.contains(&option) => StudyError::InvalidOption {
            option: to,
            value,
            expected,
        },
        StudyError::TooLarge {
            option,
            value,
            requested,
            unit,
            limit,
        } if from.contains(&option) => StudyError::TooLarge {
            option: to,
            value,
            requested,
            unit,
            limit,
        },
        e => e,
    }
}
