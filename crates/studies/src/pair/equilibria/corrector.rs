//! The corrector of the continuation along a family of zeros of F: Gauss–Newton on
//! the consistent overdetermined system
//!
//! ```text
//!   F(y) = 0,      tᵀ(y − x) = h        (4 equations, 3 unknowns),
//! ```
//!
//! where ∂F/∂q has rank 2 along the family with null vector t, so [∂F/∂q; tᵀ] has
//! full column rank and each step is the least-squares solution (SVD); with a zero
//! residual at the solution Gauss–Newton converges quadratically. This is Keller's
//! pseudo-arclength corrector for the underdetermined system of a rank-2 field
//! (Allgower & Georg, *Introduction to Numerical Continuation Methods*, SIAM 2003,
//! ch. 2 and §3.1 on the Moore–Penrose corrector).

use nalgebra::{Matrix4x3, Vector4};

use super::field::{SearchField, norm, singular};

/// Corrector iteration limit.
pub const MAX_CORRECTOR: usize = 10;

/// A corrected point: the zero y, the corrector iterations, |F(y)|.
#[derive(Clone, Copy, Debug)]
pub struct Corrected {
    /// The point.
    pub y: [f64; 3],
    /// Iterations taken.
    pub iterations: usize,
    /// |F(y)|.
    pub residual: f64,
}

/// The point of the family on the hyperplane tᵀ(y − x) = h, from the predictor
/// x + h t; `None` if the corrector does not converge to |F| ≤ `tol`.
pub fn correct<F: SearchField>(
    field: &F,
    x: &[f64; 3],
    t: &[f64; 3],
    h: f64,
    tol: f64,
) -> Option<Corrected> {
    let mut y: [f64; 3] = std::array::from_fn(|k| x[k] + h * t[k]);
    for it in 0..=MAX_CORRECTOR {
        let (f, j) = field.field_and_jacobian(&y);
        let c = (0..3).map(|k| t[k] * (y[k] - x[k])).sum::<f64>() - h;
        let r = Vector4::new(f[0], f[1], f[2], c);
        if !r.iter().all(|v| v.is_finite()) {
            return None;
        }
        if norm(&f) <= tol && c.abs() <= tol * (1.0 + h.abs()) {
            return Some(Corrected {
                y,
                iterations: it,
                residual: norm(&f),
            });
        }
        if it == MAX_CORRECTOR {
            return None;
        }
        let a = Matrix4x3::from_fn(|r, k| if r < 3 { j[r][k] } else { t[k] });
        let delta = a.svd(true, true).solve(&(-r), 1e-14).ok()?;
        for k in 0..3 {
            y[k] += delta[k];
        }
    }
    None
}

/// The unit tangent at a family point: the null vector of ∂F/∂q, oriented along
/// `previous`.
pub fn tangent<F: SearchField>(field: &F, y: &[f64; 3], previous: &[f64; 3]) -> [f64; 3] {
    let (_, j) = field.field_and_jacobian(y);
    let (_, mut t) = singular(&j);
    if (0..3).map(|k| t[k] * previous[k]).sum::<f64>() < 0.0 {
        t = t.map(|v| -v);
    }
    t
}

/// σ₂/max(1, σ₁) of ∂F/∂q at y: small where two families cross (rank 1).
pub fn second_singular<F: SearchField>(field: &F, y: &[f64; 3]) -> f64 {
    let (_, j) = field.field_and_jacobian(y);
    let (s, _) = singular(&j);
    s[1] / s[0].max(1.0)
}
