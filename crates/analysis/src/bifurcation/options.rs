//! Options of a continuation in a parameter, and their validation.

use crate::continuation::ContinuationOptions;
use crate::error::AnalysisError;

/// Options of [`crate::bifurcation::continue_equilibria`] (and the branch part of
/// [`crate::bifurcation::CycleOptions`]).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct BranchOptions {
    /// Lower end of the parameter interval (the branch stops on it).
    pub mu_min: f64,
    /// Upper end of the parameter interval.
    pub mu_max: f64,
    /// Sign of dμ/ds at the start (+1: towards `mu_max`).
    pub direction: f64,
    /// Known zero eigenvalues to set aside (symmetries; default 0).
    pub known_zero_eigenvalues: usize,
    /// Relative tolerance on Re λ (|m| − 1 for multipliers) of the stability count
    /// (default 1e-9).
    pub stability_tol: f64,
    /// Step control, point limit and corrector tolerances of the pseudo-arclength
    /// continuation (its box and fold coordinates are set from the above).
    pub continuation: ContinuationOptions,
}

impl Default for BranchOptions {
    fn default() -> Self {
        BranchOptions {
            mu_min: -1.0,
            mu_max: 1.0,
            direction: 1.0,
            known_zero_eigenvalues: 0,
            stability_tol: 1e-9,
            continuation: ContinuationOptions {
                step: 0.02,
                max_step: 0.1,
                max_points: 2000,
                ..ContinuationOptions::default()
            },
        }
    }
}

impl BranchOptions {
    /// Checks the options for a start at parameter `mu0` with a state of length
    /// `len` for a field of dimension `n`.
    pub fn check(&self, x0: &[f64], n: usize, mu0: f64) -> Result<(), AnalysisError> {
        if x0.len() != n {
            return Err(AnalysisError::DimensionMismatch {
                got: x0.len(),
                expected: n,
            });
        }
        crate::error::check_finite(0.0, x0)?;
        let (lo, hi) = (self.mu_min, self.mu_max);
        if !(lo.is_finite() && hi.is_finite() && lo < hi) {
            return Err(AnalysisError::EmptyInterval {
                name: "parameter interval",
                lo,
                hi,
            });
        }
        if !(mu0 >= lo && mu0 <= hi) {
            return Err(AnalysisError::OutsideInterval {
                name: "start parameter",
                value: mu0,
                lo,
                hi,
            });
        }
        if !(self.direction.is_finite() && self.direction != 0.0) {
            return Err(AnalysisError::BadOption {
                name: "direction",
                value: self.direction,
                reason: "must be a non-zero finite number (its sign is the direction in μ)",
            });
        }
        if self.known_zero_eigenvalues > n {
            return Err(AnalysisError::BadOption {
                name: "known zero eigenvalues",
                value: self.known_zero_eigenvalues as f64,
                reason: "more than the dimension",
            });
        }
        crate::error::positive("stability tolerance", self.stability_tol)?;
        Ok(())
    }

    /// The curve options for unknowns z of length `len` whose last entry is μ:
    /// the box is the parameter interval (other coordinates unbounded unless
    /// `lower`/`upper` give them), folds are detected in μ.
    pub fn curve_options(&self, len: usize, lower: &[f64], upper: &[f64]) -> ContinuationOptions {
        let mut c = self.continuation.clone();
        c.lower = vec![f64::NEG_INFINITY; len];
        c.upper = vec![f64::INFINITY; len];
        c.lower[..lower.len()].copy_from_slice(lower);
        c.upper[..upper.len()].copy_from_slice(upper);
        c.lower[len - 1] = self.mu_min;
        c.upper[len - 1] = self.mu_max;
        c.fold_coordinates = vec![len - 1];
        c
    }
}
