//! The studies of a pair in its reduced planar state q = (Δx, Δy, Δθ) (swimmer 2's
//! centre and heading in swimmer 1's body frame), whose motion is dq/dt = F(q):
//!
//! * [`equilibria`]: the relative equilibria F(q) = 0, isolated (by Newton's method)
//!   and the continua, each with the eigenvalues of ∂F/∂q as `[re, im]`;
//! * [`boundary`]: the Δθ = 0 locus of relative equilibria (the cohesion boundary,
//!   paper eqs. 13–14), by pseudo-arclength continuation of G(Δx, Δy) = F_θ(Δx, Δy, 0);
//! * [`heteroclinic`]: the connections between equilibria of the locus along their
//!   one-dimensional unstable manifolds (paper §III.B, Fig. 11b);
//! * [`state_space`]: the paper's Fig. 11b, orbits, locus and a connection together;
//! * [`speed`]: the in-line speed v(Δy) of a co-linear pair with the paper's
//!   asymptotes (Figs. 7 and 12).
//!
//! A study takes a pair model (generic `P: PairModel + Jacobian`) or a run-time
//! `ModelKind` (through [`crate::with_pair!`]).

pub mod boundary;
pub mod equilibria;
pub mod heteroclinic;
pub mod parameter;
pub mod persistence;
pub mod speed;
pub mod state_space;

pub use boundary::{Boundary, BoundaryOptions, Branch, LocusPoint, StartKind};
pub use equilibria::{Equilibrium, EquilibriumKind};
pub use heteroclinic::{
    Connection, ConnectionOutcome, Heteroclinic, HeteroclinicOptions, SourceCurve,
};
pub use parameter::PairParameter;
pub use persistence::{Persistence, PersistenceOptions, Persistent};
pub use speed::{SpeedCurve, SpeedOptions, SpeedSample};
pub use state_space::{OrbitCurve, StateSpace, StateSpaceOptions};
