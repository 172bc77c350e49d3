//! `cohesion slurm phase|volume|ensemble [the command's options] --tasks N --out DIR`:
//! the command as a Slurm job array of N shards and a merge job after it
//! (`cohesion_slurm::JobArray`). DIR receives `array.sh`, `merge.sh`, `submit.sh`,
//! `job.json`, `logs/`, the tasks' outputs (`parts/part-K.csv`, or the ensemble's
//! `ensemble/`) and, once merged, the result (`phase.csv`, `volume.csv` or
//! `ensemble.csv`). Task K is shard K/N (`$SLURM_ARRAY_TASK_ID` = K, 1-based) and
//! always resumes, so requeues, preemptions and resubmissions (`--only 3,17`) lose
//! nothing and repeat nothing. The command's options are checked and its work counted
//! before anything is written; `--tasks` above the work is refused.

mod args;
mod argv;
mod work;

use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use clap::{ArgMatches, Subcommand};
use cohesion_slurm::{
    DEFAULT_MAX_ARRAY, JobArray, MergeCommand, Resources, TASK, TaskSet, check_tasks,
};

use args::REFUSED;
pub use args::{JobFlags, SlurmArgs, SlurmCommand, SlurmEnsemble, SlurmPhase, SlurmVolume};

/// The ids of the job options (not passed on to the tasks; `out` neither: each
/// task has its own).
const JOB_IDS: [&str; 8] = [
    "tasks",
    "partition",
    "time",
    "cpus_per_task",
    "mem",
    "checkpoint_before",
    "submit",
    "only",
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
    check_tasks(job.tasks, work, unit).map_err(flag_error)?;
    let array = job_array(name, job, out, options)?;
    let only = match &job.only {
        Some(text) => TaskSet::parse(text, job.tasks).map_err(flag_error)?,
        None => TaskSet::all(job.tasks),
    };
    if job.submit && !cohesion_slurm::on_path("sbatch") {
        anyhow::bail!(
            "--submit: sbatch is not on the PATH; write the scripts without --submit and run submit.sh on the cluster"
        );
    }
    if array.dir.exists() && !array.dir.is_dir() {
        anyhow::bail!("--out {}: is not a directory", array.dir.display());
    }
    array.validate().map_err(flag_error)?;
    array.check_directory().map_err(flag_error)?;
    prepare(&array, name)?;
    array.write().map_err(flag_error)?;
    report(&array, work, unit, &only, job.submit);
    if job.submit {
        let (array_id, merge_id) = array.submit(&only).map_err(flag_error)?;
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
        checkpoint_before: job.checkpoint_before,
    };
    let dir = std::path::absolute(out).with_context(|| format!("--out {}", out.display()))?;
    let exe = std::env::current_exe()
        .and_then(|p| p.canonicalize())
        .context("cannot find the cohesion executable")?
        .display()
        .to_string();
    let n = job.tasks;
    let at = |p: &str| dir.join(p).display().to_string();
    let mut command = vec![exe.clone(), name.to_string()];
    command.extend(options);
    let shard = format!("--shard={TASK}/{n}");
    let (task_args, merge, result) = if name == "ensemble" {
        let merge = MergeCommand {
            head: vec![exe, "ensemble-merge".into(), at("ensemble")],
            per_task: None,
            tail: vec![
                format!("--shards={n}"),
                format!("--out={}", at("ensemble.csv")),
            ],
        };
        let args = vec![shard, format!("--out={}", at("ensemble"))];
        (args, merge, dir.join("ensemble.csv"))
    } else {
        let part = at(&format!("parts/part-{TASK}.csv"));
        let result = dir.join(format!("{name}.csv"));
        let merge = MergeCommand {
            head: vec![exe, "merge".into()],
            per_task: Some(part.clone()),
            tail: vec![format!("--out={}", result.display())],
        };
        let args = vec![shard, "--resume".into(), format!("--out={part}")];
        (args, merge, result)
    };
    Ok(JobArray {
        name: name.to_string(),
        dir,
        tasks: n,
        command,
        task_args,
        merge,
        result,
        workdir: std::env::current_dir().context("cannot read the current directory")?,
        resources,
    })
}

/// Creates the tasks' output directory (and the job directory).
fn prepare(array: &JobArray, name: &str) -> Result<()> {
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
        let script = array.dir.join("submit.sh").display().to_string();
        eprintln!(
            "slurm: submit with: bash {}{which}",
            cohesion_slurm::quote(&script)
        );
    }
}

/// A job-array error with its option named as the flag.
fn flag_error(e: cohesion_slurm::SlurmError) -> anyhow::Error {
    let text = e.to_string();
    anyhow::anyhow!(match &e {
        cohesion_slurm::SlurmError::Invalid { option, .. } => {
            text.replacen(option, &format!("--{}", option.replace('_', "-")), 1)
        }
        cohesion_slurm::SlurmError::TooManyTasks { .. } => text.replacen("tasks", "--tasks", 1),
        _ => text,
    })
}
