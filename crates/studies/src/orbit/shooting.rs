//! The shooting problems of symmetric orbits: σ_S(φ_τ(p)) = 0 for the half period τ
//! from a fixed start ([`ReturnProblem`] with no parameter), its one-parameter version
//! along Fix(S) (the period shear), and full-period shooting as a cross-check
//! (Muñoz-Almaraz et al. 2003, see `cohesion_analysis::periodic`).

use cohesion_analysis::{
    Dop853, IntegrateOptions, NewtonOptions, NewtonReport, ReturnProblem, Sampling,
    ShootingOptions, newton, shoot,
};
use cohesion_model::nalgebra::DMatrix;
use cohesion_model::symmetry::FixedSet;
use cohesion_model::{Jacobian, PairModel};

use crate::error::{Result, StudyError};

/// Integration to the end only, at most 10⁷ steps.
pub(super) const ENDS: IntegrateOptions = IntegrateOptions {
    max_steps: 10_000_000,
    sampling: Sampling::Ends,
};

/// The integrator of the refinement at `rtol` (absolute tolerance 1e-2 of it).
pub(super) fn stepper(rtol: f64) -> Result<Dop853> {
    Ok(Dop853::with_tolerances(rtol, rtol * 1e-2)?)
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
pub(super) fn half_period_shooting<P: PairModel + Jacobian>(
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
pub(super) fn period_shear<P: PairModel + Jacobian>(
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
/// it fails.
pub(super) fn full_period_check<P: PairModel + Jacobian>(
    pair: &P,
    p: &[f64],
    period: f64,
    rtol: f64,
) -> Option<[f64; 2]> {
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
