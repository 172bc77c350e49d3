//! `cohesion figure ID|all --out DIR [--quick]`: every figure of the paper regenerated
//! from the model (never from stored numbers), as SVG with its data beside it (CSV),
//! and a line of notes each: what the paper says, what the model gives, whether they
//! agree (decided by the classifier where the figure shows a motion), the settings and
//! the time taken. `index.md` and `index.json` list them.
//!
//! `--quick` uses coarse grids (each figure in seconds); the full set uses the
//! resolutions in [`FIGURES`].

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use cohesion_model::ModelKind;
use serde_json::json;

use crate::simulate::{Initial, RunArgs, simulate};
use cohesion_studies::ClassifyOptions;

/// Arguments of `cohesion figure`.
#[derive(Clone, Debug, clap::Args)]
pub struct FigureArgs {
    /// Figure id (1a, 1b, 1c, 2, 4, 6, 7, 8a–8d, 9, 10a, 10b, 11a, 11b, 12, 13, 14,
    /// 15a–15c, 16, 17) or `all`.
    pub id: String,
    /// Output directory (created if needed).
    #[arg(long, default_value = "figures")]
    pub out: PathBuf,
    /// Coarse grids: every figure in seconds.
    #[arg(long)]
    pub quick: bool,
}

/// The notes of one regenerated figure.
#[derive(Clone, Debug, serde::Serialize)]
pub struct FigureNote {
    /// Figure id.
    pub id: String,
    /// What it shows.
    pub title: String,
    /// What the paper says (its caption's claim).
    pub paper: String,
    /// What the model gives.
    pub model: String,
    /// Whether the model reproduces the caption (`None`: nothing to compare).
    pub agrees: Option<bool>,
    /// Files written.
    pub files: Vec<String>,
    /// Settings (grid, times).
    pub settings: String,
    /// Wall time, seconds.
    pub seconds: f64,
}

/// Figure ids, titles and the paper's claim.
pub const FIGURES: [(&str, &str, &str); 24] = [
    (
        "1a",
        "source–sink streamlines, plane of the swimmer",
        "dipole-like flow, source ahead",
    ),
    (
        "1b",
        "source–sink streamlines, cross-section z = +0.5",
        "outflow from the source",
    ),
    (
        "1c",
        "source–sink streamlines, cross-section z = −0.5",
        "inflow to the sink",
    ),
    (
        "2",
        "vortex-ring streamlines, plane of symmetry",
        "flow through the ring",
    ),
    (
        "4",
        "how a long, thin body samples the velocity gradient",
        "turns with the crossflow along the body",
    ),
    (
        "6",
        "how a short, fat body samples the velocity gradient",
        "turns with the body-parallel flow across the body",
    ),
    (
        "7",
        "in-line speed against separation, 3D",
        "faster than alone, → 1 as the separation grows",
    ),
    ("8a", "trajectory (0.5, 0, 0)", "collision"),
    ("8b", "trajectory (5, 0.5, 0)", "divergence"),
    ("8c", "trajectory (1, 1, 0)", "braid"),
    ("8d", "trajectory (0.5, 1, 0)", "complex-braid"),
    (
        "9",
        "Δθ = 0 phase diagram with the cohesion boundary, 3D",
        "large cohesive (braid) region bounded by the locus",
    ),
    ("10a", "trajectory (−0.5, 1.5, π/4)", "orbit"),
    ("10b", "trajectory (0.5, 1, π/3)", "complex-orbit"),
    (
        "11a",
        "cohesive volume over (Δx, Δy, Δθ), 3D",
        "a bounded cohesive volume",
    ),
    (
        "11b",
        "state space: orbit family, locus, heteroclinic connection",
        "orbits filling the volume between connections",
    ),
    (
        "12",
        "in-line speed against separation, 2D",
        "faster than alone, → 1 as the separation grows",
    ),
    (
        "13",
        "Δθ = 0 phase diagram with the cohesion boundary, 2D",
        "as in 3D",
    ),
    (
        "14",
        "Δθ = 0 phase diagram of two vortex rings",
        "small cohesive set at small Δy; collisions only at Δy ≈ 0",
    ),
    (
        "15a",
        "non-planar trajectory (2, 0, 0, −30°, −15°)",
        "divergence",
    ),
    (
        "15b",
        "non-planar trajectory (1.5, 1, 0, −15°, −15°)",
        "three-scale braid",
    ),
    (
        "15c",
        "non-planar trajectory (1, 0.5, 0, −18°, −18°)",
        "complex three-scale braid",
    ),
    (
        "16",
        "phase diagrams at Δθ = kπ/12, 3D",
        "cohesion shrinks as Δθ grows",
    ),
    (
        "17",
        "phase diagrams at Δθ = kπ/12, 2D",
        "cohesion shrinks as Δθ grows",
    ),
];

/// `cohesion figure`.
pub fn run(a: &FigureArgs) -> Result<()> {
    std::fs::create_dir_all(&a.out)
        .with_context(|| format!("cannot create {}", a.out.display()))?;
    let ids: Vec<&str> = if a.id == "all" {
        FIGURES.iter().map(|f| f.0).collect()
    } else if FIGURES.iter().any(|f| f.0 == a.id) {
        vec![a.id.as_str()]
    } else {
        let all: Vec<&str> = FIGURES.iter().map(|f| f.0).collect();
        bail!(
            "unknown figure {:?}: one of {} or all",
            a.id,
            all.join(", ")
        );
    };
    let mut notes = Vec::new();
    for id in ids {
        let n = make(id, &a.out, a.quick).with_context(|| format!("figure {id}"))?;
        eprintln!(
            "fig{:<4} {:>7.2} s  {}{}",
            n.id,
            n.seconds,
            n.model,
            match n.agrees {
                Some(false) => "  [differs from the paper]",
                _ => "",
            }
        );
        notes.push(n);
    }
    write_index(&a.out, &notes)?;
    Ok(())
}

/// Regenerates figure `id` in `dir`.
pub fn make(id: &str, dir: &Path, quick: bool) -> Result<FigureNote> {
    let (_, title, paper) = *FIGURES
        .iter()
        .find(|f| f.0 == id)
        .with_context(|| format!("unknown figure {id}"))?;
    let start = Instant::now();
    let stem = format!("fig{id}");
    let file = |ext: &str| dir.join(format!("{stem}.{ext}"));
    let mut files = vec![format!("{stem}.svg")];
    let (model, agrees, settings): (String, Option<bool>, String) = match id {
        "1a" | "1b" | "1c" | "2" => {
            let (m, plane) = match id {
                "1a" => (ModelKind::ThreeD, "side"),
                "1b" => (ModelKind::ThreeD, "z=0.5"),
                "1c" => (ModelKind::ThreeD, "z=-0.5"),
                _ => (ModelKind::Ring, "side"),
            };
            crate::streamlines::run(&crate::streamlines::StreamlinesArgs {
                model: m,
                plane: plane.into(),
                extent: 1.5,
                seeds: if quick { 8 } else { 14 },
                plot: Some(file("svg")),
                out: Some(file("csv")),
                json: false,
            })?;
            files.push(format!("{stem}.csv"));
            (
                format!("streamlines of the {m} model's induced flow"),
                None,
                format!("plane {plane}, extent ±1.5"),
            )
        }
        "4" | "6" => {
            let r = crate::sampling::figure(dir, &stem, id == "6")?;
            files.push(format!("{stem}.csv"));
            let text: Vec<String> = r.iter().map(|(f, w)| format!("{f}: ω = {w:+.4}")).collect();
            (text.join("; "), None, "κ = 1".into())
        }
        "7" | "12" => {
            let m = if id == "7" {
                ModelKind::ThreeD
            } else {
                ModelKind::TwoD
            };
            crate::speed::run(&crate::speed::SpeedArgs {
                model: m,
                min_separation: 1.001,
                max_separation: 100.0,
                points: if quick { 60 } else { 200 },
                out: Some(file("csv")),
                plot: Some(file("svg")),
                json: false,
            })?;
            files.push(format!("{stem}.csv"));
            (
                "speed and approach rate with the analytic asymptotes".into(),
                None,
                "separations 1.001–100".into(),
            )
        }
        "8a" | "8b" | "8c" | "8d" | "10a" | "10b" | "15a" | "15b" | "15c" => {
            let (init, class) = trajectory_case(id)?;
            let run = RunArgs {
                t_end: 60.0,
                ..RunArgs::for_plots()
            };
            let run = RunArgs {
                no_divergence: false,
                divergence_radius: cohesion_model::Divergence::<3>::DEFAULT_RADIUS,
                ..run
            };
            let out = simulate(init, &run)?;
            crate::output::write_csv(&file("csv"), &out)?;
            crate::plot::trajectory(&file("svg"), &out)?;
            files.push(format!("{stem}.csv"));
            let agrees = class_agrees(id, &class);
            (
                format!(
                    "{class} (classifier); the run ends by {} at t = {:.3}",
                    out.outcome(),
                    out.traj.t_final()
                ),
                Some(agrees),
                "DOP853 rtol 1e-10 to t = 60; class by `cohesion classify`".into(),
            )
        }
        "9" | "13" | "14" | "16" | "17" => {
            let (m, n, slices) = match id {
                "9" => (ModelKind::ThreeD, if quick { 41 } else { 201 }, None),
                "13" => (ModelKind::TwoD, if quick { 41 } else { 201 }, None),
                "14" => (ModelKind::Ring, if quick { 15 } else { 101 }, None),
                "16" => (ModelKind::ThreeD, if quick { 21 } else { 101 }, Some(12)),
                _ => (ModelKind::TwoD, if quick { 21 } else { 101 }, Some(12)),
            };
            let range = if m == ModelKind::Ring { 3 } else { 5 };
            let grid = format!("-{range}:{range}:{n}");
            let out = file("csv");
            crate::demo::remove_partials(&out);
            crate::phase::run_phase(&crate::phase::PhaseArgs {
                model: m,
                dx: grid.clone(),
                dy: grid.clone(),
                dtheta: 0.0,
                dtheta_slices: slices,
                points: None,
                plot: Some(file("svg")),
                nonplanar: false,
                dz: 0.0,
                dalpha: "0".into(),
                dbeta: "0".into(),
                sweep: sweep_args(out.clone()),
            })?;
            files.push(format!("{stem}.csv"));
            files.push(format!("{stem}.csv.json"));
            let rows = crate::sweep_files::read_rows(&out)?;
            let cohesive = rows
                .iter()
                .filter(|r| r.1.is_some_and(|c| c.is_cohesive()))
                .count() as f64
                / rows.len() as f64;
            (
                format!(
                    "cohesive fraction {cohesive:.4} of {} configurations",
                    rows.len()
                ),
                None,
                format!(
                    "{m} model, {n} × {n} on [−{range}, {range}]²{}",
                    slices.map_or(String::new(), |k| format!(", Δθ = kπ/{k}, k = 1..{k}"))
                ),
            )
        }
        "11a" => {
            let (n, m) = if quick { (21, 7) } else { (61, 25) };
            let out = file("csv");
            crate::demo::remove_partials(&out);
            crate::phase::run_volume(&crate::phase::VolumeArgs {
                model: ModelKind::ThreeD,
                dx: format!("-3:3:{n}"),
                dy: format!("-3:3:{n}"),
                dtheta: format!("-pi/2:pi/2:{m}"),
                plot: Some(file("svg")),
                sweep: sweep_args(out.clone()),
            })?;
            files.push(format!("{stem}.csv"));
            let rows = crate::sweep_files::read_rows(&out)?;
            let cohesive = rows
                .iter()
                .filter(|r| r.1.is_some_and(|c| c.is_cohesive()))
                .count() as f64
                / rows.len() as f64;
            (
                format!("cohesive volume fraction {cohesive:.4}"),
                None,
                format!("{n} × {n} × {m} voxels on [−3, 3]² × [−π/2, π/2]"),
            )
        }
        "11b" => {
            crate::orbit::run_family(&crate::orbit::FamilyArgs {
                model: ModelKind::ThreeD,
                from: "1,1,0".into(),
                points: if quick { 40 } else { 100 },
                step: 0.02,
                max_half_period: 500.0,
                rtol: 1e-11,
                out: Some(file("csv")),
                plot: None,
                transverse: false,
            })?;
            crate::heteroclinic::run_state_space(&crate::heteroclinic::StateSpaceArgs {
                model: ModelKind::ThreeD,
                plot: Some(file("svg")),
                dy: 1.0,
                from: None,
                json: false,
            })?;
            files.push(format!("{stem}.csv"));
            (
                "the braid family, the locus and the connection p_a → M(p_a)".into(),
                None,
                "family through (1, 1, 0); connection from Δy = 1".into(),
            )
        }
        other => bail!("unknown figure {other}"),
    };
    let note = FigureNote {
        id: id.into(),
        title: title.into(),
        paper: paper.into(),
        model,
        agrees,
        files,
        settings,
        seconds: start.elapsed().as_secs_f64(),
    };
    Ok(note)
}

fn sweep_args(out: PathBuf) -> crate::phase::SweepArgs {
    crate::phase::SweepArgs {
        out,
        resume: false,
        shard: None,
        threads: None,
        stop_after: None,
        json: false,
        options: crate::args::ClassifyFlags::default(),
    }
}

/// The initial condition of a trajectory figure and the classifier's class for it.
pub fn trajectory_case(id: &str) -> Result<(Initial, String)> {
    use std::f64::consts::PI;
    let o = ClassifyOptions::default();
    let planar = |q: [f64; 3]| -> Result<(Initial, String)> {
        let c = cohesion_studies::classify::classify_model(ModelKind::ThreeD, q, &o)?;
        Ok((Initial::planar(ModelKind::ThreeD, q)?, c.class.to_string()))
    };
    let nonplanar = |p: [f64; 5]| -> Result<(Initial, String)> {
        let c = cohesion_studies::classify::nonplanar::classify_nonplanar(
            cohesion_studies::classify::nonplanar::paper_state(p)?,
            &o,
        )?;
        let class = if c.planar {
            format!("{} (a planar configuration)", c.class)
        } else {
            c.class.to_string()
        };
        Ok((
            Initial::nonplanar(ModelKind::ThreeD, [p[0], p[1], p[2]], p[3], p[4])?,
            class,
        ))
    };
    match id {
        "8a" => planar([0.5, 0.0, 0.0]),
        "8b" => planar([5.0, 0.5, 0.0]),
        "8c" => planar([1.0, 1.0, 0.0]),
        "8d" => planar([0.5, 1.0, 0.0]),
        "10a" => planar([-0.5, 1.5, PI / 4.0]),
        "10b" => planar([0.5, 1.0, PI / 3.0]),
        "15a" => nonplanar([2.0, 0.0, 0.0, -30.0, -15.0]),
        "15b" => nonplanar([1.5, 1.0, 0.0, -15.0, -15.0]),
        "15c" => nonplanar([1.0, 0.5, 0.0, -18.0, -18.0]),
        other => bail!("figure {other} is not a trajectory"),
    }
}

/// Whether the model's class matches the paper's caption for a trajectory figure.
/// The non-planar "three-scale braids" are bounded non-planar motions (relative
/// periodic or quasi-periodic); "complex" ones close after several returns.
fn class_agrees(id: &str, class: &str) -> bool {
    let paper = FIGURES.iter().find(|f| f.0 == id).map_or("", |f| f.2);
    match id {
        "15b" => matches!(class, "relative-periodic" | "quasi-periodic"),
        "15c" => matches!(class, "complex-relative-periodic" | "quasi-periodic"),
        _ => class == paper,
    }
}

/// Writes `index.md` and `index.json` for `notes`.
pub fn write_index(dir: &Path, notes: &[FigureNote]) -> Result<()> {
    let mut md = String::from(
        "# Figures regenerated from the model\n\n| figure | shows | paper | model | agrees | time (s) |\n|---|---|---|---|---|---|\n",
    );
    for n in notes {
        md.push_str(&format!(
            "| [{}]({}) | {} | {} | {} | {} | {:.2} |\n",
            n.id,
            n.files[0],
            n.title,
            n.paper,
            n.model,
            match n.agrees {
                Some(true) => "yes",
                Some(false) => "**no**",
                None => "—",
            },
            n.seconds
        ));
    }
    let total: f64 = notes.iter().map(|n| n.seconds).sum();
    md.push_str(&format!("\nTotal: {total:.1} s.\n"));
    std::fs::write(dir.join("index.md"), md).context("cannot write index.md")?;
    std::fs::write(
        dir.join("index.json"),
        serde_json::to_string_pretty(&json!({
            "version": env!("CARGO_PKG_VERSION"),
            "figures": notes,
            "total_seconds": total,
        }))?,
    )
    .context("cannot write index.json")
}
