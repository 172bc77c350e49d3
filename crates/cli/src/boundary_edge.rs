//! `cohesion boundary` for unequal swimmers: the edge of the cohesive set of the
//! Δθ = 0 diagram by bisection on the classifier
//! (`cohesion_studies::pair::boundary::edge`), as CSV and JSON.

use std::fmt::Write as _;

use anyhow::Result;
use cohesion_studies::ClassifyOptions;
use cohesion_studies::pair::boundary::edge::{EdgeOptions, EdgePoint, cohesion_edge};
use serde_json::json;

use crate::num::N;

/// The flags of `cohesion boundary` that the edge uses.
pub struct EdgeArgs<'a> {
    /// `--model`.
    pub model: cohesion_model::ModelKind,
    /// `--edge-dy`.
    pub edge_dy: &'a str,
    /// `--max-separation`: the scan's reach in Δx.
    pub max_separation: f64,
    /// `--edge-tol`.
    pub edge_tol: f64,
    /// `--out`.
    pub out: Option<&'a std::path::Path>,
    /// `--plot` given (refused).
    pub plot: bool,
    /// `--json`.
    pub json: bool,
}

/// The edge for the flags `a` with the classifier options `o` (unequal ratios).
pub fn run(a: &EdgeArgs, o: ClassifyOptions) -> Result<()> {
    if a.plot {
        anyhow::bail!(
            "--plot draws the locus of identical swimmers; unequal swimmers write --out or --json"
        );
    }
    let (_, axis) = crate::sweep::parse_axis("edge_dy", a.edge_dy)?;
    let options = EdgeOptions {
        dy: axis.values(),
        max_dx: a.max_separation,
        tol: a.edge_tol,
        classify: o,
        ..EdgeOptions::default()
    };
    let edge = cohesion_edge(a.model, &options).map_err(crate::flags::to_cli)?;
    if let Some(p) = a.out {
        crate::files::write_text(p, &csv(&edge)?)?;
    }
    if a.json {
        return crate::json::print_json(&json!({
            "model": a.model,
            "pair": o.pair,
            "method": "bisection on the classifier (docs/classifier.md, Unequal swimmers)",
            "tol": a.edge_tol,
            "edge": edge,
        }));
    }
    for p in &edge {
        eprintln!(
            "Δy = {}, side {:+}: Δx = {:.9} ({}){}",
            p.dy, p.side, p.dx, p.inner, p.note
        );
    }
    eprintln!("{} edge points at {} Δy", edge.len(), options.dy.len());
    Ok(())
}

/// `dy,side,dx,dx_cohesive,dx_divergent,inner,note`.
fn csv(edge: &[EdgePoint]) -> Result<String> {
    let mut s = String::from("dy,side,dx,dx_cohesive,dx_divergent,inner,note\n");
    for p in edge {
        writeln!(
            s,
            "{},{},{},{},{},{},{}",
            N(p.dy),
            p.side,
            N(p.dx),
            N(p.bracket[0]),
            N(p.bracket[1]),
            p.inner,
            p.note.replace(',', ";")
        )?;
    }
    Ok(s)
}
