//! Unequal swimmers (swimmer 2's speed ratio u = U₂/U₁ and length ratio λ = ℓ₂/ℓ₁;
//! `docs/model.md`, "Unequal swimmers"): the ratios of the keyword arguments
//! `speed_ratio` and `length_ratio` checked, and the studies that only unequal pairs
//! have, as the CLI runs them: the complete search for relative equilibria
//! (`cohesion equilibria --speed-ratio`), the edge of the cohesive set of the Δθ = 0
//! diagram (`cohesion boundary --speed-ratio`) and isolated cycles
//! (`cohesion orbit --speed-ratio`).

use cohesion_model::{ModelKind, PairParameters};
use cohesion_studies::ClassifyOptions;
use cohesion_studies::classify::{check_pair, check_pair_model};
use cohesion_studies::orbit::{RefineOptions, refine_cycle_model};
use cohesion_studies::pair::boundary::edge::{EdgeOptions, cohesion_edge};
use cohesion_studies::pair::equilibria::{Equilibrium, SearchOptions, search_model};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{study, value};
use crate::options::{PLANAR, finite, finite_each, from_kwargs, model, to_object};
use crate::run::run;

/// The ratios `speed_ratio` and `length_ratio` for `model`: each between 0.01 and
/// 100, and 1 for the vortex rings; an error names the keyword.
pub fn ratios(model: ModelKind, speed_ratio: f64, length_ratio: f64) -> PyResult<PairParameters> {
    let p = PairParameters {
        speed_ratio,
        length_ratio,
    };
    study(check_pair(p))?;
    if check_pair_model(model, p).is_err() {
        let (name, v) = if speed_ratio != 1.0 {
            ("speed_ratio", speed_ratio)
        } else {
            ("length_ratio", length_ratio)
        };
        return Err(value(format!(
            "{name} must be 1 for the vortex rings (unequal swimmers are source–sink pairs: model=\"3d\" or \"2d\"), got {v}"
        )));
    }
    Ok(p)
}

/// The classifier's options from the keyword dict with swimmer 2's ratios (the dict
/// may not set `pair` itself: the ratios are keyword arguments of their own).
pub fn classify_options(
    py: Python<'_>,
    m: ModelKind,
    kw: Option<&Bound<'_, PyDict>>,
    speed_ratio: f64,
    length_ratio: f64,
) -> PyResult<ClassifyOptions> {
    if let Some(kw) = kw
        && kw.contains("pair")?
    {
        return Err(value(
            "pair is not an option: give speed_ratio= and length_ratio=",
        ));
    }
    let mut o: ClassifyOptions = from_kwargs(py, kw)?;
    study(o.validate())?;
    o.pair = ratios(m, speed_ratio, length_ratio)?;
    Ok(o)
}

/// The complete search for the relative equilibria of an unequal pair: the dict
/// `{"equilibria": [Equilibrium…], "search": Search}` (the fields of
/// `cohesion equilibria --json`).
#[pyfunction]
#[pyo3(signature = (model_name, speed_ratio, length_ratio, options=None))]
pub fn equilibria_search<'py>(
    py: Python<'py>,
    model_name: &str,
    speed_ratio: f64,
    length_ratio: f64,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let m = model(model_name)?;
    let p = ratios(m, speed_ratio, length_ratio)?;
    let o: SearchOptions = from_kwargs(py, options)?;
    study(o.validate())?;
    let s = study(run(py, None, |_| search_model(m, p, &o))?)?;
    let list: Vec<Equilibrium> = s.roots.iter().map(Equilibrium::of_root).collect();
    let d = PyDict::new(py);
    d.set_item("equilibria", to_object(py, &list)?)?;
    d.set_item("search", to_object(py, &s)?)?;
    Ok(d.into_any())
}

/// The edge of the cohesive set of the Δθ = 0 diagram of an unequal pair, by
/// bisection on the classifier at each Δy of `dy`, scanned to |Δx| = `max_dx`: the
/// list of `EdgePoint` dicts.
#[pyfunction]
#[pyo3(signature = (model_name, speed_ratio, length_ratio, dy, max_dx, tol, options=None))]
#[allow(clippy::too_many_arguments)]
pub fn boundary_edge<'py>(
    py: Python<'py>,
    model_name: &str,
    speed_ratio: f64,
    length_ratio: f64,
    dy: Vec<f64>,
    max_dx: f64,
    tol: f64,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let m = model(model_name)?;
    let classify = classify_options(py, m, options, speed_ratio, length_ratio)?;
    finite("edge_dy", &dy)?;
    for (name, v) in [("max_separation", max_dx), ("edge_tol", tol)] {
        if !(v.is_finite() && v > 0.0) {
            return Err(value(format!("{name} must be positive, got {v}")));
        }
    }
    let o = EdgeOptions {
        dy,
        max_dx,
        tol,
        classify,
        ..EdgeOptions::default()
    };
    let edge = study(run(py, None, |_| cohesion_edge(m, &o))?)?;
    to_object(py, &edge)
}

/// Refines the isolated cycle of an unequal pair through (or near) `q` by
/// full-period shooting, with `period` as its guess: the `CycleReport` dict.
#[pyfunction]
#[pyo3(signature = (model_name, q, speed_ratio, length_ratio, period=None, options=None))]
pub fn refine_cycle<'py>(
    py: Python<'py>,
    model_name: &str,
    q: [f64; 3],
    speed_ratio: f64,
    length_ratio: f64,
    period: Option<f64>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    let m = model(model_name)?;
    let p = ratios(m, speed_ratio, length_ratio)?;
    let o: RefineOptions = from_kwargs(py, options)?;
    finite_each(&PLANAR, &q)?;
    study(o.validate())?;
    if let Some(t) = period
        && !(t.is_finite() && t > 0.0)
    {
        return Err(value(format!(
            "period must be a positive period guess, got {t}"
        )));
    }
    let c = study(run(py, None, |_| refine_cycle_model(m, p, q, period, &o))?)?;
    to_object(py, &c)
}
