//! Unequal swimmers: each swimmer has its own self-propelled speed U and length ℓ.
//!
//! An isolated swimmer moves at the velocity that its source induces at its sink
//! (paper §II): U = σ/(4πℓ²) in 3D and U = σ/(2πℓ) in 2D, so a swimmer of speed U and
//! length ℓ has the source strength σ = 4πUℓ² (3D) or 2πUℓ (2D). In units of swimmer
//! 1 (U₁ = ℓ₁ = 1, the units of the whole toolkit) a swimmer with speed ratio
//! u = U/U₁ and length ratio λ = ℓ/ℓ₁ induces
//!
//! ```text
//!   s · r/|r|^p,   s = u λ^(p−1)      (p = 3 in 3D, 2 in 2D)
//! ```
//!
//! at displacement r from its source (minus that from its sink): its *strength* s
//! relative to swimmer 1. Its source and sink are λ/2 ahead of and behind its centre,
//! and it turns with the crossflow difference between them divided by λ (paper
//! eq. 10 with ℓ = λ).

use crate::error::ModelError;
use crate::kernel::Kernel;

/// The speed and length of swimmer 2 relative to swimmer 1 (`docs/model.md`,
/// "Unequal swimmers").
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PairParameters {
    /// u = U₂/U₁.
    pub speed_ratio: f64,
    /// λ = ℓ₂/ℓ₁.
    pub length_ratio: f64,
}

impl Default for PairParameters {
    fn default() -> Self {
        Self::IDENTICAL
    }
}

impl PairParameters {
    /// Identical swimmers: u = λ = 1.
    pub const IDENTICAL: PairParameters = PairParameters {
        speed_ratio: 1.0,
        length_ratio: 1.0,
    };

    /// The smallest speed or length ratio accepted.
    pub const MIN_RATIO: f64 = 0.01;
    /// The largest speed or length ratio accepted.
    pub const MAX_RATIO: f64 = 100.0;

    /// The ratios u and λ, each checked to lie in [`MIN_RATIO`](Self::MIN_RATIO),
    /// [`MAX_RATIO`](Self::MAX_RATIO)] (a swimmer 100 times smaller or slower than
    /// the other is beyond the far-field model's use, and a zero or negative ratio is
    /// no swimmer).
    pub fn new(speed_ratio: f64, length_ratio: f64) -> Result<Self, ModelError> {
        for (name, value) in [("speed ratio", speed_ratio), ("length ratio", length_ratio)] {
            if !(Self::MIN_RATIO..=Self::MAX_RATIO).contains(&value) {
                return Err(ModelError::OutOfRange {
                    name,
                    value,
                    range: "between 0.01 and 100",
                });
            }
        }
        Ok(PairParameters {
            speed_ratio,
            length_ratio,
        })
    }

    /// Whether the swimmers are identical (u = λ = 1 exactly).
    pub fn is_identical(&self) -> bool {
        self.speed_ratio == 1.0 && self.length_ratio == 1.0
    }

    /// Swimmer 2's strength s = u λ^(p−1) relative to swimmer 1 for kernel `K`.
    pub fn strength<K: Kernel>(&self) -> f64 {
        self.speed_ratio * self.length_ratio.powf(K::EXPONENT - 1.0)
    }
}

#[cfg(test)]
mod tests {
    use super::PairParameters;
    use crate::{Kernel2d, Kernel3d};

    #[test]
    fn strength_follows_from_the_speed_relation() {
        // σ = 4πUℓ² (3D), 2πUℓ (2D), relative to swimmer 1's 4π and 2π.
        let p = PairParameters::new(1.5, 2.0).unwrap();
        assert_eq!(p.strength::<Kernel3d>(), 1.5 * 4.0);
        assert_eq!(p.strength::<Kernel2d>(), 1.5 * 2.0);
        assert_eq!(PairParameters::IDENTICAL.strength::<Kernel3d>(), 1.0);
    }

    #[test]
    fn bad_ratios_are_refused_by_name() {
        for (u, l, name) in [
            (0.0, 1.0, "speed ratio"),
            (f64::NAN, 1.0, "speed ratio"),
            (1.0, -2.0, "length ratio"),
            (1.0, 1e3, "length ratio"),
            (1.0, f64::INFINITY, "length ratio"),
        ] {
            let e = PairParameters::new(u, l).unwrap_err().to_string();
            assert!(e.starts_with(name), "{e}");
        }
    }
}
