//! `cohesion merge` and `ensemble-merge` tell every problem of a set of parts in one
//! line: the shards missing and interrupted (with their rows done) and the shard
//! numbers to run again; they refuse a file given twice, a shard twice, a point in
//! two parts and a member finished twice. Parts of different N that do not overlap
//! merge into the file of one run.

use std::path::{Path, PathBuf};

mod common;
use common::cohesion;

fn dir(name: &str) -> PathBuf {
    let d = common::dir("merge-report", name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

/// `phase` on the 9 × 9 grid (81 points) into `out`, with `extra`.
fn phase(out: &Path, extra: &[&str]) -> std::process::Output {
    let mut v = vec![
        "phase",
        "--dx=-3:3:9",
        "--dy=-3:3:9",
        "--out",
        out.to_str().unwrap(),
    ];
    v.extend_from_slice(extra);
    cohesion(&v)
}

/// `merge parts --out d/m.csv`: exit code and the stderr.
fn merge(d: &Path, parts: &[&Path]) -> (Option<i32>, String) {
    let mut v: Vec<&str> = vec!["merge"];
    v.extend(parts.iter().map(|p| p.to_str().unwrap()));
    let m = d.join("m.csv");
    v.extend(["--out", m.to_str().unwrap()]);
    let o = cohesion(&v);
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stderr).trim().to_string(),
    )
}

#[test]
fn merge_names_missing_and_incomplete_shards_and_refuses_overlaps() {
    let d = dir("sweep");
    let p = |k: &str| d.join(format!("p{k}.csv"));
    for k in 1..=4 {
        let o = phase(&p(&k.to_string()), &["--shard", &format!("{k}/4")]);
        assert!(o.status.success());
    }
    // Shard 2/4 interrupted after 5 of its 20 points (indices 1, 5, …, 77).
    let o = phase(&p("2i"), &["--shard", "2/4", "--stop-after", "5"]);
    assert_eq!(o.status.code(), Some(2));
    // Shard 1 has 21 points (0, 4, …, 80), 4 has 20: 41 of 81 covered.
    let (code, e) = merge(&d, &[&p("1"), &p("2i"), &p("4"), &d.join("nope.csv")]);
    assert_eq!(code, Some(2));
    let nope = d.join("nope.csv");
    assert_eq!(
        e,
        format!(
            "error: the parts cover 41 of 81 points: shard 3 of 4 missing, shard 2 incomplete (5 of 20 points; resume it), {} missing; run them again (cohesion slurm ... --only 2,3)",
            nope.display()
        )
    );
    // Two shards missing.
    let (_, e) = merge(&d, &[&p("1"), &p("4")]);
    assert!(
        e.contains("the parts cover 41 of 81 points: shards 2, 3 of 4 missing"),
        "{e}"
    );
    // A file twice, the same shard in two files, a point in two parts.
    std::fs::copy(p("1"), p("1b")).unwrap();
    std::fs::copy(d.join("p1.csv.json"), d.join("p1b.csv.json")).unwrap();
    let (code, e) = merge(&d, &[&p("1"), &p("2"), &p("1"), &p("3"), &p("4")]);
    assert_eq!(code, Some(2));
    assert_eq!(
        e,
        format!("error: cannot merge: {} is given twice", p("1").display())
    );
    let (_, e) = merge(&d, &[&p("1"), &p("2"), &p("1b"), &p("3"), &p("4")]);
    assert_eq!(
        e,
        format!(
            "error: cannot merge: {} and {} are both shard 1/4",
            p("1").display(),
            p("1b").display()
        )
    );
    let all = d.join("all.csv");
    assert!(phase(&all, &[]).status.success());
    let (_, e) = merge(&d, &[&all, &p("2")]);
    assert_eq!(
        e,
        format!(
            "error: cannot merge: point 1 is in both {} and {}",
            all.display(),
            p("2").display()
        )
    );
    // Shards of different N that do not overlap: 1/2 (the even points) with 2/4 and
    // 4/4 (the odd ones) give the file of one run.
    assert!(phase(&p("h1"), &["--shard", "1/2"]).status.success());
    let (code, e) = merge(&d, &[&p("h1"), &p("2"), &p("4")]);
    assert_eq!(code, Some(0), "{e}");
    assert_eq!(
        std::fs::read(d.join("m.csv")).unwrap(),
        std::fs::read(&all).unwrap()
    );
    let _ = std::fs::remove_dir_all(d);
}

fn ensemble(out: &Path, extra: &[&str]) -> std::process::Output {
    let mut v = vec![
        "ensemble",
        "--arrangement",
        "sphere",
        "--sizes",
        "12",
        "--seeds",
        "1:6",
        "--t-end",
        "4",
        "--snapshot-dt",
        "1",
        "--out",
        out.to_str().unwrap(),
    ];
    v.extend_from_slice(extra);
    cohesion(&v)
}

fn ensemble_merge(d: &Path, dirs: &[&Path], extra: &[&str]) -> (Option<i32>, String) {
    let mut v: Vec<&str> = vec!["ensemble-merge"];
    v.extend(dirs.iter().map(|p| p.to_str().unwrap()));
    let m = d.join("m.csv");
    v.extend(["--out", m.to_str().unwrap()]);
    v.extend_from_slice(extra);
    let o = cohesion(&v);
    (
        o.status.code(),
        String::from_utf8_lossy(&o.stderr).trim().to_string(),
    )
}

#[test]
fn ensemble_merge_names_missing_and_unfinished_members() {
    let d = dir("ensemble");
    let (s1, s3, all) = (d.join("s1"), d.join("s3"), d.join("all"));
    // Six members in three shards: shard 1 has members 0 and 3, shard 3 has 2 and
    // 5; shard 3 is stopped inside its first member (2), so 5 never starts.
    assert!(ensemble(&s1, &["--shard", "1/3"]).status.success());
    let o = ensemble(&s3, &["--shard", "3/3", "--stop-at", "2"]);
    assert_eq!(o.status.code(), Some(2));
    let (code, e) = ensemble_merge(&d, &[&s1, &s3], &[]);
    assert_eq!(code, Some(2));
    assert_eq!(
        e,
        "error: 2 of 6 members are finished: members 1, 4-5 missing, member 2 started but not finished (a rerun of their shard resumes them); run their shards again (--shards N names them)"
    );
    let (_, e) = ensemble_merge(&d, &[&s1, &s3], &["--shards", "3"]);
    assert!(
        e.ends_with(
            "resumes them); shards 2-3 of 3: run them again (cohesion slurm ... --only 2-3)"
        ),
        "{e}"
    );
    let (_, e) = ensemble_merge(&d, &[&s1, &s1], &[]);
    assert!(
        e.starts_with(&format!(
            "error: cannot merge: {} is given twice; 2 of 6",
            s1.display()
        )),
        "{e}"
    );
    assert!(ensemble(&all, &[]).status.success());
    let (code, e) = ensemble_merge(&d, &[&all, &s1], &[]);
    assert_eq!(code, Some(2));
    assert_eq!(
        e,
        format!(
            "error: cannot merge: member 0 is finished in both {} and {}; member 3 is finished in both {} and {}",
            all.display(),
            s1.display(),
            all.display(),
            s1.display()
        )
    );
    let (code, e) = ensemble_merge(&d, &[&all], &["--shards", "3"]);
    assert_eq!(code, Some(0), "{e}");
    let _ = std::fs::remove_dir_all(d);
}

#[test]
fn a_part_with_a_row_of_another_shard_or_a_broken_shard_is_refused() {
    let d = dir("foreign");
    let (p1, p2) = (d.join("p1.csv"), d.join("p2.csv"));
    assert!(phase(&p1, &["--shard", "1/2"]).status.success());
    assert!(phase(&p2, &["--shard", "2/2"]).status.success());
    // Point 1 belongs to shard 2/2 (odd indices): copied into part 1, it is refused.
    let two = std::fs::read_to_string(&p2).unwrap();
    let row1 = two.lines().find(|l| l.starts_with("1,")).unwrap();
    let mut one = std::fs::read_to_string(&p1).unwrap();
    one.push_str(row1);
    one.push('\n');
    std::fs::write(&p1, one).unwrap();
    let (code, e) = merge(&d, &[&p1, &p2]);
    assert_eq!(code, Some(2));
    assert!(
        e.contains("point 1 is not one of its sweep's 81 points in shard 1/2"),
        "{e}"
    );
    // A sidecar whose shard is 0/2 is malformed (not a panic).
    let side = d.join("p2.csv.json");
    let text = std::fs::read_to_string(&side).unwrap();
    std::fs::write(&side, text.replacen("\"k\": 2", "\"k\": 0", 1)).unwrap();
    let (code, e) = merge(&d, &[&p2]);
    assert_eq!(code, Some(2));
    assert!(e.contains("malformed") && e.contains("shard"), "{e}");
}
