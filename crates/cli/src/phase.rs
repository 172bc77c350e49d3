//! `cohesion phase`, `cohesion volume` and `cohesion merge`: phase diagrams of the
//! planar pair (paper Figs. 9, 13, 16, 17) and the cohesive volume (Fig. 11a). The
//! sweeps are `cohesion_studies::sweep`, their files [`crate::sweep_files`], the
//! figures `cohesion_plot::phase`.

use std::path::{Path, PathBuf};

use anyhow::Result;
use cohesion_model::ModelKind;
use cohesion_plot::phase::{locus_extent, plot_phase, plot_volume};
use cohesion_studies::sweep::{
    DthetaDescription, GridDescription, ListDescription, PlanarGrid, PointsDescription,
    SweepDescription, dtheta_slices, planar_size, sweep_planar,
};

pub use crate::sweep::SweepArgs;
use crate::sweep::{parse_axis, read_points};
use crate::sweep_files::{self, HEADER, Outcome, RunSweep, Summary, planar_row};
use cohesion_studies::ClassifyOptions;

/// Arguments of `cohesion phase`.
#[derive(Clone, Debug, clap::Args)]
pub struct PhaseArgs {
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Δx grid, start:stop:count.
    #[arg(long, default_value = "-5:5:101", allow_hyphen_values = true)]
    pub dx: String,
    /// Δy grid, start:stop:count.
    #[arg(long, default_value = "-5:5:101", allow_hyphen_values = true)]
    pub dy: String,
    /// Δθ of the diagram (radians; pi/4 and 45deg accepted).
    #[arg(long, default_value = "0", allow_hyphen_values = true, value_parser = crate::angle::parse_angle)]
    pub dtheta: f64,
    /// Instead of one Δθ: the slices Δθ = kπ/N, k = 1..N (the appendix figures).
    #[arg(long, conflicts_with = "dtheta")]
    pub dtheta_slices: Option<usize>,
    /// Instead of a grid: classify the configurations of a CSV file with columns dx,dy,dtheta.
    #[arg(long, conflicts_with_all = ["dtheta_slices", "dx", "dy", "dtheta"])]
    pub points: Option<PathBuf>,
    /// Write an SVG of the diagram(s).
    #[arg(long, value_parser = crate::files::svg_path)]
    pub plot: Option<PathBuf>,
    /// A slice of the non-planar phase space (3d model, paper §III.D convention:
    /// swimmer 1 along +x): exactly two of --dx, --dy, --dalpha, --dbeta are grids
    /// start:stop:count, the others single values; --dz is a value.
    #[arg(long, conflicts_with_all = ["dtheta_slices", "points"])]
    pub nonplanar: bool,
    /// Non-planar slice: out-of-plane offset of swimmer 2's centre.
    #[arg(long, default_value_t = 0.0, allow_hyphen_values = true)]
    pub dz: f64,
    /// Non-planar slice: Δα in degrees, a value or a grid.
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    pub dalpha: String,
    /// Non-planar slice: Δβ in degrees, a value or a grid.
    #[arg(long, default_value = "0", allow_hyphen_values = true)]
    pub dbeta: String,
    /// Sweep options.
    #[command(flatten)]
    pub sweep: SweepArgs,
}

impl PhaseArgs {
    /// The non-planar slice of these arguments (`--nonplanar`).
    pub fn slice_spec(&self) -> crate::npsweep::SliceSpec<'_> {
        crate::npsweep::SliceSpec {
            dx: &self.dx,
            dy: &self.dy,
            dalpha: &self.dalpha,
            dbeta: &self.dbeta,
            dz: self.dz,
        }
    }
}

/// Arguments of `cohesion volume`.
#[derive(Clone, Debug, clap::Args)]
pub struct VolumeArgs {
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Δx grid.
    #[arg(long, default_value = "-3:3:41", allow_hyphen_values = true)]
    pub dx: String,
    /// Δy grid.
    #[arg(long, default_value = "-3:3:41", allow_hyphen_values = true)]
    pub dy: String,
    /// Δθ grid (pi accepted).
    #[arg(long, default_value = "-pi/2:pi/2:13", allow_hyphen_values = true)]
    pub dtheta: String,
    /// Write an SVG: the fraction of cohesive Δθ at each (Δx, Δy), and slices.
    #[arg(long, value_parser = crate::files::svg_path)]
    pub plot: Option<PathBuf>,
    /// Sweep options.
    #[command(flatten)]
    pub sweep: SweepArgs,
}

/// Arguments of `cohesion merge`.
#[derive(Clone, Debug, clap::Args)]
pub struct MergeArgs {
    /// The shard outputs (each with its sidecar).
    #[arg(required = true)]
    pub parts: Vec<PathBuf>,
    /// The merged CSV.
    #[arg(long)]
    pub out: PathBuf,
    /// Print a JSON summary (output, points, class counts and fractions) on stdout.
    #[arg(long)]
    pub json: bool,
}

/// Runs (or resumes) the planar sweep of `points` described by `desc` into the files of
/// `run`, and reports it on stderr: the description and the outcome.
pub fn planar(
    model: ModelKind,
    points: &[[f64; 3]],
    desc: PointsDescription,
    run: &RunSweep,
    o: &ClassifyOptions,
) -> Result<(SweepDescription, Outcome<[f64; 3]>)> {
    o.validate()?;
    let n = points.len() as u128;
    crate::limits::check_disk(
        &run.out,
        "the sweep",
        &format!("{n} points"),
        n * crate::sweep::ROW_BYTES,
    )?;
    let spec = SweepDescription {
        model,
        points: desc,
        options: *o,
        version: env!("CARGO_PKG_VERSION").into(),
        count: points.len(),
        symmetry: run.symmetry,
    };
    let outcome = sweep_files::run(
        &spec,
        HEADER,
        points,
        run,
        planar_row,
        |options, progress, sink| sweep_planar(model, points, o, options, progress, sink),
    )?;
    sweep_files::report(&outcome, &run.out);
    Ok((spec, outcome))
}

/// The planar sweep of a grid: `dx`, `dy` as `start:stop:count`, at the Δθ values.
pub fn grid(
    model: ModelKind,
    (dx, dy): (&str, &str),
    dtheta: DthetaDescription,
    run: &RunSweep,
    o: &ClassifyOptions,
) -> Result<(SweepDescription, Outcome<[f64; 3]>, PlanarGrid)> {
    let ((lx, dx), (ly, dy)) = (parse_axis("dx", dx)?, parse_axis("dy", dy)?);
    let dtheta_values = match &dtheta {
        DthetaDescription::Values(v) => v.clone(),
        DthetaDescription::Axis(l) => parse_axis("dtheta", &l.spec)?.1.values(),
    };
    let grid = PlanarGrid {
        dx,
        dy,
        dtheta: dtheta_values,
    };
    let desc = PointsDescription::Grid(GridDescription {
        dx: lx,
        dy: ly,
        dtheta,
    });
    let points = grid.points_within(&crate::limits::budget())?;
    let (spec, outcome) = planar(model, &points, desc, run, o)?;
    Ok((spec, outcome, grid))
}

/// Writes the phase diagram of a planar sweep to `path`, with the Δθ = 0 locus of
/// relative equilibria (the boundary study) over the Δθ = 0 slice when the swimmers
/// are `identical` (for unequal ones that curve is not a set of equilibria).
pub fn plot_diagram(path: &Path, model: ModelKind, outcome: &Outcome<[f64; 3]>) -> Result<()> {
    plot_diagram_with(path, model, true, outcome)
}

/// [`plot_diagram`] for swimmers that are `identical` or not.
pub fn plot_diagram_with(
    path: &Path,
    model: ModelKind,
    identical: bool,
    outcome: &Outcome<[f64; 3]>,
) -> Result<()> {
    let extent = locus_extent(&outcome.classes).filter(|_| identical);
    let locus: Vec<Vec<(f64, f64)>> = match extent {
        Some(extent) => crate::boundary::boundary(model, extent)?
            .branches
            .iter()
            .map(|b| b.points.iter().map(|q| (q.dx, q.dy)).collect())
            .collect(),
        None => Vec::new(),
    };
    crate::files::write_svg(path, plot_phase(model, &outcome.classes, &locus))
}

/// `cohesion phase`.
pub fn run_phase(a: &PhaseArgs) -> Result<()> {
    crate::interrupt::install();
    if let Some(p) = &a.plot {
        crate::files::parent_exists("--plot", p)?;
    }
    if a.nonplanar {
        let spec = a.slice_spec();
        return crate::npsweep::run(a.model, a.dtheta, &spec, &a.sweep, a.plot.as_ref());
    }
    let o = a.sweep.classify_options(a.model)?;
    let (spec, outcome) = if let Some(p) = &a.points {
        let file = p.display().to_string();
        let desc = PointsDescription::List(ListDescription { file });
        planar(a.model, &read_points(p)?, desc, &a.sweep.run(), &o)?
    } else {
        let dtheta = match a.dtheta_slices {
            Some(n) => {
                // The size of the grid before its n slices are built.
                let (dx, dy) = (parse_axis("dx", &a.dx)?.1, parse_axis("dy", &a.dy)?.1);
                // The third size is the number of slices: name its flag.
                planar_size(&dx, &dy, n.max(1), &crate::limits::budget())
                    .map_err(|e| crate::flags::to_cli_with(e, &[("dtheta", "--dtheta-slices")]))?;
                dtheta_slices(n)?
            }
            None => {
                crate::angle::warn_radians("--dtheta", a.dtheta);
                vec![cohesion_studies::finite("dtheta", a.dtheta)?]
            }
        };
        let axes = (a.dx.as_str(), a.dy.as_str());
        let (spec, outcome, _) = grid(
            a.model,
            axes,
            DthetaDescription::Values(dtheta),
            &a.sweep.run(),
            &o,
        )?;
        (spec, outcome)
    };
    if let Some(p) = &a.plot {
        plot_diagram_with(p, a.model, o.pair.is_identical(), &outcome)?;
    }
    a.sweep.summary(&spec, &outcome, a.plot.as_ref())
}

/// `cohesion volume`.
pub fn run_volume(a: &VolumeArgs) -> Result<()> {
    crate::interrupt::install();
    if let Some(p) = &a.plot {
        crate::files::parent_exists("--plot", p)?;
    }
    let (lt, _) = parse_axis("dtheta", &a.dtheta)?;
    let o = a.sweep.classify_options(a.model)?;
    let axes = (a.dx.as_str(), a.dy.as_str());
    let (spec, outcome, grid) = grid(
        a.model,
        axes,
        DthetaDescription::Axis(lt),
        &a.sweep.run(),
        &o,
    )?;
    eprintln!(
        "cohesive volume fraction: {:.4} of {} voxels",
        outcome.counts.cohesive() as f64 / outcome.counts.total as f64,
        outcome.counts.total
    );
    if let Some(p) = &a.plot {
        crate::files::write_svg(
            p,
            plot_volume(a.model, &grid.dx, &grid.dy, &outcome.classes),
        )?;
    }
    a.sweep.summary(&spec, &outcome, a.plot.as_ref())
}

/// `cohesion merge`.
pub fn run_merge(a: &MergeArgs) -> Result<()> {
    let m = sweep_files::merge(&a.parts, &a.out)?;
    eprintln!("merged {} parts into {}", a.parts.len(), a.out.display());
    if a.json {
        /// The summary of the merged file, with its parts.
        #[derive(serde::Serialize)]
        struct Merge<'a> {
            #[serde(flatten)]
            summary: Summary,
            parts: &'a [PathBuf],
        }
        crate::json::print_json(&Merge {
            summary: Summary::counts(&a.out, m.spec.model, m.spec.count, &m.counts),
            parts: &a.parts,
        })?;
    }
    Ok(())
}
