//! Slices of the non-planar phase diagram: `cohesion phase --nonplanar`, two of the
//! paper's four parameters (Δx, Δy, Δα, Δβ; Δz fixed) on a grid
//! (`cohesion_studies::sweep::NonPlanarSlice`), every point classified by
//! `cohesion_studies::sweep::sweep_nonplanar`, with the resumable, shardable files
//! of [`crate::sweep_files`].

use anyhow::{Result, bail};
use cohesion_model::ModelKind;
use cohesion_plot::phase::plot_nonplanar_slice;
use cohesion_studies::ClassifyOptions;
use cohesion_studies::classify::PaperParameters;
use cohesion_studies::sweep::{
    NonPlanarDescription, NonPlanarSlice, PointsDescription, SweepDescription, sweep_nonplanar,
};

use std::path::PathBuf;

use crate::sweep::SweepArgs;
use crate::sweep::parse_parameter;
use crate::sweep_files::{self, NONPLANAR_HEADER, Outcome, RunSweep, nonplanar_row};

/// The specs of a non-planar slice: Δx, Δy, Δα°, Δβ° (each a value or a grid
/// `start:stop:count`, exactly two grids) and Δz.
pub struct SliceSpec<'a> {
    /// Δx.
    pub dx: &'a str,
    /// Δy.
    pub dy: &'a str,
    /// Δα, degrees.
    pub dalpha: &'a str,
    /// Δβ, degrees.
    pub dbeta: &'a str,
    /// Δz.
    pub dz: f64,
}

/// Runs (or resumes) the sweep of a non-planar slice into the files of `run` and
/// reports it on stderr.
pub fn slice(
    spec: &SliceSpec,
    run: &RunSweep,
    o: &ClassifyOptions,
) -> Result<(SweepDescription, Outcome<PaperParameters>, NonPlanarSlice)> {
    o.validate()?;
    cohesion_model::finite("dz", spec.dz)?;
    let (lx, dx) = parse_parameter("dx", spec.dx)?;
    let (ly, dy) = parse_parameter("dy", spec.dy)?;
    let (la, dalpha_deg) = parse_parameter("dalpha_deg", spec.dalpha)?;
    let (lb, dbeta_deg) = parse_parameter("dbeta_deg", spec.dbeta)?;
    let slice = NonPlanarSlice {
        dx,
        dy,
        dz: spec.dz,
        dalpha_deg,
        dbeta_deg,
    };
    let points = slice.points_within(&crate::limits::budget())?;
    let n = points.len() as u128;
    let rows = n * crate::sweep::ROW_BYTES;
    crate::limits::check_disk(
        &run.out,
        "the non-planar slice",
        &format!("{n} points"),
        rows,
    )?;
    let desc = PointsDescription::NonPlanar(NonPlanarDescription::new([lx, ly, la, lb], spec.dz));
    let description = SweepDescription {
        model: ModelKind::ThreeD,
        points: desc,
        options: *o,
        version: env!("CARGO_PKG_VERSION").into(),
        count: points.len(),
        // The non-planar sweep computes every point.
        symmetry: false,
    };
    let outcome = sweep_files::run(
        &description,
        NONPLANAR_HEADER,
        &points,
        run,
        nonplanar_row,
        |options, progress, sink| sweep_nonplanar(&points, o, options, progress, sink),
    )?;
    sweep_files::report(&outcome, &run.out);
    Ok((description, outcome, slice))
}

/// `cohesion phase --nonplanar`: the slice `spec` of `model` (which must be 3d; a
/// planar `dtheta` is refused) with the sweep options `s`, plotted to `plot`.
pub fn run(
    model: ModelKind,
    dtheta: f64,
    spec: &SliceSpec,
    s: &SweepArgs,
    plot: Option<&PathBuf>,
) -> Result<()> {
    if model != ModelKind::ThreeD {
        bail!("--nonplanar needs --model 3d, got --model {model}");
    }
    if dtheta != 0.0 {
        bail!("--dtheta is planar; a non-planar slice takes --dalpha and --dbeta (degrees)");
    }
    crate::pairflags::identical_only(&s.pair, "non-planar pairs (--nonplanar)")?;
    let (description, outcome, slice) = slice(spec, &s.run(), &s.options.options()?)?;
    if let Some(path) = plot {
        crate::files::write_svg(path, plot_nonplanar_slice(&slice, &outcome.classes))?;
    }
    s.summary(&description, &outcome, plot)
}

/// The number of points of the slice `spec` of `model` with the sweep options `s`,
/// after every check [`run`] makes before it computes (for `cohesion slurm`).
pub fn plan(model: ModelKind, dtheta: f64, spec: &SliceSpec, s: &SweepArgs) -> Result<usize> {
    if model != ModelKind::ThreeD {
        bail!("--nonplanar needs --model 3d, got --model {model}");
    }
    if dtheta != 0.0 {
        bail!("--dtheta is planar; a non-planar slice takes --dalpha and --dbeta (degrees)");
    }
    crate::pairflags::identical_only(&s.pair, "non-planar pairs (--nonplanar)")?;
    s.options.options()?.validate()?;
    cohesion_model::finite("dz", spec.dz)?;
    let slice = NonPlanarSlice {
        dx: parse_parameter("dx", spec.dx)?.1,
        dy: parse_parameter("dy", spec.dy)?.1,
        dz: spec.dz,
        dalpha_deg: parse_parameter("dalpha_deg", spec.dalpha)?.1,
        dbeta_deg: parse_parameter("dbeta_deg", spec.dbeta)?.1,
    };
    let varied = slice.varied_within(&crate::limits::budget())?;
    let params = slice.parameters();
    let count = |k: usize| match params[k] {
        cohesion_studies::sweep::SliceParameter::Grid(axis) => axis.count,
        cohesion_studies::sweep::SliceParameter::Value(_) => 1,
    };
    Ok(count(varied[0]) * count(varied[1]))
}
