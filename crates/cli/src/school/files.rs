//! The files of a school run: `metrics.csv`, `collisions.csv`, `snapshots/` and
//! `checkpoint.json`, written by a [`SchoolSink`]; `summary.json`.

use std::fmt::Write as _;
use std::fs::File;
use std::io::Write as _;
use std::path::Path;

use anyhow::{Context, Result};
use cohesion_studies::school::{Collision, MetricsRow, SchoolSink, SchoolState, SchoolSummary};
use cohesion_studies::{Progress, StudyError};
use serde_json::Value;

use super::args::SchoolArgs;
use crate::num::N;

pub(super) const HEADER: &str =
    "t,alive,subgroups,largest,diverged_fraction,polarisation,milling,sizes";

/// `summary.json`: the study's summary and the process's peak memory.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
pub struct SummaryFile {
    /// The run's summary.
    #[serde(flatten)]
    pub summary: SchoolSummary,
    /// Peak resident memory of the process, KiB (Linux).
    pub peak_memory_kib: Option<u64>,
}

/// `checkpoint.json`: the state to resume from and the options of the run.
#[derive(serde::Serialize, serde::Deserialize)]
pub(super) struct Checkpoint {
    #[serde(flatten)]
    pub(super) state: SchoolState,
    pub(super) args: Value,
}

/// The process's peak resident memory (`VmHWM` of /proc/self/status, Linux), KiB.
pub fn peak_memory_kib() -> Option<u64> {
    let status = std::fs::read_to_string("/proc/self/status").ok()?;
    status
        .lines()
        .find(|l| l.starts_with("VmHWM:"))?
        .split_whitespace()
        .nth(1)?
        .parse()
        .ok()
}

/// A row of `metrics.csv`.
fn metrics_row(r: &MetricsRow) -> String {
    let sizes: Vec<String> = r.sizes.iter().map(|s| s.to_string()).collect();
    format!(
        "{},{},{},{},{},{},{},{}",
        N(r.t),
        r.alive,
        r.subgroups,
        r.largest,
        N(r.diverged_fraction),
        N(r.polarisation),
        N(r.milling),
        sizes.join(" ")
    )
}

/// The progress bar of a run (one step per metrics row).
pub(super) struct Bar(pub(super) indicatif::ProgressBar);

impl Progress for Bar {
    fn start(&self, total: usize, _done: usize) {
        self.0.set_length(total as u64);
    }
    fn advance(&self, n: usize) {
        self.0.inc(n as u64);
    }
    fn finish(&self) {
        self.0.finish_and_clear();
    }
}

/// The sink that writes the run's files.
pub(super) struct Files<'a> {
    pub(super) a: &'a SchoolArgs,
    pub(super) dim: usize,
    pub(super) metrics: File,
    pub(super) args: Value,
    pub(super) bar: &'a indicatif::ProgressBar,
}

fn sink_err(what: &Path) -> impl Fn(std::io::Error) -> StudyError + '_ {
    move |e| StudyError::Sink(format!("cannot write {}: {e}", what.display()))
}

impl SchoolSink for Files<'_> {
    fn metrics(&mut self, row: &MetricsRow) -> Result<(), StudyError> {
        let p = self.a.out.join("metrics.csv");
        writeln!(self.metrics, "{}", metrics_row(row)).map_err(sink_err(&p))?;
        self.metrics.flush().map_err(sink_err(&p))?;
        self.bar.set_message(format!("{:.2}", row.t));
        Ok(())
    }

    fn collision(&mut self, c: &Collision) -> Result<(), StudyError> {
        let p = self.a.out.join("collisions.csv");
        let mut f = std::fs::OpenOptions::new()
            .append(true)
            .create(true)
            .open(&p)
            .map_err(sink_err(&p))?;
        writeln!(
            f,
            "{},{},{},{},{}",
            N(c.t),
            c.swimmers[0],
            c.swimmers[1],
            c.contact,
            N(c.distance)
        )
        .map_err(sink_err(&p))
    }

    fn snapshot(
        &mut self,
        s: &SchoolState,
        subgroups: &[usize],
        checkpoint: bool,
    ) -> Result<(), StudyError> {
        let err = |e: anyhow::Error| StudyError::Sink(format!("{e:#}"));
        write_snapshot(&self.a.out, s, subgroups, self.dim).map_err(err)?;
        if !checkpoint {
            return Ok(());
        }
        let text = serde_json::to_string(&Checkpoint {
            state: s.clone(),
            args: self.args.clone(),
        })
        .map_err(|e| StudyError::Sink(e.to_string()))?;
        crate::files::write_text(&self.a.out.join("checkpoint.json"), &text).map_err(err)?;
        if self.a.stop_at.is_some_and(|t| s.t >= t - 1e-12) && s.t < self.a.t_end - 1e-12 {
            return Err(StudyError::Sink(format!(
                "stopped at t = {} as asked (--stop-at); continue with --resume",
                s.t
            )));
        }
        Ok(())
    }
}

/// `snapshots/t<time>.csv`: each swimmer's number (from 1), centre, orientation and
/// subgroup (0 = the largest).
fn write_snapshot(dir: &Path, s: &SchoolState, subgroups: &[usize], d: usize) -> Result<()> {
    let mut text = String::from(if d == 3 {
        "swimmer,x,y,z,nx,ny,nz,subgroup\n"
    } else {
        "swimmer,x,y,nx,ny,subgroup\n"
    });
    for (i, c) in s.state.chunks(2 * d).enumerate() {
        let v: Vec<String> = c.iter().map(|&v| N(v).to_string()).collect();
        writeln!(text, "{},{},{}", s.swimmers[i], v.join(","), subgroups[i])?;
    }
    std::fs::write(
        dir.join("snapshots").join(format!("t{:010.3}.csv", s.t)),
        text,
    )
    .context("cannot write a snapshot")
}
