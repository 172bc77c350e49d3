//! Limits and refusals of `cohesion school`, `ensemble`, `milling` and `bench school`:
//! every request too large for the machine or the documented limits, every damaged
//! checkpoint or run directory is refused before any work with exit code 2 and one
//! stderr line naming the flag or file, and leaves no file behind; a directory
//! holding another run is refused unless `--force`, which replaces that run.

use std::path::{Path, PathBuf};
use std::process::Output;

mod common;
use common::cohesion;

fn dir(name: &str) -> PathBuf {
    common::dir("school-limits", name)
}

/// Exit code 2, one line on stderr containing `needle`.
fn refused(o: &Output, needle: &str) {
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert_eq!(e.lines().count(), 1, "one line: {e}");
    assert!(e.contains(needle), "{needle:?} in {e}");
}

#[test]
fn requests_beyond_the_limits_are_refused_before_work() {
    let d = dir("huge");
    let out = d.to_str().unwrap();
    let cases: [(&[&str], &str); 12] = [
        (
            &["school", "--arrangement", "sphere", "--n", "100000000000"],
            "--n = 100000000000",
        ),
        (
            &[
                "--max-memory",
                "8G",
                "school",
                "--arrangement",
                "sphere",
                "--n",
                "100000000",
                "--summation",
                "fmm",
            ],
            "--n = 100000000 needs about",
        ),
        (
            &["school", "--arrangement", "triangle", "--rows", "10000000"],
            "--rows = 10000000",
        ),
        (
            &["school", "--arrangement", "octahedron", "--rows", "100000"],
            "--rows = 100000",
        ),
        (
            &["school", "--metrics-dt", "1e-9", "--snapshot-dt", "1e-9"],
            "--snapshot-dt must be at least 0.001",
        ),
        (
            &["school", "--metrics-dt", "1e-9", "--snapshot-dt", "1"],
            "--metrics-dt = 0.000000001 asks for",
        ),
        (
            &[
                "school",
                "--t-end",
                "1e7",
                "--metrics-dt",
                "100",
                "--snapshot-dt",
                "100",
            ],
            "--snapshot-dt = 100 asks for",
        ),
        (
            &["school", "--snapshot-dt", "1.5", "--metrics-dt", "1"],
            "--snapshot-dt conflicts with --metrics-dt",
        ),
        (
            &["school", "--snapshot-dt", "0.5", "--metrics-dt", "1"],
            "--snapshot-dt conflicts with --metrics-dt",
        ),
        (
            &["school", "--force", "--resume"],
            "--force conflicts with --resume",
        ),
        (
            &["ensemble", "--seeds", "1:100000000000"],
            "--seeds = 1:100000000000 asks for",
        ),
        (
            &[
                "ensemble",
                "--arrangement",
                "sphere",
                "--sizes",
                "12,100000000000",
            ],
            "--n = 100000000000",
        ),
    ];
    for (args, needle) in cases {
        let mut v = args.to_vec();
        v.extend(["--out", out]);
        refused(&cohesion(&v), needle);
        assert!(!d.exists(), "{args:?} left {}", d.display());
    }
    refused(
        &cohesion(&["milling", "--n", "3:100000000"]),
        "--n = 3:100000000",
    );
    refused(&cohesion(&["milling", "--n", "3:2000"]), "pair evaluations");
    refused(
        &cohesion(&["bench", "school", "--max-swimmers", "10000000000"]),
        "--max-swimmers = 10000000000",
    );
    refused(
        &cohesion(&[
            "--max-memory",
            "100M",
            "bench",
            "school",
            "--max-swimmers",
            "1000000",
        ]),
        "of memory",
    );
}

const RUN: [&str; 6] = ["--arrangement", "diamond", "--rows", "2", "--t-end", "12"];

fn school(out: &Path, extra: &[&str]) -> Output {
    let mut v = vec![
        "school",
        "--out",
        out.to_str().unwrap(),
        "--snapshot-dt",
        "5",
    ];
    v.extend_from_slice(&RUN);
    v.extend_from_slice(extra);
    cohesion(&v)
}

fn copy(from: &Path, to: &Path) {
    let _ = std::fs::remove_dir_all(to);
    std::fs::create_dir_all(to.join("snapshots")).unwrap();
    for sub in ["", "snapshots"] {
        for e in std::fs::read_dir(from.join(sub)).unwrap() {
            let p = e.unwrap().path();
            if p.is_file() {
                std::fs::copy(&p, to.join(sub).join(p.file_name().unwrap())).unwrap();
            }
        }
    }
}

#[test]
fn damaged_files_and_edited_checkpoints_are_refused() {
    let base = dir("stopped");
    let o = school(&base, &["--abort-at", "7"]);
    assert_eq!(o.status.code(), Some(2));
    let d = dir("damaged");
    let metrics = std::fs::read_to_string(base.join("metrics.csv")).unwrap();
    let cut = metrics.lines().take(4).collect::<Vec<_>>().join("\n") + "\n";
    let file_cases: [(&str, Option<&str>); 4] = [
        ("metrics.csv", Some(cut.as_str())),
        ("metrics.csv", Some("")),
        ("metrics.csv", None),
        ("collisions.csv", None),
    ];
    for (name, text) in file_cases {
        copy(&base, &d);
        match text {
            Some(t) => std::fs::write(d.join(name), t).unwrap(),
            None => std::fs::remove_file(d.join(name)).unwrap(),
        }
        refused(&school(&d, &["--resume"]), name);
    }
    let ckpt = std::fs::read_to_string(base.join("checkpoint.json")).unwrap();
    let v: serde_json::Value = serde_json::from_str(&ckpt).unwrap();
    let edits: [(&str, serde_json::Value, &str); 6] = [
        (
            "/state/t",
            30.0.into(),
            "--t-end must be at least the checkpoint's time",
        ),
        ("/state/t", (-1.0).into(), "is not a time of the run"),
        ("/state/t", 5.5.into(), "neither a multiple"),
        (
            "/state/swimmers/1",
            1.into(),
            "repeated, out of order or outside 1..=4",
        ),
        (
            "/state/swimmers/3",
            9.into(),
            "repeated, out of order or outside 1..=4",
        ),
        (
            "/state/initial_count",
            3.into(),
            "it starts from 3 swimmers",
        ),
    ];
    for (pointer, value, needle) in edits {
        copy(&base, &d);
        let mut e = v.clone();
        *e.pointer_mut(pointer).unwrap() = value;
        std::fs::write(d.join("checkpoint.json"), e.to_string()).unwrap();
        let before = std::fs::read(d.join("metrics.csv")).unwrap();
        refused(&school(&d, &["--resume"]), needle);
        assert_eq!(std::fs::read(d.join("metrics.csv")).unwrap(), before);
    }
    copy(&base, &d);
    std::fs::write(d.join("checkpoint.json"), "{\"t\": 1").unwrap();
    refused(&school(&d, &["--resume"]), "is not a checkpoint");
    for p in [base, d] {
        let _ = std::fs::remove_dir_all(p);
    }
}

#[test]
fn an_old_run_is_refused_unless_force_replaces_it() {
    let (d, fresh) = (dir("old"), dir("fresh"));
    assert!(school(&d, &[]).status.success());
    let before = std::fs::read(d.join("metrics.csv")).unwrap();
    refused(
        &school(&d, &["--snapshot-dt", "2"]),
        "holds the output of another run",
    );
    assert_eq!(std::fs::read(d.join("metrics.csv")).unwrap(), before);
    // Other files in the directory are kept; the old snapshots are gone.
    std::fs::write(d.join("notes.txt"), "mine").unwrap();
    let o = school(&d, &["--snapshot-dt", "2", "--force"]);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(school(&fresh, &["--snapshot-dt", "2"]).status.success());
    let names = |p: &Path| {
        let mut v: Vec<String> = std::fs::read_dir(p.join("snapshots"))
            .unwrap()
            .map(|e| e.unwrap().file_name().into_string().unwrap())
            .collect();
        v.sort();
        v
    };
    assert_eq!(names(&d), names(&fresh));
    assert!(!names(&d).contains(&"t000005.000.csv".to_string()));
    assert_eq!(
        std::fs::read_to_string(d.join("notes.txt")).unwrap(),
        "mine"
    );
    for f in ["metrics.csv", "collisions.csv", "checkpoint.json"] {
        assert_eq!(
            std::fs::read(d.join(f)).unwrap(),
            std::fs::read(fresh.join(f)).unwrap()
        );
    }
    for p in [d, fresh] {
        let _ = std::fs::remove_dir_all(p);
    }
}
