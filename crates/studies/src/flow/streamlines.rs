//! Streamlines of the flow induced by one swimmer (paper Fig. 1, source–sink) or one
//! vortex ring (Fig. 2), of the velocity projected on a plane.
//!
//! The swimmer points along +z with its centre at the origin (source at z = 0.5,
//! sink at z = −0.5); the ring moves along +z. Planes: [`Plane::Side`] (the plane
//! y = 0, which contains the body and, for the ring, its axis of symmetry: Figs. 1a
//! and 2), or [`Plane::Cross`] at z (a cross-section normal to the body: Figs. 1b, 1c
//! at z = ±0.5). Streamlines are traced from a grid of seeds, both ways, by the
//! classical fourth-order Runge–Kutta method (Hairer, Nørsett & Wanner, *Solving
//! Ordinary Differential Equations I*, 1993, §II.1) in arclength on the normalised
//! in-plane velocity (step h = 0.01 of the window), and stop on leaving the window, at
//! a stagnation point, or within 0.02 of a singularity.
//!
//! A line that closes is stopped after one turn: once it has gone at least
//! [`MIN_CLOSING_STEPS`] steps and comes back within 0.75 h of its start, its start
//! point is appended (the last point equals the first) and the trace ends. The
//! nearest step to the start of a closed orbit lies within h/2 of it along the
//! curve, and RK4's drift in one turn is far below h/4, so one turn is always caught;
//! 0.75 h is too close for a line to come back there without being on the orbit (the
//! in-plane streamlines of the ring's flow are level sets of its Stokes stream
//! function, closed round each core). Without the test a closed line runs round to
//! [`MAX_STEPS`] (40 window widths of arclength, drawn dozens of times over). When a
//! seed's forward line closes, its backward line (the same loop the other way) is
//! not traced.

use cohesion_model::nalgebra::{Vector2, Vector3};
use cohesion_model::{Kernel2d, Kernel3d, ModelKind, RingModel, Swimmer, flow_velocity};

use crate::error::{Result, StudyError, at_least, finite, positive};

/// The plane of the streamlines (serialised as `"side"` or `{"cross": {"z": …}}`).
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Plane {
    /// y = 0, containing the body; plane coordinates (x, z).
    Side,
    /// The cross-section at z; plane coordinates (x, y).
    Cross {
        /// Its height along the body.
        z: f64,
    },
}

impl std::fmt::Display for Plane {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match self {
            Plane::Side => f.write_str("side"),
            Plane::Cross { z } => write!(f, "z={z}"),
        }
    }
}

/// Options of the streamline study.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(default, deny_unknown_fields)]
pub struct StreamlineOptions {
    /// The plane.
    pub plane: Plane,
    /// Half-width of the square window (body lengths).
    pub extent: f64,
    /// Seeds per side of the seed grid (at least 2).
    pub seeds: usize,
}

impl Default for StreamlineOptions {
    fn default() -> Self {
        StreamlineOptions {
            plane: Plane::Side,
            extent: 1.5,
            seeds: 14,
        }
    }
}

impl StreamlineOptions {
    /// Checks the options for `model`.
    pub fn validate(&self, model: ModelKind) -> Result<()> {
        positive("extent", self.extent)?;
        at_least("seeds", self.seeds, 2)?;
        if let Plane::Cross { z } = self.plane {
            finite("plane", z)?;
            if model == ModelKind::TwoD {
                return Err(StudyError::Conflict {
                    option: "plane",
                    other: "model",
                    reason: "the 2d model lives in one plane: use the side plane".into(),
                });
            }
        }
        Ok(())
    }
}

/// What a marked point of the plane is.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum SingularityKind {
    /// The swimmer's source (its front).
    Source,
    /// The swimmer's sink (its back).
    Sink,
    /// Where the ring's core crosses the plane.
    RingCore,
}

/// A singular point of the flow in the plane.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Singularity {
    /// Plane coordinates.
    pub point: [f64; 2],
    /// What it is.
    pub kind: SingularityKind,
}

/// The streamlines of one body's flow.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Streamlines {
    /// Model.
    pub model: ModelKind,
    /// The plane.
    pub plane: Plane,
    /// Half-width of the window.
    pub extent: f64,
    /// The lines, in plane coordinates.
    pub lines: Vec<Vec<[f64; 2]>>,
    /// The singular points in the plane.
    pub singularities: Vec<Singularity>,
}

/// The velocity induced by one body, in plane coordinates.
struct Field {
    model: ModelKind,
    plane: Plane,
    swimmer3: [Swimmer<3>; 1],
    swimmer2: [Swimmer<2>; 1],
    ring: RingModel,
}

impl Field {
    fn new(model: ModelKind, plane: Plane) -> Result<Self> {
        let ring = RingModel::standard();
        Ok(Field {
            model,
            plane,
            swimmer3: [Swimmer::new(0, Vector3::zeros(), Vector3::z())?],
            swimmer2: [Swimmer::new(0, Vector2::zeros(), Vector2::new(0.0, 1.0))?],
            ring,
        })
    }

    /// The in-plane velocity (u, v) at plane point (s, t).
    fn velocity(&self, s: f64, t: f64) -> (f64, f64) {
        let p = match self.plane {
            Plane::Side => Vector3::new(s, 0.0, t),
            Plane::Cross { z } => Vector3::new(s, t, z),
        };
        let u = match self.model {
            ModelKind::ThreeD => flow_velocity::<Kernel3d, 3>(&self.swimmer3, &p),
            ModelKind::TwoD => {
                let w = flow_velocity::<Kernel2d, 2>(&self.swimmer2, &Vector2::new(s, t));
                Vector3::new(w.x, 0.0, w.y)
            }
            ModelKind::Ring => self.ring.velocity(&Vector3::zeros(), &Vector3::z(), &p),
        };
        match self.plane {
            Plane::Side => (u.x, u.z),
            Plane::Cross { .. } => (u.x, u.y),
        }
    }

    /// The unit in-plane direction, where the velocity is finite and non-zero.
    fn direction(&self, s: f64, t: f64) -> Option<(f64, f64)> {
        let (u, v) = self.velocity(s, t);
        let n = u.hypot(v);
        (n.is_finite() && n > 1e-12).then(|| (u / n, v / n))
    }
}

/// The singular points of `model`'s flow in `plane`.
pub fn singularities(model: ModelKind, plane: Plane) -> Vec<Singularity> {
    use SingularityKind::*;
    let at = |point, kind| Singularity { point, kind };
    match (model, plane) {
        (ModelKind::Ring, Plane::Side) => vec![at([0.5, 0.0], RingCore), at([-0.5, 0.0], RingCore)],
        (ModelKind::Ring, Plane::Cross { .. }) => vec![],
        (_, Plane::Side) => vec![at([0.0, 0.5], Source), at([0.0, -0.5], Sink)],
        (_, Plane::Cross { z }) if (z.abs() - 0.5).abs() < 1e-12 => {
            vec![at([0.0, 0.0], if z > 0.0 { Source } else { Sink })]
        }
        _ => vec![],
    }
}

/// The most RK4 steps of one streamline.
pub const MAX_STEPS: usize = 4000;

/// The fewest RK4 steps before a line that comes back to its start counts as closed.
pub const MIN_CLOSING_STEPS: usize = 8;

/// How close (in steps h) a line must come back to its start to be closed.
const CLOSING_DISTANCE: f64 = 0.75;

impl StreamlineOptions {
    /// The most points the study can hold: two lines per seed of the
    /// `seeds × seeds` grid, each of at most [`MAX_STEPS`] + 1 points (saturating).
    pub fn max_points(&self) -> u128 {
        let seeds = self.seeds as u128;
        seeds
            .saturating_mul(seeds)
            .saturating_mul(2 * (MAX_STEPS as u128 + 1))
    }

    /// Checks the memory of the lines (16 bytes a point, at most
    /// [`StreamlineOptions::max_points`]) against `budget`, before any work: the error
    /// names `seeds`.
    pub fn check_memory(&self, budget: &crate::Budget) -> Result<()> {
        budget.check("seeds", self.seeds, self.max_points(), 16)
    }
}

/// One streamline from (s0, t0), forwards (`sign` = 1) or backwards, by RK4 in
/// arclength with step `h`, at most [`MAX_STEPS`] steps, and whether it closed
/// (then its last point is its start: see the module doc).
fn trace(
    field: &Field,
    start: (f64, f64),
    sign: f64,
    h: f64,
    stop: impl Fn(f64, f64) -> bool,
) -> (Vec<[f64; 2]>, bool) {
    let step = |s: f64, t: f64| field.direction(s, t).map(|(u, v)| (sign * u, sign * v));
    let mut pts = vec![[start.0, start.1]];
    let (mut s, mut t) = start;
    for n in 1..=MAX_STEPS {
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
        if stop(s, t) {
            break;
        }
        pts.push([s, t]);
        if n >= MIN_CLOSING_STEPS && (s - start.0).hypot(t - start.1) < CLOSING_DISTANCE * h {
            pts.push([start.0, start.1]);
            return (pts, true);
        }
    }
    (pts, false)
}

/// The streamlines of `model`'s flow: from each seed of the `seeds × seeds` grid (cell
/// centres of the window), both ways (once for a line that closes); lines of fewer
/// than 3 points are dropped.
pub fn streamlines(model: ModelKind, options: &StreamlineOptions) -> Result<Streamlines> {
    options.validate(model)?;
    let field = Field::new(model, options.plane)?;
    let singular = singularities(model, options.plane);
    let (l, n) = (options.extent, options.seeds);
    let h = 0.01 * l;
    let stop = |s: f64, t: f64| {
        s.abs() > l
            || t.abs() > l
            || singular
                .iter()
                .any(|q| (s - q.point[0]).hypot(t - q.point[1]) < 0.02 * l)
    };
    let mut lines = Vec::new();
    for i in 0..n {
        for j in 0..n {
            let s0 = -l + 2.0 * l * (i as f64 + 0.5) / n as f64;
            let t0 = -l + 2.0 * l * (j as f64 + 0.5) / n as f64;
            for sign in [1.0, -1.0] {
                let (pts, closed) = trace(&field, (s0, t0), sign, h, stop);
                if pts.len() > 2 {
                    lines.push(pts);
                }
                if closed {
                    break; // the backward line is the same loop
                }
            }
        }
    }
    Ok(Streamlines {
        model,
        plane: options.plane,
        extent: l,
        lines,
        singularities: singular,
    })
}
