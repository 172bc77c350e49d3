//! The members found in the directories given to `cohesion ensemble-merge`: the
//! finished ones (a `summary.json`), the started ones (a member directory without
//! it), and what is wrong with the set, every problem in one line: a directory
//! given twice, a member finished in two directories, the members missing (as
//! ranges, `3-7, 12`) and unfinished, and with `--shards N` the shards to run again
//! (as `cohesion slurm … --only` takes them)
//! (member i is in shard (i mod N) + 1).

use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;

use anyhow::{Context, Result};

use super::layout::member_dir;
use crate::school::SummaryFile;

/// The members found in the directories.
#[derive(Default)]
pub(super) struct Found {
    /// The finished members' summaries, by index.
    pub done: BTreeMap<usize, SummaryFile>,
    /// The directory each finished member was found in.
    from: BTreeMap<usize, PathBuf>,
    /// Members started but not finished in any directory.
    pub started: BTreeSet<usize>,
    /// A directory given twice, a member finished in two.
    pub conflicts: Vec<String>,
}

impl Found {
    /// Adds the members `0..count` of directory `d` (a directory already added, by
    /// any spelling, is a conflict).
    pub fn add(&mut self, d: &PathBuf, count: usize, seen: &mut Vec<PathBuf>) -> Result<()> {
        let key = std::fs::canonicalize(d).unwrap_or_else(|_| d.clone());
        if seen.contains(&key) {
            self.conflicts
                .push(format!("{} is given twice", d.display()));
            return Ok(());
        }
        seen.push(key);
        for i in 0..count {
            let dir = member_dir(d, i);
            let sp = dir.join("summary.json");
            let Ok(text) = std::fs::read_to_string(&sp) else {
                if dir.is_dir() {
                    self.started.insert(i);
                }
                continue;
            };
            let v: SummaryFile = serde_json::from_str(&text)
                .with_context(|| format!("malformed {}", sp.display()))?;
            if let Some(first) = self.from.get(&i) {
                self.conflicts.push(format!(
                    "member {i} is finished in both {} and {}",
                    first.display(),
                    d.display()
                ));
                continue;
            }
            self.from.insert(i, d.clone());
            self.done.insert(i, v);
        }
        Ok(())
    }

    /// What is wrong with the set for an ensemble of `count` members (`shards`: the
    /// shard count the members were run with), if anything.
    pub fn problems(&self, count: usize, shards: Option<usize>) -> Option<String> {
        let started: Vec<usize> = self
            .started
            .iter()
            .copied()
            .filter(|i| !self.done.contains_key(i))
            .collect();
        let missing: Vec<usize> = (0..count)
            .filter(|i| !self.done.contains_key(i) && !started.contains(i))
            .collect();
        let mut all = self.conflicts.clone();
        if !missing.is_empty() || !started.is_empty() {
            all.push(lacking(self.done.len(), count, &missing, &started, shards));
        }
        match (self.conflicts.is_empty(), all.is_empty()) {
            (_, true) => None,
            (true, false) => Some(all.join("; ")),
            (false, false) => Some(format!("cannot merge: {}", all.join("; "))),
        }
    }
}

/// `D of T members are finished: members 3-7, 12 missing, member 8 started but not
/// finished (...); shards 1, 3 of 4: run them again (cohesion slurm ... --only 1,3)`.
fn lacking(
    done: usize,
    count: usize,
    missing: &[usize],
    started: &[usize],
    shards: Option<usize>,
) -> String {
    let word = |v: &[usize]| if v.len() == 1 { "member" } else { "members" };
    let mut items = Vec::new();
    if !missing.is_empty() {
        items.push(format!("{} {} missing", word(missing), ranges(missing)));
    }
    if !started.is_empty() {
        items.push(format!(
            "{} {} started but not finished (a rerun of their shard resumes them)",
            word(started),
            ranges(started)
        ));
    }
    let rerun = match shards {
        Some(n) => {
            let ks: BTreeSet<usize> = missing.iter().chain(started).map(|i| i % n + 1).collect();
            let ks: Vec<usize> = ks.into_iter().collect();
            let word = if ks.len() == 1 { "shard" } else { "shards" };
            let only = cohesion_slurm::ranges(ks.iter().copied());
            format!(
                "{word} {} of {n}: run them again (cohesion slurm ... --only {only})",
                ranges(&ks)
            )
        }
        None => "run their shards again (--shards N names them)".to_string(),
    };
    format!(
        "{done} of {count} members are finished: {}; {rerun}",
        items.join(", ")
    )
}

/// Member numbers as ranges, `3-7, 12`.
fn ranges(v: &[usize]) -> String {
    cohesion_slurm::ranges(v.iter().copied()).replace(',', ", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ranges_are_compact() {
        assert_eq!(ranges(&[3, 4, 5, 6, 7, 12]), "3-7, 12");
        assert_eq!(ranges(&[1, 3, 4]), "1, 3-4");
        assert_eq!(ranges(&[]), "");
    }
}
