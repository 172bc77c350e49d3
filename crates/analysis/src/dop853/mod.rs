//! DOP853: the explicit Runge–Kutta method of order 8 of Dormand and Prince with
//! step-size control by the combined 5th/3rd-order error estimator and a continuous
//! extension of order 7.
//!
//! Reference: E. Hairer, S. P. Nørsett, G. Wanner, *Solving Ordinary Differential
//! Equations I. Nonstiff Problems*, 2nd ed., Springer 1993: §II.10 (the method and
//! its dense output), §II.4 (step-size control and the starting step), and the
//! authors' Fortran code `dop853.f`, whose error norm, controller constants
//! (safety 0.9, step ratio bounded by `fac1 = 0.333` and `fac2 = 6`) and
//! starting-step heuristic this implementation follows.
//!
//! The error of a step is
//! `err = |h| · E₅² / sqrt(n (E₅² + 0.01 E₃²))`, with E₅, E₃ the scaled RMS norms of
//! the 5th- and 3rd-order estimators and the scale `atol + rtol · max(|y₀|, |y₁|)`.
//! The three extra stages of the dense output are computed only when the driver
//! asks for the solution inside a step (events, sampled output), so plain stepping
//! costs 12 evaluations per step (FSAL).
//!
//! The state vectors live in a [`StateStorage`]: `Dop853` (a `Vec<f64>`, any
//! dimension) or [`Dop853::fixed`] (`Dop853<[f64; N]>`, a dimension fixed at compile
//! time: the same arithmetic, bit for bit, without the loops' run-time lengths).
//!
//! A step whose stages are not finite is rejected and retried with a tenth of the
//! step; a step size below the resolution of `t` is reported as
//! [`AnalysisError::StepSizeUnderflow`] (the solution is near-singular) rather than
//! crawled through.

mod stages;
mod stepping;

use crate::error::{AnalysisError, positive};
use crate::state::StateStorage;
use crate::stepper::Stats;

/// Tolerances and step limits of [`Dop853`].
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Dop853Options {
    /// Relative tolerance (default 1e-10).
    pub rtol: f64,
    /// Absolute tolerance (default 1e-12).
    pub atol: f64,
    /// Largest step magnitude (default: unbounded).
    pub h_max: f64,
    /// Starting step magnitude; `None` picks it as `dop853.f` does.
    pub h_init: Option<f64>,
    /// A fixed step with no error control (for convergence studies); default `None`.
    pub fixed_step: Option<f64>,
}

impl Default for Dop853Options {
    fn default() -> Self {
        Dop853Options {
            rtol: 1e-10,
            atol: 1e-12,
            h_max: f64::INFINITY,
            h_init: None,
            fixed_step: None,
        }
    }
}

const SAFE: f64 = 0.9;
const FAC1: f64 = 0.333;
const FAC2: f64 = 6.0;
/// The controller's exponent 1/8 − 0.2 β with `dop853.f`'s default β = 0: no Lund
/// stabilization, so the previous error does not enter (its factor err_old^β is 1).
const EXPO1: f64 = 1.0 / 8.0;

/// The DOP853 integrator (see the module documentation), its state vectors in `S`.
#[derive(Clone, Debug)]
pub struct Dop853<S: StateStorage = Vec<f64>> {
    opts: Dop853Options,
    t: f64,
    t_prev: f64,
    h: f64,
    h_did: f64,
    rejected_last: bool,
    x: S,
    x_prev: S,
    /// Stages 1..=16 (index 12 is f at the new point, the FSAL stage).
    k: [S; 16],
    tmp: S,
    cont: [S; 8],
    dense_ready: bool,
    fsal_pending: bool,
    stats: Stats,
}

impl Dop853 {
    /// A DOP853 integrator with the given options (tolerances positive and finite).
    pub fn new(opts: Dop853Options) -> Result<Self, AnalysisError> {
        Dop853::build(opts)
    }

    /// DOP853 with default options and the given tolerances.
    pub fn with_tolerances(rtol: f64, atol: f64) -> Result<Self, AnalysisError> {
        Dop853::new(Dop853Options {
            rtol,
            atol,
            ..Dop853Options::default()
        })
    }
}

impl<const N: usize> Dop853<[f64; N]> {
    /// DOP853 for fields of dimension `N`, its state vectors in arrays: the solution
    /// of [`Dop853::new`] bit for bit, at a smaller cost per step for small `N`.
    /// Starting it on a field of another dimension is a
    /// [`AnalysisError::DimensionMismatch`].
    pub fn fixed(opts: Dop853Options) -> Result<Self, AnalysisError> {
        Dop853::build(opts)
    }
}

impl<S: StateStorage> Dop853<S> {
    fn build(opts: Dop853Options) -> Result<Self, AnalysisError> {
        positive("relative tolerance", opts.rtol)?;
        positive("absolute tolerance", opts.atol)?;
        if opts.h_max.is_nan() || opts.h_max <= 0.0 {
            return Err(AnalysisError::BadOption {
                name: "maximum step",
                value: opts.h_max,
                reason: "must be positive",
            });
        }
        if let Some(h) = opts.h_init {
            positive("initial step", h)?;
        }
        if let Some(h) = opts.fixed_step {
            positive("fixed step", h)?;
        }
        Ok(Dop853 {
            opts,
            t: 0.0,
            t_prev: 0.0,
            h: 0.0,
            h_did: 0.0,
            rejected_last: false,
            x: S::empty(),
            x_prev: S::empty(),
            k: std::array::from_fn(|_| S::empty()),
            tmp: S::empty(),
            cont: std::array::from_fn(|_| S::empty()),
            dense_ready: false,
            fsal_pending: false,
            stats: Stats::default(),
        })
    }
}
