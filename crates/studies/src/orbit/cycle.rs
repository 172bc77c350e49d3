//! Limit cycles of unequal swimmers: full-period shooting without a reversor, and
//! the type its multipliers give.
//!
//! For u, λ ≠ 1 the reversors R and M∘R are lost (`docs/model.md`, "Unequal
//! swimmers"): a periodic orbit of the reduced field is isolated and may attract,
//! repel or be a saddle. It is refined by full-period shooting, Newton's method on
//!
//! ```text
//!   φ_T(x₀) − x₀ = 0,     f(x̂)ᵀ(x₀ − x̂) = 0,
//! ```
//!
//! the second a Poincaré section through the start x̂ (Doedel's lecture notes, §6;
//! [`cohesion_analysis::shoot`]). The start and the period guess are the caller's, or
//! the classifier's (an attracting cycle: its last section point and period), or the
//! motion's first return near its start. Of the three multipliers of M = Dφ_T(x₀)
//! the one nearest 1 is the trivial one (the flow direction, checked by
//! ‖M f − f‖/‖f‖); the other two, m₁ and m₂, give the type ([`CycleStability`]).

use cohesion_analysis::{Dop853, IntegrateOptions, Sampling, ShootingOptions, integrate, shoot};
use cohesion_model::{Contact, Jacobian, ModelKind, PairModel, PairParameters};

use super::drift::{Drift, drift};
use super::options::RefineOptions;
use crate::MotionClass;
use crate::classify::{ClassifyOptions, classify_pair, classify_periodic};
use crate::error::{Result, StudyError, finite};

/// The type of an isolated cycle, from its two non-trivial multipliers.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "lowercase")]
pub enum CycleStability {
    /// Both inside the unit circle: nearby motions converge onto the cycle.
    Attracting,
    /// Both outside.
    Repelling,
    /// One inside, one outside.
    Saddle,
    /// One within the unit-multiplier tolerance of the circle.
    Neutral,
}

impl std::fmt::Display for CycleStability {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            CycleStability::Attracting => "attracting",
            CycleStability::Repelling => "repelling",
            CycleStability::Saddle => "saddle",
            CycleStability::Neutral => "neutral",
        })
    }
}

/// A refined limit cycle of an unequal pair.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct CycleReport {
    /// Model.
    pub model: ModelKind,
    /// Swimmer 2's speed and length ratios.
    pub pair: PairParameters,
    /// The class of the cycle's lab-frame motion (braid, orbit, …; the classifier's
    /// evidence criteria).
    pub kind: MotionClass,
    /// The guess given, [Δx, Δy, Δθ].
    pub guess: [f64; 3],
    /// Where the shooting started and with what period: the guess and the caller's
    /// period, or the classifier's section point and period.
    pub start: [f64; 3],
    /// The period guess.
    pub period_guess: f64,
    /// The refined point of the cycle (on the phase condition through `start`).
    pub state: [f64; 3],
    /// The period T.
    pub period: f64,
    /// ‖φ_T(x₀) − x₀‖ (integrated at `rtol`).
    pub residual: f64,
    /// Newton iterations.
    pub newton_iterations: usize,
    /// ‖H‖ at each iterate.
    pub residual_history: Vec<f64>,
    /// The multipliers as [re, im], by decreasing modulus.
    pub multipliers: Vec<[f64; 2]>,
    /// The index in `multipliers` of the trivial one.
    pub trivial: usize,
    /// The type from the two others.
    pub stability: CycleStability,
    /// The monodromy matrix, column-major 3 × 3.
    pub monodromy: Vec<f64>,
    /// Floquet analysis (trivial-multiplier check, singular values of M − I).
    pub floquet: cohesion_analysis::Floquet,
    /// Drift per period.
    pub drift: Drift,
    /// The smallest gap between the bodies over a period (sampled 400 times; the
    /// default contact distances).
    pub min_gap: f64,
    /// Integration tolerance used.
    pub rtol: f64,
}

/// Refines the cycle of the `model` pair with ratios `p` through (or near) `guess`,
/// with `period` as its guess (or, without one, from the classifier or the motion's
/// first return).
///
/// ```
/// use cohesion_model::{ModelKind, PairParameters};
/// use cohesion_studies::orbit::{CycleStability, RefineOptions, refine_cycle_model};
/// // The saddle cycle of the 2D pair beyond the Hopf point at u = 0.5,
/// // λ_H = 1.483188015 (docs/unequal.md), from a rounded guess.
/// let p = PairParameters::new(0.5, 1.49)?;
/// let o = RefineOptions::default();
/// let c = refine_cycle_model(ModelKind::TwoD, p, [0.9465, 0.8129, -1.4331], Some(1.3), &o)?;
/// assert_eq!(c.stability, CycleStability::Saddle);
/// assert!((c.period - 1.3071672246).abs() < 1e-8);
/// # Ok::<(), Box<dyn std::error::Error>>(())
/// ```
pub fn refine_cycle_model(
    model: ModelKind,
    p: PairParameters,
    guess: [f64; 3],
    period: Option<f64>,
    o: &RefineOptions,
) -> Result<CycleReport> {
    if model == ModelKind::Ring {
        return Err(StudyError::invalid(
            "model",
            model,
            "3d or 2d (the ring pair has no speed or length ratio)",
        ));
    }
    crate::with_pair!(model, p, pair => refine_cycle(model, pair, p, guess, period, o))
}

/// [`refine_cycle_model`] for a pair model `pair` of ratios `p`.
pub fn refine_cycle<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    p: PairParameters,
    guess: [f64; 3],
    period: Option<f64>,
    o: &RefineOptions,
) -> Result<CycleReport> {
    for (n, v) in ["dx", "dy", "dtheta"].into_iter().zip(guess) {
        finite(n, v)?;
    }
    o.validate()?;
    let copts = ClassifyOptions {
        pair: p,
        ..ClassifyOptions::default()
    };
    let (start, t0) = start_and_period(&pair, guess, period, &copts)?;
    let sopts = ShootingOptions {
        rtol: o.rtol,
        ..ShootingOptions::default()
    };
    let orbit = shoot(&pair, &start, t0, sopts).map_err(|e| {
        StudyError::failed(
            "cycle refinement",
            format!(
                "no periodic orbit near ({}, {}, {}) with period near {t0}: {e}",
                start[0], start[1], start[2]
            ),
        )
    })?;
    let x = &orbit.x0;
    let state = [x[0], x[1], x[2]];
    let (trivial, stability) = cycle_type(&orbit.floquet);
    let min_gap = min_gap(&pair, state, orbit.period, o.rtol)?;
    if min_gap <= 0.0 {
        return Err(StudyError::failed(
            "cycle refinement",
            format!(
                "the periodic orbit through ({}, {}, {}) passes through contact (smallest gap {min_gap:.3e})",
                state[0], state[1], state[2]
            ),
        ));
    }
    let kind = classify_periodic(&pair, state, orbit.period, &copts)?.class;
    let drift = drift(pair, state, orbit.period, o.rtol, copts.rotation_tol)?;
    Ok(CycleReport {
        model,
        pair: p,
        kind,
        guess,
        start: [start[0], start[1], start[2]],
        period_guess: t0,
        state,
        period: orbit.period,
        residual: orbit.residual,
        newton_iterations: orbit.iterations,
        residual_history: orbit.residual_history,
        multipliers: orbit.floquet.multipliers.clone(),
        trivial,
        stability,
        monodromy: orbit.monodromy,
        floquet: orbit.floquet,
        drift,
        min_gap,
        rtol: o.rtol,
    })
}

/// The trivial multiplier (nearest 1) and the type the other two give.
pub fn cycle_type(f: &cohesion_analysis::Floquet) -> (usize, CycleStability) {
    let m = &f.multipliers;
    let dist = |z: &[f64; 2]| (z[0] - 1.0).hypot(z[1]);
    let trivial = (0..m.len())
        .min_by(|&a, &b| dist(&m[a]).total_cmp(&dist(&m[b])))
        .unwrap_or(0);
    let tol = f.unit_multiplier_tolerance;
    let moduli: Vec<f64> = (0..m.len())
        .filter(|&k| k != trivial)
        .map(|k| m[k][0].hypot(m[k][1]))
        .collect();
    let stability = if moduli.iter().any(|r| (r - 1.0).abs() <= tol) {
        CycleStability::Neutral
    } else if moduli.iter().all(|&r| r < 1.0) {
        CycleStability::Attracting
    } else if moduli.iter().all(|&r| r > 1.0) {
        CycleStability::Repelling
    } else {
        CycleStability::Saddle
    };
    (trivial, stability)
}

/// The start and period guess: the caller's, the classifier's cycle, or the first
/// return of the motion.
fn start_and_period<P: PairModel>(
    pair: &P,
    guess: [f64; 3],
    period: Option<f64>,
    copts: &ClassifyOptions,
) -> Result<(Vec<f64>, f64)> {
    if let Some(t) = period {
        crate::error::positive("period", t)?;
        return Ok((guess.to_vec(), t));
    }
    let c = classify_pair(pair, guess, copts)?;
    if let (Some(cy), Some(t)) = (c.cycle, c.period) {
        return Ok((cy.point.to_vec(), t));
    }
    first_return(pair, guess)
        .map(|t| (guess.to_vec(), t))
        .map_err(|_| {
            StudyError::failed(
                "cycle refinement",
                format!(
                    "the motion from ({}, {}, {}) is `{}` ({}) and does not return near its start: give a period guess",
                    guess[0], guess[1], guess[2], c.class, c.reason
                ),
            )
        })
}

/// The smallest body gap over one period from `q`.
fn min_gap<P: PairModel>(pair: &P, q: [f64; 3], period: f64, rtol: f64) -> Result<f64> {
    let mut s = Dop853::with_tolerances(rtol, rtol * 1e-2)?;
    let opts = IntegrateOptions {
        max_steps: 2_000_000,
        sampling: Sampling::Every(period / 400.0),
    };
    let tr = integrate(pair, &mut s, 0.0, &q, period, &[], opts)?;
    let contact = Contact::default();
    Ok((0..tr.len())
        .map(|k| {
            let x = tr.state(k);
            pair.gap(&contact, &[x[0], x[1], x[2]])
        })
        .fold(f64::INFINITY, f64::min))
}

/// A period guess: the first local minimum of |q(t) − q₀| below a tenth of the
/// largest distance reached before it (the motion's first return near its start),
/// within t = 500.
pub fn first_return<P: PairModel>(pair: &P, q0: [f64; 3]) -> Result<f64> {
    let mut s = Dop853::with_tolerances(1e-10, 1e-12)?;
    let opts = IntegrateOptions {
        max_steps: 1_000_000,
        sampling: Sampling::Every(0.01),
    };
    let tr = integrate(pair, &mut s, 0.0, &q0, 500.0, &[], opts)?;
    let dist: Vec<f64> = (0..tr.len())
        .map(|k| {
            (0..3)
                .map(|i| (tr.state(k)[i] - q0[i]).powi(2))
                .sum::<f64>()
                .sqrt()
        })
        .collect();
    let mut far = 0.0f64;
    for k in 1..dist.len().saturating_sub(1) {
        far = far.max(dist[k]);
        if dist[k] <= dist[k - 1] && dist[k] <= dist[k + 1] && dist[k] < 0.1 * far {
            return Ok(tr.t[k]);
        }
    }
    Err(StudyError::failed(
        "period",
        "the motion from the start does not return near it within t = 500: give a period guess",
    ))
}
