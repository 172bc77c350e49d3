//! Figures of the pair studies: the cohesion boundary with its asymptotes, the
//! in-line speed (this file), the unstable manifolds and the state space
//! ([`manifolds`]).

mod manifolds;

pub use manifolds::{connections, state_space};

use cohesion_model::ModelKind;
use cohesion_studies::pair::SpeedCurve;
use cohesion_studies::pair::boundary::{Boundary, slope_source};
use plotters::style::RGBColor;

use crate::chart::{Axes, Panel, Series, Stroke, line_chart, panels};
use crate::error::Result;

const GREY: RGBColor = RGBColor(90, 90, 90);

/// The boundary's branches with the asymptotes |Δy| = slope · |Δx| (left), and a
/// zoom near the seeds with the co-linear in-line equilibria (right, equal scales).
pub fn boundary(b: &Boundary) -> Result<String> {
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
            stroke: Stroke::Solid,
        })
        .collect();
    let xmax = b
        .branches
        .iter()
        .flat_map(|br| br.points.iter().map(|p| p.dx.abs()))
        .fold(0.0, f64::max);
    let ymax = b
        .branches
        .iter()
        .flat_map(|br| br.points.iter().map(|p| p.dy.abs()))
        .fold(0.0, f64::max);
    for (sx, sy) in [(1.0, 1.0), (-1.0, 1.0), (-1.0, -1.0), (1.0, -1.0)] {
        series.push(Series {
            name: if sx > 0.0 && sy > 0.0 {
                format!(
                    "|Δy| = {} |Δx| ({})",
                    crate::ticks::number(b.paper_slope, 4),
                    slope_source(b.model)
                )
            } else {
                String::new()
            },
            points: vec![(0.0, 0.0), (sx * xmax, sy * b.paper_slope * xmax)],
            colour: GREY,
            stroke: Stroke::Dashed,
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
        stroke: Stroke::Markers,
    });
    let zoom = boundary_zoom(b.model, &series);
    let labels = ("Δx / ℓ".to_string(), "Δy / ℓ".to_string());
    panels(
        &format!(
            "{}: relative equilibria at Δθ = 0 (the cohesion boundary)",
            crate::model_name(b.model)
        ),
        &[
            Panel {
                title: format!(
                    "to |Δy| = {} ℓ, with the asymptotes ({})",
                    crate::ticks::number(ymax, 3),
                    slope_source(b.model)
                ),
                labels: labels.clone(),
                series,
                glyphs: Vec::new(),
                ramp: None,
                axes: Axes::Linear(false),
            },
            Panel {
                title: format!("near the {seed_name} (equal scales)"),
                labels,
                series: zoom,
                glyphs: Vec::new(),
                ramp: None,
                axes: Axes::Window((-ZOOM, ZOOM), (-ZOOM, ZOOM)),
            },
        ],
        (1400, 620),
    )
}

/// The half-width of the zoom on the branch points, ℓ.
const ZOOM: f64 = 4.0;

/// The solid curves (drawn to the frame of the zoom |Δx|, |Δy| ≤ [`ZOOM`], widened
/// to equal scales), with the co-linear in-line equilibria (Δx = 0, |Δy| > 1;
/// coaxial rings are in-line equilibria at every separation).
fn boundary_zoom(model: ModelKind, series: &[Series]) -> Vec<Series> {
    let mut zoom: Vec<Series> = series
        .iter()
        .filter(|s| s.stroke != Stroke::Dashed)
        .cloned()
        .collect();
    let y0 = if model == ModelKind::Ring { 0.0 } else { 1.0 };
    for (sy, name) in [(1.0, "co-linear in-line equilibria"), (-1.0, "")] {
        zoom.push(Series {
            name: name.into(),
            points: vec![(0.0, sy * y0), (0.0, sy * 2.0 * ZOOM)],
            colour: GREY,
            stroke: Stroke::Dashed,
        });
    }
    zoom
}

/// The excess speed v − 1 against the gap |Δy| − 1 (log–log) with the asymptotes.
pub fn speed(c: &SpeedCurve) -> Result<String> {
    let (near, far) = match c.model {
        ModelKind::ThreeD => ("1/(2(|Δy| − 1)²)", "2/|Δy|³"),
        ModelKind::TwoD => ("1/(2(|Δy| − 1))", "1/Δy²"),
        ModelKind::Ring => ("", "Γa²/(2|Δy|³) (dipole)"),
    };
    let s = &c.samples;
    let mut series = vec![Series {
        name: "model: v − 1".into(),
        points: s.iter().map(|q| (q.dy - 1.0, q.speed - 1.0)).collect(),
        colour: RGBColor(0, 114, 178),
        stroke: Stroke::Solid,
    }];
    // No near-contact asymptote for rings.
    if s.iter().all(|q| q.near.is_some()) {
        series.push(Series {
            name: format!("near contact: {near}"),
            points: s
                .iter()
                .filter(|q| q.dy < 3.0)
                .filter_map(|q| q.near.map(|n| (q.dy - 1.0, n)))
                .collect(),
            colour: RGBColor(213, 94, 0),
            stroke: Stroke::Dashed,
        });
    }
    series.push(Series {
        name: format!("far field: {far}"),
        points: s
            .iter()
            .filter(|q| q.dy > 1.5)
            .map(|q| (q.dy - 1.0, q.far))
            .collect(),
        colour: RGBColor(0, 158, 115),
        stroke: Stroke::Dashed,
    });
    line_chart(
        &format!(
            "{}: in-line speed of a co-linear pair (Δx = 0, Δθ = 0)",
            crate::model_name(c.model)
        ),
        (
            "gap between the bodies |Δy| − 1, in ℓ",
            "excess speed (v − U) / U",
        ),
        &series,
        Axes::LogLog,
        (820, 620),
    )
}
