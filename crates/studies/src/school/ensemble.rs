//! Ensembles of school runs: the members (group sizes × seeds, in index order), the
//! shard a member belongs to, the arrangement of each member, its result row and the
//! statistics over the members (mean, sample standard deviation, minimum, maximum).
//!
//! A front end runs the members where it likes (the CLI: one directory each, resumable,
//! sharded over machines with `--shard K/N`: member i belongs to shard K iff
//! i ≡ K − 1 (mod N)) and joins their [`SchoolSummary`]s with [`MemberRow::new`] and
//! [`statistics`].

use std::collections::BTreeMap;

use super::arrangement::{Arrangement, initial_group};
use super::options::SchoolOptions;
use super::run::run_school;
use super::state::{SchoolSink, SchoolSummary, Start};
use crate::error::{Result, StudyError};
use crate::progress::Progress;

/// One member of an ensemble.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct Member {
    /// Index (from 0, the order sizes × seeds).
    pub index: usize,
    /// Group size.
    pub n: usize,
    /// Seed.
    pub seed: u64,
}

/// The members of `sizes` × `seeds`, in index order (every seed of the first size
/// first).
pub fn members(sizes: &[usize], seeds: &[u64]) -> Vec<Member> {
    sizes
        .iter()
        .flat_map(|&n| seeds.iter().map(move |&seed| (n, seed)))
        .enumerate()
        .map(|(index, (n, seed))| Member { index, n, seed })
        .collect()
}

/// Whether member `index` belongs to shard `k` of `count` (k from 1): index ≡ k − 1
/// (mod count). `None`: every member.
pub fn in_shard(index: usize, shard: Option<(usize, usize)>) -> bool {
    shard.is_none_or(|(k, count)| index % count == k - 1)
}

impl Member {
    /// The arrangement of this member: `base` with the member's size (ring, sphere)
    /// and seed (sphere).
    pub fn arrangement(&self, base: &Arrangement) -> Arrangement {
        let mut a = base.clone();
        match &mut a {
            Arrangement::Sphere { n, seed, .. } => (*n, *seed) = (self.n, self.seed),
            Arrangement::Ring { n, .. } => *n = self.n,
            _ => {}
        }
        a
    }
}

/// The result row of a member: its final group metrics.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MemberRow {
    /// Index.
    pub member: usize,
    /// Group size.
    pub n: usize,
    /// Seed.
    pub seed: u64,
    /// Swimmers left.
    pub alive: usize,
    /// The time reached.
    pub t_final: f64,
    /// Whether a collision stopped the run.
    pub stopped: bool,
    /// Number of subgroups.
    pub subgroups: usize,
    /// Size of the largest.
    pub largest: usize,
    /// 1 − largest/N.
    pub diverged_fraction: f64,
    /// |Σ n| / N.
    pub polarisation: f64,
    /// |Σ r̂ × n| / N.
    pub milling: f64,
}

impl MemberRow {
    /// The row of `member` from the summary of its run.
    pub fn new(member: &Member, s: &SchoolSummary) -> Self {
        MemberRow {
            member: member.index,
            n: member.n,
            seed: member.seed,
            alive: s.alive,
            t_final: s.t_final,
            stopped: s.stopped.is_some(),
            subgroups: s.last.subgroups.len(),
            largest: s.last.subgroups.first().copied().unwrap_or(0),
            diverged_fraction: s.last.diverged_fraction,
            polarisation: s.last.polarisation,
            milling: s.last.milling,
        }
    }

    /// The numeric columns that have statistics, by name.
    pub fn values(&self) -> [(&'static str, f64); 7] {
        [
            ("alive", self.alive as f64),
            ("t_final", self.t_final),
            ("subgroups", self.subgroups as f64),
            ("largest", self.largest as f64),
            ("diverged_fraction", self.diverged_fraction),
            ("polarisation", self.polarisation),
            ("milling", self.milling),
        ]
    }
}

/// Statistics of one column over the members.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Statistics {
    /// Mean.
    pub mean: f64,
    /// Sample standard deviation (n − 1 in the denominator; 0 for one member).
    pub std: f64,
    /// Minimum.
    pub min: f64,
    /// Maximum.
    pub max: f64,
}

impl Statistics {
    /// The statistics of `v` (non-empty).
    pub fn of(v: &[f64]) -> Self {
        let n = v.len() as f64;
        let mean = v.iter().sum::<f64>() / n;
        let var = v.iter().map(|x| (x - mean).powi(2)).sum::<f64>() / (n - 1.0).max(1.0);
        Statistics {
            mean,
            std: var.sqrt(),
            min: v.iter().copied().fold(f64::INFINITY, f64::min),
            max: v.iter().copied().fold(f64::NEG_INFINITY, f64::max),
        }
    }
}

/// The statistics of every numeric column over `rows` (by column name, sorted).
pub fn statistics(rows: &[MemberRow]) -> Result<BTreeMap<String, Statistics>> {
    if rows.is_empty() {
        return Err(StudyError::invalid("members", 0, "at least 1"));
    }
    let mut cols: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    for r in rows {
        for (k, v) in r.values() {
            cols.entry(k.to_string()).or_default().push(v);
        }
    }
    Ok(cols
        .into_iter()
        .map(|(k, v)| (k, Statistics::of(&v)))
        .collect())
}

/// Runs member `m` of an ensemble from the start: the arrangement `base` with the
/// member's size and seed, the school `options`, the time series to `sink`.
pub fn run_member(
    m: &Member,
    base: &Arrangement,
    options: &SchoolOptions,
    sink: &mut dyn SchoolSink,
    progress: &dyn Progress,
) -> Result<MemberRow> {
    let x = initial_group(options.model, &m.arrangement(base))?;
    let run = run_school(Start::Fresh(x), options, sink, progress)?;
    Ok(MemberRow::new(m, &run.summary))
}
