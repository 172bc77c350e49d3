//! Sinks: where a sweep hands each result as it finishes (a file, for a resumable
//! run; a channel; a counter). Called from the worker threads, in no particular
//! order, once per computed point.

use crate::error::Result;

/// Receives each result as it is computed (to write it to a file, say, so that an
/// interrupted sweep can resume). Called from worker threads.
pub trait Sink<P, R>: Sync {
    /// Point `index` (`point`) finished with `result`. An error stops the sweep.
    fn accept(&self, index: usize, point: &P, result: &Result<R>) -> Result<()>;
}

/// The sink that keeps nothing.
#[derive(Clone, Copy, Debug, Default)]
pub struct Discard;

impl<P, R> Sink<P, R> for Discard {
    fn accept(&self, _: usize, _: &P, _: &Result<R>) -> Result<()> {
        Ok(())
    }
}

impl<P, R, F> Sink<P, R> for F
where
    F: Fn(usize, &P, &Result<R>) -> Result<()> + Sync,
{
    fn accept(&self, index: usize, point: &P, result: &Result<R>) -> Result<()> {
        self(index, point, result)
    }
}
