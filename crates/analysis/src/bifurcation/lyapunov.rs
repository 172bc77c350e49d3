//! The first Lyapunov coefficient of a Hopf point.
//!
//! Kuznetsov, *Elements of Applied Bifurcation Theory*, 3rd ed. (2004), §3.5 (the
//! invariant formula, eq. (3.20)) and §10.2: with A = F_x at the Hopf point,
//! A q = iω q, Aᵀ p = −iω p, normalised by ⟨q, q⟩ = 1 and ⟨p, q⟩ = 1
//! (⟨a, b⟩ = āᵀb),
//!
//! ```text
//! l₁ = 1/(2ω) Re[ ⟨p, C(q,q,q̄)⟩ − 2⟨p, B(q, A⁻¹B(q,q̄))⟩ + ⟨p, B(q̄, (2iωI − A)⁻¹B(q,q))⟩ ]
//! ```
//!
//! B and C are the multilinear forms of [`super::forms`] (differences of the
//! analytic Jacobian). l₁ < 0: supercritical (stable cycles on the side where the
//! equilibrium is unstable); l₁ > 0: subcritical. Its value depends on the
//! normalisation ⟨q, q⟩ = 1; its sign does not.

use nalgebra::{DMatrix, DVector};

use super::field::ParameterField;
use super::forms::{CVec, bilinear, trilinear};
use crate::error::AnalysisError;
use crate::stability::stability;

/// The eigenvector of the n × n column-major `a` whose eigenvalue is closest to `target`.
fn eigenvector(a: &DMatrix<f64>, target: (f64, f64)) -> Result<CVec, AnalysisError> {
    let n = a.nrows();
    let st = stability(a.as_slice(), n, 1e-12)?;
    let dist = |z: &[f64; 2]| (z[0] - target.0).hypot(z[1] - target.1);
    let k = (0..n)
        .min_by(|&i, &j| dist(&st.eigenvalues[i]).total_cmp(&dist(&st.eigenvalues[j])))
        .ok_or(AnalysisError::EigenFailed)?;
    let v = &st.eigenvectors[k];
    Ok((
        DVector::from_iterator(n, v.iter().map(|z| z[0])),
        DVector::from_iterator(n, v.iter().map(|z| z[1])),
    ))
}

/// ⟨a, b⟩ = āᵀ b as (re, im).
fn inner(a: &CVec, b: &CVec) -> (f64, f64) {
    (a.0.dot(&b.0) + a.1.dot(&b.1), a.0.dot(&b.1) - a.1.dot(&b.0))
}

fn conj(a: &CVec) -> CVec {
    (a.0.clone(), -&a.1)
}

fn scale(a: &CVec, (cr, ci): (f64, f64)) -> CVec {
    (&a.0 * cr - &a.1 * ci, &a.0 * ci + &a.1 * cr)
}

fn singular(what: &'static str) -> AnalysisError {
    AnalysisError::BadOption {
        name: what,
        value: 0.0,
        reason: "singular at the Hopf point: not a simple Hopf point",
    }
}

/// (2iωI − A)⁻¹ b, as the real 2n × 2n system [[−A, −2ωI], [2ωI, −A]].
fn solve_shifted(a: &DMatrix<f64>, omega: f64, b: &CVec) -> Result<CVec, AnalysisError> {
    let n = a.nrows();
    let mut m = DMatrix::zeros(2 * n, 2 * n);
    let id = DMatrix::<f64>::identity(n, n) * (2.0 * omega);
    m.view_mut((0, 0), (n, n)).copy_from(&(-a));
    m.view_mut((n, n), (n, n)).copy_from(&(-a));
    m.view_mut((0, n), (n, n)).copy_from(&(-&id));
    m.view_mut((n, 0), (n, n)).copy_from(&id);
    let rhs = DVector::from_iterator(2 * n, b.0.iter().chain(b.1.iter()).copied());
    let s = crate::linalg::solve(&m, &rhs).ok_or_else(|| singular("2iω − A"))?;
    Ok((s.rows(0, n).into_owned(), s.rows(n, n).into_owned()))
}

/// The first Lyapunov coefficient at the Hopf point (x, μ) with frequency ω > 0.
pub fn first_lyapunov<P: ParameterField + ?Sized>(
    f: &P,
    x: &[f64],
    mu: f64,
    omega: f64,
) -> Result<f64, AnalysisError> {
    let n = f.dim();
    let mut j = vec![0.0; n * n];
    f.jacobian(x, mu, &mut j);
    let a = DMatrix::from_column_slice(n, n, &j);
    let q = eigenvector(&a, (0.0, omega))?;
    let norm = (q.0.norm_squared() + q.1.norm_squared()).sqrt();
    let q = (&q.0 / norm, &q.1 / norm);
    let p = eigenvector(&a.transpose(), (0.0, -omega))?;
    // p ← p / conj⟨p, q⟩ makes ⟨p, q⟩ = 1.
    let (sr, si) = inner(&p, &q);
    let d = sr * sr + si * si;
    let p = scale(&p, (sr / d, -si / d));
    let xv = DVector::from_column_slice(x);
    let qb = conj(&q);
    let c = trilinear(f, &xv, mu, &q, &q, &qb);
    let b11 = bilinear(f, &xv, mu, &q, &qb).0;
    let r = crate::linalg::solve(&a, &b11).ok_or_else(|| singular("A"))?;
    let b1 = bilinear(f, &xv, mu, &q, &(r.clone(), DVector::zeros(n)));
    let b20 = bilinear(f, &xv, mu, &q, &q);
    let s = solve_shifted(&a, omega, &b20)?;
    let b2 = bilinear(f, &xv, mu, &qb, &s);
    let total = inner(&p, &c).0 - 2.0 * inner(&p, &b1).0 + inner(&p, &b2).0;
    Ok(total / (2.0 * omega))
}
