//! The arguments of `cohesion slurm`: the command's own (flattened) and the job's.

use clap::{Args, Subcommand};

use crate::ensemble::EnsembleArgs;
use crate::phase::{PhaseArgs, VolumeArgs};

/// Arguments of `cohesion slurm`.
#[derive(Debug, Args)]
pub struct SlurmArgs {
    /// The command to run as a job array.
    #[command(subcommand)]
    pub command: SlurmCommand,
}

/// The command's options that a job array sets itself or cannot use, and why: refused
/// by name, and left out of the help.
pub(super) const REFUSED: [(&str, &str); 8] = [
    ("shard", "task K of --tasks N is shard K/N"),
    ("resume", "every task resumes"),
    (
        "force",
        "a requeued task would start its members again; delete the directory instead",
    ),
    ("plot", "the tasks compute shards; plot the merged file"),
    ("json", "the tasks write logs (DIR/logs)"),
    ("stop_after", "it is for testing --resume"),
    ("stop_at", "it is for testing --resume"),
    ("abort_at", "it is for testing --resume"),
];

/// An argument of the command as `cohesion slurm` shows it: `--out` is the job
/// directory, the options in [`REFUSED`] are hidden.
fn job_view(a: clap::Arg) -> clap::Arg {
    match a.get_id().as_str() {
        "out" => a.help(OUT_HELP),
        id if REFUSED.iter().any(|(r, _)| *r == id) => a.hide(true),
        _ => a,
    }
}

const OUT_HELP: &str =
    "The job directory: scripts, logs/, the tasks' outputs and the merged result";

/// The commands `cohesion slurm` runs as job arrays.
#[derive(Debug, Subcommand)]
pub enum SlurmCommand {
    /// `cohesion phase` (a planar grid, a points file or a non-planar slice).
    #[command(allow_negative_numbers = true, mut_args(job_view))]
    Phase(Box<SlurmPhase>),
    /// `cohesion volume`.
    #[command(allow_negative_numbers = true, mut_args(job_view))]
    Volume(Box<SlurmVolume>),
    /// `cohesion ensemble`.
    #[command(
        args_override_self = true,
        allow_negative_numbers = true,
        mut_args(job_view),
        mut_arg("out", |a| a.required(true))
    )]
    Ensemble(Box<SlurmEnsemble>),
}

/// `cohesion slurm phase`.
#[derive(Debug, Args)]
pub struct SlurmPhase {
    /// The options of `cohesion phase`.
    #[command(flatten)]
    pub command: PhaseArgs,
    /// The job array.
    #[command(flatten)]
    pub job: JobFlags,
}

/// `cohesion slurm volume`.
#[derive(Debug, Args)]
pub struct SlurmVolume {
    /// The options of `cohesion volume`.
    #[command(flatten)]
    pub command: VolumeArgs,
    /// The job array.
    #[command(flatten)]
    pub job: JobFlags,
}

/// `cohesion slurm ensemble`.
#[derive(Debug, Args)]
pub struct SlurmEnsemble {
    /// The options of `cohesion ensemble`.
    #[command(flatten)]
    pub command: EnsembleArgs,
    /// The job array.
    #[command(flatten)]
    pub job: JobFlags,
}

/// The options of the job array.
#[derive(Clone, Debug, Args)]
pub struct JobFlags {
    /// Number of array tasks N: task K computes shard K/N (at most the work).
    #[arg(long)]
    pub tasks: usize,
    /// Partition (queue) of the tasks and of the merge job; default: the site's.
    #[arg(long)]
    pub partition: Option<String>,
    /// Time limit of each task, in Slurm's forms (e.g. 02:00:00, 1-12:00:00); at
    /// least 5 minutes and twice --checkpoint-before. Default: the partition's.
    #[arg(long)]
    pub time: Option<String>,
    /// CPUs of each task (also its thread count).
    #[arg(long, default_value_t = 1)]
    pub cpus_per_task: usize,
    /// Memory of each task (e.g. 4G); default: the site's.
    #[arg(long)]
    pub mem: Option<String>,
    /// Seconds before the time limit at which a task stops, keeping its work, and
    /// requeues itself: more than one configuration (or school chunk) takes.
    #[arg(long, value_name = "SECONDS", default_value_t = cohesion_slurm::SIGNAL_SECONDS)]
    pub checkpoint_before: u64,
    /// Submit the array and the merge job now (needs sbatch on the PATH) and print
    /// their job ids.
    #[arg(long)]
    pub submit: bool,
    /// Only these tasks (e.g. 3,17 or 20-25), to run again those that failed or
    /// were cancelled: with --submit they are submitted, with a new merge job.
    #[arg(long)]
    pub only: Option<String>,
}
