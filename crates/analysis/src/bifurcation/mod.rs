//! Continuation in a physical parameter with located, labelled bifurcations.
//!
//! A field F(x, μ) ([`ParameterField`]: F, F_x, F_μ) is continued in μ:
//!
//! * equilibria, F(x, μ) = 0 ([`continue_equilibria`]): Keller's pseudo-arclength
//!   method on (x, μ) (Keller 1977, through [`crate::continue_curve`]), every point
//!   labelled by the eigenvalues of F_x; folds (μ-component of the tangent), branch
//!   points (det \[\[F_x, F_μ\], \[tᵀ\]\]) and Hopf points (ψ_H = Π_{i<j}(λᵢ + λⱼ),
//!   neutral saddles rejected) are detected, refined by Newton on their defining
//!   systems (Govaerts 2000; Kuznetsov, *Elements of Applied Bifurcation Theory*,
//!   3rd ed., §10.2) and reported with ω and the first Lyapunov coefficient l₁
//!   (Kuznetsov §3.5) for Hopf points;
//! * periodic orbits ẋ = F(x, μ) ([`continue_cycles`]): pseudo-arclength on the
//!   shooting system (x₀, T, μ) with Floquet multipliers at every point; folds of
//!   cycles, period doublings and Neimark–Sacker points are located by Brent's method
//!   on their test functions along the branch (Doedel's AUTO notes; Seydel,
//!   *Practical Bifurcation and Stability Analysis*, 3rd ed., §7.4).
//!
//! The output is a [`Branch`] of [`BranchPoint`]s, the special ones labelled, with
//! [`Branch::csv`] for the rows `parameter,<state>,stability,special`.
//!
//! # A swimmer pair as a parameterised field
//! A field with F, ∂F/∂q (row-major) and the parameter derivatives, such as the
//! pair's `field_and_parameter_derivatives`, implements the trait through a newtype
//! (the orphan rule forbids implementing it on the model type outside this crate):
//!
//! ```ignore
//! struct SpeedRatio(PairParameters); // μ = u, the speed ratio
//! impl ParameterField for SpeedRatio {
//!     fn dim(&self) -> usize { 3 }
//!     fn eval(&self, x: &[f64], u: f64, f: &mut [f64]) {
//!         let (v, _, _) = self.pair(u).field_and_parameter_derivatives(&[x[0], x[1], x[2]]);
//!         f.copy_from_slice(&v);
//!     }
//!     fn jacobian(&self, x: &[f64], u: f64, jac: &mut [f64]) {
//!         let (_, j, _) = self.pair(u).field_and_parameter_derivatives(&[x[0], x[1], x[2]]);
//!         for r in 0..3 { for c in 0..3 { jac[r + 3 * c] = j[r][c]; } } // to column-major
//!     }
//!     fn parameter_derivative(&self, x: &[f64], u: f64, d: &mut [f64]) {
//!         let (_, _, p) = self.pair(u).field_and_parameter_derivatives(&[x[0], x[1], x[2]]);
//!         d.copy_from_slice(&p[0]); // [∂F/∂u, ∂F/∂λ][0]
//!     }
//! }
//! ```

pub mod cycles;
pub mod defining;
pub mod equilibrium;
pub mod field;
pub mod floquet;
pub mod forms;
pub mod hopf;
pub mod label;
pub mod lyapunov;
pub mod options;
pub mod problems;
pub mod shooting;
pub mod start;
pub mod tubes;
pub mod types;

pub use cycles::{CycleOptions, continue_cycles};
pub use equilibrium::{continue_equilibria, switch_branches};
pub use field::{Extended, Frozen, ParameterField, Suspended};
pub use lyapunov::first_lyapunov;
pub use options::BranchOptions;
pub use types::{Bifurcation, BifurcationKind, Branch, BranchPoint, Rejected, StabilityChange};
