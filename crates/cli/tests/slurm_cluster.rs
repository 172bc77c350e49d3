//! `cohesion slurm` on a real Slurm: a single-node cluster on this host
//! (`.ci/slurm-cluster`, Debian's slurm-wlm and munge, as root), on which job arrays
//! of a 3D phase diagram, a non-planar slice and an ensemble must merge into files
//! byte-identical to one-shot runs, also when a running task is requeued
//! (`scontrol requeue`), another cancelled (`scancel --signal=KILL`), a third
//! killed outright (SIGKILL to its process) and a fourth sent the time-limit signal
//! (SIGUSR1, on which it requeues itself); the cancelled and the killed ones are
//! submitted again with `--only`. `.ci/run` runs it with `COHESION_SLURM_TEST=1`; without that variable,
//! or where Slurm cannot be installed, it says so and passes.

mod slurm_support;

use std::path::{Path, PathBuf};

use slurm_support::{Cluster, job_ids, wait_rows};

/// A 3D diagram at Δθ = 0.3 (no symmetry images there): 160 801 configurations,
/// about four seconds per task on one core (the interruptions below must land while
/// the tasks run).
const PHASE: [&str; 6] = ["--dx", "-2:2:401", "--dy", "-2:2:401", "--dtheta", "0.3"];
/// A non-planar slice (Δx, Δα) at Δy = 1.
const SLICE: [&str; 7] = [
    "--nonplanar",
    "--dx",
    "-3:3:41",
    "--dalpha",
    "-90:90:41",
    "--dy",
    "1",
];
/// Eight rings of 30 swimmers.
const ENSEMBLE: [&str; 10] = [
    "--arrangement",
    "ring",
    "--n",
    "30",
    "--radius",
    "6",
    "--t-end",
    "20",
    "--seeds",
    "1:8",
];

fn cohesion(cluster: &Cluster, args: &[&str]) -> std::process::Output {
    let out = cluster
        .command(env!("CARGO_BIN_EXE_cohesion"))
        .env("COHESION_PROGRESS_SECONDS", "1")
        .args(args)
        .output()
        .unwrap();
    assert!(
        out.status.success(),
        "cohesion {args:?}: {}",
        String::from_utf8_lossy(&out.stderr)
    );
    out
}

/// `cohesion slurm <command> <options> --tasks 4 --out DIR [more] --submit`.
fn submit(cluster: &Cluster, command: &[&str], dir: &Path, more: &[&str]) -> (String, String) {
    let mut args = vec!["slurm"];
    args.extend(command);
    args.extend(["--tasks", "4", "--out", dir.to_str().unwrap(), "--submit"]);
    args.extend(more);
    job_ids(&cohesion(cluster, &args))
}

fn same_bytes(a: &Path, b: &Path) {
    let (x, y) = (std::fs::read(a).unwrap(), std::fs::read(b).unwrap());
    assert!(x == y, "{} and {} differ", a.display(), b.display());
}

fn with_json(p: &Path) -> PathBuf {
    PathBuf::from(format!("{}.json", p.display()))
}

#[test]
fn job_arrays_on_a_single_node_slurm_match_one_shot_runs() {
    if std::env::var_os("COHESION_SLURM_TEST").is_none() {
        eprintln!(
            "skipped: the Slurm test starts a single-node cluster as root; .ci/run runs it (COHESION_SLURM_TEST=1)"
        );
        return;
    }
    let root = std::env::temp_dir().join(format!("cohesion-slurm-test-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&root);
    let cluster = match Cluster::start(&root.join("cluster")) {
        Ok(c) => c,
        Err(why) => {
            eprintln!("skipped: Slurm cannot run on this machine: {why}");
            return;
        }
    };
    phase_with_interruptions(&cluster, &root);
    nonplanar_slice(&cluster, &root);
    ensemble(&cluster, &root);
    drop(cluster);
    let _ = std::fs::remove_dir_all(&root);
}

fn phase_with_interruptions(cluster: &Cluster, root: &Path) {
    let dir = root.join("phase");
    let (array, merge) = submit(cluster, &[&["phase"][..], &PHASE].concat(), &dir, &[]);
    let part = |k: usize| dir.join(format!("parts/part-{k}.csv"));
    let task = |k: usize| format!("{array}_{k}");
    // Task 1 requeued mid-run, then released (a requeued job waits two minutes);
    // task 2, which runs beside it, cancelled mid-run first (with --signal=KILL on a
    // job without steps, Slurm cancels it: SIGTERM, then SIGKILL after KillWait).
    wait_rows(&part(1), 2000);
    cluster.run("scontrol", &["requeue", &task(1)]);
    wait_rows(&part(2), 2000);
    cluster.run("scancel", &["--signal=KILL", &task(2)]);
    cluster.wait_for(&task(1), |s| s == "PENDING");
    // A start in the second of the requeue would meet its revoked credential.
    std::thread::sleep(std::time::Duration::from_secs(2));
    cluster.run(
        "scontrol",
        &["update", &format!("JobId={}", task(1)), "StartTime=now"],
    );
    // Task 3 killed outright (no chance to stop cleanly).
    wait_rows(&part(3), 2000);
    let pattern = format!("--out={}", part(3).display());
    cluster.run("pkill", &["-KILL", "-f", "--", &pattern]);
    // Task 4 told that its time limit is near (the signal of --signal=B:USR1@…): it
    // stops and requeues itself.
    wait_rows(&part(4), 2000);
    cluster.run("scancel", &["--batch", "--signal=USR1", &task(4)]);
    cluster.wait_for(&task(4), |s| s == "PENDING");
    std::thread::sleep(std::time::Duration::from_secs(2));
    cluster.run(
        "scontrol",
        &["update", &format!("JobId={}", task(4)), "StartTime=now"],
    );
    // The first merge can never run: Slurm cancels it (--kill-on-invalid-dep).
    assert_eq!(cluster.wait_for(&merge, |s| s != "PENDING"), "CANCELLED");
    let (_, merge) = submit(
        cluster,
        &[&["phase"][..], &PHASE].concat(),
        &dir,
        &["--only", "2,3"],
    );
    // The one-shot reference, computed while the tasks run.
    let one = root.join("phase-one.csv");
    let one_s = one.to_str().unwrap();
    cohesion(
        cluster,
        &[&["phase"][..], &PHASE, &["--out", one_s]].concat(),
    );
    cluster.wait_completed(&merge, &dir.join("logs/merge.log"));
    let result = dir.join("phase.csv");
    same_bytes(&result, &one);
    same_bytes(&with_json(&result), &with_json(&one));
    // Task 1 ran twice and its second run resumed from the first.
    let log = std::fs::read_to_string(dir.join("logs/task-1.log")).unwrap();
    assert_eq!(log.matches("task 1 of 4: job").count(), 2, "{log}");
    let resumed = log
        .split("; ")
        .filter_map(|s| s.strip_suffix(" resumed)"))
        .filter_map(|s| s.parse::<usize>().ok())
        .max();
    assert!(resumed.is_some_and(|r| r >= 2000), "{log}");
    // The requeue and the cancellation stopped the runs cleanly (SIGTERM), the kill not.
    assert!(log.contains("stopped by a signal"), "{log}");
    let log2 = std::fs::read_to_string(dir.join("logs/task-2.log")).unwrap();
    assert!(log2.contains("stopped by a signal"), "{log2}");
    let log4 = std::fs::read_to_string(dir.join("logs/task-4.log")).unwrap();
    assert!(log4.contains("task 4: requeueing"), "{log4}");
    assert_eq!(log4.matches("task 4 of 4: job").count(), 2, "{log4}");
    assert!(
        log.contains("progress: "),
        "no progress line in the log:\n{log}"
    );
}

fn nonplanar_slice(cluster: &Cluster, root: &Path) {
    let dir = root.join("slice");
    let (_, merge) = submit(cluster, &[&["phase"][..], &SLICE].concat(), &dir, &[]);
    let one = root.join("slice-one.csv");
    cohesion(
        cluster,
        &[&["phase"][..], &SLICE, &["--out", one.to_str().unwrap()]].concat(),
    );
    cluster.wait_completed(&merge, &dir.join("logs/merge.log"));
    same_bytes(&dir.join("phase.csv"), &one);
    same_bytes(&with_json(&dir.join("phase.csv")), &with_json(&one));
}

fn ensemble(cluster: &Cluster, root: &Path) {
    let dir = root.join("ensemble");
    let (_, merge) = submit(cluster, &[&["ensemble"][..], &ENSEMBLE].concat(), &dir, &[]);
    let one = root.join("ensemble-one");
    let one_s = one.to_str().unwrap();
    cohesion(
        cluster,
        &[&["ensemble"][..], &ENSEMBLE, &["--out", one_s]].concat(),
    );
    let one_csv = root.join("ensemble-one.csv");
    cohesion(
        cluster,
        &["ensemble-merge", one_s, "--out", one_csv.to_str().unwrap()],
    );
    cluster.wait_completed(&merge, &dir.join("logs/merge.log"));
    same_bytes(&dir.join("ensemble.csv"), &one_csv);
    same_bytes(&with_json(&dir.join("ensemble.csv")), &with_json(&one_csv));
}
