//! The rows of a school run's files (`metrics.csv`, `collisions.csv`), the progress
//! bar and `summary.json`.

use cohesion_studies::school::{Collision, MetricsRow, SchoolSummary};

use crate::num::N;

pub(super) const HEADER: &str =
    "t,alive,subgroups,largest,diverged_fraction,polarisation,milling,sizes";
/// The header of `collisions.csv`.
pub(super) const COLLISIONS_HEADER: &str = "t,swimmer_a,swimmer_b,what,distance";

/// `summary.json`: the study's summary and the process's peak memory.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct SummaryFile {
    /// The run's summary.
    #[serde(flatten)]
    pub summary: SchoolSummary,
    /// Peak resident memory of the process, KiB (Linux).
    pub peak_memory_kib: Option<u64>,
}

/// The process's peak resident memory (`VmHWM` of /proc/self/status, Linux), KiB.
pub fn peak_memory_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()
}

/// A row of `metrics.csv`.
pub(super) fn metrics_row(r: &MetricsRow) -> String {
    let sizes: Vec<String> = r.sizes.iter().map(|s| s.to_string()).collect();
    format!(
        "{},{},{},{},{},{},{},{}",
        N(r.t),
        r.alive,
        r.subgroups,
        r.largest,
        N(r.diverged_fraction),
        N(r.polarisation),
        N(r.milling),
        sizes.join(" ")
    )
}

/// A row of `collisions.csv`.
pub(super) fn collision_row(c: &Collision) -> String {
    format!(
        "{},{},{},{},{}",
        N(c.t),
        c.swimmers[0],
        c.swimmers[1],
        c.contact,
        N(c.distance)
    )
}
