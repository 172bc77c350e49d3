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
//!
//! The same holds for every [`PairModel`] with the reversor R (the vortex-ring pair
//! too), so the map is generic over the model: for the ring pair the boundary curve
//! is not attached to the co-linear line but crosses the side-by-side axis Δy = 0
//! (see `cohesion boundary`).

use crate::dynamics::{Jacobian, Map};
use crate::kernel::Kernel;
use crate::pairmodel::PairModel;
use crate::planar::PlanarPair;

/// G(Δx, Δy) = F_θ(Δx, Δy, 0): zero exactly at the relative equilibria with Δθ = 0.
#[derive(Clone, Copy, Debug)]
pub struct AlignedEquilibria<P> {
    /// The pair model whose field F is used.
    pub pair: P,
}

impl<P: PairModel + Jacobian> AlignedEquilibria<P> {
    /// The aligned-equilibrium map of `pair`.
    pub fn new(pair: P) -> Self {
        AlignedEquilibria { pair }
    }
}

impl<K: Kernel> AlignedEquilibria<PlanarPair<K>> {
    /// The aligned-equilibrium map of the source–sink pair with kernel `K`.
    pub fn source_sink() -> Self {
        AlignedEquilibria {
            pair: PlanarPair::new(),
        }
    }
}

impl<P: PairModel + Jacobian> Map for AlignedEquilibria<P> {
    fn inputs(&self) -> usize {
        2
    }
    fn outputs(&self) -> usize {
        1
    }
    fn eval(&self, x: &[f64], g: &mut [f64]) {
        g[0] = self.pair.field(&[x[0], x[1], 0.0])[2];
    }
    fn jacobian(&self, x: &[f64], jac: &mut [f64]) {
        let mut j = [0.0; 9];
        self.pair.jacobian(0.0, &[x[0], x[1], 0.0], &mut j);
        // Row 2 (F_θ) of the column-major 3 × 3 Jacobian, columns Δx and Δy.
        jac[0] = j[2];
        jac[1] = j[5];
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::kernel::{Kernel2d, Kernel3d};
    use crate::ring::{RingModel, RingPair};

    fn aligned_form<P: PairModel>(pair: &P, dx: f64, dy: f64) {
        let f = pair.field(&[dx, dy, 0.0]);
        let w1 = -f[2] / 2.0;
        let tol = 1e-12 * (1.0 + f[0].abs() + f[1].abs());
        assert!((f[0] - w1 * dy).abs() < tol, "{f:?} at ({dx}, {dy})");
        assert!((f[1] + w1 * dx).abs() < tol, "{f:?} at ({dx}, {dy})");
    }

    #[test]
    fn field_on_the_aligned_plane_is_omega_times_a_fixed_vector() {
        let ring = RingPair {
            model: RingModel::standard(),
        };
        for (dx, dy) in [(0.7, 1.9), (-2.0, 0.3), (3.0, -4.0), (0.2, 2.2), (1.5, 0.0)] {
            aligned_form(&PlanarPair::<Kernel3d>::new(), dx, dy);
            aligned_form(&PlanarPair::<Kernel2d>::new(), dx, dy);
            aligned_form(&ring, dx, dy);
        }
    }

    /// ∂G against central differences of G (independent of the model's Jacobian).
    fn jacobian_matches_differences<P: PairModel + Jacobian>(pair: P, tol: f64) {
        let g = AlignedEquilibria::new(pair);
        for x in [[0.7, 1.9], [-2.0, 0.3], [1.2, -0.4]] {
            let mut jac = [0.0; 2];
            g.jacobian(&x, &mut jac);
            for k in 0..2 {
                let h = 1e-5;
                let (mut p, mut m) = (x, x);
                p[k] += h;
                m[k] -= h;
                let (mut gp, mut gm) = ([0.0], [0.0]);
                g.eval(&p, &mut gp);
                g.eval(&m, &mut gm);
                let fd = (gp[0] - gm[0]) / (2.0 * h);
                assert!(
                    (jac[k] - fd).abs() < tol * (1.0 + fd.abs()),
                    "{jac:?} vs {fd} at {x:?}"
                );
            }
        }
    }

    #[test]
    fn locus_jacobian_matches_differences() {
        jacobian_matches_differences(PlanarPair::<Kernel3d>::new(), 1e-7);
        jacobian_matches_differences(PlanarPair::<Kernel2d>::new(), 1e-7);
        jacobian_matches_differences(
            RingPair {
                model: RingModel::standard(),
            },
            1e-6,
        );
    }
}
