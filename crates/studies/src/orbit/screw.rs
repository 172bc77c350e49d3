//! The screw drift of a non-planar relative periodic orbit.
//!
//! Over one period the lab configuration moves by a rigid motion p ↦ Q p + X with
//! Q = R(T) R_y(φ) (R(T): swimmer 1's frame after one period, from the reconstruction
//! equation; the body state is R_y(φ) x₀ in it) and X = swimmer 1's displacement.
//! By Chasles' theorem it is a screw: a rotation by the screw angle α about an axis
//! **u** and a translation along it, the pitch h = X·**u** per period; the pair's
//! centre winds around the axis at the helix radius. These are the paper's "three
//! scales" of the non-planar braids (§III.D): the oscillation (T), the mean
//! straight-line motion (h/T along **u**) and the larger-scale oscillation (the helix,
//! one turn every 2π/α periods).

use cohesion_analysis::{Dop853, IntegrateOptions, Sampling, integrate};
use cohesion_model::ReconstructedNonPlanar;
use cohesion_model::nalgebra::{Matrix3, Rotation3, Vector3};

use crate::classify::nonplanar::extended;
use crate::error::Result;

/// The screw motion of one period. Serialised with the angle as `screw_angle`
/// (radians) and `screw_angle_deg`, so that it reads the same inside an orbit report.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Screw {
    /// Rotation angle per period, in [0, π] (radians).
    #[serde(rename = "screw_angle")]
    pub angle: f64,
    /// The same angle in degrees.
    #[serde(rename = "screw_angle_deg")]
    pub angle_deg: f64,
    /// Unit axis (lab frame = swimmer 1's body frame at the start).
    pub axis: [f64; 3],
    /// Translation along the axis per period.
    pub pitch: f64,
    /// Distance of the pair's centre from the screw axis (the helix radius).
    pub helix_radius: f64,
    /// Periods per turn of the helix, 2π/α (`None` for a pure translation, α = 0).
    pub periods_per_turn: Option<f64>,
    /// Swimmer 1's displacement over the period.
    pub translation: [f64; 3],
}

/// The screw of the rigid motion p ↦ q p + x, the pair's centre at `centre`.
pub fn screw_of(q: &Matrix3<f64>, x: &Vector3<f64>, centre: &Vector3<f64>) -> Screw {
    let rot = Rotation3::from_matrix_unchecked(*q);
    let angle = rot.angle();
    let axis = rot.axis().map_or_else(
        || x.try_normalize(1e-300).unwrap_or(Vector3::x()),
        |a| a.into_inner(),
    );
    let pitch = x.dot(&axis);
    // A point p₀ of the axis: (I − Q) p₀ = x − h u, solved in the plane ⊥ u.
    let helix_radius = if angle > 1e-9 {
        let rhs = x - axis * pitch;
        let a = Matrix3::identity() - q + axis * axis.transpose();
        let p0 = a.lu().solve(&rhs).unwrap_or_else(Vector3::zeros);
        let r = centre - p0;
        (r - axis * r.dot(&axis)).norm()
    } else {
        0.0
    };
    Screw {
        angle,
        angle_deg: angle.to_degrees(),
        axis: [axis.x, axis.y, axis.z],
        pitch,
        helix_radius,
        periods_per_turn: (angle > 0.0).then(|| std::f64::consts::TAU / angle),
        translation: [x.x, x.y, x.z],
    }
}

/// The screw drift of the relative periodic orbit (x₀, T, φ) of the lift, from the
/// reconstruction integrated at `rtol`.
pub fn screw(x0: [f64; 6], period: f64, shift: f64, rtol: f64) -> Result<Screw> {
    let mut s = Dop853::with_tolerances(rtol, rtol * 1e-2)?;
    let tr = integrate(
        &ReconstructedNonPlanar::IDENTICAL,
        &mut s,
        0.0,
        &extended(x0),
        period,
        &[],
        IntegrateOptions {
            max_steps: 50_000_000,
            sampling: Sampling::Ends,
        },
    )?;
    let e = tr.final_state();
    let r = Matrix3::from_column_slice(&e[6..15]);
    let g = Rotation3::from_axis_angle(&Vector3::y_axis(), shift).into_inner();
    let x = Vector3::new(e[15], e[16], e[17]);
    let centre = Vector3::new(x0[0], x0[1], x0[2]) * 0.5;
    Ok(screw_of(&(r * g), &x, &centre))
}
