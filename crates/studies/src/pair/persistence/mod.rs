//! Which relative equilibria of identical swimmers persist when swimmer 2's speed or
//! length changes a little, and where they go.
//!
//! # Method: Lyapunov–Schmidt reduction along a curve of equilibria
//! For identical swimmers the relative equilibria come in curves Γ = {q(s)}: the
//! Δθ = 0 locus (the cohesion boundary, [`crate::pair::boundary`]) and the in-line
//! line (Δx = 0, Δθ = 0). Along Γ, F(q(s); 1) = 0 and J(s) = ∂F/∂q has rank 2, its
//! kernel spanned by q′(s), its left kernel by ψ(s) (ψᵀJ = 0). With a ratio
//! p = 1 + ε (p = u or λ),
//!
//! ```text
//!   F(q; 1 + ε) = F(q; 1) + ε ∂F/∂p(q; 1) + O(ε²),
//! ```
//!
//! and q(s) + O(ε) is an equilibrium for small ε only if the part of ∂F/∂p outside the
//! range of J vanishes:
//!
//! ```text
//!   M(s) = ψ(s) · ∂F/∂p(q(s); 1) = 0.
//! ```
//!
//! A simple zero s₀ of this Melnikov-type function persists as an isolated
//! equilibrium q(s₀) + O(ε) on both sides of ε = 0 (the implicit function theorem on
//! the reduced equation M(s) + O(ε) = 0); every other point of Γ stops being an
//! equilibrium (S.-N. Chow and J. K. Hale, *Methods of Bifurcation Theory*,
//! Springer 1982, §2.4, the Lyapunov–Schmidt method; the curve is a manifold of
//! equilibria normally non-degenerate away from its branch points).
//!
//! ψ is the cross product of two columns of J (the pair with the largest product),
//! its sign kept continuous along the curve. Zeros of M are bracketed on the samples
//! of the curve and refined by Newton on the pair {F_θ(Δx, Δy, 0) = 0, M = 0} (the
//! in-line line: bisection in Δy). Each predicted point is then checked by Newton on
//! F(q; 1 ± ε) from it, an independent computation, and its equilibria there are
//! reported with their eigenvalues.

mod melnikov;
mod scan;
mod types;

pub use melnikov::{left_null_vector, melnikov};
pub use scan::persistence;
pub use types::{Persistence, PersistenceOptions, Persistent, Perturbed};
