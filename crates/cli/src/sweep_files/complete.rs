//! `--resume` on a sweep that already finished: when no partial file is left and
//! `<out>` with its sidecar `<out>.json` describe this very sweep and shard (and the
//! CSV holds exactly the shard's points), the run does nothing and returns the
//! outcome read from the file, which it leaves untouched (bytes and mtime).
//! Also the words of a sweep stopped by a signal.

use std::collections::BTreeMap;
use std::path::Path;

use cohesion_studies::sweep::{ClassCounts, Shard, SweepDescription};

use super::files::{Outcome, beside};
use super::finished::read_finished;
use super::rows::class_of;

/// The indices of the points of `shard` among `count`.
pub(super) fn shard_size(count: usize, shard: Option<Shard>) -> usize {
    match shard {
        Some(s) => (0..count).filter(|&i| s.contains(i)).count(),
        None => count,
    }
}

/// ` of shard K/N` (nothing without a shard).
fn of_shard(shard: Option<Shard>) -> String {
    shard.map_or(String::new(), |s| format!(" of shard {}/{}", s.k, s.n))
}

/// Whether `<out>.json` describes the sweep `spec` and `shard`.
fn same_sidecar(out: &Path, spec: &SweepDescription, shard: Option<Shard>) -> bool {
    let Ok(text) = std::fs::read_to_string(beside(out, ".json")) else {
        return false;
    };
    let Ok(side) = serde_json::from_str::<serde_json::Value>(&text) else {
        return false;
    };
    let (Ok(spec), Ok(shard)) = (serde_json::to_value(spec), serde_json::to_value(shard)) else {
        return false;
    };
    side.get("spec") == Some(&spec) && side.get("shard") == Some(&shard)
}

/// The rows of the finished file `out` (under `header`) if they are exactly the
/// points of `shard` among `count`, each with a class.
fn finished_rows(
    out: &Path,
    header: &str,
    count: usize,
    shard: Option<Shard>,
) -> Option<BTreeMap<usize, String>> {
    let text = std::fs::read_to_string(out).ok()?;
    let (found, rows) = read_finished(out, &text, count, shard).ok()?;
    (found == header && rows.len() == shard_size(count, shard)).then_some(rows)
}

/// The outcome of the finished sweep in `out`, if it is this one (see the module
/// doc), said on stderr; `None` otherwise (the run goes on as usual).
pub(super) fn already_complete<P: Clone>(
    out: &Path,
    header: &str,
    spec: &SweepDescription,
    points: &[P],
    shard: Option<Shard>,
) -> Option<Outcome<P>> {
    let partials = [".partial", ".partial.json"];
    if partials.iter().any(|e| beside(out, e).exists()) || !same_sidecar(out, spec, shard) {
        return None;
    }
    let rows = finished_rows(out, header, points.len(), shard)?;
    let column = super::rows::class_column(header);
    let classes: Vec<_> = rows
        .iter()
        .map(|(&i, l)| (points[i].clone(), class_of(l, column).flatten()))
        .collect();
    let counts = ClassCounts::from_classes(classes.iter().map(|(_, c)| *c));
    eprintln!(
        "{} is already complete ({} points{}): nothing to do",
        out.display(),
        rows.len(),
        of_shard(shard)
    );
    Some(Outcome {
        rows,
        classes,
        counts,
        computed: 0,
        classified: 0,
        resumed: 0,
        seconds: 0.0,
        already_complete: true,
    })
}

/// What a sweep stopped by a signal kept: `D of T points of this shard in PATH`
/// (`of this shard` only for a shard).
pub(super) fn kept(done: usize, total: usize, shard: Option<Shard>, partial: &Path) -> String {
    format!(
        "{done} of {total} points{} in {}",
        if shard.is_some() {
            " of this shard"
        } else {
            ""
        },
        partial.display()
    )
}
