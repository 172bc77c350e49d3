//! The cohesion boundary: the locus of relative equilibria at Δθ = 0 (paper eqs.
//! 13–14, Figs. 9 and 13), by pseudo-arclength continuation of
//! G(Δx, Δy) = F_θ(Δx, Δy, 0) (see `cohesion_model::locus` for why this is well
//! posed).
//!
//! 1. The co-linear line Δx = 0 is itself a curve of zeros of G. It is continued
//!    from (0, ±0.2) towards (0, ±0.95) (inside the overlap region |Δy| < 1, where
//!    the charges do not coincide); the sign change of det[J; tᵀ] locates the branch
//!    point (0, ±y*) where the boundary curve crosses it.
//! 2. At each branch point the algebraic bifurcation equation gives the boundary's
//!    tangent (branch switching); the boundary is continued both ways from there, one
//!    branch per quadrant, until |Δy| reaches the maximum separation (so the
//!    separation is at least that), located exactly on the bound.
//! 3. Along every branch the eigenvalues of the 3 × 3 Jacobian of F are computed
//!    (one is zero along the locus; reversibility pairs the other two as ±λ).

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use cohesion_analysis::{
    ContinuationOptions, SpecialKind, branch_directions, continue_curve, stability,
};
use cohesion_model::{AlignedEquilibria, Jacobian, Map, ModelKind, PairModel};
use plotters::style::RGBColor;

use cohesion_plot::chart::{Axes, Panel, Series, panels};

/// Arguments of `cohesion boundary`.
#[derive(Clone, Debug, clap::Args)]
pub struct BoundaryArgs {
    /// Model: 3d, 2d or ring.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Continue each branch until |Δy| reaches this (body lengths).
    #[arg(long, default_value_t = 50.0)]
    pub max_separation: f64,
    /// Write the points as CSV.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write an SVG plot of the branches and their asymptotes.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print the result as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// One point of the locus with the linear stability of the equilibrium.
#[derive(Clone, Debug, serde::Serialize)]
pub struct LocusPoint {
    /// Δx.
    pub dx: f64,
    /// Δy.
    pub dy: f64,
    /// Arclength from the branch point.
    pub arclength: f64,
    /// Eigenvalues of the 3 × 3 Jacobian of F, as (re, im), by decreasing real part.
    pub eigenvalues: Vec<[f64; 2]>,
    /// Stability class of the non-zero eigenvalues.
    pub stability: String,
}

/// One branch of the locus.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Branch {
    /// Quadrant of the branch: "I" (Δx > 0, Δy > 0), "II", "III" or "IV".
    pub name: String,
    /// The point it starts from, (Δx, Δy).
    pub start: [f64; 2],
    /// What that point is.
    pub start_kind: StartKind,
    /// Points from the branch point outwards.
    pub points: Vec<LocusPoint>,
    /// |Δy|/|Δx| at the last point.
    pub end_slope: f64,
    /// Separation √(Δx² + Δy²) at the last point.
    pub end_separation: f64,
    /// Other special points met on the way (folds, branch points), as (Δx, Δy).
    pub special: Vec<[f64; 2]>,
    /// Why the continuation stopped (`left_box` when it reached the maximum separation).
    pub stop: cohesion_analysis::ContinuationStop,
}

/// The continued locus.
#[derive(Clone, Debug, serde::Serialize)]
pub struct Boundary {
    /// Model.
    pub model: ModelKind,
    /// Branch points on the co-linear line, (0, ±y*).
    pub branch_points: Vec<[f64; 2]>,
    /// Crossings of the side-by-side axis, (±x*, 0).
    pub axis_crossings: Vec<[f64; 2]>,
    /// The branches, by the quadrant they end in.
    pub branches: Vec<Branch>,
    /// The far-field slope |Δy|/|Δx| ([`asymptotic_slope`]: the paper's 1/2 in 3D and
    /// 1/√3 in 2D; 1/2 for rings).
    pub paper_slope: f64,
}

fn quadrant(dx: f64, dy: f64) -> &'static str {
    match (dx >= 0.0, dy >= 0.0) {
        (true, true) => "I",
        (false, true) => "II",
        (false, false) => "III",
        (true, false) => "IV",
    }
}

/// Far-field slope |Δy|/|Δx| of the locus. For the source–sink models it is the
/// paper's (1/2 in 3D, 1/√3 in 2D). For the rings it is 1/2 as well: far away a ring
/// is the same 3D dipole as the swimmer, and it turns with ∂u_y/∂x (the body-parallel
/// flow across the body) where the swimmer turns with −∂u_x/∂y (the crossflow along
/// it); in the irrotational far field ∂u_y/∂x = ∂u_x/∂y, so both equilibrium
/// conditions tend to ∂u_x/∂y = 0 at the same places.
pub fn asymptotic_slope(model: ModelKind) -> f64 {
    match model {
        ModelKind::ThreeD | ModelKind::Ring => 0.5,
        ModelKind::TwoD => 1.0 / 3f64.sqrt(),
    }
}

/// Where [`asymptotic_slope`] comes from, for labels.
pub fn slope_source(model: ModelKind) -> &'static str {
    match model {
        ModelKind::Ring => "dipole far field",
        _ => "paper",
    }
}

/// Where a branch of the locus starts.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "snake_case")]
pub enum StartKind {
    /// A branch point on the co-linear line Δx = 0.
    BranchPoint,
    /// A transversal crossing of the side-by-side axis Δy = 0.
    AxisCrossing,
}

/// The sign changes of `f` on the grid `ts`, refined by Brent's method; a sign change
/// across a pole (where |f| grows instead of vanishing at the refined point) is dropped.
fn roots(f: impl Fn(f64) -> f64, ts: &[f64]) -> Vec<f64> {
    let mut out = Vec::new();
    for w in ts.windows(2) {
        let (fa, fb) = (f(w[0]), f(w[1]));
        if !(fa.is_finite() && fb.is_finite()) || fa * fb > 0.0 || (fa == 0.0 && fb == 0.0) {
            continue;
        }
        let r = cohesion_analysis::brent::brent_root(&f, w[0], w[1], fa, fb, 1e-14);
        if f(r).abs() <= 1e-6 * fa.abs().min(fb.abs()).max(1e-300) || fa == 0.0 || fb == 0.0 {
            out.push(r);
        }
    }
    out.dedup_by(|a, b| (*a - *b).abs() < 1e-9);
    out
}

/// Grid along an axis: symmetric, step 0.005 up to 6, then geometric (×1.02) to `max`.
fn axis_grid(max: f64) -> Vec<f64> {
    let mut pos = Vec::new();
    let mut t = 0.0025;
    while t <= max {
        pos.push(t);
        t = if t < 6.0 { t + 0.005 } else { t * 1.02 };
    }
    let mut ts: Vec<f64> = pos.iter().rev().map(|t| -t).collect();
    ts.extend(pos);
    ts
}

/// Whether a traced branch passes through `p` (within the chord error of its points).
fn traced(branches: &[Branch], p: [f64; 2]) -> bool {
    branches.iter().any(|br| {
        br.points.windows(2).any(|w| {
            let (a, b) = ((w[0].dx, w[0].dy), (w[1].dx, w[1].dy));
            let (ex, ey) = (b.0 - a.0, b.1 - a.1);
            let len2 = ex * ex + ey * ey;
            let t = (((p[0] - a.0) * ex + (p[1] - a.1) * ey) / len2.max(1e-300)).clamp(0.0, 1.0);
            let d = (p[0] - a.0 - t * ex).hypot(p[1] - a.1 - t * ey);
            d <= 1e-2 * len2.sqrt() + 1e-8
        })
    })
}

/// Computes the locus of `pair` up to |Δy| = `max_separation`.
///
/// The seeds are found on the two symmetry axes. On the co-linear line Δx = 0, G
/// vanishes identically (in-line equilibria) and the boundary curve crosses it where
/// ∂G/∂Δx changes sign: branch points (the source–sink models). On the side-by-side
/// axis Δy = 0 the boundary curve crosses where G changes sign (the rings). Each
/// seed's curve is continued both ways to the box |Δy| ≤ `max_separation`,
/// |Δx| ≤ 4 `max_separation`; a seed that lies on an already traced branch is skipped.
pub fn compute<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    max_separation: f64,
) -> Result<Boundary> {
    if !(max_separation.is_finite() && max_separation > 1.0) {
        bail!("--max-separation must be finite and above 1, got {max_separation}");
    }
    let map = AlignedEquilibria::new(pair);
    let g = |x: f64, y: f64| {
        let mut v = [0.0];
        map.eval(&[x, y], &mut v);
        v[0]
    };
    let dg = |x: f64, y: f64| {
        let mut j = [0.0; 2];
        map.jacobian(&[x, y], &mut j);
        j
    };
    let grid = axis_grid(max_separation.min(10.0));
    // Seeds: branch points on Δx = 0, crossings of Δy = 0.
    let branch_points: Vec<[f64; 2]> = roots(|y| dg(0.0, y)[0], &grid)
        .into_iter()
        .map(|y| [0.0, y])
        .collect();
    let axis_crossings: Vec<[f64; 2]> = roots(|x| g(x, 0.0), &grid)
        .into_iter()
        .filter(|x| x.abs() > 1e-9)
        .map(|x| [x, 0.0])
        .collect();
    let mut seeds: Vec<(StartKind, [f64; 2], [f64; 2], f64)> = Vec::new();
    for bp in &branch_points {
        // At a branch point the algebraic bifurcation equation gives the tangent of
        // the boundary curve (the other direction is the line itself).
        let dirs = branch_directions(&map, bp)?;
        let across = dirs
            .iter()
            .max_by(|a, b| a[0].abs().total_cmp(&b[0].abs()))
            .expect("two directions");
        seeds.push((StartKind::BranchPoint, *bp, [across[0], across[1]], 1e-3));
    }
    for c in &axis_crossings {
        let j = dg(c[0], c[1]);
        let n = j[0].hypot(j[1]);
        seeds.push((StartKind::AxisCrossing, *c, [-j[1] / n, j[0] / n], 0.0));
    }
    let mut branches: Vec<Branch> = Vec::new();
    for (kind, start, dir, delta) in seeds {
        if kind == StartKind::AxisCrossing && traced(&branches, start) {
            continue;
        }
        for s in [1.0, -1.0] {
            let v = [s * dir[0], s * dir[1]];
            let x0 = [start[0] + delta * v[0], start[1] + delta * v[1]];
            let opts = ContinuationOptions {
                step: 0.005,
                max_step: 2.0,
                max_turn: 0.15,
                lower: vec![-4.0 * max_separation, -max_separation],
                upper: vec![4.0 * max_separation, max_separation],
                branch_points: true,
                ..Default::default()
            };
            let curve = continue_curve(&map, &x0, &v, &opts).context("continuing the boundary")?;
            let mut points = Vec::with_capacity(curve.points.len() + 1);
            let mut push = |dx: f64, dy: f64, arclength: f64| -> Result<()> {
                let mut flat = [0.0; 9];
                pair.jacobian(0.0, &[dx, dy, 0.0], &mut flat);
                let st = stability(&flat, 3, 1e-9)?;
                points.push(LocusPoint {
                    dx,
                    dy,
                    arclength,
                    eigenvalues: st.eigenvalues,
                    stability: st.class,
                });
                Ok(())
            };
            if delta > 0.0 {
                push(start[0], start[1], 0.0)?;
            }
            for p in &curve.points {
                push(p.x[0], p.x[1], p.s + delta)?;
            }
            let last = points.last().expect("points");
            branches.push(Branch {
                name: quadrant(last.dx, last.dy).to_string(),
                start,
                start_kind: kind,
                end_slope: last.dy.abs() / last.dx.abs(),
                end_separation: last.dx.hypot(last.dy),
                special: curve
                    .special
                    .iter()
                    .filter(|s| !matches!(s.kind, SpecialKind::Boundary { .. }))
                    .map(|s| [s.x[0], s.x[1]])
                    .collect(),
                stop: curve.stop,
                points,
            });
        }
    }
    if branches.is_empty() {
        bail!(
            "no branch of the Δθ = 0 locus found for the {model} model: no branch point on Δx = 0 and no crossing of Δy = 0 within |Δx|, |Δy| ≤ {}",
            max_separation.min(10.0)
        );
    }
    branches.sort_by_key(|b| ["I", "II", "III", "IV"].iter().position(|q| *q == b.name));
    Ok(Boundary {
        model,
        branch_points,
        axis_crossings,
        branches,
        paper_slope: asymptotic_slope(model),
    })
}

/// The locus for a run-time model choice.
pub fn boundary(model: ModelKind, max_separation: f64) -> Result<Boundary> {
    cohesion_studies::with_pair!(model, pair => compute(model, pair, max_separation))
}

/// Writes the locus as CSV: `branch,dx,dy,dtheta,arclength,eig1_re,eig1_im,…,stability`.
pub fn write_csv(path: &std::path::Path, b: &Boundary) -> Result<()> {
    use std::fmt::Write as _;
    let mut s = String::from(
        "branch,dx,dy,dtheta,arclength,eig1_re,eig1_im,eig2_re,eig2_im,eig3_re,eig3_im,stability\n",
    );
    for br in &b.branches {
        for p in &br.points {
            write!(s, "{},{},{},0,{}", br.name, p.dx, p.dy, p.arclength)?;
            for e in &p.eigenvalues {
                write!(s, ",{},{}", e[0], e[1])?;
            }
            writeln!(s, ",{}", p.stability)?;
        }
    }
    std::fs::write(path, s).with_context(|| format!("cannot write {}", path.display()))
}

/// Plots the branches with the asymptotes |Δy| = slope · |Δx|.
pub fn plot(path: &std::path::Path, b: &Boundary) -> Result<()> {
    let colours = [
        RGBColor(0, 114, 178),
        RGBColor(213, 94, 0),
        RGBColor(0, 158, 115),
        RGBColor(204, 121, 167),
    ];
    let mut series: Vec<Series> = b
        .branches
        .iter()
        .zip(colours)
        .map(|(br, c)| Series {
            name: format!("branch {}", br.name),
            points: br.points.iter().map(|p| (p.dx, p.dy)).collect(),
            colour: c,
            dashed: false,
            markers: false,
        })
        .collect();
    let xmax = b
        .branches
        .iter()
        .flat_map(|br| br.points.iter().map(|p| p.dx.abs()))
        .fold(0.0, f64::max);
    for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)] {
        series.push(Series {
            name: if sx > 0.0 && sy > 0.0 {
                format!(
                    "|Δy| = {:.4} |Δx| ({})",
                    b.paper_slope,
                    slope_source(b.model)
                )
            } else {
                String::new()
            },
            points: vec![(0.0, 0.0), (sx * xmax, sy * b.paper_slope * xmax)],
            colour: RGBColor(90, 90, 90),
            dashed: true,
            markers: false,
        });
    }
    let (seeds, seed_name) = if b.branch_points.is_empty() {
        (&b.axis_crossings, "crossings of Δy = 0")
    } else {
        (&b.branch_points, "branch points")
    };
    series.push(Series {
        name: seed_name.into(),
        points: seeds.iter().map(|p| (p[0], p[1])).collect(),
        colour: RGBColor(0, 0, 0),
        dashed: false,
        markers: true,
    });
    // Zoom: the same curves clipped to |Δx|, |Δy| ≤ 4, equal scales, without asymptotes.
    let mut zoom: Vec<Series> = series
        .iter()
        .filter(|s| !s.dashed)
        .map(|s| Series {
            points: s
                .points
                .iter()
                .copied()
                .filter(|p| p.0.abs() <= 4.0 && p.1.abs() <= 4.0)
                .collect(),
            ..s.clone()
        })
        .collect();
    // The co-linear in-line equilibria (Δx = 0, |Δy| > 1), the other curve of the locus.
    // Coaxial rings are in-line equilibria at every separation; swimmers beyond |Δy| = 1.
    let y0 = if b.model == ModelKind::Ring { 0.0 } else { 1.0 };
    for (sy, name) in [(1.0, "co-linear in-line equilibria"), (-1.0, "")] {
        zoom.push(Series {
            name: name.into(),
            points: vec![(0.0, sy * y0), (0.0, sy * 4.0)],
            colour: RGBColor(90, 90, 90),
            dashed: true,
            markers: false,
        });
    }
    let labels = ("Δx / ℓ".to_string(), "Δy / ℓ".to_string());
    crate::files::write_svg(
        path,
        panels(
            &format!(
                "{} model: relative equilibria at Δθ = 0 (the cohesion boundary)",
                b.model
            ),
            &[
                Panel {
                    title: format!(
                        "to |Δy| = max separation, with the asymptotes ({})",
                        slope_source(b.model)
                    ),
                    labels: labels.clone(),
                    series,
                    axes: Axes::Linear(false),
                },
                Panel {
                    title: format!("near the {seed_name} (equal scales)"),
                    labels,
                    series: zoom,
                    axes: Axes::Linear(true),
                },
            ],
            (1400, 620),
        ),
    )
}

/// `cohesion boundary`.
pub fn run(a: &BoundaryArgs) -> Result<()> {
    let b = boundary(a.model, a.max_separation)?;
    if let Some(p) = &a.out {
        write_csv(p, &b)?;
    }
    if let Some(p) = &a.plot {
        plot(p, &b)?;
    }
    if a.json {
        println!("{}", serde_json::to_string_pretty(&b)?);
    } else {
        for br in &b.branches {
            let why = match br.stop {
                cohesion_analysis::ContinuationStop::LeftBox => String::new(),
                other => format!(" [stopped early: {other:?}]"),
            };
            eprintln!(
                "branch {:<3} from ({:.12}, {:.12}): {} points, |Δy|/|Δx| = {:.6} at separation {:.2} ({} {:.6}){why}",
                br.name,
                br.start[0],
                br.start[1],
                br.points.len(),
                br.end_slope,
                br.end_separation,
                slope_source(b.model),
                b.paper_slope
            );
        }
    }
    Ok(())
}
