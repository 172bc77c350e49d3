//! The partial files of a running sweep: `<out>.partial` (finished rows, appended
//! and flushed one by one) and `<out>.partial.json` (the sweep's description and
//! shard, which a resumed run must match).

use std::collections::BTreeMap;
use std::io::Write as _;
use std::path::Path;
use std::sync::Mutex;

use cohesion_studies::StudyError;
use cohesion_studies::sweep::{Shard, Sink, SweepDescription};

use super::rows::{canonical, class_column, class_of};

/// The contents of `<out>.partial.json`.
#[derive(serde::Serialize)]
pub(super) struct PartialSpec<'a> {
    pub spec: &'a SweepDescription,
    pub shard: Option<Shard>,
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
        writeln!(w, "{line}")
            .and_then(|_| w.flush())
            .map_err(|e| StudyError::Sink(format!("cannot write {}: {e}", self.path.display())))
    }
}
