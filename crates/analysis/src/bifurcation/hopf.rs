//! Hopf points of a branch of equilibria: detection by a sign change of the test
//! function ψ_H between consecutive points ([`super::label::hopf_test`]), a guess by
//! linear interpolation of ψ_H, refinement on the standard augmented system
//! ([`super::defining::refine_hopf`]), the neutral-saddle checks, and l₁.
//!
//! A candidate is rejected (a neutral saddle) if the eigenvalues nearest the
//! imaginary axis at the guess are real, if the refined κ = ω² is not positive, if
//! the refined point has no eigenvalue pair ±iω (within 10⁻⁸ in Re λ relative
//! to max(1, max|λ|), 10⁻⁶ in ω), or if it lies outside the bracketing step.

use nalgebra::{DMatrix, DVector};

use super::defining::refine_hopf;
use super::field::ParameterField;
use super::label::{equilibrium_point, hopf_test, reduced_eigenvalues};
use super::lyapunov::first_lyapunov;
use super::types::{Bifurcation, BifurcationKind, BranchPoint, Rejected};
use crate::error::AnalysisError;
use crate::stability::stability;

/// The result of testing one step for a Hopf point.
pub enum HopfOutcome {
    /// A located Hopf point.
    Found(BranchPoint),
    /// A rejected candidate.
    Rejected(Rejected),
}

fn reject(mu: f64, reason: &str) -> HopfOutcome {
    HopfOutcome::Rejected(Rejected {
        kind: BifurcationKind::Hopf,
        parameter: mu,
        reason: reason.into(),
    })
}

/// v, v₀ and Im² λ (see [`eigenspace`]).
type Eigenspace = (Vec<f64>, Vec<f64>, f64);

/// Unit v and v₀ ⊥ v spanning the real eigenspace of the eigenvalue of F_x nearest
/// the imaginary axis with Im λ > 0, and that eigenvalue's Im²; `None` if all are real.
fn eigenspace(a: &DMatrix<f64>) -> Result<Option<Eigenspace>, AnalysisError> {
    let n = a.nrows();
    let st = stability(a.as_slice(), n, 1e-12)?;
    let scale = st
        .eigenvalues
        .iter()
        .map(|z| z[0].hypot(z[1]))
        .fold(1.0, f64::max);
    let Some(k) = (0..n)
        .filter(|&k| st.eigenvalues[k][1] > 1e-8 * scale)
        .min_by(|&i, &j| {
            st.eigenvalues[i][0]
                .abs()
                .total_cmp(&st.eigenvalues[j][0].abs())
        })
    else {
        return Ok(None);
    };
    let q = &st.eigenvectors[k];
    let re = DVector::from_iterator(n, q.iter().map(|z| z[0]));
    let im = DVector::from_iterator(n, q.iter().map(|z| z[1]));
    // Rotate the phase so that Re q ⊥ Im q: θ = ½ atan2(−2 a·b, |a|² − |b|²).
    let th = 0.5 * (-2.0 * re.dot(&im)).atan2(re.norm_squared() - im.norm_squared());
    let (c, s) = (th.cos(), th.sin());
    let (a2, b2) = (&re * c - &im * s, &re * s + &im * c);
    let (v, v0) = if a2.norm() >= b2.norm() {
        (a2, b2)
    } else {
        (b2, a2)
    };
    let lam = st.eigenvalues[k][1];
    Ok(Some((
        v.normalize().as_slice().to_vec(),
        v0.normalize().as_slice().to_vec(),
        lam * lam,
    )))
}

/// Whether the eigenvalues have a pair ±iω (see the module documentation).
fn has_imaginary_pair(ev: &[[f64; 2]], omega: f64) -> bool {
    let scale = ev.iter().map(|z| z[0].hypot(z[1])).fold(1.0, f64::max);
    ev.iter()
        .any(|z| z[0].abs() <= 1e-8 * scale && (z[1].abs() - omega).abs() <= 1e-6 * scale)
}

/// Tests the step from `a` to `b` (regular points) for a Hopf point.
pub fn hopf_between<P: ParameterField + ?Sized>(
    f: &P,
    a: &BranchPoint,
    b: &BranchPoint,
    known_zero: usize,
    tol: f64,
) -> Result<Option<HopfOutcome>, AnalysisError> {
    let (pa, pb) = (hopf_test(&a.eigenvalues), hopf_test(&b.eigenvalues));
    if (pa > 0.0) == (pb > 0.0) || pa == 0.0 {
        return Ok(None);
    }
    let w = pa / (pa - pb);
    let x: Vec<f64> = a.x.iter().zip(&b.x).map(|(p, q)| p + w * (q - p)).collect();
    let mu = a.parameter + w * (b.parameter - a.parameter);
    let n = f.dim();
    let mut j = vec![0.0; n * n];
    f.jacobian(&x, mu, &mut j);
    let Some((v, v0, kappa)) = eigenspace(&DMatrix::from_column_slice(n, n, &j))? else {
        return Ok(Some(reject(
            mu,
            "the critical eigenvalues are real: a neutral saddle",
        )));
    };
    let r = match refine_hopf(f, &x, mu, &v, &v0, kappa) {
        Ok(r) => r,
        Err(e) => return Ok(Some(reject(mu, &format!("refinement failed: {e}")))),
    };
    let kappa = r.extra[n];
    let (lo, hi) = (a.parameter.min(b.parameter), a.parameter.max(b.parameter));
    let slack = 1e-6 * (1.0 + hi - lo);
    if kappa.is_nan() || kappa <= 0.0 {
        return Ok(Some(reject(
            r.mu,
            "κ = ω² ≤ 0 at the refined point: a neutral saddle",
        )));
    }
    if r.mu < lo - slack || r.mu > hi + slack {
        return Ok(Some(reject(
            r.mu,
            "the refined point left the bracketing step",
        )));
    }
    let omega = kappa.sqrt();
    let ev = reduced_eigenvalues(f, &r.x, r.mu, known_zero)?;
    if !has_imaginary_pair(&ev, omega) {
        return Ok(Some(reject(
            r.mu,
            "no eigenvalue pair ±iω at the refined point",
        )));
    }
    // l₁ is undefined where F_x is singular as well (a zero-Hopf point, such as a
    // branch crossing a family of equilibria): the point is reported without it.
    let l1 = first_lyapunov(f, &r.x, r.mu, omega).ok();
    let mut p = equilibrium_point(f, &r.x, r.mu, a.s + w * (b.s - a.s), known_zero, tol)?;
    p.special = Some(Bifurcation {
        kind: BifurcationKind::Hopf,
        residual: r.residual,
        omega: Some(omega),
        first_lyapunov: l1,
    });
    Ok(Some(HopfOutcome::Found(p)))
}
