//! Defining systems of codimension-one points of equilibria, solved by Newton's
//! method (Jacobians by central differences, [`super::forms::FdMap`]).
//!
//! * Fold, the minimally augmented system (Govaerts, *Numerical Methods for
//!   Bifurcations of Dynamical Equilibria*, SIAM 2000, §4.1; Kuznetsov, *Elements of
//!   Applied Bifurcation Theory*, 3rd ed., §10.2.1): unknowns (x, μ),
//!   F(x, μ) = 0, g(x, μ) = 0, where g solves the bordered system
//!   [[F_x, b], [cᵀ, 0]] (v, g) = (0, 1), with b, c the left and right singular
//!   vectors of the smallest singular value of F_x at the guess. g vanishes exactly
//!   where F_x is singular, and the system is regular at a quadratic fold.
//! * Hopf, the standard augmented system (Kuznetsov §10.2.2; Roose & Hlavacek
//!   1985): unknowns (x, μ, v, κ), F = 0, (F_x² + κI) v = 0, vᵀv = 1, vᵀv₀ = 0,
//!   with v₀ ⊥ v in the guessed two-dimensional eigenspace. At a Hopf point κ = ω²
//!   > 0; κ < 0 is a neutral saddle (real λ and −λ), which the caller rejects.
//! * Branch point, Moore's system (G. Moore, SIAM J. Numer. Anal. 17 (1980) 567–576;
//!   Govaerts §3.3): unknowns (x, μ, φ, β), F + βφ = 0, F_xᵀφ = 0, φᵀF_μ = 0,
//!   φᵀφ = 1: regular at a simple branch point, where β = 0.

use nalgebra::{DMatrix, DVector};

use super::field::ParameterField;
use super::forms::FdMap;
use crate::error::AnalysisError;
use crate::newton::{NewtonOptions, newton};

/// F, F_x and F_μ at (x, μ).
pub fn derivatives<P: ParameterField + ?Sized>(
    f: &P,
    x: &[f64],
    mu: f64,
) -> (DVector<f64>, DMatrix<f64>, DVector<f64>) {
    let n = f.dim();
    let (mut v, mut j, mut d) = (vec![0.0; n], vec![0.0; n * n], vec![0.0; n]);
    f.eval(x, mu, &mut v);
    f.jacobian(x, mu, &mut j);
    f.parameter_derivative(x, mu, &mut d);
    (
        DVector::from_vec(v),
        DMatrix::from_column_slice(n, n, &j),
        DVector::from_vec(d),
    )
}

/// A refined point: the unknowns of its defining system and the final residual.
pub struct Refined {
    /// The state.
    pub x: Vec<f64>,
    /// The parameter.
    pub mu: f64,
    /// Extra unknowns (Hopf: v then κ; branch point: φ then β; fold: none).
    pub extra: Vec<f64>,
    /// |residual| of the defining system.
    pub residual: f64,
}

fn solve_system<R: Fn(&[f64]) -> Vec<f64>>(
    n: usize,
    residual: R,
    z0: Vec<f64>,
) -> Result<Refined, AnalysisError> {
    let m = FdMap {
        inputs: z0.len(),
        outputs: z0.len(),
        residual,
    };
    let opts = NewtonOptions {
        residual_tol: 1e-13,
        max_iter: 40,
        ..NewtonOptions::default()
    };
    let rep = newton(&m, &z0, opts)?;
    Ok(Refined {
        x: rep.x[..n].to_vec(),
        mu: rep.x[n],
        extra: rep.x[n + 1..].to_vec(),
        residual: rep.residual(),
    })
}

/// Refines a fold from the guess (x, μ).
pub fn refine_fold<P: ParameterField + ?Sized>(
    f: &P,
    x: &[f64],
    mu: f64,
) -> Result<Refined, AnalysisError> {
    let n = f.dim();
    let (_, a, _) = derivatives(f, x, mu);
    let svd = crate::linalg::svd(a, true, true)?;
    let k = (0..n)
        .min_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]))
        .ok_or(AnalysisError::EigenFailed)?;
    let b = svd.u.as_ref().expect("U computed").column(k).into_owned();
    let c = svd.v_t.as_ref().expect("V computed").row(k).transpose();
    let residual = move |z: &[f64]| -> Vec<f64> {
        let (fv, a, _) = derivatives(f, &z[..n], z[n]);
        let mut m = DMatrix::zeros(n + 1, n + 1);
        m.view_mut((0, 0), (n, n)).copy_from(&a);
        m.view_mut((0, n), (n, 1)).copy_from(&b);
        m.view_mut((n, 0), (1, n)).copy_from(&c.transpose());
        let mut e = DVector::zeros(n + 1);
        e[n] = 1.0;
        let g = crate::linalg::solve(&m, &e).map_or(f64::NAN, |s| s[n]);
        fv.iter().copied().chain(std::iter::once(g)).collect()
    };
    let mut z0 = x.to_vec();
    z0.push(mu);
    solve_system(n, residual, z0)
}

/// Refines a Hopf point from the guess (x, μ) with eigenspace vectors v (unit) and
/// v₀ ⊥ v, and κ ≈ ω².
pub fn refine_hopf<P: ParameterField + ?Sized>(
    f: &P,
    x: &[f64],
    mu: f64,
    v: &[f64],
    v0: &[f64],
    kappa: f64,
) -> Result<Refined, AnalysisError> {
    let n = f.dim();
    let v0 = DVector::from_column_slice(v0);
    let residual = move |z: &[f64]| -> Vec<f64> {
        let (fv, a, _) = derivatives(f, &z[..n], z[n]);
        let v = DVector::from_column_slice(&z[n + 1..2 * n + 1]);
        let kappa = z[2 * n + 1];
        let w = &a * (&a * &v) + &v * kappa;
        let mut r: Vec<f64> = fv.iter().chain(w.iter()).copied().collect();
        r.push(v.dot(&v) - 1.0);
        r.push(v.dot(&v0));
        r
    };
    let mut z0 = x.to_vec();
    z0.push(mu);
    z0.extend_from_slice(v);
    z0.push(kappa);
    solve_system(n, residual, z0)
}

/// Refines a branch point from the guess (x, μ).
pub fn refine_branch_point<P: ParameterField + ?Sized>(
    f: &P,
    x: &[f64],
    mu: f64,
) -> Result<Refined, AnalysisError> {
    let n = f.dim();
    let (_, a, d) = derivatives(f, x, mu);
    // φ: the left singular vector of the smallest singular value of [F_x | F_μ].
    let mut ext = DMatrix::zeros(n, n + 1);
    ext.view_mut((0, 0), (n, n)).copy_from(&a);
    ext.set_column(n, &d);
    let svd = crate::linalg::svd(ext, true, false)?;
    let k = (0..n)
        .min_by(|&i, &j| svd.singular_values[i].total_cmp(&svd.singular_values[j]))
        .ok_or(AnalysisError::EigenFailed)?;
    let phi = svd.u.as_ref().expect("U computed").column(k).into_owned();
    let residual = move |z: &[f64]| -> Vec<f64> {
        let (fv, a, d) = derivatives(f, &z[..n], z[n]);
        let phi = DVector::from_column_slice(&z[n + 1..2 * n + 1]);
        let beta = z[2 * n + 1];
        let r1 = fv + &phi * beta;
        let r2 = a.transpose() * &phi;
        let mut r: Vec<f64> = r1.iter().chain(r2.iter()).copied().collect();
        r.push(phi.dot(&d));
        r.push(phi.dot(&phi) - 1.0);
        r
    };
    let mut z0 = x.to_vec();
    z0.push(mu);
    z0.extend(phi.iter());
    z0.push(0.0);
    solve_system(n, residual, z0)
}
