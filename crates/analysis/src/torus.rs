//! Invariant circles of a return map from an orbit's section points: is the orbit on a
//! circle (the section of a 2-torus of the flow), and with what rotation number?
//!
//! The points xₖ (k = 0..N−1, in the order the flow visits them) are projected on
//! the plane of their two leading principal directions about the centroid, and
//! written in polar form (rₖ, θₖ). On an invariant circle that winds once around the
//! centroid in that plane, r is a smooth function of θ and the angle advances by a
//! conjugate of a rigid rotation, so
//!
//! * roughness: sorted by θ, the neighbouring radii differ by O(1/N) (for a
//!   scattered, chaotic orbit by O(1)); reported as the mean |r_{j+1} − r_j| over the
//!   mean radius times N (of order 1 for a smooth circle, of order N for scatter);
//! * rotation number: ρ = lim (θ_N − θ_0)/(2πN) with the increments θ_{k+1} − θ_k
//!   unwrapped to (−π, π], taken in [0, 1/2] since the principal plane has no
//!   orientation (the plain average converges as 1/N;
//!   cf. J. Laskar, Physica D 67 (1993) 257–281, and T. M. Seara & J. Villanueva,
//!   Physica D 217 (2006) 107–120, for faster estimators).
//!
//! This test does not see circles that do not wind around their centroid in the
//! principal plane (e.g. figure-eights), which it reports as rough.

/// Roughness below which section points count as an invariant circle (the
/// classifiers' threshold: `cohesion_studies`' non-planar and unequal-pair section
/// methods). A smooth circle has roughness O(1); points scattered about a circle
/// with relative radial noise ε (uniform in [−ε, ε], independent from point to
/// point) have roughness ≈ (2/3) ε N, since E|u − v| = 2/3 for independent u, v
/// uniform in [−1, 1]: at N = 400 points the threshold is ε ≈ 0.23.
pub const CIRCLE_ROUGHNESS: f64 = 60.0;

/// The verdict on a set of section points.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct CircleFit {
    /// Rotation number in [0, 1/2]: the mean advance of the angle per return, in
    /// turns, up to orientation (ρ and 1 − ρ are identified).
    pub rotation_number: f64,
    /// N × mean |Δr| between angular neighbours / mean r (O(1) on a smooth circle).
    pub roughness: f64,
    /// Mean radius in the principal plane.
    pub radius: f64,
    /// Ratio of the third to the second principal extent (0 for a planar curve).
    pub flatness: f64,
}

/// Fits an invariant circle to `points` (each of the same length ≥ 2); `None` for
/// fewer than 8 points or a degenerate (point-like or collinear) set.
pub fn circle_fit(points: &[Vec<f64>]) -> Option<CircleFit> {
    let n = points.len();
    if n < 8 {
        return None;
    }
    let dim = points[0].len();
    if dim < 2 || points.iter().any(|p| p.len() != dim) {
        return None;
    }
    let mut mean = vec![0.0; dim];
    for p in points {
        for (m, v) in mean.iter_mut().zip(p) {
            *m += v / n as f64;
        }
    }
    let centred = nalgebra::DMatrix::from_fn(n, dim, |i, j| points[i][j] - mean[j]);
    let svd = crate::linalg::svd(centred.clone(), false, true).ok()?;
    let vt = svd.v_t?;
    let mut order: Vec<usize> = (0..svd.singular_values.len()).collect();
    order.sort_by(|&a, &b| svd.singular_values[b].total_cmp(&svd.singular_values[a]));
    let (s0, s1) = (svd.singular_values[order[0]], svd.singular_values[order[1]]);
    if s1 <= 1e-12 * s0.max(1e-300) {
        return None;
    }
    let s2 = order.get(2).map_or(0.0, |&k| svd.singular_values[k]);
    let (a, b) = (vt.row(order[0]), vt.row(order[1]));
    let polar: Vec<(f64, f64)> = (0..n)
        .map(|i| {
            let row = centred.row(i);
            let (u, v) = (row.dot(&a), row.dot(&b));
            (u.hypot(v), v.atan2(u))
        })
        .collect();
    let radius = polar.iter().map(|p| p.0).sum::<f64>() / n as f64;
    // Rotation number from the unwrapped angle increments.
    let tau = std::f64::consts::TAU;
    let mut advance = 0.0;
    for w in polar.windows(2) {
        let mut d = (w[1].1 - w[0].1).rem_euclid(tau);
        if d > std::f64::consts::PI {
            d -= tau;
        }
        advance += d;
    }
    // The principal plane has no preferred orientation: ρ and 1 − ρ are the same
    // circle map seen from either side.
    let turns = (advance / (tau * (n - 1) as f64)).rem_euclid(1.0);
    let rotation_number = turns.min(1.0 - turns);
    let mut sorted = polar.clone();
    sorted.sort_by(|p, q| p.1.total_cmp(&q.1));
    let jumps: f64 = sorted
        .windows(2)
        .map(|w| (w[1].0 - w[0].0).abs())
        .sum::<f64>()
        + (sorted[0].0 - sorted[n - 1].0).abs();
    Some(CircleFit {
        rotation_number,
        roughness: jumps / radius,
        radius,
        flatness: s2 / s1,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Points of an invariant circle in 3D visited by a conjugated rotation with
    /// rotation number ρ = 0.3 (√5 − 1)/2: the fit returns ρ (to O(1/N)) and a
    /// roughness of O(1).
    #[test]
    fn rotation_number_of_a_smooth_circle() {
        let rho = (5f64.sqrt() - 1.0) / 2.0 * 0.3;
        let pts: Vec<Vec<f64>> = (0..400)
            .map(|k| {
                let t = std::f64::consts::TAU * rho * k as f64;
                // A conjugated rotation: the angle is visited non-uniformly.
                let s = t + 0.3 * t.sin();
                vec![
                    2.0 + 1.5 * s.cos(),
                    1.0 + 0.7 * s.sin(),
                    0.1 * (2.0 * s).cos(),
                ]
            })
            .collect();
        let f = circle_fit(&pts).unwrap();
        assert!((f.rotation_number - rho).abs() < 5e-3, "{f:?} vs {rho}");
        assert!(f.roughness < CIRCLE_ROUGHNESS / 3.0, "{f:?}");
    }

    /// A deterministic pseudo-random sequence, uniform in [0, 1).
    fn uniform(seed: u64) -> impl FnMut() -> f64 {
        let mut s = seed;
        move || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        }
    }

    /// Scattered points (a deterministic pseudo-random cloud) are rough: roughness of
    /// order N, above the classifiers' threshold.
    #[test]
    fn scatter_is_rough() {
        let mut next = uniform(12345);
        let pts: Vec<Vec<f64>> = (0..400).map(|_| vec![next(), next(), next()]).collect();
        let f = circle_fit(&pts).unwrap();
        assert!(f.roughness > CIRCLE_ROUGHNESS, "{f:?}");
    }

    /// The threshold from both sides: N = 400 points of a circle (visited by an
    /// irrational rotation) with relative radial noise ε have roughness (2/3) ε N
    /// ([`CIRCLE_ROUGHNESS`]'s doc), so ε* = (3/2) CIRCLE_ROUGHNESS / N separates
    /// accepted from rejected. At ε*/2 the section is accepted as a circle, at 2ε*
    /// (a circle-like section: the points still wind once around their centre) it is
    /// rejected, and both roughnesses are the estimate to 15 %.
    #[test]
    fn circle_threshold_from_both_sides() {
        let n = 400;
        let rho = (5f64.sqrt() - 1.0) / 2.0;
        let eps_star = 1.5 * CIRCLE_ROUGHNESS / n as f64;
        for (eps, accepted) in [(0.5 * eps_star, true), (2.0 * eps_star, false)] {
            let mut next = uniform(777);
            let pts: Vec<Vec<f64>> = (0..n)
                .map(|k| {
                    let t = std::f64::consts::TAU * rho * k as f64;
                    let r = 1.0 + eps * (2.0 * next() - 1.0);
                    vec![r * t.cos(), r * t.sin(), 0.01 * t.cos()]
                })
                .collect();
            let f = circle_fit(&pts).unwrap();
            let estimate = 2.0 / 3.0 * eps * n as f64;
            assert!(
                (f.roughness - estimate).abs() < 0.15 * estimate,
                "ε = {eps}: {f:?} vs {estimate}"
            );
            assert_eq!(f.roughness < CIRCLE_ROUGHNESS, accepted, "ε = {eps}: {f:?}");
            // Still a circle winding once: the rotation number survives the noise.
            let r = rho.rem_euclid(1.0);
            assert!((f.rotation_number - r.min(1.0 - r)).abs() < 5e-3, "{f:?}");
        }
    }
}
