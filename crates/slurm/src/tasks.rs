//! Task numbers. Array task K (Slurm's `SLURM_ARRAY_TASK_ID`, 1-based here:
//! `--array=1-N`) computes shard K of N (`--shard K/N`); `--only` lists the tasks
//! to run again, as `3,17` or ranges `20-25`, written back compactly in the same
//! syntax for `sbatch --array`.

use std::collections::BTreeSet;

use crate::error::{Result, SlurmError};

/// The largest array accepted: Slurm's own ceiling for `MaxArraySize` is 4 000 001;
/// sites set much less (the default is 1001: task ids up to 1000).
pub const MAX_TASKS: usize = 4_000_000;
/// Above this many tasks the CLI reminds the user of the site's `MaxArraySize`.
pub const DEFAULT_MAX_ARRAY: usize = 1000;

/// A set of task numbers within 1..=n.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct TaskSet {
    tasks: BTreeSet<usize>,
}

impl TaskSet {
    /// Every task of an array of `n`.
    pub fn all(n: usize) -> TaskSet {
        TaskSet {
            tasks: (1..=n).collect(),
        }
    }

    /// Parses `3,17,20-25` against an array of `n` tasks: every number within
    /// 1..=n, ranges increasing, none twice.
    pub fn parse(text: &str, n: usize) -> Result<TaskSet> {
        let bad = |why: String| SlurmError::invalid("only", text, why);
        let number = |s: &str| -> Result<usize> {
            let k: usize = s.trim().parse().map_err(|_| {
                bad(format!(
                    "task numbers or ranges A-B, comma-separated ({s:?} is not a number)"
                ))
            })?;
            if k == 0 || k > n {
                return Err(bad(format!("tasks between 1 and {n} ({k} is not)")));
            }
            Ok(k)
        };
        let mut tasks = BTreeSet::new();
        for item in text.split(',') {
            let (a, b) = match item.split_once('-') {
                Some((a, b)) => (number(a)?, number(b)?),
                None => {
                    let k = number(item)?;
                    (k, k)
                }
            };
            if a > b {
                return Err(bad(format!("increasing ranges ({item:?} is not)")));
            }
            for k in a..=b {
                if !tasks.insert(k) {
                    return Err(bad(format!("each task once ({k} is listed twice)")));
                }
            }
        }
        Ok(TaskSet { tasks })
    }

    /// The tasks, in increasing order.
    pub fn iter(&self) -> impl Iterator<Item = usize> + '_ {
        self.tasks.iter().copied()
    }

    /// How many.
    pub fn len(&self) -> usize {
        self.tasks.len()
    }

    /// Whether there is none (never, for a parsed set).
    pub fn is_empty(&self) -> bool {
        self.tasks.is_empty()
    }

    /// The set as `sbatch --array` takes it: runs of consecutive tasks as ranges.
    pub fn array_spec(&self) -> String {
        ranges(self.iter())
    }
}

/// Increasing numbers written compactly: runs of consecutive numbers as ranges
/// `A-B`, comma-separated (`1,3-5,9`), as `sbatch --array` and `--only` take them.
pub fn ranges(numbers: impl IntoIterator<Item = usize>) -> String {
    let mut runs: Vec<(usize, usize)> = Vec::new();
    for k in numbers {
        match runs.last_mut() {
            Some((_, end)) if *end + 1 == k => *end = k,
            _ => runs.push((k, k)),
        }
    }
    runs.iter()
        .map(|&(a, b)| {
            if a == b {
                a.to_string()
            } else {
                format!("{a}-{b}")
            }
        })
        .collect::<Vec<_>>()
        .join(",")
}

/// Checks a task count: at least 1, at most [`MAX_TASKS`] and at most the `work`
/// (configurations, members) that the tasks share, so that no task is empty.
pub fn check_tasks(tasks: usize, work: usize, unit: &str) -> Result<()> {
    if tasks == 0 || tasks > MAX_TASKS {
        return Err(SlurmError::invalid(
            "tasks",
            tasks,
            format!("between 1 and {MAX_TASKS}"),
        ));
    }
    if tasks > work {
        return Err(SlurmError::TooManyTasks {
            tasks,
            work,
            unit: unit.to_string(),
        });
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn lists_and_ranges() {
        let s = TaskSet::parse("17,3,20-25,4", 64).unwrap();
        assert_eq!(
            s.iter().collect::<Vec<_>>(),
            [3, 4, 17, 20, 21, 22, 23, 24, 25]
        );
        assert_eq!(s.array_spec(), "3-4,17,20-25");
        assert_eq!(TaskSet::all(4).array_spec(), "1-4");
        for bad in ["0", "65", "3,3", "5-4", "", "a", "2-3,3", "1--2"] {
            assert!(TaskSet::parse(bad, 64).is_err(), "{bad}");
        }
    }

    #[test]
    fn task_counts() {
        assert!(check_tasks(4, 4, "points").is_ok());
        assert_eq!(
            check_tasks(5, 4, "points").unwrap_err().to_string(),
            "tasks = 5 is more than the 4 points to share: at most 4 tasks"
        );
        assert!(check_tasks(0, 4, "points").is_err());
    }
}
