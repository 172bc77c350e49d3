//! `cohesion demo`: a meaningful subset of the toolkit in about a minute on 2 cores.
//! Every figure of the paper (`cohesion figure all`, full resolution, except the
//! vortex-ring diagram Fig. 14 on its coarse grid): `fig*.svg` with `fig*.csv`, and
//! `index.md`/`index.json` saying what the paper shows, what the model gives and
//! whether they agree; then the cohesion boundary of each model (`boundary_*.csv/.svg`)
//! and its relative equilibria (`equilibria_*.json`), the refined Fig. 8c braid,
//! Fig. 10a orbit and Fig. 15b/c non-planar orbits with their screw drift
//! (`orbit_*.json`), the braid family with its tilt stability (`family_3d.csv`,
//! `family_3d.svg`, `family_3d-transverse.svg`), a (Δα, Δβ) slice of the non-planar
//! phase diagram and the heteroclinic connection of a locus equilibrium
//! (`heteroclinic_3d.svg`).

use std::path::PathBuf;

use anyhow::{Context, Result};
use cohesion_model::ModelKind;
use serde_json::json;

/// Arguments of `cohesion demo`.
#[derive(Clone, Debug, clap::Args)]
pub struct DemoArgs {
    /// Output directory (created if needed).
    #[arg(long, default_value = "demo-output")]
    pub out: PathBuf,
    /// Every figure on its coarse grid (`cohesion figure all --quick`).
    #[arg(long)]
    pub quick: bool,
}

/// `cohesion demo`.
pub fn run(args: &DemoArgs) -> Result<()> {
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    let mut notes = Vec::new();
    for (id, _, _) in crate::figure::FIGURES {
        let quick = args.quick || id == "14";
        let n =
            crate::figure::make(id, &args.out, quick).with_context(|| format!("figure {id}"))?;
        eprintln!(
            "fig{:<4} {:>7.2} s  {}{}",
            n.id,
            n.seconds,
            n.model,
            if n.agrees == Some(false) {
                "  [differs from the paper]"
            } else {
                ""
            }
        );
        notes.push(n);
    }
    crate::figure::write_index(&args.out, &notes)?;
    for model in [ModelKind::ThreeD, ModelKind::TwoD, ModelKind::Ring] {
        let b = crate::boundary::boundary(model, 50.0)?;
        let stem = format!("boundary_{}", model.name());
        crate::boundary::write_csv(&args.out.join(format!("{stem}.csv")), &b)?;
        crate::boundary::plot(&args.out.join(format!("{stem}.svg")), &b)?;
        let seed = b.branches[0].start;
        eprintln!(
            "{stem}: starts at ({:.12}, {:.12}); slope |Δy|/|Δx| at |Δy| = 50: {:.6} ({} {:.6})",
            seed[0],
            seed[1],
            b.branches[0].end_slope,
            crate::boundary::slope_source(model),
            b.paper_slope
        );
        let eq = match model {
            ModelKind::ThreeD => crate::equilibria::find::<cohesion_model::Kernel3d>(model)?,
            ModelKind::TwoD => crate::equilibria::find::<cohesion_model::Kernel2d>(model)?,
            ModelKind::Ring => crate::equilibria::find_pair(model, cohesion_studies::ring_pair())?,
        };
        std::fs::write(
            args.out.join(format!("equilibria_{}.json", model.name())),
            serde_json::to_string_pretty(&eq)?,
        )?;
    }
    // Relative periodic orbits: the Fig. 8c braid and the Fig. 10a orbit refined, and
    // the family through the braid (the orbits of Fig. 11b).
    for (name, q) in [
        ("orbit_fig8c", [1.0, 1.0, 0.0]),
        ("orbit_fig10a", [-0.5, 1.5, std::f64::consts::FRAC_PI_4]),
    ] {
        let r = cohesion_studies::orbit::refine_model(ModelKind::ThreeD, q, &Default::default())?;
        std::fs::write(
            args.out.join(format!("{name}.json")),
            serde_json::to_string_pretty(&r)?,
        )?;
        eprintln!(
            "{name}: {} with period {:.10}, residual {:.1e}, multipliers within {:.1e} of 1",
            r.kind, r.period, r.residual, r.floquet.unit_multiplier_tolerance
        );
    }
    crate::orbit::run_family(&crate::orbit::FamilyArgs {
        model: ModelKind::ThreeD,
        from: "1,1,0".into(),
        points: 100,
        step: 0.02,
        max_half_period: 500.0,
        rtol: 1e-11,
        out: Some(args.out.join("family_3d.csv")),
        plot: Some(args.out.join("family_3d.svg")),
        transverse: true,
    })?;
    // Non-planar pairs: the Fig. 15b and 15c relative periodic orbits with their screw
    // drift, and a (Δα, Δβ) slice of the non-planar phase diagram at (Δx, Δy) = (1.5, 1).
    for (name, p) in [
        ("orbit_fig15b", [1.5, 1.0, 0.0, -15.0, -15.0]),
        ("orbit_fig15c", [1.0, 0.5, 0.0, -18.0, -18.0]),
    ] {
        let r = cohesion_studies::orbit::refine_nonplanar(p.into(), &Default::default())?;
        std::fs::write(
            args.out.join(format!("{name}.json")),
            serde_json::to_string_pretty(&r)?,
        )?;
        eprintln!(
            "{name}: relative periodic orbit, period {:.10}, screw {:.4}° per period, pitch {:.6}, {:.3} periods per helix turn",
            r.period,
            r.screw.angle_deg,
            r.screw.pitch,
            r.screw.periods_per_turn.unwrap_or(f64::INFINITY)
        );
    }
    let np_out = args.out.join("nonplanar_slice_alpha_beta.csv");
    remove_partials(&np_out);
    crate::phase::run_phase(&crate::phase::PhaseArgs {
        model: ModelKind::ThreeD,
        dx: "1.5".into(),
        dy: "1".into(),
        dtheta: 0.0,
        dtheta_slices: None,
        points: None,
        plot: Some(args.out.join("nonplanar_slice_alpha_beta.svg")),
        nonplanar: true,
        dz: 0.0,
        dalpha: "-90:90:61".into(),
        dbeta: "-90:90:61".into(),
        sweep: crate::phase::SweepArgs {
            out: np_out,
            resume: false,
            shard: None,
            threads: None,
            stop_after: None,
            options: crate::args::ClassifyFlags::default(),
        },
    })?;
    // The unstable manifolds of a locus equilibrium and its heteroclinic connection.
    crate::heteroclinic::run(&crate::heteroclinic::HeteroclinicArgs {
        model: ModelKind::ThreeD,
        dy: 1.0,
        curve: None,
        family: None,
        json: false,
        plot: Some(args.out.join("heteroclinic_3d.svg")),
    })?;
    std::fs::write(
        args.out.join("summary.json"),
        serde_json::to_string_pretty(&json!({"figures": notes}))?,
    )?;
    eprintln!(
        "wrote {} (fig*.svg with their CSV data, index.md, summary.json, orbits, boundaries)",
        args.out.display()
    );
    Ok(())
}

/// Removes the partial files of an earlier interrupted sweep writing `out` (the demo
/// and the figures always recompute).
pub(crate) fn remove_partials(out: &std::path::Path) {
    for stale in [".partial", ".partial.json"] {
        let mut p = out.as_os_str().to_owned();
        p.push(stale);
        let _ = std::fs::remove_file(std::path::PathBuf::from(p));
    }
}
