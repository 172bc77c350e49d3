//! `simulate`: a planar pair, a non-planar pair or N swimmers in the lab frame
//! (`cohesion_studies::simulate`), the trajectory as NumPy arrays.

use cohesion_studies::Budget;
use cohesion_studies::simulate::{Initial, RunOptions, SwimmerSpec, simulate as run_simulation};
use numpy::{PyArray1, PyArrayMethods, PyReadonlyArray2};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{study, value};
use crate::options::{NONPLANAR, PLANAR, finite_each, from_kwargs, model, to_object};
use crate::run::run;

/// Simulates from one of: `planar` (Δx, Δy, Δθ), `nonplanar` (Δx, Δy, Δz, Δα°,
/// Δβ°) or `centres` with `orientations` ((N, d) arrays); `options` are the fields of
/// `RunOptions`; `speed_ratio` and `length_ratio` are swimmer 2's of a pair. Returns a dict: `t` (n,), `states` (n, k), `reduced` (n, 3) or None,
/// `events`, `outcome`, `summary`.
#[pyfunction]
#[pyo3(signature = (model_name, options=None, planar=None, nonplanar=None, centres=None, orientations=None, speed_ratio=1.0, length_ratio=1.0))]
#[allow(clippy::too_many_arguments)]
pub fn simulate<'py>(
    py: Python<'py>,
    model_name: &str,
    options: Option<&Bound<'py, PyDict>>,
    planar: Option<[f64; 3]>,
    nonplanar: Option<[f64; 5]>,
    centres: Option<PyReadonlyArray2<'py, f64>>,
    orientations: Option<PyReadonlyArray2<'py, f64>>,
    speed_ratio: f64,
    length_ratio: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let m = model(model_name)?;
    let o: RunOptions = from_kwargs(py, options)?;
    let pair = crate::unequal::ratios(m, speed_ratio, length_ratio)?;
    let initial = match (planar, nonplanar, centres, orientations) {
        (Some(q), None, None, None) => {
            finite_each(&PLANAR, &q)?;
            study(Initial::planar(m, q).and_then(|i| i.with_pair(pair)))?
        }
        (None, Some(p), None, None) => {
            finite_each(&NONPLANAR, &p)?;
            let i = Initial::nonplanar(m, [p[0], p[1], p[2]], p[3], p[4]);
            study(i.and_then(|i| i.with_pair(pair)))?
        }
        (None, None, Some(c), Some(n)) if pair.is_identical() => {
            study(Initial::swimmers(m, &specs(&c, &n)?, "arrays"))?
        }
        (None, None, Some(_), Some(_)) => {
            return Err(value(
                "speed_ratio and length_ratio set swimmer 2 of a pair; N swimmers are identical",
            ));
        }
        _ => {
            return Err(value(
                "give a planar pair, a non-planar pair or centres with orientations",
            ));
        }
    };
    study(o.validate())?;
    study(o.check_memory(initial.x0.len(), &Budget::of_machine(None)))?;
    let out = run(py, None, |_| run_simulation(initial, &o))?;
    let out = study(out)?;
    let d = PyDict::new(py);
    let (n, k) = (out.traj.len(), out.traj.dim);
    d.set_item("t", PyArray1::from_slice(py, &out.traj.t))?;
    d.set_item(
        "states",
        PyArray1::from_slice(py, &out.traj.x).reshape([n, k])?,
    )?;
    let reduced = out.reduced_series().map(|r| r.concat());
    match reduced {
        Some(r) => d.set_item("reduced", PyArray1::from_vec(py, r).reshape([n, 3])?)?,
        None => d.set_item("reduced", py.None())?,
    }
    d.set_item("events", to_object(py, &out.events)?)?;
    d.set_item("outcome", out.outcome().as_str())?;
    d.set_item("summary", to_object(py, &out.summary(&o))?)?;
    Ok(d)
}

/// The swimmers of (N, d) arrays of centres and orientations.
fn specs(
    c: &PyReadonlyArray2<'_, f64>,
    n: &PyReadonlyArray2<'_, f64>,
) -> PyResult<Vec<SwimmerSpec>> {
    let (c, n) = (c.as_array(), n.as_array());
    if c.shape() != n.shape() {
        return Err(value(format!(
            "centres and orientations must have one shape, got {:?} and {:?}",
            c.shape(),
            n.shape()
        )));
    }
    for (name, a) in [("centres", &c), ("orientations", &n)] {
        if let Some(v) = a.iter().find(|v| !v.is_finite()) {
            return Err(value(format!("{name} must be finite, got {v}")));
        }
    }
    Ok(c.rows()
        .into_iter()
        .zip(n.rows())
        .map(|(c, n)| SwimmerSpec {
            centre: c.to_vec(),
            orientation: n.to_vec(),
            speed: None,
            length: None,
        })
        .collect())
}
