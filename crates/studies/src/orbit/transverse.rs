//! Stability of planar motions to out-of-plane perturbations, in the non-planar
//! reduced space.
//!
//! The planar subspace P = {d_z = n_z = 0} of the S¹-lift (`cohesion_model::nonplanar`)
//! is the fixed set of the reflection Z: z → −z, so along a planar motion the
//! linearisation splits into the even block (d_x, d_y, n_x, n_y: the planar
//! dynamics and |n|) and the odd block (d_z, n_z): the tilts. One odd direction is
//! the S¹ generator ξ = (e_y × d, e_y × n) (a rotation about swimmer 1's axis, not a
//! change of the motion), so:
//!
//! * at a planar relative equilibrium the odd block has eigenvalues {0, λ⊥} (ξ ≠ 0),
//!   λ⊥ = its trace, the growth rate of a tilt; at an in-line equilibrium (ξ = 0) both
//!   are genuine, and the rotation by π/2 about the common axis maps the lateral
//!   in-plane block (Δx, Δθ) onto the odd one, so they have the same eigenvalues;
//! * along a planar relative periodic orbit of period T the odd block of the monodromy
//!   matrix has multipliers {1, μ⊥} (ξ is carried onto itself), so
//!   μ⊥ = det M_odd = exp ∫₀ᵀ tr A_odd dt, and tr M_odd − 1 − μ⊥ measures the accuracy.
//!   |μ⊥| < 1: a small tilt decays (stable); > 1: it grows (unstable); = 1: neutral.
//!   Reversibility (R maps the orbit onto itself and commutes with Z) makes the odd
//!   multipliers closed under μ → 1/μ, so for a symmetric orbit μ⊥ = ±1: neutral at
//!   linear order. M_odd is then a Jordan block on ξ: a tilt makes the orbit precess
//!   about swimmer 1's axis (the S¹ phase grows by s ε per period: a screw drift in
//!   the lab), while in the reduced space the tilt returns.

use std::collections::BTreeMap;

use cohesion_analysis::periodic::flow_with_derivative;
use cohesion_model::nonplanar::lift;
use cohesion_model::{Jacobian, NonPlanarPair};

use super::members::Member;
use crate::error::{Result, positive};

/// The response of a planar motion to a small tilt (ordered by name, as counted in
/// [`TransverseSummary::verdicts`]).
#[derive(
    Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord, serde::Serialize, serde::Deserialize,
)]
#[serde(rename_all = "lowercase")]
pub enum TiltVerdict {
    /// The tilt neither grows nor decays at linear order.
    Neutral,
    /// The tilt decays.
    Stable,
    /// The tilt grows.
    Unstable,
}

impl TiltVerdict {
    /// The name as written in files.
    pub fn as_str(self) -> &'static str {
        match self {
            TiltVerdict::Stable => "stable",
            TiltVerdict::Neutral => "neutral",
            TiltVerdict::Unstable => "unstable",
        }
    }
}

impl std::fmt::Display for TiltVerdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

/// Debug-prints the name quoted, as the string it replaced did (reports print the
/// verdict counts with `{:?}`).
impl std::fmt::Debug for TiltVerdict {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{:?}", self.as_str())
    }
}

/// Compares with the name as written in files (`verdict == "neutral"`).
impl PartialEq<&str> for TiltVerdict {
    fn eq(&self, other: &&str) -> bool {
        self.as_str() == *other
    }
}

/// Transverse (tilt) stability of a planar relative periodic orbit.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TransverseOrbit {
    /// Eigenvalues of the odd block of the monodromy matrix, as [re, im].
    pub odd_multipliers: Vec<[f64; 2]>,
    /// The non-trivial transverse multiplier μ⊥ = det M_odd.
    pub multiplier: f64,
    /// |tr M_odd − 1 − μ⊥|: how far the trivial (S¹) multiplier is from 1.
    pub accuracy: f64,
    /// Stable, neutral or unstable to a small tilt (|μ⊥| against 1 ± tolerance).
    pub verdict: TiltVerdict,
    /// The tolerance used for the verdict: 10 × accuracy, at least 1e-8.
    pub tolerance: f64,
    /// The odd block M_odd (column-major 2 × 2, in (d_z, n_z)).
    pub odd_block: [f64; 4],
    /// Precession per period per unit tilt: with ξ the S¹ direction (multiplier 1) and
    /// w the unit tilt orthogonal to it, M_odd w = μ⊥ w + s ξ; s is the angle (rad)
    /// about swimmer 1's axis that a tilt of size ε adds per period, s ε: a tilted orbit
    /// is a relative periodic orbit with a screw rotation (in the reduced space it
    /// returns; it does not grow). `None` at in-line states (ξ = 0).
    pub precession: Option<f64>,
}

/// Transverse stability of a planar equilibrium.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TransverseEquilibrium {
    /// Eigenvalues of the odd block of the Jacobian, as [re, im].
    pub eigenvalues: Vec<[f64; 2]>,
    /// The tilt growth rate: the odd block's trace (the other eigenvalue is the S¹
    /// zero), or, at an in-line equilibrium (ξ = 0), the largest real part.
    pub growth_rate: f64,
    /// Stable, neutral or unstable to a small tilt.
    pub verdict: TiltVerdict,
}

fn odd_block(m: &[f64]) -> [f64; 4] {
    // Column-major 6 × 6; odd indices 2 (d_z) and 5 (n_z).
    [m[2 + 6 * 2], m[5 + 6 * 2], m[2 + 6 * 5], m[5 + 6 * 5]]
}

fn eig2(b: [f64; 4]) -> Vec<[f64; 2]> {
    let (a, c, bb, d) = (b[0], b[1], b[2], b[3]);
    let (tr, det) = (a + d, a * d - bb * c);
    let disc = 0.25 * tr * tr - det;
    if disc >= 0.0 {
        let s = disc.sqrt();
        vec![[0.5 * tr + s, 0.0], [0.5 * tr - s, 0.0]]
    } else {
        let s = (-disc).sqrt();
        vec![[0.5 * tr, s], [0.5 * tr, -s]]
    }
}

fn verdict(excess: f64, tol: f64) -> TiltVerdict {
    if excess > tol {
        TiltVerdict::Unstable
    } else if excess < -tol {
        TiltVerdict::Stable
    } else {
        TiltVerdict::Neutral
    }
}

/// s in M_odd w = μ⊥ w + s ξ (see [`TransverseOrbit::precession`]).
fn precession(x: &[f64; 6], b: [f64; 4]) -> Option<f64> {
    // Odd components (d_z, n_z) of the generator e_y × (d, n): (−d_x, −n_x).
    let xi = [-x[0], -x[3]];
    let len = xi[0].hypot(xi[1]);
    if len < 1e-12 {
        return None;
    }
    let w = [-xi[1] / len, xi[0] / len];
    let mw = [b[0] * w[0] + b[2] * w[1], b[1] * w[0] + b[3] * w[1]];
    // Solve [w ξ] (a, s)ᵀ = M w.
    let det = w[0] * xi[1] - w[1] * xi[0];
    Some((w[0] * mw[1] - w[1] * mw[0]) / det)
}

/// The tilt multiplier of the planar relative periodic orbit through `q0` with
/// period `period`, from the variational equations of the S¹-lift at `rtol`.
pub fn transverse_orbit(q0: [f64; 3], period: f64, rtol: f64) -> Result<TransverseOrbit> {
    positive("period", period)?;
    positive("rtol", rtol)?;
    let (_, m) = flow_with_derivative(&NonPlanarPair::IDENTICAL, &lift(q0), period, rtol)?;
    let b = odd_block(m.as_slice());
    let det = b[0] * b[3] - b[1] * b[2];
    let accuracy = (b[0] + b[3] - 1.0 - det).abs();
    let tolerance = (10.0 * accuracy).max(1e-8);
    Ok(TransverseOrbit {
        odd_multipliers: eig2(b),
        multiplier: det,
        accuracy,
        verdict: verdict(det.abs() - 1.0, tolerance),
        tolerance,
        odd_block: b,
        precession: precession(&lift(q0), b),
    })
}

/// The tilt eigenvalues of the planar equilibrium `q`.
pub fn transverse_equilibrium(q: [f64; 3]) -> TransverseEquilibrium {
    let x = lift(q);
    let mut j = [0.0; 36];
    NonPlanarPair::IDENTICAL.jacobian(0.0, &x, &mut j);
    let b = odd_block(&j);
    let eigenvalues = eig2(b);
    let xi = (x[0] * x[0] + x[3] * x[3]).sqrt();
    let growth_rate = if xi > 1e-12 {
        b[0] + b[3]
    } else {
        eigenvalues[0][0].max(eigenvalues[1][0])
    };
    let scale = 1e-9 * (1.0 + b.iter().fold(0.0f64, |m, v| m.max(v.abs())));
    TransverseEquilibrium {
        eigenvalues,
        growth_rate,
        verdict: verdict(growth_rate, scale),
    }
}

/// Summary of the tilt stability along a family.
#[derive(Clone, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct TransverseSummary {
    /// max ||μ⊥| − 1|.
    pub worst: f64,
    /// Members per verdict.
    pub verdicts: BTreeMap<TiltVerdict, usize>,
    /// Range of the precession s (radians; [∞, −∞] if no member has one).
    pub precession: [f64; 2],
}

/// The [`TransverseSummary`] of `t`.
pub fn transverse_summary(t: &[TransverseOrbit]) -> TransverseSummary {
    let mut verdicts = BTreeMap::new();
    for o in t {
        *verdicts.entry(o.verdict).or_insert(0) += 1;
    }
    let precession = t
        .iter()
        .filter_map(|o| o.precession)
        .fold([f64::INFINITY, f64::NEG_INFINITY], |[a, b], s| {
            [a.min(s), b.max(s)]
        });
    TransverseSummary {
        worst: t
            .iter()
            .map(|o| (o.multiplier.abs() - 1.0).abs())
            .fold(0.0, f64::max),
        verdicts,
        precession,
    }
}

/// The tilt stability of every member of a family (3D model), at `rtol`.
pub fn transverse_family(members: &[Member], rtol: f64) -> Result<Vec<TransverseOrbit>> {
    members
        .iter()
        .map(|m| transverse_orbit(m.state, m.period, rtol))
        .collect()
}
