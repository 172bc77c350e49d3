//! `cohesion orbit --speed-ratio U --length-ratio L`: the limit cycle of an unequal
//! pair by full-period shooting (`cohesion_studies::orbit::refine_cycle_model`).

use anyhow::{Result, bail};
use cohesion_model::PairParameters;
use cohesion_studies::orbit::refine_cycle_model;

use super::args::OrbitArgs;

/// The cycle of `a`'s guess for swimmer 2's ratios `p` (not identical).
pub fn run(a: &OrbitArgs, p: PairParameters) -> Result<()> {
    if a.nonplanar.given() {
        bail!(
            "--dz/--dalpha/--dbeta with --speed-ratio/--length-ratio: the non-planar refinement takes identical swimmers only"
        );
    }
    if a.transverse {
        bail!(
            "--transverse with --speed-ratio/--length-ratio: the tilt stability is computed for identical swimmers only"
        );
    }
    crate::angle::warn_radians("--dtheta", a.dtheta);
    if let Some(t) = a.period
        && !(t.is_finite() && t > 0.0)
    {
        bail!("--period must be a positive period guess, got {t}");
    }
    let o = a.options()?;
    let c =
        refine_cycle_model(a.model, p, [a.dx, a.dy, a.dtheta], a.period, &o).map_err(
            |e| match a.period {
                None => anyhow::anyhow!("{e} (--period T)"),
                Some(_) => e.into(),
            },
        )?;
    a.plot_orbit(c.state, c.period, p)?;
    if a.json {
        return crate::json::print_json(&c);
    }
    let others: Vec<[f64; 2]> = (0..c.multipliers.len())
        .filter(|&k| k != c.trivial)
        .map(|k| c.multipliers[k])
        .collect();
    println!(
        "{} {} cycle (u = {}, λ = {}) through ({:.12}, {:.12}, {:.12}): period {:.12}, residual {:.2e}, multipliers {:?} and the trivial {:?}, drift rotation {:.3e}, translation ({:.6}, {:.6}), smallest gap {:.4}",
        c.stability,
        c.kind,
        p.speed_ratio,
        p.length_ratio,
        c.state[0],
        c.state[1],
        c.state[2],
        c.period,
        c.residual,
        others,
        c.multipliers[c.trivial],
        c.drift.rotation,
        c.drift.translation[0],
        c.drift.translation[1],
        c.min_gap
    );
    Ok(())
}
