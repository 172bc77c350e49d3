//! The files of sweeps against those of the code before the sweeps became a study
//! (`tests/data/sweep_baseline`, written by the old binary): the same CSV and
//! sidecar bytes, a resume from an old partial file, and the `--json` summaries of
//! `phase`, `volume` and `merge`. The old code classified every point: its planar
//! files are those of `--no-symmetry`.

use std::path::{Path, PathBuf};
use std::process::{Command, Output};

const BASELINE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/data/sweep_baseline");

fn dir(name: &str) -> PathBuf {
    let d = std::env::temp_dir().join(format!(
        "cohesion-sweep-files-{}-{name}",
        std::process::id()
    ));
    let _ = std::fs::remove_dir_all(&d);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run(cwd: &Path, args: &[&str]) -> Output {
    let o = Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .current_dir(cwd)
        .args(args)
        .output()
        .unwrap();
    assert!(
        o.status.success(),
        "{args:?}: {}",
        String::from_utf8_lossy(&o.stderr)
    );
    o
}

/// The file equals the old code's, but for the intended changes:
/// - the degree columns and fields of non-planar sweeps are named `_deg`, and numbers
///   are written in the shortest form with exponents (`1.2e-12` where the old code
///   wrote `0.0000000000012`) (docs/data.md);
/// - the lab-frame evidence of a periodic orbit is integrated over one period and
///   its second period is mapped by the drift, and the integration stops at the
///   second return (docs/classifier.md): in a row with a period, the period,
///   rotation, windings and translation agree with the old values to 1e-6, and
///   `t_event` (now the second return, before: the last crossing of the chunk in
///   which it came) is no later than the old one.
///
/// Every other CSV field is the same text, or the same `f64`.
fn same(cwd: &Path, file: &str) {
    let new = std::fs::read_to_string(cwd.join(file)).unwrap();
    let old = std::fs::read_to_string(Path::new(BASELINE).join(file)).unwrap();
    let old = old
        .replacen(",dalpha,dbeta,", ",dalpha_deg,dbeta_deg,", 1)
        .replace("\"dalpha\":", "\"dalpha_deg\":")
        .replace("\"dbeta\":", "\"dbeta_deg\":");
    if !file.ends_with(".csv") {
        assert!(new == old, "{file} differs from the baseline");
        return;
    }
    let (new, old): (Vec<&str>, Vec<&str>) = (new.lines().collect(), old.lines().collect());
    assert_eq!(new.len(), old.len(), "{file}: rows");
    let header: Vec<&str> = old[0].split(',').collect();
    for (k, (n, o)) in new.iter().zip(&old).enumerate() {
        let (nf, of): (Vec<&str>, Vec<&str>) = (n.split(',').collect(), o.split(',').collect());
        assert_eq!(nf.len(), of.len(), "{file} line {}", k + 1);
        let periodic = header
            .iter()
            .position(|&h| h == "period")
            .is_some_and(|p| k > 0 && !of[p].is_empty());
        for ((a, b), column) in nf.iter().zip(&of).zip(&header) {
            let numbers = a.parse::<f64>().ok().zip(b.parse::<f64>().ok());
            let equal = a == b || numbers.is_some_and(|(x, y)| x.to_bits() == y.to_bits());
            let evidence = [
                "period",
                "rotation",
                "winding1",
                "winding2",
                "translation_x",
                "translation_y",
            ];
            let close = match numbers {
                Some((x, y)) if periodic && evidence.contains(column) => {
                    (x - y).abs() <= 1e-6 * (1.0 + y.abs())
                }
                Some((x, y)) if periodic && *column == "t_event" => x > 0.0 && x <= y,
                _ => false,
            };
            assert!(
                equal || close,
                "{file} line {} {column}: {a} is not {b}",
                k + 1
            );
        }
    }
}

fn json(o: &Output) -> serde_json::Value {
    serde_json::from_slice(&o.stdout).unwrap()
}

#[test]
fn files_are_those_of_the_old_code() {
    let d = dir("bytes");
    std::fs::copy(Path::new(BASELINE).join("pts.csv"), d.join("pts.csv")).unwrap();
    for (args, out) in [
        (
            &[
                "phase",
                "--dx=-2:2:3",
                "--dy=-1:1:2",
                "--dtheta",
                "pi/12",
                "--no-symmetry",
            ][..],
            "grid.csv",
        ),
        (
            &[
                "phase",
                "--dx=-2:2:3",
                "--dy=-1:1:2",
                "--dtheta-slices",
                "2",
                "--shard",
                "2/3",
                "--no-symmetry",
            ],
            "slices.csv",
        ),
        (
            &["phase", "--points", "pts.csv", "--no-symmetry"],
            "pts_out.csv",
        ),
        (
            &[
                "volume",
                "--dx=-1:1:2",
                "--dy=-1:1:2",
                "--dtheta=-pi/4:pi/4:2",
                "--no-symmetry",
            ],
            "vol.csv",
        ),
        (
            &[
                "phase",
                "--nonplanar",
                "--dx",
                "1.5",
                "--dy",
                "1",
                "--dalpha=-30:30:2",
                "--dbeta=-30:30:2",
            ],
            "np.csv",
        ),
    ] {
        run(&d, &[args, &["--out", out]].concat());
        same(&d, out);
        same(&d, &format!("{out}.json"));
    }
}

#[test]
fn an_old_partial_file_resumes() {
    let d = dir("resume");
    for f in ["part.csv.partial", "part.csv.partial.json"] {
        std::fs::copy(Path::new(BASELINE).join(f), d.join(f)).unwrap();
    }
    let o = run(
        &d,
        &[
            "phase",
            "--dx=-2:2:3",
            "--dy=-1:1:2",
            "--dtheta",
            "pi/12",
            "--no-symmetry",
            "--resume",
            "--out",
            "part.csv",
            "--json",
        ],
    );
    assert!(String::from_utf8_lossy(&o.stderr).contains("2 resumed"));
    let v = json(&o);
    assert_eq!(
        (v["computed"].as_u64(), v["resumed"].as_u64()),
        (Some(4), Some(2))
    );
    std::fs::rename(d.join("part.csv"), d.join("grid.csv")).unwrap();
    same(&d, "grid.csv");
    assert_eq!(
        std::fs::read(d.join("part.csv.json")).unwrap(),
        std::fs::read(Path::new(BASELINE).join("grid.csv.json")).unwrap()
    );
    assert!(!d.join("part.csv.partial").exists());
}

#[test]
fn json_summaries_of_phase_volume_and_merge() {
    let d = dir("json");
    let grid = ["--dx=-2:2:3", "--dy=-1:1:2", "--dtheta", "pi/12"];
    let o = run(
        &d,
        &[&["phase"][..], &grid, &["--out", "one.csv", "--json"]].concat(),
    );
    let v = json(&o);
    assert_eq!(v["out"], "one.csv");
    assert_eq!(v["sidecar"], "one.csv.json");
    assert_eq!(
        (v["points"].as_u64(), v["count"].as_u64()),
        (Some(6), Some(6))
    );
    assert_eq!(
        (v["computed"].as_u64(), v["resumed"].as_u64()),
        (Some(6), Some(0))
    );
    assert_eq!(v["class_counts"]["classes"]["divergence"], 4);
    assert_eq!(v["class_counts"]["classes"]["complex-braid"], 2);
    assert_eq!(v["class_counts"]["failed"], 0);
    assert!((v["fractions"]["classes"]["divergence"].as_f64().unwrap() - 4.0 / 6.0).abs() < 1e-15);
    assert!((v["cohesive_fraction"].as_f64().unwrap() - 2.0 / 6.0).abs() < 1e-15);
    assert!(String::from_utf8_lossy(&o.stderr).contains("wrote one.csv: 6 points"));
    let mut parts = Vec::new();
    for k in 1..=2 {
        let out = format!("part{k}.csv");
        let shard = format!("{k}/2");
        let v = json(&run(
            &d,
            &[
                &["phase"][..],
                &grid,
                &["--shard", &shard, "--out", &out, "--json"],
            ]
            .concat(),
        ));
        assert_eq!(
            (v["points"].as_u64(), v["shard"]["k"].as_u64()),
            (Some(3), Some(k))
        );
        parts.push(out);
    }
    let o = run(
        &d,
        &[
            "merge",
            &parts[0],
            &parts[1],
            "--out",
            "merged.csv",
            "--json",
        ],
    );
    let v = json(&o);
    assert_eq!(
        (v["out"].as_str(), v["points"].as_u64()),
        (Some("merged.csv"), Some(6))
    );
    assert_eq!(v["parts"][1], "part2.csv");
    assert_eq!(v["class_counts"]["classes"]["divergence"], 4);
    assert!(String::from_utf8_lossy(&o.stderr).contains("merged 2 parts"));
    assert_eq!(
        std::fs::read(d.join("merged.csv")).unwrap(),
        std::fs::read(d.join("one.csv")).unwrap()
    );
    let o = run(
        &d,
        &[
            "volume",
            "--dx=-1:1:2",
            "--dy=-1:1:2",
            "--dtheta=-pi/4:pi/4:2",
            "--out",
            "vol.csv",
            "--json",
        ],
    );
    let v = json(&o);
    assert_eq!(v["points"], 8);
    assert_eq!(v["cohesive_fraction"], 0.5);
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("cohesive volume fraction: 0.5000 of 8 voxels")
    );
}
