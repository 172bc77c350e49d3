//! `--speed-ratio` and `--length-ratio`: swimmer 2's speed and length relative to
//! swimmer 1 (`docs/model.md`, "Unequal swimmers"), shared by every pair command.

use anyhow::Result;
use cohesion_model::PairParameters;

/// The flags of swimmer 2's speed and length ratios.
#[derive(Clone, Copy, Debug, clap::Args)]
pub struct PairFlags {
    /// Swimmer 2's self-propelled speed over swimmer 1's, u = U₂/U₁ (0.01 to 100).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub speed_ratio: f64,
    /// Swimmer 2's length over swimmer 1's, λ = ℓ₂/ℓ₁ (0.01 to 100).
    #[arg(long, default_value_t = 1.0, allow_hyphen_values = true)]
    pub length_ratio: f64,
}

impl PairFlags {
    /// The checked parameters; a bad value is an error naming its flag.
    pub fn parameters(&self) -> Result<PairParameters> {
        PairParameters::new(self.speed_ratio, self.length_ratio).map_err(|e| {
            let e = e.to_string();
            let flag = if e.starts_with("speed") {
                "--speed-ratio"
            } else {
                "--length-ratio"
            };
            anyhow::anyhow!("{flag}: {e}")
        })
    }
}

/// Refuses ratios other than 1 for a study (`what`) that takes identical swimmers
/// only; the error names the flag and its value.
pub fn identical_only(p: &PairFlags, what: &str) -> Result<()> {
    let p = p.parameters()?;
    for (flag, v) in [
        ("--speed-ratio", p.speed_ratio),
        ("--length-ratio", p.length_ratio),
    ] {
        if v != 1.0 {
            anyhow::bail!("{flag} {v}: {what} take identical swimmers only (1)");
        }
    }
    Ok(())
}
