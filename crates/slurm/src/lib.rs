//! Slurm job arrays of cohesion's sharded runs.
//!
//! A sweep or an ensemble split into N shards (`--shard K/N`) becomes a job array
//! of N tasks and a merge job that depends on it ([`JobArray`]): task K runs shard
//! K, resumably, and the merge joins the shards into the file a single run gives.
//!
//! Conventions, stated once:
//! * array indices are 1-based: `--array=1-N`, and `$SLURM_ARRAY_TASK_ID` is the
//!   shard's K (never `K+1`);
//! * every task resumes (`--resume`): a requeued, preempted or resubmitted task
//!   continues where it stopped, and a finished one does nothing;
//! * a subset of tasks runs again with `submit.sh 3,17` ([`TaskSet`]);
//! * resources ([`Resources`]) are checked against Slurm's syntax before any file is
//!   written.
//!
//! The crate writes and submits scripts; it knows nothing of the physics or of the
//! command line that builds the commands.
#![warn(missing_docs)]

mod error;
mod job;
mod resources;
mod script;
mod shell;
mod tasks;

pub use error::{Result, SlurmError};
pub use job::{JobArray, MAX_MERGE_ARGS, MergeCommand, on_path};
pub use resources::{
    MAX_CPUS, MIN_SECONDS, MIN_SIGNAL_SECONDS, Resources, SIGNAL_SECONDS, time_seconds,
};
pub use shell::{TASK, quote};
pub use tasks::ranges;
pub use tasks::{DEFAULT_MAX_ARRAY, MAX_TASKS, TaskSet, check_tasks};
