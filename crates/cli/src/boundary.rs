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
use cohesion_model::{AlignedEquilibria, Kernel, Kernel2d, Kernel3d, ModelKind, PlanarPair};
use plotters::style::RGBColor;

use crate::chart::{Axes, Panel, Series, panels};

/// Arguments of `cohesion boundary`.
#[derive(Clone, Debug, clap::Args)]
pub struct BoundaryArgs {
    /// Model: 3d or 2d.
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
    /// The branch point it starts from, (Δx, Δy).
    pub start: [f64; 2],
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
    /// The four branches.
    pub branches: Vec<Branch>,
    /// The paper's asymptotic slope |Δy|/|Δx| (1/2 in 3D, 1/√3 in 2D).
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

/// Computes the locus for kernel `K` up to |Δy| = `max_separation`.
pub fn compute<K: Kernel>(model: ModelKind, max_separation: f64) -> Result<Boundary> {
    if !(max_separation.is_finite() && max_separation > 1.0) {
        bail!("--max-separation must be finite and above 1, got {max_separation}");
    }
    let map = AlignedEquilibria::<K>::new();
    let field = PlanarPair::<K>::new();
    let mut branch_points = Vec::new();
    let mut branches = Vec::new();
    for sign in [1.0, -1.0] {
        // 1. Along the co-linear line, inside the overlap region.
        let opts = ContinuationOptions {
            step: 0.01,
            max_step: 0.05,
            lower: vec![-1.0, if sign > 0.0 { 0.05 } else { -0.95 }],
            upper: vec![1.0, if sign > 0.0 { 0.95 } else { -0.05 }],
            ..Default::default()
        };
        let line = continue_curve(&map, &[0.0, 0.2 * sign], &[0.0, sign], &opts)
            .context("continuing the co-linear line Δx = 0")?;
        let bp = line
            .special
            .iter()
            .find(|s| s.kind == SpecialKind::BranchPoint)
            .with_context(|| {
                format!("no branch point found on the co-linear line (sign {sign})")
            })?;
        let bp = [bp.x[0], bp.x[1]];
        branch_points.push(bp);
        // 2. Switch to the boundary curve and follow it both ways.
        let dirs = branch_directions(&map, &bp)?;
        let across = dirs
            .iter()
            .max_by(|a, b| a[0].abs().total_cmp(&b[0].abs()))
            .expect("two directions");
        for s in [1.0, -1.0] {
            let v = [s * across[0], s * across[1]];
            let delta = 1e-3;
            let x0 = [bp[0] + delta * v[0], bp[1] + delta * v[1]];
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
                let (_, j) = field.field_and_jacobian(&[dx, dy, 0.0]);
                let flat: Vec<f64> = (0..9).map(|k| j[k % 3][k / 3]).collect();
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
            push(bp[0], bp[1], 0.0)?;
            for p in &curve.points {
                push(p.x[0], p.x[1], p.s + delta)?;
            }
            let last = points.last().expect("points");
            branches.push(Branch {
                name: quadrant(last.dx, last.dy).to_string(),
                start: bp,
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
    branches.sort_by_key(|b| ["I", "II", "III", "IV"].iter().position(|q| *q == b.name));
    let paper_slope = match model {
        ModelKind::ThreeD => 0.5,
        ModelKind::TwoD => 1.0 / 3f64.sqrt(),
        ModelKind::Ring => f64::NAN,
    };
    Ok(Boundary {
        model,
        branch_points,
        branches,
        paper_slope,
    })
}

/// The locus for a run-time model choice.
pub fn boundary(model: ModelKind, max_separation: f64) -> Result<Boundary> {
    match model {
        ModelKind::ThreeD => compute::<Kernel3d>(model, max_separation),
        ModelKind::TwoD => compute::<Kernel2d>(model, max_separation),
        ModelKind::Ring => anyhow::bail!(
            "{} is available for the source–sink models (--model 3d or 2d), not yet for --model ring",
            "the boundary locus"
        ),
    }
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
                format!("|Δy| = {:.4} |Δx| (paper)", b.paper_slope)
            } else {
                String::new()
            },
            points: vec![(0.0, 0.0), (sx * xmax, sy * b.paper_slope * xmax)],
            colour: RGBColor(90, 90, 90),
            dashed: true,
            markers: false,
        });
    }
    series.push(Series {
        name: "branch points".into(),
        points: b.branch_points.iter().map(|p| (p[0], p[1])).collect(),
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
    for (sy, name) in [(1.0, "co-linear in-line equilibria"), (-1.0, "")] {
        zoom.push(Series {
            name: name.into(),
            points: vec![(0.0, sy * 1.0), (0.0, sy * 4.0)],
            colour: RGBColor(90, 90, 90),
            dashed: true,
            markers: false,
        });
    }
    let labels = ("Δx / ℓ".to_string(), "Δy / ℓ".to_string());
    panels(
        path,
        &format!(
            "{} model: relative equilibria at Δθ = 0 (the cohesion boundary)",
            b.model
        ),
        &[
            Panel {
                title: "to |Δy| = max separation, with the paper's asymptotes".into(),
                labels: labels.clone(),
                series,
                axes: Axes::Linear(false),
            },
            Panel {
                title: "near the branch points (equal scales)".into(),
                labels,
                series: zoom,
                axes: Axes::Linear(true),
            },
        ],
        (1400, 620),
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
                "branch {:<3} from ({:.12}, {:.12}): {} points, |Δy|/|Δx| = {:.6} at separation {:.2} (paper {:.6}){why}",
                br.name,
                br.start[0],
                br.start[1],
                br.points.len(),
                br.end_slope,
                br.end_separation,
                b.paper_slope
            );
        }
    }
    Ok(())
}
