//! The files of resumable, shardable sweeps (`cohesion phase`, `volume`, `merge`);
//! the sweeps themselves are `cohesion_studies::sweep`.
//!
//! * Points are numbered in a deterministic order (the grid's, or the file's);
//!   every result is a pure function of its point, so the output does not depend on
//!   the number of threads.
//! * While running, finished rows are appended (and flushed) to `<out>.partial` by
//!   a [`Sink`] of the study, with the sweep's description in `<out>.partial.json`.
//!   A sweep killed at any point and run again with `--resume` skips the rows
//!   already there (a torn last line is recomputed) and writes the same final file
//!   as an uninterrupted run; the final CSV and its JSON sidecar `<out>.json` are
//!   written through a temporary file and a rename, and the partial files are then
//!   removed.
//! * `--shard K/N` computes the points whose index is K − 1 modulo N; `cohesion
//!   merge` ([`merge()`]) joins the parts into the file a single run gives.

mod complete;
mod files;
mod finished;
mod merge;
mod partial;
mod parts;
mod report;
mod rows;

pub use files::{Outcome, RunSweep, beside, remove_partials, write_final};
pub use merge::{Merged, merge};
pub use report::{Summary, fractions_line, report};
pub use rows::{
    FAILED, HEADER, NONPLANAR_HEADER, by_name, canonical, class_column, class_of, nonplanar_row,
    planar_row,
};

use partial::{FileSink, PartialSpec};
use std::collections::BTreeMap;

use anyhow::{Result, bail};
use cohesion_studies::sweep::{
    ClassCounts, Classified, Shard, Sink, SweepDescription, SweepOptions, SweepResult,
};
use cohesion_studies::{MotionClass, Progress, StudyError};

/// Runs (or resumes) a sweep of `points` described by `spec` and writes the final
/// CSV (rows by `row`, under `header`) and its sidecar. `compute` is the study's
/// sweep, called with the options, the observer and the sink. The output must be a
/// regular file's name (not `-`, a stream or a device); if the run fails, the files it created are removed (a fresh
/// run's partial files too, except after `--stop-after` or a signal, which fails
/// with [`crate::interrupt::Interrupted`]). With `--resume`, an output that is
/// already complete is returned as read, untouched.
pub fn run<P, R, F>(
    spec: &SweepDescription,
    header: &str,
    points: &[P],
    r: &RunSweep,
    row: F,
    compute: impl FnOnce(
        &SweepOptions,
        &dyn Progress,
        &dyn Sink<P, R>,
    ) -> Result<SweepResult<P, R>, StudyError>,
) -> Result<Outcome<P>>
where
    P: Clone,
    R: Classified,
    F: Fn(usize, &P, &Result<R, StudyError>) -> String + Sync,
{
    let why = "a sweep writes its sidecar and partial files beside its output";
    crate::files::regular_file("--out", &r.out, why)?;
    let outputs = crate::files::Outputs::begin();
    let shard = r.shard.map(|(k, n)| Shard { k, n });
    let mut options = SweepOptions {
        threads: r.threads,
        shard,
        limit: r.stop_after,
        symmetry: r.symmetry,
        ..SweepOptions::default()
    };
    options.validate()?;
    cohesion_studies::at_least("points", points.len(), 1)?;
    if r.resume
        && let Some(done) = complete::already_complete(&r.out, header, spec, points, shard)
    {
        return Ok(done);
    }
    let (partial, partial_spec) = (beside(&r.out, ".partial"), beside(&r.out, ".partial.json"));
    let spec_text = serde_json::to_string_pretty(&PartialSpec { spec, shard })?;
    let (mut rows, file) = partial::prepare(&r.out, r.resume, &spec_text, header)?;
    rows.retain(|&i, _| i < points.len() && shard.is_none_or(|s| s.contains(i)));
    let sink = FileSink::new(file, &partial, &row);
    options.skip = rows.keys().copied().collect();
    let start = std::time::Instant::now();
    let result = compute(
        &options,
        &crate::progress::Bar::counting("configurations"),
        &sink,
    );
    let seconds = start.elapsed().as_secs_f64();
    drop(sink);
    if let Err(StudyError::Cancelled { .. }) = &result {
        return Err(interrupted(&r.out, header, points.len(), shard));
    }
    let result = result?;
    if result.remaining > 0 {
        // The partial files are what --resume continues from: they stay.
        crate::files::keep(&partial);
        crate::files::keep(&partial_spec);
        bail!(
            "stopped after {} points as asked (--stop-after); continue with --resume",
            result.items.len()
        );
    }
    let column = class_column(header);
    let mut classes: BTreeMap<usize, Option<MotionClass>> = rows
        .iter()
        .map(|(&i, l)| (i, class_of(l, column).flatten()))
        .collect();
    for it in &result.items {
        rows.insert(it.index, row(it.index, &it.point, &it.result));
        classes.insert(it.index, it.result.as_ref().ok().map(R::class));
    }
    let counts = ClassCounts::from_classes(classes.values().copied());
    write_final(&r.out, header, spec, &rows, &counts, shard)?;
    // The finished sweep survives a later failure of the command (its plot, say).
    crate::files::keep(&r.out);
    crate::files::keep(&beside(&r.out, ".json"));
    let _ = std::fs::remove_file(&partial);
    let _ = std::fs::remove_file(&partial_spec);
    outputs.commit();
    Ok(Outcome {
        classes: classes
            .into_iter()
            .map(|(i, c)| (points[i].clone(), c))
            .collect(),
        rows,
        counts,
        computed: result.items.len(),
        classified: result.computed,
        resumed: result.skipped,
        seconds,
        already_complete: false,
    })
}

/// The error of a sweep writing `out` stopped by a signal, its partial files kept
/// (they are what `--resume` continues from): how many of the shard's points of a
/// sweep of `count` they hold.
fn interrupted(
    out: &std::path::Path,
    header: &str,
    count: usize,
    shard: Option<Shard>,
) -> anyhow::Error {
    let partial = beside(out, ".partial");
    crate::files::keep(&partial);
    crate::files::keep(&beside(out, ".partial.json"));
    let done = partial::read_partial(&partial, header)
        .keys()
        .filter(|&&i| i < count && shard.is_none_or(|s| s.contains(i)))
        .count();
    let total = complete::shard_size(count, shard);
    let kept = complete::kept(done, total, shard, &partial);
    crate::interrupt::Interrupted { kept }.into()
}
