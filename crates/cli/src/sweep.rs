//! The argument syntax of sweeps: grid axes `start:stop:count`, the parameters of a
//! non-planar slice (a value or an axis), shards `K/N`, and points files. The sweeps
//! themselves are `cohesion_studies::sweep`; their files are [`crate::sweep_files`].
//! Also the flags shared by the sweep commands ([`SweepArgs`]).

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use cohesion_model::ModelKind;
use cohesion_studies::ClassifyOptions;
use cohesion_studies::sweep::{
    Axis, AxisLabel, PointsDescription, SliceParameter, SweepDescription,
};

use crate::flags::{flag, to_cli};
/// Points files, read by [`crate::points_file`].
pub use crate::points_file::read_points;
use crate::sweep_files::{Outcome, RunSweep, Summary};

/// An upper estimate of the bytes of a row of a sweep's CSV, for the free-space check.
pub const ROW_BYTES: u128 = 256;

/// Parses the axis `start:stop:count` of the option field `name` (angles may use
/// `pi`, e.g. `-pi:pi:25`) and validates it; returns it with its text as written.
pub fn parse_axis(name: &'static str, s: &str) -> Result<(AxisLabel, Axis)> {
    let parts: Vec<&str> = s.split(':').collect();
    if parts.len() != 3 {
        bail!("{}: expected start:stop:count, got {s:?}", flag(name));
    }
    let bound =
        |t: &str| crate::angle::parse_angle(t).map_err(|e| anyhow::anyhow!("{}: {e}", flag(name)));
    let (a, b) = (bound(parts[0])?, bound(parts[1])?);
    let n: usize = parts[2]
        .trim()
        .parse()
        .with_context(|| format!("{}: count {:?} is not a whole number", flag(name), parts[2]))?;
    let axis = Axis::new(a, b, n);
    axis.validate(name).map_err(to_cli)?;
    if name == "dtheta" {
        crate::angle::warn_radians("--dtheta", a.abs().max(b.abs()));
    }
    Ok((AxisLabel::from(s), axis))
}

/// Parses a parameter of a non-planar slice: a value, or an axis if it contains `:`.
pub fn parse_parameter(name: &'static str, s: &str) -> Result<(AxisLabel, SliceParameter)> {
    if s.contains(':') {
        let (label, axis) = parse_axis(name, s)?;
        Ok((label, SliceParameter::Grid(axis)))
    } else {
        let v = crate::angle::parse_angle(s).map_err(|e| anyhow::anyhow!("{}: {e}", flag(name)))?;
        cohesion_studies::finite(name, v).map_err(to_cli)?;
        Ok((AxisLabel::from(s), SliceParameter::Value(v)))
    }
}

/// Parses `K/N`.
pub fn parse_shard(s: &str) -> Result<(usize, usize), String> {
    let (k, n) = s
        .split_once('/')
        .ok_or_else(|| format!("invalid shard {s:?}: expected K/N"))?;
    let (k, n): (usize, usize) = (
        k.trim()
            .parse()
            .map_err(|_| format!("invalid shard {s:?}"))?,
        n.trim()
            .parse()
            .map_err(|_| format!("invalid shard {s:?}"))?,
    );
    if n == 0 || k == 0 || k > n {
        return Err(format!("invalid shard {s:?}: need 1 ≤ K ≤ N"));
    }
    Ok((k, n))
}

/// Options shared by the sweep commands.
#[derive(Clone, Debug, clap::Args)]
pub struct SweepArgs {
    /// Output CSV (a JSON sidecar `<out>.json` is written beside it).
    #[arg(long)]
    pub out: PathBuf,
    /// Continue an interrupted run of the same sweep.
    #[arg(long)]
    pub resume: bool,
    /// Compute only part K of N (deterministic: the points with index ≡ K − 1 mod N).
    #[arg(long, value_parser = parse_shard)]
    pub shard: Option<(usize, usize)>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
    /// Stop after this many new points, as if killed (for testing --resume).
    #[arg(long, hide = true)]
    pub stop_after: Option<usize>,
    /// Planar sweeps: classify every configuration, not one per symmetry orbit
    /// (the mirror Δx → −Δx, Δθ → −Δθ and, at Δθ = 0, Δy → −Δy) with the others
    /// filled from it.
    #[arg(long)]
    pub no_symmetry: bool,
    /// Print a JSON summary (output, points, computed, classified, resumed, class
    /// counts and fractions) on stdout.
    #[arg(long)]
    pub json: bool,
    /// Classifier thresholds.
    #[command(flatten)]
    pub options: crate::args::ClassifyFlags,
    /// Swimmer 2's speed and length ratios.
    #[command(flatten)]
    pub pair: crate::pairflags::PairFlags,
}

impl SweepArgs {
    /// The run options of the file layer.
    pub fn run(&self) -> RunSweep {
        RunSweep {
            out: self.out.clone(),
            resume: self.resume,
            shard: self.shard,
            threads: self.threads,
            stop_after: self.stop_after,
            symmetry: !self.no_symmetry,
        }
    }

    /// The classifier options with swimmer 2's ratios, checked for `model` (the rings
    /// take identical swimmers only).
    pub fn classify_options(&self, model: ModelKind) -> Result<ClassifyOptions> {
        classify_options(&self.options, &self.pair, model)
    }

    /// The description of a sweep of `count` points with these options.
    pub fn describe(
        &self,
        model: ModelKind,
        points: PointsDescription,
        options: ClassifyOptions,
        count: usize,
    ) -> SweepDescription {
        SweepDescription {
            model,
            points,
            options,
            version: env!("CARGO_PKG_VERSION").into(),
            count,
            symmetry: false,
        }
    }

    /// Prints the `--json` summary of a run, if asked.
    pub fn summary<P>(
        &self,
        spec: &SweepDescription,
        o: &Outcome<P>,
        plot: Option<&PathBuf>,
    ) -> Result<()> {
        if self.json {
            let mut s = Summary::of(&self.out, spec.model, spec.count, self.shard, o);
            s.plot = plot.cloned();
            s.pair = (!spec.options.pair.is_identical()).then_some(spec.options.pair);
            crate::json::print_json(&s)?;
        }
        Ok(())
    }
}

/// The classifier options of `flags` with swimmer 2's ratios `pair`, checked for
/// `model`: a bad ratio, or a ratio other than 1 with the rings, names its flag.
pub fn classify_options(
    flags: &crate::args::ClassifyFlags,
    pair: &crate::pairflags::PairFlags,
    model: ModelKind,
) -> Result<ClassifyOptions> {
    let mut o = flags.options()?;
    o.pair = pair.parameters()?;
    cohesion_studies::classify::check_pair_model(model, o.pair).map_err(to_cli)?;
    Ok(o)
}
