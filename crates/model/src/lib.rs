//! # cohesion-model
//!
//! The far-field model of hydrodynamically interacting inertial swimmers of
//! Mabrouk & Floryan ("Group cohesion and passive dynamics of a pair of inertial
//! swimmers with three-dimensional hydrodynamic interactions", arXiv 2404.13152).
//!
//! Each swimmer is a source–sink pair one body length apart. Units: lengths in body
//! lengths ℓ, velocities in the self-propelled speed U, times in ℓ/U. A source at
//! displacement **r** induces **r**/|**r**|³ (3D model) or **r**/|**r**|² (2D model), a
//! sink the negative ([`kernel`]). Each swimmer moves at its self-propelled velocity
//! plus the mean of the velocities induced by the others at its source and sink, and
//! turns with their difference ([`group`], paper eqs. 9–10).
//!
//! * [`dynamics`]: the capability traits the analysis crate works with;
//! * [`group`]: the N-swimmer field and the flow field;
//! * [`planar`]: the symmetry-reduced planar pair field F(Δx, Δy, Δθ) and its Jacobian;
//! * [`reconstruction`]: the lab-frame motion of a planar pair from the reduced field;
//! * [`nonplanar`]: the S¹-equivariant non-planar pair field, its invariants and reconstruction
//!   ([`nonplanar_terms`]: its expressions for unequal swimmers, with the Jacobian);
//! * [`species`]: per-swimmer speed and length (unequal swimmers);
//! * [`pair`]: pair configurations (planar and non-planar) and the reduction map;
//! * [`locus`]: the Δθ = 0 locus of relative equilibria as a continuation problem;
//! * [`ring`]: short, fat swimmers as thin vortex rings of fixed shape, with the
//!   closed-form ring velocity and a Jacobian by [`dual`] numbers;
//! * [`school`], [`metrics`], [`tree`]: initial arrangements of schools, their group
//!   structure, and Barnes–Hut summation for large groups;
//! * [`contact`]: collision and divergence events;
//! * [`symmetry`]: equivariances and reversors.
//!
//! The conventions are documented in `docs/model.md`.
#![warn(missing_docs)]

pub mod contact;
pub mod dual;
pub mod dynamics;
mod error;
pub mod fmm;
pub mod group;
mod hash;
pub mod kernel;
pub mod locus;
pub mod metrics;
pub mod nonplanar;
pub mod nonplanar_terms;
pub mod pair;
pub mod pairmodel;
pub mod parameters;
pub mod planar;
pub mod reconstruction;
pub mod ring;
pub mod school;
pub mod species;
pub mod swimmer;
pub mod symmetry;
pub mod tree;
pub mod unequal;

/// The linear-algebra crate of the model's vector types, re-exported so that users
/// get the matching version.
pub use nalgebra;

pub use contact::{Collision, Contact, Divergence};
pub use dynamics::{
    Direction, EventFunction, Involution, Jacobian, Map, OneParameterSymmetry, VectorField,
};
pub use error::{ModelError, finite};
pub use group::{FreeSwimmers, flow_velocity, flow_velocity_of};
pub use kernel::{Kernel, Kernel2d, Kernel3d, ModelKind};
pub use locus::AlignedEquilibria;
pub use nonplanar::{Invariants, NonPlanarPair, ReconstructedNonPlanar};
pub use pair::{nonplanar_pair, planar_pair, reduce_planar};
pub use pairmodel::PairModel;
pub use parameters::PairParameters;
pub use planar::{PairKinematics, PlanarPair};
pub use reconstruction::ReconstructedPair;
pub use ring::{CoreModel, RingCollision, RingModel, RingPair, Rings};
pub use species::Species;
pub use swimmer::{Swimmer, pack, unpack};
