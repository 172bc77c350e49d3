//! `--resume` on an output that is already complete does nothing and says so: the
//! sweep's file and sidecar keep their bytes and modification time, `--json` still
//! reports the file; a sidecar of another sweep is recomputed as before. An ensemble
//! whose members are all finished says so too.

use std::path::{Path, PathBuf};

mod common;
use common::cohesion;

fn dir(name: &str) -> PathBuf {
    common::dir("resume-complete", name)
}

/// Bytes and modification time of `p`.
fn stamp(p: &Path) -> (Vec<u8>, std::time::SystemTime) {
    (
        std::fs::read(p).unwrap(),
        std::fs::metadata(p).unwrap().modified().unwrap(),
    )
}

/// Runs `args` twice (the second with `--resume --json`) and checks the second did
/// nothing: the notice `notice` on stderr, the files untouched, the summary of the
/// file's `points` points with none computed.
fn complete_twice(args: &[&str], out: &Path, notice: &str, points: u64) {
    common::run_ok(args);
    let side = PathBuf::from(format!("{}.json", out.display()));
    let (before, side_before) = (stamp(out), stamp(&side));
    std::thread::sleep(std::time::Duration::from_millis(20));
    let o = cohesion(&[args, &["--resume", "--json"]].concat());
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    assert!(
        err.contains(&format!("{} {notice}: nothing to do", out.display())),
        "{err}"
    );
    assert!(!err.contains("wrote "), "{err}");
    assert_eq!(stamp(out), before, "the file was rewritten");
    assert_eq!(stamp(&side), side_before, "the sidecar was rewritten");
    let v: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    assert_eq!(v["points"], points, "{v}");
    assert_eq!(v["computed"], 0, "{v}");
}

#[test]
fn a_complete_phase_sweep_is_not_redone() {
    let d = dir("phase");
    std::fs::create_dir_all(&d).unwrap();
    let out = d.join("p.csv");
    let o = out.to_str().unwrap();
    // 9 × 9 = 81 points.
    let grid = ["phase", "--dx=-3:3:9", "--dy=-3:3:9", "--out", o];
    complete_twice(&grid, &out, "is already complete (81 points)", 81);
    // Shard 2/4: indices 1, 5, …, 77, i.e. 20 points.
    let shard = d.join("s.csv");
    let s = shard.to_str().unwrap();
    let args = [
        "phase",
        "--dx=-3:3:9",
        "--dy=-3:3:9",
        "--shard",
        "2/4",
        "--out",
        s,
    ];
    complete_twice(
        &args,
        &shard,
        "is already complete (20 points of shard 2/4)",
        20,
    );
    // The same file with another shard, or another grid: computed as before.
    for other in [
        vec![
            "phase",
            "--dx=-3:3:9",
            "--dy=-3:3:9",
            "--shard",
            "3/4",
            "--out",
            s,
        ],
        vec!["phase", "--dx=-3:3:9", "--dy=-2:2:9", "--out", o],
    ] {
        let o = cohesion(&[&other[..], &["--resume"]].concat());
        let err = String::from_utf8_lossy(&o.stderr);
        assert!(o.status.success(), "{err}");
        assert!(!err.contains("already complete"), "{err}");
        assert!(err.contains("wrote "), "{err}");
    }
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn a_complete_volume_and_nonplanar_slice_are_not_redone() {
    let d = dir("volume");
    std::fs::create_dir_all(&d).unwrap();
    let out = d.join("v.csv");
    let o = out.to_str().unwrap();
    // 5 × 5 × 3 = 75 voxels.
    let args = [
        "volume",
        "--dx=-3:3:5",
        "--dy=-3:3:5",
        "--dtheta=-1:1:3",
        "--out",
        o,
    ];
    complete_twice(&args, &out, "is already complete (75 points)", 75);
    let np = d.join("np.csv");
    let n = np.to_str().unwrap();
    // 4 × 3 = 12 points.
    let args = [
        "phase",
        "--model",
        "3d",
        "--nonplanar",
        "--dx=-2:2:4",
        "--dy=-2:2:3",
        "--out",
        n,
    ];
    complete_twice(&args, &np, "is already complete (12 points)", 12);
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn a_finished_ensemble_shard_says_so() {
    let d = dir("ensemble");
    let args = [
        "ensemble",
        "--arrangement",
        "sphere",
        "--sizes",
        "12",
        "--seeds",
        "1:3",
        "--t-end",
        "2",
        "--shard",
        "1/2",
        "--out",
        d.to_str().unwrap(),
    ];
    common::run_ok(&args);
    let o = cohesion(&args);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{err}");
    // Members 0 and 2 of 3 are shard 1/2's.
    assert!(
        err.contains("ensemble: all 2 member(s) of this shard are already finished: nothing to do"),
        "{err}"
    );
    let _ = std::fs::remove_dir_all(d);
}
