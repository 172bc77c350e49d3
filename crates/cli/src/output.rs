//! Data files and summaries: the trajectory CSV and the JSON summary of a run.

use std::fmt::Write as _;
use std::io::Write as _;
use std::path::Path;

use anyhow::{Context, Result};
use serde_json::{Value, json};

use crate::simulate::{RunArgs, SimOutput, reduced_series};

/// Column names of the trajectory CSV: `t`, then for each swimmer i (1-based) its
/// centre `x_i, y_i[, z_i]` and orientation `nx_i, ny_i[, nz_i]`; for planar pairs
/// also the reduced coordinates `dx, dy, dtheta`.
pub fn csv_header(out: &SimOutput) -> String {
    let axes = ["x", "y", "z"];
    let mut h = String::from("t");
    for i in 1..=out.initial.count {
        for a in &axes[..out.initial.dim] {
            write!(h, ",{a}{i}").unwrap();
        }
        for a in &axes[..out.initial.dim] {
            write!(h, ",n{a}{i}").unwrap();
        }
    }
    if reduced_series(out).is_some() {
        h.push_str(",dx,dy,dtheta");
    }
    h
}

/// Writes the sampled trajectory as CSV (full double precision).
pub fn write_csv(path: &Path, out: &SimOutput) -> Result<()> {
    let file =
        std::fs::File::create(path).with_context(|| format!("cannot create {}", path.display()))?;
    let mut w = std::io::BufWriter::new(file);
    writeln!(w, "{}", csv_header(out))?;
    let reduced = reduced_series(out);
    let mut line = String::new();
    for k in 0..out.traj.len() {
        line.clear();
        write!(line, "{}", out.traj.t[k])?;
        for v in out.traj.state(k) {
            write!(line, ",{v}")?;
        }
        if let Some(r) = &reduced {
            write!(line, ",{},{},{}", r[k][0], r[k][1], r[k][2])?;
        }
        writeln!(w, "{line}")?;
    }
    w.flush()
        .with_context(|| format!("cannot write {}", path.display()))?;
    Ok(())
}

fn swimmers_json(x: &[f64], dim: usize) -> Value {
    Value::Array(
        x.chunks_exact(2 * dim)
            .map(|c| json!({"centre": &c[..dim], "orientation": &c[dim..]}))
            .collect(),
    )
}

/// The JSON summary of a run.
pub fn summary(out: &SimOutput, run: &RunArgs) -> Value {
    let dim = out.initial.dim;
    let mut v = json!({
        "model": out.initial.model,
        "configuration": out.initial.label,
        "dimension": dim,
        "swimmers": out.initial.count,
        "integrator": out.integrator,
        "t_end": out.traj.t_final(),
        "t_requested": run.t_end,
        "outcome": out.outcome(),
        "events": out.events,
        "initial_state": swimmers_json(&out.initial.x0, dim),
        "final_state": swimmers_json(out.traj.final_state(), dim),
        "samples": out.traj.len(),
        "stats": out.traj.stats,
        "max_unit_norm_error": out.unit_norm_error,
        "options": run,
        "version": env!("CARGO_PKG_VERSION"),
    });
    if let Some(r) = reduced_series(out) {
        v["initial_reduced"] = json!(r[0]);
        v["final_reduced"] = json!(r[r.len() - 1]);
    }
    v
}

/// A one-line human summary (printed on stderr when `--json` is not given).
pub fn one_line(out: &SimOutput) -> String {
    let mut s = format!(
        "{} → {} at t = {:.6} ({} steps, {} evaluations)",
        out.initial.label,
        out.outcome(),
        out.traj.t_final(),
        out.traj.stats.accepted,
        out.traj.stats.evaluations
    );
    if let Some(e) = out.events.last()
        && let Some([i, j]) = e.swimmers
    {
        write!(
            s,
            "; swimmers {} and {} at {} distance {:.4}",
            i + 1,
            j + 1,
            e.contact.unwrap_or(""),
            e.distance
        )
        .unwrap();
    }
    s
}
