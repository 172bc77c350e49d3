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

use cohesion_model::VectorField;

use crate::error::{AnalysisError, check_finite, positive};
use crate::state::StateStorage;
use crate::stepper::{Stats, Stepper};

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

impl<S: StateStorage> Stepper for Dop853<S> {
    fn name(&self) -> &'static str {
        "dop853"
    }

    fn start<F: VectorField + ?Sized>(
        &mut self,
        f: &F,
        t0: f64,
        x0: &[f64],
        t_end: f64,
    ) -> Result<(), AnalysisError> {
        let n = f.dim();
        if x0.len() != n {
            return Err(AnalysisError::DimensionMismatch {
                got: x0.len(),
                expected: n,
            });
        }
        if let Some(fixed) = S::FIXED
            && fixed != n
        {
            return Err(AnalysisError::DimensionMismatch {
                got: n,
                expected: fixed,
            });
        }
        self.t = t0;
        self.t_prev = t0;
        // The buffers of a previous integration are reused (a new start of the same
        // stepper is a fresh integrator: every value is set here or before it is read).
        for v in self.k.iter_mut().chain(self.cont.iter_mut()) {
            v.zeros(n);
        }
        self.tmp.zeros(n);
        self.x.assign(x0);
        self.x_prev.assign(x0);
        self.stats = Stats::default();
        self.rejected_last = false;
        self.dense_ready = false;
        self.fsal_pending = false;
        self.h_did = 0.0;
        f.eval(t0, x0, self.k[0].as_mut());
        self.stats.evaluations += 1;
        check_finite(t0, self.k[0].as_ref())?;
        let dir = if t_end >= t0 { 1.0 } else { -1.0 };
        let span = (t_end - t0).abs().max(f64::MIN_POSITIVE);
        let h = match (self.opts.fixed_step, self.opts.h_init) {
            (Some(h), _) => h,
            (None, Some(h)) => h.min(self.opts.h_max),
            (None, None) => self.initial_step(f, dir, span),
        };
        self.h = dir * h;
        Ok(())
    }

    fn step<F: VectorField + ?Sized>(&mut self, f: &F, t_end: f64) -> Result<(), AnalysisError> {
        if self.fsal_pending {
            self.k.swap(0, 12);
            self.fsal_pending = false;
        }
        let dir = if t_end >= self.t { 1.0 } else { -1.0 };
        let mut h = dir * self.h.abs().min(self.opts.h_max);
        loop {
            let remaining = (t_end - self.t).abs();
            let last = h.abs() >= remaining * (1.0 - 1e-12);
            if last {
                h = dir * remaining;
            }
            if 0.1 * h.abs() <= self.t.abs() * f64::EPSILON || h == 0.0 {
                return Err(AnalysisError::StepSizeUnderflow { t: self.t, h });
            }
            let err = self.attempt(f, h);
            if !err.is_finite() {
                // Non-finite stages: the step went through a singularity. Retry smaller.
                self.stats.rejected += 1;
                self.rejected_last = true;
                h *= 0.1;
                continue;
            }
            if self.opts.fixed_step.is_some() || err <= 1.0 {
                // Accepted.
                let fac = (1.0 / FAC2).max((1.0 / FAC1).min(err.powf(EXPO1) / SAFE));
                let mut h_new = h / fac;
                std::mem::swap(&mut self.x_prev, &mut self.x);
                std::mem::swap(&mut self.x, &mut self.tmp);
                self.t_prev = self.t;
                self.t = if last { t_end } else { self.t + h };
                self.h_did = h;
                // FSAL: stage 13 is f at the new point; it becomes stage 1 of the next step.
                f.eval(self.t, self.x.as_ref(), self.k[12].as_mut());
                self.stats.evaluations += 1;
                check_finite(self.t, self.k[12].as_ref())?;
                if self.rejected_last {
                    h_new = dir * h_new.abs().min(h.abs());
                }
                self.rejected_last = false;
                self.h = match self.opts.fixed_step {
                    Some(hf) => dir * hf,
                    None => h_new,
                };
                self.stats.accepted += 1;
                self.dense_ready = false;
                // The stages of this step stay in place for the dense output; the FSAL
                // value moves into stage 1 when the next step begins.
                self.fsal_pending = true;
                return Ok(());
            }
            let fac11 = err.powf(EXPO1);
            h /= (1.0 / FAC1).min(fac11 / SAFE);
            self.stats.rejected += 1;
            self.rejected_last = true;
        }
    }

    fn t(&self) -> f64 {
        self.t
    }
    fn x(&self) -> &[f64] {
        self.x.as_ref()
    }
    fn t_prev(&self) -> f64 {
        self.t_prev
    }

    fn dense<F: VectorField + ?Sized>(&mut self, f: &F, t: f64, out: &mut [f64]) {
        if self.h_did == 0.0 {
            out.copy_from_slice(self.x.as_ref());
            return;
        }
        if !self.dense_ready {
            self.prepare_dense(f);
        }
        let s = (t - self.t_prev) / self.h_did;
        let s1 = 1.0 - s;
        let [c0, c1, c2, c3, c4, c5, c6, c7] = self.cont.each_ref().map(|c| c.as_ref());
        let n = c0.len();
        for (i, o) in out[..n].iter_mut().enumerate() {
            *o = c0[i]
                + s * (c1[i]
                    + s1 * (c2[i]
                        + s * (c3[i] + s1 * (c4[i] + s * (c5[i] + s1 * (c6[i] + s * c7[i]))))));
        }
    }

    fn stats(&self) -> Stats {
        self.stats
    }
}
