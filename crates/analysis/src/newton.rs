//! Newton's method for square systems G(x) = 0, globalised by backtracking on the
//! residual norm (damped Newton with the Armijo condition).
//!
//! Reference: J. E. Dennis & R. B. Schnabel, *Numerical Methods for Unconstrained
//! Optimization and Nonlinear Equations*, SIAM 1996, §6.3 (Algorithm A6.3.1, line
//! search with backtracking) and §6.5; P. Deuflhard, *Newton Methods for Nonlinear
//! Problems*, Springer 2004, §3.1 (damping).
//!
//! Each iteration solves J δ = −G(x) and takes the largest λ ∈ {1, ½, ¼, …} with
//! |G(x + λδ)| ≤ (1 − 10⁻⁴ λ)|G(x)|. It stops when |G| ≤ `residual_tol`, or when the
//! step is below `step_tol` (1 + |x|) with |G| ≤ √`residual_tol` (converged to the
//! attainable accuracy); it fails on a singular Jacobian, a failed line search or
//! the iteration limit, returning the history in the error.
//!
//! Written here because argmin 0.11 has no solver for square nonlinear systems (its
//! `Newton` is a minimiser needing a Hessian, and `GaussNewton` forms an explicit
//! inverse of JᵀJ, squaring the condition number).

use cohesion_model::Map;
use nalgebra::DVector;

use crate::error::AnalysisError;
use crate::linalg::{jacobian_matrix, solve};
use crate::solver::{Solver, run};

/// Options of [`newton`].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct NewtonOptions {
    /// Converged when the 2-norm of G is at most this (default 1e-12).
    pub residual_tol: f64,
    /// Relative step size that counts as converged (default 1e-15).
    pub step_tol: f64,
    /// Iteration limit (default 50).
    pub max_iter: usize,
    /// Smallest damping factor tried (default 2⁻²⁰).
    pub min_damping: f64,
}

impl Default for NewtonOptions {
    fn default() -> Self {
        NewtonOptions {
            residual_tol: 1e-12,
            step_tol: 1e-15,
            max_iter: 50,
            min_damping: 1.0 / (1u32 << 20) as f64,
        }
    }
}

/// Why Newton's method stopped.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum NewtonStop {
    /// |G| below the residual tolerance.
    Converged,
    /// The step fell below the step tolerance with a small residual.
    StepConverged,
    /// The Jacobian is numerically singular.
    SingularJacobian,
    /// No damping factor reduced the residual.
    LineSearchFailed,
    /// The iteration limit was reached.
    MaxIterations,
}

/// `converged`, `the Jacobian is singular`, …
impl std::fmt::Display for NewtonStop {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(match self {
            NewtonStop::Converged => "converged",
            NewtonStop::StepConverged => "the step converged",
            NewtonStop::SingularJacobian => "the Jacobian is numerically singular",
            NewtonStop::LineSearchFailed => "no damping factor reduced the residual",
            NewtonStop::MaxIterations => "the iteration limit was reached",
        })
    }
}

impl NewtonStop {
    /// Whether this is a success.
    pub fn converged(self) -> bool {
        matches!(self, NewtonStop::Converged | NewtonStop::StepConverged)
    }
}

/// The result of Newton's method: the iterate, the convergence history and the
/// reason for stopping.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct NewtonReport {
    /// Final iterate.
    pub x: Vec<f64>,
    /// Iterations taken.
    pub iterations: usize,
    /// |G| at every iterate, starting with the initial guess.
    pub residuals: Vec<f64>,
    /// Damping factor of every step.
    pub damping: Vec<f64>,
    /// Why it stopped.
    pub stop: NewtonStop,
}

impl NewtonReport {
    /// Final residual norm.
    pub fn residual(&self) -> f64 {
        *self
            .residuals
            .last()
            .expect("at least the initial residual")
    }
}

/// Newton's method as a [`Solver`].
#[derive(Clone, Copy, Debug, Default)]
pub struct Newton {
    /// Tolerances and limits.
    pub options: NewtonOptions,
}

/// Iteration state of [`Newton`].
#[derive(Clone, Debug)]
pub struct NewtonState {
    x: DVector<f64>,
    g: DVector<f64>,
    residuals: Vec<f64>,
    damping: Vec<f64>,
}

fn eval<M: Map + ?Sized>(map: &M, x: &DVector<f64>) -> DVector<f64> {
    let mut g = DVector::zeros(map.outputs());
    map.eval(x.as_slice(), g.as_mut_slice());
    g
}

impl<M: Map + ?Sized> Solver<M> for Newton {
    type State = NewtonState;
    type Stop = NewtonStop;

    fn next_iter(
        &mut self,
        map: &M,
        s: &mut NewtonState,
    ) -> Result<Option<NewtonStop>, AnalysisError> {
        let norm = s.g.norm();
        if norm <= self.options.residual_tol {
            polish(map, s);
            return Ok(Some(NewtonStop::Converged));
        }
        let j = jacobian_matrix(map, s.x.as_slice());
        let Some(delta) = solve(&j, &(-&s.g)) else {
            return Ok(Some(NewtonStop::SingularJacobian));
        };
        let mut lambda = 1.0;
        loop {
            let trial = &s.x + &delta * lambda;
            let g = eval(map, &trial);
            let gn = g.norm();
            if gn.is_finite() && gn <= (1.0 - 1e-4 * lambda) * norm {
                s.x = trial;
                s.g = g;
                s.residuals.push(gn);
                s.damping.push(lambda);
                break;
            }
            lambda *= 0.5;
            if lambda < self.options.min_damping {
                // No decrease possible: at the attainable accuracy if the residual is small.
                return Ok(Some(if norm <= self.options.residual_tol.sqrt() {
                    NewtonStop::StepConverged
                } else {
                    NewtonStop::LineSearchFailed
                }));
            }
        }
        if s.g.norm() <= self.options.residual_tol {
            polish(map, s);
            return Ok(Some(NewtonStop::Converged));
        }
        if lambda * delta.norm() <= self.options.step_tol * (1.0 + s.x.norm())
            && s.g.norm() <= self.options.residual_tol.sqrt()
        {
            return Ok(Some(NewtonStop::StepConverged));
        }
        Ok(None)
    }
}

/// One more full Newton step once converged, kept if it does not increase the
/// residual: quadratic convergence then gives the root to the attainable precision.
fn polish<M: Map + ?Sized>(map: &M, s: &mut NewtonState) {
    let j = jacobian_matrix(map, s.x.as_slice());
    if let Some(delta) = solve(&j, &(-&s.g)) {
        let trial = &s.x + delta;
        let g = eval(map, &trial);
        if g.norm() <= s.g.norm() {
            s.residuals.push(g.norm());
            s.damping.push(1.0);
            s.x = trial;
            s.g = g;
        }
    }
}

/// Solves the square system `map(x) = 0` from `x0`. On failure the error carries the
/// reason, the iteration count and the last residual.
pub fn newton<M: Map + ?Sized>(
    map: &M,
    x0: &[f64],
    options: NewtonOptions,
) -> Result<NewtonReport, AnalysisError> {
    let report = newton_report(map, x0, options)?;
    if report.stop.converged() {
        Ok(report)
    } else {
        Err(AnalysisError::NewtonFailed {
            reason: report.stop.to_string(),
            iterations: report.iterations,
            residual: report.residual(),
            x: report.x,
        })
    }
}

/// Like [`newton`], but returns the report whatever the outcome.
pub fn newton_report<M: Map + ?Sized>(
    map: &M,
    x0: &[f64],
    options: NewtonOptions,
) -> Result<NewtonReport, AnalysisError> {
    if map.inputs() != map.outputs() {
        return Err(AnalysisError::DimensionMismatch {
            got: map.outputs(),
            expected: map.inputs(),
        });
    }
    if x0.len() != map.inputs() {
        return Err(AnalysisError::DimensionMismatch {
            got: x0.len(),
            expected: map.inputs(),
        });
    }
    crate::error::check_finite(0.0, x0)?;
    let x = DVector::from_column_slice(x0);
    let g = eval(map, &x);
    let state = NewtonState {
        residuals: vec![g.norm()],
        damping: Vec::new(),
        x,
        g,
    };
    let out = run(&mut Newton { options }, map, state, options.max_iter + 1)?;
    Ok(NewtonReport {
        x: out.state.x.as_slice().to_vec(),
        iterations: out.state.damping.len(),
        residuals: out.state.residuals,
        damping: out.state.damping,
        stop: out.stop.unwrap_or(NewtonStop::MaxIterations),
    })
}
