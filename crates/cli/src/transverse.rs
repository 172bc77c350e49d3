//! The tilt-stability output of `cohesion orbit --transverse` and
//! `cohesion orbit-family --transverse` (the study is
//! `cohesion_studies::orbit::transverse`): the CSV columns, the messages and the
//! map's file name.

use std::path::{Path, PathBuf};

use crate::num::N;
use anyhow::{Result, bail};
use cohesion_model::ModelKind;
use cohesion_studies::orbit::{TransverseOrbit, TransverseSummary};

/// The tilt stability needs the out-of-plane direction of the 3D model.
pub fn require_3d(model: ModelKind) -> Result<()> {
    if model != ModelKind::ThreeD {
        bail!("--transverse needs --model 3d (the {model} model has no out-of-plane direction)");
    }
    Ok(())
}

/// The family CSV's tilt columns (after `kind`).
pub const CSV_COLUMNS: &str =
    "transverse_multiplier,transverse_accuracy,precession,transverse_verdict";

/// One member's tilt columns ([`CSV_COLUMNS`]; a missing precession is `NaN`).
pub fn csv_row(t: &TransverseOrbit) -> String {
    format!(
        "{},{},{},{}",
        N(t.multiplier),
        N(t.accuracy),
        N(t.precession.unwrap_or(f64::NAN)),
        t.verdict
    )
}

/// One line on the tilt stability of an orbit.
pub fn describe(t: &TransverseOrbit) -> String {
    format!(
        "transverse (tilt) multiplier {:.12} (accuracy {:.1e}): {} to a small tilt",
        t.multiplier, t.accuracy, t.verdict
    )
}

/// One line on the tilt stability of a family of `members` orbits.
pub fn describe_summary(sm: &TransverseSummary, members: usize) -> String {
    format!(
        "transverse: max ||μ⊥| − 1| = {:.2e} over {members} members; verdicts {:?}; precession {:.3}..{:.3}",
        sm.worst, sm.verdicts, sm.precession[0], sm.precession[1]
    )
}

/// The map's file next to the family plot: `<stem>-transverse.svg`.
pub fn map_path(plot: &Path) -> PathBuf {
    plot.with_file_name(format!(
        "{}-transverse.svg",
        plot.file_stem()
            .and_then(|s| s.to_str())
            .unwrap_or("family")
    ))
}
