//! Figures of the flow of one body: streamlines (paper Figs. 1 and 2) and how a body
//! samples a linear flow (Figs. 4 and 6).

use cohesion_model::ModelKind;
use cohesion_model::nalgebra::Vector3;
use cohesion_studies::flow::{Plane, SampleFlow, SamplingRate, SingularityKind, Streamlines};
use plotters::prelude::*;

use crate::chart::{Axes, Panel, Series, panels, svg};
use crate::error::{Result, draw as err};

const SOURCE: RGBColor = RGBColor(213, 60, 60);
const SINK: RGBColor = RGBColor(0, 114, 178);

fn streamline_title(model: ModelKind, plane: Plane) -> String {
    match (model, plane) {
        (ModelKind::Ring, Plane::Side) => {
            "vortex ring: streamlines in a plane containing its axis".to_string()
        }
        (m, Plane::Side) => {
            format!("{m} source–sink swimmer: streamlines in a plane containing it")
        }
        (m, Plane::Cross { z }) => {
            format!("{m} swimmer: in-plane streamlines of the cross-section z = {z}")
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
    svg((680, 680), |root| {
        let mut chart = ChartBuilder::on(root)
            .caption(streamline_title(s.model, s.plane), ("sans-serif", 15))
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(-l..l, -l..l)
            .map_err(err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc(xl)
            .y_desc(yl)
            .draw()
            .map_err(err)?;
        for line in &s.lines {
            chart
                .draw_series(LineSeries::new(
                    line.iter().map(|p| (p[0], p[1])),
                    RGBColor(0, 90, 160).stroke_width(1),
                ))
                .map_err(err)?;
        }
        chart
            .draw_series(s.singularities.iter().map(|q| {
                let c = match q.kind {
                    SingularityKind::Source => SOURCE,
                    SingularityKind::Sink => SINK,
                    SingularityKind::RingCore => BLACK,
                };
                Circle::new((q.point[0], q.point[1]), 5, c.filled())
            }))
            .map_err(err)?;
        Ok(())
    })
}

fn arrow(from: (f64, f64), v: (f64, f64), colour: RGBColor) -> Series {
    let to = (from.0 + v.0, from.1 + v.1);
    let (l, a) = (0.25 * v.0.hypot(v.1), v.1.atan2(v.0));
    let head = |da: f64| (to.0 - l * (a + da).cos(), to.1 - l * (a + da).sin());
    Series {
        name: String::new(),
        points: vec![from, to, head(0.4), to, head(-0.4)],
        colour,
        dashed: false,
        markers: false,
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
        dashed: false,
        markers: false,
    });
    series.push(Series {
        name: "where the body samples the flow".into(),
        points: samples.clone(),
        colour: RGBColor(0, 0, 0),
        dashed: false,
        markers: true,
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
        title: format!("{}: ω = {w:+.4} ({turning})", flow.label()),
        labels: ("x / ℓ".into(), "y / ℓ".into()),
        series,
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
