//! Linear stability of an equilibrium: eigenvalues and eigenvectors of the Jacobian
//! (faer's non-symmetric eigen-decomposition: Hessenberg reduction and the shifted
//! QR algorithm, Golub & Van Loan, *Matrix Computations*, 4th ed., §7.5), classified
//! by the signs of the real parts.
//!
//! Eigenvalues with |Re λ| ≤ `tol` · max(1, max |λ|) count as neutral: a continuum of
//! equilibria forces one zero eigenvalue per dimension of the continuum, and a
//! reversible system pairs λ with −λ at symmetric equilibria.

use crate::error::AnalysisError;

/// A complex number as (re, im), the form written to JSON.
pub type Complex = [f64; 2];

/// Eigen-analysis of a Jacobian.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Stability {
    /// Eigenvalues, sorted by decreasing real part.
    pub eigenvalues: Vec<Complex>,
    /// Unit eigenvectors (columns, same order), complex entries.
    pub eigenvectors: Vec<Vec<Complex>>,
    /// Eigenvalues with positive real part.
    pub unstable: usize,
    /// Eigenvalues with negative real part.
    pub stable: usize,
    /// Eigenvalues with (numerically) zero real part and zero imaginary part.
    pub zero: usize,
    /// Eigenvalues with zero real part and non-zero imaginary part.
    pub imaginary: usize,
    /// `"saddle"`, `"stable node"`, `"stable focus"`, `"unstable node"`,
    /// `"unstable focus"`, `"centre"` or `"degenerate"`, for the non-zero eigenvalues.
    pub class: String,
}

/// Eigen-decomposes the column-major `n × n` matrix `jac` and classifies it.
pub fn stability(jac: &[f64], n: usize, tol: f64) -> Result<Stability, AnalysisError> {
    if jac.len() != n * n {
        return Err(AnalysisError::DimensionMismatch {
            got: jac.len(),
            expected: n * n,
        });
    }
    crate::error::check_finite(0.0, jac)?;
    let a = faer::Mat::<f64>::from_fn(n, n, |i, j| jac[i + n * j]);
    let eig = a.eigen().map_err(|_| AnalysisError::EigenFailed)?;
    let (s, u) = (eig.S(), eig.U());
    let vals = s.column_vector();
    let mut idx: Vec<usize> = (0..n).collect();
    idx.sort_by(|&p, &q| {
        vals[q]
            .re
            .total_cmp(&vals[p].re)
            .then(vals[q].im.total_cmp(&vals[p].im))
    });
    let scale = (0..n).map(|k| vals[k].norm()).fold(1.0f64, f64::max);
    let (mut unstable, mut stable, mut zero, mut imaginary) = (0, 0, 0, 0);
    let mut complex_nonzero = false;
    for k in 0..n {
        let (re, im) = (vals[k].re, vals[k].im);
        if re > tol * scale {
            unstable += 1;
        } else if re < -tol * scale {
            stable += 1;
        } else if im.abs() > tol * scale {
            imaginary += 1;
        } else {
            zero += 1;
        }
        if im.abs() > tol * scale && re.abs() > tol * scale {
            complex_nonzero = true;
        }
    }
    let kind = |s: &str| format!("{s} {}", if complex_nonzero { "focus" } else { "node" });
    let class = match (unstable > 0, stable > 0, imaginary > 0) {
        (true, true, _) => "saddle".to_string(),
        (false, true, false) => kind("stable"),
        (true, false, false) => kind("unstable"),
        (false, false, true) => "centre".to_string(),
        (false, false, false) => "degenerate".to_string(),
        _ => "non-hyperbolic".to_string(),
    };
    Ok(Stability {
        eigenvalues: idx.iter().map(|&k| [vals[k].re, vals[k].im]).collect(),
        eigenvectors: idx
            .iter()
            .map(|&k| {
                let norm = (0..n).map(|i| u[(i, k)].norm_sqr()).sum::<f64>().sqrt();
                (0..n)
                    .map(|i| [u[(i, k)].re / norm, u[(i, k)].im / norm])
                    .collect()
            })
            .collect(),
        unstable,
        stable,
        zero,
        imaginary,
        class,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn saddle_with_a_zero_eigenvalue() {
        // diag(2, 0, −3) in a rotated basis is still a saddle with one zero eigenvalue.
        let j = [2.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, -3.0];
        let s = stability(&j, 3, 1e-10).unwrap();
        assert_eq!((s.unstable, s.stable, s.zero), (1, 1, 1));
        assert_eq!(s.class, "saddle");
        assert_eq!(s.eigenvalues[0], [2.0, 0.0]);
    }

    #[test]
    fn centre_and_focus() {
        let c = stability(&[0.0, -1.0, 1.0, 0.0], 2, 1e-10).unwrap();
        assert_eq!(c.class, "centre");
        assert!((c.eigenvalues[0][1].abs() - 1.0).abs() < 1e-14);
        let f = stability(&[-0.1, -1.0, 1.0, -0.1], 2, 1e-10).unwrap();
        assert_eq!(f.class, "stable focus");
    }
}
