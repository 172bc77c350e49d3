//! Data files and summaries: the trajectory CSV and the JSON summary of a run.

use std::fmt::Write as _;
use std::path::Path;

use anyhow::Result;
use serde_json::{Value, json};

use cohesion_studies::simulate::{RunOptions, SimOutput};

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
    if out.reduced_series().is_some() {
        h.push_str(",dx,dy,dtheta");
    }
    h
}

use crate::num::N;

/// Writes the sampled trajectory as CSV (full double precision, shortest form) to
/// `path` (`-`: standard output), by [`crate::files::write_with`].
pub fn write_csv(path: &Path, out: &SimOutput) -> Result<()> {
    crate::files::write_with(path, |w| {
        writeln!(w, "{}", csv_header(out))?;
        let reduced = out.reduced_series();
        let mut line = String::new();
        for k in 0..out.traj.len() {
            line.clear();
            line_of(&mut line, out, reduced.as_deref(), k);
            writeln!(w, "{line}")?;
        }
        Ok(())
    })
}

/// Row `k` of the trajectory CSV, into `line`.
fn line_of(line: &mut String, out: &SimOutput, reduced: Option<&[[f64; 3]]>, k: usize) {
    write!(line, "{}", N(out.traj.t[k])).expect("writing to a string");
    for &v in out.traj.state(k) {
        write!(line, ",{}", N(v)).expect("writing to a string");
    }
    if let Some(r) = reduced {
        write!(line, ",{},{},{}", N(r[k][0]), N(r[k][1]), N(r[k][2])).expect("writing to a string");
    }
}

/// The JSON summary of a run (`SimSummary` with the tool's version).
pub fn summary(out: &SimOutput, run: &RunOptions) -> Result<Value> {
    let mut v = serde_json::to_value(out.summary(run))?;
    v["version"] = json!(env!("CARGO_PKG_VERSION"));
    Ok(v)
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
            "; swimmers {i} and {j} at {} distance {:.4}",
            e.contact.map_or("", |c| c.as_str()),
            e.distance
        )
        .unwrap();
    }
    s
}
