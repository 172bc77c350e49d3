//! `continue_pair`: a relative equilibrium or a relative periodic orbit of an
//! unequal pair continued in swimmer 2's speed or length ratio, with its special
//! points located and labelled (`cohesion_studies::continuation`, the CLI's
//! `cohesion continue`), as a dict.

use cohesion_studies::continuation::{ContinueOptions, continue_pair as continue_branch};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{renamed, study};
use crate::options::{from_kwargs, model, to_object};
use crate::run::run;

/// Continues the branch of `options` (the fields of `ContinueOptions`; the
/// parameter at the start is `at`, as the CLI's `--at`): the `PairBranch` dict
/// (`model`, `options`, `branch` with its points and special points, `stop`).
#[pyfunction]
#[pyo3(signature = (model_name, options=None))]
pub fn continue_pair<'py>(
    py: Python<'py>,
    model_name: &str,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let m = model(model_name)?;
    // `from` is a keyword of Python: the argument is `at`.
    let kw = match options {
        Some(kw) => {
            let kw = kw.copy()?;
            if let Some(at) = kw.get_item("at")? {
                kw.del_item("at")?;
                kw.set_item("from", at)?;
            }
            Some(kw)
        }
        None => None,
    };
    let o: ContinueOptions = from_kwargs(py, kw.as_ref()).map_err(|e| at_for_from(py, e))?;
    let named = |e| renamed(renamed(e, &["from"], "at"), &["start"], "dx, dy, dtheta");
    study(o.validate().map_err(named))?;
    let b = study(run(py, None, |_| continue_branch(m, &o).map_err(named))?)?;
    to_object(py, &b)
}

/// An error of the options' dict that names `from` names `at` instead.
fn at_for_from(py: Python<'_>, e: PyErr) -> PyErr {
    let text = e.value(py).to_string();
    match text.strip_prefix("from = ") {
        Some(rest) => crate::errors::value(format!("at = {rest}")),
        None => e,
    }
}
