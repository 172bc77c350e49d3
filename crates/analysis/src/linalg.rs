//! Small dense linear algebra for the nonlinear solvers (nalgebra): solves with a
//! singularity test, determinants and null vectors. Eigen-decompositions, which
//! nalgebra lacks for non-symmetric matrices, are in [`crate::stability`](mod@crate::stability) (faer).

use cohesion_model::Map;
use nalgebra::{DMatrix, DVector, SVD};

use crate::AnalysisError;

/// Relative pivot size below which a matrix counts as singular.
pub const SINGULAR_RCOND: f64 = 1e-14;

/// The Jacobian of `map` at `x` as a matrix.
pub fn jacobian_matrix<M: Map + ?Sized>(map: &M, x: &[f64]) -> DMatrix<f64> {
    let (m, n) = (map.outputs(), map.inputs());
    let mut j = vec![0.0; m * n];
    map.jacobian(x, &mut j);
    DMatrix::from_column_slice(m, n, &j)
}

/// The singular value decomposition of `a` (with U and/or Vᵀ), or
/// [`AnalysisError::NonFinite`] if an entry is not finite: nalgebra's SVD panics on
/// NaN, which a failed integration upstream (a Jacobian of NaN) would otherwise
/// reach.
pub fn svd(
    a: DMatrix<f64>,
    u: bool,
    v_t: bool,
) -> Result<SVD<f64, nalgebra::Dyn, nalgebra::Dyn>, AnalysisError> {
    if let Some(component) = a.iter().position(|x| !x.is_finite()) {
        return Err(AnalysisError::NonFinite {
            t: f64::NAN,
            component,
        });
    }
    Ok(a.svd(u, v_t))
}

/// Solves `a x = b` by LU with full pivoting; `None` if the smallest pivot is below
/// [`SINGULAR_RCOND`] times the largest (numerically singular).
pub fn solve(a: &DMatrix<f64>, b: &DVector<f64>) -> Option<DVector<f64>> {
    let lu = a.clone().full_piv_lu();
    let u = lu.u();
    let (mut lo, mut hi) = (f64::INFINITY, 0.0f64);
    for i in 0..u.nrows().min(u.ncols()) {
        lo = lo.min(u[(i, i)].abs());
        hi = hi.max(u[(i, i)].abs());
    }
    if !(hi > 0.0 && lo > SINGULAR_RCOND * hi) {
        return None;
    }
    lu.solve(b).filter(|x| x.iter().all(|v| v.is_finite()))
}

/// Unit null vector of an (n − 1) × n matrix of full rank (the right singular vector
/// of its smallest singular value); an error if the matrix is not finite.
pub fn null_vector(j: &DMatrix<f64>) -> Result<DVector<f64>, AnalysisError> {
    let n = j.ncols();
    let mut sq = DMatrix::zeros(n, n);
    sq.view_mut((0, 0), (j.nrows(), n)).copy_from(j);
    let svd = svd(sq, false, true)?;
    let v_t = svd.v_t.expect("SVD computed with V");
    let k = (0..n)
        .min_by(|&a, &b| svd.singular_values[a].total_cmp(&svd.singular_values[b]))
        .expect("n > 0");
    Ok(v_t.row(k).transpose().normalize())
}

/// The augmented matrix `[J; tᵀ]` of pseudo-arclength continuation.
pub fn bordered(j: &DMatrix<f64>, t: &DVector<f64>) -> DMatrix<f64> {
    let (m, n) = j.shape();
    let mut a = DMatrix::zeros(m + 1, n);
    a.view_mut((0, 0), (m, n)).copy_from(j);
    a.row_mut(m).copy_from(&t.transpose());
    a
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn null_vector_of_a_row() {
        let j = DMatrix::from_row_slice(1, 2, &[3.0, 4.0]);
        let v = null_vector(&j).unwrap();
        assert!((j * &v)[0].abs() < 1e-14 && (v.norm() - 1.0).abs() < 1e-14);
    }

    #[test]
    fn singular_matrices_are_refused() {
        let a = DMatrix::from_row_slice(2, 2, &[1.0, 2.0, 2.0, 4.0]);
        assert!(solve(&a, &DVector::from_vec(vec![1.0, 1.0])).is_none());
        let b = DMatrix::from_row_slice(2, 2, &[2.0, 1.0, 1.0, 3.0]);
        let x = solve(&b, &DVector::from_vec(vec![3.0, 5.0])).unwrap();
        assert!((x[0] - 0.8).abs() < 1e-15 && (x[1] - 1.4).abs() < 1e-15);
    }
}
