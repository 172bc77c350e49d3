//! The paper's Figs. 4 and 6 as files: how each body samples the velocity gradient
//! (`cohesion_studies::flow::sampling`, drawn by `cohesion_plot::flow::sampling`).

use std::path::Path;

use anyhow::Result;

use crate::num::N;
pub use cohesion_studies::flow::sampling::rates;

/// Writes `<stem>.svg` and `<stem>.csv` (`flow,omega_z`) for the swimmer
/// (`ring = false`, Fig. 4) or the ring (Fig. 6); returns each flow's label and rate.
pub fn figure(dir: &Path, stem: &str, ring: bool) -> Result<Vec<(&'static str, f64)>> {
    let rates = rates()?;
    let out: Vec<(&'static str, f64)> = rates
        .iter()
        .map(|r| (r.flow.label(), if ring { r.ring } else { r.swimmer }))
        .collect();
    let mut csv = String::from("flow,omega_z\n");
    for (name, w) in &out {
        csv.push_str(&format!("\"{name}\",{}\n", N(*w)));
    }
    crate::files::write_svg(
        &dir.join(format!("{stem}.svg")),
        cohesion_plot::flow::sampling(&rates, ring),
    )?;
    crate::files::write_text(&dir.join(format!("{stem}.csv")), &csv)?;
    Ok(out)
}
