//! The pair studies: relative equilibria, the cohesion boundary and heteroclinic
//! connections (`cohesion_studies::pair`), as dicts.

use cohesion_studies::pair::boundary::boundary as compute_boundary;
use cohesion_studies::pair::equilibria::equilibria as find_equilibria;
use cohesion_studies::pair::heteroclinic::heteroclinic as connect;
use cohesion_studies::pair::speed::speed_pair as inline_speed;
use cohesion_studies::pair::{BoundaryOptions, HeteroclinicOptions, SpeedOptions};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::study;
use crate::options::{from_kwargs, model, to_object};
use crate::run::run;

/// Every relative equilibrium found: a list of `Equilibrium` dicts.
#[pyfunction]
pub fn equilibria<'py>(py: Python<'py>, model_name: &str) -> PyResult<Bound<'py, PyAny>> {
    let m = model(model_name)?;
    let eq = study(run(py, None, |_| find_equilibria(m))?)?;
    to_object(py, &eq)
}

/// The Δθ = 0 locus (the cohesion boundary): the `Boundary` dict.
#[pyfunction]
#[pyo3(signature = (model_name, options=None))]
pub fn boundary<'py>(
    py: Python<'py>,
    model_name: &str,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let m = model(model_name)?;
    let o: BoundaryOptions = from_kwargs(py, options)?;
    study(o.validate())?;
    let b = study(run(py, None, |_| compute_boundary(m, &o))?)?;
    to_object(py, &b)
}

/// The heteroclinic connections from the source at `dy` (and their family): the
/// `Heteroclinic` dict.
#[pyfunction]
#[pyo3(signature = (model_name, options=None))]
pub fn heteroclinic<'py>(
    py: Python<'py>,
    model_name: &str,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let m = model(model_name)?;
    let o: HeteroclinicOptions = from_kwargs(py, options)?;
    study(o.validate())?;
    let h = study(run(py, None, |_| connect(m, &o))?)?;
    to_object(py, &h)
}

/// The in-line speed of a co-linear pair against its separation, with the paper's
/// asymptotes (swimmer 2 ahead with ratios `speed_ratio`, `length_ratio`): the
/// `SpeedCurve` dict.
#[pyfunction]
#[pyo3(signature = (model_name, options=None, speed_ratio=1.0, length_ratio=1.0))]
pub fn speed<'py>(
    py: Python<'py>,
    model_name: &str,
    options: Option<&Bound<'py, PyDict>>,
    speed_ratio: f64,
    length_ratio: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let m = model(model_name)?;
    let p = crate::unequal::ratios(m, speed_ratio, length_ratio)?;
    let o: SpeedOptions = from_kwargs(py, options)?;
    study(o.validate())?;
    let c = study(run(py, None, |_| inline_speed(m, p, &o))?)?;
    to_object(py, &c)
}
