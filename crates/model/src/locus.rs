//! The locus of relative equilibria at Δθ = 0 (the cohesion boundary of the paper,
//! eqs. 13–14) as a well-posed continuation problem.
//!
//! On the aligned plane Δθ = 0 the reversor R (fixed set Δθ = 0) forces
//! V₁ = V₂ and ω₂ = −ω₁ (see `planar`), so the reduced field is
//!
//! ```text
//!   F(Δx, Δy, 0) = ω₁(Δx, Δy) · (Δy, −Δx, −2).
//! ```
//!
//! Its equilibria there are the zero set of the single function ω₁, i.e. of
//! G(Δx, Δy) = F_θ(Δx, Δy, 0) = −2ω₁: a curve in the plane, regular except where two
//! branches cross. On that curve the 3 × 3 Jacobian of F has rank at most 2 (a
//! continuum of equilibria), so Newton's method on F itself is singular there, while
//! G: ℝ² → ℝ¹ is exactly the problem pseudo-arclength continuation solves.
//!
//! Since ω₁ = Δx · h(Δx, Δy) with h the paper's bracket, the zero set is the
//! co-linear line Δx = 0 (in-line relative equilibria) together with the boundary
//! curve h = 0; they cross at branch points on the line Δx = 0.

use std::marker::PhantomData;

use crate::dynamics::Map;
use crate::kernel::Kernel;
use crate::planar::PlanarPair;

/// G(Δx, Δy) = F_θ(Δx, Δy, 0): zero exactly at the relative equilibria with Δθ = 0.
#[derive(Clone, Copy, Debug, Default)]
pub struct AlignedEquilibria<K: Kernel> {
    _kernel: PhantomData<K>,
}

impl<K: Kernel> AlignedEquilibria<K> {
    /// The aligned-equilibrium map for kernel `K`.
    pub fn new() -> Self {
        AlignedEquilibria {
            _kernel: PhantomData,
        }
    }
}

impl<K: Kernel> Map for AlignedEquilibria<K> {
    fn inputs(&self) -> usize {
        2
    }
    fn outputs(&self) -> usize {
        1
    }
    fn eval(&self, x: &[f64], g: &mut [f64]) {
        g[0] = PlanarPair::<K>::new().field(&[x[0], x[1], 0.0])[2];
    }
    fn jacobian(&self, x: &[f64], jac: &mut [f64]) {
        let (_, j) = PlanarPair::<K>::new().field_and_jacobian(&[x[0], x[1], 0.0]);
        jac[0] = j[2][0];
        jac[1] = j[2][1];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::{Kernel2d, Kernel3d};

    fn aligned_form<K: Kernel>(dx: f64, dy: f64) {
        let f = PlanarPair::<K>::new().field(&[dx, dy, 0.0]);
        let w1 = -f[2] / 2.0;
        assert!((f[0] - w1 * dy).abs() < 1e-12 * (1.0 + f[0].abs()));
        assert!((f[1] + w1 * dx).abs() < 1e-12 * (1.0 + f[1].abs()));
    }

    #[test]
    fn field_on_the_aligned_plane_is_omega_times_a_fixed_vector() {
        for (dx, dy) in [(0.7, 1.9), (-2.0, 0.3), (3.0, -4.0), (0.2, 2.2)] {
            aligned_form::<Kernel3d>(dx, dy);
            aligned_form::<Kernel2d>(dx, dy);
        }
    }
}
