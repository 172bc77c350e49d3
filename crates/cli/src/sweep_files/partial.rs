//! The partial files of a running sweep: `<out>.partial` (finished rows, appended
//! and flushed one by one) and `<out>.partial.json` (the sweep's description and
//! shard, which a resumed run must match). A failed write to the partial file stops
//! the sweep with an error naming it, and nothing more is appended after it.

use std::collections::BTreeMap;
use std::io::Write as _;
use std::path::Path;
use std::sync::Mutex;
use std::sync::atomic::{AtomicBool, Ordering};

use anyhow::{Context, Result, bail};

use cohesion_studies::StudyError;
use cohesion_studies::sweep::{Shard, Sink, SweepDescription};

use super::files::beside;
use super::rows::{canonical, class_column, class_of};

/// The contents of `<out>.partial.json`.
#[derive(serde::Serialize)]
pub(super) struct PartialSpec<'a> {
    pub spec: &'a SweepDescription,
    pub shard: Option<Shard>,
}

/// The partial files of a sweep writing `out`, ready to append to: the rows
/// already there (with `--resume`; none otherwise) and the partial file, rewritten
/// without a torn line. A fresh run's partial files are recorded as created by the
/// command (removed if it fails, see [`crate::files::Outputs`]).
pub(super) fn prepare(
    out: &Path,
    resume: bool,
    spec_text: &str,
    header: &str,
) -> Result<(BTreeMap<usize, String>, std::fs::File)> {
    let (partial, partial_spec) = (beside(out, ".partial"), beside(out, ".partial.json"));
    let mut rows = BTreeMap::new();
    if partial.exists() || partial_spec.exists() {
        if !resume {
            bail!(
                "an interrupted run of this sweep exists ({}): pass --resume to continue it, or delete it",
                partial.display()
            );
        }
        let old = std::fs::read_to_string(&partial_spec).unwrap_or_default();
        if old.trim() != spec_text.trim() {
            if let Some(hint) = symmetry_hint(&old, spec_text) {
                bail!("{} {hint}", partial_spec.display());
            }
            bail!(
                "{} describes a different sweep (model, grid, options, symmetry, shard or version differ): delete it or run the same sweep",
                partial_spec.display()
            );
        }
        rows = read_partial(&partial, header);
    } else {
        crate::files::note_created(&partial_spec);
        crate::files::note_created(&partial);
        std::fs::write(&partial_spec, spec_text)
            .map_err(|e| crate::files::failure(&partial_spec, e))?;
    }
    // Rewrite the partial file without any torn line before appending, whole or not
    // at all (a temporary and a rename: a kill or a full disk loses no resumed row).
    let clean: String = rows.values().map(|v| format!("{v}\n")).collect();
    crate::files::write_text(&partial, &clean)?;
    let file = std::fs::OpenOptions::new()
        .append(true)
        .open(&partial)
        .with_context(|| format!("cannot open {}", partial.display()))?;
    Ok((rows, file))
}

/// Why a partial file's description `old` is not this run's `new`, if only the
/// symmetry choice differs: how to resume it.
fn symmetry_hint(old: &str, new: &str) -> Option<String> {
    let parse = |t: &str| serde_json::from_str::<serde_json::Value>(t).ok();
    let (mut old, mut new) = (parse(old)?, parse(new)?);
    let take = |v: &mut serde_json::Value| {
        let spec = v.get_mut("spec")?.as_object_mut()?;
        Some(
            spec.remove("symmetry")
                .and_then(|s| s.as_bool())
                .unwrap_or(false),
        )
    };
    let (was, is) = (take(&mut old)?, take(&mut new)?);
    (was != is && old == new).then(|| {
        if was {
            "is a run that fills points from their symmetry images: resume it without --no-symmetry, or delete it".to_string()
        } else {
            "is a run that classifies every point (as older versions did): resume it with --no-symmetry, or delete it".to_string()
        }
    })
}

/// Finished rows of a partial file: complete lines with the right number of fields,
/// an index and a class (a torn last line is dropped).
pub(super) fn read_partial(path: &Path, header: &str) -> BTreeMap<usize, String> {
    let Ok(text) = std::fs::read_to_string(path) else {
        return BTreeMap::new();
    };
    let complete = match text.rsplit_once('\n') {
        _ if text.ends_with('\n') => text.as_str(),
        Some((whole, _)) => whole,
        None => "",
    };
    let (fields, column) = (header.split(',').count(), class_column(header));
    complete
        .lines()
        .filter(|l| l.split(',').count() == fields && class_of(l, column).is_some())
        .filter_map(|l| Some((l.split(',').next()?.parse().ok()?, canonical(l))))
        .collect()
}

/// The sink of a sweep's file layer: appends each finished row to the partial
/// file, flushed (a kill loses at most the rows in flight).
pub(super) struct FileSink<'a, F> {
    pub file: Mutex<std::io::BufWriter<std::fs::File>>,
    pub path: &'a Path,
    pub row: &'a F,
    /// Set by the first failed write: nothing is appended after a torn line.
    pub broken: AtomicBool,
}

impl<'a, F> FileSink<'a, F> {
    /// The sink appending to `file`, the partial file `path`.
    pub fn new(file: std::fs::File, path: &'a Path, row: &'a F) -> Self {
        FileSink {
            file: Mutex::new(std::io::BufWriter::new(file)),
            path,
            row,
            broken: AtomicBool::new(false),
        }
    }
}

impl<P, R, F> Sink<P, R> for FileSink<'_, F>
where
    F: Fn(usize, &P, &Result<R, StudyError>) -> String + Sync,
{
    fn accept(
        &self,
        index: usize,
        point: &P,
        result: &Result<R, StudyError>,
    ) -> Result<(), StudyError> {
        let line = (self.row)(index, point, result);
        let mut w = self
            .file
            .lock()
            .unwrap_or_else(std::sync::PoisonError::into_inner);
        let failed = |e: &dyn std::fmt::Display| {
            StudyError::Sink(format!("cannot write {}: {e}", self.path.display()))
        };
        if self.broken.load(Ordering::Relaxed) {
            return Err(failed(&"an earlier write failed"));
        }
        writeln!(w, "{line}").and_then(|_| w.flush()).map_err(|e| {
            self.broken.store(true, Ordering::Relaxed);
            failed(&e)
        })
    }
}
