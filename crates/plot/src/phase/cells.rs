//! The cells of a map in SVG: one embedded PNG for a regular grid, rectangles (runs
//! of equal cells merged) for a non-uniform one, discs for scattered points.

use plotters::style::RGBColor;

use crate::error::Result;
use crate::raster::{Layout, Map, Rgb, base64};
use crate::svgtext::{Frame, hex};

/// The PNG pixels per cell: about one per screen pixel, at most 16.
fn scale(frame: &Frame, nx: usize, ny: usize) -> usize {
    let k = ((frame.px.1 - frame.px.0) / nx as f64).min((frame.py.1 - frame.py.0) / ny as f64);
    (k.floor() as usize).clamp(1, 16)
}

/// The SVG of the cells of `m` in `frame`, drawn as its layout says.
pub(super) fn cells(m: &Map, points: &[(f64, f64, Rgb)], frame: &Frame) -> Result<String> {
    let (nx, ny) = (m.x.values.len(), m.y.values.len());
    Ok(match m.layout {
        Layout::Raster => {
            format!(
                r#"<image class="raster" {} preserveAspectRatio="none" image-rendering="optimizeSpeed" style="image-rendering:optimizeSpeed;image-rendering:crisp-edges;image-rendering:pixelated" href="data:image/png;base64,{}"/>"#,
                frame.rect_attrs((m.x.edges[0], m.x.edges[nx]), (m.y.edges[0], m.y.edges[ny])),
                base64(&m.png(scale(frame, nx, ny))?)
            ) + "\n"
        }
        Layout::Cells => {
            let mut s = String::new();
            for j in 0..ny {
                let row = &m.cells[j * nx..(j + 1) * nx];
                let mut i = 0;
                while i < nx {
                    let k = (i..nx).find(|&k| row[k] != row[i]).unwrap_or(nx);
                    if let Some(c) = row[i] {
                        s += &format!(
                            r#"<rect {} fill="{}"/>"#,
                            frame.rect_attrs(
                                (m.x.edges[i], m.x.edges[k]),
                                (m.y.edges[j], m.y.edges[j + 1])
                            ),
                            hex(RGBColor(c[0], c[1], c[2]))
                        );
                    }
                    i = k;
                }
            }
            s + "\n"
        }
        Layout::Markers => {
            let mut s = String::new();
            for &(x, y, c) in points.iter().filter(|p| p.0.is_finite() && p.1.is_finite()) {
                let p = frame.pixel((x, y));
                s += &format!(
                    r#"<circle cx="{:.2}" cy="{:.2}" r="2.5" fill="{}"/>"#,
                    p.0,
                    p.1,
                    hex(RGBColor(c[0], c[1], c[2]))
                );
            }
            s + "\n"
        }
    })
}
