//! Small multiples of coloured maps (one cell per grid point, [`crate::raster`]) with
//! curves on top as vectors, the legend beside the panels: the layout shared by the
//! phase diagrams, the cohesive volume and the non-planar slice.

use plotters::prelude::*;

use cohesion_studies::MotionClass;

use super::cells::cells;
use crate::chart::equal_aspect;
use crate::classes::style_of;
use crate::error::{Result, draw as err};
use crate::legend::{Entry, legend};
use crate::raster::{Map, Rgb};
use crate::svgtext::{Frame, splice, text};

/// One panel: a title, coloured points, curves (data coordinates).
pub struct MapPanel {
    /// Panel title.
    pub title: String,
    /// Points (x, y, colour).
    pub points: Vec<(f64, f64, Rgb)>,
    /// Curves drawn on top, black.
    pub curves: Vec<Vec<(f64, f64)>>,
}

/// A figure of panels sharing axes and a legend.
pub struct MapFigure {
    /// The figure's title.
    pub title: String,
    /// Axis labels.
    pub labels: (String, String),
    /// Equal units per pixel on both axes (both are lengths).
    pub equal: bool,
    /// The panels.
    pub panels: Vec<MapPanel>,
    /// The legend's entries.
    pub legend: Vec<Entry>,
}

/// The raster colour of a plotters colour.
pub(super) fn rgb(c: RGBColor) -> Rgb {
    [c.0, c.1, c.2]
}

/// The legend of the classes present.
pub(super) fn class_entries(classes: &[Option<MotionClass>]) -> Vec<Entry> {
    classes
        .iter()
        .map(|&c| {
            let (colour, name) = style_of(c);
            Entry::Swatch(colour, name.into())
        })
        .collect()
}

const MARGIN: u32 = 10;
const CAPTION: u32 = 26;
const X_LABELS: u32 = 42;
const Y_LABELS: u32 = 52;
const TITLE: u32 = 40;

/// A tick label: no trailing zeros, a true minus sign.
pub fn tick(v: f64) -> String {
    let s = format!("{:.3}", v);
    let s = s.trim_end_matches('0').trim_end_matches('.');
    let s = if s == "-0" { "0" } else { s };
    s.replace('-', "−")
}

fn extent(maps: &[Map]) -> ((f64, f64), (f64, f64)) {
    let mut r = (
        (f64::INFINITY, f64::NEG_INFINITY),
        (f64::INFINITY, f64::NEG_INFINITY),
    );
    for m in maps
        .iter()
        .filter(|m| !m.x.edges.is_empty() && !m.y.edges.is_empty())
    {
        r.0 = (
            r.0.0.min(m.x.edges[0]),
            r.0.1.max(m.x.edges[m.x.values.len()]),
        );
        r.1 = (
            r.1.0.min(m.y.edges[0]),
            r.1.1.max(m.y.edges[m.y.values.len()]),
        );
    }
    r
}

/// Draws the figure: the SVG document.
pub fn draw_maps(fig: &MapFigure) -> Result<String> {
    let maps: Vec<Map> = fig.panels.iter().map(|p| Map::of(&p.points)).collect();
    let (mut xr, mut yr) = extent(&maps);
    let n = fig.panels.len().max(1);
    let cols = n.min(4);
    let rows = n.div_ceil(cols);
    let pw: f64 = if n == 1 { 560.0 } else { 330.0 };
    let ph = if fig.equal {
        (pw * (yr.1 - yr.0) / (xr.1 - xr.0))
            .clamp(0.4 * pw, 1.6 * pw)
            .round()
    } else {
        pw
    };
    if fig.equal {
        (xr, yr) = equal_aspect(xr, yr, 0.0, pw, ph);
    }
    let panel = (
        pw as u32 + Y_LABELS + 2 * MARGIN,
        ph as u32 + X_LABELS + 2 * MARGIN + CAPTION,
    );
    let grid_w = panel.0 * cols as u32;
    let (_, (lw, lh)) = legend(&fig.legend, 0.0, 0.0);
    let size = (
        grid_w + lw.ceil() as u32 + 30,
        TITLE + (panel.1 * rows as u32).max(lh.ceil() as u32 + 2 * MARGIN + CAPTION),
    );
    let mut below = format!(
        r##"<rect x="0" y="0" width="{}" height="{}" fill="#FFFFFF"/>"##,
        size.0, size.1
    ) + "\n";
    let mut above = text(size.0 as f64 / 2.0, 26.0, 18, "middle", &fig.title);
    let mut doc = String::new();
    {
        let root = SVGBackend::with_string(&mut doc, size).into_drawing_area();
        let body = root.margin(TITLE, 0, 0, 0);
        let (grid, _) = body.split_horizontally(grid_w);
        for ((area, p), m) in grid
            .split_evenly((rows, cols))
            .iter()
            .zip(&fig.panels)
            .zip(&maps)
        {
            let mut chart = ChartBuilder::on(area)
                .margin(MARGIN)
                .margin_top(MARGIN + CAPTION)
                .x_label_area_size(X_LABELS)
                .y_label_area_size(Y_LABELS)
                .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
                .map_err(err)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_desc(fig.labels.0.as_str())
                .y_desc(fig.labels.1.as_str())
                .label_style(("sans-serif", 12))
                .axis_desc_style(("sans-serif", 14))
                .x_label_formatter(&|v| tick(*v))
                .y_label_formatter(&|v| tick(*v))
                .draw()
                .map_err(err)?;
            let (a, b) = (
                chart.backend_coord(&(xr.0, yr.1)),
                chart.backend_coord(&(xr.1, yr.0)),
            );
            let frame = Frame {
                x: xr,
                y: yr,
                px: (a.0 as f64, b.0 as f64),
                py: (a.1 as f64, b.1 as f64),
            };
            if !m.x.values.is_empty() && !m.y.values.is_empty() {
                below += &cells(m, &p.points, &frame)?;
            }
            above += &text(
                (frame.px.0 + frame.px.1) / 2.0,
                frame.py.0 - 9.0,
                15,
                "middle",
                &p.title,
            );
            above += &frame.outline(fig.equal);
            above.push('\n');
            for c in &p.curves {
                above += &frame.polylines(c, BLACK, 2.0);
            }
        }
        root.present().map_err(err)?;
    }
    let (key, _) = legend(
        &fig.legend,
        (grid_w + 15) as f64,
        (TITLE + MARGIN + CAPTION) as f64,
    );
    above += &key;
    Ok(splice(&doc, &below, &above))
}
