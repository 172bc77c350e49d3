//! The physical parameters of a pair that a study can vary: swimmer 2's speed ratio
//! u = U₂/U₁ and length ratio λ = ℓ₂/ℓ₁ ([`cohesion_model::parameters`]).

use cohesion_model::PairParameters;

use crate::error::{Result, StudyError};

/// Which ratio a study varies.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "kebab-case")]
pub enum PairParameter {
    /// u = U₂/U₁.
    SpeedRatio,
    /// λ = ℓ₂/ℓ₁.
    LengthRatio,
}

impl PairParameter {
    /// Its index in `PlanarPair::field_and_parameter_derivatives` (0 for u, 1 for λ).
    pub fn index(self) -> usize {
        match self {
            PairParameter::SpeedRatio => 0,
            PairParameter::LengthRatio => 1,
        }
    }

    /// The command-line name (`speed-ratio`, `length-ratio`).
    pub fn name(self) -> &'static str {
        match self {
            PairParameter::SpeedRatio => "speed-ratio",
            PairParameter::LengthRatio => "length-ratio",
        }
    }

    /// Its symbol in text and plots.
    pub fn symbol(self) -> &'static str {
        match self {
            PairParameter::SpeedRatio => "u = U₂/U₁",
            PairParameter::LengthRatio => "λ = ℓ₂/ℓ₁",
        }
    }

    /// The other ratio (held fixed while this one varies).
    pub fn other(self) -> PairParameter {
        match self {
            PairParameter::SpeedRatio => PairParameter::LengthRatio,
            PairParameter::LengthRatio => PairParameter::SpeedRatio,
        }
    }

    /// Its value in `p`.
    pub fn of(self, p: &PairParameters) -> f64 {
        match self {
            PairParameter::SpeedRatio => p.speed_ratio,
            PairParameter::LengthRatio => p.length_ratio,
        }
    }

    /// `p` with this ratio set to `value` (checked: an error names the ratio).
    pub fn with(self, p: &PairParameters, value: f64) -> Result<PairParameters> {
        let (u, l) = match self {
            PairParameter::SpeedRatio => (value, p.length_ratio),
            PairParameter::LengthRatio => (p.speed_ratio, value),
        };
        PairParameters::new(u, l).map_err(|_| {
            StudyError::invalid(
                self.field(),
                value,
                "between 0.01 and 100 (swimmer 2 relative to swimmer 1)",
            )
        })
    }

    /// The options field that holds it (`speed_ratio`, `length_ratio`).
    pub fn field(self) -> &'static str {
        match self {
            PairParameter::SpeedRatio => "speed_ratio",
            PairParameter::LengthRatio => "length_ratio",
        }
    }
}

impl std::str::FromStr for PairParameter {
    type Err = StudyError;
    fn from_str(s: &str) -> Result<Self> {
        match s {
            "speed-ratio" | "speed_ratio" | "u" => Ok(PairParameter::SpeedRatio),
            "length-ratio" | "length_ratio" | "lambda" => Ok(PairParameter::LengthRatio),
            _ => Err(StudyError::invalid(
                "parameter",
                s,
                "speed-ratio or length-ratio",
            )),
        }
    }
}
