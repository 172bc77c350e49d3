//! The curves of the line charts ([`crate::chart`]) at sub-pixel precision: solid and
//! dashed polylines and markers through [`Frame`]'s data → pixel mapping, clipped to
//! the plotting area; and their legend, with each entry drawn in its curve's style.

use plotters::style::RGBColor;

use crate::glyphs::Glyph;
use crate::legend::{Entry, legend};
use crate::svgtext::{Frame, hex};

/// How a curve is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stroke {
    /// A solid line, 2 px.
    Solid,
    /// A thin solid line, 1 px (streamlines, long trajectories).
    Thin,
    /// A dashed line, 1.5 px, dashes [`DASH`].
    Dashed,
    /// A cross × of half-width 5 px at each point (a collision), no line.
    Cross,
    /// A disc of radius 3 px at each point, no line.
    Markers,
}

impl Stroke {
    /// [`Stroke::Dashed`] if `dashed`, else [`Stroke::Solid`].
    pub fn dashed_if(dashed: bool) -> Self {
        if dashed {
            Stroke::Dashed
        } else {
            Stroke::Solid
        }
    }
}

/// The dash pattern of dashed curves (`stroke-dasharray`).
pub const DASH: &str = "6,4";

/// A curve through data `points` in `frame`, clipped to it: `<polyline class="curve">`
/// elements (dashed ones with `stroke-dasharray`), or `<circle class="marker">`
/// elements for the points inside the frame; coordinates to 2 decimals.
pub fn curve(frame: &Frame, points: &[(f64, f64)], colour: RGBColor, stroke: Stroke) -> String {
    match stroke {
        Stroke::Solid => frame.polylines(points, colour, 2.0),
        Stroke::Thin => frame.polylines(points, colour, 1.0),
        Stroke::Cross => points
            .iter()
            .filter(|p| inside(p.0, frame.x) && inside(p.1, frame.y))
            .map(|&at| Glyph::Cross { at, r: 5.0, colour }.svg(frame))
            .collect(),
        Stroke::Dashed => frame.polylines(points, colour, 1.5).replace(
            "<polyline class=\"curve\"",
            &format!("<polyline class=\"curve\" stroke-dasharray=\"{DASH}\""),
        ),
        Stroke::Markers => {
            let mut s = String::new();
            for &(x, y) in points {
                if x.is_finite() && y.is_finite() && inside(x, frame.x) && inside(y, frame.y) {
                    let (px, py) = frame.pixel((x, y));
                    s += &format!(
                        r#"<circle class="marker" cx="{px:.2}" cy="{py:.2}" r="3" fill="{}"/>"#,
                        hex(colour)
                    );
                    s.push('\n');
                }
            }
            s
        }
    }
}

/// `v` inside range `r` (either way round), up to rounding.
fn inside(v: f64, r: (f64, f64)) -> bool {
    let slack = 1e-9 * (r.1 - r.0).abs();
    v.is_finite() && v >= r.0.min(r.1) - slack && v <= r.0.max(r.1) + slack
}

/// The value of attribute `name` in element text `el`.
fn attr(el: &str, name: &str) -> Option<f64> {
    let key = format!(" {name}=\"");
    let i = el.find(&key)? + key.len();
    el[i..].split('"').next()?.parse().ok()
}

/// The midpoint of legend line `el` (`at` if it cannot be read).
fn centre(el: &str, at: (f64, f64)) -> (f64, f64) {
    let (x1, x2) = (
        attr(el, "x1").unwrap_or(at.0),
        attr(el, "x2").unwrap_or(at.0),
    );
    ((x1 + x2) / 2.0, attr(el, "y1").unwrap_or(at.1))
}

/// The legend of a chart: its curves (name, colour, stroke) and a colourbar.
#[derive(Clone, Debug, Default)]
pub struct Key {
    /// The curves' entries.
    pub items: Vec<(String, RGBColor, Stroke)>,
    /// A colourbar (an [`Entry::Ramp`]) below them.
    pub ramp: Option<Entry>,
}

impl Key {
    /// Nothing to show.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty() && self.ramp.is_none()
    }

    /// The legend at pixel `(x, y)`: its SVG and size ([`key`]).
    pub fn svg(&self, x: f64, y: f64) -> (String, (f64, f64)) {
        key(&self.items, self.ramp.as_slice(), x, y)
    }
}

/// A legend of curves (name, colour, stroke) and `extra` entries at pixel `(x, y)`:
/// the box of [`legend`] with each curve's line drawn solid, dashed or as a marker;
/// its SVG and size.
pub fn key(
    items: &[(String, RGBColor, Stroke)],
    extra: &[Entry],
    x: f64,
    y: f64,
) -> (String, (f64, f64)) {
    let mut entries: Vec<Entry> = items
        .iter()
        .map(|(name, c, _)| Entry::Line(*c, name.clone()))
        .collect();
    entries.extend(extra.iter().cloned());
    let (svg, size) = legend(&entries, x, y);
    let mut out = String::new();
    let mut rest = svg.as_str();
    for (_, c, stroke) in items {
        let Some(i) = rest.find("<line ") else { break };
        let j = i + rest[i..].find("/>").map_or(rest.len() - i, |j| j + 2);
        let el = &rest[i..j];
        out += &rest[..i];
        out += &match stroke {
            Stroke::Solid => el.to_string(),
            Stroke::Cross => {
                let at = centre(el, (x, y));
                let pixels = Frame {
                    x: (0.0, 1.0),
                    y: (1.0, 0.0),
                    px: (0.0, 1.0),
                    py: (0.0, 1.0),
                };
                Glyph::Cross {
                    at,
                    r: 5.0,
                    colour: *c,
                }
                .svg(&pixels)
            }
            Stroke::Thin => el.replacen("stroke-width=\"2\"", "stroke-width=\"1\"", 1),
            Stroke::Dashed => {
                el.replacen("<line ", &format!("<line stroke-dasharray=\"{DASH}\" "), 1)
            }
            Stroke::Markers => {
                let (cx, cy) = centre(el, (x, y));
                format!(
                    r#"<circle cx="{cx:.2}" cy="{cy:.2}" r="3" fill="{}"/>"#,
                    hex(*c)
                )
            }
        };
        rest = &rest[j..];
    }
    out += rest;
    (out, size)
}
