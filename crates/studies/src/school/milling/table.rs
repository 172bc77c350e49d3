//! Milling rings over a range of sizes: the table of `cohesion milling`.

use cohesion_model::{Kernel2d, Kernel3d, ModelKind};

use super::ring::{Milling, solve};
use super::stability::stability_of;
use crate::error::{Result, StudyError};
use crate::progress::Progress;

/// Options of [`milling`].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct MillingOptions {
    /// Model: 3d (planar motion of 3D swimmers) or 2d.
    pub model: ModelKind,
    /// The smallest ring (at least 3).
    pub n_min: usize,
    /// The largest ring.
    pub n_max: usize,
    /// Compute the eigenvalues (O(N³); up to [`MillingOptions::MAX_STABILITY_N`]).
    pub stability: bool,
}

impl Default for MillingOptions {
    fn default() -> Self {
        MillingOptions {
            model: ModelKind::ThreeD,
            n_min: 3,
            n_max: 24,
            stability: false,
        }
    }
}

impl MillingOptions {
    /// The largest ring whose stability is computed (the eigenproblem is O(N³)).
    pub const MAX_STABILITY_N: usize = 200;
    /// The largest ring (a ring of N costs about N² pair evaluations: ~1 s at N = 10³).
    pub const MAX_N: usize = 20_000;
    /// The most pair evaluations of a table, Σ N² over the range (about 20 minutes).
    pub const MAX_WORK: u128 = 1_000_000_000;

    /// Σ N² over the range (the work of the table, in pair evaluations).
    pub fn work(&self) -> u128 {
        let sq = |n: u128| n * (n + 1) * (2 * n + 1) / 6;
        let (lo, hi) = (self.n_min as u128, self.n_max.min(Self::MAX_N) as u128);
        sq(hi) - sq(lo.saturating_sub(1).min(hi))
    }

    /// The range within [`MillingOptions::MAX_N`] and [`MillingOptions::MAX_WORK`].
    fn check_size(&self) -> Result<()> {
        let value = format!("{}:{}", self.n_min, self.n_max);
        if self.n_max > Self::MAX_N {
            return Err(StudyError::TooLarge {
                option: "n_max",
                value,
                requested: self.n_max as u128,
                unit: "swimmers in a ring",
                limit: Self::MAX_N as u128,
            });
        }
        if self.work() > Self::MAX_WORK {
            return Err(StudyError::TooLarge {
                option: "n_max",
                value,
                requested: self.work(),
                unit: "pair evaluations (the sum of N² over the range)",
                limit: Self::MAX_WORK,
            });
        }
        Ok(())
    }

    /// Checks the range, the model, the size of the table ([`MillingOptions::MAX_N`],
    /// [`MillingOptions::MAX_WORK`]) and of the eigenproblems.
    pub fn validate(&self) -> Result<()> {
        if self.n_min < 3 || self.n_max < self.n_min {
            return Err(StudyError::invalid(
                "n_min",
                format!("{}:{}", self.n_min, self.n_max),
                "N or lo:hi with 3 ≤ lo ≤ hi",
            ));
        }
        if self.model == ModelKind::Ring {
            return Err(StudyError::invalid(
                "model",
                self.model,
                "3d or 2d (milling is for the source–sink models)",
            ));
        }
        self.check_size()?;
        if self.stability && self.n_max > Self::MAX_STABILITY_N {
            return Err(StudyError::TooLarge {
                option: "n_max",
                value: format!("{}:{}", self.n_min, self.n_max),
                requested: self.n_max as u128,
                unit: "swimmers with stability (an O(N³) eigenproblem)",
                limit: Self::MAX_STABILITY_N as u128,
            });
        }
        Ok(())
    }
}

/// A ring size without a milling state.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MillingFailure {
    /// Number of swimmers.
    pub n: usize,
    /// Why.
    pub reason: String,
}

/// The milling states of a range of sizes.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct MillingTable {
    /// Model.
    pub model: ModelKind,
    /// Whether the growth rates were computed.
    pub stability: bool,
    /// The states found, by N.
    pub rows: Vec<Milling>,
    /// The sizes without a state.
    pub failed: Vec<MillingFailure>,
}

/// The milling state (and with `stability` its growth rates) of every N in
/// `n_min..=n_max`; an error if none is found.
pub fn milling(options: &MillingOptions, progress: &dyn Progress) -> Result<MillingTable> {
    options.validate()?;
    let three = options.model == ModelKind::ThreeD;
    let (mut rows, mut failed) = (Vec::new(), Vec::new());
    progress.start(options.n_max - options.n_min + 1, 0);
    for n in options.n_min..=options.n_max {
        if progress.cancelled() {
            progress.finish();
            return Err(StudyError::Cancelled {
                done: n - options.n_min,
                total: options.n_max - options.n_min + 1,
            });
        }
        let found = if three {
            solve::<Kernel3d>(n)
        } else {
            solve::<Kernel2d>(n)
        };
        progress.advance(1);
        let mut m = match found {
            Ok(m) => m,
            Err(e) => {
                failed.push(MillingFailure {
                    n,
                    reason: e.to_string(),
                });
                continue;
            }
        };
        if options.stability {
            if three {
                stability_of::<Kernel3d>(&mut m)?;
            } else {
                stability_of::<Kernel2d>(&mut m)?;
            }
        }
        rows.push(m);
    }
    progress.finish();
    if rows.is_empty() {
        return Err(StudyError::failed(
            "milling",
            format!(
                "no milling state found for N = {}..{}",
                options.n_min, options.n_max
            ),
        ));
    }
    Ok(MillingTable {
        model: options.model,
        stability: options.stability,
        rows,
        failed,
    })
}
