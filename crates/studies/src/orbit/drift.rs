//! The drift of a planar relative periodic orbit over one period, and the mirror
//! defect of its half-period point.
//!
//! Integrating the reconstruction equation ([`ReconstructedPair`]) along the orbit
//! gives swimmer 1's heading change φ and displacement **b** over one period, in its
//! initial body frame: the pair moves by the rigid motion x ↦ R(φ) x + **b** each
//! period. A braid translates (φ = 0); a rotating orbit circles the fixed point of
//! that motion, the centre **c** = R(φ) **c** + **b**, i.e. (I − R(φ)) **c** = **b**.

use cohesion_analysis::integrate;
use cohesion_model::{PairModel, ReconstructedPair};

use super::shooting::{ENDS, stepper};
use crate::error::Result;

/// The drift of a relative periodic orbit over one period: the rigid motion of the
/// plane taking the pair at the start to the pair one period later.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Drift {
    /// Rotation angle (radians), wrapped to (−π, π] (0 for braids).
    pub rotation: f64,
    /// Translation of swimmer 1 (lab frame = swimmer 1's body frame at the start).
    pub translation: [f64; 2],
    /// For rotating orbits (|rotation| above `rotation_tol`): the centre the pair
    /// circles.
    pub centre: Option<[f64; 2]>,
}

/// The drift per `period` of the orbit through `q`, integrated at `rtol`; the orbit
/// rotates if |φ| exceeds `rotation_tol` (the classifier's braid threshold).
pub fn drift<P: PairModel>(
    pair: P,
    q: [f64; 3],
    period: f64,
    rtol: f64,
    rotation_tol: f64,
) -> Result<Drift> {
    let ext = ReconstructedPair::new(pair);
    let tr = integrate(
        &ext,
        &mut stepper(rtol)?,
        0.0,
        &[q[0], q[1], q[2], 0.0, 0.0, 0.0],
        period,
        &[],
        ENDS,
    )?;
    let e = tr.final_state();
    let rotation = cohesion_model::pair::wrap_angle(e[3]);
    let translation = [e[4], e[5]];
    let centre = (rotation.abs() > rotation_tol).then(|| {
        // c = R(φ) c + b  ⇒  (I − R(φ)) c = b.
        let (sn, cs) = rotation.sin_cos();
        let (a11, a12, a21, a22) = (1.0 - cs, sn, -sn, 1.0 - cs);
        let det = a11 * a22 - a12 * a21;
        [
            (a22 * translation[0] - a12 * translation[1]) / det,
            (-a21 * translation[0] + a11 * translation[1]) / det,
        ]
    });
    Ok(Drift {
        rotation,
        translation,
        centre,
    })
}

/// ‖h − M p‖ with M the mirror (Δx, Δy, Δθ) ↦ (−Δx, Δy, −Δθ): zero when the
/// half-period point `h` is the mirror image of the start `p`.
pub fn mirror_defect(p: [f64; 3], h: [f64; 3]) -> f64 {
    ((h[0] + p[0]).powi(2) + (h[1] - p[1]).powi(2) + (h[2] + p[2]).powi(2)).sqrt()
}
