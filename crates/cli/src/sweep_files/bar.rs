//! The progress bar of a sweep (indicatif), as the studies' [`Progress`] observer.

use cohesion_studies::Progress;
use indicatif::ProgressBar;

/// A progress bar on stderr over the points still to compute.
pub struct Bar(ProgressBar);

impl Bar {
    /// A bar counting `what` (e.g. `configurations`).
    pub fn new(what: &str) -> Bar {
        Bar(crate::progress::bar(
            &format!("{{bar:40}} {{pos}}/{{len}} {what}, {{per_sec}}, {{eta}} left"),
            what,
        ))
    }
}

impl Progress for Bar {
    fn start(&self, total: usize, done: usize) {
        self.0.set_length(total.saturating_sub(done) as u64);
        self.0.reset();
    }
    fn advance(&self, n: usize) {
        self.0.inc(n as u64);
    }
    fn finish(&self) {
        self.0.finish_and_clear();
    }
    /// A stop asked by SIGTERM or SIGINT ([`crate::interrupt`]).
    fn cancelled(&self) -> bool {
        crate::interrupt::requested()
    }
    fn cancel_flag(&self) -> Option<std::sync::Arc<std::sync::atomic::AtomicBool>> {
        Some(crate::interrupt::flag())
    }
}
