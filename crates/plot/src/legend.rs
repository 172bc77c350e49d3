//! Legends drawn beside the data (never over it): class swatches, curves, and a
//! colour ramp for a continuous colouring (a colourbar).

use plotters::style::RGBColor;

use crate::svgtext::{hex, text};

/// One entry of a legend.
#[derive(Clone, Debug)]
pub enum Entry {
    /// A filled square (a class).
    Swatch(RGBColor, String),
    /// A line (a curve).
    Line(RGBColor, String),
    /// A colourbar: a linear ramp `from` → `to` under its label, with the end values.
    Ramp {
        /// The colour of the low end.
        from: RGBColor,
        /// The colour of the high end.
        to: RGBColor,
        /// What the colour measures.
        label: String,
        /// The values at the two ends.
        ends: (String, String),
    },
}

impl Entry {
    fn chars(&self) -> usize {
        match self {
            Entry::Swatch(_, l) | Entry::Line(_, l) => l.chars().count(),
            Entry::Ramp { label, .. } => label.chars().count().max(20),
        }
    }

    fn height(&self) -> f64 {
        if matches!(self, Entry::Ramp { .. }) {
            46.0
        } else {
            20.0
        }
    }
}

/// A legend at pixel `(x, y)` (top left): its SVG (a box marked
/// `class="legend-box"`, then the entries) and its size.
pub fn legend(entries: &[Entry], x: f64, y: f64) -> (String, (f64, f64)) {
    let w = 44.0 + 7.2 * entries.iter().map(Entry::chars).max().unwrap_or(0) as f64;
    let h = 10.0 + entries.iter().map(Entry::height).sum::<f64>();
    let mut s = format!(
        r##"<g class="legend"><rect class="legend-box" x="{x:.2}" y="{y:.2}" width="{w:.2}" height="{h:.2}" fill="#FFFFFF" stroke="#B4B4B4"/>"##
    ) + "\n";
    let mut top = y + 5.0;
    for (k, e) in entries.iter().enumerate() {
        let cy = top + 10.0;
        let label = match e {
            Entry::Swatch(c, l) => {
                s += &format!(
                    r##"<rect x="{:.2}" y="{:.2}" width="14" height="14" fill="{}" stroke="#505050" stroke-width="0.5"/>"##,
                    x + 8.0,
                    cy - 7.0,
                    hex(*c)
                );
                l
            }
            Entry::Line(c, l) => {
                s += &format!(
                    r#"<line x1="{:.2}" y1="{cy:.2}" x2="{:.2}" y2="{cy:.2}" stroke="{}" stroke-width="2"/>"#,
                    x + 6.0,
                    x + 24.0,
                    hex(*c)
                );
                l
            }
            Entry::Ramp {
                from,
                to,
                label,
                ends,
            } => {
                let (bx, bw) = (x + 8.0, w - 16.0);
                s += &format!(
                    r##"<defs><linearGradient id="ramp{k}"><stop offset="0" stop-color="{}"/><stop offset="1" stop-color="{}"/></linearGradient></defs><rect class="colourbar" x="{bx:.2}" y="{:.2}" width="{bw:.2}" height="12" fill="url(#ramp{k})" stroke="#505050" stroke-width="0.5"/>"##,
                    hex(*from),
                    hex(*to),
                    cy + 6.0
                );
                s += &text(bx, cy + 32.0, 12, "start", &ends.0);
                s += &text(bx + bw, cy + 32.0, 12, "end", &ends.1);
                s += &text(bx, cy, 13, "start", label);
                top += e.height();
                continue;
            }
        };
        s += &text(x + 30.0, cy + 4.5, 13, "start", label);
        top += e.height();
    }
    (s + "</g>\n", (w, h))
}
