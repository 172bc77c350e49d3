//! The scripts of a [`JobArray`], as bash for `sbatch`.
//!
//! * `array.sh`: task K (`--array=1-N`, `$SLURM_ARRAY_TASK_ID` = K, 1-based) runs
//!   the command and its task arguments with `{task}` replaced by K, in the background of the script, so
//!   that the script can pass on signals: SIGTERM (a requeue, a preemption,
//!   `scancel`, the time limit) stops the run gracefully, every finished unit kept,
//!   and SIGUSR1, sent `checkpoint_before` seconds before the time limit
//!   (`--signal=B:USR1@…`), does the same and then requeues the task
//!   (`scontrol requeue`), unless the run had finished. The script exits with the
//!   run's status (143 if it was stopped). `#SBATCH --requeue` lets Slurm requeue it too (node
//!   failure, preemption). The command resumes, so a requeued task continues where
//!   it stopped and a finished one does nothing. Its log is `logs/task-K.log`,
//!   appended across restarts, with a progress line every
//!   `COHESION_PROGRESS_SECONDS` (5 by default here).
//! * `merge.sh`: the merge command (`--kill-on-invalid-dep=yes`: if a task fails,
//!   the merge is cancelled instead of waiting forever).
//! * `submit.sh [TASKS]`: submits the array (every task, or those listed, e.g.
//!   `3,17`) and the merge job with `--dependency=afterok:<array>`. Arrays of an
//!   earlier submission still queued or running are waited for first, by the new
//!   array and by the merge (`afterany`): a shard never runs twice at once. The
//!   earlier merge job is then cancelled: a resubmission of some tasks ends in one
//!   merge of all of them. Job ids are appended to `jobs.txt`.

use crate::job::JobArray;
use crate::resources::Resources;
use crate::shell::{line, literal, quote, word};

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
status=143
stop() {{ if [ -n "$child" ]; then kill -TERM "$child" 2>/dev/null; wait "$child"; status=$?; fi; }}
requeue() {{
  echo "task $k: time limit near: stopping"
  stop
  if [ "$status" = 0 ]; then exit 0; fi
  echo "task $k: requeueing"
  # The task, not its job id: the last task's job id is the array's, all of it.
  scontrol requeue "${{SLURM_ARRAY_JOB_ID:?}}_$k" || exit 143
  exit 0
}}
trap 'stop; exit "$status"' TERM
trap requeue USR1
{command} {task_args} &
child=$!
wait "$child"
status=$?
echo "task $k of {n}: exit status $status, $(date '+%F %T')"
exit "$status"
"#,
            name = self.name,
            log = self.path_word("logs/task-%a.log"),
            signal = self.resources.checkpoint_before,
            directives = self.directive_lines(&self.resources),
            command = literal(&self.command),
            task_args = line(&self.task_args),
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
            head = literal(&m.head),
        )
    }

    /// The text of `submit.sh`.
    pub fn submit_script(&self) -> String {
        format!(
            r#"#!/bin/bash
# Submits the job array (every task, or those listed: bash submit.sh 3,17) and the
# merge job, which runs once they have all succeeded. Arrays of an earlier submission
# still queued or running are waited for first, and its merge job is replaced.
set -euo pipefail
dir={dir}
result={result}
tasks=${{1:-1-{n}}}
case $tasks in
  '' | *[!0-9,-]*) echo "submit.sh: tasks are numbers and ranges, e.g. 3,17,20-25 (got $tasks)" >&2; exit 2 ;;
esac
for t in ${{tasks//[,-]/ }}; do
  if [ "$t" -lt 1 ] || [ "$t" -gt {n} ]; then echo "submit.sh: task $t is not within 1..{n}" >&2; exit 2; fi
done
after=
old=
if [ -s "$dir/jobs.txt" ]; then
  while read -r array merge; do
    if [ -n "$(squeue -h -j "$array" -o %i 2>/dev/null </dev/null)" ]; then after="$after,afterany:$array"; fi
    old="$old $merge"
  done <"$dir/jobs.txt"
fi
first=()
if [ -n "$after" ]; then first=(--dependency="${{after#,}}"); fi
array=$(sbatch --parsable ${{first[@]+"${{first[@]}}"}} --array="$tasks" "$dir/array.sh")
array=${{array%%;*}}
merge=$(sbatch --parsable --dependency="afterok:$array$after" "$dir/merge.sh")
merge=${{merge%%;*}}
for m in $old; do scancel "$m" 2>/dev/null </dev/null || true; done
echo "$array $merge" >>"$dir/jobs.txt"
echo "submitted job array $array (tasks $tasks of {n}) and merge job $merge (after them)"
echo "logs in $dir/logs; the result will be $result"
"#,
            dir = quote(&self.dir.display().to_string()),
            result = quote(&self.result.display().to_string()),
            n = self.tasks,
        )
    }
}
