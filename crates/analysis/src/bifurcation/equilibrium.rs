//! Continuation of equilibria F(x, μ) = 0 in μ with located, labelled folds,
//! branch points and Hopf points.
//!
//! The branch is the solution curve of [`Extended`] in (x, μ) ∈ ℝⁿ⁺¹, continued by
//! Keller's pseudo-arclength method ([`crate::continue_curve`]: tangent predictor,
//! Newton corrector on the bordered system [F; tᵀ(z − z₀) − h], step adaptation,
//! exit exactly on the ends of the parameter interval). Its test functions are
//! located there by Brent's method on the arclength: folds by the μ-component of the
//! tangent, branch points by det \[\[F_x, F_μ\], \[tᵀ\]\] (Keller 1977; Allgower & Georg
//! §8.1). Each is then refined on its regular defining system
//! ([`super::defining`]); Hopf points are detected afterwards from the eigenvalues
//! at the accepted points ([`super::hopf`]).

use super::defining::{refine_branch_point, refine_fold};
use super::field::{Extended, ParameterField};
use super::hopf::{HopfOutcome, hopf_between};
use super::label::{equilibrium_point, stability_changes};
use super::options::BranchOptions;
use super::types::{Bifurcation, BifurcationKind, Branch, BranchPoint, Rejected};
use crate::continuation::{SpecialKind, branch_directions, continue_curve};
use crate::error::AnalysisError;

/// Continues the equilibria of `field` from (`x0`, `mu0`) (a point on or near the
/// branch; first corrected by Newton's method at μ₀, [`super::start`]) over the parameter interval of `opts`, starting in the direction of μ
/// given by the sign of `opts.direction`.
pub fn continue_equilibria<P: ParameterField + ?Sized>(
    field: &P,
    x0: &[f64],
    mu0: f64,
    opts: &BranchOptions,
) -> Result<Branch, AnalysisError> {
    let n = field.dim();
    opts.check(x0, n, mu0)?;
    let z0 = super::start::start_point(field, x0, mu0, opts)?;
    let mut dir = vec![0.0; n + 1];
    dir[n] = opts.direction.signum();
    continue_from(field, &z0, &dir, opts)
}

/// Branch switching at a simple branch point (x, μ): the four half-branches leaving
/// it, started at (x, μ) ± h d₁ and ± h d₂ with d₁, d₂ the tangents of the crossing
/// branches from the algebraic bifurcation equation ([`branch_directions`],
/// Allgower & Georg §8.3), in the order +d₁, −d₁, +d₂, −d₂. Two of them retrace the
/// branch that led to the point.
pub fn switch_branches<P: ParameterField + ?Sized>(
    field: &P,
    x: &[f64],
    mu: f64,
    h: f64,
    opts: &BranchOptions,
) -> Result<Vec<Branch>, AnalysisError> {
    let n = field.dim();
    opts.check(x, n, mu)?;
    crate::error::positive("branch-switching step", h)?;
    let mut bp = x.to_vec();
    bp.push(mu);
    let dirs = branch_directions(&Extended(field), &bp)?;
    let mut out = Vec::with_capacity(4);
    for d in &dirs {
        for sign in [1.0, -1.0] {
            let dir: Vec<f64> = d.iter().map(|v| sign * v).collect();
            let z0: Vec<f64> = bp.iter().zip(&dir).map(|(b, v)| b + h * v).collect();
            out.push(continue_from(field, &z0, &dir, opts)?);
        }
    }
    Ok(out)
}

/// The continuation from z₀ = (x₀, μ₀) in the direction `dir` ∈ ℝⁿ⁺¹, labelled.
fn continue_from<P: ParameterField + ?Sized>(
    field: &P,
    z0: &[f64],
    dir: &[f64],
    opts: &BranchOptions,
) -> Result<Branch, AnalysisError> {
    let n = field.dim();
    let curve = continue_curve(
        &Extended(field),
        z0,
        dir,
        &opts.curve_options(n + 1, &[], &[]),
    )?;
    let (k0, tol) = (opts.known_zero_eigenvalues, opts.stability_tol);
    let mut points = Vec::with_capacity(curve.points.len());
    for p in &curve.points {
        points.push(equilibrium_point(field, &p.x[..n], p.x[n], p.s, k0, tol)?);
    }
    let mut special = Vec::new();
    let mut rejected = Vec::new();
    for sp in &curve.special {
        let (kind, refined) = match sp.kind {
            SpecialKind::Fold { .. } => (
                BifurcationKind::Fold,
                refine_fold(field, &sp.x[..n], sp.x[n]),
            ),
            SpecialKind::BranchPoint => (
                BifurcationKind::BranchPoint,
                refine_branch_point(field, &sp.x[..n], sp.x[n]),
            ),
            SpecialKind::Boundary { .. } => continue,
        };
        match refined {
            Ok(r) => {
                let mut p = equilibrium_point(field, &r.x, r.mu, sp.s, k0, tol)?;
                p.special = Some(Bifurcation {
                    kind,
                    residual: r.residual,
                    omega: None,
                    first_lyapunov: None,
                });
                special.push(p);
            }
            Err(e) => rejected.push(Rejected {
                kind,
                parameter: sp.x[n],
                reason: format!("refinement failed: {e}"),
            }),
        }
    }
    for w in points.windows(2) {
        match hopf_between(field, &w[0], &w[1], k0, tol)? {
            Some(HopfOutcome::Found(p)) => special.push(p),
            Some(HopfOutcome::Rejected(r)) => rejected.push(r),
            None => {}
        }
    }
    Ok(assemble(points, special, rejected, curve.stop))
}

/// Merges the special points into the regular ones by arclength and finds the
/// changes of stability.
pub fn assemble(
    mut points: Vec<BranchPoint>,
    special: Vec<BranchPoint>,
    rejected: Vec<Rejected>,
    stop: crate::continuation::ContinuationStop,
) -> Branch {
    points.extend(special);
    points.sort_by(|a, b| a.s.total_cmp(&b.s));
    Branch {
        stability_changes: stability_changes(&points),
        points,
        rejected,
        stop,
    }
}
