//! `cohesion ensemble` and `ensemble-merge`: an ensemble run in two shards (one of
//! them interrupted and resumed) merges into exactly the file of the same ensemble
//! run in one process; incomplete or mixed ensembles are refused with a message, and
//! `--force` replaces an ensemble of other options.

use std::path::{Path, PathBuf};

mod common;
use common::cohesion;

fn dir(name: &str) -> PathBuf {
    common::dir("ensemble", name)
}

fn ensemble(out: &Path, extra: &[&str]) -> std::process::Output {
    let mut v = vec![
        "ensemble",
        "--arrangement",
        "sphere",
        "--sizes",
        "12,20",
        "--seeds",
        "1:3",
        "--density",
        "0.05",
        "--noise",
        "0.3",
        "--t-end",
        "8",
        "--snapshot-dt",
        "2",
        "--on-collision",
        "remove",
        "--out",
        out.to_str().unwrap(),
    ];
    v.extend_from_slice(extra);
    cohesion(&v)
}

fn ok(o: &std::process::Output) {
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
}

#[test]
fn shards_merge_into_the_single_run() {
    let (one, s1, s2) = (dir("one"), dir("s1"), dir("s2"));
    ok(&ensemble(&one, &[]));
    ok(&ensemble(&s1, &["--shard", "1/2"]));
    // The second shard is killed inside its first member, then rerun.
    let o = ensemble(&s2, &["--shard", "2/2", "--stop-at", "4"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("member 1"));
    ok(&ensemble(&s2, &["--shard", "2/2"]));
    let (a, b) = (one.join("merged.csv"), s1.join("merged.csv"));
    ok(&cohesion(&[
        "ensemble-merge",
        one.to_str().unwrap(),
        "--out",
        a.to_str().unwrap(),
    ]));
    ok(&cohesion(&[
        "ensemble-merge",
        s1.to_str().unwrap(),
        s2.to_str().unwrap(),
        "--out",
        b.to_str().unwrap(),
    ]));
    let (ta, tb) = (
        std::fs::read_to_string(&a).unwrap(),
        std::fs::read_to_string(&b).unwrap(),
    );
    assert_eq!(ta.lines().count(), 7, "{ta}");
    assert_eq!(ta, tb);
    assert_eq!(
        std::fs::read_to_string(format!("{}.json", a.display())).unwrap(),
        std::fs::read_to_string(format!("{}.json", b.display())).unwrap()
    );
    // One shard alone is incomplete.
    let o = cohesion(&[
        "ensemble-merge",
        s1.to_str().unwrap(),
        "--out",
        b.to_str().unwrap(),
    ]);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        String::from_utf8_lossy(&o.stderr).contains("missing"),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    // Rerunning a finished ensemble runs nothing; other options are refused.
    let o = ensemble(&one, &[]);
    ok(&o);
    assert!(
        String::from_utf8_lossy(&o.stderr).contains(
            "ensemble: all 6 member(s) of this shard are already finished: nothing to do"
        ),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    let o = ensemble(&one, &["--dt", "0.02"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("different ensemble"));
    for d in [one, s1, s2] {
        let _ = std::fs::remove_dir_all(d);
    }
}

#[test]
fn bad_ensemble_input() {
    let d = dir("bad");
    for (extra, msg) in [
        (vec!["--seeds", "5:2"], "empty"),
        (vec!["--seeds", "a,b"], "invalid --seeds"),
        (vec!["--sizes", "10,x"], "invalid --sizes"),
        (vec!["--shard", "3/2"], "shard"),
    ] {
        let mut v = vec![
            "ensemble",
            "--arrangement",
            "sphere",
            "--t-end",
            "1",
            "--out",
            d.to_str().unwrap(),
        ];
        v.extend_from_slice(&extra);
        let o = cohesion(&v);
        assert_eq!(o.status.code(), Some(2), "{extra:?}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains(msg), "{extra:?}: {e}");
    }
    let o = cohesion(&["ensemble-merge", d.join("nothing").to_str().unwrap()]);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("cannot read"));
    let _ = std::fs::remove_dir_all(d);
}

/// `--force` replaces an ensemble of other options: every member is run afresh, and
/// the merged file equals that of the new ensemble run into an empty directory.
#[test]
fn force_replaces_an_ensemble_of_other_options() {
    let (old, new) = (dir("force-old"), dir("force-new"));
    let small = ["--sizes", "12", "--seeds", "1:2", "--t-end", "2"];
    ok(&ensemble(&old, &small));
    let mut other = small.to_vec();
    other.extend(["--dt", "0.02"]);
    let o = ensemble(&old, &other);
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("different ensemble"));
    other.push("--force");
    ok(&ensemble(&old, &other));
    other.pop();
    ok(&ensemble(&new, &other));
    let merged = |d: &Path| {
        let out = d.join("merged.csv");
        ok(&cohesion(&[
            "ensemble-merge",
            d.to_str().unwrap(),
            "--out",
            out.to_str().unwrap(),
        ]));
        std::fs::read_to_string(out).unwrap()
    };
    assert_eq!(merged(&old), merged(&new));
    for d in [old, new] {
        let _ = std::fs::remove_dir_all(d);
    }
}
