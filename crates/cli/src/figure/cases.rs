//! The figures drawn from a study in one call: streamlines (Figs. 1, 2), how a body
//! samples the flow (4, 6), the in-line speed (7, 12), phase diagrams (9, 13, 14, 16,
//! 17), the cohesive volume (11a) and the state space (11b). Each calls the study and
//! its plot directly and writes `<stem>.svg` with its data.

use std::path::{Path, PathBuf};

use anyhow::Result;
use cohesion_model::ModelKind;
use cohesion_studies::ClassifyOptions;
use cohesion_studies::flow::StreamlineOptions;
use cohesion_studies::pair::speed::{SpeedOptions, speed as speed_curve};
use cohesion_studies::pair::state_space::{StateSpaceOptions, state_space as state_space_of};
use cohesion_studies::sweep::{AxisLabel, DthetaDescription, dtheta_slices};

use super::table::Made;
use crate::sweep_files::{Outcome, RunSweep, remove_partials};

/// Figs. 1a–c, 2: streamlines of one swimmer's (or ring's) flow.
pub fn streamlines(id: &str, quick: bool, file: &dyn Fn(&str) -> PathBuf) -> Result<Made> {
    let (m, plane) = match id {
        "1a" => (ModelKind::ThreeD, "side"),
        "1b" => (ModelKind::ThreeD, "z=0.5"),
        "1c" => (ModelKind::ThreeD, "z=-0.5"),
        _ => (ModelKind::Ring, "side"),
    };
    let options = StreamlineOptions {
        plane: crate::streamlines::parse_plane(plane)?,
        extent: 1.5,
        seeds: if quick { 8 } else { 14 },
    };
    let s = cohesion_studies::flow::streamlines::streamlines(m, &options)?;
    crate::streamlines::write_files(&s, Some(&file("csv")), Some(&file("svg")))?;
    Ok(Made {
        model: format!("streamlines of the {m} model's induced flow"),
        agrees: None,
        settings: format!("plane {plane}, extent ±1.5"),
        data: vec!["csv".into()],
    })
}

/// Figs. 4, 6: how a long, thin body (4) or a short, fat one (6) samples the flow.
pub fn sampling(id: &str, dir: &Path, stem: &str) -> Result<Made> {
    let r = crate::sampling::figure(dir, stem, id == "6")?;
    let text: Vec<String> = r.iter().map(|(f, w)| format!("{f}: ω = {w:+.4}")).collect();
    Ok(Made {
        model: text.join("; "),
        agrees: None,
        settings: "κ = 1".into(),
        data: vec!["csv".into()],
    })
}

/// Figs. 7, 12: the in-line speed against separation with its asymptotes.
pub fn speed(id: &str, quick: bool, file: &dyn Fn(&str) -> PathBuf) -> Result<Made> {
    let m = if id == "7" {
        ModelKind::ThreeD
    } else {
        ModelKind::TwoD
    };
    let options = SpeedOptions {
        min_separation: 1.001,
        max_separation: 100.0,
        points: if quick { 60 } else { 200 },
    };
    let c = speed_curve(m, &options)?;
    crate::speed::write_files(&c, Some(&file("csv")), Some(&file("svg")))?;
    Ok(Made {
        model: "speed and approach rate with the analytic asymptotes".into(),
        agrees: None,
        settings: "separations 1.001–100".into(),
        data: vec!["csv".into()],
    })
}

/// A fresh (never resumed) sweep into `out`.
fn fresh(out: PathBuf) -> RunSweep {
    remove_partials(&out);
    RunSweep {
        out,
        resume: false,
        shard: None,
        threads: None,
        stop_after: None,
        symmetry: true,
    }
}

/// The cohesive fraction of a sweep's outcome.
fn cohesive(o: &Outcome<[f64; 3]>) -> f64 {
    o.counts.cohesive() as f64 / o.counts.total as f64
}

/// Figs. 9, 13, 14 (Δθ = 0) and 16, 17 (Δθ = kπ/12): phase diagrams with the locus.
pub fn phase(id: &str, quick: bool, file: &dyn Fn(&str) -> PathBuf) -> Result<Made> {
    let (m, n, slices) = match id {
        "9" => (ModelKind::ThreeD, if quick { 41 } else { 201 }, None),
        "13" => (ModelKind::TwoD, if quick { 41 } else { 201 }, None),
        "14" => (ModelKind::Ring, if quick { 15 } else { 101 }, None),
        "16" => (ModelKind::ThreeD, if quick { 21 } else { 101 }, Some(12)),
        _ => (ModelKind::TwoD, if quick { 21 } else { 101 }, Some(12)),
    };
    let range = if m == ModelKind::Ring { 3 } else { 5 };
    let axis = format!("-{range}:{range}:{n}");
    let dtheta = match slices {
        Some(k) => dtheta_slices(k)?,
        None => vec![0.0],
    };
    let run = fresh(file("csv"));
    let o = ClassifyOptions::default();
    let values = DthetaDescription::Values(dtheta);
    let (_, outcome, _) = crate::phase::grid(m, (&axis, &axis), values, &run, &o)?;
    crate::phase::plot_diagram(&file("svg"), m, &outcome)?;
    Ok(Made {
        model: format!(
            "cohesive fraction {:.4} of {} configurations",
            cohesive(&outcome),
            outcome.counts.total
        ),
        agrees: None,
        settings: format!(
            "{m} model, {n} × {n} on [−{range}, {range}]²{}",
            slices.map_or(String::new(), |k| format!(", Δθ = kπ/{k}, k = 1..{k}"))
        ),
        data: vec!["csv".into(), "csv.json".into()],
    })
}

/// The grids a figure is computed on.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Resolution {
    /// Coarse grids, each figure in seconds (`--quick`).
    Quick,
    /// The demo's: full resolution, except the cohesive volume (Fig. 11a) on
    /// 41 × 41 × 13 voxels, so that the demo's whole output stays under 15 MB.
    Demo,
    /// The full set.
    Full,
}

/// Fig. 11a: the cohesive volume over (Δx, Δy, Δθ).
pub fn volume(res: Resolution, file: &dyn Fn(&str) -> PathBuf) -> Result<Made> {
    let (n, m) = match res {
        Resolution::Quick => (21, 7),
        Resolution::Demo => (41, 13),
        Resolution::Full => (61, 25),
    };
    let axis = format!("-3:3:{n}");
    let dtheta = DthetaDescription::Axis(AxisLabel {
        spec: format!("-pi/2:pi/2:{m}"),
    });
    let run = fresh(file("csv"));
    let o = ClassifyOptions::default();
    let (_, outcome, grid) =
        crate::phase::grid(ModelKind::ThreeD, (&axis, &axis), dtheta, &run, &o)?;
    crate::files::write_svg(
        &file("svg"),
        cohesion_plot::phase::plot_volume(ModelKind::ThreeD, &grid.dx, &grid.dy, &outcome.classes),
    )?;
    Ok(Made {
        model: format!("cohesive volume fraction {:.4}", cohesive(&outcome)),
        agrees: None,
        settings: format!("{n} × {n} × {m} voxels on [−3, 3]² × [−π/2, π/2]"),
        data: vec!["csv".into(), "csv.json".into()],
    })
}

/// Fig. 11b: the braid family (CSV), the locus and a heteroclinic connection (SVG).
pub fn state_space(quick: bool, file: &dyn Fn(&str) -> PathBuf) -> Result<Made> {
    let m = ModelKind::ThreeD;
    let fo = cohesion_studies::orbit::FamilyOptions {
        points: if quick { 40 } else { 100 },
        ..cohesion_studies::orbit::FamilyOptions::default()
    };
    let family = cohesion_studies::orbit::family_model(m, [1.0, 1.0, 0.0], &fo)?;
    crate::orbit::write_family(m, &family, None, Some(&file("csv")), None)?;
    let s = state_space_of(m, &StateSpaceOptions::default())?;
    crate::files::write_svg(&file("svg"), cohesion_plot::pair::state_space(&s))?;
    Ok(Made {
        model: "the braid family, the locus and the connection p_a → M(p_a)".into(),
        agrees: None,
        settings: "family through (1, 1, 0); connection from Δy = 1".into(),
        data: vec!["csv".into()],
    })
}
