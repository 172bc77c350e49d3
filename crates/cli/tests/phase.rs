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
    // A real kill at an arbitrary moment, then resume: the same bytes again.
    let killed = tmp("killed.csv");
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
        .spawn()
        .unwrap();
    std::thread::sleep(std::time::Duration::from_millis(60));
    let _ = child.kill();
    let _ = child.wait();
    let o = bin()
        .arg("phase")
        .args(big)
        .args(["--resume", "--out", killed.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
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
