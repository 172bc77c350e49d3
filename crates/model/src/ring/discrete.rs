//! The discretised ring pair: the reference that the closed-form model replaced.
//!
//! Each ring is M material points with tangent elements; the velocity one ring
//! induces at a point of the other is the M-term cut-off Biot–Savart sum
//! ([`RingModel::discrete_velocity`]), the rigid motion is fitted over the M points of
//! the receiving ring (an O(M²) double sum per pair), and Γ is calibrated so that the
//! *discretised* isolated ring moves at U = 1. This was the ring model before the
//! closed form (M = 64); it converges to [`RingPair`] as M → ∞ and is
//! kept to measure that convergence and the speed-up (`crates/model/tests/ring.rs`,
//! `cargo bench -p cohesion-model --bench fields`).

use nalgebra::{Vector2, Vector3};

use super::model::{CoreModel, RingModel};
use super::pair::RingPair;
use crate::contact::Contact;
use crate::dynamics::VectorField;
use crate::error::ModelError;
use crate::pairmodel::PairModel;
use crate::planar::PairKinematics;

/// The planar pair of discretised rings, in the reduced coordinates of
/// [`RingPair`].
#[derive(Clone, Copy, Debug)]
pub struct DiscreteRingPair {
    /// The ring model, with Γ calibrated on the M-point ring.
    pub model: RingModel,
}

impl DiscreteRingPair {
    /// M points, core δ: Γ set so that the discretised isolated ring moves at U = 1.
    pub fn new(points: usize, core: f64, core_model: CoreModel) -> Result<Self, ModelError> {
        let mut model = RingModel::new(points, core, core_model)?;
        model.circulation = 1.0;
        model.circulation = 1.0 / discrete_self_speed(&model);
        Ok(DiscreteRingPair { model })
    }

    /// Body-frame kinematics of the discretised pair at q.
    pub fn kinematics(&self, q: &[f64; 3]) -> PairKinematics {
        let (s, c) = q[2].sin_cos();
        let rings = [
            (Vector3::zeros(), Vector3::y()),
            (Vector3::new(q[0], q[1], 0.0), Vector3::new(-s, c, 0.0)),
        ];
        let pts: Vec<_> = rings.iter().map(|(c, n)| self.model.points(c, n)).collect();
        let mut motion = [(Vector2::zeros(), 0.0); 2];
        for i in 0..2 {
            let (c, n) = rings[i];
            let y: Vec<Vector3<f64>> = pts[i].iter().map(|p| p.0).collect();
            let u: Vec<Vector3<f64>> = y
                .iter()
                .map(|p| self.model.discrete_velocity(&pts[1 - i], p))
                .collect();
            let (v, omega) = RingModel::rigid_fit(&c, &y, &u);
            motion[i] = (Vector2::new(v.x + n.x, v.y + n.y), omega.z);
        }
        PairKinematics {
            v1: motion[0].0,
            v2: motion[1].0,
            omega1: motion[0].1,
            omega2: motion[1].1,
        }
    }

    /// F(q) from the discretised two-ring field.
    pub fn field(&self, q: &[f64; 3]) -> [f64; 3] {
        let k = self.kinematics(q);
        let dv = k.v2 - k.v1;
        [
            dv.x + k.omega1 * q[1],
            dv.y - k.omega1 * q[0],
            k.omega2 - k.omega1,
        ]
    }
}

impl VectorField for DiscreteRingPair {
    fn dim(&self) -> usize {
        3
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        dxdt.copy_from_slice(&self.field(&[x[0], x[1], x[2]]));
    }
}

/// The discretised pair classifies like the closed-form one (same name, same contact).
impl PairModel for DiscreteRingPair {
    fn name(&self) -> &'static str {
        "ring"
    }
    fn field(&self, q: &[f64; 3]) -> [f64; 3] {
        DiscreteRingPair::field(self, q)
    }
    fn kinematics(&self, q: &[f64; 3]) -> PairKinematics {
        DiscreteRingPair::kinematics(self, q)
    }
    fn gap(&self, contact: &Contact, q: &[f64; 3]) -> f64 {
        RingPair { model: self.model }.gap(contact, q)
    }
}

/// The speed along its normal of the isolated M-point ring (at the model's Γ): the
/// mean over its points of the velocity it induces there.
pub fn discrete_self_speed(model: &RingModel) -> f64 {
    let (c, n) = (Vector3::zeros(), Vector3::z());
    let pts = model.points(&c, &n);
    pts.iter()
        .map(|(y, _)| model.discrete_velocity(&pts, y).dot(&n))
        .sum::<f64>()
        / pts.len() as f64
}
