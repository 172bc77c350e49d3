//! The studies of `cohesion` as a library: everything the toolkit computes beyond a
//! vector field, with typed options and typed results, and no input/output.
//!
//! A study composes the model's maps (`cohesion-model`) with the numerical
//! algorithms (`cohesion-analysis`): the motion classifier ([`classify`]), sweeps
//! of the classifier over grids and lists ([`sweep`]), relative periodic orbits and
//! their families ([`orbit`]), the pair studies (relative equilibria, the cohesion
//! boundary, heteroclinic connections, the state space, the in-line speed:
//! [`pair`]), the flow of one swimmer ([`flow`]), schools and their ensembles
//! ([`school`]) and simulations ([`simulate`]).
//!
//! Conventions (`docs/data.md`): lengths in body lengths ℓ, velocities in the
//! self-propelled speed U, times in ℓ/U, angles in radians (a field in degrees ends
//! in `_deg`), swimmers numbered from 1 in every output.
//!
//! Every options struct has `Default`, serde and `validate()`; every study returns
//! `Result<_, StudyError>` whose variants name the option or value at fault (by its
//! field name); long studies report to a [`Progress`] observer and take a thread
//! count. This crate never depends on a command-line parser, a plotting library or
//! a file format.
#![warn(missing_docs)]

pub mod budget;
pub mod classify;
pub mod continuation;
mod error;
pub mod flow;
pub mod orbit;
pub mod pair;
mod pair_model;
pub mod progress;
pub mod report;
pub mod report_unequal;
pub mod school;
pub mod simulate;
pub mod sweep;

pub use budget::Budget;
pub use classify::{ClassifyOptions, MotionClass};
pub use error::{Result, StudyError, at_least, at_most, finite, positive};
pub use pair_model::ring_pair;
pub use progress::{Progress, Silent, with_threads};
