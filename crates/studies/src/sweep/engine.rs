//! The sweep engine: a job over a list of points, in parallel, with a shard
//! selection, a skip list (resume), a budget, cancellation and a sink that sees
//! every result as it finishes.
//!
//! Every result is a pure function of its point (or, filled from a symmetry image,
//! of the point list: [`super::sweep_orbits`]), and the results are returned in
//! index order, so nothing depends on the number of threads. The sink is called from
//! the worker threads, once per point done (computed or filled), in no particular
//! order. The loop itself, and [`super::sweep`], are in `run.rs`.

use std::collections::BTreeSet;

use crate::error::{Result, StudyError, at_least};
use crate::progress::max_threads;

/// Part `k` of `n` (1 ≤ k ≤ n) of a sweep: the points whose index is k − 1 modulo n.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Shard {
    /// Which part, from 1.
    pub k: usize,
    /// Number of parts.
    pub n: usize,
}

impl Shard {
    /// Checks 1 ≤ k ≤ n.
    pub fn validate(&self) -> Result<()> {
        if self.n == 0 || self.k == 0 || self.k > self.n {
            return Err(StudyError::invalid(
                "shard",
                format!("{}/{}", self.k, self.n),
                "K/N with 1 ≤ K ≤ N",
            ));
        }
        Ok(())
    }

    /// Whether point `index` belongs to this part.
    pub fn contains(&self, index: usize) -> bool {
        index % self.n == self.k - 1
    }
}

/// How a sweep runs.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct SweepOptions {
    /// Worker threads (`None`: one per core).
    pub threads: Option<usize>,
    /// Compute only this part of the points.
    pub shard: Option<Shard>,
    /// Indices already done (by an interrupted run): not computed again.
    pub skip: BTreeSet<usize>,
    /// Compute at most this many points (the first in index order of those still to
    /// do); the others are left for a later call ([`SweepResult::remaining`]).
    pub limit: Option<usize>,
    /// Planar sweeps ([`super::sweep_planar`]): compute one point of each symmetry
    /// orbit of the point list and fill the others from it ([`super::symmetry`]);
    /// `false` computes every point. Default `true`.
    pub symmetry: bool,
}

impl Default for SweepOptions {
    fn default() -> Self {
        SweepOptions {
            threads: None,
            shard: None,
            skip: BTreeSet::new(),
            limit: None,
            symmetry: true,
        }
    }
}

impl SweepOptions {
    /// Checks the thread count and the shard.
    pub fn validate(&self) -> Result<()> {
        if let Some(n) = self.threads {
            at_least("threads", n, 1)?;
            if n > max_threads() {
                return Err(StudyError::invalid(
                    "threads",
                    n,
                    format!("at most {} (64 per core)", max_threads()),
                ));
            }
        }
        self.shard.as_ref().map_or(Ok(()), Shard::validate)
    }

    /// The indices of this shard among `count` points.
    pub fn selected(&self, count: usize) -> impl Iterator<Item = usize> + '_ {
        (0..count).filter(|&i| self.shard.is_none_or(|s| s.contains(i)))
    }
}

/// One computed point.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(bound(serialize = "P: serde::Serialize, R: serde::Serialize"))]
pub struct SweepItem<P, R> {
    /// Index of the point in the sweep.
    pub index: usize,
    /// The point.
    pub point: P,
    /// Its result (serialised as the result, or as `{"error": message}`).
    #[serde(serialize_with = "ok_or_error")]
    pub result: Result<R>,
}

fn ok_or_error<R: serde::Serialize, S: serde::Serializer>(
    r: &Result<R>,
    s: S,
) -> std::result::Result<S::Ok, S::Error> {
    use serde::ser::SerializeStruct;
    match r {
        Ok(v) => v.serialize(s),
        Err(e) => {
            let mut m = s.serialize_struct("Failure", 1)?;
            m.serialize_field("error", &e.to_string())?;
            m.end()
        }
    }
}

/// The results of a sweep call.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
#[serde(bound(serialize = "P: serde::Serialize, R: serde::Serialize"))]
pub struct SweepResult<P, R> {
    /// The points computed by this call, in index order.
    pub items: Vec<SweepItem<P, R>>,
    /// Points of the shard skipped as already done.
    pub skipped: usize,
    /// Points of the shard left undone by [`SweepOptions::limit`].
    pub remaining: usize,
    /// Points computed by this call (the others of `items` were filled from their
    /// symmetry images; representatives outside `items` are counted).
    pub computed: usize,
}

/// The indices to do of a sweep of `count` points (the shard, minus the skip list,
/// up to the limit), with the numbers skipped and left undone.
pub(super) fn todo(count: usize, options: &SweepOptions) -> Result<(Vec<usize>, usize, usize)> {
    options.validate()?;
    at_least("points", count, 1)?;
    let selected: Vec<usize> = options.selected(count).collect();
    let mut todo: Vec<usize> = selected
        .iter()
        .copied()
        .filter(|i| !options.skip.contains(i))
        .collect();
    let skipped = selected.len() - todo.len();
    let remaining = options.limit.map_or(0, |n| todo.len().saturating_sub(n));
    todo.truncate(todo.len() - remaining);
    Ok((todo, skipped, remaining))
}
