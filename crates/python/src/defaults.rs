//! The library's default options of each study, as dicts: the one source of the
//! defaults the Python docstrings and stubs state (checked by the pytest suite).

use cohesion_studies::ClassifyOptions;
use cohesion_studies::orbit::{FamilyOptions, RefineOptions};
use cohesion_studies::pair::{BoundaryOptions, HeteroclinicOptions, SpeedOptions};
use cohesion_studies::school::SchoolOptions;
use cohesion_studies::school::milling::MillingOptions;
use cohesion_studies::simulate::RunOptions;
use pyo3::prelude::*;

use crate::errors::value;
use crate::options::to_object;

/// The studies whose options [`defaults`] knows.
const STUDIES: &str = "classify, simulate, refine_orbit, orbit_family, boundary, heteroclinic, school, milling, speed";

/// The default options of `study` as a dict.
#[pyfunction]
pub fn defaults<'py>(py: Python<'py>, study: &str) -> PyResult<Bound<'py, PyAny>> {
    match study {
        "classify" => to_object(py, &ClassifyOptions::default()),
        "simulate" => to_object(py, &RunOptions::default()),
        "refine_orbit" => to_object(py, &RefineOptions::default()),
        "orbit_family" => to_object(py, &FamilyOptions::default()),
        "boundary" => to_object(py, &BoundaryOptions::default()),
        "heteroclinic" => to_object(py, &HeteroclinicOptions::default()),
        "school" => to_object(py, &SchoolOptions::default()),
        "milling" => to_object(py, &MillingOptions::default()),
        "speed" => to_object(py, &SpeedOptions::default()),
        _ => Err(value(format!(
            "study must be one of {STUDIES}, got {study:?}"
        ))),
    }
}
