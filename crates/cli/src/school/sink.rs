//! The sink that writes a school run's files: each metrics row and collision is
//! appended and flushed (its bytes counted in a [`Mark`]), each snapshot goes to
//! `snapshots/t<time>.csv`, and each checkpoint to `checkpoint.json` (atomically,
//! after its snapshot) with the marks of the two CSV files at its time.

use std::fmt::Write as _;
use std::fs::File;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result};
use cohesion_studies::StudyError;
use cohesion_studies::school::{Collision, MetricsRow, SchoolSink, SchoolState};
use serde_json::Value;

use super::checkpoint::{Checkpoint, Mark};
use super::files::{collision_row, metrics_row};
use crate::num::N;

/// An appended CSV file and its mark.
pub(super) struct Csv {
    pub(super) path: PathBuf,
    pub(super) file: File,
    pub(super) mark: Mark,
}

impl Csv {
    /// `path` opened to append, its content so far marked by `mark`.
    pub(super) fn open(path: PathBuf, mark: Mark) -> Result<Self> {
        let file = std::fs::OpenOptions::new()
            .append(true)
            .open(&path)
            .with_context(|| format!("cannot open {}", path.display()))?;
        Ok(Csv { path, file, mark })
    }

    fn line(&mut self, text: &str) -> Result<(), StudyError> {
        let line = format!("{text}\n");
        let err = |e: std::io::Error| {
            StudyError::Sink(format!("cannot write {}: {e}", self.path.display()))
        };
        self.file.write_all(line.as_bytes()).map_err(err)?;
        self.file.flush().map_err(err)?;
        self.mark.add(line.as_bytes());
        Ok(())
    }
}

/// The sink of a run into `out`.
pub(super) struct Files<'a> {
    pub(super) out: &'a Path,
    pub(super) dim: usize,
    pub(super) metrics: Csv,
    pub(super) collisions: Csv,
    /// The run's identity (`super::checkpoint::run_key`).
    pub(super) run: Value,
    pub(super) t_end: f64,
    /// `--stop-at`: stop after the first checkpoint at or beyond this time.
    pub(super) stop_at: Option<f64>,
    /// `--abort-at`: stop after the first row or collision at or beyond this time.
    pub(super) abort_at: Option<f64>,
    pub(super) bar: &'a indicatif::ProgressBar,
    /// The time of the last checkpoint written by this process.
    pub(super) checkpoint_t: Option<f64>,
}

impl Files<'_> {
    /// The end of the process as a kill at `t` would leave the files (for testing).
    fn abort(&self, t: f64) -> Result<(), StudyError> {
        match self.abort_at {
            Some(at) if t >= at - 1e-12 && t < self.t_end - 1e-12 => Err(StudyError::Sink(
                format!("stopped at t = {t} as asked (--abort-at); continue with --resume"),
            )),
            _ => Ok(()),
        }
    }
}

impl SchoolSink for Files<'_> {
    fn metrics(&mut self, row: &MetricsRow) -> Result<(), StudyError> {
        self.metrics.line(&metrics_row(row))?;
        self.bar.set_message(format!("{:.2}", row.t));
        self.abort(row.t)
    }

    fn collision(&mut self, c: &Collision) -> Result<(), StudyError> {
        self.collisions.line(&collision_row(c))?;
        self.abort(c.t)
    }

    fn snapshot(
        &mut self,
        s: &SchoolState,
        subgroups: &[usize],
        checkpoint: bool,
    ) -> Result<(), StudyError> {
        let err = |e: anyhow::Error| StudyError::Sink(format!("{e:#}"));
        write_snapshot(self.out, s, subgroups, self.dim).map_err(err)?;
        if !checkpoint {
            return Ok(());
        }
        let c = Checkpoint {
            run: self.run.clone(),
            t_end: self.t_end,
            metrics: self.metrics.mark,
            collisions: self.collisions.mark,
            state: s.clone(),
        };
        let text = serde_json::to_string(&c).map_err(|e| StudyError::Sink(e.to_string()))?;
        crate::files::write_text(&self.out.join("checkpoint.json"), &text).map_err(err)?;
        self.checkpoint_t = Some(s.t);
        if self.stop_at.is_some_and(|t| s.t >= t - 1e-12) && s.t < self.t_end - 1e-12 {
            return Err(StudyError::Sink(format!(
                "stopped at t = {} as asked (--stop-at); continue with --resume",
                s.t
            )));
        }
        Ok(())
    }
}

/// The file name of the snapshot at `t` (the time to 10⁻³).
pub(super) fn snapshot_name(t: f64) -> String {
    format!("t{t:010.3}.csv")
}

/// The time in a snapshot's file name, if it is one.
pub(super) fn snapshot_time(name: &str) -> Option<f64> {
    name.strip_prefix('t')?.strip_suffix(".csv")?.parse().ok()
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
    let path = dir.join("snapshots").join(snapshot_name(s.t));
    crate::files::write_text(&path, &text)
}
