//! `cohesion figure ID|all --out DIR [--quick]`: every figure of the paper regenerated
//! from the model (never from stored numbers), as SVG with its data beside it (CSV),
//! and a line of notes each: what the paper says, what the model gives, whether they
//! agree (decided by the classifier where the figure shows a motion), the settings and
//! the time taken. `index.md` and `index.json` list them, merged with the index
//! already in the folder ([`index`]). If a figure fails, the files the command
//! created are removed ([`crate::files::Outputs`]).
//!
//! `--quick` uses coarse grids (each figure in seconds); the full set uses the
//! resolutions in [`FIGURES`].

mod cases;
pub mod index;
mod table;
pub mod trajectory;

pub use cases::Resolution;
pub use index::FigureNote;
pub use table::{FIGURES, Made};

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

/// `cohesion figure`.
pub fn run(a: &FigureArgs) -> Result<()> {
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
    index::read(&a.out)?; // a malformed index is refused before any work
    let notes = crate::files::transaction(|| {
        crate::files::create_dir_all(&a.out)?;
        let mut notes = Vec::new();
        for id in ids {
            let res = if a.quick {
                Resolution::Quick
            } else {
                Resolution::Full
            };
            let n = make(id, &a.out, res).with_context(|| format!("figure {id}"))?;
            report(&n);
            notes.push(n);
        }
        write_index(&a.out, &notes)?;
        Ok(notes)
    })?;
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

/// Regenerates figure `id` in `dir`: `<stem>.svg` and its data. A figure whose
/// computation exceeds the memory budget says so in the figure's terms (its grids
/// are not flags of `figure`).
pub fn make(id: &str, dir: &Path, res: Resolution) -> Result<FigureNote> {
    made(id, dir, res).map_err(|e| {
        let too_large = e.chain().find_map(|c| match c.downcast_ref() {
            Some(cohesion_studies::StudyError::TooLarge {
                requested,
                unit: "bytes of memory",
                limit,
                ..
            }) => Some((*requested, *limit)),
            _ => None,
        });
        match too_large {
            Some((requested, limit)) => anyhow::anyhow!(
                "{}; --quick computes smaller grids",
                crate::flags::over_budget(requested, limit)
            ),
            None => e,
        }
    })
}

fn made(id: &str, dir: &Path, res: Resolution) -> Result<FigureNote> {
    let quick = res == Resolution::Quick;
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
        "11a" => cases::volume(res, &file)?,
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

/// Writes `index.md` and `index.json` for `notes`, merged with the index already in
/// `dir` ([`index`]).
pub fn write_index(dir: &Path, notes: &[FigureNote]) -> Result<()> {
    index::write(dir, notes)
}
