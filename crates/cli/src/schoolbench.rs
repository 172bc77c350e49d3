//! `cohesion bench school` and `cohesion bench fmm`: the studies
//! `cohesion_studies::school::bench::{bench_school, calibrate_fmm}` with progress on
//! stderr and the JSON document on stdout. `bench school` refuses `--max-swimmers`
//! above 10⁶ (its largest size) or beyond the memory budget
//! ([`crate::limits::budget`]) before measuring anything.

use anyhow::Result;
use cohesion_studies::school::bench::{BenchObserver, SchoolBenchRow, bench_school, calibrate_fmm};

/// Progress on stderr; the peak memory from /proc.
struct Stderr;

impl BenchObserver for Stderr {
    fn size(&mut self, n: usize) {
        eprintln!("bench school: N = {n}");
    }
    fn row(&mut self, row: &SchoolBenchRow) {
        if let Ok(s) = serde_json::to_string(row) {
            eprintln!("{s}");
        }
    }
    fn order(&mut self, order: usize, errors: &[f64]) {
        eprintln!("bench fmm: p = {order}: errors {errors:?}");
    }
    fn peak_memory_kib(&self) -> Option<u64> {
        crate::school::peak_memory_kib()
    }
}

/// `cohesion bench school`.
pub fn run(min_swimmers: usize, max_swimmers: usize, accuracy: f64) -> Result<()> {
    let budget = crate::limits::budget();
    let r = bench_school(min_swimmers, max_swimmers, accuracy, budget, &mut Stderr)
        .map_err(crate::flags::to_cli)?;
    crate::json::print_json(&r)
}

/// `cohesion bench fmm`: the calibration of the FMM's accuracy rule.
pub fn calibrate(theta: Option<f64>) -> Result<()> {
    let r = calibrate_fmm(theta, &mut Stderr)?;
    crate::json::print_json(&r)
}
