//! Short, fat swimmers: thin vortex rings of fixed shape (paper §II.A, §III.E).
//!
//! A ring of diameter 1 (radius a = 1/2), unit normal **n** (its direction of
//! travel) and centre **c** induces the velocity of a continuous circular filament
//! under the cut-off (Rosenhead–Moore) Biot–Savart kernel (P. G. Saffman, *Vortex
//! Dynamics*, CUP 1992, §11.1–11.2):
//!
//! ```text
//!   u(x) = −Γ/(4π) ∮ (x − y) × dy / (|x − y|² + μ²)^{3/2},
//! ```
//!
//! evaluated in closed form with complete elliptic integrals ([`velocity`],
//! [`integrals`]). This kernel gives the ring the speed Γ/(4πa)(ln(8a/μ) − 1) + O(μ²)
//! (Saffman §11.2), and Kelvin's formula for a core of size δ is
//! U = Γ/(4πa)(ln(8a/δ) − Δ) with Δ = 1/4 (uniform core) or 1/2 (hollow core); they
//! agree for μ = δ e^{Δ − 1} (μ ≈ 0.472 δ for a uniform core). The circulation Γ is
//! chosen so that the continuous isolated ring moves at exactly U = 1 (computed from
//! the closed form, not from the thin-core asymptote), which fixes the units as for
//! the source–sink swimmer. Default core: δ = 0.1 (a fifth of the radius), uniform.
//!
//! The ring keeps its shape: the velocities induced by the other rings at M material
//! points (M from the distance of the closest other ring, [`quadrature`]) **y**ⱼ = **c** + a(cos φⱼ **e**₁ + sin φⱼ **e**₂), φⱼ = 2πj/M, **e**₁ × **e**₂ = **n**,
//! are projected onto the rigid motion that fits them best in least squares,
//! **V** = mean of **u**ⱼ and I**Ω** = Σ **r**ⱼ × (**u**ⱼ − **V**) with
//! I = Σ(|**r**ⱼ|² 𝟙 − **r**ⱼ**r**ⱼᵀ) = (Ma²/2)(𝟙 + **nn**ᵀ) for M ≥ 3 equally spaced
//! points, and the ring moves rigidly: d**c**/dt = **n** + **V**, d**n**/dt = **Ω** × **n**.
//! The means over the points are the trapezoidal rule of the means over the
//! continuous ring, exponentially accurate in M for the smooth induced field, so the
//! motion is that of the continuous ring to round-off. The
//! spin about **n** is not tracked (the points are re-laid from (**c**, **n**)).
//!
//! The M-point Biot–Savart sum of the earlier model is kept as
//! [`RingModel::discrete_velocity`] and [`discrete::DiscreteRingPair`], the reference
//! that the closed form converges to.

pub mod discrete;
mod integrals;
mod model;
mod pair;
pub mod quadrature;
mod rings;
pub mod velocity;

pub use model::{CoreModel, RingModel, kelvin_speed, ring_frame};
pub use pair::RingPair;
pub use rings::{RingCollision, Rings};
pub use velocity::Filament;
