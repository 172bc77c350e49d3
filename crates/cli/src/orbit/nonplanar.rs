//! `cohesion orbit` for a non-planar guess (`--dz`, `--dalpha`, `--dbeta`): the
//! relative periodic orbit of the 4D reduced space and its screw drift
//! (`cohesion_studies::orbit::refine_nonplanar`).

use anyhow::{Result, bail};
use cohesion_model::ModelKind;
use cohesion_studies::classify::PaperParameters;
use cohesion_studies::orbit::refine_nonplanar;

use super::args::{OrbitArgs, SAMPLES_PER_PERIOD};

/// `cohesion orbit` for a non-planar guess.
pub fn run(a: &OrbitArgs) -> Result<()> {
    if a.model != ModelKind::ThreeD {
        bail!(
            "non-planar orbits (--dz, --dalpha, --dbeta) need --model 3d, got --model {}",
            a.model
        );
    }
    if a.dtheta != 0.0 {
        bail!("--dtheta is planar; a non-planar guess takes --dalpha and --dbeta (degrees)");
    }
    let p = a.nonplanar.paper(a.dx, a.dy);
    let r = refine_nonplanar(PaperParameters::from(p), &a.options()?)?;
    if let Some(path) = &a.plot {
        let lab = cohesion_model::nonplanar::lab_state(
            &cohesion_studies::classify::nonplanar::extended(r.state),
        );
        let init = cohesion_studies::simulate::Initial {
            model: a.model,
            dim: 3,
            count: 2,
            x0: lab.to_vec(),
            reduced: None,
            label: format!("relative periodic orbit near {p:?}"),
            species: None,
        };
        let run = cohesion_studies::simulate::RunOptions {
            t_end: a.plot_periods()? * r.period,
            output_dt: Some(r.period / SAMPLES_PER_PERIOD),
            ..cohesion_studies::simulate::RunOptions::for_plots()
        };
        let out = cohesion_studies::simulate::simulate(init, &run)?;
        crate::plot::trajectory(path, &out)?;
    }
    if a.json {
        crate::json::print_json(&r)
    } else {
        println!(
            "relative periodic orbit ({} return(s) of the guess, {}): {}; multipliers {:?}",
            r.returns,
            r.guess_class,
            r.describe(),
            r.multipliers
        );
        Ok(())
    }
}
