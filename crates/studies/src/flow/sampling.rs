//! How each body samples the velocity gradient (paper Figs. 4 and 6), from the
//! model's own rotation rates in sample linear flows u = A x.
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

use cohesion_model::nalgebra::Vector3;
use cohesion_model::{RingModel, Swimmer};

use crate::error::Result;

/// A sample linear flow (serialised in kebab case).
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum SampleFlow {
    /// u = (y, 0, 0).
    CrossflowShear,
    /// u = (0, x, 0).
    ParallelShear,
    /// u = (y, x, 0).
    Strain,
}

impl SampleFlow {
    /// The three flows, in the order of the figures.
    pub const ALL: [SampleFlow; 3] = [
        SampleFlow::CrossflowShear,
        SampleFlow::ParallelShear,
        SampleFlow::Strain,
    ];

    /// The name with the formula, for labels and files.
    pub fn label(self) -> &'static str {
        match self {
            SampleFlow::CrossflowShear => "crossflow shear u = (y, 0, 0)",
            SampleFlow::ParallelShear => "parallel shear u = (0, x, 0)",
            SampleFlow::Strain => "strain u = (y, x, 0)",
        }
    }

    /// The velocity u(p).
    pub fn velocity(self, p: &Vector3<f64>) -> Vector3<f64> {
        match self {
            SampleFlow::CrossflowShear => Vector3::new(p.y, 0.0, 0.0),
            SampleFlow::ParallelShear => Vector3::new(0.0, p.x, 0.0),
            SampleFlow::Strain => Vector3::new(p.y, p.x, 0.0),
        }
    }
}

/// The rotation rates of both bodies in one flow.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct SamplingRate {
    /// The flow.
    pub flow: SampleFlow,
    /// ω_z of the swimmer along y (radians per unit time).
    pub swimmer: f64,
    /// ω_z of the ring with axis y (radians per unit time).
    pub ring: f64,
}

/// Rotation rate ω_z of the swimmer along y and of the ring with axis y, in each flow
/// of [`SampleFlow::ALL`].
pub fn rates() -> Result<Vec<SamplingRate>> {
    let swimmer = Swimmer::new(0, Vector3::zeros(), Vector3::y())?;
    let ring = RingModel::standard();
    let pts: Vec<Vector3<f64>> = ring
        .points(&Vector3::zeros(), &Vector3::y())
        .into_iter()
        .map(|(p, _)| p)
        .collect();
    Ok(SampleFlow::ALL
        .iter()
        .map(|&flow| {
            let u = |p: &Vector3<f64>| flow.velocity(p);
            let w_s = swimmer.orientation.cross(&swimmer.turning_in(u)).z;
            let vel: Vec<Vector3<f64>> = pts.iter().map(u).collect();
            let w_r = RingModel::rigid_fit(&Vector3::zeros(), &pts, &vel).1.z;
            SamplingRate {
                flow,
                swimmer: w_s,
                ring: w_r,
            }
        })
        .collect())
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
        assert!((r[0].swimmer + 1.0).abs() < 1e-14 && r[0].ring.abs() < 1e-14);
        assert!(r[1].swimmer.abs() < 1e-14 && (r[1].ring - 1.0).abs() < 1e-12);
        assert!((r[2].swimmer + 1.0).abs() < 1e-14 && (r[2].ring - 1.0).abs() < 1e-12);
    }
}
