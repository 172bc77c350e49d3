//! The limits of a school run, checked before any file is written: the study's
//! estimate (`cohesion_studies::school::limits`: swimmers against the memory budget,
//! at most 10⁶ metric rows and 10⁵ snapshots) and the bytes the run will write
//! against the free space where `--out` lives.

use std::path::{Path, PathBuf};

use anyhow::Result;
use cohesion_studies::school::{Arrangement, SchoolOptions, SchoolSize, school_size};

/// The size of the run, refused (naming the flag) beyond the machine's memory
/// budget, the study's hard limits or the free disk space under `out`.
pub(super) fn check(
    options: &SchoolOptions,
    arrangement: &Arrangement,
    out: &Path,
) -> Result<SchoolSize> {
    let size =
        school_size(options, arrangement, crate::limits::budget()).map_err(crate::flags::to_cli)?;
    let (flag, value) = if size.snapshots.saturating_mul(size.swimmers) > size.metrics_rows {
        ("--snapshot-dt", options.snapshot_dt)
    } else {
        ("--metrics-dt", options.metrics_dt)
    };
    crate::limits::check_disk(
        &existing(out).join("metrics.csv"),
        flag,
        &value.to_string(),
        size.bytes(),
    )?;
    Ok(size)
}

/// `dir`, or its nearest ancestor that exists (where the run's files will live).
fn existing(dir: &Path) -> PathBuf {
    let mut d = if dir.is_absolute() {
        dir.to_path_buf()
    } else {
        Path::new(".").join(dir)
    };
    while !d.exists() {
        if !d.pop() {
            return PathBuf::from(".");
        }
    }
    d
}
