//! What the school benchmark tells its caller while it runs.

use super::rows::SchoolBenchRow;

/// What a benchmark tells its caller as it goes (the benchmarks take minutes).
pub trait BenchObserver {
    /// The measurements of group size `n` begin.
    fn size(&mut self, _n: usize) {}
    /// A row of the school benchmark is done.
    fn row(&mut self, _row: &SchoolBenchRow) {}
    /// The FMM's errors at degree `order` are measured.
    fn order(&mut self, _order: usize, _errors: &[f64]) {}
    /// The process's peak resident memory in KiB, if the caller can tell (a study
    /// reads no file).
    fn peak_memory_kib(&self) -> Option<u64> {
        None
    }
}

/// The observer that ignores everything.
impl BenchObserver for crate::progress::Silent {}
