//! The unstable manifolds of an equilibrium of the locus over the locus, and the
//! state space of Fig. 11b (orbits, locus, connection), in projections of
//! (Δx, Δy, Δθ).

use cohesion_model::ModelKind;
use cohesion_studies::pair::{Boundary, Connection, ConnectionOutcome, StateSpace};
use plotters::style::RGBColor;

use crate::chart::{Axes, Panel, Series, Stroke, panels};
use crate::error::Result;

const RED: RGBColor = RGBColor(213, 60, 60);
const BLUE: RGBColor = RGBColor(0, 114, 178);
const BLACK: RGBColor = RGBColor(0, 0, 0);

fn curve(name: &str, points: Vec<(f64, f64)>, colour: RGBColor, dashed: bool) -> Series {
    Series {
        name: name.into(),
        points,
        colour,
        stroke: Stroke::dashed_if(dashed),
    }
}

/// The branches of the unstable manifold on (Δx, Δy) over the locus `b` (drawn for
/// |Δx| < 8) and on (Δx, Δθ).
pub fn connections(model: ModelKind, branches: &[Connection], b: &Boundary) -> Result<String> {
    let mut xy = Vec::new();
    let mut xt = Vec::new();
    for (i, c) in branches.iter().enumerate() {
        let colour = if i == 0 { RGBColor(213, 94, 0) } else { BLUE };
        let name = format!(
            "unstable branch {} → {}",
            if c.side > 0.0 { "+" } else { "−" },
            c.outcome
        );
        xy.push(curve(
            &name,
            c.path.iter().map(|q| (q[0], q[1])).collect(),
            colour,
            false,
        ));
        xt.push(curve(
            &name,
            c.path.iter().map(|q| (q[0], q[2])).collect(),
            colour,
            false,
        ));
    }
    for br in &b.branches {
        let name = if br.name == "I" {
            "locus of relative equilibria"
        } else {
            ""
        };
        let pts = br
            .points
            .iter()
            .map(|p| (p.dx, p.dy))
            .filter(|p| p.0.abs() < 8.0)
            .collect();
        xy.push(curve(name, pts, BLACK, true));
    }
    panels(
        &format!(
            "{}: unstable manifolds of a relative equilibrium of the locus",
            crate::model_name(model)
        ),
        &[
            Panel {
                title: "projection on (Δx, Δy)".into(),
                labels: ("Δx / ℓ".into(), "Δy / ℓ".into()),
                series: xy,
                glyphs: Vec::new(),
                ramp: None,
                axes: Axes::Linear(true),
            },
            Panel {
                title: "projection on (Δx, Δθ)".into(),
                labels: ("Δx / ℓ".into(), "Δθ / rad".into()),
                series: xt,
                glyphs: Vec::new(),
                ramp: None,
                axes: Axes::Linear(false),
            },
        ],
        (1300, 580),
    )
}

/// The oblique projection (Δx + 0.45 Δθ, Δy + 0.3 Δθ).
fn oblique(q: &[f64; 3]) -> (f64, f64) {
    (q[0] + 0.45 * q[2], q[1] + 0.3 * q[2])
}

fn on_xt(q: &[f64; 3]) -> (f64, f64) {
    (q[0], q[2])
}

/// The paper's Fig. 11b: the orbits, the locus and the connection, in an oblique
/// projection and on the (Δx, Δθ) plane.
pub fn state_space(s: &StateSpace) -> Result<String> {
    let mut ob = Vec::new();
    let mut xt = Vec::new();
    let mut add = |name: &str, pts: &[[f64; 3]], colour: RGBColor, dashed: bool| {
        ob.push(curve(
            name,
            pts.iter().map(oblique).collect(),
            colour,
            dashed,
        ));
        xt.push(curve(name, pts.iter().map(on_xt).collect(), colour, dashed));
    };
    for (k, o) in s.orbits.iter().enumerate() {
        let name = if k == 0 {
            "relative periodic orbits"
        } else {
            ""
        };
        add(name, &o.points, RED, false);
    }
    for l in &s.locus {
        let name = if l.branch == "I" {
            "relative equilibria (Δθ = 0 locus)"
        } else {
            ""
        };
        add(name, &l.points, BLACK, true);
    }
    if let Some(c) = s
        .connection
        .as_ref()
        .filter(|c| c.outcome == ConnectionOutcome::Connection)
    {
        add("heteroclinic connection", &c.path, BLUE, false);
        let ends: Vec<[f64; 3]> = std::iter::once(c.from).chain(c.to).collect();
        let mark = |name: &str, points| Series {
            name: name.into(),
            points,
            colour: RED,
            stroke: Stroke::Markers,
        };
        ob.push(mark(
            "connected equilibria",
            ends.iter().map(oblique).collect(),
        ));
        xt.push(mark("", ends.iter().map(on_xt).collect()));
    }
    panels(
        &format!(
            "{}: state space of the pair (paper Fig. 11b)",
            crate::model_name(s.model)
        ),
        &[
            Panel {
                title: "oblique projection (Δx + 0.45 Δθ, Δy + 0.3 Δθ)".into(),
                labels: ("Δx + 0.45 Δθ".into(), "Δy + 0.3 Δθ".into()),
                series: ob,
                glyphs: Vec::new(),
                ramp: None,
                axes: Axes::Linear(true),
            },
            Panel {
                title: "projection on (Δx, Δθ)".into(),
                labels: ("Δx / ℓ".into(), "Δθ / rad".into()),
                series: xt,
                glyphs: Vec::new(),
                ramp: None,
                axes: Axes::Linear(false),
            },
        ],
        (1400, 620),
    )
}
