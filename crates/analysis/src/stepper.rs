//! The interface every one-step integrator implements, so that one driver loop
//! ([`crate::integrate`](mod@crate::integrate)) handles output, events and termination for all of them.

use cohesion_model::VectorField;

use crate::error::AnalysisError;

/// Work counters of an integration.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Stats {
    /// Right-hand-side evaluations.
    pub evaluations: usize,
    /// Accepted steps.
    pub accepted: usize,
    /// Rejected steps.
    pub rejected: usize,
}

/// A one-step method with continuous output over its last step.
///
/// The driver calls [`start`](Stepper::start) once, then [`step`](Stepper::step) until
/// it reaches the end time or an event; between steps it may ask for the solution
/// anywhere in `[t_prev, t]` through [`dense`](Stepper::dense). Integration backwards
/// in time (`t_end < t0`) is supported.
pub trait Stepper {
    /// Short name (`"rk4"`, `"dop853"`).
    fn name(&self) -> &'static str;

    /// Prepares to integrate `f` from `(t0, x0)` towards `t_end`.
    fn start<F: VectorField + ?Sized>(
        &mut self,
        f: &F,
        t0: f64,
        x0: &[f64],
        t_end: f64,
    ) -> Result<(), AnalysisError>;

    /// Takes one accepted step, never beyond `t_end`.
    fn step<F: VectorField + ?Sized>(&mut self, f: &F, t_end: f64) -> Result<(), AnalysisError>;

    /// Current time (end of the last step).
    fn t(&self) -> f64;

    /// Current state.
    fn x(&self) -> &[f64];

    /// Start of the last step.
    fn t_prev(&self) -> f64;

    /// The continuous solution at `t ∈ [t_prev, t]`, written into `out`.
    fn dense<F: VectorField + ?Sized>(&mut self, f: &F, t: f64, out: &mut [f64]);

    /// Work counters so far.
    fn stats(&self) -> Stats;
}
