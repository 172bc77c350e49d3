//! Pair configurations: from reduced coordinates to swimmers and back.
//!
//! * Planar (paper §III.A, Fig. 6): swimmer 1 at the origin pointing along +y,
//!   swimmer 2's centre at (Δx, Δy) in swimmer 1's body frame, n₂ = (−sin Δθ, cos Δθ).
//! * Non-planar (paper §III.D): swimmer 1 at the origin pointing along **+x**, swimmer
//!   2's centre at (Δx, Δy, Δz) (the paper takes Δz = 0) and
//!   n₂ = R_z(Δα) R_y(Δβ) n₁ = (cos Δα cos Δβ, sin Δα cos Δβ, −sin Δβ).
//!
//! Note that the two conventions put swimmer 1 along different axes, as the paper does.

use nalgebra::{SVector, Vector2, Vector3};

use crate::error::{ModelError, finite};
use crate::planar::heading;
use crate::swimmer::{Swimmer, swimmer_at};

/// Wraps an angle into (−π, π].
pub fn wrap_angle(a: f64) -> f64 {
    let two_pi = std::f64::consts::TAU;
    let mut w = a.rem_euclid(two_pi);
    if w > std::f64::consts::PI {
        w -= two_pi;
    }
    w
}

/// Heading angle θ of a planar orientation **n** = (−sin θ, cos θ).
pub fn heading_angle(n: &Vector2<f64>) -> f64 {
    (-n.x).atan2(n.y)
}

/// The planar pair of the reduced state q = (Δx, Δy, Δθ), in `D = 2` or `D = 3`
/// dimensions (in the plane z = 0).
pub fn planar_pair<const D: usize>(q: [f64; 3]) -> Result<[Swimmer<D>; 2], ModelError> {
    finite("dx", q[0])?;
    finite("dy", q[1])?;
    finite("dtheta", q[2])?;
    let embed = |v: Vector2<f64>| {
        let mut w = SVector::<f64, D>::zeros();
        w[0] = v.x;
        w[1] = v.y;
        w
    };
    Ok([
        Swimmer::new(0, SVector::zeros(), embed(Vector2::new(0.0, 1.0)))?,
        Swimmer::new(1, embed(Vector2::new(q[0], q[1])), embed(heading(q[2])))?,
    ])
}

/// Reduced coordinates (Δx, Δy, Δθ), Δθ in (−π, π], of the first two swimmers of a
/// planar flat state (`D = 2`, or `D = 3` with the motion in z = 0).
pub fn reduce_planar<const D: usize>(x: &[f64]) -> [f64; 3] {
    let (s1, s2) = (swimmer_at::<D>(x, 0), swimmer_at::<D>(x, 1));
    let n1 = Vector2::new(s1.orientation[0], s1.orientation[1]);
    let n2 = Vector2::new(s2.orientation[0], s2.orientation[1]);
    let th1 = heading_angle(&n1);
    let th2 = heading_angle(&n2);
    let r = Vector2::new(s2.centre[0] - s1.centre[0], s2.centre[1] - s1.centre[1]);
    let (s, c) = th1.sin_cos();
    // Body frame of swimmer 1: rotate the lab separation by −θ₁.
    let d = Vector2::new(c * r.x + s * r.y, -s * r.x + c * r.y);
    [d.x, d.y, wrap_angle(th2 - th1)]
}

/// The non-planar pair of paper §III.D; angles in **degrees**, as in the caption of
/// the paper's Fig. 15.
pub fn nonplanar_pair(
    dx: f64,
    dy: f64,
    dz: f64,
    dalpha_deg: f64,
    dbeta_deg: f64,
) -> Result<[Swimmer<3>; 2], ModelError> {
    finite("dx", dx)?;
    finite("dy", dy)?;
    finite("dz", dz)?;
    finite("dalpha", dalpha_deg)?;
    finite("dbeta", dbeta_deg)?;
    let (sa, ca) = dalpha_deg.to_radians().sin_cos();
    let (sb, cb) = dbeta_deg.to_radians().sin_cos();
    Ok([
        Swimmer::new(0, Vector3::zeros(), Vector3::x())?,
        Swimmer::new(
            1,
            Vector3::new(dx, dy, dz),
            Vector3::new(ca * cb, sa * cb, -sb),
        )?,
    ])
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::swimmer::pack;

    #[test]
    fn reduce_inverts_planar_pair() {
        let q = [0.3, -1.7, 2.5];
        let x = pack(&planar_pair::<2>(q).unwrap());
        let r = reduce_planar::<2>(&x);
        for k in 0..3 {
            assert!((r[k] - q[k]).abs() < 1e-15);
        }
    }

    #[test]
    fn nonplanar_orientation_is_rz_ry_ex() {
        // R_y(β) e_x = (cos β, 0, −sin β); R_z(α) of that, computed by hand for α = 90°.
        let p = nonplanar_pair(1.0, 0.0, 0.0, 90.0, 30.0).unwrap();
        let n = p[1].orientation;
        let cb = 30f64.to_radians().cos();
        assert!((n - Vector3::new(0.0, cb, -0.5)).norm() < 1e-15);
    }

    #[test]
    fn wrap_angle_range() {
        assert!((wrap_angle(3.0 * std::f64::consts::PI) - std::f64::consts::PI).abs() < 1e-12);
        assert!((wrap_angle(-0.5) + 0.5).abs() < 1e-15);
    }
}
