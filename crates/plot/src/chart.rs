//! Line charts (SVG): named series of points, solid or dashed, optional markers, on
//! linear axes (optionally with equal scales) or log–log axes. Used for the
//! boundary locus and the in-line speed.

use plotters::coord::Shift;
use plotters::prelude::*;

/// One curve of a chart.
#[derive(Clone, Debug)]
pub struct Series {
    /// Legend entry.
    pub name: String,
    /// Data points.
    pub points: Vec<(f64, f64)>,
    /// Colour.
    pub colour: RGBColor,
    /// Dashed (asymptotes, references) or solid.
    pub dashed: bool,
    /// Draw the points as markers instead of a line.
    pub markers: bool,
}

/// Axis scaling of a chart.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Axes {
    /// Linear axes; `true` for equal scales on both.
    Linear(bool),
    /// Logarithmic axes.
    LogLog,
}

use crate::error::{Result, draw as err};

fn bounds(series: &[Series], log: bool) -> ((f64, f64), (f64, f64)) {
    let ok = |v: f64| v.is_finite() && (!log || v > 0.0);
    let (mut xr, mut yr) = (
        (f64::INFINITY, f64::NEG_INFINITY),
        (f64::INFINITY, f64::NEG_INFINITY),
    );
    for s in series {
        for &(x, y) in s.points.iter().filter(|p| ok(p.0) && ok(p.1)) {
            xr = (xr.0.min(x), xr.1.max(x));
            yr = (yr.0.min(y), yr.1.max(y));
        }
    }
    (xr, yr)
}

macro_rules! draw_series {
    ($chart:expr, $series:expr) => {{
        for s in $series {
            let c = s.colour;
            let pts = s.points.clone();
            let anno = if s.markers {
                $chart
                    .draw_series(pts.into_iter().map(move |p| Circle::new(p, 3, c.filled())))
                    .map_err(err)?
            } else if s.dashed {
                $chart
                    .draw_series(DashedLineSeries::new(pts, 6, 4, c.stroke_width(1)))
                    .map_err(err)?
            } else {
                $chart
                    .draw_series(LineSeries::new(pts, c.stroke_width(2)))
                    .map_err(err)?
            };
            let len = if s.dashed { 10 } else { 18 };
            if s.name.is_empty() {
                // No legend entry.
            } else if s.markers {
                anno.label(s.name.clone())
                    .legend(move |(x, y)| Circle::new((x + 9, y), 3, c.filled()));
            } else {
                anno.label(s.name.clone()).legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + len, y)], c.stroke_width(2))
                });
            }
        }
        $chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(180, 180, 180))
            .label_font(("sans-serif", 13))
            .position(SeriesLabelPosition::UpperRight)
            .draw()
            .map_err(err)?;
    }};
}

/// Draws a line chart: the SVG document.
pub fn line_chart(
    title: &str,
    labels: (&str, &str),
    series: &[Series],
    axes: Axes,
    size: (u32, u32),
) -> Result<String> {
    svg(size, |root| draw(root, title, labels, series, axes))
}

/// Renders an SVG document of `size` pixels: a white page handed to `paint`.
pub fn svg(
    size: (u32, u32),
    paint: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<()>,
) -> Result<String> {
    let mut text = String::new();
    {
        let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        paint(&root)?;
        root.present().map_err(err)?;
    }
    Ok(text)
}

/// One panel of a multi-panel chart.
#[derive(Clone, Debug)]
pub struct Panel {
    /// Panel title.
    pub title: String,
    /// Axis labels.
    pub labels: (String, String),
    /// Curves.
    pub series: Vec<Series>,
    /// Axis scaling.
    pub axes: Axes,
}

/// Draws panels side by side under a common title: the SVG document.
pub fn panels(title: &str, panels: &[Panel], size: (u32, u32)) -> Result<String> {
    svg(size, |root| {
        let (top, body) = root.split_vertically(36);
        top.titled(title, ("sans-serif", 18)).map_err(err)?;
        for (area, p) in body.split_evenly((1, panels.len())).iter().zip(panels) {
            draw(
                area,
                &p.title,
                (&p.labels.0, &p.labels.1),
                &p.series,
                p.axes,
            )?;
        }
        Ok(())
    })
}

/// Draws one chart into a drawing area (for composite figures).
pub fn draw(
    area: &DrawingArea<SVGBackend<'_>, Shift>,
    title: &str,
    labels: (&str, &str),
    series: &[Series],
    axes: Axes,
) -> Result<()> {
    let (label_x, label_y, margin) = (45u32, 65u32, 15u32);
    let mut builder = ChartBuilder::on(area);
    builder
        .caption(title, ("sans-serif", 16))
        .margin(margin)
        .x_label_area_size(label_x)
        .y_label_area_size(label_y);
    match axes {
        Axes::LogLog => {
            let (xr, yr) = bounds(series, true);
            let mut chart = builder
                .build_cartesian_2d((xr.0..xr.1).log_scale(), (yr.0..yr.1).log_scale())
                .map_err(err)?;
            chart
                .configure_mesh()
                .x_desc(labels.0)
                .y_desc(labels.1)
                .label_style(("sans-serif", 13))
                .axis_desc_style(("sans-serif", 15))
                .x_label_formatter(&|v| format!("{v:.0e}"))
                .y_label_formatter(&|v| format!("{v:.0e}"))
                .draw()
                .map_err(err)?;
            draw_series!(chart, series);
        }
        Axes::Linear(equal) => {
            let (mut xr, mut yr) = bounds(series, false);
            if equal {
                let (pw, ph) = area.dim_in_pixel();
                (xr, yr) = equal_aspect(
                    xr,
                    yr,
                    0.05 * (xr.1 - xr.0).max(yr.1 - yr.0),
                    (pw - label_y - 2 * margin) as f64,
                    (ph - label_x - 2 * margin - 30) as f64,
                );
            }
            let mut chart = builder
                .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
                .map_err(err)?;
            chart
                .configure_mesh()
                .x_desc(labels.0)
                .y_desc(labels.1)
                .light_line_style(RGBColor(235, 235, 235))
                .label_style(("sans-serif", 13))
                .axis_desc_style(("sans-serif", 15))
                .draw()
                .map_err(err)?;
            draw_series!(chart, series);
        }
    }
    Ok(())
}

/// Data ranges padded by `pad` and widened so that one unit has the same length on
/// both axes in a plotting area of `w × h` pixels.
pub fn equal_aspect(
    mut xr: (f64, f64),
    mut yr: (f64, f64),
    pad: f64,
    w: f64,
    h: f64,
) -> ((f64, f64), (f64, f64)) {
    xr = (xr.0 - pad, xr.1 + pad);
    yr = (yr.0 - pad, yr.1 + pad);
    let (dx, dy) = (xr.1 - xr.0, yr.1 - yr.0);
    if dx / dy < w / h {
        let grow = (dy * w / h - dx) / 2.0;
        xr = (xr.0 - grow, xr.1 + grow);
    } else {
        let grow = (dx * h / w - dy) / 2.0;
        yr = (yr.0 - grow, yr.1 + grow);
    }
    (xr, yr)
}
