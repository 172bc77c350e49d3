//! `cohesion simulate`: integrate a pair or a group of swimmers in the lab frame and
//! write the trajectory (CSV), a plot (SVG) and a summary (JSON).

use std::path::PathBuf;

use anyhow::{Result, bail};
use cohesion_analysis::{
    Dop853, EventRecord, IntegrateOptions, Rk4, Sampling, Termination, Trajectory, integrate,
};
use cohesion_model::nalgebra::SVector;
use cohesion_model::swimmer::unit_norm_error;
use cohesion_model::{
    Contact, Divergence, EventFunction, FreeSwimmers, Kernel, Kernel2d, Kernel3d, ModelKind,
    Swimmer, nonplanar_pair, pack, planar_pair, reduce_planar,
};

use crate::angle::parse_angle;
use crate::swimmer_file;

/// Integration scheme.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Scheme {
    /// Adaptive Dormand–Prince 8(5,3) with dense output (Hairer–Nørsett–Wanner).
    Dop853,
    /// Classical RK4 with fixed step `--dt` and renormalised orientations (the paper's scheme).
    Rk4,
}

/// Options shared by every command that integrates swimmers.
#[derive(Clone, Debug, clap::Args, serde::Serialize)]
pub struct RunArgs {
    /// End time, in units of ℓ/U.
    #[arg(long, default_value_t = 100.0, allow_hyphen_values = true)]
    pub t_end: f64,
    /// Integrator.
    #[arg(long, value_enum, default_value_t = Scheme::Dop853)]
    pub integrator: Scheme,
    /// Step of the RK4 integrator.
    #[arg(long, default_value_t = 0.01, allow_hyphen_values = true)]
    pub dt: f64,
    /// Relative tolerance of DOP853.
    #[arg(long, default_value_t = 1e-10, allow_hyphen_values = true)]
    pub rtol: f64,
    /// Absolute tolerance of DOP853.
    #[arg(long, default_value_t = 1e-12, allow_hyphen_values = true)]
    pub atol: f64,
    /// Interval between the states written to the CSV file and the plot. Default:
    /// 0.05, refined so that a run ending early still has at least 400 samples.
    #[arg(long, allow_hyphen_values = true)]
    pub output_dt: Option<f64>,
    /// Collision: charges of two swimmers closer than this (body lengths).
    #[arg(long, default_value_t = Contact::DEFAULT_CHARGE, allow_hyphen_values = true)]
    pub charge_contact: f64,
    /// Collision: bodies (sink-to-source segments) closer than this (body lengths).
    #[arg(long, default_value_t = Contact::DEFAULT_BODY, allow_hyphen_values = true)]
    pub body_contact: f64,
    /// Divergence: stop when the largest centre distance exceeds this (body lengths).
    #[arg(long, default_value_t = Divergence::<3>::DEFAULT_RADIUS, allow_hyphen_values = true)]
    pub divergence_radius: f64,
    /// Do not stop on divergence (integrate to --t-end).
    #[arg(long)]
    pub no_divergence: bool,
    /// Largest number of integrator steps.
    #[arg(long, default_value_t = 10_000_000)]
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
    /// Planar: swimmer 2's heading relative to swimmer 1, radians (accepts pi/4 etc.).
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
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Print a JSON summary on stdout.
    #[arg(long)]
    pub json: bool,
}

impl RunArgs {
    /// Settings for drawing a known bounded motion: DOP853 at rtol 1e-10, no
    /// divergence stop, the default contact distances.
    pub fn for_plots() -> Self {
        RunArgs {
            t_end: 1.0,
            integrator: Scheme::Dop853,
            dt: 0.01,
            rtol: 1e-10,
            atol: 1e-12,
            output_dt: None,
            charge_contact: cohesion_model::Contact::DEFAULT_CHARGE,
            body_contact: cohesion_model::Contact::DEFAULT_BODY,
            divergence_radius: 1e6,
            no_divergence: true,
            max_steps: 10_000_000,
        }
    }
}

/// An initial configuration, ready to integrate.
#[derive(Clone, Debug)]
pub struct Initial {
    /// Model.
    pub model: ModelKind,
    /// Spatial dimension of the integration (2: planar, 3: space).
    pub dim: usize,
    /// Number of swimmers.
    pub count: usize,
    /// Flat initial state.
    pub x0: Vec<f64>,
    /// The reduced planar state, for planar pairs.
    pub reduced: Option<[f64; 3]>,
    /// A one-line description of the configuration.
    pub label: String,
}

impl Initial {
    /// A planar pair from reduced coordinates (paper §III.A convention). Rings are
    /// integrated in space (their normals in the plane z = 0).
    pub fn planar(model: ModelKind, q: [f64; 3]) -> Result<Self> {
        let (dim, x0) = if model == ModelKind::Ring {
            (3, pack(&planar_pair::<3>(q)?))
        } else {
            (2, pack(&planar_pair::<2>(q)?))
        };
        Ok(Initial {
            model,
            dim,
            count: 2,
            x0,
            reduced: Some(q),
            label: format!("{model}: Δx = {}, Δy = {}, Δθ = {:.6}", q[0], q[1], q[2]),
        })
    }

    /// A non-planar pair (paper §III.D convention, angles in degrees).
    pub fn nonplanar(model: ModelKind, d: [f64; 3], alpha: f64, beta: f64) -> Result<Self> {
        if model == ModelKind::TwoD {
            bail!("the 2d model is planar: --dz, --dalpha and --dbeta need --model 3d");
        }
        Ok(Initial {
            model,
            dim: 3,
            count: 2,
            x0: pack(&nonplanar_pair(d[0], d[1], d[2], alpha, beta)?),
            reduced: None,
            label: format!(
                "{model}: Δx = {}, Δy = {}, Δz = {}, Δα = {alpha}°, Δβ = {beta}°",
                d[0], d[1], d[2]
            ),
        })
    }

    fn from_args(a: &SimulateArgs) -> Result<Self> {
        if let Some(path) = &a.swimmers {
            let file = swimmer_file::read(path)?;
            let model = a.model.or(file.model).unwrap_or(ModelKind::ThreeD);
            return Self::from_file(model, &file, &path.display().to_string());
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
            Self::nonplanar(model, [p[0], p[1], p[2]], p[3], p[4])
        } else {
            Self::planar(model, [dx, dy, a.dtheta.unwrap_or(0.0)])
        }
    }

    fn from_file(model: ModelKind, file: &swimmer_file::SwimmerFile, name: &str) -> Result<Self> {
        let d = file.swimmers[0].centre.len();
        let dim = match model {
            ModelKind::TwoD => 2,
            ModelKind::Ring if d != 3 => {
                bail!("the ring model is three-dimensional: give 3 components per vector")
            }
            _ => d,
        };
        let mut x0 = Vec::with_capacity(2 * dim * file.swimmers.len());
        for (i, s) in file.swimmers.iter().enumerate() {
            if dim == 2 && d == 3 {
                for (what, v) in [("centre", &s.centre), ("orientation", &s.orientation)] {
                    if v[2] != 0.0 {
                        return Err(cohesion_model::ModelError::NotPlanar {
                            model: "2d",
                            name: format!("the {what} of swimmer {i}"),
                            value: v[2],
                        }
                        .into());
                    }
                }
            }
            x0.extend(swimmer_values(i, &s.centre[..dim], &s.orientation[..dim])?);
        }
        Ok(Initial {
            model,
            dim,
            count: file.swimmers.len(),
            x0,
            reduced: None,
            label: format!("{model}: {} swimmers from {name}", file.swimmers.len()),
        })
    }
}

/// Checks and normalises one swimmer given as slices of length 2 or 3.
fn swimmer_values(i: usize, c: &[f64], n: &[f64]) -> Result<Vec<f64>> {
    Ok(match c.len() {
        2 => pack(&[Swimmer::<2>::new(
            i,
            SVector::from_column_slice(c),
            SVector::from_column_slice(n),
        )?]),
        _ => pack(&[Swimmer::<3>::new(
            i,
            SVector::from_column_slice(c),
            SVector::from_column_slice(n),
        )?]),
    })
}

/// An event with the physical details a user needs.
#[derive(Clone, Debug, serde::Serialize)]
pub struct EventOut {
    /// `"collision"` or `"divergence"`.
    pub kind: String,
    /// Time of the event.
    pub t: f64,
    /// The swimmers involved (collision: the closest pair).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub swimmers: Option<[usize; 2]>,
    /// Collision: `"charge"` or `"body"` contact; divergence: absent.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub contact: Option<&'static str>,
    /// Collision: the contact distance; divergence: the group diameter.
    pub distance: f64,
}

/// The result of a simulation.
#[derive(Clone, Debug)]
pub struct SimOutput {
    /// The configuration simulated.
    pub initial: Initial,
    /// Integrator name.
    pub integrator: &'static str,
    /// Sampled trajectory.
    pub traj: Trajectory,
    /// Events with details.
    pub events: Vec<EventOut>,
    /// Largest | |n| − 1 | over the samples.
    pub unit_norm_error: f64,
}

impl SimOutput {
    /// How the run ended: `"end_time"`, `"collision"` or `"divergence"`.
    pub fn outcome(&self) -> &str {
        match self.traj.termination {
            Termination::EndTime => "end_time",
            Termination::Event(_) => self.events.last().map_or("event", |e| e.kind.as_str()),
        }
    }
}

fn validate(run: &RunArgs) -> Result<()> {
    for (name, v) in [
        ("--t-end", run.t_end),
        ("--dt", run.dt),
        ("--output-dt", run.output_dt.unwrap_or(DEFAULT_OUTPUT_DT)),
        ("--rtol", run.rtol),
        ("--atol", run.atol),
    ] {
        if !(v.is_finite() && v > 0.0) {
            bail!("{name} must be positive and finite, got {v}");
        }
    }
    if run.max_steps == 0 {
        bail!("--max-steps must be at least 1");
    }
    Ok(())
}

/// Default interval between output samples.
pub const DEFAULT_OUTPUT_DT: f64 = 0.05;
/// With the default output interval, a run that ends early is sampled again so that
/// it has at least this many samples.
pub const MIN_SAMPLES: usize = 400;

/// Runs a simulation from an initial configuration.
///
/// With the default output interval, a run that ends (by an event) with fewer than
/// [`MIN_SAMPLES`] samples is integrated again with the interval `t_end / MIN_SAMPLES`;
/// the steps, and so the trajectory and its events, do not depend on the sampling.
pub fn simulate(initial: Initial, run: &RunArgs) -> Result<SimOutput> {
    validate(run)?;
    let first = dispatch(&initial, run, run.output_dt.unwrap_or(DEFAULT_OUTPUT_DT))?;
    if run.output_dt.is_none() && first.traj.len() < MIN_SAMPLES && first.traj.t_final() > 0.0 {
        return dispatch(&initial, run, first.traj.t_final() / MIN_SAMPLES as f64);
    }
    Ok(first)
}

fn dispatch(initial: &Initial, run: &RunArgs, output_dt: f64) -> Result<SimOutput> {
    let initial = initial.clone();
    match (initial.model, initial.dim) {
        (ModelKind::ThreeD, 2) => go::<Kernel3d, 2>(initial, run, output_dt),
        (ModelKind::ThreeD, 3) => go::<Kernel3d, 3>(initial, run, output_dt),
        (ModelKind::TwoD, 2) => go::<Kernel2d, 2>(initial, run, output_dt),
        (ModelKind::Ring, 3) => go_rings(initial, run, output_dt),
        (m, d) => bail!("the {m} model cannot run in {d} dimensions"),
    }
}

fn go<K: Kernel, const D: usize>(
    initial: Initial,
    run: &RunArgs,
    output_dt: f64,
) -> Result<SimOutput> {
    let contact = Contact::new(run.charge_contact, run.body_contact)?;
    contact.check::<D>(&initial.x0)?;
    let collision = contact.event::<D>();
    let divergence = Divergence::<D>::new(run.divergence_radius)?;
    let mut events: Vec<&dyn EventFunction> = vec![&collision];
    if !run.no_divergence {
        events.push(&divergence);
    }
    let field = FreeSwimmers::<K, D>::new(initial.count);
    let (traj, integrator) = integrate_with(&field, &initial.x0, run, &events, output_dt)?;
    let events = traj
        .events
        .iter()
        .map(|e| describe::<D>(&contact, e))
        .collect();
    Ok(finish::<D>(initial, integrator, traj, events))
}

/// The simulation result, with the largest | |n| − 1 | over the samples.
fn finish<const D: usize>(
    initial: Initial,
    integrator: &'static str,
    traj: Trajectory,
    events: Vec<EventOut>,
) -> SimOutput {
    let unit_norm_error = (0..traj.len())
        .map(|k| unit_norm_error::<D>(traj.state(k)))
        .fold(0.0, f64::max);
    SimOutput {
        initial,
        integrator,
        traj,
        events,
        unit_norm_error,
    }
}

/// Integrates `field` from `x0` with the scheme, tolerances and limits of `run`.
fn integrate_with<F: cohesion_model::VectorField>(
    field: &F,
    x0: &[f64],
    run: &RunArgs,
    events: &[&dyn EventFunction],
    output_dt: f64,
) -> Result<(Trajectory, &'static str)> {
    let opts = IntegrateOptions {
        max_steps: run.max_steps,
        sampling: Sampling::Every(output_dt),
    };
    Ok(match run.integrator {
        Scheme::Dop853 => {
            let mut s = Dop853::with_tolerances(run.rtol, run.atol)?;
            (
                integrate(field, &mut s, 0.0, x0, run.t_end, events, opts)?,
                "dop853",
            )
        }
        Scheme::Rk4 => (
            integrate(
                field,
                &mut Rk4::new(run.dt)?,
                0.0,
                x0,
                run.t_end,
                events,
                opts,
            )?,
            "rk4",
        ),
    })
}

/// Vortex rings (`--model ring`): the N-ring field, ring collision (core to core
/// within the charge contact distance) and divergence.
fn go_rings(initial: Initial, run: &RunArgs, output_dt: f64) -> Result<SimOutput> {
    let model = cohesion_model::RingModel::standard();
    let collision = cohesion_model::RingCollision {
        model,
        distance: run.charge_contact,
    };
    if collision.closest(&initial.x0) <= run.charge_contact {
        bail!(
            "the rings overlap at the start: their cores are closer than the contact distance {}",
            run.charge_contact
        );
    }
    let divergence = Divergence::<3>::new(run.divergence_radius)?;
    let mut events: Vec<&dyn EventFunction> = vec![&collision];
    if !run.no_divergence {
        events.push(&divergence);
    }
    let field = cohesion_model::Rings {
        model,
        count: initial.count,
    };
    let (traj, integrator) = integrate_with(&field, &initial.x0, run, &events, output_dt)?;
    let events = traj
        .events
        .iter()
        .map(|e| EventOut {
            kind: e.kind.clone(),
            t: e.t,
            swimmers: None,
            contact: (e.kind == "collision").then_some("core"),
            distance: if e.kind == "collision" {
                collision.closest(&e.state)
            } else {
                Divergence::<3>::diameter(&e.state)
            },
        })
        .collect();
    Ok(finish::<3>(initial, integrator, traj, events))
}

fn describe<const D: usize>(contact: &Contact, e: &EventRecord) -> EventOut {
    if e.kind == "collision" {
        let g = contact.gap::<D>(&e.state);
        EventOut {
            kind: e.kind.clone(),
            t: e.t,
            swimmers: Some([g.i, g.j]),
            contact: Some(g.what),
            distance: g.distance,
        }
    } else {
        EventOut {
            kind: e.kind.clone(),
            t: e.t,
            swimmers: None,
            contact: None,
            distance: Divergence::<D>::diameter(&e.state),
        }
    }
}

/// The reduced planar coordinates of every sample of a planar pair.
pub fn reduced_series(out: &SimOutput) -> Option<Vec<[f64; 3]>> {
    (out.initial.reduced.is_some() && out.initial.dim == 2).then(|| {
        (0..out.traj.len())
            .map(|k| reduce_planar::<2>(out.traj.state(k)))
            .collect()
    })
}

/// `cohesion simulate`.
pub fn run(args: &SimulateArgs) -> Result<()> {
    let initial = Initial::from_args(args)?;
    let out = simulate(initial, &args.run)?;
    if let Some(path) = &args.out {
        crate::output::write_csv(path, &out)?;
    }
    if let Some(path) = &args.plot {
        crate::plot::trajectory(path, &out)?;
    }
    if args.json {
        println!(
            "{}",
            serde_json::to_string_pretty(&crate::output::summary(&out, &args.run))?
        );
    } else {
        eprintln!("{}", crate::output::one_line(&out));
    }
    Ok(())
}
