//! Continuation of periodic orbits of ẋ = F(x, μ) in μ with Floquet multipliers and
//! located folds of cycles, period doublings and Neimark–Sacker points.
//!
//! The start (x₀, T) is refined by single shooting ([`crate::shoot`]) at μ₀; the
//! branch is the solution curve of the [`ShootingMap`] in (x₀, T, μ), continued by
//! pseudo-arclength ([`crate::continue_curve`]). At every point the multipliers are
//! the eigenvalues of the monodromy matrix; the trivial one is the multiplier
//! nearest 1, and the others m₁ … m_{n−1} give the test functions (Doedel's AUTO
//! notes; Seydel, 3rd ed., §7.4; Kuznetsov, 3rd ed., §10.3):
//!
//! * fold of cycles: the μ-component of the tangent (located by the curve's own
//!   Brent iteration) and, as a check, a second multiplier within 10⁻³ of 1;
//! * period doubling: ψ_PD = Re Π (1 + mᵢ), checked by a real multiplier within
//!   10⁻⁶ of −1;
//! * Neimark–Sacker: ψ_NS = Re Π_{i<j} (mᵢ mⱼ − 1), checked by a complex pair within
//!   10⁻⁶ of the unit circle (a real pair m, 1/m is a neutral saddle of cycles).
//!
//! ψ_PD and ψ_NS are located by Brent's method on the fraction σ of the chord of the
//! bracketing step (each evaluation a Newton solve on the shooting system with the
//! chord condition) to 10⁻¹² in σ, i.e. far below the 10⁻⁸ in μ asked of orbits; the
//! accuracy is then that of the multipliers (the integration tolerance).

use super::field::{Frozen, ParameterField};
use super::options::BranchOptions;
use super::shooting::ShootingMap;
use super::types::{BifurcationKind, Branch};
use crate::continuation::continue_curve;
use crate::error::AnalysisError;
use crate::periodic::{ShootingOptions, shoot};

/// Options of [`continue_cycles`].
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct CycleOptions {
    /// Parameter interval, direction, stability tolerance, step control.
    pub branch: BranchOptions,
    /// Integration tolerance (default 1e-11).
    pub rtol: f64,
    /// The branch stops when the period exceeds this (default 1e3).
    pub max_period: f64,
}

impl Default for CycleOptions {
    fn default() -> Self {
        let mut branch = BranchOptions::default();
        branch.continuation.tol = 1e-10;
        branch.continuation.branch_points = false;
        CycleOptions {
            branch,
            rtol: 1e-11,
            max_period: 1e3,
        }
    }
}

/// Continues the periodic orbit through (`x0`, `period`) at `mu0` (a guess, refined
/// first) over the parameter interval of `opts`.
pub fn continue_cycles<P: ParameterField + Clone>(
    field: &P,
    x0: &[f64],
    period: f64,
    mu0: f64,
    opts: &CycleOptions,
) -> Result<Branch, AnalysisError> {
    let n = field.dim();
    opts.branch.check(x0, n, mu0)?;
    crate::error::positive("period", period)?;
    crate::error::positive("integration tolerance", opts.rtol)?;
    crate::error::positive("maximum period", opts.max_period)?;
    let frozen = Frozen {
        field: field.clone(),
        mu: mu0,
    };
    let sopts = ShootingOptions {
        rtol: opts.rtol,
        tol: 1e-10,
        ..ShootingOptions::default()
    };
    let orbit = shoot(&frozen, x0, period, sopts)?;
    let map = ShootingMap::new(field.clone(), &orbit.x0, mu0, opts.rtol);
    let mut z0 = orbit.x0.clone();
    z0.extend([orbit.period, mu0]);
    let mut dir = vec![0.0; n + 2];
    dir[n + 1] = opts.branch.direction.signum();
    let mut lower = vec![f64::NEG_INFINITY; n + 1];
    let mut upper = vec![f64::INFINITY; n + 1];
    lower[n] = 0.0;
    upper[n] = opts.max_period;
    let mut copts = opts.branch.curve_options(n + 2, &lower, &upper);
    copts.branch_points = false;
    let curve = continue_curve(&map, &z0, &dir, &copts)?;
    let tol = opts.branch.stability_tol;
    let mut points = Vec::with_capacity(curve.points.len());
    for p in &curve.points {
        points.push(super::floquet::orbit_point(&map, &p.x, p.s, tol)?);
    }
    let mut special = Vec::new();
    let mut rejected = Vec::new();
    for sp in curve
        .special
        .iter()
        .filter(|s| matches!(s.kind, crate::continuation::SpecialKind::Fold { .. }))
    {
        match super::floquet::cycle_fold(&map, &sp.x, sp.s, tol)? {
            Ok(p) => special.push(p),
            Err(r) => rejected.push(r),
        }
    }
    for (k, w) in curve.points.windows(2).enumerate() {
        for kind in [
            BifurcationKind::PeriodDoubling,
            BifurcationKind::NeimarkSacker,
        ] {
            match super::floquet::locate(
                &map,
                (&w[0].x, &w[1].x),
                (&points[k], &points[k + 1]),
                kind,
                tol,
            )? {
                Some(Ok(p)) => special.push(p),
                Some(Err(r)) => rejected.push(r),
                None => {}
            }
        }
    }
    Ok(super::equilibrium::assemble(
        points, special, rejected, curve.stop,
    ))
}
