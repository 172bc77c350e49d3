//! The planar pair as a model-independent problem: the reduced field, the body-frame
//! kinematics (for the lab-frame reconstruction) and the contact function. The
//! source–sink pair ([`PlanarPair`]) and the vortex-ring pair ([`RingPair`]) implement
//! it, so that the classifier, the sweeps and the reconstruction serve both.

use nalgebra::Vector2;

use crate::contact::{Contact, segment_distance};
use crate::dynamics::VectorField;
use crate::kernel::Kernel;
use crate::planar::{PairKinematics, PlanarPair, heading};

/// A model of a planar pair in the reduced coordinates (Δx, Δy, Δθ) of
/// [`crate::planar`].
pub trait PairModel: VectorField + Copy + Send + Sync {
    /// The command-line name of the model.
    fn name(&self) -> &'static str;
    /// F(q).
    fn field(&self, q: &[f64; 3]) -> [f64; 3];
    /// Centre and angular velocities in swimmer 1's body frame.
    fn kinematics(&self, q: &[f64; 3]) -> PairKinematics;
    /// The collision event function at q: positive apart, zero at contact.
    fn gap(&self, contact: &Contact, q: &[f64; 3]) -> f64;
}

impl<K: Kernel> PairModel for PlanarPair<K> {
    fn name(&self) -> &'static str {
        K::NAME
    }
    fn field(&self, q: &[f64; 3]) -> [f64; 3] {
        PlanarPair::field(self, q)
    }
    fn kinematics(&self, q: &[f64; 3]) -> PairKinematics {
        PlanarPair::kinematics(self, q)
    }
    /// Charges within the charge distance, or bodies (sink-to-source segments) within
    /// the body distance.
    fn gap(&self, contact: &Contact, q: &[f64; 3]) -> f64 {
        let n2 = heading(q[2]);
        let d = Vector2::new(q[0], q[1]);
        let (f1, b1) = (Vector2::new(0.0, 0.5), Vector2::new(0.0, -0.5));
        let (f2, b2) = (d + n2 * 0.5, d - n2 * 0.5);
        let dc = [f1 - f2, f1 - b2, b1 - f2, b1 - b2]
            .iter()
            .map(|r| r.norm())
            .fold(f64::INFINITY, f64::min);
        let ds = segment_distance(&b1, &f1, &b2, &f2);
        (dc - contact.charge_distance).min(ds - contact.body_distance)
    }
}
