//! `cohesion orbit` and `cohesion orbit-family`: relative periodic orbits and their
//! families (unequal swimmers' isolated cycles in [`cycle`]) (the studies are `cohesion_studies::orbit`; the non-planar command is in
//! [`nonplanar`], the tilt-stability output in [`crate::transverse`]).

mod args;
mod cycle;
mod family;
mod nonplanar;

use anyhow::Result;
use cohesion_studies::orbit::{OrbitReport, TransverseOrbit, refine_model, transverse_orbit};

use args::SAMPLES_PER_PERIOD;
pub use args::{FamilyArgs, FamilyCommand, OrbitArgs, parse_state};
pub use family::{run_family_command, write_files as write_family};

/// The JSON document of `cohesion orbit` (planar): the report, and the tilt
/// stability with `--transverse`.
#[derive(serde::Serialize)]
struct OrbitJson<'a> {
    #[serde(flatten)]
    report: &'a OrbitReport,
    #[serde(skip_serializing_if = "Option::is_none")]
    transverse: Option<&'a TransverseOrbit>,
}

/// Refuses, before the refinement, `--periods` whose plotted run (200 samples a
/// period, whatever the period, of the lab state of the pair) would hold more
/// samples than the memory budget allows.
fn check_plot_memory(a: &OrbitArgs) -> Result<()> {
    if a.plot.is_none() {
        return Ok(());
    }
    let len = if a.nonplanar.given() { 12 } else { 8 };
    let run = cohesion_studies::simulate::RunOptions {
        t_end: a.plot_periods()?,
        output_dt: Some(1.0 / SAMPLES_PER_PERIOD),
        ..cohesion_studies::simulate::RunOptions::for_plots()
    };
    let each = cohesion_studies::simulate::RunOptions::sample_bytes(len);
    crate::limits::budget()
        .check("periods", a.periods, run.samples(), each)
        .map_err(crate::flags::to_cli)
}

/// `cohesion orbit`.
pub fn run(a: &OrbitArgs) -> Result<()> {
    let p = a.pair.parameters()?;
    check_plot_memory(a)?;
    if !p.is_identical() {
        return cycle::run(a, p);
    }
    if let Some(t) = a.period {
        anyhow::bail!(
            "--period {t}: a period guess is for the cycles of unequal swimmers (--speed-ratio, --length-ratio); the symmetric refinement finds its own"
        );
    }
    if a.nonplanar.given() {
        return nonplanar::run(a);
    }
    if a.transverse {
        crate::transverse::require_3d(a.model)?;
    }
    crate::angle::warn_radians("--dtheta", a.dtheta);
    let o = a.options()?;
    let r = refine_model(a.model, [a.dx, a.dy, a.dtheta], &o)?;
    let transverse = if a.transverse {
        Some(transverse_orbit(r.state, r.period, a.rtol)?)
    } else {
        None
    };
    a.plot_orbit(r.state, r.period, p)?;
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
