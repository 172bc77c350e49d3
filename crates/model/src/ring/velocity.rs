//! The velocity that a continuous, cut-off vortex ring induces, in closed form.
//!
//! In the ring's frame (centre **c**, unit normal **n**, radius a), a field point
//! **x** has height z = (**x** − **c**)·**n** and axial offset **ρ** = **x** − **c** − z**n**
//! (ρ = |**ρ**|). The ring's points are **y**(φ) = **c** + a(cos φ **e**₁ + sin φ **e**₂) with
//! tangent a **e**_φ dφ, and the cut-off Biot–Savart integral
//!
//! ```text
//!   u(x) = −Γ/(4π) ∮ (x − y) × dy / (|x − y|² + μ²)^{3/2}
//! ```
//!
//! has the integrand a dφ (−z cos φ **ρ̂** − z sin φ **ρ̂**⊥ + (ρ cos φ − a) **n**) /
//! (A − B cos φ)^{3/2}, A = ρ² + a² + z² + μ², B = 2aρ. The **ρ̂**⊥ part integrates
//! to zero and, with the integrals I₀ and J₁ of [`super::integrals`],
//!
//! ```text
//!   u(x) = Γa²/(4π) [ 2z J₁ ρ + (I₀ − 2ρ² J₁) n ].
//! ```
//!
//! This is the Stokes stream function of a circular filament written out for the
//! velocity (H. Lamb, *Hydrodynamics*, 6th ed., §161; P. G. Saffman, *Vortex
//! Dynamics*, CUP 1992, §3.2), with z² + μ² in place of z² in the distance: the
//! Rosenhead–Moore cut-off (Saffman §11.2) that the discretised ring uses too, so
//! the two agree as the number of points grows, in the core as well as outside.

use super::integrals::ring_integrals;
use crate::dual::Real;

/// A 3-vector of [`Real`]s.
pub type V3<T> = [T; 3];

/// a + b.
pub fn add<T: Real>(a: V3<T>, b: V3<T>) -> V3<T> {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

/// a − b.
pub fn sub<T: Real>(a: V3<T>, b: V3<T>) -> V3<T> {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

/// s a.
pub fn scale<T: Real>(a: V3<T>, s: T) -> V3<T> {
    [a[0] * s, a[1] * s, a[2] * s]
}

/// a · b.
pub fn dot<T: Real>(a: V3<T>, b: V3<T>) -> T {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

/// a × b.
pub fn cross<T: Real>(a: V3<T>, b: V3<T>) -> V3<T> {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// A continuous ring of radius `radius`, cut-off `cutoff` and circulation
/// `circulation`: the parameters of the closed-form velocity.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Filament {
    /// Radius a.
    pub radius: f64,
    /// Cut-off μ.
    pub cutoff: f64,
    /// Circulation Γ.
    pub circulation: f64,
}

impl Filament {
    /// The velocity at `x` induced by the ring with centre `c` and unit normal `n`.
    pub fn velocity<T: Real>(&self, c: V3<T>, n: V3<T>, x: V3<T>) -> V3<T> {
        let r = sub(x, c);
        let z = dot(r, n);
        let rho = sub(r, scale(n, z));
        let rho2 = dot(rho, rho);
        let a = self.radius;
        let (i0, j1) = ring_integrals(rho2, z * z, a, self.cutoff * self.cutoff);
        let k = self.circulation * a * a / (4.0 * std::f64::consts::PI);
        let radial = z * j1 * (2.0 * k);
        let axial = (i0 - rho2 * j1 * 2.0) * k;
        add(scale(rho, radial), scale(n, axial))
    }

    /// The speed of the ring along its normal at its own centre line (ρ = a, z = 0):
    /// the self-induced speed of the continuous ring, Γ/(4πa)(ln(8a/μ) − 1) + O(μ²)
    /// (Saffman §11.2).
    pub fn self_speed(&self) -> f64 {
        let x = [self.radius, 0.0, 0.0];
        self.velocity([0.0; 3], [0.0, 0.0, 1.0], x)[2]
    }
}
