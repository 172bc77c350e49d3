//! The paper's Figs. 4 and 6: how each body samples the velocity gradient, drawn from
//! the model's own rotation rates in sample linear flows u = A x.
//!
//! * The source–sink swimmer (along y, length ℓ = 1) turns with the difference of the
//!   flow at its source and sink ([`cohesion_model::Swimmer::turning_in`]): with the
//!   crossflow along its body.
//! * The vortex ring (axis y, diameter 1) turns with the rigid fit of the flow at its
//!   material points ([`cohesion_model::RingModel::rigid_fit`]): with the
//!   body-parallel flow across its body.
//!
//! Flows (κ = 1): the crossflow shear u = (y, 0, 0), the parallel shear u = (0, x, 0),
//! and the irrotational strain u = (y, x, 0) that a far field imposes. In the strain
//! the swimmer turns clockwise and the ring counter-clockwise at the same rate.

use std::path::Path;

use anyhow::{Context, Result};
use cohesion_model::nalgebra::Vector3;
use cohesion_model::{RingModel, Swimmer};
use plotters::style::RGBColor;

use cohesion_plot::chart::{Axes, Panel, Series, panels};

/// A sample linear flow u(x).
type Flow = fn(&Vector3<f64>) -> Vector3<f64>;

/// The sample flows: name and velocity field.
fn flows() -> [(&'static str, Flow); 3] {
    [
        ("crossflow shear u = (y, 0, 0)", |p| {
            Vector3::new(p.y, 0.0, 0.0)
        }),
        ("parallel shear u = (0, x, 0)", |p| {
            Vector3::new(0.0, p.x, 0.0)
        }),
        ("strain u = (y, x, 0)", |p| Vector3::new(p.y, p.x, 0.0)),
    ]
}

/// Rotation rate ω_z of the swimmer along y and of the ring with axis y, in each flow.
pub fn rates() -> Result<Vec<(&'static str, f64, f64)>> {
    let swimmer = Swimmer::new(0, Vector3::zeros(), Vector3::y())?;
    let ring = RingModel::standard();
    let pts: Vec<Vector3<f64>> = ring
        .points(&Vector3::zeros(), &Vector3::y())
        .into_iter()
        .map(|(p, _)| p)
        .collect();
    Ok(flows()
        .iter()
        .map(|(name, u)| {
            let w_s = swimmer.orientation.cross(&swimmer.turning_in(u)).z;
            let vel: Vec<Vector3<f64>> = pts.iter().map(u).collect();
            let w_r = RingModel::rigid_fit(&Vector3::zeros(), &pts, &vel).1.z;
            (*name, w_s, w_r)
        })
        .collect())
}

fn arrow(from: (f64, f64), v: (f64, f64), colour: RGBColor) -> Series {
    let to = (from.0 + v.0, from.1 + v.1);
    let (l, a) = (0.25 * v.0.hypot(v.1), v.1.atan2(v.0));
    let head = |da: f64| (to.0 - l * (a + da).cos(), to.1 - l * (a + da).sin());
    Series {
        name: String::new(),
        points: vec![from, to, head(0.4), to, head(-0.4)],
        colour,
        dashed: false,
        markers: false,
    }
}

/// Writes `<stem>.svg` and `<stem>.csv` for the swimmer (`ring = false`, Fig. 4) or
/// the ring (Fig. 6).
pub fn figure(dir: &Path, stem: &str, ring: bool) -> Result<Vec<(&'static str, f64)>> {
    let rates = rates()?;
    let grey = RGBColor(150, 150, 150);
    let body_colour = RGBColor(213, 94, 0);
    let mut out = Vec::new();
    let mut csv = String::from("flow,omega_z\n");
    let mut ps = Vec::new();
    for ((name, u), (_, ws, wr)) in flows().iter().zip(&rates) {
        let w = if ring { *wr } else { *ws };
        out.push((*name, w));
        csv.push_str(&format!("\"{name}\",{w}\n"));
        let mut series = Vec::new();
        for i in -3..=3 {
            for j in -3..=3 {
                let p = Vector3::new(0.35 * i as f64, 0.35 * j as f64, 0.0);
                let v = u(&p) * 0.25;
                if v.norm() > 1e-12 {
                    series.push(arrow((p.x, p.y), (v.x, v.y), grey));
                }
            }
        }
        let samples: Vec<(f64, f64)> = if ring {
            vec![(-0.5, 0.0), (0.5, 0.0)]
        } else {
            vec![(0.0, 0.5), (0.0, -0.5)]
        };
        series.push(Series {
            name: if ring {
                "ring (seen edge-on; cores at x = ±½)".into()
            } else {
                "swimmer (sink → source)".into()
            },
            points: if ring {
                vec![(-0.5, 0.0), (0.5, 0.0)]
            } else {
                vec![(0.0, -0.5), (0.0, 0.5)]
            },
            colour: body_colour,
            dashed: false,
            markers: false,
        });
        series.push(Series {
            name: "where the body samples the flow".into(),
            points: samples.clone(),
            colour: RGBColor(0, 0, 0),
            dashed: false,
            markers: true,
        });
        for (x, y) in samples {
            let v = u(&Vector3::new(x, y, 0.0)) * 0.25;
            if v.norm() > 1e-12 {
                series.push(arrow((x, y), (v.x, v.y), RGBColor(0, 114, 178)));
            }
        }
        ps.push(Panel {
            title: format!(
                "{name}: ω = {w:+.4} ({})",
                if w.abs() < 1e-12 {
                    "no turning"
                } else if w > 0.0 {
                    "counter-clockwise"
                } else {
                    "clockwise"
                }
            ),
            labels: ("x / ℓ".into(), "y / ℓ".into()),
            series,
            axes: Axes::Linear(true),
        });
    }
    let title = if ring {
        "Fig. 6: a short, fat body (vortex ring) turns with the body-parallel flow across it"
    } else {
        "Fig. 4: a long, thin body (source–sink) turns with the crossflow along it"
    };
    crate::files::write_svg(
        &dir.join(format!("{stem}.svg")),
        panels(title, &ps, (1500, 540)),
    )?;
    std::fs::write(dir.join(format!("{stem}.csv")), csv)
        .with_context(|| format!("cannot write {stem}.csv"))?;
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// By hand: the swimmer along y in u = (y, 0, 0) sees Δ = u(0, ½) − u(0, −½) =
    /// (1, 0, 0), so dn/dt = (1, 0, 0) and ω_z = (e_y × e_x)_z = −1; it is blind to
    /// (0, x, 0). The ring (axis y, points in the x–z plane) sees u = 0 in the first
    /// flow, and in the second the rigid fit gives Ω_z = ∂u_y/∂x = 1.
    #[test]
    fn rotation_rates_by_hand() {
        let r = rates().unwrap();
        assert!((r[0].1 + 1.0).abs() < 1e-14 && r[0].2.abs() < 1e-14);
        assert!(r[1].1.abs() < 1e-14 && (r[1].2 - 1.0).abs() < 1e-12);
        assert!((r[2].1 + 1.0).abs() < 1e-14 && (r[2].2 - 1.0).abs() < 1e-12);
    }
}
