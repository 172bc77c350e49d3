//! `cohesion phase` on a grid with symmetry images (Δθ = 0, an axis symmetric about
//! 0): one configuration classified per orbit, the same classes as `--no-symmetry`,
//! and interrupted, resumed and sharded runs byte-for-byte those of one run; a
//! resume with the other choice is refused with the way to continue.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const GRID: [&str; 4] = ["--dx=-3:3:15", "--dy=-3:3:15", "--dtheta", "0"];

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cohesion-phase-sym-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn phase(extra: &[&str], out: &Path) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .arg("phase")
        .args(GRID)
        .args(extra)
        .args(["--out", out.to_str().unwrap()])
        .output()
        .unwrap()
}

fn ok(o: &Output) -> serde_json::Value {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    serde_json::from_slice(&o.stdout).unwrap_or_default()
}

fn classes(path: &Path) -> Vec<String> {
    let text = std::fs::read_to_string(path).unwrap();
    text.lines()
        .skip(1)
        .map(|l| l.split(',').nth(4).unwrap().to_string())
        .collect()
}

fn bytes(path: &Path) -> (Vec<u8>, Vec<u8>) {
    let sidecar = path.with_extension("csv.json");
    (
        std::fs::read(path).unwrap(),
        std::fs::read(sidecar).unwrap(),
    )
}

#[test]
fn symmetric_runs_classify_one_per_orbit_resume_and_shard() {
    let single = tmp("single.csv");
    let v = ok(&phase(&["--json"], &single));
    // 15 × 15 at Δθ = 0: the orbits of (i, j) under i → 14 − i, j → 14 − j.
    assert_eq!(
        (v["computed"].as_u64(), v["classified"].as_u64()),
        (Some(225), Some(64))
    );
    let all = tmp("all.csv");
    let v = ok(&phase(&["--json", "--no-symmetry"], &all));
    assert_eq!(
        (v["computed"].as_u64(), v["classified"].as_u64()),
        (Some(225), Some(225))
    );
    assert_eq!(classes(&single), classes(&all));
    let sidecar = std::fs::read_to_string(single.with_extension("csv.json")).unwrap();
    assert!(sidecar.contains("\"symmetry\": true"));
    let plain = std::fs::read_to_string(all.with_extension("csv.json")).unwrap();
    assert!(!plain.contains("symmetry"));
    // Interrupted after 50 points; the other choice refused; resumed.
    let cut = tmp("cut.csv");
    let o = phase(&["--stop-after", "50"], &cut);
    assert_eq!(o.status.code(), Some(2));
    let o = phase(&["--resume", "--no-symmetry"], &cut);
    let err = String::from_utf8_lossy(&o.stderr);
    assert!(!o.status.success());
    assert!(err.contains("resume it without --no-symmetry"), "{err}");
    ok(&phase(&["--resume"], &cut));
    assert!(bytes(&cut) == bytes(&single), "resumed run differs");
    // A run without symmetry, interrupted, is not resumed with it.
    let plain_cut = tmp("plain_cut.csv");
    let o = phase(&["--stop-after", "10", "--no-symmetry"], &plain_cut);
    assert_eq!(o.status.code(), Some(2));
    let err = String::from_utf8_lossy(&phase(&["--resume"], &plain_cut).stderr).to_string();
    assert!(err.contains("resume it with --no-symmetry"), "{err}");
    // Shards (each classifies the representatives of its points) and merge.
    let parts: Vec<PathBuf> = (1..=3).map(|k| tmp(&format!("part{k}.csv"))).collect();
    for (k, p) in parts.iter().enumerate() {
        ok(&phase(&["--shard", &format!("{}/3", k + 1)], p));
    }
    let merged = tmp("merged.csv");
    let o = Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .arg("merge")
        .args(&parts)
        .args(["--out", merged.to_str().unwrap()])
        .output()
        .unwrap();
    ok(&o);
    assert!(
        std::fs::read(&merged).unwrap() == bytes(&single).0,
        "merged shards differ"
    );
}
