//! Trajectory plots written to files: the figure is `cohesion_plot::trajectory`
//! (paths with shaded arrows, equal aspect, three projections in space); this module
//! keeps the name other commands call, `crate::plot::trajectory(path, &out)`.

use std::path::Path;

use anyhow::Result;

use cohesion_studies::simulate::SimOutput;

/// Plots a simulated trajectory into the SVG file `path`: one panel for planar
/// motion, three projections for motion in space.
pub fn trajectory(path: &Path, out: &SimOutput) -> Result<()> {
    crate::files::write_svg(path, cohesion_plot::trajectory::trajectory(out))
}
