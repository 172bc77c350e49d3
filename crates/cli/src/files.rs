//! Writing output files: every file the CLI writes goes through here.

use std::path::Path;

use anyhow::{Context, Result};

/// Writes `text` to `path` through a temporary file in the same directory and a
/// rename, so that a reader never sees a half-written file.
pub fn write_text(path: &Path, text: &str) -> Result<()> {
    let mut tmp = path.as_os_str().to_owned();
    tmp.push(".tmp-write");
    let tmp = std::path::PathBuf::from(tmp);
    if let Err(e) = std::fs::write(&tmp, text) {
        let _ = std::fs::remove_file(&tmp);
        return Err(e).with_context(|| format!("cannot write {}", path.display()));
    }
    std::fs::rename(&tmp, path).with_context(|| format!("cannot write {}", path.display()))
}

/// Writes an SVG document drawn by `cohesion-plot` to `path`.
pub fn write_svg(path: &Path, svg: cohesion_plot::Result<String>) -> Result<()> {
    let svg = svg.with_context(|| format!("cannot draw {}", path.display()))?;
    write_text(path, &svg)
}
