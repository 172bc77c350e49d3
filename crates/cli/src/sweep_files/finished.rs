//! The rows of a finished sweep file (a final CSV, a shard's output), read and
//! checked: the header of a sweep file, every row with an index, the header's number
//! of fields and a class, every index once and a point of its sweep (and shard).
//! `merge` reports the first fault; `--resume` on a complete output takes any fault
//! as "not complete".

use std::collections::BTreeMap;
use std::path::Path;

use anyhow::{Context, Result, bail};
use cohesion_studies::sweep::Shard;

use super::rows::{HEADER, NONPLANAR_HEADER, canonical, class_column, class_of};

/// The header and the rows by index (in canonical form) of `text`, the contents of
/// the file `p` of a sweep of `count` points computed as `shard`.
pub(super) fn read_finished(
    p: &Path,
    text: &str,
    count: usize,
    shard: Option<Shard>,
) -> Result<(String, BTreeMap<usize, String>)> {
    let mut lines = text.lines();
    let header = lines.next().unwrap_or("").to_string();
    if header != HEADER && header != NONPLANAR_HEADER {
        bail!("{} is not a sweep file (wrong header)", p.display());
    }
    let (fields, column) = (header.split(',').count(), class_column(&header));
    let mut rows = BTreeMap::new();
    for (k, l) in lines.enumerate() {
        let at = || format!("{} line {}", p.display(), k + 2);
        let i: usize = l
            .split(',')
            .next()
            .unwrap_or("")
            .parse()
            .with_context(|| format!("{}: bad index", at()))?;
        if l.split(',').count() != fields {
            bail!("{}: wrong number of fields", at());
        }
        if class_of(l, column).is_none() {
            bail!("{}: no class", at());
        }
        if i >= count || shard.is_some_and(|s| !s.contains(i)) {
            let of = shard.map_or(String::new(), |s| format!(" in shard {}/{}", s.k, s.n));
            bail!(
                "{}: point {i} is not one of its sweep's {count} points{of}",
                at()
            );
        }
        if rows.insert(i, canonical(l)).is_some() {
            bail!("{}: point {i} appears twice", at());
        }
    }
    Ok((header, rows))
}
