//! Cooperative cancellation of a long computation on one thread: the caller runs it
//! inside [`with_cancel`] with a flag it may set from another thread (a front end's
//! Ctrl-C); the integration driver ([`crate::integrate`]) checks the flag at every
//! step and stops with [`crate::AnalysisError::Cancelled`] once it is set, so every
//! study built on integrations (shooting, continuation, connections, simulations)
//! ends within one step. The flag is the calling thread's own: computations on other
//! threads are not affected (parallel sweeps cancel between their items instead).

use std::cell::RefCell;
use std::sync::Arc;
use std::sync::atomic::{AtomicBool, Ordering};

thread_local! {
    static FLAG: RefCell<Option<Arc<AtomicBool>>> = const { RefCell::new(None) };
}

/// Runs `f` on this thread with the cancel flag `flag` (the previous flag is
/// restored afterwards, also if `f` panics).
pub fn with_cancel<T>(flag: Arc<AtomicBool>, f: impl FnOnce() -> T) -> T {
    struct Restore(Option<Arc<AtomicBool>>);
    impl Drop for Restore {
        fn drop(&mut self) {
            let previous = self.0.take();
            FLAG.with(|cell| *cell.borrow_mut() = previous);
        }
    }
    let _restore = Restore(FLAG.with(|cell| cell.borrow_mut().replace(flag)));
    f()
}

/// Whether the computation on this thread was asked to stop.
pub fn cancelled() -> bool {
    FLAG.with(|cell| {
        cell.borrow()
            .as_ref()
            .is_some_and(|f| f.load(Ordering::Relaxed))
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_flag_is_the_threads_and_is_restored() {
        let flag = Arc::new(AtomicBool::new(false));
        assert!(!cancelled());
        with_cancel(flag.clone(), || {
            assert!(!cancelled());
            flag.store(true, Ordering::Relaxed);
            assert!(cancelled());
            // Another thread does not see it.
            assert!(!std::thread::spawn(cancelled).join().unwrap());
        });
        assert!(!cancelled());
    }
}
