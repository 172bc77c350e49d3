//! The bad-input corpus: every case runs the built `cohesion` in a fresh directory,
//! under a memory cap (`ulimit -v`) and a time limit, and must fail the way the
//! documentation promises: exit code 2, one `error:` line on stderr naming the value
//! or flag at fault, no panic, no file left behind (unless the case says otherwise).
//! Every failing case is collected and all are reported at the end.

#[path = "bad_input/files.rs"]
mod files;
#[path = "bad_input/groups.rs"]
mod groups;
#[path = "bad_input/pairs.rs"]
mod pairs;
#[path = "bad_input/ratios.rs"]
mod ratios;
#[path = "bad_input/run.rs"]
mod run;
#[path = "bad_input/slurm.rs"]
mod slurm;
#[path = "bad_input/sweeps.rs"]
mod sweeps;

use std::sync::Mutex;
use std::sync::atomic::{AtomicUsize, Ordering};

use run::Case;

/// Parallel children (the machine has at least two cores).
const WORKERS: usize = 2;

#[test]
fn every_bad_input_is_refused_cleanly() {
    let cases: Vec<&Case> = [
        sweeps::CASES,
        pairs::CASES,
        ratios::CASES,
        groups::CASES,
        files::CASES,
        slurm::CASES,
    ]
    .into_iter()
    .flatten()
    .collect();
    let next = AtomicUsize::new(0);
    let failures = Mutex::new(Vec::new());
    std::thread::scope(|s| {
        for _ in 0..WORKERS {
            s.spawn(|| {
                loop {
                    let i = next.fetch_add(1, Ordering::Relaxed);
                    let Some(case) = cases.get(i) else { break };
                    if let Err(e) = run::check(i, case) {
                        failures
                            .lock()
                            .unwrap()
                            .push(format!("cohesion {}: {e}", case.args.join(" ")));
                    }
                }
            });
        }
    });
    let mut failures = failures.into_inner().unwrap();
    failures.sort();
    assert!(
        failures.is_empty(),
        "{} of {} cases failed:\n{}",
        failures.len(),
        cases.len(),
        failures.join("\n")
    );
}
