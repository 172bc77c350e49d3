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
//! A step whose stages are not finite is rejected and retried with a tenth of the
//! step; a step size below the resolution of `t` is reported as
//! [`AnalysisError::StepSizeUnderflow`] (the solution is near-singular) rather than
//! crawled through.

use cohesion_model::VectorField;

use crate::dop853_tableau::*;
use crate::error::{AnalysisError, check_finite, positive};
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

/// The DOP853 integrator (see the module documentation).
#[derive(Clone, Debug)]
pub struct Dop853 {
    opts: Dop853Options,
    n: usize,
    t: f64,
    t_prev: f64,
    h: f64,
    h_did: f64,
    rejected_last: bool,
    x: Vec<f64>,
    x_prev: Vec<f64>,
    /// Stages 1..=16 (index 12 is f at the new point, the FSAL stage).
    k: [Vec<f64>; 16],
    tmp: Vec<f64>,
    cont: [Vec<f64>; 8],
    dense_ready: bool,
    fsal_pending: bool,
    stats: Stats,
}

impl Dop853 {
    /// A DOP853 integrator with the given options (tolerances positive and finite).
    pub fn new(opts: Dop853Options) -> Result<Self, AnalysisError> {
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
            n: 0,
            t: 0.0,
            t_prev: 0.0,
            h: 0.0,
            h_did: 0.0,
            rejected_last: false,
            x: Vec::new(),
            x_prev: Vec::new(),
            k: Default::default(),
            tmp: Vec::new(),
            cont: Default::default(),
            dense_ready: false,
            fsal_pending: false,
            stats: Stats::default(),
        })
    }

    /// DOP853 with default options and the given tolerances.
    pub fn with_tolerances(rtol: f64, atol: f64) -> Result<Self, AnalysisError> {
        Dop853::new(Dop853Options {
            rtol,
            atol,
            ..Dop853Options::default()
        })
    }

    /// Starting step (HNW I, §II.4, as in `dop853.f`'s `hinit`).
    fn initial_step<F: VectorField + ?Sized>(&mut self, f: &F, dir: f64, span: f64) -> f64 {
        let (x0, f0) = (&self.x, &self.k[0]);
        let (mut dnf, mut dny) = (0.0, 0.0);
        for i in 0..self.n {
            let sk = self.opts.atol + self.opts.rtol * x0[i].abs();
            dnf += (f0[i] / sk).powi(2);
            dny += (x0[i] / sk).powi(2);
        }
        let h_max = self.opts.h_max.min(span);
        let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
            1e-6
        } else {
            (dny / dnf).sqrt() * 0.01
        };
        h = h.min(h_max);
        for i in 0..self.n {
            self.tmp[i] = x0[i] + dir * h * f0[i];
        }
        let mut f1 = vec![0.0; self.n];
        f.eval(self.t + dir * h, &self.tmp, &mut f1);
        self.stats.evaluations += 1;
        let mut der2 = 0.0;
        for i in 0..self.n {
            let sk = self.opts.atol + self.opts.rtol * self.x[i].abs();
            der2 += ((f1[i] - self.k[0][i]) / sk).powi(2);
        }
        let der2 = der2.sqrt() / h;
        let der12 = der2.abs().max(dnf.sqrt());
        let h1 = if !der12.is_finite() {
            h * 1e-3
        } else if der12 <= 1e-15 {
            1e-6_f64.max(h * 1e-3)
        } else {
            (0.01 / der12).powf(1.0 / 8.0)
        };
        (100.0 * h).min(h1).min(h_max)
    }

    /// The twelve stages of a step of size `h` from `(t, x)`; writes the new point
    /// into `tmp` and returns the error measure.
    // Long: the twelve stages of the Dormand–Prince 8(5,3) tableau, written out as in
    // Hairer, Nørsett & Wanner; a loop over the tableau would hide the structure.
    fn attempt<F: VectorField + ?Sized>(&mut self, f: &F, h: f64) -> f64 {
        let (n, t) = (self.n, self.t);
        let x = &self.x[..n];
        let k = &mut self.k;
        let tmp = &mut self.tmp[..n];
        macro_rules! stage {
            ($dst:expr, $c:expr, [$(($a:expr, $j:expr)),*]) => {{
                for i in 0..n {
                    tmp[i] = x[i] + h * (0.0 $(+ $a * k[$j][i])*);
                }
                f.eval(t + $c * h, tmp, &mut k[$dst]);
            }};
        }
        stage!(1, C2, [(A21, 0)]);
        stage!(2, C3, [(A31, 0), (A32, 1)]);
        stage!(3, C4, [(A41, 0), (A43, 2)]);
        stage!(4, C5, [(A51, 0), (A53, 2), (A54, 3)]);
        stage!(5, C6, [(A61, 0), (A64, 3), (A65, 4)]);
        stage!(6, C7, [(A71, 0), (A74, 3), (A75, 4), (A76, 5)]);
        stage!(7, C8, [(A81, 0), (A84, 3), (A85, 4), (A86, 5), (A87, 6)]);
        stage!(
            8,
            C9,
            [(A91, 0), (A94, 3), (A95, 4), (A96, 5), (A97, 6), (A98, 7)]
        );
        stage!(
            9,
            C10,
            [
                (A101, 0),
                (A104, 3),
                (A105, 4),
                (A106, 5),
                (A107, 6),
                (A108, 7),
                (A109, 8)
            ]
        );
        stage!(
            10,
            C11,
            [
                (A111, 0),
                (A114, 3),
                (A115, 4),
                (A116, 5),
                (A117, 6),
                (A118, 7),
                (A119, 8),
                (A1110, 9)
            ]
        );
        stage!(
            11,
            1.0,
            [
                (A121, 0),
                (A124, 3),
                (A125, 4),
                (A126, 5),
                (A127, 6),
                (A128, 7),
                (A129, 8),
                (A1210, 9),
                (A1211, 10)
            ]
        );
        self.stats.evaluations += 11;
        let (mut err5, mut err3) = (0.0, 0.0);
        for i in 0..n {
            let b = B1 * k[0][i]
                + B6 * k[5][i]
                + B7 * k[6][i]
                + B8 * k[7][i]
                + B9 * k[8][i]
                + B10 * k[9][i]
                + B11 * k[10][i]
                + B12 * k[11][i];
            tmp[i] = x[i] + h * b;
            let e3 = b - BHH1 * k[0][i] - BHH2 * k[8][i] - BHH3 * k[11][i];
            let e5 = ER1 * k[0][i]
                + ER6 * k[5][i]
                + ER7 * k[6][i]
                + ER8 * k[7][i]
                + ER9 * k[8][i]
                + ER10 * k[9][i]
                + ER11 * k[10][i]
                + ER12 * k[11][i];
            let sk = self.opts.atol + self.opts.rtol * x[i].abs().max(tmp[i].abs());
            err3 += (e3 / sk).powi(2);
            err5 += (e5 / sk).powi(2);
        }
        if self.opts.fixed_step.is_some() {
            return if tmp.iter().all(|v| v.is_finite()) {
                0.0
            } else {
                f64::NAN
            };
        }
        let mut deno = err5 + 0.01 * err3;
        if deno <= 0.0 {
            deno = 1.0;
        }
        h.abs() * err5 * (1.0 / (n as f64 * deno)).sqrt()
    }

    fn prepare_dense<F: VectorField + ?Sized>(&mut self, f: &F) {
        let (n, t, h) = (self.n, self.t_prev, self.h_did);
        let x = &self.x_prev[..n];
        let k = &mut self.k;
        let tmp = &mut self.tmp[..n];
        macro_rules! stage {
            ($dst:expr, $c:expr, [$(($a:expr, $j:expr)),*]) => {{
                for i in 0..n {
                    tmp[i] = x[i] + h * (0.0 $(+ $a * k[$j][i])*);
                }
                f.eval(t + $c * h, tmp, &mut k[$dst]);
            }};
        }
        stage!(
            13,
            C14,
            [
                (A141, 0),
                (A147, 6),
                (A148, 7),
                (A149, 8),
                (A1410, 9),
                (A1411, 10),
                (A1412, 11),
                (A1413, 12)
            ]
        );
        stage!(
            14,
            C15,
            [
                (A151, 0),
                (A156, 5),
                (A157, 6),
                (A158, 7),
                (A1511, 10),
                (A1512, 11),
                (A1513, 12),
                (A1514, 13)
            ]
        );
        stage!(
            15,
            C16,
            [
                (A161, 0),
                (A166, 5),
                (A167, 6),
                (A168, 7),
                (A169, 8),
                (A1613, 12),
                (A1614, 13),
                (A1615, 14)
            ]
        );
        self.stats.evaluations += 3;
        const STAGES: [usize; 12] = [0, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15];
        for i in 0..n {
            let ydiff = self.x[i] - x[i];
            let bspl = h * k[0][i] - ydiff;
            self.cont[0][i] = x[i];
            self.cont[1][i] = ydiff;
            self.cont[2][i] = bspl;
            self.cont[3][i] = ydiff - h * k[12][i] - bspl;
        }
        // cont[4 + r] = h Σ_j D[r][j] k[STAGES[j]], summed in the order of j for each
        // component (a loop over the components innermost).
        for (r, row) in D.iter().enumerate() {
            let c = &mut self.cont[4 + r][..n];
            c.fill(0.0);
            for (w, &j) in row.iter().zip(STAGES.iter()) {
                for (ci, kj) in c.iter_mut().zip(&k[j][..n]) {
                    *ci += w * kj;
                }
            }
            c.iter_mut().for_each(|ci| *ci *= h);
        }
        self.dense_ready = true;
    }
}

impl Stepper for Dop853 {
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
        self.n = n;
        self.t = t0;
        self.t_prev = t0;
        // The buffers of a previous integration are reused (a new start of the same
        // stepper is a fresh integrator: every value is set here or before it is read).
        let reset = |v: &mut Vec<f64>| {
            v.clear();
            v.resize(n, 0.0);
        };
        for v in self.k.iter_mut().chain(self.cont.iter_mut()) {
            reset(v);
        }
        reset(&mut self.tmp);
        for v in [&mut self.x, &mut self.x_prev] {
            v.clear();
            v.extend_from_slice(x0);
        }
        self.stats = Stats::default();
        self.rejected_last = false;
        self.dense_ready = false;
        self.fsal_pending = false;
        self.h_did = 0.0;
        f.eval(t0, x0, &mut self.k[0]);
        self.stats.evaluations += 1;
        check_finite(t0, &self.k[0])?;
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
                f.eval(self.t, &self.x, &mut self.k[12]);
                self.stats.evaluations += 1;
                check_finite(self.t, &self.k[12])?;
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
        &self.x
    }
    fn t_prev(&self) -> f64 {
        self.t_prev
    }

    fn dense<F: VectorField + ?Sized>(&mut self, f: &F, t: f64, out: &mut [f64]) {
        if self.h_did == 0.0 {
            out.copy_from_slice(&self.x);
            return;
        }
        if !self.dense_ready {
            self.prepare_dense(f);
        }
        let s = (t - self.t_prev) / self.h_did;
        let s1 = 1.0 - s;
        let n = self.n;
        let [c0, c1, c2, c3, c4, c5, c6, c7] = self.cont.each_ref().map(|c| &c[..n]);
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
