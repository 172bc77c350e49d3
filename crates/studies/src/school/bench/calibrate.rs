//! The calibration of the FMM's accuracy rule ([`calibrate_fmm`]).

use cohesion_model::fmm::{self, FmmParams, FmmSwimmers};

use super::measure::error;
use super::observer::BenchObserver;
use super::school::group;
use crate::error::{Result, StudyError};

/// The errors at one expansion degree.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CalibrationRow {
    /// Degree p.
    pub order: usize,
    /// Relative L2 errors, one per group.
    pub relative_errors: Vec<f64>,
}

/// A law error ≈ a · b^p.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ErrorFit {
    /// Prefactor a.
    pub a: f64,
    /// Rate b.
    pub b: f64,
    /// The law, in words.
    pub form: String,
}

/// The calibration's result.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct FmmCalibration {
    /// `"fmm"`.
    pub benchmark: String,
    /// Swimmers per group.
    pub swimmers: usize,
    /// Acceptance parameter θ.
    pub theta: f64,
    /// Largest number of charges in a leaf.
    pub leaf: usize,
    /// One row per degree.
    pub rows: Vec<CalibrationRow>,
    /// The least-squares fit of ln(error) against p over both groups.
    pub fit: ErrorFit,
    /// The rule of `FmmParams::for_accuracy`: the smallest p with a · b^p ≤ accuracy.
    pub rule: ErrorFit,
}

/// The relative L2 error of the FMM's induced velocities (all charges) against the
/// direct sum for degrees p = 2, 4, … 20 at acceptance parameter θ (default: that of
/// `FmmParams::for_accuracy`), leaves as the rule sets them, on two random spheres of
/// 3 000 swimmers (density 0.05, alignment noise 0.2, seeds 1 and 2); with the
/// least-squares fit err ≈ a · b^p over both, and the rule's own bound at each p.
/// The fit is the calibration behind the rule.
pub fn calibrate_fmm(
    theta: Option<f64>,
    observer: &mut dyn BenchObserver,
) -> Result<FmmCalibration> {
    let rule = FmmParams::for_accuracy(1e-6);
    let theta = theta.unwrap_or(rule.theta);
    if !(theta.is_finite() && theta > 0.0 && theta < 1.0) {
        return Err(StudyError::invalid("theta", theta, "in (0, 1)"));
    }
    let n = 3_000;
    let groups = [group(n, 1)?, group(n, 2)?];
    let mut rows = Vec::new();
    let (mut sp, mut sy, mut spp, mut spy, mut m) = (0.0, 0.0, 0.0, 0.0, 0.0);
    for order in (2..=20).step_by(2) {
        let params = FmmParams {
            order,
            theta,
            newton: 2,
            ..rule
        };
        let mut errs = Vec::new();
        for x in &groups {
            let w = FmmSwimmers::new(n, params).induced(x);
            let e = error(x, &w, None);
            let (p, y) = (order as f64, e.ln());
            (sp, sy, spp, spy, m) = (sp + p, sy + y, spp + p * p, spy + p * y, m + 1.0);
            errs.push(e);
        }
        observer.order(order, &errs);
        rows.push(CalibrationRow {
            order,
            relative_errors: errs,
        });
    }
    let slope = (m * spy - sp * sy) / (m * spp - sp * sp);
    let intercept = (sy - slope * sp) / m;
    Ok(FmmCalibration {
        benchmark: "fmm".into(),
        swimmers: n,
        theta,
        leaf: rule.leaf,
        rows,
        fit: ErrorFit {
            a: intercept.exp(),
            b: slope.exp(),
            form: "error ≈ a · b^p".into(),
        },
        rule: ErrorFit {
            a: fmm::RULE_PREFACTOR,
            b: fmm::RULE_RATE,
            form: "smallest p with a · b^p ≤ accuracy".into(),
        },
    })
}
