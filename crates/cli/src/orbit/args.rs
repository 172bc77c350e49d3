//! The clap arguments of `cohesion orbit` and `cohesion orbit-family` and their
//! conversion into the studies' options.

use std::path::PathBuf;

use anyhow::{Result, bail};
use cohesion_model::{ModelKind, PairParameters};
use cohesion_studies::orbit::{FamilyOptions, RefineOptions};

/// Samples per period of the plotted run of `cohesion orbit --plot`.
pub const SAMPLES_PER_PERIOD: f64 = 200.0;

/// Why `orbit-family` refuses unequal swimmers.
pub const UNEQUAL: &str = "families of orbits (the cycles of unequal swimmers are isolated: `cohesion orbit --speed-ratio` refines one, `cohesion continue --orbit` continues it in a ratio)";

/// Arguments of `cohesion orbit`.
#[derive(Clone, Debug, clap::Args)]
pub struct OrbitArgs {
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Guess: Δx.
    #[arg(long, allow_hyphen_values = true)]
    pub dx: f64,
    /// Guess: Δy.
    #[arg(long, allow_hyphen_values = true)]
    pub dy: f64,
    /// Guess: Δθ (radians; pi/4 and 45deg accepted).
    #[arg(long, allow_hyphen_values = true, value_parser = crate::angle::parse_angle, default_value = "0",
          conflicts_with_all = ["dz", "dalpha", "dbeta"])]
    pub dtheta: f64,
    /// Integration tolerance of the shooting and the monodromy matrix.
    #[arg(long, default_value_t = cohesion_studies::orbit::RefineOptions::default().rtol)]
    pub rtol: f64,
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
    /// Plot the lab-frame paths over `--periods` periods.
    #[arg(long, value_parser = crate::files::svg_path)]
    pub plot: Option<PathBuf>,
    /// Periods to plot.
    #[arg(long, default_value_t = 3.0)]
    pub periods: f64,
    /// Non-planar guess (paper §III.D convention, `docs/model.md`).
    #[command(flatten)]
    pub nonplanar: crate::args::NonPlanarArgs,
    /// Also the stability of the (planar, 3d) orbit to out-of-plane tilts.
    #[arg(long)]
    pub transverse: bool,
    /// Swimmer 2's speed and length ratios: other than 1, the isolated cycle of the
    /// unequal pair by full-period shooting (no reversor is left).
    #[command(flatten)]
    pub pair: crate::pairflags::PairFlags,
    /// Unequal swimmers: a guess of the cycle's period (default: the classifier's
    /// cycle through the guess, or the motion's first return).
    #[arg(long, allow_hyphen_values = true)]
    pub period: Option<f64>,
}

impl OrbitArgs {
    /// The refinement options, validated.
    pub fn options(&self) -> Result<RefineOptions> {
        let o = RefineOptions { rtol: self.rtol };
        o.validate().map_err(crate::flags::to_cli)?;
        Ok(o)
    }

    /// Draws the lab-frame run of the pair with ratios `p` from the orbit's point
    /// `state` over `--periods` periods of length `period`, where `--plot` asks.
    pub fn plot_orbit(&self, state: [f64; 3], period: f64, p: PairParameters) -> Result<()> {
        let Some(path) = &self.plot else {
            return Ok(());
        };
        let run = cohesion_studies::simulate::RunOptions {
            t_end: self.plot_periods()? * period,
            output_dt: Some(period / SAMPLES_PER_PERIOD),
            ..cohesion_studies::simulate::RunOptions::for_plots()
        };
        let init = cohesion_studies::simulate::Initial::planar(self.model, state)?.with_pair(p)?;
        let out = cohesion_studies::simulate::simulate(init, &run)?;
        crate::plot::trajectory(path, &out)
    }

    /// The number of periods to plot, checked.
    pub fn plot_periods(&self) -> Result<f64> {
        if !(self.periods.is_finite() && self.periods > 0.0) {
            bail!("--periods must be positive, got {}", self.periods);
        }
        Ok(self.periods)
    }
}

/// The family options of `cohesion orbit-family` (shared with the commands that
/// continue a family: `state-space`, `figure`, `demo`, `report`, `bench`).
#[derive(Clone, Debug, clap::Args)]
pub struct FamilyArgs {
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Start of the family: DX,DY,DTHETA (a guess, refined first).
    #[arg(long, allow_hyphen_values = true)]
    pub from: String,
    /// Members to compute (in both directions from the start together).
    #[arg(long, default_value_t = cohesion_studies::orbit::FamilyOptions::default().points)]
    pub points: usize,
    /// Continuation step along the family.
    #[arg(long, default_value_t = cohesion_studies::orbit::FamilyOptions::default().step)]
    pub step: f64,
    /// Stop when the half period exceeds this.
    #[arg(long, default_value_t = cohesion_studies::orbit::FamilyOptions::default().max_half_period)]
    pub max_half_period: f64,
    /// Integration tolerance.
    #[arg(long, default_value_t = cohesion_studies::orbit::FamilyOptions::default().rtol)]
    pub rtol: f64,
    /// Write the family as CSV.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Plot period against the family coordinate and the orbits in the reduced space.
    #[arg(long, value_parser = crate::files::svg_path)]
    pub plot: Option<PathBuf>,
    /// Also the transverse (tilt) multiplier and precession of every member (3d), in
    /// the CSV and as a map (`<plot>` with `-transverse` before the extension).
    #[arg(long)]
    pub transverse: bool,
}

impl FamilyArgs {
    /// The family options, validated.
    pub fn options(&self) -> Result<FamilyOptions> {
        let o = FamilyOptions {
            points: self.points,
            step: self.step,
            max_half_period: self.max_half_period,
            rtol: self.rtol,
            multipliers: false,
        };
        o.validate().map_err(crate::flags::to_cli)?;
        Ok(o)
    }
}

/// Arguments of `cohesion orbit-family`: the family options and `--json`.
#[derive(Clone, Debug, clap::Args)]
pub struct FamilyCommand {
    /// The family.
    #[command(flatten)]
    pub family: FamilyArgs,
    /// Swimmer 2's speed and length ratios: 1 only (as for `orbit`).
    #[command(flatten)]
    pub pair: crate::pairflags::PairFlags,
    /// Print the family as JSON (members with their period, multipliers and class,
    /// and the summary).
    #[arg(long)]
    pub json: bool,
}

/// Parses a reduced state "Δx,Δy,Δθ" (angles in the units `crate::angle` accepts)
/// given to option `name`.
pub fn parse_state(text: &str, name: &str) -> Result<[f64; 3]> {
    let v: Vec<f64> = text
        .split(',')
        .map(|s| crate::angle::parse_angle(s.trim()).map_err(|e| anyhow::anyhow!("{name}: {e}")))
        .collect::<Result<_>>()?;
    if v.len() != 3 {
        bail!("{name} needs three values DX,DY,DTHETA, got {text:?}");
    }
    Ok([v[0], v[1], v[2]])
}
