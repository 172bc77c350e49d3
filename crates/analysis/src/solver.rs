//! The iterative-solver interface and its one driver loop, in the manner of argmin's
//! `Solver`/`Executor`: a solver takes a problem and a state and advances the state
//! one iteration at a time; [`run`] owns the loop and the iteration limit.

use crate::error::AnalysisError;

/// An iterative method for problems of type `P`.
pub trait Solver<P: ?Sized> {
    /// What the solver iterates on (and returns).
    type State;
    /// Why it stopped (its own, solver-specific reasons).
    type Stop: Copy + std::fmt::Debug;

    /// One iteration: `Ok(None)` to go on, `Ok(Some(reason))` when finished.
    fn next_iter(
        &mut self,
        problem: &P,
        state: &mut Self::State,
    ) -> Result<Option<Self::Stop>, AnalysisError>;
}

/// The state a solver ended in, with its iteration count and reason.
#[derive(Clone, Debug)]
pub struct Outcome<S, R> {
    /// Final state.
    pub state: S,
    /// Iterations taken.
    pub iterations: usize,
    /// Why it stopped; `None` if the iteration limit was reached first.
    pub stop: Option<R>,
}

/// Drives `solver` on `problem` from `state` for at most `max_iters` iterations.
pub fn run<P: ?Sized, S: Solver<P>>(
    solver: &mut S,
    problem: &P,
    mut state: S::State,
    max_iters: usize,
) -> Result<Outcome<S::State, S::Stop>, AnalysisError> {
    for k in 0..max_iters {
        if let Some(stop) = solver.next_iter(problem, &mut state)? {
            return Ok(Outcome {
                state,
                iterations: k + 1,
                stop: Some(stop),
            });
        }
    }
    Ok(Outcome {
        state,
        iterations: max_iters,
        stop: None,
    })
}
