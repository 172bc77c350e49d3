//! `cohesion demo`: the paper's trajectory examples (Figs. 8a–d, 10a–b, 15a–c, and
//! the two-dimensional model at the Fig. 8c configuration), each written as CSV data
//! and an SVG plot, with a summary table (`summary.csv`, `summary.json`); the in-line
//! speed (Figs. 7 and 12) and the cohesion boundary (the curves of Figs. 9 and 13)
//! for both models; the relative equilibria (`equilibria_3d.json`, `_2d`); and the
//! Δθ = 0 phase diagrams with the boundary drawn over them (`fig9_phase_3d`,
//! `fig13_phase_2d`, 81 × 81); the refined Fig. 8c braid and Fig. 10a orbit
//! (`orbit_*.json`) and the family of orbits through the braid (`fig11b_family_3d`);
//! the unstable manifolds and heteroclinic connection of a locus equilibrium and the
//! state-space picture (`heteroclinic_3d.svg`, `fig11b_state_space_3d.svg`); and the
//! streamlines of a swimmer and of a ring (`fig1a`–`fig1c`, `fig2`).

use std::f64::consts::PI;
use std::fmt::Write as _;
use std::path::PathBuf;

use anyhow::{Context, Result};
use cohesion_model::ModelKind;
use serde_json::json;

use crate::simulate::{Initial, RunArgs, Scheme, simulate};

/// Arguments of `cohesion demo`.
#[derive(Clone, Debug, clap::Args)]
pub struct DemoArgs {
    /// Output directory (created if needed).
    #[arg(long, default_value = "demo-output")]
    pub out: PathBuf,
    /// End time of each run.
    #[arg(long, default_value_t = 60.0)]
    pub t_end: f64,
}

struct Case {
    name: &'static str,
    caption: &'static str,
    initial: Initial,
}

fn cases() -> Result<Vec<Case>> {
    use ModelKind::{ThreeD, TwoD};
    let p = |m, q| Initial::planar(m, q);
    Ok(vec![
        Case {
            name: "fig8a",
            caption: "Fig. 8a (collision)",
            initial: p(ThreeD, [0.5, 0.0, 0.0])?,
        },
        Case {
            name: "fig8b",
            caption: "Fig. 8b (divergence)",
            initial: p(ThreeD, [5.0, 0.5, 0.0])?,
        },
        Case {
            name: "fig8c",
            caption: "Fig. 8c (braid)",
            initial: p(ThreeD, [1.0, 1.0, 0.0])?,
        },
        Case {
            name: "fig8d",
            caption: "Fig. 8d (complex braid)",
            initial: p(ThreeD, [0.5, 1.0, 0.0])?,
        },
        Case {
            name: "fig10a",
            caption: "Fig. 10a (orbit)",
            initial: p(ThreeD, [-0.5, 1.5, PI / 4.0])?,
        },
        Case {
            name: "fig10b",
            caption: "Fig. 10b (complex orbit in the caption)",
            initial: p(ThreeD, [0.5, 1.0, PI / 3.0])?,
        },
        Case {
            name: "fig8c_2d",
            caption: "Fig. 8c configuration, 2D model",
            initial: p(TwoD, [1.0, 1.0, 0.0])?,
        },
        Case {
            name: "fig15a",
            caption: "Fig. 15a (paper: divergence; here a planar braid in a tilted plane)",
            initial: Initial::nonplanar(ThreeD, [2.0, 0.0, 0.0], -30.0, -15.0)?,
        },
        Case {
            name: "fig15b",
            caption: "Fig. 15b (paper: three-scale braid; here a screw-drifting relative periodic orbit)",
            initial: Initial::nonplanar(ThreeD, [1.5, 1.0, 0.0], -15.0, -15.0)?,
        },
        Case {
            name: "fig15c",
            caption: "Fig. 15c (paper: complex three-scale braid; here one of two returns)",
            initial: Initial::nonplanar(ThreeD, [1.0, 0.5, 0.0], -18.0, -18.0)?,
        },
    ])
}

/// `cohesion demo`.
pub fn run(args: &DemoArgs) -> Result<()> {
    std::fs::create_dir_all(&args.out)
        .with_context(|| format!("cannot create {}", args.out.display()))?;
    let run = RunArgs {
        t_end: args.t_end,
        integrator: Scheme::Dop853,
        dt: 0.01,
        rtol: 1e-10,
        atol: 1e-12,
        output_dt: None,
        charge_contact: cohesion_model::Contact::DEFAULT_CHARGE,
        body_contact: cohesion_model::Contact::DEFAULT_BODY,
        divergence_radius: cohesion_model::Divergence::<3>::DEFAULT_RADIUS,
        no_divergence: false,
        max_steps: 10_000_000,
    };
    let mut table = String::from(
        "case,caption,configuration,outcome,t_end,steps,evaluations,max_unit_norm_error\n",
    );
    let mut rows = Vec::new();
    eprintln!(
        "{:<9} {:<42} {:<11} {:>9}",
        "case", "paper", "outcome", "t_end"
    );
    for case in cases()? {
        let out = simulate(case.initial, &run)?;
        let csv = args.out.join(format!("{}.csv", case.name));
        let svg = args.out.join(format!("{}.svg", case.name));
        crate::output::write_csv(&csv, &out)?;
        crate::plot::trajectory(&svg, &out)?;
        eprintln!(
            "{:<9} {:<42} {:<11} {:>9.3}",
            case.name,
            case.caption,
            out.outcome(),
            out.traj.t_final()
        );
        writeln!(
            table,
            "{},{},\"{}\",{},{},{},{},{:e}",
            case.name,
            case.caption,
            out.initial.label,
            out.outcome(),
            out.traj.t_final(),
            out.traj.stats.accepted,
            out.traj.stats.evaluations,
            out.unit_norm_error
        )?;
        rows.push(json!({
            "case": case.name,
            "caption": case.caption,
            "csv": csv.file_name().and_then(|s| s.to_str()),
            "svg": svg.file_name().and_then(|s| s.to_str()),
            "summary": crate::output::summary(&out, &run),
        }));
    }
    for model in [ModelKind::ThreeD, ModelKind::TwoD, ModelKind::Ring] {
        let (fig_speed, fig_boundary) = match model {
            ModelKind::ThreeD => ("fig7_speed_3d", "fig9_boundary_3d"),
            ModelKind::TwoD => ("fig12_speed_2d", "fig13_boundary_2d"),
            ModelKind::Ring => ("speed_ring", "boundary_ring"),
        };
        crate::speed::run(&crate::speed::SpeedArgs {
            model,
            min_separation: 1.001,
            max_separation: 100.0,
            points: 200,
            out: Some(args.out.join(format!("{fig_speed}.csv"))),
            plot: Some(args.out.join(format!("{fig_speed}.svg"))),
        })?;
        let b = crate::boundary::boundary(model, 50.0)?;
        crate::boundary::write_csv(&args.out.join(format!("{fig_boundary}.csv")), &b)?;
        crate::boundary::plot(&args.out.join(format!("{fig_boundary}.svg")), &b)?;
        let seed = b.branches[0].start;
        eprintln!(
            "{fig_boundary}: starts at ({:.12}, {:.12}); slope |Δy|/|Δx| at |Δy| = 50: {:.6} ({} {:.6})",
            seed[0],
            seed[1],
            b.branches[0].end_slope,
            crate::boundary::slope_source(model),
            b.paper_slope
        );
        let eq = match model {
            ModelKind::ThreeD => crate::equilibria::find::<cohesion_model::Kernel3d>(model)?,
            ModelKind::TwoD => crate::equilibria::find::<cohesion_model::Kernel2d>(model)?,
            ModelKind::Ring => crate::equilibria::find_pair(model, crate::ring_pair())?,
        };
        std::fs::write(
            args.out.join(format!("equilibria_{}.json", model.name())),
            serde_json::to_string_pretty(&eq)?,
        )?;
    }
    // Phase diagrams at Δθ = 0 with the boundary (Figs. 9 and 13), at 81 × 81.
    for (model, name) in [
        (ModelKind::ThreeD, "fig9_phase_3d"),
        (ModelKind::TwoD, "fig13_phase_2d"),
    ] {
        let out = args.out.join(format!("{name}.csv"));
        remove_partials(&out);
        crate::phase::run_phase(&crate::phase::PhaseArgs {
            model,
            dx: "-5:5:81".into(),
            dy: "-5:5:81".into(),
            dtheta: 0.0,
            dtheta_slices: None,
            points: None,
            plot: Some(args.out.join(format!("{name}.svg"))),
            nonplanar: false,
            dz: 0.0,
            dalpha: "0".into(),
            dbeta: "0".into(),
            sweep: crate::phase::SweepArgs {
                out,
                resume: false,
                shard: None,
                threads: None,
                stop_after: None,
                options: crate::classify::ClassifyOptions::default(),
            },
        })?;
    }
    // Relative periodic orbits: the Fig. 8c braid and the Fig. 10a orbit refined, and
    // the family through the braid (the orbits of Fig. 11b).
    for (name, q) in [
        ("orbit_fig8c", [1.0, 1.0, 0.0]),
        ("orbit_fig10a", [-0.5, 1.5, std::f64::consts::FRAC_PI_4]),
    ] {
        let r = crate::orbit::refine_model(ModelKind::ThreeD, q, 1e-12)?;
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
        out: Some(args.out.join("fig11b_family_3d.csv")),
        plot: Some(args.out.join("fig11b_family_3d.svg")),
        transverse: true,
    })?;
    // Non-planar pairs: the Fig. 15b and 15c relative periodic orbits with their screw
    // drift, and a (Δα, Δβ) slice of the non-planar phase diagram at (Δx, Δy) = (1.5, 1).
    for (name, p) in [
        ("orbit_fig15b", [1.5, 1.0, 0.0, -15.0, -15.0]),
        ("orbit_fig15c", [1.0, 0.5, 0.0, -18.0, -18.0]),
    ] {
        let r = crate::screw::refine_nonplanar(p, 1e-12)?;
        std::fs::write(
            args.out.join(format!("{name}.json")),
            serde_json::to_string_pretty(&r)?,
        )?;
        eprintln!(
            "{name}: relative periodic orbit, period {:.10}, screw {:.4}° per period, pitch {:.6}, {:.3} periods per helix turn",
            r.period, r.screw_angle, r.pitch, r.screw.periods_per_turn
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
            options: crate::classify::ClassifyOptions::default(),
        },
    })?;
    // Streamlines: the source–sink swimmer (Fig. 1a–c) and the vortex ring (Fig. 2).
    for (name, model, plane) in [
        ("fig1a_streamlines", ModelKind::ThreeD, "side"),
        ("fig1b_streamlines", ModelKind::ThreeD, "z=0.5"),
        ("fig1c_streamlines", ModelKind::ThreeD, "z=-0.5"),
        ("fig2_streamlines_ring", ModelKind::Ring, "side"),
    ] {
        crate::streamlines::run(&crate::streamlines::StreamlinesArgs {
            model,
            plane: plane.into(),
            extent: 1.5,
            seeds: 14,
            plot: args.out.join(format!("{name}.svg")),
        })?;
    }
    // Heteroclinic connections and the state space (Fig. 11b).
    crate::heteroclinic::run(&crate::heteroclinic::HeteroclinicArgs {
        model: ModelKind::ThreeD,
        dy: 1.0,
        curve: None,
        family: None,
        json: false,
        plot: Some(args.out.join("heteroclinic_3d.svg")),
    })?;
    crate::heteroclinic::run_state_space(&crate::heteroclinic::StateSpaceArgs {
        model: ModelKind::ThreeD,
        plot: args.out.join("fig11b_state_space_3d.svg"),
        dy: 1.0,
        from: None,
    })?;
    std::fs::write(args.out.join("summary.csv"), table)?;
    std::fs::write(
        args.out.join("summary.json"),
        serde_json::to_string_pretty(&json!({"cases": rows}))?,
    )?;
    eprintln!(
        "wrote {} (CSV data, SVG plots, summary.csv, summary.json)",
        args.out.display()
    );
    Ok(())
}

/// Removes the partial files of an earlier interrupted demo sweep writing `out` (the
/// demo always recomputes).
fn remove_partials(out: &std::path::Path) {
    for stale in [".partial", ".partial.json"] {
        let mut p = out.as_os_str().to_owned();
        p.push(stale);
        let _ = std::fs::remove_file(std::path::PathBuf::from(p));
    }
}
