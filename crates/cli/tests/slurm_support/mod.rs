//! A single-node Slurm cluster for the test of `cohesion slurm`
//! (`.ci/slurm-cluster`), and the Slurm commands the test uses.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};
use std::time::{Duration, Instant};

/// The longest wait for a job, seconds (the jobs of the test take well under one).
const JOB_TIMEOUT: u64 = 300;

/// A running cluster; dropping it stops the daemons it started (also when a step of
/// the test fails).
pub struct Cluster {
    /// Its configuration, state and logs.
    pub dir: PathBuf,
    /// `SLURM_CONF`.
    pub conf: PathBuf,
}

fn script() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../../.ci/slurm-cluster")
}

impl Cluster {
    /// Starts the cluster under `dir`; `Err` says why Slurm cannot run here.
    pub fn start(dir: &Path) -> Result<Cluster, String> {
        let out = Command::new("bash")
            .arg(script())
            .args(["start", dir.to_str().unwrap()])
            .output()
            .map_err(|e| format!("cannot run .ci/slurm-cluster: {e}"))?;
        let stderr = String::from_utf8_lossy(&out.stderr).trim().to_string();
        let cluster = Cluster {
            dir: dir.to_path_buf(),
            conf: dir.join("slurm.conf"),
        };
        match out.status.code() {
            Some(0) => Ok(cluster),
            Some(3) => Err(stderr),
            _ => panic!("the cluster did not start: {stderr}"),
        }
    }

    /// A Slurm command against this cluster.
    pub fn command(&self, program: &str) -> Command {
        let mut c = Command::new(program);
        c.env("SLURM_CONF", &self.conf);
        c
    }

    /// Runs a Slurm command and returns its stdout (panics on failure).
    pub fn run(&self, program: &str, args: &[&str]) -> String {
        let out = self.command(program).args(args).output().unwrap();
        assert!(
            out.status.success(),
            "{program} {args:?}: {}",
            String::from_utf8_lossy(&out.stderr)
        );
        String::from_utf8(out.stdout).unwrap()
    }

    /// The state of job `id` (`RUNNING`, `PENDING`, `COMPLETED`, …).
    pub fn state(&self, id: &str) -> String {
        let text = self.run("scontrol", &["show", "job", id]);
        text.split_whitespace()
            .find_map(|w| w.strip_prefix("JobState="))
            .unwrap_or("")
            .to_string()
    }

    /// Waits until `done(state)` holds for job `id`; returns the state.
    pub fn wait_for(&self, id: &str, done: impl Fn(&str) -> bool) -> String {
        let start = Instant::now();
        loop {
            let s = self.state(id);
            if done(&s) {
                return s;
            }
            assert!(
                start.elapsed() < Duration::from_secs(JOB_TIMEOUT),
                "job {id} still {s} after {JOB_TIMEOUT} s; slurmctld log:\n{}",
                std::fs::read_to_string(self.dir.join("log/slurmctld.log")).unwrap_or_default()
            );
            std::thread::sleep(Duration::from_millis(200));
        }
    }

    /// Waits until job `id` has ended and asserts that it completed.
    pub fn wait_completed(&self, id: &str, log: &Path) {
        let s = self.wait_for(id, |s| {
            !matches!(
                s,
                "PENDING" | "RUNNING" | "CONFIGURING" | "COMPLETING" | "REQUEUED"
            )
        });
        assert_eq!(
            s,
            "COMPLETED",
            "job {id}; its log:\n{}",
            std::fs::read_to_string(log).unwrap_or_default()
        );
    }
}

impl Drop for Cluster {
    fn drop(&mut self) {
        let _ = Command::new("bash")
            .arg(script())
            .args(["stop", self.dir.to_str().unwrap()])
            .status();
    }
}

/// The array and merge job ids in the output of `cohesion slurm … --submit`.
pub fn job_ids(out: &Output) -> (String, String) {
    let text = String::from_utf8_lossy(&out.stdout);
    let after = |key: &str| -> String {
        let rest = &text[text
            .find(key)
            .unwrap_or_else(|| panic!("no {key:?} in {text}"))
            + key.len()..];
        rest.chars().take_while(char::is_ascii_digit).collect()
    };
    (after("array job "), after("merge job "))
}

/// The rows in the partial file of `out` (0 if there is none).
pub fn partial_rows(out: &Path) -> usize {
    let mut p = out.as_os_str().to_owned();
    p.push(".partial");
    std::fs::read_to_string(PathBuf::from(p)).map_or(0, |t| t.lines().count())
}

/// Waits until the partial file of `out` has at least `rows` rows (the task is
/// computing, past its start).
pub fn wait_rows(out: &Path, rows: usize) {
    let start = Instant::now();
    while partial_rows(out) < rows {
        assert!(
            !out.exists(),
            "{} was finished before the test could interrupt it",
            out.display()
        );
        assert!(
            start.elapsed() < Duration::from_secs(JOB_TIMEOUT),
            "{} never started",
            out.display()
        );
        std::thread::sleep(Duration::from_millis(50));
    }
}
