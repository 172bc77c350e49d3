//! The run directory: whether it holds a run's output, its removal (`--force`), and
//! its files cut back to a checkpoint (`--resume`).
//!
//! A run's output is `metrics.csv`, `collisions.csv`, `checkpoint.json`,
//! `summary.json`, `metrics.svg`, `snapshot.svg` and `snapshots/t<time>.csv`; other
//! files in the directory are never touched. On resume `metrics.csv` and
//! `collisions.csv` must begin with exactly the bytes the checkpoint recorded (else
//! the resume is refused: they cannot be rebuilt) and are cut back to them, the
//! snapshots after the checkpoint are removed (and the checkpoint's own when the run
//! is extended past it and it is not on the `--snapshot-dt` schedule: it was the old
//! end), the summary and plots of an earlier end are removed, and so are the
//! temporaries `.NAME.PID.tmp` a kill left behind.

use std::path::Path;

use anyhow::{Context, Result, bail};
use cohesion_studies::school::SchoolOptions;

use super::checkpoint::{Checkpoint, Mark};
use super::sink::{snapshot_name, snapshot_time};

/// The files of a run's output (besides `snapshots/`).
const FILES: [&str; 6] = [
    "metrics.csv",
    "collisions.csv",
    "checkpoint.json",
    "summary.json",
    "metrics.svg",
    "snapshot.svg",
];

/// The snapshot files in `dir/snapshots` with their times.
fn snapshots(dir: &Path) -> Vec<(std::path::PathBuf, f64)> {
    let Ok(entries) = std::fs::read_dir(dir.join("snapshots")) else {
        return Vec::new();
    };
    entries
        .filter_map(|e| e.ok())
        .filter_map(|e| {
            let t = snapshot_time(e.file_name().to_str()?)?;
            Some((e.path(), t))
        })
        .collect()
}

/// The run output found in `dir` (file names; `snapshots/` if it holds any).
pub(super) fn output(dir: &Path) -> Vec<String> {
    let mut found: Vec<String> = FILES
        .iter()
        .filter(|f| dir.join(f).exists())
        .map(|f| f.to_string())
        .collect();
    if !snapshots(dir).is_empty() {
        found.push("snapshots/".into());
    }
    found
}

/// What in `dir` goes beyond what a run killed before its first checkpoint (at
/// t = 0) leaves: the headers, at most the t = 0 metrics row and snapshot. `None`
/// if nothing does (a `--resume` may then start afresh).
pub(super) fn beyond_start(dir: &Path) -> Option<String> {
    let lines = |name: &str| {
        std::fs::read(dir.join(name)).map_or(0, |b| b.iter().filter(|&&c| c == b'\n').count())
    };
    let snapshots = snapshots(dir);
    if lines("metrics.csv") > 2 {
        Some(format!("metrics.csv has {} rows", lines("metrics.csv") - 1))
    } else if lines("collisions.csv") > 1 {
        Some("collisions.csv has rows".into())
    } else if snapshots.iter().any(|(_, t)| *t > 0.0) {
        Some("snapshots after t = 0".into())
    } else if dir.join("summary.json").exists() {
        Some("summary.json".into())
    } else {
        None
    }
}

/// Removes the run output in `dir` (`--force`, or a run without a checkpoint).
pub(super) fn remove_output(dir: &Path) -> Result<()> {
    remove_temporaries(dir)?;
    for f in FILES {
        remove(&dir.join(f))?;
    }
    for (p, _) in snapshots(dir) {
        remove(&p)?;
    }
    Ok(())
}

/// Removes the temporaries a killed run left of its own files (`.NAME.PID.tmp`,
/// `crate::files`, for the names of [`FILES`] and the snapshots); nothing else.
fn remove_temporaries(dir: &Path) -> Result<()> {
    let ours = |name: &str| FILES.contains(&name) || snapshot_time(name).is_some();
    for d in [dir.to_path_buf(), dir.join("snapshots")] {
        crate::files::remove_temporaries(&d, ours)
            .with_context(|| format!("cannot remove the temporaries in {}", d.display()))?;
    }
    Ok(())
}

fn remove(p: &Path) -> Result<()> {
    match std::fs::remove_file(p) {
        Err(e) if e.kind() != std::io::ErrorKind::NotFound => {
            Err(e).with_context(|| format!("cannot remove {}", p.display()))
        }
        _ => Ok(()),
    }
}

/// Cuts `dir/name` back to `mark`, or refuses if it does not begin with those bytes.
fn cut(dir: &Path, name: &str, mark: Mark, t: f64) -> Result<()> {
    let p = dir.join(name);
    if Mark::of_file(&p, mark.bytes) != Some(mark) {
        bail!(
            "--resume: {} does not hold the rows up to the checkpoint at t = {t} (truncated, emptied, deleted or edited since); --force starts the run afresh",
            p.display()
        );
    }
    let f = std::fs::OpenOptions::new()
        .write(true)
        .open(&p)
        .with_context(|| format!("cannot open {}", p.display()))?;
    f.set_len(mark.bytes)
        .with_context(|| format!("cannot cut {} back to the checkpoint", p.display()))
}

/// `dir` as it was at checkpoint `c`, for a run of `options` to resume from it.
pub(super) fn rewind(dir: &Path, c: &Checkpoint, options: &SchoolOptions) -> Result<()> {
    let t = c.state.t;
    remove_temporaries(dir)?;
    cut(dir, "metrics.csv", c.metrics, t)?;
    cut(dir, "collisions.csv", c.collisions, t)?;
    let own = snapshot_time(&snapshot_name(t)).unwrap_or(t);
    let rows = (t / options.metrics_dt).round() as u64;
    let on_schedule =
        options.on_metrics_grid(t) && rows.is_multiple_of(options.rows_per_snapshot());
    let extended = options.t_end > t + 1e-12;
    for (p, s) in snapshots(dir) {
        if s > own + 1e-4 || (extended && !on_schedule && (s - own).abs() <= 1e-4 && t > 0.0) {
            remove(&p)?;
        }
    }
    for f in ["summary.json", "metrics.svg", "snapshot.svg"] {
        remove(&dir.join(f))?;
    }
    Ok(())
}
