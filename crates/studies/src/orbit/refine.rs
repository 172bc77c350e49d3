//! Refinement of a planar relative periodic orbit by half-period shooting on the
//! fixed set of its reversor, with its Floquet multipliers, period shear and drift.
//!
//! The start p is put on Fix(S) (S = R or M∘R, [`FixedSet`]) and Newton's method
//! solves σ_S(φ_τ(p)) = 0 for the half period τ ([`cohesion_analysis::ReturnProblem`] with no
//! parameter); T = 2τ. The monodromy matrix M = Dφ_T(p) comes from the variational
//! equations and [`floquet`] reads the multipliers, the trivial-multiplier check and
//! the Jordan block off it (Muñoz-Almaraz et al. 2003, see `cohesion_analysis::periodic`).
//! The period–amplitude shear dT/du along Fix(S) is the implicit derivative of the
//! one-parameter return problem g(u, τ) = 0: dT/du = −2 (∂g/∂u)/(∂g/∂τ).

use cohesion_analysis::{floquet, integrate, monodromy};
use cohesion_model::symmetry::FixedSet;
use cohesion_model::{Jacobian, Kernel, ModelKind, PairModel, PlanarPair};

use super::drift::{drift, mirror_defect};
use super::options::RefineOptions;
use super::report::{OrbitReport, OrbitStability};
use super::shooting::{ENDS, full_period_check, half_period_shooting, period_shear, stepper};
use crate::classify::{Classification, ClassifyOptions, classify_pair};
use crate::error::{Result, StudyError, finite};

/// Refines the orbit through (or near) `guess` for kernel `K`.
pub fn refine<K: Kernel>(
    model: ModelKind,
    guess: [f64; 3],
    o: &RefineOptions,
) -> Result<OrbitReport> {
    refine_pair(model, PlanarPair::<K>::new(), guess, o)
}

/// Refines for a run-time model.
///
/// ```
/// use cohesion_model::ModelKind;
/// use cohesion_studies::MotionClass;
/// use cohesion_studies::orbit::{RefineOptions, refine_model};
/// // The braid of the paper's Fig. 8c. It lies in a family of reversible orbits, so
/// // all three multipliers are 1 (the flow, the family, and their reversible pair);
/// // the Jordan block splits the computed pair by about the square root of the
/// // tolerance, well below 1e-4.
/// let o = refine_model(ModelKind::ThreeD, [1.0, 1.0, 0.0], &RefineOptions::default())?;
/// assert_eq!(o.kind, MotionClass::Braid);
/// assert_eq!(o.multipliers.len(), 3);
/// for [re, im] in &o.multipliers {
///     assert!((re - 1.0).abs() < 1e-4 && im.abs() < 1e-4);
/// }
/// # Ok::<(), cohesion_studies::StudyError>(())
/// ```
pub fn refine_model(model: ModelKind, guess: [f64; 3], o: &RefineOptions) -> Result<OrbitReport> {
    crate::with_pair!(model, pair => refine_pair(model, pair, guess, o))
}

/// Refines the orbit through (or near) `guess` for any pair model with a Jacobian.
pub fn refine_pair<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    guess: [f64; 3],
    o: &RefineOptions,
) -> Result<OrbitReport> {
    for (n, v) in ["dx", "dy", "dtheta"].into_iter().zip(guess) {
        finite(n, v)?;
    }
    o.validate()?;
    let rtol = o.rtol;
    let (c, symmetry, p) = symmetric_start(&pair, guess, rtol)?;
    let nr = half_period_shooting(&pair, &p, symmetry, c.crossings[1] - c.crossings[0], rtol)?;
    let tau = nr.x[0];
    let period = 2.0 * tau;
    let (xt, m) = monodromy(&pair, &p, period, rtol)?;
    let residual = distance(&xt, &p);
    let mut f0 = vec![0.0; 3];
    pair.eval(0.0, &p, &mut f0);
    let fl = floquet(&m, &f0, 1e-6)?;
    let stability = OrbitStability::of(&fl);
    let period_shear = period_shear(&pair, &p, symmetry, tau, rtol);
    let state = [p[0], p[1], p[2]];
    let drift = drift(
        pair,
        state,
        period,
        rtol,
        ClassifyOptions::default().rotation_tol,
    )?;
    let half = integrate(&pair, &mut stepper(rtol)?, 0.0, &p, tau, &[], ENDS)?;
    let h = half.final_state();
    let half_period_state = [h[0], h[1], h[2]];
    Ok(OrbitReport {
        model,
        kind: c.class,
        guess,
        state,
        symmetry,
        period,
        residual,
        newton_iterations: nr.iterations,
        residual_history: nr.residuals,
        multipliers: fl.multipliers.clone(),
        monodromy: m.as_slice().to_vec(),
        full_period_check: full_period_check(&pair, &p, period, rtol),
        floquet: fl,
        stability,
        period_shear,
        drift,
        half_period_state,
        mirror_defect: (symmetry == FixedSet::R).then(|| mirror_defect(state, half_period_state)),
        rtol,
    })
}

/// ‖a − b‖.
fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(a, b)| (a - b).powi(2))
        .sum::<f64>()
        .sqrt()
}

/// The classification of `guess`, the reversor whose fixed set the orbit meets and
/// the orbit's point on it. A loose classification (rtol 1e-8) finds the symmetry and
/// a first guess of the return; Newton at `rtol` then refines it (and shows its
/// quadratic convergence).
fn symmetric_start<P: PairModel>(
    pair: &P,
    guess: [f64; 3],
    rtol: f64,
) -> Result<(Classification, FixedSet, Vec<f64>)> {
    let copts = ClassifyOptions {
        rtol: 1e-8,
        ..ClassifyOptions::default()
    };
    let c = classify_pair(pair, guess, &copts)?;
    if c.period.is_none() {
        return Err(StudyError::failed(
            "orbit refinement",
            format!(
                "no periodic orbit through ({}, {}, {}): the motion is `{}` ({})",
                guess[0], guess[1], guess[2], c.class, c.reason
            ),
        ));
    }
    let t_a = c.crossings[0];
    let p: Vec<f64> = if t_a > 0.0 {
        integrate(pair, &mut stepper(rtol)?, 0.0, &guess, t_a, &[], ENDS)?
            .final_state()
            .to_vec()
    } else {
        guess.to_vec()
    };
    let symmetry = if FixedSet::R.sigma(&p).0.abs() <= FixedSet::MR.sigma(&p).0.abs() {
        FixedSet::R
    } else {
        FixedSet::MR
    };
    // Put the start exactly on the fixed set (every point of it with a return lies on
    // a periodic orbit, so this only picks the family member).
    let p: Vec<f64> = match symmetry {
        FixedSet::R => vec![
            p[0],
            p[1],
            std::f64::consts::TAU * (p[2] / std::f64::consts::TAU).round(),
        ],
        FixedSet::MR => {
            let (g, grad) = FixedSet::MR.sigma(&p);
            let n2 = grad[0] * grad[0] + grad[1] * grad[1];
            vec![p[0] - g * grad[0] / n2, p[1] - g * grad[1] / n2, p[2]]
        }
    };
    Ok((c, symmetry, p))
}
