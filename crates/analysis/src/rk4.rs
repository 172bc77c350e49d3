//! The classical fourth-order Runge–Kutta method with a fixed step (the paper's
//! scheme, §II.B), with the state projected back onto its invariant manifold after
//! every step ([`VectorField::project`]: unit orientation vectors) as the paper does.
//!
//! Reference: E. Hairer, S. P. Nørsett, G. Wanner, *Solving Ordinary Differential
//! Equations I*, 2nd ed., Springer 1993, §II.1 (Table 1.2, "the" Runge–Kutta method).
//! Continuous output is the cubic Hermite interpolant through the end points and
//! their derivatives (HNW I, §II.6), third-order accurate, projected onto the
//! manifold like the steps (the standard projection method: E. Hairer, C. Lubich,
//! G. Wanner, *Geometric Numerical Integration*, 2nd ed., 2006, §IV.4), so that
//! samples between steps and states located at events keep unit orientations.
//!
//! The step times are tₖ = t₀ + k·dt, computed from the step count rather than
//! accumulated (an accumulated sum drifts by rounding, ~10⁻⁵ after 10⁷ steps of
//! 0.01, and would need one more step to reach t_end); the last step lands on
//! t_end, so a run with t_end − t₀ = N·dt takes exactly N steps.

use cohesion_model::VectorField;

use crate::error::{AnalysisError, check_finite, positive};
use crate::stepper::{Stats, Stepper};

/// Fixed-step RK4 with projection.
#[derive(Clone, Debug)]
pub struct Rk4 {
    dt: f64,
    t0: f64,
    steps: u64,
    t: f64,
    t_prev: f64,
    x: Vec<f64>,
    x_prev: Vec<f64>,
    f: Vec<f64>,
    f_prev: Vec<f64>,
    k: [Vec<f64>; 3],
    tmp: Vec<f64>,
    stats: Stats,
}

impl Rk4 {
    /// RK4 with step `dt` (positive and finite; the sign follows the direction of
    /// integration).
    pub fn new(dt: f64) -> Result<Self, AnalysisError> {
        Ok(Rk4 {
            dt: positive("RK4 step dt", dt)?,
            t0: 0.0,
            steps: 0,
            t: 0.0,
            t_prev: 0.0,
            x: Vec::new(),
            x_prev: Vec::new(),
            f: Vec::new(),
            f_prev: Vec::new(),
            k: [Vec::new(), Vec::new(), Vec::new()],
            tmp: Vec::new(),
            stats: Stats::default(),
        })
    }
}

impl Stepper for Rk4 {
    fn name(&self) -> &'static str {
        "rk4"
    }

    fn start<F: VectorField + ?Sized>(
        &mut self,
        f: &F,
        t0: f64,
        x0: &[f64],
        _t_end: f64,
    ) -> Result<(), AnalysisError> {
        let n = f.dim();
        crate::error::same_dimension(x0.len(), n)?;
        self.t0 = t0;
        self.steps = 0;
        self.t = t0;
        self.t_prev = t0;
        self.x = x0.to_vec();
        self.x_prev = x0.to_vec();
        self.f = vec![0.0; n];
        f.eval(t0, x0, &mut self.f);
        check_finite(t0, &self.f)?;
        self.f_prev = self.f.clone();
        self.k = [vec![0.0; n], vec![0.0; n], vec![0.0; n]];
        self.tmp = vec![0.0; n];
        self.stats = Stats {
            evaluations: 1,
            ..Stats::default()
        };
        Ok(())
    }

    fn step<F: VectorField + ?Sized>(&mut self, f: &F, t_end: f64) -> Result<(), AnalysisError> {
        let dir = if t_end >= self.t { 1.0 } else { -1.0 };
        // The next grid time t₀ + (k+1)·dt; the last step lands on t_end when the
        // grid time reaches it or misses it by rounding only (no sliver of a step).
        let next = self.t0 + dir * (self.steps + 1) as f64 * self.dt;
        let slack = 8.0 * f64::EPSILON * t_end.abs().max(self.t0.abs()) + 1e-12 * self.dt;
        let last = (t_end - next) * dir <= slack;
        let (h, t_new) = if last {
            (t_end - self.t, t_end)
        } else {
            (dir * self.dt, next)
        };
        let (t, n) = (self.t, self.x.len());
        let [k2, k3, k4] = &mut self.k;
        let (x, k1, tmp) = (&self.x, &self.f, &mut self.tmp);
        for i in 0..n {
            tmp[i] = x[i] + 0.5 * h * k1[i];
        }
        f.eval(t + 0.5 * h, tmp, k2);
        for i in 0..n {
            tmp[i] = x[i] + 0.5 * h * k2[i];
        }
        f.eval(t + 0.5 * h, tmp, k3);
        for i in 0..n {
            tmp[i] = x[i] + h * k3[i];
        }
        f.eval(t + h, tmp, k4);
        for i in 0..n {
            tmp[i] = x[i] + h / 6.0 * (k1[i] + 2.0 * k2[i] + 2.0 * k3[i] + k4[i]);
        }
        f.project(tmp);
        check_finite(t + h, tmp)?;
        std::mem::swap(&mut self.x_prev, &mut self.x);
        std::mem::swap(&mut self.x, &mut self.tmp);
        std::mem::swap(&mut self.f_prev, &mut self.f);
        self.t_prev = t;
        self.t = t_new;
        self.steps += 1;
        f.eval(self.t, &self.x, &mut self.f);
        check_finite(self.t, &self.f)?;
        self.stats.evaluations += 4;
        self.stats.accepted += 1;
        Ok(())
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
        let h = self.t - self.t_prev;
        if h == 0.0 {
            out.copy_from_slice(&self.x);
            return;
        }
        let s = (t - self.t_prev) / h;
        // Cubic Hermite basis.
        let h00 = (1.0 + 2.0 * s) * (1.0 - s) * (1.0 - s);
        let h10 = s * (1.0 - s) * (1.0 - s);
        let h01 = s * s * (3.0 - 2.0 * s);
        let h11 = s * s * (s - 1.0);
        for i in 0..out.len() {
            out[i] = h00 * self.x_prev[i]
                + h10 * h * self.f_prev[i]
                + h01 * self.x[i]
                + h11 * h * self.f[i];
        }
        f.project(out);
    }

    fn stats(&self) -> Stats {
        self.stats
    }
}
