//! Line charts (SVG): named series of points, solid or dashed, optional markers, on
//! linear axes (optionally with equal scales) or log–log axes. Used for the
//! boundary locus, the in-line speed, the orbit family and the bifurcation diagrams.
//!
//! Plotters draws the axes, mesh and tick labels ([`crate::ticks`]: no trailing
//! `.0`, a true minus sign, powers of ten); the curves, markers, titles and the legend
//! are written at sub-pixel precision ([`crate::lines`], laid out by
//! [`crate::chartlayout`]), the legend beside or below the plotting area, never over
//! the data.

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
    /// How it is drawn: a solid, thin or dashed line, or markers.
    pub stroke: Stroke,
}

/// Axis scaling of a chart.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Axes {
    /// Linear axes; `true` for equal scales on both.
    Linear(bool),
    /// Logarithmic axes.
    LogLog,
    /// Linear axes with equal scales, showing exactly this window `(x, y)` (widened
    /// along one axis to fill the plotting area), not the data's ranges.
    Window((f64, f64), (f64, f64)),
}

use crate::chartlayout::{CAPTION, LABEL_X, LABEL_Y, Layout, MARGIN, bounds, frame_of, lg, widen};
use crate::error::{Result, draw as err};
use crate::glyphs::Glyph;
use crate::legend::Entry;
use crate::lines::Key;
pub use crate::lines::Stroke;
use crate::svgtext::splice;
use crate::ticks;

/// Draws a line chart: the SVG document.
pub fn line_chart(
    title: &str,
    labels: (&str, &str),
    series: &[Series],
    axes: Axes,
    size: (u32, u32),
) -> Result<String> {
    let p = Panel {
        title: title.into(),
        labels: (labels.0.into(), labels.1.into()),
        series: series.to_vec(),
        glyphs: Vec::new(),
        ramp: None,
        axes,
    };
    overlaid(size, |root| draw(root, &p))
}

/// Renders an SVG document of `size` pixels: a white page handed to `paint`.
pub fn svg(
    size: (u32, u32),
    paint: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<()>,
) -> Result<String> {
    overlaid(size, |root| paint(root).map(|()| String::new()))
}

/// [`svg`] whose `paint` also returns SVG to write over the page: the sub-pixel
/// curves, frames and legends of the charts it drew ([`draw`]).
fn overlaid(
    size: (u32, u32),
    paint: impl FnOnce(&DrawingArea<SVGBackend<'_>, Shift>) -> Result<String>,
) -> Result<String> {
    let mut text = String::new();
    let overlay = {
        let root = SVGBackend::with_string(&mut text, size).into_drawing_area();
        root.fill(&WHITE).map_err(err)?;
        let overlay = paint(&root)?;
        root.present().map_err(err)?;
        overlay
    };
    Ok(splice(&text, "", &overlay))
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
    /// Shapes over the curves (arrows, discs, crosses), in data coordinates.
    pub glyphs: Vec<Glyph>,
    /// A colourbar (an [`Entry::Ramp`]) for a continuous colouring of the curves,
    /// in the legend.
    pub ramp: Option<Entry>,
    /// Axis scaling.
    pub axes: Axes,
}

/// The legend of a panel: its named curves and its colourbar.
fn key_of(p: &Panel) -> Key {
    Key {
        items: p
            .series
            .iter()
            .filter(|s| !s.name.is_empty())
            .map(|s| (s.name.clone(), s.colour, s.stroke))
            .collect(),
        ramp: p.ramp.clone(),
    }
}

/// Draws panels side by side under a common title: the SVG document. Panels whose
/// legends are the same share one legend, centred below them.
pub fn panels(title: &str, panels: &[Panel], size: (u32, u32)) -> Result<String> {
    let first = panels.first().map(key_of).unwrap_or_default();
    let same = |p: &Panel| {
        let k = key_of(p);
        k.items == first.items && format!("{:?}", k.ramp) == format!("{:?}", first.ramp)
    };
    let shared = panels.len() > 1 && !first.is_empty() && panels.iter().all(same);
    overlaid(size, |root| {
        let (top, mut body) = root.split_vertically(36);
        top.titled(title, ("sans-serif", 18)).map_err(err)?;
        let mut overlay = String::new();
        if shared {
            let (w, h) = first.svg(0.0, 0.0).1;
            let (bw, bh) = body.dim_in_pixel();
            let (rows, strip) = body.split_vertically(bh.saturating_sub(h.ceil() as u32 + 12));
            let (x, y) = strip.get_base_pixel();
            overlay += &first
                .svg(x as f64 + (bw as f64 - w) / 2.0, y as f64 + 2.0)
                .0;
            body = rows;
        }
        for (area, p) in body.split_evenly((1, panels.len())).iter().zip(panels) {
            let mut p = p.clone();
            if shared {
                p.series.iter_mut().for_each(|s| s.name.clear());
                p.ramp = None;
            }
            overlay += &draw(area, &p)?;
        }
        Ok(overlay)
    })
}

/// Draws one chart into a drawing area: plotters draws the axes, mesh and tick
/// labels; the curves, the glyphs, the frame, the title and the legend (beside the
/// plotting area, or below it when narrow) are returned as sub-pixel SVG, to be
/// written over the document (as [`line_chart`] and [`panels`] do).
pub fn draw(area: &DrawingArea<SVGBackend<'_>, Shift>, p: &Panel) -> Result<String> {
    let (series, glyphs, axes, title) = (&p.series, &p.glyphs, p.axes, p.title.as_str());
    let labels = (p.labels.0.as_str(), p.labels.1.as_str());
    let mut layout = Layout::new(key_of(p), area.dim_in_pixel(), area.get_base_pixel());
    layout.equal = matches!(axes, Axes::Linear(true) | Axes::Window(..));
    let mut builder = ChartBuilder::on(area);
    builder
        .margin(MARGIN)
        .margin_top(MARGIN + CAPTION)
        .margin_right(MARGIN + layout.reserve.0)
        .margin_bottom(MARGIN + layout.reserve.1)
        .x_label_area_size(LABEL_X)
        .y_label_area_size(LABEL_Y);
    let log = axes == Axes::LogLog;
    let glyph_points: Vec<(f64, f64)> = glyphs.iter().flat_map(Glyph::points).collect();
    let all = series.iter().map(|s| &s.points[..]);
    let (mut xr, mut yr) = bounds(all.chain(std::iter::once(&glyph_points[..])), log);
    (xr, yr) = (widen(xr, log), widen(yr, log));
    match axes {
        // A window in either order; a degenerate or non-finite one is widened.
        Axes::Window(x, y) => {
            let sorted = |r: (f64, f64)| (r.0.min(r.1), r.0.max(r.1));
            (xr, yr) = (widen(sorted(x), false), widen(sorted(y), false));
        }
        Axes::Linear(false) => (xr, yr) = clear_of_frame(series, xr, yr),
        _ => {}
    }
    let frame = if log {
        let mut chart = builder
            .build_cartesian_2d((xr.0..xr.1).log_scale(), (yr.0..yr.1).log_scale())
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(labels.0)
            .y_desc(labels.1)
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 15))
            .x_label_formatter(&|v| ticks::log(*v))
            .y_label_formatter(&|v| ticks::log(*v))
            .draw()
            .map_err(err)?;
        let (a, b) = (
            chart.backend_coord(&(xr.0, yr.1)),
            chart.backend_coord(&(xr.1, yr.0)),
        );
        let l = |r: (f64, f64)| (r.0.log10(), r.1.log10());
        frame_of(l(xr), l(yr), a, b)
    } else {
        let (w, h) = layout.plot_size();
        match axes {
            Axes::Linear(true) => {
                let pad = 0.05 * (xr.1 - xr.0).max(yr.1 - yr.0);
                (xr, yr) = equal_aspect(xr, yr, pad, w, h);
            }
            Axes::Window(..) => (xr, yr) = equal_aspect(xr, yr, 0.0, w, h),
            _ => {}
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
            .x_label_formatter(&|v| ticks::linear(*v, xr, 10))
            .y_label_formatter(&|v| ticks::linear(*v, yr, 10))
            .draw()
            .map_err(err)?;
        let (a, b) = (
            chart.backend_coord(&(xr.0, yr.1)),
            chart.backend_coord(&(xr.1, yr.0)),
        );
        frame_of(xr, yr, a, b)
    };
    let curves: Vec<_> = series
        .iter()
        .map(|s| {
            let pts = match log {
                true => s.points.iter().map(|&(x, y)| (lg(x), lg(y))).collect(),
                false => s.points.clone(),
            };
            (pts, s.colour, s.stroke)
        })
        .collect();
    let marks: String = glyphs.iter().map(|g| g.svg(&frame)).collect();
    Ok(layout.finish(&frame, title, &curves, &marks))
}

/// Ranges padded by 4 % where the frame would hide data: on both axes when there
/// are markers (half a disc would be cut off), on y when a curve runs along its
/// lowest or highest value (a flat line on the frame). Curves that only reach the
/// edges are left to meet the frame.
fn clear_of_frame(series: &[Series], xr: (f64, f64), yr: (f64, f64)) -> ((f64, f64), (f64, f64)) {
    let pad = |r: (f64, f64)| {
        let d = 0.04 * (r.1 - r.0);
        (r.0 - d, r.1 + d)
    };
    let markers = series
        .iter()
        .any(|s| matches!(s.stroke, Stroke::Markers | Stroke::Cross) && !s.points.is_empty());
    let along = series.iter().any(|s| {
        let on = |y: f64| s.points.iter().filter(|p| p.1 == y).count() >= 2;
        !matches!(s.stroke, Stroke::Markers | Stroke::Cross) && (on(yr.0) || on(yr.1))
    });
    match (markers, along) {
        (true, _) => (pad(xr), pad(yr)),
        (false, true) => (xr, pad(yr)),
        _ => (xr, yr),
    }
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
