//! `phase` and `phase_nonplanar`: the classifier over the product of arbitrary value
//! lists (`cohesion_studies::sweep::{sweep_planar, sweep_nonplanar}`), in parallel,
//! the classes as an integer array.

use cohesion_studies::classify::{Classification, NonPlanarClassification, PaperParameters};
use cohesion_studies::sweep::{
    Discard, SweepItem, SweepOptions, bytes_per_point, describe, product, sweep_nonplanar,
    sweep_planar,
};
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
/// message of a point whose classification failed). With `symmetry` (the default)
/// one configuration of each symmetry orbit of the points is classified and the
/// others are filled from it (`cohesion_studies::sweep::symmetry`; for unequal
/// swimmers, `speed_ratio` and `length_ratio` other than 1, the mirror only).
#[pyfunction]
#[pyo3(signature = (model_name, dx, dy, dtheta, threads=None, progress=None, options=None, symmetry=true, speed_ratio=1.0, length_ratio=1.0))]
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
    symmetry: bool,
    speed_ratio: f64,
    length_ratio: f64,
) -> PyResult<Bound<'py, PyDict>> {
    let m = model(model_name)?;
    let o = crate::unequal::classify_options(py, m, options, speed_ratio, length_ratio)?;
    let (xs, ys, ts) = (dx.as_slice()?, dy.as_slice()?, dtheta.as_slice()?);
    let n = grid_size::<[f64; 3], Classification>(&[("dtheta", ts), ("dy", ys), ("dx", xs)])?;
    let mut points = Vec::with_capacity(n);
    for &t in ts {
        for &y in ys {
            for &x in xs {
                points.push([x, y, t]);
            }
        }
    }
    let sweep = SweepOptions {
        symmetry,
        ..sweep_options(threads)?
    };
    let result = run(py, progress, |watch| {
        sweep_planar(m, &points, &o, &sweep, watch, &Discard)
    })?;
    arrays(py, &study(result)?.items, n)
}

/// Classifies every non-planar configuration (paper §III.D, the 3d model) of the
/// product of the five value lists, Δβ outermost and Δx innermost: point
/// (a, b, c, d, e) at flat index (((a·nα + b)·nz + c)·ny + d)·nx + e. Returns the
/// dict of [`phase`].
#[pyfunction]
#[pyo3(signature = (dx, dy, dz, dalpha_deg, dbeta_deg, threads=None, progress=None, options=None))]
#[allow(clippy::too_many_arguments)]
pub fn phase_nonplanar<'py>(
    py: Python<'py>,
    dx: PyReadonlyArray1<'py, f64>,
    dy: PyReadonlyArray1<'py, f64>,
    dz: PyReadonlyArray1<'py, f64>,
    dalpha_deg: PyReadonlyArray1<'py, f64>,
    dbeta_deg: PyReadonlyArray1<'py, f64>,
    threads: Option<usize>,
    progress: Option<&Bound<'py, PyAny>>,
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyDict>> {
    let o: ClassifyOptions = from_kwargs(py, options)?;
    study(o.validate())?;
    let (xs, ys, zs) = (dx.as_slice()?, dy.as_slice()?, dz.as_slice()?);
    let (al, be) = (dalpha_deg.as_slice()?, dbeta_deg.as_slice()?);
    let axes = [
        ("dbeta_deg", be),
        ("dalpha_deg", al),
        ("dz", zs),
        ("dy", ys),
        ("dx", xs),
    ];
    let n = grid_size::<PaperParameters, NonPlanarClassification>(&axes)?;
    let mut points = Vec::with_capacity(n);
    for &b in be {
        for &a in al {
            for &z in zs {
                for &y in ys {
                    for &x in xs {
                        points.push(PaperParameters::from([x, y, z, a, b]));
                    }
                }
            }
        }
    }
    let sweep = sweep_options(threads)?;
    let result = run(py, progress, |watch| {
        sweep_nonplanar(&points, &o, &sweep, watch, &Discard)
    })?;
    arrays(py, &study(result)?.items, n)
}

/// The number of points of the product of the named value lists: each non-empty and
/// finite, the product within the sweep's limit and the memory budget (the sweep's
/// points `P` and results `R`, and the 18 bytes of the arrays returned per point: a
/// code, a period, an event time).
fn grid_size<P, R>(axes: &[(&'static str, &[f64])]) -> PyResult<usize> {
    for &(name, v) in axes {
        finite(name, v)?;
        study(cohesion_studies::at_least(name, v.len(), 1))?;
    }
    let names: Vec<&str> = axes.iter().map(|a| a.0).collect();
    let sizes: Vec<usize> = axes.iter().map(|a| a.1.len()).collect();
    let n = study(product("grid", &names, &sizes))?;
    let each = bytes_per_point::<P, R>() + 18;
    study(Budget::of_machine(None).check("grid", describe(&names, &sizes), n as u128, each))?;
    Ok(n)
}

/// The sweep options of a call: its thread count.
fn sweep_options(threads: Option<usize>) -> PyResult<SweepOptions> {
    let sweep = SweepOptions {
        threads,
        ..SweepOptions::default()
    };
    study(sweep.validate())?;
    Ok(sweep)
}

/// What the arrays of a diagram read off a classification.
trait Outcome {
    fn class(&self) -> MotionClass;
    fn period(&self) -> Option<f64>;
    fn t_event(&self) -> Option<f64>;
}

/// The [`Outcome`] of a classification type with `class`, `period` and `t_event`
/// fields.
macro_rules! outcome {
    ($t:ty) => {
        impl Outcome for $t {
            fn class(&self) -> MotionClass {
                self.class
            }
            fn period(&self) -> Option<f64> {
                self.period
            }
            fn t_event(&self) -> Option<f64> {
                self.t_event
            }
        }
    };
}
outcome!(Classification);
outcome!(NonPlanarClassification);

/// The dict of a diagram of `n` points from the sweep's items.
fn arrays<'py, P, R: Outcome>(
    py: Python<'py>,
    items: &[SweepItem<P, R>],
    n: usize,
) -> PyResult<Bound<'py, PyDict>> {
    let (mut codes, mut periods, mut t_event) =
        (vec![0i16; n], vec![f64::NAN; n], vec![f64::NAN; n]);
    let errors = PyDict::new(py);
    for item in items {
        let i = item.index;
        match &item.result {
            Ok(c) => {
                codes[i] = code(c.class());
                periods[i] = c.period().unwrap_or(f64::NAN);
                t_event[i] = c.t_event().unwrap_or(f64::NAN);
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

/// The values of the grid axis `start:stop:count` (`cohesion_studies::sweep::Axis`,
/// validated as the CLI validates it), bit for bit the CLI's.
#[pyfunction]
pub fn axis<'py>(
    py: Python<'py>,
    start: f64,
    stop: f64,
    count: usize,
) -> PyResult<Bound<'py, PyArray1<f64>>> {
    let a = cohesion_studies::sweep::Axis::new(start, stop, count);
    study(a.validate("axis"))?;
    study(Budget::of_machine(None).check("count", count, count as u128, 8))?;
    Ok(PyArray1::from_vec(py, a.values()))
}

/// The code of a class: its position in `MotionClass::ALL`.
fn code(c: MotionClass) -> i16 {
    MotionClass::ALL
        .iter()
        .position(|&a| a == c)
        .expect("MotionClass::ALL lists every class") as i16
}
