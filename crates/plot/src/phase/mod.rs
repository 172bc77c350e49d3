//! Phase diagrams: small multiples of the planar diagram, one per Δθ (paper Figs. 9,
//! 13, 16, 17), with the Δθ = 0 locus of relative equilibria; the cohesive volume
//! projected on (Δx, Δy) (Fig. 11a); and a slice of the non-planar phase space
//! (§III.D).
//!
//! Every diagram is a map: one cell per grid point, as an embedded PNG when the
//! points lie on a regular grid (rectangles per cell on a non-uniform grid, discs for
//! scattered points: [`crate::raster`]), the curves on top as vectors clipped to the
//! frame, the legend beside the panels, equal units on the (Δx, Δy) axes. Points are
//! given with their class (`None` for a failed point, drawn in the error style).

mod cells;
mod map;
mod slice;

pub use map::{MapFigure, MapPanel, draw_maps, tick};

use map::{class_entries, rgb};
pub use slice::plot_nonplanar_slice;

use cohesion_model::ModelKind;
use cohesion_studies::MotionClass;
use cohesion_studies::sweep::Axis;
use plotters::style::{BLACK, RGBColor};

use crate::classes::{present, style_of};
use crate::error::{PlotError, Result};
use crate::legend::Entry;

/// A classified planar point [Δx, Δy, Δθ].
pub type PlanarPoint = ([f64; 3], Option<MotionClass>);

/// The extent of the locus drawn over a phase diagram of these points: the largest
/// separation to continue it to, if the diagram has a Δθ = 0 slice.
pub fn locus_extent(points: &[PlanarPoint]) -> Option<f64> {
    points.iter().any(|p| p.0[2] == 0.0).then(|| {
        let y = points.iter().fold(0.0f64, |m, p| m.max(p.0[1].abs()));
        let x = points.iter().fold(0.0f64, |m, p| m.max(p.0[0].abs()));
        (x.max(y) + 1.0).max(2.0)
    })
}

/// An angle for a title: a simple multiple of π ("0", "π/4", "−5π/12") when it is
/// one, otherwise in radians to 3 decimals ("0.785 rad").
pub fn angle_label(theta: f64) -> String {
    let pi = std::f64::consts::PI;
    for d in [1i64, 2, 3, 4, 6, 8, 12, 16, 24, 36] {
        let k = (theta / pi * d as f64).round();
        if (k * pi / d as f64 - theta).abs() <= 1e-9 * theta.abs().max(1.0)
            && k.abs() <= 8.0 * d as f64
        {
            let k = k as i64;
            let sign = if k < 0 { "−" } else { "" };
            let num = match k.abs() {
                0 => return "0".into(),
                1 => "π".to_string(),
                m => format!("{m}π"),
            };
            return if d == 1 {
                format!("{sign}{num}")
            } else {
                format!("{sign}{num}/{d}")
            };
        }
    }
    format!("{:.3} rad", theta).replace('-', "−")
}

/// Small multiples of phase diagrams, one per Δθ, one colour per class; the branches
/// of the Δθ = 0 locus of relative equilibria (`locus`, as (Δx, Δy) curves) drawn
/// over the Δθ = 0 diagram.
pub fn plot_phase(
    model: ModelKind,
    points: &[PlanarPoint],
    locus: &[Vec<(f64, f64)>],
) -> Result<String> {
    if points.is_empty() {
        return Err(PlotError::NoData("a phase diagram without points".into()));
    }
    let mut slices: Vec<f64> = points.iter().map(|r| r.0[2]).collect();
    slices.sort_by(f64::total_cmp);
    slices.dedup();
    let panels: Vec<MapPanel> = slices
        .iter()
        .map(|&theta| MapPanel {
            title: format!("Δθ = {}", angle_label(theta)),
            points: points
                .iter()
                .filter(|p| p.0[2] == theta)
                .map(|p| (p.0[0], p.0[1], rgb(style_of(p.1).0)))
                .collect(),
            curves: if theta == 0.0 {
                locus.to_vec()
            } else {
                Vec::new()
            },
        })
        .collect();
    let mut legend = class_entries(&present(points.iter().map(|p| &p.1)));
    if slices.contains(&0.0) && locus.iter().any(|b| b.len() > 1) {
        legend.push(Entry::Line(
            BLACK,
            "relative equilibria (Δθ = 0 locus)".into(),
        ));
    }
    let plural = if slices.len() > 1 {
        "s, one per Δθ"
    } else {
        ""
    };
    draw_maps(&MapFigure {
        title: format!(
            "Swimmer pair, {}: phase diagram{plural}",
            crate::model_name(model)
        ),
        labels: ("Δx / ℓ".into(), "Δy / ℓ".into()),
        equal: true,
        panels,
        legend,
    })
}

/// The cohesive volume projected on (Δx, Δy): the fraction of the Δθ grid that is
/// cohesive at each point of the `dx` × `dy` grid, as shaded cells (white 0, dark
/// blue 1, with a colourbar beside). The cells are
/// inferred from the points; `dx` and `dy` (the sweep's axes) are not needed.
pub fn plot_volume(
    model: ModelKind,
    dx: &Axis,
    dy: &Axis,
    points: &[PlanarPoint],
) -> Result<String> {
    let _ = (dx, dy);
    let mut frac: std::collections::BTreeMap<(u64, u64), (usize, usize)> = Default::default();
    for (q, class) in points {
        let e = frac
            .entry((q[0].to_bits(), q[1].to_bits()))
            .or_insert((0, 0));
        e.1 += 1;
        if class.is_some_and(MotionClass::is_cohesive) {
            e.0 += 1;
        }
    }
    if frac.is_empty() {
        return Err(PlotError::NoData("a cohesive volume without points".into()));
    }
    let shade = |f: f64| {
        let s = |v: u8| (255.0 - (255.0 - v as f64) * f).round() as u8;
        RGBColor(s(0), s(80), s(160))
    };
    let cells = frac
        .iter()
        .map(|(&(bx, by), &(c, t))| {
            (
                f64::from_bits(bx),
                f64::from_bits(by),
                rgb(shade(c as f64 / t as f64)),
            )
        })
        .collect();
    let legend = vec![Entry::Ramp {
        from: shade(0.0),
        to: shade(1.0),
        label: "cohesive fraction of the Δθ grid".into(),
        ends: ("0".into(), "1".into()),
    }];
    draw_maps(&MapFigure {
        title: format!(
            "Swimmer pair, {}: cohesive volume (fraction of Δθ cohesive at each Δx, Δy)",
            crate::model_name(model)
        ),
        labels: ("Δx / ℓ".into(), "Δy / ℓ".into()),
        equal: true,
        panels: vec![MapPanel {
            title: "projection on (Δx, Δy)".into(),
            points: cells,
            curves: Vec::new(),
        }],
        legend,
    })
}
