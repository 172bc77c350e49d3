//! A slice of the non-planar phase space (paper §III.D): two of Δx, Δy, Δα, Δβ on
//! the axes, the others fixed; drawn as a map of classes like the planar diagrams
//! (equal units when both axes are lengths).

use cohesion_studies::MotionClass;
use cohesion_studies::classify::PaperParameters;
use cohesion_studies::sweep::NonPlanarSlice;

use super::map::{MapFigure, MapPanel, class_entries, draw_maps, rgb, tick};
use crate::classes::{present, style_of};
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
    if points.is_empty() {
        return Err(PlotError::NoData(
            "a non-planar slice without points".into(),
        ));
    }
    let coordinate = |p: &PaperParameters, k: usize| [p.dx, p.dy, p.dalpha_deg, p.dbeta_deg][k];
    let symbols = ["Δx", "Δy", "Δα", "Δβ"];
    let units = [" ℓ", " ℓ", "°", "°"];
    let label = |k: usize| ["Δx / ℓ", "Δy / ℓ", "Δα / °", "Δβ / °"][k].to_string();
    let params = slice.parameters();
    let mut fixed = vec![format!("Δz = {} ℓ", tick(slice.dz))];
    fixed.extend(
        (0..4)
            .filter(|k| !uv.contains(k))
            .map(|k| format!("{} = {}{}", symbols[k], tick(params[k].first()), units[k])),
    );
    let panel = MapPanel {
        title: format!("{} × {}", symbols[uv[0]], symbols[uv[1]]),
        points: points
            .iter()
            .map(|(p, c)| {
                (
                    coordinate(p, uv[0]),
                    coordinate(p, uv[1]),
                    rgb(style_of(*c).0),
                )
            })
            .collect(),
        curves: Vec::new(),
    };
    draw_maps(&MapFigure {
        title: format!(
            "Non-planar swimmer pair, 3D model (paper §III.D convention): {}",
            fixed.join(", ")
        ),
        labels: (label(uv[0]), label(uv[1])),
        equal: uv[0] < 2 && uv[1] < 2,
        panels: vec![panel],
        legend: class_entries(&present(points.iter().map(|p| &p.1))),
    })
}
