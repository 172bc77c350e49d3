//! Symmetries of the swimmer dynamics.
//!
//! # The N-swimmer field (flat state, `D` dimensions)
//! * Euclidean equivariance: a translation **x**ᵢ → **x**ᵢ + **a** leaves the field
//!   unchanged; an orthogonal map Q (rotation or reflection) acts as
//!   (**x**ᵢ, **n**ᵢ) → (Q**x**ᵢ, Q**n**ᵢ) and f(Qs) = Q f(s). Both follow from
//!   u(Q**r**) = Q u(**r**) and from the field depending on differences only.
//! * Exchange of identical swimmers: a permutation of the swimmers commutes with f.
//! * Time reversal T: (**x**ᵢ, **n**ᵢ) → (**x**ᵢ, −**n**ᵢ) swaps every source with its
//!   sink, and f(Ts) = −T f(s): T is a *reversor*.
//!
//! # The reduced planar field q = (Δx, Δy, Δθ)
//! * Mirror M(q) = (−Δx, Δy, −Δθ), reflection in swimmer 1's axis: F(Mq) = M F(q).
//! * Time reversal T(q) = (−Δx, −Δy, Δθ) (T above followed by the half turn that
//!   restores swimmer 1 to +y): F(Tq) = −T F(q).
//! * Exchange E(q) = (−R(−Δθ)**d**, −Δθ), swimmer 2 as the reference: a nonlinear
//!   symmetry, F(E q) = DE(q) F(q).
//! * Reversor R = E∘T, R(q) = (R(−Δθ)**d**, −Δθ): F(Rq) = −DR(q) F(q). Its fixed set
//!   is the plane Δθ = 0, so an orbit leaving Δθ = 0 and returning to it is periodic
//!   (used for symmetric relative periodic orbits).
//!
//! Here R(φ) is the counter-clockwise rotation by φ and **d** = (Δx, Δy).

use nalgebra::{SMatrix, SVector};

use crate::dynamics::Involution;

/// Translates every swimmer of a flat state by `a`.
pub fn translate<const D: usize>(x: &[f64], a: &SVector<f64, D>) -> Vec<f64> {
    let mut y = x.to_vec();
    for c in y.chunks_exact_mut(2 * D) {
        for k in 0..D {
            c[k] += a[k];
        }
    }
    y
}

/// Applies an orthogonal map `q` (rotation or reflection) to positions and
/// orientations of a flat state.
pub fn transform<const D: usize>(x: &[f64], q: &SMatrix<f64, D, D>) -> Vec<f64> {
    let mut y = x.to_vec();
    for c in y.chunks_exact_mut(2 * D) {
        let p = q * SVector::<f64, D>::from_column_slice(&c[..D]);
        let n = q * SVector::<f64, D>::from_column_slice(&c[D..]);
        c[..D].copy_from_slice(p.as_slice());
        c[D..].copy_from_slice(n.as_slice());
    }
    y
}

/// Reorders the swimmers: swimmer `k` of the result is swimmer `perm[k]` of `x`.
pub fn permute<const D: usize>(x: &[f64], perm: &[usize]) -> Vec<f64> {
    let s = 2 * D;
    perm.iter()
        .flat_map(|&p| x[p * s..(p + 1) * s].iter().copied())
        .collect()
}

/// Time reversal of a flat state: every orientation flipped, n → −n.
pub fn time_reverse<const D: usize>(x: &[f64]) -> Vec<f64> {
    let mut y = x.to_vec();
    for c in y.chunks_exact_mut(2 * D) {
        c[D..].iter_mut().for_each(|v| *v = -*v);
    }
    y
}

#[inline]
fn rotate(phi: f64, x: f64, y: f64) -> (f64, f64) {
    let (s, c) = phi.sin_cos();
    (c * x - s * y, s * x + c * y)
}

/// Mirror of the reduced planar state: (Δx, Δy, Δθ) → (−Δx, Δy, −Δθ).
pub fn mirror(q: [f64; 3]) -> [f64; 3] {
    [-q[0], q[1], -q[2]]
}

/// Time reversal of the reduced planar state: (Δx, Δy, Δθ) → (−Δx, −Δy, Δθ).
pub fn time_reversal(q: [f64; 3]) -> [f64; 3] {
    [-q[0], -q[1], q[2]]
}

/// Exchange of the two swimmers in reduced coordinates: (−R(−Δθ)**d**, −Δθ).
pub fn exchange(q: [f64; 3]) -> [f64; 3] {
    let (x, y) = rotate(-q[2], q[0], q[1]);
    [-x, -y, -q[2]]
}

/// The reversor E∘T of the reduced planar field: (R(−Δθ)**d**, −Δθ). Fixed set Δθ = 0.
pub fn reversor(q: [f64; 3]) -> [f64; 3] {
    exchange(time_reversal(q))
}

/// The reversors of the reduced planar field whose fixed sets are two-dimensional,
/// the sections on which symmetric periodic orbits are found.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum FixedSet {
    /// R = E∘T ([`reversor`]): Fix(R) = {Δθ ∈ 2πℤ}.
    R,
    /// M∘R ([`mirror`] after R): Fix(M∘R) = {Δx cos(Δθ/2) + Δy sin(Δθ/2) = 0}.
    MR,
}

impl FixedSet {
    /// σ(q) with its gradient: the fixed set is {σ = 0}, σ = sin(Δθ/2) for R and
    /// Δx cos(Δθ/2) + Δy sin(Δθ/2) for M∘R.
    pub fn sigma(self, q: &[f64]) -> (f64, [f64; 3]) {
        let (sn, cs) = (0.5 * q[2]).sin_cos();
        match self {
            FixedSet::R => (sn, [0.0, 0.0, 0.5 * cs]),
            FixedSet::MR => (
                q[0] * cs + q[1] * sn,
                [cs, sn, 0.5 * (-q[0] * sn + q[1] * cs)],
            ),
        }
    }

    /// A unit tangent of the fixed set through q at fixed Δθ: Δx for R, along the line
    /// Δx cos(Δθ/2) + Δy sin(Δθ/2) = 0 for M∘R.
    pub fn tangent(self, q: &[f64]) -> [f64; 3] {
        match self {
            FixedSet::R => [1.0, 0.0, 0.0],
            FixedSet::MR => {
                let (sn, cs) = (0.5 * q[2]).sin_cos();
                [-sn, cs, 0.0]
            }
        }
    }

    /// The reversor itself.
    pub fn apply(self, q: [f64; 3]) -> [f64; 3] {
        match self {
            FixedSet::R => reversor(q),
            FixedSet::MR => mirror(reversor(q)),
        }
    }
}

macro_rules! reduced_involution {
    ($(#[$doc:meta])* $name:ident, $f:ident) => {
        $(#[$doc])*
        #[derive(Clone, Copy, Debug, Default)]
        pub struct $name;
        impl Involution for $name {
            fn apply(&self, x: &[f64], out: &mut [f64]) {
                out.copy_from_slice(&$f([x[0], x[1], x[2]]));
            }
        }
    };
}

reduced_involution!(
    /// [`mirror`] as an [`Involution`] (a symmetry).
    Mirror,
    mirror
);
reduced_involution!(
    /// [`time_reversal`] as an [`Involution`] (a reversor).
    TimeReversal,
    time_reversal
);
reduced_involution!(
    /// [`exchange`] as an [`Involution`] (a symmetry).
    Exchange,
    exchange
);
reduced_involution!(
    /// [`reversor`] as an [`Involution`] (a reversor with fixed set Δθ = 0).
    Reversor,
    reversor
);

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reduced_maps_are_involutions() {
        let q = [0.7, -1.3, 0.4];
        for f in [mirror, time_reversal, exchange, reversor] {
            let b = f(f(q));
            for k in 0..3 {
                assert!((b[k] - q[k]).abs() < 1e-14);
            }
        }
    }

    #[test]
    fn reversor_fixes_the_aligned_plane() {
        let q = [0.7, -1.3, 0.0];
        assert_eq!(reversor(q), q);
    }

    #[test]
    fn fixed_sets_are_fixed_by_their_reversors() {
        // Points with σ = 0 are fixed; σ's gradient matches central differences.
        for set in [FixedSet::R, FixedSet::MR] {
            for (th, y) in [(0.0, -1.3), (0.9, 0.4), (-2.1, 2.0)] {
                let q = match set {
                    FixedSet::R => [0.7, y, 0.0],
                    FixedSet::MR => {
                        let t = set.tangent(&[0.0, 0.0, th]);
                        [y * t[0], y * t[1], th]
                    }
                };
                assert!(set.sigma(&q).0.abs() < 1e-15);
                let r = set.apply(q);
                for k in 0..3 {
                    assert!((r[k] - q[k]).abs() < 1e-14, "{set:?} {q:?} -> {r:?}");
                }
                let (s0, g) = set.sigma(&[0.3, -0.8, th]);
                for k in 0..3 {
                    let mut p = [0.3, -0.8, th];
                    p[k] += 1e-6;
                    let mut m = [0.3, -0.8, th];
                    m[k] -= 1e-6;
                    let fd = (set.sigma(&p).0 - set.sigma(&m).0) / 2e-6;
                    assert!(
                        (fd - g[k]).abs() < 1e-8,
                        "{set:?} d{k}: {fd} vs {} ({s0})",
                        g[k]
                    );
                }
            }
        }
    }
}
