//! Bifurcation diagrams in the AUTO convention: a branch continued in a parameter,
//! stable parts solid and unstable parts dashed, its special points marked and
//! labelled (LP fold, BP branch point, H Hopf, LPC fold of cycles, PD period
//! doubling, NS Neimark–Sacker), each with its parameter value in the legend.
//!
//! The vertical axis is the separation |d| = √(Δx² + Δy²) of an equilibrium, or the
//! period T of an orbit; a second panel shows the branch in (Δx, Δy).

use cohesion_analysis::bifurcation::{BifurcationKind, BranchPoint};
use cohesion_studies::continuation::PairBranch;
use plotters::style::RGBColor;

use crate::chart::{Axes, Panel, Series, Stroke, panels};
use crate::error::Result;
use crate::stability::by_stability;

/// AUTO's label of a special point, and its colour.
pub fn code(kind: BifurcationKind) -> (&'static str, RGBColor) {
    match kind {
        BifurcationKind::Fold => ("LP", RGBColor(213, 94, 0)),
        BifurcationKind::BranchPoint => ("BP", RGBColor(0, 158, 115)),
        BifurcationKind::Hopf => ("H", RGBColor(204, 121, 167)),
        BifurcationKind::CycleFold => ("LPC", RGBColor(213, 94, 0)),
        BifurcationKind::PeriodDoubling => ("PD", RGBColor(230, 159, 0)),
        BifurcationKind::NeimarkSacker => ("NS", RGBColor(86, 180, 233)),
    }
}

/// A special point's kind in words.
fn words(kind: BifurcationKind) -> &'static str {
    match kind {
        BifurcationKind::Fold => "fold",
        BifurcationKind::BranchPoint => "branch point",
        BifurcationKind::Hopf => "Hopf bifurcation",
        BifurcationKind::CycleFold => "fold of cycles",
        BifurcationKind::PeriodDoubling => "period doubling",
        BifurcationKind::NeimarkSacker => "Neimark–Sacker bifurcation",
    }
}

/// The measure plotted against the parameter: |d|, or the period of an orbit.
fn measure(p: &BranchPoint) -> f64 {
    p.period.unwrap_or_else(|| p.x[0].hypot(p.x[1]))
}

fn curves(points: &[&BranchPoint], f: &dyn Fn(&BranchPoint) -> (f64, f64)) -> Vec<Series> {
    let xy: Vec<(f64, f64)> = points.iter().map(|p| f(p)).collect();
    let stable: Vec<bool> = points.iter().map(|p| p.unstable == 0).collect();
    by_stability(&xy, &stable, RGBColor(0, 114, 178), ("stable", "unstable"))
}

fn specials(
    points: &[&BranchPoint],
    f: &dyn Fn(&BranchPoint) -> (f64, f64),
    symbol: &str,
) -> Vec<Series> {
    let mut count = std::collections::HashMap::new();
    points
        .iter()
        .filter_map(|p| p.special.as_ref().map(|s| (p, s.kind)))
        .map(|(p, kind)| {
            let (label, colour) = code(kind);
            let n = count.entry(label).or_insert(0);
            *n += 1;
            Series {
                name: format!(
                    "{label}{n}: {} at {symbol} = {}",
                    words(kind),
                    crate::ticks::number(p.parameter, 7)
                ),
                points: vec![f(p)],
                colour,
                stroke: Stroke::Markers,
            }
        })
        .collect()
}

/// The bifurcation diagram of a continued pair branch.
pub fn diagram(b: &PairBranch) -> Result<String> {
    let points: Vec<&BranchPoint> = b.branch.points.iter().collect();
    let parameter = b.options.parameter;
    let symbol = parameter.symbol().split(' ').next().unwrap_or("μ");
    let orbit = b.options.orbit;
    let against = |p: &BranchPoint| (p.parameter, measure(p));
    let plane = |p: &BranchPoint| (p.x[0], p.x[1]);
    let mut left = curves(&points, &against);
    left.extend(specials(&points, &against, symbol));
    let mut right = curves(&points, &plane);
    right.extend(specials(&points, &plane, symbol));
    let what = if orbit {
        "relative periodic orbits"
    } else {
        "relative equilibria"
    };
    let y = if orbit {
        "period T / (ℓ/U)"
    } else {
        "separation |d| / ℓ"
    };
    panels(
        &format!(
            "{}: {what} continued in {}",
            crate::model_name(b.model),
            parameter.symbol()
        ),
        &[
            Panel {
                title: "bifurcation diagram (stable solid, unstable dashed)".into(),
                labels: (parameter.symbol().into(), y.into()),
                series: left,
                glyphs: Vec::new(),
                ramp: None,
                axes: Axes::Linear(false),
            },
            Panel {
                title: if orbit {
                    "the orbits' points on the phase condition"
                } else {
                    "the branch in the plane"
                }
                .into(),
                labels: ("Δx / ℓ".into(), "Δy / ℓ".into()),
                series: right,
                glyphs: Vec::new(),
                ramp: None,
                axes: Axes::Linear(true),
            },
        ],
        (1300, 560),
    )
}
