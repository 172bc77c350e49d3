//! A school run into its directory: a fresh start or the resume from the checkpoint,
//! the run through the file sink, the plots.

use std::path::{Path, PathBuf};

use anyhow::{Context, Result, bail};
use cohesion_studies::school::{
    MetricsRow, SchoolOptions, SchoolState, SchoolSummary, Start, initial_group, run_school,
};
use serde_json::Value;

use super::args::SchoolArgs;
use super::files::{Bar, Checkpoint, Files, HEADER};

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
    let bar = crate::progress::bar("{bar:40} t = {msg} ({eta} left)", "metrics rows");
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
