//! The two ring integrals of the closed-form vortex-ring velocity.
//!
//! For a field point at distance ρ from the axis of a ring of radius a and height z
//! above its plane, with the cut-off μ, let A = ρ² + a² + z² + μ² and B = 2aρ. The
//! velocity is built from
//!
//! ```text
//!   I₀ = ∫₀^{2π} dφ / (A − B cos φ)^{3/2},    J₁ = (1/B) ∫₀^{2π} cos φ dφ / (A − B cos φ)^{3/2},
//! ```
//!
//! both even, analytic functions of ρ (A > B always: A − B = (ρ − a)² + z² + μ² ≥ μ²).
//! Two evaluations, each accurate to a few units of round-off where it is used:
//!
//! * **Elliptic integrals** (x = B²/A² ≥ 0.05, away from the axis). With S = A + B,
//!   S′ = A − B and m = 2B/S, the substitution φ = π − 2ϑ gives
//!   J = ∫ dφ (A − B cos φ)^{−1/2} = 4K(m)/√S and I₀ = 4E(m)/(S′√S), and
//!   J₁ = (A I₀ − J)/B². K and E come from the arithmetic–geometric mean
//!   a₀ = √S, b₀ = √S′, c₀² = 2B: J = 2π/M(a₀, b₀) and E/K = 1 − Σₙ 2ⁿ⁻¹cₙ²/S
//!   (NIST DLMF §19.8(i), eqs. 19.8.1 and 19.8.6), which converges quadratically.
//!   S′ is formed as (ρ − a)² + z² + μ², not as A − B, so the near-core
//!   values keep their accuracy.
//! * **Hypergeometric series** (x < 0.05, near the axis and far away), from the
//!   binomial series of (A − B cos φ)^{−3/2} averaged over φ:
//!   I₀ = 2π A^{−3/2} Σₙ αₙ xⁿ, αₙ = (3/2)₂ₙ / (4ⁿ n!²), and
//!   J₁ = 2π A^{−5/2} Σₙ βₙ xⁿ, βₙ = (3/2)₂ₙ₊₁ (2n + 2) / (4ⁿ⁺¹ (n + 1)!²).
//!   This branch avoids the cancellation of A I₀ − J at small B and the
//!   non-differentiable √ρ² on the axis (its inputs are ρ² and z²), so it serves
//!   the dual numbers of the Jacobian ([`crate::dual`]) too.
//!
//! The crossover x = 0.05 leaves A I₀ − J = (3/4)x A I₀ (1 + O(x)) ≥ 0.037 A I₀ in the
//! elliptic branch (J₁ loses at most 1.5 digits) and needs at most 14 series terms
//! (0.05¹⁴ √14 below 10⁻¹⁷).

use crate::dual::Real;

/// The crossover x = B²/A² between the series and the elliptic evaluation.
const CROSSOVER: f64 = 0.05;
/// Series terms kept: αₙ xⁿ < 10⁻¹⁷ α₀ for x < 0.05 (αₙ grows like √n).
const TERMS: usize = 14;

/// αₙ (of I₀) by the ratio αₙ₊₁/αₙ = (2n + 3/2)(2n + 5/2) / (4(n + 1)²).
const ALPHA: [f64; TERMS] = {
    let mut c = [1.0; TERMS];
    let mut n = 0;
    while n + 1 < TERMS {
        let k = n as f64;
        c[n + 1] = c[n] * (2.0 * k + 1.5) * (2.0 * k + 2.5) / (4.0 * (k + 1.0) * (k + 1.0));
        n += 1;
    }
    c
};

/// βₙ (of J₁): β₀ = 3/4, βₙ₊₁/βₙ = (2n + 5/2)(2n + 7/2) / (4(n + 1)(n + 2)).
const BETA: [f64; TERMS] = {
    let mut c = [0.75; TERMS];
    let mut n = 0;
    while n + 1 < TERMS {
        let k = n as f64;
        c[n + 1] = c[n] * (2.0 * k + 2.5) * (2.0 * k + 3.5) / (4.0 * (k + 1.0) * (k + 2.0));
        n += 1;
    }
    c
};

/// The number of series terms for x < 0.05: N with √N x^N below 10⁻¹⁷ (even, for
/// [`horner`]).
fn terms(x: f64) -> usize {
    match x {
        x if x < 1e-6 => 4,
        x if x < 1e-4 => 6,
        x if x < 1e-2 => 10,
        _ => TERMS,
    }
}

/// Σₙ cₙ xⁿ over the first `n` (even) coefficients: Horner's rule in x² for the even
/// and the odd coefficients, two independent chains of half the length.
fn horner<T: Real>(c: &[f64], n: usize, x: T) -> T {
    let x2 = x * x;
    let (mut even, mut odd) = (T::constant(0.0), T::constant(0.0));
    for k in (0..n / 2).rev() {
        even = even * x2 + c[2 * k];
        odd = odd * x2 + c[2 * k + 1];
    }
    even + odd * x
}

/// (I₀, J₁) at distance² ρ² from the axis and height² z², for a ring of radius `a`
/// and cut-off² `mu2`.
pub fn ring_integrals<T: Real>(rho2: T, z2: T, a: f64, mu2: f64) -> (T, T) {
    let big_a = rho2 + z2 + (a * a + mu2);
    let b2 = rho2 * (4.0 * a * a);
    let x = b2 / (big_a * big_a);
    if x.value() < CROSSOVER {
        let n = terms(x.value());
        let inv = T::constant(1.0) / big_a;
        let scale = inv * inv.sqrt() * std::f64::consts::TAU;
        (
            scale * horner(&ALPHA, n, x),
            scale * inv * horner(&BETA, n, x),
        )
    } else {
        elliptic(rho2, z2, a, mu2, big_a, b2)
    }
}

/// The elliptic-integral branch (x ≥ 0.05, so ρ > 0): the AGM of √S and √S′.
///
/// Four AGM steps take cₙ below 10⁻¹⁵ aₙ for √(S′/S) ≥ 0.4, without a data-dependent
/// exit (whose mispredicted branches would cost more than the steps); one or two
/// further steps run for smaller ratios, nearer the core (√(S′/S) ≥ 0.047 for the
/// default core).
fn elliptic<T: Real>(rho2: T, z2: T, a: f64, mu2: f64, big_a: T, b2: T) -> (T, T) {
    let rho = rho2.sqrt();
    let b = rho * (2.0 * a);
    let s = big_a + b;
    let d = rho + (-a);
    let s_prime = d * d + z2 + mu2;
    let (mut an, mut bn) = (s.sqrt(), s_prime.sqrt());
    // Σ 2ⁿ⁻¹ cₙ², c₀² = S − S′ = 2B.
    let mut sum = b;
    let mut weight = 1.0;
    let mut step = |an: &mut T, bn: &mut T| {
        let c = (*an - *bn) * 0.5;
        sum = sum + c * c * weight;
        weight *= 2.0;
        (*an, *bn) = ((*an + *bn) * 0.5, (*an * *bn).sqrt());
    };
    for _ in 0..4 {
        step(&mut an, &mut bn);
    }
    for _ in 0..32 {
        if (an - bn).value().abs() <= 1e-15 * an.value() {
            break;
        }
        step(&mut an, &mut bn);
    }
    // J = 2π/M, I₀ = J (S − Σ)/(S S′), J₁ = (A I₀ − J)/B², over one division.
    let inv = T::constant(std::f64::consts::TAU) / (an * s * s_prime * b2);
    let e = s - sum;
    (e * b2 * inv, (big_a * e - s * s_prime) * inv)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The trapezoidal rule over φ, exponentially accurate for these periodic,
    /// analytic integrands: an independent evaluation.
    fn quadrature(rho: f64, z: f64, a: f64, mu2: f64) -> (f64, f64) {
        let (big_a, b) = (rho * rho + a * a + z * z + mu2, 2.0 * a * rho);
        let n = 20_000;
        let (mut i0, mut i1) = (0.0, 0.0);
        for k in 0..n {
            let (s, c) = (std::f64::consts::TAU * k as f64 / n as f64).sin_cos();
            let _ = s;
            let w = (big_a - b * c).powf(-1.5);
            i0 += w;
            i1 += c * w;
        }
        let h = std::f64::consts::TAU / n as f64;
        (i0 * h, i1 * h)
    }

    #[test]
    fn both_branches_match_quadrature() {
        let (a, mu2) = (0.5, 0.047f64.powi(2));
        for (rho, z) in [
            (0.0, 0.3),
            (0.05, 0.0),
            (0.2, 0.4),
            (0.45, 0.01),
            (0.5, 0.0),
            (0.52, 0.03),
            (1.0, 0.2),
            (3.0, -2.0),
            (0.01, 7.0),
        ] {
            let (i0, j1) = ring_integrals(rho * rho, z * z, a, mu2);
            let (q0, q1) = quadrature(rho, z, a, mu2);
            assert!(
                (i0 - q0).abs() < 1e-13 * q0,
                "I0 at ({rho}, {z}): {i0} vs {q0}"
            );
            let i1 = j1 * 2.0 * a * rho;
            assert!(
                (i1 - q1).abs() < 1e-13 * q0,
                "I1 at ({rho}, {z}): {i1} vs {q1}"
            );
        }
    }

    #[test]
    fn branches_agree_at_the_crossover() {
        // x = B²/A² = 0.1 exactly at z chosen for ρ = 0.3: both sides within round-off.
        let (a, mu2, rho) = (0.5, 0.002, 0.3f64);
        let b = 2.0 * a * rho;
        let big_a = b / CROSSOVER.sqrt();
        let z2 = big_a - rho * rho - a * a - mu2;
        let series = {
            let x = (b * b) / (big_a * big_a);
            let inv = 1.0 / big_a;
            let s = inv * inv.sqrt() * std::f64::consts::TAU;
            (
                s * horner(&ALPHA, TERMS, x),
                s * inv * horner(&BETA, TERMS, x),
            )
        };
        let ell = elliptic(rho * rho, z2, a, mu2, big_a, b * b);
        assert!(
            (series.0 - ell.0).abs() < 2e-14 * ell.0,
            "{series:?} {ell:?}"
        );
        assert!(
            (series.1 - ell.1).abs() < 1e-13 * ell.1,
            "{series:?} {ell:?}"
        );
    }
}
