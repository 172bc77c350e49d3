//! The size of a school run, known from its options before any work: the swimmers of
//! the arrangement (counted in `u128`, so `--rows 10000000` or `--n 10¹¹` is refused,
//! never allocated), the memory they need and the rows and snapshots the run writes.
//!
//! Rules:
//! - swimmers: a triangle of r rows has r(r + 1)/2, a diamond of widest row w has w²,
//!   an octahedron of L layers (2L + 1)(2L² + 2L + 3)/3, a ring or a sphere `n`;
//! - memory: swimmers × [`bytes_per_swimmer`] (the state, the four RK4 stages or the
//!   DOP853 stages, the metrics, the snapshot text; the FMM and the tree add their
//!   cells), checked against the caller's [`Budget`];
//! - rows: ⌈t_end / metrics_dt⌉ + 1 metric rows, at most [`MAX_METRICS_ROWS`];
//! - snapshots: ⌈t_end / snapshot_dt⌉ + 2 files, at most [`MAX_SNAPSHOTS`], with
//!   `snapshot_dt` at least [`MIN_SNAPSHOT_DT`] (the names carry the time to 10⁻³);
//! - bytes written: about [`METRICS_ROW_BYTES`] a row and [`SNAPSHOT_BYTES`] a swimmer
//!   a snapshot ([`SchoolSize::bytes`]), for the caller to set against its disk.

use cohesion_model::ModelKind;

use super::arrangement::Arrangement;
use super::options::{SchoolOptions, Summation};
use crate::budget::Budget;
use crate::error::{Result, StudyError};

/// The most rows of the metrics time series a run may write.
pub const MAX_METRICS_ROWS: u128 = 1_000_000;
/// The most snapshot files a run may write.
pub const MAX_SNAPSHOTS: u128 = 100_000;
pub use super::options::MIN_SNAPSHOT_DT;
/// Bytes of a metrics row, about (the subgroup sizes add to it).
pub const METRICS_ROW_BYTES: u128 = 100;
/// Bytes of one swimmer in a snapshot, about.
pub const SNAPSHOT_BYTES: u128 = 140;

/// The size of a school run.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub struct SchoolSize {
    /// Swimmers at the start.
    pub swimmers: u128,
    /// Metric rows written (at most).
    pub metrics_rows: u128,
    /// Snapshot files written (at most).
    pub snapshots: u128,
    /// Bytes the memory estimate asks for.
    pub memory: u128,
}

impl SchoolSize {
    /// Bytes written to the run's files, about.
    pub fn bytes(&self) -> u128 {
        let snap = self.snapshots.saturating_mul(self.swimmers);
        self.metrics_rows
            .saturating_mul(METRICS_ROW_BYTES)
            .saturating_add(snap.saturating_mul(SNAPSHOT_BYTES))
    }
}

/// The option that sets the number of swimmers of `a`, and its value.
fn size_option(a: &Arrangement) -> (&'static str, String) {
    match a {
        Arrangement::Triangle { rows, .. } | Arrangement::Diamond { rows, .. } => {
            ("rows", rows.to_string())
        }
        Arrangement::Octahedron { layers, .. } => ("rows", layers.to_string()),
        Arrangement::Ring { n, .. } | Arrangement::Sphere { n, .. } => ("n", n.to_string()),
        Arrangement::Swimmers { swimmers } => ("file", swimmers.len().to_string()),
    }
}

/// The swimmers of arrangement `a` (saturating at `u128::MAX`).
pub fn swimmer_count(a: &Arrangement) -> u128 {
    match *a {
        Arrangement::Triangle { rows, .. } => {
            let r = rows as u128;
            r.saturating_mul(r + 1) / 2
        }
        Arrangement::Diamond { rows, .. } => (rows as u128).saturating_mul(rows as u128),
        Arrangement::Octahedron { layers, .. } => {
            let l = layers as u128;
            let q = l.saturating_mul(l).saturating_mul(2);
            let q = q.saturating_add(2 * l).saturating_add(3);
            q.saturating_mul(2 * l + 1) / 3
        }
        Arrangement::Ring { n, .. } | Arrangement::Sphere { n, .. } => n as u128,
        Arrangement::Swimmers { ref swimmers } => swimmers.len() as u128,
    }
}

/// Bytes of memory a run holds per swimmer, about (measured: 0.6 KiB direct, 0.9 KiB
/// tree, 1.6 KiB FMM at N = 10⁵, with the snapshot text).
pub fn bytes_per_swimmer(options: &SchoolOptions) -> u128 {
    let d: u128 = if options.model == ModelKind::TwoD {
        2
    } else {
        3
    };
    // State, stages and metrics: ~20 copies of the 2D numbers; the snapshot text.
    let base = 20 * 2 * d * 8 + 2 * SNAPSHOT_BYTES;
    match options.summation {
        Summation::Direct => base.max(1024),
        Summation::Tree | Summation::Fmm => base.max(1024) * 2,
    }
}

/// The size of the run of `options` from `arrangement`, refused
/// ([`StudyError::TooLarge`]) above `budget` or the hard limits of this module.
pub fn school_size(
    options: &SchoolOptions,
    arrangement: &Arrangement,
    budget: Budget,
) -> Result<SchoolSize> {
    let swimmers = swimmer_count(arrangement);
    let (option, value) = size_option(arrangement);
    let each = bytes_per_swimmer(options);
    budget.check(option, value, swimmers, each)?;
    let size = SchoolSize {
        swimmers,
        metrics_rows: intervals(options.t_end, options.metrics_dt).saturating_add(1),
        snapshots: intervals(options.t_end, options.snapshot_dt).saturating_add(2),
        memory: swimmers.saturating_mul(each),
    };
    limit(
        "metrics_dt",
        options.metrics_dt,
        size.metrics_rows,
        MAX_METRICS_ROWS,
        "rows",
    )?;
    limit(
        "snapshot_dt",
        options.snapshot_dt,
        size.snapshots,
        MAX_SNAPSHOTS,
        "snapshots",
    )?;
    Ok(size)
}

/// ⌈t / dt⌉ (saturating; the options are validated positive).
fn intervals(t: f64, dt: f64) -> u128 {
    let k = (t / dt * (1.0 - 1e-12)).ceil();
    if k.is_finite() && k < 1e30 {
        k.max(0.0) as u128
    } else {
        u128::MAX
    }
}

fn limit(option: &'static str, value: f64, n: u128, max: u128, unit: &'static str) -> Result<()> {
    if n <= max {
        return Ok(());
    }
    Err(StudyError::TooLarge {
        option,
        value: value.to_string(),
        requested: n,
        unit,
        limit: max,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn counts_match_the_lattices() {
        let tri = Arrangement::Triangle {
            rows: 6,
            spacing: 2.0,
        };
        assert_eq!(swimmer_count(&tri), 21);
        let dia = Arrangement::Diamond {
            rows: 3,
            spacing: 2.0,
        };
        assert_eq!(swimmer_count(&dia), 9);
        for layers in 0..5 {
            let o = Arrangement::Octahedron {
                layers,
                spacing: 2.0,
            };
            let built = cohesion_model::school::octahedron(layers, 2.0)
                .unwrap()
                .len();
            assert_eq!(swimmer_count(&o), built as u128);
        }
        let huge = Arrangement::Triangle {
            rows: usize::MAX,
            spacing: 2.0,
        };
        assert!(
            swimmer_count(&huge) > 1 << 126,
            "counted in u128, no overflow"
        );
    }

    #[test]
    fn huge_runs_are_refused_before_work() {
        let o = SchoolOptions::default();
        let a = Arrangement::Octahedron {
            layers: 100_000,
            spacing: 2.0,
        };
        let e = school_size(&o, &a, Budget::bytes(8 << 30)).unwrap_err();
        assert_eq!(e.option(), Some("rows"));
        let fine = SchoolOptions {
            metrics_dt: 1e-9,
            snapshot_dt: 1.0,
            ..o
        };
        let a = Arrangement::Ring { n: 12, radius: 3.0 };
        let e = school_size(&fine, &a, Budget::UNLIMITED).unwrap_err();
        assert_eq!(e.option(), Some("metrics_dt"));
    }
}
