//! `cohesion orbit` and `cohesion orbit-family`: relative periodic orbits and their
//! families (the studies are `cohesion_studies::orbit`; the non-planar command is in
//! [`crate::screw`], the tilt-stability output in [`crate::transverse`]).

use std::path::PathBuf;

use anyhow::{Result, bail};
use cohesion_model::{Jacobian, ModelKind, PairModel};
use cohesion_studies::StudyError;
use cohesion_studies::orbit::{
    Family, FamilyOptions, FamilySummary, Member, OrbitReport, RefineOptions, TransverseOrbit,
    TransverseSummary, refine_model, sample_members, transverse_family, transverse_orbit,
    transverse_summary,
};

pub use cohesion_studies::orbit::orbit_points_pair;

/// Arguments of `cohesion orbit`.
#[derive(Clone, Debug, clap::Args)]
pub struct OrbitArgs {
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Guess: Δx.
    #[arg(long, allow_hyphen_values = true)]
    pub dx: f64,
    /// Guess: Δy.
    #[arg(long, allow_hyphen_values = true)]
    pub dy: f64,
    /// Guess: Δθ (radians; pi/4 accepted).
    #[arg(long, allow_hyphen_values = true, value_parser = crate::angle::parse_angle, default_value = "0")]
    pub dtheta: f64,
    /// Integration tolerance of the shooting and the monodromy matrix.
    #[arg(long, default_value_t = 1e-12)]
    pub rtol: f64,
    /// Print the report as JSON.
    #[arg(long)]
    pub json: bool,
    /// Plot the lab-frame paths over `--periods` periods.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Periods to plot.
    #[arg(long, default_value_t = 3.0)]
    pub periods: f64,
    /// Non-planar guess (paper §III.D convention, `docs/model.md`).
    #[command(flatten)]
    pub nonplanar: crate::args::NonPlanarArgs,
    /// Also the stability of the (planar, 3d) orbit to out-of-plane tilts.
    #[arg(long)]
    pub transverse: bool,
}

/// A study error of the orbit commands with the option named by its flag. Their
/// tolerance is `--rtol` (`crate::flags` maps the field `rtol` to the classifier's
/// `--classify-rtol`).
pub fn to_cli(e: StudyError) -> anyhow::Error {
    match e.option() {
        Some("rtol") => anyhow::anyhow!("--{e}"),
        _ => crate::flags::to_cli(e),
    }
}

impl OrbitArgs {
    /// The refinement options, validated.
    pub fn options(&self) -> Result<RefineOptions> {
        let o = RefineOptions { rtol: self.rtol };
        o.validate().map_err(to_cli)?;
        Ok(o)
    }

    /// The number of periods to plot, checked.
    pub fn plot_periods(&self) -> Result<f64> {
        if !(self.periods.is_finite() && self.periods > 0.0) {
            bail!("--periods must be positive, got {}", self.periods);
        }
        Ok(self.periods)
    }
}

/// The JSON document of `cohesion orbit` (planar): the report, and the tilt
/// stability with `--transverse`.
#[derive(serde::Serialize)]
struct OrbitJson<'a> {
    #[serde(flatten)]
    report: &'a OrbitReport,
    #[serde(skip_serializing_if = "Option::is_none")]
    transverse: Option<&'a TransverseOrbit>,
}

/// `cohesion orbit`.
pub fn run(a: &OrbitArgs) -> Result<()> {
    if a.nonplanar.given() {
        return crate::screw::run(a);
    }
    if a.transverse {
        crate::transverse::require_3d(a.model)?;
    }
    let o = a.options()?;
    let r = refine_model(a.model, [a.dx, a.dy, a.dtheta], &o)?;
    let transverse = if a.transverse {
        Some(transverse_orbit(r.state, r.period, a.rtol)?)
    } else {
        None
    };
    if let Some(path) = &a.plot {
        let run = crate::simulate::RunArgs {
            t_end: a.plot_periods()? * r.period,
            output_dt: Some(r.period / 200.0),
            ..crate::simulate::RunArgs::for_plots()
        };
        let out =
            crate::simulate::simulate(crate::simulate::Initial::planar(a.model, r.state)?, &run)?;
        crate::plot::trajectory(path, &out)?;
    }
    if a.json {
        return crate::json::print_json(&OrbitJson {
            report: &r,
            transverse: transverse.as_ref(),
        });
    }
    if let Some(t) = &transverse {
        println!("{}", crate::transverse::describe(t));
    }
    println!(
        "{} ({:?}-symmetric) through ({:.12}, {:.12}, {:.12}): period {:.12}, residual {:.2e}, multipliers {:?}, drift rotation {:.3e}, translation ({:.6}, {:.6})",
        r.kind,
        r.symmetry,
        r.state[0],
        r.state[1],
        r.state[2],
        r.period,
        r.residual,
        r.multipliers,
        r.drift.rotation,
        r.drift.translation[0],
        r.drift.translation[1]
    );
    Ok(())
}

/// The family options of `cohesion orbit-family` (shared with the commands that
/// continue a family: `state-space`, `figure`, `demo`, `report`, `bench`).
#[derive(Clone, Debug, clap::Args)]
pub struct FamilyArgs {
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Start of the family: DX,DY,DTHETA (a guess, refined first).
    #[arg(long, allow_hyphen_values = true)]
    pub from: String,
    /// Members to compute (in both directions from the start together).
    #[arg(long, default_value_t = 100)]
    pub points: usize,
    /// Continuation step along the family.
    #[arg(long, default_value_t = 0.02)]
    pub step: f64,
    /// Stop when the half period exceeds this.
    #[arg(long, default_value_t = 500.0)]
    pub max_half_period: f64,
    /// Integration tolerance.
    #[arg(long, default_value_t = 1e-11)]
    pub rtol: f64,
    /// Write the family as CSV.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Plot period against the family coordinate and the orbits in the reduced space.
    #[arg(long)]
    pub plot: Option<PathBuf>,
    /// Also the transverse (tilt) multiplier and precession of every member (3d), in
    /// the CSV and as a map (`<plot>` with `-transverse` before the extension).
    #[arg(long)]
    pub transverse: bool,
}

impl FamilyArgs {
    /// A family of `points` members through `from` with the default step (0.02),
    /// half-period limit (500) and tolerance (1e-11), without files.
    pub fn new(model: ModelKind, from: &str, points: usize) -> Self {
        let o = FamilyOptions::with_points(points);
        FamilyArgs {
            model,
            from: from.into(),
            points,
            step: o.step,
            max_half_period: o.max_half_period,
            rtol: o.rtol,
            out: None,
            plot: None,
            transverse: false,
        }
    }

    /// The family options, validated.
    pub fn options(&self) -> Result<FamilyOptions> {
        let o = FamilyOptions {
            points: self.points,
            step: self.step,
            max_half_period: self.max_half_period,
            rtol: self.rtol,
            multipliers: false,
        };
        o.validate().map_err(to_cli)?;
        Ok(o)
    }
}

/// Arguments of `cohesion orbit-family`: the family options and `--json`.
#[derive(Clone, Debug, clap::Args)]
pub struct FamilyCommand {
    /// The family.
    #[command(flatten)]
    pub family: FamilyArgs,
    /// Print the family as JSON (members with their period, multipliers and class,
    /// and the summary).
    #[arg(long)]
    pub json: bool,
}

/// Continues the family through `from` for any pair model with a Jacobian: the
/// refined start and the members.
pub fn family_pair<P: PairModel + Jacobian>(
    model: ModelKind,
    pair: P,
    from: [f64; 3],
    a: &FamilyArgs,
) -> Result<(OrbitReport, Vec<Member>)> {
    let f = cohesion_studies::orbit::family_pair(model, pair, from, &a.options()?)?;
    Ok((f.base, f.members))
}

/// Parses a reduced state "Δx,Δy,Δθ" (angles in the units `crate::angle` accepts)
/// given to option `name`.
pub fn parse_state(text: &str, name: &str) -> Result<[f64; 3]> {
    let v: Vec<f64> = text
        .split(',')
        .map(|s| crate::angle::parse_angle(s.trim()).map_err(|e| anyhow::anyhow!("{name}: {e}")))
        .collect::<Result<_>>()?;
    if v.len() != 3 {
        bail!("{name} needs three values DX,DY,DTHETA, got {text:?}");
    }
    Ok([v[0], v[1], v[2]])
}

/// The JSON document of `cohesion orbit-family --json`.
#[derive(serde::Serialize)]
struct FamilyJson<'a> {
    model: ModelKind,
    summary: FamilySummary,
    #[serde(skip_serializing_if = "Option::is_none")]
    transverse_summary: Option<TransverseSummary>,
    base: &'a OrbitReport,
    members: &'a [Member],
    /// The tilt stability of `members[k]` (with `--transverse`).
    #[serde(skip_serializing_if = "Option::is_none")]
    transverse: Option<&'a [TransverseOrbit]>,
}

/// `cohesion orbit-family`.
pub fn run_family_command(c: &FamilyCommand) -> Result<()> {
    family_command(&c.family, c.json)
}

/// `cohesion orbit-family` without `--json` (as `figure` and `demo` run it).
pub fn run_family(a: &FamilyArgs) -> Result<()> {
    family_command(a, false)
}

fn family_command(a: &FamilyArgs, json: bool) -> Result<()> {
    let from = parse_state(&a.from, "--from")?;
    if a.transverse {
        crate::transverse::require_3d(a.model)?;
    }
    let o = FamilyOptions {
        multipliers: json,
        ..a.options()?
    };
    let f = cohesion_studies::orbit::family_model(a.model, from, &o)?;
    let members = &f.members;
    let transverse = if a.transverse {
        transverse_family(members, a.rtol)?
    } else {
        Vec::new()
    };
    if let Some(path) = &a.out {
        crate::files::write_text(
            path,
            &family_csv(members, a.transverse.then_some(&transverse)),
        )?;
    }
    if let Some(path) = &a.plot {
        let orbits =
            cohesion_studies::with_pair!(a.model, pair => sample_members(pair, members, 8))?;
        crate::files::write_svg(path, cohesion_plot::orbit::family(a.model, &f, &orbits))?;
        if a.transverse {
            crate::files::write_svg(
                &crate::transverse::map_path(path),
                cohesion_plot::orbit::transverse_map(members, &transverse),
            )?;
        }
    }
    let tsum = a.transverse.then(|| transverse_summary(&transverse));
    if let Some(sm) = &tsum {
        eprintln!("{}", crate::transverse::describe_summary(sm, members.len()));
    }
    eprintln!("{}", describe_family(&f));
    if json {
        crate::json::print_json(&FamilyJson {
            model: a.model,
            summary: f.summary(),
            transverse_summary: tsum,
            base: &f.base,
            members,
            transverse: a.transverse.then_some(&transverse[..]),
        })?;
    }
    Ok(())
}

/// The family as CSV: `member,u,dx,dy,dtheta,period,kind` (members from 0), and the
/// tilt columns of [`crate::transverse::CSV_COLUMNS`] with `--transverse`.
fn family_csv(members: &[Member], transverse: Option<&Vec<TransverseOrbit>>) -> String {
    let mut s = String::from("member,u,dx,dy,dtheta,period,kind");
    if transverse.is_some() {
        s.push(',');
        s.push_str(crate::transverse::CSV_COLUMNS);
    }
    s.push('\n');
    for (k, m) in members.iter().enumerate() {
        s.push_str(&format!(
            "{k},{},{},{},{},{},{}",
            m.u, m.state[0], m.state[1], m.state[2], m.period, m.kind
        ));
        if let Some(t) = transverse.and_then(|t| t.get(k)) {
            s.push(',');
            s.push_str(&crate::transverse::csv_row(t));
        }
        s.push('\n');
    }
    s
}

/// One line on the family: members, symmetry, start, periods.
fn describe_family(f: &Family) -> String {
    let (b, m) = (&f.base, &f.members);
    format!(
        "{} members of the {:?}-symmetric family through ({:.6}, {:.6}, {:.6}): periods {:.4}..{:.4}",
        m.len(),
        b.symmetry,
        b.state[0],
        b.state[1],
        b.state[2],
        m.iter().map(|m| m.period).fold(f64::INFINITY, f64::min),
        m.iter().map(|m| m.period).fold(0.0, f64::max)
    )
}
