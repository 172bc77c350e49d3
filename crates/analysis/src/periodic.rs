//! Periodic orbits: the monodromy matrix, Floquet multipliers with an accuracy check,
//! full-period shooting, and the return-time problem of symmetric orbits.
//!
//! References: E. J. Doedel, *Lecture notes on numerical analysis of nonlinear
//! equations* (2007), §6 (shooting, the phase condition, the trivial multiplier);
//! F. J. Muñoz-Almaraz, E. Freire, J. Galán, E. Doedel & A. Vanderbauwhede,
//! "Continuation of periodic orbits in conservative and Hamiltonian systems",
//! Physica D 181 (2003) 1–38 (families of periodic orbits make the shooting Jacobian
//! singular); J. A. G. Roberts & G. R. W. Quispel, "Chaos and time-reversal
//! symmetry", Phys. Rep. 216 (1992) 63–177 (symmetric orbits of reversible systems:
//! an orbit through the fixed set of a reversor that returns to it is periodic).
//!
//! * [`monodromy`] integrates the variational equations over one period;
//!   [`floquet`] gives its eigenvalues, the error of the trivial multiplier
//!   ‖M f(x₀) − f(x₀)‖/‖f(x₀)‖ (exactly 0 for the exact orbit, as AUTO reports), and
//!   the singular values of M − I, whose near-zeros count the multipliers forced to 1
//!   and whose large ones reveal a Jordan block (period–amplitude shear).
//! * [`shoot`] refines (x₀, T) by Newton on φ_T(x₀) − x₀ = 0 with the phase condition
//!   f(x̂)ᵀ(x₀ − x̂) = 0 (a Poincaré section through the guess x̂). In a family the
//!   Jacobian is rank deficient; each step is the minimal-norm least-squares solution
//!   (SVD with a relative cut-off), which converges to a nearby member of the family
//!   (the normal-flow idea, Allgower & Georg §3.2). Without more, the iterates may
//!   drift along the family (for the twist test model, to the equilibrium at its
//!   centre, a degenerate member): hold a family coordinate fixed (`fixed`), which
//!   makes the solution isolated, as Muñoz-Almaraz et al. recommend.
//! * [`ReturnProblem`] is the half-period problem of symmetric orbits as a [`Map`]:
//!   unknowns (u, τ), start x₀ = e(u) on the fixed set of a reversor, equation
//!   σ(φ_τ(x₀)) = 0 with σ the fixed set's defining function. With k = 0 parameters
//!   Newton finds the half period; with one parameter it is a curve, continued by
//!   [`crate::continue_curve`] (a family of symmetric orbits).

use std::cell::RefCell;

use cohesion_model::{Jacobian, Map};
use nalgebra::{DMatrix, DVector};

use crate::Dop853;
use crate::error::AnalysisError;
use crate::integrate::{IntegrateOptions, Sampling, integrate};
use crate::stability::{Complex, stability};
use crate::variational::Variational;

fn solver(rtol: f64) -> Result<Dop853, AnalysisError> {
    Dop853::with_tolerances(rtol, rtol * 1e-2)
}

/// φ_t(x₀) and its derivative Φ(t) (from the variational equations).
pub fn flow_with_derivative<F: Jacobian + Clone>(
    field: &F,
    x0: &[f64],
    t: f64,
    rtol: f64,
) -> Result<(Vec<f64>, DMatrix<f64>), AnalysisError> {
    let v = Variational::new(field.clone());
    let y0 = v.initial_state(x0);
    let tr = integrate(
        &v,
        &mut solver(rtol)?,
        0.0,
        &y0,
        t,
        &[],
        IntegrateOptions {
            max_steps: 10_000_000,
            sampling: Sampling::Ends,
        },
    )?;
    let (x, phi) = v.split(tr.final_state());
    Ok((x.to_vec(), phi.into_owned()))
}

/// The monodromy matrix of the orbit through `x0` with period `period`, and φ_T(x₀).
pub fn monodromy<F: Jacobian + Clone>(
    field: &F,
    x0: &[f64],
    period: f64,
    rtol: f64,
) -> Result<(Vec<f64>, DMatrix<f64>), AnalysisError> {
    flow_with_derivative(field, x0, period, rtol)
}

/// Floquet analysis of a monodromy matrix.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Floquet {
    /// The multipliers (eigenvalues of M), as (re, im), by decreasing modulus.
    pub multipliers: Vec<Complex>,
    /// ‖M f(x₀) − f(x₀)‖ / ‖f(x₀)‖: the trivial multiplier's accuracy check.
    pub trivial_multiplier_error: f64,
    /// Singular values of M − I, descending.
    pub singular_values_m_minus_i: Vec<f64>,
    /// Number of singular values of M − I below `tol` (multipliers forced to 1 and
    /// not in a Jordan block with a larger one).
    pub neutral_directions: usize,
    /// Size of the largest Jordan block at the multiplier 1 that the ranks allow:
    /// with a multipliers near 1 and g = nullity(M − I) blocks, at most a − g + 1.
    pub jordan_block: usize,
    /// Tolerance to expect on multipliers theory puts at 1: the integration error ε
    /// (estimated by the trivial-multiplier error, floored at 1e-13) split by a
    /// Jordan block of size j as ε^(1/j), times 10.
    pub unit_multiplier_tolerance: f64,
}

/// Floquet analysis of `m` for an orbit with f(x₀) = `f0`; `tol` decides the rank of
/// M − I.
pub fn floquet(m: &DMatrix<f64>, f0: &[f64], tol: f64) -> Result<Floquet, AnalysisError> {
    let n = m.nrows();
    let st = stability(m.as_slice(), n, 1e-300)?;
    let mut mult = st.eigenvalues;
    mult.sort_by(|a, b| b[0].hypot(b[1]).total_cmp(&a[0].hypot(a[1])));
    let f = DVector::from_column_slice(f0);
    let trivial = (m * &f - &f).norm() / f.norm();
    let sv = crate::linalg::svd(m - DMatrix::identity(n, n), false, false)?.singular_values;
    let mut svs: Vec<f64> = sv.iter().copied().collect();
    svs.sort_by(|a, b| b.total_cmp(a));
    // Geometric multiplicity of the multiplier 1: the numerical nullity of M − I.
    let neutral = svs.iter().filter(|&&s| s <= tol).count();
    // Algebraic multiplicity: multipliers within 1e-3 of 1.
    let ones = mult
        .iter()
        .filter(|z| (z[0] - 1.0).hypot(z[1]) < 1e-3)
        .count();
    // With g blocks sharing a eigenvalues, the largest block has at most a − g + 1.
    let jordan = match (ones, neutral) {
        (0, _) => 0,
        (a, 0) => a,
        (a, g) => a.saturating_sub(g.min(a)) + 1,
    };
    let eps = trivial.max(1e-13);
    let j = jordan.max(1) as f64;
    Ok(Floquet {
        multipliers: mult,
        trivial_multiplier_error: trivial,
        singular_values_m_minus_i: svs,
        neutral_directions: neutral,
        jordan_block: jordan,
        unit_multiplier_tolerance: 10.0 * eps.powf(1.0 / j),
    })
}

/// The shooting residual H, the monodromy M and φ_T(x₀) at one iterate.
type ShotEval = (DVector<f64>, DMatrix<f64>, DVector<f64>);
/// A cached evaluation of the return problem: input, value, Jacobian row.
type ReturnCache = Option<(Vec<f64>, f64, Vec<f64>)>;

/// Options of [`shoot`].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct ShootingOptions {
    /// Integration tolerance (default 1e-12).
    pub rtol: f64,
    /// Converged when ‖H‖ is below this (default 1e-10).
    pub tol: f64,
    /// Newton iterations (default 30).
    pub max_iter: usize,
    /// Coordinates of x₀ held at the guess (family coordinates; at most 4).
    pub fixed: [Option<usize>; 4],
}

impl Default for ShootingOptions {
    fn default() -> Self {
        ShootingOptions {
            rtol: 1e-12,
            tol: 1e-10,
            max_iter: 30,
            fixed: [None; 4],
        }
    }
}

/// A refined periodic orbit.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PeriodicOrbit {
    /// A point of the orbit.
    pub x0: Vec<f64>,
    /// The period.
    pub period: f64,
    /// ‖φ_T(x₀) − x₀‖.
    pub residual: f64,
    /// Newton iterations.
    pub iterations: usize,
    /// ‖H‖ at every iterate.
    pub residual_history: Vec<f64>,
    /// Monodromy matrix, column-major.
    pub monodromy: Vec<f64>,
    /// Floquet analysis.
    pub floquet: Floquet,
}

/// Full-period shooting from the guess (`x0`, `t0`) (see the module documentation).
// Long: one Newton loop on (x₀, T) with the bordered monodromy system and its
// convergence checks, in the order of the module documentation.
pub fn shoot<F: Jacobian + Clone>(
    field: &F,
    x0: &[f64],
    t0: f64,
    opts: ShootingOptions,
) -> Result<PeriodicOrbit, AnalysisError> {
    let n = field.dim();
    crate::error::check_finite(0.0, x0)?;
    crate::error::positive("period guess", t0)?;
    let xhat = DVector::from_column_slice(x0);
    let mut fhat = vec![0.0; n];
    field.eval(0.0, x0, &mut fhat);
    let fhat = DVector::from_vec(fhat);
    let fixed: Vec<usize> = opts.fixed.iter().flatten().copied().collect();
    if let Some(&k) = fixed.iter().find(|&&k| k >= n) {
        return Err(AnalysisError::BadOption {
            name: "fixed coordinate",
            value: k as f64,
            reason: "out of range",
        });
    }
    let rows = n + 1 + fixed.len();
    let h_of = |x: &DVector<f64>, t: f64| -> Result<ShotEval, AnalysisError> {
        let (xt, m) = flow_with_derivative(field, x.as_slice(), t, opts.rtol)?;
        let xt = DVector::from_vec(xt);
        let mut h = DVector::zeros(rows);
        h.rows_mut(0, n).copy_from(&(&xt - x));
        h[n] = fhat.dot(&(x - &xhat));
        for (r, &k) in fixed.iter().enumerate() {
            h[n + 1 + r] = x[k] - xhat[k];
        }
        Ok((h, m, xt))
    };
    let (mut x, mut t) = (xhat.clone(), t0);
    let (mut h, mut m, mut xt) = h_of(&x, t)?;
    let mut history = vec![h.norm()];
    let mut iterations = 0;
    while h.norm() > opts.tol {
        if iterations >= opts.max_iter {
            return Err(AnalysisError::NewtonFailed {
                reason: "periodic orbit: iteration limit".into(),
                iterations,
                residual: h.norm(),
                x: x.as_slice().to_vec(),
            });
        }
        let mut fx = vec![0.0; n];
        field.eval(0.0, xt.as_slice(), &mut fx);
        let mut dh = DMatrix::zeros(rows, n + 1);
        dh.view_mut((0, 0), (n, n))
            .copy_from(&(&m - DMatrix::identity(n, n)));
        dh.view_mut((0, n), (n, 1))
            .copy_from(&DVector::from_vec(fx));
        dh.view_mut((n, 0), (1, n)).copy_from(&fhat.transpose());
        for (r, &k) in fixed.iter().enumerate() {
            dh[(n + 1 + r, k)] = 1.0;
        }
        let svd = crate::linalg::svd(dh, true, true)?;
        let cut = 1e-9 * svd.singular_values.max();
        let step = svd
            .solve(&(-&h), cut)
            .map_err(|_| AnalysisError::NewtonFailed {
                reason: "periodic orbit: SVD solve failed".into(),
                iterations,
                residual: h.norm(),
                x: x.as_slice().to_vec(),
            })?;
        let mut lambda = 1.0;
        loop {
            let xn = &x + step.rows(0, n) * lambda;
            let tn = t + step[n] * lambda;
            if tn > 0.0
                && let Ok((hn, mn, xtn)) = h_of(&xn, tn)
                && hn.norm() < (1.0 - 1e-4 * lambda) * h.norm()
            {
                (x, t, h, m, xt) = (xn, tn, hn, mn, xtn);
                break;
            }
            lambda *= 0.5;
            if lambda < 1e-6 {
                return Err(AnalysisError::NewtonFailed {
                    reason: "periodic orbit: line search failed".into(),
                    iterations,
                    residual: h.norm(),
                    x: x.as_slice().to_vec(),
                });
            }
        }
        iterations += 1;
        history.push(h.norm());
    }
    let mut f0 = vec![0.0; n];
    field.eval(0.0, x.as_slice(), &mut f0);
    let fl = floquet(&m, &f0, 1e-6)?;
    Ok(PeriodicOrbit {
        x0: x.as_slice().to_vec(),
        period: t,
        residual: (&xt - &x).norm(),
        iterations,
        residual_history: history,
        monodromy: m.as_slice().to_vec(),
        floquet: fl,
    })
}

/// An embedding of the parameters u into the fixed set: x₀ = e(u) and De(u).
pub type Start<'a> = dyn Fn(&[f64]) -> (Vec<f64>, DMatrix<f64>) + 'a;
/// The fixed set's defining function σ(x) and its gradient.
pub type Section<'a> = dyn Fn(&[f64]) -> (f64, Vec<f64>) + 'a;

/// The return (half-period) problem of symmetric orbits: unknowns (u, τ), equation
/// σ(φ_τ(e(u))) = 0 (see the module documentation).
pub struct ReturnProblem<'a, F> {
    field: F,
    params: usize,
    start: &'a Start<'a>,
    section: &'a Section<'a>,
    rtol: f64,
    cache: RefCell<ReturnCache>,
}

impl<'a, F: Jacobian + Clone> ReturnProblem<'a, F> {
    /// The problem for `field` with `params` parameters.
    pub fn new(
        field: F,
        params: usize,
        start: &'a Start<'a>,
        section: &'a Section<'a>,
        rtol: f64,
    ) -> Self {
        ReturnProblem {
            field,
            params,
            start,
            section,
            rtol,
            cache: RefCell::new(None),
        }
    }

    fn compute(&self, z: &[f64]) -> (f64, Vec<f64>) {
        if let Some((zz, g, j)) = self.cache.borrow().as_ref()
            && zz == z
        {
            return (*g, j.clone());
        }
        let k = self.params;
        let (x0, de) = (self.start)(&z[..k]);
        let tau = z[k];
        let res = if tau > 0.0 {
            flow_with_derivative(&self.field, &x0, tau, self.rtol).ok()
        } else {
            None
        };
        let (g, jac) = match res {
            Some((xt, phi)) => {
                let (s, grad) = (self.section)(&xt);
                let grad = DVector::from_vec(grad);
                let mut f = vec![0.0; xt.len()];
                self.field.eval(0.0, &xt, &mut f);
                let mut jac: Vec<f64> = (grad.transpose() * &phi * &de).iter().copied().collect();
                jac.push(grad.dot(&DVector::from_vec(f)));
                (s, jac)
            }
            None => (f64::NAN, vec![f64::NAN; k + 1]),
        };
        *self.cache.borrow_mut() = Some((z.to_vec(), g, jac.clone()));
        (g, jac)
    }
}

impl<F: Jacobian + Clone> Map for ReturnProblem<'_, F> {
    fn inputs(&self) -> usize {
        self.params + 1
    }
    fn outputs(&self) -> usize {
        1
    }
    fn eval(&self, z: &[f64], g: &mut [f64]) {
        g[0] = self.compute(z).0;
    }
    fn jacobian(&self, z: &[f64], jac: &mut [f64]) {
        jac.copy_from_slice(&self.compute(z).1);
    }
}
