//! Parallel, interruptible, shardable sweeps of the classifier over lists of
//! configurations.
//!
//! * Points are numbered in a deterministic order (the grid's, or the file's);
//!   every result is a pure function of its point, so the output does not depend on
//!   the number of threads.
//! * While running, finished rows are appended (and flushed) to `<out>.partial`,
//!   with the sweep's description in `<out>.partial.json`. A sweep killed at any
//!   point and run again with `--resume` skips the rows already there (a torn last
//!   line is recomputed) and writes the same final file as an uninterrupted run;
//!   the final CSV and its JSON sidecar are written through a temporary file and a
//!   rename, and the partial files are then removed.
//! * `--shard K/N` computes the points whose index is K − 1 modulo N; `cohesion
//!   merge` joins the parts into the file a single run gives.

use std::collections::BTreeMap;
use std::fmt::Write as _;
use std::io::{BufRead, Write as _};
use std::path::{Path, PathBuf};
use std::sync::Mutex;

use anyhow::{Context, Result, bail};
use cohesion_model::ModelKind;
use indicatif::{ParallelProgressIterator, ProgressBar, ProgressStyle};
use rayon::prelude::*;
use serde_json::{Value, json};

use cohesion_studies::ClassifyOptions;
use cohesion_studies::classify::{Classification, classify_model};

/// Column names of sweep files.
pub const HEADER: &str = "index,dx,dy,dtheta,class,t_event,period,rotation,winding1,winding2,self_intersections1,self_intersections2,heading_reversals1,heading_reversals2,translation_x,translation_y,mutual_crossings";

/// Column names of non-planar sweep files (paper §III.D parameters, angles in degrees).
pub const NONPLANAR_HEADER: &str = "index,dx,dy,dz,dalpha,dbeta,class,t_event,period,returns,omega1,omega2,rotation_number,lab_rotation_per_return";

/// A grid axis `start:stop:count` (count evenly spaced values, both ends included).
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct Axis {
    /// As written.
    pub spec: String,
    /// The values.
    #[serde(skip)]
    pub values: Vec<f64>,
}

/// Parses `start:stop:count`; angles may use `pi` (e.g. `-pi:pi:25`).
pub fn parse_axis(name: &str, s: &str) -> Result<Axis> {
    let parts: Vec<&str> = s.split(':').collect();
    if parts.len() != 3 {
        bail!("{name}: expected start:stop:count, got {s:?}");
    }
    let a = crate::angle::parse_angle(parts[0]).map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
    let b = crate::angle::parse_angle(parts[1]).map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
    let n: usize = parts[2]
        .trim()
        .parse()
        .with_context(|| format!("{name}: count {:?} is not a whole number", parts[2]))?;
    if !(a.is_finite() && b.is_finite()) {
        bail!("{name}: bounds must be finite, got {a} and {b}");
    }
    if n == 0 {
        bail!("{name}: the grid is empty (count 0)");
    }
    if b < a {
        bail!("{name}: reversed grid {s:?} (stop {b} is below start {a})");
    }
    if n == 1 && a != b {
        bail!("{name}: a single point needs start = stop, got {s:?}");
    }
    let values = (0..n)
        .map(|k| {
            if n == 1 {
                a
            } else {
                a + (b - a) * k as f64 / (n - 1) as f64
            }
        })
        .collect();
    Ok(Axis {
        spec: s.to_string(),
        values,
    })
}

/// What a sweep covers.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct SweepSpec {
    /// Model.
    pub model: ModelKind,
    /// Description of the points (grid axes or the points file).
    pub points: Value,
    /// Classifier options.
    pub options: ClassifyOptions,
    /// Program version.
    pub version: String,
    /// Number of points.
    pub count: usize,
    /// The CSV header (column names) of the sweep's rows: [`HEADER`] for planar
    /// sweeps, [`NONPLANAR_HEADER`] for non-planar ones. Not part of the description
    /// (it follows from it).
    #[serde(skip)]
    pub header: String,
}

/// Points of a grid, Δθ outermost, then Δx, then Δy.
pub fn grid_points(dx: &Axis, dy: &Axis, dtheta: &[f64]) -> Vec<[f64; 3]> {
    let mut v = Vec::with_capacity(dx.values.len() * dy.values.len() * dtheta.len());
    for &t in dtheta {
        for &x in &dx.values {
            for &y in &dy.values {
                v.push([x, y, t]);
            }
        }
    }
    v
}

/// Reads a points file with a header naming the columns `dx,dy,dtheta`.
pub fn read_points(path: &Path) -> Result<Vec<[f64; 3]>> {
    let text = std::fs::read_to_string(path)
        .with_context(|| format!("cannot read points file {}", path.display()))?;
    let mut lines = text.lines().filter(|l| !l.trim().is_empty());
    let header: Vec<String> = lines
        .next()
        .with_context(|| format!("points file {} is empty", path.display()))?
        .split(',')
        .map(|h| h.trim().to_string())
        .collect();
    let col = |name: &str| {
        header.iter().position(|h| h == name).with_context(|| {
            format!(
                "points file {} has no column {name:?} (header {header:?})",
                path.display()
            )
        })
    };
    let (ix, iy, it) = (col("dx")?, col("dy")?, col("dtheta")?);
    let mut pts = Vec::new();
    for (k, line) in lines.enumerate() {
        let f: Vec<&str> = line.split(',').map(|v| v.trim()).collect();
        let get = |i: usize, name: &str| -> Result<f64> {
            let s = f
                .get(i)
                .with_context(|| format!("{} line {}: missing {name}", path.display(), k + 2))?;
            let v = crate::angle::parse_angle(s).map_err(|_| {
                anyhow::anyhow!(
                    "{} line {}: {name} {s:?} is not a number",
                    path.display(),
                    k + 2
                )
            })?;
            if !v.is_finite() {
                bail!(
                    "{} line {}: {name} must be finite, got {v}",
                    path.display(),
                    k + 2
                );
            }
            Ok(v)
        };
        pts.push([get(ix, "dx")?, get(iy, "dy")?, get(it, "dtheta")?]);
    }
    if pts.is_empty() {
        bail!("points file {} lists no points", path.display());
    }
    Ok(pts)
}

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| format!("{x}"))
}

/// One CSV row (without newline).
pub fn row(index: usize, q: [f64; 3], c: &Classification) -> String {
    let mut s = format!("{index},{},{},{},{}", q[0], q[1], q[2], c.class);
    let w = c
        .windings
        .map(|w| (Some(w[0]), Some(w[1])))
        .unwrap_or((None, None));
    let si = c
        .self_intersections
        .map_or((String::new(), String::new()), |v| {
            (v[0].to_string(), v[1].to_string())
        });
    let hr = c
        .heading_reversals
        .map_or((String::new(), String::new()), |v| {
            (v[0].to_string(), v[1].to_string())
        });
    let tr = c
        .translation
        .map(|t| (Some(t[0]), Some(t[1])))
        .unwrap_or((None, None));
    write!(
        s,
        ",{},{},{},{},{},{},{},{},{},{},{},{}",
        opt(c.t_event),
        opt(c.period),
        opt(c.rotation),
        opt(w.0),
        opt(w.1),
        si.0,
        si.1,
        hr.0,
        hr.1,
        opt(tr.0),
        opt(tr.1),
        c.mutual_crossings.map_or(String::new(), |m| m.to_string())
    )
    .expect("writing to a string");
    s
}

/// The row of a point whose classification failed: the class `error`, no evidence.
pub fn error_row(index: usize, q: [f64; 3]) -> String {
    format!("{index},{},{},{},error,,,,,,,,,,,,", q[0], q[1], q[2])
}

/// Class counts of a set of rows.
/// The column of the class in rows with this header.
pub fn class_column(header: &str) -> usize {
    header.split(',').position(|c| c == "class").unwrap_or(4)
}

fn counts(rows: &BTreeMap<usize, String>, column: usize) -> BTreeMap<String, usize> {
    let mut m = BTreeMap::new();
    for r in rows.values() {
        let class = r.split(',').nth(column).unwrap_or("").to_string();
        *m.entry(class).or_insert(0) += 1;
    }
    m
}

fn sidecar(
    spec: &SweepSpec,
    rows: &BTreeMap<usize, String>,
    shard: Option<(usize, usize)>,
) -> Value {
    json!({
        "spec": spec,
        "shard": shard.map(|(k, n)| json!({"k": k, "n": n})),
        "rows": rows.len(),
        "class_counts": counts(rows, class_column(&spec.header)),
    })
}

fn write_atomic(path: &Path, text: &str) -> Result<()> {
    let tmp = path.with_extension("tmp-write");
    std::fs::write(&tmp, text).with_context(|| format!("cannot write {}", tmp.display()))?;
    std::fs::rename(&tmp, path)
        .with_context(|| format!("cannot rename {} to {}", tmp.display(), path.display()))
}

fn sidecar_path(out: &Path) -> PathBuf {
    let mut s = out.as_os_str().to_owned();
    s.push(".json");
    PathBuf::from(s)
}

fn partial_path(out: &Path, ext: &str) -> PathBuf {
    let mut s = out.as_os_str().to_owned();
    s.push(ext);
    PathBuf::from(s)
}

/// Writes the final CSV and its sidecar.
pub fn write_final(
    out: &Path,
    spec: &SweepSpec,
    rows: &BTreeMap<usize, String>,
    shard: Option<(usize, usize)>,
) -> Result<()> {
    let mut text = String::with_capacity(rows.len() * 120);
    text.push_str(&spec.header);
    text.push('\n');
    for r in rows.values() {
        text.push_str(r);
        text.push('\n');
    }
    write_atomic(out, &text)?;
    write_atomic(
        &sidecar_path(out),
        &(serde_json::to_string_pretty(&sidecar(spec, rows, shard))? + "\n"),
    )
}

/// Reads finished rows from a partial file, dropping a torn last line.
fn read_partial(path: &Path, fields: usize) -> Result<BTreeMap<usize, String>> {
    let mut rows = BTreeMap::new();
    let Ok(text) = std::fs::read_to_string(path) else {
        return Ok(rows);
    };
    let complete = if text.ends_with('\n') {
        text.as_str()
    } else {
        text.rsplit_once('\n').map_or("", |(a, _)| a)
    };
    for line in complete.lines() {
        if line.split(',').count() != fields {
            continue;
        }
        if let Ok(i) = line.split(',').next().unwrap_or("").parse::<usize>() {
            rows.insert(i, line.to_string());
        }
    }
    Ok(rows)
}

/// Options of a sweep run.
#[derive(Clone, Debug)]
pub struct RunSweep {
    /// Output CSV.
    pub out: PathBuf,
    /// Continue an interrupted run.
    pub resume: bool,
    /// Compute only part K of N (1-based K).
    pub shard: Option<(usize, usize)>,
    /// Worker threads (default: all cores).
    pub threads: Option<usize>,
    /// Stop after computing this many new points, leaving the partial file as a kill
    /// would (for testing `--resume`).
    pub stop_after: Option<usize>,
}

/// Parses `K/N`.
pub fn parse_shard(s: &str) -> Result<(usize, usize), String> {
    let (k, n) = s
        .split_once('/')
        .ok_or_else(|| format!("invalid shard {s:?}: expected K/N"))?;
    let (k, n): (usize, usize) = (
        k.trim()
            .parse()
            .map_err(|_| format!("invalid shard {s:?}"))?,
        n.trim()
            .parse()
            .map_err(|_| format!("invalid shard {s:?}"))?,
    );
    if n == 0 || k == 0 || k > n {
        return Err(format!("invalid shard {s:?}: need 1 ≤ K ≤ N"));
    }
    Ok((k, n))
}

/// Statistics of a finished sweep.
#[derive(Clone, Debug, Default)]
pub struct SweepStats {
    /// Points computed in this run.
    pub computed: usize,
    /// Points taken from the partial file.
    pub resumed: usize,
    /// Wall time of the computation, seconds.
    pub seconds: f64,
    /// Field evaluations spent.
    pub evaluations: usize,
}

/// Runs (or resumes) a planar sweep and writes the final CSV and sidecar. Returns
/// the rows (all of this shard's points).
pub fn run_sweep(
    spec: &SweepSpec,
    points: &[[f64; 3]],
    r: &RunSweep,
) -> Result<(BTreeMap<usize, String>, SweepStats)> {
    run_sweep_with(spec, points, r, |i, q| {
        match classify_model(spec.model, *q, &spec.options) {
            Ok(c) => (row(i, *q, &c), c.evaluations),
            Err(_) => (error_row(i, *q), 0),
        }
    })
}

/// Runs (or resumes) a sweep of any kind of point: `job(i, point)` classifies point
/// `i` and returns its CSV row (matching `spec.header`) and the field evaluations
/// spent.
pub fn run_sweep_with<P: Sync>(
    spec: &SweepSpec,
    points: &[P],
    r: &RunSweep,
    job: impl Fn(usize, &P) -> (String, usize) + Sync,
) -> Result<(BTreeMap<usize, String>, SweepStats)> {
    spec.options.validate()?;
    if points.is_empty() {
        bail!("the sweep has no points");
    }
    let mine: Vec<usize> = (0..points.len())
        .filter(|i| r.shard.is_none_or(|(k, n)| i % n == k - 1))
        .collect();
    let partial = partial_path(&r.out, ".partial");
    let partial_spec = partial_path(&r.out, ".partial.json");
    let spec_text = serde_json::to_string_pretty(
        &json!({"spec": spec, "shard": r.shard.map(|(k, n)| json!({"k": k, "n": n}))}),
    )?;
    let fields = spec.header.split(',').count();
    let mut rows = BTreeMap::new();
    if partial.exists() || partial_spec.exists() {
        if !r.resume {
            bail!(
                "an interrupted run of this sweep exists ({}): pass --resume to continue it, or delete it",
                partial.display()
            );
        }
        let old = std::fs::read_to_string(&partial_spec).unwrap_or_default();
        if old.trim() != spec_text.trim() {
            bail!(
                "{} describes a different sweep (model, grid, options, shard or version differ): delete it or run the same sweep",
                partial_spec.display()
            );
        }
        rows = read_partial(&partial, fields)?;
        rows.retain(|i, _| mine.binary_search(i).is_ok());
    } else {
        std::fs::write(&partial_spec, &spec_text)
            .with_context(|| format!("cannot write {}", partial_spec.display()))?;
    }
    let resumed = rows.len();
    // Rewrite the partial file without any torn line before appending.
    let mut clean = String::new();
    for v in rows.values() {
        clean.push_str(v);
        clean.push('\n');
    }
    std::fs::write(&partial, clean)
        .with_context(|| format!("cannot write {}", partial.display()))?;
    let mut todo: Vec<usize> = mine
        .iter()
        .copied()
        .filter(|i| !rows.contains_key(i))
        .collect();
    let stopping = r.stop_after.is_some_and(|n| n < todo.len());
    if let Some(n) = r.stop_after {
        todo.truncate(n);
    }
    let file = std::fs::OpenOptions::new()
        .append(true)
        .open(&partial)
        .with_context(|| format!("cannot open {}", partial.display()))?;
    let writer = Mutex::new(std::io::BufWriter::new(file));
    let bar = ProgressBar::new(todo.len() as u64);
    bar.set_style(
        ProgressStyle::with_template("{bar:40} {pos}/{len} configurations, {per_sec}, {eta} left")
            .expect("template"),
    );
    let pool = rayon::ThreadPoolBuilder::new()
        .num_threads(r.threads.unwrap_or(0))
        .build()?;
    let start = std::time::Instant::now();
    let evaluations = std::sync::atomic::AtomicUsize::new(0);
    let new_rows: Vec<(usize, String)> = pool.install(|| {
        todo.par_iter()
            .progress_with(bar.clone())
            .map(|&i| {
                let (line, evals) = job(i, &points[i]);
                evaluations.fetch_add(evals, std::sync::atomic::Ordering::Relaxed);
                let mut w = writer.lock().expect("writer lock");
                // One write per line, flushed: a kill loses at most the lines in flight.
                let _ = writeln!(w, "{line}").and_then(|_| w.flush());
                (i, line)
            })
            .collect()
    });
    bar.finish_and_clear();
    let seconds = start.elapsed().as_secs_f64();
    drop(writer);
    if stopping {
        bail!(
            "stopped after {} points as asked (--stop-after); continue with --resume",
            todo.len()
        );
    }
    rows.extend(new_rows);
    write_final(&r.out, spec, &rows, r.shard)?;
    let _ = std::fs::remove_file(&partial);
    let _ = std::fs::remove_file(&partial_spec);
    Ok((
        rows,
        SweepStats {
            computed: todo.len(),
            resumed,
            seconds,
            evaluations: evaluations.into_inner(),
        },
    ))
}

/// `cohesion merge`: joins shard outputs into the file a single run gives.
pub fn merge(parts: &[PathBuf], out: &Path) -> Result<()> {
    if parts.is_empty() {
        bail!("merge needs at least one part");
    }
    let mut spec: Option<Value> = None;
    let mut rows = BTreeMap::new();
    let first = std::fs::read_to_string(&parts[0])
        .with_context(|| format!("cannot read {}", parts[0].display()))?;
    let header = first.lines().next().unwrap_or("").to_string();
    if header != HEADER && header != NONPLANAR_HEADER {
        bail!("{} is not a sweep file (wrong header)", parts[0].display());
    }
    let fields = header.split(',').count();
    for p in parts {
        let side: Value =
            serde_json::from_str(&std::fs::read_to_string(sidecar_path(p)).with_context(|| {
                format!(
                    "cannot read the sidecar {} of {}",
                    sidecar_path(p).display(),
                    p.display()
                )
            })?)
            .with_context(|| format!("malformed sidecar {}", sidecar_path(p).display()))?;
        match &spec {
            None => spec = Some(side["spec"].clone()),
            Some(s) if *s != side["spec"] => bail!(
                "{} belongs to a different sweep than {}",
                p.display(),
                parts[0].display()
            ),
            _ => {}
        }
        let text =
            std::fs::read_to_string(p).with_context(|| format!("cannot read {}", p.display()))?;
        let mut lines = text.lines();
        if lines.next() != Some(header.as_str()) {
            bail!("{} is not a sweep file (wrong header)", p.display());
        }
        for (k, l) in lines.enumerate() {
            let i: usize = l
                .split(',')
                .next()
                .unwrap_or("")
                .parse()
                .with_context(|| format!("{} line {}: bad index", p.display(), k + 2))?;
            if l.split(',').count() != fields {
                bail!("{} line {}: wrong number of fields", p.display(), k + 2);
            }
            if let Some(prev) = rows.insert(i, l.to_string())
                && prev != l
            {
                bail!("point {i} differs between parts");
            }
        }
    }
    let spec_v = spec.expect("at least one part");
    let spec: SweepSpec = SweepSpec {
        model: serde_json::from_value(spec_v["model"].clone())?,
        points: spec_v["points"].clone(),
        options: serde_json::from_value(spec_v["options"].clone())
            .context("options in the sidecar")?,
        version: spec_v["version"].as_str().unwrap_or("").to_string(),
        count: spec_v["count"].as_u64().unwrap_or(0) as usize,
        header,
    };
    let missing: Vec<usize> = (0..spec.count).filter(|i| !rows.contains_key(i)).collect();
    if !missing.is_empty() {
        bail!(
            "the parts cover {} of {} points; missing e.g. point {} (run the missing shards)",
            rows.len(),
            spec.count,
            missing[0]
        );
    }
    write_final(out, &spec, &rows, None)
}

/// Reads a sweep file back: (point, class) per row, in index order.
pub fn read_rows(path: &Path) -> Result<Vec<([f64; 3], String)>> {
    let f = std::fs::File::open(path).with_context(|| format!("cannot read {}", path.display()))?;
    let mut v = Vec::new();
    for (k, line) in std::io::BufReader::new(f).lines().enumerate() {
        let line = line?;
        if k == 0 {
            continue;
        }
        let p: Vec<&str> = line.split(',').collect();
        let num = |i: usize| -> Result<f64> {
            p.get(i)
                .and_then(|s| s.parse().ok())
                .with_context(|| format!("{} line {}: bad number", path.display(), k + 1))
        };
        v.push((
            [num(1)?, num(2)?, num(3)?],
            p.get(4).unwrap_or(&"").to_string(),
        ));
    }
    Ok(v)
}
