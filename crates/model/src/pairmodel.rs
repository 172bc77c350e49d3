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
    /// F(q) and the kinematics at q together (what the lab-frame reconstruction
    /// evaluates): the values of [`field`](Self::field) and
    /// [`kinematics`](Self::kinematics), bit for bit; a model overrides it to share
    /// the work of the two.
    fn field_and_kinematics(&self, q: &[f64; 3]) -> ([f64; 3], PairKinematics) {
        (self.field(q), self.kinematics(q))
    }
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
    fn field_and_kinematics(&self, q: &[f64; 3]) -> ([f64; 3], PairKinematics) {
        PlanarPair::field_and_kinematics(self, q)
    }
    /// Charges within the charge distance, or bodies (sink-to-source segments, each of
    /// its own length) within the body distance.
    fn gap(&self, contact: &Contact, q: &[f64; 3]) -> f64 {
        let n2 = heading(q[2]);
        let d = Vector2::new(q[0], q[1]);
        let (f1, b1) = (Vector2::new(0.0, 0.5), Vector2::new(0.0, -0.5));
        // Swimmer 2's charges are λ/2 from its centre (λ = 1: 0.5, as for swimmer 1).
        let half = 0.5 * self.parameters().length_ratio;
        let (f2, b2) = (d + n2 * half, d - n2 * half);
        let dc = [f1 - f2, f1 - b2, b1 - f2, b1 - b2]
            .iter()
            .map(|r| r.norm())
            .fold(f64::INFINITY, f64::min);
        let ds = segment_distance(&b1, &f1, &b2, &f2);
        (dc - contact.charge_distance).min(ds - contact.body_distance)
    }
}

#[cfg(test)]
mod tests {
    use super::PairModel;
    use crate::kernel::{Kernel2d, Kernel3d};
    use crate::planar::PlanarPair;

    fn same<P: PairModel>(p: P) {
        for k in 0..2000 {
            let t = k as f64;
            let q = [
                5.0 * (0.37 * t).sin(),
                5.0 * (0.91 * t + 1.0).cos(),
                3.2 * (1.7 * t).sin(),
            ];
            let (f, kin) = p.field_and_kinematics(&q);
            // Bit for bit: the reference is the two separate evaluations.
            assert_eq!(f.map(f64::to_bits), p.field(&q).map(f64::to_bits), "{q:?}");
            assert_eq!(kin, p.kinematics(&q), "{q:?}");
        }
    }

    #[test]
    fn field_and_kinematics_are_the_separate_evaluations() {
        same(PlanarPair::<Kernel3d>::new());
        same(PlanarPair::<Kernel2d>::new());
        same(crate::ring::RingPair {
            model: crate::ring::RingModel::standard(),
        });
    }
}
