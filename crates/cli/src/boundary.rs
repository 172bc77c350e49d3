//! `cohesion boundary`: the Δθ = 0 locus of relative equilibria
//! (`cohesion_studies::pair::boundary`) as CSV, SVG and JSON.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::Result;
use cohesion_analysis::ContinuationStop;
use cohesion_model::ModelKind;
use cohesion_studies::pair::BoundaryOptions;

use crate::num::N;
pub use cohesion_studies::pair::boundary::{
    Boundary, Branch, LocusPoint, StartKind, asymptotic_slope, slope_source,
};

/// Arguments of `cohesion boundary`.
#[derive(Clone, Debug, clap::Args)]
pub struct BoundaryArgs {
    /// Model: 3d, 2d or ring.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Continue each branch until |Δy| reaches this (body lengths).
    #[arg(long, default_value_t = cohesion_studies::pair::BoundaryOptions::default().max_separation)]
    pub max_separation: f64,
    /// Write the points as CSV.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write an SVG plot of the branches and their asymptotes.
    #[arg(long, value_parser = crate::files::svg_path)]
    pub plot: Option<PathBuf>,
    /// Print the result as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    /// Swimmer 2's speed and length ratios: unequal swimmers get the edge of the
    /// cohesive set of the Δθ = 0 diagram by bisection on the classifier.
    #[command(flatten)]
    pub pair: crate::pairflags::PairFlags,
    /// Unequal swimmers: the Δy of the edge, start:stop:count.
    #[arg(long, default_value = "0.5:3:6", allow_hyphen_values = true)]
    pub edge_dy: String,
    /// Unequal swimmers: the width of the final bisection bracket in Δx.
    #[arg(long, default_value_t = 1e-6)]
    pub edge_tol: f64,
    /// Classifier thresholds (unequal swimmers).
    #[command(flatten)]
    pub classify: crate::args::ClassifyFlags,
}

/// Where the expected far-field slope `Boundary::paper_slope` (a constant,
/// [`asymptotic_slope`], never computed) comes from, in words for labels: quoted from
/// the paper for the source–sink models (§III.B, after eq. 13: "|Δy| ≈ ½|Δx|";
/// §III.C, after eq. 14: "|Δy| ≈ |Δx|/√3"), from the dipole far field for the rings
/// (the paper gives none). The computed slopes are the branches' `end_slope`.
pub fn slope_quote(model: ModelKind) -> &'static str {
    match model {
        ModelKind::ThreeD => "quoted from the paper, §III.B after eq. 13: |Δy| ≈ ½|Δx|",
        ModelKind::TwoD => "quoted from the paper, §III.C after eq. 14: |Δy| ≈ |Δx|/√3",
        ModelKind::Ring => "expected from the dipole far field; the paper gives none for rings",
    }
}

/// The locus for a run-time model choice up to |Δy| = `max_separation`.
pub fn boundary(model: ModelKind, max_separation: f64) -> Result<Boundary> {
    let options = BoundaryOptions { max_separation };
    Ok(cohesion_studies::pair::boundary::boundary(model, &options)?)
}

/// Writes the locus as CSV: `branch,dx,dy,dtheta,arclength,eig1_re,eig1_im,…,stability`.
pub fn write_csv(path: &Path, b: &Boundary) -> Result<()> {
    let mut s = String::from(
        "branch,dx,dy,dtheta,arclength,eig1_re,eig1_im,eig2_re,eig2_im,eig3_re,eig3_im,stability\n",
    );
    for br in &b.branches {
        for p in &br.points {
            write!(
                s,
                "{},{},{},0,{}",
                br.name,
                N(p.dx),
                N(p.dy),
                N(p.arclength)
            )?;
            for e in &p.eigenvalues {
                write!(s, ",{},{}", N(e[0]), N(e[1]))?;
            }
            writeln!(s, ",{}", p.stability)?;
        }
    }
    crate::files::write_text(path, &s)
}

/// Plots the branches with the asymptotes |Δy| = slope · |Δx|.
pub fn plot(path: &Path, b: &Boundary) -> Result<()> {
    crate::files::write_svg(path, cohesion_plot::pair::boundary(b))
}

/// `cohesion boundary`. With `--json` the [`Boundary`] is printed as is: its
/// branches' `end_slope` are the computed far-field slopes, its `paper_slope` the
/// expected value [`asymptotic_slope`] (the paper's quoted 1/2 in 3D and 1/√3 in 2D;
/// see [`slope_quote`]), a constant that is not computed.
pub fn run(a: &BoundaryArgs) -> Result<()> {
    crate::files::one_stdout(&[a.out.as_deref()], a.json)?;
    let o = crate::sweep::classify_options(&a.classify, &a.pair, a.model)?;
    if !o.pair.is_identical() {
        let edge = crate::boundary_edge::EdgeArgs {
            model: a.model,
            edge_dy: &a.edge_dy,
            max_separation: a.max_separation,
            edge_tol: a.edge_tol,
            out: a.out.as_deref(),
            plot: a.plot.is_some(),
            json: a.json,
        };
        return crate::boundary_edge::run(&edge, o);
    }
    let b = boundary(a.model, a.max_separation)?;
    if let Some(p) = &a.out {
        write_csv(p, &b)?;
    }
    if let Some(p) = &a.plot {
        plot(p, &b)?;
    }
    if a.json {
        return crate::json::print_json(&b);
    }
    for br in &b.branches {
        let why = match br.stop {
            ContinuationStop::LeftBox => String::new(),
            other => format!(" [stopped early: {other}]"),
        };
        eprintln!(
            "branch {:<3} from ({:.12}, {:.12}): {} points, computed |Δy|/|Δx| = {:.6} at separation {:.2} (expected far away: {:.6}, {}){why}",
            br.name,
            br.start[0],
            br.start[1],
            br.points.len(),
            br.end_slope,
            br.end_separation,
            b.paper_slope,
            slope_quote(b.model)
        );
    }
    Ok(())
}
