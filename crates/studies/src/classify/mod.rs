//! The motion classifier of a pair: planar ([`classify_pair`], paper §III) and
//! non-planar ([`classify_nonplanar`], paper §III.D).
//!
//! The classes are [`MotionClass`]; the criteria and thresholds are in
//! `docs/classifier.md` and in the docs of [`planar`] and [`nonplanar`]. A
//! classification carries its evidence (event times, period, windings, crossings of
//! the reversors' fixed sets) so that a caller can check the verdict.

mod chains;
mod class;
pub mod geometry;
pub mod nonplanar;
mod options;
pub mod planar;

pub use class::MotionClass;
pub use nonplanar::{
    NonPlanarClassification, PaperParameters, classify_nonplanar, paper_state, planar_of,
};
pub use options::{ClassifyOptions, check_pair, check_pair_model};
pub use planar::{Classification, classify, classify_model, classify_pair, classify_periodic};
