//! `cohesion streamlines`: the flow induced by one swimmer (paper Fig. 1, source–sink)
//! or one vortex ring (Fig. 2), as streamlines of the velocity projected on a plane.
//!
//! The swimmer points along +z with its centre at the origin (source at z = 0.5,
//! sink at z = −0.5); the ring moves along +z. Planes: `side` (the plane y = 0, which
//! contains the body and, for the ring, its axis of symmetry: Figs. 1a and 2), or
//! `z=VALUE` (a cross-section normal to the body: Figs. 1b, 1c at z = ±0.5).
//! Streamlines are traced from a grid of seeds, both ways, by RK4 in arclength on the
//! normalised in-plane velocity (step h = 0.01 of the window), and stop on leaving
//! the window, at a stagnation point, or within 0.02 of a singularity.

use std::path::PathBuf;

use anyhow::{Result, anyhow, bail};
use cohesion_model::nalgebra::Vector3;
use cohesion_model::{Kernel2d, Kernel3d, ModelKind, RingModel, Swimmer, flow_velocity};
use plotters::prelude::*;

/// Arguments of `cohesion streamlines`.
#[derive(Clone, Debug, clap::Args)]
pub struct StreamlinesArgs {
    /// Model: 3d, 2d (the plane containing the swimmer only) or ring.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Plane: `side` (y = 0, containing the body) or `z=VALUE` (a cross-section).
    #[arg(long, default_value = "side")]
    pub plane: String,
    /// Half-width of the square window (body lengths).
    #[arg(long, default_value_t = 1.5)]
    pub extent: f64,
    /// Seeds per side of the seed grid.
    #[arg(long, default_value_t = 14)]
    pub seeds: usize,
    /// Output SVG.
    #[arg(long)]
    pub plot: PathBuf,
    /// Also write the streamlines as CSV (`line,x,y`, plane coordinates).
    #[arg(long)]
    pub out: Option<PathBuf>,
}

#[derive(Clone, Copy)]
enum Plane {
    Side,
    Cross(f64),
}

fn parse_plane(s: &str) -> Result<Plane> {
    if s == "side" {
        return Ok(Plane::Side);
    }
    if let Some(v) = s.strip_prefix("z=") {
        let z: f64 = v
            .trim()
            .parse()
            .map_err(|_| anyhow!("invalid plane {s:?}: z={v:?} is not a number"))?;
        if !z.is_finite() {
            bail!("invalid plane {s:?}: z must be finite");
        }
        return Ok(Plane::Cross(z));
    }
    bail!("invalid plane {s:?}: expected `side` or `z=VALUE`")
}

/// `cohesion streamlines`.
pub fn run(a: &StreamlinesArgs) -> Result<()> {
    let plane = parse_plane(&a.plane)?;
    if !(a.extent.is_finite() && a.extent > 0.0) || a.seeds < 2 {
        bail!("--extent must be positive and --seeds at least 2");
    }
    if a.model == ModelKind::TwoD && !matches!(plane, Plane::Side) {
        bail!("the 2d model lives in one plane: use --plane side");
    }
    let swimmer3 = [Swimmer::new(0, Vector3::zeros(), Vector3::z())?];
    let swimmer2 = [Swimmer::new(
        0,
        cohesion_model::nalgebra::Vector2::zeros(),
        cohesion_model::nalgebra::Vector2::new(0.0, 1.0),
    )?];
    let ring = RingModel::standard();
    let ring_pts = ring.points(&Vector3::zeros(), &Vector3::z());
    // The velocity in plane coordinates (u, v) at plane point (s, t).
    let to3 = |s: f64, t: f64| match plane {
        Plane::Side => Vector3::new(s, 0.0, t),
        Plane::Cross(z) => Vector3::new(s, t, z),
    };
    let vel = |s: f64, t: f64| -> (f64, f64) {
        let p = to3(s, t);
        let u = match a.model {
            ModelKind::ThreeD => flow_velocity::<Kernel3d, 3>(&swimmer3, &p),
            ModelKind::TwoD => {
                let w = flow_velocity::<Kernel2d, 2>(
                    &swimmer2,
                    &cohesion_model::nalgebra::Vector2::new(s, t),
                );
                Vector3::new(w.x, 0.0, w.y)
            }
            ModelKind::Ring => ring.induced(&ring_pts, &p),
        };
        match plane {
            Plane::Side => (u.x, u.z),
            Plane::Cross(_) => (u.x, u.y),
        }
    };
    let singular: Vec<(f64, f64)> = match (a.model, plane) {
        (ModelKind::Ring, Plane::Side) => vec![(0.5, 0.0), (-0.5, 0.0)],
        (ModelKind::Ring, Plane::Cross(_)) => vec![],
        (_, Plane::Side) => vec![(0.0, 0.5), (0.0, -0.5)],
        (_, Plane::Cross(z)) if (z.abs() - 0.5).abs() < 1e-12 => vec![(0.0, 0.0)],
        _ => vec![],
    };
    let l = a.extent;
    let h = 0.01 * l;
    let near = |s: f64, t: f64| {
        singular
            .iter()
            .any(|&(x, y)| (s - x).hypot(t - y) < 0.02 * l)
    };
    let dir = |s: f64, t: f64| -> Option<(f64, f64)> {
        let (u, v) = vel(s, t);
        let n = u.hypot(v);
        (n.is_finite() && n > 1e-12).then(|| (u / n, v / n))
    };
    let mut lines: Vec<Vec<(f64, f64)>> = Vec::new();
    for i in 0..a.seeds {
        for j in 0..a.seeds {
            let s0 = -l + 2.0 * l * (i as f64 + 0.5) / a.seeds as f64;
            let t0 = -l + 2.0 * l * (j as f64 + 0.5) / a.seeds as f64;
            for sign in [1.0, -1.0] {
                let mut pts = vec![(s0, t0)];
                let (mut s, mut t) = (s0, t0);
                for _ in 0..4000 {
                    let step = |s: f64, t: f64| dir(s, t).map(|(u, v)| (sign * u, sign * v));
                    let Some(k1) = step(s, t) else { break };
                    let Some(k2) = step(s + 0.5 * h * k1.0, t + 0.5 * h * k1.1) else {
                        break;
                    };
                    let Some(k3) = step(s + 0.5 * h * k2.0, t + 0.5 * h * k2.1) else {
                        break;
                    };
                    let Some(k4) = step(s + h * k3.0, t + h * k3.1) else {
                        break;
                    };
                    s += h / 6.0 * (k1.0 + 2.0 * k2.0 + 2.0 * k3.0 + k4.0);
                    t += h / 6.0 * (k1.1 + 2.0 * k2.1 + 2.0 * k3.1 + k4.1);
                    if s.abs() > l || t.abs() > l || near(s, t) {
                        break;
                    }
                    pts.push((s, t));
                }
                if pts.len() > 2 {
                    lines.push(pts);
                }
            }
        }
    }
    if let Some(path) = &a.out {
        use std::fmt::Write as _;
        let mut text = String::from("line,x,y\n");
        for (k, line) in lines.iter().enumerate() {
            for (x, y) in line {
                writeln!(text, "{k},{x},{y}")?;
            }
        }
        std::fs::write(path, text).map_err(|e| anyhow!("cannot write {}: {e}", path.display()))?;
    }
    let err = |e: &dyn std::fmt::Debug| anyhow!("plotting failed: {e:?}");
    let root = SVGBackend::new(&a.plot, (680, 680)).into_drawing_area();
    root.fill(&WHITE).map_err(|e| err(&e))?;
    let (xl, yl) = match plane {
        Plane::Side => ("x / ℓ", "z / ℓ (along the body)"),
        Plane::Cross(_) => ("x / ℓ", "y / ℓ"),
    };
    let title = match (a.model, plane) {
        (ModelKind::Ring, Plane::Side) => {
            "vortex ring: streamlines in a plane containing its axis".to_string()
        }
        (m, Plane::Side) => {
            format!("{m} source–sink swimmer: streamlines in a plane containing it")
        }
        (m, Plane::Cross(z)) => {
            format!("{m} swimmer: in-plane streamlines of the cross-section z = {z}")
        }
    };
    let mut chart = ChartBuilder::on(&root)
        .caption(title, ("sans-serif", 15))
        .margin(15)
        .x_label_area_size(40)
        .y_label_area_size(50)
        .build_cartesian_2d(-l..l, -l..l)
        .map_err(|e| err(&e))?;
    chart
        .configure_mesh()
        .disable_mesh()
        .x_desc(xl)
        .y_desc(yl)
        .draw()
        .map_err(|e| err(&e))?;
    for line in lines {
        chart
            .draw_series(LineSeries::new(line, RGBColor(0, 90, 160).stroke_width(1)))
            .map_err(|e| err(&e))?;
    }
    let marks: Vec<((f64, f64), RGBColor)> = match (a.model, plane) {
        (ModelKind::Ring, Plane::Side) => vec![((0.5, 0.0), BLACK), ((-0.5, 0.0), BLACK)],
        (_, Plane::Side) => vec![
            ((0.0, 0.5), RGBColor(213, 60, 60)),
            ((0.0, -0.5), RGBColor(0, 114, 178)),
        ],
        (ModelKind::Ring, Plane::Cross(_)) => vec![],
        (_, Plane::Cross(z)) if (z.abs() - 0.5).abs() < 1e-12 => vec![(
            (0.0, 0.0),
            if z > 0.0 {
                RGBColor(213, 60, 60)
            } else {
                RGBColor(0, 114, 178)
            },
        )],
        _ => vec![],
    };
    chart
        .draw_series(
            marks
                .into_iter()
                .map(|(p, c)| Circle::new(p, 5, c.filled())),
        )
        .map_err(|e| err(&e))?;
    root.present().map_err(|e| err(&e))?;
    Ok(())
}
