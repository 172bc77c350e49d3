//! The layout of a line chart ([`crate::chart`]) around its plotting area: the data
//! ranges, the room reserved for the legend (beside the plotting area, or below it
//! when the chart is narrow), and the sub-pixel overlay of title, curves, frame and
//! legend.

use plotters::style::RGBColor;

use crate::lines::{Key, Stroke, curve};
use crate::svgtext::{Frame, text};

/// Height of the x tick labels and axis label, pixels.
pub const LABEL_X: u32 = 45;
/// Width of the y tick labels and axis label, pixels.
pub const LABEL_Y: u32 = 65;
/// Margin around a chart, pixels.
pub const MARGIN: u32 = 15;
/// Height of a chart's title, pixels.
pub const CAPTION: u32 = 26;

/// A curve to draw: points (in the frame's units), colour, stroke.
pub type Curve = (Vec<(f64, f64)>, RGBColor, Stroke);

/// The room of a chart in its drawing area, and its legend.
pub struct Layout {
    /// The legend.
    pub key: Key,
    /// The legend beside the plotting area (else below it).
    pub beside: bool,
    /// Equal scales on both axes (marked on the frame).
    pub equal: bool,
    /// The legend's size, pixels.
    pub legend: (f64, f64),
    /// Room reserved to the right of and below the plotting area, pixels.
    pub reserve: (u32, u32),
    /// The drawing area's size and its top left corner in the document, pixels.
    pub area: ((u32, u32), (i32, i32)),
}

impl Layout {
    /// The layout of a chart with this legend in a drawing area of size
    /// `dim` at `base`.
    pub fn new(key: Key, dim: (u32, u32), base: (i32, i32)) -> Self {
        let legend = match key.is_empty() {
            true => (0.0, 0.0),
            false => key.svg(0.0, 0.0).1,
        };
        let beside = legend.0 <= 0.3 * dim.0 as f64;
        let reserve = match (key.is_empty(), beside) {
            (true, _) => (0, 0),
            (false, true) => (legend.0.ceil() as u32 + 12, 0),
            (false, false) => (0, legend.1.ceil() as u32 + 6),
        };
        Layout {
            key,
            beside,
            equal: false,
            legend,
            reserve,
            area: (dim, base),
        }
    }

    /// The size of the plotting area, pixels.
    pub fn plot_size(&self) -> (f64, f64) {
        let (dim, (r, b)) = (self.area.0, self.reserve);
        (
            dim.0.saturating_sub(LABEL_Y + 2 * MARGIN + r).max(1) as f64,
            dim.1
                .saturating_sub(LABEL_X + 2 * MARGIN + CAPTION + b)
                .max(1) as f64,
        )
    }

    /// The title, the curves (points in `frame`'s units), the `marks` drawn over
    /// them, the frame and the legend, as SVG to write over the document.
    pub fn finish(&self, frame: &Frame, title: &str, curves: &[Curve], marks: &str) -> String {
        let ((dim, base), m) = (self.area, MARGIN as f64);
        let mut out = text(
            base.0 as f64 + dim.0 as f64 / 2.0,
            base.1 as f64 + m + 16.0,
            16,
            "middle",
            title,
        );
        for (pts, c, stroke) in curves {
            out += &curve(frame, pts, *c, *stroke);
        }
        out += marks;
        out += &frame.outline(self.equal);
        out.push('\n');
        if !self.key.is_empty() {
            let (x, y) = match self.beside {
                true => (frame.px.1 + 12.0, frame.py.0),
                false => (
                    frame.px.0,
                    (base.1 + dim.1 as i32) as f64 - m - self.legend.1,
                ),
            };
            out += &self.key.svg(x, y).0;
        }
        out
    }
}

/// The data ranges of curves (positive values only on log axes).
pub fn bounds<'a>(
    curves: impl Iterator<Item = &'a [(f64, f64)]>,
    log: bool,
) -> ((f64, f64), (f64, f64)) {
    let ok = |v: f64| v.is_finite() && (!log || v > 0.0);
    let (mut xr, mut yr) = (
        (f64::INFINITY, f64::NEG_INFINITY),
        (f64::INFINITY, f64::NEG_INFINITY),
    );
    for &(x, y) in curves.flatten().filter(|p| ok(p.0) && ok(p.1)) {
        xr = (xr.0.min(x), xr.1.max(x));
        yr = (yr.0.min(y), yr.1.max(y));
    }
    (xr, yr)
}

/// `log10 v`, NaN (a gap in the curve) for `v ≤ 0`.
pub fn lg(v: f64) -> f64 {
    if v > 0.0 { v.log10() } else { f64::NAN }
}

/// A range that plotters can draw: finite and of positive length, a range of rounding
/// noise (relative width under 10⁻⁹) widened about its centre so that it reads flat.
pub fn widen(r: (f64, f64), log: bool) -> (f64, f64) {
    if !(r.0.is_finite() && r.1.is_finite()) {
        return if log { (0.1, 10.0) } else { (0.0, 1.0) };
    }
    if r.1 - r.0 > 1e-9 * r.0.abs().max(r.1.abs()) && r.1 > r.0 {
        return r;
    }
    let m = (r.0 + r.1) / 2.0;
    match (log, m.abs() > 0.0) {
        (true, _) => (m / 2.0, m * 2.0),
        (false, true) => (m - 0.05 * m.abs(), m + 0.05 * m.abs()),
        (false, false) => (-1.0, 1.0),
    }
}

/// The frame of data ranges `x`, `y` whose corners (x₀, y₁), (x₁, y₀) are at pixels
/// `a`, `b`.
pub fn frame_of(x: (f64, f64), y: (f64, f64), a: (i32, i32), b: (i32, i32)) -> Frame {
    Frame {
        x,
        y,
        px: (a.0 as f64, b.0 as f64),
        py: (a.1 as f64, b.1 as f64),
    }
}
