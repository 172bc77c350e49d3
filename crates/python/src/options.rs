//! Options from keyword arguments, deserialised (serde, `pythonize`) into the
//! studies' options structs: every struct denies unknown fields and defaults the
//! rest, so the defaults are the library's and a misspelt option is refused.

use cohesion_model::ModelKind;
use pyo3::prelude::*;
use pyo3::types::{PyBool, PyDict, PyFloat, PyInt};
use serde::de::DeserializeOwned;

use crate::errors::value;

/// The options struct `T` from the keyword dict `kw` (`None`: the defaults). The
/// type of each keyword is checked against the type of its default first (Python's
/// `True` is an integer and every object has a truth value: neither may pass for
/// the other), then [`from_dict`].
pub fn from_kwargs<T>(py: Python<'_>, kw: Option<&Bound<'_, PyDict>>) -> PyResult<T>
where
    T: DeserializeOwned + Default + serde::Serialize,
{
    let Some(kw) = kw else {
        return Ok(T::default());
    };
    let defaults = to_object(py, &T::default())?;
    let defaults = defaults.cast::<PyDict>()?;
    let clean = kw.copy()?;
    for (k, v) in kw.iter() {
        let Some(d) = defaults.get_item(&k)? else {
            continue;
        };
        let (flag, given) = (d.is_instance_of::<PyBool>(), v.is_instance_of::<PyBool>());
        // No option that defaults to None takes a truth value.
        if d.is_none() && given {
            return Err(value(format!(
                "{k} must be a value or None, got {}",
                short(&v)?
            )));
        }
        if flag && !given {
            return Err(value(format!(
                "{k} must be True or False, got {}",
                short(&v)?
            )));
        }
        let number = !flag && (d.is_instance_of::<PyInt>() || d.is_instance_of::<PyFloat>());
        if number && given {
            return Err(value(format!("{k} must be a number, got {}", short(&v)?)));
        }
        // A whole number: a Python int or anything with `__index__` (NumPy's).
        if !flag && d.is_instance_of::<PyInt>() {
            // A float is not whole, even if Python < 3.10 would convert it (`__int__`).
            let index = if v.is_instance_of::<PyFloat>() {
                None
            } else {
                v.extract::<i128>().ok()
            };
            match index {
                Some(i) if i >= 0 => clean.set_item(&k, i)?,
                _ => {
                    return Err(value(format!(
                        "{k} must be a whole number, at least 0, got {}",
                        short(&v)?
                    )));
                }
            }
        }
    }
    from_dict(&clean)
}

/// `T` from the dict `kw` (serde, `pythonize`). An error names the keyword at fault:
/// the one whose removal mends the dict (a struct with defaults) or is reported
/// missing (a required field): `rows = -1: invalid value: integer `-1`, expected
/// usize`, or `unknown option: unknown field `rtl`, expected one of ...`.
pub fn from_dict<T: DeserializeOwned>(kw: &Bound<'_, PyDict>) -> PyResult<T> {
    let whole = match pythonize::depythonize::<T>(kw.as_any()) {
        Ok(t) => return Ok(t),
        Err(e) => plain(&e.to_string()),
    };
    if whole.starts_with("unknown field") {
        return Err(value(format!("unknown option: {whole}")));
    }
    for (k, v) in kw.iter() {
        let rest = kw.copy()?;
        rest.del_item(&k)?;
        let alone = PyDict::new(kw.py());
        alone.set_item(&k, &v)?;
        // Removed, the dict mends (or misses it); or alone, it fails (with defaults).
        let mends = match pythonize::depythonize::<T>(rest.as_any()) {
            Ok(_) => true,
            Err(e) => e.to_string().contains(&format!("missing field `{k}`")),
        };
        let fails_alone = match pythonize::depythonize::<T>(alone.as_any()) {
            Ok(_) => false,
            Err(e) => !e.to_string().contains("missing field"),
        };
        let culprit = mends || fails_alone;
        if culprit {
            return Err(value(format!("{k} = {}: {whole}", short(&v)?)));
        }
    }
    Err(value(whole))
}

/// The repr of `v`, cut to 60 characters.
fn short(v: &Bound<'_, PyAny>) -> PyResult<String> {
    let r = v.repr()?.to_string();
    Ok(match r.char_indices().nth(60) {
        Some((i, _)) => format!("{}…", &r[..i]),
        None => r,
    })
}

/// A message without the Python exception's name in front (`TypeError: …`).
fn plain(e: &str) -> String {
    match e.split_once(": ") {
        Some((name, rest)) if name.ends_with("Error") && !name.contains(' ') => rest.to_string(),
        _ => e.to_string(),
    }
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

/// Checks that each value is finite, naming the one that is not.
pub fn finite_each(names: &[&str], values: &[f64]) -> PyResult<()> {
    for (name, v) in names.iter().zip(values) {
        if !v.is_finite() {
            return Err(value(format!("{name} must be finite, got {v}")));
        }
    }
    Ok(())
}

/// The names of a planar state's values.
pub const PLANAR: [&str; 3] = ["dx", "dy", "dtheta"];
/// The names of a non-planar configuration's values (the paper's parameters).
pub const NONPLANAR: [&str; 5] = ["dx", "dy", "dz", "dalpha_deg", "dbeta_deg"];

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
    O: DeserializeOwned + Default + serde::Serialize + Sync,
    R: Send,
{
    let m = model(model_name)?;
    let o: O = from_kwargs(py, kw)?;
    finite_each(&PLANAR, &q)?;
    crate::errors::study(check(&o))?;
    let r = crate::run::run(py, None, |_| study(m, q, &o))?;
    Ok((crate::errors::study(r)?, o))
}

/// A Python object of a serialisable result (dicts, lists, floats, str).
pub fn to_object<'py, T: serde::Serialize>(py: Python<'py>, v: &T) -> PyResult<Bound<'py, PyAny>> {
    pythonize::pythonize(py, v)
        .map_err(|e| pyo3::exceptions::PyRuntimeError::new_err(e.to_string()))
}
