//! The options and results of the persistence study.

use cohesion_model::ModelKind;

use crate::error::{Result, StudyError};
use crate::pair::parameter::PairParameter;

/// Options of [`super::persistence`].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct PersistenceOptions {
    /// The curves are followed to this separation |Δy| (body lengths, above 1.5).
    pub max_separation: f64,
    /// Samples of the in-line line per body length.
    pub samples_per_length: usize,
    /// The ratios 1 ± ε at which each predicted point is checked (0 < ε ≤ 0.2).
    pub epsilon: f64,
}

impl Default for PersistenceOptions {
    fn default() -> Self {
        PersistenceOptions {
            max_separation: 10.0,
            samples_per_length: 200,
            epsilon: 0.01,
        }
    }
}

impl PersistenceOptions {
    /// Checks the options.
    pub fn validate(&self) -> Result<()> {
        if !(self.max_separation.is_finite() && (1.5..=100.0).contains(&self.max_separation)) {
            let expected = "between 1.5 and 100";
            return Err(StudyError::invalid(
                "max_separation",
                self.max_separation,
                expected,
            ));
        }
        if !(10..=10_000).contains(&self.samples_per_length) {
            let expected = "between 10 and 10000";
            return Err(StudyError::invalid(
                "samples_per_length",
                self.samples_per_length,
                expected,
            ));
        }
        if !(self.epsilon > 0.0 && self.epsilon <= 0.2) {
            return Err(StudyError::invalid("epsilon", self.epsilon, "in (0, 0.2]"));
        }
        Ok(())
    }
}

/// The equilibrium near a persistent point at a ratio 1 ± ε.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Perturbed {
    /// The ratio.
    pub ratio: f64,
    /// The equilibrium (Newton on F(q; ratio) from the predicted point).
    pub state: [f64; 3],
    /// Its distance from the predicted point (O(ε)).
    pub distance: f64,
    /// Eigenvalues of ∂F/∂q there, `[re, im]`, by decreasing real part.
    pub eigenvalues: Vec<[f64; 2]>,
    /// Their stability class.
    pub stability: String,
}

/// A point of a curve of identical-swimmer equilibria that persists.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Persistent {
    /// The curve: `in-line` or the boundary branch (`I` … `IV`).
    pub curve: String,
    /// The point q(s₀) (Δθ = 0).
    pub state: [f64; 3],
    /// |M| at the refined point (≈ 0).
    pub residual: f64,
    /// The equilibria at 1 − ε and 1 + ε (empty where Newton did not converge).
    pub perturbed: Vec<Perturbed>,
}

/// The persistent points of every curve.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Persistence {
    /// Model (3d or 2d).
    pub model: ModelKind,
    /// The ratio varied.
    pub parameter: PairParameter,
    /// The options used.
    pub options: PersistenceOptions,
    /// The persistent points, by curve.
    pub points: Vec<Persistent>,
    /// Points of the curves at which M was evaluated.
    pub samples: usize,
}
