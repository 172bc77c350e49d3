//! `cohesion merge`: joins the outputs of sharded sweeps into the file a single run
//! gives, checked: one sweep, no file given twice, no shard twice, no point in two
//! parts, none missing. Every problem of the set is told in one line: the parts
//! missing, the shards interrupted (with their rows done) and, for shards of one
//! N, the shard numbers to run again ([`super::parts`]).

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use anyhow::{Result, bail};
use cohesion_studies::sweep::{ClassCounts, Shard, SweepDescription};

use super::files::write_final;
use super::parts::{Found, coverage, find, header_of};
use super::rows::{class_column, class_of};

/// A merged sweep file.
#[derive(Clone, Debug)]
pub struct Merged {
    /// The sweep.
    pub spec: SweepDescription,
    /// Class counts of all its points.
    pub counts: ClassCounts,
}

/// The parts of `parts` as found, each file once (a file given twice, by any
/// spelling, is a conflict).
fn find_all<'a>(
    parts: &'a [PathBuf],
    conflicts: &mut Vec<String>,
) -> Result<Vec<(&'a Path, Found)>> {
    let mut seen = Vec::new();
    let mut found = Vec::new();
    for p in parts {
        let key = std::fs::canonicalize(p).unwrap_or_else(|_| p.clone());
        if seen.contains(&key) {
            conflicts.push(format!("{} is given twice", p.display()));
            continue;
        }
        seen.push(key);
        found.push((p.as_path(), find(p)?));
    }
    Ok(found)
}

/// The sweep of the parts (the first finished one's, else the first interrupted
/// one's) and its header; every part must belong to it.
fn sweep_of(found: &[(&Path, Found)]) -> Result<(SweepDescription, String)> {
    let first = found.iter().find_map(|(p, f)| match f {
        Found::Done { id, header, .. } => Some((*p, id.spec.clone(), header.clone())),
        _ => None,
    });
    let first = first.or_else(|| {
        found.iter().find_map(|(p, f)| match f {
            Found::Incomplete { id, .. } => {
                Some((*p, id.spec.clone(), header_of(&id.spec).to_string()))
            }
            _ => None,
        })
    });
    let Some((first, spec, header)) = first else {
        let names: Vec<String> = found.iter().map(|(p, _)| p.display().to_string()).collect();
        bail!(
            "none of the parts exists (nor an interrupted run of it): {} missing",
            names.join(", ")
        );
    };
    for (p, f) in found {
        let (id, h) = match f {
            Found::Done { id, header, .. } => (id, header.as_str()),
            Found::Incomplete { id, .. } => (id, header_of(&id.spec)),
            Found::Missing => continue,
        };
        if id.spec != spec {
            bail!(
                "{} belongs to a different sweep than {}",
                p.display(),
                first.display()
            );
        }
        if h != header {
            bail!("{} is not a sweep file (wrong header)", p.display());
        }
    }
    Ok((spec, header))
}

/// The shard of a found part.
fn shard_of(f: &Found) -> Option<Shard> {
    match f {
        Found::Done { id, .. } | Found::Incomplete { id, .. } => id.shard,
        Found::Missing => None,
    }
}

/// The rows of the finished parts, with a conflict for two parts of one shard and
/// for a point in two parts (the first such point of each pair of files).
fn join(found: &[(&Path, Found)], conflicts: &mut Vec<String>) -> BTreeMap<usize, String> {
    let mut by_shard: BTreeMap<(usize, usize), usize> = BTreeMap::new();
    let mut twins = BTreeSet::new();
    for (j, (p, f)) in found.iter().enumerate() {
        let Some(s) = shard_of(f) else { continue };
        if let Some(&o) = by_shard.get(&(s.k, s.n)) {
            let other = found[o].0.display();
            conflicts.push(format!(
                "{other} and {} are both shard {}/{}",
                p.display(),
                s.k,
                s.n
            ));
            twins.insert((o, j));
        } else {
            by_shard.insert((s.k, s.n), j);
        }
    }
    let (mut rows, mut owner) = (BTreeMap::new(), BTreeMap::new());
    let mut told = BTreeSet::new();
    for (j, (p, f)) in found.iter().enumerate() {
        let Found::Done { rows: part, .. } = f else {
            continue;
        };
        for (&i, row) in part {
            match owner.get(&i) {
                Some(&o) if !twins.contains(&(o, j)) && told.insert((o, j)) => {
                    let other = found[o].0.display();
                    conflicts.push(format!("point {i} is in both {other} and {}", p.display()));
                }
                Some(_) => {}
                None => {
                    owner.insert(i, j);
                    rows.insert(i, row.clone());
                }
            }
        }
    }
    rows
}

/// Joins shard outputs `parts` into `out` (and its sidecar). `out` must be a
/// regular file's name (not `-`, a stream or a device); if writing fails, the files
/// created are removed.
pub fn merge(parts: &[PathBuf], out: &Path) -> Result<Merged> {
    let why = "a merge writes its sidecar beside its output";
    crate::files::regular_file("--out", out, why)?;
    if parts.is_empty() {
        bail!("merge needs at least one part");
    }
    let mut conflicts = Vec::new();
    let found = find_all(parts, &mut conflicts)?;
    let (spec, header) = sweep_of(&found)?;
    let rows = join(&found, &mut conflicts);
    let mut done = Vec::new();
    let mut incomplete = Vec::new();
    let mut missing = Vec::new();
    for (p, f) in &found {
        match f {
            Found::Done { id, .. } => done.push(id.shard),
            Found::Incomplete { id, done } => incomplete.push((*p, id.shard, *done)),
            Found::Missing => missing.push(*p),
        }
    }
    let covered: BTreeSet<usize> = rows.keys().copied().filter(|&i| i < spec.count).collect();
    let lacking = coverage(&covered, spec.count, &done, &incomplete, &missing);
    if !conflicts.is_empty() {
        let mut all = conflicts;
        all.extend(lacking);
        bail!("cannot merge: {}", all.join("; "));
    }
    if let Some(lacking) = lacking {
        bail!("{lacking}");
    }
    let column = class_column(&header);
    let counts = ClassCounts::from_classes(rows.values().map(|l| class_of(l, column).flatten()));
    crate::files::transaction(|| write_final(out, &header, &spec, &rows, &counts, None))?;
    Ok(Merged { spec, counts })
}
