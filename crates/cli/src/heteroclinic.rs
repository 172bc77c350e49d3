//! `cohesion heteroclinic` (connections between equilibria of the Δθ = 0 locus,
//! `cohesion_studies::pair::heteroclinic`) and `cohesion state-space` (the paper's
//! Fig. 11b, `cohesion_studies::pair::state_space`).

use std::path::PathBuf;

use anyhow::Result;
use cohesion_model::ModelKind;
use cohesion_studies::pair::heteroclinic::{Heteroclinic, HeteroclinicOptions};
use cohesion_studies::pair::state_space::{StateSpaceOptions, state_space};

pub use cohesion_studies::pair::heteroclinic::{
    Connection, SourceCurve, connections, family, family_end,
};

/// Arguments of `cohesion heteroclinic`.
#[derive(Clone, Debug, clap::Args)]
pub struct HeteroclinicArgs {
    /// Model: 3d, 2d or ring.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Δy of the source equilibrium (on branch I of the boundary, first quadrant above
    /// the branch point; or on the in-line line).
    #[arg(long, default_value_t = HeteroclinicOptions::default().dy)]
    pub dy: f64,
    /// The curve of equilibria the source lies on, `boundary` or `in-line` [default:
    /// the one with a saddle at --dy: the boundary for swimmers, the in-line line for
    /// rings].
    #[arg(long)]
    pub curve: Option<SourceCurve>,
    /// Also continue the connection as the source moves along the locus, in this many steps.
    #[arg(long)]
    pub family: Option<usize>,
    /// Print the result as JSON.
    #[arg(long)]
    pub json: bool,
    /// Plot the connection(s) over the locus.
    #[arg(long, value_parser = crate::files::svg_path)]
    pub plot: Option<PathBuf>,
    /// Swimmer 2's speed and length ratios: 1 only (the connections join the Δθ = 0 equilibria of identical swimmers, which unequal swimmers break up; docs/unequal.md).
    #[command(flatten)]
    pub pair: crate::pairflags::PairFlags,
}

impl HeteroclinicArgs {
    /// The study's options.
    pub fn options(&self) -> HeteroclinicOptions {
        HeteroclinicOptions {
            dy: self.dy,
            curve: self.curve,
            family: self.family,
        }
    }
}

/// Why `heteroclinic` refuses unequal swimmers.
const HETEROCLINIC_UNEQUAL: &str = "heteroclinic connections between the Δθ = 0 equilibria of the cohesion boundary (unequal swimmers keep only a few of them, all saddles: docs/unequal.md)";

/// `cohesion heteroclinic`.
pub fn run(a: &HeteroclinicArgs) -> Result<()> {
    crate::pairflags::identical_only(&a.pair, HETEROCLINIC_UNEQUAL)?;
    let h = cohesion_studies::pair::heteroclinic::heteroclinic(a.model, &a.options())?;
    if let Some(path) = &a.plot {
        let b = crate::boundary::boundary(a.model, 6.0)?;
        crate::files::write_svg(
            path,
            cohesion_plot::pair::connections(a.model, &h.branches, &b),
        )?;
    }
    if a.json {
        return crate::json::print_json(&h);
    }
    for line in describe(&h, a.dy) {
        println!("{line}");
    }
    Ok(())
}

/// The connections (and the family) in words, one line each.
pub fn describe(h: &Heteroclinic, dy: f64) -> Vec<String> {
    let mut lines = Vec::new();
    if let Some(f) = &h.family {
        for step in f {
            let to = step.sides.iter().find_map(|s| s.to);
            lines.push(format!(
                "family: source Δy = {:.6} → {}",
                step.source_dy,
                to.map_or("no connection".to_string(), |t| format!(
                    "target ({:.6}, {:.6})",
                    t[0], t[1]
                ))
            ));
        }
        let connected = h.branches.iter().any(|c| c.outcome == "connection");
        lines.push(match h.family_ends_at_source_dy {
            Some(end) => {
                format!("the family ends (the connecting branch collides) at source Δy = {end:.6}")
            }
            None if connected => "the family reaches the start of the branch".into(),
            None => format!("no connection at the top of the family (Δy = {dy})"),
        });
    }
    for c in &h.branches {
        lines.push(format!(
            "from ({:.9}, {:.9}, 0) side {:+}: {}",
            c.from[0],
            c.from[1],
            c.side,
            c.describe()
        ));
    }
    lines
}

/// Arguments of `cohesion state-space`.
#[derive(Clone, Debug, clap::Args)]
pub struct StateSpaceArgs {
    /// Model: 3d, 2d or ring.
    #[arg(long, default_value = "3d")]
    pub model: ModelKind,
    /// Output SVG.
    #[arg(long, value_parser = crate::files::svg_path)]
    pub plot: Option<PathBuf>,
    /// Δy of the source of the heteroclinic connection drawn.
    #[arg(long, default_value_t = StateSpaceOptions::default().dy)]
    pub dy: f64,
    /// Starting guess of the orbit family, "Δx,Δy,Δθ" [default: the Fig. 8c braid
    /// 1,1,0 for swimmers; the oscillation 2,0.3,0 for rings].
    #[arg(long)]
    pub from: Option<String>,
    /// Print the state space (orbits, locus, connection) as JSON on stdout.
    #[arg(long)]
    pub json: bool,
    /// Swimmer 2's speed and length ratios: 1 only (the figure's family, locus and connection are those of identical swimmers).
    #[command(flatten)]
    pub pair: crate::pairflags::PairFlags,
}

/// `cohesion state-space`: the paper's Fig. 11b. Relative periodic orbits of the
/// family through the Fig. 8c braid (for rings: through an oscillation), the Δθ = 0
/// locus of relative equilibria and a heteroclinic connection between two of its
/// points, in an oblique projection of (Δx, Δy, Δθ) and on the (Δx, Δθ) plane.
pub fn run_state_space(a: &StateSpaceArgs) -> Result<()> {
    crate::pairflags::identical_only(
        &a.pair,
        "the state space of Fig. 11b (a family of orbits, the Δθ = 0 locus and a connection)",
    )?;
    let s = state_space(a.model, &state_space_options(a)?)?;
    if let Some(path) = &a.plot {
        crate::files::write_svg(path, cohesion_plot::pair::state_space(&s))?;
    }
    if a.json {
        return crate::json::print_json(&s);
    }
    eprintln!(
        "{} model: {} orbits, {} branches of the locus, {}",
        s.model,
        s.orbits.len(),
        s.locus.len(),
        s.connection
            .as_ref()
            .map_or("no connection".to_string(), |c| c.describe())
    );
    Ok(())
}

/// The study's options from the arguments.
fn state_space_options(a: &StateSpaceArgs) -> Result<StateSpaceOptions> {
    let from = match &a.from {
        Some(text) => Some(crate::orbit::parse_state(text, "--from")?),
        None => None,
    };
    Ok(StateSpaceOptions {
        dy: a.dy,
        from,
        ..StateSpaceOptions::default()
    })
}
