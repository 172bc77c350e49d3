//! Observers of long studies and the thread count of a call.
//!
//! A study that runs many items (the points of a sweep, the members of an ensemble,
//! the steps of a school) reports to a [`Progress`] observer that the caller plugs
//! in (argmin's observer pattern): the CLI draws a bar, a notebook may print, a test
//! may cancel. Observers are called from worker threads, so they are `Sync`.

use crate::error::{Result, StudyError};

/// What a study tells its observer.
pub trait Progress: Sync {
    /// The study starts `total` items (of which `done` were already finished, for a
    /// resumed run).
    fn start(&self, _total: usize, _done: usize) {}
    /// One more item finished.
    fn advance(&self, _n: usize) {}
    /// The study is done (also on error).
    fn finish(&self) {}
    /// Whether the study should stop early; checked between items.
    fn cancelled(&self) -> bool {
        false
    }
    /// The flag behind [`Progress::cancelled`], if the observer has one: a sweep
    /// hands it to the integrations of the items in progress
    /// (`cohesion_analysis::cancel`), so that they stop within a step too, and
    /// counts such an item as not done.
    fn cancel_flag(&self) -> Option<std::sync::Arc<std::sync::atomic::AtomicBool>> {
        None
    }
}

/// The observer that ignores everything.
#[derive(Clone, Copy, Debug, Default)]
pub struct Silent;
impl Progress for Silent {}

/// The most worker threads a call may ask for: 64 per core (more only adds
/// scheduling cost and memory).
pub fn max_threads() -> usize {
    64 * std::thread::available_parallelism().map_or(1, |n| n.get())
}

/// Runs `f` on a pool of `threads` workers (`None`: one per core), so that one call
/// can use fewer (or more) threads than the global pool.
pub fn with_threads<T: Send>(threads: Option<usize>, f: impl FnOnce() -> T + Send) -> Result<T> {
    if let Some(n) = threads
        && (n == 0 || n > max_threads())
    {
        return Err(StudyError::invalid(
            "threads",
            n,
            format!("between 1 and {} (64 per core)", max_threads()),
        ));
    }
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(threads.unwrap_or(0))
        .build()
        .map_err(|e| StudyError::failed("thread pool", e))?;
    Ok(pool.install(f))
}
