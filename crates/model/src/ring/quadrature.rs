//! How many material points the rigid fit of a ring needs: the trapezoidal rule over
//! the ring, with the number of points chosen from the distance of the other ring.
//!
//! The fit averages the velocity **u**(**y**(φ)) that another ring induces along the
//! receiving ring, a 2π-periodic function of φ. The M-point trapezoidal rule of such a
//! function, analytic in the strip |Im φ| < σ, has an error O(e^{−σM}) (L. N.
//! Trefethen and J. A. C. Weideman, "The exponentially convergent trapezoidal rule",
//! SIAM Review 56 (2014) 385, Thm. 3.2). The velocity is singular where the complex
//! distance² + μ² from **y**(φ) to the other core vanishes; for a core point at
//! distance D in the ring's plane, |**y**(φ) − **s**|² + μ² = 0 at cosh σ = 1 +
//! (D² + μ²)/(2a(a + D)) (so σ = ln(1 + D/a) for μ = 0). With D bounded below by the
//! centre distance less the two radii, M = 40/σ points (even, at least the model's
//! minimum, at most [`MAX_FIT_POINTS`]) keep the error near e^{−40} ≈ 4·10⁻¹⁸ of the
//! velocity's peak: from 16 points for distant rings to about 420 at contact, where a
//! fixed M = 64 erred by 10⁻³.

use std::borrow::Cow;
use std::sync::OnceLock;

use super::model::RingModel;

/// The most fitting points a ring uses (at contact with the default core: 424).
pub const MAX_FIT_POINTS: usize = 4096;

/// σM for the trapezoidal rule: e^{−40} ≈ 4·10⁻¹⁸.
const EXPONENT: f64 = 40.0;

impl RingModel {
    /// The number of fitting points of a ring whose centre is `centre_distance` from
    /// the closest other ring's centre: even, between [`RingModel::points`] and
    /// [`MAX_FIT_POINTS`].
    pub fn fit_points(&self, centre_distance: f64) -> usize {
        let a = self.radius;
        let d = (centre_distance - 2.0 * a).max(0.0);
        let sigma = (1.0 + (d * d + self.cutoff * self.cutoff) / (2.0 * a * (a + d))).acosh();
        let m = (EXPONENT / sigma).ceil();
        let m = if m.is_finite() {
            m as usize
        } else {
            MAX_FIT_POINTS
        };
        (m + m % 2).clamp(self.points, MAX_FIT_POINTS)
    }
}

/// A table of (cos φⱼ, sin φⱼ).
type Table = Box<[(f64, f64)]>;

/// (cos φⱼ, sin φⱼ), φⱼ = 2πj/M, for 0 ≤ j < M: computed once per even M up to
/// [`MAX_FIT_POINTS`] and kept, on each call for any other M.
pub fn circle(m: usize) -> Cow<'static, [(f64, f64)]> {
    static TABLES: [OnceLock<Table>; MAX_FIT_POINTS / 2 + 1] =
        [const { OnceLock::new() }; MAX_FIT_POINTS / 2 + 1];
    let make = || -> Table {
        (0..m)
            .map(|j| {
                let (s, c) = (std::f64::consts::TAU * j as f64 / m as f64).sin_cos();
                (c, s)
            })
            .collect()
    };
    if m.is_multiple_of(2) && m <= MAX_FIT_POINTS {
        Cow::Borrowed(&TABLES[m / 2].get_or_init(make)[..])
    } else {
        Cow::Owned(make().into_vec())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fit_points_grow_towards_contact() {
        let r = RingModel::standard();
        let m: Vec<usize> = [20.0, 3.0, 2.0, 1.5, 1.2, 1.05, 1.0, 0.5]
            .iter()
            .map(|&d| r.fit_points(d))
            .collect();
        assert!(m.windows(2).all(|w| w[0] <= w[1]), "{m:?}");
        assert_eq!(m[0], r.points);
        assert!(m.iter().all(|k| k % 2 == 0));
        // At contact: σ = acosh(1 + μ²/(2a²)) ≈ μ/a.
        let sigma = r.cutoff / r.radius;
        assert!((m[7] as f64 - 40.0 / sigma).abs() < 3.0, "{m:?}");
        assert_eq!(m[6], m[7]);
    }

    #[test]
    fn tables_are_the_circle() {
        for m in [16usize, 64, 430, 5001] {
            let t = circle(m);
            assert_eq!(t.len(), m);
            let k = m / 3;
            let (s, c) = (std::f64::consts::TAU * k as f64 / m as f64).sin_cos();
            assert_eq!(t[k], (c, s));
        }
    }
}
