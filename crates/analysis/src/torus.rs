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
        assert!(f.roughness < 20.0, "{f:?}");
    }

    /// Scattered points (a deterministic pseudo-random cloud) are rough: roughness of
    /// order N.
    #[test]
    fn scatter_is_rough() {
        let mut s: u64 = 12345;
        let mut next = || {
            s = s
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            (s >> 11) as f64 / (1u64 << 53) as f64
        };
        let pts: Vec<Vec<f64>> = (0..400).map(|_| vec![next(), next(), next()]).collect();
        let f = circle_fit(&pts).unwrap();
        assert!(f.roughness > 50.0, "{f:?}");
    }
}
