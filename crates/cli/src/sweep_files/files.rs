//! A sweep's run options, its outcome, and its final files: the CSV and its sidecar
//! `<out>.json`, written through a temporary file and a rename.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::Result;
use cohesion_studies::MotionClass;
use cohesion_studies::sweep::{ClassCounts, Shard, SweepDescription};

use super::rows::by_name;

/// How a sweep runs and where it writes.
#[derive(Clone, Debug)]
pub struct RunSweep {
    /// Output CSV.
    pub out: PathBuf,
    /// Continue an interrupted run.
    pub resume: bool,
    /// Compute only part K of N (1-based K).
    pub shard: Option<(usize, usize)>,
    /// Worker threads (default: all cores).
    pub threads: Option<usize>,
    /// Stop after computing this many new points, leaving the partial file as a kill
    /// would (for testing `--resume`).
    pub stop_after: Option<usize>,
    /// Planar sweeps: fill points from their symmetry images (the study's
    /// `SweepOptions::symmetry`; `--no-symmetry` turns it off).
    pub symmetry: bool,
}

/// A finished sweep run: its rows, and every point with its class, in index order.
#[derive(Clone, Debug)]
pub struct Outcome<P> {
    /// The CSV rows of this run (resumed and computed), by index.
    pub rows: BTreeMap<usize, String>,
    /// The points of the rows with their classes (`None`: failed), in index order.
    pub classes: Vec<(P, Option<MotionClass>)>,
    /// Class counts of the rows.
    pub counts: ClassCounts,
    /// Points done in this run (classified or filled from a symmetry image).
    pub computed: usize,
    /// Configurations classified in this run (one per symmetry orbit).
    pub classified: usize,
    /// Points taken from the partial file.
    pub resumed: usize,
    /// Wall time of the computation, seconds.
    pub seconds: f64,
    /// The output was already complete (`--resume`): nothing was computed or written.
    pub already_complete: bool,
}

/// `<out>` + `ext`.
pub fn beside(out: &Path, ext: &str) -> PathBuf {
    let mut s = out.as_os_str().to_owned();
    s.push(ext);
    PathBuf::from(s)
}

#[derive(serde::Serialize)]
struct Sidecar<'a> {
    spec: &'a SweepDescription,
    shard: Option<Shard>,
    rows: usize,
    class_counts: BTreeMap<&'static str, usize>,
}

/// Removes the partial files of an earlier interrupted sweep writing `out` (the demo
/// and the figures always recompute).
pub fn remove_partials(out: &std::path::Path) {
    for stale in [".partial", ".partial.json"] {
        let mut p = out.as_os_str().to_owned();
        p.push(stale);
        let _ = std::fs::remove_file(std::path::PathBuf::from(p));
    }
}

/// Writes the final CSV and its sidecar `<out>.json`.
pub fn write_final(
    out: &Path,
    header: &str,
    spec: &SweepDescription,
    rows: &BTreeMap<usize, String>,
    counts: &ClassCounts,
    shard: Option<Shard>,
) -> Result<()> {
    let mut text = String::with_capacity(rows.len() * 120 + header.len() + 1);
    for line in std::iter::once(header).chain(rows.values().map(String::as_str)) {
        text.push_str(line);
        text.push('\n');
    }
    crate::files::write_text(out, &text)?;
    let side = Sidecar {
        spec,
        shard,
        rows: rows.len(),
        class_counts: by_name(counts),
    };
    crate::files::write_text(
        &beside(out, ".json"),
        &(serde_json::to_string_pretty(&side)? + "\n"),
    )
}
