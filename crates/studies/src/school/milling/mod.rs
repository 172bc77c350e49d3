//! Hydrodynamic milling: a ring of N identical swimmers chasing each other round a
//! circle, as a relative equilibrium of the N-swimmer field in the co-rotating frame.
//!
//! The ring: swimmer k at angle φ_k = 2πk/N on the circle of radius R, its heading
//! tilted by ψ from the tangent towards the centre (swimmer 1, k = 0, at (R, 0)
//! with n₀ = (−sin ψ, cos ψ)); the N-fold symmetry makes every swimmer's velocity the
//! rotated copy of swimmer 1's, so the ring turns rigidly at Ω iff swimmer 1 has no
//! radial velocity and turns at the rate its tangential speed carries it round:
//!
//! ```text
//!   G(R, ψ) = (v₀ₓ, v₀ᵧ − ω₀ R) = 0,     Ω = ω₀,  period T = 2π/Ω,
//! ```
//!
//! solved by Newton's method (`cohesion_analysis::newton`, central-difference
//! Jacobian of G). Stability: the eigenvalues of the Jacobian of the field in the
//! co-rotating frame, F(x) − Ω J x (central differences), at the ring. Each
//! eigenvector is sorted by its symmetry: the cyclic shift S (swimmer k → k + 1 with
//! every vector rotated by 2π/N) commutes with the linearisation, so eigenvectors are
//! Bloch modes S v = e^{2πi m/N} v; m = 0 keeps the ring's symmetry, m ≠ 0 breaks it.
//! The rotation of the whole ring gives λ = 0 (m = 0), the translations λ = ±iΩ
//! (m = ±1), and each swimmer's |n| a zero (conserved).

mod ring;
mod stability;
mod table;

pub use ring::{Milling, ring_state, solve};
pub use stability::stability_of;
pub use table::{MillingFailure, MillingOptions, MillingTable, milling};
