//! The sweep commands: byte-for-byte identity of interrupted, resumed and sharded
//! sweeps with a single run, bad grids, points files, slices, volumes and plots.
//! (The classifier tests of the phase diagrams are in
//! `crates/studies/tests/phase_classes.rs`.)

use std::path::{Path, PathBuf};
use std::process::Command;

use cohesion_model::ModelKind;

fn bin() -> Command {
    Command::new(env!("CARGO_BIN_EXE_cohesion"))
}

fn tmp(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("cohesion-phase-tests-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

fn phase(args: &[&str], out: &Path) -> std::process::Output {
    bin()
        .arg("phase")
        .args(args)
        .args(["--out", out.to_str().unwrap()])
        .output()
        .unwrap()
}

const GRID: [&str; 6] = [
    "--dx=-3:3:15",
    "--dy=-3:3:15",
    "--dtheta",
    "pi/12",
    "--model",
    "3d",
];

#[test]
fn resume_and_shards_give_the_same_file_as_one_run() {
    let single = tmp("single.csv");
    let o = phase(&GRID, &single);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let want = std::fs::read(&single).unwrap();
    let want_json = std::fs::read(single.with_extension("csv.json")).unwrap();
    // Interrupted after 100 points (as a kill would leave it), a torn last line added,
    // then resumed.
    let cut = tmp("cut.csv");
    let o = bin()
        .arg("phase")
        .args(GRID)
        .args(["--stop-after", "100", "--out", cut.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    let partial = tmp("cut.csv.partial");
    assert_eq!(
        std::fs::read_to_string(&partial).unwrap().lines().count(),
        100
    );
    // Without --resume the partial run is not overwritten.
    let o = phase(&GRID, &cut);
    assert!(String::from_utf8_lossy(&o.stderr).contains("--resume"));
    {
        use std::io::Write;
        let mut f = std::fs::OpenOptions::new()
            .append(true)
            .open(&partial)
            .unwrap();
        write!(f, "7,-3,0.4285714285714286,0.2617993877").unwrap();
    }
    let o = bin()
        .arg("phase")
        .args(GRID)
        .args(["--resume", "--out", cut.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read(&cut).unwrap(), want, "resumed CSV differs");
    assert_eq!(
        std::fs::read(cut.with_extension("csv.json")).unwrap(),
        want_json,
        "resumed sidecar differs"
    );
    assert!(!partial.exists());
    assert!(String::from_utf8_lossy(&o.stderr).contains("100 resumed"));
    // A real kill in mid-run, then resume: the same bytes again. The kill comes only
    // once the partial file holds rows and the run has not finished (polled), so it
    // certainly interrupts; the resumed run must say it resumed rows.
    let killed = tmp("killed.csv");
    let killed_partial = tmp("killed.csv.partial");
    let big = [
        "--dx=-3:3:41",
        "--dy=-3:3:41",
        "--dtheta",
        "pi/12",
        "--model",
        "3d",
    ];
    let mut child = bin()
        .arg("phase")
        .args(big)
        .args(["--threads", "1", "--out", killed.to_str().unwrap()])
        .stderr(std::process::Stdio::null())
        .spawn()
        .unwrap();
    let rows = |p: &Path| std::fs::read_to_string(p).map_or(0, |t| t.lines().count());
    let t0 = std::time::Instant::now();
    while rows(&killed_partial) < 20 {
        assert!(
            child.try_wait().unwrap().is_none(),
            "the run ended before 20 rows were written"
        );
        assert!(t0.elapsed().as_secs() < 120, "no rows after 120 s");
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
    assert!(
        child.try_wait().unwrap().is_none(),
        "the run finished before the kill"
    );
    child.kill().unwrap();
    let _ = child.wait();
    assert!(!killed.exists(), "a killed run left a final file");
    let kept = rows(&killed_partial);
    assert!(
        (20..41 * 41).contains(&kept),
        "{kept} rows in the partial file"
    );
    let o = bin()
        .arg("phase")
        .args(big)
        .args(["--resume", "--json", "--out", killed.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let summary: serde_json::Value = serde_json::from_slice(&o.stdout).unwrap();
    let resumed = summary["resumed"].as_u64().unwrap() as usize;
    // Every complete row of the partial file is resumed (the last may be torn).
    assert!(
        (kept.saturating_sub(1)..=kept).contains(&resumed),
        "resumed {resumed} of {kept} rows: {summary}"
    );
    let whole = tmp("whole.csv");
    assert!(phase(&big, &whole).status.success());
    assert_eq!(
        std::fs::read(&killed).unwrap(),
        std::fs::read(&whole).unwrap(),
        "killed and resumed run differs"
    );
    // Shards and merge.
    let parts: Vec<PathBuf> = (1..=3).map(|k| tmp(&format!("part{k}.csv"))).collect();
    for (k, p) in parts.iter().enumerate() {
        let o = phase(
            &[&GRID[..], &["--shard", &format!("{}/3", k + 1)]].concat(),
            p,
        );
        assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    }
    let merged = tmp("merged.csv");
    let mut cmd = bin();
    cmd.arg("merge")
        .args(&parts)
        .args(["--out", merged.to_str().unwrap()]);
    let o = cmd.output().unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert_eq!(std::fs::read(&merged).unwrap(), want, "merged CSV differs");
    assert_eq!(
        std::fs::read(merged.with_extension("csv.json")).unwrap(),
        want_json,
        "merged sidecar differs"
    );
    // Merging an incomplete set is an error.
    let o = bin()
        .arg("merge")
        .args(&parts[..2])
        .args(["--out", tmp("bad.csv").to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(o.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&o.stderr).contains("missing"));
    // A different thread count gives the same bytes.
    let t1 = tmp("threads1.csv");
    assert!(
        phase(&[&GRID[..], &["--threads", "1"]].concat(), &t1)
            .status
            .success()
    );
    assert_eq!(std::fs::read(&t1).unwrap(), want);
}

#[test]
fn bad_grids_are_errors_and_overlaps_a_class() {
    for (grid, needle) in [
        ("--dx=5:5:0", "empty"),
        ("--dx=5:-5:10", "reversed"),
        ("--dx=nan:1:3", "finite"),
        ("--dx=1:2:1", "single point"),
        ("--dx=1:2", "start:stop:count"),
    ] {
        let o = phase(&[grid, "--dy=0:1:3"], &tmp("badgrid.csv"));
        assert_eq!(o.status.code(), Some(2), "{grid}");
        let e = String::from_utf8_lossy(&o.stderr);
        assert!(e.contains(needle) && !e.contains("panicked"), "{grid}: {e}");
    }
    let pts = tmp("pts.csv");
    std::fs::write(&pts, "dx,dy,dtheta\n0,0,0\n0.005,0.3,0\n1,1,0\n").unwrap();
    let out = tmp("pts_out.csv");
    let o = phase(&["--points", pts.to_str().unwrap()], &out);
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    let classes: Vec<&str> = text
        .lines()
        .skip(1)
        .map(|l| l.split(',').nth(4).unwrap())
        .collect();
    assert_eq!(classes, ["overlap", "overlap", "braid"]);
    std::fs::write(&pts, "dx,dy\n1,1\n").unwrap();
    let o = phase(&["--points", pts.to_str().unwrap()], &out);
    assert!(String::from_utf8_lossy(&o.stderr).contains("no column \"dtheta\""));
    std::fs::write(&pts, "dx,dy,dtheta\n1,x,0\n").unwrap();
    let o = phase(&["--points", pts.to_str().unwrap()], &out);
    assert!(String::from_utf8_lossy(&o.stderr).contains("not a number"));
}

#[test]
fn slices_volume_and_plots() {
    let out = tmp("slices.csv");
    let svg = tmp("slices.svg");
    let o = phase(
        &[
            "--dx=-2:2:5",
            "--dy=-2:2:5",
            "--dtheta-slices",
            "3",
            "--plot",
            svg.to_str().unwrap(),
        ],
        &out,
    );
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    let text = std::fs::read_to_string(&out).unwrap();
    assert_eq!(text.lines().count(), 1 + 75);
    assert!(std::fs::read_to_string(&svg).unwrap().contains("Δθ"));
    let vol = tmp("vol.csv");
    let o = bin()
        .args([
            "volume",
            "--dx=-2:2:5",
            "--dy=-2:2:5",
            "--dtheta=-pi/4:pi/4:3",
            "--out",
            vol.to_str().unwrap(),
            "--plot",
            tmp("vol.svg").to_str().unwrap(),
        ])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    assert!(String::from_utf8_lossy(&o.stderr).contains("cohesive volume fraction"));
    let _ = ModelKind::ThreeD;
}

/// `phase args --out out` must fail before any work: exit 2, one line on stderr
/// containing every needle, and no output file.
fn refused(args: &[&str], needles: &[&str]) {
    let out = tmp("refused.csv");
    let _ = std::fs::remove_file(&out);
    let o = phase(args, &out);
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{args:?}: {e}");
    assert_eq!(e.trim_end().lines().count(), 1, "{args:?}: {e}");
    for n in needles {
        assert!(e.contains(n), "{args:?}: expected {n:?} in {e}");
    }
    assert!(!out.exists(), "{args:?} wrote {}", out.display());
}

/// Sizes are estimated from the flags before any work: a grid whose points overflow
/// the sweep limit, one whose memory (at least the 24 bytes of each point, so 10⁶
/// points need more than 16 MiB) exceeds --max-memory, 10⁸ Δθ slices, a volume of
/// 10¹² voxels and a non-planar slice of 10¹⁰ points are refused, naming the grid.
#[test]
fn oversized_grids_are_refused_before_any_work() {
    refused(
        &["--dx=0:1:100000000", "--dy=0:1:100000000"],
        &[
            "the grid = 100000000 (--dx) × 100000000 (--dy) × 1 (--dtheta)",
            "points",
        ],
    );
    refused(
        &["--dx=0:1:1000", "--dy=0:1:1000", "--max-memory", "16M"],
        &["the grid = 1000 (--dx) × 1000 (--dy)", "of memory"],
    );
    refused(
        &["--dtheta-slices", "100000000"],
        &["the grid", "100000000 (--dtheta-slices)"],
    );
    refused(
        &["--nonplanar", "--dx=0:1:100000", "--dy=0:1:100000"],
        &["the non-planar slice", "points"],
    );
    refused(
        &["--threads", "100000", "--dx=1:1:1", "--dy=1:1:1"],
        &["--threads"],
    );
    let out = tmp("volume-refused.csv");
    let o = bin()
        .args([
            "volume",
            "--dx=0:1:10000",
            "--dy=0:1:10000",
            "--dtheta=0:1:10000",
        ])
        .args(["--out", out.to_str().unwrap()])
        .output()
        .unwrap();
    let e = String::from_utf8_lossy(&o.stderr);
    assert_eq!(o.status.code(), Some(2), "{e}");
    assert!(e.contains("the grid") && e.lines().count() == 1, "{e}");
    assert!(!out.exists());
}

/// Axis values must be finite and distinct: −1e308:1e308 has an infinite width
/// (its middle value is NaN), 1:1+10⁻¹⁵ over 100 points repeats values (the spacing
/// is below the rounding of 1), 2:2:2 repeats its point.
#[test]
fn axes_with_infinite_width_or_repeated_values_are_refused() {
    refused(
        &["--dx=-1e308:1e308:3", "--dy=0:0:1"],
        &["--dx", "finite", "-1e308:1e308:3"],
    );
    refused(
        &["--dx=1:1.000000000000001:100", "--dy=0:0:1"],
        &["--dx", "distinct"],
    );
    refused(&["--dy=2:2:2"], &["--dy", "distinct"]);
}

/// Options that exclude each other are refused naming both.
#[test]
fn conflicting_options_are_refused_naming_both() {
    let pts = tmp("conflict-points.csv");
    std::fs::write(&pts, "dx,dy,dtheta\n1,1,0\n").unwrap();
    let p = pts.to_str().unwrap();
    refused(&["--points", p, "--dx=0:1:3"], &["--points", "--dx"]);
    refused(&["--points", p, "--dtheta", "1"], &["--points", "--dtheta"]);
    refused(
        &["--dtheta-slices", "3", "--dtheta", "1"],
        &["--dtheta-slices", "--dtheta"],
    );
}

/// `--dtheta 45` is 45 radians, with a warning suggesting degrees; `45deg` is π/4
/// (45·π/180 computed here) and draws no warning.
#[test]
fn radians_beyond_a_turn_warn_and_degrees_are_accepted() {
    let out = tmp("deg.csv");
    let o = phase(&["--dx=1:1:1", "--dy=1:1:1", "--dtheta", "45"], &out);
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success(), "{e}");
    assert!(
        e.contains("--dtheta 45") && e.contains("did you mean degrees"),
        "{e}"
    );
    let o = phase(&["--dx=1:1:1", "--dy=1:1:1", "--dtheta", "45deg"], &out);
    let e = String::from_utf8_lossy(&o.stderr);
    assert!(o.status.success() && !e.contains("warning"), "{e}");
    let text = std::fs::read_to_string(&out).unwrap();
    let row = text.lines().nth(1).unwrap();
    let dtheta: f64 = row.split(',').nth(3).unwrap().parse().unwrap();
    assert!(
        (dtheta - 45.0 * std::f64::consts::PI / 180.0).abs() < 1e-15,
        "{row}"
    );
}
