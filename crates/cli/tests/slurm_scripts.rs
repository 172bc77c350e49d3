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
