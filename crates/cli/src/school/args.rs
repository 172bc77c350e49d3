//! The arguments of `cohesion school` and their conversion into the study's options.

use std::path::PathBuf;

use anyhow::{Context, Result, bail};
use cohesion_model::ModelKind;
use cohesion_studies::school::{Arrangement, SchoolOptions};

use crate::simulate::Scheme;

/// Arguments of `cohesion school` (also from a TOML file: `--config FILE`, see
/// [`crate::config`]).
#[derive(Clone, Debug, clap::Args, serde::Serialize)]
pub struct SchoolArgs {
    /// TOML file of options (keys: the long options); flags given here override it.
    #[arg(long, value_name = "FILE")]
    #[serde(skip)]
    pub config: Option<std::path::PathBuf>,
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// triangle, diamond, ring, octahedron (3D diamond lattice), sphere, or file.
    #[arg(long, default_value = "triangle")]
    pub arrangement: String,
    /// Rows of the triangle, widest row of the diamond, layers of the octahedron.
    #[arg(long, default_value_t = 3)]
    pub rows: usize,
    /// Lattice spacing (body lengths).
    #[arg(long, default_value_t = 1.5)]
    pub spacing: f64,
    /// Swimmers of the ring or the sphere.
    #[arg(long, default_value_t = 12)]
    pub n: usize,
    /// Radius of the ring.
    #[arg(long, default_value_t = 3.0)]
    pub radius: f64,
    /// Number density of the sphere (swimmers per unit volume).
    #[arg(long, default_value_t = 0.05)]
    pub density: f64,
    /// Alignment noise of the sphere (radians, per transverse component).
    #[arg(long, default_value_t = 0.0)]
    pub noise: f64,
    /// Seed of the sphere.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Swimmer file (TOML or JSON, as for `simulate --swimmers`) for `file`.
    #[arg(long)]
    pub file: Option<PathBuf>,
    /// End time.
    #[arg(long, default_value_t = SchoolOptions::default().t_end)]
    pub t_end: f64,
    /// Integrator.
    #[arg(long, default_value = "rk4", value_parser = crate::simulate::parse_scheme)]
    pub integrator: Scheme,
    /// RK4 step.
    #[arg(long, default_value_t = SchoolOptions::default().dt)]
    pub dt: f64,
    /// DOP853 relative tolerance.
    #[arg(long, default_value_t = SchoolOptions::default().rtol)]
    pub rtol: f64,
    /// Interval of the metric rows.
    #[arg(long, default_value_t = SchoolOptions::default().metrics_dt)]
    pub metrics_dt: f64,
    /// Interval of the snapshots and checkpoints (a multiple of --metrics-dt).
    #[arg(long, default_value_t = SchoolOptions::default().snapshot_dt)]
    pub snapshot_dt: f64,
    /// Summation of the induced velocities: `direct` (exact, O(N²)), `fmm` (fast
    /// multipole method, O(N), 3d, to the relative accuracy --accuracy; see
    /// `cohesion_model::fmm`) or `tree` (Barnes–Hut with quadrupoles, 3d; error ∝ θ³).
    #[arg(long, default_value = "direct", value_parser = ["direct", "fmm", "tree"])]
    pub summation: String,
    /// Relative accuracy of the induced velocities for `--summation fmm` (sets the
    /// expansion degree, see `FmmParams::for_accuracy`).
    #[arg(long, default_value_t = SchoolOptions::default().accuracy)]
    pub accuracy: f64,
    /// Opening angle of the tree summation (relative field error about 1e-3 at 0.4,
    /// 2e-5 at 0.2).
    #[arg(long, default_value_t = SchoolOptions::default().theta)]
    pub theta: f64,
    /// At a collision: `stop` the run, or `remove` the colliding pair (recorded in
    /// `collisions.csv`) and continue without it.
    #[arg(long, default_value = "stop", value_parser = ["stop", "remove"])]
    pub on_collision: String,
    /// Swimmers within this distance of each other belong to one subgroup.
    #[arg(long, default_value_t = SchoolOptions::default().cohesion_distance)]
    pub cohesion_distance: f64,
    /// Output directory.
    #[arg(long, default_value = "school-output")]
    pub out: PathBuf,
    /// Continue the run in --out from its checkpoint (a larger --t-end extends it).
    #[arg(long)]
    #[serde(skip)]
    pub resume: bool,
    /// Replace the output of an earlier run in --out (its files are removed first).
    #[arg(long)]
    #[serde(skip)]
    pub force: bool,
    /// Print the run's summary (`summary.json`) as JSON on stdout.
    #[arg(long)]
    #[serde(skip)]
    pub json: bool,
    /// Stop after the first checkpoint at or beyond this time, as if killed (for
    /// testing --resume).
    #[arg(long, hide = true)]
    #[serde(skip)]
    pub stop_at: Option<f64>,
    /// Stop after the first metrics row or collision at or beyond this time, as if
    /// killed between checkpoints (for testing --resume).
    #[arg(long, hide = true)]
    #[serde(skip)]
    pub abort_at: Option<f64>,
}

impl SchoolArgs {
    /// The options of the study (the flag-level checks of `--theta` and
    /// `--accuracy` first, with their messages).
    pub fn options(&self) -> Result<SchoolOptions> {
        if !(self.theta.is_finite() && self.theta > 0.0 && self.theta < 1.0) {
            bail!("--theta must lie in (0, 1), got {}", self.theta);
        }
        if !(self.accuracy.is_finite() && self.accuracy > 0.0 && self.accuracy < 1.0) {
            bail!("--accuracy must lie in (0, 1), got {}", self.accuracy);
        }
        let o = SchoolOptions {
            model: self.model,
            t_end: self.t_end,
            integrator: self.integrator,
            dt: self.dt,
            rtol: self.rtol,
            metrics_dt: self.metrics_dt,
            snapshot_dt: self.snapshot_dt,
            summation: self.summation.parse()?,
            accuracy: self.accuracy,
            theta: self.theta,
            on_collision: self.on_collision.parse()?,
            cohesion_distance: self.cohesion_distance,
        };
        o.validate().map_err(crate::flags::to_cli)?;
        Ok(o)
    }

    /// The arrangement named by `--arrangement` (a swimmer file is read here).
    pub fn arrangement(&self) -> Result<Arrangement> {
        Ok(match self.arrangement.as_str() {
            "triangle" => Arrangement::Triangle {
                rows: self.rows,
                spacing: self.spacing,
            },
            "diamond" => Arrangement::Diamond {
                rows: self.rows,
                spacing: self.spacing,
            },
            "ring" => Arrangement::Ring {
                n: self.n,
                radius: self.radius,
            },
            "octahedron" => Arrangement::Octahedron {
                layers: self.rows,
                spacing: self.spacing,
            },
            "sphere" => Arrangement::Sphere {
                n: self.n,
                density: self.density,
                noise: self.noise,
                seed: self.seed,
            },
            "file" => {
                let path = self
                    .file
                    .as_ref()
                    .context("--arrangement file needs --file")?;
                let swimmers = crate::swimmer_file::read(path)?.swimmers;
                // The school study runs identical swimmers (its tree, FMM, removal on
                // collision and checkpoints carry no per-swimmer speed or length).
                if let Some(i) = swimmers
                    .iter()
                    .position(|s| s.speed.is_some() || s.length.is_some())
                {
                    bail!(
                        "swimmer file {}: swimmer {} has a speed or length; `cohesion school` runs identical swimmers only (unequal swimmers: `cohesion simulate --swimmers`)",
                        path.display(),
                        i + 1
                    );
                }
                Arrangement::Swimmers { swimmers }
            }
            other => bail!(
                "unknown arrangement {other:?}: triangle, diamond, ring, octahedron, sphere or file"
            ),
        })
    }
}
