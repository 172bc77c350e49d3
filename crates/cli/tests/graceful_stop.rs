//! SIGTERM stops the resumable commands gracefully: a phase sweep keeps its partial
//! files and exits 143, and `--resume` then writes the bytes of a run straight
//! through; a school run checkpoints where it stopped, exits 143, and resumed writes
//! the files of a run straight through (every file, byte for byte; `summary.json`
//! but its peak memory).

use std::path::{Path, PathBuf};
use std::process::{Child, Command, Stdio};
use std::time::{Duration, Instant};

mod common;

fn dir(name: &str) -> PathBuf {
    common::dir("graceful-stop", name)
}

/// `cohesion args`, started in the background with progress lines off.
fn spawn(args: &[&str]) -> Child {
    Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .args(args)
        .env("COHESION_PROGRESS_SECONDS", "0")
        .stdout(Stdio::null())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap()
}

/// The number of lines of `path` (0 if it does not exist).
fn lines(path: &Path) -> usize {
    std::fs::read(path).map_or(0, |b| b.iter().filter(|&&c| c == b'\n').count())
}

/// Waits until `path` has more than `n` lines, then sends SIGTERM to `child`; its
/// exit code and stderr.
fn terminate_after(mut child: Child, path: &Path, n: usize) -> (Option<i32>, String) {
    let t0 = Instant::now();
    while lines(path) <= n {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before it could be stopped"
        );
        assert!(t0.elapsed() < Duration::from_secs(120), "no progress");
        std::thread::sleep(Duration::from_millis(5));
    }
    let killed = Command::new("kill")
        .args(["-TERM", &child.id().to_string()])
        .status()
        .unwrap();
    assert!(killed.success());
    let out = child.wait_with_output().unwrap();
    (
        out.status.code(),
        String::from_utf8_lossy(&out.stderr).into_owned(),
    )
}

/// A 3d sweep of 6561 points on one thread: a few seconds.
const SWEEP: [&str; 10] = [
    "phase",
    "--model",
    "3d",
    "--dx=-3:3:81",
    "--dy=-3:3:81",
    "--no-symmetry",
    "--threads",
    "1",
    "--shard",
    "1/1",
];

#[test]
fn a_sweep_stopped_by_sigterm_resumes_into_the_straight_run() {
    let d = dir("sweep");
    std::fs::create_dir_all(&d).unwrap();
    let (out, whole) = (d.join("stopped.csv"), d.join("whole.csv"));
    let partial = d.join("stopped.csv.partial");
    let args = [&SWEEP[..], &["--out", out.to_str().unwrap()]].concat();
    let (code, err) = terminate_after(spawn(&args), &partial, 50);
    assert_eq!(code, Some(143), "{err}");
    let last = err.lines().last().unwrap_or("");
    assert!(
        last.starts_with("error: stopped by a signal: ")
            && last.contains(" of 6561 points of this shard in ")
            && last.ends_with("stopped.csv.partial; continue with --resume"),
        "{err}"
    );
    assert!(!out.exists(), "no final file after a stop");
    let kept = lines(&partial);
    assert!(kept > 50 && kept < 6561, "{kept} rows kept");
    assert!(d.join("stopped.csv.partial.json").exists());
    let done: usize = last
        .trim_start_matches("error: stopped by a signal: ")
        .split(' ')
        .next()
        .unwrap()
        .parse()
        .unwrap();
    assert_eq!(done, kept, "the message counts the rows kept");
    let o = common::cohesion(&[&args[..], &["--resume"]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(!partial.exists());
    let straight = [&SWEEP[..], &["--out", whole.to_str().unwrap()]].concat();
    common::run_ok(&straight);
    assert_eq!(std::fs::read(&out).unwrap(), std::fs::read(&whole).unwrap());
    assert_eq!(
        std::fs::read(d.join("stopped.csv.json")).unwrap(),
        std::fs::read(d.join("whole.csv.json")).unwrap()
    );
    let _ = std::fs::remove_dir_all(d);
}

/// 100 swimmers with collisions (`remove`) to t = 40: a few seconds.
const SCHOOL: [&str; 15] = [
    "school",
    "--arrangement",
    "sphere",
    "--n",
    "100",
    "--density",
    "0.05",
    "--noise",
    "0.3",
    "--on-collision",
    "remove",
    "--t-end",
    "40",
    "--snapshot-dt",
    "10",
];

#[test]
fn a_school_stopped_by_sigterm_resumes_into_the_straight_run() {
    let (stopped, whole) = (dir("school-stopped"), dir("school-whole"));
    let args = [&SCHOOL[..], &["--out", stopped.to_str().unwrap()]].concat();
    // Stopped after the row of t = 4 (between the checkpoints at 0 and 10).
    let (code, err) = terminate_after(spawn(&args), &stopped.join("metrics.csv"), 5);
    assert_eq!(code, Some(143), "{err}");
    let last = err.lines().last().unwrap_or("");
    assert!(
        last.starts_with("error: stopped by a signal: the run up to t = ")
            && last.ends_with("; continue with --resume"),
        "{err}"
    );
    assert!(!stopped.join("summary.json").exists());
    let c: serde_json::Value =
        serde_json::from_slice(&std::fs::read(stopped.join("checkpoint.json")).unwrap()).unwrap();
    let t = c["state"]["t"].as_f64().unwrap();
    assert!(t > 0.0 && t < 40.0, "checkpoint at t = {t}");
    assert!(last.contains(&format!("t = {t} in ")), "{err}");
    let o = common::cohesion(&[&args[..], &["--resume"]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    common::run_ok(&[&SCHOOL[..], &["--out", whole.to_str().unwrap()]].concat());
    let (a, b) = (common::run_files(&stopped), common::run_files(&whole));
    let names = |v: &[(String, Vec<u8>)]| v.iter().map(|f| f.0.clone()).collect::<Vec<_>>();
    assert_eq!(names(&a), names(&b));
    for ((name, x), (_, y)) in a.iter().zip(&b) {
        assert!(x == y, "{name} differs");
    }
    for d in [stopped, whole] {
        let _ = std::fs::remove_dir_all(d);
    }
}
