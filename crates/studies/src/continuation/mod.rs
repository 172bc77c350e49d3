//! Continuation of a pair's relative equilibria and relative periodic orbits in a
//! physical parameter: swimmer 2's speed ratio u or length ratio λ
//! ([`crate::pair::PairParameter`]), with the folds, branch points and Hopf points of
//! equilibria and the folds, period doublings and Neimark–Sacker points of orbits
//! located and labelled (the engine: [`cohesion_analysis::bifurcation`]).
//!
//! The reduced planar field F(q; μ) (q = (Δx, Δy, Δθ), [`cohesion_model::unequal`])
//! is a [`ParameterField`](cohesion_analysis::bifurcation::ParameterField) through
//! [`PairInParameter`]: F, ∂F/∂q and ∂F/∂μ exact by dual numbers. A branch stops at
//! the ends of the parameter interval, on contact of the swimmers (the last point
//! before it is kept and the stop says so), or at the limits of the continuation.
//!
//! For identical swimmers (μ = 1) the equilibria and the orbits come in one-parameter
//! families, so a branch through μ = 1 meets the family there: the family's tangent
//! adds a zero eigenvalue (a multiplier 1 for orbits) and the point is a branch point
//! of the (q, μ) curve, located by the sign change of det [[F_q, F_μ], [tᵀ]] and
//! refined on Moore's system (a persistent locus point meets the family at its
//! predicted point, crates/studies/tests/continuation_unit_ratio.rs). The start is
//! first corrected by Newton's method at the start ratio, so that a start near an
//! equilibrium of an unequal pair is not projected onto the family at μ = 1.
//! Orbits are continued from a start at μ ≠ 1, where they are isolated.

mod field;
mod options;
mod run;

pub use field::PairInParameter;
pub use options::ContinueOptions;
pub use run::{PairBranch, continue_pair};
