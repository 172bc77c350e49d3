//! Relative periodic orbits of a field with a one-parameter symmetry group:
//! φ_T(x₀) = g_φ x₀ (periodic in the quotient by the group; in the lab, a drift by
//! g_φ per period), by full-period shooting with the shift φ as an unknown.
//!
//! References: D. Viswanath, "Recurrent motions within plane Couette turbulence",
//! J. Fluid Mech. 580 (2007) 339–358 (Newton for relative periodic orbits with the
//! group shift as an unknown); N. B. Budanur, D. Borrero-Echeverry & P. Cvitanović,
//! "Periodic orbit analysis of a system with continuous symmetry", Chaos 25 (2015)
//! 073112 (Floquet multipliers of the reduced return map g_{−φ} ∘ φ_T); the shooting
//! and phase condition as in [`crate::periodic`] (Doedel).
//!
//! Unknowns (x₀, T, φ); equations
//!
//! ```text
//!   φ_T(x₀) − g_φ x₀ = 0,   f(x̂)ᵀ(x₀ − x̂) = 0 (phase),   (L x̂)ᵀ(x₀ − x̂) = 0 (slice),
//! ```
//!
//! with Jacobian [Φ(T) − g_φ, f(φ_T(x₀)), −L g_φ x₀] over the two condition rows
//! (for a linear group with generator L, d/dφ g_φ x = L g_φ x). Each Newton step is
//! the minimal-norm least-squares solution (SVD), as in [`crate::periodic::shoot`], so
//! first integrals and families (which make the Jacobian rank deficient) are handled.
//! The Floquet multipliers are those of M = g_{−φ} Φ(T), the linearised return map in
//! the co-moving frame; 1 appears for the flow direction, for the group direction,
//! and for every first integral.

use cohesion_model::{Jacobian, OneParameterSymmetry};
use nalgebra::{DMatrix, DVector};

use crate::error::AnalysisError;
use crate::periodic::{Floquet, ShootingOptions, floquet, flow_with_derivative};

/// A refined relative periodic orbit.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct RelativePeriodicOrbit {
    /// A point of the orbit.
    pub x0: Vec<f64>,
    /// The period T.
    pub period: f64,
    /// The group shift φ: φ_T(x₀) = g_φ x₀.
    pub shift: f64,
    /// ‖φ_T(x₀) − g_φ x₀‖.
    pub residual: f64,
    /// Newton iterations.
    pub iterations: usize,
    /// ‖H‖ at every iterate.
    pub residual_history: Vec<f64>,
    /// g_{−φ} Φ(T), column-major.
    pub monodromy: Vec<f64>,
    /// Floquet analysis of g_{−φ} Φ(T).
    pub floquet: Floquet,
}

/// Shoots from the guess (`x0`, `t0`, `phi0`); `opts.fixed` holds coordinates of x₀
/// at the guess (family coordinates).
// Long: one Newton iteration on (x₀, T, φ) with its bordered Jacobian assembled in
// place; split, the shared monodromy and phase derivatives would be passed around.
pub fn shoot_relative<F: Jacobian + OneParameterSymmetry + Clone>(
    field: &F,
    x0: &[f64],
    t0: f64,
    phi0: f64,
    opts: ShootingOptions,
) -> Result<RelativePeriodicOrbit, AnalysisError> {
    let n = field.dim();
    crate::error::check_finite(0.0, x0)?;
    crate::error::positive("period guess", t0)?;
    let xhat = DVector::from_column_slice(x0);
    let mut buf = vec![0.0; n];
    field.eval(0.0, x0, &mut buf);
    let fhat = DVector::from_column_slice(&buf);
    field.generator(x0, &mut buf);
    let lhat = DVector::from_column_slice(&buf);
    let fixed: Vec<usize> = opts.fixed.iter().flatten().copied().collect();
    let rows = n + 2 + fixed.len();
    let act = |phi: f64, x: &DVector<f64>| {
        let mut out = vec![0.0; n];
        field.act(phi, x.as_slice(), &mut out);
        DVector::from_vec(out)
    };
    // g_φ as a matrix (columns: images of the unit vectors; the group is linear).
    let group_matrix = |phi: f64| {
        DMatrix::from_fn(n, n, |r, c| {
            let mut e = DVector::zeros(n);
            e[c] = 1.0;
            act(phi, &e)[r]
        })
    };
    type Eval = (DVector<f64>, DMatrix<f64>, DVector<f64>);
    let h_of = |x: &DVector<f64>, t: f64, phi: f64| -> Result<Eval, AnalysisError> {
        let (xt, m) = flow_with_derivative(field, x.as_slice(), t, opts.rtol)?;
        let xt = DVector::from_vec(xt);
        let mut h = DVector::zeros(rows);
        h.rows_mut(0, n).copy_from(&(&xt - act(phi, x)));
        h[n] = fhat.dot(&(x - &xhat));
        h[n + 1] = lhat.dot(&(x - &xhat));
        for (r, &k) in fixed.iter().enumerate() {
            h[n + 2 + r] = x[k] - xhat[k];
        }
        Ok((h, m, xt))
    };
    let fail = |reason: &str, iterations: usize, h: &DVector<f64>, x: &DVector<f64>| {
        AnalysisError::NewtonFailed {
            reason: format!("relative periodic orbit: {reason}"),
            iterations,
            residual: h.norm(),
            x: x.as_slice().to_vec(),
        }
    };
    let (mut x, mut t, mut phi) = (xhat.clone(), t0, phi0);
    let (mut h, mut m, mut xt) = h_of(&x, t, phi)?;
    let mut history = vec![h.norm()];
    let mut iterations = 0;
    while h.norm() > opts.tol {
        if iterations >= opts.max_iter {
            return Err(fail("iteration limit", iterations, &h, &x));
        }
        let mut fx = vec![0.0; n];
        field.eval(0.0, xt.as_slice(), &mut fx);
        let gx = act(phi, &x);
        let mut lgx = vec![0.0; n];
        field.generator(gx.as_slice(), &mut lgx);
        let mut dh = DMatrix::zeros(rows, n + 2);
        dh.view_mut((0, 0), (n, n))
            .copy_from(&(&m - group_matrix(phi)));
        dh.view_mut((0, n), (n, 1))
            .copy_from(&DVector::from_vec(fx));
        dh.view_mut((0, n + 1), (n, 1))
            .copy_from(&(-DVector::from_vec(lgx)));
        dh.view_mut((n, 0), (1, n)).copy_from(&fhat.transpose());
        dh.view_mut((n + 1, 0), (1, n)).copy_from(&lhat.transpose());
        for (r, &k) in fixed.iter().enumerate() {
            dh[(n + 2 + r, k)] = 1.0;
        }
        let svd = crate::linalg::svd(dh, true, true)?;
        let cut = 1e-9 * svd.singular_values.max();
        let step = svd
            .solve(&(-&h), cut)
            .map_err(|_| fail("SVD solve failed", iterations, &h, &x))?;
        let mut lambda = 1.0;
        loop {
            let xn = &x + step.rows(0, n) * lambda;
            let tn = t + step[n] * lambda;
            let pn = phi + step[n + 1] * lambda;
            if tn > 0.0
                && let Ok((hn, mn, xtn)) = h_of(&xn, tn, pn)
                && hn.norm() < (1.0 - 1e-4 * lambda) * h.norm()
            {
                (x, t, phi, h, m, xt) = (xn, tn, pn, hn, mn, xtn);
                break;
            }
            lambda *= 0.5;
            if lambda < 1e-6 {
                return Err(fail("line search failed", iterations, &h, &x));
            }
        }
        iterations += 1;
        history.push(h.norm());
    }
    let mrel = group_matrix(-phi) * &m;
    let mut f0 = vec![0.0; n];
    field.eval(0.0, x.as_slice(), &mut f0);
    let fl = floquet(&mrel, &f0, 1e-6)?;
    Ok(RelativePeriodicOrbit {
        x0: x.as_slice().to_vec(),
        period: t,
        shift: phi,
        residual: (&xt - act(phi, &x)).norm(),
        iterations,
        residual_history: history,
        monodromy: mrel.as_slice().to_vec(),
        floquet: fl,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problems::TwoOscillators;

    /// Two Stuart–Landau oscillators with frequencies ω₁ ≠ ω₂ under the diagonal S¹:
    /// the torus |z₁|² = |z₂|² = μ is a relative periodic orbit with period
    /// T = 2π/|ω₂ − ω₁|, shift ω₁T (mod 2π), and multipliers 1, 1 (flow, group) and
    /// e^{−2μT} twice (the amplitudes).
    #[test]
    fn two_oscillators_relative_orbit() {
        let p = TwoOscillators {
            mu: 0.5,
            omega1: 1.0,
            omega2: 1.6,
        };
        let r = 0.5f64.sqrt();
        let guess = [r * 1.05, 0.0, 0.1, r * 0.95];
        let o = shoot_relative(&p, &guess, 10.0, 10.0, ShootingOptions::default()).unwrap();
        let t = 2.0 * std::f64::consts::PI / 0.6;
        assert!((o.period - t).abs() < 1e-9, "T = {}", o.period);
        let wrapped = (o.shift - t).rem_euclid(2.0 * std::f64::consts::PI);
        let wrapped = wrapped.min(2.0 * std::f64::consts::PI - wrapped);
        assert!(wrapped < 1e-8, "shift {} vs ω₁T = {t}", o.shift);
        let mut moduli: Vec<f64> = o
            .floquet
            .multipliers
            .iter()
            .map(|z| z[0].hypot(z[1]))
            .collect();
        moduli.sort_by(|a, b| b.total_cmp(a));
        let decay = (-2.0 * 0.5 * t).exp();
        assert!((moduli[0] - 1.0).abs() < 1e-7 && (moduli[1] - 1.0).abs() < 1e-7);
        assert!((moduli[2] - decay).abs() < 1e-9 && (moduli[3] - decay).abs() < 1e-9);
    }
}
