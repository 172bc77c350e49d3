//! A school run into its directory: the limits, then a fresh start (refused into a
//! directory holding another run's output unless `--force`) or the resume from the
//! checkpoint (the directory cut back to it), the run through the file sink, the
//! plots.

use std::path::Path;

use anyhow::{Context, Result, bail};
use cohesion_studies::StudyError;
use cohesion_studies::school::{
    Arrangement, MetricsRow, SchoolOptions, SchoolState, SchoolSummary, Start, initial_group,
    limits::swimmer_count, run_school,
};
use serde_json::Value;

use super::args::SchoolArgs;
use super::checkpoint::{self, Mark, difference, run_key};
use super::files::{COLLISIONS_HEADER, HEADER};
use super::outdir::{beyond_start, output, remove_output, rewind};
use super::sink::{Csv, Files};

/// Where a run starts and the marks of its two CSV files there.
type Begin = (Start, Mark, Mark);

/// The start from the checkpoint of `--out`, checked against the run and cut back
/// to; `None` if there is no checkpoint (the run starts afresh, said on stderr).
fn resume(
    a: &SchoolArgs,
    o: &SchoolOptions,
    arr: &Arrangement,
    run: &Value,
) -> Result<Option<Begin>> {
    let path = a.out.join("checkpoint.json");
    let Some(c) = checkpoint::read(&a.out)? else {
        if let Some(what) = beyond_start(&a.out) {
            bail!(
                "--resume: {} holds a run's output ({what}) but no checkpoint.json to continue it from; --force replaces it",
                a.out.display()
            );
        }
        eprintln!(
            "school: no checkpoint in {} (the run stopped before its first one): starting from t = 0",
            a.out.display()
        );
        return Ok(None);
    };
    if let Some(d) = difference(&c.run, run) {
        bail!(
            "--resume: {d} ({} belongs to another run; --force replaces it)",
            path.display()
        );
    }
    let initial = usize::try_from(swimmer_count(arr)).unwrap_or(usize::MAX);
    c.state.check(o, initial, c.t_end).map_err(|e| match e {
        StudyError::Failed { reason, .. } => {
            anyhow::anyhow!("--resume: {} is damaged: {reason}", path.display())
        }
        e => crate::flags::to_cli(e),
    })?;
    let t = c.state.t;
    if o.t_end > t + 1e-12 && !o.on_metrics_grid(t) {
        bail!(
            "--t-end: the run ended at t = {t}, not a multiple of --metrics-dt {}, and cannot be extended exactly; --force runs it afresh",
            o.metrics_dt
        );
    }
    rewind(&a.out, &c, o)?;
    eprintln!("school: resuming {} from t = {t}", a.out.display());
    Ok(Some((Start::Resume(c.state), c.metrics, c.collisions)))
}

/// A fresh start: the initial group, the directory emptied of an earlier run's
/// output (refused without `--force` or `--resume`) and the headers written.
fn fresh(a: &SchoolArgs, o: &SchoolOptions, arr: &Arrangement) -> Result<Begin> {
    let found = output(&a.out);
    if !found.is_empty() && !a.force && !a.resume {
        bail!(
            "{} holds the output of another run ({}): --resume continues it, --force replaces it",
            a.out.display(),
            found.join(", ")
        );
    }
    let x = initial_group(o.model, arr).map_err(crate::flags::to_cli)?;
    remove_output(&a.out)?;
    std::fs::create_dir_all(a.out.join("snapshots"))
        .with_context(|| format!("cannot create {}", a.out.display()))?;
    let mut marks = [Mark::EMPTY; 2];
    for (k, (name, header)) in [
        ("metrics.csv", HEADER),
        ("collisions.csv", COLLISIONS_HEADER),
    ]
    .into_iter()
    .enumerate()
    {
        let text = format!("{header}\n");
        let p = a.out.join(name);
        crate::files::write_text(&p, &text)?;
        marks[k].add(text.as_bytes());
    }
    Ok((Start::Fresh(x), marks[0], marks[1]))
}

/// Runs the school of `a` into its directory: the summary.
pub(super) fn run(a: &SchoolArgs, options: &SchoolOptions) -> Result<SchoolSummary> {
    let arrangement = a.arrangement()?;
    super::size::check(options, &arrangement, &a.out)?;
    if a.resume && a.force {
        bail!("--force conflicts with --resume: --force starts afresh, --resume continues");
    }
    let run = run_key(&arrangement, options)?;
    let begun = match a.resume {
        true => resume(a, options, &arrangement, &run)?,
        false => None,
    };
    let (start, m, c) = match begun {
        Some(b) => b,
        None => fresh(a, options, &arrangement)?,
    };
    std::fs::create_dir_all(a.out.join("snapshots"))
        .with_context(|| format!("cannot create {}", a.out.display()))?;
    let dim = if options.model == cohesion_model::ModelKind::TwoD {
        2
    } else {
        3
    };
    let bar = crate::progress::bar("{bar:40} t = {msg} ({eta} left)", "metrics rows");
    let mut sink = Files {
        out: &a.out,
        dim,
        metrics: Csv::open(a.out.join("metrics.csv"), m)?,
        collisions: Csv::open(a.out.join("collisions.csv"), c)?,
        run,
        t_end: options.t_end,
        stop_at: a.stop_at,
        abort_at: a.abort_at,
        bar: &bar,
        checkpoint_t: None,
    };
    let end = match run_school(
        start,
        options,
        &mut sink,
        &crate::progress::Bar(bar.clone()),
    ) {
        Err(StudyError::Cancelled { .. }) => return Err(interrupted(&a.out, sink.checkpoint_t)),
        r => r.map_err(crate::flags::to_cli)?,
    };
    plot(&a.out, &end.state, &end.subgroups, &end.summary, dim)?;
    Ok(end.summary)
}

/// The error of a run stopped by a signal, its last checkpoint at `t` (`None`: the
/// one it resumed from, or none written).
fn interrupted(out: &Path, t: Option<f64>) -> anyhow::Error {
    let t = t.or_else(|| checkpoint::read(out).ok().flatten().map(|c| c.state.t));
    let kept = match t {
        Some(t) => format!("the run up to t = {t} in {}", out.display()),
        None => format!("no checkpoint in {}", out.display()),
    };
    crate::interrupt::Interrupted { kept }.into()
}

/// The rows of `metrics.csv` (of this process and of the runs it resumed), read a
/// line at a time, without the subgroup sizes.
fn read_metrics(path: &Path) -> Result<Vec<MetricsRow>> {
    use std::io::BufRead as _;
    let f = std::fs::File::open(path).with_context(|| format!("cannot read {}", path.display()))?;
    let mut rows = Vec::new();
    for l in std::io::BufReader::new(f).lines().skip(1) {
        let l = l.with_context(|| format!("cannot read {}", path.display()))?;
        let v: Vec<f64> = l
            .split(',')
            .take(7)
            .filter_map(|v| v.parse().ok())
            .collect();
        if v.len() == 7 {
            rows.push(MetricsRow {
                t: v[0],
                alive: v[1] as usize,
                subgroups: v[2] as usize,
                largest: v[3] as usize,
                diverged_fraction: v[4],
                polarisation: v[5],
                milling: v[6],
                sizes: Vec::new(), // not plotted (a row may list N sizes)
            });
        }
    }
    Ok(rows)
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
