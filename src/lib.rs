//! # cohesion
//!
//! Re-exports the library crates of the `cohesion` workspace so that the
//! integration tests in `tests/` (which check the model against the paper) and
//! downstream users have one crate to depend on.
//!
//! * [`model`]: the swimmer model (`cohesion-model`);
//! * [`analysis`]: integrators, root finding, continuation, shooting, stability
//!   (`cohesion-analysis`);
//! * [`studies`]: every study with typed options and results (`cohesion-studies`).
#![warn(missing_docs)]

pub use cohesion_analysis as analysis;
pub use cohesion_model as model;
pub use cohesion_studies as studies;
