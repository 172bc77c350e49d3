//! The paper's convention for non-planar configurations and its reduction to the
//! body frame of `cohesion_model::nonplanar`.

use cohesion_model::nonplanar::{body_state, rotate_about_axis};
use cohesion_model::nonplanar_pair;

use crate::error::Result;

/// The paper's parameters of a non-planar configuration (§III.D, Fig. 15): swimmer
/// 1 at the origin along +x, swimmer 2's centre at (Δx, Δy, Δz) and
/// n₂ = R_z(Δα) R_y(Δβ) n₁, the angles in degrees as the paper states them. The one
/// shape of `paper_parameters` in every output.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct PaperParameters {
    /// Swimmer 2's centre, x.
    pub dx: f64,
    /// Swimmer 2's centre, y.
    pub dy: f64,
    /// Swimmer 2's centre, z.
    pub dz: f64,
    /// Rotation of n₂ about z, degrees.
    pub dalpha_deg: f64,
    /// Rotation of n₂ about y, degrees.
    pub dbeta_deg: f64,
}

impl From<[f64; 5]> for PaperParameters {
    fn from(p: [f64; 5]) -> Self {
        PaperParameters {
            dx: p[0],
            dy: p[1],
            dz: p[2],
            dalpha_deg: p[3],
            dbeta_deg: p[4],
        }
    }
}

impl From<PaperParameters> for [f64; 5] {
    fn from(p: PaperParameters) -> Self {
        [p.dx, p.dy, p.dz, p.dalpha_deg, p.dbeta_deg]
    }
}

/// The body-frame state of the paper's non-planar configuration
/// (Δx, Δy, Δz, Δα°, Δβ°).
pub fn paper_state(p: [f64; 5]) -> Result<[f64; 6]> {
    for (name, v) in ["dx", "dy", "dz", "dalpha_deg", "dbeta_deg"]
        .into_iter()
        .zip(p)
    {
        crate::error::finite(name, v)?;
    }
    let s = nonplanar_pair(p[0], p[1], p[2], p[3], p[4])?;
    Ok(body_state(
        &s[0].centre,
        &s[0].orientation,
        &s[1].centre,
        &s[1].orientation,
    ))
}

/// The planar reduced state (Δx, Δy, Δθ) of a body-frame state whose configuration is
/// planar (d⊥ ∥ n⊥ in the plane normal to swimmer 1's axis), or `None`.
pub fn planar_of(x: &[f64; 6]) -> Option<[f64; 3]> {
    let (dx, dz, nx, nz) = (x[0], x[2], x[3], x[5]);
    let scale = 1.0 + dx.hypot(dz) * nx.hypot(nz);
    if (dz * nx - dx * nz).abs() > 1e-13 * scale {
        return None;
    }
    // Rotate about the axis so that the larger of d⊥, n⊥ lies in the xy-plane.
    let (ux, uz) = if dx.hypot(dz) >= nx.hypot(nz) {
        (dx, dz)
    } else {
        (nx, nz)
    };
    let phi = if ux == 0.0 && uz == 0.0 {
        0.0
    } else {
        // R_y(φ) maps (x, z) to (x cos φ + z sin φ, −x sin φ + z cos φ).
        uz.atan2(ux)
    };
    let y = rotate_about_axis(x, phi);
    Some([y[0], y[1], (-y[3]).atan2(y[4])])
}
