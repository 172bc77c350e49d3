//! A slice of the non-planar phase space (paper §III.D): two of Δx, Δy, Δα, Δβ on
//! the axes, the others fixed.

use cohesion_studies::MotionClass;
use cohesion_studies::classify::PaperParameters;
use cohesion_studies::sweep::NonPlanarSlice;

use crate::chart::{Axes, Panel, Series, panels};
use crate::classes::present;
use crate::classes::style_of;
use crate::error::{PlotError, Result};

/// A slice of the non-planar phase space: the two varied parameters of `slice` as
/// axes, one colour per class; the fixed ones in the title.
pub fn plot_nonplanar_slice(
    slice: &NonPlanarSlice,
    points: &[(PaperParameters, Option<MotionClass>)],
) -> Result<String> {
    let uv = slice
        .varied()
        .map_err(|e| PlotError::NoData(e.to_string()))?;
    let coordinate = |p: &PaperParameters, k: usize| [p.dx, p.dy, p.dalpha_deg, p.dbeta_deg][k];
    let series: Vec<Series> = present(points.iter().map(|p| &p.1))
        .into_iter()
        .map(|class| {
            let (colour, name) = style_of(class);
            Series {
                name: name.into(),
                points: points
                    .iter()
                    .filter(|r| r.1 == class)
                    .map(|r| (coordinate(&r.0, uv[0]), coordinate(&r.0, uv[1])))
                    .collect(),
                colour,
                dashed: false,
                markers: true,
            }
        })
        .collect();
    let names = ["dx", "dy", "dalpha", "dbeta"];
    let label = |k: usize| ["Δx / ℓ", "Δy / ℓ", "Δα / °", "Δβ / °"][k].to_string();
    let params = slice.parameters();
    let fixed: Vec<String> = (0..4)
        .filter(|k| !uv.contains(k))
        .map(|k| format!("{} = {}", names[k], params[k].first()))
        .collect();
    panels(
        &format!(
            "3d model, non-planar pairs (paper §III.D convention): {}",
            fixed.join(", ")
        ),
        &[Panel {
            title: format!("{} × {}", names[uv[0]], names[uv[1]]),
            labels: (label(uv[0]), label(uv[1])),
            series,
            axes: Axes::Linear(false),
        }],
        (900, 800),
    )
}
