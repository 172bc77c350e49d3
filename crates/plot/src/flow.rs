//! Figures of the flow of one body: streamlines (paper Figs. 1 and 2) and how a body
//! samples a linear flow (Figs. 4 and 6).

use cohesion_model::ModelKind;
use cohesion_model::nalgebra::Vector3;
use cohesion_studies::flow::{Plane, SampleFlow, SamplingRate, SingularityKind, Streamlines};
use plotters::style::{BLACK, RGBColor};

use crate::chart::{Axes, Panel, Series, Stroke, panels};
use crate::error::Result;
use crate::glyphs::Glyph;

const SOURCE: RGBColor = RGBColor(213, 60, 60);
const SINK: RGBColor = RGBColor(0, 114, 178);

fn streamline_title(model: ModelKind, plane: Plane) -> String {
    match (model, plane) {
        (ModelKind::Ring, Plane::Side) => {
            "vortex ring: streamlines in a plane containing its axis".to_string()
        }
        (m, Plane::Side) => {
            format!(
                "{}: streamlines in a plane containing the swimmer",
                crate::model_name(m)
            )
        }
        (m, Plane::Cross { z }) => {
            format!(
                "{}: in-plane streamlines of the cross-section z = {} ℓ",
                crate::model_name(m),
                crate::ticks::number(z, 4)
            )
        }
    }
}

/// The streamlines in their square window, with the singular points marked (source
/// red, sink blue, ring cores black).
pub fn streamlines(s: &Streamlines) -> Result<String> {
    let l = s.extent;
    let (xl, yl) = match s.plane {
        Plane::Side => ("x / ℓ", "z / ℓ (along the body)"),
        Plane::Cross { .. } => ("x / ℓ", "y / ℓ"),
    };
    let mut series: Vec<Series> = s
        .lines
        .iter()
        .map(|line| Series {
            name: String::new(),
            points: line.iter().map(|p| (p[0], p[1])).collect(),
            colour: RGBColor(0, 90, 160),
            stroke: Stroke::Thin,
        })
        .collect();
    let mut glyphs = Vec::new();
    for kind in [
        SingularityKind::Source,
        SingularityKind::Sink,
        SingularityKind::RingCore,
    ] {
        let (name, colour) = match kind {
            SingularityKind::Source => ("source", SOURCE),
            SingularityKind::Sink => ("sink", SINK),
            SingularityKind::RingCore => ("vortex core", BLACK),
        };
        let at: Vec<_> = s.singularities.iter().filter(|q| q.kind == kind).collect();
        if at.is_empty() {
            continue;
        }
        series.push(Series {
            name: name.into(),
            points: Vec::new(),
            colour,
            stroke: Stroke::Markers,
        });
        glyphs.extend(at.iter().map(|q| Glyph::Disc {
            at: (q.point[0], q.point[1]),
            r: 5.0,
            colour,
        }));
    }
    let panel = Panel {
        title: String::new(),
        labels: (xl.into(), yl.into()),
        series,
        glyphs,
        ramp: None,
        axes: Axes::Window((-l, l), (-l, l)),
    };
    // Wide enough that the plotting area beside the legend is about square.
    panels(&streamline_title(s.model, s.plane), &[panel], (810, 700))
}

fn arrow(from: (f64, f64), v: (f64, f64), colour: RGBColor) -> Series {
    let to = (from.0 + v.0, from.1 + v.1);
    let (l, a) = (0.25 * v.0.hypot(v.1), v.1.atan2(v.0));
    let head = |da: f64| (to.0 - l * (a + da).cos(), to.1 - l * (a + da).sin());
    Series {
        name: String::new(),
        points: vec![from, to, head(0.4), to, head(-0.4)],
        colour,
        stroke: Stroke::Solid,
    }
}

/// One panel: the flow's arrows, the body, where it samples the flow and the rate.
fn sampling_panel(flow: SampleFlow, w: f64, ring: bool) -> Panel {
    let u = |x: f64, y: f64| flow.velocity(&Vector3::new(x, y, 0.0)) * 0.25;
    let mut series = Vec::new();
    for i in -3..=3 {
        for j in -3..=3 {
            let (x, y) = (0.35 * i as f64, 0.35 * j as f64);
            let v = u(x, y);
            if v.norm() > 1e-12 {
                series.push(arrow((x, y), (v.x, v.y), RGBColor(150, 150, 150)));
            }
        }
    }
    let samples: Vec<(f64, f64)> = if ring {
        vec![(-0.5, 0.0), (0.5, 0.0)]
    } else {
        vec![(0.0, 0.5), (0.0, -0.5)]
    };
    series.push(Series {
        name: if ring {
            "ring (seen edge-on; cores at x = ±½)".into()
        } else {
            "swimmer (sink → source)".into()
        },
        points: if ring {
            vec![(-0.5, 0.0), (0.5, 0.0)]
        } else {
            vec![(0.0, -0.5), (0.0, 0.5)]
        },
        colour: RGBColor(213, 94, 0),
        stroke: Stroke::Solid,
    });
    series.push(Series {
        name: "where the body samples the flow".into(),
        points: samples.clone(),
        colour: RGBColor(0, 0, 0),
        stroke: Stroke::Markers,
    });
    for (x, y) in samples {
        let v = u(x, y);
        if v.norm() > 1e-12 {
            series.push(arrow((x, y), (v.x, v.y), SINK));
        }
    }
    let turning = if w.abs() < 1e-12 {
        "no turning"
    } else if w > 0.0 {
        "counter-clockwise"
    } else {
        "clockwise"
    };
    Panel {
        title: format!(
            "{}: ω = {}{} ({turning})",
            flow.label(),
            if w > 1e-12 { "+" } else { "" },
            crate::ticks::number(if w.abs() < 1e-12 { 0.0 } else { w }, 4)
        ),
        labels: ("x / ℓ".into(), "y / ℓ".into()),
        series,
        glyphs: Vec::new(),
        ramp: None,
        axes: Axes::Linear(true),
    }
}

/// Fig. 4 (the swimmer, `ring = false`) or Fig. 6 (the ring): one panel per flow.
pub fn sampling(rates: &[SamplingRate], ring: bool) -> Result<String> {
    let ps: Vec<Panel> = rates
        .iter()
        .map(|r| sampling_panel(r.flow, if ring { r.ring } else { r.swimmer }, ring))
        .collect();
    let title = if ring {
        "Fig. 6: a short, fat body (vortex ring) turns with the body-parallel flow across it"
    } else {
        "Fig. 4: a long, thin body (source–sink) turns with the crossflow along it"
    };
    panels(title, &ps, (1500, 540))
}
