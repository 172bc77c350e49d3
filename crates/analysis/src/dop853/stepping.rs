//! [`Stepper`] for DOP853: starting, one accepted step with the step-size control of
//! `dop853.f` (HNW I, §II.4), and the continuous output (HNW I, §II.10).

use cohesion_model::VectorField;

use super::{Dop853, EXPO1, FAC1, FAC2, SAFE};
use crate::error::{AnalysisError, check_finite, same_dimension};
use crate::state::StateStorage;
use crate::stepper::{Stats, Stepper};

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
        same_dimension(x0.len(), n)?;
        // The field's dimension against that of the storage, when it is fixed.
        same_dimension(n, S::FIXED.unwrap_or(n))?;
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
