//! Relative periodic orbits: refinement with Floquet multipliers and drift, and
//! families by continuation (`cohesion_studies::orbit`), as dicts.

use cohesion_studies::orbit::{FamilyOptions, RefineOptions, family_model, refine_model};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::options::{on_state, to_object};

/// Refines the orbit through (or near) `q` = (Δx, Δy, Δθ): the `OrbitReport` dict.
#[pyfunction]
#[pyo3(signature = (model_name, q, options=None))]
pub fn refine_orbit<'py>(
    py: Python<'py>,
    model_name: &str,
    q: [f64; 3],
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let (r, _) = on_state(
        py,
        model_name,
        q,
        options,
        RefineOptions::validate,
        refine_model,
    )?;
    to_object(py, &r)
}

/// Continues the family of the orbit through `q`: the `Family` dict (its refined
/// start `base` and the `members`) with its `summary`.
#[pyfunction]
#[pyo3(signature = (model_name, q, options=None))]
pub fn orbit_family<'py>(
    py: Python<'py>,
    model_name: &str,
    q: [f64; 3],
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let (f, _) = on_state(
        py,
        model_name,
        q,
        options,
        FamilyOptions::validate,
        family_model,
    )?;
    let d = to_object(py, &f)?;
    d.set_item("summary", to_object(py, &f.summary())?)?;
    Ok(d)
}
