//! `cohesion phase`, `cohesion volume` and `cohesion merge`: phase diagrams of the
//! planar pair (paper Figs. 9, 13, 16, 17) and the cohesive volume (Fig. 11a).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Result, anyhow, bail};
use cohesion_model::ModelKind;
use plotters::prelude::*;
use serde_json::json;

use crate::sweep::{
    Axis, RunSweep, SweepSpec, grid_points, parse_axis, parse_shard, read_points, run_sweep,
};

/// Options shared by the sweep commands.
#[derive(Clone, Debug, clap::Args)]
pub struct SweepArgs {
    /// Output CSV (a JSON sidecar `<out>.json` is written beside it).
    #[arg(long)]
    pub out: PathBuf,
    /// Continue an interrupted run of the same sweep.
    #[arg(long)]
    pub resume: bool,
    /// Compute only part K of N (deterministic: the points with index ≡ K − 1 mod N).
    #[arg(long, value_parser = parse_shard)]
    pub shard: Option<(usize, usize)>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Stop after this many new points, as if killed (for testing --resume).
    #[arg(long, hide = true)]
    pub stop_after: Option<usize>,
    /// Classifier thresholds.
    #[command(flatten)]
    pub options: crate::args::ClassifyFlags,
}

/// Arguments of `cohesion phase`.
#[derive(Clone, Debug, clap::Args)]
pub struct PhaseArgs {
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Δx grid, start:stop:count.
    #[arg(long, default_value = "-5:5:101", allow_hyphen_values = true)]
    pub dx: String,
    /// Δy grid, start:stop:count.
    #[arg(long, default_value = "-5:5:101", allow_hyphen_values = true)]
    pub dy: String,
    /// Δθ of the diagram (radians; pi/4 accepted).
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = crate::angle::parse_angle)]
    pub dtheta: f64,
    /// Instead of one Δθ: the slices Δθ = kπ/N, k = 1..N (the appendix figures).
    #[arg(long)]
    pub dtheta_slices: Option<usize>,
    /// Instead of a grid: classify the configurations of a CSV file with columns dx,dy,dtheta.
    #[arg(long, conflicts_with_all = ["dtheta_slices"])]
    pub points: Option<PathBuf>,
    /// Write an SVG of the diagram(s).
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// A slice of the non-planar phase space (3d model, paper §III.D convention:
    /// swimmer 1 along +x): exactly two of --dx, --dy, --dalpha, --dbeta are grids
    /// start:stop:count, the others single values; --dz is a value.
    #[arg(long, conflicts_with_all = ["dtheta_slices", "points"])]
    pub nonplanar: bool,
    /// Non-planar slice: out-of-plane offset of swimmer 2's centre.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub dz: f64,
    /// Non-planar slice: Δα in degrees, a value or a grid.
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    pub dalpha: String,
    /// Non-planar slice: Δβ in degrees, a value or a grid.
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    pub dbeta: String,
    /// Sweep options.
    #[command(flatten)]
    pub sweep: SweepArgs,
}

/// Arguments of `cohesion volume`.
#[derive(Clone, Debug, clap::Args)]
pub struct VolumeArgs {
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Δx grid.
    #[arg(long, default_value = "-3:3:41", allow_hyphen_values = true)]
    pub dx: String,
    /// Δy grid.
    #[arg(long, default_value = "-3:3:41", allow_hyphen_values = true)]
    pub dy: String,
    /// Δθ grid (pi accepted).
    #[arg(long, default_value = "-pi/2:pi/2:13", allow_hyphen_values = true)]
    pub dtheta: String,
    /// Write an SVG: the fraction of cohesive Δθ at each (Δx, Δy), and slices.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Sweep options.
    #[command(flatten)]
    pub sweep: SweepArgs,
}

/// Arguments of `cohesion merge`.
#[derive(Clone, Debug, clap::Args)]
pub struct MergeArgs {
    /// The shard outputs (each with its sidecar).
    #[arg(required = true)]
    pub parts: Vec<PathBuf>,
    /// The merged CSV.
    #[arg(long)]
    pub out: PathBuf,
}

/// Colour and marker of each class.
pub fn class_style(class: &str) -> (RGBColor, &'static str) {
    match class {
        "collision" => (RGBColor(0, 0, 0), "collision"),
        "divergence" => (RGBColor(213, 60, 60), "divergence"),
        "following" => (RGBColor(240, 180, 0), "following"),
        "braid" => (RGBColor(0, 114, 178), "braid"),
        "complex-braid" => (RGBColor(86, 180, 233), "complex braid"),
        "oscillatory" => (RGBColor(0, 80, 140), "oscillatory"),
        "orbit" => (RGBColor(0, 158, 115), "orbit"),
        "complex-orbit" => (RGBColor(150, 210, 120), "complex orbit"),
        "overlap" => (RGBColor(200, 200, 200), "overlap (excluded)"),
        "undetermined" => (RGBColor(204, 121, 167), "undetermined"),
        "relative-periodic" => (RGBColor(117, 112, 179), "relative periodic (3D braid)"),
        "complex-relative-periodic" => (RGBColor(188, 150, 220), "complex relative periodic"),
        "quasi-periodic" => (RGBColor(102, 166, 30), "quasi-periodic (torus)"),
        "bounded" => (RGBColor(166, 86, 40), "bounded, irregular"),
        _ => (RGBColor(120, 0, 120), "error"),
    }
}

/// Cohesive classes (bounded motion).
pub fn cohesive(class: &str) -> bool {
    matches!(
        class,
        "following"
            | "braid"
            | "complex-braid"
            | "oscillatory"
            | "orbit"
            | "complex-orbit"
            | "relative-periodic"
            | "complex-relative-periodic"
            | "quasi-periodic"
            | "bounded"
    )
}

fn err<E: std::fmt::Debug>(e: E) -> anyhow::Error {
    anyhow!("plotting failed: {e:?}")
}

/// Prints where a sweep went, its speed and its class fractions (the class in CSV
/// column `column`).
pub(crate) fn report(
    stats: &crate::sweep::SweepStats,
    rows: &BTreeMap<usize, String>,
    out: &Path,
    column: usize,
) {
    let mut counts: BTreeMap<&str, usize> = BTreeMap::new();
    for r in rows.values() {
        *counts
            .entry(r.split(',').nth(column).unwrap_or(""))
            .or_insert(0) += 1;
    }
    let total = rows.len().max(1) as f64;
    let fractions: Vec<String> = counts
        .iter()
        .map(|(k, v)| format!("{k} {:.4}", *v as f64 / total))
        .collect();
    eprintln!(
        "wrote {}: {} points ({} computed in {:.2} s, {:.0} per second; {} resumed); fractions: {}",
        out.display(),
        rows.len(),
        stats.computed,
        stats.seconds,
        stats.computed as f64 / stats.seconds.max(1e-9),
        stats.resumed,
        fractions.join(", ")
    );
}

/// Runs a sweep with the shared options and reports it; returns the rows.
fn sweep(
    model: ModelKind,
    points: &[[f64; 3]],
    desc: serde_json::Value,
    a: &SweepArgs,
) -> Result<BTreeMap<usize, String>> {
    let spec = SweepSpec {
        model,
        count: points.len(),
        points: desc,
        options: a.options.into(),
        version: env!("CARGO_PKG_VERSION").into(),
        header: crate::sweep::HEADER.into(),
    };
    let run = RunSweep {
        out: a.out.clone(),
        resume: a.resume,
        shard: a.shard,
        threads: a.threads,
        stop_after: a.stop_after,
    };
    let (rows, stats) = run_sweep(&spec, points, &run)?;
    report(&stats, &rows, &a.out, 4);
    Ok(rows)
}

/// `cohesion phase`.
pub fn run_phase(a: &PhaseArgs) -> Result<()> {
    if a.nonplanar {
        return crate::npsweep::run(a);
    }
    let (points, desc) = if let Some(p) = &a.points {
        let pts = read_points(p)?;
        (pts, json!({"file": p.display().to_string()}))
    } else {
        let (dx, dy) = (parse_axis("--dx", &a.dx)?, parse_axis("--dy", &a.dy)?);
        cohesion_model::finite("dtheta", a.dtheta)?;
        let thetas: Vec<f64> = match a.dtheta_slices {
            Some(0) => bail!("--dtheta-slices must be at least 1"),
            Some(n) => (1..=n)
                .map(|k| k as f64 * std::f64::consts::PI / n as f64)
                .collect(),
            None => vec![a.dtheta],
        };
        (
            grid_points(&dx, &dy, &thetas),
            json!({"dx": dx, "dy": dy, "dtheta": thetas}),
        )
    };
    sweep(a.model, &points, desc, &a.sweep)?;
    if let Some(p) = &a.plot {
        plot_phase(p, a.model, &crate::sweep::read_rows(&a.sweep.out)?)?;
    }
    Ok(())
}

/// Small multiples of phase diagrams, one per Δθ, one colour per class; the Δθ = 0
/// locus of relative equilibria drawn over the Δθ = 0 diagram.
pub fn plot_phase(path: &Path, model: ModelKind, rows: &[([f64; 3], String)]) -> Result<()> {
    let mut slices: Vec<f64> = rows.iter().map(|r| r.0[2]).collect();
    slices.sort_by(f64::total_cmp);
    slices.dedup();
    let n = slices.len();
    let cols = n.min(4);
    let nrows = n.div_ceil(cols);
    let root =
        SVGBackend::new(path, (430 * cols as u32, 440 * nrows as u32 + 40)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (top, body) = root.split_vertically(40);
    top.titled(
        &format!(
            "{model} model: phase diagram{}",
            if n > 1 { "s" } else { "" }
        ),
        ("sans-serif", 18),
    )
    .map_err(err)?;
    let (xr, yr) = rows.iter().fold(
        (
            (f64::INFINITY, f64::NEG_INFINITY),
            (f64::INFINITY, f64::NEG_INFINITY),
        ),
        |(x, y), r| {
            (
                (x.0.min(r.0[0]), x.1.max(r.0[0])),
                (y.0.min(r.0[1]), y.1.max(r.0[1])),
            )
        },
    );
    let pad = 0.02 * (xr.1 - xr.0).max(yr.1 - yr.0).max(1e-9);
    let boundary = if slices.contains(&0.0) {
        Some(crate::boundary::boundary(
            model,
            (yr.0.abs().max(yr.1.abs()) + 1.0).max(2.0),
        )?)
    } else {
        None
    };
    let mut present: Vec<&str> = rows.iter().map(|r| r.1.as_str()).collect();
    present.sort();
    present.dedup();
    for (k, area) in body.split_evenly((nrows, cols)).iter().enumerate().take(n) {
        let theta = slices[k];
        let mut chart = ChartBuilder::on(area)
            .caption(
                format!("Δθ = {:.4} ({:.3}π)", theta, theta / std::f64::consts::PI),
                ("sans-serif", 15),
            )
            .margin(10)
            .x_label_area_size(35)
            .y_label_area_size(45)
            .build_cartesian_2d((xr.0 - pad)..(xr.1 + pad), (yr.0 - pad)..(yr.1 + pad))
            .map_err(err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("Δx / ℓ")
            .y_desc("Δy / ℓ")
            .label_style(("sans-serif", 12))
            .draw()
            .map_err(err)?;
        for class in &present {
            let (c, label) = class_style(class);
            let pts: Vec<(f64, f64)> = rows
                .iter()
                .filter(|r| r.0[2] == theta && r.1 == *class)
                .map(|r| (r.0[0], r.0[1]))
                .collect();
            let s = chart
                .draw_series(pts.into_iter().map(move |p| Circle::new(p, 2, c.filled())))
                .map_err(err)?;
            if k == 0 {
                s.label(label)
                    .legend(move |(x, y)| Circle::new((x + 6, y), 4, c.filled()));
            }
        }
        if theta == 0.0
            && let Some(b) = &boundary
        {
            for (i, br) in b.branches.iter().enumerate() {
                let pts: Vec<(f64, f64)> = br
                    .points
                    .iter()
                    .map(|p| (p.dx, p.dy))
                    .filter(|p| p.0 >= xr.0 && p.0 <= xr.1 && p.1 >= yr.0 && p.1 <= yr.1)
                    .collect();
                let s = chart
                    .draw_series(LineSeries::new(pts, BLACK.stroke_width(2)))
                    .map_err(err)?;
                if i == 0 && k == 0 {
                    s.label("relative equilibria (boundary)").legend(|(x, y)| {
                        PathElement::new(vec![(x, y), (x + 14, y)], BLACK.stroke_width(2))
                    });
                }
            }
        }
        if k == 0 {
            chart
                .configure_series_labels()
                .background_style(WHITE.mix(0.85))
                .border_style(RGBColor(180, 180, 180))
                .label_font(("sans-serif", 12))
                .position(SeriesLabelPosition::UpperRight)
                .draw()
                .map_err(err)?;
        }
    }
    root.present().map_err(err)?;
    Ok(())
}

/// `cohesion volume`.
pub fn run_volume(a: &VolumeArgs) -> Result<()> {
    let (dx, dy, dt): (Axis, Axis, Axis) = (
        parse_axis("--dx", &a.dx)?,
        parse_axis("--dy", &a.dy)?,
        parse_axis("--dtheta", &a.dtheta)?,
    );
    let points = grid_points(&dx, &dy, &dt.values);
    let rows = sweep(
        a.model,
        &points,
        json!({"dx": dx, "dy": dy, "dtheta": dt}),
        &a.sweep,
    )?;
    let cohesive_n = rows
        .values()
        .filter(|r| cohesive(r.split(',').nth(4).unwrap_or("")))
        .count();
    eprintln!(
        "cohesive volume fraction: {:.4} of {} voxels",
        cohesive_n as f64 / rows.len() as f64,
        rows.len()
    );
    if let Some(p) = &a.plot {
        plot_volume(
            p,
            a.model,
            &dx,
            &dy,
            &crate::sweep::read_rows(&a.sweep.out)?,
        )?;
    }
    Ok(())
}

/// The cohesive volume projected on (Δx, Δy): the fraction of the Δθ grid that is
/// cohesive at each point, as shaded cells.
pub fn plot_volume(
    path: &Path,
    model: ModelKind,
    dx: &Axis,
    dy: &Axis,
    rows: &[([f64; 3], String)],
) -> Result<()> {
    let mut frac: BTreeMap<(u64, u64), (usize, usize)> = BTreeMap::new();
    for (q, class) in rows {
        let e = frac
            .entry((q[0].to_bits(), q[1].to_bits()))
            .or_insert((0, 0));
        e.1 += 1;
        if cohesive(class) {
            e.0 += 1;
        }
    }
    let hx = if dx.values.len() > 1 {
        dx.values[1] - dx.values[0]
    } else {
        1.0
    };
    let hy = if dy.values.len() > 1 {
        dy.values[1] - dy.values[0]
    } else {
        1.0
    };
    let root = SVGBackend::new(path, (760, 700)).into_drawing_area();
    root.fill(&WHITE).map_err(err)?;
    let (x0, x1) = (
        dx.values[0] - hx / 2.0,
        dx.values[dx.values.len() - 1] + hx / 2.0,
    );
    let (y0, y1) = (
        dy.values[0] - hy / 2.0,
        dy.values[dy.values.len() - 1] + hy / 2.0,
    );
    let mut chart = ChartBuilder::on(&root)
        .caption(
            format!("{model} model: cohesive volume, fraction of Δθ cohesive at each (Δx, Δy)"),
            ("sans-serif", 16),
        )
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(x0..x1, y0..y1)
        .map_err(err)?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc("Δx / ℓ")
        .y_desc("Δy / ℓ")
        .draw()
        .map_err(err)?;
    chart
        .draw_series(frac.iter().map(|(&(bx, by), &(c, t))| {
            let (x, y) = (f64::from_bits(bx), f64::from_bits(by));
            let f = c as f64 / t as f64;
            let shade = |v: u8| (255.0 - (255.0 - v as f64) * f).round() as u8;
            Rectangle::new(
                [(x - hx / 2.0, y - hy / 2.0), (x + hx / 2.0, y + hy / 2.0)],
                RGBColor(shade(0), shade(80), shade(160)).filled(),
            )
        }))
        .map_err(err)?;
    root.present().map_err(err)?;
    Ok(())
}

/// `cohesion merge`.
pub fn run_merge(a: &MergeArgs) -> Result<()> {
    crate::sweep::merge(&a.parts, &a.out)?;
    eprintln!("merged {} parts into {}", a.parts.len(), a.out.display());
    Ok(())
}
