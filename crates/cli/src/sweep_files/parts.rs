//! The parts given to `cohesion merge`, found on disk: a finished shard (its CSV and
//! sidecar), an interrupted one (no CSV, but `<part>.partial.json`: its shard and the
//! rows done so far), or nothing at all; and what is wrong with a set of them,
//! every problem in one line.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;

use anyhow::{Context, Result};
use cohesion_studies::sweep::{PointsDescription, Shard, SweepDescription};

use super::complete::shard_size;
use super::files::beside;
use super::finished::read_finished;
use super::partial::read_partial;
use super::rows::{HEADER, NONPLANAR_HEADER};

/// What identifies a sweep's file: the sweep and the shard (a sidecar, or the
/// description of a partial file).
#[derive(serde::Deserialize)]
pub(super) struct Identity {
    pub spec: SweepDescription,
    #[serde(default)]
    pub shard: Option<Shard>,
}

/// A part as found on disk.
pub(super) enum Found {
    /// A finished file: its header and rows by index.
    Done {
        id: Identity,
        header: String,
        rows: BTreeMap<usize, String>,
    },
    /// An interrupted run: its rows done so far.
    Incomplete { id: Identity, done: usize },
    /// Neither the file nor a partial run.
    Missing,
}

fn read_identity(path: &Path) -> Result<Identity> {
    let text =
        std::fs::read_to_string(path).with_context(|| format!("cannot read {}", path.display()))?;
    let id: Identity =
        serde_json::from_str(&text).with_context(|| format!("malformed {}", path.display()))?;
    checked(id, path)
}

/// `id` if its shard is one (1 ≤ K ≤ N).
fn checked(id: Identity, path: &Path) -> Result<Identity> {
    if let Some(s) = id.shard {
        s.validate()
            .map_err(|e| anyhow::anyhow!("malformed {}: {e}", path.display()))?;
    }
    Ok(id)
}

/// The header of the files of `spec`'s sweep.
pub(super) fn header_of(spec: &SweepDescription) -> &'static str {
    match spec.points {
        PointsDescription::NonPlanar(_) => NONPLANAR_HEADER,
        _ => HEADER,
    }
}

/// Part `p` as found on disk (a malformed file is an error).
pub(super) fn find(p: &Path) -> Result<Found> {
    if !p.exists() {
        let spec_path = beside(p, ".partial.json");
        if !spec_path.exists() {
            return Ok(Found::Missing);
        }
        let id = read_identity(&spec_path)?;
        let rows = read_partial(&beside(p, ".partial"), header_of(&id.spec));
        let mine = |i: usize| i < id.spec.count && id.shard.is_none_or(|s| s.contains(i));
        let done = rows.keys().filter(|&&i| mine(i)).count();
        return Ok(Found::Incomplete { id, done });
    }
    let side = beside(p, ".json");
    let text = std::fs::read_to_string(&side).with_context(|| {
        format!(
            "cannot read the sidecar {} of {}",
            side.display(),
            p.display()
        )
    })?;
    let id: Identity = serde_json::from_str(&text)
        .with_context(|| format!("malformed sidecar {}", side.display()))?;
    let id = checked(id, &side)?;
    let text =
        std::fs::read_to_string(p).with_context(|| format!("cannot read {}", p.display()))?;
    let (header, rows) = read_finished(p, &text, id.spec.count, id.shard)?;
    Ok(Found::Done { id, header, rows })
}

/// `3`, `3, 17`.
fn list(v: &[usize]) -> String {
    v.iter()
        .map(usize::to_string)
        .collect::<Vec<_>>()
        .join(", ")
}

/// What the parts lack: `None` if they cover every point of a sweep of `total`
/// and each was found. `done` are the finished parts' shards, `incomplete` the
/// interrupted ones (path, shard, rows done), `missing` the parts found nowhere.
pub(super) fn coverage(
    covered: &BTreeSet<usize>,
    total: usize,
    done: &[Option<Shard>],
    incomplete: &[(&Path, Option<Shard>, usize)],
    missing: &[&Path],
) -> Option<String> {
    if covered.len() == total && incomplete.is_empty() && missing.is_empty() {
        return None;
    }
    let shards: Vec<Option<Shard>> = done
        .iter()
        .copied()
        .chain(incomplete.iter().map(|i| i.1))
        .collect();
    let n = shards.first().copied().flatten().map(|s| s.n);
    let one_n = n.filter(|&n| shards.iter().all(|s| s.is_some_and(|s| s.n == n)));
    let mut items = Vec::new();
    let mut rerun = BTreeSet::new();
    if let Some(n) = one_n {
        let given: BTreeSet<usize> = shards.iter().flatten().map(|s| s.k).collect();
        let absent: Vec<usize> = (1..=n).filter(|k| !given.contains(k)).collect();
        if !absent.is_empty() {
            let word = if absent.len() == 1 { "shard" } else { "shards" };
            items.push(format!("{word} {} of {n} missing", list(&absent)));
        }
        rerun.extend(absent);
    }
    for &(p, shard, rows) in incomplete {
        let size = shard_size(total, shard);
        let what = match shard {
            Some(s) => format!("shard {}", s.k),
            None => p.display().to_string(),
        };
        items.push(format!(
            "{what} incomplete ({rows} of {size} points; resume it)"
        ));
        rerun.extend(shard.filter(|_| one_n.is_some()).map(|s| s.k));
    }
    items.extend(missing.iter().map(|p| format!("{} missing", p.display())));
    if one_n.is_none()
        && let Some(i) = (0..total).find(|i| !covered.contains(i))
    {
        items.push(format!("missing e.g. point {i}"));
    }
    let mut text = format!(
        "the parts cover {} of {total} points: {}",
        covered.len(),
        items.join(", ")
    );
    if !rerun.is_empty() {
        let ks: Vec<String> = rerun.iter().map(usize::to_string).collect();
        text += &format!(
            "; run them again (cohesion slurm ... --only {})",
            ks.join(",")
        );
    }
    Some(text)
}
