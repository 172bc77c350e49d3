//! `cohesion school`: N swimmers from an arrangement (or a file), run by
//! `cohesion_studies::school::run_school`, with the time series written to files.
//!
//! The run advances in chunks of `--metrics-dt`; after each chunk the metrics are
//! appended (and flushed) to `metrics.csv`, and at every `--snapshot-dt` the state is
//! written to `snapshots/t<time>.csv` and to `checkpoint.json` (atomically). With
//! `--resume` a run continues from its checkpoint, dropping metric rows after it.
//! Collision policy (`--on-collision`): `stop` ends the run at the first contact of
//! two swimmers; `remove` takes the pair out and continues (every collision is in
//! `collisions.csv` with its time, the swimmers' numbers from 1, and the limiting
//! distance; the run stops when fewer than two would remain). Swimmers are numbered
//! from 1 in every file and in the JSON.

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
