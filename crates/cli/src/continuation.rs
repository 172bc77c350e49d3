//! `cohesion continue`: a relative equilibrium (or, with `--orbit`, a relative
//! periodic orbit) continued in swimmer 2's speed or length ratio, with its special
//! points located and labelled (`cohesion_studies::continuation`), as CSV, an SVG
//! bifurcation diagram and JSON.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

use anyhow::{Result, bail};
use cohesion_model::ModelKind;
use cohesion_studies::continuation::{ContinueOptions, PairBranch, continue_pair};
use cohesion_studies::pair::PairParameter;

use crate::num::N;
use crate::pairflags::PairFlags;

/// Arguments of `cohesion continue`.
#[derive(Clone, Debug, clap::Args)]
pub struct ContinueArgs {
    /// Model: 3d or 2d.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// The ratio continued in: speed-ratio (u = U₂/U₁) or length-ratio (λ = ℓ₂/ℓ₁).
    #[arg(long)]
    pub parameter: String,
    /// The start DX,DY,DTHETA: an equilibrium at --at (or near one); with --orbit a
    /// point of the orbit (angles: pi/4 and 45deg accepted).
    #[arg(long, allow_hyphen_values = true)]
    pub from: String,
    /// The parameter at the start.
    #[arg(long)]
    pub at: f64,
    /// The parameter the branch is continued towards.
    #[arg(long)]
    pub to: f64,
    /// Continue the relative periodic orbit through the start.
    #[arg(long)]
    pub orbit: bool,
    /// A guess of the orbit's period (default: the first return of the motion).
    #[arg(long)]
    pub period: Option<f64>,
    /// The other ratio (the continued one must be left at 1).
    #[command(flatten)]
    pub pair: PairFlags,
    /// Largest number of points.
    #[arg(long, default_value_t = ContinueOptions::default().max_points)]
    pub max_points: usize,
    /// First arclength step.
    #[arg(long, default_value_t = ContinueOptions::default().step)]
    pub step: f64,
    /// Largest arclength step.
    #[arg(long, default_value_t = ContinueOptions::default().max_step)]
    pub max_step: f64,
    /// Write the branch as CSV.
    #[arg(long)]
    pub out: Option<PathBuf>,
    /// Write the bifurcation diagram as SVG.
    #[arg(long, value_parser = crate::files::svg_path)]
    pub plot: Option<PathBuf>,
    /// Print the branch as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// The start `DX,DY,DTHETA`.
fn start(s: &str) -> Result<[f64; 3]> {
    let parts: Vec<&str> = s.split(',').map(str::trim).collect();
    let [x, y, t] = parts[..] else {
        bail!("--from must be DX,DY,DTHETA (three numbers), got {s:?}");
    };
    let num = |name: &str, v: &str| -> Result<f64> {
        let value: f64 = v
            .parse()
            .map_err(|_| anyhow::anyhow!("--from: {name} must be a number, got {v:?}"))?;
        if !value.is_finite() {
            bail!("--from: {name} must be finite, got {v}");
        }
        Ok(value)
    };
    let theta = crate::angle::parse_angle(t).map_err(|e| anyhow::anyhow!("--from: dtheta: {e}"))?;
    Ok([num("dx", x)?, num("dy", y)?, theta])
}

/// The options from the arguments.
pub fn options(a: &ContinueArgs) -> Result<ContinueOptions> {
    let parameter: PairParameter = a.parameter.parse().map_err(|_| {
        anyhow::anyhow!(
            "--parameter must be speed-ratio or length-ratio, got {:?}",
            a.parameter
        )
    })?;
    let p = a.pair.parameters()?;
    let (continued, other) = (parameter.of(&p), parameter.other().of(&p));
    if continued != 1.0 {
        bail!(
            "--{} conflicts with --parameter {}: the continued ratio runs from --at to --to",
            parameter.name(),
            parameter.name()
        );
    }
    Ok(ContinueOptions {
        parameter,
        start: start(&a.from)?,
        from: a.at,
        to: a.to,
        other,
        orbit: a.orbit,
        period: a.period,
        max_points: a.max_points,
        step: a.step,
        max_step: a.max_step,
        ..ContinueOptions::default()
    })
}

/// Writes the branch: `parameter,dx,dy,dtheta,stability,unstable,special` (+
/// `period,multipliers` for orbits, the multipliers as `re:im` joined by `;`).
pub fn write_csv(path: &Path, b: &PairBranch) -> Result<()> {
    let orbit = b.options.orbit;
    let mut s = String::from("parameter,dx,dy,dtheta,stability,unstable,special");
    s.push_str(if orbit { ",period,multipliers\n" } else { "\n" });
    for p in &b.branch.points {
        let stability = if p.unstable == 0 {
            "stable"
        } else {
            "unstable"
        };
        write!(
            s,
            "{},{},{},{},{stability},{},{}",
            N(p.parameter),
            N(p.x[0]),
            N(p.x[1]),
            N(p.x[2]),
            p.unstable,
            p.label()
        )?;
        if orbit {
            let m: Vec<String> = p
                .multipliers
                .iter()
                .flatten()
                .map(|z| format!("{}:{}", N(z[0]), N(z[1])))
                .collect();
            write!(s, ",{},{}", N(p.period.unwrap_or(f64::NAN)), m.join(";"))?;
        }
        s.push('\n');
    }
    crate::files::write_text(path, &s)
}

/// `cohesion continue`.
pub fn run(a: &ContinueArgs) -> Result<()> {
    crate::files::one_stdout(&[a.out.as_deref()], a.json)?;
    let o = options(a)?;
    // The study's `from` is the parameter at the start (`--at`); its `start` is `--from`.
    let renames = [
        ("from", "--at"),
        ("start", "--from"),
        ("other", "the other ratio"),
    ];
    let b = continue_pair(a.model, &o).map_err(|e| crate::flags::to_cli_with(e, &renames))?;
    if let Some(p) = &a.out {
        write_csv(p, &b)?;
    }
    if let Some(p) = &a.plot {
        crate::files::write_svg(p, cohesion_plot::bifurcation::diagram(&b))?;
    }
    if a.json {
        return crate::json::print_json(&b);
    }
    let specials: Vec<String> = b
        .branch
        .special()
        .map(|p| {
            format!(
                "{} at {} = {:.9} ({:+.9}, {:+.9}, {:+.9})",
                p.label(),
                o.parameter.name(),
                p.parameter,
                p.x[0],
                p.x[1],
                p.x[2]
            )
        })
        .collect();
    eprintln!(
        "{} points from {} = {} towards {} (stopped: {}); special points: {}",
        b.branch.points.len(),
        o.parameter.name(),
        o.from,
        o.to,
        b.stop,
        if specials.is_empty() {
            "none".into()
        } else {
            specials.join("; ")
        }
    );
    Ok(())
}
