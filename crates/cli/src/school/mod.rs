//! `cohesion school`: N swimmers from an arrangement (or a file), run by
//! `cohesion_studies::school::run_school`, with the time series written to files.
//!
//! The run advances in chunks of `--metrics-dt`; after each chunk the metrics are
//! appended (and flushed) to `metrics.csv`, and at t = 0, every `--snapshot-dt` (a
//! whole multiple of `--metrics-dt`) and at the end the state is written to
//! `snapshots/t<time>.csv` and then to `checkpoint.json` (atomically). Collision
//! policy (`--on-collision`): `stop` ends the run at the first contact of two
//! swimmers; `remove` takes the pair out and continues (every collision is in
//! `collisions.csv` with its time, the swimmers' numbers from 1, and the limiting
//! distance; the run stops when fewer than two would remain). Swimmers are numbered
//! from 1 in every file and in the JSON.
//!
//! Rules:
//! - limits before any file ([`size`]): swimmers counted from the options against
//!   the memory budget, at most 10⁶ metric rows and 10⁵ snapshots, the bytes to be
//!   written against the free disk space; a refusal is one line naming the flag;
//! - a directory holding another run's output is refused unless `--resume` or
//!   `--force` (which removes that run's files, and only those: [`outdir`]);
//! - a checkpoint names its run by the options that decide the results, not by path
//!   spellings, and records how far `metrics.csv` and `collisions.csv` had got
//!   ([`checkpoint`]); `--resume` refuses a differing option by its flag, a damaged
//!   checkpoint or CSV file, and otherwise cuts the directory back to the checkpoint
//!   and goes on, so the files equal those of one run straight through — also with
//!   a larger `--t-end`, which extends the run; without a checkpoint the run starts
//!   from t = 0 (said on stderr).

mod args;
mod checkpoint;
mod files;
mod outdir;
mod run;
mod sink;
mod size;

use anyhow::Result;
use cohesion_studies::school::SchoolSummary;

pub use args::SchoolArgs;
pub use files::{SummaryFile, peak_memory_kib};

/// `cohesion school`.
pub fn run(a: &SchoolArgs) -> Result<()> {
    crate::interrupt::install();
    let options = a.options()?;
    let summary = run::run(a, &options)?;
    let file = SummaryFile {
        summary,
        peak_memory_kib: peak_memory_kib(),
    };
    crate::files::write_text(
        &a.out.join("summary.json"),
        &serde_json::to_string_pretty(&file)?,
    )?;
    if a.json {
        crate::json::print_json(&file)
    } else {
        eprintln!("{}", one_line(&file.summary, a));
        Ok(())
    }
}

/// The limits of the run of `a` (memory, rows, snapshots, disk), checked without
/// writing anything (for `cohesion ensemble`, before its first member).
pub fn check(a: &SchoolArgs) -> Result<()> {
    size::check(&a.options()?, &a.arrangement()?, &a.out).map(|_| ())
}

/// The human summary of a run.
fn one_line(s: &SchoolSummary, a: &SchoolArgs) -> String {
    let m = &s.last;
    format!(
        "{} swimmers ({} left) to t = {:.3}{}: {} subgroup(s) {:?}, diverged fraction {:.3}, polarisation {:.3}, milling {:.3}; wrote {}",
        s.swimmers,
        s.alive,
        s.t_final,
        s.stopped
            .as_ref()
            .map_or(String::new(), |r| format!(" ({r})")),
        m.subgroups.len(),
        &m.subgroups[..m.subgroups.len().min(8)],
        m.diverged_fraction,
        m.polarisation,
        m.milling,
        a.out.display()
    )
}
