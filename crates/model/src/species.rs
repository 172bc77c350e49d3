//! Per-swimmer speed and length (`docs/model.md`, "Unequal swimmers: N swimmers and
//! the non-planar pair").
//!
//! Swimmer i has its own self-propelled speed Uᵢ and length ℓᵢ, in the units of the
//! reference swimmer (U = ℓ = 1). The paper's relation U = σ/(4πℓ²) (3D) or
//! U = σ/(2πℓ) (2D) gives it the source strength, relative to the reference,
//!
//! ```text
//!   sᵢ = Uᵢ ℓᵢ^(p−1)        (p = 3 in 3D, 2 in 2D),
//! ```
//!
//! its source at **x**ᵢ + (ℓᵢ/2) **n**ᵢ and its sink at **x**ᵢ − (ℓᵢ/2) **n**ᵢ. It moves at
//! Uᵢ **n**ᵢ plus the mean of the velocities induced at its source and sink, and turns
//! with dn/dt = (1/ℓᵢ) P⊥(v_f − v_b) (paper eq. 10 with its own ℓ).
//!
//! [`Bodies`] gives the fields these numbers per swimmer: [`Identical`] (every
//! swimmer the reference; its constants 1 and ½ make the general expressions the
//! identical swimmers' to the bit, since x·1 = x and x/1 = x exactly) or a
//! [`BodyTable`] built from [`Species`].

use crate::error::ModelError;
use crate::kernel::Kernel;
use crate::parameters::PairParameters;

/// The speed and length of one swimmer relative to the reference swimmer.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Species {
    /// U (reference: 1).
    pub speed: f64,
    /// ℓ (reference: 1).
    pub length: f64,
}

impl Default for Species {
    fn default() -> Self {
        Self::UNIT
    }
}

impl From<PairParameters> for Species {
    /// Swimmer 2 of a pair: speed u and length λ.
    fn from(p: PairParameters) -> Self {
        Species {
            speed: p.speed_ratio,
            length: p.length_ratio,
        }
    }
}

impl Species {
    /// The reference swimmer: U = ℓ = 1.
    pub const UNIT: Species = Species {
        speed: 1.0,
        length: 1.0,
    };

    /// Swimmer `index` (0-based; messages number from 1) with speed and length each in
    /// [`PairParameters::MIN_RATIO`], [`PairParameters::MAX_RATIO`]] (the range of the
    /// pair's ratios).
    pub fn new(index: usize, speed: f64, length: f64) -> Result<Self, ModelError> {
        for (what, value) in [("speed", speed), ("length", length)] {
            if !(PairParameters::MIN_RATIO..=PairParameters::MAX_RATIO).contains(&value) {
                return Err(ModelError::SwimmerOutOfRange {
                    index,
                    what,
                    value,
                    range: "between 0.01 and 100",
                });
            }
        }
        Ok(Species { speed, length })
    }

    /// Whether this is the reference swimmer (U = ℓ = 1 exactly).
    pub fn is_unit(&self) -> bool {
        self.speed == 1.0 && self.length == 1.0
    }

    /// The strength s = U ℓ^(p−1) relative to the reference for kernel `K`.
    pub fn strength<K: Kernel>(&self) -> f64 {
        self.speed * self.length.powf(K::EXPONENT - 1.0)
    }
}

/// What the fields need per swimmer.
pub trait Bodies: Sync {
    /// Source strength sᵢ relative to the reference.
    fn strength(&self, i: usize) -> f64;
    /// ℓᵢ/2: the distance of the source and sink from the centre.
    fn half_length(&self, i: usize) -> f64;
    /// Self-propelled speed Uᵢ.
    fn speed(&self, i: usize) -> f64;
    /// Length ℓᵢ.
    fn length(&self, i: usize) -> f64;
}

/// Every swimmer the reference swimmer.
#[derive(Clone, Copy, Debug, Default)]
pub struct Identical;

impl Bodies for Identical {
    #[inline(always)]
    fn strength(&self, _: usize) -> f64 {
        1.0
    }
    #[inline(always)]
    fn half_length(&self, _: usize) -> f64 {
        0.5
    }
    #[inline(always)]
    fn speed(&self, _: usize) -> f64 {
        1.0
    }
    #[inline(always)]
    fn length(&self, _: usize) -> f64 {
        1.0
    }
}

/// Per-swimmer numbers, precomputed for one kernel.
#[derive(Clone, Debug, PartialEq)]
pub struct BodyTable {
    /// sᵢ.
    pub strength: Vec<f64>,
    /// ℓᵢ/2.
    pub half: Vec<f64>,
    /// Uᵢ.
    pub speed: Vec<f64>,
    /// ℓᵢ.
    pub length: Vec<f64>,
}

impl BodyTable {
    /// The table of `species` for kernel `K`.
    pub fn new<K: Kernel>(species: &[Species]) -> Self {
        BodyTable {
            strength: species.iter().map(Species::strength::<K>).collect(),
            half: species.iter().map(|s| 0.5 * s.length).collect(),
            speed: species.iter().map(|s| s.speed).collect(),
            length: species.iter().map(|s| s.length).collect(),
        }
    }

    /// The largest length (the reach of contact searches).
    pub fn longest(&self) -> f64 {
        self.length.iter().copied().fold(0.0, f64::max)
    }
}

impl Bodies for BodyTable {
    #[inline]
    fn strength(&self, i: usize) -> f64 {
        self.strength[i]
    }
    #[inline]
    fn half_length(&self, i: usize) -> f64 {
        self.half[i]
    }
    #[inline]
    fn speed(&self, i: usize) -> f64 {
        self.speed[i]
    }
    #[inline]
    fn length(&self, i: usize) -> f64 {
        self.length[i]
    }
}
