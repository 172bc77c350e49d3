//! Schools of N swimmers and their studies: the school run with its group metrics
//! ([`run_school`]), milling rings ([`milling`]), ensembles of runs ([`ensemble`])
//! and the speed of the summations ([`bench`]).
//!
//! A school is N swimmers from an [`Arrangement`] integrated with the paper's RK4
//! scheme or DOP853 on the N-body sum of the induced velocities — direct (exact,
//! O(N²), parallel from `cohesion_model::group::PARALLEL_FROM` swimmers), the fast
//! multipole method (O(N), 3d, `cohesion_model::fmm`) or Barnes–Hut (3d,
//! `cohesion_model::tree`). The run advances in chunks of `metrics_dt`; after each,
//! the group metrics (`cohesion_model::metrics`: subgroups as connected components
//! at the cohesion distance, the diverged fraction 1 − largest/N, the polarisation
//! |Σ n|/N and the milling |Σ r̂ × n|/N) go to the caller's [`SchoolSink`], and every
//! `snapshot_dt` the state, which the caller may keep to resume from
//! ([`Start::Resume`]). Collisions (`cohesion_model::Contact`, a cell list from
//! `cohesion_model::contact::CELL_LIST_FROM` swimmers on) stop the run or remove the
//! pair ([`CollisionPolicy`]). Swimmers are numbered from 1 and keep their numbers.
//!
//! Limits: the size of a run (swimmers, memory, rows, snapshots) is known from its
//! options before any work ([`limits`], [`school_size`]); a state to resume from is
//! checked against the options ([`SchoolState::check`]).

mod arrangement;
pub mod bench;
pub mod ensemble;
pub mod limits;
pub mod milling;
mod options;
mod resume;
mod run;
mod state;

pub use arrangement::{Arrangement, SPHERE_MIN_DISTANCE, initial_group};
pub use limits::{SchoolSize, school_size};
pub use options::{CollisionPolicy, SchoolOptions, Summation};
pub use run::run_school;
pub use state::{
    Collision, FinalMetrics, MetricsRow, Recorder, SchoolRun, SchoolSink, SchoolState,
    SchoolSummary, Start,
};
