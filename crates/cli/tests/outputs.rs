//! Where outputs go (docs/cli.md, "Output files"): a symbolic link is followed and
//! kept, a FIFO and `/dev/stdout` are written in place, `-` is standard output, a
//! plot path must end in `.svg`, a failed command leaves neither its files nor a
//! temporary, and a figure folder's index is merged. The bytes expected are those
//! the same command writes to a plain new file; the CSV header is spelled out from
//! docs/data.md (swimmers from 1, centre then orientation, then the reduced state).

mod common;

use std::os::unix::fs::FileTypeExt as _;
use std::path::{Path, PathBuf};
use std::process::{Command, Output};

use serde_json::Value;

/// The planar-pair trajectory CSV header (docs/data.md).
const HEADER: &str = "t,x1,y1,nx1,ny1,x2,y2,nx2,ny2,dx,dy,dtheta";

const SIM: [&str; 8] = [
    "simulate", "--dx", "1", "--dy", "1", "--t-end", "2", "--out",
];

fn dir(name: &str) -> PathBuf {
    let d = common::dir("outputs", name);
    std::fs::create_dir_all(&d).unwrap();
    d
}

fn run_in(cwd: &Path, args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .current_dir(cwd)
        .args(args)
        .output()
        .unwrap()
}

/// `simulate … --out out` in `cwd`, which must succeed.
fn simulate(cwd: &Path, out: &str) -> Output {
    let o = run_in(cwd, &[&SIM[..], &[out]].concat());
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    o
}

/// The CSV of the run written to a plain new file.
fn reference(cwd: &Path) -> String {
    simulate(cwd, "reference.csv");
    let text = std::fs::read_to_string(cwd.join("reference.csv")).unwrap();
    assert_eq!(text.lines().next(), Some(HEADER));
    text
}

/// Asserts a failure: exit 2 and one stderr line containing each of `words`.
fn refused(o: &Output, words: &[&str]) -> String {
    let err = String::from_utf8_lossy(&o.stderr).to_string();
    assert_eq!(o.status.code(), Some(2), "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("error: "), "{err}");
    for w in words {
        assert!(err.contains(w), "{w:?} not in {err}");
    }
    err
}

fn names(d: &Path) -> Vec<String> {
    let mut v: Vec<String> = std::fs::read_dir(d)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    v.sort();
    v
}

#[test]
fn a_symlink_is_followed_and_kept() {
    let d = dir("symlink");
    let want = reference(&d);
    std::fs::write(d.join("real.csv"), "old\n").unwrap();
    std::os::unix::fs::symlink("real.csv", d.join("link.csv")).unwrap();
    simulate(&d, "link.csv");
    assert!(
        std::fs::symlink_metadata(d.join("link.csv"))
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(std::fs::read_to_string(d.join("real.csv")).unwrap(), want);
    // A dangling link: its target is created, the link stays.
    std::os::unix::fs::symlink("new.csv", d.join("dangling.csv")).unwrap();
    simulate(&d, "dangling.csv");
    assert!(
        std::fs::symlink_metadata(d.join("dangling.csv"))
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(std::fs::read_to_string(d.join("new.csv")).unwrap(), want);
    let expected = [
        "dangling.csv",
        "link.csv",
        "new.csv",
        "real.csv",
        "reference.csv",
    ];
    assert_eq!(names(&d), expected);
}

#[test]
fn a_fifo_is_written_in_place() {
    let d = dir("fifo");
    let want = reference(&d);
    let fifo = d.join("pipe.csv");
    assert!(
        Command::new("mkfifo")
            .arg(&fifo)
            .status()
            .unwrap()
            .success()
    );
    let reader = {
        let fifo = fifo.clone();
        std::thread::spawn(move || std::fs::read_to_string(fifo).unwrap())
    };
    simulate(&d, "pipe.csv");
    assert_eq!(reader.join().unwrap(), want);
    assert!(
        std::fs::symlink_metadata(&fifo)
            .unwrap()
            .file_type()
            .is_fifo()
    );
    assert_eq!(names(&d), ["pipe.csv", "reference.csv"]);
}

#[test]
fn dev_stdout_and_dash_are_standard_output() {
    let d = dir("stdout");
    let want = reference(&d);
    for out in ["/dev/stdout", "-"] {
        assert_eq!(String::from_utf8(simulate(&d, out).stdout).unwrap(), want);
    }
    assert!(
        std::fs::symlink_metadata("/dev/stdout")
            .unwrap()
            .file_type()
            .is_symlink()
    );
    assert_eq!(names(&d), ["reference.csv"], "no file named -");
    // Two things on stdout, or a sweep (which writes files beside its output): refused.
    let o = run_in(&d, &[&SIM[..], &["-", "--json"]].concat());
    refused(&o, &["standard output"]);
    for out in ["-", "/dev/stdout"] {
        let o = run_in(
            &d,
            &["phase", "--dx", "0:1:2", "--dy", "1:2:2", "--out", out],
        );
        refused(&o, &["--out", out, "regular file"]);
    }
    assert!(!Path::new("/dev/stdout.partial").exists());
    assert!(!Path::new("/dev/stdout.json").exists());
    let o = run_in(&d, &["report", "--quick", "--out", "-", "--json"]);
    refused(&o, &["standard output"]);
    assert_eq!(names(&d), ["reference.csv"]);
}

#[test]
fn a_plot_path_must_end_in_svg() {
    let d = dir("png");
    for args in [
        &[&SIM[..7], &["--plot", "x.png"]].concat()[..],
        &[
            "phase",
            "--dx",
            "-5:5:2001",
            "--dy",
            "-5:5:2001",
            "--plot",
            "x.png",
        ],
        &["speed", "--plot", "x.png"],
    ] {
        let o = run_in(&d, args);
        refused(&o, &["--plot", "x.png", ".svg"]);
    }
    assert!(names(&d).is_empty(), "nothing computed or written");
}

/// The two shards of a small phase diagram in `d`: `p1.csv`, `p2.csv`.
fn shards(d: &Path) {
    for k in ["1/2", "2/2"] {
        let out = format!("p{}.csv", &k[..1]);
        let args = [
            "phase", "--dx", "0:1:3", "--dy", "1:2:3", "--shard", k, "--out", &out,
        ];
        let o = run_in(d, &args);
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
}

#[test]
fn a_failed_merge_leaves_no_file_and_no_temporary() {
    let d = dir("merge");
    shards(&d);
    let before = names(&d);
    // The sidecar cannot be written (a directory has its name): the merged CSV,
    // written first, is removed again, and no temporary is left.
    std::fs::create_dir(d.join("m.csv.json")).unwrap();
    let o = run_in(&d, &["merge", "p1.csv", "p2.csv", "--out", "m.csv"]);
    refused(&o, &["m.csv.json"]);
    std::fs::remove_dir(d.join("m.csv.json")).unwrap();
    assert_eq!(names(&d), before);
    let o = run_in(&d, &["merge", "p1.csv", "p2.csv", "--out", "m.csv"]);
    assert!(o.status.success());
    assert!(names(&d).contains(&"m.csv".to_string()));
}

fn index(d: &Path) -> Vec<Value> {
    let text = std::fs::read_to_string(d.join("index.json")).unwrap();
    let v: Value = serde_json::from_str(&text).unwrap();
    v["figures"].as_array().unwrap().clone()
}

fn table_rows(d: &Path) -> usize {
    let md = std::fs::read_to_string(d.join("index.md")).unwrap();
    md.lines().filter(|l| l.starts_with("| [")).count()
}

/// `figure ID --quick --json --out d`: the note it printed.
fn figure(d: &Path, id: &str) -> Value {
    let dir = d.to_str().unwrap();
    let v = common::json(&["figure", id, "--quick", "--json", "--out", dir]);
    v["figures"][0].clone()
}

#[test]
fn a_figure_index_is_merged() {
    let d = dir("figures");
    let all = common::json(&[
        "figure",
        "all",
        "--quick",
        "--json",
        "--out",
        d.to_str().unwrap(),
    ]);
    let before = index(&d);
    assert_eq!(&Value::Array(before.clone()), &all["figures"]);
    assert_eq!(table_rows(&d), before.len());
    let note = figure(&d, "8c");
    let after = index(&d);
    assert_eq!(after.len(), before.len());
    for (a, b) in after.iter().zip(&before) {
        assert_eq!(a["id"], b["id"]);
        if a["id"] == "8c" {
            assert_eq!(a, &note);
        } else {
            assert_eq!(a, b);
        }
    }
    assert_eq!(table_rows(&d), before.len());
}

#[test]
fn figures_made_one_by_one_are_all_listed() {
    let d = dir("one-by-one");
    let notes: Vec<Value> = ["8c", "7", "8a"].iter().map(|id| figure(&d, id)).collect();
    // The paper's order: 7, 8a, 8c.
    assert_eq!(
        index(&d),
        [notes[1].clone(), notes[2].clone(), notes[0].clone()]
    );
    assert_eq!(table_rows(&d), 3);
    // A malformed index is refused before any work, and left as it was.
    std::fs::write(d.join("index.json"), "{").unwrap();
    let o = common::cohesion(&["figure", "8b", "--out", d.to_str().unwrap()]);
    refused(&o, &["index.json"]);
    assert_eq!(std::fs::read_to_string(d.join("index.json")).unwrap(), "{");
    assert!(!d.join("fig8b.svg").exists());
}

/// A sweep's plot in a directory that does not exist is refused before the sweep
/// (a plot that failed after the sweep would have cost the whole computation).
#[test]
fn a_plot_in_a_missing_directory_is_refused_before_work() {
    let d = dir("plot-dir");
    for command in ["phase", "volume"] {
        let grid = ["--dx=0:1:3", "--dy=1:2:3", "--out", "z.csv"];
        let args = [&[command][..], &grid, &["--plot", "nodir/z.svg"]].concat();
        let o = run_in(&d, &args);
        refused(&o, &["--plot", "nodir"]);
        assert!(names(&d).is_empty(), "{command}: {:?}", names(&d));
    }
}
