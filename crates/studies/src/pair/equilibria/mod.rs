//! Relative equilibria of the reduced planar pair field F(Δx, Δy, Δθ) = 0.
//!
//! # The complete search ([`search`])
//!
//! In the box |Δx| ≤ X, |Δy| ≤ Y, Δθ ∈ (−π, π] (default X = Y = 5):
//!
//! 1. **Isolated roots** ([`roots`]): damped Newton from every point of a seed grid
//!    not in contact, on F and then (unless that found a new root) on the deflated
//!    field M(q) F(q), M(q) = Π_r (|q − r|^(−p) + σ) over the isolated roots r found
//!    so far (Farrell, Birkisson & Funke, SIAM J. Sci. Comput. 37, 2015); duplicates merged within `merge_tol`; roots in contact
//!    (`PairModel::gap` ≤ 0) or outside the box discarded and counted. Each with the
//!    eigenvalues of ∂F/∂q, its type and its residual.
//! 2. **Families** ([`trace`], [`corrector`]): a converged point where ∂F/∂q is
//!    rank-deficient lies on a curve of equilibria (for identical swimmers the
//!    Δθ = 0 locus F = ω₁(Δy, −Δx, −2) = 0, paper eqs. 13–14, and the in-line line
//!    Δx = Δθ = 0). It is traced by pseudo-arclength continuation (tangent: the
//!    null vector) both ways to the box's edge, contact or a branch point; later
//!    points within `absorb_tol` of a traced family are absorbed into it.
//! 3. **Stability along families** ([`changes`], [`spectrum`]): the eigenvalues at
//!    every sample; every change of type located by Brent's method along the curve
//!    on the test functions c₂ (a second zero eigenvalue; a branch point where
//!    another family or root meets it), τ (Hopf-like) or τ² − 4c₂ (node ↔ focus).
//! 4. **Refinement** ([`search`]): the same pass ([`pass`]) on the seed grid refined
//!    by 2 per axis, its new roots and families added, repeated until a level finds
//!    nothing new (complete at that refinement) or `max_refinements` or the budget
//!    is reached (not shown complete); the verdict says which.
//!
//! What this guarantees and does not: `docs/methods.md`, "Relative equilibria: the
//! complete search".
//!
//! # The list of the symmetric sets ([`legacy`])
//!
//! The list of `cohesion report`, the demo and `cohesion.equilibria` (Python):
//! isolated equilibria and representatives of the continua of identical swimmers
//! (and the vortex-ring pair, which the complete search does not cover).

pub mod changes;
pub mod corrector;
pub mod crossings;
pub mod field;
pub mod kinds;
pub mod legacy;
pub mod options;
pub mod pass;
pub mod roots;
pub mod search;
pub mod spectrum;
pub mod trace;
pub mod types;

pub use field::{PairField, SearchField};
pub use kinds::{Equilibrium, EquilibriumKind};
pub use legacy::{MEMBER_RESIDUAL, equilibria, find, find_pair, isolated, member};
pub use options::SearchOptions;
pub use search::{search, search_model, search_pair};
pub use types::{
    ChangeKind, ChangePoint, Coverage, Crossing, Family, FamilyEnd, FamilyPoint, Refinement, Root,
    Search,
};
