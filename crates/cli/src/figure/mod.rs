//! `cohesion figure ID|all --out DIR [--quick]`: every figure of the paper regenerated
//! from the model (never from stored numbers), as SVG with its data beside it (CSV),
//! and a line of notes each: what the paper says, what the model gives, whether they
//! agree (decided by the classifier where the figure shows a motion), the settings and
//! the time taken. `index.md` and `index.json` list them.
//!
//! `--quick` uses coarse grids (each figure in seconds); the full set uses the
//! resolutions in [`FIGURES`].

mod cases;
mod trajectory;

use std::path::{Path, PathBuf};
use std::time::Instant;

use anyhow::{Context, Result, bail};
use serde_json::json;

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
    /// Print the notes (what the paper shows, what the model gives) as JSON on stdout.
    #[arg(long)]
    pub json: bool,
}

/// The notes of one regenerated figure.
#[derive(Clone, Debug, serde::Serialize, serde::Deserialize)]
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
        report(&n);
        notes.push(n);
    }
    write_index(&a.out, &notes)?;
    if a.json {
        crate::json::print_json(&json!({"out": a.out, "figures": notes}))?;
    }
    Ok(())
}

/// The line on stderr for a regenerated figure.
pub fn report(n: &FigureNote) {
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
}

/// What a figure's maker returns: what the model gives, whether it agrees with the
/// paper (`None`: nothing to compare), the settings, and the files beyond `<stem>.svg`.
pub struct Made {
    /// What the model gives, in words.
    pub model: String,
    /// Whether it agrees with the paper's caption.
    pub agrees: Option<bool>,
    /// The settings (grid, times).
    pub settings: String,
    /// Data files written beside the SVG.
    pub data: Vec<String>,
}

/// Regenerates figure `id` in `dir`: `<stem>.svg` and its data.
pub fn make(id: &str, dir: &Path, quick: bool) -> Result<FigureNote> {
    let (_, title, paper) = *FIGURES
        .iter()
        .find(|f| f.0 == id)
        .with_context(|| format!("unknown figure {id}"))?;
    let start = Instant::now();
    let stem = format!("fig{id}");
    let file = |ext: &str| dir.join(format!("{stem}.{ext}"));
    let made = match id {
        "1a" | "1b" | "1c" | "2" => cases::streamlines(id, quick, &file)?,
        "4" | "6" => cases::sampling(id, dir, &stem)?,
        "7" | "12" => cases::speed(id, quick, &file)?,
        "8a" | "8b" | "8c" | "8d" | "10a" | "10b" | "15a" | "15b" | "15c" => {
            trajectory::make(id, &file)?
        }
        "9" | "13" | "14" | "16" | "17" => cases::phase(id, quick, &file)?,
        "11a" => cases::volume(quick, &file)?,
        "11b" => cases::state_space(quick, &file)?,
        other => bail!("unknown figure {other}"),
    };
    let mut files = vec![format!("{stem}.svg")];
    files.extend(made.data.iter().map(|ext| format!("{stem}.{ext}")));
    Ok(FigureNote {
        id: id.into(),
        title: title.into(),
        paper: paper.into(),
        model: made.model,
        agrees: made.agrees,
        files,
        settings: made.settings,
        seconds: start.elapsed().as_secs_f64(),
    })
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
