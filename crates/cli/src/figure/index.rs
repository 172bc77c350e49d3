//! The index of a figure folder, `index.json` and `index.md`: merged, not
//! rewritten. Regenerating some figures in a folder (`figure 8c --out DIR` after
//! `figure all --out DIR`) replaces their entries and keeps the others, in the
//! order of [`FIGURES`] (entries of unknown ids last). A malformed `index.json` is
//! refused before any work rather than overwritten.

use std::path::Path;

use anyhow::{Context, Result};
use serde_json::json;

use super::table::FIGURES;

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

/// The entries of the index in `dir` (none if it has no `index.json`).
pub fn read(dir: &Path) -> Result<Vec<FigureNote>> {
    let path = dir.join("index.json");
    let text = match std::fs::read_to_string(&path) {
        Err(e) if e.kind() == std::io::ErrorKind::NotFound => return Ok(Vec::new()),
        r => r.with_context(|| format!("cannot read {}", path.display()))?,
    };
    #[derive(serde::Deserialize)]
    struct Index {
        figures: Vec<FigureNote>,
    }
    let index: Index = serde_json::from_str(&text).with_context(|| {
        format!(
            "{} is not a figure index (move it away to start a new one)",
            path.display()
        )
    })?;
    Ok(index.figures)
}

/// `old` with the entries of `new` in place of those with the same id.
pub fn merge(old: Vec<FigureNote>, new: &[FigureNote]) -> Vec<FigureNote> {
    let mut all: Vec<FigureNote> = old
        .into_iter()
        .filter(|o| !new.iter().any(|n| n.id == o.id))
        .chain(new.iter().cloned())
        .collect();
    let rank = |id: &str| {
        FIGURES
            .iter()
            .position(|f| f.0 == id)
            .unwrap_or(FIGURES.len())
    };
    all.sort_by_key(|n| rank(&n.id)); // stable: unknown ids keep their order
    all
}

/// Merges `notes` into the index of `dir` and writes `index.md` and `index.json`.
pub fn write(dir: &Path, notes: &[FigureNote]) -> Result<()> {
    let all = merge(read(dir)?, notes);
    let total: f64 = all.iter().map(|n| n.seconds).sum();
    crate::files::write_text(&dir.join("index.md"), &markdown(&all, total))?;
    let doc = json!({
        "version": env!("CARGO_PKG_VERSION"),
        "figures": all,
        "total_seconds": total,
    });
    crate::files::write_text(
        &dir.join("index.json"),
        &serde_json::to_string_pretty(&doc)?,
    )
}

/// The Markdown table of the index.
fn markdown(notes: &[FigureNote], total: f64) -> String {
    let mut md = String::from(
        "# Figures regenerated from the model\n\n| figure | shows | paper | model | agrees | time (s) |\n|---|---|---|---|---|---|\n",
    );
    for n in notes {
        md.push_str(&format!(
            "| [{}]({}) | {} | {} | {} | {} | {:.2} |\n",
            n.id,
            n.files.first().map_or("", String::as_str),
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
    md.push_str(&format!("\nTotal: {total:.1} s.\n"));
    md
}
