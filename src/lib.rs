//! # cohesion
//!
//! Re-exports the library crates of the `cohesion` workspace so that the
//! integration tests in `tests/` (which check the model against the paper) and
//! downstream users have one crate to depend on.
//!
//! * [`model`]: the swimmer model (`cohesion-model`);
//! * [`analysis`]: integrators and, later, root finding, continuation and shooting
//!   (`cohesion-analysis`).
#![warn(missing_docs)]

pub use cohesion_analysis as analysis;
pub use cohesion_model as model;
