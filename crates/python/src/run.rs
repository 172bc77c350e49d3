//! Running a study off the interpreter's thread: the study runs on a worker thread
//! with the GIL released, while the calling thread wakes every 100 ms to check for
//! Ctrl-C (`PyErr_CheckSignals`) and to hand progress to the caller's callback.
//!
//! Ctrl-C sets the cancel flag, which is both the study's [`Progress`] observer's
//! (sweeps, schools and milling tables stop between items) and the worker thread's
//! integration flag (`cohesion_analysis::cancel`: every integration stops within a
//! step, so shooting, continuation, connections and simulations stop too); the call
//! raises `KeyboardInterrupt`. A panic of the study is a `RuntimeError`.

use std::sync::Arc;
use std::sync::atomic::{AtomicBool, AtomicUsize, Ordering};
use std::sync::mpsc;
use std::time::{Duration, Instant};

use cohesion_studies::Progress;
use pyo3::exceptions::PyRuntimeError;
use pyo3::prelude::*;

/// How often the calling thread wakes.
const POLL: Duration = Duration::from_millis(100);
/// How often the progress callback is called.
const REPORT: Duration = Duration::from_millis(500);

/// The observer of a study run from Python: counts, and the cancel flag.
#[derive(Default)]
pub struct Watch {
    total: AtomicUsize,
    done: AtomicUsize,
    cancel: Arc<AtomicBool>,
}

impl Progress for Watch {
    fn start(&self, total: usize, done: usize) {
        self.total.store(total, Ordering::Relaxed);
        self.done.store(done, Ordering::Relaxed);
    }
    fn advance(&self, n: usize) {
        self.done.fetch_add(n, Ordering::Relaxed);
    }
    fn cancelled(&self) -> bool {
        self.cancel.load(Ordering::Relaxed)
    }
    fn cancel_flag(&self) -> Option<Arc<AtomicBool>> {
        Some(self.cancel.clone())
    }
}

impl Watch {
    fn counts(&self) -> (usize, usize) {
        (
            self.done.load(Ordering::Relaxed),
            self.total.load(Ordering::Relaxed),
        )
    }
}

/// Runs `study` on a worker thread with the GIL released; `report` (a callable
/// `(done, total)`, or `None`) is called every half second and once at the end.
pub fn run<T: Send>(
    py: Python<'_>,
    report: Option<&Bound<'_, PyAny>>,
    study: impl FnOnce(&Watch) -> T + Send,
) -> PyResult<T> {
    let watch = Watch::default();
    let (tx, rx) = mpsc::channel::<()>();
    std::thread::scope(|s| {
        let worker = s.spawn(|| {
            let flag = watch.cancel.clone();
            // A pool of this call's own, so that rayon's global pool never starts: a
            // process forked after a study (multiprocessing's `fork`) would hang in it.
            let r = cohesion_studies::with_threads(None, || {
                cohesion_analysis::cancel::with_cancel(flag, || study(&watch))
            });
            drop(tx);
            r
        });
        let mut interrupted = None;
        let mut last = Instant::now();
        let mut rx = rx;
        loop {
            // A disconnected channel: the worker is done (or panicked).
            let (waited, back) = py.detach(move || (rx.recv_timeout(POLL), rx));
            rx = back;
            if waited != Err(mpsc::RecvTimeoutError::Timeout) {
                break;
            }
            if interrupted.is_none()
                && let Err(e) = py.check_signals()
            {
                watch.cancel.store(true, Ordering::Relaxed);
                interrupted = Some(e);
            }
            if let Some(cb) = report
                && interrupted.is_none()
                && last.elapsed() >= REPORT
            {
                last = Instant::now();
                if let Err(e) = cb.call1(watch.counts()) {
                    watch.cancel.store(true, Ordering::Relaxed);
                    interrupted = Some(e);
                }
            }
        }
        let result = py.detach(|| worker.join());
        if let Some(e) = interrupted {
            return Err(e);
        }
        if let Some(cb) = report {
            cb.call1(watch.counts())?;
        }
        let pooled = result.map_err(|p| {
            let what = p
                .downcast_ref::<&str>()
                .map(|s| s.to_string())
                .or_else(|| p.downcast_ref::<String>().cloned())
                .unwrap_or_default();
            PyRuntimeError::new_err(format!(
                "internal error of cohesion (please report it): {what}"
            ))
        })?;
        pooled.map_err(crate::errors::to_py)
    })
}
