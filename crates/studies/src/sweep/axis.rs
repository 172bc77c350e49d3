//! Grid axes: `count` evenly spaced values from `start` to `stop`, both ends
//! included.
//!
//! The k-th value of an axis with n ≥ 2 points is xₖ = a + (b − a)·k/(n − 1), computed
//! in this order so that every caller (sweeps, plots, merges) gets the same bits.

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

    /// Checks the axis: finite bounds, at least one value, not reversed, and a single
    /// value only with `start` = `stop`. `option` names the axis in the error.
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
        Ok(())
    }

    /// The k-th value (k < `count`).
    pub fn value(&self, k: usize) -> f64 {
        if self.count <= 1 {
            self.start
        } else {
            self.start + (self.stop - self.start) * k as f64 / (self.count - 1) as f64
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

/// `start:stop:count`.
impl std::fmt::Display for Axis {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(f, "{}:{}:{}", self.start, self.stop, self.count)
    }
}

/// The number of points of a product of axes of these sizes, or
/// [`StudyError::TooLarge`] (naming `option`) above [`MAX_POINTS`].
pub fn product(option: &'static str, sizes: &[usize]) -> Result<usize> {
    let n = sizes
        .iter()
        .try_fold(1usize, |acc, &s| acc.checked_mul(s))
        .filter(|&n| n as u128 <= MAX_POINTS);
    n.ok_or_else(|| StudyError::TooLarge {
        option,
        value: format!("{sizes:?}"),
        requested: sizes
            .iter()
            .fold(1u128, |acc, &s| acc.saturating_mul(s as u128)),
        unit: "points",
        limit: MAX_POINTS,
    })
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
        assert!(Axis::new(0.0, 1.0, 0).validate("dx").is_err());
        assert!(Axis::new(1.0, 0.0, 3).validate("dx").is_err());
        assert!(Axis::new(f64::NAN, 0.0, 3).validate("dx").is_err());
        assert!(Axis::new(0.0, 1.0, 1).validate("dx").is_err());
        assert!(Axis::new(1.0, 1.0, 1).validate("dx").is_ok());
        assert!(product("dx", &[usize::MAX, 2]).is_err());
        assert_eq!(product("dx", &[3, 4, 5]).unwrap(), 60);
    }
}
