//! The start of a branch of equilibria: the equilibrium at the start parameter.
//!
//! The user's start (x₀, μ₀) is a point at the parameter μ₀ near an equilibrium.
//! Projecting it onto the solution curve of F(x, μ) = 0 in (x, μ) within the plane
//! normal to the curve's tangent (as [`crate::continue_curve`] does for a general
//! curve) can land far from μ₀, or on another branch, where the tangent at x₀ is
//! ill-defined — near a family of equilibria at a nearby parameter, where F_x is
//! nearly singular. Newton's method on x ↦ F(x, μ₀) at the fixed start parameter
//! finds the equilibrium the user meant. Where it fails (F_x nearly singular, so
//! that Newton's method walks off along the near-kernel), the start is projected
//! onto the curve and the curve is followed from the projection back to μ₀, where
//! it ends exactly on the bound (the box exit of [`crate::continue_curve`]); if
//! that does not reach μ₀ either, the projection is the start.

use cohesion_model::Map;

use super::field::{Extended, ParameterField};
use super::options::BranchOptions;
use crate::continuation::{ContinuationStop, continue_curve};
use crate::error::AnalysisError;
use crate::newton::{NewtonOptions, newton};

/// The start z₀ = (x, μ) of a branch from the user's (`x0`, `mu0`): the equilibrium
/// at μ₀ if one is found (see the module documentation), else the projection of
/// (x₀, μ₀) onto the curve.
pub fn start_point<P: ParameterField + ?Sized>(
    field: &P,
    x0: &[f64],
    mu0: f64,
    opts: &BranchOptions,
) -> Result<Vec<f64>, AnalysisError> {
    let n = field.dim();
    let mut z0 = x0.to_vec();
    z0.push(mu0);
    if let Some(x) = equilibrium_at(field, x0, mu0, START_MOVE) {
        z0[..n].copy_from_slice(&x);
        return Ok(z0);
    }
    let mut dir = vec![0.0; n + 1];
    dir[n] = opts.direction.signum();
    let mut c = opts.curve_options(n + 1, &[], &[]);
    c.max_points = 1;
    let z1 = continue_curve(&Extended(field), &z0, &dir, &c)?.points[0]
        .x
        .clone();
    let mu1 = z1[n];
    if mu1 == mu0 {
        return Ok(z1);
    }
    (c.lower[n], c.upper[n]) = (mu0.min(mu1), mu0.max(mu1));
    c.max_points = opts.continuation.max_points;
    dir[n] = (mu0 - mu1).signum();
    let back = continue_curve(&Extended(field), &z1, &dir, &c)?;
    match back.points.last() {
        Some(p) if back.stop == ContinuationStop::LeftBox && (p.x[n] - mu0).abs() < 1e-12 => {
            Ok(p.x.clone())
        }
        _ => Ok(z1),
    }
}

/// How far Newton's method at the start parameter may move the start (in the state).
const START_MOVE: f64 = 0.5;

/// x ↦ F(x, μ) at a fixed μ, as a square [`Map`].
struct AtParameter<'a, P: ?Sized> {
    field: &'a P,
    mu: f64,
}

impl<P: ParameterField + ?Sized> Map for AtParameter<'_, P> {
    fn inputs(&self) -> usize {
        self.field.dim()
    }
    fn outputs(&self) -> usize {
        self.field.dim()
    }
    fn eval(&self, x: &[f64], f: &mut [f64]) {
        self.field.eval(x, self.mu, f);
    }
    fn jacobian(&self, x: &[f64], jac: &mut [f64]) {
        self.field.jacobian(x, self.mu, jac);
    }
}

/// The equilibrium of F(·, μ₀) reached by Newton's method from `x0`, if it converges
/// within a distance `max_move` of `x0`.
pub fn equilibrium_at<P: ParameterField + ?Sized>(
    field: &P,
    x0: &[f64],
    mu0: f64,
    max_move: f64,
) -> Option<Vec<f64>> {
    let map = AtParameter { field, mu: mu0 };
    let opts = NewtonOptions {
        residual_tol: 1e-12,
        max_iter: 40,
        ..NewtonOptions::default()
    };
    match newton(&map, x0, opts) {
        Ok(r) if r.x.iter().all(|v| v.is_finite()) && distance(&r.x, x0) <= max_move => Some(r.x),
        _ => None,
    }
}

fn distance(a: &[f64], b: &[f64]) -> f64 {
    a.iter()
        .zip(b)
        .map(|(p, q)| (p - q) * (p - q))
        .sum::<f64>()
        .sqrt()
}
