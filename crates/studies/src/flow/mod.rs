//! The flow of one body: the streamlines of the velocity induced by one swimmer or
//! one vortex ring ([`streamlines`], paper Figs. 1 and 2), and how each body samples
//! a linear flow u = A x to turn ([`sampling`], Figs. 4 and 6).

pub mod sampling;
pub mod streamlines;

pub use sampling::{SampleFlow, SamplingRate, rates};
pub use streamlines::{Plane, Singularity, SingularityKind, StreamlineOptions, Streamlines};
