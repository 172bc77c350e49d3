//! The reduced planar field of a pair of rings whose normals lie in the plane of
//! motion, and its Jacobian by forward-mode differentiation of the same code.
//!
//! Conventions of [`crate::planar`]: ring 1 at the origin moving along +y, ring 2 at
//! (Δx, Δy) with normal (−sin Δθ, cos Δθ). With the rings' velocities **vᵢ** = **n**ᵢ + **V**ᵢ
//! and angular velocities ωᵢ (about the normal of the plane, [`super`]), the
//! rotating-frame kinematics of the source–sink pair give
//! dd/dt = **v**₂ − **v**₁ − ω₁ J**d**, dΔθ/dt = ω₂ − ω₁.
//!
//! Both rings are symmetric about the plane of motion, so the velocity at the material
//! point at −φ is the mirror image of that at φ: the means run over the points
//! 0 ≤ φⱼ ≤ π with weights 1 (in the plane) and 2 (off it), M/2 + 1 closed-form
//! evaluations per ring (M from the distance of the rings, [`RingModel::fit_points`]),
//! and the moment of the fit is along the plane's normal:
//! ω = (2/(Ma²)) Σⱼ (**r**ⱼ × (**u**ⱼ − **V**))_z.

use super::model::RingModel;
use super::quadrature::circle;
use super::velocity::{Filament, V3};
use crate::PairKinematics;
use crate::contact::{Contact, segment_distance};
use crate::dual::{Dual, Real};
use crate::dynamics::{Jacobian, VectorField};
use crate::pairmodel::PairModel;
use crate::planar::{heading, perp};
use nalgebra::Vector2;

/// The reduced planar field F(Δx, Δy, Δθ) of a pair of vortex rings ([`crate::ring`]).
#[derive(Clone, Copy, Debug)]
pub struct RingPair {
    /// The ring model.
    pub model: RingModel,
}

/// In-plane velocity and angular velocity of one ring.
struct Motion<T> {
    v: [T; 2],
    omega: T,
}

/// A ring of the planar pair: centre, normal and in-plane axis e₁ (e₂ = ẑ).
struct PlanarRing<T> {
    c: V3<T>,
    n: V3<T>,
    e1: V3<T>,
}

impl RingPair {
    /// The fitted motion of `receiver` in the flow of the continuous ring `source`.
    /// L_z = Σⱼ wⱼ (**r**ⱼ × **u**ⱼ)_z, since Σⱼ wⱼ **r**ⱼ = 0 removes **V** from the moment.
    fn motion<T: Real>(
        &self,
        f: &Filament,
        receiver: &PlanarRing<T>,
        source: &PlanarRing<T>,
    ) -> Motion<T> {
        let d = [source.c[0] - receiver.c[0], source.c[1] - receiver.c[1]];
        let m = self.model.fit_points(d[0].value().hypot(d[1].value()));
        let a = self.model.radius;
        let zero = T::constant(0.0);
        let (mut v, mut lz) = ([zero, zero], zero);
        for (j, &(c, s)) in circle(m)[..=m / 2].iter().enumerate() {
            let w = if j == 0 || j == m / 2 { 1.0 } else { 2.0 };
            let r = [receiver.e1[0] * (a * c), receiver.e1[1] * (a * c)];
            let y = [
                receiver.c[0] + r[0],
                receiver.c[1] + r[1],
                T::constant(a * s),
            ];
            let u = f.velocity(source.c, source.n, y);
            v = [v[0] + u[0] * w, v[1] + u[1] * w];
            lz = lz + (r[0] * u[1] - r[1] * u[0]) * w;
        }
        let inv = 1.0 / m as f64;
        Motion {
            v: [v[0] * inv + receiver.n[0], v[1] * inv + receiver.n[1]],
            omega: lz * (2.0 * inv / (a * a)),
        }
    }

    /// F(q) over any [`Real`]: f64 for the field, duals for its Jacobian.
    fn reduced<T: Real>(&self, q: [T; 3]) -> [T; 3] {
        Self::from_motions(q, &self.motions(q))
    }

    /// F(q) from the rings' motions at q.
    fn from_motions<T: Real>(q: [T; 3], k: &(Motion<T>, Motion<T>)) -> [T; 3] {
        let dv = [k.1.v[0] - k.0.v[0], k.1.v[1] - k.0.v[1]];
        [
            dv[0] + k.0.omega * q[1],
            dv[1] - k.0.omega * q[0],
            k.1.omega - k.0.omega,
        ]
    }

    /// The motions of rings 1 and 2 at q.
    fn motions<T: Real>(&self, q: [T; 3]) -> (Motion<T>, Motion<T>) {
        let (zero, one) = (T::constant(0.0), T::constant(1.0));
        let (s, c) = q[2].sin_cos();
        let first = PlanarRing {
            c: [zero; 3],
            n: [zero, one, zero],
            e1: [-one, zero, zero],
        };
        let second = PlanarRing {
            c: [q[0], q[1], zero],
            n: [-s, c, zero],
            e1: [-c, -s, zero],
        };
        let f = self.model.filament();
        (
            self.motion(&f, &first, &second),
            self.motion(&f, &second, &first),
        )
    }

    /// Body-frame kinematics of the ring pair at q.
    pub fn kinematics(&self, q: &[f64; 3]) -> PairKinematics {
        Self::kinematics_of(&self.motions(*q))
    }

    /// F(q) and the kinematics at q from one evaluation of the rings' motions.
    pub fn field_and_kinematics(&self, q: &[f64; 3]) -> ([f64; 3], PairKinematics) {
        let k = self.motions(*q);
        (Self::from_motions(*q, &k), Self::kinematics_of(&k))
    }

    /// The kinematics from the rings' motions.
    fn kinematics_of((m1, m2): &(Motion<f64>, Motion<f64>)) -> PairKinematics {
        PairKinematics {
            v1: Vector2::new(m1.v[0], m1.v[1]),
            v2: Vector2::new(m2.v[0], m2.v[1]),
            omega1: m1.omega,
            omega2: m2.omega,
        }
    }

    /// F(q).
    pub fn field(&self, q: &[f64; 3]) -> [f64; 3] {
        self.reduced(*q)
    }

    /// F(q) and its Jacobian ∂Fᵢ/∂qⱼ (row-major), exact to round-off: the same code
    /// evaluated on dual numbers ([`crate::dual`]).
    pub fn field_and_jacobian(&self, q: &[f64; 3]) -> ([f64; 3], [[f64; 3]; 3]) {
        let d = self.reduced(std::array::from_fn(|k| Dual::<3>::variable(q[k], k)));
        (d.map(|x| x.v), d.map(|x| x.d))
    }
}

impl VectorField for RingPair {
    fn dim(&self) -> usize {
        3
    }
    fn eval(&self, _t: f64, x: &[f64], dxdt: &mut [f64]) {
        dxdt.copy_from_slice(&self.field(&[x[0], x[1], x[2]]));
    }
}

/// The analytic Jacobian (forward-mode differentiation of the closed-form field).
impl Jacobian for RingPair {
    fn jacobian(&self, _t: f64, x: &[f64], jac: &mut [f64]) {
        let (_, j) = self.field_and_jacobian(&[x[0], x[1], x[2]]);
        for (i, row) in j.iter().enumerate() {
            for (k, v) in row.iter().enumerate() {
                jac[i + 3 * k] = *v;
            }
        }
    }
}

impl PairModel for RingPair {
    fn name(&self) -> &'static str {
        "ring"
    }
    fn field(&self, q: &[f64; 3]) -> [f64; 3] {
        RingPair::field(self, q)
    }
    fn kinematics(&self, q: &[f64; 3]) -> PairKinematics {
        RingPair::kinematics(self, q)
    }
    fn field_and_kinematics(&self, q: &[f64; 3]) -> ([f64; 3], PairKinematics) {
        RingPair::field_and_kinematics(self, q)
    }
    /// A ring whose normal lies in the plane of motion meets the plane in its diameter
    /// perpendicular to the normal, with the two vortex cores at its ends; the rings
    /// touch when their cores come within the charge distance or their discs (closest
    /// along those diameters, by the symmetry about the plane) within the body distance.
    fn gap(&self, contact: &Contact, q: &[f64; 3]) -> f64 {
        let a = self.model.radius;
        let (t1, t2) = (perp(&Vector2::new(0.0, 1.0)), perp(&heading(q[2])));
        let d = Vector2::new(q[0], q[1]);
        let (p1, m1) = (t1 * a, -t1 * a);
        let (p2, m2) = (d + t2 * a, d - t2 * a);
        let dc = [p1 - p2, p1 - m2, m1 - p2, m1 - m2]
            .iter()
            .map(|r| r.norm())
            .fold(f64::INFINITY, f64::min);
        let ds = segment_distance(&m1, &p1, &m2, &p2);
        (dc - contact.charge_distance).min(ds - contact.body_distance)
    }
}
