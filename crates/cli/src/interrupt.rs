//! Graceful stops on SIGTERM and SIGINT for the long resumable commands (sweeps,
//! school runs, ensembles): the first signal sets a flag that their progress
//! observers report as cancelled (`cohesion_studies::Progress::cancelled`), so the
//! run stops between items (a sweep) or chunks (a school), keeps what it finished
//! for `--resume` and exits with code [`EXIT_CODE`]. A second SIGINT (Ctrl-C twice)
//! ends the process at once; a second SIGTERM does not, since a job script may pass
//! on the SIGTERM that Slurm has already sent to every process of the job (at the
//! time limit, on `scancel`, on `scontrol requeue`), and Slurm follows it with
//! SIGKILL if the process has not ended (docs/cli.md, "Running on a Slurm cluster").
//!
//! Commands that do not call [`install`] keep the default action of the signals.

use std::sync::atomic::{AtomicBool, Ordering};
use std::sync::{Arc, OnceLock};

/// The exit code of a run stopped by a signal (what shells report for SIGTERM).
pub const EXIT_CODE: u8 = 143;

static FLAG: OnceLock<Arc<AtomicBool>> = OnceLock::new();

/// The flag set by the first SIGTERM or SIGINT after [`install`].
pub fn flag() -> Arc<AtomicBool> {
    FLAG.get_or_init(|| Arc::new(AtomicBool::new(false)))
        .clone()
}

/// Whether a stop was asked for.
pub fn requested() -> bool {
    FLAG.get().is_some_and(|f| f.load(Ordering::Relaxed))
}

/// Installs the handlers (idempotent): SIGTERM and the first SIGINT set [`flag`],
/// a second SIGINT terminates the process (exit code 1).
pub fn install() {
    static ONCE: OnceLock<()> = OnceLock::new();
    ONCE.get_or_init(|| {
        let f = flag();
        use signal_hook::consts::{SIGINT, SIGTERM};
        // The order matters: the shutdown condition is checked before the flag is set,
        // so the first SIGINT only sets it and the second exits.
        let _ = signal_hook::flag::register_conditional_shutdown(SIGINT, 1, f.clone());
        let _ = signal_hook::flag::register(SIGINT, f.clone());
        let _ = signal_hook::flag::register(SIGTERM, f);
    });
}

/// The error of a run stopped by a signal: what was kept and how to continue.
/// `main` exits with [`EXIT_CODE`] when a command fails with it.
#[derive(Debug)]
pub struct Interrupted {
    /// What the run kept, e.g. `812 of 1563 points in part-3.csv.partial`.
    pub kept: String,
}

impl std::fmt::Display for Interrupted {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "stopped by a signal: {}; continue with --resume",
            self.kept
        )
    }
}

impl std::error::Error for Interrupted {}
