//! A job array of shards and the merge job after it, as bash scripts for `sbatch`.
//!
//! * `array.sh`: task K (`--array=1-N`, `$SLURM_ARRAY_TASK_ID` = K, 1-based) runs
//!   the command with `{task}` replaced by K, in the background of the script, so
//!   that the script can pass on signals: SIGTERM (a requeue, a preemption,
//!   `scancel`, the time limit) stops the run gracefully, every finished unit kept,
//!   and SIGUSR1, sent [`crate::SIGNAL_SECONDS`] before the time limit
//!   (`--signal=B:USR1@…`), does the same and then requeues the task
//!   (`scontrol requeue`). `#SBATCH --requeue` lets Slurm requeue it too (node
//!   failure, preemption). The command resumes, so a requeued task continues where
//!   it stopped and a finished one does nothing. Its log is `logs/task-K.log`,
//!   appended across restarts, with a progress line every
//!   `COHESION_PROGRESS_SECONDS` (5 by default here).
//! * `merge.sh`: the merge command (`--kill-on-invalid-dep=yes`: if a task fails,
//!   the merge is cancelled instead of waiting forever).
//! * `submit.sh [TASKS]`: submits the array (every task, or those listed, e.g.
//!   `3,17`) and the merge job with `--dependency=afterok:<array>`; tasks of an
//!   earlier submission still queued or running are waited for as well
//!   (`afterany`), and the earlier merge job is cancelled: a resubmission of some
//!   tasks ends in one merge of all of them. Job ids are appended to `jobs.txt`.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::{Result, SlurmError};
use crate::resources::{Resources, SIGNAL_SECONDS};
use crate::shell::{line, quote, word};
use crate::tasks::TaskSet;

/// The merge command: `head`, then the per-task files (if any) for tasks 1..=N,
/// then `tail`.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct MergeCommand {
    /// The arguments before the parts (the program first).
    pub head: Vec<String>,
    /// The file of task `{task}` to list for every task, if the merge takes them.
    pub per_task: Option<String>,
    /// The arguments after the parts.
    pub tail: Vec<String>,
}

/// A job array: `tasks` runs of `task` (with `{task}` their number) and a merge.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct JobArray {
    /// Short name, e.g. `phase` (jobs are `cohesion-<name>`, `cohesion-<name>-merge`).
    pub name: String,
    /// The job directory (absolute): scripts, `logs/`, `jobs.txt`.
    pub dir: PathBuf,
    /// Number of tasks N.
    pub tasks: usize,
    /// The task's command (the program first), `{task}` for its number.
    pub task: Vec<String>,
    /// The merge job's command.
    pub merge: MergeCommand,
    /// The merged result (for the messages).
    pub result: PathBuf,
    /// The working directory of the jobs (`--chdir`): where relative paths in the
    /// commands were meant, the directory the array was written from.
    pub workdir: PathBuf,
    /// What each task asks for.
    pub resources: Resources,
}

/// The identity of a job in `job.json`: what a rerun in the same directory must
/// match (resources may change between submissions).
#[derive(PartialEq, Serialize, Deserialize)]
struct Identity {
    name: String,
    tasks: usize,
    task: Vec<String>,
    merge: MergeCommand,
}

impl JobArray {
    fn directive_lines(&self, resources: &Resources) -> String {
        let chdir = format!(
            "#SBATCH --chdir={}",
            quote(&self.workdir.display().to_string())
        );
        std::iter::once(chdir)
            .chain(resources.directives())
            .map(|l| format!("{l}\n"))
            .collect()
    }

    fn path_word(&self, name: &str) -> String {
        quote(&self.dir.join(name).display().to_string())
    }

    /// The text of `array.sh`.
    pub fn array_script(&self) -> String {
        let n = self.tasks;
        format!(
            r#"#!/bin/bash
# cohesion {name} as a Slurm job array: task K of {n} runs shard K/{n}. Array indices
# are 1-based (--array=1-{n}): $SLURM_ARRAY_TASK_ID is K. Written by `cohesion slurm`;
# submit with submit.sh.
#SBATCH --job-name=cohesion-{name}
#SBATCH --array=1-{n}
#SBATCH --output={log}
#SBATCH --open-mode=append
#SBATCH --requeue
#SBATCH --signal=B:USR1@{signal}
{directives}set -u
k=${{SLURM_ARRAY_TASK_ID:?submit this job array with sbatch (see submit.sh)}}
export COHESION_PROGRESS_SECONDS=${{COHESION_PROGRESS_SECONDS:-5}}
export RAYON_NUM_THREADS=${{SLURM_CPUS_PER_TASK:-1}}
echo "task $k of {n}: job ${{SLURM_JOB_ID:-?}}, start ${{SLURM_RESTART_COUNT:-0}}, $(hostname), $(date '+%F %T')"
# SIGTERM (requeue, preemption, scancel, time limit) stops the run with every finished
# unit kept; SIGUSR1 ({signal} s before the time limit) does the same and requeues the
# task. The run resumes where it stopped.
child=
stop() {{ if [ -n "$child" ]; then kill -TERM "$child" 2>/dev/null; wait "$child"; fi; }}
trap 'stop; exit 143' TERM
trap 'echo "task $k: time limit near: stopping and requeueing"; stop; scontrol requeue "$SLURM_JOB_ID"; exit 0' USR1
{command} &
child=$!
wait "$child"
status=$?
echo "task $k of {n}: exit status $status, $(date '+%F %T')"
exit "$status"
"#,
            name = self.name,
            log = self.path_word("logs/task-%a.log"),
            signal = SIGNAL_SECONDS,
            directives = self.directive_lines(&self.resources),
            command = line(&self.task),
        )
    }

    /// The text of `merge.sh`.
    pub fn merge_script(&self) -> String {
        let m = &self.merge;
        let (parts, list) = match &m.per_task {
            Some(file) => (
                format!(
                    "parts=()\nfor k in $(seq 1 {}); do parts+=({}); done\n",
                    self.tasks,
                    word(file)
                ),
                " \"${parts[@]}\"",
            ),
            None => (String::new(), ""),
        };
        let tail = if m.tail.is_empty() {
            String::new()
        } else {
            format!(" {}", line(&m.tail))
        };
        format!(
            r#"#!/bin/bash
# Merges the {n} tasks of array.sh into {result} (submitted by submit.sh after them).
#SBATCH --job-name=cohesion-{name}-merge
#SBATCH --output={log}
#SBATCH --open-mode=append
#SBATCH --kill-on-invalid-dep=yes
{directives}set -euo pipefail
{parts}exec {head}{list}{tail}
"#,
            n = self.tasks,
            name = self.name,
            result = self.result.display(),
            log = self.path_word("logs/merge.log"),
            directives = self.directive_lines(&Resources {
                cpus_per_task: 1,
                ..self.resources.clone()
            }),
            head = line(&m.head),
        )
    }

    /// The text of `submit.sh`.
    pub fn submit_script(&self) -> String {
        format!(
            r#"#!/bin/bash
# Submits the job array (every task, or those listed: bash submit.sh 3,17) and the
# merge job, which runs once they have all succeeded. Tasks of an earlier submission
# still queued or running are waited for too, and its merge job is replaced.
set -euo pipefail
dir={dir}
tasks=${{1:-1-{n}}}
after=
if [ -s "$dir/jobs.txt" ]; then
  while read -r array merge; do
    if [ -n "$(squeue -h -j "$array" -o %i 2>/dev/null)" ]; then after="$after,afterany:$array"; fi
    scancel "$merge" 2>/dev/null || true
  done <"$dir/jobs.txt"
fi
array=$(sbatch --parsable --array="$tasks" "$dir/array.sh")
array=${{array%%;*}}
merge=$(sbatch --parsable --dependency="afterok:$array$after" "$dir/merge.sh")
merge=${{merge%%;*}}
echo "$array $merge" >>"$dir/jobs.txt"
echo "submitted job array $array (tasks $tasks of {n}) and merge job $merge (after them)"
echo "logs in $dir/logs; the result will be {result}"
"#,
            dir = quote(&self.dir.display().to_string()),
            n = self.tasks,
            result = self.result.display(),
        )
    }

    fn identity(&self) -> Identity {
        Identity {
            name: self.name.clone(),
            tasks: self.tasks,
            task: self.task.clone(),
            merge: self.merge.clone(),
        }
    }

    /// Refuses a job directory that holds another job (other command, options or
    /// task count: its `job.json` differs); resources may differ.
    pub fn check_directory(&self) -> Result<()> {
        let record = self.dir.join("job.json");
        match std::fs::read_to_string(&record) {
            Ok(text) => {
                let old: Option<Identity> = serde_json::from_str(&text).ok();
                if old.as_ref() == Some(&self.identity()) {
                    Ok(())
                } else {
                    Err(SlurmError::OtherJob {
                        dir: self.dir.display().to_string(),
                        what: "its command, options or task count".into(),
                    })
                }
            }
            Err(e) if e.kind() == std::io::ErrorKind::NotFound => Ok(()),
            Err(e) => Err(SlurmError::io("read", &record, e)),
        }
    }

    /// Writes the scripts, `job.json` and `logs/` into the job directory; refuses a
    /// directory that holds another job (other command, options or task count).
    pub fn write(&self) -> Result<()> {
        let dir = &self.dir;
        self.check_directory()?;
        std::fs::create_dir_all(dir.join("logs"))
            .map_err(|e| SlurmError::io("create", &dir.join("logs"), e))?;
        let record = dir.join("job.json");
        let json = serde_json::to_string_pretty(&self.identity())
            .map_err(|e| SlurmError::io("write", &record, e))?;
        write(&record, &(json + "\n"))?;
        write(&dir.join("array.sh"), &self.array_script())?;
        write(&dir.join("merge.sh"), &self.merge_script())?;
        write(&dir.join("submit.sh"), &self.submit_script())
    }

    /// Submits `tasks` (all of them, or some again) with `submit.sh`; needs `sbatch`
    /// on the PATH. Returns the ids of the array job and of the merge job.
    pub fn submit(&self, tasks: &TaskSet) -> Result<(String, String)> {
        if !on_path("sbatch") {
            return Err(SlurmError::Submit(format!(
                "sbatch is not on the PATH; on the cluster run: bash {}",
                self.dir.join("submit.sh").display()
            )));
        }
        let out = std::process::Command::new("bash")
            .arg(self.dir.join("submit.sh"))
            .arg(tasks.array_spec())
            .output()
            .map_err(|e| SlurmError::Submit(format!("cannot run bash: {e}")))?;
        if !out.status.success() {
            let err = String::from_utf8_lossy(&out.stderr);
            return Err(SlurmError::Submit(format!(
                "submit.sh failed ({}): {}",
                out.status,
                err.trim().replace('\n', "; ")
            )));
        }
        let jobs = std::fs::read_to_string(self.dir.join("jobs.txt"))
            .map_err(|e| SlurmError::io("read", &self.dir.join("jobs.txt"), e))?;
        let last = jobs.lines().last().unwrap_or("");
        match last.split_once(' ') {
            Some((a, m)) => Ok((a.to_string(), m.to_string())),
            None => Err(SlurmError::Submit(format!("jobs.txt ends with {last:?}"))),
        }
    }
}

/// Whether `program` is an executable file in a directory of the PATH.
pub fn on_path(program: &str) -> bool {
    std::env::var_os("PATH").is_some_and(|paths| {
        std::env::split_paths(&paths).any(|d| {
            let p = d.join(program);
            p.is_file()
                && std::fs::metadata(&p).is_ok_and(|m| {
                    use std::os::unix::fs::PermissionsExt;
                    m.permissions().mode() & 0o111 != 0
                })
        })
    })
}

fn write(path: &Path, text: &str) -> Result<()> {
    let tmp = path.with_extension("tmp");
    std::fs::write(&tmp, text).map_err(|e| SlurmError::io("write", path, e))?;
    std::fs::rename(&tmp, path).map_err(|e| SlurmError::io("write", path, e))
}
