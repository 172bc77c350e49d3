//! Eigenvalues, stability labels and changes of stability along a branch.
//!
//! An equilibrium's unstable count is the number of eigenvalues of F_x with
//! Re λ > tol · max(1, max|λ|) once the `known_zero` eigenvalues of smallest modulus
//! (forced by a symmetry or a continuum of equilibria) are set aside. The Hopf test
//! function is ψ_H = Π_{i<j} (λᵢ + λⱼ) over the remaining eigenvalues, which is
//! the determinant of the bialternate product 2F_x ⊙ I (Govaerts 2000, §4.4.4;
//! Kuznetsov, 3rd ed., §10.2.2): it vanishes at a Hopf point (λ + λ̄ = 0) and at a
//! neutral saddle (real λ, −λ), but not at a simple fold.

use super::field::ParameterField;
use super::types::{BranchPoint, StabilityChange};
use crate::error::AnalysisError;
use crate::stability::{Complex, stability};

/// The eigenvalues of F_x at (x, μ) by decreasing real part, the `known_zero`
/// smallest in modulus removed.
pub fn reduced_eigenvalues<P: ParameterField + ?Sized>(
    f: &P,
    x: &[f64],
    mu: f64,
    known_zero: usize,
) -> Result<Vec<Complex>, AnalysisError> {
    let n = f.dim();
    let mut j = vec![0.0; n * n];
    f.jacobian(x, mu, &mut j);
    let mut ev = stability(&j, n, 1e-12)?.eigenvalues;
    for _ in 0..known_zero.min(ev.len()) {
        let k = (0..ev.len())
            .min_by(|&a, &b| {
                ev[a][0]
                    .hypot(ev[a][1])
                    .total_cmp(&ev[b][0].hypot(ev[b][1]))
            })
            .expect("non-empty");
        ev.remove(k);
    }
    Ok(ev)
}

/// Eigenvalues with Re λ > tol · max(1, max|λ|).
pub fn unstable_count(ev: &[Complex], tol: f64) -> usize {
    let scale = ev.iter().map(|z| z[0].hypot(z[1])).fold(1.0, f64::max);
    ev.iter().filter(|z| z[0] > tol * scale).count()
}

/// ψ_H = Re Π_{i<j} (λᵢ + λⱼ) (real for a real matrix).
pub fn hopf_test(ev: &[Complex]) -> f64 {
    let (mut re, mut im) = (1.0f64, 0.0f64);
    for i in 0..ev.len() {
        for j in i + 1..ev.len() {
            let (a, b) = (ev[i][0] + ev[j][0], ev[i][1] + ev[j][1]);
            (re, im) = (re * a - im * b, re * b + im * a);
        }
    }
    re
}

/// A regular point of a branch of equilibria, with its eigenvalues and label.
pub fn equilibrium_point<P: ParameterField + ?Sized>(
    f: &P,
    x: &[f64],
    mu: f64,
    s: f64,
    known_zero: usize,
    tol: f64,
) -> Result<BranchPoint, AnalysisError> {
    let ev = reduced_eigenvalues(f, x, mu, known_zero)?;
    Ok(BranchPoint {
        parameter: mu,
        x: x.to_vec(),
        s,
        unstable: unstable_count(&ev, tol),
        eigenvalues: ev,
        period: None,
        multipliers: None,
        special: None,
    })
}

/// The changes of the unstable count between consecutive regular points of
/// `points` (sorted by arclength), each with the special point between, if any.
pub fn stability_changes(points: &[BranchPoint]) -> Vec<StabilityChange> {
    let regular: Vec<usize> = (0..points.len())
        .filter(|&i| points[i].special.is_none())
        .collect();
    regular
        .windows(2)
        .filter(|w| points[w[0]].unstable != points[w[1]].unstable)
        .map(|w| StabilityChange {
            before: w[0],
            after: w[1],
            unstable: (points[w[0]].unstable, points[w[1]].unstable),
            special: (w[0] + 1..w[1]).next(),
        })
        .collect()
}
