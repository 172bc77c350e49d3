//! Reconstruction of the lab-frame motion of a planar pair from the reduced field.
//!
//! The reduced state q = (Δx, Δy, Δθ) lives in swimmer 1's body frame. With swimmer
//! 1's lab heading θ₁ and centre **X**₁, the lab-frame motion follows from the body-frame
//! kinematics ([`PairKinematics`](crate::PairKinematics)):
//!
//! ```text
//!   dθ₁/dt = ω₁(q),     d**X**₁/dt = R(θ₁) **v**₁(q),
//!   **X**₂ = **X**₁ + R(θ₁) **d**,   θ₂ = θ₁ + Δθ,
//! ```
//!
//! R(θ) the counter-clockwise rotation (the reconstruction equation of a system with
//! symmetry group SE(2); e.g. Marsden & Ratiu, *Introduction to Mechanics and
//! Symmetry*, or Rowley & Marsden, Physica D 2000, §2). Over one period T of a
//! relative periodic orbit, the group element (θ₁(T) − θ₁(0), **X**₁(T) − **X**₁(0)) is
//! its drift: a translation for braids, a rotation for orbits.

use crate::dynamics::VectorField;
use crate::pairmodel::PairModel;

/// The reduced pair field extended by swimmer 1's lab heading and position:
/// state `[Δx, Δy, Δθ, θ₁, X₁, Y₁]`.
#[derive(Clone, Copy, Debug, Default)]
pub struct ReconstructedPair<P: PairModel> {
    field: P,
}

impl<P: PairModel> ReconstructedPair<P> {
    /// The extended field of the pair model `field`.
    pub fn new(field: P) -> Self {
        ReconstructedPair { field }
    }
}

/// Lab-frame centres and headings `(X₁, Y₁, θ₁, X₂, Y₂, θ₂)` of an extended state
/// `[Δx, Δy, Δθ, θ₁, X₁, Y₁]`.
pub fn lab(x: &[f64]) -> [f64; 6] {
    {
        let (s, c) = x[3].sin_cos();
        [
            x[4],
            x[5],
            x[3],
            x[4] + c * x[0] - s * x[1],
            x[5] + s * x[0] + c * x[1],
            x[3] + x[2],
        ]
    }
}

impl<P: PairModel> VectorField for ReconstructedPair<P> {
    fn dim(&self) -> usize {
        6
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        let q = [x[0], x[1], x[2]];
        let (f, k) = self.field.field_and_kinematics(&q);
        dxdt[..3].copy_from_slice(&f);
        let (s, c) = x[3].sin_cos();
        dxdt[3] = k.omega1;
        dxdt[4] = c * k.v1.x - s * k.v1.y;
        dxdt[5] = s * k.v1.x + c * k.v1.y;
    }
}
