//! Grid axes: `count` evenly spaced values from `start` to `stop`, both ends
//! included.
//!
//! The k-th value of an axis with n ≥ 2 points is xₖ = a + (b − a)·k/(n − 1) in the
//! lower half (2k ≤ n − 1) and xₖ = b − (b − a)·(n − 1 − k)/(n − 1) in the upper half,
//! computed in this order so that every caller (sweeps, plots, merges) gets the same
//! bits. Counting from the nearer end makes an axis symmetric about 0 (a = −b)
//! exactly symmetric, x₍ₙ₋₁₋ₖ₎ = −xₖ bitwise: with u = (b − a)·k/(n − 1) rounded,
//! fl(b − u) = −fl(−b + u), as rounding commutes with negation. (The one-sided formula
//! a + (b − a)·k/(n − 1) is not: on −3:3:101, 36 of the 101 values have no exact
//! negative.) The symmetry sweeps ([`super::symmetry`]) find their images by this.

use crate::error::{Result, StudyError};

/// A grid axis: `count` evenly spaced values from `start` to `stop` (both
/// included). A single point (`count` = 1) needs `start` = `stop`.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct Axis {
    /// First value.
    pub start: f64,
    /// Last value.
    pub stop: f64,
    /// Number of values (at least 1).
    pub count: usize,
}

impl Axis {
    /// The axis `start:stop:count` (not yet validated: see [`Axis::validate`]).
    pub const fn new(start: f64, stop: f64, count: usize) -> Axis {
        Axis { start, stop, count }
    }

    /// The axis of one value.
    pub const fn single(value: f64) -> Axis {
        Axis::new(value, value, 1)
    }

    /// Checks the axis: finite bounds, at least one value, not reversed, a single
    /// value only with `start` = `stop`, and for two or more values a finite width
    /// `stop − start` and distinct, finite values (the spacing at both ends is
    /// positive in floating point). `option` names the axis in the error.
    pub fn validate(&self, option: &'static str) -> Result<()> {
        let (a, b, n) = (self.start, self.stop, self.count);
        let invalid = |expected: &str| Err(StudyError::invalid(option, self, expected));
        if !(a.is_finite() && b.is_finite()) {
            return invalid("a grid with finite bounds");
        }
        if n == 0 {
            return invalid("a non-empty grid (the grid is empty: count 0)");
        }
        if b < a {
            return invalid("a grid that is not reversed (stop at least start)");
        }
        if n == 1 && a != b {
            return invalid("a grid whose single point has start = stop");
        }
        if n > 1 && !(b - a).is_finite() {
            return invalid("a grid whose width stop − start is finite");
        }
        if n > 1 && !self.distinct() {
            return invalid(
                "a grid of distinct values (start < stop, and a spacing that is not lost to rounding)",
            );
        }
        Ok(())
    }

    /// Whether the first two and the last two values differ (n ≥ 2).
    fn distinct(&self) -> bool {
        let n = self.count;
        let (first, last) = (
            self.value(1) - self.value(0),
            self.value(n - 1) - self.value(n - 2),
        );
        first > 0.0 && last > 0.0 && first.is_finite() && last.is_finite()
    }

    /// The k-th value (k < `count`), counted from the nearer end (module doc).
    pub fn value(&self, k: usize) -> f64 {
        let n = self.count;
        if n <= 1 {
            return self.start;
        }
        let step = |j: usize| (self.stop - self.start) * j as f64 / (n - 1) as f64;
        if 2 * k < n {
            self.start + step(k)
        } else {
            self.stop - step(n - 1 - k)
        }
    }

    /// The values, in increasing order.
    pub fn values(&self) -> Vec<f64> {
        (0..self.count).map(|k| self.value(k)).collect()
    }

    /// The spacing of the first two values (`None` for a single value).
    pub fn spacing(&self) -> Option<f64> {
        (self.count > 1).then(|| self.value(1) - self.value(0))
    }
}

/// `start:stop:count` (bounds beyond 10¹⁵ or below 10⁻⁴ in exponent form).
impl std::fmt::Display for Axis {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{}:{}:{}",
            short(self.start),
            short(self.stop),
            self.count
        )
    }
}

/// `x` as `{}` unless that would be long (`1e308`, not 309 digits).
fn short(x: f64) -> String {
    let a = x.abs();
    if a != 0.0 && a.is_finite() && !(1e-4..1e15).contains(&a) {
        format!("{x:e}")
    } else {
        x.to_string()
    }
}

/// The number of points of a product of axes of these sizes (each named by `names`),
/// or [`StudyError::TooLarge`] (naming `option`, e.g. `grid`, with the sizes as
/// `101 (dx) × 101 (dy)`) above [`MAX_POINTS`].
pub fn product(option: &'static str, names: &[&str], sizes: &[usize]) -> Result<usize> {
    let n = sizes
        .iter()
        .try_fold(1usize, |acc, &s| acc.checked_mul(s))
        .filter(|&n| n as u128 <= MAX_POINTS);
    n.ok_or_else(|| StudyError::TooLarge {
        option,
        value: describe(names, sizes),
        requested: sizes
            .iter()
            .fold(1u128, |acc, &s| acc.saturating_mul(s as u128)),
        unit: "points",
        limit: MAX_POINTS,
    })
}

/// `101 (dx) × 101 (dy)`.
pub fn describe(names: &[&str], sizes: &[usize]) -> String {
    let parts: Vec<String> = names
        .iter()
        .zip(sizes)
        .map(|(name, size)| format!("{size} ({name})"))
        .collect();
    parts.join(" × ")
}

/// The largest sweep: 2³² points (the results of a sweep are held in memory, about
/// 200 bytes each).
pub const MAX_POINTS: u128 = 1 << 32;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn values_and_checks() {
        assert_eq!(Axis::new(-1.0, 1.0, 3).values(), [-1.0, 0.0, 1.0]);
        assert_eq!(Axis::single(2.0).values(), [2.0]);
        // Symmetric about 0: every value's negative is a value, bit for bit.
        for (b, n) in [
            (3.0, 101),
            (5.0, 101),
            (3.0, 40),
            (std::f64::consts::PI, 25),
        ] {
            let v = Axis::new(-b, b, n).values();
            assert!((0..n).all(|k| v[n - 1 - k] == -v[k]), "-{b}:{b}:{n}");
            assert_eq!((v[0], v[n - 1]), (-b, b));
            assert!(v.windows(2).all(|w| w[0] < w[1]));
        }
        assert!(Axis::new(0.0, 1.0, 0).validate("dx").is_err());
        assert!(Axis::new(1.0, 0.0, 3).validate("dx").is_err());
        assert!(Axis::new(f64::NAN, 0.0, 3).validate("dx").is_err());
        assert!(Axis::new(0.0, 1.0, 1).validate("dx").is_err());
        assert!(Axis::new(1.0, 1.0, 1).validate("dx").is_ok());
        // Infinite width, a spacing lost to rounding, and duplicate values.
        assert!(Axis::new(-1e308, 1e308, 3).validate("dx").is_err());
        assert!(Axis::new(1.0, 1.0 + 1e-15, 100).validate("dx").is_err());
        assert!(Axis::new(1.0, 1.0, 2).validate("dx").is_err());
        assert!(Axis::new(-1e300, 1e300, 3).validate("dx").is_ok());
        assert_eq!(Axis::new(-1e308, 0.5, 3).to_string(), "-1e308:0.5:3");
        let e = product("grid", &["dx", "dy"], &[usize::MAX, 2]).unwrap_err();
        assert!(
            e.to_string()
                .starts_with(&format!("grid = {} (dx) × 2 (dy)", usize::MAX))
        );
        assert_eq!(product("grid", &["a", "b", "c"], &[3, 4, 5]).unwrap(), 60);
    }
}
