//! A full disk: commands writing into a 64 KiB tmpfs fail with exit 2 and one stderr
//! line naming the file and the system's "No space left on device", and leave no
//! partial, temporary or other file of theirs behind. Commands that estimate their
//! output refuse it before any work when it exceeds the free space; the write path
//! behind that check is tested with the check off (`COHESION_DISK_CHECK=off`).
//! Needs root (to mount the tmpfs); skipped with a message otherwise.

mod common;

use std::path::{Path, PathBuf};
use std::process::Command;

/// A mounted tmpfs, unmounted (and its mount point removed) when dropped, also
/// when a test fails.
struct Tmpfs(PathBuf);

impl Tmpfs {
    /// A fresh 64 KiB tmpfs, or `None` (with a message) where mounting fails.
    fn mount(name: &str) -> Option<Tmpfs> {
        let d = common::dir("disk-full", name);
        std::fs::create_dir_all(&d).unwrap();
        let ok = Command::new("mount")
            .args(["-t", "tmpfs", "-o", "size=64k", "tmpfs"])
            .arg(&d)
            .stderr(std::process::Stdio::null())
            .status()
            .is_ok_and(|s| s.success());
        if !ok {
            eprintln!(
                "skipped: cannot mount a tmpfs on {} (not root?)",
                d.display()
            );
            let _ = std::fs::remove_dir(&d);
            return None;
        }
        Some(Tmpfs(d))
    }

    fn path(&self, name: &str) -> String {
        self.0.join(name).to_str().unwrap().to_string()
    }

    /// Fills the file system with `filler` but for less than a page.
    fn fill(&self) {
        use std::io::Write as _;
        let mut f = std::fs::File::create(self.0.join("filler")).unwrap();
        let block = [0u8; 512];
        while f.write_all(&block).is_ok() {}
    }

    fn names(&self) -> Vec<String> {
        let mut v: Vec<String> = std::fs::read_dir(&self.0)
            .unwrap()
            .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
            .collect();
        v.sort();
        v
    }
}

impl Drop for Tmpfs {
    fn drop(&mut self) {
        let _ = Command::new("umount").arg(&self.0).status();
        let _ = std::fs::remove_dir(&self.0);
    }
}

/// Runs `args` with the disk check off; asserts exit 2, one stderr line naming
/// `file` and the system's error.
fn fails(args: &[&str], file: &str) {
    fails_with(args, file, "No space left on device", "off");
}

/// Runs `args` with the disk check on; asserts the refusal before any work, one
/// stderr line naming `file` and the free space.
fn refused(args: &[&str], file: &str) {
    fails_with(args, file, "free there", "on");
}

fn fails_with(args: &[&str], file: &str, reason: &str, check: &str) {
    let o = Command::new(env!("CARGO_BIN_EXE_cohesion"))
        .args(args)
        .env("COHESION_DISK_CHECK", check)
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    assert!(err.starts_with("error: "), "{err}");
    assert!(err.contains(file), "{file} not in {err}");
    assert!(err.contains(reason), "{reason:?} not in {err}");
}

const BIG_GRID: [&str; 5] = ["phase", "--dx", "-5:5:60", "--dy", "-5:5:60"];
const LONG_RUN: [&str; 7] = ["simulate", "--dx", "1", "--dy", "1", "--t-end", "400"];
/// A run whose plot (about 93 KB: the curves are simplified to 0.2 px, so the SVG
/// grows slowly with the run) is larger than the 64 KiB file system.
const LONG_PLOT: [&str; 7] = ["simulate", "--dx", "1", "--dy", "1", "--t-end", "2000"];

#[test]
fn phase_stops_at_its_partial_file() {
    let Some(t) = Tmpfs::mount("phase") else {
        return;
    };
    let out = t.path("p.csv");
    refused(&[&BIG_GRID[..], &["--out", &out]].concat(), &out);
    assert!(t.names().is_empty(), "{:?}", t.names());
    fails(&[&BIG_GRID[..], &["--out", &out]].concat(), "p.csv.partial");
    assert!(t.names().is_empty(), "{:?}", t.names());
}

#[test]
fn phase_fails_at_its_final_file() {
    let Some(t) = Tmpfs::mount("phase-final") else {
        return;
    };
    // About 37 KB of rows: the partial file fits, the final CSV beside it does not.
    let out = t.path("p.csv");
    let args = ["phase", "--dx", "-5:5:15", "--dy", "-5:5:15", "--out", &out];
    fails(&args, &format!("{out}:"));
    assert!(t.names().is_empty(), "{:?}", t.names());
}

#[test]
fn simulate_csv_and_plot() {
    let Some(t) = Tmpfs::mount("simulate") else {
        return;
    };
    let out = t.path("s.csv");
    refused(&[&LONG_RUN[..], &["--out", &out]].concat(), &out);
    assert!(t.names().is_empty(), "{:?}", t.names());
    fails(&[&LONG_RUN[..], &["--out", &out]].concat(), &out);
    assert!(t.names().is_empty(), "{:?}", t.names());
    let plot = t.path("s.svg");
    fails(&[&LONG_PLOT[..], &["--plot", &plot]].concat(), &plot);
    assert!(t.names().is_empty(), "{:?}", t.names());
    // A file already there is left as it was.
    std::fs::write(&out, "old\n").unwrap();
    fails(&[&LONG_RUN[..], &["--out", &out]].concat(), &out);
    assert_eq!(std::fs::read_to_string(&out).unwrap(), "old\n");
    assert_eq!(t.names(), ["s.csv"]);
}

#[test]
fn figure_removes_its_folder() {
    let Some(t) = Tmpfs::mount("figure") else {
        return;
    };
    let out = t.path("figs");
    fails(&["figure", "8c", "--out", &out], "figs/fig8c");
    assert!(t.names().is_empty(), "{:?}", t.names());
}

#[test]
fn report_with_json() {
    let Some(t) = Tmpfs::mount("report") else {
        return;
    };
    t.fill();
    let out = t.path("r.md");
    fails(&["report", "--quick", "--json", "--out", &out], &out);
    assert_eq!(t.names(), ["filler"]);
}

/// The two shards of a 60 × 60 phase diagram in `d`: `p1.csv`, `p2.csv`.
fn shards(d: &Path) -> [String; 2] {
    ["1/2", "2/2"].map(|k| {
        let out = d.join(format!("p{}.csv", &k[..1]));
        let out = out.to_str().unwrap();
        let o = common::cohesion(&[&BIG_GRID[..], &["--shard", k, "--out", out]].concat());
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
        out.to_string()
    })
}

#[test]
fn merge_leaves_no_temporary() {
    let Some(t) = Tmpfs::mount("merge") else {
        return;
    };
    let d = common::dir("disk-full", "merge-parts");
    std::fs::create_dir_all(&d).unwrap();
    let [p1, p2] = shards(&d);
    let out = t.path("m.csv");
    fails(&["merge", &p1, &p2, "--out", &out], &out);
    assert!(t.names().is_empty(), "{:?}", t.names());
    let _ = std::fs::remove_dir_all(&d);
}
