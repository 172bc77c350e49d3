//! `cohesion streamlines`: the flow induced by one swimmer (paper Fig. 1) or one
//! vortex ring (Fig. 2) as streamlines in a plane (`cohesion_studies::flow::streamlines`),
//! as SVG, CSV and JSON.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use crate::num::N;
use anyhow::{Result, anyhow, bail};
use cohesion_model::ModelKind;
use cohesion_studies::flow::{Plane, StreamlineOptions, Streamlines};

/// Arguments of `cohesion streamlines`.
#[derive(Clone, Debug, clap::Args)]
pub struct StreamlinesArgs {
    /// Model: 3d, 2d (the plane containing the swimmer only) or ring.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Plane: `side` (y = 0, containing the body) or `z=VALUE` (a cross-section).
    #[arg(long, default_value = "side")]
    pub plane: String,
    /// Half-width of the square window (body lengths).
    #[arg(long, default_value_t = StreamlineOptions::default().extent)]
    pub extent: f64,
    /// Seeds per side of the seed grid.
    #[arg(long, default_value_t = StreamlineOptions::default().seeds)]
    pub seeds: usize,
    /// Output SVG.
    #[arg(long, value_parser = crate::files::svg_path)]
    pub plot: Option<PathBuf>,
    /// Also write the streamlines as CSV (`line,x,y`, plane coordinates).
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Print the streamlines as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// Parses `side` or `z=VALUE`.
pub fn parse_plane(s: &str) -> Result<Plane> {
    if s == "side" {
        return Ok(Plane::Side);
    }
    if let Some(v) = s.strip_prefix("z=") {
        let z: f64 = v
            .trim()
            .parse()
            .map_err(|_| anyhow!("invalid plane {s:?}: z={v:?} is not a number"))?;
        if !z.is_finite() {
            bail!("invalid plane {s:?}: z must be finite");
        }
        return Ok(Plane::Cross { z });
    }
    bail!("invalid plane {s:?}: expected `side` or `z=VALUE`")
}

/// The CSV text: `line,x,y` (lines numbered from 0, as before).
fn csv(s: &Streamlines) -> Result<String> {
    let mut text = String::from("line,x,y\n");
    for (k, line) in s.lines.iter().enumerate() {
        for p in line {
            writeln!(text, "{k},{},{}", N(p[0]), N(p[1]))?;
        }
    }
    Ok(text)
}

/// Writes the streamlines' CSV and SVG where asked.
pub fn write_files(s: &Streamlines, out: Option<&Path>, plot: Option<&Path>) -> Result<()> {
    if let Some(path) = out {
        crate::files::write_text(path, &csv(s)?)?;
    }
    if let Some(path) = plot {
        crate::files::write_svg(path, cohesion_plot::flow::streamlines(s))?;
    }
    Ok(())
}

/// `cohesion streamlines`.
pub fn run(a: &StreamlinesArgs) -> Result<()> {
    crate::files::one_stdout(&[a.out.as_deref()], a.json)?;
    let options = StreamlineOptions {
        plane: parse_plane(&a.plane)?,
        extent: a.extent,
        seeds: a.seeds,
    };
    options.validate(a.model)?;
    options.check_memory(&crate::limits::budget())?;
    if let Some(path) = &a.out {
        // A CSV row `line,x,y` takes at most 56 bytes.
        let bytes = options.max_points().saturating_mul(56);
        crate::limits::check_disk(path, "--seeds", &a.seeds.to_string(), bytes)?;
    }
    let s = cohesion_studies::flow::streamlines::streamlines(a.model, &options)?;
    write_files(&s, a.out.as_deref(), a.plot.as_deref())?;
    if a.json {
        return crate::json::print_json(&s);
    }
    eprintln!(
        "{} model, plane {}: {} streamlines",
        s.model,
        s.plane,
        s.lines.len()
    );
    Ok(())
}
