//! Slices of the non-planar phase diagram: `cohesion phase --nonplanar`, two of the
//! paper's four parameters (Δx, Δy, Δα, Δβ; Δz fixed) on a grid, every point
//! classified by [`cohesion_studies::classify::nonplanar::classify_nonplanar`], with the resumable,
//! shardable sweep runner of [`crate::sweep`].

use std::path::Path;

use anyhow::{Result, bail};
use plotters::style::RGBColor;
use serde_json::json;

use crate::phase::{PhaseArgs, class_style};
use crate::sweep::{Axis, NONPLANAR_HEADER, RunSweep, SweepSpec, parse_axis, run_sweep_with};
use cohesion_plot::chart::{Axes, Panel, Series, panels};
use cohesion_studies::classify::nonplanar::{
    NonPlanarClassification, classify_nonplanar, paper_state,
};

/// The names of the four slice parameters, in the order of a point.
const NAMES: [&str; 4] = ["dx", "dy", "dalpha", "dbeta"];

/// A parameter: one value or a grid.
fn parameter(name: &str, s: &str) -> Result<Axis> {
    if s.contains(':') {
        parse_axis(name, s)
    } else {
        let v = crate::angle::parse_angle(s).map_err(|e| anyhow::anyhow!("{name}: {e}"))?;
        cohesion_model::finite("value", v)?;
        Ok(Axis {
            spec: s.to_string(),
            values: vec![v],
        })
    }
}

fn opt(v: Option<f64>) -> String {
    v.map_or(String::new(), |x| format!("{x}"))
}

/// One CSV row of [`NONPLANAR_HEADER`].
/// The row of a point whose classification failed: the class `error`, no evidence.
pub fn error_row(index: usize, p: &[f64; 5]) -> String {
    format!(
        "{index},{},{},{},{},{},error,,,,,,,",
        p[0], p[1], p[2], p[3], p[4]
    )
}

/// One CSV row of a non-planar sweep.
pub fn row(index: usize, p: &[f64; 5], c: &NonPlanarClassification) -> String {
    format!(
        "{index},{},{},{},{},{},{},{},{},{},{},{},{},{}",
        p[0],
        p[1],
        p[2],
        p[3],
        p[4],
        c.class,
        opt(c.t_event),
        opt(c.period),
        c.returns.map_or(String::new(), |k| k.to_string()),
        opt(c.frequencies.first().copied()),
        opt(c.frequencies.get(1).copied()),
        opt(c.rotation_number),
        opt(c.lab_rotation_per_return)
    )
}

/// `cohesion phase --nonplanar`.
pub fn run(a: &PhaseArgs) -> Result<()> {
    if a.model != cohesion_model::ModelKind::ThreeD {
        bail!("--nonplanar needs --model 3d, got --model {}", a.model);
    }
    if a.dtheta != 0.0 {
        bail!("--dtheta is planar; a non-planar slice takes --dalpha and --dbeta (degrees)");
    }
    cohesion_model::finite("dz", a.dz)?;
    let axes = [
        parameter("--dx", &a.dx)?,
        parameter("--dy", &a.dy)?,
        parameter("--dalpha", &a.dalpha)?,
        parameter("--dbeta", &a.dbeta)?,
    ];
    let varied: Vec<usize> = (0..4).filter(|&k| axes[k].spec.contains(':')).collect();
    if varied.len() != 2 {
        bail!(
            "a non-planar slice varies exactly two of --dx, --dy, --dalpha, --dbeta (start:stop:count), got {}",
            varied.len()
        );
    }
    let (u, v) = (varied[0], varied[1]);
    let mut points = Vec::with_capacity(axes[u].values.len() * axes[v].values.len());
    for &pu in &axes[u].values {
        for &pv in &axes[v].values {
            let mut q = [
                axes[0].values[0],
                axes[1].values[0],
                axes[2].values[0],
                axes[3].values[0],
            ];
            q[u] = pu;
            q[v] = pv;
            points.push([q[0], q[1], a.dz, q[2], q[3]]);
        }
    }
    let s = &a.sweep;
    let spec = SweepSpec {
        model: a.model,
        count: points.len(),
        points: json!({
            "nonplanar": true,
            "dx": axes[0], "dy": axes[1], "dz": a.dz, "dalpha": axes[2], "dbeta": axes[3],
            "convention": "paper §III.D: swimmer 1 along +x, n2 = Rz(dalpha) Ry(dbeta) n1, degrees",
        }),
        options: s.options.into(),
        version: env!("CARGO_PKG_VERSION").into(),
        header: NONPLANAR_HEADER.into(),
    };
    let run = RunSweep {
        out: s.out.clone(),
        resume: s.resume,
        shard: s.shard,
        threads: s.threads,
        stop_after: s.stop_after,
    };
    let o: cohesion_studies::ClassifyOptions = s.options.into();
    let (rows, stats) = run_sweep_with(&spec, &points, &run, |i, p| {
        match paper_state(*p).and_then(|x0| classify_nonplanar(x0, &o)) {
            Ok(c) => (row(i, p, &c), c.evaluations),
            Err(_) => (error_row(i, p), 0),
        }
    })?;
    crate::phase::report(&stats, &rows, &s.out, 6);
    if let Some(path) = &a.plot {
        let parsed: Vec<([f64; 5], String)> = rows
            .values()
            .filter_map(|r| {
                let f: Vec<&str> = r.split(',').collect();
                let num = |k: usize| f.get(k).and_then(|s| s.parse::<f64>().ok());
                Some((
                    [num(1)?, num(2)?, num(3)?, num(4)?, num(5)?],
                    f.get(6)?.to_string(),
                ))
            })
            .collect();
        plot(path, &parsed, [u, v], &axes)?;
    }
    Ok(())
}

/// Index in a point [Δx, Δy, Δz, Δα, Δβ] of slice parameter `k`.
fn slot(k: usize) -> usize {
    [0, 1, 3, 4][k]
}

fn plot(path: &Path, rows: &[([f64; 5], String)], uv: [usize; 2], axes: &[Axis; 4]) -> Result<()> {
    let mut classes: Vec<&str> = rows.iter().map(|r| r.1.as_str()).collect();
    classes.sort();
    classes.dedup();
    let series: Vec<Series> = classes
        .iter()
        .map(|c| {
            let (colour, name): (RGBColor, &str) = class_style(c);
            Series {
                name: name.into(),
                points: rows
                    .iter()
                    .filter(|r| r.1 == *c)
                    .map(|r| (r.0[slot(uv[0])], r.0[slot(uv[1])]))
                    .collect(),
                colour,
                dashed: false,
                markers: true,
            }
        })
        .collect();
    let label = |k: usize| match NAMES[k] {
        "dx" => "Δx / ℓ".to_string(),
        "dy" => "Δy / ℓ".to_string(),
        "dalpha" => "Δα / °".to_string(),
        _ => "Δβ / °".to_string(),
    };
    let fixed: Vec<String> = (0..4)
        .filter(|k| !uv.contains(k))
        .map(|k| format!("{} = {}", NAMES[k], axes[k].values[0]))
        .collect();
    crate::files::write_svg(
        path,
        panels(
            &format!(
                "3d model, non-planar pairs (paper §III.D convention): {}",
                fixed.join(", ")
            ),
            &[Panel {
                title: format!("{} × {}", NAMES[uv[0]], NAMES[uv[1]]),
                labels: (label(uv[0]), label(uv[1])),
                series,
                axes: Axes::Linear(false),
            }],
            (900, 800),
        ),
    )
}
