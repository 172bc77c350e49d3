//! The charts of the school studies: the group metrics against time, the final
//! positions coloured by cohesive subgroup, and the milling rings' rotation rate and
//! growth rates against their radius.

use cohesion_studies::school::MetricsRow;
use cohesion_studies::school::milling::{Milling, MillingTable};
use plotters::style::RGBColor;

use crate::Result;
use crate::chart::{Axes, Panel, Series, Stroke, panels};
use crate::trajectory::PALETTE;

/// A line of `rows` against time.
fn line(rows: &[MetricsRow], name: &str, f: fn(&MetricsRow) -> f64, c: RGBColor) -> Series {
    Series {
        name: name.into(),
        points: rows.iter().map(|r| (r.t, f(r))).collect(),
        colour: c,
        stroke: Stroke::Solid,
    }
}

/// The group metrics against time: the order parameters and the diverged fraction,
/// and the subgroups. Returns the SVG document.
pub fn metrics_chart(rows: &[MetricsRow]) -> Result<String> {
    panels(
        "group metrics against time",
        &[
            Panel {
                title: "order parameters and the diverged fraction".into(),
                labels: ("t / (ℓ/U)".into(), "".into()),
                series: vec![
                    line(
                        rows,
                        "polarisation",
                        |r| r.polarisation,
                        RGBColor(0, 114, 178),
                    ),
                    line(rows, "milling", |r| r.milling, RGBColor(0, 158, 115)),
                    line(
                        rows,
                        "diverged fraction",
                        |r| r.diverged_fraction,
                        RGBColor(213, 60, 60),
                    ),
                ],
                glyphs: Vec::new(),
                ramp: None,
                axes: Axes::Linear(false),
            },
            Panel {
                title: "subgroups".into(),
                labels: ("t / (ℓ/U)".into(), "count / size".into()),
                series: vec![
                    line(
                        rows,
                        "number of subgroups",
                        |r| r.subgroups as f64,
                        RGBColor(90, 90, 90),
                    ),
                    line(
                        rows,
                        "largest subgroup",
                        |r| r.largest as f64,
                        RGBColor(213, 94, 0),
                    ),
                    line(
                        rows,
                        "swimmers left",
                        |r| r.alive as f64,
                        RGBColor(0, 114, 178),
                    ),
                ],
                glyphs: Vec::new(),
                ramp: None,
                axes: Axes::Linear(false),
            },
        ],
        (1300, 520),
    )
}

/// The positions of the flat state `x` of `dim`-dimensional swimmers coloured by
/// subgroup (`subgroups[i]`: the subgroup of swimmer i, 0 = the largest; `sizes`:
/// the subgroup sizes, largest first), projected on x–y (and x–z in 3D). Returns the
/// SVG document.
pub fn snapshot_chart(
    x: &[f64],
    dim: usize,
    subgroups: &[usize],
    sizes: &[usize],
) -> Result<String> {
    let groups = sizes.len().min(PALETTE.len());
    let proj = |pa: usize, pb: usize| -> Vec<Series> {
        (0..groups)
            .map(|g| Series {
                name: if g + 1 == PALETTE.len() && sizes.len() > PALETTE.len() {
                    "other subgroups".into()
                } else {
                    format!("subgroup {}: {} swimmers", g + 1, sizes[g])
                },
                points: x
                    .chunks(2 * dim)
                    .enumerate()
                    .filter(|(i, _)| subgroups[*i].min(PALETTE.len() - 1) == g)
                    .map(|(_, c)| (c[pa], c[pb]))
                    .collect(),
                colour: PALETTE[g],
                stroke: Stroke::Markers,
            })
            .collect()
    };
    let mut ps = vec![Panel {
        title: "x–y".into(),
        labels: ("x / ℓ".into(), "y / ℓ".into()),
        series: proj(0, 1),
        glyphs: Vec::new(),
        ramp: None,
        axes: Axes::Linear(true),
    }];
    // A school in a plane z = const has nothing to show in x–z (z is read in 3D only).
    let z = x.chunks(2 * dim).map(|c| c[2]);
    let planar =
        dim != 3 || z.clone().fold(f64::INFINITY, f64::min) == z.fold(f64::NEG_INFINITY, f64::max);
    if !planar {
        ps.push(Panel {
            title: "x–z".into(),
            labels: ("x / ℓ".into(), "z / ℓ".into()),
            series: proj(0, 2),
            glyphs: Vec::new(),
            ramp: None,
            axes: Axes::Linear(true),
        });
    }
    panels(
        "final positions by cohesive subgroup",
        &ps,
        (if planar { 700 } else { 1300 }, 620),
    )
}

/// The title of the rotation-rate panel, with the ring sizes N that it shows.
fn ring_sizes(rows: &[Milling]) -> String {
    let n = rows.iter().map(|m| m.n);
    match (n.clone().min(), n.max()) {
        (Some(a), Some(b)) if a < b => format!("rotation rate of rings of N = {a} to {b} swimmers"),
        (Some(a), _) => format!("rotation rate of a ring of N = {a} swimmers"),
        _ => "rotation rate against the ring's radius".into(),
    }
}

/// The milling rings: the rotation rate against the radius and, with stability, the
/// largest growth rates by symmetry. Returns the SVG document.
pub fn milling_chart(table: &MillingTable) -> Result<String> {
    let rows = &table.rows;
    let series = |name: &str, f: &dyn Fn(&Milling) -> Option<f64>, c: RGBColor| Series {
        name: name.into(),
        points: rows
            .iter()
            .filter_map(|m| f(m).map(|v| (m.radius, v)))
            .collect(),
        colour: c,
        stroke: Stroke::Markers,
    };
    let mut ps = vec![Panel {
        title: ring_sizes(rows),
        labels: ("R / ℓ".into(), "Ω / (U/ℓ)".into()),
        series: vec![series("Ω", &|m| Some(m.omega), RGBColor(0, 114, 178))],
        glyphs: Vec::new(),
        ramp: None,
        axes: Axes::Linear(false),
    }];
    if table.stability {
        ps.push(Panel {
            title: "largest growth rate by symmetry".into(),
            labels: ("R / ℓ".into(), "max Re λ".into()),
            series: vec![
                series(
                    "ring-symmetric (m = 0)",
                    &|m| m.growth_symmetric,
                    RGBColor(0, 158, 115),
                ),
                series(
                    "symmetry-breaking (m ≠ 0)",
                    &|m| m.growth_asymmetric,
                    RGBColor(213, 60, 60),
                ),
            ],
            glyphs: Vec::new(),
            ramp: None,
            axes: Axes::Linear(false),
        });
    }
    panels(
        &format!("{}: hydrodynamic milling", crate::model_name(table.model)),
        &ps,
        (1300, 560),
    )
}
