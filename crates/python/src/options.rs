//! Options from keyword arguments, deserialised (serde, `pythonize`) into the
//! studies' options structs: every struct denies unknown fields and defaults the
//! rest, so the defaults are the library's and a misspelt option is refused.

use cohesion_model::ModelKind;
use pyo3::prelude::*;
use pyo3::types::PyDict;
use serde::de::DeserializeOwned;

use crate::errors::value;

/// The options struct `T` from the keyword dict `kw` (`None`: the defaults). An
/// error names the keyword at fault: `rtol: invalid type: string "a", expected f64`
/// or `unknown field `rtl`, expected one of ...`.
pub fn from_kwargs<T: DeserializeOwned>(
    py: Python<'_>,
    kw: Option<&Bound<'_, PyDict>>,
) -> PyResult<T> {
    let empty = PyDict::new(py);
    let kw = kw.unwrap_or(&empty);
    let whole = match pythonize::depythonize::<T>(kw.as_any()) {
        Ok(t) => return Ok(t),
        Err(e) => e,
    };
    // Find the keyword that fails on its own, to name it.
    for (k, v) in kw.iter() {
        let one = PyDict::new(py);
        one.set_item(&k, &v)?;
        if let Err(e) = pythonize::depythonize::<T>(one.as_any()) {
            let e = e.to_string();
            let e = e.strip_prefix("TypeError: ").unwrap_or(&e);
            return Err(if e.starts_with("unknown field") {
                value(format!("unknown option: {e}"))
            } else {
                value(format!("{k}: {e}"))
            });
        }
    }
    Err(value(whole.to_string()))
}

/// The model named `name` (`"3d"`, `"2d"` or `"ring"`).
pub fn model(name: &str) -> PyResult<ModelKind> {
    name.parse::<ModelKind>().map_err(|e| value(e.to_string()))
}

/// Refuses a model other than 3d for a non-planar study (`what`).
pub fn three_d(model_name: &str, what: &str) -> PyResult<()> {
    if model(model_name)? != ModelKind::ThreeD {
        return Err(value(format!(
            "{what} (dz, dalpha_deg, dbeta_deg) need model=\"3d\", got model={model_name:?}"
        )));
    }
    Ok(())
}

/// Checks that every value of `values` (the argument `name`) is finite.
pub fn finite(name: &str, values: &[f64]) -> PyResult<()> {
    match values.iter().position(|v| !v.is_finite()) {
        Some(i) if values.len() == 1 => {
            Err(value(format!("{name} must be finite, got {}", values[i])))
        }
        Some(i) => Err(value(format!(
            "{name}[{i}] must be finite, got {}",
            values[i]
        ))),
        None => Ok(()),
    }
}

/// The common shape of a study of one planar state q = (Δx, Δy, Δθ): the model by
/// name, the options struct `O` from the keyword dict (checked by `check`), a finite
/// `q`, and the study run off the GIL ([`crate::run::run`]). Returns the result with
/// the options.
pub fn on_state<'py, O, R>(
    py: Python<'py>,
    model_name: &str,
    q: [f64; 3],
    kw: Option<&Bound<'py, PyDict>>,
    check: fn(&O) -> cohesion_studies::Result<()>,
    study: impl FnOnce(ModelKind, [f64; 3], &O) -> cohesion_studies::Result<R> + Send,
) -> PyResult<(R, O)>
where
    O: DeserializeOwned + Sync,
    R: Send,
{
    let m = model(model_name)?;
    let o: O = from_kwargs(py, kw)?;
    finite("dx, dy, dtheta", &q)?;
    crate::errors::study(check(&o))?;
    let r = crate::run::run(py, None, |_| study(m, q, &o))?;
    Ok((crate::errors::study(r)?, o))
}

/// A Python object of a serialisable result (dicts, lists, floats, str).
pub fn to_object<'py, T: serde::Serialize>(py: Python<'py>, v: &T) -> PyResult<Bound<'py, PyAny>> {
    pythonize::pythonize(py, v)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
}
