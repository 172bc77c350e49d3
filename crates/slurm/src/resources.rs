//! What each task asks of the scheduler: partition, time limit, CPUs and memory,
//! written as `#SBATCH` lines, each checked against Slurm's syntax before any file is
//! written (a typo would otherwise be found only by `sbatch`, or at run time).
//!
//! Time limits take Slurm's forms: `M`, `M:S`, `H:M:S`, `D-H`, `D-H:M` and `D-H:M:S`;
//! memory is a whole number with an optional unit `K`, `M`, `G` or `T` (Slurm's
//! default unit is megabytes). The tasks are told to stop and requeue themselves
//! `checkpoint_before` seconds before their limit (default [`SIGNAL_SECONDS`]): a
//! margin longer than one unit of work takes to finish (a configuration, a school
//! chunk), since a run stops between units; the limit must be at least twice the
//! margin and at least [`MIN_SECONDS`].

use serde::{Deserialize, Serialize};

use crate::error::{Result, SlurmError};

/// The default seconds before its time limit at which a task is sent SIGUSR1 to
/// checkpoint and requeue itself (`#SBATCH --signal=B:USR1@120`).
pub const SIGNAL_SECONDS: u64 = 120;
/// The shortest margin accepted: Slurm sends the signal up to a minute early or late.
pub const MIN_SIGNAL_SECONDS: u64 = 60;
/// The shortest time limit accepted, seconds.
pub const MIN_SECONDS: u64 = 300;
/// The most CPUs per task accepted.
pub const MAX_CPUS: usize = 4096;

/// The resources of each task of the array (and of the merge job).
#[derive(Clone, Debug, PartialEq, Eq, Serialize, Deserialize)]
pub struct Resources {
    /// `--partition` (a name or a comma-separated list); `None`: the site's default.
    pub partition: Option<String>,
    /// `--time`; `None`: the partition's default limit.
    pub time: Option<String>,
    /// `--cpus-per-task` (also the task's thread count).
    pub cpus_per_task: usize,
    /// `--mem` per node; `None`: the site's default.
    pub mem: Option<String>,
    /// Seconds before the time limit at which a task checkpoints and requeues itself.
    pub checkpoint_before: u64,
}

impl Default for Resources {
    fn default() -> Self {
        Resources {
            partition: None,
            time: None,
            cpus_per_task: 1,
            mem: None,
            checkpoint_before: SIGNAL_SECONDS,
        }
    }
}

impl Resources {
    /// Checks every field.
    pub fn validate(&self) -> Result<()> {
        if let Some(p) = &self.partition {
            let ok = |s: &str| {
                !s.is_empty()
                    && s.chars()
                        .all(|c| c.is_ascii_alphanumeric() || "_.-".contains(c))
            };
            if !p.split(',').all(ok) {
                return Err(SlurmError::invalid(
                    "partition",
                    p,
                    "a partition name (letters, digits, _ . -) or a comma-separated list",
                ));
            }
        }
        if let Some(t) = &self.time {
            let seconds = time_seconds(t).ok_or_else(|| {
                SlurmError::invalid(
                    "time",
                    t,
                    "a Slurm time limit: M, M:S, H:M:S, D-H, D-H:M or D-H:M:S",
                )
            })?;
            let least = MIN_SECONDS.max(2 * self.checkpoint_before);
            if seconds < least {
                return Err(SlurmError::invalid(
                    "time",
                    t,
                    format!(
                        "at least {least} s (twice the {} s before the limit at which each task checkpoints, and 5 minutes)",
                        self.checkpoint_before
                    ),
                ));
            }
        }
        if self.checkpoint_before < MIN_SIGNAL_SECONDS || self.checkpoint_before > 65_535 {
            return Err(SlurmError::invalid(
                "checkpoint_before",
                self.checkpoint_before,
                format!("between {MIN_SIGNAL_SECONDS} and 65535 seconds (Slurm's --signal)"),
            ));
        }
        if self.cpus_per_task == 0 || self.cpus_per_task > MAX_CPUS {
            return Err(SlurmError::invalid(
                "cpus_per_task",
                self.cpus_per_task,
                format!("between 1 and {MAX_CPUS}"),
            ));
        }
        if let Some(m) = &self.mem {
            let digits = m.trim_end_matches(['K', 'M', 'G', 'T', 'k', 'm', 'g', 't']);
            let ok = !digits.is_empty()
                && m.len() - digits.len() <= 1
                && digits.bytes().all(|b| b.is_ascii_digit())
                && digits.parse::<u64>().is_ok_and(|v| v > 0);
            if !ok {
                return Err(SlurmError::invalid(
                    "mem",
                    m,
                    "a positive whole number with an optional unit K, M, G or T (e.g. 4G)",
                ));
            }
        }
        Ok(())
    }

    /// The `#SBATCH` lines of these resources.
    pub fn directives(&self) -> Vec<String> {
        let mut lines = Vec::new();
        if let Some(p) = &self.partition {
            lines.push(format!("#SBATCH --partition={p}"));
        }
        if let Some(t) = &self.time {
            lines.push(format!("#SBATCH --time={t}"));
        }
        lines.push(format!("#SBATCH --cpus-per-task={}", self.cpus_per_task));
        if let Some(m) = &self.mem {
            lines.push(format!("#SBATCH --mem={m}"));
        }
        lines
    }
}

/// The seconds of a Slurm time limit, if `t` is one.
pub fn time_seconds(t: &str) -> Option<u64> {
    let number = |s: &str| -> Option<u64> {
        (!s.is_empty() && s.len() <= 9 && s.bytes().all(|b| b.is_ascii_digit()))
            .then(|| s.parse().ok())
            .flatten()
    };
    let (days, rest) = match t.split_once('-') {
        Some((d, rest)) => (Some(number(d)?), rest),
        None => (None, t),
    };
    let parts: Vec<u64> = rest.split(':').map(number).collect::<Option<_>>()?;
    let below60 = |v: &[u64]| v.iter().all(|&x| x < 60);
    let seconds = match (days, parts.as_slice()) {
        (None, [m]) => m * 60,
        (None, [m, s]) if below60(&[*s]) => m * 60 + s,
        (None, [h, m, s]) if below60(&[*m, *s]) => h * 3600 + m * 60 + s,
        (Some(d), [h]) if *h < 24 => d * 86_400 + h * 3600,
        (Some(d), [h, m]) if *h < 24 && below60(&[*m]) => d * 86_400 + h * 3600 + m * 60,
        (Some(d), [h, m, s]) if *h < 24 && below60(&[*m, *s]) => d * 86_400 + h * 3600 + m * 60 + s,
        _ => return None,
    };
    Some(seconds)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn slurm_time_forms() {
        // Slurm's sbatch(1) forms, converted by hand.
        assert_eq!(time_seconds("90"), Some(5400));
        assert_eq!(time_seconds("10:30"), Some(630));
        assert_eq!(time_seconds("02:00:00"), Some(7200));
        assert_eq!(time_seconds("1-12"), Some(129_600));
        assert_eq!(time_seconds("1-00:30"), Some(88_200));
        assert_eq!(time_seconds("2-01:02:03"), Some(176_523));
        for bad in ["", "1:60", "1:2:3:4", "x", "1-24", "-5", "1:-5", "1:2:61"] {
            assert_eq!(time_seconds(bad), None, "{bad}");
        }
    }

    #[test]
    fn resources_are_checked() {
        let ok = Resources {
            partition: Some("short,long".into()),
            time: Some("01:00:00".into()),
            cpus_per_task: 4,
            mem: Some("4G".into()),
            checkpoint_before: 600,
        };
        assert_eq!(ok.validate(), Ok(()));
        let bad = |r: Resources, option: &str| match r.validate() {
            Err(SlurmError::Invalid { option: o, .. }) => assert_eq!(o, option),
            other => panic!("{option}: {other:?}"),
        };
        bad(
            Resources {
                time: Some("00:04:59".into()),
                checkpoint_before: 60,
                ..ok.clone()
            },
            "time",
        );
        // Twice the margin: 1200 s.
        bad(
            Resources {
                time: Some("00:19:59".into()),
                ..ok.clone()
            },
            "time",
        );
        bad(
            Resources {
                checkpoint_before: 59,
                ..ok.clone()
            },
            "checkpoint_before",
        );
        bad(
            Resources {
                mem: Some("4GB".into()),
                ..ok.clone()
            },
            "mem",
        );
        bad(
            Resources {
                mem: Some("0".into()),
                ..ok.clone()
            },
            "mem",
        );
        bad(
            Resources {
                cpus_per_task: 0,
                ..ok.clone()
            },
            "cpus_per_task",
        );
        bad(
            Resources {
                partition: Some("a b".into()),
                ..ok.clone()
            },
            "partition",
        );
        assert_eq!(
            ok.directives(),
            [
                "#SBATCH --partition=short,long",
                "#SBATCH --time=01:00:00",
                "#SBATCH --cpus-per-task=4",
                "#SBATCH --mem=4G"
            ]
        );
    }
}
