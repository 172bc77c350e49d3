//! `classify` and `classify_nonplanar`: the motion classifier of one configuration
//! (`cohesion_studies::classify`), its evidence as a dict.

use cohesion_studies::classify::{
    PaperParameters, classify_model, classify_nonplanar as classify_np, paper_state,
};
use cohesion_studies::{ClassifyOptions, MotionClass};
use pyo3::prelude::*;
use pyo3::types::PyDict;

use crate::errors::{study, value};
use crate::options::{NONPLANAR, PLANAR, finite_each, from_kwargs, model, three_d, to_object};
use crate::run::run;
use crate::unequal::classify_options;

/// The class names in code order: the motion classes, then `error` (a point whose
/// classification failed).
#[pyfunction]
pub fn class_names() -> Vec<&'static str> {
    MotionClass::ALL
        .iter()
        .map(|c| c.as_str())
        .chain(["error"])
        .collect()
}

/// The names of the cohesive classes (`MotionClass::is_cohesive`).
#[pyfunction]
pub fn cohesive_classes() -> Vec<&'static str> {
    MotionClass::ALL
        .iter()
        .filter(|c| c.is_cohesive())
        .map(|c| c.as_str())
        .collect()
}

/// The most worker threads a call may ask for (64 per core).
#[pyfunction]
pub fn max_threads() -> usize {
    cohesion_studies::progress::max_threads()
}

/// Classifies the planar configuration `q` = (Δx, Δy, Δθ) of a pair whose swimmer 2
/// has the speed ratio `speed_ratio` and the length ratio `length_ratio`: the
/// `Classification` as a dict.
#[pyfunction]
#[pyo3(signature = (model_name, q, options=None, speed_ratio=1.0, length_ratio=1.0))]
pub fn classify<'py>(
    py: Python<'py>,
    model_name: &str,
    q: [f64; 3],
    options: Option<&Bound<'py, PyDict>>,
    speed_ratio: f64,
    length_ratio: f64,
) -> PyResult<Bound<'py, PyAny>> {
    let m = model(model_name)?;
    let o = classify_options(py, m, options, speed_ratio, length_ratio)?;
    finite_each(&PLANAR, &q)?;
    let c = study(run(py, None, |_| classify_model(m, q, &o))?)?;
    refuse_overlap(c.class, &o)?;
    to_object(py, &c)
}

/// Classifies the non-planar configuration `p` = (Δx, Δy, Δz, Δα°, Δβ°) of the paper
/// (§III.D; the 3d model): the `NonPlanarClassification` as a dict.
#[pyfunction]
#[pyo3(signature = (model_name, p, options=None))]
pub fn classify_nonplanar<'py>(
    py: Python<'py>,
    model_name: &str,
    p: [f64; 5],
    options: Option<&Bound<'py, PyDict>>,
) -> PyResult<Bound<'py, PyAny>> {
    three_d(model_name, "non-planar configurations")?;
    let o: ClassifyOptions = from_kwargs(py, options)?;
    finite_each(&NONPLANAR, &p)?;
    study(o.validate())?;
    let x0 = study(paper_state(p))?;
    let c = study(run(py, None, |_| classify_np(x0, &o))?)?;
    refuse_overlap(c.class, &o)?;
    let d = to_object(py, &c)?;
    d.set_item(
        "paper_parameters",
        to_object(py, &PaperParameters::from(p))?,
    )?;
    d.set_item("body_state", x0.to_vec())?;
    Ok(d)
}

/// A start in contact has no motion: for one configuration that is an error, not a
/// class (as in the CLI; `phase` keeps the class `overlap`).
fn refuse_overlap(class: MotionClass, o: &ClassifyOptions) -> PyResult<()> {
    if class == MotionClass::Overlap {
        return Err(value(format!(
            "the swimmers overlap at the start (charges closer than charge_contact {} or bodies closer than body_contact {}): there is no motion to classify",
            o.charge_contact, o.body_contact
        )));
    }
    Ok(())
}
