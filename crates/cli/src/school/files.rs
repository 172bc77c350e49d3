//! The files of a school run: `metrics.csv`, `collisions.csv`, `snapshots/`,
//! `checkpoint.json` (written by a [`SchoolSink`]), the resume from a checkpoint,
//! the plots and the summary.

use std::fmt::Write as _;
use std::fs::File;
use std::io::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use cohesion_studies::school::{
    Collision, MetricsRow, SchoolOptions, SchoolSink, SchoolState, SchoolSummary, Start,
    initial_group, run_school,
};
use cohesion_studies::{Progress, StudyError};
use serde_json::Value;

use super::SchoolArgs;

const HEADER: &str = "t,alive,subgroups,largest,diverged_fraction,polarisation,milling,sizes";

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
struct Checkpoint {
    #[serde(flatten)]
    state: SchoolState,
    args: Value,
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
        r.t,
        r.alive,
        r.subgroups,
        r.largest,
        r.diverged_fraction,
        r.polarisation,
        r.milling,
        sizes.join(" ")
    )
}

/// The progress bar of a run (one step per metrics row).
struct Bar(indicatif::ProgressBar);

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
struct Files<'a> {
    a: &'a SchoolArgs,
    dim: usize,
    metrics: File,
    args: Value,
    bar: &'a indicatif::ProgressBar,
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
            c.t, c.swimmers[0], c.swimmers[1], c.contact, c.distance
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
        let v: Vec<String> = c.iter().map(|v| v.to_string()).collect();
        writeln!(text, "{},{},{}", s.swimmers[i], v.join(","), subgroups[i])?;
    }
    std::fs::write(
        dir.join("snapshots").join(format!("t{:010.3}.csv", s.t)),
        text,
    )
    .context("cannot write a snapshot")
}

/// The checkpoint of `--out`, checked against the options, with `metrics.csv` cut
/// back to the rows up to it.
fn resume(a: &SchoolArgs, args: &Value) -> Result<SchoolState> {
    let ckpt_path = a.out.join("checkpoint.json");
    let metrics_path = a.out.join("metrics.csv");
    let c: Checkpoint = serde_json::from_str(
        &std::fs::read_to_string(&ckpt_path)
            .with_context(|| format!("--resume: cannot read {}", ckpt_path.display()))?,
    )
    .context("--resume: malformed checkpoint")?;
    if c.args != *args {
        bail!(
            "--resume: {} belongs to a run with other options",
            ckpt_path.display()
        );
    }
    // Keep the metric rows up to the checkpoint.
    let old = std::fs::read_to_string(&metrics_path).unwrap_or_default();
    let mut kept = String::from(HEADER);
    kept.push('\n');
    for l in old.lines().skip(1) {
        if l.split(',')
            .next()
            .and_then(|v| v.parse::<f64>().ok())
            .is_some_and(|v| v <= c.state.t + 1e-9)
        {
            kept.push_str(l);
            kept.push('\n');
        }
    }
    std::fs::write(&metrics_path, kept)?;
    Ok(c.state)
}

/// Runs the school of `a` into its directory: the summary.
pub(super) fn run(a: &SchoolArgs, options: &SchoolOptions) -> Result<SchoolSummary> {
    std::fs::create_dir_all(a.out.join("snapshots"))
        .with_context(|| format!("cannot create {}", a.out.display()))?;
    let args = serde_json::to_value(a)?;
    let metrics_path = a.out.join("metrics.csv");
    let dim = if options.model == cohesion_model::ModelKind::TwoD {
        2
    } else {
        3
    };
    let start = if a.resume {
        Start::Resume(resume(a, &args)?)
    } else {
        let x = initial_group(options.model, &a.arrangement()?)?;
        std::fs::write(&metrics_path, format!("{HEADER}\n"))?;
        std::fs::write(
            a.out.join("collisions.csv"),
            "t,swimmer_a,swimmer_b,what,distance\n",
        )?;
        Start::Fresh(x)
    };
    let bar = indicatif::ProgressBar::new(0);
    bar.set_style(
        indicatif::ProgressStyle::with_template("{bar:40} t = {msg} ({eta} left)")
            .expect("template"),
    );
    let mut sink = Files {
        a,
        dim,
        metrics: std::fs::OpenOptions::new()
            .append(true)
            .open(&metrics_path)
            .with_context(|| format!("cannot open {}", metrics_path.display()))?,
        args,
        bar: &bar,
    };
    let end = run_school(start, options, &mut sink, &Bar(bar.clone()))?;
    plot(&a.out, &end.state, &end.subgroups, &end.summary, dim)?;
    Ok(end.summary)
}

/// The rows of `metrics.csv` (of this process and of the runs it resumed).
fn read_metrics(path: &PathBuf) -> Result<Vec<MetricsRow>> {
    let text = std::fs::read_to_string(path)?;
    Ok(text
        .lines()
        .skip(1)
        .filter_map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            let v: Vec<f64> = f.iter().take(7).filter_map(|v| v.parse().ok()).collect();
            (v.len() == 7).then(|| MetricsRow {
                t: v[0],
                alive: v[1] as usize,
                subgroups: v[2] as usize,
                largest: v[3] as usize,
                diverged_fraction: v[4],
                polarisation: v[5],
                milling: v[6],
                sizes: f
                    .get(7)
                    .map(|s| s.split(' ').filter_map(|n| n.parse().ok()).collect())
                    .unwrap_or_default(),
            })
        })
        .collect())
}

/// `metrics.svg` and `snapshot.svg`.
fn plot(
    dir: &Path,
    s: &SchoolState,
    subgroups: &[usize],
    summary: &SchoolSummary,
    d: usize,
) -> Result<()> {
    let rows = read_metrics(&dir.join("metrics.csv"))?;
    crate::files::write_svg(
        &dir.join("metrics.svg"),
        cohesion_plot::school::metrics_chart(&rows),
    )?;
    crate::files::write_svg(
        &dir.join("snapshot.svg"),
        cohesion_plot::school::snapshot_chart(&s.state, d, subgroups, &summary.last.subgroups),
    )
}
