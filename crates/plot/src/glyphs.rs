//! Shapes drawn over a chart in data coordinates, beside its curves: arrows (a body
//! from sink to source), discs and crosses (singular points, a collision), at
//! sub-pixel precision through the chart's [`Frame`].

use plotters::style::RGBColor;

use crate::svgtext::{Frame, hex};

/// A shape over a chart.
#[derive(Clone, Debug, PartialEq)]
pub enum Glyph {
    /// An arrow from `tail` to `head` (data units): a 2 px shaft and a filled head
    /// whose size is a fixed fraction of the arrow (at most of unit length).
    Arrow {
        /// Tail, data coordinates.
        tail: (f64, f64),
        /// Head, data coordinates.
        head: (f64, f64),
        /// Colour.
        colour: RGBColor,
    },
    /// A filled disc of radius `r` pixels with a thin white rim.
    Disc {
        /// Centre, data coordinates.
        at: (f64, f64),
        /// Radius, pixels.
        r: f64,
        /// Colour.
        colour: RGBColor,
    },
    /// A cross × of half-width `r` pixels, 2 px strokes.
    Cross {
        /// Centre, data coordinates.
        at: (f64, f64),
        /// Half-width, pixels.
        r: f64,
        /// Colour.
        colour: RGBColor,
    },
}

impl Glyph {
    /// The data points the glyph must keep inside the chart's ranges.
    pub fn points(&self) -> Vec<(f64, f64)> {
        match *self {
            Glyph::Arrow { tail, head, .. } => vec![tail, head],
            Glyph::Disc { at, .. } | Glyph::Cross { at, .. } => vec![at],
        }
    }

    /// The glyph's SVG in `frame` (marked `class="glyph"`), coordinates to 2
    /// decimals.
    pub fn svg(&self, frame: &Frame) -> String {
        let p = |q: (f64, f64)| {
            let (x, y) = frame.pixel(q);
            format!("{x:.2},{y:.2}")
        };
        match *self {
            Glyph::Arrow { tail, head, colour } => {
                let (dx, dy) = (head.0 - tail.0, head.1 - tail.1);
                let len = dx.hypot(dy).max(1e-12);
                let (ux, uy) = (dx / len, dy / len);
                let (hl, hw) = (0.22 * len.min(1.0), 0.09 * len.min(1.0));
                let base = (head.0 - hl * ux, head.1 - hl * uy);
                let (l, r) = (
                    (base.0 - hw * uy, base.1 + hw * ux),
                    (base.0 + hw * uy, base.1 - hw * ux),
                );
                let c = hex(colour);
                format!(
                    r#"<g class="glyph"><polyline fill="none" stroke="{c}" stroke-width="2" stroke-linecap="round" points="{} {}"/><polygon fill="{c}" points="{} {} {}"/></g>"#,
                    p(tail),
                    p(base),
                    p(head),
                    p(l),
                    p(r)
                ) + "\n"
            }
            Glyph::Disc { at, r, colour } => {
                let (x, y) = frame.pixel(at);
                format!(
                    r##"<circle class="glyph" cx="{x:.2}" cy="{y:.2}" r="{r:.2}" fill="{}" stroke="#FFFFFF" stroke-width="1"/>"##,
                    hex(colour)
                ) + "\n"
            }
            Glyph::Cross { at, r, colour } => {
                let (x, y) = frame.pixel(at);
                let c = hex(colour);
                format!(
                    r#"<g class="glyph" stroke="{c}" stroke-width="2" stroke-linecap="round"><line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}"/><line x1="{:.2}" y1="{:.2}" x2="{:.2}" y2="{:.2}"/></g>"#,
                    x - r,
                    y - r,
                    x + r,
                    y + r,
                    x - r,
                    y + r,
                    x + r,
                    y - r
                ) + "\n"
            }
        }
    }
}
