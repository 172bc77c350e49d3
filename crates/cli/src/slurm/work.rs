//! The work of a job array: how many configurations (or members) the command asks
//! for, counted after the command's own checks, so that a bad option or an
//! oversized request fails now and not in every task of the array.

use anyhow::Result;
use cohesion_studies::sweep::planar_size;

use crate::ensemble::EnsembleArgs;
use crate::phase::{PhaseArgs, VolumeArgs};
use crate::sweep::{parse_axis, read_points};

/// The configurations of `cohesion phase` with `a`.
pub fn phase(a: &PhaseArgs) -> Result<usize> {
    if a.nonplanar {
        let spec = a.slice_spec();
        return crate::npsweep::plan(a.model, a.dtheta, &spec, &a.sweep);
    }
    a.sweep.classify_options(a.model)?.validate()?;
    if let Some(p) = &a.points {
        return Ok(read_points(p)?.len());
    }
    let (dx, dy) = (parse_axis("dx", &a.dx)?.1, parse_axis("dy", &a.dy)?.1);
    let slices = a.dtheta_slices.unwrap_or(1);
    if a.dtheta_slices.is_none() {
        cohesion_studies::finite("dtheta", a.dtheta)?;
    } else {
        cohesion_studies::sweep::dtheta_slices(slices)?;
    }
    let n = planar_size(&dx, &dy, slices, &crate::limits::budget())
        .map_err(|e| crate::flags::to_cli_with(e, &[("dtheta", "--dtheta-slices")]))?;
    Ok(n)
}

/// The voxels of `cohesion volume` with `a`.
pub fn volume(a: &VolumeArgs) -> Result<usize> {
    a.sweep.classify_options(a.model)?.validate()?;
    let (dx, dy) = (parse_axis("dx", &a.dx)?.1, parse_axis("dy", &a.dy)?.1);
    let dtheta = parse_axis("dtheta", &a.dtheta)?.1;
    Ok(planar_size(
        &dx,
        &dy,
        dtheta.count,
        &crate::limits::budget(),
    )?)
}

/// The members of `cohesion ensemble` with `a`.
pub fn ensemble(a: &EnsembleArgs) -> Result<usize> {
    crate::ensemble::plan(a)
}
