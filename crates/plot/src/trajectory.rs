//! Trajectory plots in the style of the paper: swimmers' paths, bodies drawn as
//! arrows (sink → source) whose colour darkens with time (paper Fig. 8a), equal axis
//! scales; non-planar motion projected on three orthogonal planes (paper Fig. 15).

use cohesion_studies::simulate::{EventKind, SimOutput};
use plotters::coord::Shift;
use plotters::prelude::*;

use crate::chart::{equal_aspect, svg};
use crate::error::{Result, draw as err};

/// Distinct, colour-blind-safe base colours for the swimmers (Okabe–Ito).
pub const PALETTE: [RGBColor; 7] = [
    RGBColor(0, 114, 178),
    RGBColor(213, 94, 0),
    RGBColor(0, 158, 115),
    RGBColor(204, 121, 167),
    RGBColor(230, 159, 0),
    RGBColor(86, 180, 233),
    RGBColor(120, 120, 120),
];

/// Base colour of the swimmer at position `i` (0-based) of a state.
pub fn swimmer_colour(i: usize) -> RGBColor {
    PALETTE[i % PALETTE.len()]
}

/// `c` lightened towards white: `tau = 0` is light, `tau = 1` the full colour.
fn shade(c: RGBColor, tau: f64) -> RGBColor {
    let w = 0.2 + 0.8 * tau.clamp(0.0, 1.0);
    let mix = |v: u8| (255.0 - (255.0 - v as f64) * w).round() as u8;
    RGBColor(mix(c.0), mix(c.1), mix(c.2))
}

/// A projection of the motion on one coordinate plane.
struct View<'a> {
    out: &'a SimOutput,
    axes: (usize, usize),
    labels: (&'static str, &'static str),
}

impl View<'_> {
    /// Coordinate `c` of swimmer `i` at sample `k`.
    fn coord(&self, k: usize, i: usize, c: usize) -> f64 {
        self.out.traj.state(k)[2 * self.out.initial.dim * i + c]
    }

    fn draw(&self, area: &DrawingArea<SVGBackend<'_>, Shift>, caption: &str) -> Result<()> {
        let (out, (a, b)) = (self.out, self.axes);
        let (d, n, len) = (out.initial.dim, out.initial.count, out.traj.len());
        let coord = |k: usize, i: usize, c: usize| self.coord(k, i, c);
        let (mut xr, mut yr) = (
            (f64::INFINITY, f64::NEG_INFINITY),
            (f64::INFINITY, f64::NEG_INFINITY),
        );
        for k in 0..len {
            for i in 0..n {
                xr = (xr.0.min(coord(k, i, a)), xr.1.max(coord(k, i, a)));
                yr = (yr.0.min(coord(k, i, b)), yr.1.max(coord(k, i, b)));
            }
        }
        let (pw, ph) = area.dim_in_pixel();
        let (label_x, label_y, margin) = (45u32, 60u32, 15u32);
        let (xr, yr) = equal_aspect(
            xr,
            yr,
            0.8,
            (pw - label_y - 2 * margin) as f64,
            (ph - label_x - 2 * margin - 30) as f64,
        );
        let mut chart = ChartBuilder::on(area)
            .caption(caption, ("sans-serif", 16))
            .margin(margin)
            .x_label_area_size(label_x)
            .y_label_area_size(label_y)
            .build_cartesian_2d(xr.0..xr.1, yr.0..yr.1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .x_desc(self.labels.0)
            .y_desc(self.labels.1)
            .light_line_style(RGBColor(235, 235, 235))
            .label_style(("sans-serif", 13))
            .axis_desc_style(("sans-serif", 15))
            .draw()
            .map_err(err)?;
        for i in 0..n {
            let c = swimmer_colour(i);
            chart
                .draw_series(LineSeries::new(
                    (0..len).map(|k| (coord(k, i, a), coord(k, i, b))),
                    c.stroke_width(1),
                ))
                .map_err(err)?
                .label(format!("swimmer {}", i + 1))
                .legend(move |(x, y)| {
                    PathElement::new(vec![(x, y), (x + 18, y)], c.stroke_width(2))
                });
        }
        // Bodies as arrows at evenly spaced samples, darker later.
        let arrows = 14.min(len);
        for m in 0..arrows {
            let k = if arrows > 1 {
                m * (len - 1) / (arrows - 1)
            } else {
                0
            };
            let tau = if len > 1 {
                k as f64 / (len - 1) as f64
            } else {
                1.0
            };
            for i in 0..n {
                let (cx, cy) = (coord(k, i, a), coord(k, i, b));
                let (nx, ny) = (coord(k, i, d + a), coord(k, i, d + b));
                let style = shade(swimmer_colour(i), tau);
                chart
                    .draw_series(arrow(
                        (cx - 0.5 * nx, cy - 0.5 * ny),
                        (cx + 0.5 * nx, cy + 0.5 * ny),
                        style,
                    ))
                    .map_err(err)?;
            }
        }
        if let Some((p, t)) = self.contact_point() {
            chart
                .draw_series(std::iter::once(Cross::new(p, 6, BLACK.stroke_width(2))))
                .map_err(err)?
                .label(format!("collision, t = {t:.3}"))
                .legend(|(x, y)| Cross::new((x + 9, y), 5, BLACK.stroke_width(2)));
        }
        chart
            .configure_series_labels()
            .background_style(WHITE.mix(0.85))
            .border_style(RGBColor(180, 180, 180))
            .label_font(("sans-serif", 13))
            .position(SeriesLabelPosition::UpperLeft)
            .draw()
            .map_err(err)?;
        Ok(())
    }

    /// A collision's contact point in this view (the midpoint of the closest charges
    /// of the two swimmers at the last sample) and its time.
    fn contact_point(&self) -> Option<((f64, f64), f64)> {
        let e = self
            .out
            .events
            .iter()
            .find(|e| e.kind == EventKind::Collision)?;
        // Events number the swimmers from 1.
        let [i, j] = e.swimmers.map(|[i, j]| [i - 1, j - 1])?;
        let (d, (a, b)) = (self.out.initial.dim, self.axes);
        let k = self.out.traj.len() - 1;
        let charges = |s: usize| {
            let (cx, cy) = (self.coord(k, s, a), self.coord(k, s, b));
            let (nx, ny) = (self.coord(k, s, d + a), self.coord(k, s, d + b));
            [
                (cx + 0.5 * nx, cy + 0.5 * ny),
                (cx - 0.5 * nx, cy - 0.5 * ny),
            ]
        };
        let mut best = ((0.0, 0.0), f64::INFINITY);
        for p in charges(i) {
            for q in charges(j) {
                let dist = (p.0 - q.0).hypot(p.1 - q.1);
                if dist < best.1 {
                    best = (((p.0 + q.0) / 2.0, (p.1 + q.1) / 2.0), dist);
                }
            }
        }
        Some((best.0, e.t))
    }
}

/// An arrow from `tail` to `head` in data coordinates: a shaft and a filled head.
fn arrow<DB: DrawingBackend>(
    tail: (f64, f64),
    head: (f64, f64),
    c: RGBColor,
) -> Vec<DynElement<'static, DB, (f64, f64)>> {
    let (dx, dy) = (head.0 - tail.0, head.1 - tail.1);
    let len = (dx * dx + dy * dy).sqrt().max(1e-12);
    let (ux, uy) = (dx / len, dy / len);
    let (hl, hw) = (0.28 * len.min(1.0), 0.12 * len.min(1.0));
    let base = (head.0 - hl * ux, head.1 - hl * uy);
    vec![
        PathElement::new(vec![tail, base], c.stroke_width(2)).into_dyn(),
        Polygon::new(
            vec![
                head,
                (base.0 - hw * uy, base.1 + hw * ux),
                (base.0 + hw * uy, base.1 - hw * ux),
            ],
            c.filled(),
        )
        .into_dyn(),
    ]
}

/// Plots a simulated trajectory: one panel for planar motion, three projections for
/// motion in space. Returns the SVG document.
pub fn trajectory(out: &SimOutput) -> Result<String> {
    let title = format!(
        "{} — {} at t = {:.3}",
        out.initial.label,
        out.outcome(),
        out.traj.t_final()
    );
    if out.initial.dim == 2 {
        svg((760, 700), |root| {
            View {
                out,
                axes: (0, 1),
                labels: ("x / ℓ", "y / ℓ"),
            }
            .draw(root, &title)
        })
    } else {
        svg((1500, 560), |root| {
            let (top, body) = root.split_vertically(40);
            top.titled(&title, ("sans-serif", 18)).map_err(err)?;
            let views = [
                ((0, 1), ("x / ℓ", "y / ℓ"), "x–y plane"),
                ((0, 2), ("x / ℓ", "z / ℓ"), "x–z plane"),
                ((1, 2), ("y / ℓ", "z / ℓ"), "y–z plane"),
            ];
            for (area, (axes, labels, name)) in body.split_evenly((1, 3)).iter().zip(views) {
                View { out, axes, labels }.draw(area, name)?;
            }
            Ok(())
        })
    }
}
