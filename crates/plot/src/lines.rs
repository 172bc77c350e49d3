//! The curves of the line charts ([`crate::chart`]) at sub-pixel precision: solid and
//! dashed polylines and markers through [`Frame`]'s data → pixel mapping, clipped to
//! the plotting area; and their legend, with each entry drawn in its curve's style.

use plotters::style::RGBColor;

use crate::legend::{Entry, legend};
use crate::svgtext::{Frame, hex};

/// How a curve is drawn.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Stroke {
    /// A solid line, 2 px.
    Solid,
    /// A dashed line, 1.5 px, dashes [`DASH`].
    Dashed,
    /// A disc of radius 3 px at each point, no line.
    Markers,
}

/// The dash pattern of dashed curves (`stroke-dasharray`).
pub const DASH: &str = "6,4";

/// A curve through data `points` in `frame`, clipped to it: `<polyline class="curve">`
/// elements (dashed ones with `stroke-dasharray`), or `<circle class="marker">`
/// elements for the points inside the frame; coordinates to 2 decimals.
pub fn curve(frame: &Frame, points: &[(f64, f64)], colour: RGBColor, stroke: Stroke) -> String {
    match stroke {
        Stroke::Solid => frame.polylines(points, colour, 2.0),
        Stroke::Dashed => frame.polylines(points, colour, 1.5).replace(
            "<polyline class=\"curve\"",
            &format!("<polyline class=\"curve\" stroke-dasharray=\"{DASH}\""),
        ),
        Stroke::Markers => {
            let inside = |v: f64, r: (f64, f64)| {
                let slack = 1e-9 * (r.1 - r.0).abs();
                v >= r.0.min(r.1) - slack && v <= r.0.max(r.1) + slack
            };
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

/// The value of attribute `name` in element text `el`.
fn attr(el: &str, name: &str) -> Option<f64> {
    let key = format!(" {name}=\"");
    let i = el.find(&key)? + key.len();
    el[i..].split('"').next()?.parse().ok()
}

/// A legend of curves (name, colour, stroke) at pixel `(x, y)`: the box of
/// [`legend`] with each entry's line drawn solid, dashed or as a marker; its SVG and
/// size.
pub fn key(items: &[(String, RGBColor, Stroke)], x: f64, y: f64) -> (String, (f64, f64)) {
    let entries: Vec<Entry> = items
        .iter()
        .map(|(name, c, _)| Entry::Line(*c, name.clone()))
        .collect();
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
            Stroke::Dashed => {
                el.replacen("<line ", &format!("<line stroke-dasharray=\"{DASH}\" "), 1)
            }
            Stroke::Markers => {
                let (x1, x2, cy) = (
                    attr(el, "x1").unwrap_or(x),
                    attr(el, "x2").unwrap_or(x),
                    attr(el, "y1").unwrap_or(y),
                );
                format!(
                    r#"<circle cx="{:.2}" cy="{cy:.2}" r="3" fill="{}"/>"#,
                    (x1 + x2) / 2.0,
                    hex(*c)
                )
            }
        };
        rest = &rest[j..];
    }
    out += rest;
    (out, size)
}
