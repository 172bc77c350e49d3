//! Relative periodic orbits: refinement with Floquet multipliers and drift, and
//! families by continuation (`cohesion_studies::orbit`), as dicts.

use cohesion_studies::classify::PaperParameters;
use cohesion_studies::orbit::{
    FamilyOptions, RefineOptions, family_model, refine_model, refine_nonplanar,
};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::study;
use crate::options::{NONPLANAR, finite_each, from_kwargs, on_state, three_d, to_object};
use crate::run::run;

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

/// Refines the non-planar relative periodic orbit near the paper configuration `p` =
/// (Δx, Δy, Δz, Δα°, Δβ°) (the 3d model): the `NonPlanarOrbitReport` dict, with
/// its screw drift.
#[pyfunction]
#[pyo3(signature = (model_name, p, options=None))]
pub fn refine_orbit_nonplanar<'py>(
    py: Python<'py>,
    model_name: &str,
    p: [f64; 5],
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    three_d(model_name, "non-planar orbits")?;
    let o: RefineOptions = from_kwargs(py, options)?;
    finite_each(&NONPLANAR, &p)?;
    study(o.validate())?;
    let r = study(run(py, None, |_| {
        refine_nonplanar(PaperParameters::from(p), &o)
    })?)?;
    to_object(py, &r)
}
