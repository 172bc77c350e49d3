//! The family of connections as the source moves along its curve, and where it ends
//! (bisection on the outcome).

use cohesion_model::{Jacobian, ModelKind, PairModel};

use super::connect::connections;
use super::locus::curve_start;
use super::types::{ConnectionOutcome, FamilySide, FamilyStep, SourceCurve};
use crate::error::{Result, StudyError};

/// The family of connections as the source moves along branch I (or the in-line
/// line): each side's outcome and target per step, from just above the curve's start
/// to `dy_max`, in `steps` equal steps.
pub fn family<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    curve: SourceCurve,
    dy_max: f64,
    steps: usize,
) -> Result<Vec<FamilyStep>> {
    let y0 = curve_start(model, pair, curve, dy_max)?;
    let mut rows = Vec::new();
    for k in 1..=steps {
        let dy = y0 + (dy_max - y0) * k as f64 / steps as f64;
        let (_, cs) = connections(model, pair, dy, Some(curve))?;
        rows.push(FamilyStep {
            source_dy: dy,
            sides: cs
                .into_iter()
                .map(|c| FamilySide {
                    outcome: c.outcome,
                    to: c.to,
                })
                .collect(),
        });
    }
    Ok(rows)
}

/// Where the family of connections ends towards the start of branch I: the source Δy
/// at which the connecting branch turns into a collision (or divergence), located by
/// bisection between the branch's start and `dy_hi` (which must connect) to 1e-6.
/// `None` when the family reaches the start of the branch.
pub fn family_end<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    curve: SourceCurve,
    dy_hi: f64,
) -> Result<Option<f64>> {
    let connects = |dy: f64| -> bool {
        connections(model, pair, dy, Some(curve))
            .map(|(_, cs)| {
                cs.iter()
                    .any(|c| c.outcome == ConnectionOutcome::Connection)
            })
            .unwrap_or(false)
    };
    let (mut lo, mut hi) = (curve_start(model, pair, curve, dy_hi)? + 1e-6, dy_hi);
    if !connects(hi) {
        return Err(StudyError::failed(
            "family of connections",
            format!("the source at Δy = {dy_hi} does not connect"),
        ));
    }
    if connects(lo) {
        return Ok(None);
    }
    while hi - lo > 1e-6 {
        let mid = 0.5 * (lo + hi);
        if connects(mid) { hi = mid } else { lo = mid }
    }
    Ok(Some(hi))
}
