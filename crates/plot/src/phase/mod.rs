//! Phase diagrams: small multiples of the planar diagram, one per Δθ (paper Figs. 9,
//! 13, 16, 17), with the Δθ = 0 locus of relative equilibria; the cohesive volume
//! projected on (Δx, Δy) (Fig. 11a); and a slice of the non-planar phase space
//! (§III.D).
//!
//! Points are given with their class (`None` for a failed point, drawn in the
//! error style).

mod slice;

pub use slice::plot_nonplanar_slice;

use cohesion_model::ModelKind;
use cohesion_studies::MotionClass;
use cohesion_studies::sweep::Axis;
use plotters::prelude::*;

use crate::chart::svg;
use crate::classes::{present, style_of};
use crate::error::{PlotError, Result, draw as err};

/// A classified planar point [Δx, Δy, Δθ].
pub type PlanarPoint = ([f64; 3], Option<MotionClass>);

/// The extent of the locus drawn over a phase diagram of these points: the largest
/// separation to continue it to, if the diagram has a Δθ = 0 slice.
pub fn locus_extent(points: &[PlanarPoint]) -> Option<f64> {
    points.iter().any(|p| p.0[2] == 0.0).then(|| {
        let y = points.iter().fold(0.0f64, |m, p| m.max(p.0[1].abs()));
        (y + 1.0).max(2.0)
    })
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
    let n = slices.len();
    let cols = n.min(4);
    let nrows = n.div_ceil(cols);
    let range = |k: usize| {
        points
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |r, p| {
                (r.0.min(p.0[k]), r.1.max(p.0[k]))
            })
    };
    let (xr, yr) = (range(0), range(1));
    let pad = 0.02 * (xr.1 - xr.0).max(yr.1 - yr.0).max(1e-9);
    let classes = present(points.iter().map(|p| &p.1));
    let size = (430 * cols as u32, 440 * nrows as u32 + 40);
    svg(size, |root| {
        let (top, body) = root.split_vertically(40);
        let title = format!(
            "{model} model: phase diagram{}",
            if n > 1 { "s" } else { "" }
        );
        top.titled(&title, ("sans-serif", 18)).map_err(err)?;
        for (k, area) in body.split_evenly((nrows, cols)).iter().enumerate().take(n) {
            let theta = slices[k];
            let mut chart = ChartBuilder::on(area)
                .caption(
                    format!("Δθ = {:.4} ({:.3}π)", theta, theta / std::f64::consts::PI),
                    ("sans-serif", 15),
                )
                .margin(10)
                .x_label_area_size(35)
                .y_label_area_size(45)
                .build_cartesian_2d((xr.0 - pad)..(xr.1 + pad), (yr.0 - pad)..(yr.1 + pad))
                .map_err(err)?;
            chart
                .configure_mesh()
                .disable_mesh()
                .x_desc("Δx / ℓ")
                .y_desc("Δy / ℓ")
                .label_style(("sans-serif", 12))
                .draw()
                .map_err(err)?;
            for &class in &classes {
                let (c, label) = style_of(class);
                let pts = points
                    .iter()
                    .filter(|r| r.0[2] == theta && r.1 == class)
                    .map(|r| (r.0[0], r.0[1]));
                let s = chart
                    .draw_series(pts.map(move |p| Circle::new(p, 2, c.filled())))
                    .map_err(err)?;
                if k == 0 {
                    s.label(label)
                        .legend(move |(x, y)| Circle::new((x + 6, y), 4, c.filled()));
                }
            }
            if theta == 0.0 {
                for (i, branch) in locus.iter().enumerate() {
                    let inside =
                        |p: &&(f64, f64)| p.0 >= xr.0 && p.0 <= xr.1 && p.1 >= yr.0 && p.1 <= yr.1;
                    let pts: Vec<(f64, f64)> = branch.iter().filter(inside).copied().collect();
                    let s = chart
                        .draw_series(LineSeries::new(pts, BLACK.stroke_width(2)))
                        .map_err(err)?;
                    if i == 0 && k == 0 {
                        s.label("relative equilibria (boundary)").legend(|(x, y)| {
                            PathElement::new(vec![(x, y), (x + 14, y)], BLACK.stroke_width(2))
                        });
                    }
                }
            }
            if k == 0 {
                chart
                    .configure_series_labels()
                    .background_style(WHITE.mix(0.85))
                    .border_style(RGBColor(180, 180, 180))
                    .label_font(("sans-serif", 12))
                    .position(SeriesLabelPosition::UpperRight)
                    .draw()
                    .map_err(err)?;
            }
        }
        Ok(())
    })
}

/// The cohesive volume projected on (Δx, Δy): the fraction of the Δθ grid that is
/// cohesive at each point of the `dx` × `dy` grid, as shaded cells.
pub fn plot_volume(
    model: ModelKind,
    dx: &Axis,
    dy: &Axis,
    points: &[PlanarPoint],
) -> Result<String> {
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
    let (hx, hy) = (dx.spacing().unwrap_or(1.0), dy.spacing().unwrap_or(1.0));
    let (x0, x1) = (dx.value(0) - hx / 2.0, dx.value(dx.count - 1) + hx / 2.0);
    let (y0, y1) = (dy.value(0) - hy / 2.0, dy.value(dy.count - 1) + hy / 2.0);
    svg((760, 700), |root| {
        let mut chart = ChartBuilder::on(root)
            .caption(
                format!("{model} model: cohesive volume, fraction of Δθ cohesive at each (Δx, Δy)"),
                ("sans-serif", 16),
            )
            .margin(15)
            .x_label_area_size(40)
            .y_label_area_size(50)
            .build_cartesian_2d(x0..x1, y0..y1)
            .map_err(err)?;
        chart
            .configure_mesh()
            .disable_mesh()
            .x_desc("Δx / ℓ")
            .y_desc("Δy / ℓ")
            .draw()
            .map_err(err)?;
        chart
            .draw_series(frac.iter().map(|(&(bx, by), &(c, t))| {
                let (x, y) = (f64::from_bits(bx), f64::from_bits(by));
                let f = c as f64 / t as f64;
                let shade = |v: u8| (255.0 - (255.0 - v as f64) * f).round() as u8;
                Rectangle::new(
                    [(x - hx / 2.0, y - hy / 2.0), (x + hx / 2.0, y + hy / 2.0)],
                    RGBColor(shade(0), shade(80), shade(160)).filled(),
                )
            }))
            .map_err(err)?;
        Ok(())
    })
}
