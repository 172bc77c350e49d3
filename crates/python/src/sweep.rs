//! `phase`: the classifier over a grid of arbitrary Δx, Δy and Δθ values
//! (`cohesion_studies::sweep::sweep_planar`), in parallel, the classes as an integer
//! array.

use cohesion_studies::sweep::{Discard, SweepOptions, bytes_per_point, sweep_planar};
use cohesion_studies::{Budget, ClassifyOptions, MotionClass};
use numpy::{PyArray1, PyReadonlyArray1};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::study;
use crate::options::{finite, from_kwargs, model};
use crate::run::run;

/// Classifies every (Δx, Δy, Δθ) of the product of the three value lists. Point
/// (i, j, k) of the result (Δθ index, Δy index, Δx index) is at flat index
/// (i·ny + j)·nx + k. Returns a dict: `codes` (int16, index into `class_names()`),
/// `periods` and `t_event` (NaN where there is none), `errors` (flat index →
/// message of a point whose classification failed).
#[pyfunction]
#[pyo3(signature = (model_name, dx, dy, dtheta, threads=None, progress=None, options=None))]
#[allow(clippy::too_many_arguments)]
pub fn phase<'py>(
    py: Python<'py>,
    model_name: &str,
    dx: PyReadonlyArray1<'py, f64>,
    dy: PyReadonlyArray1<'py, f64>,
    dtheta: PyReadonlyArray1<'py, f64>,
    threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let m = model(model_name)?;
    let o: ClassifyOptions = from_kwargs(py, options)?;
    study(o.validate())?;
    let (xs, ys, ts) = (dx.as_slice()?, dy.as_slice()?, dtheta.as_slice()?);
    for (name, v) in [("dx", xs), ("dy", ys), ("dtheta", ts)] {
        finite(name, v)?;
        study(cohesion_studies::at_least(name, v.len(), 1))?;
    }
    let sizes = [ts.len(), ys.len(), xs.len()];
    let n = study(cohesion_studies::sweep::product(
        "grid",
        &["dtheta", "dy", "dx"],
        &sizes,
    ))?;
    let each = bytes_per_point::<[f64; 3], cohesion_studies::classify::Classification>() + 18;
    study(Budget::of_machine(None).check(
        "grid",
        cohesion_studies::sweep::describe(&["dtheta", "dy", "dx"], &sizes),
        n as u128,
        each,
    ))?;
    let mut points = Vec::with_capacity(n);
    for &t in ts {
        for &y in ys {
            for &x in xs {
                points.push([x, y, t]);
            }
        }
    }
    let sweep = SweepOptions {
        threads,
        ..SweepOptions::default()
    };
    study(sweep.validate())?;
    let result = run(py, progress, |watch| {
        sweep_planar(m, &points, &o, &sweep, watch, &Discard)
    })?;
    let result = study(result)?;
    let (mut codes, mut periods, mut t_event) =
        (vec![0i16; n], vec![f64::NAN; n], vec![f64::NAN; n]);
    let errors = PyDict::new(py);
    for item in &result.items {
        let i = item.index;
        match &item.result {
            Ok(c) => {
                codes[i] = code(c.class);
                periods[i] = c.period.unwrap_or(f64::NAN);
                t_event[i] = c.t_event.unwrap_or(f64::NAN);
            }
            Err(e) => {
                codes[i] = MotionClass::ALL.len() as i16;
                errors.set_item(i, e.to_string())?;
            }
        }
    }
    let d = PyDict::new(py);
    d.set_item("codes", PyArray1::from_vec(py, codes))?;
    d.set_item("periods", PyArray1::from_vec(py, periods))?;
    d.set_item("t_event", PyArray1::from_vec(py, t_event))?;
    d.set_item("errors", errors)?;
    Ok(d)
}

/// The code of a class: its position in `MotionClass::ALL`.
fn code(c: MotionClass) -> i16 {
    MotionClass::ALL.iter().position(|&a| a == c).unwrap_or(0) as i16
}
