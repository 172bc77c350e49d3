//! `cohesion orbit` and `cohesion orbit-family`: relative periodic orbits and their
//! families (the studies are `cohesion_studies::orbit`; the non-planar command is in
//! [`nonplanar`], the tilt-stability output in [`crate::transverse`]).

mod args;
mod family;
mod nonplanar;

use anyhow::Result;
use cohesion_studies::orbit::{OrbitReport, TransverseOrbit, refine_model, transverse_orbit};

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

/// `cohesion orbit`.
pub fn run(a: &OrbitArgs) -> Result<()> {
    if a.nonplanar.given() {
        return nonplanar::run(a);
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
        let run = cohesion_studies::simulate::RunOptions {
            t_end: a.plot_periods()? * r.period,
            output_dt: Some(r.period / 200.0),
            ..cohesion_studies::simulate::RunOptions::for_plots()
        };
        let init = cohesion_studies::simulate::Initial::planar(a.model, r.state)?;
        let out = cohesion_studies::simulate::simulate(init, &run)?;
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
