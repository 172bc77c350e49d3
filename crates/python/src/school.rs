//! Schools of N swimmers (`cohesion_studies::school::run_school`) with their
//! metrics as NumPy arrays, and milling rings (`cohesion_studies::school::milling`).

use cohesion_studies::school::milling::{MillingOptions, milling as milling_table};
use cohesion_studies::school::{
    Arrangement, Collision, MetricsRow, SchoolOptions, SchoolSink, SchoolState, Start,
    initial_group, run_school, school_size,
};
use cohesion_studies::{Budget, Result};
use numpy::{PyArray1, PyArrayMethods};
use pyo3::prelude::*;
use pyo3::types::{PyDict, PyList};

use crate::errors::{renamed, study};
use crate::options::{from_dict, from_kwargs, to_object};
use crate::run::run;

/// What a school run from Python keeps: every metrics row and collision, and the
/// snapshots if asked for.
struct Keep {
    metrics: Vec<MetricsRow>,
    collisions: Vec<Collision>,
    snapshots: Option<Vec<(SchoolState, Vec<usize>)>>,
}

impl SchoolSink for Keep {
    fn metrics(&mut self, row: &MetricsRow) -> Result<()> {
        self.metrics.push(row.clone());
        Ok(())
    }
    fn collision(&mut self, c: &Collision) -> Result<()> {
        self.collisions.push(c.clone());
        Ok(())
    }
    fn snapshot(&mut self, s: &SchoolState, subgroups: &[usize], _checkpoint: bool) -> Result<()> {
        if let Some(v) = &mut self.snapshots {
            v.push((s.clone(), subgroups.to_vec()));
        }
        Ok(())
    }
}

/// Runs the school of `arrangement` (an `Arrangement` dict, `kind` first) with
/// `options` (the fields of `SchoolOptions`). Returns a dict: `metrics` (a dict of
/// arrays), `sizes`, `collisions`, `summary`, the final `state` (N, 2d) with its
/// `swimmers` (numbers from 1) and `subgroups`, and `snapshots` if asked for.
#[pyfunction]
#[pyo3(signature = (arrangement, options=None, snapshots=false, progress=None))]
pub fn school<'py>(
    py: Python<'py>,
    arrangement: &Bound<'py, PyDict>,
    options: Option<&Bound<'py, PyDict>>,
    snapshots: bool,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyDict>> {
    let a: Arrangement = from_dict(arrangement)?;
    let o: SchoolOptions = from_kwargs(py, options)?;
    study(o.validate())?;
    let budget = Budget::of_machine(None);
    let size = study(school_size(&o, &a, budget))?;
    let kept = if snapshots {
        size.bytes()
    } else {
        size.metrics_rows * 100
    };
    study(budget.check("t_end", o.t_end, 1, size.memory.saturating_add(kept)))?;
    let dim = if o.model == cohesion_model::ModelKind::TwoD {
        2
    } else {
        3
    };
    let mut keep = Keep {
        metrics: Vec::new(),
        collisions: Vec::new(),
        snapshots: snapshots.then(Vec::new),
    };
    // The initial group's contact check is parallel: inside the call's own pool.
    let out = run(py, progress, |watch| {
        let x = initial_group(o.model, &a)?;
        run_school(Start::Fresh(x), &o, &mut keep, watch)
    })?;
    let out = study(out)?;
    let d = PyDict::new(py);
    d.set_item("metrics", metrics(py, &keep.metrics)?)?;
    let sizes: Vec<&Vec<usize>> = keep.metrics.iter().map(|r| &r.sizes).collect();
    d.set_item("sizes", sizes)?;
    d.set_item("collisions", to_object(py, &keep.collisions)?)?;
    d.set_item("summary", to_object(py, &out.summary)?)?;
    d.set_item("dim", dim)?;
    state(py, &d, &out.state, &out.subgroups, dim)?;
    match keep.snapshots {
        Some(v) => {
            let list = PyList::empty(py);
            for (s, g) in &v {
                let one = PyDict::new(py);
                one.set_item("t", s.t)?;
                state(py, &one, s, g, dim)?;
                list.append(one)?;
            }
            d.set_item("snapshots", list)?
        }
        None => d.set_item("snapshots", py.None())?,
    }
    Ok(d)
}

/// Sets `state` (N, 2d), `swimmers`, `subgroups` and `t` of `s` in `d`.
fn state(
    py: Python<'_>,
    d: &Bound<'_, PyDict>,
    s: &SchoolState,
    g: &[usize],
    dim: usize,
) -> PyResult<()> {
    let n = s.swimmers.len();
    d.set_item("t", s.t)?;
    d.set_item(
        "state",
        PyArray1::from_slice(py, &s.state).reshape([n, 2 * dim])?,
    )?;
    let signed = |v: &[usize]| PyArray1::from_iter(py, v.iter().map(|&k| k as i64));
    d.set_item("swimmers", signed(&s.swimmers))?;
    d.set_item("subgroups", signed(g))?;
    Ok(())
}

/// The metrics rows as a dict of arrays.
fn metrics<'py>(py: Python<'py>, rows: &[MetricsRow]) -> PyResult<Bound<'py, PyDict>> {
    let d = PyDict::new(py);
    let f = |g: fn(&MetricsRow) -> f64| PyArray1::from_iter(py, rows.iter().map(g));
    let u = |g: fn(&MetricsRow) -> usize| PyArray1::from_iter(py, rows.iter().map(|r| g(r) as i64));
    d.set_item("t", f(|r| r.t))?;
    d.set_item("alive", u(|r| r.alive))?;
    d.set_item("subgroups", u(|r| r.subgroups))?;
    d.set_item("largest", u(|r| r.largest))?;
    d.set_item("diverged_fraction", f(|r| r.diverged_fraction))?;
    d.set_item("polarisation", f(|r| r.polarisation))?;
    d.set_item("milling", f(|r| r.milling))?;
    Ok(d)
}

/// The milling states of a range of ring sizes: the `MillingTable` dict.
#[pyfunction]
#[pyo3(signature = (options=None, progress=None))]
pub fn milling<'py>(
    py: Python<'py>,
    options: Option<&Bound<'py, PyDict>>,
    progress: Option<&Bound<'py, PyAny>>,
) -> PyResult<Bound<'py, PyAny>> {
    let o: MillingOptions = from_kwargs(py, options)?;
    // The range is one argument, `n`, in Python (as `--n` in the CLI).
    study(
        o.validate()
            .map_err(|e| renamed(e, &["n_min", "n_max"], "n")),
    )?;
    let t = study(run(py, progress, |watch| milling_table(&o, watch))?)?;
    to_object(py, &t)
}
