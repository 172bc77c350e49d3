//! `cohesion school --resume`: a run stopped at any moment — before its first
//! periodic checkpoint, between checkpoints, inside a burst of collisions, by a real
//! SIGKILL, or even before its t = 0 checkpoint — and resumed writes exactly the
//! files of the run straight through (every file, byte for byte; `summary.json` but
//! its peak memory). A larger `--t-end` extends a finished run into the files of one
//! longer run, and `--out` may be spelled differently.

use std::path::{Path, PathBuf};
use std::process::{Command, Output, Stdio};

mod common;

fn dir(name: &str) -> PathBuf {
    common::dir("school-resume", name)
}

/// The dense triangle of 28 with `remove`: collisions at t ≈ 2.36, 3.62, 4.44,
/// 4.60, 4.62, 6.01, 8.80.
const BURST: [&str; 10] = [
    "--arrangement",
    "triangle",
    "--rows",
    "7",
    "--spacing",
    "2",
    "--snapshot-dt",
    "5",
    "--on-collision",
    "remove",
];

fn school(out: &Path, base: &[&str], extra: &[&str]) -> Output {
    let mut v = vec!["school", "--out", out.to_str().unwrap()];
    v.extend_from_slice(base);
    v.extend_from_slice(extra);
    common::cohesion(&v)
}

fn ok(o: &Output) -> String {
    let e = String::from_utf8_lossy(&o.stderr).to_string();
    assert!(o.status.success(), "{e}");
    e
}

fn same(a: &Path, b: &Path) {
    let (x, y) = (common::run_files(a), common::run_files(b));
    let names = |v: &[(String, Vec<u8>)]| v.iter().map(|f| f.0.clone()).collect::<Vec<_>>();
    assert_eq!(names(&x), names(&y), "the same files");
    for (f, g) in x.iter().zip(&y) {
        assert!(f.1 == g.1, "{} differs", f.0);
    }
}

/// Stopped by `--abort-at at` (as a kill would leave the files), resumed, compared.
fn stop_and_resume(name: &str, reference: &Path, at: &str, t_end: &str) -> String {
    let d = dir(name);
    let o = school(&d, &BURST, &["--t-end", t_end, "--abort-at", at]);
    assert_eq!(
        o.status.code(),
        Some(2),
        "{}",
        String::from_utf8_lossy(&o.stderr)
    );
    assert!(!d.join("summary.json").exists());
    let e = ok(&school(&d, &BURST, &["--t-end", t_end, "--resume"]));
    same(&d, reference);
    let _ = std::fs::remove_dir_all(&d);
    e
}

#[test]
fn a_run_stopped_anywhere_resumes_into_the_same_files() {
    let r = dir("reference");
    ok(&school(&r, &BURST, &["--t-end", "20"]));
    let col = std::fs::read_to_string(r.join("collisions.csv")).unwrap();
    let times: Vec<&str> = col
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(times.len(), 7, "{col}");
    // Before the first periodic checkpoint (t = 5): from the one at t = 0.
    assert!(stop_and_resume("early", &r, "2", "20").contains("from t = 0"));
    // Inside the burst, right after the second and the sixth collision: the
    // collisions after the checkpoint are not written twice.
    stop_and_resume("burst", &r, times[1], "20");
    // The resume starts from the last checkpoint (every 5) at or before the stop.
    let last: f64 = times[5].parse().unwrap();
    let from = format!("from t = {}", (last / 5.0).floor() * 5.0);
    assert_eq!(from, "from t = 5");
    let said = stop_and_resume("burst2", &r, times[5], "20");
    assert!(said.contains(&from), "{from:?} not in {said:?}");
    // Between checkpoints, and at the last row before the end.
    stop_and_resume("between", &r, "13", "20");
    stop_and_resume("late", &r, "19", "20");
    // A run's output without its checkpoint cannot be continued: refused, untouched.
    let d = dir("none");
    let o = school(&d, &BURST, &["--t-end", "20", "--abort-at", "3"]);
    assert_eq!(o.status.code(), Some(2));
    std::fs::remove_file(d.join("checkpoint.json")).unwrap();
    let before = std::fs::read(d.join("metrics.csv")).unwrap();
    let o = school(&d, &BURST, &["--t-end", "20", "--resume"]);
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(
        e.contains("no checkpoint.json") && e.lines().count() == 1,
        "{e}"
    );
    assert_eq!(std::fs::read(d.join("metrics.csv")).unwrap(), before);
    // Killed before even the t = 0 checkpoint: started afresh, said on stderr.
    std::fs::remove_dir_all(&d).unwrap();
    let o = school(&d, &BURST, &["--t-end", "20", "--abort-at", "0"]);
    assert_eq!(o.status.code(), Some(2));
    assert!(!d.join("checkpoint.json").exists());
    let e = ok(&school(&d, &BURST, &["--t-end", "20", "--resume"]));
    assert!(
        e.contains("no checkpoint") && e.contains("starting from t = 0"),
        "{e}"
    );
    same(&d, &r);
    let s: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(d.join("summary.json")).unwrap()).unwrap();
    assert_eq!(s["swimmers"], 28, "counted from the initial group");
    // Each collision takes out its pair.
    assert_eq!(s["alive"], 28 - 2 * times.len());
    for p in [r, d] {
        let _ = std::fs::remove_dir_all(p);
    }
}

#[test]
fn a_larger_t_end_extends_a_run_into_the_longer_run() {
    let r = dir("long");
    ok(&school(&r, &BURST, &["--t-end", "20"]));
    // Finished at 10 (a checkpoint time) and at 12 (off the snapshot schedule: its
    // end snapshot is not one of the longer run's), then extended to 20.
    for (name, first) in [("to10", "10"), ("to12", "12")] {
        let d = dir(name);
        ok(&school(&d, &BURST, &["--t-end", first]));
        assert!(d.join("summary.json").exists());
        ok(&school(&d, &BURST, &["--t-end", "20", "--resume"]));
        same(&d, &r);
        // Resuming the finished run again changes nothing.
        ok(&school(&d, &BURST, &["--t-end", "20", "--resume"]));
        same(&d, &r);
        // A shorter --t-end than the checkpoint's time is refused.
        let o = school(&d, &BURST, &["--t-end", "15", "--resume"]);
        let e = String::from_utf8_lossy(&o.stderr);
        assert_eq!(o.status.code(), Some(2));
        assert!(
            e.contains("--t-end must be at least") && e.lines().count() == 1,
            "{e}"
        );
        let _ = std::fs::remove_dir_all(&d);
    }
    let _ = std::fs::remove_dir_all(&r);
}

#[test]
fn out_may_be_spelled_differently_and_other_options_are_named() {
    let r = dir("spelled-ref");
    ok(&school(&r, &BURST, &["--t-end", "12"]));
    let d = dir("spelled");
    let o = school(&d, &BURST, &["--t-end", "12", "--abort-at", "7"]);
    assert_eq!(o.status.code(), Some(2));
    let before = common::run_files(&d);
    // Another option: refused, naming it, the files untouched.
    let o = school(
        &d,
        &BURST,
        &["--t-end", "12", "--resume", "--spacing", "2.5"],
    );
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2));
    assert!(
        e.contains("--spacing is 2.5 here, 2 in the run") && e.lines().count() == 1,
        "{e}"
    );
    assert_eq!(common::run_files(&d), before);
    // `DIR/` and a relative `./name` from the parent are the same run.
    let slash = format!("{}/", d.display());
    let o = school(
        Path::new(&slash),
        &BURST,
        &["--t-end", "12", "--abort-at", "9", "--resume"],
    );
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("from t = 5"));
    let parent = d.parent().unwrap();
    let rel = format!("./{}", d.file_name().unwrap().to_str().unwrap());
    let mut cmd = Command::new(env!("CARGO_BIN_EXE_cohesion"));
    cmd.current_dir(parent)
        .args(["school", "--out", &rel, "--t-end", "12", "--resume"]);
    ok(&cmd.args(BURST).output().unwrap());
    same(&d, &r);
    for p in [r, d] {
        let _ = std::fs::remove_dir_all(p);
    }
}

/// A real SIGKILL while the run writes its metrics (a 300-swimmer sphere with many
/// collisions), then `--resume`: the files of the run straight through.
#[test]
fn a_sigkill_between_checkpoints_loses_nothing() {
    let sphere = [
        "--arrangement",
        "sphere",
        "--n",
        "300",
        "--density",
        "0.2",
        "--noise",
        "0.3",
        "--t-end",
        "10",
        "--metrics-dt",
        "0.25",
        "--snapshot-dt",
        "1",
        "--on-collision",
        "remove",
    ];
    let (r, d) = (dir("kill-ref"), dir("kill"));
    ok(&school(&r, &sphere, &[]));
    let mut child = Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .args(["school", "--out", d.to_str().unwrap()])
        .args(sphere)
        .stderr(Stdio::null())
        .spawn()
        .unwrap();
    let rows = |p: &Path| std::fs::read_to_string(p).map_or(0, |t| t.lines().count());
    while rows(&d.join("metrics.csv")) < 18 {
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    child.kill().unwrap();
    child.wait().unwrap();
    assert!(!d.join("summary.json").exists(), "killed before the end");
    ok(&school(&d, &sphere, &["--resume"]));
    same(&d, &r);
    for p in [r, d] {
        let _ = std::fs::remove_dir_all(p);
    }
}
