//! The scripts of `cohesion slurm`, run by bash without Slurm: each task of the
//! array is the script with `SLURM_ARRAY_TASK_ID` = K (1-based), the merge is
//! `merge.sh`; the merged files must be the bytes of a one-shot run. Also: task
//! numbering and resumption as the issue states them, the refusal of a directory
//! of another job, `--submit` without `sbatch`, and the shards a merge lacks named
//! for `--only`. (On a real Slurm: `slurm_cluster.rs`.)

use std::path::Path;
use std::process::{Command, Output};

fn cohesion_in(dir: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .current_dir(dir)
        .env("COHESION_PROGRESS_SECONDS", "0")
        .args(args)
        .output()
        .unwrap()
}

fn ok(out: Output) -> Output {
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// Runs `script` with bash as array task `k` (no Slurm: the `#SBATCH` lines are comments).
fn bash(script: &Path, k: Option<usize>) -> Output {
    let mut c = Command::new("bash");
    c.arg(script).env("COHESION_PROGRESS_SECONDS", "0");
    if let Some(k) = k {
        c.env("SLURM_ARRAY_TASK_ID", k.to_string());
    }
    c.output().unwrap()
}

fn fresh(name: &str) -> std::path::PathBuf {
    let d = std::env::temp_dir().join(format!(
        "cohesion-slurm-scripts-{name}-{}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

const GRID: [&str; 6] = [
    "--model",
    "2d",
    "--dx=-3:3:9",
    "--dy=-3:3:9",
    "--dtheta",
    "0.4",
];

#[test]
fn the_tasks_and_the_merge_give_the_one_shot_file() {
    let d = fresh("phase");
    let mut args = vec!["slurm", "phase"];
    args.extend(GRID);
    args.extend(["--tasks", "4", "--out", "job"]);
    ok(cohesion_in(&d, &args));
    let job = d.join("job");
    // Tasks 1 and 3 only: the merge names the shards missing and how to rerun them.
    for k in [1, 3] {
        ok(bash(&job.join("array.sh"), Some(k)));
    }
    let merge = bash(&job.join("merge.sh"), None);
    assert!(!merge.status.success());
    let err = String::from_utf8_lossy(&merge.stderr);
    assert!(err.contains("shards 2, 4 of 4 missing"), "{err}");
    assert!(err.contains("--only 2,4"), "{err}");
    for k in [2, 4] {
        ok(bash(&job.join("array.sh"), Some(k)));
    }
    // A finished task run again (a requeue after its end) does nothing and says so.
    let again = ok(bash(&job.join("array.sh"), Some(2)));
    let log = String::from_utf8_lossy(&again.stdout).to_string()
        + &String::from_utf8_lossy(&again.stderr);
    assert!(log.contains("already complete"), "{log}");
    ok(bash(&job.join("merge.sh"), None));
    let mut one = vec!["phase"];
    one.extend(GRID);
    one.extend(["--out", "one.csv"]);
    ok(cohesion_in(&d, &one));
    for (a, b) in [
        ("job/phase.csv", "one.csv"),
        ("job/phase.csv.json", "one.csv.json"),
    ] {
        assert_eq!(
            std::fs::read(d.join(a)).unwrap(),
            std::fs::read(d.join(b)).unwrap(),
            "{a}"
        );
    }
    // The same command again writes the same scripts; another grid is refused.
    let before = std::fs::read(job.join("array.sh")).unwrap();
    ok(cohesion_in(&d, &args));
    assert_eq!(std::fs::read(job.join("array.sh")).unwrap(), before);
    let mut other = args.clone();
    other[4] = "--dx=-3:3:11";
    let out = cohesion_in(&d, &other);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("holds the scripts of another job"));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn the_array_is_numbered_from_one_and_every_task_resumes() {
    let d = fresh("layout");
    let mut args = vec!["slurm", "phase"];
    args.extend(GRID);
    args.extend([
        "--tasks", "3", "--out", "job", "--time", "01:30:00", "--mem", "2G",
    ]);
    ok(cohesion_in(&d, &args));
    let read = |f: &str| std::fs::read_to_string(d.join("job").join(f)).unwrap();
    let array = read("array.sh");
    for line in [
        "#SBATCH --array=1-3",
        "#SBATCH --requeue",
        "#SBATCH --signal=B:USR1@120",
        "#SBATCH --time=01:30:00",
        "#SBATCH --mem=2G",
        "--shard=\"$k\"/3 --resume",
        "k=${SLURM_ARRAY_TASK_ID:?",
    ] {
        assert!(array.contains(line), "{line:?} not in\n{array}");
    }
    // Only the options given are passed on (the defaults are the tasks' own).
    assert!(
        array.contains("--model=2d --dx=-3:3:9 --dy=-3:3:9 --dtheta=0.4 --shard"),
        "{array}"
    );
    assert!(read("merge.sh").contains("#SBATCH --kill-on-invalid-dep=yes"));
    assert!(read("submit.sh").contains("--dependency=\"afterok:$array$after\""));
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn an_ensemble_array_merges_into_the_one_shot_files() {
    let d = fresh("ensemble");
    let members = [
        "--arrangement",
        "ring",
        "--n",
        "8",
        "--radius",
        "3",
        "--t-end",
        "2",
        "--seeds",
        "1:5",
    ];
    let mut args = vec!["slurm", "ensemble"];
    args.extend(members);
    args.extend(["--tasks", "2", "--out", "job"]);
    ok(cohesion_in(&d, &args));
    for k in [1, 2] {
        ok(bash(&d.join("job/array.sh"), Some(k)));
    }
    ok(bash(&d.join("job/merge.sh"), None));
    let mut one = vec!["ensemble"];
    one.extend(members);
    one.extend(["--out", "one"]);
    ok(cohesion_in(&d, &one));
    ok(cohesion_in(
        &d,
        &["ensemble-merge", "one", "--out", "one.csv"],
    ));
    for (a, b) in [
        ("job/ensemble.csv", "one.csv"),
        ("job/ensemble.csv.json", "one.csv.json"),
    ] {
        assert_eq!(
            std::fs::read(d.join(a)).unwrap(),
            std::fs::read(d.join(b)).unwrap(),
            "{a}"
        );
    }
    let _ = std::fs::remove_dir_all(&d);
}

#[test]
fn submit_without_sbatch_is_refused_before_anything_is_written() {
    let d = fresh("nosbatch");
    let out = Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .current_dir(&d)
        .env("PATH", "/nonexistent")
        .args([
            "slurm",
            "phase",
            "--dx=-3:3:9",
            "--dy=-3:3:9",
            "--tasks",
            "2",
            "--out",
            "job",
            "--submit",
        ])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(err.contains("sbatch is not on the PATH"), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(!d.join("job").exists());
    let _ = std::fs::remove_dir_all(&d);
}

/// A 3D diagram at Δθ = 0.3: 40 401 configurations, some seconds per task on one thread.
const SLOW: [&str; 6] = [
    "--dx=-2:2:201",
    "--dy=-2:2:201",
    "--dtheta",
    "0.3",
    "--model",
    "3d",
];

/// Starts task `k` of the array in `job` with bash in the background, `scontrol`
/// replaced by a stub in `bin` that records its arguments.
fn spawn_task(job: &Path, k: usize, bin: &Path) -> std::process::Child {
    Command::new("bash")
        .arg(job.join("array.sh"))
        .env("SLURM_ARRAY_TASK_ID", k.to_string())
        .env("SLURM_JOB_ID", "4242")
        .env("SLURM_ARRAY_JOB_ID", "4240")
        .env("COHESION_PROGRESS_SECONDS", "0")
        .env(
            "PATH",
            format!("{}:{}", bin.display(), std::env::var("PATH").unwrap()),
        )
        .stdout(std::process::Stdio::null())
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap()
}

/// Waits until the partial file of `part` holds `rows` rows (and the task is still going).
fn wait_rows(part: &Path, rows: usize) {
    let partial = std::path::PathBuf::from(format!("{}.partial", part.display()));
    let start = std::time::Instant::now();
    loop {
        let n = std::fs::read_to_string(&partial).map_or(0, |t| t.lines().count());
        if n >= rows {
            return;
        }
        assert!(
            !part.exists(),
            "{} finished before the signal",
            part.display()
        );
        assert!(
            start.elapsed().as_secs() < 120,
            "{} never started",
            part.display()
        );
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
}

fn signal(child: &std::process::Child, sig: &str) {
    let status = Command::new("kill")
        .args([sig, &child.id().to_string()])
        .status()
        .unwrap();
    assert!(status.success());
}

#[test]
fn sigterm_and_the_time_limit_signal_stop_a_task_that_then_resumes() {
    let d = fresh("signals");
    let bin = d.join("bin");
    std::fs::create_dir_all(&bin).unwrap();
    // The stub scontrol: records what the script asks of Slurm.
    let calls = d.join("scontrol.calls");
    let stub = format!("#!/bin/sh\necho \"$@\" >> '{}'\n", calls.display());
    std::fs::write(bin.join("scontrol"), stub).unwrap();
    Command::new("chmod")
        .arg("+x")
        .arg(bin.join("scontrol"))
        .status()
        .unwrap();
    let mut args = vec!["slurm", "phase"];
    args.extend(SLOW);
    args.extend(["--tasks", "2", "--out", "job"]);
    ok(cohesion_in(&d, &args));
    let job = d.join("job");
    let part = job.join("parts/part-1.csv");
    // SIGTERM (a requeue or a cancellation): the run stops, its rows kept, status 143.
    let mut task = spawn_task(&job, 1, &bin);
    wait_rows(&part, 1000);
    signal(&task, "-TERM");
    assert_eq!(task.wait().unwrap().code(), Some(143));
    assert!(!calls.exists(), "SIGTERM must not requeue");
    let kept = std::fs::read_to_string(format!("{}.partial", part.display())).unwrap();
    assert!(
        kept.lines().count() >= 1000,
        "the stopped run lost its rows"
    );
    // SIGUSR1 (the time limit near): the run stops and the task requeues itself.
    let mut task = spawn_task(&job, 1, &bin);
    wait_rows(&part, 3000);
    signal(&task, "-USR1");
    assert_eq!(task.wait().unwrap().code(), Some(0));
    assert_eq!(std::fs::read_to_string(&calls).unwrap(), "requeue 4240_1\n");
    // The requeued task and the other one finish; the merge is the one-shot file.
    for k in [1, 2] {
        let mut t = spawn_task(&job, k, &bin);
        assert_eq!(t.wait().unwrap().code(), Some(0));
    }
    ok(bash(&job.join("merge.sh"), None));
    let mut one = vec!["phase"];
    one.extend(SLOW);
    one.extend(["--out", "one.csv"]);
    ok(cohesion_in(&d, &one));
    assert_eq!(
        std::fs::read(job.join("phase.csv")).unwrap(),
        std::fs::read(d.join("one.csv")).unwrap()
    );
    assert_eq!(std::fs::read_to_string(&calls).unwrap(), "requeue 4240_1\n");
    let _ = std::fs::remove_dir_all(&d);
}
