//! The extension module `cohesion._core` of the Python package `cohesion`: the
//! studies of `cohesion-studies` called directly (never the CLI), with NumPy arrays
//! for the bulk data and plain dicts (through serde) for the rest.
//!
//! The public API is the pure-Python layer in `python/cohesion/` (argument handling,
//! docstrings, result classes that pickle); this module is its engine and is not
//! meant to be called directly. Conventions are the toolkit's (`docs/data.md`):
//! lengths in body lengths ℓ, times in ℓ/U, planar angles in radians, the
//! non-planar angles of the paper in degrees (`*_deg`).
//!
//! * Options arrive as keyword dicts and are deserialised into the studies' options
//!   structs ([`options`]), so an unknown or mistyped option is a `ValueError` naming
//!   it, and the defaults are the library's.
//! * Errors ([`errors`]): a bad value (`StudyError::InvalidOption`, `Conflict`,
//!   `TooLarge`, a model error) is a `ValueError` with the library's message (the
//!   CLI's, with the option named as the keyword argument); a computation that
//!   failed is a `RuntimeError`; a panic is a `RuntimeError`, never a crash.
//! * Every study runs on a worker thread with the GIL released ([`run`]); the
//!   calling thread checks for Ctrl-C and reports progress. The memory a study will
//!   hold is checked against the machine ([`cohesion_studies::Budget::of_machine`])
//!   before any work.
#![warn(missing_docs)]

use pyo3::prelude::*;

mod classify;
mod continuation;
mod defaults;
mod errors;
mod options;
mod orbit;
mod pair;
mod run;
mod school;
mod simulate;
mod sweep;
mod unequal;

/// The module `cohesion._core`.
#[pymodule]
fn _core(m: &Bound<'_, PyModule>) -> PyResult<()> {
    m.add("__version__", env!("CARGO_PKG_VERSION"))?;
    m.add_function(wrap_pyfunction!(defaults::defaults, m)?)?;
    m.add_function(wrap_pyfunction!(simulate::simulate, m)?)?;
    m.add_function(wrap_pyfunction!(classify::classify, m)?)?;
    m.add_function(wrap_pyfunction!(classify::classify_nonplanar, m)?)?;
    m.add_function(wrap_pyfunction!(classify::class_names, m)?)?;
    m.add_function(wrap_pyfunction!(classify::cohesive_classes, m)?)?;
    m.add_function(wrap_pyfunction!(classify::max_threads, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::axis, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::phase, m)?)?;
    m.add_function(wrap_pyfunction!(sweep::phase_nonplanar, m)?)?;
    m.add_function(wrap_pyfunction!(pair::speed, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::refine_orbit_nonplanar, m)?)?;
    m.add_function(wrap_pyfunction!(pair::equilibria, m)?)?;
    m.add_function(wrap_pyfunction!(pair::boundary, m)?)?;
    m.add_function(wrap_pyfunction!(pair::heteroclinic, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::refine_orbit, m)?)?;
    m.add_function(wrap_pyfunction!(orbit::orbit_family, m)?)?;
    m.add_function(wrap_pyfunction!(unequal::equilibria_search, m)?)?;
    m.add_function(wrap_pyfunction!(unequal::boundary_edge, m)?)?;
    m.add_function(wrap_pyfunction!(unequal::refine_cycle, m)?)?;
    m.add_function(wrap_pyfunction!(continuation::continue_pair, m)?)?;
    m.add_function(wrap_pyfunction!(school::school, m)?)?;
    m.add_function(wrap_pyfunction!(school::milling, m)?)?;
    Ok(())
}
