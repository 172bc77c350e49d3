//! The report of a refined planar relative periodic orbit.

use cohesion_analysis::Floquet;
use cohesion_model::ModelKind;
use cohesion_model::symmetry::FixedSet;

use super::drift::Drift;

/// Whether every Floquet multiplier lies on the unit circle (within the tolerance
/// the Jordan block allows).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum OrbitStability {
    /// Every multiplier within the tolerance of the unit circle: a neutral member of
    /// a family.
    #[serde(rename = "neutral (family)")]
    NeutralFamily,
    /// A multiplier off the unit circle.
    #[serde(rename = "unstable")]
    Unstable,
}

impl OrbitStability {
    /// Neutral when every multiplier of `fl` is within its unit-multiplier tolerance
    /// of the unit circle, else unstable.
    pub fn of(fl: &cohesion_analysis::Floquet) -> Self {
        let tol = fl.unit_multiplier_tolerance;
        if fl
            .multipliers
            .iter()
            .all(|z| (z[0].hypot(z[1]) - 1.0).abs() <= tol)
        {
            OrbitStability::NeutralFamily
        } else {
            OrbitStability::Unstable
        }
    }
}

impl std::fmt::Display for OrbitStability {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            OrbitStability::NeutralFamily => "neutral (family)",
            OrbitStability::Unstable => "unstable",
        })
    }
}

/// A refined relative periodic orbit of the planar pair.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct OrbitReport {
    /// Model.
    pub model: ModelKind,
    /// Braid, complex braid, oscillatory, orbit or complex orbit (the classifier's
    /// criteria).
    pub kind: crate::MotionClass,
    /// The guess given, [Δx, Δy, Δθ].
    pub guess: [f64; 3],
    /// The orbit's point on the fixed set of its reversor, [Δx, Δy, Δθ].
    pub state: [f64; 3],
    /// Which reversor's fixed set.
    pub symmetry: FixedSet,
    /// The period T.
    pub period: f64,
    /// ‖φ_T(x₀) − x₀‖ (integrated at `rtol`).
    pub residual: f64,
    /// Newton iterations of the half-period shooting.
    pub newton_iterations: usize,
    /// |σ| at each Newton iterate.
    pub residual_history: Vec<f64>,
    /// Floquet multipliers as [re, im].
    pub multipliers: Vec<[f64; 2]>,
    /// The monodromy matrix, column-major 3 × 3.
    pub monodromy: Vec<f64>,
    /// Cross-check by full-period shooting (Newton on (x₀, T) with the phase
    /// condition, Δy held as the family coordinate): [period, residual]. It needs no
    /// symmetry, so it also serves orbits that have none; `None` when it does not
    /// converge.
    pub full_period_check: Option<[f64; 2]>,
    /// Floquet analysis (trivial-multiplier check, singular values of M − I, Jordan
    /// block, tolerance on the unit multipliers).
    pub floquet: Floquet,
    /// Neutral (family) when every multiplier is within the tolerance of the unit
    /// circle, else unstable.
    pub stability: OrbitStability,
    /// Period–amplitude shear dT/du along the fixed set (u = Δx at fixed Δy for R).
    pub period_shear: f64,
    /// Drift per period.
    pub drift: Drift,
    /// The state half a period later.
    pub half_period_state: [f64; 3],
    /// For R-symmetric orbits: ‖q(T/2) − M q(0)‖ (zero for the mirror-symmetric
    /// braids of the Δθ = 0 plane).
    pub mirror_defect: Option<f64>,
    /// Integration tolerance used.
    pub rtol: f64,
}
