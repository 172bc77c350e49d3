//! A job array of shards and the merge job after it: the job's description, the
//! record `job.json` that a rerun in the same directory must match, the writing of
//! the scripts ([`crate::script`]) and their submission.

use std::path::{Path, PathBuf};

use serde::{Deserialize, Serialize};

use crate::error::{Result, SlurmError};
use crate::resources::Resources;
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

/// A job array: `tasks` runs of `command` followed by `task_args` (where `{task}`
/// is the task's number), and a merge.
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct JobArray {
    /// Short name, e.g. `phase` (jobs are `cohesion-<name>`, `cohesion-<name>-merge`).
    pub name: String,
    /// The job directory (absolute): scripts, `logs/`, `jobs.txt`.
    pub dir: PathBuf,
    /// Number of tasks N.
    pub tasks: usize,
    /// The task's command, the same for every task (the program first, then the
    /// user's options): written as given.
    pub command: Vec<String>,
    /// The task's own arguments after it, `{task}` standing for its number.
    pub task_args: Vec<String>,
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
    command: Vec<String>,
    task_args: Vec<String>,
    merge: MergeCommand,
    workdir: PathBuf,
}

/// The longest merge command line accepted, bytes (Linux allows 2 MiB of arguments
/// and environment together).
pub const MAX_MERGE_ARGS: usize = 1 << 20;

impl JobArray {
    fn identity(&self) -> Identity {
        Identity {
            name: self.name.clone(),
            tasks: self.tasks,
            command: self.command.clone(),
            task_args: self.task_args.clone(),
            merge: self.merge.clone(),
            workdir: self.workdir.clone(),
        }
    }

    /// Checks what the scripts cannot express: a job directory whose path holds `%`
    /// (sbatch expands it in `--output`) or a control character, and a merge
    /// command line beyond [`MAX_MERGE_ARGS`] (too many tasks for the path).
    pub fn validate(&self) -> Result<()> {
        self.resources.validate()?;
        let dir = self.dir.display().to_string();
        if dir.contains('%') || dir.chars().any(char::is_control) {
            return Err(SlurmError::invalid(
                "out",
                &dir,
                "a directory whose path has no % and no control character (sbatch reads it in #SBATCH lines)",
            ));
        }
        if let Some(file) = &self.merge.per_task {
            let width = file.len() + self.tasks.to_string().len() + 1;
            if self.tasks.saturating_mul(width) > MAX_MERGE_ARGS {
                return Err(SlurmError::invalid(
                    "tasks",
                    self.tasks,
                    format!(
                        "at most {} with this job directory (the merge names every part on one command line)",
                        MAX_MERGE_ARGS / width
                    ),
                ));
            }
        }
        Ok(())
    }

    /// Refuses a job directory that holds another job (other command, options, task
    /// count or working directory: its `job.json` differs); resources may differ.
    pub fn check_directory(&self) -> Result<()> {
        let record = self.dir.join("job.json");
        match std::fs::read_to_string(&record) {
            Ok(text) => {
                let old: Identity =
                    serde_json::from_str(&text).map_err(|e| SlurmError::io("read", &record, e))?;
                if old == self.identity() {
                    Ok(())
                } else {
                    Err(SlurmError::OtherJob {
                        dir: self.dir.display().to_string(),
                        what: "its command, options, task count or working directory".into(),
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
