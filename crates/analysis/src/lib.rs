//! # cohesion-analysis
//!
//! Numerical dynamical-systems tools over phase-space vectors (`&[f64]`); they see
//! vector fields only through the traits of [`cohesion_model::dynamics`] and never
//! the physical dimension of the swimmers.
//!
//! * [`Stepper`]: one-step integrators, [`Rk4`] (fixed step with projection, the
//!   paper's scheme) and [`Dop853`] (adaptive, order 8, dense output of order 7);
//! * [`integrate()`]: the one driver loop, with sampled output and event location;
//! * [`Variational`]: the variational equations for fundamental and monodromy
//!   matrices;
//! * [`brent`]: scalar roots (event location);
//! * [`solver`]: the iterative-solver interface and its driver loop;
//! * [`deflation`]: deflation of known roots (Farrell, Birkisson & Funke 2015);
//! * [`newton()`]: damped Newton for square systems, with a convergence report;
//! * [`continue_curve`]: pseudo-arclength continuation with folds, branch points and
//!   branch switching;
//! * [`bifurcation`]: continuation of equilibria and periodic orbits in a parameter
//!   F(x, μ) with located, labelled folds, branch points, Hopf points, folds of
//!   cycles, period doublings and Neimark–Sacker points;
//! * [`periodic`]: monodromy matrices, Floquet multipliers, shooting, symmetric
//!   orbits by their return to a fixed set;
//! * [`relative`]: relative periodic orbits φ_T(x) = g_φ x of fields with a
//!   one-parameter symmetry group (shift as an unknown, co-moving multipliers);
//! * [`heteroclinic`]: connections between saddles (manifold start, projection
//!   boundary conditions);
//! * [`torus`]: invariant circles of return maps (quasi-periodic motion) and their
//!   rotation numbers;
//! * [`stability()`]: eigenvalues, eigenvectors and their classification (faer);
//! * [`problems`]: test problems with exact solutions.
#![warn(missing_docs)]

pub mod bifurcation;
pub mod brent;
pub mod cancel;
pub mod continuation;
pub mod curve;
pub mod deflation;
pub mod dop853;
mod dop853_tableau;
pub mod equilibria;
mod error;
pub mod heteroclinic;
pub mod integrate;
pub mod linalg;
pub mod newton;
pub mod periodic;
pub mod problems;
pub mod relative;
pub mod rk4;
pub mod solver;
pub mod stability;
pub mod state;
pub mod stepper;
pub mod torus;
pub mod variational;

pub use bifurcation::{
    Bifurcation, BifurcationKind, Branch, BranchOptions, BranchPoint, CycleOptions, ParameterField,
    continue_cycles, continue_equilibria,
};
pub use continuation::{
    ContinuationOptions, ContinuationStop, Curve, CurvePoint, SpecialKind, SpecialPoint,
    branch_directions, continue_curve,
};
pub use deflation::{Deflated, Deflation};
pub use dop853::{Dop853, Dop853Options};
pub use equilibria::Equilibria;
pub use error::AnalysisError;
pub use heteroclinic::{ConnectionProblem, real_eigenpairs};
pub use integrate::{
    EventRecord, IntegrateOptions, SINGULAR_REACH, Sampling, Termination, Trajectory, integrate,
    integrate_to_singularity,
};
pub use newton::{NewtonOptions, NewtonReport, NewtonStop, newton, newton_report};
pub use periodic::{
    Floquet, PeriodicOrbit, ReturnProblem, ShootingOptions, floquet, monodromy, shoot,
};
pub use relative::{RelativePeriodicOrbit, shoot_relative};
pub use rk4::Rk4;
pub use stability::{Stability, stability};
pub use state::StateStorage;
pub use stepper::{Stats, Stepper};
pub use variational::Variational;
