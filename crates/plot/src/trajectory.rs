//! Trajectory plots in the style of the paper: swimmers' paths, bodies drawn as
//! arrows (sink → source) whose colour darkens with time (paper Fig. 8a), equal axis
//! scales; non-planar motion projected on three orthogonal planes (paper Fig. 15).

use cohesion_studies::simulate::{EventKind, Outcome, SimOutput};
use plotters::style::{BLACK, RGBColor};

use crate::chart::{Axes, Panel, Series, Stroke, panels};
use crate::error::Result;
use crate::glyphs::Glyph;
use crate::ticks;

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

/// The grey of the legend entry that explains the bodies.
const BODY_KEY: RGBColor = RGBColor(110, 110, 110);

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

    /// The panel: each swimmer's path, its body as an arrow (sink → source) at 14
    /// evenly spaced samples, paler earlier, and the contact point of a collision.
    fn panel(&self, title: &str) -> Panel {
        let (out, (a, b)) = (self.out, self.axes);
        let (d, n, len) = (out.initial.dim, out.initial.count, out.traj.len());
        let mut series: Vec<Series> = (0..n)
            .map(|i| Series {
                name: format!("swimmer {}", i + 1),
                points: (0..len)
                    .map(|k| (self.coord(k, i, a), self.coord(k, i, b)))
                    .collect(),
                colour: swimmer_colour(i),
                stroke: Stroke::Thin,
            })
            .collect();
        series.push(Series {
            name: "bodies, sink → source (paler = earlier)".into(),
            points: Vec::new(),
            colour: BODY_KEY,
            stroke: Stroke::Solid,
        });
        let arrows = 14.min(len);
        let mut glyphs = Vec::new();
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
                let (cx, cy) = (self.coord(k, i, a), self.coord(k, i, b));
                let (nx, ny) = (self.coord(k, i, d + a), self.coord(k, i, d + b));
                glyphs.push(Glyph::Arrow {
                    tail: (cx - 0.5 * nx, cy - 0.5 * ny),
                    head: (cx + 0.5 * nx, cy + 0.5 * ny),
                    colour: shade(swimmer_colour(i), tau),
                });
            }
        }
        if let Some((p, t)) = self.contact_point() {
            series.push(Series {
                name: format!("collision at t = {} ℓ/U", ticks::number(t, 4)),
                points: vec![p],
                colour: BLACK,
                stroke: Stroke::Cross,
            });
        }
        Panel {
            title: title.into(),
            labels: (self.labels.0.into(), self.labels.1.into()),
            series,
            glyphs,
            ramp: None,
            axes: Axes::Linear(true),
        }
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

/// Plots a simulated trajectory: one panel for planar motion, three projections for
/// motion in space. Returns the SVG document.
pub fn trajectory(out: &SimOutput) -> Result<String> {
    // The configuration's label starts with the model's token ("3d: Δx = …").
    let model = out.initial.model;
    let label = &out.initial.label;
    let what = label.strip_prefix(&format!("{model}: ")).unwrap_or(label);
    let title = format!(
        "{}, {what}: {}",
        crate::model_name(model),
        ending(out.outcome(), out.traj.t_final())
    );
    let view = |axes, labels| View { out, axes, labels };
    if out.initial.dim == 2 {
        let p = view((0, 1), ("x / ℓ", "y / ℓ")).panel("");
        panels(&title, &[p], (760, 740))
    } else {
        let ps = [
            view((0, 1), ("x / ℓ", "y / ℓ")).panel("x–y plane"),
            view((0, 2), ("x / ℓ", "z / ℓ")).panel("x–z plane"),
            view((1, 2), ("y / ℓ", "z / ℓ")).panel("y–z plane"),
        ];
        panels(&title, &ps, (1500, 600))
    }
}

/// How a run ended, in words, with its time.
fn ending(outcome: Outcome, t: f64) -> String {
    let t = ticks::number(t, 4);
    match outcome {
        Outcome::EndTime => format!("no collision or divergence to t = {t} ℓ/U"),
        Outcome::Collision => format!("collision at t = {t} ℓ/U"),
        Outcome::Divergence => format!("divergence at t = {t} ℓ/U"),
    }
}
