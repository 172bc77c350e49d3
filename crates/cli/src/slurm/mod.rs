//! `cohesion slurm phase|volume|ensemble [the command's options] --tasks N --out DIR`:
//! the command as a Slurm job array of N shards and a merge job after it
//! (`cohesion_slurm::JobArray`). DIR receives `array.sh`, `merge.sh`, `submit.sh`,
//! `job.json`, `logs/`, the tasks' outputs (`parts/part-K.csv`, or the ensemble's
//! `ensemble/`) and, once merged, the result (`phase.csv`, `volume.csv` or
//! `ensemble.csv`). Task K is shard K/N (`$SLURM_ARRAY_TASK_ID` = K, 1-based) and
//! always resumes, so requeues, preemptions and resubmissions (`--only 3,17`) lose
//! nothing and repeat nothing. The command's options are checked and its work counted
//! before anything is written; `--tasks` above the work is refused.

mod argv;
mod work;

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::{ArgMatches, Args, Subcommand};
use cohesion_slurm::{
    DEFAULT_MAX_ARRAY, JobArray, MergeCommand, Resources, TASK, TaskSet, check_tasks,
};

use crate::ensemble::EnsembleArgs;
use crate::phase::{PhaseArgs, VolumeArgs};

/// Arguments of `cohesion slurm`.
#[derive(Debug, Args)]
pub struct SlurmArgs {
    /// The command to run as a job array.
    #[command(subcommand)]
    pub command: SlurmCommand,
}

const OUT_HELP: &str =
    "The job directory: scripts, logs/, the tasks' outputs and the merged result";

/// The commands `cohesion slurm` runs as job arrays.
#[derive(Debug, Subcommand)]
pub enum SlurmCommand {
    /// `cohesion phase` (a planar grid, a points file or a non-planar slice).
    #[command(allow_negative_numbers = true, mut_arg("out", |a| a.help(OUT_HELP)))]
    Phase(Box<SlurmPhase>),
    /// `cohesion volume`.
    #[command(allow_negative_numbers = true, mut_arg("out", |a| a.help(OUT_HELP)))]
    Volume(Box<SlurmVolume>),
    /// `cohesion ensemble`.
    #[command(
        args_override_self = true,
        allow_negative_numbers = true,
        mut_arg("out", |a| a.help(OUT_HELP).required(true))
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
    /// least 5 minutes. Default: the partition's.
    #[arg(long)]
    pub time: Option<String>,
    /// CPUs of each task (also its thread count).
    #[arg(long, default_value_t = 1)]
    pub cpus_per_task: usize,
    /// Memory of each task (e.g. 4G); default: the site's.
    #[arg(long)]
    pub mem: Option<String>,
    /// Submit the array and the merge job now (needs sbatch on the PATH) and print
    /// their job ids.
    #[arg(long)]
    pub submit: bool,
    /// Only these tasks (e.g. 3,17 or 20-25), to run again those that failed or
    /// were cancelled: with --submit they are submitted, with a new merge job.
    #[arg(long)]
    pub only: Option<String>,
}

/// The ids of the job options (not passed on to the tasks; `out` neither: each
/// task has its own).
const JOB_IDS: [&str; 7] = [
    "tasks",
    "partition",
    "time",
    "cpus_per_task",
    "mem",
    "submit",
    "only",
];

/// The command's options that a job array sets itself or cannot use, and why.
const REFUSED: [(&str, &str); 8] = [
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

/// `cohesion slurm`: `matches` are those of `slurm`, `max_memory` the global
/// `--max-memory` (passed on to the tasks).
pub fn run(a: &SlurmArgs, matches: &ArgMatches, max_memory: Option<u128>) -> Result<()> {
    let (name, sub) = matches
        .subcommand()
        .context("cohesion slurm needs a command")?;
    let definition = SlurmCommand::augment_subcommands(clap::Command::new("slurm"));
    let command = definition
        .find_subcommand(name)
        .context("an unknown slurm command")?;
    let skip: Vec<&str> = std::iter::once("out").chain(JOB_IDS).collect();
    let mut options = argv::explicit(command, sub, &skip, &REFUSED)?;
    if let Some(bytes) = max_memory {
        options.push(format!("--max-memory={bytes}"));
    }
    let (job, work, unit, out) = match &a.command {
        SlurmCommand::Phase(p) => (
            &p.job,
            work::phase(&p.command)?,
            "configurations",
            &p.command.sweep.out,
        ),
        SlurmCommand::Volume(v) => (
            &v.job,
            work::volume(&v.command)?,
            "voxels",
            &v.command.sweep.out,
        ),
        SlurmCommand::Ensemble(e) => (
            &e.job,
            work::ensemble(&e.command)?,
            "members",
            &e.command.school.out,
        ),
    };
    check_tasks(job.tasks, work, unit).map_err(|e| anyhow::anyhow!(flag_error(e)))?;
    let array = job_array(name, job, out, options)?;
    let only = match &job.only {
        Some(text) => {
            TaskSet::parse(text, job.tasks).map_err(|e| anyhow::anyhow!(flag_error(e)))?
        }
        None => TaskSet::all(job.tasks),
    };
    if job.submit && !cohesion_slurm::on_path("sbatch") {
        anyhow::bail!(
            "--submit: sbatch is not on the PATH; write the scripts without --submit and run submit.sh on the cluster"
        );
    }
    array
        .check_directory()
        .map_err(|e| anyhow::anyhow!(flag_error(e)))?;
    prepare(&array, name)?;
    array.write().map_err(|e| anyhow::anyhow!(flag_error(e)))?;
    report(&array, work, unit, &only, job.submit);
    if job.submit {
        let (array_id, merge_id) = array
            .submit(&only)
            .map_err(|e| anyhow::anyhow!(flag_error(e)))?;
        println!(
            "submitted: array job {array_id} (tasks {} of {}), merge job {merge_id}; the result will be {}",
            only.array_spec(),
            array.tasks,
            array.result.display()
        );
    }
    Ok(())
}

/// The job array of `name` with the task options `options`, into the directory `out`.
fn job_array(name: &str, job: &JobFlags, out: &Path, options: Vec<String>) -> Result<JobArray> {
    let resources = Resources {
        partition: job.partition.clone(),
        time: job.time.clone(),
        cpus_per_task: job.cpus_per_task,
        mem: job.mem.clone(),
    };
    resources
        .validate()
        .map_err(|e| anyhow::anyhow!(flag_error(e)))?;
    let dir = std::path::absolute(out).with_context(|| format!("--out {}", out.display()))?;
    let exe = std::env::current_exe()
        .and_then(|p| p.canonicalize())
        .context("cannot find the cohesion executable")?
        .display()
        .to_string();
    let n = job.tasks;
    let at = |p: &str| dir.join(p).display().to_string();
    let mut task = vec![exe.clone(), name.to_string()];
    task.extend(options);
    let (merge, result) = if name == "ensemble" {
        task.extend([
            format!("--shard={TASK}/{n}"),
            format!("--out={}", at("ensemble")),
        ]);
        let merge = MergeCommand {
            head: vec![exe, "ensemble-merge".into(), at("ensemble")],
            per_task: None,
            tail: vec![
                format!("--shards={n}"),
                format!("--out={}", at("ensemble.csv")),
            ],
        };
        (merge, dir.join("ensemble.csv"))
    } else {
        let part = at(&format!("parts/part-{TASK}.csv"));
        task.extend([
            format!("--shard={TASK}/{n}"),
            "--resume".into(),
            format!("--out={part}"),
        ]);
        let result = dir.join(format!("{name}.csv"));
        let merge = MergeCommand {
            head: vec![exe, "merge".into()],
            per_task: Some(part),
            tail: vec![format!("--out={}", result.display())],
        };
        (merge, result)
    };
    Ok(JobArray {
        name: name.to_string(),
        dir,
        tasks: n,
        task,
        merge,
        result,
        workdir: std::env::current_dir().context("cannot read the current directory")?,
        resources,
    })
}

/// Creates the job directory and the tasks' output directory.
fn prepare(array: &JobArray, name: &str) -> Result<()> {
    if array.dir.is_file() {
        anyhow::bail!("--out {}: is a file, not a directory", array.dir.display());
    }
    let outputs: PathBuf = array.dir.join(if name == "ensemble" {
        "ensemble"
    } else {
        "parts"
    });
    std::fs::create_dir_all(&outputs)
        .with_context(|| format!("cannot create {}", outputs.display()))
}

/// What was written, and how to submit it (stderr).
fn report(array: &JobArray, work: usize, unit: &str, only: &TaskSet, submit: bool) {
    let n = array.tasks;
    let d = array.dir.display();
    eprintln!(
        "slurm: wrote {d}/array.sh ({n} tasks, {work} {unit}: at most {} per task), {d}/merge.sh and {d}/submit.sh",
        work.div_ceil(n)
    );
    if n > DEFAULT_MAX_ARRAY {
        eprintln!(
            "slurm: note: {n} tasks; many sites cap arrays at {DEFAULT_MAX_ARRAY} (see `scontrol show config | grep MaxArraySize`)"
        );
    }
    if !submit {
        let which = if only.len() == n {
            String::new()
        } else {
            format!(" {}", only.array_spec())
        };
        eprintln!("slurm: submit with: bash {d}/submit.sh{which}");
    }
}

/// A job-array error with its option named as the flag.
fn flag_error(e: cohesion_slurm::SlurmError) -> String {
    let text = e.to_string();
    match &e {
        cohesion_slurm::SlurmError::Invalid { option, .. } => {
            text.replacen(option, &format!("--{}", option.replace('_', "-")), 1)
        }
        cohesion_slurm::SlurmError::TooManyTasks { .. } => text.replacen("tasks", "--tasks", 1),
        _ => text,
    }
}
