//! `cohesion simulate`: integrate a pair or a group of swimmers in the lab frame and
//! write the trajectory (CSV), a plot (SVG) and a summary (JSON). The simulation is
//! `cohesion_studies::simulate`; this module turns the flags into its options and
//! initial configuration, and keeps the names other commands call
//! (`crate::simulate::{simulate, Initial, RunArgs}`).

use std::path::PathBuf;

use anyhow::{Result, bail};
use cohesion_model::ModelKind;
pub use cohesion_studies::simulate::{
    DEFAULT_OUTPUT_DT, Initial, MIN_SAMPLES, RunOptions, Scheme, SimEvent, SimOutput,
};

use crate::angle::parse_angle;
use crate::swimmer_file;

/// Parses `--integrator` (`dop853` or `rk4`).
pub fn parse_scheme(s: &str) -> Result<Scheme, String> {
    s.parse()
        .map_err(|e: cohesion_studies::StudyError| e.to_string())
}

/// Options shared by every command that integrates swimmers (the flags of
/// [`RunOptions`]).
#[derive(Clone, Debug, clap::Args, serde::Serialize)]
pub struct RunArgs {
    /// End time, in units of ℓ/U.
    #[arg(long, default_value_t = RunOptions::default().t_end, allow_hyphen_values = true)]
    pub t_end: f64,
    /// Integrator: dop853 (adaptive Dormand–Prince 8(5,3), Hairer–Nørsett–Wanner) or
    /// rk4 (classical RK4 with fixed step `--dt` and renormalised orientations, the
    /// paper's scheme).
    #[arg(long, default_value = "dop853", value_parser = parse_scheme)]
    pub integrator: Scheme,
    /// Step of the RK4 integrator.
    #[arg(long, default_value_t = RunOptions::default().dt, allow_hyphen_values = true)]
    pub dt: f64,
    /// Relative tolerance of DOP853.
    #[arg(long, default_value_t = RunOptions::default().rtol, allow_hyphen_values = true)]
    pub rtol: f64,
    /// Absolute tolerance of DOP853.
    #[arg(long, default_value_t = RunOptions::default().atol, allow_hyphen_values = true)]
    pub atol: f64,
    /// Interval between the states written to the CSV file and the plot. Default:
    /// 0.05, refined so that a run ending early still has at least 400 samples.
    #[arg(long, allow_hyphen_values = true)]
    pub output_dt: Option<f64>,
    /// Collision: charges of two swimmers closer than this (body lengths).
    #[arg(long, default_value_t = RunOptions::default().charge_contact, allow_hyphen_values = true)]
    pub charge_contact: f64,
    /// Collision: bodies (sink-to-source segments) closer than this (body lengths).
    #[arg(long, default_value_t = RunOptions::default().body_contact, allow_hyphen_values = true)]
    pub body_contact: f64,
    /// Divergence: stop when the largest centre distance exceeds this (body lengths).
    #[arg(long, default_value_t = RunOptions::default().divergence_radius, allow_hyphen_values = true)]
    pub divergence_radius: f64,
    /// Do not stop on divergence (integrate to --t-end).
    #[arg(long)]
    pub no_divergence: bool,
    /// Largest number of integrator steps.
    #[arg(long, default_value_t = RunOptions::default().max_steps)]
    pub max_steps: usize,
}

/// Arguments of `cohesion simulate`.
#[derive(Clone, Debug, clap::Args)]
pub struct SimulateArgs {
    /// Model: 3d (kernel r/|r|³), 2d (kernel r/|r|²) or ring (vortex rings). Default 3d, or the swimmer file's.
    #[arg(long)]
    pub model: Option<ModelKind>,
    /// Swimmer 2's centre, x (planar: in swimmer 1's body frame; non-planar: lab frame).
    #[arg(long, allow_hyphen_values = true)]
    pub dx: Option<f64>,
    /// Swimmer 2's centre, y.
    #[arg(long, allow_hyphen_values = true)]
    pub dy: Option<f64>,
    /// Planar: swimmer 2's heading relative to swimmer 1, radians (accepts pi/4, 45deg).
    #[arg(long, allow_hyphen_values = true, value_parser = parse_angle)]
    pub dtheta: Option<f64>,
    /// Non-planar pair (paper §III.D convention, `docs/model.md`).
    #[command(flatten)]
    pub nonplanar: crate::args::NonPlanarArgs,
    /// A TOML or JSON file listing N swimmers (see docs/cli.md).
    #[arg(long, conflicts_with_all = ["dx", "dy", "dtheta", "dz", "dalpha", "dbeta"])]
    pub swimmers: Option<PathBuf>,
    /// Integration options.
    #[command(flatten)]
    pub run: RunArgs,
    /// Write the sampled trajectory as CSV.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write an SVG plot of the paths.
    #[arg(long, value_parser = crate::files::svg_path)]
    pub plot: Option<PathBuf>,
    /// Print a JSON summary on stdout.
    #[arg(long)]
    pub json: bool,
    /// Swimmer 2's speed and length ratios (a pair given by --dx/--dy; a swimmer
    /// file gives each swimmer's own `speed` and `length`).
    #[command(flatten)]
    pub pair: crate::pairflags::PairFlags,
}

impl RunArgs {
    /// Settings for drawing a known bounded motion: DOP853 at rtol 1e-10, no
    /// divergence stop, the default contact distances ([`RunOptions::for_plots`]).
    pub fn for_plots() -> Self {
        RunArgs::from(&RunOptions::for_plots())
    }

    /// The options of the study.
    pub fn options(&self) -> RunOptions {
        RunOptions {
            t_end: self.t_end,
            integrator: self.integrator,
            dt: self.dt,
            rtol: self.rtol,
            atol: self.atol,
            output_dt: self.output_dt,
            charge_contact: self.charge_contact,
            body_contact: self.body_contact,
            divergence_radius: self.divergence_radius,
            no_divergence: self.no_divergence,
            max_steps: self.max_steps,
        }
    }
}

impl From<&RunOptions> for RunArgs {
    fn from(o: &RunOptions) -> Self {
        RunArgs {
            t_end: o.t_end,
            integrator: o.integrator,
            dt: o.dt,
            rtol: o.rtol,
            atol: o.atol,
            output_dt: o.output_dt,
            charge_contact: o.charge_contact,
            body_contact: o.body_contact,
            divergence_radius: o.divergence_radius,
            no_divergence: o.no_divergence,
            max_steps: o.max_steps,
        }
    }
}

/// The configuration given by the flags of `cohesion simulate`.
pub fn initial(a: &SimulateArgs) -> Result<Initial> {
    let pair = a.pair.parameters()?;
    if let Some(path) = &a.swimmers {
        if !pair.is_identical() {
            bail!(
                "--speed-ratio/--length-ratio set swimmer 2 of a pair; with --swimmers give each swimmer's `speed` and `length` in the file"
            );
        }
        let file = swimmer_file::read(path)?;
        let model = a.model.or(file.model).unwrap_or(ModelKind::ThreeD);
        return Ok(Initial::swimmers(
            model,
            &file.swimmers,
            &path.display().to_string(),
        )?);
    }
    let model = a.model.unwrap_or(ModelKind::ThreeD);
    let nonplanar = a.nonplanar.given();
    let (Some(dx), Some(dy)) = (a.dx, a.dy) else {
        bail!(
            "give the configuration: --dx and --dy (with --dtheta for a planar pair, or --dz/--dalpha/--dbeta for a non-planar one), or --swimmers FILE"
        );
    };
    if nonplanar {
        if a.dtheta.is_some() {
            bail!("--dtheta is planar; a non-planar pair takes --dalpha and --dbeta (degrees)");
        }
        let p = a.nonplanar.paper(dx, dy);
        Ok(Initial::nonplanar(model, [p[0], p[1], p[2]], p[3], p[4])?
            .with_pair(pair)
            .map_err(ratio_flags)?)
    } else {
        let dtheta = a.dtheta.unwrap_or(0.0);
        crate::angle::warn_radians("--dtheta", dtheta);
        Ok(Initial::planar(model, [dx, dy, dtheta])?
            .with_pair(pair)
            .map_err(ratio_flags)?)
    }
}

/// Names the flags of a refused pair of ratios.
fn ratio_flags(e: cohesion_studies::StudyError) -> anyhow::Error {
    anyhow::anyhow!("--speed-ratio/--length-ratio: {e}")
}

/// Refuses, before any work, a run whose samples of `len` components exceed the
/// memory budget or whose CSV (`out`) would not fit in the free disk space.
fn check_limits(options: &RunOptions, len: usize, out: Option<&std::path::Path>) -> Result<()> {
    let budget = crate::limits::budget();
    options
        .check_memory(len, &budget)
        .map_err(crate::flags::to_cli)?;
    if let Some(path) = out {
        let (flag, value) = match options.output_dt {
            Some(dt) => ("--output-dt", dt),
            None => ("--t-end", options.t_end),
        };
        // A number of the CSV takes at most 24 bytes; a row holds t, the state and
        // the reduced (Δx, Δy, Δθ).
        let bytes = options.samples().saturating_mul(24 * (len as u128 + 4));
        crate::limits::check_disk(path, flag, &value.to_string(), bytes)?;
    }
    Ok(())
}

/// `cohesion simulate`.
pub fn run(args: &SimulateArgs) -> Result<()> {
    crate::files::one_stdout(&[args.out.as_deref()], args.json)?;
    let options = args.run.options();
    options.validate().map_err(crate::flags::to_cli)?;
    let init = initial(args)?;
    check_limits(&options, init.x0.len(), args.out.as_deref())?;
    let out = cohesion_studies::simulate::simulate(init, &options).map_err(crate::flags::to_cli)?;
    if let Some(path) = &args.out {
        crate::output::write_csv(path, &out)?;
    }
    if let Some(path) = &args.plot {
        crate::plot::trajectory(path, &out)?;
    }
    if args.json {
        crate::json::print_json(&crate::output::summary(&out, &options)?)?;
    } else {
        eprintln!("{}", crate::output::one_line(&out));
    }
    Ok(())
}
