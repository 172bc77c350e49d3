//! Slices of the non-planar phase diagram: `cohesion phase --nonplanar`, two of the
//! paper's four parameters (Δx, Δy, Δα, Δβ; Δz fixed) on a grid
//! (`cohesion_studies::sweep::NonPlanarSlice`), every point classified by
//! `cohesion_studies::sweep::sweep_nonplanar`, with the resumable, shardable files
//! of [`crate::sweep_files`].

use anyhow::{Result, bail};
use cohesion_plot::phase::plot_nonplanar_slice;
use cohesion_studies::sweep::{
    NonPlanarDescription, NonPlanarSlice, PointsDescription, sweep_nonplanar,
};

use crate::phase::PhaseArgs;
use crate::sweep::parse_parameter;
use crate::sweep_files::{self, NONPLANAR_HEADER, nonplanar_row};

/// `cohesion phase --nonplanar`.
pub fn run(a: &PhaseArgs) -> Result<()> {
    if a.model != cohesion_model::ModelKind::ThreeD {
        bail!("--nonplanar needs --model 3d, got --model {}", a.model);
    }
    if a.dtheta != 0.0 {
        bail!("--dtheta is planar; a non-planar slice takes --dalpha and --dbeta (degrees)");
    }
    cohesion_model::finite("dz", a.dz)?;
    let (lx, dx) = parse_parameter("dx", &a.dx)?;
    let (ly, dy) = parse_parameter("dy", &a.dy)?;
    let (la, dalpha_deg) = parse_parameter("dalpha_deg", &a.dalpha)?;
    let (lb, dbeta_deg) = parse_parameter("dbeta_deg", &a.dbeta)?;
    let slice = NonPlanarSlice {
        dx,
        dy,
        dz: a.dz,
        dalpha_deg,
        dbeta_deg,
    };
    let points = slice.points()?;
    let s = &a.sweep;
    let o = s.options.options()?;
    let desc = PointsDescription::NonPlanar(NonPlanarDescription::new([lx, ly, la, lb], a.dz));
    let spec = s.describe(a.model, desc, o, points.len());
    let outcome = sweep_files::run(
        &spec,
        NONPLANAR_HEADER,
        &points,
        &s.run(),
        nonplanar_row,
        |options, progress, sink| sweep_nonplanar(&points, &o, options, progress, sink),
    )?;
    sweep_files::report(&outcome, &s.out);
    if let Some(path) = &a.plot {
        crate::files::write_svg(path, plot_nonplanar_slice(&slice, &outcome.classes))?;
    }
    s.summary(&spec, &outcome, a.plot.as_ref())
}
