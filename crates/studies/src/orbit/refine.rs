//! Refinement of a planar relative periodic orbit by half-period shooting on the
//! fixed set of its reversor, with its Floquet multipliers, period shear and drift.
//!
//! The start p is put on Fix(S) (S = R or M∘R, [`FixedSet`]) and Newton's method
//! solves σ_S(φ_τ(p)) = 0 for the half period τ ([`ReturnProblem`] with no
//! parameter); T = 2τ. The monodromy matrix M = Dφ_T(p) comes from the variational
//! equations and [`floquet`] reads the multipliers, the trivial-multiplier check and
//! the Jordan block off it (Muñoz-Almaraz et al. 2003, see `cohesion_analysis::periodic`).
//! The period–amplitude shear dT/du along Fix(S) is the implicit derivative of the
//! one-parameter return problem g(u, τ) = 0: dT/du = −2 (∂g/∂u)/(∂g/∂τ).

use cohesion_analysis::{
    Dop853, Floquet, IntegrateOptions, NewtonOptions, NewtonReport, ReturnProblem, Sampling,
    ShootingOptions, floquet, integrate, monodromy, newton, shoot,
};
use cohesion_model::nalgebra::DMatrix;
use cohesion_model::symmetry::FixedSet;
use cohesion_model::{Jacobian, Kernel, ModelKind, PairModel, PlanarPair};

use super::drift::{Drift, drift, mirror_defect};
use super::options::RefineOptions;
use crate::classify::{Classification, ClassifyOptions, classify_pair};
use crate::error::{Result, StudyError, finite};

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
    /// symmetry, so it also serves orbits that have none. Not computed for models
    /// with a finite-difference Jacobian (rings: cost).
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

/// Refines the orbit through (or near) `guess` for kernel `K`.
pub fn refine<K: Kernel>(
    model: ModelKind,
    guess: [f64; 3],
    o: &RefineOptions,
) -> Result<OrbitReport> {
    refine_pair(model, PlanarPair::<K>::new(), guess, o)
}

/// Refines for a run-time model.
pub fn refine_model(model: ModelKind, guess: [f64; 3], o: &RefineOptions) -> Result<OrbitReport> {
    crate::with_pair!(model, pair => refine_pair(model, pair, guess, o))
}

/// Integration to the end only, at most 10⁷ steps.
pub(super) const ENDS: IntegrateOptions = IntegrateOptions {
    max_steps: 10_000_000,
    sampling: Sampling::Ends,
};

/// The integrator of the refinement at `rtol` (absolute tolerance 1e-2 of it).
pub(super) fn stepper(rtol: f64) -> Result<Dop853> {
    Ok(Dop853::with_tolerances(rtol, rtol * 1e-2)?)
}

/// Refines the orbit through (or near) `guess` for any pair model with a Jacobian
/// (the vortex rings use a finite-difference one).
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
    // A finite-difference Jacobian (rings) bounds the attainable tolerance.
    let rtol = o.rtol.max(pair.variational_rtol_floor());
    let (c, symmetry, p) = symmetric_start(&pair, guess, rtol)?;
    let nr = half_period_shooting(&pair, &p, symmetry, c.crossings[1] - c.crossings[0], rtol)?;
    let tau = nr.x[0];
    let period = 2.0 * tau;
    let (xt, m) = monodromy(&pair, &p, period, rtol)?;
    let residual = distance(&xt, &p);
    let mut f0 = vec![0.0; 3];
    pair.eval(0.0, &p, &mut f0);
    let fl = floquet(&m, &f0, 1e-6)?;
    let stability = if fl
        .multipliers
        .iter()
        .all(|z| (z[0].hypot(z[1]) - 1.0).abs() <= fl.unit_multiplier_tolerance)
    {
        OrbitStability::NeutralFamily
    } else {
        OrbitStability::Unstable
    };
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

/// σ_S and its gradient in the form [`ReturnProblem`] takes.
pub(super) fn section(symmetry: FixedSet) -> impl Fn(&[f64]) -> (f64, Vec<f64>) {
    move |x: &[f64]| {
        let (g, grad) = symmetry.sigma(x);
        (g, grad.to_vec())
    }
}

/// The line through p along Fix(S) at fixed Δθ, p + u t (t = [`FixedSet::tangent`]),
/// with its derivative, as the start of a one-parameter [`ReturnProblem`].
pub(super) fn fixed_set_line(
    p: [f64; 3],
    symmetry: FixedSet,
) -> impl Fn(&[f64]) -> (Vec<f64>, DMatrix<f64>) {
    let dir = symmetry.tangent(&p);
    move |u: &[f64]| {
        (
            vec![p[0] + u[0] * dir[0], p[1] + u[0] * dir[1], p[2]],
            DMatrix::from_column_slice(3, 1, &dir),
        )
    }
}

/// Newton's method on σ_S(φ_τ(p)) = 0 for the half period τ, from `tau0`.
fn half_period_shooting<P: PairModel + Jacobian>(
    pair: &P,
    p: &[f64],
    symmetry: FixedSet,
    tau0: f64,
    rtol: f64,
) -> Result<NewtonReport> {
    let p = p.to_vec();
    let start = move |_: &[f64]| (p.clone(), DMatrix::zeros(3, 0));
    let sec = section(symmetry);
    let problem = ReturnProblem::new(*pair, 0, &start, &sec, rtol);
    newton(
        &problem,
        &[tau0],
        NewtonOptions {
            residual_tol: 1e-14,
            max_iter: 20,
            ..Default::default()
        },
    )
    .map_err(|e| StudyError::failed("half-period shooting", e))
}

/// dT/du along Fix(S) at the orbit (p, τ): −2 (∂g/∂u)/(∂g/∂τ) of the one-parameter
/// return problem.
fn period_shear<P: PairModel + Jacobian>(
    pair: &P,
    p: &[f64],
    symmetry: FixedSet,
    tau: f64,
    rtol: f64,
) -> f64 {
    let line = fixed_set_line([p[0], p[1], p[2]], symmetry);
    let sec = section(symmetry);
    let fam = ReturnProblem::new(*pair, 1, &line, &sec, rtol);
    let mut j = [0.0; 2];
    cohesion_model::Map::jacobian(&fam, &[0.0, tau], &mut j);
    -2.0 * j[0] / j[1]
}

/// Full-period shooting from (p, T) with Δy held: [period, residual], or `None` if
/// it fails. Skipped for models with a finite-difference Jacobian (rings), for which
/// each variational integration takes seconds.
fn full_period_check<P: PairModel + Jacobian>(
    pair: &P,
    p: &[f64],
    period: f64,
    rtol: f64,
) -> Option<[f64; 2]> {
    if pair.variational_rtol_floor() != 0.0 {
        return None;
    }
    let opts = ShootingOptions {
        rtol,
        tol: 1e-10,
        max_iter: 20,
        fixed: [Some(1), None, None, None],
    };
    shoot(pair, p, period, opts)
        .ok()
        .map(|o| [o.period, o.residual])
}
